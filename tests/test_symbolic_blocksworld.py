"""Operator learning on a toy blocks world with true blocksworld semantics.

The simulator (tests/helpers/blocks.py: Blocks) is the ground truth: symbols b0 = clear,
b1 = on the table, b2 = long; relation heads r0 = on(a, b) and, in the "above" world,
r1 = above(a, b); action (x, g, y, r) picks x and releases it on y.
"""
from __future__ import annotations

import json

import numpy as np
import pytest

from symbolic.dataset import SymbolicDataset
from symbolic.operators import (LearnConfig, OperatorSet, apply_operators, exact_match,
                                learn_operators, predict)

from helpers.blocks import Blocks, goal_literals, random_action


def make_dataset(n_samples, n_objects, n_heads, seed, lift_subtower=True):
    rng = np.random.default_rng(seed)
    parts = []
    for n in n_objects:
        pb, pr, act, qb, qr = [], [], [], [], []
        while len(act) < n_samples // len(n_objects):
            s = Blocks.random(n, rng, lift_subtower)
            a = random_action(s, rng)
            b0, r0 = s.symbols(n_heads)
            b1, r1 = s.step(*a).symbols(n_heads)
            pb.append(b0), pr.append(r0), act.append(a), qb.append(b1), qr.append(r1)
        parts.append(SymbolicDataset(np.array(pb), np.array(pr), np.array(act), np.array(qb),
                                     np.array(qr), np.ones((len(act), n), dtype=bool)))
    return SymbolicDataset.concatenate(parts)


def features(state: Blocks) -> np.ndarray:
    """(n, 3) continuous features: x (its tower's bottom block index / 10), z (level * 0.05), long."""
    f = np.zeros((state.n, 3), dtype=np.float32)
    for t in state.towers:
        for level, o in enumerate(t):
            f[o] = (t[0] / 10, level * 0.05, float(state.long[o]))
    return f


def encode_blocks(feats, mask, action=None):
    """Hand-made encoder from positions: bits (clear, on-table, long), heads (on, above)."""
    feats = np.asarray(feats)
    x, z, long_ = feats[..., 0], feats[..., 1], feats[..., 2]
    same = np.isclose(x[:, :, None], x[:, None, :]) & mask[:, :, None] & mask[:, None, :]
    dz = z[:, :, None] - z[:, None, :]  # z_i - z_j
    on = same & np.isclose(dz, 0.05)
    above = same & (dz > 0.01)
    clear = ~on.any(axis=1)  # nobody on i
    bits = np.stack([clear, np.isclose(z, 0), long_ > 0.5], axis=-1)
    return bits.astype(np.int64), np.stack([on, above], axis=1)


def make_features(n_samples, n_objects, seed, lift_subtower=True):
    """Raw transitions (obj_pre, obj_post, action, mask) padded to max(n_objects)."""
    rng = np.random.default_rng(seed)
    N = max(n_objects)
    pre = np.zeros((n_samples, N, 3), np.float32)
    post = np.zeros_like(pre)
    act = np.zeros((n_samples, 4), np.int64)
    mask = np.zeros((n_samples, N), bool)
    for s in range(n_samples):
        n = int(rng.choice(n_objects))
        st = Blocks.random(n, rng, lift_subtower)
        a = random_action(st, rng)
        pre[s, :n], post[s, :n], act[s], mask[s, :n] = features(st), features(st.step(*a)), a, True
    return pre, post, act, mask


# ------------------------------------------------------------------------------------------
# Learned operators = true semantics
# ------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def above_world():
    """Lifting sub-towers, heads on + above; 2-5 objects."""
    train = make_dataset(6000, [2, 3, 4, 5], 2, seed=0)
    test = make_dataset(1500, [2, 3, 4, 5], 2, seed=1)
    return train, test, learn_operators(train, LearnConfig())


@pytest.fixture(scope="module")
def classic_world():
    """Classic blocksworld (only clear blocks move), head on; learned from 2-3 objects."""
    train = make_dataset(3000, [2, 3], 1, seed=2, lift_subtower=False)
    return train, learn_operators(train, LearnConfig())


