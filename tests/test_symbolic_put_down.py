"""Table placements (put-down, stored as ?x == ?y) in the toy blocks world: learned as
one-argument operators, written as PDDL with one parameter, planned with by Fast Downward
to take stacks apart (the Sussman anomaly), and never merged with pick-and-place kinds."""
from __future__ import annotations

import numpy as np
import pytest

from symbolic.dataset import SymbolicDataset
from symbolic.operators import (TABLE_R, LearnConfig, OperatorSet, action_kinds, apply_operators,
                                exact_match, learn_operators)
from helpers.blocks import Blocks, goal_literals


def put_down(state: Blocks, x: int) -> Blocks:
    """Classic put-down: a clear x that is not on the table goes to the table."""
    s = state.copy()
    t, i = s.where(x)
    if i == len(t) - 1 and i > 0:
        del t[i]
        s.towers.append([x])
    return s


def make_dataset(n_samples, n_objects, seed, table_share=0.3):
    rng = np.random.default_rng(seed)
    parts = []
    for n in n_objects:
        rows = []
        while len(rows) < n_samples // len(n_objects):
            s = Blocks.random(n, rng, lift_subtower=False)
            if rng.random() < table_share:
                x = int(rng.integers(n))
                a, after = (x, int(rng.integers(-1, 2)), x, 0), put_down(s, x)
            else:
                x, y = (int(v) for v in rng.choice(n, size=2, replace=False))
                a, after = (x, 0, y, 0), s.step(x, 0, y, 0)
            rows.append((*s.symbols(1), a, *after.symbols(1)))
        pb, pr, act, qb, qr = (np.array(c) for c in zip(*rows))
        parts.append(SymbolicDataset(pb, pr, act, qb, qr, np.ones((len(act), n), bool)))
    return SymbolicDataset.concatenate(parts)


@pytest.fixture(scope="module")
def world():
    train = make_dataset(3000, [2, 3], seed=5)
    return train, learn_operators(train, LearnConfig())


def test_table_placements_are_their_own_kind():
    kinds = action_kinds(np.array([[0, 1, 0, 0], [0, 1, 2, -1]]))
    assert kinds.tolist() == [[1, TABLE_R], [1, -1]]


def test_put_down_operators_have_one_parameter_and_predict_held_out_data(world):
    train, ops = world
    downs = [op for op in ops if op.to_table]
    assert downs, [op.name for op in ops]
    for op in downs:
        assert op.name.startswith("put-down-") and op.parameters == ("?x",)
        assert all(k[1] == TABLE_R for k in op.offsets)  # never merged with pick-and-place
        text = " ".join(str(c) for c in op.preconditions + op.effects + op.lifted_effects)
        assert "?y" not in text
    test = make_dataset(1000, [2, 3, 4], seed=6)
    assert exact_match(ops, test) > 0.97
    # a clear block on another: put down, the block below becomes clear and x lands on the table
    s = Blocks([[0, 1]], [False, False], lift_subtower=False)
    bits, rel = apply_operators(ops, *s.symbols(1), (1, 0, 1, 0))
    want_bits, want_rel = put_down(s, 1).symbols(1)
    assert (bits == want_bits).all() and (rel == want_rel).all()


def test_domain_with_put_down_reads_back_and_round_trips(world, tmp_path):
    from symbolic.pddl import read_domain, write_domain, write_prob_domain

    _, ops = world
    again = OperatorSet.from_json(ops.to_json())
    assert again == ops
    path = write_domain(ops, tmp_path / "domain.pddl")
    domain = read_domain(path)
    downs = [a for a in domain.actions if a.name.startswith("put-down")]
    assert downs and all(len(a.parameters) == 1 for a in downs)
    prob = write_prob_domain(ops, tmp_path / "domain_prob.pddl").read_text()
    assert "(:action put-down" in prob and "?y" not in prob.split("(:action put-down", 1)[1].split("(:action", 1)[0]


def test_fast_downward_solves_the_sussman_anomaly_with_put_down(world):
    from planning.planner import plan_to_actions, solve
    from symbolic.pddl import make_problem

    _, ops = world
    long_ = [False, False, False]
    start = Blocks([[0, 2], [1]], long_, lift_subtower=False)  # o2 on o0, o1 on the table
    goal = Blocks([[2, 1, 0]], long_, lift_subtower=False)  # o1 on o2, o0 on o1
    names = ["o0", "o1", "o2"]
    res = solve(make_problem(ops, names, *start.symbols(1), goal_literals(goal, names)), "fast-downward", 60)
    assert res.status == "solved", res.message
    state = start
    for x, g, y, r in plan_to_actions(ops, res, names):
        state = put_down(state, x) if x == y else state.step(x, g, y, r)
    assert sorted(map(tuple, state.towers)) == [(2, 1, 0)]
    assert any(x == y for x, _, y, _ in plan_to_actions(ops, res, names))  # it had to unstack o2


def _far_pairs_dataset(n_samples=400, seed=0):
    """Put-downs of o0 (N = 3, one bit, heads r0 "above" and r1 "not above"): b0(o0) turns on
    and o0 ends above nothing. Each other block starts either below o0 (r0, not r1) or not
    (r1 already, nothing changes); the pattern "neither" never occurs in the data."""
    rng = np.random.default_rng(seed)
    S, N = n_samples, 3
    pb, pr = np.zeros((S, N, 1), bool), np.zeros((S, 2, N, N), bool)
    below = np.ones((S, N), bool)
    below[:, 2] = rng.random(S) < 0.5
    for z in (1, 2):
        pr[:, 0, 0, z] = below[:, z]
        pr[:, 1, 0, z] = ~below[:, z]
    qb, qr = pb.copy(), pr.copy()
    qb[:, 0, 0] = True
    qr[:, 0, 0, 1:] = False
    qr[:, 1, 0, 1:] = True
    act = np.tile([0, 0, 0, 0], (S, 1))
    return SymbolicDataset(pb, pr, act, qb, qr, np.ones((S, N), bool))


def test_post_state_classes_let_a_rule_drop_the_atom_it_writes():
    """With the trees' classes read as post-state values, "o0 ends above nothing" is learned for
    every other block, so a pattern the data never showed (a far block read neither above nor
    not above) is updated too; read as changes, the rule keeps "where o0 was above ?z"."""
    ds = _far_pairs_dataset()
    unseen_bits, unseen_rel = np.zeros((3, 1), bool), np.zeros((2, 3, 3), bool)
    unseen_rel[0, 0, 1] = True  # o1 below o0; o2 read as neither
    for post_classes, o2_updated in (("none", False), ("table", True), ("objects", True), ("all", True)):
        ops = learn_operators(ds, LearnConfig(min_support=5, lifted_post_classes=post_classes))
        assert exact_match(ops, ds) == 1.0
        bits, rel_ = apply_operators(ops, unseen_bits, unseen_rel, [0, 0, 0, 0])
        assert bits[0, 0] and not rel_[0, 0, 1] and rel_[1, 0, 1]
        assert bool(rel_[1, 0, 2]) == o2_updated and not rel_[0, 0, 2]
