"""Regression tests for what a probe of every entry point with a user's mistakes found (issue 16):
each case is one line on stderr, the right exit code, and no lost or mixed work."""
from __future__ import annotations

import json
import os
import pathlib
import shutil

import pytest

from learning import evaluate, export, train
from helpers.transitions import make_transitions, write_dataset
from planning import goals, solve
from symbolic import extract
from symbolic.operators import OperatorSet

FAST = ["--batch-size", "64", "--hidden", "16", "--bits", "2", "--heads", "2", "--epochs", "1",
        "--no-progress", "--threads", "1"]


def _one_line(capsys, needle: str) -> str:
    err = [l for l in capsys.readouterr().err.splitlines() if l.strip() and not l.startswith("pybullet build")]
    assert len(err) == 1 and "Traceback" not in err[0] and needle in err[0], err
    return err[0]


@pytest.fixture(scope="module")
def stages(tmp_path_factory):
    """A synthetic dataset, a one-epoch run trained on it and the domain extracted from both."""
    root = tmp_path_factory.mktemp("stages")
    data = pathlib.Path(write_dataset(make_transitions(30, 4, (2, 3), seed=3), root / "data"))
    train.run_argv(["--data", str(data), "--out", str(root / "run"), *FAST])
    code = extract.main(["--run", str(root / "run"), "--data", str(data), "--out", str(root / "dom"),
                         "--min-support", "2", "--no-progress"])
    assert code == 0
    return data, root / "run", root / "dom"


def _snapshot(folder) -> dict:
    return {str(p.relative_to(folder)): p.read_bytes() for p in folder.rglob("*") if p.is_file()}


# ---- scene files (planning.solve --scene / --goal-scene) ------------------------------------
@pytest.mark.parametrize("data, message", [
    ({"types": ["long", "cube"], "positions": [[0.6, 0, 0.725], [0.7, 0, 0.725]]}, "unknown block type 'cube'"),
    ([1, 2], "needs an object with 'types'"),
    ({"types": "long", "positions": [[0.6, 0, 0.725]]}, "'types' must be a list"),
    ({"types": ["long", "short"], "positions": [[None, 0, 0.725], [0.7, 0, 0.725]]}, "'positions' must be"),
    ({"types": ["long", "short"], "positions": [[True, 0, 0.725], [0.7, 0, 0.725]]}, "'positions' must be"),
    ({"types": ["long", "short"], "positions": [[0.6, 0, 0.725], [0.7, 0, 0.725]], "orientations": 3},
     "'orientations' must be"),
])
def test_scene_json_errors_name_the_field(data, message):
    with pytest.raises(goals.GoalError, match=message) as e:
        goals.Scene.from_json(data)
    assert "\n" not in str(e.value) and "tuple.index" not in str(e.value)


def test_operator_file_that_is_not_an_object_is_one_line(tmp_path):
    path = tmp_path / "operators.json"
    path.write_text("[1, 2]")
    with pytest.raises(ValueError, match="not an operator file"):
        OperatorSet.load(path)


@pytest.mark.sim
def test_solve_refused_scene_leaves_no_folder(tmp_path, capsys):
    scene = tmp_path / "overlap.json"
    scene.write_text(json.dumps({"types": ["short", "short"], "positions": [[0.6, 0, 0.725], [0.61, 0, 0.725]]}))
    out = tmp_path / "plan"
    assert solve.main(["--reference", "--scene", str(scene), "--goal", "o1 o0", "--out", str(out)]) == 2
    _one_line(capsys, "does not rest as given")
    assert not out.exists()


def test_solve_negative_seed_names_the_flag(tmp_path, capsys):
    out = tmp_path / "plan"
    assert solve.main(["--reference", "--objects", "2", "--goal", "o0 o1", "--seed", "-1", "--out", str(out)]) == 2
    _one_line(capsys, "--seed")
    assert not out.exists()


# ---- learning.evaluate --------------------------------------------------------------------
def test_evaluate_bad_threads_and_missing_checkpoint_exit_2(tmp_path, capsys):
    run = tmp_path / "run"
    run.mkdir()
    assert evaluate.main(["--run", str(run), "--threads", "0"]) == 2
    _one_line(capsys, "--threads")
    assert evaluate.main(["--run", str(run)]) == 2
    _one_line(capsys, "model.pt")
    assert evaluate.main(["--run", str(run), "--checkpoint", "nope.pt"]) == 2
    _one_line(capsys, "--checkpoint")
    assert os.listdir(run) == []


