"""Train an effect predictor: Relational DeepSym, DeepSym or Attentive DeepSym.

    python -m learning.train --data DIR [DIR ...] --model relational --seed 0 --out runs/rel0 \
        [--epochs E | --time-budget SECONDS] [--frame state|paper] [--bits 4] [--resume | --force]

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
batch order and the Gumbel noise). The thread count and the determinism switch are put
back as they were when training returns.

Finished work is never overwritten: an --out that holds a run (model.pt, last.pt,
config.json or metrics.jsonl) is refused unless --resume continues it or --force clears
it (only the run's own files: model.pt, last.pt, config.json, metrics.jsonl, eval/; a
folder that holds anything else is refused). --resume continues the run in --out, wherever
that folder now is, with the run's own settings: a flag left out takes the run's value, a
flag given with another value than the run's (or other --data) is refused; only --epochs /
--time-budget (replaced together), --threads, --stop-after and --no-progress may change, and
changes are listed in config.json under "resumed_with". Each epoch's metrics row is on disk
(fsync) before its checkpoint; --resume drops rows past the checkpoint's epoch.
Exit codes: 0 done; 2 bad input (flags, numbers, missing data folder, an --out that holds a
run, a --resume that would change the run), one line on stderr; 1 unreadable data or
checkpoint, OS errors; 130 Ctrl-C ("interrupted at epoch K; resume with --resume"; last.pt
holds the last finished epoch) (common.exit_codes). In-process: main(argv) -> the exit code,
run_argv(argv) -> the training summary (raises common.cli.Exit instead).
"""
from __future__ import annotations

import argparse
import functools
import hashlib
import json
import math
import os
import shutil
import sys
import time
from dataclasses import asdict, dataclass, field, fields, replace
from typing import Optional

import torch
from tqdm import tqdm

from common.cli import (Exit, Parser, UsageError, exit_code, exit_with, note, run_reporting, write_json,
                        write_text)
from common.exit_codes import BAD_INPUT, INTERRUPTED

from . import checkpoint, data as dataio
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
    force: bool = False            # clear a run already in out and start over
    stop_after: Optional[int] = None  # stop this invocation at that epoch (schedule unchanged)
    progress: bool = True          # tqdm bar


_UNSET = object()


def _parser() -> Parser:
    p = Parser(prog=PROG, description="Train an effect predictor (see module docstring).")
    p.add_argument("--data", nargs="+", help="data folder(s) (with --resume: default the run's)")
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
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--resume", action="store_true", help="continue the run in --out from its last.pt")
    mode.add_argument("--force", action="store_true",
                      help="clear the run in --out (model.pt, last.pt, config.json, metrics.jsonl, eval/) "
                           "and start over")
    p.add_argument("--stop-after", type=int, help="stop at this epoch; --resume continues")
    p.add_argument("--no-progress", dest="progress", action="store_false")
    return p


def _flag(name: str) -> str:
    return "--" + ("no-progress" if name == "progress" else name.replace("_", "-"))


def _check_numbers(cfg: Config) -> None:
    """Raise UsageError naming the first flag with an out-of-range value."""
    def bad(name, why):
        raise UsageError(f"{_flag(name)} must be {why}, got {getattr(cfg, name)}")

    for name in ("epochs", "stop_after", "bits", "heads", "hidden", "batch_size", "threads"):
        v = getattr(cfg, name)
        if v is not None and v < 1:
            bad(name, "at least 1")
    if not -2 ** 63 <= cfg.seed < 2 ** 64:
        bad("seed", "a 64-bit integer")
    if cfg.objects is not None and min(cfg.objects) < 1:
        raise UsageError(f"--objects must be at least 1, got {' '.join(map(str, cfg.objects))}")
    if cfg.time_budget is not None and not (math.isfinite(cfg.time_budget) and cfg.time_budget > 0):
        bad("time_budget", "a positive number of seconds")
    for name in ("lr", "tau"):
        v = getattr(cfg, name)
        if not (math.isfinite(v) and v > 0):
            bad(name, "a finite number above 0")
    if not cfg.clip > 0:  # inf = no clipping
        bad("clip", "above 0")
    if not 0 <= cfg.warmup < 1:
        bad("warmup", "in [0, 1)")
    if not 0 <= cfg.min_lr_frac <= 1:
        bad("min_lr_frac", "in [0, 1]")
    if not (math.isfinite(cfg.symbolic_weight) and cfg.symbolic_weight >= 0):
        bad("symbolic_weight", "a finite number at least 0")
    if cfg.symbolic_weight > 0 and cfg.model not in (None, "relational"):
        raise UsageError("--symbolic-weight needs --model relational")


