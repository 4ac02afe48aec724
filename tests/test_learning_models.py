"""Unit tests of learning/: features, models, symbols, data split, metrics (no CLI)."""
import numpy as np
import pytest
import torch

from learning import checkpoint, data as dataio
from learning.features import HALF_BLOCK, STATE_ORIGIN_XY, action_rows, object_inputs
from learning.metrics import chains, masked_mse, sequence_errors
from learning.models import KINDS, build_model, gumbel_sigmoid, init_weights, make_config
from learning.symbols import bits_to_codes, encode
from helpers.training import random_batch
from helpers.transitions import make_transitions

torch.set_num_threads(1)  # robust when the machine is busy


def _model(kind, seed=0, **kw):
    m = build_model(make_config(kind, n_max=kw.pop("n_max", 5), **kw))
    return init_weights(m, torch.Generator().manual_seed(seed)).eval()


VARIANTS = [("relational", {}), ("relational", {"relation": "pairwise"}),
            ("relational", {"relation": "pairwise-relative"}), ("deepsym", {}), ("attentive", {})]


@pytest.mark.parametrize("kind,extra", VARIANTS)
def test_shapes_and_padded_rows(kind, extra):
    model = _model(kind, **extra)
    obj, mask, action = random_batch()
    out = model(obj, mask, action)
    assert out.shape == (6, 4, 6)
    pred = model.predict(obj, mask, action)
    assert (pred[~mask] == 0).all() and torch.isfinite(pred).all()


@pytest.mark.parametrize("kind,extra", VARIANTS)
def test_padded_objects_change_nothing(kind, extra):
    model = _model(kind, **extra)
    obj, mask, action = random_batch()
    ref = model.predict(obj, mask, action)
    garbage = obj.clone()
    garbage[~mask] = 7.0  # whatever sits in padded rows must not matter
    assert torch.allclose(model.predict(garbage, mask, action)[mask], ref[mask], atol=1e-6)
    if kind != "deepsym":  # extra padded slots (DeepSym has a fixed slot count)
        wide = torch.cat([garbage, torch.full((6, 3, 9), -3.0)], dim=1)
        wmask = torch.cat([mask, torch.zeros(6, 3, dtype=torch.bool)], dim=1)
        out = model.predict(wide, wmask, action)
        assert torch.allclose(out[:, :4][mask], ref[mask], atol=1e-5)


@pytest.mark.parametrize("frame,relation", [("state", "dot"), ("paper", "dot"),
                                            ("state", "pairwise"), ("state", "pairwise-relative")])
def test_relational_permutation_equivariance(frame, relation):
    model = _model("relational", frame=frame, relation=relation)
    obj, mask, action = random_batch(B=5, N=4, seed=3)
    mask[:] = True
    perm = torch.tensor([2, 0, 3, 1])
    inv = torch.argsort(perm)
    pact = action.clone()
    pact[:, 0], pact[:, 2] = inv[action[:, 0]], inv[action[:, 2]]
    out, pout = model.predict(obj, mask, action), model.predict(obj[:, perm], mask, pact)
    assert torch.allclose(pout, out[:, perm], atol=1e-5)
    bits, rels = encode(model, obj, mask, action)
    pbits, prels = encode(model, obj[:, perm], mask, pact)
    assert (pbits == bits[:, perm]).all()
    assert (prels == rels[:, :, perm][:, :, :, perm]).all()


def test_pairwise_relation_of_untouched_pair_ignores_third_object():
    """With pair heads, moving object 2 leaves the relations between objects 0 and 1 as they were."""
    model = _model("relational", relation="pairwise")
    obj, mask, _ = random_batch(B=4, N=3, seed=5)
    mask[:] = True
    _, rels = encode(model, obj, mask)
    moved = obj.clone()
    moved[:, 2, 2:5] += torch.tensor([0.2, -0.1, 0.05])
    _, mrels = encode(model, moved, mask)
    assert (mrels[:, :, :2, :2] == rels[:, :, :2, :2]).all()
    with pytest.raises(ValueError, match="unknown relation"):
        _model("relational", relation="bilinear")


