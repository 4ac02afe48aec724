"""One planning problem run as `planning.solve --execute` runs it, for the benchmarks.

A problem is a start scene and a goal (`planning.goals.Goal`: towers, or a goal scene's
whole configuration). `goal_features` builds the goal's settled features in a separate
world; `run_problem` places the start, builds the learned or the reference adapter, plans,
executes, monitors and replans (`planning.execute.run`) and returns one flat result row.

The problem generators of the rearrangement benchmark live here too, so that every family
is defined once: random towers, random piles as a goal scene, and the scene that k random
actions of the collection's action set make from the start.
"""

from __future__ import annotations

import time

import numpy as np

from perception.world import Action, TabletopWorld
from planning import execute, goals


def random_towers(n_objects: int, rng: np.random.Generator, two_towers: bool) -> tuple[tuple[int, ...], ...]:
    """One tower of random height (2..N, random order), or with `two_towers` (N >= 4) two."""
    order = [int(i) for i in rng.permutation(n_objects)]
    if n_objects >= 4 and two_towers:
        cut = int(rng.integers(2, n_objects - 1))
        return (tuple(order[:cut]), tuple(order[cut:]))
    height = int(rng.integers(2, n_objects + 1))
    return (tuple(order[:height]),)


def piles_goal_scene(world: TabletopWorld, scene: goals.Scene, seed: int) -> goals.Scene:
    """A random pile configuration of the start scene's blocks, settled in `world`."""
    from perception.world import sample_piles

    rng = np.random.default_rng(seed)
    for _ in range(50):  # a long block on a short one may tip over: draw again
        world.place(scene.types, sample_piles(scene.types, rng))
        world.settle(max_steps=480)
        if resting(world.observe()):
            return _observed_scene(world, scene.types)
    raise goals.GoalError("no random pile configuration of these blocks rests")


def random_actions_goal_scene(world: TabletopWorld, scene: goals.Scene, k: int, seed: int,
                              table_share: float = 0.25, max_tries: int = 50) -> goals.Scene:
    """The scene that k random actions (pick-and-place, and table placements with
    probability `table_share`, as the rearrangement data was collected) make from the start
    scene; a draw in which a block leaves the table, or that ends with a block leaning or
    toppled (`resting`), is drawn again."""
    rng = np.random.default_rng(seed)
    for _ in range(max_tries):
        world.place(scene.types, scene.positions, scene.orientations)
        world.settle()
        ok = True
        for _ in range(k):
            result = world.execute(Action.random(len(scene.types), rng, table_share))
            if not result.valid:
                ok = False
                break
        if ok:
            world.settle(max_steps=480)
            if resting(world.observe()):
                return _observed_scene(world, scene.types)
    raise goals.GoalError(f"no sequence of {k} random actions in {max_tries} draws ends in a resting scene")


def resting(features: np.ndarray) -> bool:
    """Every block upright and resting on exactly one support, the table or one block (no
    block leaning, toppled, or bridging two blocks): a blocks-world configuration whose
    resting relations say what the scene is. Ground truth picks the benchmark's goals here;
    it never reaches the learned path."""
    from perception import predicates

    supports = predicates.on_table(features).astype(int) + predicates.on(features).sum(axis=1)
    return bool(np.all(predicates.upright(features)) and np.all(supports == 1))


def _observed_scene(world: TabletopWorld, types) -> goals.Scene:
    f = world.observe()
    return goals.Scene(tuple(int(t) for t in types), tuple(tuple(map(float, p)) for p in f[:, 2:5]),
                       tuple(tuple(map(float, q)) for q in f[:, 5:9]))


def goal_features(goal_world: TabletopWorld, scene: goals.Scene, goal: goals.Goal, seed: int) -> np.ndarray:
    """The goal's settled features, built in `goal_world` (not the execution world)."""
    if goal.towers:
        return goals.build_goal_scene(goal_world, scene, list(goal.towers), seed=seed)
    goal_world.place(goal.scene.types, goal.scene.positions, goal.scene.orientations)
    goal_world.settle(max_steps=480)
    return goal_world.observe()


# draws of a problem whose goal cannot stand when built (towers on a short block's edge)
GOAL_DRAWS = 20


def run_drawn(draw, worlds, domain: str, learned=None, **options) -> dict:
    """`run_problem` on the problem `draw(attempt)` -> (scene, goal, seed), drawn again with
    attempt 1, 2, ... while its goal cannot stand (goals.GoalError); the row records `attempt`."""
    for attempt in range(GOAL_DRAWS):
        scene, goal, seed = draw(attempt)
        try:
            row = run_problem(worlds, domain, scene, goal, seed, learned, **options)
        except goals.GoalError:
            if attempt == GOAL_DRAWS - 1:
                raise
            continue
        row["attempt"] = attempt
        return row


def run_problem(worlds, domain: str, scene: goals.Scene, goal: goals.Goal, seed: int, learned=None,
                planner: str = "fast-downward", timeout: float = 30.0, goal_mode: str = "adjacent",
                actions: str = "reliable-first", monitor: str = execute.DEFAULT_MONITOR,
                max_replans: int = execute.MAX_REPLANS, obs_noise: float = 0.0,
                failure_memory: str = execute.DEFAULT_FAILURE_MEMORY, reliability_floor: float | None = None,
                on_step=None, with_report: bool = False) -> dict:
    """Plan and execute one problem in `domain` ("learned": `learned` = (model, operators),
    or "reference"); `worlds` = (goal world, execution world), reused across problems;
    `obs_noise` (m): noise on what the domain observes (planning.execute.run);
    `reliability_floor`: planning.learned's (None: RELIABILITY_FLOOR). `on_step(world,
    goal features)`: called once the start has settled and after every executed step;
    `with_report`: the row also holds the run's planning.execute.ExecutionReport ("report",
    not JSON)."""
    goal_world, world = worlds
    target = goal_features(goal_world, scene, goal, seed)
    world.place(scene.types, scene.positions, scene.orientations)
    world.settle()
    initial = world.observe()
    if domain == "reference":
        adapter = execute.ReferenceAdapter(goal, target)
    else:
        from planning.learned import RELIABILITY_FLOOR, LearnedAdapter

        floor = RELIABILITY_FLOOR if reliability_floor is None else reliability_floor
        adapter = LearnedAdapter(learned[0], learned[1], target, goal, goal_mode, actions, floor)
    if on_step is not None:
        on_step(world, target)
    start = time.perf_counter()
    report = execute.run(world, adapter, goal, target, planner, timeout, max_replans=max_replans,
                         monitor=monitor, obs_noise=obs_noise, noise_seed=seed, failure_memory=failure_memory,
                         on_step=None if on_step is None else lambda w: on_step(w, target))
    final = world.observe()
    distances = goal.distances(final, target)
    return ({"report": report} if with_report else {}) | {
        "domain": domain, "objects": len(scene.types), "seed": seed,
        "goal": [list(t) for t in goal.towers] if goal.towers else "scene",
        "status": report.status, "success": bool(report.success),
        "symbolic_success": bool(report.symbolic_success), "plan_found": bool(report.plans),
        "plan_length": len(report.plans[0]) if report.plans else None,
        "executed_steps": len(report.steps),
        "min_moves": goal.min_moves(initial, target),
        "replans": report.replans,
        "first_planning_s": report.planning_seconds[0] if report.planning_seconds else None,
        "planning_s": report.planning_seconds,
        "within_5cm": distances.get("within_5cm"),
        "wall_s": time.perf_counter() - start, "message": report.message,
    }
