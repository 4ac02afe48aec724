"""What the operators know about the objects they do not name: `others_in_class` (a leaf of
its own for picks that disturb another block) and `reliability` (how often an operator's
whole predicted post-state is right), and the action costs planning takes from it."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from symbolic.operators import LearnConfig, OperatorSet, learn_operators, predict
from symbolic.pddl import domain_problem, operator_cost
from symbolic.learn import with_reliability

from test_symbolic_blocksworld import make_dataset


@pytest.fixture(scope="module")
def riding_world():
    """Sub-towers ride along when their bottom block is picked; b0 = clear, heads on + above.
    -> (dataset, operators, operators learned with others_in_class)."""
    ds = make_dataset(4000, [2, 3, 4, 5], 2, seed=0)
    return ds, learn_operators(ds, LearnConfig()), learn_operators(ds, LearnConfig(others_in_class=True))


def _centred(ops):
    return [op for op in ops if op.offset == (0, 0)]


def test_others_in_class_splits_off_picks_that_move_another_block(riding_world):
    _, plain, split = riding_world
    clear_x = "(b0 ?x)"
    # without the flag, picking a covered block and a clear one are one class (the atoms
    # over ?x, ?y change alike): no centred operator asks for ?x to be clear
    assert not any(clear_x in [c.pddl() for c in op.preconditions] for op in _centred(plain))
    # with it, the undisturbing picks get their own operator, and it needs ?x clear
    assert any(clear_x in [c.pddl() for c in op.preconditions] for op in _centred(split))
    assert any("(not (b0 ?x))" in [c.pddl() for c in op.preconditions] for op in _centred(split))
    # the split costs nothing in what the operators predict
    assert split.stats["train_exact_match"] >= plain.stats["train_exact_match"] - 0.005


def test_reliability_is_the_exact_share_of_the_transitions_an_operator_fires_on(riding_world):
    ds, ops, _ = riding_world
    b, r, fired = predict(ops, ds.pre_bits, ds.pre_rel, ds.action, ds.mask)
    ok = (b == ds.post_bits).all(axis=(1, 2)) & (r == ds.post_rel).all(axis=(1, 2, 3))
    for k, op in enumerate(ops):
        assert op.reliability == pytest.approx(ok[fired == k].mean())
    # an operator that forgets the blocks riding along keeps its leaf probability (the atoms
    # over ?x, ?y) but is no longer reliable
    k, op = max(((k, op) for k, op in enumerate(ops) if op.lifted_effects), key=lambda t: t[1].support)
    forgetful = list(ops.operators)
    forgetful[k] = replace(op, lifted_effects=())
    again = with_reliability(forgetful, ds)
    assert again[k].probability == op.probability
    assert again[k].reliability < op.reliability - 0.05
    assert operator_cost(again[k]) > operator_cost(op)


def test_reliability_round_trips_and_sets_the_action_cost(riding_world, tmp_path):
    _, ops, _ = riding_world
    back = OperatorSet.load(ops.save(tmp_path / "operators.json"))
    assert [op.reliability for op in back] == [op.reliability for op in ops]
    op = replace(ops.operators[0], probability=1.0, reliability=0.5)
    assert operator_cost(op) == 1 + round(-10 * np.log(0.5))
    assert operator_cost(replace(op, reliability=None)) == 1  # older domains: the leaf probability
    problem = domain_problem(ops, costs=True)
    assert problem.quality_metrics  # plans minimise the total cost


def test_reliability_split_keeps_every_prediction_and_tells_contexts_apart():
    """Where a covered block is picked, the rider often ends somewhere the operators cannot
    foresee (here: a relation of another object flipped in 70% of those transitions): the
    split gives those picks a copy of their own, with ?x not clear and a low reliability."""
    from symbolic.successor import exact_match

    ds = make_dataset(3000, [2, 3, 4], 1, seed=5)
    rng = np.random.default_rng(0)
    # make whole-state predictions fail on a share of the covered picks: flip a relation
    # between two other objects there (what a rider landing somewhere unforeseen looks like)
    covered = np.array([ds.pre_rel[s, 0, :, ds.action[s, 0]].any() for s in range(ds.n_samples)])
    noisy = covered & (rng.random(ds.n_samples) < 0.7) & (ds.mask.sum(1) >= 3)
    post_rel = ds.post_rel.copy()
    for s in np.flatnonzero(noisy):
        x, y = ds.action[s, 0], ds.action[s, 2]
        others = [o for o in np.flatnonzero(ds.mask[s]) if o not in (x, y)]
        post_rel[s, 0, others[0], x] = ~post_rel[s, 0, others[0], x]
    ds = replace(ds, post_rel=post_rel)
    plain = learn_operators(ds, LearnConfig())
    split = learn_operators(ds, LearnConfig(reliability_depth=2, reliability_min_support=30))
    assert len(split) > len(plain)
    assert exact_match(split, ds) == exact_match(plain, ds)  # same effects, same predictions
    ctx = [op for op in split if op.name.rsplit("-", 1)[-1].startswith("ctx")]
    assert ctx
    lo, hi = min(ctx, key=lambda op: op.reliability), max(ctx, key=lambda op: op.reliability)
    assert hi.reliability - lo.reliability > 0.4
    assert operator_cost(lo) > operator_cost(hi)
