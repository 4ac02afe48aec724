"""Rearrangement with the reference domain: unstacking (put-down), stacked starts, goal scenes."""

import json

import numpy as np
import pytest

from perception.world import SHORT, TABLE_TOP_Z, TableFullError, TabletopWorld
from planning import execute, goals, solve

Z = TABLE_TOP_Z
ON_TABLE, ON_SHORT = Z + 0.025, Z + 0.076  # block centres: on the table, on a short block (1 mm of air)


def features(types, positions) -> np.ndarray:
    """Hand-made (N, 9) features: upright blocks at the given centres."""
    out = np.zeros((len(types), 9))
    for i, (t, p) in enumerate(zip(types, positions)):
        out[i, t] = 1.0
        out[i, 2:5] = p
        out[i, 8] = 1.0
    return out


def write_scene(path, types, positions):
    path.write_text(json.dumps({"types": list(types), "positions": [list(p) for p in positions]}))
    return str(path)


def solve_ref(tmp_path, *argv):
    out = tmp_path / "out"
    code = solve.main(["--reference", "--execute", *argv, "--out", str(out)])
    report = json.loads((out / "report.json").read_text()) if (out / "report.json").exists() else None
    return code, report


def one_line_error(capsys) -> str:
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and "\n" not in err, err
    return err


# --- Goal, without a simulator ------------------------------------------------------------

S3 = ("short",) * 3
START = ((0.6, -0.3, ON_TABLE), (0.6, -0.3, Z + 0.075), (0.8, 0.2, ON_TABLE))  # o1 on o0; o2 on the table


def test_goal_scene_is_reached_when_the_resting_relations_are_equal():
    goal_scene = goals.Scene((SHORT,) * 3, START)
    goal = goals.Goal(scene=goal_scene)
    goal_f = features((SHORT,) * 3, START)
    elsewhere = features((SHORT,) * 3, ((0.9, 0.3, ON_TABLE), (0.9, 0.3, Z + 0.075), (0.55, -0.1, ON_TABLE)))
    assert goal.reached(goal_f, goal_f) and goal.reached(elsewhere, goal_f)  # where on the table does not matter
    o1_on_o2 = features((SHORT,) * 3, ((0.6, -0.3, ON_TABLE), (0.8, 0.2, Z + 0.075), (0.8, 0.2, ON_TABLE)))
    flat = features((SHORT,) * 3, ((0.6, -0.3, ON_TABLE), (0.7, 0.0, ON_TABLE), (0.8, 0.2, ON_TABLE)))
    assert not goal.reached(o1_on_o2, goal_f) and not goal.reached(flat, goal_f)
    assert goal.min_moves(flat, goal_f) == 1 and goal.min_moves(o1_on_o2, goal_f) == 1
    assert goal.to_json() == "scene"
    with pytest.raises(ValueError, match="goal_features"):
        goal.reached(flat)


def test_tower_goals_and_one_block_towers():
    start = features((SHORT,) * 3, START)
    assert goals.Goal(towers=((0, 1),)).reached(start)
    assert not goals.Goal(towers=((1, 0),)).reached(start)
    assert not goals.Goal(towers=((1,),)).reached(start)  # o1 is on o0, not on the table
    assert goals.Goal(towers=((0,), (2,))).reached(start)
    assert goals.Goal(towers=[(1,)]).min_moves(start) == 1
    assert goals.Goal(towers=((2, 1, 0),)).min_moves(start) == 2
    assert goals.Goal(towers=[[2, 1]]).to_json() == [["o2", "o1"]]
    for bad in (dict(), dict(towers=((0, 1),), scene=goals.Scene((SHORT,) * 3, START))):
        with pytest.raises(ValueError):
            goals.Goal(**bad)


def test_distances_and_the_5cm_share():
    goal_f = features((SHORT,) * 3, START)
    final = goal_f.copy()
    final[1, 2:5] += (0.03, 0.04, 0.0)  # 5 cm: still within
    final[2, 2:5] += (0.0, 0.1, 0.0)
    d = goals.Goal(towers=((0, 1),)).distances(final, goal_f)
    assert d["per_object_m"] == {"o0": 0.0, "o1": 0.05, "o2": 0.1}
    assert d["within_5cm"] == pytest.approx(2 / 3) and d["max_m"] == 0.1


