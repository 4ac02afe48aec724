"""Planning benchmark: stacking problems solved and executed, learned vs reference domain.

    python -m benchmarks.planning --run runs/rel --domain domains/rel [--problems 100] [--objects 2 3 4 5 6]
    python -m benchmarks.planning --reference-only --problems 20 [--fidelity full]

For each object count, `--problems` problems: a random scene (seeded) and a goal of one
tower of random height (2..N objects, random order), or for N >= 4 in every other problem
two towers. Each problem is planned (Fast Downward, planning.planner.SEARCH) and executed in the
simulator with monitoring and replanning, in the learned domain and in the reference
domain over true predicates. Reported per object count and domain: physical success rate,
plan-found rate, plan length vs the minimum number of moves, replans, planning time
(median, p95 of the first planning round: the preferred operators and, when they
find no plan, the fallback). Problem seeds start at 10_000 (10_000 + 1000 n + index, index
0..99 unless --first moves them), away from the
collection seeds. The learned domain is used as `planning.solve` uses it: --goal-mode
(adjacent), --actions (centred-first), --monitor (plan); benchmarks.planning_ablation
switches them one at a time. --fidelity is the execution world's (perception.world: fast, or
full with the motor-controlled UR10; the goal scenes are settled in a fast world either way).
Writes benchmarks/results/planning.json and planning.md; finished problems are kept in
benchmarks/results/raw/planning.jsonl, so a rerun resumes (a row counts only for the
fidelity it was made in).
"""

from __future__ import annotations

import argparse
import json
import math
import pathlib
import sys
import numpy as np

from benchmarks.common import (add_allow_dirty, check_out, load_learned, machine_text, median_p95, result_meta,
                               write_results)
from common.cli import Parser, exit_code

PROG = "benchmarks.planning"

RESULTS = pathlib.Path(__file__).resolve().parent / "results"
SEED_BASE = 10_000


def make_problem(n_objects: int, index: int):
    from planning import goals
    from planning.episode import random_towers

    seed = SEED_BASE + 1000 * n_objects + index
    scene = goals.random_scene(n_objects, seed)
    towers = random_towers(n_objects, np.random.default_rng(seed), two_towers=index % 2 == 1)
    return seed, scene, towers


def run_one(worlds, domain: str, n_objects: int, index: int, learned, planner: str, timeout: float,
            goal_mode: str = "adjacent", actions: str = "centred-first", monitor: str = "plan") -> dict:
    """One problem, run as `planning.solve --execute` runs it (planning.episode)."""
    from planning import goals
    from planning.episode import run_problem

    seed, scene, towers = make_problem(n_objects, index)
    row = run_problem(worlds, domain, scene, goals.Goal(towers=towers), seed, learned, planner, timeout,
                      goal_mode, actions, monitor)
    row.update(index=index, towers=[list(t) for t in towers])
    return row


def summarise(rows: list[dict]) -> dict:
    out = {}
    for domain in sorted({r["domain"] for r in rows}):
        for n in sorted({r["objects"] for r in rows}):
            sel = [r for r in rows if r["domain"] == domain and r["objects"] == n]
            if not sel:
                continue
            times = [r["first_planning_s"] for r in sel if r["first_planning_s"] is not None]
            found = [r for r in sel if r["plan_found"]]
            out[f"{domain}/{n}"] = {
                "domain": domain, "objects": n, "problems": len(sel),
                "success_rate": float(np.mean([r["success"] for r in sel])),
                "symbolic_success_rate": float(np.mean([r["symbolic_success"] for r in sel])),
                "plan_found_rate": len(found) / len(sel),
                "plan_length_over_min": float(np.mean([r["plan_length"] / max(r["min_moves"], 1) for r in found])) if found else None,
                "mean_replans": float(np.mean([r["replans"] for r in sel])),
                **dict(zip(("planning_s_median", "planning_s_p95"), median_p95(times))),
            }
    return out


