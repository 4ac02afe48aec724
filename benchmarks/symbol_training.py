"""Does training the symbols to be predictable make the symbolic domain predict better?

    python -m benchmarks.symbol_training --data data/main [--variant NAME=FLAGS ...]
        [--seeds 0] [--variant-seeds NAME=S,S ...] [--epochs 65] [--threads 1] [--fresh-objects 5 6] [--fresh-dir DIR]
        [--name symbol_training] [--out benchmarks/results]
        [--workers 2] [--backend process|ray] [--ray-address ADDR]

benchmarks.symbolic measures how often the learned operators predict the whole next symbolic
state; benchmarks.symbolic_ceiling shows that with the paper's loss the operators already sit
at what the symbols allow. This benchmark changes the symbols instead: each variant is a set
of learning.train flags (comma-separated, e.g. ``sym1=--symbolic-weight=1`` or
``small=--bits=2,--heads=2``); for every variant and seed it

  1. trains Relational DeepSym, pair heads, state frame, a fixed number of epochs
     (learning.train; the flags are added after the common ones),
  2. evaluates the effect error on the test split (learning.evaluate),
  3. extracts the operators with symbolic.extract's defaults (the full domain),
  4. scores them as benchmarks.symbolic does (symbolic.scoring: test split for 2-4 objects,
     fresh 5- and 6-object transitions from the cache --fresh-dir),

and tabulates effect error, exact match per object count and the domain's size.
Every stage of every run is kept under OUT/raw/NAME/VARIANT/seedS/ and skipped when done
(learning.sweep), so an interrupted benchmark resumes. Writes OUT/NAME.json and OUT/NAME.md.
Bad input: one line, exit 2.

Parallel runs (common.parallel; the same rows, training is seeded): --workers W runs W
(variant, seed) points at once in a pool of processes, each with --threads torch threads;
--backend ray runs each as one Ray task, on a local Ray with W CPUs or, with --ray-address
ADDR (auto, HOST:PORT, ray://HOST:10001), on that cluster (this package, --data, --fresh-dir
and OUT at the same paths on every node: a shared folder keeps the stages for resuming).
"""
from __future__ import annotations

import os
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from benchmarks.common import add_allow_dirty, check_out, git_head, machine, machine_text, write_results
from common import parallel
from common.cli import Parser, exit_code, write_json
from learning import sweep

PROG = "benchmarks.symbol_training"

DEFAULT_VARIANTS = ["paper-loss=", "symbolic-1=--symbolic-weight=1"]
COMMON_TRAIN = ["--model", "relational", "--relation", "pairwise", "--frame", "state"]
DEFAULT_FRESH = "benchmarks/results/raw/symbolic_fresh/n5-6_s500_seed9000"


@dataclass
class Config:
    data: str = ""                        # transition data folder (2-4 objects)
    variants: list = field(default_factory=lambda: list(DEFAULT_VARIANTS))  # NAME=FLAG,FLAG,...
    seeds: list = field(default_factory=lambda: [0])  # training seeds
    variant_seeds: list = field(default_factory=list)  # NAME=S,S,...: other seeds for one variant
    epochs: int = 65                      # fixed epochs (results do not depend on machine load)
    threads: int = 1                      # torch threads per training run
    fresh_objects: list = field(default_factory=lambda: [5, 6])  # fresh scene sizes (none: skip)
    fresh_dir: str = DEFAULT_FRESH        # cached fresh transitions (benchmarks.symbolic)
    name: str = "symbol_training"         # output name: OUT/NAME.json/.md, OUT/raw/NAME/
    out: str = "benchmarks/results"       # results folder
    workers: int = 1                      # points run at once (processes, or Ray CPUs)
    backend: str = "process"              # common.parallel: "process" (this machine) or "ray"
    ray_address: str | None = None        # with "ray": the cluster (None: a local Ray with `workers` CPUs)


class BenchError(Exception):
    pass