def test_hand_made_encoder_matches_simulator():
    rng = np.random.default_rng(3)
    for _ in range(50):
        st = Blocks.random(int(rng.integers(2, 6)), rng)
        bits, rel = encode_blocks(features(st)[None], np.ones((1, st.n), bool))
        tb, tr = st.symbols(2)
        assert (bits[0].astype(bool) == tb).all() and (rel[0] == tr).all()


def test_learned_operators_reproduce_held_out_transitions(above_world):
    train, test, ops = above_world
    assert ops.stats["train_exact_match"] >= 0.99
    hits = 0
    for s in range(test.n_samples):
        m = test.mask[s]
        b, r = apply_operators(ops, test.pre_bits[s][m], test.pre_rel[s][:, m][:, :, m], test.action[s])
        hits += (b == test.post_bits[s][m]).all() and (r == test.post_rel[s][:, m][:, :, m]).all()
    rate = hits / test.n_samples
    assert rate >= 0.99, rate
    assert rate == pytest.approx(exact_match(ops, test))  # batch and single successor agree


def test_lifted_effect_moves_the_riding_blocks(above_world):
    _, _, ops = above_world
    # 2 rides on 1 which stands on 0; 3 and 4 stand alone; all long. Move 1 (carrying 2) onto 4,
    # and also with 5 riding two levels up.
    for towers, x, y in (([[0, 1, 2], [3, 4]], 1, 4), ([[0, 1, 2, 5], [3], [4]], 1, 3)):
        st = Blocks(towers, [True] * sum(map(len, towers)))
        bits, rel = st.symbols(2)
        nxt = st.step(x, 0, y, 0)
        want_bits, want_rel = nxt.symbols(2)
        got_bits, got_rel = apply_operators(ops, bits, rel, [x, 0, y, 0])
        assert (got_bits == want_bits).all() and (got_rel == want_rel).all(), nxt.towers
        op = ops.operators[predict(ops, bits[None], rel[None], np.array([[x, 0, y, 0]]))[2][0]]
        assert any(len(le.vars) == 1 for le in op.lifted_effects)  # forall ?z effects
        assert any(len(le.vars) == 2 for le in op.lifted_effects)  # forall ?z ?w effects


def test_action_kinds_merge_where_they_behave_alike(above_world):
    _, _, ops = above_world
    assert len(ops.groups) < 9
    for grp in ops.groups:
        # the release offset matters (falling off short blocks), the grasp offset does not
        assert len({r == 0 for _, r in grp}) == 1
    r0 = [grp for grp in ops.groups if grp[0][1] == 0]
    assert len(r0) == 1 and len(r0[0]) == 3
    for op in ops.operators:
        assert op.name.startswith(f"pick-place-g{op.offset[0]}".replace("g-1", "gm1"))


def test_operators_json_round_trip(above_world, tmp_path):
    _, test, ops = above_world
    path = ops.save(tmp_path / "operators.json")
    back = OperatorSet.load(path)
    assert back == ops
    assert exact_match(back, test) == exact_match(ops, test)
    text = path.read_text()
    assert '"(r1 ?z ?y)"' in text or "forall" in text  # readable PDDL strings inside


def test_noisy_effects_give_probabilistic_outcomes(tmp_path):
    ds = make_dataset(3000, [2, 3], 1, seed=4, lift_subtower=False)
    rng = np.random.default_rng(0)
    flip = rng.random(ds.n_samples) < 0.1  # 10% of transitions: nothing happened
    post_bits = np.where(flip[:, None, None], ds.pre_bits, ds.post_bits)
    post_rel = np.where(flip[:, None, None, None], ds.pre_rel, ds.post_rel)
    noisy = SymbolicDataset(ds.pre_bits, ds.pre_rel, ds.action, post_bits, post_rel, ds.mask)
    ops = learn_operators(noisy, LearnConfig())
    assert len(ops) > 0
    for op in ops.operators:
        # the operator's effects are its leaf's most common outcome, over the min_probability 0.5
        assert op.probability == pytest.approx(op.outcomes[0].count / op.support)
        assert op.probability == max(o.probability for o in op.outcomes) > 0.5
        if op.support >= 100:
            assert 0.8 < op.probability < 1.0  # about 0.9
        assert sum(o.probability for o in op.outcomes) == pytest.approx(1.0)
        assert sum(o.count for o in op.outcomes) == op.support
    assert any(len(op.outcomes) > 1 for op in ops.operators)
    from symbolic.pddl import prob_domain_text
    text = prob_domain_text(ops)
    assert text.count("(probabilistic") == len(ops)
    assert text.count("(") == text.count(")")


