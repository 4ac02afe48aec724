"""`python -m learning.train` as a careful user and a hostile tester expect: finished work is
never overwritten, --resume continues the run where --out says with the run's own settings,
metrics rows survive a kill without duplicates, bad numbers and flags are one-line exit-2
errors, Ctrl-C is a one-line exit 130 with the last epoch's checkpoint intact, and training
leaves torch's thread count and determinism switch as it found them."""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import pytest
import torch

from learning import checkpoint, train
from helpers.training import FAST, load_state, same_weights
from helpers.transitions import make_transitions, write_dataset

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


@pytest.fixture(scope="module")
def other_dir(tmp_path_factory):
    return write_dataset(make_transitions(20, 4, (2, 3), seed=5), tmp_path_factory.mktemp("o") / "other")


def _argv(data_dir, out, *extra):
    return ["--data", str(data_dir), "--out", str(out), *FAST, *extra]


def _train(data_dir, out, *extra):
    return train.run_argv(_argv(data_dir, out, *extra))


def _fail(capsys, argv, code=2):
    """Run train.run_argv(argv), expect its Exit(code) with one line on stderr -> that line."""
    capsys.readouterr()
    with pytest.raises(SystemExit) as e:
        train.run_argv(argv)
    got = e.value.code
    err = got if isinstance(got, str) else capsys.readouterr().err.strip()  # str: exit code 1
    assert (1 if isinstance(got, str) else got) == code, (got, err)
    assert len(err.splitlines()) == 1 and "Traceback" not in err and "usage" not in err, err
    return err


def _lines(stderr):
    """stderr of a child process without pybullet's import banner (perception.world imports it)."""
    return [l for l in stderr.strip().splitlines() if not l.startswith("pybullet build time")]


def _snapshot(folder):
    """{relative path: bytes} of every file under folder."""
    out = {}
    for root, _, files in os.walk(folder):
        for f in files:
            p = os.path.join(root, f)
            out[os.path.relpath(p, folder)] = open(p, "rb").read()
    return out


def _epochs(run):
    return [json.loads(l)["epoch"] for l in open(os.path.join(run, "metrics.jsonl")) if l.strip()]


# ---- 1. finished work is never overwritten ------------------------------------------------

def test_existing_run_is_refused_and_force_clears_only_its_own_files(data_dir, tmp_path, capsys):
    run = tmp_path / "r"
    _train(data_dir, run, "--epochs", "1")
    before = _snapshot(run)
    line = _fail(capsys, _argv(data_dir, run, "--epochs", "1"))
    assert str(run) in line and "--resume" in line and "--force" in line
    assert _snapshot(run) == before
    # a run killed in its first epoch (config.json alone) is a run too
    half = tmp_path / "half"
    half.mkdir()
    (half / "config.json").write_text("{}")
    assert "--force" in _fail(capsys, _argv(data_dir, half, "--epochs", "1"))
    assert (half / "config.json").read_text() == "{}"

    (run / "eval").mkdir()
    (run / "eval" / "metrics.json").write_text("{}")
    (run / "last.pt.tmp").write_bytes(b"torn")
    summary = _train(data_dir, run, "--epochs", "2", "--seed", "1", "--force")
    assert summary["epochs"] == 2 and _epochs(run) == [1, 2]
    assert sorted(os.listdir(run)) == ["config.json", "last.pt", "metrics.jsonl", "model.pt"]
    assert json.load(open(run / "config.json"))["train"]["seed"] == 1

    (run / "notes.txt").write_text("mine")  # --force does not clear a folder that holds other things
    before = _snapshot(run)
    line = _fail(capsys, _argv(data_dir, run, "--epochs", "1", "--force"))
    assert "notes.txt" in line and str(run) in line
    assert _snapshot(run) == before
    # --force on a folder without a run clears nothing and trains
    mixed = tmp_path / "mixed"
    mixed.mkdir()
    (mixed / "notes.txt").write_text("mine")
    _train(data_dir, mixed, "--epochs", "1", "--force")
    assert (mixed / "notes.txt").read_text() == "mine" and (mixed / "last.pt").is_file()

    assert "not allowed with" in _fail(capsys, _argv(data_dir, run, "--resume", "--force"))
    # model.pt without last.pt: nothing to resume from, and --resume must not start over on it
    best = tmp_path / "best"
    best.mkdir()
    shutil.copy(run / "model.pt", best / "model.pt")
    line = _fail(capsys, _argv(data_dir, best, "--epochs", "1", "--resume"))
    assert "last.pt" in line and "--force" in line
    assert sorted(os.listdir(best)) == ["model.pt"]


