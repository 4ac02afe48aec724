"""Plan, execute in the simulator, monitor, replan.

A *domain adapter* tells this loop how to talk about a scene in a domain's vocabulary:

    problem(features, fallback=0) -> Problem or None (initial state observed, goal set;
                                      fallback k: the k-th less preferred action set, None
                                      when there is none; the last one asked for is the
                                      one `to_action` executes)
    atoms(features)   -> set of atom strings        (what the domain observes)
    goal_holds(atoms) -> bool                       (the goal, read symbolically)
    to_action(step, features) -> perception Action  (how a plan step runs on the robot)

After each step the observed atoms are compared with the atoms the domain predicted for
that step (unified-planning's SequentialSimulator applied to the plan). On a mismatch,
`monitor="plan"` first checks whether the rest of the plan still applies and reaches the goal
from the observed state (in the same domain): if so execution goes on, as an atom that
changed and that no later step or goal needs is no reason to stop. Otherwise (always, with
`monitor="state"`) the loop replans from the observed scene, at most `max_replans` times.
`monitor="steps"` asks less of the domain's predictions: after a mismatch
execution goes on while the rest of the plan still applies from the observed state, whatever
the domain predicts of the goal, and when the plan ends the goal is read from the observed
scene (not reached: replan, with nothing banned). The operators' predictions of atoms beyond
the moved pair (their quantified effects: how the moved block now stands to every other one)
are their least reliable part, and in scenes taller than the data they come out wrong where
the model's reading of the scene is right; a plan then "no longer reaches the goal" only in
the domain's prediction, and replanning around a step that did what it should loops.
`monitor="next"` (the default) asks still less: after a mismatch only the next step must
apply in the observed state, checked again on what is observed after each step; the rest of
the plan is not simulated through the domain's quantified effects at all (a 10-block pile
traced: the block moved to the 6th level stood as planned, but the effects predicted its
relations to a table block otherwise, so that in the domain a later step no longer applied).
Success is physical: `planning.goals.Goal.reached` on the final poses (the towers stand, or
every block rests as in the goal scene). A table placement that finds no free spot
(`perception.world.TableFullError`) ends the run, not reached, and so does a block of the
goal that has left the table (`blocks_off_table`: the world moves no block on the floor).

Failure memory (`failure_memory="predicted"`, the default): a step whose outcome broke the plan
(the rest of it no longer reaches the goal from what was observed) is banned from every later
plan in every state in which the atoms naming its objects are as they were when it failed
(`planner.local_context`, a precondition added by `planner.forbid`); when the same ground
step fails again, in another context, its ban keeps only the atoms that were the same both
times (the most specific generalisation of the contexts it failed in). Unless no plan is left
without the bans: a chance failure (a block that slipped) is then tried again. The domain's
operators are deterministic and so, nearly, is the physics: without a memory, replanning
would repeat the same plan and the same failure; banning a step only from the very state it
failed in (`"state"`) still let the planner walk back into it from a neighbouring state (e.g.
a release onto a block that something still stands on, tried again after a put-down).
With `"predicted"` the step is also banned in the context the plan predicted for it (the atoms
naming its objects in the domain's own successor state before it), narrowed the same way on
each failure, apart from the observed one: after a step that went otherwise while the plan
still applied (the `"next"` monitor goes on), the state observed before the breaking step is
not the one the planner plans through, and a ban in the observed context alone let the next
plan from a like scene walk into the same step where it predicts it (a traced 8-block pile:
the same seven-step plan eight times). `"context"` (the default before) bans in the observed
context alone; validation problems chose `"predicted"` (docs/results/rearrangement.md).
`"repeats"` bans as `"context"` does, and where a plan repeats a failed attempt (the same
plan from the same observed atoms) also, each in its context, the steps of that attempt whose
outcome was not the predicted one (before the step that broke it, the plan still applying):
the step banned before may look allowed where the plan predicts it; an option, as validation
problems changed both ways under it (docs/results/rearrangement.md).
`"own"` bans as `"context"` does, but only a step whose outcome on its own objects (the atoms
that name nothing else) differed from the prediction: a step that did what it should and broke
the plan only through how the moved block now stands to the others is not to blame.
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field

import numpy as np

from perception.world import Action, TableFullError, TabletopWorld
from planning.goals import Goal
from planning.planner import (forbid, local_context, plan, plan_applies, plan_reaches_goal, predicted_trajectory,
                              pretty, search_stages)

MONITORS = ("plan", "state", "steps", "next")
DEFAULT_MONITOR = "next"
# what a step whose outcome broke the plan is banned by: "context" in every state in which the
# atoms naming its objects are as they were, anywhere in later plans; "predicted" (the default):
# that, and in every state in which they are as the plan predicted them before it; "state": only
# as the first step from the same observed state; "none": nothing is remembered
# "own": as "context", but only a step whose outcome on its own objects (the atoms naming
# nothing else) differed from the prediction; one that did what it should, and broke the plan
# only through how the moved block now stands to the others, is not banned; "repeats": as
# "context", and a plan that repeats a failed attempt bans that attempt's steps that went otherwise
FAILURE_MEMORIES = ("context", "state", "none", "own", "repeats", "predicted")
DEFAULT_FAILURE_MEMORY = "predicted"
# replanning rounds after a step broke the plan: with the failure memory each round rules out
# what failed, so a few more rounds than a planner without one would need
MAX_REPLANS = 8
# executed actions per problem before the run stops (against plans that loop): 40, or 6 per
# block in bigger scenes; at 40 for every size, 10-block problems whose plans and replans
# were still going (a reference plan there has up to 19 moves) were cut off
MAX_STEPS = 40
MAX_STEPS_PER_BLOCK = 6


@dataclass
class StepRecord:
    step: str
    action: dict
    grasp_ok: bool
    predicted: list
    observed: list
    match: bool
    plan_still_valid: bool = True  # after a mismatch: the rest of the plan still reaches the goal


@dataclass
class ExecutionReport:
    status: str  # "reached", "no-plan", "planner-failed", "not-reached"
    success: bool  # physical: the towers stand, or the blocks rest as in the goal scene
    symbolic_success: bool  # the observed atoms contain the goal atoms
    plans: list = field(default_factory=list)  # every plan found, as strings
    replans: int = 0
    planning_seconds: list = field(default_factory=list)
    execution_seconds: float = 0.0
    steps: list = field(default_factory=list)
    message: str = ""

    def to_json(self) -> dict:
        return asdict(self)


def plan_preferred(adapter, features, planner: str = "fast-downward", timeout: float = 30.0, banned=(),
                   search: str | None = None):
    """Plan with the adapter's preferred actions, then, while that finds no plan (none exists,
    or none within the time limit: a goal the preferred actions cannot reach may take the
    search longer to prove so than a wider set takes to reach it), with its less preferred
    ones (e.g. the learned domain's centred operators first). Each set gets each stage of
    `planner.search_stages` (with action costs: w = 1 for half of `timeout`, then w = 3 for
    the rest), w = 1 over every set before w = 3 over any, as w = 1's plans are shorter; a set
    proven unsolvable is not tried again. The ground actions in `banned` ((name, args), or
    (name, args, context)) are left out (`planner.forbid`); `search`: Fast Downward's search
    configuration (then one stage). -> (problem, PlanResult, planning seconds in all, index of
    the action set)."""
    problems = [forbid(adapter.problem(features), banned)]  # built as they are needed
    seconds, unsolvable, active = 0.0, set(), 0
    for stage_search, limit in search_stages(problems[0], planner, timeout, search):
        k = 0
        while k < len(problems) or (wider := adapter.problem(features, k)) is not None:
            if k == len(problems):
                problems.append(forbid(wider, banned))
                active = k
            if k not in unsolvable:
                if active != k:  # adapter.problem makes the set it builds the one to_action executes
                    adapter.problem(features, k)
                    active = k
                result = plan(problems[k], planner, limit, stage_search)
                seconds += result.time_s
                if result.status == "unsolvable":
                    unsolvable.add(k)
                elif result.status != "timeout":
                    return problems[k], result, seconds, k
            k += 1
    return problems[active], result, seconds, active


def run(world: TabletopWorld, adapter, goal, goal_features: np.ndarray | None = None,
        planner: str = "fast-downward", timeout: float = 30.0, max_replans: int = MAX_REPLANS,
        max_steps: int | None = None, on_step=None, monitor: str = DEFAULT_MONITOR, obs_noise: float = 0.0,
        noise_seed: int = 0, failure_memory: str = DEFAULT_FAILURE_MEMORY) -> ExecutionReport:
    """Plan from the world's current scene to the goal, execute, monitor and replan.

    `goal`: a `planning.goals.Goal` (or towers, as index tuples); `goal_features`: the
    settled goal configuration, needed to judge a goal scene (unused for towers).
    `obs_noise` (m): what the domain sees (encoder and monitor) is the scene with Gaussian
    noise on every position (and on the yaw, `noisy_observation`); the skills act and
    success is judged on the true poses. `max_steps`: executed actions before the run stops
    (default: MAX_STEPS, or MAX_STEPS_PER_BLOCK per block in bigger scenes)."""
    rng = np.random.default_rng(noise_seed)

    def observe():
        true = world.observe()
        return noisy_observation(true, obs_noise, rng) if obs_noise > 0 else true

    if monitor not in MONITORS:
        raise ValueError(f"unknown monitor {monitor!r}; expected one of {MONITORS}")
    if failure_memory not in FAILURE_MEMORIES:
        raise ValueError(f"unknown failure memory {failure_memory!r}; expected one of {FAILURE_MEMORIES}")
    goal = Goal.of(goal)
    if goal_features is not None and (isinstance(goal_features, str) or np.ndim(goal_features) != 2):
        raise TypeError("run(world, adapter, goal, goal_features, planner, ...): goal_features is the (N, 9) "
                        "goal configuration or None")
    if goal.scene is not None and goal_features is None:
        raise ValueError("a goal scene needs its features (goal_features) to judge success")
    report = ExecutionReport(status="not-reached", success=False, symbolic_success=False)
    features = observe()
    if max_steps is None:
        max_steps = max(MAX_STEPS, MAX_STEPS_PER_BLOCK * len(features))
    executed = 0
    exec_start = None
    failed: dict[frozenset, set] = {}  # observed atoms -> ground actions whose outcome broke the plan there
    # (name, args) of a step whose outcome broke the plan -> the atoms naming its objects that
    # were the same every time it did (the first failure's local context, narrowed by each next one)
    in_context: dict[tuple, dict] = {}
    # with "predicted": the same, for the context the plan predicted the step to run in
    in_predicted: dict[tuple, dict] = {}
    # (observed atoms at a plan's start, the plan) of an attempt that failed -> the steps of it
    # whose outcome differed from the prediction: (step, problem, atoms before it, its objects)
    failed_attempts: dict[tuple, list] = {}

    def ban(key, ctx, where=in_context):  # a step banned in `ctx`; banned again, only where both contexts agree
        seen = where.get(key)
        where[key] = ctx if seen is None else {a: v for a, v in seen.items() if ctx.get(a) == v}

    def plan_around_failures():
        if failure_memory in ("context", "own", "repeats", "predicted"):
            banned = sorted({(name, args, tuple(sorted(ctx.items())))
                             for memory in (in_context, in_predicted) for (name, args), ctx in memory.items()})
        else:
            banned = sorted(failed.get(frozenset(adapter.atoms(features)), ()))
        problem, result, seconds, fallback = plan_preferred(adapter, features, planner, timeout, banned)
        if banned and result.status == "unsolvable":  # only through what failed: try it again
            problem, result, more, fallback = plan_preferred(adapter, features, planner, timeout)
            seconds += more
        return problem, result, seconds, fallback

    repeats = failure_memory == "repeats"
    for attempt in range(max_replans + 1):
        if attempt == 0 and adapter.goal_holds(adapter.atoms(features)):
            # met at the start: nothing to do (the planner's goal may ask more than the run holds
            # to: planning.learned's stop_literals), as after any step that meets it
            report.plans.append([])
            report.planning_seconds.append(0.0)
            break
        problem, result, seconds, fallback = plan_around_failures()
        signature = (frozenset(adapter.atoms(features)), tuple(pretty(result))) if repeats else None
        if repeats and result.status == "solved" and signature in failed_attempts:
            # the same plan from the same scene as an attempt that failed: the physics would
            # repeat it (a step that went otherwise, though the plan still applied after it,
            # led to the step that broke it, and that step's ban does not hold where the plan
            # predicts it). Ban the steps that went otherwise there too, and plan again.
            for key, attempt_problem, before, args in failed_attempts[signature]:
                ban(key, dict(local_context(attempt_problem, before, args)))
            problem, result, more, fallback = plan_around_failures()
            seconds += more
            signature = (frozenset(adapter.atoms(features)), tuple(pretty(result)))
        report.planning_seconds.append(seconds)
        if result.status != "solved":
            report.status = "no-plan" if result.status == "unsolvable" else "planner-failed"
            report.message = result.message
            break
        steps_text = pretty(result)
        report.plans.append(steps_text)
        if not result.actions:  # the goal holds symbolically already
            break
        try:  # the domain's own successor function, step by step, before the robot moves
            predictions = predicted_trajectory(problem, result.actions)
        except ValueError as err:  # a plan unified-planning's simulator rejects
            report.status, report.message = "planner-failed", f"invalid plan: {err}"
            break
        exec_start = exec_start or time.perf_counter()
        mismatch = table_full = blocks_lost = False
        went_otherwise = []  # the steps whose outcome was not the predicted one (failed_attempts)
        for k, step in enumerate(result.actions):
            if executed >= max_steps:
                report.message = f"stopped after {max_steps} executed actions"
                break
            predicted = predictions[k]
            before = frozenset(adapter.atoms(features))
            action = adapter.to_action(step, features)
            try:
                outcome = world.execute(action)
            except TableFullError as err:
                # the world refuses before anything moves; no other plan would free the table
                report.message = f"step {steps_text[k]} stopped: the table is full ({err})"
                table_full = True
                break
            executed += 1
            features = observe()
            lost = blocks_off_table(world, goal, len(features))
            if lost:  # the world moves no block that left the table: no plan can reach the goal now
                report.message = (f"step {steps_text[k]}: {', '.join(f'o{i}' for i in lost)} left the table "
                                  "(out of the arm's reach); the goal can no longer be reached")
                report.steps.append(StepRecord(steps_text[k], asdict(action), outcome.grasp_ok,
                                               sorted(predicted), sorted(adapter.atoms(features)), False, False))
                if on_step is not None:  # the step that lost them is shown too (a rendered run's last frame)
                    on_step(world)
                blocks_lost = True
                break
            observed = adapter.atoms(features)
            match = observed == predicted
            still_valid = match
            if not match and monitor == "plan":  # after the last step: does the goal hold?
                here = adapter.problem(features, fallback)
                still_valid = plan_reaches_goal(here, result.actions[k + 1:])
            elif not match and monitor in ("steps", "next"):
                # the goal is judged on what is observed at the end; "next" asks only whether the
                # next step applies, each time on what is observed then
                rest = result.actions[k + 1:] if monitor == "steps" else result.actions[k + 1:k + 2]
                still_valid = not rest or plan_applies(adapter.problem(features, fallback), rest)
            report.steps.append(StepRecord(steps_text[k], asdict(action), outcome.grasp_ok,
                                           sorted(predicted), sorted(observed), match, still_valid))
            if repeats and not match:
                went_otherwise.append(((step[0], tuple(step[1])), problem, set(before), step[1]))
            if on_step is not None:
                on_step(world)
            if adapter.goal_holds(observed):  # reached before the plan's end (an outcome it did not
                break                         # count on): the rest would only move blocks again
            if not still_valid:
                key = (step[0], tuple(step[1]))
                if failure_memory == "state":
                    failed.setdefault(before, set()).add(key)
                elif failure_memory in ("context", "repeats", "predicted") or (
                        failure_memory == "own" and own_outcome_differed(step, observed, predicted)):
                    ban(key, dict(local_context(problem, set(before), step[1])))
                if failure_memory == "predicted":  # and where the planner will look for it
                    expected = predictions[k - 1] if k > 0 else before  # the first step: as observed
                    ban(key, dict(local_context(problem, set(expected), step[1])), in_predicted)
                mismatch = True
                break
        else:  # every step ran and the goal does not hold (it would have stopped there): with
            mismatch = monitor in ("steps", "next")  # these trust a plan that may end short of the goal
        if repeats and mismatch:
            failed_attempts[signature] = went_otherwise
        if table_full or blocks_lost or not mismatch or executed >= max_steps or attempt == max_replans:
            break
        report.replans += 1
    if exec_start is not None:
        report.execution_seconds = time.perf_counter() - exec_start
    report.symbolic_success = adapter.goal_holds(adapter.atoms(observe()))
    report.success = goal.reached(world.observe(), goal_features)
    if report.success:  # physics is the judge, whatever the symbols or a last replan said
        report.status = "reached"
    return report


def blocks_off_table(world, goal: Goal, n_objects: int) -> list[int]:
    """The goal's blocks that have left the table (fallen to the floor), by the world's own
    test of what its skills can reach (`TabletopWorld.over_table`; a world without one loses
    nothing). Ground truth ends a run here as it judges one: such a goal is out of reach."""
    over_table = getattr(world, "over_table", None)
    if over_table is None:
        return []
    reachable = over_table()
    return [i for i in goal.blocks(n_objects) if not reachable[i]]


def atom_args(atom: str) -> tuple[str, ...]:
    """The objects an atom string names: 'r0(o1, o2)' -> ('o1', 'o2'); none without brackets."""
    inner = atom[atom.index("(") + 1:-1] if "(" in atom else ""
    return tuple(a.strip() for a in inner.split(",") if a.strip())


def own_outcome_differed(step, observed: set, predicted: set) -> bool:
    """Whether an atom naming only the step's objects came out other than predicted."""
    own = set(step[1])
    return any(set(atom_args(a)) <= own for a in observed ^ predicted)


def noisy_observation(features: np.ndarray, sigma: float, rng: np.random.Generator) -> np.ndarray:
    """Features with Gaussian noise of std `sigma` (m) on x, y, z and a rotation about the
    world z axis of std sigma / 0.125 rad (a long block's end then moves by about sigma)."""
    out = np.array(features, dtype=np.float64, copy=True)
    n = len(out)
    out[:, 2:5] += rng.normal(0.0, sigma, size=(n, 3))
    half = 0.5 * rng.normal(0.0, sigma / 0.125, size=n)  # half the yaw angle
    qz = np.stack([np.zeros(n), np.zeros(n), np.sin(half), np.cos(half)], axis=1)  # (N, 4) xyzw
    x1, y1, z1, w1 = qz.T
    x2, y2, z2, w2 = out[:, 5:9].T
    out[:, 5:9] = np.stack([w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
                            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2], axis=1)  # q_yaw * q
    return out


class ReferenceAdapter:
    """The hand-written domain over true predicates (planning.reference): `stack` and
    `put-down`, the goal from the towers or from the goal scene's features."""

    def __init__(self, goal, goal_features: np.ndarray | None = None):
        from planning import reference

        self._reference = reference
        self.goal = Goal.of(goal)
        self.towers = self.goal.towers
        if self.goal.scene is not None:
            if goal_features is None:
                raise ValueError("the reference domain needs the goal scene's features")
            self.goal_features = np.asarray(goal_features)
        else:
            self.goal_features = None  # towers: the goal does not depend on where they stand
        self.goal_atoms = reference.goal_atoms(self.towers, self.goal_features)

    def goal_holds(self, atoms: set[str]) -> bool:
        return self.goal_atoms <= atoms

    def problem(self, features, fallback: int = 0):
        """One action set (stack, put-down): no fallback."""
        if fallback != 0:
            return None
        return self._reference.reference_problem(features, self.towers, goal_features=self.goal_features)

    def atoms(self, features):
        return self._reference.observed_atoms(features)

    def to_action(self, step, features):
        name, args = step
        if name == "put-down":
            return Action.put_down(int(args[0][1:]), 0)
        if name == "stack":
            x, y = (int(a[1:]) for a in args)
            return Action(x, 0, y, 0)
        raise ValueError(f"the reference domain has no action {name!r}")
