"""Rearrangement benchmark: stacked starts, any goal configuration, 2-10 objects.

    python -m benchmarks.rearrangement [--run R --domain D] [--objects 2 .. 10] [--problems 20]
        [--families flat-towers stacked-towers stacked-piles random-k1 .. random-k5 tower-reversal]
        [--workers 2] [--backend process|ray] [--ray-address ADDR]
    python -m benchmarks.rearrangement --quick --out /tmp/rb     # a few problems, seconds

Problem families (start -> goal):
    flat-towers     random flat scene -> one or two random towers (as benchmarks.planning)
    stacked-towers  random piles (perception.world.sample_piles) -> one or two random towers
    stacked-piles   random piles -> another random pile configuration of the same blocks,
                    as a goal scene (the whole configuration: who rests on whom)
    random-k<k>     random flat scene -> the scene that k random actions of the rearrangement
                    data's action set (pick-and-place, table placements with p = 0.25) make
                    from it, as a goal scene (the authors' later protocol, k = 1..5)
    tower-reversal  one tower of all N blocks (random types) -> the same tower upside down
                    (N moves at the least: the top block to the table, then each onto the last)

Every problem is planned and executed by `planning.episode.run_problem` (what
`planning.solve --execute` does) in the learned domain (default: the embedded default
model) and in the reference domain over true predicates (stack, put-down). Success is
physical: towers standing, or the final scene's resting relations (on, on the table) equal
to the goal scene's; `within_5cm` (every object's share within 5 cm of its goal position,
the authors' criterion) is reported beside it. Per family and object count: success, plan
found, plan length of the learned domain over the reference's on the problems both
solved, replans, first planning time median / p95.

Problem seeds: 50_000 + 10_000 * family + 1000 * N + index, disjoint from the collection's
(100-300) and benchmarks.planning's (10_000-18_999). Finished problems are appended to
<out>/raw/<name>.jsonl, so an interrupted run resumes; a row counts only for the model,
domain and options it was made with.

Parallel runs (common.parallel; the rows do not depend on them, every problem has fresh
simulators): --workers W runs W problems at once in a pool of processes; --backend ray runs
each problem as one Ray task, on a local Ray with W CPUs or, with --ray-address ADDR (auto,
HOST:PORT, ray://HOST:10001), on that cluster (this package, and --run / --domain at the same
paths, on every node; the rows come back to --out).
"""

from __future__ import annotations

import argparse
import json
import pathlib
import sys

import numpy as np

from benchmarks.common import (add_allow_dirty, add_learned_pair, check_out, load_learned, machine_text, result_meta,
                               write_results)
from common import parallel
from common.cli import Parser, exit_code, exit_with
from planning.suite import median_p95

RESULTS = pathlib.Path(__file__).resolve().parent / "results"
FAMILIES = (("flat-towers", "stacked-towers", "stacked-piles") + tuple(f"random-k{k}" for k in range(1, 6))
            + ("tower-reversal",))
SEED_BASE = 50_000
REDRAW_SEED_STEP = 1_000_000  # a redrawn reversal's seed: above every problem seed of the benchmarks
QUICK = dict(objects=[3], problems=1, families=["flat-towers", "stacked-towers", "stacked-piles", "random-k2"])


def problem(family: str, n: int, index: int, attempt: int = 0):
    """-> (seed, start Scene, Goal, goal seed) of one problem; deterministic. `attempt` > 0
    draws other towers for the same start (when the first ones cannot stand when built); for a
    tower reversal, whose towers are fixed by its start, another spot for the goal tower (the
    seed that places it: at some spots a tower of 10 falls when built)."""
    from planning import goals

    seed = SEED_BASE + 10_000 * FAMILIES.index(family) + 1000 * n + index
    start = "stacked" if family.startswith("stacked") else "tower" if family == "tower-reversal" else "flat"
    scene = goals.random_scene(n, seed, start=start)
    rng = np.random.default_rng(seed if attempt == 0 else [seed, attempt])
    if family == "tower-reversal":  # o0 at the bottom -> o0 on top
        return seed + REDRAW_SEED_STEP * attempt, scene, goals.Goal(towers=[tuple(range(n - 1, -1, -1))]), None
    if family.endswith("towers"):
        from planning.episode import random_towers

        return seed, scene, goals.Goal(towers=random_towers(n, rng, two_towers=index % 2 == 1)), None
    return seed, scene, None, seed + 500  # a goal scene, built in the goal world


