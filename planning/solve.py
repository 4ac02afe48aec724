"""Solve a stacking or rearrangement goal with the learned domain (or the reference one) and execute it.

    python -m planning.solve --run runs/rel --domain domains/rel --objects 4 --seed 0 \
        --goal "o2 o0 o3" --execute --render --out plans/demo
    python -m planning.solve --reference --objects 5 --start stacked --seed 1 --goal "o3 o1" --execute
    python -m planning.solve --reference --scene start.json --goal-scene goal.json --execute
    python -m planning.solve --reference --objects 3 --goal "o0 o1" --execute --fidelity full

Without --run and --domain, the embedded default model and domain (default_model/) are used.
The start is --scene FILE, or a random scene of --objects blocks (--start flat: all on the
table; stacked: random piles; tower: one tower, o0 at the bottom). The goal is towers
(--goal, bottom first, repeatable; a one-block tower puts that block on the table) or
--goal-scene FILE (the JSON of --scene, the same blocks: reached when every block rests on
what it rests on there).
--fidelity is the execution world's (perception.world: fast, or full with the motor-controlled
UR10); the goal scene is settled in a fast world either way. With --gui (and --execute) the
execution world opens in pybullet's GUI, paced to real time, to watch the plan run (the fast
mode's arm is kinematic and not in that world: only its gripper shows; --fidelity full shows
the UR10); without a display it exits 2 before anything is planned.

Writes to --out: config.json, problem.pddl, plan.txt, report.json and, with --render,
initial.png, goal.png, final.png and execution.gif.

Exit codes (common.exit_codes): 0 goal reached (or, without --execute, a plan was found),
2 bad input, 3 no plan in the domain, 4 planner failure or timeout, 5 executed but goal not
reached, 130 Ctrl-C (the outputs are removed).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import pathlib
import sys
import time
from dataclasses import asdict, dataclass, field

import numpy as np

from common.cli import Parser, dumps, exit_code, write_json, write_text
from common.exit_codes import BAD_INPUT as EXIT_BAD_INPUT, INTERRUPTED, NO_PLAN as EXIT_NO_PLAN
from common.exit_codes import NOT_REACHED as EXIT_NOT_REACHED, OK as EXIT_REACHED, PLANNER_FAILED as EXIT_PLANNER

PROG = "planning.solve"


@dataclass
class SolveConfig:
    run: str | None = None  # trained model folder (holds model.pt); default: default_model/
    domain: str | None = None  # extracted domain folder (holds operators.json); default: default_model/domain
    reference: bool = False  # plan with the hand-written domain over true predicates instead
    objects: int = 4  # blocks in a random scene (ignored with --scene)
    start: str = "flat"  # random scene: all blocks on the table ("flat"), random piles ("stacked"), one tower ("tower")
    scene: str | None = None  # JSON scene file: {"types": [...], "positions": [[x, y, z], ...]}
    goal: list = field(default_factory=list)  # towers, bottom first, e.g. "o2 o0 o3"; repeatable
    goal_scene: str | None = None  # JSON goal scene (the format of --scene) instead of --goal towers
    seed: int = 0  # seed of the random scene and of the goal towers' spots
    planner: str = "fast-downward"  # or "pyperplan"
    timeout: float = 30.0  # planner time limit per action set (s); with action costs half at w = 1, half at w = 3
    goal_mode: str = "adjacent"  # which goal-scene literals become the goal (planning.learned)
    actions: str = "reliable-first"  # learned operators to plan with (planning.learned.DEFAULT_ACTIONS)
    reliability_floor: float = 0.65  # reliable-first: the first set's reliability (planning.learned.RELIABILITY_FLOOR)
    execute: bool = False  # run the plan in the simulator, monitor and replan
    max_replans: int = 8  # planning.execute.MAX_REPLANS (tests check they agree)
    obs_noise: float = 0.0  # mm: Gaussian noise on the observed positions (and yaw) the domain sees
    # replan when the rest of the plan no longer reaches the goal ("plan"), on any mismatch
    # ("state"), when it no longer applies or ends short of the observed goal ("steps"), or when
    # its next step does not apply or it ends short of the observed goal ("next",
    # planning.execute.DEFAULT_MONITOR; tests check they agree)
    monitor: str = "next"
    # how a failed step is banned on replanning (planning.execute.FAILURE_MEMORIES; the default
    # is planning.execute.DEFAULT_FAILURE_MEMORY, tests check they agree)
    failure_memory: str = "predicted"
    fidelity: str = "fast"  # the execution world's fidelity (perception.world.FIDELITIES)
    render: bool = False  # write PNGs of the initial, goal and final scenes and a GIF
    gui: bool = False  # watch the execution in pybullet's GUI, paced to real time (needs a display)
    out: str = "plans/latest"
    force: bool = False  # replace the outputs of another run (other arguments) in --out


def parse_args(argv=None) -> SolveConfig:
    from perception.world import FIDELITIES
    from planning.execute import FAILURE_MEMORIES, MONITORS
    from planning.goals import STARTS
    from planning.learned import ACTION_SETS, GOAL_MODES

    p = Parser(prog=PROG, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    d = SolveConfig()
    p.add_argument("--run", default=d.run, help="trained model folder (model.pt)")
    p.add_argument("--domain", default=d.domain, help="extracted domain folder (operators.json)")
    p.add_argument("--reference", action="store_true", help="use the reference domain over true predicates")
    p.add_argument("--objects", type=int, default=d.objects)
    p.add_argument("--start", choices=STARTS, default=d.start,
                   help="random scene: every block on the table (flat), random piles (stacked) or one tower of "
                        "them all, o0 at the bottom (tower); ignored with --scene")
    p.add_argument("--scene", default=d.scene, help="JSON scene file instead of a random scene")
    p.add_argument("--goal", action="append", default=[], help='a tower, bottom first: "o2 o0 o3" (repeatable)')
    p.add_argument("--goal-scene", default=d.goal_scene,
                   help="JSON goal scene (the format of --scene, the same blocks) instead of --goal")
    p.add_argument("--seed", type=int, default=d.seed)
    p.add_argument("--planner", choices=("fast-downward", "pyperplan"), default=d.planner)
    p.add_argument("--timeout", type=float, default=d.timeout)
    p.add_argument("--goal-mode", choices=GOAL_MODES, default=d.goal_mode)
    p.add_argument("--actions", choices=ACTION_SETS, default=d.actions,
                   help="centred-first: plan with the centred operators, else with all of them; "
                        "-cost: each operator costs what its measured reliability says")
    p.add_argument("--reliability-floor", type=float, default=d.reliability_floor, metavar="P",
                   help="--actions reliable-first: plan first with the centred operators of at least this reliability")
    p.add_argument("--execute", action="store_true")
    p.add_argument("--max-replans", type=int, default=d.max_replans)
    p.add_argument("--obs-noise", type=float, default=d.obs_noise, metavar="MM",
                   help="std of Gaussian noise (mm) on the positions (and yaw) the encoder and monitor see; "
                        "skills act and success is judged on the true poses")
    p.add_argument("--monitor", choices=MONITORS, default=d.monitor,
                   help="replan when the rest of the plan fails from the observed state (plan), on any mismatch "
                        "(state), when it no longer applies or ends short of the observed goal (steps), or when its next "
                        "step does not apply or it ends short of the observed goal (next)")
    p.add_argument("--failure-memory", choices=FAILURE_MEMORIES, default=d.failure_memory,
                   help="a step whose outcome broke the plan is banned wherever the atoms naming its objects are "
                        "as they were (context), only as the first step from the same observed state (state), "
                        "or not remembered (none)")
    p.add_argument("--fidelity", choices=FIDELITIES, default=d.fidelity,
                   help="execution world: fast (kinematic arm, clear free-space moves teleported) or full "
                        "(motor-controlled UR10 through every contact phase)")
    p.add_argument("--render", action="store_true",
                   help="write initial.png, goal.png, final.png and execution.gif (perception.render's camera)")
    p.add_argument("--gui", action="store_true",
                   help="watch the execution in pybullet's GUI, paced to real time (needs --execute and a display)")
    p.add_argument("--out", default=d.out)
    p.add_argument("--force", action="store_true",
                   help="replace the outputs of another run (other arguments) in --out")
    a = p.parse_args(argv)
    return SolveConfig(**{k: getattr(a, k) for k in SolveConfig.__dataclass_fields__})


def _check_numbers(cfg: SolveConfig) -> None:
    """ValueError (one line) for a planner time limit or replan count that cannot work."""
    try:
        timeout = float(cfg.timeout)
    except (TypeError, ValueError):
        raise ValueError(f"--timeout must be a number of seconds, got {cfg.timeout!r}") from None
    if not math.isfinite(timeout) or timeout <= 0:
        raise ValueError(f"--timeout must be a finite number of seconds > 0, got {cfg.timeout}")
    if isinstance(cfg.max_replans, bool) or not isinstance(cfg.max_replans, int) or cfg.max_replans < 0:
        raise ValueError(f"--max-replans must be an integer >= 0, got {cfg.max_replans}")
    if isinstance(cfg.seed, bool) or not isinstance(cfg.seed, int) or cfg.seed < 0:
        raise ValueError(f"--seed must be an integer >= 0, got {cfg.seed}")
    if not (math.isfinite(cfg.obs_noise) and cfg.obs_noise >= 0):
        raise ValueError(f"--obs-noise must be a finite number of millimetres >= 0, got {cfg.obs_noise}")
    from perception.world import FIDELITIES
    from planning.execute import FAILURE_MEMORIES, MONITORS

    for flag, value, choices in (("--fidelity", cfg.fidelity, FIDELITIES), ("--monitor", cfg.monitor, MONITORS),
                                 ("--failure-memory", cfg.failure_memory, FAILURE_MEMORIES)):
        if value not in choices:
            raise ValueError(f"{flag} must be one of {', '.join(choices)}, got {value!r}")


def _write_json(path: pathlib.Path, data) -> None:
    write_json(path, data, indent=1)


def load_learned(cfg: SolveConfig):
    """(model, OperatorSet) of --run / --domain, or of the embedded default; ValueError names the problem."""
    from learning.checkpoint import load_model
    from symbolic.operators import OperatorSet

    from learning.default import domain_or_default, run_or_default

    if (cfg.run is None) != (cfg.domain is None):
        raise ValueError("give both --run and --domain (a model and the domain extracted from it), "
                         "or neither for the embedded default")
    model_path = pathlib.Path(run_or_default(cfg.run)) / "model.pt"
    ops_path = pathlib.Path(domain_or_default(cfg.domain)) / "operators.json"
    for path in (model_path, ops_path):
        if not path.is_file():
            raise ValueError(f"{path} does not exist")
    model, _ = load_model(model_path)
    ops = OperatorSet.load(ops_path)
    from learning.checkpoint import fingerprint

    recorded, mine = ops.stats.get("model_fingerprint"), fingerprint(model)
    if recorded is not None and recorded != mine:  # domains extracted before fingerprints pass
        raise ValueError(f"{ops_path} was extracted from another model (weights {recorded}; "
                         f"{model_path} has {mine}): give the model the domain was extracted from")
    from learning.checkpoint import set_pair_reading
    from symbolic.extract import domain_reading

    set_pair_reading(model, *domain_reading(ops))  # scenes read as the domain's atoms were
    return model, ops


def solve(cfg: SolveConfig) -> int:
    from perception.render import frame, gui_problem, render, save_png, scene_features, watch
    from perception.world import TabletopWorld, WorldConfig
    from planning import execute, goals
    from planning.planner import PLANNERS, check_installed, pretty

    out = pathlib.Path(cfg.out)
    try:
        if cfg.planner not in PLANNERS:
            raise ValueError(f"unknown planner {cfg.planner!r}")
        _check_numbers(cfg)
        if cfg.goal and cfg.goal_scene:
            raise ValueError("give --goal towers or --goal-scene, not both")
        if not cfg.goal and not cfg.goal_scene:
            raise ValueError("no goal: give --goal towers (bottom first) or --goal-scene FILE")
        scene = (goals.load_scene(cfg.scene) if cfg.scene
                 else goals.random_scene(cfg.objects, cfg.seed, cfg.start))
        if cfg.goal_scene:
            goal = goals.Goal(scene=goals.load_scene(cfg.goal_scene, "goal scene"))  # placed below
        else:
            goal = goals.Goal(towers=tuple(goals.parse_goal(cfg.goal, len(scene.types))))
        towers = list(goal.towers)
        if cfg.gui:
            if not cfg.execute:
                raise ValueError("--gui watches the execution: give --execute too")
            problem = gui_problem()
            if problem is not None:
                raise ValueError(f"--gui needs a display (pybullet could not open a window): {problem}")
        learned = None if cfg.reference else load_learned(cfg)
        _prepare_out(out, cfg)
    except (ValueError, OSError) as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        check_installed(cfg.planner)
    except RuntimeError as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_PLANNER
    _write_json(out / "config.json", asdict(cfg))

    with TabletopWorld() as goal_world:
        try:
            if goal.scene is not None:
                goal_features = goals.load_goal_scene(goal.scene, scene, goal_world)
            else:
                goal_features = goals.build_goal_scene(goal_world, scene, towers, seed=cfg.seed)
        except goals.GoalError as err:
            print(f"error: {err}", file=sys.stderr)
            return _discard(out, EXIT_BAD_INPUT)  # a refused problem leaves no outputs
        # one camera for every picture of the run, framed on the start and the goal scene
        camera = frame(goal_features, scene_features(scene.types, scene.positions, scene.orientations))
        goal_image = render(goal_world, camera=camera) if cfg.render else None

    with TabletopWorld(WorldConfig(fidelity=cfg.fidelity, gui=cfg.gui)) as world:
        if cfg.gui:
            watch(world, camera)
        if cfg.scene:  # a user's scene must rest as given; a generated one is placed and settled
            try:
                goals.place_resting(world, scene, f"scene {cfg.scene}")
            except goals.GoalError as err:
                print(f"error: {err}", file=sys.stderr)
                return _discard(out, EXIT_BAD_INPUT)  # a refused problem leaves no outputs
        else:
            world.place(scene.types, scene.positions, scene.orientations)
            world.settle()
        initial = world.observe()
        try:
            if learned is None:
                adapter = execute.ReferenceAdapter(goal, goal_features)
            else:
                from planning.learned import LearnedAdapter

                adapter = LearnedAdapter(learned[0], learned[1], goal_features, goal, cfg.goal_mode,
                                         cfg.actions, cfg.reliability_floor)
        except ValueError as err:
            print(f"error: {err}", file=sys.stderr)
            return _discard(out, EXIT_BAD_INPUT)  # a refused problem leaves no outputs
        frames = [render(world, camera=camera)] if cfg.render else []

        def on_step(w) -> None:
            if cfg.render:
                frames.append(render(w, camera=camera))
            if cfg.gui:
                time.sleep(0.5)  # a moment to see each step's outcome

        from symbolic.pddl import write_problem

        if not cfg.execute:
            problem, result, seconds, _ = execute.plan_preferred(adapter, initial, cfg.planner, cfg.timeout)
            write_problem(problem, out / "problem.pddl")
            report = {"status": result.status, "plan": pretty(result), "planning_seconds": seconds,
                      "message": result.message}
            code = {"solved": EXIT_REACHED, "unsolvable": EXIT_NO_PLAN}.get(result.status, EXIT_PLANNER)
        else:
            write_problem(adapter.problem(initial), out / "problem.pddl")  # the first, preferred one
            start = time.perf_counter()
            rep = execute.run(world, adapter, goal, goal_features, cfg.planner, cfg.timeout, cfg.max_replans,
                              monitor=cfg.monitor, obs_noise=cfg.obs_noise / 1000.0, noise_seed=cfg.seed,
                              failure_memory=cfg.failure_memory,
                              on_step=on_step if cfg.render or cfg.gui else None)
            report = rep.to_json()
            report["wall_seconds"] = time.perf_counter() - start
            report["min_moves"] = goal.min_moves(initial, goal_features)
            code = {"reached": EXIT_REACHED, "no-plan": EXIT_NO_PLAN, "planner-failed": EXIT_PLANNER}.get(
                rep.status, EXIT_NOT_REACHED)
        report["fidelity"] = cfg.fidelity
        report["failure_memory"] = cfg.failure_memory
        report["goal"] = goal.to_json()
        report["towers"] = [[f"o{i}" for i in t] for t in towers]
        report["scene"] = scene.to_json()
        if goal.scene is not None:
            report["goal_scene"] = goal.scene.to_json()
        report["goal_positions"] = np.round(goal_features[:, 2:5], 4).tolist()
        final = world.observe()
        report["final_positions"] = np.round(final[:, 2:5], 4).tolist()
        if cfg.execute:
            report["distances"] = goal.distances(final, goal_features)
            report["within_5cm"] = report["distances"]["within_5cm"]
        if cfg.render:
            import imageio.v3 as iio

            save_png(frames[0], out / "initial.png")
            save_png(goal_image, out / "goal.png")
            save_png(render(world, camera=camera), out / "final.png")
            iio.imwrite(out / "execution.gif", np.stack(frames + [frames[-1]]), duration=800, loop=0)
        if cfg.gui:
            time.sleep(2.0)  # the final scene, before the window closes

    plans = [report["plan"]] if "plan" in report else [p for p in report.get("plans", []) if p]
    plan_lines = plans[0] if plans else []
    text = "\n".join(plan_lines) + "\n"
    for k, later in enumerate(plans[1:], 1):
        text += f"; replan {k}\n" + "".join(f"{line}\n" for line in later)
    write_text(out / "plan.txt", text)
    _write_json(out / "report.json", report)
    print("plan:", " ; ".join(plan_lines) if plan_lines else "(none)")
    if cfg.execute:
        print("executed:", " ; ".join(s["step"] for s in report["steps"]) or "(nothing)")
        print(f"outcome: {report['status']} (physical success {report['success']}, "
              f"symbolic {report['symbolic_success']}, replans {report['replans']})")
    print(f"wrote {out}")
    return code


OUTPUTS = ("config.json", "problem.pddl", "plan.txt", "report.json", "initial.png", "goal.png", "final.png",
           "execution.gif")


def _comparable(config: dict) -> dict:
    # a config.json written before an option existed ran with its default
    config = {**json.loads(dumps(asdict(SolveConfig()))), **config}
    return {k: v for k, v in config.items() if k not in ("out", "force", "gui")}  # --gui: the same outputs


def _prepare_out(out: pathlib.Path, cfg: SolveConfig) -> None:
    """One folder per run: a folder holding another run's outputs (its config.json has other
    arguments) is refused unless --force; this run's files from a previous run are removed
    first, so none is left behind (e.g. pictures of a run with --render). Other files stay."""
    if out.exists() and not out.is_dir():
        raise ValueError(f"--out {out} is a file, not a folder")
    created = not out.exists()
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise ValueError(f"cannot create --out {out}: {err.strerror}") from None
    if not os.access(out, os.W_OK):
        raise ValueError(f"--out {out} is not writable")
    previous = out / "config.json"
    if previous.exists() and not cfg.force:
        try:
            theirs = json.loads(previous.read_text())
        except (OSError, json.JSONDecodeError):
            theirs = None
        mine = json.loads(dumps(asdict(cfg)))  # as _write_json writes it
        if not isinstance(theirs, dict) or _comparable(theirs) != _comparable(mine):
            raise ValueError(f"--out {out} holds the outputs of another run (its config.json has other "
                             "arguments); pass --force to replace them, or choose another folder")
    for name in OUTPUTS:
        (out / name).unlink(missing_ok=True)
    _PREPARED.add(out.resolve())
    if created:
        _CREATED.add(out.resolve())


_PREPARED: set = set()  # output folders this process has taken over (only those are ever cleared)
_CREATED: set = set()  # of those, the ones this process created (removed again when left empty)


def _discard(out: pathlib.Path, code: int) -> int:
    for name in OUTPUTS:
        (out / name).unlink(missing_ok=True)
    if out.resolve() in _CREATED:  # a refused or interrupted run leaves no empty folder either
        try:
            out.rmdir()
        except OSError:
            pass  # not empty: something else was put there meanwhile
    return code


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes; see the module docstring)."""
    return exit_code(PROG, _main, argv)


def _main(argv) -> int:
    cfg = parse_args(argv)
    try:
        return solve(cfg)
    except KeyboardInterrupt:
        out = pathlib.Path(cfg.out)
        if out.is_dir() and out.resolve() in _PREPARED:  # a run cut short leaves no partial outputs
            _discard(out, INTERRUPTED)
        print(f"{PROG}: interrupted; the outputs in {out} were removed", file=sys.stderr)
        return INTERRUPTED


if __name__ == "__main__":
    raise SystemExit(main())
