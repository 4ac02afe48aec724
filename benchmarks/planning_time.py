"""Planning time as scenes grow: symbolic planning only, 4 to 16 objects.

    python -m benchmarks.planning_time [--run R --domain D] [--objects 4 6 8 10 12 14 16] [--scenes 5] [--repeats 1]

For each object count, `--scenes` random flat scenes (seeds 70_000 + 100 N + i, random block
types; 11+ blocks are laid out in perception.world.WIDE_WORKSPACE) and one goal tower of the
first six objects (o0 at the bottom), as in the issue that asked for it. The goal scene is
built and settled in the simulator and encoded with the model, the start scene too; then the
learned domain (default: the embedded one, with planning.solve's default `--actions`) is
planned with Fast Downward (planning.planner.SEARCH, or COST_SEARCH with action costs) through
unified-planning: nothing is executed.
Reported per count: median and p95 of the whole planning call (problem building, PDDL
writing, Fast Downward's translator and search) and of the problem building alone, the plan
length and the share solved. Wall-clock times depend on the load, and one call varies by half
from run to run on a shared 2-core machine: `--repeats R` plans every scene R times (all the
counts, then again), and the medians are over every call. The machine line gives the load.
Writes benchmarks/results/planning_time.json and .md.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import sys
import time

import numpy as np

from benchmarks.common import (add_allow_dirty, add_learned_pair, check_out, flat_tower_problem, load_learned, machine_text,
                               result_meta, write_results)
from common.cli import Parser, exit_code
from planning.suite import median_p95

PROG = "benchmarks.planning_time"

RESULTS = pathlib.Path(__file__).resolve().parent / "results"


def measure(n: int, index: int, learned, planner: str, timeout: float, worlds, actions: str, repeat: int = 0) -> dict:
    from planning.execute import plan_preferred

    adapter, features, seed = flat_tower_problem(n, index, learned, worlds, actions)
    t0 = time.perf_counter()
    adapter.problem(features)
    build_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    _, result, _, _ = plan_preferred(adapter, features, planner, timeout)
    total_s = time.perf_counter() - t0
    return {"objects": n, "index": index, "repeat": repeat, "seed": seed, "status": result.status,
            "plan_length": len(result.actions),
            "planning_s": total_s, "problem_build_s": build_s}


def summarise(rows) -> dict:
    out = {}
    for n in sorted({r["objects"] for r in rows}):
        sel = [r for r in rows if r["objects"] == n]
        median, p95 = median_p95(r["planning_s"] for r in sel)
        solved = [r for r in sel if r["status"] == "solved"]
        out[str(n)] = {"objects": n, "scenes": len({r["index"] for r in sel}), "calls": len(sel),
                       "solved": len(solved) / len(sel),
                       "planning_s_median": median, "planning_s_p95": p95,
                       "build_s_median": median_p95(r["problem_build_s"] for r in sel)[0],
                       "plan_length_median": float(np.median([r["plan_length"] for r in solved])) if solved else None}
    return out


def markdown(summary: dict, meta: dict) -> str:
    lines = ["# Planning time of the learned domain, 4-16 objects (symbolic only)", "",
             f"Command: `{meta['command']}`  ",
             f"Machine: {machine_text(meta['machine'])}; code {meta['git_head']}; planner {meta['planner']}; "
             f"model {meta['run'] or 'default_model'}, domain {meta['domain'] or 'default_model/domain'}, "
             f"--actions {meta.get('actions', 'centred-first')}.", "",
             "One goal tower of six blocks on a random flat scene; the whole planning call (problem, "
             "PDDL, Fast Downward translate + search), and the problem building alone.", "",
             "| objects | scenes | calls | solved | planning s median | p95 | problem building s median | plan length median |",
             "|---|---|---|---|---|---|---|---|"]
    for r in summary.values():
        pl = "-" if r["plan_length_median"] is None else f"{r['plan_length_median']:.0f}"
        lines.append(f"| {r['objects']} | {r['scenes']} | {r['calls']} | {r['solved']:.0%} | "
                     f"{r['planning_s_median']:.2f} | "
                     f"{r['planning_s_p95']:.2f} | {r['build_s_median']:.3f} | {pl} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes): 0 done, 2 bad input (one line on stderr), 130 Ctrl-C."""
    return exit_code(PROG, _main, argv)


def _main(argv) -> int:
    from planning.learned import ACTION_SETS, DEFAULT_ACTIONS

    p = Parser(prog=PROG, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_learned_pair(p)
    p.add_argument("--objects", type=int, nargs="+", default=[4, 6, 8, 10, 12, 14, 16])
    p.add_argument("--scenes", type=int, default=5)
    p.add_argument("--repeats", type=int, default=1, help="planning calls per scene (the medians are over all)")
    p.add_argument("--planner", default="fast-downward", choices=("fast-downward", "pyperplan"))
    p.add_argument("--timeout", type=float, default=120.0)
    p.add_argument("--actions", default=DEFAULT_ACTIONS, choices=ACTION_SETS,
                   help="learned operators the planner may use (planning.learned)")
    p.add_argument("--out", default=str(RESULTS))
    add_allow_dirty(p)
    args = p.parse_args(argv)
    if args.scenes < 1 or args.repeats < 1 or any(not 2 <= n <= 20 for n in args.objects) or not args.timeout > 0:
        print("error: --scenes and --repeats must be positive, --objects in 2..20, --timeout > 0", file=sys.stderr)
        return 2
    from perception.world import TabletopWorld

    learned = load_learned(args.run, args.domain)
    if learned is None:
        return 2
    check_out(PROG, args.out, args.allow_dirty)
    rows = []
    with TabletopWorld() as goal_world, TabletopWorld() as world:
        for repeat in range(args.repeats):  # every count, then again: load drifts over them all
            for n in args.objects:
                for i in range(args.scenes):
                    rows.append(measure(n, i, learned, args.planner, args.timeout, (goal_world, world), args.actions,
                                        repeat))
                    print(json.dumps(rows[-1]), flush=True)
    summary = summarise(rows)
    meta = result_meta(PROG, argv, planner=args.planner, run=args.run, domain=args.domain, actions=args.actions)
    write_results(PROG, args.out, "planning_time", {"meta": meta, "summary": summary, "rows": rows},
                  markdown(summary, meta))
    print(markdown(summary, meta))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
