"""Model inputs built from raw object features: the frame, and the per-object action row.

Raw object features are perception's `FEATURES = (short, long, x, y, z, qx, qy, qz, qw)`,
world frame, metres. Every model turns them into its input the same way (this module),
inside its forward pass, so a checkpoint alone maps raw features to predictions and symbols.

Object input (IN_FEATURES = 9 numbers per object, padded rows all zero):
    short, long        type one-hot, as given
    x, y, z            position in the model's frame (below)
    qx, qy, qz, qw     orientation quaternion, sign-canonicalised so that qw >= 0
                       (q and -q are the same rotation)

Frames (`frame` in every model config):
    "paper"  x, y, z relative to the grasped object (the paper's choice): an object's
             symbol then depends on which object the action grasps.
    "state"  (default) action-independent, so symbols are a function of the state alone,
             as the PDDL domain needs: x, y relative to a fixed point (STATE_ORIGIN_XY,
             the centre of the robot's workspace), so that an object's inputs change only
             when that object moves (a scene mean would shift every object's symbol when
             one block is moved); z relative to the resting height of a block on the table, i.e.
             z - (ground_z + 0.025) when the table-top height `ground_z` is known (from the
             dataset's meta), else z minus the lowest real object's z.

Action row (ACTION_FEATURES = 8 numbers per object):
    is_grasped, grasp offset one-hot (-1, 0, +1) on the grasped object's row only,
    is_target,  release offset one-hot (-1, 0, +1) on the target object's row only.
"""
from __future__ import annotations

import torch
import torch.nn.functional as F

FEATURES = ("short", "long", "x", "y", "z", "qx", "qy", "qz", "qw")
IN_FEATURES = 9
ACTION_FEATURES = 8
EFFECT_DIM = 6
FRAMES = ("paper", "state")
HALF_BLOCK = 0.025  # a resting block's centre above the table top (5 cm cubes and bars)
STATE_ORIGIN_XY = (0.725, 0.0)  # centre of perception's workspace; any fixed point would do


def object_inputs(obj: torch.Tensor, mask: torch.Tensor, action: torch.Tensor, frame: str,
                  ground_z: float | None = None) -> torch.Tensor:
    """Raw features (B, N, 9) -> frame features (B, N, 9); padded rows are zero."""
    B, N, _ = obj.shape
    m = mask.unsqueeze(-1).to(obj.dtype)  # (B, N, 1)
    typ, pos, quat = obj[..., 0:2], obj[..., 2:5], obj[..., 5:9]  # (B, N, 2) (B, N, 3) (B, N, 4)
    if frame == "paper":
        grasped = action[:, 0].clamp(0, N - 1)  # (B,)
        ref = pos[torch.arange(B, device=obj.device), grasped]  # (B, 3)
        rel = pos - ref[:, None, :]  # (B, N, 3)
    elif frame == "state":
        origin_xy = torch.tensor(STATE_ORIGIN_XY, dtype=obj.dtype, device=obj.device)  # (2,)
        if ground_z is None:
            inf = torch.full_like(pos[..., 2], float("inf"))  # (B, N)
            z0 = torch.where(mask, pos[..., 2], inf).amin(1)  # (B,)
            z0 = torch.where(torch.isfinite(z0), z0, torch.zeros_like(z0))  # no real objects
        else:
            z0 = torch.full((B,), ground_z + HALF_BLOCK, dtype=obj.dtype, device=obj.device)
        rel = torch.cat([pos[..., :2] - origin_xy,
                         pos[..., 2:3] - z0[:, None, None]], dim=-1)  # (B, N, 3)
    else:
        raise ValueError(f"unknown frame {frame!r}; expected one of {FRAMES}")
    sign = torch.where(quat[..., 3:4] < 0, -1.0, 1.0).to(obj.dtype)  # (B, N, 1)
    return torch.cat([typ, rel, quat * sign], dim=-1) * m  # (B, N, 9)


def action_rows(action: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """Action (B, 4) = [grasp index, grasp offset, target index, release offset] -> (B, N, 8)."""
    B, N = mask.shape
    idx = torch.arange(N, device=action.device)  # (N,)
    is_g = (idx[None, :] == action[:, 0:1]).to(torch.float32)[..., None]  # (B, N, 1)
    is_t = (idx[None, :] == action[:, 2:3]).to(torch.float32)[..., None]  # (B, N, 1)
    g_off = F.one_hot((action[:, 1] + 1).clamp(0, 2), 3).to(torch.float32)[:, None, :]  # (B, 1, 3)
    t_off = F.one_hot((action[:, 3] + 1).clamp(0, 2), 3).to(torch.float32)[:, None, :]  # (B, 1, 3)
    rows = torch.cat([is_g, is_g * g_off, is_t, is_t * t_off], dim=-1)  # (B, N, 8)
    return rows * mask.unsqueeze(-1).to(rows.dtype)  # (B, N, 8)


def offsets_onehot(action: torch.Tensor) -> torch.Tensor:
    """(B, 4) -> (B, 6): grasp offset one-hot, release offset one-hot (DeepSym's action)."""
    g = F.one_hot((action[:, 1] + 1).clamp(0, 2), 3)  # (B, 3)
    t = F.one_hot((action[:, 3] + 1).clamp(0, 2), 3)  # (B, 3)
    return torch.cat([g, t], dim=-1).to(torch.float32)  # (B, 6)
