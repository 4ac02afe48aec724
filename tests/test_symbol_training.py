"""benchmarks.symbol_training: train -> evaluate -> extract -> score per variant, resumable."""
import json

import pytest

from benchmarks import symbol_training as st
from helpers.transitions import make_transitions, write_dataset

FAST = "--hidden=32,--batch-size=64"


def test_variants_are_scored_and_a_rerun_reuses_every_stage(tmp_path, capsys):
    data = write_dataset(make_transitions(30, 4, (2, 3), seed=11), tmp_path / "data")
    argv = ["--data", str(data), "--epochs", "1", "--fresh-objects", "--out", str(tmp_path / "out"),
            "--variant", f"paper-loss={FAST}", "--variant", f"sym={FAST},--symbolic-weight=1",
            "--variant-seeds", "sym=0,1"]
    assert st.main(argv) == 0, capsys.readouterr().err
    r = json.loads((tmp_path / "out" / "symbol_training.json").read_text())
    assert set(r["table"]) == {"paper-loss", "sym"}
    raw = tmp_path / "out" / "raw" / "symbol_training"
    for name, row in r["table"].items():
        assert set(row["exact"]) == {"2", "3"}
        for n in ("2", "3"):
            # each seed's figure is its benchmarks.symbolic run's; the table gives their mean
            scored = [json.loads((raw / name / f"seed{s}" / "bench" / "symbolic.json").read_text())["exact_match"]
                      for s in row["seeds"]]
            per_seed = [next(x for x in rows if str(x["objects"]) == n) for rows in scored]
            assert row["exact_per_seed"][n] == [x["exact"] for x in per_seed]
            assert row["exact"][n] == pytest.approx(sum(x["exact"] for x in per_seed) / len(per_seed))
            # a sample matches exactly only when its bits and its relations both match
            assert row["exact"][n] <= min(row["bits_exact"][n], row["rel_exact"][n]) + 1e-12
        assert row["effect_cm"] > 0 and row["operators"] >= 1
    assert r["table"]["paper-loss"]["seeds"] == [0] and r["table"]["sym"]["seeds"] == [0, 1]
    assert r["runs"]["sym"][0]["transition_loss"] > 0 and r["runs"]["paper-loss"][0]["transition_loss"] is None
    model = tmp_path / "out" / "raw" / "symbol_training" / "sym" / "seed0" / "run" / "model.pt"
    before = model.stat().st_mtime_ns
    assert st.main(argv) == 0
    assert model.stat().st_mtime_ns == before  # finished runs are not trained again
    assert json.loads((tmp_path / "out" / "symbol_training.json").read_text())["table"] == r["table"]
    md = (tmp_path / "out" / "symbol_training.md").read_text()
    assert "| sym |" in md and "| paper-loss | 2 | " in md and "seed 1 |" in md
    assert md.split("| paper-loss | 2 | ")[1].split("\n")[0].endswith("| - |")  # no seed 1 for paper-loss


@pytest.mark.parametrize("variant", ["no-equals-sign", "=--bits=2"])
def test_bad_variant_is_a_one_line_error(tmp_path, capsys, variant):
    assert st.main(["--data", str(tmp_path), "--variant", variant]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert "NAME=FLAGS" in err[-1]


def test_variant_seeds_must_name_a_variant(tmp_path, capsys):
    assert st.main(["--data", str(tmp_path), "--variant", "a=", "--variant-seeds", "b=1"]) == 2
    assert "one of the variants (a)" in capsys.readouterr().err


def test_missing_data_is_a_one_line_error(tmp_path, capsys):
    assert st.main(["--data", str(tmp_path / "nope"), "--out", str(tmp_path / "out")]) == 2
    assert "no meta.json" in capsys.readouterr().err
