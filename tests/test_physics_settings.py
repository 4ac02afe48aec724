"""benchmarks.physics_settings: its statistics, and a small run that resumes from its cache."""

import json

import numpy as np
import pytest

from benchmarks import physics_settings as ps


def test_bootstrap_mean_resamples_whole_episodes():
    rng = np.random.default_rng(0)
    # two episodes, all ones and all zeros: the mean is 1/2 whatever the episode sizes' split,
    # and the error is large (two clusters), not the tiny error of 200 independent samples
    values = np.r_[np.ones(100), np.zeros(100)]
    episodes = np.r_[np.zeros(100, int), np.ones(100, int)]
    mean, se = ps.bootstrap_mean(values, episodes, rng)
    assert mean == 0.5 and se > 0.3
    mean, se = ps.bootstrap_mean(values, np.arange(200), rng)
    assert mean == 0.5 and 0.02 < se < 0.05
    mean, _ = ps.bootstrap_mean(np.r_[values, np.nan], np.r_[episodes, 2], rng)  # NaN: left out
    assert mean == 0.5


def test_paper_mix_weighs_the_counts_by_their_samples():
    assert ps.paper_mix({2: 100.0, 3: 100.0, 4: 100.0}) == pytest.approx(100.0)
    # 240K of the 540K samples at 4 objects, twice as slow there: the time is the sum of the parts
    assert ps.paper_mix({2: 200.0, 3: 200.0, 4: 100.0}) == pytest.approx(540_000 / (300_000 / 200 + 240_000 / 100))
    assert ps.paper_mix({3: 100.0, 4: 100.0}) is None


def test_sample_statistics_reads_riders_and_targets():
    lift = 0.15
    pre = np.zeros((1, 2, 9))
    post = np.zeros((1, 2, 9))
    post[0, :, 0] = 1.0  # short blocks
    post[0, :, 8] = 1.0
    post[0, 0, 2:5] = (0.6, 0.0, 0.775)  # block 0 on block 1
    post[0, 1, 2:5] = (0.6, 0.0, 0.725)
    effect = np.zeros((1, 2, 6))
    effect[0, 1, 2] = 0.9 * lift  # block 1 rode along while block 0 was lifted
    p = {"pre": pre, "post": post, "action": np.array([[0, 0, 1, 0]]), "effect": effect, "grasp_ok": np.array([True])}
    s = ps.sample_statistics(p, lift)
    assert s["ride_along"][0] == 1.0 and s["moved_at_pickup"][0] == 0.0
    assert s["on_target"][0] == 1.0 and s["grasp_success"][0] == 1.0 and s["tower_3_plus"][0] == 0.0
    p["grasp_ok"] = np.array([False])
    assert np.isnan(ps.sample_statistics(p, lift)["on_target"][0])  # of the grasped only


def test_a_small_run_agrees_with_itself_and_resumes_from_its_cache(tmp_path):
    argv = ["--objects", "2", "--samples", "12", "--pairs", "3", "--settings", "step60", "--workers", "1",
            "--out", str(tmp_path), "--name", "ps"]
    assert ps.main(argv) == 0
    first = json.loads((tmp_path / "ps.json").read_text())
    rows = {r["setting"]: r for r in first["rows"]}
    assert set(rows) == {"default", "step60"}  # the default always runs, first
    assert rows["default"]["samples"] == 12 and rows["default"]["paired_agreement"] == 1.0
    assert all(rows["default"][f"{k}_z"] == 0.0 for k in ps.STATISTICS)
    # a coarser step takes fewer steps per interaction
    assert rows["step60"]["steps_per_interaction"] < rows["default"]["steps_per_interaction"]
    cached = sorted(p.name for p in (tmp_path / "raw" / "ps").iterdir())
    assert len(cached) == 2 + 3  # 2 plays; replays of default, step60 and the noise floor
    assert ps.main(argv) == 0  # from the cache: the same outcomes
    again = json.loads((tmp_path / "ps.json").read_text())
    for a, b in zip(first["rows"], again["rows"]):
        assert {k: v for k, v in a.items() if k not in ("kept_per_cpu_s", "speedup")} == \
               {k: v for k, v in b.items() if k not in ("kept_per_cpu_s", "speedup")}
    assert "| step60: a 1/60 s time step |" in (tmp_path / "ps.md").read_text()


def test_unknown_setting_is_refused_in_one_line(tmp_path, capsys):
    assert ps.main(["--settings", "warp", "--out", str(tmp_path)]) == 2
    err = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
    assert len(err) == 1 and "--settings" in err[0]


def test_one_object_is_refused_in_one_line(tmp_path, capsys):
    assert ps.main(["--objects", "1", "--out", str(tmp_path)]) == 2
    err = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
    assert len(err) == 1 and "--objects" in err[0]