# ------------------------------------------------------------------------------------------
# PDDL and planners
# ------------------------------------------------------------------------------------------
def test_domain_is_written_with_comments_and_reads_back(above_world, tmp_path):
    from unified_planning.io import PDDLWriter

    from symbolic.pddl import domain_problem, read_domain, write_domain, write_prob_domain
    _, _, ops = above_world
    path = write_domain(ops, tmp_path / "domain.pddl")
    text = path.read_text()
    assert "(r1 ?a - block ?b - block)  ; relation head 1 holds (?a, ?b)" in text
    assert "(b0 ?a - block)  ; object-symbol bit 0 is on (?a)" in text
    for op in ops.operators:
        assert f" ; {op.name}: execute with g={op.offset[0]} r={op.offset[1]}" in text
        assert f"support={op.support} p={op.probability:.4f}" in text
    assert "(forall (?z - block) (when" in text and "(forall (?z - block ?w - block) (when" in text
    back = read_domain(path)
    assert sorted(a.name for a in back.actions) == sorted(op.name for op in ops.operators)
    assert {f.name for f in back.fluents} == {p.name for p in ops.predicates}
    # the reader mirrors the writer: writing what was read gives the same domain
    again = PDDLWriter(back).get_domain().replace("learned-domain-domain", "learned-domain")
    assert again == PDDLWriter(domain_problem(ops)).get_domain()
    prob = write_prob_domain(ops, tmp_path / "domain_prob.pddl").read_text()
    assert prob.count("(probabilistic") == len(ops) and prob.count("(") == prob.count(")")


def _check_plan(ops, start, goal, res, names, n_heads=1):
    """Run the plan in the true simulator, predicting every step with the learned operators;
    the goal towers must stand at the end."""
    from planning.planner import plan_to_actions
    assert res.status == "solved", res.message
    actions = plan_to_actions(ops, res, names)
    state = start
    bits, rel = start.symbols(n_heads)
    for a in actions:
        state = state.step(*a)
        bits, rel = apply_operators(ops, bits, rel, a)
        want_bits, want_rel = state.symbols(n_heads)
        assert (bits == want_bits).all() and (rel == want_rel).all()  # model predicted the step
    _, goal_rel = goal.symbols(1)
    assert (rel[0] >= goal_rel[0]).all(), state.towers  # goal towers stand
    return actions


def test_fast_downward_solves_six_blocks_with_operators_from_three_block_data(classic_world):
    from planning.planner import solve
    from symbolic.pddl import make_problem
    _, ops = classic_world
    long_ = [True, False, True, True, False, True]
    start = Blocks([[0, 1, 2], [3], [4, 5]], long_, lift_subtower=False)
    goal = Blocks([[5, 4, 3], [2, 1, 0]], long_, lift_subtower=False)
    names = [f"o{i}" for i in range(6)]
    bits, rel = start.symbols(1)
    problem = make_problem(ops, names, bits, rel, goal_literals(goal, names))
    res = solve(problem, "fast-downward", timeout=60)
    actions = _check_plan(ops, start, goal, res, names)
    assert len(actions) >= 5


def test_pyperplan_solves_a_small_problem(classic_world, tmp_path):
    from planning.planner import solve
    from symbolic.pddl import make_problem, read_domain, write_domain
    _, ops = classic_world
    long_ = [True, False, True, True]
    start = Blocks([[0, 1], [2, 3]], long_, lift_subtower=False)
    goal = Blocks([[3, 2, 1, 0]], long_, lift_subtower=False)
    names = ["a", "b", "c", "d"]
    bits, rel = start.symbols(1)
    # from the written file this time: domain.pddl -> PDDLReader -> problem
    domain = read_domain(write_domain(ops, tmp_path / "domain.pddl"))
    problem = make_problem(domain, names, bits, rel, goal_literals(goal, names))
    res = solve(problem, "pyperplan", timeout=60)
    _check_plan(ops, start, goal, res, names)
    fd = solve(problem, "fast-downward", timeout=60)
    assert fd.status == "solved"


