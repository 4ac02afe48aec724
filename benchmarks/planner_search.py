"""Fast Downward's search configurations on the learned domain: plan length and planning time.

    python -m benchmarks.planner_search [--run R --domain D] [--objects 5 7 9] [--problems 6]
        [--families stacked-towers stacked-piles] [--searches lazy-w3 lazy-w1 eager-w1 staged]

For each family and object count, `--problems` stacked starts (perception.world.sample_piles,
through planning.goals.random_scene) with a goal of one or two random towers
(planning.episode.random_towers) or of another random pile configuration
(planning.episode.piles_goal_scene); seeds 140_000 + 10_000 * family + 1000 * N + index,
disjoint from the collection's, from benchmarks.rearrangement's (test problems 50_000-130_999)
and from benchmarks.planning_time's. The start and the goal are encoded with the model and the
first plan from the start is found with each search configuration (SEARCHES), through the
same fallback over action sets as planning.solve (planning.execute.plan_preferred): nothing is
executed. Reported per family, count and search: the share solved, the median plan length,
the median ratio of its plan length to the first configuration's on the problems both solved,
and the median planning time (the whole call: translator and search). Wall-clock times depend
on the load: the machine line gives it. Writes benchmarks/results/<name>.json and .md.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import sys
import time

import numpy as np

from benchmarks.common import (add_allow_dirty, add_learned_pair, check_out, load_learned, machine_text, result_meta,
                               write_results)
from common.cli import Parser, exit_code
from planning.suite import median_p95

PROG = "benchmarks.planner_search"
RESULTS = pathlib.Path(__file__).resolve().parent / "results"
SEED_BASE = 140_000
FAMILIES = ("stacked-towers", "stacked-piles")
# name -> Fast Downward search configuration (all on the cost-sensitive FF heuristic, with
# preferred operators), each for the whole time limit of every action set; lazy-w1 is
# planning.planner.COST_SEARCH, lazy-w3 GREEDIER_COST_SEARCH. "staged" (None): what
# planning.solve does, planning.planner.search_stages (lazy-w1 for half the limit over every
# action set, then lazy-w3 for the other half)
SEARCHES = {
    "lazy-w3": "let(hff,ff(),lazy_wastar([hff],preferred=[hff],w=3))",
    "lazy-w1": "let(hff,ff(),lazy_wastar([hff],preferred=[hff],w=1))",
    "eager-w1": "let(hff,ff(),eager_wastar([hff],preferred=[hff],w=1))",
    "staged": None,
}
STAGED_TEXT = "lazy-w1 for half the time limit over every action set, then lazy-w3 (planning.planner.search_stages, the default)"


def problem(family: str, n: int, index: int, goal_world):
    """-> (seed, start Scene, Goal, goal features) of one problem; deterministic."""
    from planning import goals
    from planning.episode import goal_features, piles_goal_scene, random_towers

    seed = SEED_BASE + 10_000 * FAMILIES.index(family) + 1000 * n + index
    start = goals.random_scene(n, seed, start="stacked")
    for attempt in range(20):  # goal towers that cannot stand when built are drawn again
        rng = np.random.default_rng(seed if attempt == 0 else [seed, attempt])
        if family == "stacked-towers":
            goal = goals.Goal(towers=random_towers(n, rng, two_towers=index % 2 == 1))
        else:
            goal = goals.Goal(scene=piles_goal_scene(goal_world, start, seed + 500 + attempt))
        try:
            return seed, start, goal, goal_features(goal_world, start, goal, seed)
        except goals.GoalError:
            if attempt == 19:
                raise


def measure(family: str, n: int, index: int, learned, searches, timeout: float, worlds) -> list[dict]:
    from planning.execute import plan_preferred
    from planning.learned import LearnedAdapter

    goal_world, world = worlds
    seed, start, goal, target = problem(family, n, index, goal_world)
    world.place(start.types, start.positions, start.orientations)
    world.settle()
    features = world.observe()
    adapter = LearnedAdapter(learned[0], learned[1], target, goal)
    rows = []
    for name in searches:
        t0 = time.perf_counter()
        _, result, _, fallback = plan_preferred(adapter, features, "fast-downward", timeout, search=SEARCHES[name])
        rows.append({"family": family, "objects": n, "index": index, "seed": seed, "search": name,
                     "status": result.status, "action_set": fallback,
                     "plan_length": len(result.actions) if result.status == "solved" else None,
                     "planning_s": time.perf_counter() - t0})
    return rows


def summarise(rows, searches) -> list[dict]:
    out = []
    for family in FAMILIES:
        for n in sorted({r["objects"] for r in rows if r["family"] == family}):
            cell = [r for r in rows if r["family"] == family and r["objects"] == n]
            first = {r["index"]: r["plan_length"] for r in cell if r["search"] == searches[0]}
            for name in searches:
                sel = [r for r in cell if r["search"] == name]
                solved = [r for r in sel if r["plan_length"] is not None]
                ratios = [r["plan_length"] / first[r["index"]] for r in solved if first.get(r["index"])]
                out.append({"family": family, "objects": n, "search": name, "problems": len(sel),
                            "solved": len(solved) / len(sel),
                            "plan_length_median": float(np.median([r["plan_length"] for r in solved])) if solved else None,
                            "length_ratio_median": float(np.median(ratios)) if ratios else None,
                            "planning_s_median": median_p95(r["planning_s"] for r in sel)[0]})
    return out


def markdown(summary, meta: dict) -> str:
    first = meta["searches"][0]
    lines = ["# Fast Downward's search configurations on the learned domain (first plan, symbolic only)", "",
             f"Command: `{meta['command']}`  ",
             f"Machine: {machine_text(meta['machine'])}; code {meta['git_head']}; "
             f"model {meta['run'] or 'default_model'}, domain {meta['domain'] or 'default_model/domain'}.", "",
             "Stacked starts; goals of random towers or of another random pile configuration. "
             f"Length ratio: the plan's length over {first}'s, median over the problems both solved.", "",
             *[f"- `{name}`: " + (f"`{SEARCHES[name]}`" if SEARCHES[name] else STAGED_TEXT) for name in meta["searches"]], "",
             "| family | objects | search | problems | solved | plan length median | length ratio median | planning s median |",
             "|---|---|---|---|---|---|---|---|"]
    for r in summary:
        length = "-" if r["plan_length_median"] is None else f"{r['plan_length_median']:.0f}"
        ratio = "-" if r["length_ratio_median"] is None else f"{r['length_ratio_median']:.2f}"
        lines.append(f"| {r['family']} | {r['objects']} | {r['search']} | {r['problems']} | {r['solved']:.0%} | "
                     f"{length} | {ratio} | {r['planning_s_median']:.2f} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes): 0 done, 2 bad input (one line on stderr), 130 Ctrl-C."""
    return exit_code(PROG, _main, argv)


