"""Train an effect predictor: Relational DeepSym, DeepSym or Attentive DeepSym.

    python -m learning.train --data DIR [DIR ...] --model relational --seed 0 --out runs/rel0 \
        [--epochs E | --time-budget SECONDS] [--frame state|paper] [--bits 4] [--resume]

Several --data folders are trained on as their union (e.g. the 2, 3 and 4 object sets);
--objects 2 keeps only the 2-object scenes of a folder that holds several counts.
The whole dataset sits in memory as tensors; batches are padded to the dataset's n_max
with a mask. Split: 80/10/10 by episode, fixed by the data (see learning.data).

Schedule (default): Adam at batch 256, learning rate warmed up linearly from 0 over the
first 5% of training to 3e-3, then cosine-decayed to 1% of it; gradient-norm clip 10.
Progress is step / total steps with --epochs, elapsed / budget with --time-budget (both
given: epochs set the schedule and the budget stops early). Neither given: a 600 s budget.
The paper's schedule (Adam 1e-4, batch 128, 4000 epochs on a GPU) is --lr 1e-4
--batch-size 128 --warmup 0 --min-lr-frac 1 --epochs 4000.

Outputs in --out: model.pt (best validation error: model config, weights with the
normalisation statistics, optimizer state, epoch, frame), last.pt (the same at the end of
the latest epoch plus the generator state, for --resume), config.json, metrics.jsonl
(one line per epoch: epoch, wall_s, train_loss, val_error_cm, lr, samples_per_s, and
transition_loss with --symbolic-weight).
--symbolic-weight W (ours, relational only) adds W x a symbolic transition loss that asks
the post-state symbols to follow from the pre-state ones (learning.transition).
Same seed, same machine, same thread count -> same weights with --epochs (torch
deterministic algorithms; one torch.Generator per run draws the initial weights, the
batch order and the Gumbel noise).
"""
from __future__ import annotations

import json
import math
import os
import sys
import time
from dataclasses import asdict, dataclass, field
from typing import Optional

import torch
from tqdm import tqdm

from . import checkpoint, data as dataio
from .cli import Parser, note, run_reporting, write_json
from .features import FRAMES
from .metrics import effect_errors, masked_mse
from .models import KINDS, RELATIONS, build_model, init_weights, make_config
from .transition import TARGETS, transition_loss

PROG = "learning.train"
DEFAULT_BUDGET_S = 600.0


@dataclass
class Config:
    data: list = field(default_factory=list)  # data folders; several = their union
    objects: Optional[list] = None  # only samples with these object counts (default: all)
    out: str = "runs/run"          # run folder
    model: Optional[str] = None    # relational | deepsym | attentive (default relational)
    seed: int = 0                  # weights, batch order, Gumbel noise
    epochs: Optional[int] = None   # passes over the training split
    time_budget: Optional[float] = None  # seconds of training (incl. validation)
    frame: str = "state"           # input frame: "state" (action-independent) | "paper"
    bits: int = 4                  # object-symbol bits
    heads: int = 4                 # relation / attention heads
    relation: str = "dot"          # relational model's heads: "dot" (the paper) | "pairwise"
    hidden: int = 128              # hidden width of every MLP (two hidden layers)
    tau: float = 1.0               # Gumbel-sigmoid temperature
    soft: bool = False             # soft Gumbel-sigmoid instead of straight-through hard bits
    batch_size: int = 256          # 256 beat 1024 per sample seen on data/dev, ~10% slower per sample
    lr: float = 3e-3               # peak learning rate
    warmup: float = 0.05           # fraction of training spent warming up
    min_lr_frac: float = 0.01      # final lr = lr * min_lr_frac (cosine decay)
    clip: float = 10.0             # gradient-norm clip
    symbolic_weight: float = 0.0   # weight of the symbolic transition loss (ours,
                                   # learning.transition); 0 = the paper's effect loss alone
    symbolic_targets: str = "frozen"  # "frozen": post-state symbols as constants; "trained":
                                      # gradients reach them too (learning.transition)
    threads: int = 2               # torch CPU threads
    resume: bool = False           # continue from out/last.pt
    stop_after: Optional[int] = None  # stop this invocation at that epoch (schedule unchanged)
    progress: bool = True          # tqdm bar