def test_relative_pair_heads_read_a_pair_the_same_wherever_it_stands():
    """pairwise-relative: a pair raised and shifted together keeps its relations (a two-block
    stack on top of a tall tower reads as one on the table); the absolute pair heads need not."""
    model = _model("relational", relation="pairwise-relative")
    obj, mask, _ = random_batch(B=4, N=3, seed=7)
    mask[:] = True
    _, rels = encode(model, obj, mask)
    raised = obj.clone()
    raised[:, :2, 2:5] += torch.tensor([0.1, -0.2, 0.35])  # objects 0 and 1 together
    _, rrels = encode(model, raised, mask)
    assert (rrels[:, :, :2, :2] == rels[:, :, :2, :2]).all()
    moved = obj.clone()
    moved[:, 1, 2:5] += torch.tensor([0.0, 0.0, 0.05])  # the offset itself still counts
    logits = model.symbol_logits(moved, mask, torch.zeros(4, 4, dtype=torch.long))[1]
    assert not torch.allclose(logits, model.symbol_logits(obj, mask, torch.zeros(4, 4, dtype=torch.long))[1])


def test_lowered_pair_reading_reads_a_pair_raised_together_as_on_the_table():
    """pair_reading="lowered": raising both objects of a pair by the same height leaves their
    relations as they were; the pair's own offset still counts; the absolute reading, the
    trained one, is the default; "capped" lowers only a pair standing higher than its cap, to the
    cap; "topped" lowers a pair until its upper object stands at the cap, its lower object at
    most to the table (a taller pair read as tall as the cap); heights are metres whatever the
    model's normalisation; an object with itself is read where it stands; a model without pair heads
    refuses the lowered reading."""
    model = _model("relational", relation="pairwise", ground_z=0.0)
    model.in_mean[4], model.in_std[4] = 0.016, 0.027  # heights normalised as data/main's are: the
    # readings' heights are metres all the same
    assert model.config.pair_reading == "absolute"
    obj, mask, _ = random_batch(B=6, N=3, seed=11)
    mask[:] = True
    obj[:, :, 4] = HALF_BLOCK + torch.tensor([0.0, 0.06, 0.3])  # on the table, one up, higher
    action = torch.zeros(6, 4, dtype=torch.long)
    absolute = model.symbol_logits(obj, mask, action)[1]
    checkpoint.set_pair_reading(model, "lowered")
    lowered = model.symbol_logits(obj, mask, action)[1]
    assert torch.allclose(lowered[:, :, 0, 1], absolute[:, :, 0, 1])  # lower block on the table already
    assert torch.allclose(torch.diagonal(lowered, dim1=2, dim2=3), torch.diagonal(absolute, dim1=2, dim2=3))
    raised = obj.clone()
    raised[:, :2, 4] += 0.24  # the pair four levels up
    high = model.symbol_logits(raised, mask, action)[1]
    assert torch.allclose(high[:, :, 0, 1], lowered[:, :, 0, 1], atol=1e-6)
    assert torch.allclose(high[:, :, 1, 0], lowered[:, :, 1, 0], atol=1e-6)
    checkpoint.set_pair_reading(model, "absolute")
    assert not torch.allclose(model.symbol_logits(raised, mask, action)[1][:, :, :2, :2],
                              lowered[:, :, :2, :2])
    checkpoint.set_pair_reading(model, "capped", 0.06)  # pairs above one block's height: at it
    capped = model.symbol_logits(raised, mask, action)[1]
    as_is = model.symbol_logits(obj, mask, action)[1]
    assert torch.allclose(as_is, absolute, atol=1e-6)  # no pair above the cap: read as it stands
    level_one = obj.clone()
    level_one[:, :2, 4] += 0.06
    one = model.symbol_logits(level_one, mask, action)[1]
    assert torch.allclose(capped[:, :, 0, 1], one[:, :, 0, 1], atol=1e-6)
    assert torch.allclose(capped[:, :, 1, 0], one[:, :, 1, 0], atol=1e-6)
    checkpoint.set_pair_reading(model, "topped", 0.18)  # the upper object at most three levels up
    topped = model.symbol_logits(raised, mask, action)[1]
    checkpoint.set_pair_reading(model, "absolute")
    level_two = obj.clone()
    level_two[:, :2, 4] += 0.12  # raised's pair (0, 1) moved down until its upper object is at 0.18
    two = model.symbol_logits(level_two, mask, action)[1]
    checkpoint.set_pair_reading(model, "topped", 0.18)
    assert torch.allclose(topped[:, :, 0, 1], two[:, :, 0, 1], atol=1e-6)
    assert torch.allclose(topped[:, :, 1, 0], two[:, :, 1, 0], atol=1e-6)
    tall = model.symbol_logits(obj, mask, action)[1]  # (0, 2) and (1, 2): 0.0 / 0.06 and 0.3 apart
    checkpoint.set_pair_reading(model, "absolute")
    shortened = obj.clone()
    shortened[:, 2, 4] = HALF_BLOCK + 0.18  # the upper object at the cap, the lower on the table
    short = model.symbol_logits(shortened, mask, action)[1]
    shortened[:, 1, 4] = HALF_BLOCK  # and object 1 on the table too
    short_1 = model.symbol_logits(shortened, mask, action)[1]
    assert torch.allclose(tall[:, :, 0, 2], short[:, :, 0, 2], atol=1e-6)  # a pair taller than the cap
    assert torch.allclose(tall[:, :, 1, 2], short_1[:, :, 1, 2], atol=1e-6)  # reads as tall as the cap
    assert torch.allclose(torch.diagonal(tall, dim1=2, dim2=3), torch.diagonal(absolute, dim1=2, dim2=3))
    with pytest.raises(ValueError, match="lowered"):
        checkpoint.set_pair_reading(_model("relational"), "lowered")
    with pytest.raises(ValueError, match="unknown pair reading"):
        checkpoint.set_pair_reading(model, "sideways")