def markdown(summary: dict, meta: dict) -> str:
    lines = [
        "# Planning: stacking goals planned and executed in the simulator",
        "",
        f"Command: `{meta['command']}`  ",
        f"Machine: {machine_text(meta['machine'])}; code {meta['git_head']}; planner {meta['planner']}; "
        f"learned domain with --goal-mode {meta.get('goal_mode')} --actions {meta.get('actions')} "
        f"--monitor {meta.get('monitor')}; executed in the {meta.get('fidelity', 'fast')} fidelity.",
        "",
        "| domain | objects | problems | success (physical) | symbolic success | plan found | plan length / min moves | replans | planning s median | p95 |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    fmt = lambda v, f="{:.2f}": "-" if v is None else f.format(v)  # noqa: E731
    for row in summary.values():
        lines.append(
            f"| {row['domain']} | {row['objects']} | {row['problems']} | {fmt(row['success_rate'], '{:.0%}')} | "
            f"{fmt(row['symbolic_success_rate'], '{:.0%}')} | {fmt(row['plan_found_rate'], '{:.0%}')} | "
            f"{fmt(row['plan_length_over_min'])} | {fmt(row['mean_replans'])} | {fmt(row['planning_s_median'])} | "
            f"{fmt(row['planning_s_p95'])} |"
        )
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes): 0 done, 2 bad input (one line on stderr), 130 Ctrl-C."""
    return exit_code(PROG, _main, argv)


def _main(argv) -> int:
    from perception.world import FIDELITIES
    from planning.execute import MONITORS
    from planning.learned import ACTION_SETS, GOAL_MODES

    p = Parser(prog=PROG, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--run", help="trained model folder (model.pt)")
    p.add_argument("--domain", help="extracted domain folder (operators.json)")
    p.add_argument("--reference-only", action="store_true", help="only the reference domain")
    p.add_argument("--objects", type=int, nargs="+", default=[2, 3, 4, 5, 6])
    p.add_argument("--problems", type=int, default=100, help="problems per object count")
    p.add_argument("--first", type=int, default=0,
                   help="index of the first problem: problems FIRST..FIRST+N-1 per object count (the "
                        "benchmark's are 0..99; e.g. 100.. is a disjoint set to choose a model on)")
    p.add_argument("--planner", default="fast-downward", choices=("fast-downward", "pyperplan"))
    p.add_argument("--timeout", type=float, default=30.0)
    p.add_argument("--goal-mode", default="adjacent", choices=GOAL_MODES,
                   help="which goal-scene literals form the learned goal (planning.learned)")
    p.add_argument("--monitor", default="plan", choices=MONITORS,
                   help="when to replan (planning.execute)")
    p.add_argument("--actions", default="centred-first", choices=ACTION_SETS,
                   help="learned operators the planner may use (planning.learned.centred_only)")
    p.add_argument("--fidelity", default="fast", choices=FIDELITIES,
                   help="execution world: fast (kinematic arm) or full (motor-controlled UR10)")
    p.add_argument("--out", default=str(RESULTS), help="results folder")
    add_allow_dirty(p)
    args = p.parse_args(argv)
    from perception.world import MAX_OBJECTS

    if args.problems <= 0 or any(n < 2 or n > MAX_OBJECTS for n in args.objects):
        print(f"error: --problems must be positive and --objects in 2..{MAX_OBJECTS}", file=sys.stderr)
        return 2
    if not (math.isfinite(args.timeout) and args.timeout > 0):
        print(f"error: --timeout must be a finite number of seconds > 0, got {args.timeout}", file=sys.stderr)
        return 2
    if not 0 <= args.first <= 1000 - args.problems:  # seeds 10000 + 1000 n + index stay apart per count
        print(f"error: --first must be in 0..{1000 - args.problems} (problems FIRST..FIRST+N-1 < 1000)", file=sys.stderr)
        return 2
    learned = None
    domains = ["reference"]
    if not args.reference_only:
        if not args.run or not args.domain:
            print("error: give --run and --domain, or --reference-only", file=sys.stderr)
            return 2
        learned = load_learned(args.run, args.domain)
        if learned is None:
            return 2
        domains = ["learned", "reference"]
    check_out(PROG, args.out, args.allow_dirty)

    out = pathlib.Path(args.out)
    raw = out / "raw" / "planning.jsonl"
    raw.parent.mkdir(parents=True, exist_ok=True)
    key = lambda r: (r["domain"], r["objects"], r["index"], r.get("model", ""))  # noqa: E731
    # a row counts only for the experiment it was made in: model, domain, and the choices
    # (the defaults add nothing, so the rows made before an option existed keep their keys)
    ref_id = "|".join(filter(None, ("" if args.monitor == "plan" else f"monitor={args.monitor}",
                                    "" if args.fidelity == "fast" else f"fidelity={args.fidelity}")))
    model_id = "|".join(filter(None, (args.run, args.domain, args.goal_mode, args.actions, ref_id))) if learned else ""
    done = {}
    if raw.exists():
        for line in raw.read_text().splitlines():
            row = json.loads(line)
            done[key(row)] = row
    from tqdm import tqdm

    todo = [(d, n, i) for n in args.objects for i in range(args.first, args.first + args.problems) for d in domains]
    from perception.world import TabletopWorld, WorldConfig

    with raw.open("a") as log, TabletopWorld() as goal_world, TabletopWorld(WorldConfig(fidelity=args.fidelity)) as world:
        for d, n, i in tqdm(todo, desc="problems"):
            k = (d, n, i, model_id if d == "learned" else ref_id)
            if k in done:
                continue
            row = run_one((goal_world, world), d, n, i, learned, args.planner, args.timeout, args.goal_mode,
                         args.actions, args.monitor)
            row["model"] = k[3]
            row["fidelity"] = args.fidelity
            log.write(json.dumps(row) + "\n")
            log.flush()
            done[k] = row
    rows = [done[(d, n, i, model_id if d == "learned" else ref_id)] for d, n, i in todo]
    summary = summarise(rows)
    meta = result_meta(
        PROG, argv, planner=args.planner, run=args.run, domain=args.domain, goal_mode=args.goal_mode,
        actions=args.actions, monitor=args.monitor, fidelity=args.fidelity,
        problem_indices=[args.first, args.first + args.problems - 1])
    write_results(PROG, out, "planning", {"meta": meta, "summary": summary}, markdown(summary, meta))
    print(markdown(summary, meta))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