def parse(argv=None) -> Config:
    p = Parser(prog=PROG, description="Train an effect predictor (see module docstring).")
    p.add_argument("--data", nargs="+", required=True, help="data folder(s)")
    p.add_argument("--objects", type=int, nargs="+", help="only samples with these object counts")
    p.add_argument("--out", required=True, help="run folder")
    p.add_argument("--model", choices=KINDS)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--epochs", type=int)
    p.add_argument("--time-budget", type=float)
    p.add_argument("--frame", choices=FRAMES, default="state")
    p.add_argument("--bits", type=int, default=4)
    p.add_argument("--heads", type=int, default=4)
    p.add_argument("--relation", choices=RELATIONS, default="dot",
                   help="relation heads: the paper's q.k ('dot') or a pair MLP ('pairwise')")
    p.add_argument("--hidden", type=int, default=128)
    p.add_argument("--tau", type=float, default=1.0)
    p.add_argument("--soft", action="store_true", help="soft Gumbel-sigmoid (no straight-through)")
    p.add_argument("--batch-size", type=int, default=256)
    p.add_argument("--lr", type=float, default=3e-3)
    p.add_argument("--warmup", type=float, default=0.05)
    p.add_argument("--min-lr-frac", type=float, default=0.01)
    p.add_argument("--clip", type=float, default=10.0)
    p.add_argument("--symbolic-weight", type=float, default=0.0,
                   help="add this x the symbolic transition loss (relational only; learning.transition)")
    p.add_argument("--symbolic-targets", choices=TARGETS, default="frozen",
                   help="post-state symbols as constants (frozen) or trained through the loss too")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--resume", action="store_true")
    p.add_argument("--stop-after", type=int, help="stop at this epoch; --resume continues")
    p.add_argument("--no-progress", dest="progress", action="store_false")
    cfg = Config(**vars(p.parse_args(argv)))
    for name in ("epochs", "bits", "heads", "hidden", "batch_size", "threads"):
        v = getattr(cfg, name)
        if v is not None and v < 1:
            p.error(f"--{name.replace('_', '-')} must be at least 1")
    for name in ("time_budget", "tau", "lr"):
        v = getattr(cfg, name)
        if v is not None and not v > 0:
            p.error(f"--{name.replace('_', '-')} must be positive")
    if cfg.symbolic_weight < 0:
        p.error("--symbolic-weight must be at least 0")
    if cfg.symbolic_weight > 0 and cfg.model not in (None, "relational"):
        p.error("--symbolic-weight needs --model relational")
    return cfg


def lr_at(cfg: Config, progress: float) -> float:
    """Linear warm-up to cfg.lr, then cosine decay to cfg.lr * cfg.min_lr_frac."""
    progress = min(max(progress, 0.0), 1.0)
    if cfg.warmup > 0 and progress < cfg.warmup:
        return cfg.lr * progress / cfg.warmup
    t = (progress - cfg.warmup) / max(1.0 - cfg.warmup, 1e-9)
    return cfg.lr * (cfg.min_lr_frac + (1 - cfg.min_lr_frac) * 0.5 * (1 + math.cos(math.pi * t)))


def model_config(cfg: Config, data: dataio.Data):
    return make_config(cfg.model, frame=cfg.frame, n_bits=cfg.bits, n_heads=cfg.heads,
                       relation=cfg.relation, transition=cfg.symbolic_weight > 0,
                       hidden=cfg.hidden, tau=cfg.tau, hard=not cfg.soft,
                       ground_z=data.ground_z, n_max=data.n_max)


def _restore(cfg: Config, path: str):
    ckpt = checkpoint.load(path)
    saved = Config(**{**asdict(cfg), **ckpt.get("train_config", {})})
    kind = ckpt["model_config"]["kind"]
    if cfg.model is not None and cfg.model != kind:
        raise checkpoint.CheckpointError(f"{path}: run holds a {kind!r} model, not {cfg.model!r}")
    # the run's settings win, except how long to train and how to show it
    for k in ("epochs", "time_budget", "threads", "progress", "data", "objects", "resume", "stop_after"):
        setattr(saved, k, getattr(cfg, k))
    return saved, ckpt