def test_encode_is_deterministic_and_masks_padding():
    model = _model("relational")
    model.train()  # encode must not depend on the mode it finds the model in
    obj, mask, action = random_batch(B=8, seed=5)
    b1, r1 = encode(model, obj, mask)
    b2, r2 = encode(model, obj.numpy(), mask.numpy())
    assert b1.dtype == bool and r1.dtype == bool
    assert b1.shape == (8, 4, 4) and r1.shape == (8, 4, 4, 4)
    assert (b1 == b2).all() and (r1 == r2).all()
    pad = ~mask.numpy()
    assert not b1[pad].any()
    assert not r1.transpose(0, 2, 1, 3)[pad].any() and not r1.transpose(0, 3, 1, 2)[pad].any()
    assert model.training  # mode restored
    logits, _ = model.symbol_logits(obj, mask, action)
    assert (b1 == ((logits > 0) & mask[..., None]).numpy()).all()
    assert bits_to_codes(np.array([[True, False, True, True]]))[0] == "1011"


def test_encode_rules():
    obj, mask, action = random_batch()
    with pytest.raises(ValueError, match="paper"):
        encode(_model("relational", frame="paper"), obj, mask)
    with pytest.raises(ValueError, match="DeepSym"):
        encode(_model("deepsym"), obj, mask)
    bits, rels = encode(_model("attentive"), obj, mask)
    assert bits.shape == (6, 4, 4) and rels.shape == (6, 0, 4, 4)


