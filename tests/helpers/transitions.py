"""Synthetic transition data shaped like `perception.dataset.TransitionData`, for learning/ tests.

The rule is a toy blocks world with exact bookkeeping, learnable from positions alone:
- blocks stand on a table (top at TABLE_TOP) in columns; a block rests on the one below it
  (same x, y; 5 cm higher);
- the action grasps block g (offset -1/0/+1) and releases it above block t;
  grasping a short block off-centre misses (grasp_ok False, nothing moves);
- a successful grasp lifts g and every block above it in its column by LIFT (lift effect);
- the gripper then carries them to HOVER above t's column (`carry`), and they drop onto the
  top of that column (release effect = settled position - hover position).
Sequences are consistent: obj_pre[step + 1] == obj_post[step] within an episode, and
obj_post = obj_pre + lift + release + carry for the lifted blocks.

`write_dataset` stores the data where the learning CLIs can read it, through
`perception.dataset`'s shard writer.
"""
from __future__ import annotations

import os
from types import SimpleNamespace

import numpy as np

from perception import dataset as pds

FEATURES = ("short", "long", "x", "y", "z", "qx", "qy", "qz", "qw")
TABLE_TOP = 0.62
SIZE = 0.05
LIFT = 0.15
HOVER = 0.45  # above the table top, where the bottom lifted block hangs before release


def _scene(rng: np.random.Generator, n: int) -> np.ndarray:
    """(n, 9) features: random columns of blocks on the table."""
    obj = np.zeros((n, 9), np.float32)
    obj[:, 8] = 1.0  # identity quaternion (xyzw)
    long_ = rng.random(n) < 0.4
    obj[:, 0] = ~long_
    obj[:, 1] = long_
    columns: list[list[int]] = []
    for i in range(n):
        if columns and rng.random() < 0.35:
            col = columns[rng.integers(len(columns))]
            base = obj[col[0]]
            obj[i, 2:4] = base[2:4]
            obj[i, 4] = obj[col[-1], 4] + SIZE
            col.append(i)
        else:
            # free spot on a 0.15 m grid: no two columns overlap
            while True:
                xy = np.array([0.5 + 0.15 * rng.integers(0, 4), -0.3 + 0.15 * rng.integers(0, 5)])
                if all(np.abs(obj[c[0], 2:4] - xy).max() > 1e-6 for c in columns):
                    break
            obj[i, 2:4] = xy
            obj[i, 4] = TABLE_TOP + SIZE / 2
            columns.append([i])
    return obj


def _column_above(obj: np.ndarray, i: int) -> list[int]:
    """Indices of i and the blocks stacked on it (same x, y, higher z), bottom first."""
    same = np.abs(obj[:, 2:4] - obj[i, 2:4]).max(1) < 1e-4
    idx = [j for j in np.flatnonzero(same) if obj[j, 4] >= obj[i, 4] - 1e-6]
    return sorted(idx, key=lambda j: obj[j, 4])


def _step(rng: np.random.Generator, obj: np.ndarray):
    n = len(obj)
    g = int(rng.integers(n))
    lifted = _column_above(obj, g)
    if len(lifted) == n:  # everything is one column above g: grasp the top block instead
        g = lifted[-1]
        lifted = [g]
    others = [j for j in range(n) if j not in lifted]
    t = int(others[rng.integers(len(others))])
    g_off, r_off = int(rng.integers(-1, 2)), int(rng.integers(-1, 2))
    ok = not (obj[g, 0] > 0.5 and g_off != 0)
    effect = np.zeros((n, 6), np.float32)
    carry = np.zeros(3, np.float32)
    post = obj.copy()
    if ok:
        effect[lifted, 2] = LIFT
        top = max(obj[j, 4] for j in _column_above(obj, t))
        hover = TABLE_TOP + HOVER
        carry[:2] = obj[t, 2:4] - obj[g, 2:4]
        carry[2] = hover - (obj[g, 4] + LIFT)
        for r, j in enumerate(lifted):
            at_hover = obj[j, 4] + LIFT + carry[2]
            settled = top + SIZE * (r + 1)
            effect[j, 5] = settled - at_hover
            post[j, 2:4] = obj[j, 2:4] + carry[:2]
            post[j, 4] = settled
    return np.array([g, g_off, t, r_off], np.int64), effect, carry, ok, post


