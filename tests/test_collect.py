"""Data collection: determinism, resume after interruption, faults, bad input, meta.json."""

from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import io
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from perception import backends
from perception import collect as col
from tests.helpers.interrupt import interrupt_after_first_shard
from perception import dataset as ds
from perception.world import MAX_OBJECTS, WorldConfig

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# 2 and 3 objects, 3 shards each (5, 5, 2 samples), short episodes: a few seconds per run.
ARGS = ["--objects", "2", "3", "--samples", "12", "--shard-size", "5", "--episode-length", "3", "--seed", "7", "--no-progress"]


def run(out, *extra, workers=1):
    return col.main([*ARGS, "--out", str(out), "--workers", str(workers), *extra])


def hashes(folder) -> dict:
    out = {}
    for n in sorted(os.listdir(folder)):
        sub = os.path.join(folder, n)
        if os.path.isdir(sub):
            for f in sorted(os.listdir(sub)):
                with open(os.path.join(sub, f), "rb") as fh:
                    out[f"{n}/{f}"] = hashlib.sha256(fh.read()).hexdigest()
    return out


def error_of(argv, code=None) -> str:
    """main(argv) fails: a non-zero exit code (`code` when given) and one line on stderr -> the line."""
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        got = col.main(argv)
    msg = err.getvalue().strip()
    assert got != 0 and (code is None or got == code), (got, msg)
    assert msg.startswith("perception.collect: error: "), msg
    assert "\n" not in msg and "Traceback" not in msg
    return msg


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    out = tmp_path_factory.mktemp("ref") / "data"
    assert run(out) == 0
    return out


# --- determinism -----------------------------------------------------------------------------
@pytest.mark.sim
def test_same_seed_same_bytes_with_one_or_two_workers(reference, tmp_path):
    ref = hashes(reference)
    assert len(ref) == 6
    assert run(tmp_path / "two", workers=2) == 0
    assert hashes(tmp_path / "two") == ref
    meta = json.loads((reference / "meta.json").read_text())
    assert {s["file"]: s["sha256"] for s in meta["shards"]} == ref


@pytest.mark.sim
def test_after_ray_ran_here_the_pool_forks_from_a_clean_server_with_the_same_bytes(reference, tmp_path, monkeypatch):
    from common import parallel

    started = []
    real = backends.mp.get_context
    monkeypatch.setattr(backends.mp, "get_context", lambda method=None: started.append(method) or real(method))
    monkeypatch.setattr(parallel, "_RAY_RAN_HERE", True)  # as after a --backend ray collection in this process
    assert run(tmp_path / "after_ray", workers=2) == 0
    assert started and started[-1] != "fork"  # workers forked from this process crashed after Ray
    assert hashes(tmp_path / "after_ray") == hashes(reference)


@pytest.mark.sim
def test_other_seed_other_data(reference, tmp_path):
    argv = [a if a != "7" else "8" for a in ARGS]
    assert col.main([*argv, "--out", str(tmp_path / "s8")]) == 0
    other = hashes(tmp_path / "s8")
    assert other.keys() == hashes(reference).keys()
    assert not set(other.values()) & set(hashes(reference).values())