def test_goal_positions_put_lifted_bystanders_on_the_table():
    # o1 stands on o0; the goal moves o0 onto o2, so o1 (in no tower) goes to the table.
    scene = goals.Scene((SHORT,) * 3, START)
    positions = goals.goal_positions(scene, [(2, 0)], seed=0)
    assert positions[1, 2] == pytest.approx(ON_TABLE)
    assert np.abs(positions[1, :2] - positions[2, :2]).max() > 0.05  # clear of the tower
    assert goals.lifted(scene) == [1]
    stacked = goals.random_scene(5, 3, start="stacked")
    assert stacked == goals.random_scene(5, 3, start="stacked") and goals.lifted(stacked)
    assert goals.random_scene(5, 3).types == stacked.types
    assert goals.random_scene(5, 3, start="flat") == goals.random_scene(5, 3) and not goals.lifted(goals.random_scene(5, 3))
    tower = goals.random_scene(5, 3, start="tower")
    assert tower.types == stacked.types and goals.lifted(tower) == [1, 2, 3, 4]  # o0 at the bottom
    with pytest.raises(goals.GoalError, match="unknown start"):
        goals.random_scene(5, 3, start="piles")


def test_scene_json_refuses_non_finite_numbers():
    with pytest.raises(goals.GoalError, match="finite"):
        goals.Scene.from_json({"types": ["short", "short"], "positions": [[0.6, 0, 0.725], [0.7, 0, float("nan")]]})


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--objects", "3", "--goal", "o0 o1", "--goal-scene", "g.json"], "not both"),
        (["--objects", "3"], "no goal"),
        (["--objects", "3", "--goal", "o0 o1", "--timeout", "0"], "--timeout"),
        (["--objects", "3", "--goal", "o0 o1", "--timeout", "nan"], "--timeout"),
        (["--objects", "3", "--goal", "o0 o1", "--max-replans", "-1"], "--max-replans"),
    ],
)
def test_bad_flags_exit_2_with_one_line(tmp_path, capsys, argv, message):
    code, _ = solve_ref(tmp_path, *argv)
    assert code == solve.EXIT_BAD_INPUT
    assert message in one_line_error(capsys)


# --- through planning.solve, in the simulator ----------------------------------------------


@pytest.mark.sim
def test_sussman_anomaly(tmp_path):
    # o2 on o0, o1 on the table; the goal: o1 on o2, o0 on o1 (o2 at the bottom)
    scene = write_scene(tmp_path / "s.json", S3, [(0.6, -0.2, ON_TABLE), (0.75, 0.2, ON_TABLE), (0.6, -0.2, ON_SHORT)])
    code, report = solve_ref(tmp_path, "--scene", scene, "--goal", "o2 o1 o0")
    assert code == solve.EXIT_REACHED, report
    assert report["success"] and report["plans"][0][0] == "put-down(o2)"
    assert report["goal"] == [["o2", "o1", "o0"]] and report["min_moves"] == 3


@pytest.mark.sim
def test_reversal_of_a_three_tower(tmp_path):
    scene = write_scene(tmp_path / "s.json", S3, [(0.7, 0.0, ON_TABLE), (0.7, 0.0, ON_SHORT), (0.7, 0.0, Z + 0.127)])
    code, report = solve_ref(tmp_path, "--scene", scene, "--goal", "o2 o1 o0")
    assert code == solve.EXIT_REACHED, report
    final = np.array(report["final_positions"])
    assert final[2, 2] == pytest.approx(ON_TABLE, abs=2e-3) and final[0, 2] > final[1, 2] > final[2, 2]