# ---- learning.export ----------------------------------------------------------------------
def test_export_refuses_bad_outputs_and_mismatched_domains(stages, tmp_path, capsys):
    data, run, dom = stages
    a = ["--run", str(run), "--domain", str(dom)]
    (tmp_path / "file").write_text("x")
    assert export.main([*a, "--out", str(tmp_path / "file")]) == 2
    _one_line(capsys, "is a file")
    assert export.main([*a, "--out", str(tmp_path / "file" / "sub")]) == 2
    _one_line(capsys, "is a file")
    before = _snapshot(run)  # a training run: its model.pt and config.json must survive
    assert export.main([*a, "--out", str(run)]) == 2
    _one_line(capsys, "holds other files")
    assert _snapshot(run) == before
    other = tmp_path / "other_dom"
    shutil.copytree(dom, other)
    ops = json.loads((other / "operators.json").read_text())
    ops["stats"]["model_fingerprint"] = "0123456789abcdef"
    (other / "operators.json").write_text(json.dumps(ops))
    assert export.main(["--run", str(run), "--domain", str(other), "--out", str(tmp_path / "x1")]) == 2
    _one_line(capsys, "another model")
    (other / "operators.json").write_text("{")
    assert export.main(["--run", str(run), "--domain", str(other), "--out", str(tmp_path / "x2")]) == 1
    _one_line(capsys, "not valid JSON")
    assert not (tmp_path / "x1").exists() and not (tmp_path / "x2").exists()
    out = tmp_path / "export"
    assert export.main([*a, "--out", str(out)]) == 0
    assert export.main([*a, "--out", str(out)]) == 0  # an earlier export is replaced


# ---- symbolic.extract ---------------------------------------------------------------------
def test_extract_refuses_another_stages_folder(stages, capsys):
    data, run, dom = stages
    for folder in (data, run):
        before = _snapshot(folder)
        assert extract.main(["--run", str(run), "--data", str(data), "--out", str(folder), "--no-progress"]) == 2
        _one_line(capsys, "holds another stage's files")
        assert _snapshot(folder) == before


def test_extract_that_learns_nothing_keeps_the_earlier_domain(stages, tmp_path, capsys):
    data, run, dom = stages
    out = tmp_path / "dom"
    shutil.copytree(dom, out)
    before = _snapshot(out)
    code = extract.main(["--run", str(run), "--data", str(data), "--out", str(out), "--min-support", "100000",
                         "--no-progress"])
    assert code == 3
    _one_line(capsys, "no operator")
    assert _snapshot(out) == before


def test_extract_records_the_lowered_pair_reading_and_planning_reads_scenes_so(stages, tmp_path, capsys):
    """--pair-reading lowered (or topped, with its height) is recorded in the domain and applied
    to the model planning loads with it; a model without pair heads refuses it in one line, and the domain is not written."""
    data, run, dom = stages
    out = tmp_path / "dom_low"
    assert extract.main(["--run", str(run), "--data", str(data), "--out", str(out), "--min-support", "2",
                         "--pair-reading", "lowered", "--no-progress"]) == 2
    _one_line(capsys, "'lowered' pair reading needs")
    assert not out.exists()
    pair_run = tmp_path / "pair_run"
    train.run_argv(["--data", str(data), "--out", str(pair_run), "--relation", "pairwise", *FAST])
    assert extract.main(["--run", str(pair_run), "--data", str(data), "--out", str(out), "--min-support", "2",
                         "--pair-reading", "lowered", "--no-progress"]) == 0
    assert OperatorSet.load(out / "operators.json").stats["pair_reading"] == "lowered"
    model, _ = solve.load_learned(solve.SolveConfig(run=str(pair_run), domain=str(out)))
    assert model.config.pair_reading == "lowered"
    topped = tmp_path / "dom_top"
    assert extract.main(["--run", str(pair_run), "--data", str(data), "--out", str(topped), "--min-support", "2",
                         "--pair-reading", "topped", "--pair-cap", "0.2", "--no-progress"]) == 0
    assert OperatorSet.load(topped / "operators.json").stats["pair_top"] == 0.2  # the height, by its name
    model, _ = solve.load_learned(solve.SolveConfig(run=str(pair_run), domain=str(topped)))
    assert (model.config.pair_reading, model.config.pair_top) == ("topped", 0.2)
    model, _ = solve.load_learned(solve.SolveConfig(run=str(run), domain=str(dom)))
    assert model.config.pair_reading == "absolute"  # a domain that records none: as trained