@pytest.mark.sim
def test_loaded_data_is_consistent(reference):
    d = ds.load(reference)
    assert len(d) == 24 and d.n_max == 3
    np.testing.assert_array_equal(d.n_objects, [2] * 12 + [3] * 12)
    np.testing.assert_array_equal(d.mask.sum(1), d.n_objects)
    assert not d.obj_pre[:12, 2].any()
    # episodes are unique across shards and their steps count up from 0
    for ep in np.unique(d.episode):
        steps = d.step[d.episode == ep]
        np.testing.assert_array_equal(steps, np.arange(len(steps)))
        assert len(steps) <= 3
    assert len({int(e) // ds.MAX_EPISODES_PER_SHARD for e in d.episode}) == 6  # (n, shard) pairs
    # the post-state of a step is the pre-state of the next step of its episode
    nxt = np.flatnonzero((d.episode[1:] == d.episode[:-1]))
    np.testing.assert_allclose(d.obj_post[nxt], d.obj_pre[nxt + 1], atol=1e-6)
    # a held block rises by the lift height
    rows = np.flatnonzero(d.grasp_ok)
    lift = WorldConfig().lift_height
    np.testing.assert_allclose(d.effect[rows, d.action[rows, 0], 2], lift, atol=0.01)


@pytest.mark.sim
def test_meta_json(reference):
    meta = json.loads((reference / "meta.json").read_text())
    assert meta["complete"] is True and meta["format_version"] == ds.FORMAT_VERSION
    assert meta["features"] == ["short", "long", "x", "y", "z", "qx", "qy", "qz", "qw"]
    assert meta["units"] == "m" and meta["effect_names"][2] == "lift_dz"
    assert meta["action_fields"] == ["grasp_obj", "grasp_offset", "target_obj", "release_offset"]
    assert meta["counts"] == {"2": 12, "3": 12} and meta["seed"] == 7 and meta["fidelity"] == "fast"
    assert meta["episode_length"] == 3 and meta["shard_size"] == 5
    assert meta["world_config"] == dataclasses.asdict(WorldConfig(fidelity="fast"))
    assert [s["file"] for s in meta["shards"]] == [f"n{n}/shard_0000{i}.npz" for n in (2, 3) for i in range(3)]
    stats = meta["stats"]["total"]
    assert stats["samples"] == 24 and stats["interactions"] == 24 + stats["dropped"]
    # the rates are the stored data's: grasps that held; samples where a non-grasped block rose
    d = ds.load(reference)
    assert stats["grasp_success_rate"] == pytest.approx(d.grasp_ok.mean())
    others = d.mask.copy()
    others[np.arange(len(d)), d.action[:, 0]] = False
    rode = ((d.effect[:, :, 2] > 0.5 * WorldConfig().lift_height) & others).any(1)
    assert stats["ride_along_fraction"] == pytest.approx(rode.mean())
    assert 0 < stats["grasp_success_rate"] < 1  # 24 random actions: some grasps miss, most hold
    assert sum(stats["tallest_stack"].values()) == 24
    assert stats["interactions_per_s_per_worker"] > 0
    assert set(meta["stats"]["per_objects"]) == {"2", "3"}
    assert meta["runs"][-1]["status"] == "complete"


# --- resume --------------------------------------------------------------------------------------
@pytest.mark.sim
def test_resume_after_lost_and_truncated_shards(reference, tmp_path):
    out = tmp_path / "data"
    shutil.copytree(reference, out)
    (out / "n2" / "shard_00001.npz").unlink()
    victim = out / "n3" / "shard_00000.npz"
    victim.write_bytes(victim.read_bytes()[:100])
    with pytest.raises(ds.DatasetError, match="truncated|missing"):
        ds.load(out)
    assert run(out, "--resume") == 0
    assert hashes(out) == hashes(reference)
    assert len(ds.load(out)) == 24
    meta = json.loads((out / "meta.json").read_text())
    assert meta["runs"][-1]["shards_collected"] == 2 and meta["runs"][-1]["resumed"]


@pytest.mark.sim
def test_resume_adopts_a_shard_meta_did_not_record(reference, tmp_path):
    out = tmp_path / "data"
    shutil.copytree(reference, out)
    meta = json.loads((out / "meta.json").read_text())
    recorded = dict(meta["shards"][4])
    meta["shards"][4] = {k: recorded[k] for k in ("file", "objects", "index", "samples")} | {"done": False}
    meta["complete"] = False
    ds.write_meta(out, meta)
    (out / "n3" / ".shard_00002.npz.xyz.tmp").write_bytes(b"half a shard")
    assert run(out, "--resume") == 0  # nothing left to collect: the file on disk is valid
    after = json.loads((out / "meta.json").read_text())
    assert after["complete"] and after["shards"][4]["sha256"] == recorded["sha256"]
    assert after["shards"][4]["stats"] == recorded["stats"]
    assert after["runs"][-1]["shards_collected"] == 0
    assert not (out / "n3" / ".shard_00002.npz.xyz.tmp").exists()


@pytest.mark.sim
def test_ctrl_c_keeps_finished_shards_and_resume_completes(reference, tmp_path):
    out = tmp_path / "data"
    cmd = [sys.executable, "-m", "perception.collect", *ARGS, "--out", str(out), "--workers", "2"]
    code, err = interrupt_after_first_shard(cmd, out, ROOT)
    if code == 0:  # the whole run finished before the signal: nothing to test
        pytest.skip("collection finished before it could be interrupted")
    assert "interrupted" in err and "--resume" in err and "Traceback" not in err
    meta = json.loads((out / "meta.json").read_text())
    assert meta["complete"] is False and meta["runs"][-1]["status"] == "interrupted"
    done = [s for s in meta["shards"] if s["done"]]
    on_disk = hashes(out)  # finished shards; meta.json may miss one written just before the signal
    assert on_disk and {s["file"] for s in done} <= set(on_disk)
    assert all(on_disk[f] == hashes(reference)[f] for f in on_disk)
    assert not [f for _, _, fs in os.walk(out) for f in fs if f.endswith(".tmp")]
    with pytest.raises(ds.DatasetError, match="unfinished"):
        ds.load(out)
    if done:
        assert len(ds.load(out, partial=True)) == sum(s["samples"] for s in done)
    assert run(out, "--resume", workers=2) == 0
    assert hashes(out) == hashes(reference)
    runs = json.loads((out / "meta.json").read_text())["runs"]
    assert runs[-1]["shards_collected"] == 6 - len(on_disk)  # the kept shards were not redone


@pytest.mark.sim
@pytest.mark.skipif("fork" not in __import__("multiprocessing").get_all_start_methods(), reason="needs fork")
def test_killed_worker_loses_no_finished_shard(reference, tmp_path, monkeypatch):
    out = tmp_path / "data"
    real = backends.collect_shard

    def dies_on_one_shard(task, progress=None):
        if (task.objects, task.index) == (3, 1):
            time.sleep(0.5)  # let the other worker finish its shard
            os.kill(os.getpid(), signal.SIGKILL)
        return real(task, progress)

    monkeypatch.setattr(backends, "collect_shard", dies_on_one_shard)  # the pool's; inherited by forked workers
    msg = error_of([*ARGS, "--out", str(out), "--workers", "2"], code=1)  # a failed collection
    assert "died" in msg and "n3/shard_00001.npz" in msg and "--resume" in msg
    meta = json.loads((out / "meta.json").read_text())
    done = {s["file"] for s in meta["shards"] if s["done"]}
    assert {"n2/shard_00000.npz", "n2/shard_00001.npz"} <= done
    monkeypatch.setattr(backends, "collect_shard", real)
    assert run(out, "--resume", workers=2) == 0
    assert hashes(out) == hashes(reference)


# --- bad input ------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "extra, expect",
    [
        (["--objects", "1"], "--objects 1"),
        (["--objects", str(MAX_OBJECTS + 1)], f"--objects {MAX_OBJECTS + 1}"),
        (["--objects", "2", "2"], "repeated"),
        (["--samples", "0"], "--samples must be positive"),
        (["--samples", "-5"], "--samples must be positive"),
        (["--samples", "abc"], "invalid int value"),
        (["--workers", "0"], "--workers"),
        (["--episode-length", "0"], "--episode-length"),
        (["--shard-size", "0"], "--shard-size"),
        (["--fidelity", "slow"], "invalid choice"),
        (["--resume", "--force"], "not allowed with"),
        (["--table-share", "1.5"], "--table-share must be in 0..1"),
        (["--stacked-share", "-0.1"], "--stacked-share must be in 0..1"),
    ],
)
def test_bad_arguments(tmp_path, extra, expect):
    msg = error_of(["--objects", "2", "--samples", "3", "--out", str(tmp_path / "d"), "--no-progress", *extra], code=2)
    assert expect in msg
    assert not (tmp_path / "d").exists()


def test_unwritable_out(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    msg = error_of(["--objects", "2", "--samples", "3", "--out", str(blocker / "sub"), "--no-progress"])
    assert "not writable" in msg and str(blocker) in msg
    assert "not a folder" in error_of(["--objects", "2", "--samples", "3", "--out", str(blocker), "--no-progress"])


def test_non_empty_out(tmp_path):
    (tmp_path / "stuff.txt").write_text("mine")
    msg = error_of(["--objects", "2", "--samples", "3", "--out", str(tmp_path), "--no-progress"])
    assert "not empty" in msg and "--resume" in msg and "--force" in msg
    msg = error_of(["--objects", "2", "--samples", "3", "--out", str(tmp_path), "--force", "--no-progress"])
    assert "refusing" in msg
    assert (tmp_path / "stuff.txt").read_text() == "mine"
    msg = error_of(["--objects", "2", "--samples", "3", "--out", str(tmp_path), "--resume", "--no-progress"])
    assert "meta.json: missing" in msg


@pytest.mark.sim
def test_resume_with_other_options_is_refused_and_force_restarts(reference, tmp_path):
    out = tmp_path / "data"
    shutil.copytree(reference, out)
    msg = error_of([*[a if a != "7" else "9" for a in ARGS], "--out", str(out), "--resume"])
    assert "--seed is 9" in msg and "7" in msg
    # options left out on --resume come from meta.json
    assert col.main(["--out", str(out), "--resume", "--no-progress"]) == 0
    assert hashes(out) == hashes(reference)
    (out / "n9").mkdir()
    assert col.main(["--objects", "2", "--samples", "2", "--shard-size", "5", "--seed", "7", "--out", str(out),
                     "--force", "--no-progress"]) == 0
    assert sorted(hashes(out)) == ["n2/shard_00000.npz"]
    assert len(ds.load(out)) == 2


@pytest.mark.sim
def test_resume_refuses_shards_of_other_simulation_code_or_world_settings(reference, tmp_path):
    """A resumed run must not mix two physics in one dataset: meta.json records the fingerprint
    of the simulation code and the world's settings, and --resume refuses a run made by others
    (its finished shards stay as they are)."""
    from perception.resume import simulation_fingerprint

    out = tmp_path / "data"
    shutil.copytree(reference, out)
    meta = json.loads((out / "meta.json").read_text())
    assert meta["simulation_fingerprint"] == simulation_fingerprint()
    before = hashes(out)
    for key, value in (("simulation_fingerprint", "0123456789abcdef"),
                       ("world_config", {**meta["world_config"], "time_step": 0.5})):
        (out / "meta.json").write_text(json.dumps({**meta, key: value}))
        msg = error_of(["--out", str(out), "--resume", "--no-progress"], code=2)
        assert ("other simulation code" if key == "simulation_fingerprint" else "time_step") in msg
        assert hashes(out) == before


def test_cli_error_is_one_line_on_stderr(tmp_path):
    proc = subprocess.run(
        [sys.executable, "-m", "perception.collect", "--objects", "1", "--samples", "3", "--out", str(tmp_path / "d")],
        cwd=ROOT, capture_output=True, text=True, timeout=60,
    )
    assert proc.returncode == 2
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip() and not ln.startswith("pybullet build time")]
    assert len(lines) == 1 and lines[0].startswith("perception.collect: error: --objects 1"), proc.stderr


def test_samples_per_object_count(tmp_path):
    cfg = col.config_from_args(["--objects", "4", "2", "--samples", "30", "50", "--out", str(tmp_path / "d")])
    assert cfg.objects == (2, 4) and cfg.counts() == {2: 50, 4: 30}
    assert cfg.identity()["samples"] == [50, 30]
    assert col.config_from_args(["--objects", "3", "2", "--samples", "7", "--out", "x"]).counts() == {2: 7, 3: 7}
    tasks = col._plan(dataclasses.replace(cfg, shard_size=20))
    assert [(t.objects, t.index, t.samples) for t in tasks] == [(2, 0, 20), (2, 1, 20), (2, 2, 10), (4, 0, 20), (4, 1, 10)]
    assert "one value or one per object count" in error_of(["--objects", "2", "3", "4", "--samples", "1", "2", "--out", "x"])


@pytest.mark.sim
def test_table_placements_and_stacked_starts_are_collected(tmp_path):
    out = tmp_path / "rearrange"
    argv = ["--objects", "3", "--samples", "40", "--shard-size", "20", "--seed", "3", "--no-progress",
            "--table-share", "0.5", "--stacked-share", "1", "--out", str(out)]
    assert col.main(argv) == 0
    d = ds.load(out)
    table = d.action[:, 0] == d.action[:, 2]
    assert 5 < table.sum() < 35 and (d.action[table, 3] == 0).all()
    from perception import predicates

    first = d.step == 0
    stacked = [max(predicates.stack_heights(f.astype(np.float64))) > 1 for f in d.obj_pre[first]]
    assert np.mean(stacked) > 0.5  # episodes start from piles (a pile of one block per block is rare)
    ok = table & d.grasp_ok
    post_on_table = [predicates.on_table(d.obj_post[s].astype(np.float64))[d.action[s, 0]] for s in np.flatnonzero(ok)]
    assert np.mean(post_on_table) > 0.9  # a successful table placement leaves the block on the table
    meta = json.loads((out / "meta.json").read_text())
    assert meta["config"]["table_share"] == 0.5 and meta["config"]["stacked_share"] == 1.0
    msg = error_of([*argv[:-2], "--table-share", "0.2", "--out", str(out), "--resume"])
    assert "--table-share is 0.2" in msg


@pytest.mark.sim
def test_a_table_placement_refused_on_a_full_table_restarts_the_episode(tmp_path, monkeypatch):
    """With 6+ blocks a random table placement can find no free spot; the world refuses it
    before anything moves. The shard goes on with a new episode instead of failing."""
    from perception import shards
    from perception.world import TableFullError, TabletopWorld

    real, refused = TabletopWorld.execute, []

    def full_once(self, action):
        if action.to_table and not refused:
            refused.append(action)
            raise TableFullError("no free spot on the table (test)")
        return real(self, action)

    monkeypatch.setattr(TabletopWorld, "execute", full_once)
    (tmp_path / "n2").mkdir()
    task = shards.ShardTask(str(tmp_path), objects=2, index=0, samples=6, seed=5, fidelity="fast",
                            episode_length=4, table_share=0.5)
    entry = shards.collect_shard(task)
    assert refused and entry["table_full"] == 1 and entry["samples"] == 6
    data = np.load(tmp_path / "n2" / "shard_00000.npz")
    assert len(data["action"]) == 6 and int(data["interactions"]) == 6 + int(data["dropped"])
