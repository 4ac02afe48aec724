"""Loss, the paper's effect error, and action-sequence prediction (paper Fig. 3).

Effect error (Table I): absolute error of each effect dimension averaged over the REAL
objects of all samples, summed over the 6 dimensions, in cm. `sum_cm_padded` is the same
sum with padded slots counted in the average as zero-error entries (the denominator is
samples x n_max), as the authors' code computed it; both are equal when no slot is padded.

Sequence prediction: for chains of k consecutive actions of one episode, start from the
simulator's state before the first action and, for each action, add the predicted lift
and release effects to every object, plus the recorded gripper `carry` to the objects
predicted to be lifted (predicted lift dz > LIFT_FRACTION x the dataset's lift height,
the median lift dz of grasped objects over successful grasps). Orientation and type are
kept from the start state. Error: the Euclidean distance between predicted and true
positions after the k-th action, averaged over real objects, then over chains (cm).
"""
from __future__ import annotations

import numpy as np
import torch

from .data import Data

LIFT_FRACTION = 0.5


def masked_mse(pred: torch.Tensor, target: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """Squared error summed over the 6 dims, averaged over real objects of the batch."""
    err = ((pred - target) ** 2).sum(-1)  # (B, N)
    err = torch.where(mask, err, torch.zeros_like(err))  # (B, N); NaN-safe on padded rows
    return err.sum() / mask.sum().clamp_min(1)


@torch.no_grad()
def effect_errors(model, data: Data, idx: torch.Tensor, batch_size: int = 8192) -> dict:
    abs_sum = torch.zeros(6, dtype=torch.float64)
    n_real = 0
    for s in range(0, len(idx), batch_size):
        b = idx[s:s + batch_size]
        mask = data.mask[b]  # (b, N)
        pred = model.predict(data.obj_pre[b], mask, data.action[b])  # (b, N, 6)
        err = (pred - data.effect[b]).abs()[mask]  # (R, 6)
        abs_sum += err.sum(0).double()
        n_real += int(mask.sum())
    slots = len(idx) * data.n_max
    per_dim = (abs_sum / max(n_real, 1) * 100).tolist()
    return {"per_dim_cm": per_dim, "sum_cm": float(sum(per_dim)),
            "sum_cm_padded": float(abs_sum.sum() / max(slots, 1) * 100),
            "n_samples": int(len(idx)), "n_objects": n_real}


def chains(data: Data, idx: torch.Tensor, k: int) -> torch.Tensor:
    """(W, k) sample indices of k consecutive steps of one episode, starts within `idx`."""
    idx = np.asarray(idx)
    ep, st = data.episode.numpy(), data.step.numpy()
    order = idx[np.lexsort((st[idx], ep[idx]))]  # samples sorted by (episode, step)
    if len(order) < k:
        return torch.zeros(0, k, dtype=torch.long)
    first, last = order[: len(order) - k + 1], order[k - 1:]
    ok = (ep[first] == ep[last]) & (st[last] - st[first] == k - 1)
    starts = np.flatnonzero(ok)
    return torch.from_numpy(order[starts[:, None] + np.arange(k)[None, :]])  # (W, k)


@torch.no_grad()
def rollout(effect_fn, data: Data, chain: torch.Tensor, lift_threshold: float) -> torch.Tensor:
    """Predicted positions (W, N, 3) after the chain's actions; effect_fn(obj, mask, action, t)."""
    obj = data.obj_pre[chain[:, 0]].clone()  # (W, N, 9)
    mask = data.mask[chain[:, 0]]  # (W, N)
    m = mask[..., None].to(obj.dtype)  # (W, N, 1)
    for t in range(chain.shape[1]):  # over time steps of the chain
        s = chain[:, t]  # (W,)
        eff = effect_fn(obj, mask, data.action[s], s)  # (W, N, 6)
        lifted = (eff[..., 2:3] > lift_threshold).to(obj.dtype)  # (W, N, 1)
        delta = eff[..., :3] + eff[..., 3:] + lifted * data.carry[s][:, None, :]  # (W, N, 3)
        obj[..., 2:5] = obj[..., 2:5] + delta * m
    return obj[..., 2:5]  # (W, N, 3)


def position_error_cm(pred_pos: torch.Tensor, data: Data, chain: torch.Tensor) -> torch.Tensor:
    """(W,) mean over real objects of the distance to the true final positions, in cm."""
    true = data.obj_post[chain[:, -1], :, 2:5]  # (W, N, 3)
    mask = data.mask[chain[:, 0]].to(pred_pos.dtype)  # (W, N)
    dist = (pred_pos - true).norm(dim=-1) * mask  # (W, N)
    return dist.sum(1) / mask.sum(1).clamp_min(1) * 100  # (W,)


def sequence_errors(model, data: Data, idx: torch.Tensor, lift_height: float,
                    max_actions: int = 5) -> dict:
    """Per chain length k: the model's error, plus two references on the same chains:
    'true_effects' (the recorded effects through the same composition: the data's floor)
    and 'no_motion' (every object stays where it was)."""
    thr = LIFT_FRACTION * lift_height
    out = {"lift_threshold_m": thr, "k": [], "model": [], "model_sem": [], "true_effects": [],
           "no_motion": [], "n_chains": []}
    model_fn = lambda obj, mask, action, s: model.predict(obj, mask, action)
    true_fn = lambda obj, mask, action, s: data.effect[s]
    still_fn = lambda obj, mask, action, s: torch.zeros_like(data.effect[s])
    for k in range(1, max_actions + 1):
        c = chains(data, idx, k)
        if len(c) == 0:
            break
        errs = [position_error_cm(rollout(fn, data, c, thr), data, c)
                for fn in (model_fn, true_fn, still_fn)]
        out["k"].append(k)
        out["n_chains"].append(len(c))
        out["model"].append(float(errs[0].mean()))
        out["model_sem"].append(float(errs[0].std() / max(len(c), 1) ** 0.5) if len(c) > 1 else 0.0)
        out["true_effects"].append(float(errs[1].mean()))
        out["no_motion"].append(float(errs[2].mean()))
    return out