@pytest.mark.sim
def test_one_block_tower_puts_the_block_on_the_table(tmp_path):
    scene = write_scene(tmp_path / "s.json", S3, [(0.6, -0.2, ON_TABLE), (0.6, -0.2, ON_SHORT), (0.8, 0.2, ON_TABLE)])
    code, report = solve_ref(tmp_path, "--scene", scene, "--goal", "o1")
    assert code == solve.EXIT_REACHED, report
    assert report["plans"][0] == ["put-down(o1)"]
    final = np.array(report["final_positions"])
    assert final[1, 2] == pytest.approx(ON_TABLE, abs=2e-3)
    assert np.abs(final[0] - (0.6, -0.2, ON_TABLE)).max() < 0.01  # o0 stays where it was


@pytest.mark.sim
def test_goal_scene_is_reached_with_distances(tmp_path):
    start = [(0.6, -0.3, ON_TABLE), (0.75, 0.0, ON_TABLE), (0.6, 0.3, ON_TABLE)]
    scene = write_scene(tmp_path / "start.json", S3, start)
    # the goal: o1 on o0 where o0 is, o2 where it is
    goal = write_scene(tmp_path / "goal.json", S3, [start[0], (0.6, -0.3, ON_SHORT), start[2]])
    code, report = solve_ref(tmp_path, "--scene", scene, "--goal-scene", goal)
    assert code == solve.EXIT_REACHED, report
    assert report["goal"] == "scene" and report["towers"] == [] and report["plans"][0] == ["stack(o1, o0)"]
    assert set(report["distances"]["per_object_m"]) == {"o0", "o1", "o2"}
    assert report["within_5cm"] == 1.0 and report["distances"]["max_m"] < 0.02
    assert np.array(report["goal_positions"])[1, 2] == pytest.approx(Z + 0.075, abs=2e-3)


@pytest.mark.sim
def test_stacked_start_with_a_tower_goal(tmp_path):
    # seed 3: piles o0(long) o1 o4 and o2 o3; the tower o3 o2 o0 leaves o1 and o4, which stood
    # on o0, on the table in the goal scene
    code, report = solve_ref(tmp_path, "--start", "stacked", "--objects", "5", "--seed", "3", "--goal", "o3 o2 o0")
    assert code == solve.EXIT_REACHED, report
    scene = goals.Scene.from_json(report["scene"])
    assert goals.lifted(scene) == [1, 3, 4]
    goal_z = np.array(report["goal_positions"])[:, 2]
    assert goal_z[[1, 4]] == pytest.approx([ON_TABLE] * 2, abs=2e-3)
    assert any(s["step"].startswith("put-down") for s in report["steps"])


@pytest.mark.sim
def test_goal_scene_with_another_block_count_exits_2(tmp_path, capsys):
    scene = write_scene(tmp_path / "start.json", S3, [(0.6, -0.3, ON_TABLE), (0.75, 0.0, ON_TABLE), (0.6, 0.3, ON_TABLE)])
    goal = write_scene(tmp_path / "goal.json", ("short",) * 2, [(0.6, -0.3, ON_TABLE), (0.6, -0.3, ON_SHORT)])
    code, _ = solve_ref(tmp_path, "--scene", scene, "--goal-scene", goal)
    assert code == solve.EXIT_BAD_INPUT
    assert "goal scene has 2 blocks, the start scene 3" in one_line_error(capsys)
    other = write_scene(tmp_path / "g2.json", ("short", "long", "short"), [(0.6, -0.3, ON_TABLE), (0.75, 0.0, ON_TABLE), (0.6, 0.3, ON_TABLE)])
    code, _ = solve_ref(tmp_path, "--scene", scene, "--goal-scene", other)
    assert code == solve.EXIT_BAD_INPUT
    assert "goal scene o1 is long, in the start scene short" in one_line_error(capsys)