def _rewrite_metrics(path: str, upto_epoch: int) -> None:
    if not os.path.isfile(path):
        return
    with open(path) as f:
        keep = [l for l in f if l.strip() and json.loads(l)["epoch"] <= upto_epoch]
    with open(path + ".tmp", "w") as f:
        f.writelines(keep)
    os.replace(path + ".tmp", path)


def batch_loss(model, data: dataio.Data, b, gen, weight: float = 0.0, targets: str = "frozen"):
    """-> (the effect loss plus weight x the symbolic transition loss, the transition loss
    or None when weight is 0) of the samples b (learning.transition)."""
    mask, action = data.mask[b], data.action[b]  # (B, N), (B, 4)
    target = model.normalise_effect(data.effect[b])  # (B, N, 6)
    if weight == 0:  # any model kind
        return masked_mse(model(data.obj_pre[b], mask, action, generator=gen), target, mask), None
    z, A = model.sample_symbols(data.obj_pre[b], mask, action, gen)  # (B, N, nb), (B, H, N, N)
    loss = masked_mse(model.decode(z, A, mask, action), target, mask)  # what forward computes
    if targets == "trained":  # Gumbel samples with straight-through gradients
        z_post, A_post = model.sample_symbols(data.obj_post[b], mask, action, gen)
    else:  # stop-gradient targets: the post-state's deterministic symbols
        with torch.no_grad():
            z_post, A_post = model.sample_symbols(data.obj_post[b], mask, action, deterministic=True)
    bit_logits, rel_logits = model.transition_logits(z, A, mask, action)
    symbolic_loss = transition_loss(bit_logits, rel_logits, z_post, A_post, mask)
    return loss + weight * symbolic_loss, symbolic_loss