def drawn_problem(goal_world, family: str, n: int, index: int, attempt: int = 0):
    """-> (start Scene, Goal, seed) of `problem`, a goal scene built in `goal_world`: what
    planning.episode.run_drawn runs, drawn again with attempt 1, 2, ... while the goal cannot stand."""
    from planning import goals
    from planning.episode import piles_goal_scene, random_actions_goal_scene

    seed, scene, goal, goal_seed = problem(family, n, index, attempt)
    if goal is None and family == "stacked-piles":
        goal = goals.Goal(scene=piles_goal_scene(goal_world, scene, goal_seed))
    elif goal is None:
        goal = goals.Goal(scene=random_actions_goal_scene(goal_world, scene, int(family.removeprefix("random-k")),
                                                          goal_seed))
    return scene, goal, seed


_WORKER = {}


def _init_worker(learned_paths, options, learned=None):
    """A problem runner's state: the learned pair (loaded here in a worker, unless these
    paths' pair is given or already loaded in this process) and the run options."""
    if learned is None and learned_paths is not None:
        same = _WORKER.get("learned_paths") == learned_paths
        learned = _WORKER["learned"] if same else load_learned(*learned_paths)
    _WORKER.update(learned=learned, learned_paths=learned_paths, options=options)


def _run(task):
    from perception.world import TabletopWorld
    from planning.episode import run_drawn

    family, n, index, domain = task
    w = _WORKER
    # fresh simulators for every problem (about a second to build): the physics engine keeps
    # state across resets (contact caches, solver warm starts), so reused worlds made a row
    # depend on which problems its worker had run before it
    with TabletopWorld() as goal_world, TabletopWorld() as world:
        row = run_drawn(lambda attempt: drawn_problem(goal_world, family, n, index, attempt), (goal_world, world),
                        domain, w["learned"] if domain == "learned" else None, **w["options"])
    row.update(family=family, index=index)
    return row


def median_max(values) -> tuple[float | None, float | None]:
    return (float(np.median(values)), float(np.max(values))) if values else (None, None)


def summarise(rows: list[dict]) -> dict:
    out = {}
    by = {(r["family"], r["objects"], r["index"], r["domain"]): r for r in rows}
    for family in [f for f in FAMILIES if any(r["family"] == f for r in rows)]:
        for n in sorted({r["objects"] for r in rows if r["family"] == family}):
            for domain in ("learned", "reference"):
                sel = [r for r in rows if (r["family"], r["objects"], r["domain"]) == (family, n, domain)]
                if not sel:
                    continue
                times = [r["first_planning_s"] for r in sel if r["first_planning_s"] is not None]
                ratios = []
                for r in sel:
                    ref = by.get((family, n, r["index"], "reference"))
                    if r["success"] and ref and ref["success"] and ref["executed_steps"]:
                        ratios.append(r["executed_steps"] / ref["executed_steps"])
                out[f"{family}/{n}/{domain}"] = {
                    "family": family, "objects": n, "domain": domain, "problems": len(sel),
                    "success_rate": float(np.mean([r["success"] for r in sel])),
                    # towers stand at spots of the goal builder's choosing: positions only count for goal scenes
                    "within_5cm": (float(np.mean([r["within_5cm"] for r in sel])) if sel[0]["goal"] == "scene"
                                   else None),
                    "plan_found_rate": float(np.mean([r["plan_found"] for r in sel])),
                    "steps_over_reference": float(np.mean(ratios)) if ratios else None,
                    "mean_replans": float(np.mean([r["replans"] for r in sel])),
                    # executed actions of the problems reached (how long the plans that worked were)
                    **dict(zip(("steps_median", "steps_max"), median_max([r["executed_steps"] for r in sel
                                                                          if r["success"]]))),
                    **dict(zip(("planning_s_median", "planning_s_p95"), median_p95(times))),
                }
    return out


