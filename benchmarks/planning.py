"""Planning benchmark: stacking problems solved and executed, learned vs reference domain.

    python -m benchmarks.planning --run runs/rel --domain domains/rel [--problems 100] [--objects 2 3 4 5 6]
    python -m benchmarks.planning --reference-only --problems 20 [--fidelity full]
        [--workers 2] [--backend process|ray] [--ray-address ADDR]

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
(adjacent), --actions (centred-first-cost), --monitor (plan); benchmarks.planning_ablation
switches them one at a time. --fidelity is the execution world's (perception.world: fast, or
full with the motor-controlled UR10; the goal scenes are settled in a fast world either way).
Writes benchmarks/results/planning.json and planning.md; finished problems are kept in
benchmarks/results/raw/planning.jsonl, so a rerun resumes (a row counts only for the
fidelity it was made in). The suite itself is library code (planning.suite); this module
checks the flags and writes the report.

Parallel runs (common.parallel; the rows and the summary do not depend on them, every problem
has fresh simulators): --workers W runs W problems at once in a pool of processes; --backend
ray runs each problem as one Ray task, on a local Ray with W CPUs or, with --ray-address ADDR
(auto, HOST:PORT, ray://HOST:10001), on that cluster (this package on every node; the
learned pair is sent to the workers and the rows come back to --out).
"""

from __future__ import annotations

import argparse
import math
import pathlib
import sys
from dataclasses import dataclass, field

from benchmarks.common import add_allow_dirty, check_out, load_learned, machine_text, result_meta, write_results
from common import parallel
from common.cli import Parser, exit_code, exit_with
from planning.suite import SEED_BASE, SuiteConfig, make_problem, run_one, summarise  # noqa: F401 - this benchmark's API (tests)
from planning.suite import markdown as suite_markdown, run_suite

PROG = "benchmarks.planning"

RESULTS = pathlib.Path(__file__).resolve().parent / "results"


@dataclass
class Config:
    suite: SuiteConfig = field(default_factory=SuiteConfig)  # which problems, how the learned domain is used
    reference_only: bool = False       # only the reference domain
    out: str = str(RESULTS)            # results folder
    workers: int = 1                   # problems run at once (processes, or Ray CPUs)
    backend: str = "process"           # common.parallel: "process" (this machine) or "ray"
    ray_address: str | None = None     # with "ray": the cluster (None: a local Ray with `workers` CPUs)


def markdown(summary: dict, meta: dict) -> str:
    return suite_markdown(summary, meta, machine_text(meta["machine"]))


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes): 0 done, 2 bad input (one line on stderr), 130 Ctrl-C."""
    return exit_code(PROG, _main, argv)


def parse(argv) -> tuple[Config, bool]:
    """-> (config, --allow-dirty); bad flags raise common.cli.Exit (one line, exit 2)."""
    from perception.world import FIDELITIES
    from planning.execute import MONITORS
    from planning.learned import ACTION_SETS, GOAL_MODES

    d, c = SuiteConfig(), Config()
    p = Parser(prog=PROG, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--run", help="trained model folder (model.pt)")
    p.add_argument("--domain", help="extracted domain folder (operators.json)")
    p.add_argument("--reference-only", action="store_true", help="only the reference domain")
    p.add_argument("--objects", type=int, nargs="+", default=list(d.objects))
    p.add_argument("--problems", type=int, default=d.problems, help="problems per object count")
    p.add_argument("--first", type=int, default=d.first,
                   help="index of the first problem: problems FIRST..FIRST+N-1 per object count (the "
                        "benchmark's are 0..99; e.g. 100.. is a disjoint set to choose a model on)")
    p.add_argument("--planner", default=d.planner, choices=("fast-downward", "pyperplan"))
    p.add_argument("--timeout", type=float, default=d.timeout)
    p.add_argument("--goal-mode", default=d.goal_mode, choices=GOAL_MODES,
                   help="which goal-scene literals form the learned goal (planning.learned)")
    p.add_argument("--monitor", default=d.monitor, choices=MONITORS,
                   help="when to replan (planning.execute)")
    p.add_argument("--actions", default=d.actions, choices=ACTION_SETS,
                   help="learned operators the planner may use (planning.learned.centred_only)")
    p.add_argument("--fidelity", default=d.fidelity, choices=FIDELITIES,
                   help="execution world: fast (kinematic arm) or full (motor-controlled UR10)")
    p.add_argument("--out", default=c.out, help="results folder")
    parallel.add_options(p, workers=c.workers, backend=c.backend)
    add_allow_dirty(p)
    a = p.parse_args(argv)
    suite = SuiteConfig(objects=a.objects, problems=a.problems, first=a.first, planner=a.planner, timeout=a.timeout,
                        goal_mode=a.goal_mode, actions=a.actions, monitor=a.monitor, fidelity=a.fidelity,
                        run=a.run, domain=a.domain)
    return Config(suite, a.reference_only, a.out, a.workers, a.backend, a.ray_address), a.allow_dirty


def _main(argv) -> int:
    cfg, allow_dirty = parse(argv)
    s = cfg.suite
    from perception.world import MAX_OBJECTS

    if s.problems <= 0 or any(n < 2 or n > MAX_OBJECTS for n in s.objects):
        print(f"error: --problems must be positive and --objects in 2..{MAX_OBJECTS}", file=sys.stderr)
        return 2
    if not (math.isfinite(s.timeout) and s.timeout > 0):
        print(f"error: --timeout must be a finite number of seconds > 0, got {s.timeout}", file=sys.stderr)
        return 2
    if not 0 <= s.first <= 1000 - s.problems:  # seeds 10000 + 1000 n + index stay apart per count
        print(f"error: --first must be in 0..{1000 - s.problems} (problems FIRST..FIRST+N-1 < 1000)", file=sys.stderr)
        return 2
    if (message := parallel.option_error(cfg.backend, cfg.workers, cfg.ray_address)) is not None:
        print(f"error: {message}", file=sys.stderr)
        return 2
    learned = None
    if not cfg.reference_only:
        if not s.run or not s.domain:
            print("error: give --run and --domain, or --reference-only", file=sys.stderr)
            return 2
        learned = load_learned(s.run, s.domain)
        if learned is None:
            return 2
    check_out(PROG, cfg.out, allow_dirty)

    out = pathlib.Path(cfg.out)
    try:
        rows = run_suite(s, out / "raw" / "planning.jsonl", learned, workers=cfg.workers, backend=cfg.backend,
                         address=cfg.ray_address)
    except parallel.ParallelError as e:
        raise exit_with(PROG, e.code, e) from None
    summary = summarise(rows)
    meta = result_meta(PROG, argv, **s.meta())
    write_results(PROG, out, "planning", {"meta": meta, "summary": summary}, markdown(summary, meta))
    print(markdown(summary, meta))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
