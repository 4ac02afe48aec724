"""Ground-truth predicates computed from object features (the simulator's poses).

They are never given to the learner. They describe the data (stack heights in meta.json),
ground the learned symbols (symbolic/ grounding report) and judge plans (planning/).
Every function takes the (N, 9) feature array of `perception.world.FEATURES`.
"""

from __future__ import annotations

import numpy as np

from perception.world import BLOCK_HALF, LONG, SHORT, TABLE_TOP_Z

CONTACT_TOL = 0.012  # m: a bottom face this close to a top face rests on it
ALIGN_TOL = 0.0125  # m: y-alignment tolerance of aligned_y


def block_types(features: np.ndarray) -> np.ndarray:
    """(N,) 0 short, 1 long, -1 for padded rows (both one-hot entries zero)."""
    types = np.where(features[:, 1] > 0.5, LONG, SHORT)
    return np.where(features[:, :2].sum(axis=1) > 0.5, types, -1)


def rotation_matrices(quaternions: np.ndarray) -> np.ndarray:
    """(N, 4) xyzw quaternions -> (N, 3, 3) rotation matrices."""
    q = quaternions / np.maximum(np.linalg.norm(quaternions, axis=1, keepdims=True), 1e-12)
    x, y, z, w = q.T
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
            np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
            np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
        ],
        axis=1,
    )


def aabbs(features: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned bounds (N, 3) min and max of each block from its pose and type."""
    types = np.clip(block_types(features), 0, 1)
    half = np.array([BLOCK_HALF[SHORT], BLOCK_HALF[LONG]])[types]  # (N, 3)
    extent = np.einsum("nij,nj->ni", np.abs(rotation_matrices(features[:, 5:9])), half)
    center = features[:, 2:5]
    return center - extent, center + extent


def upright(features: np.ndarray, tol_deg: float = 10.0) -> np.ndarray:
    """(N,) the block's z axis within tol_deg of vertical."""
    z_axis = rotation_matrices(features[:, 5:9])[:, :, 2]
    return z_axis[:, 2] > np.cos(np.radians(tol_deg))


def on(features: np.ndarray) -> np.ndarray:
    """(N, N) on[i, j]: block i rests on block j (footprints overlap, faces in contact)."""
    lo, hi = aabbs(features)
    overlap_x = (lo[:, None, 0] < hi[None, :, 0] - 1e-3) & (hi[:, None, 0] > lo[None, :, 0] + 1e-3)
    overlap_y = (lo[:, None, 1] < hi[None, :, 1] - 1e-3) & (hi[:, None, 1] > lo[None, :, 1] + 1e-3)
    touching = np.abs(lo[:, None, 2] - hi[None, :, 2]) < CONTACT_TOL
    above = features[:, None, 4] > features[None, :, 4]
    result = overlap_x & overlap_y & touching & above
    np.fill_diagonal(result, False)
    real = block_types(features) >= 0
    return result & real[:, None] & real[None, :]


def on_table(features: np.ndarray) -> np.ndarray:
    lo, _ = aabbs(features)
    return (lo[:, 2] < TABLE_TOP_Z + CONTACT_TOL) & (block_types(features) >= 0)


def clear(features: np.ndarray, on_rel: np.ndarray | None = None) -> np.ndarray:
    """(N,) nothing rests on the block; `on_rel`: `on(features)`, where the caller has it."""
    on_rel = on(features) if on_rel is None else on_rel
    return ~on_rel.any(axis=0) & (block_types(features) >= 0)


def levels(features: np.ndarray, on_rel: np.ndarray | None = None) -> np.ndarray:
    """(N,) 1 for a block on the table, 1 + level of its support otherwise, 0 if padded
    or resting on nothing recognisable (e.g. leaning). `on_rel`: `on(features)`, where the
    caller has it already."""
    on_rel = on(features) if on_rel is None else on_rel
    table = on_table(features)
    level = np.where(table, 1, 0)
    for _ in range(len(features)):
        support = np.where(on_rel, level[None, :], 0).max(axis=1)
        new = np.where(table, 1, np.where(support > 0, support + 1, 0))
        if np.array_equal(new, level):
            break
        level = new
    return level


def stack_heights(features: np.ndarray) -> list[int]:
    """Height of every tower (the level of each clear block that stands on something)."""
    on_rel = on(features)  # once: `levels` and "clear" both read it (the shard statistics call this per sample)
    lv = levels(features, on_rel)
    return [int(h) for h in lv[clear(features, on_rel) & (lv > 0)]]


def same_stack(features: np.ndarray) -> np.ndarray:
    """(N, N) i and j are in one tower (connected by `on`, either way)."""
    on_rel = on(features)
    linked = on_rel | on_rel.T | np.eye(len(features), dtype=bool)
    for _ in range(len(features)):
        linked = linked | ((linked.astype(int) @ linked.astype(int)) > 0)
    np.fill_diagonal(linked, False)
    return linked


def aligned_y(features: np.ndarray) -> np.ndarray:
    """(N, N) centres within ALIGN_TOL of each other along y."""
    dy = np.abs(features[:, None, 3] - features[None, :, 3])
    result = dy < ALIGN_TOL
    np.fill_diagonal(result, False)
    real = block_types(features) >= 0
    return result & real[:, None] & real[None, :]
