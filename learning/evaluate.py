"""Evaluate a trained run on the TEST split of its data.

    python -m learning.evaluate --run RUN [--data DIR ...] [--model KIND] [--max-actions 5]

--data (and --objects) default to what the run was trained on (recorded in the checkpoint); the
split is recomputed from the data, so the test episodes are those training never saw.
--model, when given, must match the checkpoint's model kind.

Writes RUN/eval/:
  metrics.json   effect error (per dim, summed, and the padded-slot variant; see
                 learning.metrics; on mixed data also per object count), sequence
                 prediction for 1..max-actions actions, symbol usage (codes and counts,
                 relation densities)
  metrics.md     the same as markdown tables
  sequence_error.png, symbols.png, relations.png (the latter two when the model has
                 object symbols / relation heads)

Exit codes (common.exit_codes): 0 done; 2 bad input (flags, a missing run or data folder),
1 unreadable data or checkpoint, OS errors; one line on stderr. In-process: main(argv) ->
the exit code, run_argv(argv) -> the metrics (raises common.cli.Exit instead).
"""
from __future__ import annotations

if __name__ == "__main__":  # Ctrl-C while torch loads (seconds): one line and exit 130, not a traceback
    from common.cli import interrupt_quietly_while_importing

    interrupt_quietly_while_importing("learning.evaluate")

import os
import time
from dataclasses import asdict, dataclass, field
from typing import Optional

import numpy as np
import torch

from common.cli import (Parser, UsageError, exit_code, exit_with, note, require_dir, require_file, run_reporting,
                        write_json, write_text)
from common.exit_codes import BAD_INPUT

from . import checkpoint, data as dataio, plots
from .features import object_inputs
from .metrics import LIFT_FRACTION, effect_errors, sequence_errors
from .models import KINDS
from .symbols import bits_to_codes, encode

PROG = "learning.evaluate"
EFFECT_NAMES = ("lift dx", "lift dy", "lift dz", "release dx", "release dy", "release dz")
SYMBOL_SAMPLES = 20000  # test samples used for the symbol statistics and figures


@dataclass
class Config:
    run: str = ""                   # run folder (holds model.pt)
    data: list = field(default_factory=list)  # data folders; empty = the run's own
    objects: Optional[list] = None  # object counts to keep; default: the run's own
    model: Optional[str] = None     # expected model kind (error if the checkpoint differs)
    checkpoint: str = "model.pt"    # file inside the run folder
    max_actions: int = 5            # longest action sequence to roll out
    plots: bool = True
    threads: int = 2


def parse(argv=None) -> Config:
    p = Parser(prog=PROG, description="Evaluate a run on its test split (see module docstring).")
    p.add_argument("--run", required=True)
    p.add_argument("--data", nargs="+", default=[])
    p.add_argument("--objects", type=int, nargs="+")
    p.add_argument("--model", choices=KINDS)
    p.add_argument("--checkpoint", default="model.pt")
    p.add_argument("--max-actions", type=int, default=5)
    p.add_argument("--no-plots", dest="plots", action="store_false")
    p.add_argument("--threads", type=int, default=2)
    cfg = Config(**vars(p.parse_args(argv)))
    if cfg.max_actions < 1:
        p.error("--max-actions must be at least 1")
    if cfg.threads < 1:
        p.error("--threads must be at least 1")
    try:  # missing input folders are bad input (exit 2), found before anything is loaded
        if not os.path.isdir(cfg.run):
            raise UsageError(f"{cfg.run}: no such run folder")
        require_file(os.path.join(cfg.run, cfg.checkpoint), "--checkpoint" if cfg.checkpoint != "model.pt"
                     else "--run", "checkpoint")
        for d in cfg.data:
            require_dir(d, "--data", "data folder")
    except UsageError as e:
        raise exit_with(PROG, BAD_INPUT, e) from None
    return cfg


def symbol_stats(model, data, idx, out_dir, make_plots: bool) -> dict:
    idx = idx[:SYMBOL_SAMPLES]
    obj, mask, action = data.obj_pre[idx], data.mask[idx], data.action[idx]
    bits, rels = encode(model, obj, mask, action)
    m = mask.numpy()
    codes = bits_to_codes(bits)[m]  # (R,)
    values, counts = np.unique(codes, return_counts=True)
    order = np.argsort(-counts, kind="stable")
    out = {"n_bits": int(bits.shape[-1]), "codes": {str(values[i]): int(counts[i]) for i in order},
           "bit_on_rate": bits[m].mean(0).tolist(), "n_objects": int(m.sum())}
    pair = m[:, :, None] & m[:, None, :] & ~np.eye(m.shape[1], dtype=bool)[None]  # (S, N, N)
    if rels.shape[1]:
        out["relation_on_rate"] = [float(rels[:, h][pair].mean()) for h in range(rels.shape[1])]
        out["relation_self_on_rate"] = [
            float(np.einsum("bii->bi", rels[:, h])[m].mean()) for h in range(rels.shape[1])]
    if make_plots:
        frame_pos = object_inputs(obj, mask, action, model.config.frame, model.config.ground_z)
        frame_pos = frame_pos[..., 2:5].numpy()[m]  # (R, 3)
        is_long = obj[..., 1].numpy()[m] > 0.5  # (R,)
        plots.symbols_plot(frame_pos, is_long, codes, os.path.join(out_dir, "symbols.png"),
                           frame=model.config.frame)
        out["plots"] = ["symbols.png"]
        if rels.shape[1]:
            pos = obj[..., 2:5].numpy()  # (S, N, 3)
            d = pos[:, None, :, :] - pos[:, :, None, :]  # (S, N, N, 3): d[b, i, j] = pos_j - pos_i
            act = rels & pair[:, None]  # (S, H, N, N)
            b, h, i, j = np.nonzero(act)
            plots.relations_plot(d[b, i, j], h, rels.shape[1], os.path.join(out_dir, "relations.png"),
                                 totals=np.full(rels.shape[1], pair.sum()))
            out["plots"].append("relations.png")
    return out


