"""Relational DeepSym on one dataset: the paper's q.k relation heads vs our pair heads, in the
paper's frame (positions relative to the grasped object) and the state frame that symbolic/
needs (positions relative to a fixed point, so a symbol depends on the state alone).

    python -m benchmarks.effect_frames --data data/main [--runs runs] [--time-budget 420] [--seed 0]

Trains (or resumes, or reuses when finished) one run per variant in RUNS/<prefix>_<variant>
with `learning.train --threads 1`, evaluates it on the test split with `learning.evaluate`
(both through learning.sweep),
and writes benchmarks/results/effect_frames_<data name>.json and .md: effect error (the
paper's measure, and with padded slots counted), per dimension, and the sequence error
after 1..5 actions. Variants (run-folder suffix: flags):
    rel          --relation dot      --frame state
    rel_paper    --relation dot      --frame paper
    pair         --relation pairwise --frame state     (the default model of the pipeline)
    pair_paper   --relation pairwise --frame paper
"""
from __future__ import annotations

if __name__ == "__main__":  # Ctrl-C while torch loads (seconds): one line and exit 130, not a traceback
    from common.cli import interrupt_quietly_while_importing

    interrupt_quietly_while_importing("benchmarks.effect_frames")

import json
import os
from dataclasses import asdict, dataclass, field
from pathlib import Path

from benchmarks.common import add_allow_dirty, check_out, machine_text, result_meta, write_results
from learning import sweep
from common.cli import Parser, exit_code, exit_with, fail
from common.exit_codes import BAD_INPUT

PROG = "benchmarks.effect_frames"
RESULTS = Path(__file__).resolve().parent / "results"
VARIANTS = {
    "rel": ("dot", "state"), "rel_paper": ("dot", "paper"),
    "pair": ("pairwise", "state"), "pair_paper": ("pairwise", "paper"),
}


@dataclass
class Config:
    data: str = "data/main"       # one perception folder (all its object counts are used)
    runs: str = "runs"            # where the run folders live
    prefix: str = "main"          # run folders are RUNS/<prefix>_<variant>
    variants: list = field(default_factory=lambda: list(VARIANTS))
    time_budget: float = 420.0    # seconds of training per run
    seed: int = 0
    results: str = str(RESULTS)


def parse(argv=None) -> Config:
    p = Parser(prog=PROG, description=__doc__.split("\n\n")[0])
    d = Config()
    p.add_argument("--data", default=d.data)
    p.add_argument("--runs", default=d.runs)
    p.add_argument("--prefix", default=d.prefix)
    p.add_argument("--variants", nargs="+", choices=list(VARIANTS), default=d.variants)
    p.add_argument("--time-budget", type=float, default=d.time_budget)
    p.add_argument("--seed", type=int, default=d.seed)
    p.add_argument("--results", default=d.results)
    add_allow_dirty(p)
    a = vars(p.parse_args(argv))
    allow_dirty = a.pop("allow_dirty")
    cfg = Config(**a)
    if not os.path.isdir(cfg.data):
        raise exit_with(PROG, BAD_INPUT, f"--data {cfg.data}: no such data folder")
    check_out(PROG, cfg.results, allow_dirty)
    return cfg


def one(cfg: Config, variant: str) -> dict:
    relation, frame = VARIANTS[variant]
    run = os.path.join(cfg.runs, f"{cfg.prefix}_{variant}")
    flags = ["--data", cfg.data, "--model", "relational", "--relation", relation, "--frame", frame,
             "--time-budget", str(cfg.time_budget)]
    # the run folder may hold an evaluation on other data: evaluated again (not reused)
    out = sweep.run_point(flags, cfg.seed, run, threads=1, evaluate_flags=["--data", cfg.data])
    metrics, curve = out["evaluate"], out["curve"]
    info = json.loads(Path(run, "config.json").read_text())
    command = [a for a in sweep.train_argv(flags, cfg.seed, run, 1) if a not in ("--resume", "--no-progress")]
    return {"variant": variant, "relation": relation, "frame": frame, "run": run,
            "command": "python -m learning.train " + " ".join(command),
            "epochs": curve[-1]["epoch"] if curve else 0, "train_s": curve[-1]["wall_s"] if curve else 0.0,
            "best_val_cm": min(r["val_error_cm"] for r in curve) if curve else None,
            "n_parameters": info.get("n_parameters"),
            "effect": metrics["effect"], "sequence": metrics["sequence"]}


def markdown(cfg: Config, rows: list, meta: dict) -> str:
    lines = [f"# Relational DeepSym on `{cfg.data}`: relation heads and input frame", "",
             f"Command: `{meta['command']}`  ", f"Machine: {machine_text(meta['machine'])}; code {meta['git_head']}; "
             f"{cfg.time_budget:g} s of training per run on 1 thread, seed {cfg.seed}; test split of the data "
             "(80/10/10 by episode).", "",
             "| variant | relation heads | frame | effect error (cm) | padded slots counted | lift dz | release dy "
             "| release dz | sequence error after 5 actions (cm) | epochs |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        e, s = r["effect"], r["sequence"]
        five = s["model"][s["k"].index(5)] if 5 in s["k"] else float("nan")
        heads = "pair MLP (ours)" if r["relation"] == "pairwise" else "q.k (paper)"
        lines.append(f"| {r['variant']} | {heads} | {r['frame']} | **{e['sum_cm']:.2f}** | {e['sum_cm_padded']:.2f} "
                     f"| {e['per_dim_cm'][2]:.2f} | {e['per_dim_cm'][4]:.2f} | {e['per_dim_cm'][5]:.2f} | {five:.2f} "
                     f"| {r['epochs']} |")
    lines += ["", "The paper's Table I for 2-4 objects: 1.35 ± 0.04 cm (paper frame, 4000 epochs on a GPU). "
              "Runs have a wall-clock budget on shared cores: the epochs column shows how much training "
              "each one got.",
              "Training commands:", "", "```"] + [r["command"] for r in rows] + ["```"]
    return "\n".join(lines) + "\n"


def run_argv(argv=None) -> dict:
    """Parse argv, train, evaluate and tabulate -> {"meta", "rows"}; failures raise
    common.cli.Exit (bad input 2, a failed stage 1)."""
    cfg = parse(argv)
    try:
        rows = [one(cfg, v) for v in cfg.variants]
    except sweep.SweepError as e:
        raise fail(PROG, e) from None
    name = Path(cfg.data.rstrip("/")).name
    meta = result_meta(PROG, argv, config=asdict(cfg))
    result = {"meta": meta, "rows": rows}
    write_results(PROG, cfg.results, f"effect_frames_{name}", result, markdown(cfg, rows, meta))
    print(markdown(cfg, rows, meta))
    return result


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes) of run_argv(argv)."""
    return exit_code(PROG, run_argv, argv)


if __name__ == "__main__":
    raise SystemExit(main())