def parse_args(argv=None) -> tuple[Config, set]:
    """-> (the config, the names of the settings given on the command line). Bad flags exit
    with one line and code 2 (argparse); out-of-range numbers raise UsageError."""
    p = _parser()
    names = [f.name for f in fields(Config)]
    ns = p.parse_args(argv, namespace=argparse.Namespace(**{k: _UNSET for k in names}))
    given = {k for k in names if getattr(ns, k) is not _UNSET}
    cfg = Config(**{k: getattr(ns, k) if k in given else p.get_default(k) for k in names})
    _check_numbers(cfg)
    return cfg, given


def parse(argv=None) -> Config:
    try:
        return parse_args(argv)[0]
    except UsageError as e:
        raise exit_with(PROG, BAD_INPUT, e) from None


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


# a run's own files: what --force clears; any of the first four in --out means "holds a run"
RUN_FILES = ("model.pt", "last.pt", "config.json", "metrics.jsonl")
OWN = RUN_FILES + ("eval",)
LENGTH = ("epochs", "time_budget")     # may change on --resume (replaced together)
MAY_CHANGE = LENGTH + ("threads", "stop_after", "progress")
NOT_SETTINGS = ("out", "resume", "force")


class Interrupted(Exception):
    """Ctrl-C during training; `saved` is the epoch last.pt holds."""

    def __init__(self, out: str, saved: int):
        self.out, self.saved = out, saved
        kept = f"{os.path.join(out, 'last.pt')} holds epoch {saved}" if saved else "no epoch had finished"
        super().__init__(f"{PROG}: interrupted at epoch {saved + 1}; resume with --resume ({kept})")


def _own(name: str) -> bool:
    """One of the run's own files, or a temporary file of one (common.cli.atomic_file's
    `<name>.<pid>.<random>.tmp`, or `<name>.tmp`)."""
    return name in OWN or (name.endswith(".tmp") and any(name.startswith(o + ".") for o in OWN))


def _given_by_value(cfg: Config) -> set:
    """For run(cfg) called without the command line: the settings that differ from the defaults."""
    d = Config()
    return {f.name for f in fields(Config) if getattr(cfg, f.name) != getattr(d, f.name)}


def _show(v) -> str:
    if isinstance(v, (list, tuple)):
        return " ".join(map(str, v))
    return "(not set)" if v is None else str(v)


def _fingerprint(folder: str) -> Optional[str]:
    """sha256 of a dataset's meta.json when it pins every shard by its own sha256, else None."""
    try:
        with open(os.path.join(folder, "meta.json"), "rb") as f:
            raw = f.read()
        shards = json.loads(raw).get("shards")
    except (OSError, ValueError, AttributeError):
        return None
    if not shards or not all(isinstance(x, dict) and x.get("sha256") for x in shards):
        return None
    return hashlib.sha256(raw).hexdigest()


def _load_resumable(path: str) -> dict:
    try:
        ckpt = checkpoint.load(path)
    except checkpoint.CheckpointError as e:
        raise checkpoint.CheckpointError(f"{e}; pass --force (without --resume) to start over") from None
    missing = [k for k in ("optimizer", "generator", "state", "train_config") if k not in ckpt]
    if missing:
        raise checkpoint.CheckpointError(f"{path}: not a resumable checkpoint (no {', '.join(missing)}); "
                                         "pass --force (without --resume) to start over")
    return ckpt


