"""The symbolic transition head (learning.transition) and `learning.train --symbolic-weight`."""
import dataclasses
import json

import pytest
import torch

from learning import checkpoint, data as dataio, train
from learning.models import build_model, init_weights, make_config
from learning.symbols import encode
from learning.train import batch_loss
from learning.transition import transition_loss
from helpers.training import FAST, load_state, random_batch, same_weights
from helpers.transitions import make_transitions


def _model(seed=0, **kw):
    m = build_model(make_config("relational", transition=True, relation="pairwise", **kw))
    return init_weights(m, torch.Generator().manual_seed(seed)).eval()


def test_transition_head_ignores_padded_objects():
    model = _model()
    obj, mask, action = random_batch()
    z, A = model.sample_symbols(obj, mask, action)
    bits, rel = model.transition_logits(z, A, mask, action)  # (B, N, nb), (B, H, N, N)
    wide_obj = torch.cat([obj, torch.full((6, 2, 9), 5.0)], dim=1)
    wide_mask = torch.cat([mask, torch.zeros(6, 2, dtype=torch.bool)], dim=1)
    wz, wA = model.sample_symbols(wide_obj, wide_mask, action)
    wbits, wrel = model.transition_logits(wz, wA, wide_mask, action)
    assert torch.allclose(wbits[:, :4][mask], bits[mask], atol=1e-5)
    pair = mask[:, None, :, None] & mask[:, None, None, :]  # (B, 1, N, N)
    pair = pair.expand_as(rel)
    assert torch.allclose(wrel[:, :, :4, :4][pair], rel[pair], atol=1e-5)
    # the loss counts real objects and pairs only
    post_bits, post_rel = torch.rand_like(bits), torch.rand_like(rel)
    loss = transition_loss(bits, rel, post_bits, post_rel, mask)
    wide_post_bits = torch.cat([post_bits, torch.rand(6, 2, bits.shape[-1])], dim=1)
    wide_post_rel = torch.rand_like(wrel)
    wide_post_rel[:, :, :4, :4] = post_rel
    assert torch.allclose(transition_loss(wbits, wrel, wide_post_bits, wide_post_rel, wide_mask), loss,
                          atol=1e-5)


def test_joint_training_makes_post_symbols_predictable():
    d = dataio.from_transitions([make_transitions(12, 4, (2, 3), seed=4)])
    idx = torch.arange(len(d))
    model = _model(hidden=64)
    model.set_normaliser(dataio.normaliser(d, "state", idx=idx))
    g = torch.Generator().manual_seed(0)
    opt = torch.optim.Adam(model.parameters(), lr=3e-3)
    symbolic = []
    for _ in range(150):
        model.train()
        loss, symbolic_loss = batch_loss(model, d, idx, g, 1.0)
        opt.zero_grad()
        loss.backward()
        opt.step()
        symbolic.append(symbolic_loss.item())
    assert sum(symbolic[-10:]) / 10 < 0.3 * symbolic[0]
    # the deterministic symbols the head predicts agree with the encoded post-state
    model.eval()
    with torch.no_grad():
        z, A = model.sample_symbols(d.obj_pre, d.mask, d.action)
        bits, rel = model.transition_logits(z, A, d.mask, d.action)
        z_post, A_post = model.sample_symbols(d.obj_post, d.mask, d.action)
    assert ((bits > 0).float() == z_post)[d.mask].float().mean() > 0.9


def test_cli_trains_resumes_and_checkpoint_rebuilds(data_dir, tmp_path):
    base = ["--data", str(data_dir), *FAST, "--relation", "pairwise", "--symbolic-weight", "0.5"]
    train.run_argv([*base, "--out", str(tmp_path / "full"), "--epochs", "2"])
    rows = [json.loads(l) for l in open(tmp_path / "full" / "metrics.jsonl")]
    assert all(r["transition_loss"] > 0 for r in rows)
    train.run_argv([*base, "--out", str(tmp_path / "part"), "--epochs", "2", "--stop-after", "1"])
    train.run_argv([*base, "--out", str(tmp_path / "part"), "--epochs", "2", "--resume"])
    assert same_weights(load_state(tmp_path / "full" / "last.pt"), load_state(tmp_path / "part" / "last.pt"))
    model, _ = checkpoint.load_model(str(tmp_path / "full" / "model.pt"))
    assert model.config.transition and hasattr(model, "transition")
    d = dataio.load([str(data_dir)])
    bits, rel = encode(model, d.obj_pre[:5], d.mask[:5])
    assert bits.shape[:2] == (5, d.n_max) and rel.shape[1] == model.config.n_heads
    # without the flag the paper's model has no transition head
    train.run_argv(["--data", str(data_dir), *FAST, "--out", str(tmp_path / "plain"), "--epochs", "1"])
    plain, _ = checkpoint.load_model(str(tmp_path / "plain" / "model.pt"))
    assert not plain.config.transition and not hasattr(plain, "transition")


def test_trained_targets_get_gradients_frozen_ones_do_not(data_dir):
    d = dataio.load([str(data_dir)])
    idx = torch.arange(32)
    for targets, reaches in (("frozen", False), ("trained", True)):
        model = _model(hidden=32).train()
        model.set_normaliser(dataio.normaliser(d, "state", idx=idx))
        post = d.obj_post.clone().requires_grad_(True)  # the target side's input features
        d_post = dataclasses.replace(d, obj_post=post)
        _, loss = batch_loss(model, d_post, idx, torch.Generator().manual_seed(0), 1.0, targets)
        grad = torch.autograd.grad(loss, post, allow_unused=True)[0]
        assert (grad is not None and grad.abs().sum() > 0) == reaches, targets


@pytest.mark.parametrize("argv,match", [(["--symbolic-weight", "-1"], "at least 0"),
                                        (["--symbolic-weight", "1", "--model", "deepsym"], "relational")])
def test_bad_symbolic_weight_is_a_one_line_error(data_dir, tmp_path, capsys, argv, match):
    with pytest.raises(SystemExit) as e:
        train.run_argv(["--data", str(data_dir), "--out", str(tmp_path / "x"), *FAST, *argv])
    assert e.value.code != 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and match in err[0]
