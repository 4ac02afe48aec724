"""What a collection keeps in --out between runs: meta.json's content, --out itself, resuming.

`base_meta` is the meta.json of a run before any shard finished; `summarise` its statistics
over the finished shards; `prepare_out` checks --out (and clears it for --force);
`resumable_entries` validates the shards on disk of a run being resumed and keeps the
finished ones (a corrupt or truncated shard is deleted and collected again); it refuses a
run made by other simulation code (`simulation_fingerprint`) or other world settings.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import shutil
from collections import Counter
from typing import TYPE_CHECKING

import numpy as np

from common.exit_codes import FAILED
from perception import dataset as ds
from perception.shards import CollectError, ShardTask, shard_stats
from perception.world import FEATURES, TABLE_TOP_Z, WorldConfig

if TYPE_CHECKING:  # only for annotations: perception.collect imports this module
    from perception.collect import CollectConfig

# Identity options added later: a stored run without them was collected with these values.
IDENTITY_DEFAULTS = {"table_share": 0.0, "stacked_share": 0.0}

# The modules whose code decides a shard's content (the scenes, the action, the physics, the
# sampling); a resumed run made by other code of these would mix two rules in one dataset.
SIMULATION_MODULES = ("action", "freespace", "grasp", "layouts", "motion", "robot", "settle", "shards", "world")


def simulation_fingerprint() -> str:
    """16 hex digits of the sha256 of SIMULATION_MODULES' sources and pybullet's API version."""
    import pybullet as pb

    digest = hashlib.sha256(f"pybullet-api-{pb.getAPIVersion()}".encode())
    here = os.path.dirname(os.path.abspath(__file__))
    for name in SIMULATION_MODULES:
        with open(os.path.join(here, f"{name}.py"), "rb") as f:
            digest.update(name.encode() + b"\0" + f.read())
    return digest.hexdigest()[:16]


def summarise(entries: list[dict], lift_height: float) -> dict:
    """Statistics over finished shard entries, per object count and in total."""

    def combine(group):
        tot = Counter()
        heights, tallest = Counter(), Counter()
        seconds = 0.0
        for e in group:
            s = e["stats"]
            for k in ("samples", "interactions", "dropped", "grasp_ok", "rode_along"):
                tot[k] += s[k]
            heights.update({k: v for k, v in s["stack_heights"].items()})
            tallest.update({k: v for k, v in s["tallest_stack"].items()})
            seconds += float(e.get("seconds") or 0.0)
        samples, inter = tot["samples"], tot["interactions"]
        towers = sum(heights.values())
        return {
            "samples": samples,
            "interactions": inter,
            "dropped": tot["dropped"],
            "dropped_fraction": tot["dropped"] / inter if inter else None,
            "grasp_success_rate": tot["grasp_ok"] / samples if samples else None,
            "ride_along_fraction": tot["rode_along"] / samples if samples else None,
            "stack_heights": {k: heights[k] for k in sorted(heights, key=int)},
            "stack_height_fractions": {k: heights[k] / towers for k in sorted(heights, key=int)} if towers else {},
            "tallest_stack": {k: tallest[k] for k in sorted(tallest, key=int)},
            "worker_seconds": round(seconds, 3),
            "interactions_per_s_per_worker": inter / seconds if seconds > 0 else None,
            "samples_per_s_per_worker": samples / seconds if seconds > 0 else None,
        }

    per = {}
    for n in sorted({e["objects"] for e in entries}):
        per[str(n)] = combine([e for e in entries if e["objects"] == n])
    return {
        "definitions": {
            "stack_heights": "towers by height over post-states (perception.predicates.stack_heights; 1 = a lone block)",
            "tallest_stack": "samples by the height of the tallest tower in the post-state",
            "ride_along_fraction": f"samples where a non-grasped object rose more than {lift_height / 2:g} m during the lift",
            "dropped": "interactions not kept because an object left the table (the episode then restarts)",
            "interactions_per_s_per_worker": "interactions / summed shard wall time (world building included)",
        },
        "per_objects": per,
        "total": combine(entries),
    }


def base_meta(config: CollectConfig, tasks: list[ShardTask]) -> dict:
    world = WorldConfig(fidelity=config.fidelity)
    return {
        "format_version": ds.FORMAT_VERSION,
        "created_by": "perception.collect",
        "complete": False,
        "config": config.identity(),
        "simulation_fingerprint": simulation_fingerprint(),
        "objects": list(config.objects),
        "counts": {str(n): c for n, c in config.counts().items()},
        "seed": config.seed,
        "fidelity": config.fidelity,
        "episode_length": config.episode_length,
        "shard_size": config.shard_size,
        "features": list(FEATURES),
        "units": "m",
        "units_detail": {"positions": "m (world frame)", "orientations": "unit quaternion xyzw",
                         "effect": "m", "carry": "m", "type": "one-hot (short, long)"},
        "effect_names": list(ds.EFFECT_NAMES),
        "action_fields": list(ds.ACTION_FIELDS),
        "action_offset_m": 0.075,
        "carry_names": list(ds.CARRY_NAMES),
        "table_top_z": TABLE_TOP_Z,
        "world_config": dataclasses.asdict(world),
        "shard_arrays": {k: [np.dtype(d).name, list(s)] for k, (d, s) in ds.SHARD_ARRAYS.items()},
        "shards": [
            {"file": t.file, "objects": t.objects, "index": t.index, "samples": t.samples, "done": False}
            for t in tasks
        ],
        "runs": [],
    }


def prepare_out(config: CollectConfig) -> dict | None:
    """Check and prepare --out; -> the stored meta when resuming an existing run."""
    out = config.out
    if os.path.exists(out) and not os.path.isdir(out):
        raise CollectError(f"--out {out} exists and is not a folder")
    existing = os.path.isdir(out) and bool(os.listdir(out))
    meta_path = os.path.join(out, ds.META_NAME)
    if existing and config.resume:
        if not os.path.exists(meta_path):
            raise CollectError(f"cannot resume: {meta_path} is missing (not a perception dataset folder)")
        try:
            return ds.read_meta(out)
        except ds.DatasetError as e:
            raise CollectError(f"cannot resume: {e}") from None
    if existing and not config.force:
        raise CollectError(f"--out {out} is not empty; pass --resume to continue it or --force to overwrite it")
    if existing and config.force:
        if not os.path.exists(meta_path):
            raise CollectError(f"--out {out} is not empty and holds no dataset (no meta.json); refusing to clear it")
        try:
            for name in os.listdir(out):
                path = os.path.join(out, name)
                if os.path.isdir(path) and not os.path.islink(path):
                    shutil.rmtree(path)
                else:
                    os.unlink(path)
        except OSError as e:
            raise CollectError(f"cannot clear --out {out}: {e.strerror or e}", FAILED) from None
    try:
        os.makedirs(out, exist_ok=True)
        probe = os.path.join(out, ".write_probe.tmp")
        with open(probe, "wb") as f:
            f.write(b"")
        os.unlink(probe)
    except OSError as e:
        raise CollectError(f"--out {out} is not writable: {e.strerror or e}") from None
    return None


def resumable_entries(config: CollectConfig, stored: dict, tasks: list[ShardTask]) -> dict:
    """Validate the shards on disk of a run being resumed; -> {file: entry} of finished ones."""
    stored_identity = stored.get("config", {})
    for key, value in config.identity().items():
        if stored_identity.get(key, IDENTITY_DEFAULTS.get(key)) != value:
            raise CollectError(
                f"cannot resume {config.out}: --{key.replace('_', '-')} is {value!r}, the stored run has {stored_identity.get(key, IDENTITY_DEFAULTS.get(key))!r}"
            )
    made_by, this = stored.get("simulation_fingerprint"), simulation_fingerprint()
    if made_by is not None and made_by != this:  # datasets from before the fingerprint: not known
        raise CollectError(
            f"cannot resume {config.out}: its shards were made by other simulation code (fingerprint "
            f"{made_by}, this code {this}); collect into a new folder, or pass --force to start it again")
    world = json.loads(json.dumps(dataclasses.asdict(WorldConfig(fidelity=config.fidelity))))  # as stored
    stored_world = stored.get("world_config")
    if stored_world is not None and stored_world != world:
        changed = sorted(k for k in set(world) | set(stored_world) if world.get(k) != stored_world.get(k))
        raise CollectError(f"cannot resume {config.out}: the world's settings differ from the stored run's "
                           f"({', '.join(changed)}); collect into a new folder, or pass --force to start it again")
    ds.remove_temporaries(config.out)
    recorded = {e["file"]: e for e in stored["shards"] if e.get("done")}
    lift = WorldConfig(fidelity=config.fidelity).lift_height
    finished = {}
    for t in tasks:
        path = os.path.join(config.out, *t.file.split("/"))
        if not os.path.exists(path):
            continue
        entry = recorded.get(t.file)
        try:
            arrays = ds.read_shard(path, t.objects, t.samples, entry.get("sha256") if entry else None)
        except ds.DatasetError:
            os.unlink(path)  # corrupt or truncated: collect it again
            continue
        if entry is None:  # written, but the run stopped before meta.json recorded it
            data = ds.shard_bytes(arrays)
            entry = {"file": t.file, "objects": t.objects, "index": t.index, "samples": t.samples,
                     "sha256": hashlib.sha256(data).hexdigest(), "done": True, "seconds": None, "cpu_seconds": None,
                     "build_seconds": None, "sim_steps": None, "table_full": None, "stats": shard_stats(arrays, lift)}
        finished[t.file] = entry
    return finished