def markdown(summary: dict, meta: dict) -> str:
    lines = [
        "# Rearrangement: stacked starts and goal scenes, planned and executed in the simulator",
        "",
        f"Command: `{meta['command']}`  ",
        f"Machine: {machine_text(meta['machine'])}; code {meta['git_head']}; planner {meta['planner']}; "
        f"learned model {meta['run'] or 'default_model'}, domain {meta['domain'] or 'default_model/domain'}, "
        f"--actions {meta['actions']}"
        + (f" (reliability floor {meta['reliability_floor']:g})" if meta.get("reliability_floor") is not None else "")
        + f", observation noise {meta['obs_noise_mm']:g} mm, "
        f"at most {meta['max_replans']} replans, monitor {meta.get('monitor', 'plan')}.",
        "",
        "Success is physical (towers stand / resting relations equal the goal scene's); within 5 cm "
        "(goal scenes only): mean share of objects within 5 cm of their goal position; steps / reference: executed "
        "actions over the reference domain's on problems both reached; steps median / max: executed actions of the "
        "problems reached.",
        "",
        "| family | objects | domain | problems | success | within 5 cm | plan found | steps / reference | "
        "steps median / max | replans | planning s median | p95 |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    fmt = lambda v, f="{:.2f}": "-" if v is None or v != v else f.format(v)  # noqa: E731
    for row in summary.values():
        lines.append(
            f"| {row['family']} | {row['objects']} | {row['domain']} | {row['problems']} | "
            f"{fmt(row['success_rate'], '{:.0%}')} | {fmt(row['within_5cm'], '{:.0%}')} | "
            f"{fmt(row['plan_found_rate'], '{:.0%}')} | {fmt(row['steps_over_reference'])} | "
            f"{fmt(row['steps_median'], '{:g}')} / {fmt(row['steps_max'], '{:g}')} | "
            f"{fmt(row['mean_replans'])} | {fmt(row['planning_s_median'])} | {fmt(row['planning_s_p95'])} |")
    return "\n".join(lines) + "\n"


PROG = "benchmarks.rearrangement"


def parse_args(argv=None):
    from planning.execute import DEFAULT_FAILURE_MEMORY, DEFAULT_MONITOR, FAILURE_MEMORIES, MAX_REPLANS, MONITORS
    from planning.learned import DEFAULT_ACTIONS, RELIABILITY_FLOOR

    p = Parser(prog=PROG, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_learned_pair(p)
    p.add_argument("--reference-only", action="store_true")
    p.add_argument("--learned-only", action="store_true", help="skip the reference domain (e.g. comparing domains)")
    p.add_argument("--families", nargs="+", default=list(FAMILIES), choices=FAMILIES)
    p.add_argument("--objects", type=int, nargs="+", default=list(range(2, 11)))
    p.add_argument("--problems", type=int, default=20, help="problems per family and object count")
    p.add_argument("--first", type=int, default=0,
                   help="index of the first problem (goal scenes are drawn from the problem seed + 500: "
                        "problems 200-299 are disjoint from the reported 0-99, as model selection needs)")
    p.add_argument("--planner", default="fast-downward", choices=("fast-downward", "pyperplan"))
    p.add_argument("--timeout", type=float, default=30.0)
    p.add_argument("--actions", default=DEFAULT_ACTIONS,
                   help="learned operators the planner may use (planning.learned)")
    p.add_argument("--reliability-floor", type=float, default=RELIABILITY_FLOOR, metavar="P",
                   help="with --actions reliable-first: the reliability the first operator set needs")
    p.add_argument("--obs-noise", type=float, default=0.0, metavar="MM",
                   help="Gaussian noise (mm) on the positions (and yaw) the domains observe")
    p.add_argument("--max-replans", type=int, default=MAX_REPLANS,
                   help=f"replanning rounds per problem (planning.solve's default: {MAX_REPLANS})")
    p.add_argument("--monitor", default=DEFAULT_MONITOR, choices=MONITORS,
                   help="when a mismatch makes the loop replan (planning.execute.run)")
    p.add_argument("--failure-memory", default=DEFAULT_FAILURE_MEMORY, choices=FAILURE_MEMORIES,
                   help="what a step whose outcome broke the plan is banned by (planning.execute.run)")
    parallel.add_options(p)
    p.add_argument("--quick", action="store_true", help="a few 3-object problems (the default test run)")
    p.add_argument("--name", default=None, help="results name (default rearrangement, or rearrangement_quick)")
    p.add_argument("--out", default=str(RESULTS), help="results folder")
    add_allow_dirty(p)
    args = p.parse_args(argv)
    if args.quick:
        for k, v in QUICK.items():
            setattr(args, k, v)
    args.name = args.name or ("rearrangement_quick" if args.quick else "rearrangement")
    return args


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes): 0 done, 2 bad input (one line on stderr), 130 Ctrl-C."""
    return exit_code(PROG, _main, argv)


def _main(argv) -> int:
    from perception.world import MAX_OBJECTS

    args = parse_args(argv)
    if args.problems <= 0 or not 0 <= args.first <= 1000 - args.problems:
        print("error: --problems must be positive and --first + --problems at most 1000", file=sys.stderr)
        return 2
    if any(not 2 <= n <= MAX_OBJECTS for n in args.objects):
        print(f"error: --objects must be in 2..{MAX_OBJECTS}", file=sys.stderr)
        return 2
    if not (args.timeout > 0 and np.isfinite(args.timeout)):
        print("error: --timeout must be positive", file=sys.stderr)
        return 2
    if (message := parallel.option_error(args.backend, args.workers, args.ray_address)) is not None:
        print(f"error: {message}", file=sys.stderr)
        return 2
    if (args.run is None) != (args.domain is None):
        print("error: give both --run and --domain, or neither for the embedded default", file=sys.stderr)
        return 2
    if args.reference_only and args.learned_only:
        print("error: --reference-only and --learned-only exclude each other", file=sys.stderr)
        return 2
    domains = ["reference"] if args.reference_only else ["learned"] if args.learned_only else ["learned", "reference"]
    learned_paths = learned = None
    if not args.reference_only:
        from learning.default import domain_or_default, run_or_default

        learned_paths = (str(run_or_default(args.run)), str(domain_or_default(args.domain)))
        learned = load_learned(*learned_paths)  # checked before any problem runs
        if learned is None:
            return 2
    check_out(PROG, args.out, args.allow_dirty)
    out = pathlib.Path(args.out)
    raw = out / "raw" / f"{args.name}.jsonl"
    from planning.learned import ACTION_SETS

    if args.actions not in ACTION_SETS:
        print(f"error: --actions must be one of {', '.join(ACTION_SETS)}", file=sys.stderr)
        return 2
    if not (np.isfinite(args.obs_noise) and args.obs_noise >= 0):
        print("error: --obs-noise must be a finite number of millimetres >= 0", file=sys.stderr)
        return 2
    if args.max_replans < 0:
        print("error: --max-replans must be >= 0", file=sys.stderr)
        return 2
    if not 0.0 <= args.reliability_floor <= 1.0:
        print("error: --reliability-floor must be in [0, 1]", file=sys.stderr)
        return 2
    raw.parent.mkdir(parents=True, exist_ok=True)  # only once every argument is checked: bad input writes nothing
    # the options a finished row was made with: it counts only for the same ones
    options_tag = f"|noise={args.obs_noise:g}mm" if args.obs_noise else ""
    options_tag += f"|replans={args.max_replans}|memory={args.failure_memory}"
    options_tag += "" if args.monitor == "plan" else f"|monitor={args.monitor}"
    from planning.learned import content_tag, floor_tag, search_tag

    choices_part = floor_tag(args.actions, args.reliability_floor) + search_tag(args.actions)
    choices_part += content_tag(learned) if learned is not None else ""  # what the pair is, not only where
    model_id = "|".join(learned_paths + (args.actions,)) + choices_part + options_tag if learned_paths else ""
    tag = lambda d: model_id if d == "learned" else "reference" + options_tag  # noqa: E731
    done = {}
    if raw.exists():
        for line in raw.read_text().splitlines():
            if line.strip():
                r = json.loads(line)
                done[(r["family"], r["objects"], r["index"], r["domain"], r["model"])] = r
    todo = [(f, n, i, d) for f in args.families for n in args.objects
            for i in range(args.first, args.first + args.problems) for d in domains]
    pending = [t for t in todo if (*t, tag(t[3])) not in done]
    options = dict(planner=args.planner, timeout=args.timeout, actions=args.actions, obs_noise=args.obs_noise / 1000,
                   max_replans=args.max_replans, failure_memory=args.failure_memory, monitor=args.monitor,
                   reliability_floor=args.reliability_floor)
    from tqdm import tqdm

    with raw.open("a") as log:
        def keep(row):
            row["model"] = tag(row["domain"])
            log.write(json.dumps(row) + "\n")
            log.flush()
            done[(row["family"], row["objects"], row["index"], row["domain"], row["model"])] = row

        _init_worker(learned_paths, options, learned)  # what a run in this process needs loads no more
        rows = parallel.map_unordered(_run, pending, backend=args.backend, workers=args.workers,
                                      address=args.ray_address, init=_init_worker, init_args=(learned_paths, options))
        try:
            for row in tqdm(rows, total=len(pending), desc="problems", disable=args.quick):
                keep(row)
        except parallel.ParallelError as e:
            raise exit_with(PROG, e.code, e) from None
    rows = [done[(*t, tag(t[3]))] for t in todo]
    summary = summarise(rows)
    meta = result_meta(PROG, argv, planner=args.planner, run=args.run, domain=args.domain, actions=args.actions,
                       reliability_floor=args.reliability_floor,
                       obs_noise_mm=args.obs_noise, max_replans=args.max_replans, failure_memory=args.failure_memory,
                       monitor=args.monitor, families=args.families, objects=args.objects,
                       problem_indices=[args.first, args.first + args.problems - 1])
    write_results(PROG, out, args.name, {"meta": meta, "summary": summary, "rows": rows}, markdown(summary, meta))
    print(markdown(summary, meta))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
