"""Transition data for training: loading, checking, the episode split, normalisation.

A folder is read by `perception.dataset.load(path)` (a dataset written by
`perception.collect`; whatever that loader refuses becomes a one-line DataError). Any
object with the TransitionData attributes is accepted by `from_transitions`.

Several folders can be given (e.g. the 2, 3 and 4 object sets as the 2-4 set): they are
padded to the largest object count, episode ids are made unique, and each folder is split
on its own, so the union's test set is the union of the parts' test sets.

Split: 80/10/10 of the *episodes* of each folder, by a permutation of its sorted unique
episode ids drawn from numpy's default_rng(meta["seed"]): fixed by the data, independent of
the training seed, and train/validation/test episodes never overlap.
"""
from __future__ import annotations

import json
import os
import zlib
from dataclasses import dataclass, field

import numpy as np
import torch

from .features import EFFECT_DIM, IN_FEATURES, object_inputs

FIELDS = ("obj_pre", "obj_post", "mask", "action", "effect", "carry", "grasp_ok", "episode", "step")
SPLITS = ("train", "val", "test")
STD_FLOOR = 1e-3
GROUND_KEY = "table_top_z"  # meta.json: height of the table top (m), as perception.collect writes it


class DataError(ValueError):
    pass


@dataclass
class Data:
    """The whole dataset as CPU tensors, with split indices (S = samples, N = n_max)."""
    obj_pre: torch.Tensor   # (S, N, 9) float32
    obj_post: torch.Tensor  # (S, N, 9) float32
    mask: torch.Tensor      # (S, N) bool
    action: torch.Tensor    # (S, 4) int64
    effect: torch.Tensor    # (S, N, 6) float32
    carry: torch.Tensor     # (S, 3) float32
    grasp_ok: torch.Tensor  # (S,) bool
    episode: torch.Tensor   # (S,) int64, unique across sources
    step: torch.Tensor      # (S,) int64
    split: dict = field(default_factory=dict)  # name -> (n,) int64 indices
    sources: list = field(default_factory=list)
    metas: list = field(default_factory=list)
    ground_z: float | None = None

    @property
    def n_max(self) -> int:
        return self.mask.shape[1]

    def __len__(self) -> int:
        return self.mask.shape[0]


_CACHE: dict = {}  # (abs path, meta.json mtime) -> data; the last few folders read


def read(path) -> object:
    """One folder -> a TransitionData (perception.dataset.load).

    Folders read again in the same process (e.g. by a benchmark) come from a small cache
    while their meta.json is unchanged."""
    path = os.fspath(path)
    if not os.path.isdir(path):
        raise DataError(f"{path}: no such data folder")
    meta_path = os.path.join(path, "meta.json")
    key = (os.path.abspath(path), os.path.getmtime(meta_path) if os.path.isfile(meta_path) else None)
    if key[1] is not None and key in _CACHE:
        return _CACHE[key]
    d = _read_uncached(path)
    if key[1] is not None:
        while len(_CACHE) >= 4:
            _CACHE.pop(next(iter(_CACHE)))
        _CACHE[key] = d
    return d


def _read_uncached(path: str):
    # imported here: perception.dataset imports pybullet (perception.world), which training need not load
    from perception.dataset import load as perception_load

    try:
        return perception_load(path)
    except (ValueError, OSError) as e:  # DatasetError is a ValueError; -> one line naming the folder
        msg = (str(e).strip().splitlines() or [type(e).__name__])[0]
        raise DataError(msg if path in msg else f"{path}: {msg}") from None


