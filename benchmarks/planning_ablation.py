"""What each planning choice buys: the learned domain with one choice switched back at a time.

    python -m benchmarks.planning_ablation --run runs/main_pair --domain domains/main_pair_small \
        [--problems 20] [--objects 2 3 4 5 6]

Runs the suite of `benchmarks.planning` (planning.suite: the same seeded problems, indices
0..problems-1) once per variant, each in benchmarks/results/ablation/<variant>/ (resumable,
and written as that benchmark writes it: the planning.json/.md that `benchmarks.planning`
with the variant's flags and --out there would write), and writes
benchmarks/results/planning_ablation.json and .md: physical success per object count.
Variants:
    default          --actions reliable-first --goal-mode adjacent --monitor plan
    no_floor         --actions centred-first-cost: costs, without the reliable operators first
    centred_first    --actions centred-first: the hand-set preference without action costs
    actions_all      plan with every learned operator (offsets included) from the start
    goal_relations   goal literals over every pair of a tower, not only adjacent blocks
    monitor_state    replan on any mismatch between predicted and observed symbols
    costs_only       --actions cost: every operator, each costing its measured reliability, in
                     one set: no hand-set order of the operators (no centred set first)
Finished rows of benchmarks/results/raw/planning.jsonl (the main benchmark, same problems)
and of the default variant's folder are reused where their key is the variant's (a row counts
only for the run, domain and choices it was made with: planning.suite keys rows by them): the
reference rows for every variant but monitor_state (which changes the reference run too), and
the main benchmark's learned rows for the default. --workers runs that many problems at once
(rows do not depend on it: every problem has fresh simulators).
"""
from __future__ import annotations

import argparse
import json
import math
from dataclasses import dataclass, field, replace
from pathlib import Path

from benchmarks.common import add_allow_dirty, check_out, load_learned, machine_text, result_meta, write_results
from common.cli import Parser, exit_code, require_dir
from planning import suite
from planning.learned import content_tag

PROG = "benchmarks.planning_ablation"

RESULTS = Path(__file__).resolve().parent / "results"
VARIANTS = {  # variant -> the planning.suite.SuiteConfig fields it switches
    "default": {},
    "no_floor": {"actions": "centred-first-cost"},
    "centred_first": {"actions": "centred-first"},
    "actions_all": {"actions": "all"},
    "goal_relations": {"goal_mode": "relations"},
    "monitor_state": {"monitor": "state"},
    "costs_only": {"actions": "cost"},
}
LABELS = {
    "default": "default (reliable-first, adjacent goal, next monitor)",
    "no_floor": "centred-first-cost, no reliability floor",
    "centred_first": "centred-first, no action costs",
    "actions_all": "all operators from the start",
    "goal_relations": "goal over every pair of a tower",
    "monitor_state": "replan on any symbol mismatch",
    "costs_only": "every operator with reliability costs, no centred set first",
}


@dataclass
class Config:
    run: str = ""                      # trained model folder
    domain: str = ""                   # its extracted domain folder
    problems: int = 20                 # problems per object count (the first of benchmarks.planning)
    objects: list = field(default_factory=lambda: [2, 3, 4, 5, 6])
    variants: list = field(default_factory=lambda: list(VARIANTS))
    timeout: float = 10.0              # seconds per planner call
    workers: int = 1                   # problems run at once (planning.suite.run_suite)
    results: str = str(RESULTS)        # results folder (variants in RESULTS/ablation/<variant>/)


def _seed_rows(out: Path, s: suite.SuiteConfig, sources) -> None:
    """Start the variant's rows (`out`/raw/planning.jsonl, unless it exists) with the finished
    rows of `sources` (JSON-lines files of the same problems and code path) that the suite `s`
    would make itself: the same domain, object count and index, and the same row id."""
    raw = out / "raw" / "planning.jsonl"
    if raw.exists():
        return
    ids = dict(zip(("learned", "reference"), s.row_ids(True)))
    wanted = {(d, n, i, ids[d]) for d in ids for n in s.objects for i in range(s.first, s.first + s.problems)}
    rows = {}
    for source in sources:
        if source.exists():
            for line in source.read_text().splitlines():
                if line.strip() and suite.row_key(row := json.loads(line)) in wanted:
                    rows.setdefault(suite.row_key(row), line)
    if rows:
        raw.parent.mkdir(parents=True, exist_ok=True)
        raw.write_text("".join(line + "\n" for line in rows.values()))


def variant_suite(cfg: Config, name: str) -> tuple[suite.SuiteConfig, list]:
    """-> (the variant's suite, the benchmarks.planning flags that run the same suite in its folder)."""
    switched = VARIANTS[name]
    s = suite.SuiteConfig(objects=list(cfg.objects), problems=cfg.problems, timeout=cfg.timeout, run=cfg.run,
                          domain=cfg.domain, **switched)
    flags = ["--run", cfg.run, "--domain", cfg.domain, "--problems", str(cfg.problems),
             "--objects", *map(str, cfg.objects), "--timeout", str(cfg.timeout),
             "--out", str(Path(cfg.results) / "ablation" / name)]
    for key, value in switched.items():
        flags += [f"--{key.replace('_', '-')}", value]
    return s, flags


