"""common.parallel.map_unordered on a pool of processes and on Ray, and the benchmark sweeps'
--workers / --backend / --ray-address: the same rows whichever runs them, bad flags one line."""
from __future__ import annotations

import importlib.util
import json
import os
import sys

import pytest

from common import parallel
from helpers import parallel as toy

HAVE_RAY = importlib.util.find_spec("ray") is not None
needs_ray = pytest.mark.skipif(not HAVE_RAY, reason="ray is not installed (pip install -e '.[ray]'; make test-ray)")
TIMING = ("wall_s", "planning_s", "first_planning_s")


def run_toy(tmp_path, **kw):
    """-> (sorted results, {pid: times its init ran}) of 6 toy tasks."""
    got = list(parallel.map_unordered(toy.square, range(6), init=toy.init, init_args=(str(tmp_path), "t"), **kw))
    inits = {int(f.removeprefix("init_")): len((tmp_path / f).read_text()) for f in os.listdir(tmp_path)}
    return sorted(got), inits


def check_toy(results, inits, processes: int):
    assert [(x, y) for x, y, _, _ in results] == [(x, x * x) for x in range(6)]
    assert all(tag == "t" for *_, tag in results)  # every task ran after its process's init
    assert set(inits.values()) == {1} and {pid for _, _, pid, _ in results} <= set(inits)
    assert len(inits) <= processes


@pytest.mark.parametrize("workers", [1, 2])
def test_process_backend_runs_every_task_after_its_init(tmp_path, workers):
    results, inits = run_toy(tmp_path, backend="process", workers=workers)
    check_toy(results, inits, workers)
    if workers == 1:  # in this process
        assert set(inits) == {os.getpid()}
    else:
        assert os.getpid() not in inits


def test_a_task_error_or_exit_reaches_the_caller(capfd):
    with pytest.raises(ValueError, match="bad task 1"):
        list(parallel.map_unordered(toy.fails, range(3), workers=2))
    with pytest.raises(SystemExit) as e:
        list(parallel.map_unordered(toy.exits, range(3), workers=2))
    assert e.value.code == 2 and capfd.readouterr().err.count("toy: error: no such thing") == 1  # the worker's line
    assert list(parallel.map_unordered(toy.square, [])) == []


@pytest.mark.parametrize("backend, workers, address, expect", [
    ("threads", 1, None, "--backend must be one of process, ray"),
    ("process", 0, None, "--workers must be at least 1"),
    ("process", 2, "auto", "--ray-address needs --backend ray"),
])
def test_option_error(backend, workers, address, expect):
    assert expect in parallel.option_error(backend, workers, address)
    assert parallel.option_error("process", 2, None) is None


def test_missing_ray_is_one_line(monkeypatch):
    monkeypatch.setitem(sys.modules, "ray", None)  # `import ray` raises ImportError
    assert parallel.option_error("ray", 2, None) == "ray is not installed: pip install -e '.[ray]'"


@needs_ray
def test_ray_backend_runs_every_task_after_its_init(tmp_path):
    from ray import cloudpickle

    before = os.environ.get("PYTHONBREAKPOINT")
    # Ray workers get this package, not tests/ on their path: the toy module goes by value
    cloudpickle.register_pickle_by_value(toy)
    try:
        results, inits = run_toy(tmp_path, backend="ray", workers=2)
    finally:
        cloudpickle.unregister_pickle_by_value(toy)
    check_toy(results, inits, 2)
    assert os.getpid() not in inits
    assert os.environ.get("PYTHONBREAKPOINT") == before  # breakpoint() here is still the user's debugger
    import ray

    assert not ray.is_initialized()  # started here, shut down at the end


