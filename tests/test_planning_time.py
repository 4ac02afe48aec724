"""benchmarks.planning_time: every scene planned --repeats times, the medians over every call;
benchmarks.translator_phases: where the translator's time goes on the same problems."""

import json

import pytest

from benchmarks import planning_time, translator_phases

pytestmark = pytest.mark.sim


def test_repeats_plan_every_scene_again_and_count_every_call(tmp_path):
    out = tmp_path / "pt"
    assert planning_time.main(["--objects", "3", "--scenes", "1", "--repeats", "2", "--out", str(out)]) == 0
    result = json.loads((out / "planning_time.json").read_text())
    rows = result["rows"]
    assert [(r["index"], r["repeat"]) for r in rows] == [(0, 0), (0, 1)]
    assert rows[0]["seed"] == rows[1]["seed"] and all(r["status"] == "solved" for r in rows)
    assert rows[0]["plan_length"] == rows[1]["plan_length"]  # the same scene, the same plan
    summary = result["summary"]["3"]
    assert (summary["scenes"], summary["calls"], summary["solved"]) == (1, 2, 1.0)
    assert "| 3 | 1 | 2 | 100% |" in (out / "planning_time.md").read_text()


def test_no_repeats_is_bad_input(tmp_path, capsys):
    assert planning_time.main(["--repeats", "0", "--out", str(tmp_path / "pt")]) == 2
    assert "--repeats must be positive" in capsys.readouterr().err
    assert not (tmp_path / "pt").exists()


def test_translator_phases_measure_the_lifted_effects_by_leaving_them_out(tmp_path):
    out = tmp_path / "tp"
    assert translator_phases.main(["--objects", "4", "--scenes", "1", "--out", str(out)]) == 0
    variants = json.loads((out / "translator_phases.json").read_text())["summary"]["4"]["variants"]
    assert list(variants) == list(translator_phases.VARIANTS)
    full, no_pairs, none = (variants[v] for v in translator_phases.VARIANTS)
    assert full["wall_s"] > 0 and full["Instantiating"] > 0 and full["operators"] > 0
    # the pair rules and then every lifted effect make the task the translator writes smaller
    assert full["task size"] > no_pairs["task size"] > none["task size"]
    assert "| 4 | no lifted |" in (out / "translator_phases.md").read_text()
