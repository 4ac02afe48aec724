"""The Ray backend of perception.collect: the same bytes as the process pool, resume across
backends, one-line errors, and a clear message when ray is not installed.

Ray is an optional extra (`pip install -e '.[ray]'`, also in `.[dev]`); without it the tests
that start Ray are skipped and `make test-ray` says why.
"""

from __future__ import annotations

import contextlib
import hashlib
import importlib.util
import io
import json
import os
import sys
import time

import pytest

from perception import backends
from perception import collect as col
from tests.helpers.interrupt import interrupt_after_first_shard

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HAVE_RAY = importlib.util.find_spec("ray") is not None
needs_ray = pytest.mark.skipif(not HAVE_RAY, reason="ray is not installed (pip install -e '.[ray]'; make test-ray)")

# 2 objects, 2 shards of 20 samples: a few seconds of simulation, most of a Ray run is its start.
ARGS = ["--objects", "2", "--samples", "40", "--shard-size", "20", "--episode-length", "4", "--seed", "5", "--no-progress"]


def hashes(folder) -> dict:
    out = {}
    for root, _dirs, files in os.walk(folder):
        for f in files:
            if f.endswith(".npz"):
                path = os.path.join(root, f)
                with open(path, "rb") as fh:
                    out[os.path.relpath(path, folder).replace(os.sep, "/")] = hashlib.sha256(fh.read()).hexdigest()
    return dict(sorted(out.items()))


def error_of(argv, code) -> str:
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        got = col.main(argv)
    msg = err.getvalue().strip()
    assert got == code, (got, msg)
    assert msg.startswith("perception.collect: error: ") and "\n" not in msg and "Traceback" not in msg, msg
    return msg


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The process backend's dataset (2 workers)."""
    out = tmp_path_factory.mktemp("process") / "data"
    assert col.main([*ARGS, "--out", str(out), "--workers", "2"]) == 0
    return out


# --- without ray ----------------------------------------------------------------------------------
def test_missing_ray_is_one_line_and_exit_2(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "ray", None)  # `import ray` raises ImportError
    msg = error_of([*ARGS, "--out", str(tmp_path / "d"), "--backend", "ray"], code=2)
    assert msg == "perception.collect: error: ray is not installed: pip install -e '.[ray]'"
    assert not (tmp_path / "d").exists()  # nothing written


@pytest.mark.parametrize("extra, expect", [
    (["--ray-address", "auto"], "--ray-address needs --backend ray"),
    (["--backend", "threads"], "invalid choice"),
])
def test_bad_backend_options(tmp_path, extra, expect):
    assert expect in error_of([*ARGS, "--out", str(tmp_path / "d"), *extra], code=2)
    assert not (tmp_path / "d").exists()


# --- with a local Ray -----------------------------------------------------------------------------
@needs_ray
@pytest.mark.sim
def test_ray_backend_gives_the_process_backends_bytes(reference, tmp_path):
    out = tmp_path / "ray"
    assert col.main([*ARGS, "--out", str(out), "--workers", "2", "--backend", "ray"]) == 0
    ref = hashes(reference)
    assert len(ref) == 2 and hashes(out) == ref
    meta = json.loads((out / "meta.json").read_text())
    assert meta["complete"] is True and {s["file"]: s["sha256"] for s in meta["shards"]} == ref
    run = meta["runs"][-1]
    assert run["backend"] == "ray" and run["shards_collected"] == 2 and run["ray_start_seconds"] >= 0
    ref_total = json.loads((reference / "meta.json").read_text())["stats"]["total"]
    for k in ("samples", "interactions", "dropped", "grasp_success_rate", "ride_along_fraction", "stack_heights"):
        assert meta["stats"]["total"][k] == ref_total[k], k
    assert not [f for _, _, fs in os.walk(out) for f in fs if f.endswith(".tmp")]


@needs_ray
@pytest.mark.sim
def test_failed_ray_task_is_one_line_and_resume_completes(reference, tmp_path, monkeypatch):
    out = tmp_path / "data"
    real = backends._ray_shard

    def fails_on_one_shard(task, counter=None):  # nested: Ray ships it by value to its workers
        if task.index == 1:
            # fail only once the other shard is on disk, however loaded the machine (a fixed
            # sleep was not always long enough)
            written = out / "n2" / "shard_00000.npz"
            deadline = time.monotonic() + 300
            while not written.exists() and time.monotonic() < deadline:
                time.sleep(0.1)
            raise RuntimeError("boom")
        return real(task, counter)

    monkeypatch.setattr(backends, "_ray_shard", fails_on_one_shard)
    msg = error_of([*ARGS, "--out", str(out), "--workers", "2", "--backend", "ray"], code=1)
    assert "worker failed on n2/shard_00001.npz: RuntimeError: boom" in msg and "--resume" in msg
    meta = json.loads((out / "meta.json").read_text())
    assert meta["runs"][-1]["status"] == "failed"
    assert [s["file"] for s in meta["shards"] if s["done"]] == ["n2/shard_00000.npz"]
    monkeypatch.setattr(backends, "_ray_shard", real)
    assert col.main([*ARGS, "--out", str(out), "--workers", "2", "--resume"]) == 0  # resumed by the pool
    assert hashes(out) == hashes(reference)


@needs_ray
@pytest.mark.sim
@pytest.mark.slow
def test_ctrl_c_stops_a_ray_run_and_resume_completes(reference, tmp_path):
    out = tmp_path / "data"
    argv = [a if a != "40" else "200" for a in ARGS]  # 10 shards: time to interrupt
    cmd = [sys.executable, "-m", "perception.collect", *argv, "--out", str(out), "--workers", "2", "--backend", "ray"]
    code, err = interrupt_after_first_shard(cmd, out, ROOT, wait_s=120)
    if code == 0:
        pytest.skip("collection finished before it could be interrupted")
    lines = [l for l in err.splitlines() if not l.startswith("pybullet build time")]
    assert code == 130 and len(lines) == 1, err
    assert "interrupted" in lines[0] and "--resume" in lines[0]
    meta = json.loads((out / "meta.json").read_text())
    assert meta["runs"][-1]["status"] == "interrupted"
    kept = hashes(out)
    assert {s["file"] for s in meta["shards"] if s["done"]} == set(kept)
    assert col.main([*argv, "--out", str(out), "--workers", "2", "--resume", "--backend", "ray"]) == 0
    full = tmp_path / "process"
    assert col.main([*argv, "--out", str(full), "--workers", "2"]) == 0
    assert hashes(out) == hashes(full)
    runs = json.loads((out / "meta.json").read_text())["runs"]
    assert runs[-1]["shards_collected"] == 10 - len(kept)


@needs_ray
@pytest.mark.slow
def test_throughput_benchmark_compares_ray_with_the_process_pool(tmp_path):
    from benchmarks import collect_throughput

    argv = ["--quick", "--shard-size", "10", "--ray", "--ray-shards", "2", "--out", str(tmp_path)]
    assert collect_throughput.main(argv) == 0
    result = json.loads((tmp_path / "collect_throughput.json").read_text())
    assert set(result["ray"]) == set(result["ray_process"]) == {"2", "3", "4"}
    for n, row in result["ray"].items():  # the same, longer collection as the process runs beside it
        assert row["samples"] == result["ray_process"][n]["samples"] == 2 * result["fast"][f"{n}/2"]["samples"]
    assert result["summary"]["ray_vs_process_2w"]["mix"] > 0
    assert "## Ray against the process pool" in (tmp_path / "collect_throughput.md").read_text()
