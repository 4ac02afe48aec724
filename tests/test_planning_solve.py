"""planning.solve's exit codes and outputs, and replanning after a perturbed step."""

import json
import pathlib
import time

import numpy as np
import pybullet as pb
import pytest

from perception.world import SHORT, TABLE_TOP_Z, TabletopWorld
from planning import execute, goals, solve

pytestmark = pytest.mark.sim
Z = TABLE_TOP_Z


def test_reference_solve_executes_and_writes_outputs(tmp_path):
    out = tmp_path / "plan"
    code = solve.main(["--reference", "--objects", "4", "--seed", "2", "--goal", "o2 o0 o3",
                       "--execute", "--render", "--out", str(out)])
    assert code == solve.EXIT_REACHED
    report = json.loads((out / "report.json").read_text())
    assert report["success"] and report["symbolic_success"]
    assert report["plans"][-1] == ["stack(o0, o2)", "stack(o3, o0)"]
    for name in ("problem.pddl", "plan.txt", "config.json", "initial.png", "goal.png", "final.png", "execution.gif"):
        assert (out / name).stat().st_size > 0, name


def test_full_fidelity_plans_and_executes_a_two_block_tower(tmp_path):
    out = tmp_path / "plan"
    code = solve.main(["--reference", "--objects", "2", "--seed", "0", "--goal", "o1 o0", "--execute",
                       "--fidelity", "full", "--failure-memory", "state", "--out", str(out)])
    assert code == solve.EXIT_REACHED
    report = json.loads((out / "report.json").read_text())
    assert report["success"] and report["fidelity"] == "full" and report["failure_memory"] == "state"
    assert report["plans"][0] == ["stack(o0, o1)"]
    config = json.loads((out / "config.json").read_text())
    assert config["fidelity"] == "full" and config["failure_memory"] == "state"


def test_bad_choices_given_in_code_exit_2(tmp_path, capsys):
    for field, value in (("fidelity", "medium"), ("failure_memory", "forever")):
        cfg = solve.SolveConfig(reference=True, objects=3, goal=["o0 o1"], out=str(tmp_path / "o"), **{field: value})
        assert solve.solve(cfg) == solve.EXIT_BAD_INPUT
        err = capsys.readouterr().err.strip()
        assert value in err and "\n" not in err


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--reference", "--objects", "3", "--goal", "o0 o5"], "unknown object 'o5'"),
        (["--reference", "--objects", "3", "--goal", "o0 o1", "--goal", "o1 o2"], "twice"),
        (["--reference", "--objects", "1", "--goal", "o0 o1"], "--objects"),
        (["--run", "runs/x", "--objects", "3", "--goal", "o0 o1"], "--run and --domain"),
        (["--run", "no/such/run", "--domain", "no/such/domain", "--objects", "3", "--goal", "o0 o1"], "does not exist"),
        (["--reference", "--objects", "3", "--goal", "o0 o1", "--fidelity", "medium"], "--fidelity"),
        (["--reference", "--objects", "3", "--goal", "o0 o1", "--failure-memory", "forever"], "--failure-memory"),
    ],
)
def test_bad_input_exits_2_with_one_line(tmp_path, capsys, argv, message):
    code = solve.main(argv + ["--out", str(tmp_path / "o")])
    err = capsys.readouterr().err.strip()
    assert code == solve.EXIT_BAD_INPUT
    assert message in err and "\n" not in err


def test_bad_scene_file_exits_2(tmp_path, capsys):
    scene = tmp_path / "scene.json"
    scene.write_text("{not json")
    code = solve.main(["--reference", "--scene", str(scene), "--goal", "o0 o1", "--out", str(tmp_path / "o")])
    assert code == solve.EXIT_BAD_INPUT
    assert "not valid JSON" in capsys.readouterr().err


def test_planner_timeout_exits_4(tmp_path):
    code = solve.main(["--reference", "--objects", "6", "--goal", "o0 o1 o2 o3 o4 o5", "--timeout", "0.0001",
                       "--out", str(tmp_path / "o")])
    assert code == solve.EXIT_PLANNER