def parse(argv=None) -> Config:
    p = Parser(prog=PROG, description=__doc__.split("\n")[0])
    p.add_argument("--data", required=True, help="transition data folder")
    p.add_argument("--variant", dest="variants", action="append",
                   help="NAME=FLAGS: learning.train flags, comma-separated (repeatable; default: "
                        + " ".join(DEFAULT_VARIANTS) + ")")
    p.add_argument("--seeds", type=int, nargs="+", default=[0])
    p.add_argument("--variant-seeds", action="append", default=[],
                   help="NAME=S,S,...: train variant NAME with these seeds instead of --seeds (repeatable)")
    p.add_argument("--epochs", type=int, default=65)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--fresh-objects", type=int, nargs="*", default=[5, 6])
    p.add_argument("--fresh-dir", default=DEFAULT_FRESH)
    p.add_argument("--name", default="symbol_training")
    p.add_argument("--out", default="benchmarks/results")
    d = Config()
    parallel.add_options(p, workers=d.workers, backend=d.backend)
    add_allow_dirty(p)
    a = vars(p.parse_args(argv))
    allow_dirty = a.pop("allow_dirty")
    cfg = Config(**{**a, "variants": a["variants"] or list(DEFAULT_VARIANTS)})
    if cfg.epochs < 1 or cfg.threads < 1:
        p.error("--epochs and --threads must be at least 1")
    if any(n < 2 for n in cfg.fresh_objects):  # checked here, not by the first run's scoring
        p.error("--fresh-objects must be >= 2")
    if (message := parallel.option_error(cfg.backend, cfg.workers, cfg.ray_address)) is not None:
        p.error(message)
    variant_seeds(cfg, variant_flags(cfg.variants, p.error), p.error)
    check_out(PROG, cfg.out, allow_dirty)
    return cfg


def variant_flags(variants: list, fail) -> dict:
    """{name: [learning.train flags]} from NAME=FLAG,FLAG strings."""
    out = {}
    for v in variants:
        name, sep, flags = v.partition("=")
        if not sep or not name or "/" in name:
            fail(f"--variant {v!r}: expected NAME=FLAGS (e.g. sym1=--symbolic-weight=1)")
        if name in out:
            fail(f"--variant {name!r} given twice")
        out[name] = [f for f in flags.split(",") if f]
    return out


def variant_seeds(cfg: Config, flags: dict, fail) -> dict:
    """{name: seeds}: --seeds, or the --variant-seeds entry of that variant."""
    seeds = {name: list(cfg.seeds) for name in flags}
    for v in cfg.variant_seeds:
        name, sep, values = v.partition("=")
        if not sep or name not in flags:
            fail(f"--variant-seeds {v!r}: expected NAME=S,S with NAME one of the variants ({', '.join(flags)})")
        try:
            seeds[name] = [int(x) for x in values.split(",") if x]
        except ValueError:
            fail(f"--variant-seeds {v!r}: seeds must be integers")
        if not seeds[name]:
            fail(f"--variant-seeds {v!r}: no seeds")
    return seeds


def _raise(message: str):
    raise BenchError(message)