def make_transitions(n_episodes: int = 40, steps: int = 5, n_objects=(2, 3), seed: int = 0,
                     noise: float = 0.0) -> SimpleNamespace:
    """A TransitionData-shaped namespace; `n_objects` is an int or a sequence to draw from."""
    rng = np.random.default_rng(seed)
    counts = [n_objects] if isinstance(n_objects, int) else list(n_objects)
    n_max = max(counts)
    rows = {k: [] for k in ("obj_pre", "obj_post", "mask", "action", "effect", "carry",
                            "grasp_ok", "episode", "step", "n_objects")}
    for ep in range(n_episodes):
        n = int(counts[rng.integers(len(counts))])
        obj = _scene(rng, n)
        for s in range(steps):
            action, effect, carry, ok, post = _step(rng, obj)
            if noise:
                effect = effect + rng.normal(0, noise, effect.shape).astype(np.float32)
            pad = lambda a: np.concatenate([a, np.zeros((n_max - n,) + a.shape[1:], a.dtype)])
            rows["obj_pre"].append(pad(obj))
            rows["obj_post"].append(pad(post))
            rows["mask"].append(pad(np.ones(n, bool)))
            rows["action"].append(action)
            rows["effect"].append(pad(effect))
            rows["carry"].append(carry)
            rows["grasp_ok"].append(ok)
            rows["episode"].append(ep)
            rows["step"].append(s)
            rows["n_objects"].append(n)
            obj = post
    dtypes = dict(obj_pre=np.float32, obj_post=np.float32, mask=bool, action=np.int64,
                  effect=np.float32, carry=np.float32, grasp_ok=bool, episode=np.int64,
                  step=np.int32, n_objects=np.int64)
    arrays = {k: np.asarray(v, dtype=dtypes[k]) for k, v in rows.items()}
    meta = {"features": list(FEATURES), "units": "m", "seed": seed, "synthetic": True,
            "n_max": n_max}
    return SimpleNamespace(**arrays, meta=meta)


def write_dataset(data, path, check: bool = True) -> str:
    """Save `data` so that `learning.data.load(path)` reads it back: in perception's on-disk
    format (one shard per object count, perception.dataset.write_shard / write_meta).
    check=False writes the arrays as they are (to test how readers reject bad shards)."""
    path = os.fspath(path)
    os.makedirs(path, exist_ok=True)
    arrays = {k: v for k, v in vars(data).items() if isinstance(v, np.ndarray)}
    counts = data.mask.sum(1)
    shards = []
    for index, n in enumerate(sorted(set(counts.tolist()))):
        rows = counts == n
        part = {k: arrays[k][rows][:, :n] if k in ("obj_pre", "obj_post", "effect") else arrays[k][rows]
                for k in ("obj_pre", "obj_post", "action", "effect", "carry", "grasp_ok", "episode", "step")}
        part["step"] = part["step"].astype(np.int32)
        file = pds.shard_name(n, 0)
        target = os.path.join(path, *file.split("/"))
        if check:
            sha = pds.write_shard(target, part)
        else:
            blob = pds.shard_bytes({**part, "interactions": np.int64(0), "dropped": np.int64(0)})
            os.makedirs(os.path.dirname(target), exist_ok=True)
            with open(target, "wb") as f:
                f.write(blob)
            sha = None
        shards.append({"file": file, "objects": int(n), "index": 0, "samples": int(rows.sum()),
                       "done": True, **({"sha256": sha} if sha else {})})
    meta = {**data.meta, "format_version": pds.FORMAT_VERSION, "complete": True, "shards": shards,
            "table_top_z": TABLE_TOP}
    pds.write_meta(path, meta)
    return path