def test_fast_downward_plans_with_lifted_sub_tower_effects(above_world):
    """The learned domain with forall ?z and forall ?z ?w effects passes Fast Downward's
    translator, and its plan (moving sub-towers) works in the simulator."""
    from planning.planner import solve
    from symbolic.pddl import make_problem
    _, _, ops = above_world
    long_ = [True, True, False, True, True]
    start = Blocks([[0, 1, 2], [3], [4]], long_)
    goal = Blocks([[4, 0, 1, 2], [3]], long_)
    names = ["a", "b", "c", "d", "e"]
    bits, rel = start.symbols(2)
    goals = goal_literals(goal, names) + ["(b1 e)"]
    res = solve(make_problem(ops, names, bits, rel, goals), "fast-downward", timeout=60)
    actions = _check_plan(ops, start, goal, res, names, n_heads=2)
    assert len(actions) == 1  # the whole tower moves at once


def test_unreachable_goal_is_reported_unsolvable(classic_world):
    from planning.planner import solve
    from symbolic.pddl import make_problem
    _, ops = classic_world
    start = Blocks([[0, 1], [2]], [True] * 3, lift_subtower=False)
    bits, rel = start.symbols(1)
    # 0 on itself can never hold
    res = solve(make_problem(ops, ["a", "b", "c"], bits, rel, ["(r0 a a)"]), "fast-downward", 60)
    assert res.status == "unsolvable"
    bad = solve(make_problem(ops, ["a", "b", "c"], bits, rel, ["(r0 a b)"]), "no-such-planner")
    assert bad.status == "error"


# ------------------------------------------------------------------------------------------
# binarise() and the extract entry point, with the hand-made encoder standing in for a model
# ------------------------------------------------------------------------------------------
def test_binarise_with_a_hand_made_encoder():
    from symbolic.extract import binarise
    pre, post, act, mask = make_features(300, [2, 3, 4], seed=5)
    ds = binarise(encode_blocks, pre, post, act, mask, batch_size=64)
    assert (ds.n_samples, ds.n_objects, ds.n_bits, ds.n_heads) == (300, 4, 3, 2)
    rng = np.random.default_rng(5)
    for s in range(300):  # the same scenes, regenerated, give the simulator's own symbols
        n = int(rng.choice([2, 3, 4]))
        st = Blocks.random(n, rng)
        a = random_action(st, rng)
        tb, tr = st.symbols(2)
        nb, nr = st.step(*a).symbols(2)
        assert (ds.pre_bits[s, :n] == tb).all() and (ds.pre_rel[s, :, :n, :n] == tr).all()
        assert (ds.post_bits[s, :n] == nb).all() and (ds.post_rel[s, :, :n, :n] == nr).all()
        assert not ds.pre_bits[s, n:].any() and not ds.pre_rel[s][:, n:].any()

    def sloppy(f, m, a):  # an encoder that leaves garbage on padded objects
        bits, rel = encode_blocks(f, m, a)
        return np.ones_like(bits), rel | True
    ds2 = binarise(sloppy, pre, post, act, mask)
    assert not (ds2.pre_bits & ~mask[:, :, None]).any()  # cleared, so the dataset validates

    def soft(f, m, a):
        bits, rel = encode_blocks(f, m, a)
        return bits * 0.7, rel
    with pytest.raises(ValueError, match="non-binary bits"):
        binarise(soft, pre, post, act, mask)


@pytest.fixture
def fake_run(monkeypatch, tmp_path):
    """symbolic.extract with the hand-made encoder as 'model' and simulated features as data."""
    import symbolic.extract as ex
    run, data = tmp_path / "run", tmp_path / "data"
    run.mkdir(), data.mkdir()
    (run / "model.pt").write_bytes(b"")
    pre, post, act, mask = make_features(3000, [2, 3, 4], seed=6)
    monkeypatch.setattr(ex, "load_encoder", lambda r, *reading: encode_blocks)
    monkeypatch.setattr(ex, "load_transitions", lambda d: {"obj_pre": pre, "obj_post": post,
                                                           "action": act, "mask": mask})
    return ex, run, data, tmp_path / "out"