# ---- 2. --resume: in place, with the run's settings ---------------------------------------

def test_copied_run_resumes_in_place_with_its_own_settings(data_dir, tmp_path):
    a, b, full = tmp_path / "a", tmp_path / "b", tmp_path / "full"
    _train(data_dir, a, "--epochs", "2", "--stop-after", "1", "--lr", "0.002", "--bits", "3")
    shutil.copytree(a, b)
    original = _snapshot(a)
    # --lr and --bits left out: the run's values; --data left out: the run's data
    summary = train.run_argv(["--out", str(b), "--resume", "--epochs", "2", "--no-progress"])
    assert summary["finished"] and summary["epochs"] == 2
    assert _snapshot(a) == original  # the folder it was copied from is untouched
    cfg = json.load(open(b / "config.json"))
    assert cfg["train"]["out"] == str(b) and cfg["train"]["lr"] == 0.002 and cfg["model"]["n_bits"] == 3
    assert cfg["train"]["threads"] == 1 and _epochs(b) == [1, 2]
    assert checkpoint.load(b / "last.pt")["train_config"]["out"] == str(b)
    _train(data_dir, full, "--epochs", "2", "--lr", "0.002", "--bits", "3")
    assert same_weights(load_state(b / "last.pt"), load_state(full / "last.pt"))


def test_resume_refuses_changed_settings(data_dir, other_dir, tmp_path, capsys):
    run = tmp_path / "r"
    _train(data_dir, run, "--epochs", "2", "--stop-after", "1", "--lr", "0.002", "--symbolic-weight", "0.5")
    before = _snapshot(run)
    changes = [("--lr", "0.001"), ("--batch-size", "32"), ("--seed", "1"), ("--hidden", "16"),
               ("--bits", "3"), ("--heads", "2"), ("--frame", "paper"), ("--relation", "pairwise"),
               ("--tau", "0.5"), ("--soft",), ("--symbolic-weight", "0"), ("--symbolic-targets", "trained"),
               ("--model", "deepsym"), ("--objects", "2"), ("--warmup", "0.1"), ("--clip", "5"),
               ("--min-lr-frac", "0.5"), ("--data", str(other_dir))]
    for change in changes:
        line = _fail(capsys, _argv(data_dir, run, "--epochs", "2", "--resume", *change))
        assert change[0] in line and str(run) in line, (change, line)
    assert _snapshot(run) == before
    # the same values given explicitly (the data spelled another way) are fine
    same_data = os.path.join(str(data_dir), ".")
    summary = train.run_argv(_argv(same_data, run, "--epochs", "2", "--resume", "--lr", "0.002", "--seed", "0",
                                   "--symbolic-weight", "0.5", "--model", "relational"))
    assert summary["finished"] and _epochs(run) == [1, 2]
    # fewer epochs than the run has done cannot take effect
    assert "fewer" in _fail(capsys, _argv(data_dir, run, "--epochs", "1", "--resume"))


def test_resume_changes_length_and_threads_and_records_them(data_dir, tmp_path, capsys):
    run = tmp_path / "r"
    _train(data_dir, run, "--epochs", "1")
    argv = ["--data", str(data_dir), "--out", str(run), "--no-progress", "--resume"]
    train.run_argv([*argv, "--epochs", "2", "--threads", "2"])
    cfg = json.load(open(run / "config.json"))
    assert cfg["resumed_with"] == [{"epoch": 1, "changes": {"epochs": [1, 2], "threads": [1, 2]}}]
    summary = train.run_argv(["--out", str(run), "--resume", "--epochs", "3", "--no-progress"])  # threads: the run's 2
    cfg = json.load(open(run / "config.json"))
    assert summary["epochs"] == 3 and cfg["train"]["threads"] == 2 and cfg["train"]["epochs"] == 3
    assert [r["epoch"] for r in cfg["resumed_with"]] == [1, 2] and _epochs(run) == [1, 2, 3]
    train.run_argv([*argv])  # nothing changed, nothing to do: no new entry
    assert len(json.load(open(run / "config.json"))["resumed_with"]) == 2 and _epochs(run) == [1, 2, 3]