def parse(argv) -> Config:
    """Bad input raises common.cli.Exit / UsageError (one line, exit 2)."""
    d = Config()
    p = Parser(prog=PROG, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--run", required=True)
    p.add_argument("--domain", required=True)
    p.add_argument("--problems", type=int, default=d.problems)
    p.add_argument("--objects", type=int, nargs="+", default=d.objects)
    p.add_argument("--variants", nargs="+", choices=list(VARIANTS), default=d.variants)
    p.add_argument("--timeout", type=float, default=d.timeout)
    p.add_argument("--workers", type=int, default=d.workers, help="problems run at once")
    p.add_argument("--results", default=d.results)
    add_allow_dirty(p)
    a = vars(p.parse_args(argv))
    allow_dirty = a.pop("allow_dirty")
    cfg = Config(**a)
    from perception.world import MAX_OBJECTS

    if not 1 <= cfg.problems <= 1000:  # checked here, before any variant writes its rows
        p.error(f"--problems must be in 1..1000, got {cfg.problems}")
    if any(not 2 <= n <= MAX_OBJECTS for n in cfg.objects):
        p.error(f"--objects must be in 2..{MAX_OBJECTS}, got {' '.join(map(str, cfg.objects))}")
    if cfg.workers < 1:
        p.error(f"--workers must be at least 1, got {cfg.workers}")
    if not (math.isfinite(cfg.timeout) and cfg.timeout > 0):
        p.error(f"--timeout must be a finite number of seconds > 0, got {cfg.timeout}")
    require_dir(cfg.run, "--run", "run folder")
    require_dir(cfg.domain, "--domain", "domain folder")
    check_out(PROG, cfg.results, allow_dirty)
    for name in cfg.variants:  # each variant's envelope records a dirty tree as RESULTS' does
        check_out(PROG, Path(cfg.results) / "ablation" / name, allow_dirty)
    return cfg


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes): 0 done, 2 bad input (one line on stderr), 130 Ctrl-C."""
    return exit_code(PROG, _main, argv)


def _main(argv) -> int:
    cfg = parse(argv)
    learned = load_learned(cfg.run, cfg.domain)  # once for every variant
    if learned is None:
        return 2
    results = Path(cfg.results)
    table = {}
    sources = [RESULTS / "raw" / "planning.jsonl", results / "ablation" / "default" / "raw" / "planning.jsonl"]
    for name in sorted(cfg.variants, key=lambda v: v != "default"):  # the default first: the others reuse its reference rows
        out = results / "ablation" / name
        s, flags = variant_suite(cfg, name)
        s = replace(s, content=content_tag(learned))  # the row ids run_suite uses
        _seed_rows(out, s, sources)
        summary = suite.summarise(suite.run_suite(s, out / "raw" / "planning.jsonl", learned, workers=cfg.workers))
        # the variant's folder as benchmarks.planning writes it, with the command that remakes it
        meta = result_meta("benchmarks.planning", flags, **s.meta())
        write_results(PROG, out, "planning", {"meta": meta, "summary": summary},
                      suite.markdown(summary, meta, machine_text(meta["machine"])))
        table[name] = summary
    meta = result_meta(PROG, argv)
    lines = ["# Planning ablation: the learned domain with one choice switched back", "",
             f"Command: `{meta['command']}`  ", f"Machine: {machine_text(meta['machine'])}; code {meta['git_head']}.  ",
             f"{cfg.problems} problems per object count (the first {cfg.problems} of benchmarks.planning); "
             "physical success, learned domain (reference domain in the last row).", "",
             "| variant | " + " | ".join(f"{n} objects" for n in cfg.objects) + " |",
             "|---|" + "---|" * len(cfg.objects)]
    for name, summary in table.items():
        cells = [f"{summary[f'learned/{n}']['success_rate']:.0%}" for n in cfg.objects]
        lines.append(f"| {LABELS[name]} | " + " | ".join(cells) + " |")
    ref = next(iter(table.values()))
    lines.append("| reference domain (true predicates) | " + " | ".join(
        f"{ref[f'reference/{n}']['success_rate']:.0%}" for n in cfg.objects) + " |")
    lines += ["", "Replans per problem and median planning time (s) of the learned domain:", "",
              "| variant | " + " | ".join(f"{n} objects" for n in cfg.objects) + " |",
              "|---|" + "---|" * len(cfg.objects)]
    for name, summary in table.items():
        cells = [f"{summary[f'learned/{n}']['mean_replans']:.2f}, {summary[f'learned/{n}']['planning_s_median']:.2f} s"
                 for n in cfg.objects]
        lines.append(f"| {LABELS[name]} | " + " | ".join(cells) + " |")
    write_results(PROG, results, "planning_ablation", {"meta": meta, "table": table}, "\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