def _resume_config(cfg: Config, given: set, ckpt: dict) -> tuple[Config, dict]:
    """The run's settings from its checkpoint, with what this command line may change ->
    (config, {setting: [old, new]} for the changed ones). A setting given on the command
    line that differs from the run's, or other --data, raises UsageError."""
    names = {f.name for f in fields(Config)}
    saved = Config(**{k: v for k, v in ckpt["train_config"].items() if k in names})
    saved.model = ckpt["model_config"].get("kind", saved.model)
    redo = "start over with --force (without --resume)"
    for name in sorted(given - set(NOT_SETTINGS) - set(MAY_CHANGE) - {"data"}):
        new, old = getattr(cfg, name), getattr(saved, name)
        if name == "objects":
            new, old = (sorted(set(v)) if v else None for v in (new, old))
        if new != old:
            if isinstance(old, bool):
                was = f"{'with' if old else 'without'} {_flag(name)}"
            else:
                was = f"with {_flag(name)} {_show(old)}, not {_show(new)}"
            raise UsageError(f"{cfg.out}: the run was trained {was}; resume without {_flag(name)} or {redo}")
    rec = [str(d) for d in (saved.data or [])]
    rec_real = ckpt.get("data_realpaths") or [os.path.realpath(d) for d in rec]
    if "data" in given:
        fps = ckpt.get("data_fingerprints")
        same = [os.path.realpath(d) for d in cfg.data] == list(rec_real) or (
            fps is not None and len(fps) == len(cfg.data)
            and all(fp is not None and fp == _fingerprint(d) for fp, d in zip(fps, cfg.data)))
        if not same:
            raise UsageError(f"{cfg.out}: the run was trained on --data {_show(rec)}, not {_show(cfg.data)}; "
                             f"resume without --data or {redo}")
        data = list(cfg.data)
    else:  # where the data is now: its absolute path, else the path as it was given
        data = [r if os.path.isdir(r) else d for d, r in zip(rec, rec_real)]
    new = Config(**{**asdict(saved), "out": cfg.out, "resume": True, "force": False, "data": data,
                    "stop_after": cfg.stop_after, "progress": cfg.progress})
    if given & set(LENGTH):
        new.epochs, new.time_budget = cfg.epochs, cfg.time_budget
    if "threads" in given:
        new.threads = cfg.threads
    changed = {k: [getattr(saved, k), getattr(new, k)] for k in MAY_CHANGE
               if (k in given or (k in LENGTH and given & set(LENGTH))) and getattr(saved, k) != getattr(new, k)}
    done = ckpt["state"]["epoch"]
    if new.epochs is not None and new.epochs < done:
        raise UsageError(f"{cfg.out}: --epochs {new.epochs} is fewer than the {done} epochs the run has done")
    return new, changed


def _rewrite_metrics(path: str, upto_epoch: int) -> None:
    """Keep the rows of epochs 1..upto_epoch (the checkpoint's): rows of an epoch whose
    checkpoint was never written, and a line torn by a kill, are dropped."""
    if not os.path.isfile(path):
        return
    rows = {}
    with open(path) as f:
        for line in f:
            try:
                row = json.loads(line)
                epoch = int(row["epoch"])
            except (ValueError, KeyError, TypeError):
                continue
            if 1 <= epoch <= upto_epoch:
                rows[epoch] = line if line.endswith("\n") else line + "\n"
    write_text(path, "".join(rows[k] for k in sorted(rows)), fsync=True)


def _append_row(path: str, row: dict) -> None:
    with open(path, "a") as f:
        f.write(json.dumps(row) + "\n")
        f.flush()
        os.fsync(f.fileno())  # on disk before the checkpoint that records this epoch


def _clear_run(out: str) -> None:
    for name in os.listdir(out):
        if _own(name):
            target = os.path.join(out, name)
            if os.path.isdir(target) and not os.path.islink(target):
                shutil.rmtree(target)
            else:
                os.remove(target)


