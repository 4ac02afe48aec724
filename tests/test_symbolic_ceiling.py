"""benchmarks.symbolic_ceiling: the canonical lookup key and the ceiling it measures, on
hand-made symbolic states (no model, no simulator)."""
import numpy as np

from benchmarks import symbolic_ceiling as ceil

TABLE = 0.70 + 0.025  # centre height of a block resting on the table


def random_states(rng, S, N=4, B=2, H=2):
    bits = rng.random((S, N, B)) < 0.5
    rel = rng.random((S, H, N, N)) < 0.5
    return bits, rel


def test_key_ignores_the_order_of_the_other_objects():
    rng = np.random.default_rng(0)
    bits, rel = random_states(rng, 1)
    mask = np.ones((1, 4), bool)
    action = np.array([[0, 1, 1, -1]])
    perm = np.array([0, 1, 3, 2])  # swap the two objects that are neither ?x nor ?y
    k1, v1 = ceil.keys_and_values(bits, rel, bits, rel, action, mask)
    k2, v2 = ceil.keys_and_values(bits[:, perm], rel[:, :, perm][:, :, :, perm],
                                  bits[:, perm], rel[:, :, perm][:, :, :, perm], action, mask)
    assert k1 == k2 and v1 == v2
    # ... but not the roles: swapping ?x and ?y is another transition
    k3, _ = ceil.keys_and_values(bits, rel, bits, rel, np.array([[1, 1, 0, -1]]), mask)
    assert k3 != k1


def test_ceiling_is_full_for_a_deterministic_world_and_half_for_a_coin():
    rng = np.random.default_rng(1)
    S = 4000
    pre_bits = np.zeros((S, 2, 1), bool)
    pre_bits[:, 0, 0] = rng.random(S) < 0.5
    rel = np.zeros((S, 1, 2, 2), bool)
    action = np.tile([0, 0, 1, 0], (S, 1))
    mask = np.ones((S, 2), bool)
    fit, test = np.arange(3000), np.arange(3000, S)
    # deterministic: the action flips ?x's bit
    post = pre_bits.copy()
    post[:, 0, 0] = ~pre_bits[:, 0, 0]
    covered, correct = ceil.lookup_ceiling(*ceil.keys_and_values(pre_bits, rel, post, rel, action, mask), fit, test)
    assert covered.all() and correct.all()
    kv = ceil.keys_and_values(pre_bits, rel, post, rel, action, mask)
    covered, _ = ceil.lookup_ceiling(*kv, fit, test, min_seen=1000)  # each key seen ~1500 times
    assert covered.all()
    covered, _ = ceil.lookup_ceiling(*kv, fit, test, min_seen=3001)  # more than were fit
    assert not covered.any()
    # a fair coin decides the outcome: no table does better than about half
    post[:, 0, 0] = rng.random(S) < 0.5
    covered, correct = ceil.lookup_ceiling(*ceil.keys_and_values(pre_bits, rel, post, rel, action, mask), fit, test)
    assert covered.all() and 0.4 < correct.mean() < 0.6
    # a key never seen is not covered
    action2 = action.copy()
    action2[test, 3] = 1
    covered, _ = ceil.lookup_ceiling(*ceil.keys_and_values(pre_bits, rel, post, rel, action2, mask), fit, test)
    assert not covered.any()


def test_truth_state_offset_neighbour():
    short = lambda x, y: [1.0, 0.0, x, y, TABLE, 0, 0, 0, 1]
    obj = np.array([[short(0.7, 0.0), short(0.7, 0.075), short(0.7, 0.30), [0.0] * 9]])
    mask = np.array([[True, True, True, False]])
    bits, rel, fine = ceil.truth_state(obj, mask)
    assert bits[0, :3, 1].all() and not bits[0, :3, 0].any()  # on the table, not long
    assert not rel.any()  # nothing stacked
    near = fine[0, 1]
    assert near[0, 1] and near[1, 0] and near.sum() == 2  # 7.5 cm apart along y, both ways
    assert not fine[0, 0].any()  # aligned_y: no two centres within 1.25 cm in y