def run(cfg: Config) -> dict:
    os.makedirs(cfg.out, exist_ok=True)
    last_path, best_path = os.path.join(cfg.out, "last.pt"), os.path.join(cfg.out, "model.pt")
    metrics_path = os.path.join(cfg.out, "metrics.jsonl")
    ckpt = None
    if cfg.resume and os.path.isfile(last_path):
        cfg, ckpt = _restore(cfg, last_path)
    elif cfg.resume:
        note(f"{PROG}: {last_path} not found; starting a new run")
    cfg.model = cfg.model or "relational"
    if cfg.epochs is None and cfg.time_budget is None:
        cfg.time_budget = DEFAULT_BUDGET_S

    # ---- seeding and determinism: everything random comes from this one generator ----
    torch.set_num_threads(cfg.threads)
    torch.use_deterministic_algorithms(True)
    gen = torch.Generator().manual_seed(cfg.seed)

    data = dataio.load(cfg.data, cfg.objects)
    train_idx, val_idx = data.split["train"], data.split["val"]
    if len(train_idx) == 0 or len(val_idx) == 0:
        raise dataio.DataError(f"{', '.join(cfg.data)}: too few episodes for a train/val split")
    mcfg = model_config(cfg, data) if ckpt is None else None
    model = build_model(mcfg if ckpt is None else ckpt["model_config"])
    if ckpt is None:
        init_weights(model, gen)
        model.set_normaliser(dataio.normaliser(data, model.config.frame, model.config.ground_z))
    else:
        model.load_state_dict(ckpt["model"])
    if model.config.kind == "deepsym" and data.n_max > model.config.n_max:
        raise dataio.DataError(f"data has {data.n_max} object slots; this DeepSym takes {model.config.n_max}")
    opt = torch.optim.Adam(model.parameters(), lr=cfg.lr)
    state = {"epoch": 0, "step": 0, "elapsed": 0.0, "best_val": float("inf"), "best_epoch": 0}
    if ckpt is not None:
        opt.load_state_dict(ckpt["optimizer"])
        gen.set_state(ckpt["generator"])
        state.update(ckpt["state"])
        _rewrite_metrics(metrics_path, state["epoch"])
    elif os.path.isfile(metrics_path):
        os.remove(metrics_path)
    lift = dataio.lift_height(data)

    steps_per_epoch = math.ceil(len(train_idx) / cfg.batch_size)
    total_steps = cfg.epochs * steps_per_epoch if cfg.epochs else None
    run_info = {"train": asdict(cfg), "model": asdict(model.config), "lift_height_m": lift,
                "data": {"sources": data.sources, "n_max": data.n_max, "ground_z": data.ground_z,
                         "split_sizes": {k: len(v) for k, v in data.split.items()}},
                "n_parameters": sum(p.numel() for p in model.parameters())}
    write_json(os.path.join(cfg.out, "config.json"), run_info)

    def progress() -> float:
        if total_steps:
            return state["step"] / total_steps
        return state["elapsed"] / cfg.time_budget

    def out_of_time(t0: float) -> bool:
        return cfg.time_budget is not None and state["elapsed"] + time.perf_counter() - t0 >= cfg.time_budget

    bar = tqdm(total=cfg.epochs, initial=state["epoch"], disable=not cfg.progress, file=sys.stderr,
               desc=f"{model.config.kind} seed {cfg.seed}", unit="epoch", leave=False)

    def finished() -> bool:
        return (cfg.epochs is not None and state["epoch"] >= cfg.epochs) or \
            (cfg.time_budget is not None and state["elapsed"] >= cfg.time_budget)

    def stop() -> bool:
        return finished() or (cfg.stop_after is not None and state["epoch"] >= cfg.stop_after)

    while not stop():
        t0 = time.perf_counter()
        model.train()
        loss_sum, symbolic_sum, n_seen = 0.0, 0.0, 0
        for b in dataio.batches(train_idx, cfg.batch_size, gen):
            lr = lr_at(cfg, progress())
            for group in opt.param_groups:
                group["lr"] = lr
            loss, symbolic_loss = batch_loss(model, data, b, gen, cfg.symbolic_weight, cfg.symbolic_targets)
            if symbolic_loss is not None:
                symbolic_sum += symbolic_loss.item() * len(b)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            torch.nn.utils.clip_grad_norm_(model.parameters(), cfg.clip)
            opt.step()
            state["step"] += 1
            loss_sum += loss.item() * len(b)
            n_seen += len(b)
            if out_of_time(t0):
                break
        train_s = time.perf_counter() - t0
        val = effect_errors(model, data, val_idx)["sum_cm"]
        state["epoch"] += 1
        state["elapsed"] += time.perf_counter() - t0
        if val < state["best_val"]:
            state["best_val"], state["best_epoch"] = val, state["epoch"]
        extra = dict(train_config=asdict(cfg), lift_height=lift, frame=model.config.frame,
                     data_sources=data.sources, data_objects=cfg.objects, state=dict(state))
        if state["best_epoch"] == state["epoch"]:
            checkpoint.save(best_path, model, optimizer=opt.state_dict(), epoch=state["epoch"], **extra)
        checkpoint.save(last_path, model, optimizer=opt.state_dict(), generator=gen.get_state(),
                        epoch=state["epoch"], **extra)
        row = {"epoch": state["epoch"], "step": state["step"], "wall_s": round(state["elapsed"], 3),
               "train_loss": loss_sum / max(n_seen, 1), "val_error_cm": val, "lr": lr,
               "samples_per_s": n_seen / max(train_s, 1e-9)}
        if cfg.symbolic_weight > 0:
            row["transition_loss"] = symbolic_sum / max(n_seen, 1)
        with open(metrics_path, "a") as f:
            f.write(json.dumps(row) + "\n")
        bar.update(1)
        bar.set_postfix(loss=f"{row['train_loss']:.4f}", val_cm=f"{val:.3f}")
    bar.close()
    summary = {"best_val_error_cm": state["best_val"], "best_epoch": state["best_epoch"],
               "epochs": state["epoch"], "wall_s": state["elapsed"], "finished": finished()}
    note(f"{PROG}: {cfg.out}: {summary['epochs']} epochs, {summary['wall_s']:.1f} s, "
         f"best val error {summary['best_val_error_cm']:.3f} cm (epoch {summary['best_epoch']})")
    return summary


def main(argv=None) -> dict:
    cfg = parse(argv)
    return run_reporting(PROG, run, cfg, cfg.out, (dataio.DataError, checkpoint.CheckpointError))


if __name__ == "__main__":
    main()