def _prepare(cfg: Config, given: set):
    """Decide what training into cfg.out means -> (config, checkpoint or None, changed
    settings, clear: whether the run's own files are to be cleared before training)."""
    out = cfg.out
    if not out.strip():
        raise UsageError("--out must name a folder")
    if os.path.exists(out) and not os.path.isdir(out):
        raise UsageError(f"--out {out} is a file, not a folder")
    last_path = os.path.join(out, "last.pt")
    present = [f for f in RUN_FILES if os.path.exists(os.path.join(out, f))]
    ckpt, changed, clear = None, {}, False
    if cfg.resume and os.path.isfile(last_path):
        ckpt = _load_resumable(last_path)
        cfg, changed = _resume_config(cfg, given, ckpt)
    elif cfg.resume and "model.pt" in present:
        raise UsageError(f"{out} holds model.pt but no last.pt to resume from; "
                         "pass --force (without --resume) to start over")
    elif cfg.resume:  # nothing finished yet: a new run
        note(f"{PROG}: {last_path} not found; starting a new run")
        clear = bool(present)  # config.json / metrics.jsonl of a run killed in its first epoch
    elif present and not cfg.force:
        raise UsageError(f"{out} already holds a run ({', '.join(present)}); "
                         "pass --resume to continue it or --force to start over")
    elif cfg.force and os.path.isdir(out):
        names = os.listdir(out)
        others = sorted(n for n in names if not _own(n))
        if others and any(_own(n) for n in names):
            more = f" and {len(others) - 3} more" if len(others) > 3 else ""
            raise UsageError(f"{out}: --force clears only a run's own files ({', '.join(RUN_FILES)}, eval/) but the folder "
                             f"also holds {', '.join(others[:3])}{more}; remove them or choose another --out")
        clear = any(_own(n) for n in names)
    if not cfg.data:
        raise UsageError("--data is required (it may be left out only with --resume of a run that has last.pt)")
    for d in cfg.data:
        if not os.path.isdir(d):
            hint = " (the run's data; pass --data where it is now)" if ckpt is not None and "data" not in given else ""
            raise UsageError(f"{d}: no such data folder{hint}")
    return cfg, ckpt, changed, clear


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


def run(cfg: Config, given: Optional[set] = None) -> dict:
    """Train as cfg says; `given`: the settings named on the command line (default: those
    that differ from the defaults), which --resume checks against the run's."""
    given = _given_by_value(cfg) if given is None else set(given)
    cfg, ckpt, changed, clear = _prepare(replace(cfg), given)
    saved = ckpt["state"]["epoch"] if ckpt is not None else 0
    threads, deterministic = torch.get_num_threads(), torch.are_deterministic_algorithms_enabled()
    warn_only = torch.is_deterministic_algorithms_warn_only_enabled()
    try:
        return _train(cfg, ckpt, changed, clear)
    except KeyboardInterrupt:
        raise Interrupted(cfg.out, _saved_epoch(cfg.out, saved)) from None
    finally:  # training's thread count and determinism do not leak into the caller
        torch.set_num_threads(threads)
        torch.use_deterministic_algorithms(deterministic, warn_only=warn_only)


def _saved_epoch(out: str, default: int) -> int:
    try:
        return int(torch.load(os.path.join(out, "last.pt"), map_location="cpu", weights_only=True)["epoch"])
    except Exception:  # noqa: BLE001 - no (readable) last.pt: what was there when training began
        return default


