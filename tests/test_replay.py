"""benchmarks.replay: agreement of replayed outcomes (hand-made keys), and a real replay of a
few recorded transitions in the simulator, resumed from its cache."""
import json

import numpy as np
import pytest

from benchmarks import replay


def keys(*values):
    return np.array([bytes([v]) for v in values], dtype=object)


def test_a_deterministic_world_agrees_and_a_coin_does_not():
    rng = np.random.default_rng(0)
    S, R = 400, 4
    pre = keys(*([1] * S))
    post = keys(*([2] * S))
    rep_pre = np.tile(pre[:, None], (1, R))
    valid = np.ones((S, R), bool)
    same = replay.repeatability(pre, post, rep_pre, np.tile(post[:, None], (1, R)), valid)
    assert same["agree"] == 1.0 and same["mode_share"] == 1.0 and same["all_agree"] == 1.0
    coin = np.where(rng.random((S, R)) < 0.5, bytes([2]), bytes([3])).astype(object)
    r = replay.repeatability(pre, post, rep_pre, coin, valid)
    assert 0.4 < r["agree"] < 0.6 and 0.5 < r["mode_share"] < 0.9 and r["all_agree"] < 0.2


def test_replays_from_another_symbolic_state_or_invalid_are_not_counted():
    pre, post = keys(1, 1), keys(2, 2)
    rep_pre = np.array([[bytes([1]), bytes([9])], [bytes([1]), bytes([1])]], dtype=object)
    rep_post = np.array([[bytes([2]), bytes([5])], [bytes([5]), bytes([2])]], dtype=object)
    valid = np.array([[True, True], [True, False]])
    r = replay.repeatability(pre, post, rep_pre, rep_post, valid)
    # counted: (0, 0) agrees, (1, 0) does not; (0, 1) starts elsewhere, (1, 1) is invalid
    assert r["agree"] == 0.5 and r["same_pre"] == 2 / 3 and r["transitions_counted"] == 2
    assert r["mode_share"] == 0.75  # transition 0: 2 of 2 alike; transition 1: 1 of 2


def test_bad_input_is_one_line(tmp_path, capsys):
    out = tmp_path / "out"
    assert replay.main(["--data", str(tmp_path / "none"), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert "no such data folder" in err and len(err.splitlines()) == 1
    assert not out.exists()  # nothing written
    assert replay.main(["--data", str(tmp_path), "--replays", "0"]) == 2


@pytest.mark.sim
def test_replay_of_collected_transitions_resumes_from_cache(tmp_path, monkeypatch, capsys):
    from perception.collect import main as collect

    data = tmp_path / "data"
    assert collect(["--objects", "2", "--samples", "96", "--workers", "1", "--seed", "3", "--out", str(data),
                    "--shard-size", "96", "--no-progress"]) == 0
    out = tmp_path / "out"
    argv = ["--data", str(data), "--transitions", "3", "--replays", "2", "--noise-mm", "0", "5",
            "--workers", "1", "--out", str(out)]
    assert replay.main(argv) == 0, capsys.readouterr().err
    r = json.loads((out / "replay.json").read_text())
    assert [(row["objects"], row["noise_mm"]) for row in r["rows"]] == [(2, 0.0), (2, 5.0)]
    caches = sorted((out / "raw" / "replay").glob("*.npz"))
    assert len(caches) == 2
    exact = np.load(caches[0])  # noise 0: the rebuilt pre-state is the recorded one
    assert exact["pre"].shape == (3, 2, 2, 9) and exact["valid"].all()
    from perception.dataset import load

    d = load(str(data))
    for row in r["rows"]:
        assert row["transitions"] == 3 and row["learned"]["replays"] == 6
        for fig in (row["learned"], row["truth"]):
            # 3 outcomes per transition (recorded + 2 replays): the most common is 1/3 to all of them
            assert fig["transitions_counted"] == 3 and 1 / 3 <= fig["mode_share"] <= 1.0
            assert (fig["all_agree"] == 1.0) == (fig["mode_share"] == 1.0)
    # noise 0: replays start from the recorded poses of a deterministic simulator and end alike,
    # in the true predicates and in the learned symbols
    for fig in (r["rows"][0]["learned"], r["rows"][0]["truth"]):
        assert fig["valid"] == fig["same_pre"] == 1.0
        assert fig["agree"] == fig["mode_share"] == fig["all_agree"] == 1.0
    # the recorded pre-poses come back (within a millimetre after the settle), for some test transitions of d
    recorded = d.obj_pre[:, :2, 2:5]
    for s in range(3):
        gap = np.abs(recorded - exact["pre"][s, 0][None, :, 2:5]).max(axis=(1, 2))
        assert gap.min() < 1e-3
    noisy = np.load(caches[1])["pre"][:, :, :, 2:4]
    assert np.abs(noisy - exact["pre"][:, :, :, 2:4]).max() > 1e-3  # 5 mm of noise moved the blocks
    # a second run replays nothing and gives the same figures
    monkeypatch.setattr(replay, "replay_all", lambda *a, **k: pytest.fail("replayed again"))
    assert replay.main(argv) == 0
    assert json.loads((out / "replay.json").read_text())["rows"] == r["rows"]