# ---- learning.train -----------------------------------------------------------------------
def test_train_refuses_unusable_or_foreign_out(stages, tmp_path, capsys):
    data, run, dom = stages
    (tmp_path / "file").write_text("x")
    for out, needle in ((tmp_path / "file" / "sub", "is a file"), (data, "holds another stage's files"),
                        (dom, "holds another stage's files")):
        before = _snapshot(out) if out.is_dir() else None
        with pytest.raises(SystemExit) as e:
            train.run_argv(["--data", str(data), "--out", str(out), *FAST])
        assert e.value.code == 2
        _one_line(capsys, needle)
        assert before is None or _snapshot(out) == before


# ---- perception.render --------------------------------------------------------------------
@pytest.mark.parametrize("flag, value", [("--width", "0"), ("--width", "100000"), ("--height", "-1"),
                                         ("--seed", "-1"), ("--actions", "-2")])
def test_render_names_the_bad_number(tmp_path, capsys, flag, value):
    from perception import render

    out = tmp_path / "x.png"
    assert render.main(["--objects", "2", flag, value, "--out", str(out)]) == 2
    _one_line(capsys, flag)
    assert not out.exists()


# ---- datasets -----------------------------------------------------------------------------
@pytest.mark.parametrize("objects", ["two", [2], [2, 3, 4], [True, 3]])
def test_meta_objects_must_agree_with_the_shards(stages, tmp_path, objects):
    from perception import dataset

    data = tmp_path / "data"
    shutil.copytree(stages[0], data)
    meta = json.loads((data / "meta.json").read_text())
    meta["objects"] = objects
    (data / "meta.json").write_text(json.dumps(meta))
    with pytest.raises(dataset.DatasetError, match="objects is"):
        dataset.load(data)


# ---- SIGTERM is Ctrl-C for every entry point (common.cli.exit_code) -----------------------
def test_sigterm_is_ctrl_c_and_the_default_comes_back(capsys):
    import signal
    import time

    from common import cli

    slept = []

    def call():
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(5)  # interrupted at once: the next line never runs
        slept.append(True)
        return 0

    assert cli.exit_code("probe", call) == 130
    assert not slept
    _one_line(capsys, "probe: interrupted")
    assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL


def test_sigterm_kills_a_forked_worker_as_before():
    import signal
    import time

    from common import cli

    def call():
        pid = os.fork()
        if pid == 0:  # a pool worker: SIGTERM must end it, not raise KeyboardInterrupt in it
            try:
                os.kill(os.getpid(), signal.SIGTERM)
                time.sleep(5)
            finally:
                os._exit(0)
        _, status = os.waitpid(pid, 0)
        return 0 if os.WIFSIGNALED(status) and os.WTERMSIG(status) == signal.SIGTERM else 1

    assert cli.exit_code("probe", call) == 0