def check(d, path: str) -> dict:
    """Validate shapes, dtypes and indices; -> dict of numpy arrays (+ 'meta')."""
    missing = [k for k in FIELDS if not hasattr(d, k)]
    if missing:
        raise DataError(f"{path}: missing fields {', '.join(missing)}")
    a = {k: np.asarray(getattr(d, k)) for k in FIELDS}
    if a["obj_pre"].ndim != 3 or a["obj_pre"].shape[2] != IN_FEATURES:
        raise DataError(f"{path}: obj_pre must be (S, N, {IN_FEATURES}), got {a['obj_pre'].shape}")
    S, N, _ = a["obj_pre"].shape
    want = {"obj_post": (S, N, IN_FEATURES), "mask": (S, N), "action": (S, 4),
            "effect": (S, N, EFFECT_DIM), "carry": (S, 3), "grasp_ok": (S,), "episode": (S,),
            "step": (S,)}
    for k, shape in want.items():
        if a[k].shape != shape:
            raise DataError(f"{path}: {k} has shape {a[k].shape}, expected {shape} (S={S}, N={N})")
    if S == 0:
        raise DataError(f"{path}: no samples")
    for k in ("obj_pre", "obj_post", "effect", "carry"):
        if not np.isfinite(a[k]).all():
            raise DataError(f"{path}: {k} has non-finite values")
    act = a["action"].astype(np.int64)
    rows = np.arange(S)
    if (act[:, [0, 2]] < 0).any() or (act[:, [0, 2]] >= N).any():
        raise DataError(f"{path}: action object index out of range 0..{N - 1}")
    mask = a["mask"].astype(bool)
    if not (mask[rows, act[:, 0]].all() and mask[rows, act[:, 2]].all()):
        raise DataError(f"{path}: an action refers to a padded object")
    if not np.isin(act[:, [1, 3]], (-1, 0, 1)).all():
        raise DataError(f"{path}: action offsets must be -1, 0 or 1")
    out = {"obj_pre": a["obj_pre"].astype(np.float32), "obj_post": a["obj_post"].astype(np.float32),
           "mask": mask, "action": act, "effect": a["effect"].astype(np.float32),
           "carry": a["carry"].astype(np.float32), "grasp_ok": a["grasp_ok"].astype(bool),
           "episode": a["episode"].astype(np.int64), "step": a["step"].astype(np.int64)}
    out["meta"] = dict(getattr(d, "meta", None) or {})
    return out


def _seed_of(meta: dict) -> int:
    seed = meta.get("seed", 0)
    if isinstance(seed, (int, np.integer)) and not isinstance(seed, bool):
        return int(seed) % (2**63)
    return zlib.crc32(json.dumps(seed, sort_keys=True, default=str).encode())


def split_episodes(episode: np.ndarray, seed: int, fractions=(0.8, 0.1)) -> dict:
    """-> {'train','val','test': sample indices}, by a seeded permutation of episode ids."""
    eps = np.unique(episode)
    perm = np.random.default_rng(seed).permutation(eps)
    n = len(eps)
    n_train, n_val = int(round(fractions[0] * n)), int(round(fractions[1] * n))
    if n >= 3:  # keep every part non-empty
        n_val = max(n_val, 1)
        n_train = min(n_train, n - n_val - 1)
    parts = {"train": perm[:n_train], "val": perm[n_train:n_train + n_val],
             "test": perm[n_train + n_val:]}
    return {k: np.flatnonzero(np.isin(episode, v)) for k, v in parts.items()}


def _ground(meta: dict):
    v = meta.get(GROUND_KEY)
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return float(v)
    return None


def _select(c: dict, split: dict, objects, path: str):
    """Keep the samples whose object count is in `objects`; trim padding to their largest count."""
    counts = c["mask"].sum(1)
    keep = np.isin(counts, list(objects))
    if not keep.any():
        raise DataError(f"{path}: no samples with {sorted(objects)} objects "
                        f"(it has {sorted(set(counts.tolist()))})")
    n = int(counts[keep].max())
    if c["mask"][keep][:, n:].any():
        raise DataError(f"{path}: real objects after padded slots; cannot trim to {n} objects")
    new_index = np.cumsum(keep) - 1
    out = {k: (v[keep][:, :n] if k in ("obj_pre", "obj_post", "effect", "mask") else v[keep])
           for k, v in c.items() if k != "meta"}
    out["meta"] = c["meta"]
    return out, {k: new_index[v[keep[v]]] for k, v in split.items()}


