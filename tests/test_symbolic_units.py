"""Unit tests of symbolic/: predicates and literals, the symbolic dataset, real-model binarising."""
from __future__ import annotations

import numpy as np
import pytest

from symbolic.dataset import SymbolicDataset
from symbolic.symbols import (W, X, Y, Z, ExistsLiteral, ForallEffect, Literal, Predicate, bit,
                              condition_from_json, make_predicates, rel)


# ------------------------------------------------------------------------------------------
# symbols
# ------------------------------------------------------------------------------------------
def test_predicates_have_stable_documented_names():
    preds = make_predicates(3, 2)
    assert [p.name for p in preds] == ["b0", "b1", "b2", "r0", "r1"]
    assert bit(3).doc == "object-symbol bit 3 is on (?a)"
    assert rel(1).doc == "relation head 1 holds (?a, ?b)"
    assert rel(1).pddl("block") == "(r1 ?a - block ?b - block)"
    assert Predicate.from_name("r12") == rel(12) and Predicate.from_name("b0") == bit(0)
    with pytest.raises(ValueError):
        Predicate.from_name("on")
    with pytest.raises(ValueError):
        bit(0)(X, Y)  # wrong arity


def test_literals_print_and_parse_pddl():
    lit = rel(2)(Z, X)
    assert lit.pddl() == "(r2 ?z ?x)" and (~lit).pddl() == "(not (r2 ?z ?x))"
    for l in (lit, ~lit, bit(0)("o1"), ~bit(4)(Y)):
        assert Literal.from_pddl(l.pddl()) == l
    ex = ExistsLiteral(Z, (~bit(1)(Z), rel(0)(Z, X)), positive=False)
    assert ex.pddl() == ("(not (exists (?z) (and (not (= ?z ?x)) (not (= ?z ?y)) "
                         "(not (b1 ?z)) (r0 ?z ?x))))")
    assert condition_from_json(ex.to_json()) == ex
    fe = ForallEffect((Z, W), (rel(0)(Z, X), rel(1)(Y, W)), (rel(1)(Z, W),), support=7, probability=0.5)
    assert fe.pddl("block").startswith("(forall (?z - block ?w - block) (when (and (not (= ?z ?x))")
    assert "(not (= ?w ?z))" in fe.pddl() and fe.pddl().endswith("(r1 ?z ?w)))")
    assert ForallEffect.from_json(fe.to_json()) == fe


def test_literal_evaluation_over_rows():
    bits = np.zeros((2, 3, 2), bool)
    rels = np.zeros((2, 1, 3, 3), bool)
    bits[0, 1, 1] = True
    rels[1, 0, 2, 0] = True  # sample 1: r0(2, 0)
    rows = np.array([0, 1])
    b = {X: np.array([0, 0]), Y: np.array([1, 1])}
    mask = np.ones((2, 3), bool)
    assert bit(1)(Y).evaluate(bits, rels, rows, b).tolist() == [True, False]
    ex = ExistsLiteral(Z, (rel(0)(Z, X),))
    assert ex.evaluate(bits, rels, rows, b, mask).tolist() == [False, True]
    mask[1, 2] = False  # a padded object never witnesses an existential
    assert ex.evaluate(bits, rels, rows, b, mask).tolist() == [False, False]



def test_an_existential_narrowed_by_the_literals_beside_it_means_the_same():
    """The planner gets existentials with fewer excluded objects where the preconditions
    already rule those out as witnesses (fewer ground axioms); wherever the preconditions
    hold, the narrowed condition is true exactly where the original is."""
    pre = (~rel(0)(Y, X), bit(0)(X))
    ex = ExistsLiteral(Z, (rel(0)(Z, X),), positive=False)
    assert ex.narrowed(pre).distinct_from == (X,)  # ?y is no witness: not r0(?y, ?x)
    assert ex.narrowed((rel(0)(Y, X),)) == ex  # ?y may be one: kept out as learned
    assert ex.narrowed(()) == ex
    both = ExistsLiteral(Z, (rel(0)(Z, Y), ~bit(1)(Z)))
    assert both.narrowed((bit(1)(X),)).distinct_from == (Y,)  # ?x fails the body's second literal
    rng = np.random.default_rng(0)
    S, N = 200, 5
    bits = rng.random((S, N, 2)) < 0.5
    rels = rng.random((S, 1, N, N)) < 0.3
    rows = np.arange(S)
    x, y = rng.integers(0, N, S), rng.integers(0, N, S)
    keep = x != y
    b = {X: x, Y: y}
    mask = np.ones((S, N), bool)
    for cond, beside in ((ex, pre), (~ex, pre), (both, (bit(1)(X),)), (~both, (bit(1)(X),))):
        holds = keep & np.all([lit.evaluate(bits, rels, rows, b) for lit in beside], axis=0)
        assert holds.sum() > 10  # the check sees cases where the preconditions hold
        before = cond.evaluate(bits, rels, rows, b, mask)
        after = cond.narrowed(beside).evaluate(bits, rels, rows, b, mask)
        assert (before[holds] == after[holds]).all()