def test_extract_writes_the_domain_folder(fake_run, capsys):
    from symbolic.pddl import read_domain
    ex, run, data, out = fake_run
    rc = ex.main(["--run", str(run), "--data", str(data), "--out", str(out), "--no-progress"])
    assert rc == 0, capsys.readouterr().err
    for name in ("symbols.npz", "operators.json", "domain.pddl", "domain_prob.pddl", "report.md",
                 "config.json"):
        assert (out / name).is_file(), name
    ds = SymbolicDataset.load(out / "symbols.npz")
    assert ds.n_samples == 3000 and ds.n_heads == 2
    ops = OperatorSet.load(out / "operators.json")
    assert len(ops) > 0 and ops.stats["heldout_exact_match"] >= 0.97
    assert {a.name for a in read_domain(out / "domain.pddl").actions} == {o.name for o in ops}
    report = (out / "report.md").read_text()
    assert "held-out" in report and "stability of untouched objects" in report
    cfg = json.loads((out / "config.json").read_text())
    assert cfg["min_support"] == 5 and cfg["run"] == str(run)


def test_extract_without_a_checkpoint_is_a_one_line_error(tmp_path, capsys):
    from symbolic.extract import main
    (tmp_path / "run").mkdir()
    rc = main(["--run", str(tmp_path / "run"), "--data", str(tmp_path), "--out", str(tmp_path / "out")])
    assert rc == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: ") and "no checkpoint" in err[0]
    assert not (tmp_path / "out").exists()


def test_extract_rejects_data_that_does_not_match_the_model(fake_run, monkeypatch, capsys):
    ex, run, data, out = fake_run

    def wrong(f, m, a):
        raise ValueError(f"obj must be (B, N, 9) matching mask, got {tuple(np.shape(f))}")
    monkeypatch.setattr(ex, "load_encoder", lambda r, *reading: wrong)
    assert ex.main(["--run", str(run), "--data", str(data), "--out", str(out), "--no-progress"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "obj must be" in err[0]


def test_extract_reports_when_no_operator_is_learned(fake_run, monkeypatch, capsys):
    ex, run, data, out = fake_run
    pre, post, act, mask = make_features(200, [2, 3], seed=7)
    monkeypatch.setattr(ex, "load_transitions", lambda d: {"obj_pre": pre, "obj_post": pre,
                                                           "action": act, "mask": mask})
    assert ex.main(["--run", str(run), "--data", str(data), "--out", str(out), "--no-progress"]) == 3
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "no operator" in err[0]


@pytest.mark.parametrize("flag, value, expect", [
    ("--max-depth", "-3", "--max-depth must be >= 0"), ("--min-probability", "-1", "--min-probability"),
    ("--holdout", "2", "--holdout must be in [0, 1)"), ("--min-gain", "nan", "--min-gain"),
    ("--batch-size", "0", "--batch-size"), ("--min-support", "0", "--min-support"),
    ("--max-depth", "x", "invalid int value")])
def test_extract_bad_numbers_are_one_line_and_exit_2(tmp_path, capsys, flag, value, expect):
    from symbolic.extract import main
    assert main(["--data", str(tmp_path), "--out", str(tmp_path / "out"), flag, value]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and expect in err[0]
    assert not (tmp_path / "out").exists()


def test_extract_out_under_a_file_is_one_line(tmp_path, capsys):
    from symbolic.extract import main
    (tmp_path / "file").write_text("x")
    assert main(["--data", str(tmp_path), "--out", str(tmp_path / "file" / "sub")]) == 2
    assert "is a file" in capsys.readouterr().err


def test_interrupted_extraction_keeps_no_half_domain(fake_run, monkeypatch, capsys):
    ex, run, data, out = fake_run

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt
    monkeypatch.setattr(ex, "write_domain", interrupted)  # operators.json is written, then Ctrl-C
    assert ex.main(["--run", str(run), "--data", str(data), "--out", str(out), "--no-progress"]) == 130
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "interrupted" in err[0]
    assert not any(out.iterdir())