def from_transitions(items, sources=None, objects=None) -> Data:
    """One or several TransitionData-like objects -> Data (checked, padded, split).

    objects: keep only samples with these object counts (split first, so the test episodes
    of a subset are the subset of the test episodes)."""
    sources = sources or [f"<data {i}>" for i in range(len(items))]
    checked = [check(d, s) for d, s in zip(items, sources)]
    splits = [split_episodes(c["episode"], _seed_of(c["meta"])) for c in checked]
    if objects:
        pairs = [_select(c, sp, objects, s) for c, sp, s in zip(checked, splits, sources)]
        checked, splits = [p[0] for p in pairs], [p[1] for p in pairs]
    N = max(c["mask"].shape[1] for c in checked)
    cols = {k: [] for k in FIELDS}
    split = {k: [] for k in SPLITS}
    offset_s, offset_ep = 0, 0
    for c, parts in zip(checked, splits):
        pad = N - c["mask"].shape[1]
        for k in FIELDS:
            v = c[k]
            if k in ("obj_pre", "obj_post", "effect", "mask") and pad:
                v = np.concatenate([v, np.zeros((v.shape[0], pad) + v.shape[2:], v.dtype)], axis=1)
            if k == "episode":
                v = v - v.min() + offset_ep
            cols[k].append(v)
        for name, idx in parts.items():
            split[name].append(idx + offset_s)
        offset_s += len(c["mask"])
        offset_ep = int(cols["episode"][-1].max()) + 1
    t = {k: torch.from_numpy(np.concatenate(v)) for k, v in cols.items()}
    grounds = {_ground(c["meta"]) for c in checked}
    return Data(**t, split={k: torch.from_numpy(np.concatenate(v)) for k, v in split.items()},
                sources=list(sources), metas=[c["meta"] for c in checked],
                ground_z=grounds.pop() if len(grounds) == 1 else None)


def load(paths, objects=None) -> Data:
    """Folders -> Data (only `objects` counts, if given). Raises DataError on bad input."""
    if isinstance(paths, (str, os.PathLike)):
        paths = [paths]
    paths = [os.fspath(p) for p in paths]
    return from_transitions([read(p) for p in paths], paths, objects)


def normaliser(data: Data, frame: str, ground_z=None, idx=None) -> dict:
    """Statistics over the real objects of `idx` (default: the training split).

    Inputs: per-feature mean and std (floored at STD_FLOOR) of the frame features.
    Effects: per-dimension mean, and one shared scale (the RMS of the centred effects over
    all six dimensions) so the loss weighs dimensions as the paper's summed error does.
    """
    idx = data.split["train"] if idx is None else idx
    mask = data.mask[idx]  # (n, N)
    x = object_inputs(data.obj_pre[idx], mask, data.action[idx], frame, ground_z)[mask]  # (R, 9)
    e = data.effect[idx][mask]  # (R, 6)
    e_mean = e.mean(0)  # (6,)
    scale = ((e - e_mean) ** 2).mean().sqrt().clamp_min(STD_FLOOR)
    return {"in_mean": x.mean(0), "in_std": x.std(0).clamp_min(STD_FLOOR),
            "eff_mean": e_mean, "eff_std": scale.expand(EFFECT_DIM).clone()}


def lift_height(data: Data, idx=None) -> float:
    """Median lift dz of the grasped object over successful grasps (0.05 m if none)."""
    idx = data.split["train"] if idx is None else idx
    ok = idx[data.grasp_ok[idx]]
    if len(ok) == 0:
        return 0.05
    dz = data.effect[ok, data.action[ok, 0], 2]  # (n,)
    return float(dz.median())


def batches(idx: torch.Tensor, batch_size: int, generator: torch.Generator | None = None):
    """Index batches over `idx`, shuffled by `generator` when one is given."""
    if generator is not None:
        idx = idx[torch.randperm(len(idx), generator=generator)]
    for s in range(0, len(idx), batch_size):
        yield idx[s:s + batch_size]
