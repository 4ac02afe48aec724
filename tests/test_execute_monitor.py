"""planning.execute.run's monitor: a run stops as soon as the observed symbols meet the goal,
even where a step's outcome differed from the plan's prediction and steps are left; the
"steps" monitor goes on while the rest of the plan applies and judges the goal on what it
observes."""

from types import SimpleNamespace

import numpy as np
import pytest

from perception.world import Action
from planning import execute
from planning.goals import Goal
from planning.planner import PlanResult


class CountingWorld:
    """A world whose observation counts the actions executed in it (feature 0 of object 0)."""

    def __init__(self):
        self.executed = []

    def observe(self):
        return np.array([[float(len(self.executed))] + [0.0] * 8])

    def execute(self, action):
        self.executed.append(action)
        return SimpleNamespace(grasp_ok=True)


class StepAdapter:
    """Symbols: 'start', then 'surprise' after the first action (the plan predicted 'step-1')
    and the goal holds there already; the plan has a second step that would undo it."""

    def atoms(self, features):
        return {"start"} if features[0, 0] == 0 else {"surprise", "goal"}

    def goal_holds(self, atoms):
        return "goal" in atoms

    def problem(self, features, fallback=0):
        return None

    def to_action(self, step, features):
        return Action.put_down(0, 0)


def test_run_stops_once_the_goal_holds_before_the_plan_ends(monkeypatch):
    plan = PlanResult("solved", actions=[("first", ("o0",)), ("second", ("o0",))])
    monkeypatch.setattr(execute, "plan_preferred", lambda *a, **k: (None, plan, 0.1, 0))
    monkeypatch.setattr(execute, "predicted_trajectory", lambda problem, actions: [{"step-1"}, {"goal"}])
    monkeypatch.setattr(execute, "plan_reaches_goal", lambda problem, steps: True)  # the rest "still works"
    monkeypatch.setattr(execute, "plan_applies", lambda problem, steps: True)
    monkeypatch.setattr(Goal, "reached", lambda self, features, goal_features=None: True)
    world = CountingWorld()
    report = execute.run(world, StepAdapter(), Goal(towers=((0,),)))
    assert len(world.executed) == 1 and [s.step for s in report.steps] == ["first(o0)"]
    assert report.success and report.symbolic_success and report.replans == 0


def test_run_moves_nothing_where_the_goal_holds_at_the_start(monkeypatch):
    """A goal the observed symbols meet at the start is not planned for, even where the
    planner's goal asks more than the run holds to (planning.learned's stop_literals)."""
    plan = PlanResult("solved", actions=[("first", ("o0",))])
    monkeypatch.setattr(execute, "plan_preferred", lambda *a, **k: (None, plan, 0.1, 0))
    monkeypatch.setattr(Goal, "reached", lambda self, features, goal_features=None: True)

    class MetAdapter(StepAdapter):
        def atoms(self, features):
            return {"goal"}

    world = CountingWorld()
    report = execute.run(world, MetAdapter(), Goal(towers=((0,),)))
    assert world.executed == [] and report.plans == [[]] and report.success and report.symbolic_success


class BlocksWorld(CountingWorld):
    """A CountingWorld of `n` blocks whose observation never changes."""

    def __init__(self, n):
        super().__init__()
        self.n = n

    def observe(self):
        return np.zeros((self.n, 9))


class SameAdapter(StepAdapter):
    """Symbols that never change and never meet the goal: every step goes as planned."""

    def atoms(self, features):
        return {"start"}

    def goal_holds(self, atoms):
        return False


def test_a_plan_that_never_ends_stops_at_the_step_budget_which_grows_with_the_scene(monkeypatch):
    plan = PlanResult("solved", actions=[("step", ("o0",))] * 100)
    monkeypatch.setattr(execute, "plan_preferred", lambda *a, **k: (None, plan, 0.1, 0))
    monkeypatch.setattr(execute, "predicted_trajectory", lambda problem, actions: [{"start"}] * len(actions))
    monkeypatch.setattr(Goal, "reached", lambda self, features, goal_features=None: False)
    executed = {}
    for n in (2, 6, 10):
        world = BlocksWorld(n)
        report = execute.run(world, SameAdapter(), Goal(towers=((0,),)))
        executed[n] = len(world.executed)
        assert not report.success and report.message == f"stopped after {executed[n]} executed actions"
    assert executed[2] == executed[6] == execute.MAX_STEPS
    assert executed[10] == execute.MAX_STEPS_PER_BLOCK * 10 > execute.MAX_STEPS
    world = BlocksWorld(10)
    execute.run(world, SameAdapter(), Goal(towers=((0,),)), max_steps=3)  # or what the caller says
    assert len(world.executed) == 3


