"""Goals, the physical success test, and the reference domain planned and executed."""

import pytest

from perception.world import SHORT, TABLE_TOP_Z, TabletopWorld
from planning import execute, goals

Z = TABLE_TOP_Z


def test_parse_goal_and_its_errors():
    assert goals.parse_goal(["o2 o0 o3", "o1 o4"], 5) == [(2, 0, 3), (1, 4)]
    with pytest.raises(goals.GoalError, match="unknown object 'o7'"):
        goals.parse_goal(["o1 o7"], 4)
    with pytest.raises(goals.GoalError, match="twice"):
        goals.parse_goal(["o1 o2", "o3 o1"], 4)
    assert goals.parse_goal(["o1"], 4) == [(1,)]  # a one-block tower: o1 on the table
    with pytest.raises(goals.GoalError, match="no goal"):
        goals.parse_goal([], 4)


def test_scene_json_round_trip_and_errors():
    scene = goals.random_scene(4, seed=3)
    assert goals.Scene.from_json(scene.to_json()) == scene
    with pytest.raises(goals.GoalError):
        goals.Scene.from_json({"types": ["short", "cube"], "positions": [[0, 0, 0], [1, 1, 1]]})


@pytest.mark.sim
def test_goal_scene_stands_and_success_test_reads_it():
    scene = goals.random_scene(4, seed=1)
    towers = [(2, 0), (3, 1)]
    with TabletopWorld() as world:
        features = goals.build_goal_scene(world, scene, towers)
    assert goals.towers_stand(features, towers)
    assert not goals.towers_stand(features, [(0, 2)])  # the other order does not hold
    assert goals.min_moves(features, towers) == 0


@pytest.mark.sim
def test_reference_domain_builds_a_three_block_tower():
    scene = goals.Scene((SHORT, SHORT, SHORT), ((0.6, -0.3, Z + 0.025), (0.75, 0.0, Z + 0.025), (0.6, 0.3, Z + 0.025)))
    towers = [(1, 2, 0)]
    with TabletopWorld() as world:
        world.place(scene.types, scene.positions)
        world.settle()
        report = execute.run(world, execute.ReferenceAdapter(towers), towers)
        final = world.observe()
    assert report.status == "reached" and report.success and report.symbolic_success
    assert report.plans[0] == ["stack(o2, o1)", "stack(o0, o2)"]
    assert all(step.match for step in report.steps)
    assert goals.towers_stand(final, towers)


@pytest.mark.sim
def test_reference_domain_unstacks_before_restacking():
    # o1 starts on o0; the goal wants o0 on o1: o1 must first go to the table.
    scene = goals.Scene((SHORT, SHORT, SHORT), ((0.6, -0.3, Z + 0.025), (0.6, -0.3, Z + 0.075), (0.7, 0.3, Z + 0.025)))
    towers = [(1, 0)]
    with TabletopWorld() as world:
        world.place(scene.types, scene.positions)
        world.settle()
        report = execute.run(world, execute.ReferenceAdapter(towers), towers)
    assert report.success, report.to_json()
    assert report.plans[0][0] == "put-down(o1)"
