"""What each planning choice buys: the learned domain with one choice switched back at a time.

    python -m benchmarks.planning_ablation --run runs/main_pair --domain domains/main_pair_small \
        [--problems 20] [--objects 2 3 4 5 6]

Runs `benchmarks.planning` (the same seeded problems, indices 0..problems-1) once per
variant, each in benchmarks/results/ablation/<variant>/ (resumable, like the benchmark), and
writes benchmarks/results/planning_ablation.json and .md: physical success per object count.
Variants:
    default          --actions centred-first --goal-mode adjacent --monitor plan
    actions_all      plan with every learned operator (offsets included) from the start
    goal_relations   goal literals over every pair of a tower, not only adjacent blocks
    monitor_state    replan on any mismatch between predicted and observed symbols
Finished rows of benchmarks/results/raw/planning.jsonl (the main benchmark, same problems)
are reused: its reference rows for every variant but monitor_state (which changes the
reference run too), and its learned rows for the default (a row only counts for the run and
domain it was made with: benchmarks.planning keys rows by them).
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from benchmarks import planning as bench
from benchmarks.common import add_allow_dirty, check_out, machine_text, result_meta, write_results
from common.cli import Parser, exit_code, require_dir

PROG = "benchmarks.planning_ablation"

RESULTS = Path(__file__).resolve().parent / "results"
VARIANTS = {
    "default": [],
    "actions_all": ["--actions", "all"],
    "goal_relations": ["--goal-mode", "relations"],
    "monitor_state": ["--monitor", "state"],
}
LABELS = {
    "default": "default (centred-first, adjacent goal, plan monitor)",
    "actions_all": "all operators from the start",
    "goal_relations": "goal over every pair of a tower",
    "monitor_state": "replan on any symbol mismatch",
}


def _seed_rows(out: Path, problems: int, learned_too: bool) -> None:
    """Copy finished rows of the main benchmark (same problems, same code path): its
    reference rows, and with `learned_too` its learned ones (the default variant)."""
    main_raw, raw = RESULTS / "raw" / "planning.jsonl", out / "raw" / "planning.jsonl"
    if raw.exists() or not main_raw.exists():
        return
    raw.parent.mkdir(parents=True, exist_ok=True)
    rows = [l for l in main_raw.read_text().splitlines()
            if l.strip() and (r := json.loads(l))["index"] < problems
            and ((r["domain"] == "reference" and r.get("model", "") == "") or (learned_too and r["domain"] == "learned"))]
    raw.write_text("".join(r + "\n" for r in rows))


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes): 0 done, 2 bad input (one line on stderr), 130 Ctrl-C."""
    return exit_code(PROG, _main, argv)


def _main(argv) -> int:
    p = Parser(prog=PROG, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--run", required=True)
    p.add_argument("--domain", required=True)
    p.add_argument("--problems", type=int, default=20)
    p.add_argument("--objects", type=int, nargs="+", default=[2, 3, 4, 5, 6])
    p.add_argument("--variants", nargs="+", choices=list(VARIANTS), default=list(VARIANTS))
    p.add_argument("--timeout", type=float, default=10.0)
    p.add_argument("--results", default=str(RESULTS))
    add_allow_dirty(p)
    a = p.parse_args(argv)
    from perception.world import MAX_OBJECTS

    if not 1 <= a.problems <= 1000:  # checked here, before any variant writes its rows
        p.error(f"--problems must be in 1..1000, got {a.problems}")
    if any(not 2 <= n <= MAX_OBJECTS for n in a.objects):
        p.error(f"--objects must be in 2..{MAX_OBJECTS}, got {' '.join(map(str, a.objects))}")
    if not (math.isfinite(a.timeout) and a.timeout > 0):
        p.error(f"--timeout must be a finite number of seconds > 0, got {a.timeout}")
    require_dir(a.run, "--run", "run folder")
    require_dir(a.domain, "--domain", "domain folder")
    check_out(PROG, a.results, a.allow_dirty)
    results = Path(a.results)
    table = {}
    for name in a.variants:
        out = results / "ablation" / name
        if name != "monitor_state":
            _seed_rows(out, a.problems, learned_too=name == "default")
        code = bench.main(["--run", a.run, "--domain", a.domain, "--problems", str(a.problems),
                           "--objects", *map(str, a.objects), "--timeout", str(a.timeout),
                           "--out", str(out), *VARIANTS[name], "--allow-dirty"])  # checked for --results at start
        if code != 0:
            print(f"error: variant {name}: benchmarks.planning exited {code}", file=sys.stderr)
            return code
        table[name] = json.loads((out / "planning.json").read_text())["summary"]
    meta = result_meta(PROG, argv)
    lines = ["# Planning ablation: the learned domain with one choice switched back", "",
             f"Command: `{meta['command']}`  ", f"Machine: {machine_text(meta['machine'])}; code {meta['git_head']}.  ",
             f"{a.problems} problems per object count (the first {a.problems} of benchmarks.planning); "
             "physical success, learned domain (reference domain in the last row).", "",
             "| variant | " + " | ".join(f"{n} objects" for n in a.objects) + " |",
             "|---|" + "---|" * len(a.objects)]
    for name, summary in table.items():
        cells = [f"{summary[f'learned/{n}']['success_rate']:.0%}" for n in a.objects]
        lines.append(f"| {LABELS[name]} | " + " | ".join(cells) + " |")
    ref = next(iter(table.values()))
    lines.append("| reference domain (true predicates) | " + " | ".join(
        f"{ref[f'reference/{n}']['success_rate']:.0%}" for n in a.objects) + " |")
    lines += ["", "Replans per problem and median planning time (s) of the learned domain:", "",
              "| variant | " + " | ".join(f"{n} objects" for n in a.objects) + " |",
              "|---|" + "---|" * len(a.objects)]
    for name, summary in table.items():
        cells = [f"{summary[f'learned/{n}']['mean_replans']:.2f}, {summary[f'learned/{n}']['planning_s_median']:.2f} s"
                 for n in a.objects]
        lines.append(f"| {LABELS[name]} | " + " | ".join(cells) + " |")
    write_results(PROG, results, "planning_ablation", {"meta": meta, "table": table}, "\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