# ---- 3. metrics rows survive a kill, without duplicates ------------------------------------

class Killed(BaseException):
    """A hard kill (nothing in the trainer may handle it)."""


def test_metrics_row_is_on_disk_before_its_checkpoint(data_dir, tmp_path, monkeypatch):
    run, full = tmp_path / "r", tmp_path / "full"
    events = []
    real_save, real_fsync = checkpoint.save, os.fsync

    def fsync(fd):
        events.append("fsync")
        return real_fsync(fd)

    def save(path, model, **extra):
        epoch = extra["epoch"]
        assert epoch in _epochs(run), "checkpoint before its metrics row"
        events.append(("save", os.path.basename(str(path)), epoch))
        if os.path.basename(str(path)) == "last.pt" and epoch == 2:
            raise Killed()
        return real_save(path, model, **extra)

    monkeypatch.setattr(os, "fsync", fsync)
    monkeypatch.setattr(checkpoint, "save", save)
    with pytest.raises(Killed):
        _train(data_dir, run, "--epochs", "3")
    monkeypatch.undo()
    first = events.index(("save", "model.pt", 1))
    assert "fsync" in events[:first]  # the row of epoch 1 was synced before any checkpoint
    assert _epochs(run) == [1, 2] and checkpoint.load(run / "last.pt")["epoch"] == 1
    with open(run / "metrics.jsonl", "a") as f:
        f.write('{"epoch": 3, "train_lo')  # a line torn by the kill
    summary = _train(data_dir, run, "--epochs", "3", "--resume")
    assert summary["epochs"] == 3 and _epochs(run) == [1, 2, 3]
    _train(data_dir, full, "--epochs", "3")
    assert same_weights(load_state(run / "last.pt"), load_state(full / "last.pt"))
    rows = [json.loads(l) for l in open(run / "metrics.jsonl")]
    assert [r["val_error_cm"] for r in rows] == [json.loads(l)["val_error_cm"] for l in open(full / "metrics.jsonl")]


# ---- 4. numbers, flags and data checked up front --------------------------------------------

BAD_NUMBERS = [("--epochs", "0"), ("--stop-after", "0"), ("--time-budget", "0"), ("--time-budget", "nan"),
               ("--time-budget", "inf"), ("--clip", "0"), ("--clip", "nan"), ("--warmup", "1"),
               ("--warmup", "-0.1"), ("--tau", "0"), ("--tau", "inf"), ("--lr", "nan"), ("--lr", "-1"),
               ("--lr", "inf"), ("--batch-size", "0"), ("--bits", "0"), ("--heads", "0"), ("--hidden", "0"),
               ("--min-lr-frac", "1.5"), ("--min-lr-frac", "-0.1"), ("--symbolic-weight", "-1"),
               ("--symbolic-weight", "nan"), ("--threads", "0"), ("--seed", str(2 ** 64))]


@pytest.mark.parametrize("flag,value", BAD_NUMBERS)
def test_bad_numbers_are_one_line_exit_2(data_dir, tmp_path, capsys, flag, value):
    line = _fail(capsys, _argv(data_dir, tmp_path / "o", flag, value))
    assert flag in line, line
    assert not (tmp_path / "o").exists()