# ------------------------------------------------------------------------------------------
# the symbolic dataset
# ------------------------------------------------------------------------------------------
def tiny(S=4, N=3, B=2, H=1, seed=0):
    rng = np.random.default_rng(seed)
    mask = np.ones((S, N), bool)
    if N > 2:
        mask[0, N - 1] = False  # a padded object
    pb = rng.random((S, N, B)) < 0.5
    pr = rng.random((S, H, N, N)) < 0.3
    pb &= mask[:, :, None]
    pr &= mask[:, None, :, None] & mask[:, None, None, :]
    act = np.array([[0, 0, 1, 0]] * S)
    return dict(pre_bits=pb, pre_rel=pr, action=act, post_bits=pb.copy(), post_rel=pr.copy(), mask=mask)


@pytest.mark.parametrize("change, message", [
    (lambda d: d.update(post_bits=d["post_bits"][:, :2]), "post_bits shape"),
    (lambda d: d.update(pre_rel=d["pre_rel"][..., :2]), "pre_rel must be"),
    (lambda d: d.update(action=d["action"][:, :3]), "action must be"),
    (lambda d: d["action"].__setitem__((1, 2), 5), "action y index out of range"),
    (lambda d: d["action"].__setitem__((0, 0), 2), "action x refers to a padded object in sample 0"),
    (lambda d: d["action"].__setitem__((3, 3), 2), "offset r must be in"),
    (lambda d: d["post_bits"].__setitem__((0, 2, 0), True), "post_bits has bits on for a padded object"),
    (lambda d: d["pre_rel"].__setitem__((0, 0, 0, 2), True), "pre_rel has a relation involving a padded"),
    (lambda d: d.update(post_bits=d["post_bits"] * 3), "must be binary"),
    (lambda d: d.update(action=d["action"] + 0.5), "action must be integer"),
])
def test_validation_gives_one_line_errors(change, message):
    d = tiny()
    change(d)
    with pytest.raises(ValueError, match=message) as e:
        SymbolicDataset(**d)
    assert "\n" not in str(e.value)


def test_save_load_and_errors(tmp_path):
    ds = SymbolicDataset(**tiny())
    path = ds.save(tmp_path / "symbols.npz")
    back = SymbolicDataset.load(tmp_path)  # a folder means its symbols.npz
    for k in ("pre_bits", "pre_rel", "action", "post_bits", "post_rel", "mask"):
        assert np.array_equal(getattr(back, k), getattr(ds, k))
    assert list(tmp_path.iterdir()) == [path]  # no temporary left behind
    with pytest.raises(ValueError, match="no such file"):
        SymbolicDataset.load(tmp_path / "nope.npz")
    np.savez(tmp_path / "bad.npz", pre_bits=ds.pre_bits)
    with pytest.raises(ValueError, match=r"bad.npz: missing arrays"):
        SymbolicDataset.load(tmp_path / "bad.npz")
    (tmp_path / "junk.npz").write_text("not a zip")
    with pytest.raises(ValueError, match="cannot read"):
        SymbolicDataset.load(tmp_path / "junk.npz")


def test_concatenate_pads_to_the_largest_object_count():
    a = SymbolicDataset(**tiny(S=3, N=2))
    b = SymbolicDataset(**tiny(S=5, N=4, seed=1))
    c = SymbolicDataset.concatenate([a, b])
    assert (c.n_samples, c.n_objects) == (8, 4)
    assert not c.mask[:3, 2:].any() and c.mask[1:3, :2].all() and np.array_equal(c.pre_rel[:3, :, :2, :2], a.pre_rel)
    with pytest.raises(ValueError, match="bits"):
        SymbolicDataset.concatenate([a, SymbolicDataset(**tiny(B=3))])


def test_summary_statistics():
    # 2 samples, 3 objects, x=0, y=1, object 2 untouched
    pb = np.zeros((2, 3, 2), bool)
    pr = np.zeros((2, 1, 3, 3), bool)
    pb[:, 2, 0] = True                  # object 2 has bit 0 in both samples
    pr[:, 0, 2, 0] = True               # r0(2, 0) in both samples
    qb, qr = pb.copy(), pr.copy()
    qb[1, 2, 1] = True                  # sample 1: object 2's bit 1 turns on
    qr[:, 0, 0, 1] = True               # both: r0(x, y) appears (bound, not untouched)
    ds = SymbolicDataset(pb, pr, np.array([[0, 0, 1, 0], [0, 1, 1, -1]]), qb, qr, np.ones((2, 3), bool))
    s = ds.summary()
    assert s["object_symbols"] == {"00": 4, "10": 2}
    assert s["bit_on_rate"] == [pytest.approx(2 / 6), 0.0]
    assert s["rel_on_rate"] == [pytest.approx(2 / 12)]
    st = s["stability"]
    assert st["untouched_objects"] == 2
    assert st["untouched_bits"] == 0.5
    assert st["untouched_with_bound"] == 1.0 and st["untouched_pairs"] == 1.0
    assert st["untouched_all"] == 0.5
    assert s["change_rate"] == 1.0 and s["action_kinds"] == {"g=0,r=0": 1, "g=1,r=-1": 1}
    assert "stability of untouched objects (2)" in ds.summary_markdown()


