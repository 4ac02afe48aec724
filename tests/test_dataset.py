"""The shard format and the loader (no simulator: synthetic shards)."""

from __future__ import annotations

import hashlib
import json
import os
import time
import zipfile

import numpy as np
import pytest

from perception import dataset as ds


def fake_arrays(n: int, S: int, seed: int = 0, shard: int = 0) -> dict:
    rng = np.random.default_rng(seed)
    pre = rng.normal(size=(S, n, 9)).astype(np.float32)
    pre[:, :, :2] = 0
    pre[:, :, 0] = 1  # all short blocks
    grasp = rng.integers(0, n, S)
    target = (grasp + rng.integers(1, n, S)) % n
    action = np.stack([grasp, rng.integers(-1, 2, S), target, rng.integers(-1, 2, S)], axis=1)
    return {
        "obj_pre": pre,
        "obj_post": pre + 0.01,
        "action": action,
        "effect": rng.normal(size=(S, n, 6)),
        "carry": rng.normal(size=(S, 3)),
        "grasp_ok": rng.random(S) < 0.7,
        "episode": np.array([ds.episode_id(n, shard, k // 3) for k in range(S)]),
        "step": np.arange(S) % 3,
        "interactions": S + 1,
        "dropped": 1,
    }


def make_dataset(folder, layout: dict, complete: bool = True, order=None) -> dict:
    """layout: {n: [samples of shard 0, samples of shard 1, ...]} -> meta written to folder."""
    entries = []
    for n, sizes in layout.items():
        for i, S in enumerate(sizes):
            file = ds.shard_name(n, i)
            sha = ds.write_shard(os.path.join(folder, file), fake_arrays(n, S, seed=10 * n + i, shard=i))
            entries.append({"file": file, "objects": n, "index": i, "samples": S, "sha256": sha, "done": True})
    if order is not None:
        entries = [entries[k] for k in order]
    meta = {"format_version": ds.FORMAT_VERSION, "complete": complete, "shards": entries, "seed": 0}
    ds.write_meta(folder, meta)
    return meta


def one_line(e: Exception) -> str:
    msg = str(e)
    assert "\n" not in msg, msg
    return msg


# --- shards -----------------------------------------------------------------------------------
def test_write_read_roundtrip(tmp_path):
    arrays = fake_arrays(3, 7)
    path = tmp_path / "n3" / "shard_00000.npz"
    sha = ds.write_shard(path, arrays)
    assert sha == hashlib.sha256(path.read_bytes()).hexdigest()
    back = ds.read_shard(path, n_objects=3, samples=7, sha256=sha)
    for name, (dtype, _) in ds.SHARD_ARRAYS.items():
        assert back[name].dtype == np.dtype(dtype), name
        np.testing.assert_array_equal(back[name], np.asarray(arrays[name]).astype(dtype))
    assert int(back["interactions"]) == 8 and int(back["dropped"]) == 1
    with np.load(path) as z:  # a plain npz for numpy too
        np.testing.assert_array_equal(z["action"], arrays["action"])
    assert not [p for p in os.listdir(path.parent) if p.endswith(".tmp")]


def test_shard_bytes_do_not_depend_on_time(tmp_path):
    arrays = fake_arrays(2, 5)
    a = ds.write_shard(tmp_path / "a.npz", arrays)
    time.sleep(2.1)  # zip timestamps have 2 s resolution
    b = ds.write_shard(tmp_path / "b.npz", arrays)
    assert a == b
    assert (tmp_path / "a.npz").read_bytes() == (tmp_path / "b.npz").read_bytes()
    with zipfile.ZipFile(tmp_path / "a.npz") as zf:
        assert {i.date_time for i in zf.infolist()} == {ds.ZIP_DATE}


def test_write_shard_rejects_bad_arrays(tmp_path):
    arrays = fake_arrays(3, 4)
    arrays["effect"] = arrays["effect"][:, :2]
    with pytest.raises(ds.DatasetError, match="effect has shape"):
        ds.write_shard(tmp_path / "x.npz", arrays)
    assert not os.listdir(tmp_path)


# --- the loader ---------------------------------------------------------------------------------
def test_load_pads_and_masks_mixed_counts(tmp_path):
    # meta lists the shards out of order; the loader orders them by (objects, index)
    make_dataset(tmp_path, {2: [4, 3], 4: [5]}, order=[2, 1, 0])
    d = ds.load(tmp_path)
    assert len(d) == 12 and d.n_max == 4
    assert d.obj_pre.shape == (12, 4, 9) and d.obj_post.shape == (12, 4, 9) and d.effect.shape == (12, 4, 6)
    assert d.obj_pre.dtype == np.float32 and d.action.dtype == np.int64 and d.step.dtype == np.int32
    np.testing.assert_array_equal(d.n_objects, [2] * 7 + [4] * 5)
    np.testing.assert_array_equal(d.mask.sum(axis=1), d.n_objects)
    assert not d.obj_pre[~d.mask].any() and not d.effect[~d.mask].any() and not d.obj_post[~d.mask].any()
    first, second = fake_arrays(2, 4, seed=20, shard=0), fake_arrays(2, 3, seed=21, shard=1)
    np.testing.assert_array_equal(d.obj_pre[:4, :2], first["obj_pre"])
    np.testing.assert_array_equal(d.obj_pre[4:7, :2], second["obj_pre"])
    np.testing.assert_allclose(d.effect[7:, :4], fake_arrays(4, 5, seed=40)["effect"].astype(np.float32))
    assert d.meta["format_version"] == ds.FORMAT_VERSION
    only4 = ds.load(tmp_path, objects=[4])
    assert len(only4) == 5 and only4.n_max == 4 and only4.mask.all()
    only2 = ds.load(tmp_path, objects=2, n_max=6)
    assert only2.n_max == 6 and only2.mask.sum() == 14
    with pytest.raises(dataclass_frozen_error()):
        d.mask = None


def dataclass_frozen_error():
    import dataclasses

    return dataclasses.FrozenInstanceError


def test_load_missing_folder(tmp_path):
    with pytest.raises(ds.DatasetError, match="no such dataset folder") as e:
        ds.load(tmp_path / "nope")
    assert str(tmp_path / "nope") in one_line(e.value)


def test_load_missing_meta(tmp_path):
    ds.write_shard(tmp_path / "n2" / "shard_00000.npz", fake_arrays(2, 3))
    with pytest.raises(ds.DatasetError, match="missing") as e:
        ds.load(tmp_path)
    assert "meta.json" in one_line(e.value)


def test_load_wrong_version(tmp_path):
    meta = make_dataset(tmp_path, {2: [3]})
    meta["format_version"] = 99
    ds.write_meta(tmp_path, meta)
    with pytest.raises(ds.DatasetError, match="format version 99") as e:
        ds.load(tmp_path)
    assert "meta.json" in one_line(e.value)


def test_load_unreadable_meta(tmp_path):
    make_dataset(tmp_path, {2: [3]})
    (tmp_path / "meta.json").write_text("{not json")
    with pytest.raises(ds.DatasetError, match="unreadable") as e:
        ds.load(tmp_path)
    one_line(e.value)


@pytest.mark.parametrize("keep_sha", [True, False])
def test_load_truncated_shard(tmp_path, keep_sha):
    meta = make_dataset(tmp_path, {2: [3], 3: [4, 4]})
    if not keep_sha:  # without the victim's checksum the zip structure itself must catch it
        meta["shards"][2].pop("sha256")
        ds.write_meta(tmp_path, meta)
    victim = tmp_path / "n3" / "shard_00001.npz"
    data = victim.read_bytes()
    victim.write_bytes(data[: len(data) // 2])
    with pytest.raises(ds.DatasetError, match="truncated") as e:
        ds.load(tmp_path)
    assert str(victim) in one_line(e.value)


def test_load_corrupt_shard_bytes(tmp_path):
    meta = make_dataset(tmp_path, {2: [30]})
    for s in meta["shards"]:
        s.pop("sha256")
    ds.write_meta(tmp_path, meta)
    victim = tmp_path / "n2" / "shard_00000.npz"
    data = bytearray(victim.read_bytes())
    for k in range(200, 260):  # inside the first member's compressed data
        data[k] ^= 0xFF
    victim.write_bytes(bytes(data))
    with pytest.raises(ds.DatasetError, match="corrupt") as e:
        ds.load(tmp_path)
    assert str(victim) in one_line(e.value)


def test_load_checksum_mismatch(tmp_path):
    make_dataset(tmp_path, {2: [3, 3]})
    victim = tmp_path / "n2" / "shard_00001.npz"
    ds.write_shard(victim, fake_arrays(2, 3, seed=99))  # valid shard, but not the recorded one
    with pytest.raises(ds.DatasetError, match="checksum") as e:
        ds.load(tmp_path)
    assert str(victim) in one_line(e.value)


def test_load_mismatched_shapes(tmp_path):
    meta = make_dataset(tmp_path, {3: [4]})
    victim = tmp_path / "n3" / "shard_00000.npz"
    arrays = ds.read_shard(victim)
    arrays["effect"] = arrays["effect"][:3]  # S disagrees with obj_pre
    ds.atomic_write_bytes(victim, ds.shard_bytes(arrays))  # bypass write_shard's checks
    meta["shards"][0]["sha256"] = hashlib.sha256(victim.read_bytes()).hexdigest()
    ds.write_meta(tmp_path, meta)
    with pytest.raises(ds.DatasetError, match=r"effect has shape \(3, 3, 6\)") as e:
        ds.load(tmp_path)
    assert str(victim) in one_line(e.value)


def test_load_wrong_object_count_and_sample_count(tmp_path):
    meta = make_dataset(tmp_path, {3: [4]})
    victim = tmp_path / "n3" / "shard_00000.npz"
    meta["shards"][0]["sha256"] = ds.write_shard(victim, fake_arrays(2, 4))
    ds.write_meta(tmp_path, meta)
    with pytest.raises(ds.DatasetError, match="2-object scenes, expected 3") as e:
        ds.load(tmp_path)
    assert str(victim) in one_line(e.value)
    meta["shards"][0]["sha256"] = ds.write_shard(victim, fake_arrays(3, 5))
    ds.write_meta(tmp_path, meta)
    with pytest.raises(ds.DatasetError, match="holds 5 samples, meta.json says 4"):
        ds.load(tmp_path)


def test_load_missing_shard_file(tmp_path):
    make_dataset(tmp_path, {2: [3, 3]})
    victim = tmp_path / "n2" / "shard_00000.npz"
    victim.unlink()
    with pytest.raises(ds.DatasetError, match="missing") as e:
        ds.load(tmp_path)
    assert str(victim) in one_line(e.value)


def test_load_unfinished_dataset(tmp_path):
    meta = make_dataset(tmp_path, {2: [3, 3]}, complete=False)
    meta["shards"][1]["done"] = False
    ds.write_meta(tmp_path, meta)
    with pytest.raises(ds.DatasetError, match="unfinished.*--resume") as e:
        ds.load(tmp_path)
    one_line(e.value)
    assert len(ds.load(tmp_path, partial=True)) == 3


def test_load_unknown_object_count(tmp_path):
    make_dataset(tmp_path, {2: [3]})
    with pytest.raises(ds.DatasetError, match=r"no \[5\] object scenes"):
        ds.load(tmp_path, objects=[5])


def test_meta_is_json_with_sorted_keys(tmp_path):
    make_dataset(tmp_path, {2: [3]})
    text = (tmp_path / "meta.json").read_text()
    assert json.loads(text)["format_version"] == ds.FORMAT_VERSION
    assert not [p for p in os.listdir(tmp_path) if p.endswith(".tmp")]


def test_remove_temporaries(tmp_path):
    (tmp_path / "n2").mkdir()
    (tmp_path / "n2" / ".shard_00000.npz.abc.tmp").write_bytes(b"x")
    (tmp_path / "keep.npz").write_bytes(b"x")
    assert ds.remove_temporaries(tmp_path) == 1
    assert (tmp_path / "keep.npz").exists()


def test_episode_ids_unique():
    ids = {ds.episode_id(n, i, k) for n in (2, 3, 8) for i in (0, 1, ds.MAX_SHARDS - 1) for k in (0, 5, ds.MAX_EPISODES_PER_SHARD - 1)}
    assert len(ids) == 27 and max(ids) < 2**63
    with pytest.raises(ValueError):
        ds.episode_id(2, ds.MAX_SHARDS, 0)


# --- meta.json must agree with the shards (issue 16) ------------------------------------------
def make_collected(folder) -> dict:
    """A tiny finished dataset with the bookkeeping perception.collect writes (counts, stats)."""
    meta = make_dataset(folder, {2: [3, 3], 3: [4]})
    meta.update(created_by="perception.collect", counts={"2": 6, "3": 4},
                stats={"total": {"samples": 10}, "per_objects": {"2": {"samples": 6}, "3": {"samples": 4}}})
    ds.write_meta(folder, meta)
    return meta


def _drop_entry(meta):
    meta["shards"].pop(1)
    meta["counts"]["2"] = 3  # the counts made to agree: the file on disk still betrays it
    meta["stats"]["total"]["samples"] = 7
    meta["stats"]["per_objects"]["2"]["samples"] = 3


BREAKS = {
    "wrong counts": (lambda m: m["counts"].update({"2": 60}), r"meta.json: counts says 60 samples of 2 objects, the shard list holds 6"),
    "counts removed": (lambda m: m.pop("counts"), r"meta.json: no valid top-level counts"),
    "wrong total": (lambda m: m["stats"]["total"].update(samples=11), r"meta.json: stats.total.samples is 11, the finished shards hold 10"),
    "wrong per-object stats": (lambda m: m["stats"]["per_objects"]["3"].update(samples=1), r"stats.per_objects.3.samples is 1"),
    "shard unfinished": (lambda m: m["shards"][1].update(done=False), r"meta.json: marked complete, but shard n2/shard_00001.npz is not finished"),
    "entry removed": (_drop_entry, r"meta.json: shard file n2/shard_00001.npz is on disk but not listed in meta.json"),
    "entry twice": (lambda m: m["shards"].append(dict(m["shards"][0])), r"meta.json: shard n2/shard_00000.npz is listed twice"),
    "no sample count": (lambda m: m["shards"][2].pop("samples"), r"meta.json: shard n3/shard_00000.npz has no valid sample count"),
    "one sha256 removed": (lambda m: m["shards"][2].pop("sha256"), r"meta.json: finished shard n3/shard_00000.npz has no sha256"),
    "all sha256 removed": (lambda m: [s.pop("sha256") for s in m["shards"]], r"meta.json: finished shard n2/shard_00000.npz has no sha256"),
}


@pytest.mark.parametrize("case", list(BREAKS))
def test_load_refuses_meta_that_disagrees_with_the_shards(tmp_path, case):
    from learning import data as training_data

    meta = make_collected(tmp_path)
    assert len(ds.load(tmp_path)) == 10
    breaker, match = BREAKS[case]
    breaker(meta)
    ds.write_meta(tmp_path, meta)
    with pytest.raises(ds.DatasetError, match=match) as e:
        ds.load(tmp_path)
    assert str(tmp_path / "meta.json") in one_line(e.value)
    with pytest.raises(training_data.DataError, match=match) as e:  # training reads through the same loader
        training_data.load(tmp_path)
    one_line(e.value)


def test_intact_datasets_load(tmp_path):
    make_collected(tmp_path / "collected")
    d = ds.load(tmp_path / "collected")
    assert len(d) == 10 and d.meta["counts"] == {"2": 6, "3": 4}
    assert len(ds.load(tmp_path / "collected", objects=[3])) == 4
    make_dataset(tmp_path / "plain", {2: [3]})  # no counts or stats: not a collector's meta.json, nothing to compare
    assert len(ds.load(tmp_path / "plain")) == 3


def test_listed_shard_missing_even_when_not_loaded(tmp_path):
    make_collected(tmp_path)
    victim = tmp_path / "n2" / "shard_00001.npz"
    victim.unlink()
    with pytest.raises(ds.DatasetError, match="shard file is missing") as e:
        ds.load(tmp_path, objects=[3])
    assert str(victim) in one_line(e.value)


def test_sha256_refused_only_after_the_shard_itself_is_checked(tmp_path):
    meta = make_collected(tmp_path)
    victim = tmp_path / "n2" / "shard_00000.npz"
    victim.write_bytes(victim.read_bytes()[:100])
    meta["shards"][0].pop("sha256")
    ds.write_meta(tmp_path, meta)
    with pytest.raises(ds.DatasetError, match="truncated") as e:  # the broken file is named, not the bookkeeping
        ds.load(tmp_path)
    assert str(victim) in one_line(e.value)


def test_partial_load_of_a_collection_in_progress(tmp_path):
    # mid-collection: shard 1 written to disk but not yet recorded (the run stopped in between);
    # --resume adopts it, and partial=True loads the recorded finished shards only
    meta = make_collected(tmp_path)
    meta["complete"] = False
    meta["shards"][1]["done"] = False
    meta["shards"][1].pop("sha256")
    meta["stats"] = {"total": {"samples": 7}, "per_objects": {"2": {"samples": 3}, "3": {"samples": 4}}}
    ds.write_meta(tmp_path, meta)
    with pytest.raises(ds.DatasetError, match="collection unfinished.*--resume"):
        ds.load(tmp_path)
    assert len(ds.load(tmp_path, partial=True)) == 7
    (tmp_path / "n2" / "shard_00001.npz").unlink()  # a shard not yet written at all
    assert len(ds.load(tmp_path, partial=True)) == 7
