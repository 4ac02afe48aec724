"""Rearrangement with the embedded default model and domain (learned symbols only; ground
truth judges): the Sussman anomaly, a tower reversal, a one-block tower and a goal scene."""

import json

import pytest

from perception.world import TABLE_TOP_Z
from planning import solve

pytestmark = pytest.mark.sim
Z = TABLE_TOP_Z
ON_TABLE, ON_ONE, ON_TWO = Z + 0.025, Z + 0.076, Z + 0.127  # block centres at levels 1, 2, 3


def write_scene(path, positions, types=("short", "short", "short")):
    path.write_text(json.dumps({"types": list(types), "positions": [list(p) for p in positions]}))
    return str(path)


def solve_learned(tmp_path, *argv):
    out = tmp_path / "out"
    code = solve.main(["--execute", *argv, "--out", str(out)])
    return code, json.loads((out / "report.json").read_text())


def test_sussman_anomaly(tmp_path):
    # o2 on o0, o1 on the table; goal: o2 at the bottom, o1 on it, o0 on top
    scene = write_scene(tmp_path / "s.json", [(0.6, -0.2, ON_TABLE), (0.8, 0.2, ON_TABLE), (0.6, -0.2, ON_ONE)])
    code, report = solve_learned(tmp_path, "--scene", scene, "--goal", "o2 o1 o0")
    assert code == 0 and report["success"], report["plans"]
    assert any(step.startswith("put-down") for step in report["plans"][0])  # o2 had to come off o0


def test_tower_reversal(tmp_path):
    scene = write_scene(tmp_path / "s.json", [(0.7, 0.0, ON_TABLE), (0.7, 0.0, ON_ONE), (0.7, 0.0, ON_TWO)])
    code, report = solve_learned(tmp_path, "--scene", scene, "--goal", "o2 o1 o0")
    assert code == 0 and report["success"], report["plans"]


def test_one_block_tower_goes_to_the_table(tmp_path):
    scene = write_scene(tmp_path / "s.json", [(0.6, -0.2, ON_TABLE), (0.6, -0.2, ON_ONE), (0.8, 0.2, ON_TABLE)])
    code, report = solve_learned(tmp_path, "--scene", scene, "--goal", "o1")
    assert code == 0 and report["success"] and report["steps"], report["plans"]
    assert report["final_positions"][1][2] == pytest.approx(ON_TABLE, abs=0.01)


def test_goal_scene(tmp_path):
    start = write_scene(tmp_path / "start.json", [(0.6, -0.2, ON_TABLE), (0.8, 0.2, ON_TABLE), (0.7, 0.0, ON_TABLE)])
    goal = write_scene(tmp_path / "goal.json", [(0.8, 0.2, ON_ONE), (0.8, 0.2, ON_TABLE), (0.6, -0.3, ON_ONE - 0.051)])
    code, report = solve_learned(tmp_path, "--scene", start, "--goal-scene", goal)
    assert code == 0 and report["success"], report["plans"]  # o0 rests on o1, o1 and o2 on the table
    d = report["distances"]["per_object_m"]
    assert d["o0"] < 0.05 and d["o1"] < 0.05  # o0 stacked on o1, which stayed where the goal has it
    assert report["within_5cm"] == pytest.approx(sum(v < 0.05 for v in d.values()) / 3)


def test_tall_tower_reversal_plans_the_plain_reversal(tmp_path):
    # a tower of 8 (o0 at the bottom), goal the reverse: o7 put down first, every other block at
    # most put down and stacked once (2 (n - 1) steps). The put-down's learned effect must leave
    # o7 above nothing, also of blocks far below it whose atoms read neither above nor beside (a
    # pattern the 2-4 block data lacks); the domain before planned 20 steps, the first ones
    # putting down covered blocks
    n = 8
    pitch = 0.0502  # 5 cm blocks; ON_ONE's 1 mm gap per level would add up past the 5 mm rest check
    scene = write_scene(tmp_path / "s.json", [(0.7, 0.0, ON_TABLE + pitch * k) for k in range(n)],
                        types=("short",) * n)
    out = tmp_path / "out"
    code = solve.main(["--scene", scene, "--goal", " ".join(f"o{k}" for k in reversed(range(n))), "--out", str(out)])
    report = json.loads((out / "report.json").read_text())
    assert code == 0 and report["status"] == "solved", report["message"]
    plan = report["plan"]
    assert plan[0].startswith("put-down") and plan[0].endswith("(o7)"), plan
    assert len(plan) <= 2 * (n - 1), plan
