"""benchmarks.symbolic: exact-match counting, grounding scores, domain size and the CLI, on
hand-made inputs (no simulator: the fresh 5/6-object collection is switched off)."""
import json
from pathlib import Path

import numpy as np
import pytest

from benchmarks import symbolic as bench
from symbolic.dataset import SymbolicDataset
from symbolic.evaluation import extraction_time
from symbolic.grounding import score
from symbolic.operators import OperatorSet, exact_match

FIXTURE = Path(__file__).parent / "fixtures" / "symbolic_blocks_operators.json"
TABLE = 0.70 + 0.025  # centre height of a block resting on the table (perception.world)


def block(long, x, y, z):
    return [0.0, 1.0, x, y, z, 0, 0, 0, 1] if long else [1.0, 0.0, x, y, z, 0, 0, 0, 1]


@pytest.fixture
def scenes():
    """Two pre-states: a long block on a short one plus a lone short block; two blocks side
    by side, aligned in y, and a padded slot."""
    obj = np.array([
        [block(False, 0.0, 0.0, TABLE), block(True, 0.0, 0.0, TABLE + 0.05), block(False, 0.3, 0.2, TABLE)],
        [block(True, 0.1, 0.0, TABLE), block(False, 0.3, 0.0, TABLE), [0.0] * 9],
    ])
    mask = np.array([[True, True, True], [True, True, False]])
    return obj, mask


def test_ground_truth_from_poses(scenes):
    un, bi = bench.ground_truth(*scenes)
    assert un["on_table"].tolist() == [[True, False, True], [True, True, False]]
    assert un["clear"].tolist() == [[False, True, True], [True, True, False]]
    assert un["long"].tolist() == [[False, True, False], [True, False, False]]
    assert bi["on(x,y)"][0, 1, 0] and bi["on(x,y)"].sum() == 1
    assert bi["on(y,x)"][0, 0, 1] and bi["on(y,x)"].sum() == 1
    assert bi["same_stack"][0, 0, 1] and bi["same_stack"][0, 1, 0] and bi["same_stack"].sum() == 2
    assert bi["aligned_y"][1, 0, 1] and not bi["aligned_y"][1, 0, 2]


def test_symbols_equal_to_predicates_get_agreement_one(scenes):
    obj, mask = scenes
    un, bi = bench.ground_truth(obj, mask)
    bits = np.stack([un["on_table"], ~un["clear"] & mask, un["long"], mask], axis=-1)  # b3: constant
    rel = np.stack([bi["on(x,y)"], bi["same_stack"]], axis=1)  # (S, H, N, N)
    g = bench.grounding(bits, rel, mask, un, bi)
    b0 = g["unary"]["b0(x)"]["on_table"]
    assert b0["agreement"] == 1.0 and not b0["negated"] and b0["mcc"] == pytest.approx(1.0) and b0["f1"] == 1.0
    b1 = g["unary"]["b1(x)"]["clear"]  # encodes the negation
    assert b1["agreement"] == 1.0 and b1["negated"] and b1["mcc"] == pytest.approx(1.0)
    best = g["best"]
    assert best["b0(x)"]["reads_as"] == "on_table"
    assert best["b1(x)"]["reads_as"] == "not clear"
    assert best["b2(x)"]["reads_as"] == "long" and best["b2(x)"]["agreement"] == 1.0
    assert best["b3(x)"]["constant"] and best["b3(x)"]["reads_as"].startswith("constant")
    assert best["r0(x,y)"]["reads_as"] == "on(x,y)" and best["r0(x,y)"]["agreement"] == 1.0
    assert g["binary"]["r0(x,y)"]["on(y,x)"]["agreement"] < 1.0  # the direction matters
    assert best["r1(x,y)"]["reads_as"] == "same_stack"
    # entries: 5 real objects; ordered pairs of distinct real objects: 6 + 2
    assert b0["n"] == 5 and g["binary"]["r0(x,y)"]["on(x,y)"]["n"] == 8


def test_score_of_a_half_right_symbol():
    s = score([1, 1, 0, 0], [1, 0, 1, 0])
    assert s["agreement"] == 0.5 and s["mcc"] == 0.0
    s = score([0, 0, 0, 1], [1, 1, 1, 1])  # constant truth: MCC undefined -> 0
    assert s["agreement"] == 0.75 and s["negated"] and s["mcc"] == 0.0