def markdown(res: dict) -> str:
    e = res["effect"]
    lines = [f"# Evaluation of `{res['run']}` ({res['model_kind']}, {res['frame']} frame)", "",
             f"Test split: {e['n_samples']} samples, {e['n_objects']} real objects.", "",
             "| effect error (cm) | real objects | padded slots counted |", "|---|---|---|",
             f"| **sum over 6 dims** | **{e['sum_cm']:.3f}** | {e['sum_cm_padded']:.3f} |"]
    lines += [f"| {n} | {v:.3f} | |" for n, v in zip(EFFECT_NAMES, e["per_dim_cm"])]
    lines += [f"| sum, scenes of {n} objects ({v['n_samples']} samples) | {v['sum_cm']:.3f} | {v['sum_cm_padded']:.3f} |"
              for n, v in res.get("effect_by_objects", {}).items()]
    s = res["sequence"]
    if s["k"]:
        lines += ["", f"Sequence prediction (mean position error, cm; lifted when predicted lift dz > "
                      f"{s['lift_threshold_m'] * 100:.1f} cm):", "",
                  "| actions | chains | model | recorded effects | no motion |", "|---|---|---|---|---|"]
        lines += [f"| {k} | {n} | {m:.2f} ± {se:.2f} | {t:.2f} | {z:.2f} |" for k, n, m, se, t, z in
                  zip(s["k"], s["n_chains"], s["model"], s["model_sem"], s["true_effects"], s["no_motion"])]
    sym = res.get("symbols")
    if sym:
        top = ", ".join(f"`{c}` {n}" for c, n in list(sym["codes"].items())[:16])
        lines += ["", f"Object symbols in use: {len(sym['codes'])} of {2 ** sym['n_bits']}: {top}"]
        if "relation_on_rate" in sym:
            rates = ", ".join(f"R{h} {r:.0%}" for h, r in enumerate(sym["relation_on_rate"]))
            lines += ["", f"Relations on (pairs i != j): {rates}"]
    return "\n".join(lines) + "\n"


def run(cfg: Config) -> dict:
    torch.set_num_threads(cfg.threads)
    ckpt_path = os.path.join(cfg.run, cfg.checkpoint)
    if not os.path.isdir(cfg.run):
        raise checkpoint.CheckpointError(f"{cfg.run}: no such run folder")
    model, meta = checkpoint.load_model(ckpt_path, expect_kind=cfg.model)
    sources = cfg.data or meta.get("data_sources") or []
    if not sources:
        raise dataio.DataError(f"{ckpt_path}: no data folders recorded; pass --data")
    objects = cfg.objects or meta.get("data_objects")
    data = dataio.load(sources, objects)
    if model.config.kind == "deepsym" and data.n_max > model.config.n_max:
        raise dataio.DataError(f"data has {data.n_max} object slots; this DeepSym takes {model.config.n_max}")
    test = data.split["test"]
    if len(test) == 0:
        raise dataio.DataError(f"{', '.join(sources)}: the test split is empty")
    out_dir = os.path.join(cfg.run, "eval")
    os.makedirs(out_dir, exist_ok=True)
    t0 = time.perf_counter()
    lift = float(meta.get("lift_height") or dataio.lift_height(data))
    res = {"run": cfg.run, "checkpoint": ckpt_path, "model_kind": model.config.kind,
           "frame": model.config.frame, "epoch": meta.get("epoch"), "data": sources,
           "objects": objects, "split": "test",
           "effect": {**effect_errors(model, data, test), "names": list(EFFECT_NAMES)},
           "sequence": sequence_errors(model, data, test, lift, cfg.max_actions),
           "lift_fraction": LIFT_FRACTION, "config": asdict(cfg)}
    counts = data.mask[test].sum(1)  # (T,) real objects per test sample
    if len(counts.unique()) > 1:  # a mixed dataset: the error on each object count too
        res["effect_by_objects"] = {str(int(n)): effect_errors(model, data, test[counts == n])
                                    for n in counts.unique()}
    if cfg.plots and res["sequence"]["k"]:
        plots.sequence_plot(res["sequence"], os.path.join(out_dir, "sequence_error.png"),
                            title=f"{model.config.kind}: action-sequence prediction (test)")
    if model.config.kind != "deepsym":
        res["symbols"] = symbol_stats(model, data, test, out_dir, cfg.plots)
    res["eval_s"] = time.perf_counter() - t0
    write_json(os.path.join(out_dir, "metrics.json"), res)
    write_text(os.path.join(out_dir, "metrics.md"), markdown(res))
    note(f"{PROG}: {cfg.run}: test effect error {res['effect']['sum_cm']:.3f} cm "
         f"({res['effect']['sum_cm_padded']:.3f} with padded slots) -> {out_dir}")
    return res


def run_argv(argv=None) -> dict:
    """Parse argv and evaluate -> the metrics. Failures raise common.cli.Exit, its one line
    already on stderr: 2 bad input (flags, a missing run or data folder), 1 unreadable data
    or checkpoint, OS errors."""
    cfg = parse(argv)
    return run_reporting(PROG, run, cfg, cfg.run, (dataio.DataError, checkpoint.CheckpointError))


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes) of run_argv(argv)."""
    return exit_code(PROG, run_argv, argv)


if __name__ == "__main__":
    raise SystemExit(main())