class SideAtomAdapter(StepAdapter):
    """After action k the scene reads {'seen-k'} (the plan predicted {'predicted-k'}: an atom
    beyond the moved pair came out otherwise); the goal holds once `goal_after` actions ran."""

    def __init__(self, goal_after):
        self.goal_after = goal_after

    def atoms(self, features):
        k = int(features[0, 0])
        return {f"seen-{k}"} | ({"goal"} if k >= self.goal_after else set())


def _two_step_run(monkeypatch, monitor, goal_after, plans_seen):
    plan = PlanResult("solved", actions=[("first", ("o0",)), ("second", ("o0",))])

    def plan_preferred(*args, **kwargs):
        plans_seen.append(kwargs.get("banned", args[4] if len(args) > 4 else ()))
        return None, plan, 0.1, 0

    monkeypatch.setattr(execute, "plan_preferred", plan_preferred)
    monkeypatch.setattr(execute, "predicted_trajectory", lambda problem, actions: [{"predicted-1"}, {"goal"}])
    # the domain's prediction from the observed state: the rest applies, but misses the goal
    monkeypatch.setattr(execute, "plan_reaches_goal", lambda problem, steps: False)
    monkeypatch.setattr(execute, "plan_applies", lambda problem, steps: True)
    monkeypatch.setattr(execute, "local_context", lambda problem, atoms, args: ())
    monkeypatch.setattr(Goal, "reached", lambda self, features, goal_features=None: features[0, 0] >= goal_after)
    world = CountingWorld()
    return world, execute.run(world, SideAtomAdapter(goal_after), Goal(towers=((0,),)), monitor=monitor,
                              max_replans=1)


def test_steps_monitor_trusts_the_observed_goal_over_the_predicted_side_atoms(monkeypatch):
    world, report = _two_step_run(monkeypatch, "steps", goal_after=2, plans_seen=[])
    assert [s.step for s in report.steps] == ["first(o0)", "second(o0)"]  # went on after the mismatch
    assert report.steps[0].plan_still_valid and report.success and report.replans == 0
    world, report = _two_step_run(monkeypatch, "plan", goal_after=2, plans_seen=[])
    assert not report.steps[0].plan_still_valid and report.replans == 1  # "plan" stopped and replanned


def test_steps_monitor_replans_without_a_ban_when_the_plan_ends_short_of_the_goal(monkeypatch):
    plans_seen = []
    world, report = _two_step_run(monkeypatch, "steps", goal_after=3, plans_seen=plans_seen)
    assert report.replans == 1 and len(world.executed) == 3  # replanned; the new plan's first step reached it
    assert report.success
    assert plans_seen == [[], []]  # no step was banned: none was shown to have failed


class NamedAtomAdapter(StepAdapter):
    """After the first action the scene reads `after` (the plan predicted nothing there);
    the goal holds once two actions ran."""

    def __init__(self, after):
        self.after = after

    def atoms(self, features):
        k = int(features[0, 0])
        return (set(self.after) if k == 1 else set()) | ({"goal"} if k >= 2 else set())