def _hand_made_dataset():
    """Transitions under the fixture's blocksworld operator (kind (0, 0); r0 = on, b0 = on table)."""
    N = 3
    pre_b = np.ones((N, 1), bool)
    pre_r = np.zeros((1, N, N), bool)
    good_b, good_r = pre_b.copy(), pre_r.copy()
    good_b[0, 0] = False
    good_r[0, 0, 1] = True
    samples = [  # (action, post bits, post rel, mask)
        ((0, 0, 1, 0), good_b, good_r, [1, 1, 1]),   # exact
        ((0, 0, 1, 0), pre_b, good_r, [1, 1, 1]),    # bits wrong
        ((0, 0, 1, 0), good_b, pre_r, [1, 1, 1]),    # relations wrong
        ((0, 1, 1, 0), pre_b, pre_r, [1, 1, 1]),     # kind (1, 0): no operator, nothing changes: exact
        ((0, 0, 1, 0), good_b * [[1], [1], [0]], good_r, [1, 1, 0]),  # 2 objects, exact
    ]
    act = np.array([s[0] for s in samples])
    mask = np.array([s[3] for s in samples], bool)
    pb = np.stack([pre_b & m[:, None] for m in mask])
    pr = np.stack([pre_r & (m[:, None] & m[None, :]) for m in mask])
    qb = np.stack([s[1].astype(bool) & m[:, None] for s, m in zip(samples, mask)])
    qr = np.stack([s[2] & (m[:, None] & m[None, :]) for s, m in zip(samples, mask)])
    return SymbolicDataset(pb, pr, act, qb, qr, mask)


def test_exact_match_counts():
    ops = OperatorSet.load(FIXTURE)
    ds = _hand_made_dataset()
    by = bench.exact_match_by_objects(ops, ds)
    three, two = by[3], by[2]
    assert three["n"] == 4 and three["exact_count"] == 2 and three["exact"] == 0.5
    assert three["bits_exact"] == 0.75 and three["rel_exact"] == 0.75
    assert three["fired"] == 0.75 and three["exact_when_fired"] == pytest.approx(1 / 3)
    assert three["exact_when_not_fired"] == 1.0 and three["no_change_baseline"] == 0.25
    assert two["n"] == 1 and two["exact"] == 1.0 and two["fired"] == 1.0
    assert exact_match(ops, ds) == pytest.approx(3 / 5)  # the same semantics as symbolic.operators
    only = bench.exact_match_by_objects(ops, ds, select=[0, 1])
    assert list(only) == [3] and only[3]["n"] == 2 and only[3]["exact"] == 0.5


def test_domain_size_of_the_fixture(tmp_path):
    ops = OperatorSet.load(FIXTURE)
    d = bench.domain_size(ops, tmp_path)
    assert d["predicates"] == 2 and d["actions"] == 1
    assert d["precondition_literals"] == 3 and d["existential_preconditions"] == 2
    assert d["effect_literals"] == 2 and d["lifted_effects"] == 1
    assert d["lifted_condition_literals"] == 1 and d["lifted_effect_literals"] == 1 and d["total_literals"] == 7
    assert d["extraction_time"]["seconds"] is None
    (tmp_path / "config.json").write_text(json.dumps({"run": "r", "extract_seconds": 12.5}))
    assert extraction_time(tmp_path)["seconds"] == 12.5


def test_missing_folders_are_one_line_errors(tmp_path, capsys):
    rc = bench.main(["--run", str(tmp_path / "nope"), "--domain", str(tmp_path), "--data", str(tmp_path),
                     "--fresh-objects", "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and err.startswith("error: --run") and "\n" not in err
    run = tmp_path / "run"
    run.mkdir()
    rc = bench.main(["--run", str(run), "--domain", str(tmp_path), "--data", str(tmp_path), "--fresh-objects",
                     "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and "no checkpoint" in err and "\n" not in err


def test_end_to_end_on_a_tiny_checkpoint(tmp_path, capsys):
    from learning import train
    from helpers.transitions import make_transitions, write_dataset

    data = write_dataset(make_transitions(12, 4, (2, 3), seed=5), tmp_path / "data")
    run = tmp_path / "run"
    train.run_argv(["--data", str(data), "--out", str(run), "--epochs", "1", "--batch-size", "64", "--hidden", "32",
                    "--no-progress", "--threads", "1"])
    domain = tmp_path / "domain"
    domain.mkdir()
    ops = {"format": "symbolic-operators/1", "n_bits": 4, "n_heads": 4, "groups": [], "config": {}, "stats": {},
           "operators": [{"name": "any", "parameters": ["?x", "?y"],
                          "offsets": [[g, r] for g in (-1, 0, 1) for r in (-1, 0, 1)],
                          "preconditions": [], "effects": ["(b0 ?x)"], "support": 1, "probability": 1.0}]}
    (domain / "operators.json").write_text(json.dumps(ops))
    out = tmp_path / "out"
    rc = bench.main(["--run", str(run), "--domain", str(domain), "--data", str(data), "--fresh-objects",
                     "--out", str(out)])
    assert rc == 0, capsys.readouterr().err
    r = json.loads((out / "symbolic.json").read_text())
    assert (out / "symbolic.md").is_file() and (out / "symbolic_grounding.png").stat().st_size > 1000
    assert {row["objects"] for row in r["exact_match"]} <= {2, 3}
    assert sum(row["n"] for row in r["exact_match"]) == r["split"]["test_transitions"] > 0
    assert all(row["fired"] == 1.0 for row in r["exact_match"])  # the operator always applies
    assert r["domain"]["actions"] == 1 and "r3(x,y)" in r["grounding"]["scores"]["best"]
    assert "data test split" in (out / "symbolic.md").read_text()