# ------------------------------------------------------------------------------------------
# binarising with a real (untrained) model through learning/'s checkpoint and symbol function
# ------------------------------------------------------------------------------------------
def test_load_encoder_and_binarise_with_a_real_checkpoint(tmp_path):
    from learning import checkpoint, models
    from symbolic.extract import binarise, load_encoder
    model = models.build_model(models.make_config("relational", n_bits=3, n_heads=2, hidden=16))
    run = tmp_path / "run"
    run.mkdir()
    checkpoint.save(run / "model.pt", model)
    encode = load_encoder(run)
    rng = np.random.default_rng(0)
    S, N = 40, 4
    obj = rng.normal(size=(S, N, 9)).astype(np.float32)
    mask = np.ones((S, N), bool)
    mask[::2, 3] = False
    obj[~mask] = 0
    action = np.array([[0, 0, 1, 0]] * S)
    ds = binarise(encode, obj, obj + 0.01, action, mask, batch_size=16)
    assert (ds.n_samples, ds.n_objects, ds.n_bits, ds.n_heads) == (S, N, 3, 2)
    assert not ds.pre_bits[::2, 3].any()


# ------------------------------------------------------------------------------------------
# a hand-written operator file (tests/fixtures): existential preconditions, forall effects
# ------------------------------------------------------------------------------------------
FIXTURE = __import__("pathlib").Path(__file__).parent / "fixtures" / "symbolic_blocks_operators.json"


def test_hand_written_operators_load_predict_and_plan(tmp_path):
    from symbolic.operators import OperatorSet, apply_operators
    from planning.planner import plan_to_actions, solve
    from symbolic.pddl import make_problem, prob_domain_text, read_domain, write_domain
    ops = OperatorSet.load(FIXTURE)
    assert OperatorSet.from_json(ops.to_json()) == ops
    # tower c on b on a; d on the table. b0 = on the table.
    names = ["a", "b", "c", "d"]
    bits = np.array([[1], [0], [0], [1]], bool)
    rels = np.zeros((1, 4, 4), bool)
    rels[0, 1, 0] = rels[0, 2, 1] = True
    b2, r2 = apply_operators(ops, bits, rels, [2, 0, 3, 0])  # c onto d
    assert r2[0, 2, 3] and not r2[0, 2, 1] and not b2[2, 0]
    b3, r3 = apply_operators(ops, bits, rels, [1, 0, 3, 0])  # b is not clear: not applicable
    assert (b3 == bits).all() and (r3 == rels).all()
    assert "(probabilistic\n   0.900000 (and" in prob_domain_text(ops)
    domain = read_domain(write_domain(ops, tmp_path / "domain.pddl"))
    goal = ["(r0 a b)", "(r0 b c)", "(r0 c d)"]  # invert the tower onto d
    for planner in ("fast-downward", "pyperplan"):
        res = solve(make_problem(domain, names, bits, rels, goal), planner, timeout=60)
        assert res.status == "solved", (planner, res.message)
        b, r = bits, rels
        for a in plan_to_actions(ops, res, names):
            b, r = apply_operators(ops, b, r, a)
        assert r[0, 0, 1] and r[0, 1, 2] and r[0, 2, 3]
    # domain.pddl + problem.pddl files fit together and read back as one problem
    from symbolic.pddl import read_problem, write_problem
    pfile = write_problem(make_problem(ops, names, bits, rels, goal), tmp_path / "problem.pddl")
    both = read_problem(tmp_path / "domain.pddl", pfile)
    assert len(both.all_objects) == 4 and len(both.goals) == 1
    assert solve(both, "fast-downward", timeout=60).status == "solved"


def test_make_problem_rejects_bad_input():
    from symbolic.operators import OperatorSet
    from symbolic.pddl import make_problem
    ops = OperatorSet.load(FIXTURE)
    bits, rels = np.zeros((2, 1), bool), np.zeros((1, 2, 2), bool)
    with pytest.raises(ValueError, match="unknown objects"):
        make_problem(ops, ["a", "b"], bits, rels, ["(r0 a q)"])
    with pytest.raises(ValueError, match="init_rel must be"):
        make_problem(ops, ["a", "b"], bits, rels[:, :1], ["(r0 a b)"])
    with pytest.raises(ValueError, match="PDDL names"):
        make_problem(ops, ["a", "b c"], bits, rels, [])