# --- the benchmarks ------------------------------------------------------------------------------
@pytest.mark.parametrize("module, argv, expect", [
    ("rearrangement", ["--workers", "0"], "--workers must be at least 1"),
    ("rearrangement", ["--ray-address", "auto"], "--ray-address needs --backend ray"),
    ("rearrangement", ["--backend", "threads"], "invalid choice"),
    ("planning", ["--reference-only", "--workers", "0"], "--workers must be at least 1"),
    ("planning", ["--reference-only", "--ray-address", "auto"], "--ray-address needs --backend ray"),
    ("effect_prediction", ["--data", "{tmp}", "--workers", "0"], "--workers must be at least 1"),
    ("effect_prediction", ["--data", "{tmp}", "--backend", "threads"], "invalid choice"),
    ("symbol_training", ["--data", "{tmp}", "--ray-address", "auto"], "--ray-address needs --backend ray"),
])
def test_bad_parallel_flags_are_one_line_and_exit_2(module, argv, expect, tmp_path, capsys):
    mod = importlib.import_module(f"benchmarks.{module}")
    out = tmp_path / "out"
    flag = "--results" if module == "effect_prediction" else "--out"
    assert mod.main([a.format(tmp=tmp_path) for a in argv] + [flag, str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert expect in err and len(err.splitlines()) == 1, err
    assert not out.exists()  # nothing written


def rearrangement_rows(out, *flags) -> list:
    from benchmarks import rearrangement

    assert rearrangement.main(["--out", str(out), "--allow-dirty", *flags]) == 0
    name = "rearrangement_quick" if "--quick" in flags else "rearrangement"
    rows = json.loads((out / f"{name}.json").read_text())["rows"]
    return [{k: v for k, v in r.items() if k not in TIMING} for r in rows]


@needs_ray
@pytest.mark.sim
def test_rearrangement_rows_are_the_same_on_ray(tmp_path):
    few = ["--objects", "3", "--problems", "1", "--families", "flat-towers", "random-k2"]  # 4 rows: seconds
    local = rearrangement_rows(tmp_path / "process", *few, "--backend", "process", "--workers", "1")
    assert len(local) == 4 and {r["domain"] for r in local} == {"learned", "reference"}
    assert rearrangement_rows(tmp_path / "ray", *few, "--backend", "ray", "--workers", "2") == local


@needs_ray
@pytest.mark.sim
@pytest.mark.slow
def test_quick_rearrangement_rows_are_the_same_on_ray_and_in_a_pool(tmp_path):
    local = rearrangement_rows(tmp_path / "process", "--quick", "--backend", "process", "--workers", "1")
    assert len(local) == 8
    assert rearrangement_rows(tmp_path / "ray", "--quick", "--backend", "ray", "--workers", "2") == local
    assert rearrangement_rows(tmp_path / "pool", "--quick", "--workers", "2") == local


@pytest.mark.sim
@pytest.mark.slow
def test_planning_rows_are_the_same_in_a_pool_and_on_ray(tmp_path):
    from benchmarks import planning

    def rows(name, *flags):
        argv = ["--reference-only", "--objects", "2", "3", "--problems", "2", "--timeout", "20",
                "--out", str(tmp_path / name), *flags]
        assert planning.main(argv) == 0
        lines = (tmp_path / name / "raw" / "planning.jsonl").read_text().splitlines()
        got = sorted((json.loads(line) for line in lines), key=lambda r: (r["objects"], r["index"]))
        summary = json.loads((tmp_path / name / "planning.json").read_text())["summary"]
        drop = lambda d: {k: v for k, v in d.items() if k not in TIMING and "planning_s" not in k}  # noqa: E731
        return [drop(r) for r in got], {k: drop(v) for k, v in summary.items()}

    local = rows("one")
    assert len(local[0]) == 4
    assert rows("pool", "--workers", "2") == local
    if HAVE_RAY:
        assert rows("ray", "--workers", "2", "--backend", "ray") == local


@pytest.mark.slow
def test_sweep_rows_are_the_same_in_a_pool_and_on_ray(data_dir, tmp_path):
    from benchmarks import effect_prediction as bench

    def runs(name, *flags):
        argv = ["--data-2", str(data_dir), "--datasets", "2", "--models", "relational", "deepsym", "--seeds", "0", "1",
                "--epochs", "1", "--results", str(tmp_path / name), "--threads", "1", "--train-args=--hidden=32", *flags]
        timing = ("train_s", "samples_per_s", "curve")
        return {m: [{k: v for k, v in r.items() if k not in timing} for r in rs]
                for m, rs in bench.run_argv(argv)["runs"]["2"].items()}

    local = runs("one")
    assert [r["seed"] for r in local["deepsym"]] == [0, 1]
    assert runs("pool", "--workers", "2") == local
    if HAVE_RAY:
        assert runs("ray", "--workers", "2", "--backend", "ray") == local


@pytest.mark.sim
@pytest.mark.slow
@pytest.mark.parametrize("backend", ["process", "ray"])
def test_ctrl_c_keeps_the_finished_rows_and_a_rerun_completes(backend, tmp_path):
    from helpers.interrupt import interrupt_when

    if backend == "ray" and not HAVE_RAY:
        pytest.skip("ray is not installed")
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    raw = tmp_path / "raw" / "rearrangement.jsonl"
    argv = ["--reference-only", "--objects", "3", "--problems", "3", "--families", "flat-towers", "stacked-towers",
            "--workers", "2", "--backend", backend, "--out", str(tmp_path)]
    code, err = interrupt_when([sys.executable, "-m", "benchmarks.rearrangement", *argv], root,
                               lambda: raw.exists() and raw.read_text().strip() != "", wait_s=300)
    if code == 0:
        pytest.skip("the run finished before it could be interrupted")
    lines = [line for line in err.splitlines() if "interrupted" in line or "Traceback" in line]
    assert code == 130 and lines == ["benchmarks.rearrangement: interrupted"], err
    kept = raw.read_text().splitlines()
    assert 1 <= len(kept) < 6
    from benchmarks import rearrangement

    assert rearrangement.main(argv) == 0  # resumes: only the rest is run
    rows = [json.loads(line) for line in raw.read_text().splitlines()]
    assert raw.read_text().splitlines()[:len(kept)] == kept and len(rows) == 6
    assert len({(r["family"], r["index"]) for r in rows}) == 6
