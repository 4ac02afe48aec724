"""learning/ entry points run in process: train -> checkpoint -> evaluate, determinism,
resume, and one-line errors for bad input."""
import json
import os
import subprocess
import sys
from types import SimpleNamespace

import numpy as np
import pytest

from learning import checkpoint, evaluate, train
from learning.symbols import encode
from helpers.training import FAST, load_state, same_weights
from helpers.transitions import make_transitions, write_dataset


def _train(data_dir, out, *extra):
    return train.run_argv(["--data", str(data_dir), "--out", str(out), *FAST, *extra])


def test_same_seed_same_weights(data_dir, tmp_path):
    _train(data_dir, tmp_path / "a", "--epochs", "2", "--seed", "3")
    _train(data_dir, tmp_path / "b", "--epochs", "2", "--seed", "3")
    _train(data_dir, tmp_path / "c", "--epochs", "2", "--seed", "4")
    a, b, c = (load_state(tmp_path / x / "last.pt") for x in "abc")
    assert same_weights(a, b)
    assert not same_weights(a, c)


def test_resume_continues_exactly(data_dir, tmp_path):
    _train(data_dir, tmp_path / "full", "--epochs", "3")
    _train(data_dir, tmp_path / "part", "--epochs", "3", "--stop-after", "1")
    assert len(open(tmp_path / "part" / "metrics.jsonl").readlines()) == 1
    summary = _train(data_dir, tmp_path / "part", "--epochs", "3", "--resume")
    assert summary["finished"] and summary["epochs"] == 3
    assert same_weights(load_state(tmp_path / "full" / "last.pt"), load_state(tmp_path / "part" / "last.pt"))
    rows = [json.loads(l) for l in open(tmp_path / "part" / "metrics.jsonl")]
    assert [r["epoch"] for r in rows] == [1, 2, 3]
    with pytest.raises(SystemExit, match="relational"):  # resuming as another model kind
        _train(data_dir, tmp_path / "part", "--epochs", "4", "--resume", "--model", "deepsym")


def test_train_then_evaluate(data_dir, tmp_path):
    run = tmp_path / "rel"
    _train(data_dir, run, "--epochs", "3", "--model", "relational")
    for name in ("model.pt", "last.pt", "config.json", "metrics.jsonl"):
        assert (run / name).is_file()
    cfg = json.load(open(run / "config.json"))
    assert cfg["model"]["frame"] == "state" and cfg["train"]["model"] == "relational"
    row = json.loads(open(run / "metrics.jsonl").readline())
    assert {"epoch", "wall_s", "train_loss", "val_error_cm"} <= row.keys()
    res = evaluate.run_argv(["--run", str(run), "--data", str(data_dir), "--threads", "1"])
    out = run / "eval"
    for name in ("metrics.json", "metrics.md", "sequence_error.png", "symbols.png", "relations.png"):
        assert (out / name).is_file(), name
    metrics = json.load(open(out / "metrics.json"))
    assert np.isfinite(metrics["effect"]["sum_cm"]) and len(metrics["effect"]["per_dim_cm"]) == 6
    assert metrics["effect"]["sum_cm_padded"] <= metrics["effect"]["sum_cm"]
    assert metrics["sequence"]["k"][0] == 1 and res["effect"]["sum_cm"] == metrics["effect"]["sum_cm"]
    assert "| **sum over 6 dims** |" in open(out / "metrics.md").read()
    # mixed 2/3-object data: the error per object count too, and they average to the whole
    by = metrics["effect_by_objects"]
    assert set(by) == {"2", "3"} and sum(v["n_samples"] for v in by.values()) == metrics["effect"]["n_samples"]
    weighted = sum(v["sum_cm"] * v["n_objects"] for v in by.values()) / metrics["effect"]["n_objects"]
    assert weighted == pytest.approx(metrics["effect"]["sum_cm"], rel=1e-6)
    # the checkpoint alone gives the symbols symbolic/ uses
    model, meta = checkpoint.load_model(run / "model.pt")
    d = make_transitions(3, 2, 3, seed=1)
    bits, rels = encode(model, d.obj_pre, d.mask)
    assert bits.shape == (6, 3, 4) and rels.shape == (6, 4, 3, 3)
    assert meta["frame"] == "state" and "normaliser" in meta


@pytest.mark.parametrize("kind", ["deepsym", "attentive"])
def test_baselines_through_the_clis(data_dir, tmp_path, kind):
    run = tmp_path / kind
    _train(data_dir, run, "--epochs", "1", "--model", kind, "--frame", "paper", "--bits", "3")
    res = evaluate.run_argv(["--run", str(run), "--model", kind, "--no-plots", "--max-actions", "2", "--threads", "1"])
    assert np.isfinite(res["effect"]["sum_cm"]) and res["frame"] == "paper"


def test_time_budget_stops(data_dir, tmp_path, monkeypatch):
    # a clock that ticks 0.1 s per reading: the run's course does not depend on this machine's speed
    clock = iter(0.1 * i for i in range(10**6))
    monkeypatch.setattr(train, "time", SimpleNamespace(perf_counter=lambda: next(clock)))
    summary = _train(data_dir, tmp_path / "t", "--time-budget", "0.5")
    rows = [json.loads(l) for l in open(tmp_path / "t" / "metrics.jsonl")]
    # it trains until the budget is spent, then stops: no epoch begins after that
    assert summary["finished"] and summary["epochs"] == len(rows) >= 1
    assert summary["wall_s"] == pytest.approx(rows[-1]["wall_s"], abs=1e-3) and rows[-1]["wall_s"] >= 0.5
    assert all(r["wall_s"] < 0.5 for r in rows[:-1])


