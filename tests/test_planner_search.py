"""The planner's search configuration is the caller's to choose, and benchmarks.planner_search
compares configurations on the same problems."""

import json

import pytest

from benchmarks import planner_search
from planning import planner

pytestmark = pytest.mark.sim


def one_pick_problem(cost: int | None = None):
    """Pick block b (the goal: b held); with `cost`, the pick costs that much."""
    import unified_planning.shortcuts as up
    from unified_planning.model.metrics import MinimizeActionCosts

    block = up.UserType("block")
    held = up.Fluent("held", up.BoolType(), b=block)
    problem = up.Problem("one-pick")
    problem.add_fluent(held, default_initial_value=False)
    b = up.Object("b", block)
    problem.add_object(b)
    pick = up.InstantaneousAction("pick", x=block)
    pick.add_effect(held(pick.parameter("x")), True)
    problem.add_action(pick)
    problem.add_goal(held(b))
    if cost is not None:
        problem.add_quality_metric(MinimizeActionCosts({pick: cost}))
    return problem


def test_a_given_search_configuration_reaches_fast_downward():
    problem = one_pick_problem()
    assert planner.plan(problem).status == "solved"
    # a configuration Fast Downward cannot parse: the call fails, so the argument was used
    assert planner.plan(problem, search="no_such_search()").status == "error"


def test_searches_are_compared_on_the_same_problems(tmp_path):
    argv = ["--objects", "3", "--problems", "2", "--families", "stacked-towers",
            "--searches", "lazy-w3", "staged", "--out", str(tmp_path)]
    assert planner_search.main(argv) == 0
    result = json.loads((tmp_path / "planner_search.json").read_text())
    rows = result["rows"]
    assert len(rows) == 4 and {r["search"] for r in rows} == {"lazy-w3", "staged"}
    by_search = {s: [r["seed"] for r in rows if r["search"] == s] for s in ("lazy-w3", "staged")}
    assert by_search["lazy-w3"] == by_search["staged"]  # the same problems for every search
    first, second = result["summary"]
    assert first["search"] == "lazy-w3" and first["length_ratio_median"] == 1.0  # the baseline against itself
    assert first["solved"] == second["solved"] == 1.0
    text = (tmp_path / "planner_search.md").read_text()
    assert "| stacked-towers | 3 | staged | 2 | 100% |" in text
    assert "- `staged`: lazy-w1 for half the time limit" in text  # planning.solve's own stages, named as such


def test_bad_input_is_one_line_and_exit_2(capsys):
    assert planner_search.main(["--objects", "11"]) == 2
    assert capsys.readouterr().err.count("\n") == 1


def test_a_planning_call_leaves_the_problem_as_it_was_and_a_changed_problem_is_seen_anew():
    """solve() computes the problem's kind once per call (unified-planning recomputes it on
    every access); afterwards the problem is a plain Problem again, and a change made after
    one call (here: action costs) reaches the next."""
    import unified_planning.shortcuts as up
    from unified_planning.model.metrics import MinimizeActionCosts

    block = up.UserType("block")
    held = up.Fluent("held", up.BoolType(), b=block)
    problem = up.Problem("two-picks")
    problem.add_fluent(held, default_initial_value=False)
    a, b = up.Object("a", block), up.Object("b", block)
    problem.add_objects([a, b])
    pick = up.InstantaneousAction("pick", x=block)
    pick.add_effect(held(pick.parameter("x")), True)
    both = up.InstantaneousAction("pick-both")
    both.add_effect(held(a), True)
    both.add_effect(held(b), True)
    problem.add_actions([pick, both])
    problem.add_goal(held(a))
    problem.add_goal(held(b))
    before = problem.kind
    assert planner.plan(problem).status == "solved"
    assert type(problem) is up.Problem and not hasattr(problem, "_known_kind")
    assert problem.kind == before
    problem.add_quality_metric(MinimizeActionCosts({pick: 1, both: 5}))
    assert problem.kind.has_actions_cost() and not before.has_actions_cost()
    result = planner.plan(problem)  # lazy A* on the costs: two picks (2) beat pick-both (5)
    assert result.status == "solved" and [name for name, _ in result.actions] == ["pick", "pick"]


def test_costed_planning_tries_w1_over_every_action_set_before_w3(monkeypatch):
    """With action costs, plan_preferred gives each action set the w = 1 search for its share
    of the time limit, in order of preference, before the w = 3 search gets any (w = 1's plans
    are shorter); a set proven unsolvable is not tried again, and the set that gave the plan
    is the adapter's active one, which executes it."""
    from planning import execute

    class ThreeSets:  # the adapter interface plan_preferred uses
        active = None

        def problem(self, features, fallback=0):
            if fallback >= 3:
                return None
            self.active = fallback
            p = one_pick_problem(cost=3)
            p.name = f"set{fallback}"
            return p

    outcomes = {("set0", planner.COST_SEARCH): "timeout", ("set1", planner.COST_SEARCH): "unsolvable",
                ("set2", planner.COST_SEARCH): "timeout", ("set0", planner.GREEDIER_COST_SEARCH): "timeout",
                ("set2", planner.GREEDIER_COST_SEARCH): "solved"}
    calls = []

    def fake_plan(problem, name, limit, search):
        calls.append((problem.name, search, limit))
        return planner.PlanResult(outcomes[(problem.name, search)], planner=name, time_s=1.0)

    monkeypatch.setattr(execute, "plan", fake_plan)
    adapter = ThreeSets()
    problem, result, seconds, k = execute.plan_preferred(adapter, None, timeout=10.0)
    w1, w3 = 10.0 * planner.COST_SEARCH_SHARE, 10.0 * (1 - planner.COST_SEARCH_SHARE)
    assert calls == [("set0", planner.COST_SEARCH, w1), ("set1", planner.COST_SEARCH, w1),
                     ("set2", planner.COST_SEARCH, w1), ("set0", planner.GREEDIER_COST_SEARCH, w3),
                     ("set2", planner.GREEDIER_COST_SEARCH, w3)]
    assert result.solved and k == 2 and problem.name == "set2" and adapter.active == 2 and seconds == 5.0
    # a given search configuration is one stage, for the whole limit
    assert planner.search_stages(one_pick_problem(cost=3), timeout=10.0, search="x") == [("x", 10.0)]