def test_missing_planner_reports_the_fix_and_exits_4(tmp_path, capsys, monkeypatch):
    from unified_planning.shortcuts import get_environment

    factory = get_environment().factory
    monkeypatch.setattr(type(factory), "engines",
                        property(lambda self: [e for e in self._engines if e != "fast-downward"]))
    code = solve.main(["--reference", "--objects", "3", "--goal", "o0 o1", "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err.strip()
    assert code == solve.EXIT_PLANNER
    assert "pip install up-fast-downward" in err and "--planner pyperplan" in err and "\n" not in err


class PerturbOnce:
    """A world that, right after its first executed action, is pushed by `perturb`."""

    def __init__(self, world):
        self.world, self.done = world, False

    def __getattr__(self, name):
        return getattr(self.world, name)

    def execute(self, action):
        result = self.world.execute(action)
        if not self.done:
            self.done = True
            self.perturb(action)
            self.world.settle()
        return result

    def move(self, index, position):
        pb.resetBasePositionAndOrientation(self.world.bodies[index], position, (0, 0, 0, 1),
                                           physicsClientId=self.world.client)


class KnockOffOnce(PerturbOnce):
    """The first action is undone: the placed block is put back on the table, as if it had
    slipped off."""

    def perturb(self, action):
        self.move(action.grasp_obj, (0.9, -0.4, Z + 0.025))


@pytest.mark.parametrize("max_replans, reached", [(2, True), (0, False)])
def test_mismatch_triggers_replanning(max_replans, reached):
    scene = goals.Scene((SHORT,) * 3, ((0.6, -0.3, Z + 0.025), (0.75, 0.0, Z + 0.025), (0.6, 0.3, Z + 0.025)))
    towers = [(1, 2, 0)]
    with TabletopWorld() as world:
        world.place(scene.types, scene.positions)
        world.settle()
        report = execute.run(KnockOffOnce(world), execute.ReferenceAdapter(towers), towers, max_replans=max_replans)
    assert not report.steps[0].match  # the observed state differs from the prediction
    assert report.success is reached
    assert report.replans == (1 if reached else 0)
    assert report.status == ("reached" if reached else "not-reached")


class StackBystanders(PerturbOnce):
    """The first action also puts bystander o3 on bystander o4: the observed atoms differ
    from the prediction, but nothing the rest of the plan needs."""

    def perturb(self, action):
        x, y, _ = self.world.observe()[4, 2:5]
        self.move(3, (x, y, Z + 0.076))


@pytest.mark.parametrize("monitor, replans", [("plan", 0), ("steps", 0), ("next", 0), ("state", 1)])
def test_plan_monitor_goes_on_when_the_rest_of_the_plan_still_works(monitor, replans):
    positions = ((0.6, -0.3, Z + 0.025), (0.75, 0.0, Z + 0.025), (0.6, 0.3, Z + 0.025),
                 (0.9, -0.35, Z + 0.025), (0.9, 0.35, Z + 0.025))
    scene = goals.Scene((SHORT,) * 5, positions)
    towers = [(1, 2, 0)]
    with TabletopWorld() as world:
        world.place(scene.types, scene.positions)
        world.settle()
        report = execute.run(StackBystanders(world), execute.ReferenceAdapter(towers), towers, monitor=monitor)
    assert not report.steps[0].match and "on(o3, o4)" in report.steps[0].observed
    assert report.steps[0].plan_still_valid is (monitor != "state")
    assert report.success and report.replans == replans


def test_a_domain_from_another_model_is_refused(tmp_path, capsys):
    import torch

    from learning.default import DEFAULT_DOMAIN, DEFAULT_RUN

    ckpt = torch.load(DEFAULT_RUN / "model.pt", weights_only=False)
    name = next(iter(ckpt["model"]))
    ckpt["model"][name] = ckpt["model"][name] + 0.01  # same sizes, other weights
    other = tmp_path / "other"
    other.mkdir()
    torch.save(ckpt, other / "model.pt")
    argv = ["--objects", "3", "--goal", "o0 o1", "--domain", str(DEFAULT_DOMAIN), "--out", str(tmp_path / "o")]
    assert solve.main(["--run", str(other), *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert "extracted from another model" in err and "\n" not in err
    assert solve.main(["--run", str(DEFAULT_RUN), *argv]) == 0  # the pair it was extracted from


def test_one_output_folder_per_run(tmp_path, capsys):
    out = tmp_path / "o"
    base = ["--reference", "--objects", "3", "--seed", "1", "--out", str(out)]
    assert solve.main([*base, "--goal", "o0 o1", "--execute", "--render"]) == 0
    assert (out / "final.png").exists()
    assert solve.main([*base, "--goal", "o1 o2"]) == 2  # other arguments: refused, nothing touched
    err = capsys.readouterr().err.strip()
    assert "holds the outputs of another run" in err and "\n" not in err
    assert (out / "final.png").exists() and json.loads((out / "config.json").read_text())["goal"] == ["o0 o1"]
    assert solve.main([*base, "--goal", "o1 o2", "--force"]) == 0  # replaced, no stale pictures left
    assert not (out / "final.png").exists() and json.loads((out / "config.json").read_text())["goal"] == ["o1 o2"]
    (out / "notes.txt").write_text("mine")
    assert solve.main([*base, "--goal", "o1 o2", "--force"]) == 0
    assert (out / "notes.txt").read_text() == "mine"  # files that are not a run's outputs stay
    blocker = tmp_path / "file"
    blocker.write_text("x")
    assert solve.main([*base[:-1], str(blocker), "--goal", "o0 o1"]) == 2
    assert "is a file" in capsys.readouterr().err


def test_ctrl_c_exits_130_and_leaves_no_partial_outputs(tmp_path, capsys, monkeypatch):
    out = tmp_path / "o"

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(execute, "run", interrupted)
    assert solve.main(["--reference", "--objects", "3", "--goal", "o0 o1", "--execute", "--out", str(out)]) == 130
    err = capsys.readouterr().err.strip()
    assert "interrupted" in err and "\n" not in err
    assert not out.exists()  # the run made the folder: it goes with its partial outputs


def test_solve_replans_as_often_and_monitors_as_execute_by_default():
    from planning.execute import DEFAULT_FAILURE_MEMORY, DEFAULT_MONITOR, MAX_REPLANS
    from planning.suite import SuiteConfig

    assert solve.SolveConfig.__dataclass_fields__["max_replans"].default == MAX_REPLANS
    assert solve.SolveConfig.__dataclass_fields__["failure_memory"].default == DEFAULT_FAILURE_MEMORY
    assert solve.SolveConfig.__dataclass_fields__["monitor"].default == DEFAULT_MONITOR
    assert SuiteConfig.__dataclass_fields__["monitor"].default == DEFAULT_MONITOR
    from planning.learned import RELIABILITY_FLOOR

    assert solve.SolveConfig.__dataclass_fields__["reliability_floor"].default == RELIABILITY_FLOOR


@pytest.mark.parametrize("display", [None, ":99"])  # no DISPLAY; one with no X server behind it
def test_gui_without_a_display_is_one_line_and_exit_2_before_planning(tmp_path, display):
    import os
    import subprocess
    import sys

    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    if display is not None:
        env["DISPLAY"] = display
    out = tmp_path / "o"
    proc = subprocess.run([sys.executable, "-m", "planning.solve", "--reference", "--objects", "3", "--goal", "o0 o1",
                           "--execute", "--gui", "--out", str(out)], env=env, capture_output=True, text=True,
                          timeout=120, cwd=pathlib.Path(solve.__file__).resolve().parents[1])
    lines = [l for l in proc.stderr.splitlines() if l.strip() and not l.startswith("pybullet build time")]
    assert proc.returncode == solve.EXIT_BAD_INPUT, proc.stderr
    assert len(lines) == 1 and "--gui needs a display (pybullet could not open a window): " in lines[0], lines
    assert "plan:" not in proc.stdout and not out.exists()  # nothing planned, nothing written


def test_gui_needs_execute(tmp_path, capsys):
    assert solve.main(["--reference", "--objects", "3", "--goal", "o0 o1", "--gui", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert "--gui watches the execution" in err and "\n" not in err


def test_watch_paces_the_steps_and_keeps_the_physics(monkeypatch):
    """--gui's pacing (perception.render.watch), here on a DIRECT world with the viewer calls
    stubbed: each simulated step waits for real time, and the poses are those of a plain run."""
    from perception import render

    def settle(watched: bool):
        with TabletopWorld() as world:
            world.place([SHORT, SHORT], [(0.7, 0.0, Z + 0.025), (0.7, 0.0, Z + 0.09)])
            if watched:
                monkeypatch.setattr(render.pb, "configureDebugVisualizer", lambda *a, **k: None)
                monkeypatch.setattr(render.pb, "resetDebugVisualizerCamera", lambda *a, **k: None)
                render.watch(world, render.frame(world.observe()), speed=4.0)
            start = time.perf_counter()
            world.step(48)
            return world.observe(), time.perf_counter() - start

    (plain, _), (watched, seconds) = settle(False), settle(True)
    assert np.array_equal(plain, watched)
    assert seconds >= 0.9 * 48 / 120 / 4.0  # 48 steps of 1/120 s at 4x real time


@pytest.mark.slow
def test_gui_on_a_virtual_display_executes_as_without(tmp_path):
    """--gui for real, on Xvfb (skipped where xvfb-run is missing): the window opens, the plan
    runs paced, and it ends where the run without a window ends."""
    import shutil
    import subprocess
    import sys

    if shutil.which("xvfb-run") is None:
        pytest.skip("xvfb-run is not installed")
    argv = ["--reference", "--objects", "3", "--seed", "1", "--goal", "o0 o1 o2", "--execute"]
    proc = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1024x768x24", sys.executable, "-m", "planning.solve",
                           *argv, "--gui", "--out", str(tmp_path / "gui")], capture_output=True, text=True,
                          timeout=600, cwd=pathlib.Path(solve.__file__).resolve().parents[1])
    assert proc.returncode == solve.EXIT_REACHED, proc.stderr[-2000:]
    assert solve.main([*argv, "--out", str(tmp_path / "plain")]) == solve.EXIT_REACHED
    final = [json.loads((tmp_path / name / "report.json").read_text())["final_positions"] for name in ("gui", "plain")]
    assert final[0] == final[1]
