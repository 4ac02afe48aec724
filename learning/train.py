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
The settings and their command line are in learning.train_config, the run folder's rules
(--resume, --force) in learning.run_folder; this module is the training loop.
"""
from __future__ import annotations

if __name__ == "__main__":  # Ctrl-C while torch loads (seconds): one line and exit 130, not a traceback
    from common.cli import interrupt_quietly_while_importing

    interrupt_quietly_while_importing("learning.train")

import functools
import math
import os
import sys
import time
from dataclasses import asdict, replace
from typing import Optional

import torch
from tqdm import tqdm

from common.cli import Exit, UsageError, exit_code, exit_with, note, run_reporting, write_json
from common.exit_codes import BAD_INPUT, INTERRUPTED

from . import checkpoint, data as dataio
from .metrics import effect_errors, masked_mse
from .models import build_model, init_weights, make_config
# the settings and the run folder's rules, importable from here as well
from .run_folder import (LENGTH, MAY_CHANGE, NOT_SETTINGS, OWN, RUN_FILES, Interrupted,  # noqa: F401
                         _append_row, _clear_run, _fingerprint, _prepare, _rewrite_metrics)
from .train_config import PROG, Config, _flag, _given_by_value, _show, parse, parse_args  # noqa: F401
from .transition import transition_loss

DEFAULT_BUDGET_S = 600.0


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
