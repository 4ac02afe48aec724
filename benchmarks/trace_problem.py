"""One problem of benchmarks.rearrangement, step by step: what each step did and how far the
scene stands from the goal after it (a diagnostic, not a benchmark: it writes no results).

    python -m benchmarks.trace_problem --family stacked-piles --objects 10 --index 1
        [--run R --domain D] [--reference] [--out trace.json]

The problem is the benchmark's own (the same seed, start and goal, drawn again as the
benchmark draws it when its goal cannot stand), planned and executed with the benchmark's
defaults (planning.episode.run_problem's options). After every executed step it prints the
step, whether the grasp held, whether the observed symbols were the predicted ones and, from
the simulator's predicates (ground truth describes here; it plays no part in the run), the
judge's verdict and the blocks whose resting relations differ from the goal's: `on` pairs
(x on y) and `on_table` blocks. Then every plan found and the outcome. --out also writes it
all as JSON (never over an existing file). Bad input: one line, exit 2.
"""

from __future__ import annotations

import argparse
import pathlib
from dataclasses import asdict, dataclass

import numpy as np

from common.cli import Parser, exit_code, write_json

PROG = "benchmarks.trace_problem"


@dataclass
class TraceConfig:
    family: str = "stacked-piles"  # a family of benchmarks.rearrangement
    objects: int = 6                # blocks in the scene
    index: int = 0                  # the problem's index in its family and count
    run: str | None = None          # trained model folder (default: the embedded default)
    domain: str | None = None       # its extracted domain folder
    reference: bool = False         # the reference domain over true predicates instead
    out: str | None = None          # also write the trace as JSON here

    @classmethod
    def parser(cls) -> Parser:
        from benchmarks.rearrangement import FAMILIES

        d = cls()
        p = Parser(prog=PROG, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
        p.add_argument("--family", default=d.family, choices=FAMILIES)
        p.add_argument("--objects", type=int, default=d.objects)
        p.add_argument("--index", type=int, default=d.index)
        p.add_argument("--run", default=d.run)
        p.add_argument("--domain", default=d.domain)
        p.add_argument("--reference", action="store_true")
        p.add_argument("--out", default=d.out)
        return p


def resting_differences(features: np.ndarray, goal_features: np.ndarray) -> dict:
    """The resting relations of `features` that differ from the goal scene's: `on` pairs
    [x, y] (x on y) present in one and not the other, and blocks whose `on_table` differs."""
    from perception import predicates

    on, goal_on = predicates.on(features), predicates.on(goal_features)
    table = predicates.on_table(features) != predicates.on_table(goal_features)
    return {"extra_on": np.argwhere(on & ~goal_on).tolist(), "missing_on": np.argwhere(goal_on & ~on).tolist(),
            "on_table_differs": np.flatnonzero(table).tolist()}


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes): 0 traced, 2 bad input (one line on stderr), 130 Ctrl-C."""
    return exit_code(PROG, _main, argv)


def _main(argv) -> int:
    from perception.world import MAX_OBJECTS

    p = TraceConfig.parser()
    cfg = TraceConfig(**vars(p.parse_args(argv)))
    if not 2 <= cfg.objects <= MAX_OBJECTS:
        p.error(f"--objects must be in 2..{MAX_OBJECTS}, got {cfg.objects}")
    if not 0 <= cfg.index < 1000:
        p.error(f"--index must be in 0..999, got {cfg.index}")
    if cfg.reference and (cfg.run or cfg.domain):
        p.error("--reference plans without a model: no --run or --domain")
    if (cfg.run is None) != (cfg.domain is None):
        p.error("give both --run and --domain, or neither for the embedded default")
    if cfg.out and pathlib.Path(cfg.out).exists():
        p.error(f"--out {cfg.out} exists: give another path or remove it")
    learned = None
    if not cfg.reference:
        from benchmarks.common import load_learned

        learned = load_learned(cfg.run, cfg.domain)
        if learned is None:
            return 2
    from benchmarks.common import git_head
    from benchmarks.rearrangement import drawn_problem
    from perception.world import TabletopWorld
    from planning.episode import run_drawn

    drawn = {}  # the problem as last drawn (a goal that cannot stand is drawn again)
    seen = []  # the judge's verdict and the resting differences: at the start, then after every step

    def draw(attempt):
        drawn["scene"], drawn["goal"], seed = drawn_problem(goal_world, cfg.family, cfg.objects, cfg.index, attempt)
        seen.clear()
        return drawn["scene"], drawn["goal"], seed

    def on_step(world, goal_features) -> None:
        f = world.observe()
        seen.append({"reached": bool(drawn["goal"].reached(f, goal_features)), **resting_differences(f, goal_features)})

    domain = "reference" if cfg.reference else "learned"
    with TabletopWorld() as goal_world, TabletopWorld() as world:
        row = run_drawn(draw, (goal_world, world), domain, learned, on_step=on_step, with_report=True)
    report = row.pop("report")
    types = ["long" if t else "short" for t in drawn["scene"].types]
    print(f"{cfg.family}, {cfg.objects} objects, problem {cfg.index} (seed {row['seed']}, draw {row['attempt']}); "
          f"{domain} domain; types {' '.join(types)}; code {git_head()}")
    start, after = seen[0], seen[1:]
    print("differences from the goal at the start:", {k: v for k, v in start.items() if k != "reached"})
    steps = [{**asdict(s), **a} for s, a in zip(report.steps, after)]
    for k, s in enumerate(steps, 1):
        diff = {key: s[key] for key in ("extra_on", "missing_on", "on_table_differs") if s[key]}
        print(f"{k:3d} {s['step']}: grasp {'held' if s['grasp_ok'] else 'failed'}, "
              f"{'as predicted' if s['match'] else 'otherwise'}; judge {'reached' if s['reached'] else 'not yet'}"
              + (f"; differs: {diff}" if diff else ""))
    for k, plan in enumerate(report.plans):
        print(f"plan {k} ({len(plan)} steps, {report.planning_seconds[k]:.1f} s): {' ; '.join(plan)}")
    print(f"outcome: {report.status}; physical success {report.success}, symbolic {report.symbolic_success}; "
          f"{report.replans} replans" + (f"; {report.message}" if report.message else ""))
    if cfg.out:
        write_json(cfg.out, {"config": asdict(cfg), "seed": row["seed"], "draw": row["attempt"], "types": types,
                             "steps": steps, "report": report.to_json()})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