def test_bystander_stability_bins_by_displacement():
    short = lambda y, z=TABLE: [1.0, 0.0, 0.7, y, z, 0, 0, 0, 1]
    pre = np.array([[short(0.0), short(0.2), short(0.4)]] * 2)
    post = pre.copy()
    post[1, 2, 4] += 0.05  # second transition: the bystander (object 2) moved 5 cm up
    bits = np.zeros((2, 3, 1), bool)
    post_bits = bits.copy()
    post_bits[1, 2, 0] = True  # ... and changed a bit
    action = np.array([[0, 0, 1, 0]] * 2)
    rows = ceil.bystander_stability(pre, post, bits, post_bits, action, np.ones((2, 3), bool))
    assert [r["objects"] for r in rows] == [1, 0, 0, 0, 1]
    assert rows[0]["bit_change_rate"] == 0.0 and rows[-1]["bit_change_rate"] == 1.0 and rows[-1]["to_m"] is None


def test_data_size_curve_learns_a_deterministic_rule_from_any_share():
    from symbolic.dataset import SymbolicDataset
    rng = np.random.default_rng(2)
    S = 400
    pre_bits = np.zeros((S, 2, 1), bool)
    pre_bits[:, 0, 0] = rng.random(S) < 0.5
    post_bits = pre_bits.copy()
    post_bits[:, 0, 0] = True  # the action always sets ?x's bit
    rel = np.zeros((S, 1, 2, 2), bool)
    action = np.tile([0, 0, 1, 0], (S, 1))
    mask = np.ones((S, 2), bool)
    ds = SymbolicDataset(pre_bits, rel, action, post_bits, rel, mask)
    keys, values = ceil.keys_and_values(pre_bits, rel, post_bits, rel, action, mask)
    fit, test = np.arange(300), np.arange(300, S)
    rows = ceil.data_size_curve(ds, keys, values, fit, test, mask.sum(1)[test], shares=(0.25, 1.0))
    assert [r["fit_transitions"] for r in rows] == [75, 300]
    assert all(r["exact"] == 1.0 and r["covered"] == 1.0 and r["operators"] >= 1 for r in rows)


def test_bad_input_is_one_line_and_exit_2(tmp_path, capsys):
    out = ["--out", str(tmp_path / "out")]
    assert ceil.main(["--data", str(tmp_path / "nowhere"), *out]) == 2
    assert ceil.main(["--data", str(tmp_path), "--run", str(tmp_path / "norun"), *out]) == 2
    assert ceil.main(["--data", str(tmp_path), "--domain", str(tmp_path), *out]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 3 and all(line.startswith("error: ") for line in err)
    assert "no checkpoint" in err[1] and "operators.json" in err[2]


def test_error_breakdown_sorts_wrong_atoms_by_role():
    S, N = 2, 3
    mask = np.ones((S, N), bool)
    action = np.array([[0, 0, 1, 0], [0, 0, 1, 0]])  # ?x = 0, ?y = 1, object 2 is a bystander
    bits = np.zeros((S, N, 1), bool)
    post_rel = np.zeros((S, 1, N, N), bool)
    pred_rel = post_rel.copy()
    pred_rel[0, 0, 0, 1] = True   # transition 0: the ?x-?y atom wrong
    pred_rel[0, 0, 2, 0] = True   # ... and one between the bystander and ?x
    pred_rel[1, 0, 2, 2] = True   # transition 1: only the bystander's own atom wrong
    obj = np.zeros((S, N, 9))
    obj_post = obj.copy()
    obj_post[1, 2, 2] = 0.05      # the bystander moved 5 cm in transition 1
    rows = ceil.error_breakdown(bits, pred_rel, bits, post_rel, obj, obj_post, action, mask, mask.sum(1))
    (row,) = rows
    assert row["wrong"] == 1.0 and row["wrong_atoms"] == {"xy": 1, "x_or_y_other": 1, "others": 1}
    assert row["wrong_only_bystanders"] == 1 and row["bystander_moved"] == 0.5
    assert row["wrong_when_bystander_moved"] == 1.0 and row["wrong_with_bystander_moved"] == 1