@pytest.mark.sim
@pytest.mark.parametrize("o1, o2, expect", [
    ((0.75, 0.0, ON_TABLE + 0.05), (0.6, 0.3, ON_TABLE), "o1 moves"),  # floating
    ((0.75, 0.0, ON_TABLE), (1.5, 0.3, ON_TABLE), "o2 falls off the table"),
])
def test_goal_scene_that_does_not_rest_exits_2(tmp_path, capsys, o1, o2, expect):
    flat = [(0.6, -0.3, ON_TABLE), (0.75, 0.0, ON_TABLE), (0.6, 0.3, ON_TABLE)]
    scene = write_scene(tmp_path / "start.json", S3, flat)
    goal = write_scene(tmp_path / "goal.json", S3, [flat[0], o1, o2])
    code, _ = solve_ref(tmp_path, "--scene", scene, "--goal-scene", goal)
    assert code == solve.EXIT_BAD_INPUT
    assert expect in one_line_error(capsys)


class FullTable:
    """A world whose table placements find no free spot."""

    def __init__(self, world):
        self.world = world

    def __getattr__(self, name):
        return getattr(self.world, name)

    def execute(self, action):
        if action.to_table:
            raise TableFullError(f"no free spot on the table for o{action.grasp_obj}")
        return self.world.execute(action)


@pytest.mark.sim
def test_a_full_table_stops_the_run_not_reached():
    positions = ((0.6, -0.2, ON_TABLE), (0.6, -0.2, ON_SHORT), (0.8, 0.2, ON_TABLE))
    goal = goals.Goal(towers=((1,),))
    with TabletopWorld() as world:
        world.place((SHORT,) * 3, positions)
        world.settle()
        report = execute.run(FullTable(world), execute.ReferenceAdapter(goal), goal)
    assert report.status == "not-reached" and not report.success
    assert "table is full" in report.message and "o1" in report.message and report.replans == 0


def test_noisy_observation_moves_positions_and_yaw_only():
    rng = np.random.default_rng(0)
    f = features((SHORT,) * 200, [(0.7, 0.0, ON_TABLE)] * 200)
    noisy = execute.noisy_observation(f, 0.005, rng)
    np.testing.assert_array_equal(noisy[:, :2], f[:, :2])  # types untouched
    assert np.std(noisy[:, 2:5] - f[:, 2:5]) == pytest.approx(0.005, rel=0.15)
    np.testing.assert_allclose(np.linalg.norm(noisy[:, 5:9], axis=1), 1.0, atol=1e-9)
    np.testing.assert_allclose(noisy[:, 5:7], 0.0, atol=1e-12)  # a rotation about z alone
    yaw = 2 * np.arctan2(noisy[:, 7], noisy[:, 8])
    assert np.std(yaw) == pytest.approx(0.005 / 0.125, rel=0.15)
    np.testing.assert_array_equal(execute.noisy_observation(f, 0.005, np.random.default_rng(0)), noisy)


@pytest.mark.sim
def test_obs_noise_is_validated_and_runs(tmp_path, capsys):
    assert solve.main(["--reference", "--objects", "3", "--goal", "o0 o1", "--obs-noise", "-1",
                       "--out", str(tmp_path / "bad")]) == 2
    assert "--obs-noise" in one_line_error(capsys)
    code, report = solve_ref(tmp_path, "--objects", "3", "--seed", "1", "--goal", "o0 o1", "--obs-noise", "5")
    assert code == 0 and report["success"]


def test_forbid_leaves_a_ground_action_out_of_the_plan():
    from planning import reference
    from planning.planner import forbid, plan

    # o3 on o0; goal: o0 on o1. The reference plan puts o3 down first; o3 could go onto o2 instead
    f = features((SHORT,) * 4, ((0.6, -0.2, ON_TABLE), (0.8, 0.2, ON_TABLE), (0.6, 0.3, ON_TABLE),
                                (0.6, -0.2, ON_SHORT)))
    problem = reference.reference_problem(f, [(1, 0)])
    first = plan(problem).actions[0]
    assert first == ("put-down", ("o3",))
    other = plan(forbid(problem, [first]))
    assert other.status == "solved" and first not in other.actions
    assert other.actions[0][0] == "stack" and other.actions[0][1][0] == "o3"  # o3 goes onto a block instead
    assert plan(problem).actions[0] == first  # the original problem is unchanged
    assert forbid(problem, [("no-such-action", ("o1",))]) is problem