@pytest.mark.parametrize("after, banned", [({"r0(o1, o2)"}, False), ({"b0(o0)"}, True)])
def test_own_failure_memory_bans_only_a_step_whose_own_outcome_differed(monkeypatch, after, banned):
    plan = PlanResult("solved", actions=[("first", ("o0",)), ("second", ("o0",))])
    seen = []

    def plan_preferred(adapter, features, planner, timeout, banned=()):
        seen.append(banned)
        return None, plan, 0.1, 0

    monkeypatch.setattr(execute, "plan_preferred", plan_preferred)
    monkeypatch.setattr(execute, "predicted_trajectory", lambda problem, actions: [set(), {"goal"}])
    monkeypatch.setattr(execute, "plan_applies", lambda problem, steps: False)  # the rest no longer applies
    monkeypatch.setattr(execute, "local_context", lambda problem, atoms, args: (("b0(o0)", False),))
    monkeypatch.setattr(Goal, "reached", lambda self, features, goal_features=None: True)
    report = execute.run(CountingWorld(), NamedAtomAdapter(after), Goal(towers=((0,),)), monitor="steps",
                         failure_memory="own", max_replans=1)
    assert report.replans == 1 and seen[0] == []
    # a side atom (o1 and o2 are not the step's objects) bans nothing; its own atom bans the step
    assert seen[1] == ([("first", ("o0",), (("b0(o0)", False),))] if banned else [])


def test_next_monitor_checks_only_the_next_step_on_what_is_observed(monkeypatch):
    """After a mismatch the domain says the next step applies but a later one does not (its
    precondition depends on a predicted side atom): "next" goes on and reaches the goal,
    "steps" stops there and replans."""
    plan = PlanResult("solved", actions=[("first", ("o0",)), ("second", ("o0",)), ("third", ("o0",))])
    monkeypatch.setattr(execute, "plan_preferred", lambda *a, **k: (None, plan, 0.1, 0))
    monkeypatch.setattr(execute, "predicted_trajectory", lambda problem, actions: [{"p-1"}, {"p-2"}, {"goal"}])
    checked = []

    def plan_applies(problem, steps):
        checked.append([s[0] for s in steps])
        return len(steps) <= 1  # each step applies on its own; the whole rest does not

    monkeypatch.setattr(execute, "plan_applies", plan_applies)
    monkeypatch.setattr(execute, "local_context", lambda problem, atoms, args: ())
    monkeypatch.setattr(Goal, "reached", lambda self, features, goal_features=None: features[0, 0] >= 3)
    world = CountingWorld()
    report = execute.run(world, SideAtomAdapter(goal_after=3), Goal(towers=((0,),)), monitor="next", max_replans=1)
    assert [s.step for s in report.steps] == ["first(o0)", "second(o0)", "third(o0)"]
    assert report.success and report.replans == 0
    assert checked == [["second"], ["third"]]  # one step ahead, from each observed state
    checked.clear()
    world = CountingWorld()
    report = execute.run(world, SideAtomAdapter(goal_after=3), Goal(towers=((0,),)), monitor="steps", max_replans=1)
    assert not report.steps[0].plan_still_valid and report.replans == 1


class FallingWorld(BlocksWorld):
    """Two blocks; the first action throws `falls` off the table (TabletopWorld.over_table)."""

    def __init__(self, falls):
        super().__init__(2)
        self.falls = falls

    def over_table(self):
        return np.array([not (self.executed and i == self.falls) for i in range(self.n)])


@pytest.mark.parametrize("falls, stops", [(0, True), (1, False)])
def test_a_run_ends_when_a_block_of_the_goal_leaves_the_table(monkeypatch, falls, stops):
    plan = PlanResult("solved", actions=[("first", ("o0",)), ("second", ("o0",))])
    monkeypatch.setattr(execute, "plan_preferred", lambda *a, **k: (None, plan, 0.1, 0))
    monkeypatch.setattr(execute, "predicted_trajectory", lambda problem, actions: [{"start"}, {"start"}])
    monkeypatch.setattr(Goal, "reached", lambda self, features, goal_features=None: False)
    world = FallingWorld(falls)
    shown = []
    report = execute.run(world, SameAdapter(), Goal(towers=((0,),)), max_replans=2,
                         on_step=lambda w: shown.append(len(w.executed)))
    assert shown == list(range(1, len(world.executed) + 1))  # every executed step is shown
    if stops:  # o0 is in the goal: one step, no replan, and the message says why
        assert len(world.executed) == 1 and report.replans == 0
        assert "o0 left the table" in report.message and not report.success
    else:  # o1 is not: the run goes on (replans after the plan ends short of the goal)
        assert len(world.executed) == 6 and report.replans == 2 and "left the table" not in report.message