def _main(argv) -> int:
    p = Parser(prog=PROG, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_learned_pair(p)
    p.add_argument("--families", nargs="+", default=list(FAMILIES), choices=FAMILIES)
    p.add_argument("--objects", type=int, nargs="+", default=[5, 7, 9])
    p.add_argument("--problems", type=int, default=6)
    p.add_argument("--searches", nargs="+", default=list(SEARCHES), choices=tuple(SEARCHES))
    p.add_argument("--timeout", type=float, default=30.0, help="seconds per action set and search")
    p.add_argument("--out", default=str(RESULTS))
    p.add_argument("--name", default="planner_search")
    add_allow_dirty(p)
    args = p.parse_args(argv)
    if args.problems < 1 or any(not 2 <= n <= 10 for n in args.objects) or not args.timeout > 0:
        print("error: --problems must be positive, --objects in 2..10, --timeout > 0", file=sys.stderr)
        return 2
    from perception.world import TabletopWorld

    learned = load_learned(args.run, args.domain)
    if learned is None:
        return 2
    check_out(PROG, args.out, args.allow_dirty)
    rows = []
    with TabletopWorld() as goal_world, TabletopWorld() as world:
        for family in args.families:
            for n in args.objects:
                for i in range(args.problems):
                    rows += measure(family, n, i, learned, args.searches, args.timeout, (goal_world, world))
                    print(json.dumps(rows[-len(args.searches):]), flush=True)
    summary = summarise(rows, args.searches)
    meta = result_meta(PROG, argv, run=args.run, domain=args.domain, searches=args.searches)
    write_results(PROG, args.out, args.name, {"meta": meta, "summary": summary, "rows": rows},
                  markdown(summary, meta))
    print(markdown(summary, meta))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
