"""The on-disk format of a transition dataset (`perception.dataset` writes, reads and loads it).

A dataset folder (written by `python -m perception.collect`) looks like::

    DIR/meta.json              the run's config, field names, units, counts, statistics
    DIR/n2/shard_00000.npz     transitions of scenes with 2 objects, shard 0
    DIR/n2/shard_00001.npz
    DIR/n3/shard_00000.npz     ...

A shard holds S transitions of scenes with a fixed object count n, as uncompressed-header,
deflate-compressed `.npy` members of a zip file (readable with `numpy.load`):

    obj_pre   (S, n, 9) float32  object features before the action (`FEATURES`, world frame, m)
    obj_post  (S, n, 9) float32  object features after the action, settled
    action    (S, 4)    int64    grasp_obj, grasp_offset, target_obj, release_offset
                                 (target_obj == grasp_obj: a table placement, release offset 0)
    effect    (S, n, 6) float32  lift dx, dy, dz, release dx, dy, dz (m)
    carry     (S, 3)    float32  palm displacement from the end of the lift to the hover pose (m)
    grasp_ok  (S,)      bool     both fingers held the grasped block
    episode   (S,)      int64    episode id, unique in the dataset (see `episode_id`)
    step      (S,)      int32    index of the action in its episode (0, 1, ...)
    interactions ()     int64    actions executed to produce the shard (kept + dropped)
    dropped      ()     int64    interactions dropped because an object left the table

The two scalars make a shard self-describing for the statistics in meta.json (they are not
part of `perception.dataset.TransitionData`). `check_arrays` checks a shard's arrays against
this format; whatever cannot be used (a folder, meta.json or shard) raises `DatasetError`.
"""

from __future__ import annotations

import numpy as np

from perception.world import N_FEATURES

FORMAT_VERSION = 1
META_NAME = "meta.json"
EFFECT_NAMES = ("lift_dx", "lift_dy", "lift_dz", "release_dx", "release_dy", "release_dz")
ACTION_FIELDS = ("grasp_obj", "grasp_offset", "target_obj", "release_offset")
CARRY_NAMES = ("dx", "dy", "dz")
ZIP_DATE = (1980, 1, 1, 0, 0, 0)  # the earliest date a zip entry can hold; fixed for determinism

# name -> (dtype, shape with "S" for the sample count and "n" for the object count)
SHARD_ARRAYS = {
    "obj_pre": (np.float32, ("S", "n", N_FEATURES)),
    "obj_post": (np.float32, ("S", "n", N_FEATURES)),
    "action": (np.int64, ("S", 4)),
    "effect": (np.float32, ("S", "n", len(EFFECT_NAMES))),
    "carry": (np.float32, ("S", 3)),
    "grasp_ok": (np.bool_, ("S",)),
    "episode": (np.int64, ("S",)),
    "step": (np.int32, ("S",)),
}
SHARD_SCALARS = {"interactions": np.int64, "dropped": np.int64}

# Episode ids: ((n * MAX_SHARDS) + shard index) * MAX_EPISODES_PER_SHARD + local episode.
MAX_SHARDS = 100_000
MAX_EPISODES_PER_SHARD = 1_000_000


class DatasetError(ValueError):
    """A dataset folder, meta.json or shard that cannot be used; the message names the file."""


def episode_id(n_objects: int, shard_index: int, local_episode: int) -> int:
    """Globally unique episode id of the `local_episode`-th episode of shard `shard_index`."""
    if not (0 <= shard_index < MAX_SHARDS and 0 <= local_episode < MAX_EPISODES_PER_SHARD):
        raise ValueError(f"episode id out of range: shard {shard_index}, episode {local_episode}")
    return (int(n_objects) * MAX_SHARDS + int(shard_index)) * MAX_EPISODES_PER_SHARD + int(local_episode)


def shard_name(n_objects: int, shard_index: int) -> str:
    """Path of a shard relative to the dataset folder (always with '/')."""
    return f"n{int(n_objects)}/shard_{int(shard_index):05d}.npz"


def check_arrays(arrays: dict, where: str, n_objects: int | None = None) -> tuple[int, int]:
    """Check names, dtypes and shapes of shard arrays; -> (S, n). Raises DatasetError."""
    missing = [k for k in (*SHARD_ARRAYS, *SHARD_SCALARS) if k not in arrays]
    if missing:
        raise DatasetError(f"{where}: missing arrays {', '.join(missing)}")
    pre = arrays["obj_pre"]
    if pre.ndim != 3 or pre.shape[2] != N_FEATURES:
        raise DatasetError(f"{where}: obj_pre has shape {pre.shape}, expected (S, n, {N_FEATURES})")
    S, n = int(pre.shape[0]), int(pre.shape[1])
    if n_objects is not None and n != n_objects:
        raise DatasetError(f"{where}: holds {n}-object scenes, expected {n_objects}")
    for name, (dtype, shape) in SHARD_ARRAYS.items():
        arr = arrays[name]
        want = tuple(S if d == "S" else n if d == "n" else d for d in shape)
        if arr.shape != want:
            raise DatasetError(f"{where}: {name} has shape {arr.shape}, expected {want} (S={S}, n={n})")
        if arr.dtype != np.dtype(dtype):
            raise DatasetError(f"{where}: {name} has dtype {arr.dtype}, expected {np.dtype(dtype)}")
    for name, dtype in SHARD_SCALARS.items():
        arr = arrays[name]
        if arr.shape != () or arr.dtype != np.dtype(dtype):
            raise DatasetError(f"{where}: {name} must be a {np.dtype(dtype)} scalar, got {arr.dtype} {arr.shape}")
    for name in ("obj_pre", "obj_post", "effect", "carry"):
        if not np.isfinite(arrays[name]).all():
            raise DatasetError(f"{where}: {name} has non-finite values")
    action = arrays["action"]
    if S and ((action[:, [0, 2]] < 0).any() or (action[:, [0, 2]] >= n).any()):
        raise DatasetError(f"{where}: action object indices out of range 0..{n - 1}")
    # grasp == target is the table placement (perception.world.Action.put_down): release offset 0
    if S and (action[action[:, 0] == action[:, 2], 3] != 0).any():
        raise DatasetError(f"{where}: a table placement (grasp == target) with a release offset other than 0")
    if S and not np.isin(action[:, [1, 3]], (-1, 0, 1)).all():
        raise DatasetError(f"{where}: action offsets must be -1, 0 or 1")
    return S, n