def _train(cfg: Config, ckpt, changed: dict, clear: bool) -> dict:
    last_path, best_path = os.path.join(cfg.out, "last.pt"), os.path.join(cfg.out, "model.pt")
    metrics_path = os.path.join(cfg.out, "metrics.jsonl")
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
    history = []  # [{"epoch": resumed at, "changes": {setting: [old, new]}}] of every --resume
    if ckpt is not None:
        opt.load_state_dict(ckpt["optimizer"])
        gen.set_state(ckpt["generator"])
        state.update(ckpt["state"])
        history = list(ckpt.get("resumed_with", []))
        if changed:
            history.append({"epoch": state["epoch"], "changes": changed})
        shown = "".join(f", {_flag(k)} {_show(a)} -> {_show(b)}" for k, a, b in
                        ((k, *v) for k, v in changed.items()))
        note(f"{PROG}: {cfg.out}: resuming at epoch {state['epoch']}{shown}")
    lift = dataio.lift_height(data)

    # every check passed: only now is anything in --out removed or written
    if clear:
        _clear_run(cfg.out)
    os.makedirs(cfg.out, exist_ok=True)
    if ckpt is not None:
        _rewrite_metrics(metrics_path, state["epoch"])

    steps_per_epoch = math.ceil(len(train_idx) / cfg.batch_size)
    total_steps = cfg.epochs * steps_per_epoch if cfg.epochs else None
    run_info = {"train": asdict(cfg), "model": asdict(model.config), "lift_height_m": lift,
                "data": {"sources": data.sources, "n_max": data.n_max, "ground_z": data.ground_z,
                         "split_sizes": {k: len(v) for k, v in data.split.items()}},
                "n_parameters": sum(p.numel() for p in model.parameters())}
    if history:
        run_info["resumed_with"] = history
    write_json(os.path.join(cfg.out, "config.json"), run_info)

    def progress() -> float:
        if total_steps:
            return state["step"] / total_steps
        return state["elapsed"] / cfg.time_budget

    def out_of_time(t0: float) -> bool:
        return cfg.time_budget is not None and state["elapsed"] + time.perf_counter() - t0 >= cfg.time_budget

    def finished() -> bool:
        return (cfg.epochs is not None and state["epoch"] >= cfg.epochs) or \
            (cfg.time_budget is not None and state["elapsed"] >= cfg.time_budget)

    def stop() -> bool:
        return finished() or (cfg.stop_after is not None and state["epoch"] >= cfg.stop_after)

    extra_data = dict(data_realpaths=[os.path.realpath(d) for d in cfg.data],
                      data_fingerprints=[_fingerprint(d) for d in cfg.data])
    bar = tqdm(total=cfg.epochs, initial=state["epoch"], disable=not cfg.progress, file=sys.stderr,
               desc=f"{model.config.kind} seed {cfg.seed}", unit="epoch", leave=False)
    try:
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
            row = {"epoch": state["epoch"], "step": state["step"], "wall_s": round(state["elapsed"], 3),
                   "train_loss": loss_sum / max(n_seen, 1), "val_error_cm": val, "lr": lr,
                   "samples_per_s": n_seen / max(train_s, 1e-9)}
            if cfg.symbolic_weight > 0:
                row["transition_loss"] = symbolic_sum / max(n_seen, 1)
            # the row first: a kill before last.pt leaves a row that --resume drops and redoes,
            # never a checkpointed epoch without its row
            _append_row(metrics_path, row)
            extra = dict(train_config=asdict(cfg), lift_height=lift, frame=model.config.frame,
                         data_sources=data.sources, data_objects=cfg.objects, state=dict(state),
                         resumed_with=history, **extra_data)
            if state["best_epoch"] == state["epoch"]:
                checkpoint.save(best_path, model, optimizer=opt.state_dict(), epoch=state["epoch"], **extra)
            checkpoint.save(last_path, model, optimizer=opt.state_dict(), generator=gen.get_state(),
                            epoch=state["epoch"], **extra)
            bar.update(1)
            bar.set_postfix(loss=f"{row['train_loss']:.4f}", val_cm=f"{val:.3f}")
    finally:
        bar.close()
    summary = {"best_val_error_cm": state["best_val"], "best_epoch": state["best_epoch"],
               "epochs": state["epoch"], "wall_s": state["elapsed"], "finished": finished()}
    note(f"{PROG}: {cfg.out}: {summary['epochs']} epochs, {summary['wall_s']:.1f} s, "
         f"best val error {summary['best_val_error_cm']:.3f} cm (epoch {summary['best_epoch']})")
    return summary


def run_argv(argv=None) -> dict:
    """Parse argv and train -> the training summary. Failures raise common.cli.Exit, its
    one line already on stderr: code 2 for bad input (flags, numbers, missing data, an --out
    that holds a run, a --resume that would change the run), 1 for unreadable data or
    checkpoints and OS errors, 130 on Ctrl-C."""
    try:
        cfg, given = parse_args(argv)
        return run_reporting(PROG, functools.partial(run, given=given), cfg, cfg.out,
                             (dataio.DataError, checkpoint.CheckpointError))
    except UsageError as e:
        raise exit_with(PROG, BAD_INPUT, e) from None
    except Interrupted as e:
        note(str(e))
        raise Exit(INTERRUPTED, str(e)) from None
    except KeyboardInterrupt:
        msg = f"{PROG}: interrupted before training began"
        note(msg)
        raise Exit(INTERRUPTED, msg) from None


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes) of run_argv(argv)."""
    return exit_code(PROG, run_argv, argv)


if __name__ == "__main__":
    raise SystemExit(main())