def one_run(cfg: Config, flags: list, seed: int, folder: Path) -> dict:
    """Train -> evaluate -> extract -> score (learning.sweep), each stage skipped when its
    output exists; the run's row is kept in FOLDER/done.json."""
    run, domain, bench = folder / "run", folder / "domain", folder / "bench"
    t0 = time.perf_counter()

    def extract_domain(_):
        from symbolic import extract

        if extract.main(["--run", str(run), "--data", cfg.data, "--out", str(domain), "--no-progress"]) != 0:
            raise BenchError(f"{domain}: extraction failed")
        return domain

    def score(_):
        from symbolic.evaluation import InputError
        from symbolic.scoring import ScoreConfig, score_domain

        try:
            sym = score_domain(ScoreConfig(str(run), str(domain), cfg.data, tuple(cfg.fresh_objects),
                                           fresh_dir=cfg.fresh_dir))
        except InputError as e:
            raise BenchError(f"{bench}: {e}") from None
        write_json(bench / "symbolic.json", sym)  # the scores, read back when the row is made again
        return sym

    def row() -> dict:
        # the evaluation is reused: this folder is the benchmark's own, evaluated on the run's data
        out = sweep.run_point(["--data", cfg.data, *COMMON_TRAIN, "--epochs", str(cfg.epochs)], seed, run,
                              threads=cfg.threads, extra=flags, reuse_evaluation=True,
                              then=[sweep.Stage("extract", extract_domain, domain / "operators.json", lambda p: p.parent),
                                    sweep.Stage("score", score, bench / "symbolic.json")])
        summary, ev, sym, metrics = out["train"], out["evaluate"], out["score"], out["curve"]
        return {"seed": seed, "flags": flags, "effect_cm": ev["effect"]["sum_cm"], "train_s": summary["wall_s"],
                "epochs": summary["epochs"], "transition_loss": metrics[-1].get("transition_loss"),
                "exact": {str(r["objects"]): r["exact"] for r in sym["exact_match"] if r.get("n")},
                "bits_exact": {str(r["objects"]): r["bits_exact"] for r in sym["exact_match"] if r.get("n")},
                "rel_exact": {str(r["objects"]): r["rel_exact"] for r in sym["exact_match"] if r.get("n")},
                "operators": sym["domain"].get("actions"), "grounding": sym["grounding"]["scores"]["best"],
                "stage_s": time.perf_counter() - t0}

    return sweep.once(folder / "done.json", row)


def _point(point) -> dict:
    """One (variant, seed) point, wherever it runs -> its row."""
    cfg, name, flags, seed, folder = point
    print(f"benchmarks.symbol_training: {name}, seed {seed}", file=sys.stderr)
    return one_run(cfg, flags, seed, folder)


def constant_symbols(best: dict) -> tuple:
    """(object bits, relation heads between distinct objects) that never change over the
    grounding states: what a collapsed symbol looks like (benchmarks.symbolic's grounding)."""
    const = lambda k: best[k]["reads_as"].startswith("constant")
    return (sum(const(k) for k in best if k.startswith("b")), sum(const(k) for k in best if k.endswith("(x,y)")))


def summarise(runs: dict) -> dict:
    table = {}
    for name, rs in runs.items():
        counts = sorted({n for r in rs for n in r["exact"]}, key=int)
        mean = lambda key, n: float(np.mean([r[key][n] for r in rs if n in r[key]]))
        table[name] = {"seeds": [r["seed"] for r in rs], "flags": rs[0]["flags"],
                       "effect_cm": float(np.mean([r["effect_cm"] for r in rs])),
                       "train_s": float(np.mean([r["train_s"] for r in rs])),
                       "operators": float(np.mean([r["operators"] for r in rs])),
                       "constant_bits": float(np.mean([constant_symbols(r["grounding"])[0] for r in rs])),
                       "constant_relations": float(np.mean([constant_symbols(r["grounding"])[1] for r in rs])),
                       "exact": {n: mean("exact", n) for n in counts},
                       "exact_per_seed": {n: [r["exact"].get(n) for r in rs] for n in counts},
                       "bits_exact": {n: mean("bits_exact", n) for n in counts},
                       "rel_exact": {n: mean("rel_exact", n) for n in counts}}
    return table