def test_gumbel_hard_and_soft():
    logits = torch.randn(200, 8, requires_grad=True)
    g = torch.Generator().manual_seed(0)
    hard = gumbel_sigmoid(logits, 1.0, True, True, g)
    assert set(hard.unique().tolist()) <= {0.0, 1.0}
    hard.sum().backward()
    assert logits.grad.abs().sum() > 0  # straight-through gradient
    soft = gumbel_sigmoid(logits.detach(), 1.0, False, True, torch.Generator().manual_seed(0))
    assert ((soft > 0) & (soft < 1)).float().mean() > 0.99
    cold = gumbel_sigmoid(logits.detach(), 0.1, False, True, torch.Generator().manual_seed(0))
    assert (cold - 0.5).abs().mean() > (soft - 0.5).abs().mean()  # tau sharpens
    assert torch.equal(gumbel_sigmoid(logits, 1.0, True, False), (logits > 0).float())
    # the config flags change the model's behaviour in training
    obj, mask, action = random_batch()
    outs = []
    for hard_flag in (True, False):
        m = _model("relational", hard=hard_flag).train()
        outs.append(m(obj, mask, action, generator=torch.Generator().manual_seed(1)))
    assert not torch.allclose(outs[0], outs[1])


def test_features_frames():
    obj, mask, action = random_batch(B=4, seed=2)
    obj[..., 8] = -obj[..., 8]  # negative qw: canonicalised
    st = object_inputs(obj, mask, action, "state")
    origin = torch.tensor(STATE_ORIGIN_XY)
    assert torch.allclose(st[..., 2:4][mask], obj[..., 2:4][mask] - origin, atol=1e-6)
    # an object's state-frame inputs do not depend on the other objects
    moved = obj.clone()
    moved[:, 1, 2:5] += 0.3
    st_moved = object_inputs(moved, mask, action, "state", ground_z=0.5)
    st_ground = object_inputs(obj, mask, action, "state", ground_z=0.5)
    assert torch.equal(st_moved[:, 0], st_ground[:, 0])
    z = torch.where(mask, st[..., 4], torch.tensor(9.0))
    assert torch.allclose(z.min(1).values, torch.zeros(4), atol=1e-6)
    assert (st[..., 8][mask] >= 0).all() and (st[~mask] == 0).all()
    pp = object_inputs(obj, mask, action, "paper")
    assert torch.allclose(pp[torch.arange(4), action[:, 0], 2:5], torch.zeros(4, 3))
    gz = object_inputs(obj, mask, action, "state", ground_z=0.5)
    assert torch.allclose(gz[..., 4][mask], obj[..., 4][mask] - 0.525)
    rows = action_rows(action, mask)
    assert rows.shape == (4, 4, 8)
    assert (rows[..., 0].sum(1) == 1).all() and (rows[..., 4].sum(1) == 1).all()
    assert (rows[..., 1:4].sum((1, 2)) == 1).all()


def test_deepsym_slots_order():
    model = _model("deepsym", n_max=5)
    obj, mask, action = random_batch(B=6, N=4)
    slots, perm = model._slots(obj, mask, action)
    x = model.inputs(obj, mask, action)
    b = torch.arange(6)
    assert torch.allclose(slots[:, 0, :9], x[b, action[:, 0]])
    assert torch.allclose(slots[:, 1, :9], x[b, action[:, 2]])
    assert (slots[:, 4, 9] == 0).all()  # the fifth slot is always padding here
    assert (slots[..., 9].sum(1) == mask.sum(1)).all()


def test_tiny_dataset_overfits():
    d = dataio.from_transitions([make_transitions(12, 4, (2, 3), seed=4)])
    idx = torch.arange(len(d))
    model = build_model(make_config("relational", hidden=64))
    g = torch.Generator().manual_seed(0)
    init_weights(model, g)
    model.set_normaliser(dataio.normaliser(d, "state", idx=idx))
    opt = torch.optim.Adam(model.parameters(), lr=5e-3)
    losses = []
    for _ in range(150):
        pred = model.train()(d.obj_pre, d.mask, d.action, generator=g)
        loss = masked_mse(pred, model.normalise_effect(d.effect), d.mask)
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(loss.item())
    assert np.mean(losses[-10:]) < 0.1 * losses[0]