def _one_line_error(capsys, fn, argv, match, code=None):
    capsys.readouterr()
    got = fn(argv)  # main(argv) -> the exit code
    msg = capsys.readouterr().err.strip()
    assert type(got) is int and got != 0 and (code is None or got == code), (got, msg)
    assert len(msg.splitlines()) == 1 and match in msg, msg


def test_bad_input_errors(data_dir, tmp_path, capsys):
    _one_line_error(capsys, train.main, ["--data", str(tmp_path / "nope"), "--out", str(tmp_path / "o")], "no such data folder", 2)
    _one_line_error(capsys, train.main, ["--data", str(data_dir), "--out", str(tmp_path / "o"), "--model", "cnn"], "invalid choice")
    _one_line_error(capsys, train.main, ["--data", str(data_dir), "--out", str(tmp_path / "o"), "--frame", "world"], "invalid choice")
    _one_line_error(capsys, train.main, ["--data", str(data_dir), "--out", str(tmp_path / "o"), "--epochs", "0"], "at least 1")
    bad = make_transitions(6, 2, 2)
    bad.obj_post = bad.obj_post[:, :, :8]
    bad_dir = write_dataset(bad, tmp_path / "bad", check=False)
    _one_line_error(capsys, train.main, ["--data", bad_dir, "--out", str(tmp_path / "o")], "obj_post")
    run = tmp_path / "r"
    _train(data_dir, run, "--epochs", "1", "--model", "attentive")
    _one_line_error(capsys, evaluate.main, ["--run", str(run), "--model", "relational"], "'attentive' model")
    _one_line_error(capsys, evaluate.main, ["--run", str(tmp_path / "none")], "no such run", 2)
    (tmp_path / "junk").mkdir()
    (tmp_path / "junk" / "model.pt").write_bytes(b"not a checkpoint")
    _one_line_error(capsys, evaluate.main, ["--run", str(tmp_path / "junk")], "not a readable checkpoint", 1)


def test_exit_code_and_no_traceback_from_the_shell(tmp_path):
    env = {**os.environ, "PYTHONPATH": os.path.dirname(os.path.dirname(os.path.abspath(__file__)))}
    p = subprocess.run([sys.executable, "-m", "learning.evaluate", "--run", str(tmp_path / "none")],
                       capture_output=True, text=True, env=env, timeout=120)
    assert p.returncode == 2  # a missing run folder is bad input
    assert p.stderr.strip().count("\n") == 0 and "Traceback" not in p.stderr


def test_benchmark_runs_and_resumes(data_dir, tmp_path):
    from benchmarks import effect_prediction as bench
    argv = ["--data-2", str(data_dir), "--datasets", "2", "--models", "relational", "relational-pair", "deepsym",
            "--seeds", "0", "1", "--epochs", "1", "--results", str(tmp_path), "--threads", "1",
            "--train-args=--hidden=32"]
    res = bench.run_argv(argv)
    row = res["table"]["2"]
    assert set(row) == {"relational", "relational-pair", "deepsym"} and len(row["relational"]["errors"]) == 2
    assert "p_vs_deepsym" in row["relational"] and "p_vs_deepsym" in row["relational-pair"]
    pair_cfg = json.load(open(tmp_path / "raw" / "effect_prediction" / "e1_--hidden=32" / "2" / "relational-pair"
                              / "seed0" / "config.json"))
    assert pair_cfg["model"]["relation"] == "pairwise"
    md = open(tmp_path / "effect_prediction.md").read()
    assert "0.50 ± 0.03" in md and (tmp_path / "effect_prediction_curves.png").is_file()
    done = tmp_path / "raw" / "effect_prediction" / "e1_--hidden=32" / "2" / "relational" / "seed0" / "done.json"
    stamp = os.path.getmtime(done)
    again = bench.run_argv(argv)  # finished runs are reused, not retrained
    assert os.path.getmtime(done) == stamp
    assert again["table"]["2"]["relational"]["errors"] == row["relational"]["errors"]


def test_benchmark_scores_the_mixed_dataset_per_object_count(data_dir, tmp_path):
    from benchmarks import effect_prediction as bench
    res = bench.run_argv(["--data", str(data_dir), "--datasets", "2-4", "--models", "relational", "deepsym",
                          "--seeds", "0", "1", "--epochs", "1", "--results", str(tmp_path), "--threads", "1",
                          "--name", "mixed", "--train-args=--hidden=32"])
    cell = res["table"]["2-4"]["relational"]
    assert set(cell["by_objects"]) == {"2", "3"} and len(res["runs"]["2-4"]["relational"][0]["by_objects"]) == 2
    md = (tmp_path / "mixed.md").read_text()
    assert "scored on the test scenes of each object count" in md and "| 3 objects |" in md
    assert (tmp_path / "raw" / "mixed" / "e1_--hidden=32" / "2-4" / "deepsym" / "seed1" / "done.json").is_file()


def test_object_count_subset_follows_the_run(data_dir, tmp_path):
    run = tmp_path / "two"
    _train(data_dir, run, "--epochs", "1", "--objects", "2", "--model", "deepsym")
    assert json.load(open(run / "config.json"))["data"]["n_max"] == 2
    res = evaluate.run_argv(["--run", str(run), "--no-plots", "--threads", "1"])
    assert res["objects"] == [2] and res["effect"]["sum_cm"] == res["effect"]["sum_cm_padded"]
    assert "effect_by_objects" not in res  # one object count: nothing to break down