class CyclingWorld(CountingWorld):
    """A scene that two actions bring back to where it started (feature 0: executed % 2)."""

    def observe(self):
        return np.array([[float(len(self.executed) % 2)] + [0.0] * 8])


class CyclingAdapter(StepAdapter):
    def atoms(self, features):
        return {"start"} if features[0, 0] == 0 else {"went-otherwise"}


@pytest.mark.parametrize("memory", ["repeats", "context"])
def test_a_plan_that_repeats_a_failed_attempt_bans_the_steps_that_went_otherwise(monkeypatch, memory):
    """The same plan from the same observed atoms as an attempt that failed would fail again:
    with the "repeats" memory its steps whose outcome was not the predicted one are banned
    (each in its context) and the loop plans again; the default "context" memory does not."""
    plan = PlanResult("solved", actions=[("first", ("o0",)), ("second", ("o0",))])
    seen = []

    def plan_preferred(adapter, features, planner, timeout, banned=()):
        seen.append(list(banned))
        return None, plan, 0.1, 0

    monkeypatch.setattr(execute, "plan_preferred", plan_preferred)
    monkeypatch.setattr(execute, "predicted_trajectory", lambda problem, actions: [{"as-predicted"}, {"goal"}])
    monkeypatch.setattr(execute, "plan_applies", lambda problem, steps: True)  # the plan goes on after a mismatch
    monkeypatch.setattr(execute, "local_context", lambda problem, atoms, args: (("b0(o0)", False),))
    monkeypatch.setattr(Goal, "reached", lambda self, features, goal_features=None: False)
    report = execute.run(CyclingWorld(), CyclingAdapter(), Goal(towers=((0,),)), monitor="next",
                         failure_memory=memory, max_replans=1)
    assert report.replans == 1 and seen[0] == [] and seen[1] == []  # the first repeat is not known yet
    if memory == "repeats":
        context = (("b0(o0)", False),)
        assert seen[2] == [("first", ("o0",), context), ("second", ("o0",), context)] and len(seen) == 3
    else:
        assert len(seen) == 2


class ThreeStateAdapter(StepAdapter):
    """Symbols 'start', then 'seen-1', 'seen-2' after one and two actions: each step goes otherwise
    than the plan predicts ('said-1', 'said-2')."""

    def atoms(self, features):
        return [{"start"}, {"seen-1"}, {"seen-2"}][min(int(features[0, 0]), 2)]

    def goal_holds(self, atoms):
        return False


@pytest.mark.parametrize("memory", ["predicted", "context"])
def test_a_step_that_broke_the_plan_is_banned_where_the_plan_predicted_it_too(monkeypatch, memory):
    """The first step goes otherwise and the plan goes on (the next step applies); the second
    step breaks it. "predicted" bans the second step both in the context observed before it
    and in the one the plan predicted there (where the next plan would meet it again);
    "context" in the observed one alone."""
    plan = PlanResult("solved", actions=[("first", ("o0",)), ("second", ("o0",)), ("third", ("o0",))])
    seen = []

    def plan_preferred(adapter, features, planner, timeout, banned=()):
        seen.append(list(banned))
        return None, plan, 0.1, 0

    monkeypatch.setattr(execute, "plan_preferred", plan_preferred)
    monkeypatch.setattr(execute, "predicted_trajectory", lambda problem, actions: [{"said-1"}, {"said-2"}, {"goal"}])
    monkeypatch.setattr(execute, "plan_applies", lambda problem, steps: steps[0][0] != "third")
    # the context of a step: every atom of the state it ran in, true
    monkeypatch.setattr(execute, "local_context", lambda problem, atoms, args: tuple((a, True) for a in sorted(atoms)))
    monkeypatch.setattr(Goal, "reached", lambda self, features, goal_features=None: False)
    report = execute.run(CountingWorld(), ThreeStateAdapter(), Goal(towers=((0,),)), monitor="next",
                         failure_memory=memory, max_replans=1)
    assert report.replans == 1 and seen[0] == []
    observed, predicted = ("second", ("o0",), (("seen-1", True),)), ("second", ("o0",), (("said-1", True),))
    assert seen[1] == ([predicted, observed] if memory == "predicted" else [observed])