def test_split_by_episode():
    raw = make_transitions(50, 3, (2, 3), seed=7)
    d = dataio.from_transitions([raw])
    eps = {k: set(d.episode[v].tolist()) for k, v in d.split.items()}
    assert not (eps["train"] & eps["val"]) and not (eps["train"] & eps["test"]) and not (eps["val"] & eps["test"])
    assert [len(eps[k]) for k in ("train", "val", "test")] == [40, 5, 5]
    assert sum(len(v) for v in d.split.values()) == len(d)
    again = dataio.from_transitions([make_transitions(50, 3, (2, 3), seed=7)])
    assert all(torch.equal(d.split[k], again.split[k]) for k in d.split)
    other = make_transitions(30, 3, 4, seed=8)
    union = dataio.from_transitions([raw, other])
    assert union.n_max == 4 and len(union) == len(d) + 90
    assert torch.equal(union.split["test"][: len(d.split["test"])], d.split["test"])
    assert len(set(union.episode.tolist())) == 80
    two = dataio.from_transitions([raw], objects=[2])  # a subset keeps its part of each split
    assert two.n_max == 2 and (two.mask.sum(1) == 2).all()
    full_test = d.obj_pre[d.split["test"]][(d.mask[d.split["test"]].sum(1) == 2)][:, :2]
    assert torch.equal(two.obj_pre[two.split["test"]], full_test)
    with pytest.raises(dataio.DataError, match="no samples"):
        dataio.from_transitions([raw], objects=[5])


def test_check_rejects_bad_data():
    raw = make_transitions(5, 2, 2)
    raw.effect = raw.effect[:, :, :5]
    with pytest.raises(dataio.DataError, match="effect"):
        dataio.from_transitions([raw], ["x"])
    raw = make_transitions(5, 2, 2)
    raw.action[0, 0] = 7
    with pytest.raises(dataio.DataError, match="index"):
        dataio.from_transitions([raw], ["x"])
    raw = make_transitions(5, 2, 2)
    del raw.carry
    with pytest.raises(dataio.DataError, match="carry"):
        dataio.from_transitions([raw], ["x"])


def test_sequence_chains_and_recorded_effects_compose():
    d = dataio.from_transitions([make_transitions(20, 5, (2, 3, 4), seed=9)])
    test = d.split["test"]
    c3 = chains(d, test, 3)
    assert c3.shape[1] == 3 and len(c3) == 3 * len(set(d.episode[test].tolist()))
    assert (d.episode[c3] == d.episode[c3[:, :1]]).all()
    assert (d.step[c3[:, 1:]] - d.step[c3[:, :-1]] == 1).all()
    seq = sequence_errors(_model("relational"), d, test, dataio.lift_height(d), max_actions=5)
    assert seq["k"] == [1, 2, 3, 4, 5]
    assert max(seq["true_effects"]) < 1e-3  # recorded effects + carry reproduce the simulator
    assert min(seq["no_motion"]) > 1.0


@pytest.mark.parametrize("kind", KINDS)
def test_checkpoint_rebuilds_model(tmp_path, kind):
    model = _model(kind, n_max=4)
    model.set_normaliser({"in_mean": torch.rand(9), "in_std": torch.rand(9) + 0.5,
                          "eff_mean": torch.rand(6), "eff_std": torch.rand(6) + 0.5})
    path = tmp_path / "m.pt"
    checkpoint.save(path, model, epoch=3)
    loaded, meta = checkpoint.load_model(path)
    obj, mask, action = random_batch()
    assert torch.equal(loaded.predict(obj, mask, action), model.predict(obj, mask, action))
    assert meta["epoch"] == 3 and meta["model_config"]["kind"] == kind
    with pytest.raises(checkpoint.CheckpointError, match="not"):
        checkpoint.load_model(path, expect_kind="relational" if kind != "relational" else "deepsym")