def test_forbid_in_a_context_bans_the_action_only_where_the_context_holds():
    from planning import reference
    from planning.planner import forbid, local_context, plan, true_atoms

    import unified_planning.shortcuts as up

    # o3 on o0; goal: o0 on o1. Ban "put-down o3" while o3 stands on o0: the plan moves o3 elsewhere
    f = features((SHORT,) * 4, ((0.6, -0.2, ON_TABLE), (0.8, 0.2, ON_TABLE), (0.6, 0.3, ON_TABLE),
                                (0.6, -0.2, ON_SHORT)))
    problem = reference.reference_problem(f, [(1, 0)])
    with up.SequentialSimulator(problem) as sim:
        atoms = true_atoms(sim.get_initial_state(), problem)
    context = local_context(problem, atoms, ("o3",))
    assert ("on(o3, o0)", True) in context and ("on(o0, o3)", False) in context
    assert all("o3" in text for text, _ in context)
    other = plan(forbid(problem, [("put-down", ("o3",), context)]))
    assert other.status == "solved" and ("put-down", ("o3",)) not in other.actions[:1]
    # a context that does not hold in the start bans nothing there
    elsewhere = tuple((t, not v) if t == "on(o3, o0)" else (t, v) for t, v in context)
    assert plan(forbid(problem, [("put-down", ("o3",), elsewhere)])).actions[0] == ("put-down", ("o3",))


@pytest.mark.sim
@pytest.mark.parametrize("positions, expect", [
    (((0.6, 0.0, Z + 0.08), (0.8, 0.2, ON_TABLE)), "does not rest as given: o0"),  # floating
    (((0.6, 0.0, ON_TABLE), (0.61, 0.0, ON_TABLE)), "does not rest as given"),  # overlapping
    (((0.6, 0.0, ON_TABLE), (0.8, 0.2, Z - 0.02)), "does not rest as given"),  # sunk into the table
])
def test_start_scene_that_does_not_rest_is_refused(tmp_path, capsys, positions, expect):
    scene = write_scene(tmp_path / "s.json", ("short", "short"), positions)
    assert solve.main(["--reference", "--scene", scene, "--goal", "o0 o1", "--out", str(tmp_path / "o")]) == 2
    assert expect in one_line_error(capsys)


def test_predicted_trajectory_equals_the_prediction_of_every_prefix():
    from planning import reference
    from planning.planner import plan, predicted_atoms, predicted_trajectory

    f = features((SHORT,) * 4, ((0.6, -0.2, ON_TABLE), (0.8, 0.2, ON_TABLE), (0.6, 0.3, ON_TABLE),
                                (0.6, -0.2, ON_SHORT)))
    problem = reference.reference_problem(f, [(1, 0, 2, 3)])
    steps = plan(problem).actions
    assert len(steps) >= 3
    assert predicted_trajectory(problem, steps) == [predicted_atoms(problem, steps[:k + 1]) for k in range(len(steps))]
    with pytest.raises(ValueError, match="not applicable"):
        predicted_trajectory(problem, [("stack", ("o0", "o1"))])  # o3 stands on o0


def test_fast_downward_gets_its_own_search_time_limit(monkeypatch):
    # unified-planning's timeout ends Fast Downward's driver only; the search must stop too
    import unified_planning.shortcuts as up

    from planning import planner, reference

    seen = {}
    real = up.OneshotPlanner

    def recording(*args, **kwargs):
        seen.update(kwargs.get("params") or {})
        return real(*args, **kwargs)

    monkeypatch.setattr(planner.up, "OneshotPlanner", recording)
    f = features((SHORT,) * 3, ((0.6, -0.2, ON_TABLE), (0.8, 0.2, ON_TABLE), (0.6, 0.3, ON_TABLE)))
    result = planner.plan(reference.reference_problem(f, [(0, 1, 2)]), "fast-downward", timeout=7.5)
    assert result.status == "solved"
    assert seen["fast_downward_search_time_limit"] == "8s"
