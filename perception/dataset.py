"""The on-disk transition dataset: shards, meta.json, and the loader.

The format (the folder's layout, the shard members with their dtypes and shapes, the names,
the episode ids, `DatasetError`) is in `perception.dataset_format`; its names are importable
from here as well.

Shards are byte-deterministic: every zip entry carries the same fixed timestamp, so the
same arrays give the same file, whatever the clock or the machine that wrote them. Shards
and meta.json are written atomically (a temporary name in the same folder, then
`os.replace`), so a reader never sees half a file.

`load(path)` merges the shards into one `TransitionData`, padded to the largest object
count with a mask, in a fixed order (object count, then shard index). Whatever is wrong
with the folder raises `DatasetError` (a `ValueError`) with a one-line message that names
the file and the problem, including a meta.json that disagrees with the shards on disk
(counts, shard list, finished flags, checksums: `check_shard_list`).
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import re
import zipfile
from dataclasses import dataclass, field

import numpy as np

from common.cli import atomic_file, dumps
from perception.dataset_format import (  # noqa: F401 - the format's names, importable from here as well
    ACTION_FIELDS, CARRY_NAMES, EFFECT_NAMES, FORMAT_VERSION, MAX_EPISODES_PER_SHARD, MAX_SHARDS, META_NAME,
    SHARD_ARRAYS, SHARD_SCALARS, ZIP_DATE, DatasetError, check_arrays, episode_id, shard_name)
from perception.world import FEATURES, N_FEATURES


# --- atomic, deterministic writing ------------------------------------------------------------
def atomic_write_bytes(path, data: bytes) -> None:
    """Write `data` to `path` through a temporary file in the same folder, fsync and
    os.replace (common.cli.atomic_file: the file mode is the umask's, as for `open`)."""
    with atomic_file(path, "wb", fsync=True) as f:
        f.write(data)


# a temporary of common.cli.atomic_file: <name>.<pid>.<8 hex digits>.tmp
_TEMPORARY = re.compile(r".+\.\d+\.[0-9a-f]{8}\.tmp")


def remove_temporaries(folder) -> int:
    """Delete leftovers of interrupted atomic writes under folder: `<name>.<pid>.<random>.tmp`
    (common.cli.atomic_file) and `.<name>.<random>.tmp` (written by earlier versions)."""
    removed = 0
    for root, _dirs, files in os.walk(folder):
        for name in files:
            if (name.startswith(".") and name.endswith(".tmp")) or _TEMPORARY.fullmatch(name):
                try:
                    os.unlink(os.path.join(root, name))
                    removed += 1
                except OSError:
                    pass
    return removed


def shard_bytes(arrays: dict) -> bytes:
    """The exact bytes of a shard file holding `arrays` (deterministic)."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", compression=zipfile.ZIP_DEFLATED, compresslevel=6) as zf:
        for name in (*SHARD_ARRAYS, *SHARD_SCALARS):
            member = io.BytesIO()
            np.lib.format.write_array(member, np.asarray(arrays[name], order="C"), allow_pickle=False)
            info = zipfile.ZipInfo(name + ".npy", date_time=ZIP_DATE)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.create_system = 3
            info.external_attr = 0o644 << 16
            zf.writestr(info, member.getvalue())
    return buf.getvalue()


def write_shard(path, arrays: dict) -> str:
    """Validate, convert and atomically write one shard; -> sha256 hex digest of the file.

    `arrays` holds the SHARD_ARRAYS (anything array-like, cast to the stored dtypes) and
    optionally the SHARD_SCALARS (0 if absent).
    """
    converted = {}
    for name, (dtype, _shape) in SHARD_ARRAYS.items():
        if name not in arrays:
            raise DatasetError(f"{os.fspath(path)}: missing arrays {name}")
        converted[name] = np.asarray(arrays[name]).astype(dtype, copy=False)
    for name, dtype in SHARD_SCALARS.items():
        converted[name] = np.asarray(arrays.get(name, 0), dtype=dtype).reshape(())
    check_arrays(converted, os.fspath(path))
    data = shard_bytes(converted)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    atomic_write_bytes(path, data)
    return hashlib.sha256(data).hexdigest()


def read_shard(path, n_objects: int | None = None, samples: int | None = None, sha256: str | None = None) -> dict:
    """Read and validate one shard -> dict of arrays (SHARD_ARRAYS and SHARD_SCALARS).

    Optional expectations (from meta.json) are checked too: the object count, the sample
    count and the file's sha256. Any problem raises DatasetError naming the file.
    """
    where = os.fspath(path)
    try:
        with open(where, "rb") as f:
            data = f.read()
    except FileNotFoundError:
        raise DatasetError(f"{where}: shard file is missing") from None
    except OSError as e:
        raise DatasetError(f"{where}: cannot read shard ({e.strerror or e})") from None
    if sha256 is not None and hashlib.sha256(data).hexdigest() != sha256:
        raise DatasetError(f"{where}: checksum mismatch (corrupt, truncated or replaced shard)")
    arrays = {}
    try:
        with zipfile.ZipFile(io.BytesIO(data)) as zf:
            names = set(zf.namelist())
            for name in (*SHARD_ARRAYS, *SHARD_SCALARS):
                if name + ".npy" not in names:
                    continue
                with zf.open(name + ".npy") as member:
                    arrays[name] = np.lib.format.read_array(io.BytesIO(member.read()), allow_pickle=False)
    except (zipfile.BadZipFile, zipfile.LargeZipFile, EOFError, ValueError, OSError, KeyError) as e:
        raise DatasetError(f"{where}: corrupt or truncated shard ({type(e).__name__}: {str(e).splitlines()[0] if str(e) else 'unreadable'})") from None
    except Exception as e:  # zlib.error and friends: any decoding failure is a corrupt shard
        raise DatasetError(f"{where}: corrupt or truncated shard ({type(e).__name__})") from None
    S, _n = check_arrays(arrays, where, n_objects)
    if samples is not None and S != samples:
        raise DatasetError(f"{where}: holds {S} samples, meta.json says {samples}")
    return arrays


# --- meta.json -----------------------------------------------------------------------------------
def write_meta(folder, meta: dict) -> None:
    """Atomically write DIR/meta.json (sorted keys, stable formatting; numpy values as
    common.cli.json_default writes them)."""
    text = dumps(meta, indent=1, sort_keys=True) + "\n"
    atomic_write_bytes(os.path.join(os.fspath(folder), META_NAME), text.encode())


def read_meta(folder) -> dict:
    """Read and check DIR/meta.json (presence, JSON, format version, shard list)."""
    folder = os.fspath(folder)
    if not os.path.isdir(folder):
        raise DatasetError(f"{folder}: no such dataset folder")
    path = os.path.join(folder, META_NAME)
    try:
        with open(path, "rb") as f:
            meta = json.loads(f.read().decode())
    except FileNotFoundError:
        raise DatasetError(f"{path}: missing (not a perception dataset folder)") from None
    except (OSError, UnicodeDecodeError, ValueError) as e:
        raise DatasetError(f"{path}: unreadable meta.json ({type(e).__name__}: {str(e).splitlines()[0] if str(e) else ''})") from None
    if not isinstance(meta, dict):
        raise DatasetError(f"{path}: meta.json must hold a JSON object")
    version = meta.get("format_version")
    if version != FORMAT_VERSION:
        raise DatasetError(f"{path}: format version {version!r}, this loader reads version {FORMAT_VERSION}")
    shards = meta.get("shards")
    if not isinstance(shards, list) or not all(
        isinstance(s, dict) and isinstance(s.get("file"), str) and isinstance(s.get("objects"), int)
        and isinstance(s.get("index"), int) for s in shards
    ):
        raise DatasetError(f"{path}: meta.json has no valid shard list")
    return meta


def _shard_files_on_disk(folder: str) -> set[str]:
    """Relative paths ('/'-separated) of the `.npz` files under folder (temporaries excluded)."""
    found = set()
    for root, dirs, files in os.walk(folder):
        dirs[:] = sorted(d for d in dirs if not d.startswith("."))
        rel = os.path.relpath(root, folder)
        for name in files:
            if name.endswith(".npz") and not name.startswith("."):
                found.add(name if rel == "." else "/".join((*rel.split(os.sep), name)))
    return found


def check_shard_list(folder, meta: dict, partial: bool = False) -> None:
    """Check that meta.json's shard list, counts and the shard files on disk agree.

    Every entry names a distinct file and has an integer sample count; a finished entry has
    its file on disk and a sha256; a dataset marked complete has every shard finished; the
    top-level `counts` (object count -> samples) and `stats` sample counts equal the sums
    over the shard entries (required in a meta.json written by perception.collect, checked
    wherever present). Unless `partial`, every `.npz` file under the folder must be listed.
    The sample counts of the shards themselves are checked against the entries when they
    are read. Raises DatasetError naming meta.json and the shard.
    """
    folder = os.fspath(folder)
    meta_path = os.path.join(folder, META_NAME)
    shards = meta["shards"]
    seen = set()
    for s in shards:
        if s["file"] in seen:
            raise DatasetError(f"{meta_path}: shard {s['file']} is listed twice")
        seen.add(s["file"])
        samples = s.get("samples")
        if not isinstance(samples, int) or isinstance(samples, bool) or samples < 0:
            raise DatasetError(f"{meta_path}: shard {s['file']} has no valid sample count ({samples!r})")
        if meta.get("complete") and not s.get("done"):
            raise DatasetError(f"{meta_path}: marked complete, but shard {s['file']} is not finished")
        if s.get("done") and not os.path.isfile(os.path.join(folder, *s["file"].split("/"))):
            raise DatasetError(f"{os.path.join(folder, *s['file'].split('/'))}: shard file is missing (listed as finished in {meta_path})")
    if not partial:
        unlisted = sorted(_shard_files_on_disk(folder) - seen)
        if unlisted:
            more = f" (and {len(unlisted) - 1} more)" if len(unlisted) > 1 else ""
            raise DatasetError(f"{meta_path}: shard file {unlisted[0]}{more} is on disk but not listed in meta.json")

    by_objects: dict[str, int] = {}
    finished: dict[str, int] = {}
    for s in shards:
        key = str(s["objects"])
        by_objects[key] = by_objects.get(key, 0) + s["samples"]
        if s.get("done"):
            finished[key] = finished.get(key, 0) + s["samples"]
    from_collector = meta.get("created_by") == "perception.collect"
    counts = meta.get("counts")
    if counts is not None or from_collector:
        if not isinstance(counts, dict):
            raise DatasetError(f"{meta_path}: no valid top-level counts (object count -> samples)")
        if counts != by_objects:
            wrong = sorted(set(counts) | set(by_objects), key=lambda k: (len(k), k))
            k = next(k for k in wrong if counts.get(k) != by_objects.get(k))
            raise DatasetError(f"{meta_path}: counts says {counts.get(k)!r} samples of {k} objects, "
                               f"the shard list holds {by_objects.get(k, 0)}")
    objects = meta.get("objects")
    if objects is not None:
        if (not isinstance(objects, list) or not all(isinstance(n, int) and not isinstance(n, bool) for n in objects)
                or sorted(set(objects)) != sorted(int(k) for k in by_objects)):
            raise DatasetError(f"{meta_path}: objects is {objects!r}, the shard list holds scenes of "
                               f"{sorted(int(k) for k in by_objects)} objects")
    stats = meta.get("stats")
    if stats is not None or from_collector:
        total = stats.get("total") if isinstance(stats, dict) else None
        if not isinstance(total, dict) or "samples" not in total:
            raise DatasetError(f"{meta_path}: no valid stats (stats.total.samples)")
        if total["samples"] != sum(finished.values()):
            raise DatasetError(f"{meta_path}: stats.total.samples is {total['samples']!r}, "
                               f"the finished shards hold {sum(finished.values())}")
        per = stats.get("per_objects") if isinstance(stats.get("per_objects"), dict) else {}
        for k in sorted(set(per) | set(finished), key=lambda k: (len(k), k)):
            value = per[k].get("samples") if isinstance(per.get(k), dict) else None
            if value != finished.get(k, 0):
                raise DatasetError(f"{meta_path}: stats.per_objects.{k}.samples is {value!r}, "
                                   f"the finished shards of {k} objects hold {finished.get(k, 0)}")


# --- the loader ------------------------------------------------------------------------------------
@dataclass(frozen=True)
class TransitionData:
    """All transitions of a dataset, padded to n_max objects (S samples, N = n_max)."""

    obj_pre: np.ndarray  # (S, N, 9) float32, zeros where padded
    obj_post: np.ndarray  # (S, N, 9) float32
    mask: np.ndarray  # (S, N) bool, True for real objects
    action: np.ndarray  # (S, 4) int64: grasp_obj, grasp_offset, target_obj, release_offset
    effect: np.ndarray  # (S, N, 6) float32: lift dx dy dz, release dx dy dz (m)
    carry: np.ndarray  # (S, 3) float32
    grasp_ok: np.ndarray  # (S,) bool
    episode: np.ndarray  # (S,) int64, unique in the dataset
    step: np.ndarray  # (S,) int32
    n_objects: np.ndarray  # (S,) int64
    meta: dict = field(default_factory=dict, compare=False)

    def __len__(self) -> int:
        return int(self.mask.shape[0])

    @property
    def n_max(self) -> int:
        return int(self.mask.shape[1])


def load(path, objects=None, n_max: int | None = None, partial: bool = False) -> TransitionData:
    """Load a dataset folder into one TransitionData.

    objects: only these object counts (default: all in the dataset).
    n_max: pad to this many objects (default: the largest loaded object count).
    partial: accept an unfinished collection (only its finished shards are loaded);
        otherwise an unfinished one is an error. Either way meta.json must agree with the
        shards (`check_shard_list`) and every loaded shard must match its sha256.
    """
    folder = os.fspath(path)
    meta = read_meta(folder)
    meta_path = os.path.join(folder, META_NAME)
    done = [s for s in meta["shards"] if s.get("done")]
    if not meta.get("complete") and not partial:
        raise DatasetError(
            f"{meta_path}: collection unfinished ({len(done)} of {len(meta['shards'])} shards); "
            f"complete it with `python -m perception.collect --resume --out {folder}`"
        )
    check_shard_list(folder, meta, partial)
    available = sorted({s["objects"] for s in meta["shards"]})
    if objects is None:
        wanted = available
    else:
        wanted = sorted({int(o) for o in ([objects] if np.isscalar(objects) else objects)})
        absent = [o for o in wanted if o not in available]
        if absent:
            raise DatasetError(f"{meta_path}: no {absent} object scenes in this dataset (it has {available})")
    chosen = sorted((s for s in done if s["objects"] in wanted), key=lambda s: (s["objects"], s["index"]))
    if not chosen:
        raise DatasetError(f"{meta_path}: no finished shards to load")
    width = max(wanted) if n_max is None else int(n_max)
    if width < max(s["objects"] for s in chosen):
        raise DatasetError(f"{meta_path}: n_max={width} is below the largest object count {max(wanted)}")

    parts = []
    for entry in chosen:
        file = os.path.join(folder, *entry["file"].split("/"))
        sha = entry.get("sha256")
        arrays = read_shard(file, entry["objects"], entry["samples"], sha if isinstance(sha, str) else None)
        if not isinstance(sha, str):  # after reading, so that a broken shard is named as such first
            raise DatasetError(f"{meta_path}: finished shard {entry['file']} has no sha256 (its checksum cannot be checked)")
        parts.append((entry["objects"], arrays))
    total = sum(len(a["action"]) for _, a in parts)

    out = {
        "obj_pre": np.zeros((total, width, N_FEATURES), np.float32),
        "obj_post": np.zeros((total, width, N_FEATURES), np.float32),
        "mask": np.zeros((total, width), bool),
        "effect": np.zeros((total, width, len(EFFECT_NAMES)), np.float32),
        "action": np.zeros((total, 4), np.int64),
        "carry": np.zeros((total, 3), np.float32),
        "grasp_ok": np.zeros(total, bool),
        "episode": np.zeros(total, np.int64),
        "step": np.zeros(total, np.int32),
        "n_objects": np.zeros(total, np.int64),
    }
    row = 0
    for n, arrays in parts:
        S = len(arrays["action"])
        rows = slice(row, row + S)
        for name in ("obj_pre", "obj_post", "effect"):
            out[name][rows, :n] = arrays[name]
        out["mask"][rows, :n] = True
        for name in ("action", "carry", "grasp_ok", "episode", "step"):
            out[name][rows] = arrays[name]
        out["n_objects"][rows] = n
        row += S
    return TransitionData(**out, meta=meta)


__all__ = [
    "ACTION_FIELDS", "CARRY_NAMES", "DatasetError", "EFFECT_NAMES", "FEATURES", "FORMAT_VERSION",
    "META_NAME", "TransitionData", "atomic_write_bytes", "check_shard_list", "episode_id", "load", "read_meta",
    "read_shard", "remove_temporaries", "shard_name", "write_meta", "write_shard",
]