# ---- benchmarks: numbers and output folders checked before any work --------------------------
@pytest.mark.parametrize("module, argv, needle", [
    ("benchmarks.planning", ["--reference-only", "--objects", "2", "--problems", "1", "--timeout", "0"], "--timeout"),
    ("benchmarks.planning", ["--reference-only", "--objects", "2", "--problems", "1", "--timeout", "nan"], "--timeout"),
    ("benchmarks.collect_throughput", ["--repeats", "0"], "--repeats"),
    ("benchmarks.collect_throughput", ["--repeats", "-1"], "--repeats"),
    ("benchmarks.collect_throughput", ["--ray-shards", "0"], "--ray-shards"),
    ("benchmarks.fidelity_agreement", ["--pairs", "0"], "--pairs"),
    ("benchmarks.fidelity_agreement", ["--workers", "0"], "--workers"),
    ("benchmarks.effect_prediction", ["--data", "{data}", "--epochs", "0"], "--epochs"),
    ("benchmarks.effect_prediction", ["--data", "{data}", "--time-budget", "-1"], "--time-budget"),
    ("benchmarks.replay", ["--data", "{data}", "--noise-mm", "nan"], "--noise-mm"),
    ("benchmarks.symbolic", ["--data", "{data}", "--batch-size", "0"], "--batch-size"),
    ("benchmarks.symbolic", ["--data", "{data}", "--workers", "0"], "--workers"),
    ("benchmarks.rearrangement", ["--reference-only", "--objects", "2", "--problems", "1", "--obs-noise", "-1"],
     "--obs-noise"),
    ("benchmarks.rearrangement", ["--reference-only", "--objects", "2", "--problems", "1", "--reliability-floor", "2"],
     "--reliability-floor"),
])
def test_benchmark_bad_numbers_exit_2_and_write_nothing(tmp_path, capsys, module, argv, needle):
    import importlib

    data = tmp_path / "data"
    data.mkdir()
    out = tmp_path / "out"
    flag = "--results" if module == "benchmarks.effect_prediction" else "--out"
    argv = [a.replace("{data}", str(data)) for a in argv] + [flag, str(out)]
    assert importlib.import_module(module).main(argv) == 2
    _one_line(capsys, needle)
    assert not out.exists()


@pytest.mark.parametrize("module", ["benchmarks.planning", "benchmarks.rearrangement"])
def test_benchmark_output_under_a_file_is_one_line(tmp_path, capsys, module):
    import importlib

    (tmp_path / "file").write_text("x")
    argv = ["--reference-only", "--objects", "2", "--problems", "1", "--out", str(tmp_path / "file" / "x")]
    assert importlib.import_module(module).main(argv) == 2
    _one_line(capsys, "is a file")


@pytest.mark.parametrize("argv, needle", [(["--problems", "0"], "--problems"), (["--timeout", "-1"], "--timeout"),
                                          (["--objects", "1"], "--objects")])
def test_planning_ablation_checks_its_numbers_before_any_variant(tmp_path, capsys, argv, needle):
    from benchmarks import planning_ablation

    out = tmp_path / "res"
    model = pathlib.Path(__file__).resolve().parent.parent / "default_model"
    assert planning_ablation.main(["--run", str(model), "--domain", str(model / "domain"), *argv,
                                   "--results", str(out)]) == 2
    _one_line(capsys, needle)
    assert not out.exists()


def test_ctrl_c_while_an_entry_point_imports_is_one_line():
    import subprocess
    import sys

    code = ("import os, signal, time\n"
            "from common import cli\n"
            "cli.interrupt_quietly_while_importing('probe')\n"
            "os.kill(os.getpid(), signal.SIGINT)\n"
            "time.sleep(5)\n")
    root = pathlib.Path(__file__).resolve().parent.parent
    p = subprocess.run([sys.executable, "-c", code], cwd=root, capture_output=True, text=True, timeout=60)
    assert p.returncode == 130 and p.stderr.strip() == "probe: interrupted", (p.returncode, p.stderr)


def test_exit_code_ends_the_import_guard():
    import signal

    from common import cli

    old = signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)
    try:
        cli.interrupt_quietly_while_importing("probe")
        seen = []
        cli.exit_code("probe", lambda: seen.append(signal.getsignal(signal.SIGINT)))
        assert seen == [signal.default_int_handler]
        assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL
    finally:
        signal.signal(signal.SIGINT, old[0])
        signal.signal(signal.SIGTERM, old[1])


def test_throughput_benchmark_with_a_worker_that_died_is_one_line_and_exit_1(tmp_path, capsys, monkeypatch):
    from benchmarks import collect_throughput
    from common.exit_codes import FAILED
    from perception.shards import CollectError

    def died(cfg):
        raise CollectError("worker 4242 died (exit code -11); finished shards are kept, continue with --resume", FAILED)

    monkeypatch.setattr(collect_throughput, "collect", died)
    assert collect_throughput.main(["--quick", "--out", str(tmp_path / "out")]) == FAILED
    err = capsys.readouterr().err
    assert "Traceback" not in err and "worker 4242 died" in err.strip().splitlines()[-1]  # after the machine line
    assert not (tmp_path / "out" / "collect_throughput.json").exists()