def markdown(cfg: Config, table: dict, env: dict, argv) -> str:
    counts = sorted({n for row in table.values() for n in row["exact"]}, key=int)
    pct = lambda v: f"{100 * v:.1f}%"
    all_seeds = sorted({s for row in table.values() for s in row["seeds"]})
    same = all(row["seeds"] == all_seeds for row in table.values())
    seed_text = ", ".join(map(str, all_seeds)) if same else "; ".join(
        f"{name}: {', '.join(map(str, row['seeds']))}" for name, row in table.items())
    lines = ["# Symbol training vs symbolic exact match", "",
             f"Command: `python -m benchmarks.symbol_training {' '.join(argv or [])}`  ",
             f"Machine: {machine_text(env)}; code {git_head('learning', 'symbolic', 'benchmarks')}.  ",
             f"Relational DeepSym, pair heads, state frame, {cfg.epochs} epochs on `{cfg.data}`, seeds "
             f"{seed_text} (mean over seeds); operators by symbolic.extract's defaults; exact "
             f"match of the whole symbolic state by benchmarks.symbolic (2-4 objects: test split; 5-6: fresh "
             f"scenes). Effect error: test split, cm, state frame. Constant bits / heads: object bits and "
             f"relation heads (between distinct objects) that take one value on every state benchmarks.symbolic "
             f"grounds, i.e. symbols that carry nothing; a constant symbol is trivially predicted.", "",
             "| variant | train flags | effect error (cm) | " + " | ".join(f"exact {n} obj" for n in counts)
             + " | constant bits / heads | operators | train s |",
             "|---|---|---|" + "---|" * len(counts) + "---|---|---|"]
    for name, row in table.items():
        lines.append(f"| {name} | `{' '.join(row['flags']) or '(paper loss)'}` | {row['effect_cm']:.2f} | "
                     + " | ".join(pct(row["exact"][n]) if n in row["exact"] else "-" for n in counts)
                     + f" | {row['constant_bits']:.3g} / {row['constant_relations']:.3g} | {row['operators']:.0f} | "
                     f"{row['train_s']:.0f} |")
    lines += ["", "Bits only / relations only exact match:", "",
              "| variant | " + " | ".join(f"{n} obj" for n in counts) + " |", "|---|" + "---|" * len(counts)]
    for name, row in table.items():
        lines.append(f"| {name} | " + " | ".join(
            f"{pct(row['bits_exact'][n])} / {pct(row['rel_exact'][n])}" if n in row["bits_exact"] else "-"
            for n in counts) + " |")
    if len(all_seeds) > 1:
        lines += ["", "Exact match per seed:", "", "| variant | objects | " + " | ".join(f"seed {s}" for s in all_seeds)
                  + " |", "|---|---|" + "---|" * len(all_seeds)]
        for name, row in table.items():
            for n in counts:
                by_seed = dict(zip(row["seeds"], row["exact_per_seed"][n]))
                lines.append(f"| {name} | {n} | " + " | ".join(pct(by_seed[s]) if by_seed.get(s) is not None else "-"
                                                            for s in all_seeds) + " |")
    return "\n".join(lines) + "\n"


def run(cfg: Config, argv=None) -> dict:
    if not os.path.isfile(os.path.join(cfg.data, "meta.json")):
        raise BenchError(f"{cfg.data}: not a transition data folder (no meta.json)")
    t0 = time.perf_counter()
    env = machine()
    raw = Path(cfg.out) / "raw" / cfg.name
    flags = variant_flags(cfg.variants, _raise)
    seeds = variant_seeds(cfg, flags, _raise)
    order = [(name, seed) for name in flags for seed in seeds[name]]
    points = {(name, seed): (cfg, name, flags[name], seed, raw / name / f"seed{seed}") for name, seed in order}
    rows = parallel.map_dict(_point, points, backend=cfg.backend, workers=cfg.workers, address=cfg.ray_address)
    runs = {}
    for name, seed in order:  # whichever finished first
        runs.setdefault(name, []).append(rows[name, seed])
    table = summarise(runs)
    result = {"benchmark": "symbol_training", "config": asdict(cfg), "machine": env,
              "git_head": git_head("learning", "symbolic", "benchmarks"), "table": table, "runs": runs,
              "seconds": time.perf_counter() - t0}
    write_results(PROG, cfg.out, cfg.name, result, markdown(cfg, table, env, argv))
    return result


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes): 0 done, 2 bad input (one line on stderr), 130 Ctrl-C."""
    return exit_code(PROG, _main, argv)


def _main(argv) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    cfg = parse(argv)
    try:
        r = run(cfg, argv)
    except (BenchError, sweep.SweepError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except parallel.ParallelError as e:
        print(f"error: {e}", file=sys.stderr)
        return e.code
    for name, row in r["table"].items():
        print(f"{name}: effect {row['effect_cm']:.2f} cm, exact "
              + " / ".join(f"{100 * v:.1f}%" for v in row["exact"].values()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