def test_bad_flags_and_data_are_one_line_exit_2(data_dir, tmp_path, capsys):
    out = str(tmp_path / "o")
    assert "no such data folder" in _fail(capsys, ["--data", str(tmp_path / "nope"), "--out", out])
    assert "--nope" in _fail(capsys, ["--data", str(data_dir), "--out", out, "--nope"])
    assert "--epochs" in _fail(capsys, ["--data", str(data_dir), "--out", out, "--epochs", "two"])
    assert "--data" in _fail(capsys, ["--out", out, "--epochs", "1"])  # only --resume of a run may leave it out
    (tmp_path / "file").write_text("x")
    assert "file" in _fail(capsys, ["--data", str(data_dir), "--out", str(tmp_path / "file")])
    assert not (tmp_path / "o").exists()
    env = {**os.environ, "PYTHONPATH": ROOT}
    for argv in (["--data", str(tmp_path / "nope"), "--out", out], ["--data", str(data_dir), "--out", out, "--bogus"],
                 ["--data", str(data_dir), "--out", out, "--lr", "0"]):
        p = subprocess.run([sys.executable, "-m", "learning.train", *argv], capture_output=True, text=True,
                           env=env, cwd=ROOT, timeout=120)
        assert p.returncode == 2 and len(_lines(p.stderr)) == 1, p.stderr
        assert "Traceback" not in p.stderr and "usage" not in p.stderr


# ---- 5. Ctrl-C ------------------------------------------------------------------------------

def test_ctrl_c_is_one_line_exit_130_and_resume_completes(data_dir, tmp_path, capsys, monkeypatch):
    run, full = tmp_path / "r", tmp_path / "full"
    calls = []
    real = train.effect_errors

    def validation(*a, **k):  # Ctrl-C during the second epoch's validation
        calls.append(1)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return real(*a, **k)

    monkeypatch.setattr(train, "effect_errors", validation)
    line = _fail(capsys, _argv(data_dir, run, "--epochs", "3"), code=130)
    monkeypatch.undo()
    assert "interrupted at epoch 2; resume with --resume" in line, line
    assert checkpoint.load(run / "last.pt")["epoch"] == 1 and _epochs(run) == [1]
    assert torch.are_deterministic_algorithms_enabled() is False
    summary = _train(data_dir, run, "--epochs", "3", "--resume")
    assert summary["finished"] and _epochs(run) == [1, 2, 3]
    _train(data_dir, full, "--epochs", "3")
    assert same_weights(load_state(run / "last.pt"), load_state(full / "last.pt"))


def test_ctrl_c_from_the_shell(data_dir, tmp_path):
    run = tmp_path / "r"
    cmd = [sys.executable, "-m", "learning.train", *_argv(data_dir, run, "--epochs", "100000")]
    # a suite started in the background inherits SIGINT ignored: restore it in the child
    proc = subprocess.Popen(cmd, cwd=ROOT, env={**os.environ, "PYTHONPATH": ROOT}, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 90
    while time.monotonic() < deadline and proc.poll() is None and not (run / "last.pt").is_file():
        time.sleep(0.05)
    time.sleep(0.3)  # a few more epochs: interrupt one in the middle
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert len(_lines(err)) == 1 and "Traceback" not in err, err
    assert "interrupted at epoch" in err and "--resume" in err
    saved = checkpoint.load(run / "last.pt")["epoch"]
    assert saved >= 1 and _epochs(run)[:saved] == list(range(1, saved + 1))
    assert not [f for f in os.listdir(run) if f.endswith(".tmp")]
    summary = _train(data_dir, run, "--epochs", "100000", "--resume", "--stop-after", str(saved + 1))
    assert summary["epochs"] == saved + 1 and _epochs(run) == list(range(1, saved + 2))


# ---- 6. torch settings put back -------------------------------------------------------------

def test_torch_settings_are_restored(data_dir, tmp_path, capsys):
    threads = torch.get_num_threads()
    try:
        torch.set_num_threads(2)
        torch.use_deterministic_algorithms(False)
        _train(data_dir, tmp_path / "a", "--epochs", "1", "--threads", "1")
        assert torch.get_num_threads() == 2 and not torch.are_deterministic_algorithms_enabled()
        torch.use_deterministic_algorithms(True, warn_only=True)
        tiny = write_dataset(make_transitions(2, 2, 2, seed=1), tmp_path / "tiny")  # fails after the switch
        assert "too few episodes" in _fail(capsys, _argv(tiny, tmp_path / "b", "--epochs", "1"), code=1)
        assert torch.get_num_threads() == 2 and torch.are_deterministic_algorithms_enabled()
        assert torch.is_deterministic_algorithms_warn_only_enabled()
    finally:
        torch.set_num_threads(threads)
        torch.use_deterministic_algorithms(False)
