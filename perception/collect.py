"""Collect random pick-and-place transitions in parallel workers.

    python -m perception.collect --objects 2 3 4 --samples N --workers W --seed S --out DIR
        [--resume | --force] [--fidelity fast|full] [--episode-length K] [--shard-size M]
        [--backend process|ray] [--ray-address ADDR]

N samples are collected per object count (or one N per object count: `--objects 2 3 4
--samples 120000 180000 240000` gives the paper's sizes). The work is cut into shards of M samples (the
last shard of an object count may be smaller). A shard is an independent task: a fresh
`TabletopWorld` and its own generator `default_rng(SeedSequence([seed, n, shard_index]))`,
so its bytes depend only on (seed, n, shard index, fidelity, episode length, shard size):
not on the worker count nor on which worker ran it. Inside a shard, episodes of up to K
random actions follow `world.reset(n, rng)`; every valid transition is kept (failed grasps
too, flagged by grasp_ok); an invalid one (an object left the table) is dropped and a new
episode starts.

Each finished shard is written atomically by its worker, and meta.json is rewritten after
every finished shard, so Ctrl-C or a killed worker loses no finished shard; `--resume`
validates the shards on disk, skips the finished ones and completes the run. The on-disk
format and the loader are in `perception.dataset`.

Backends (`--backend`; neither changes a byte of the data): `process` (the default) runs the
shards in a pool of W processes on this machine; `ray` runs each pending shard as one Ray task
(the same `collect_shard`) on a local Ray started with W CPUs, or, with `--ray-address ADDR`
(e.g. `auto` or `ray://head:10001`), on an existing cluster, where every CPU it has is used.
A Ray task writes its shard in a temporary folder of its node and sends the bytes back; the
driver checks their sha256 and writes them into --out, so the cluster needs no shared file
system, only this package installed on every node. meta.json, --resume (across backends),
Ctrl-C and the exit codes are the same. Ray is an optional extra: `pip install -e '.[ray]'`.

Exit codes (common.exit_codes): 0 done; 2 bad options or --out, `--backend ray` without ray
installed; 1 a collection that failed (a worker or Ray task died, an OS error, no Ray cluster
at --ray-address; finished shards are kept); 130 Ctrl-C or SIGTERM (finished shards are kept,
continue with --resume). One line on stderr.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import hashlib
import math
import multiprocessing as mp
import os
import queue
import shutil
import signal
import sys
import time
from collections import Counter
from dataclasses import dataclass

import numpy as np

from common.cli import Parser, exit_code, exit_with, first_line
from common.exit_codes import BAD_INPUT, FAILED, INTERRUPTED, OK
from perception import dataset as ds
from perception.world import FEATURES, MAX_OBJECTS, TABLE_TOP_Z, Action, LONG, TabletopWorld, WorldConfig, sample_layout

# The options that fix a dataset's content; `--resume` must agree with the stored ones.
IDENTITY = ("objects", "samples", "seed", "fidelity", "episode_length", "shard_size", "table_share", "stacked_share")
# Identity options added later: a stored run without them was collected with these values.
IDENTITY_DEFAULTS = {"table_share": 0.0, "stacked_share": 0.0}
MAX_SHARD_SIZE = 100_000
PROGRESS_EVERY = 20  # samples between a worker's progress messages


@dataclass(frozen=True)
class CollectConfig:
    """What `python -m perception.collect` runs with (each field is a command-line option)."""

    objects: tuple[int, ...] = (2, 3, 4)  # object counts, one sub-dataset (n<k>/ shards) each
    samples: int | tuple[int, ...] = 1000  # kept samples per object count (or one per count)
    workers: int = 1  # worker processes (1: collect in this process); never changes the data
    seed: int = 0  # root seed; shard (n, i) draws from SeedSequence([seed, n, i])
    out: str = "data/default"  # output folder: meta.json and n<k>/shard_<i>.npz
    resume: bool = False  # continue an interrupted run in `out` (finished shards are kept)
    force: bool = False  # clear a non-empty `out` (only if it holds a dataset) and start over
    fidelity: str = "fast"  # world fidelity: "fast" (kinematic arm) or "full" (motor-controlled)
    episode_length: int = 8  # actions per episode before the scene is reset
    shard_size: int = 1000  # samples per shard (the unit of work, of resuming and of files)
    # Share of actions that are table placements (Action.put_down; 0: the paper's action set
    # alone) and share of episodes that start from random piles (world.sample_piles).
    table_share: float = 0.0
    stacked_share: float = 0.0
    progress: bool = True  # show a tqdm progress bar over samples (stderr)
    backend: str = "process"  # "process" (a pool on this host) or "ray" (Ray tasks); never changes the data
    ray_address: str | None = None  # None: start a local Ray with `workers` CPUs; else connect to this cluster

    def counts(self) -> dict[int, int]:
        """Object count -> samples to collect."""
        if isinstance(self.samples, int):
            return {n: self.samples for n in self.objects}
        return dict(zip(self.objects, self.samples))

    def identity(self) -> dict:
        d = dataclasses.asdict(self)
        d["objects"] = list(self.objects)
        d["samples"] = self.samples if isinstance(self.samples, int) else list(self.samples)
        return {k: d[k] for k in IDENTITY}


@dataclass(frozen=True)
class ShardTask:
    out: str
    objects: int
    index: int
    samples: int
    seed: int
    fidelity: str
    episode_length: int
    table_share: float = 0.0
    stacked_share: float = 0.0

    @property
    def file(self) -> str:
        return ds.shard_name(self.objects, self.index)


class CollectError(Exception):
    """A problem that ends the run with a one-line message (no traceback); `code` is the exit
    code (common.exit_codes): BAD_INPUT for the options and --out, FAILED for a collection
    that failed, INTERRUPTED for Ctrl-C / SIGTERM."""

    def __init__(self, message: str, code: int = BAD_INPUT):
        super().__init__(message)
        self.code = code


# --- one shard -----------------------------------------------------------------------------------
def shard_stats(arrays: dict, lift_height: float) -> dict:
    """Additive statistics of one shard, a pure function of its stored arrays."""
    grasp = arrays["action"][:, 0]
    effect = arrays["effect"]
    S, n = effect.shape[:2]
    others = np.ones((S, n), bool)
    others[np.arange(S), grasp] = False
    rode = ((effect[:, :, 2] > 0.5 * lift_height) & others).any(axis=1)
    heights, tallest = Counter(), Counter()
    from perception.predicates import stack_heights

    for post in arrays["obj_post"]:
        h = stack_heights(post.astype(np.float64))
        heights.update(h)
        tallest[max(h, default=0)] += 1
    return {
        "samples": int(S),
        "interactions": int(arrays["interactions"]),
        "dropped": int(arrays["dropped"]),
        "grasp_ok": int(arrays["grasp_ok"].sum()),
        "rode_along": int(rode.sum()),
        "stack_heights": {str(k): int(v) for k, v in sorted(heights.items())},
        "tallest_stack": {str(k): int(v) for k, v in sorted(tallest.items())},
    }


def collect_shard(task: ShardTask, progress=None) -> dict:
    """Run one shard in a fresh world, write it atomically; -> its meta.json entry."""
    start, cpu_start = time.perf_counter(), time.thread_time()
    rng = np.random.default_rng(np.random.SeedSequence([task.seed, task.objects, task.index]))
    config = WorldConfig(fidelity=task.fidelity)
    world = TabletopWorld(config)
    build_seconds, build_cpu = time.perf_counter() - start, time.thread_time() - cpu_start
    n, K = task.objects, task.episode_length
    cols = {k: [] for k in ("obj_pre", "obj_post", "action", "effect", "carry", "grasp_ok", "episode", "step")}
    interactions = dropped = local_episode = kept = reported = sim_steps = 0
    max_dropped = 10 * task.samples + 1000
    try:
        while kept < task.samples:
            for attempt in range(100):  # a random layout may (rarely) not fit: draw again
                try:
                    # No generator call for the start kind when every episode starts flat, so that
                    # datasets of the paper's action set keep their bytes.
                    stacked = task.stacked_share > 0.0 and rng.random() < task.stacked_share
                    world.reset(n, rng, stacked=stacked)
                    break
                except ValueError:
                    if attempt == 99:
                        raise
            episode = ds.episode_id(n, task.index, local_episode)
            for step in range(K):
                action = Action.random(n, rng, task.table_share)
                result = world.execute(action)
                interactions += 1
                sim_steps += result.sim_steps
                if not result.valid:
                    dropped += 1
                    if dropped > max_dropped:
                        raise RuntimeError(f"{dropped} invalid interactions for {kept} kept samples")
                    break
                cols["obj_pre"].append(result.pre)
                cols["obj_post"].append(result.post)
                cols["action"].append(action.as_array())
                cols["effect"].append(result.effect)
                cols["carry"].append(result.carry)
                cols["grasp_ok"].append(result.grasp_ok)
                cols["episode"].append(episode)
                cols["step"].append(step)
                kept += 1
                if progress is not None and kept - reported >= PROGRESS_EVERY:
                    progress(kept - reported)
                    reported = kept
                if kept == task.samples:
                    break
            local_episode += 1
    finally:
        world.close()
    arrays = {
        "obj_pre": np.asarray(cols["obj_pre"], np.float32).reshape(kept, n, len(FEATURES)),
        "obj_post": np.asarray(cols["obj_post"], np.float32).reshape(kept, n, len(FEATURES)),
        "action": np.asarray(cols["action"], np.int64).reshape(kept, 4),
        "effect": np.asarray(cols["effect"], np.float32).reshape(kept, n, len(ds.EFFECT_NAMES)),
        "carry": np.asarray(cols["carry"], np.float32).reshape(kept, 3),
        "grasp_ok": np.asarray(cols["grasp_ok"], bool).reshape(kept),
        "episode": np.asarray(cols["episode"], np.int64).reshape(kept),
        "step": np.asarray(cols["step"], np.int32).reshape(kept),
        "interactions": np.int64(interactions),
        "dropped": np.int64(dropped),
    }
    sha = ds.write_shard(os.path.join(task.out, *task.file.split("/")), arrays)
    if progress is not None and kept > reported:
        progress(kept - reported)
    seconds, cpu_seconds = time.perf_counter() - start, time.thread_time() - cpu_start
    return {
        "file": task.file, "objects": n, "index": task.index, "samples": kept, "sha256": sha,
        "done": True, "seconds": round(seconds, 4), "cpu_seconds": round(cpu_seconds, 4),
        "build_seconds": round(build_seconds, 4), "build_cpu_seconds": round(build_cpu, 4),
        "sim_steps": int(sim_steps), "stats": shard_stats(arrays, config.lift_height),
    }


def _worker_main(tasks, results) -> None:
    """A worker process: run shards from `tasks` until the None sentinel."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the main process handles Ctrl-C...
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # ...and ends the workers with SIGTERM
    pid, parent = os.getpid(), os.getppid()
    while True:
        try:
            task = tasks.get(timeout=1.0)
        except queue.Empty:
            if os.getppid() != parent:  # the main process is gone: do not linger as an orphan
                return
            continue
        if task is None or os.getppid() != parent:
            return
        results.put(("start", pid, task.file))
        try:
            entry = collect_shard(task, progress=lambda k: results.put(("progress", pid, k)))
        except Exception as e:  # noqa: BLE001 - reported to the main process as one line
            results.put(("error", pid, f"{task.file}: {type(e).__name__}: {e}"))
            return
        results.put(("done", pid, entry))


# --- the run -------------------------------------------------------------------------------------
def _plan(config: CollectConfig) -> list[ShardTask]:
    tasks = []
    for n, samples in config.counts().items():
        for i in range(math.ceil(samples / config.shard_size)):
            size = min(config.shard_size, samples - i * config.shard_size)
            tasks.append(ShardTask(config.out, n, i, size, config.seed, config.fidelity, config.episode_length,
                                   config.table_share, config.stacked_share))
    return tasks


def _summarise(entries: list[dict], lift_height: float) -> dict:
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


def _base_meta(config: CollectConfig, tasks: list[ShardTask]) -> dict:
    world = WorldConfig(fidelity=config.fidelity)
    return {
        "format_version": ds.FORMAT_VERSION,
        "created_by": "perception.collect",
        "complete": False,
        "config": config.identity(),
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


def _prepare_out(config: CollectConfig) -> dict | None:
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


def _resumable_entries(config: CollectConfig, stored: dict, tasks: list[ShardTask]) -> dict:
    """Validate the shards on disk of a run being resumed; -> {file: entry} of finished ones."""
    stored_identity = stored.get("config", {})
    for key, value in config.identity().items():
        if stored_identity.get(key, IDENTITY_DEFAULTS.get(key)) != value:
            raise CollectError(
                f"cannot resume {config.out}: --{key.replace('_', '-')} is {value!r}, the stored run has {stored_identity.get(key, IDENTITY_DEFAULTS.get(key))!r}"
            )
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
                     "build_seconds": None, "sim_steps": None, "stats": shard_stats(arrays, lift)}
        finished[t.file] = entry
    return finished


def _raise_interrupt(signum, frame):
    raise KeyboardInterrupt


def _run_pool(pending: list[ShardTask], workers: int, on_progress, on_done) -> None:
    """Run the tasks in `workers` processes; raises CollectError if a worker fails or dies."""
    method = "fork" if "fork" in mp.get_all_start_methods() else "spawn"
    ctx = mp.get_context(method)
    tasks, results = ctx.Queue(), ctx.Queue()
    procs = [ctx.Process(target=_worker_main, args=(tasks, results), daemon=True) for _ in range(min(workers, len(pending)))]
    for p in procs:
        p.start()
    for t in pending:
        tasks.put(t)
    for _ in procs:
        tasks.put(None)
    running: dict[int, str] = {}
    remaining = len(pending)
    try:
        while remaining:
            try:
                kind, pid, payload = results.get(timeout=0.25)
            except queue.Empty:
                for p in procs:
                    if p.exitcode is not None and p.exitcode != 0:
                        shard = running.get(p.pid)
                        what = f" while collecting {shard}" if shard else ""
                        raise CollectError(f"worker {p.pid} died (exit code {p.exitcode}){what}", FAILED)
                if all(p.exitcode is not None for p in procs):
                    raise CollectError("all workers exited with shards left to collect", FAILED)
                continue
            if kind == "start":
                running[pid] = payload
            elif kind == "progress":
                on_progress(payload)
            elif kind == "done":
                running.pop(pid, None)
                remaining -= 1
                on_done(payload)
            elif kind == "error":
                raise CollectError(f"worker failed on {payload}", FAILED)
    except KeyboardInterrupt:
        _drain_finished(results, on_done)
        raise
    finally:
        for p in procs:
            if p.is_alive():
                p.terminate()
        for p in procs:
            p.join(timeout=5)
        tasks.cancel_join_thread()
        results.cancel_join_thread()


def _drain_finished(results, on_done) -> None:
    """Record the shards whose 'done' message is already queued (on the way out)."""
    while True:
        try:
            kind, _pid, payload = results.get(timeout=0.05)
        except queue.Empty:
            return
        except Exception:  # noqa: BLE001 - a half-sent message: stop draining
            return
        if kind == "done":
            on_done(payload)


# --- the Ray backend ------------------------------------------------------------------------------
RAY_MISSING = "ray is not installed: pip install '.[ray]'"


def _import_ray():
    """-> the ray module; CollectError(BAD_INPUT) in one line when it is not installed."""
    try:
        import ray
    except ImportError:
        raise CollectError(RAY_MISSING, BAD_INPUT) from None
    return ray


class _ProgressCounter:
    """A Ray actor (no CPU) that adds up the samples the tasks report; the driver takes them."""

    def __init__(self):
        self.count = 0

    def add(self, k: int) -> None:
        self.count += k

    def take(self) -> int:
        k, self.count = self.count, 0
        return k


def _ray_shard(task: ShardTask, counter=None) -> tuple[dict, bytes]:
    """One Ray task: collect_shard into a temporary folder of this node; -> (entry, file bytes)."""
    import tempfile

    progress = (lambda k: counter.add.remote(k)) if counter is not None else None
    with tempfile.TemporaryDirectory(prefix="reldeepsym_shard_") as tmp:
        entry = collect_shard(dataclasses.replace(task, out=tmp), progress=progress)
        with open(os.path.join(tmp, *task.file.split("/")), "rb") as f:
            data = f.read()
    return entry, data


def _ray_task_error(ray, error, file: str) -> str:
    """A failed Ray task -> one line naming the shard (as the pool's "worker failed on ...")."""
    if isinstance(error, ray.exceptions.RayTaskError):
        cause = getattr(error, "cause", None)
        if isinstance(cause, Exception) and not isinstance(cause, ray.exceptions.RayError):
            return f"worker failed on {file}: {type(cause).__name__}: {first_line(cause)}"
        return f"worker failed on {file}: {first_line(error)}"
    if isinstance(error, ray.exceptions.TaskCancelledError):
        return f"the Ray task collecting {file} was cancelled"
    # WorkerCrashedError, NodeDiedError, ObjectLostError, ...: the process or node is gone
    return f"Ray worker died while collecting {file} ({type(error).__name__}: {first_line(error)})"


def _check_reachable(address: str, timeout: float = 5.0) -> None:
    """Fail fast on a cluster address where nothing listens: ray.init would retry for minutes,
    deaf to Ctrl-C. Ray client addresses (ray://) and what ray cannot resolve are left to it."""
    import socket

    resolved = address
    if "://" in address:
        return
    if address == "auto":  # RAY_ADDRESS, or the cluster `ray start` last started on this machine
        try:
            from ray._private.services import canonicalize_bootstrap_address
        except ImportError:
            return
        try:
            resolved = canonicalize_bootstrap_address(address)
        except Exception:  # noqa: BLE001 - ray.init reports it
            return
        if not resolved:
            return
    host, sep, port = resolved.rpartition(":")
    if not sep or not port.isdigit():
        return
    try:
        socket.create_connection((host.strip("[]"), int(port)), timeout=timeout).close()
    except OSError as e:
        raise CollectError(f"cannot reach Ray at --ray-address {address}: nothing answers at {resolved} "
                           f"({e.strerror or type(e).__name__})", FAILED) from None


def _run_ray(pending: list[ShardTask], config: CollectConfig, on_progress, on_done, show_progress: bool,
             run: dict) -> None:
    """Run each task as one Ray task (local Ray with `workers` CPUs, or the cluster at
    --ray-address); write the shards into --out as they finish and call on_done; the seconds
    taken to start or reach Ray go to run["ray_start_seconds"]. Raises CollectError if a task
    fails or the cluster cannot be reached."""
    ray = _import_ray()
    started_here = not ray.is_initialized()
    start = time.perf_counter()
    if started_here:
        import logging

        options = dict(include_dashboard=False, log_to_driver=False, logging_level=logging.ERROR)
        if config.ray_address is not None:
            _check_reachable(config.ray_address)
        try:
            if config.ray_address is None:  # a new local Ray, whatever RAY_ADDRESS says
                ray.init(address="local", num_cpus=config.workers, **options)
            elif "://" in config.ray_address:  # Ray client (ray://HEAD:10001): no driver options
                ray.init(address=config.ray_address)
            else:  # auto, HOST:PORT: this machine joins the cluster as its driver
                ray.init(address=config.ray_address, log_to_driver=False, logging_level=logging.ERROR)
        except Exception as e:  # noqa: BLE001 - ConnectionError, ValueError, RuntimeError, ...
            where = f"at --ray-address {config.ray_address}" if config.ray_address else "locally"
            raise CollectError(f"cannot start or reach Ray {where}: {type(e).__name__}: {first_line(e)}", FAILED) from None
        if _in_main_thread():  # ray.init takes SIGTERM over: give it back to the collection
            signal.signal(signal.SIGTERM, _raise_interrupt)
    run["ray_start_seconds"] = round(time.perf_counter() - start, 3)
    refs: dict = {}
    try:
        remote = ray.remote(num_cpus=1)(_ray_shard)
        counter = ray.remote(num_cpus=0)(_ProgressCounter).remote() if show_progress else None

        def take_progress(timeout: float = 5.0) -> None:
            if counter is not None:
                try:
                    k = ray.get(counter.take.remote(), timeout=timeout)
                except Exception:  # noqa: BLE001 - a lost progress count only slows the bar
                    return
                if k:
                    on_progress(k)

        def finish(ref) -> None:
            task = refs.pop(ref)
            try:
                entry, data = ray.get(ref)
            except ray.exceptions.RayError as e:
                raise CollectError(_ray_task_error(ray, e, task.file), FAILED) from None
            if hashlib.sha256(data).hexdigest() != entry["sha256"]:
                raise CollectError(f"{task.file}: the bytes sent back by Ray do not match their sha256", FAILED)
            path = os.path.join(config.out, *task.file.split("/"))
            os.makedirs(os.path.dirname(path), exist_ok=True)
            ds.atomic_write_bytes(path, data)
            on_done(entry)

        try:
            for t in pending:
                refs[remote.remote(t, counter)] = t
            while refs:
                ready, _ = ray.wait(list(refs), num_returns=1, timeout=0.25)
                take_progress()
                for ref in ready:
                    finish(ref)
            take_progress()
        except ray.exceptions.RayError as e:  # the cluster itself failed (lost node, GCS gone, ...)
            raise CollectError(f"Ray failed with {len(refs)} shards left: {type(e).__name__}: {first_line(e)}", FAILED) from None
        except KeyboardInterrupt:  # keep what has finished already, then stop
            with contextlib.suppress(Exception):
                done, _ = ray.wait(list(refs), num_returns=len(refs), timeout=0)
                for ref in done:
                    with contextlib.suppress(CollectError):
                        finish(ref)
            raise
    finally:
        for ref in refs:
            with contextlib.suppress(Exception):
                ray.cancel(ref, force=True)
        if started_here:
            with contextlib.suppress(Exception):
                ray.shutdown()


def collect(config: CollectConfig) -> dict:
    """Run (or resume) a collection; -> the final meta. Raises CollectError on failure."""
    _validate(config)
    stored = _prepare_out(config)
    tasks = _plan(config)
    meta = _base_meta(config, tasks)
    finished = {}
    if stored is not None:
        finished = _resumable_entries(config, stored, tasks)
        meta["runs"] = list(stored.get("runs", []))
    entries = {t.file: finished.get(t.file) or {"file": t.file, "objects": t.objects, "index": t.index,
                                                "samples": t.samples, "done": False} for t in tasks}
    lift = WorldConfig(fidelity=config.fidelity).lift_height

    def save(complete: bool, run: dict) -> None:
        meta["shards"] = [entries[t.file] for t in tasks]
        meta["complete"] = complete
        meta["stats"] = _summarise([e for e in meta["shards"] if e.get("done")], lift)
        meta["runs"] = [*runs_before, run]
        ds.write_meta(config.out, meta)

    runs_before = list(meta["runs"])
    pending = [t for t in tasks if not entries[t.file].get("done")]
    run = {"workers": config.workers, "backend": config.backend, "resumed": stored is not None, "shards_at_start": len(tasks) - len(pending),
           "shards_collected": 0, "samples_collected": 0, "interactions": 0, "wall_seconds": 0.0, "status": "running"}
    started = time.perf_counter()
    try:
        save(False, run)
    except OSError as e:
        raise CollectError(f"--out {config.out} is not writable: {e.strerror or e}", FAILED) from None

    bar = None
    if config.progress:
        from tqdm import tqdm

        bar = tqdm(total=sum(config.counts().values()), initial=sum(e["samples"] for e in entries.values() if e.get("done")),
                   unit="sample", desc=f"collect {config.out}", file=sys.stderr, dynamic_ncols=True, smoothing=0.05)

    def on_progress(k: int) -> None:
        if bar is not None:
            bar.update(k)

    def on_done(entry: dict) -> None:
        entries[entry["file"]] = entry
        run["shards_collected"] += 1
        run["samples_collected"] += entry["samples"]
        run["interactions"] += entry["stats"]["interactions"]
        run["wall_seconds"] = round(time.perf_counter() - started, 3)
        save(False, run)

    old_term = signal.signal(signal.SIGTERM, _raise_interrupt) if _in_main_thread() else None
    try:
        if config.backend == "ray":
            if pending:
                _run_ray(pending, config, on_progress, on_done, show_progress=bar is not None, run=run)
        elif config.workers == 1 or len(pending) <= 1:
            for t in pending:
                try:
                    entry = collect_shard(t, progress=on_progress)
                except (OSError, RuntimeError, ValueError) as e:
                    raise CollectError(f"collecting {t.file} failed: {type(e).__name__}: {e}", FAILED) from None
                on_done(entry)
        else:
            _run_pool(pending, config.workers, on_progress, on_done)
    except KeyboardInterrupt:
        _stop(run, started, "interrupted", save, config.out)
        done = sum(1 for e in entries.values() if e.get("done"))
        raise CollectError(f"interrupted: {done} of {len(tasks)} shards finished and kept in {config.out}; "
                           "continue with --resume", INTERRUPTED) from None
    except (CollectError, OSError) as e:
        _stop(run, started, "failed", save, config.out)
        what = str(e) if isinstance(e, CollectError) else f"cannot write to {config.out}: {e.strerror or e}"
        raise CollectError(f"{what}; finished shards are kept, continue with --resume", FAILED) from None
    finally:
        if old_term is not None:
            signal.signal(signal.SIGTERM, old_term)
        if bar is not None:
            bar.close()
    run["status"] = "complete"
    run["wall_seconds"] = round(time.perf_counter() - started, 3)
    run["interactions_per_s"] = run["interactions"] / run["wall_seconds"] if run["wall_seconds"] > 0 else None
    save(True, run)
    return meta


def _stop(run: dict, started: float, status: str, save, out: str) -> None:
    run["status"] = status
    run["wall_seconds"] = round(time.perf_counter() - started, 3)
    ds.remove_temporaries(out)
    try:
        save(False, run)
    except OSError:
        pass


def _in_main_thread() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()


# --- the command line ----------------------------------------------------------------------------
PROG = "perception.collect"


def _parser() -> argparse.ArgumentParser:
    d = CollectConfig()
    p = Parser(prog=PROG, description=__doc__.split("\n\n")[0],
               formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    # Identity options default to None so that --resume can take them from meta.json.
    p.add_argument("--objects", type=int, nargs="+", default=None, help=f"object counts (default {' '.join(map(str, d.objects))})")
    p.add_argument("--samples", type=int, nargs="+", default=None,
                   help=f"samples per object count, one value or one per --objects entry (default {d.samples})")
    p.add_argument("--workers", type=int, default=d.workers, help="worker processes")
    p.add_argument("--seed", type=int, default=None, help=f"root seed (default {d.seed})")
    p.add_argument("--out", required=True, help="output folder")
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--resume", action="store_true", help="continue an interrupted run in --out")
    mode.add_argument("--force", action="store_true", help="clear a non-empty --out dataset and start over")
    p.add_argument("--fidelity", choices=("fast", "full"), default=None, help=f"world fidelity (default {d.fidelity})")
    p.add_argument("--episode-length", type=int, default=None, help=f"actions per episode (default {d.episode_length})")
    p.add_argument("--shard-size", type=int, default=None, help=f"samples per shard (default {d.shard_size})")
    p.add_argument("--table-share", type=float, default=None,
                   help=f"share of actions that are table placements (default {d.table_share}: the paper's action set)")
    p.add_argument("--stacked-share", type=float, default=None,
                   help=f"share of episodes that start from random piles (default {d.stacked_share}: flat starts)")
    p.add_argument("--backend", choices=("process", "ray"), default=d.backend,
                   help="process: a pool of --workers processes here; ray: one Ray task per shard (pip install '.[ray]')")
    p.add_argument("--ray-address", default=None, metavar="ADDR",
                   help="with --backend ray: the cluster to connect to (auto, HOST:PORT, ray://HOST:10001); "
                        "default: start a local Ray with --workers CPUs")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    return p


def config_from_args(argv=None) -> CollectConfig:
    args = _parser().parse_args(argv)
    values = {k: getattr(args, k) for k in IDENTITY}
    if args.resume:  # options not given come from the run being resumed
        try:
            stored = ds.read_meta(args.out).get("config", {}) if os.path.isdir(args.out) and os.listdir(args.out) else {}
        except ds.DatasetError as e:
            raise CollectError(f"cannot resume: {e}") from None
        for k in IDENTITY:
            if values[k] is None and k in stored:
                values[k] = stored[k]
            elif values[k] is None and stored and k in IDENTITY_DEFAULTS:
                values[k] = IDENTITY_DEFAULTS[k]
    defaults = CollectConfig()
    for k in IDENTITY:
        if values[k] is None:
            values[k] = getattr(defaults, k)
    objects, samples = list(values["objects"]), values["samples"]
    if isinstance(samples, (list, tuple)):
        if len(samples) == 1:
            samples = int(samples[0])
        elif len(samples) != len(objects):
            raise CollectError(f"--samples takes one value or one per object count ({len(objects)}), got {len(samples)}")
        else:  # sorted together with the object counts
            objects, samples = map(list, zip(*sorted(zip(objects, samples))))
            samples = tuple(int(c) for c in samples)
    return CollectConfig(objects=tuple(sorted(objects)), samples=samples, workers=args.workers,
                         seed=values["seed"], out=args.out, resume=args.resume, force=args.force,
                         fidelity=values["fidelity"], episode_length=values["episode_length"],
                         shard_size=values["shard_size"], table_share=float(values["table_share"]),
                         stacked_share=float(values["stacked_share"]), progress=not args.no_progress,
                         backend=args.backend, ray_address=args.ray_address)


def _validate(config: CollectConfig) -> None:
    if not config.objects:
        raise CollectError("--objects needs at least one object count")
    if len(set(config.objects)) != len(config.objects):
        raise CollectError(f"--objects has repeated counts: {' '.join(map(str, config.objects))}")
    for n in config.objects:
        if not 2 <= n <= MAX_OBJECTS:
            raise CollectError(f"--objects {n}: scenes need 2..{MAX_OBJECTS} objects (the action moves one object onto another)")
        if not _fits(n):
            raise CollectError(f"--objects {n}: {n} blocks do not fit on the table workspace")
    counts = config.counts()
    if isinstance(config.samples, tuple) and len(config.samples) != len(config.objects):
        raise CollectError(f"--samples takes one value or one per object count ({len(config.objects)})")
    for c in counts.values():
        if c <= 0:
            raise CollectError(f"--samples must be positive, got {c}")
    if config.workers < 1:
        raise CollectError(f"--workers must be at least 1, got {config.workers}")
    if config.backend not in ("process", "ray"):
        raise CollectError(f"--backend must be process or ray, got {config.backend!r}")
    if config.ray_address is not None and config.backend != "ray":
        raise CollectError("--ray-address needs --backend ray")
    if config.backend == "ray":
        _import_ray()  # one line and BAD_INPUT before anything is written
    if config.seed < 0:
        raise CollectError(f"--seed must be non-negative, got {config.seed}")
    if config.fidelity not in ("fast", "full"):
        raise CollectError(f"--fidelity must be fast or full, got {config.fidelity!r}")
    if config.episode_length < 1:
        raise CollectError(f"--episode-length must be at least 1, got {config.episode_length}")
    if not 1 <= config.shard_size <= MAX_SHARD_SIZE:
        raise CollectError(f"--shard-size must be in 1..{MAX_SHARD_SIZE}, got {config.shard_size}")
    for name in ("table_share", "stacked_share"):
        value = getattr(config, name)
        if not (isinstance(value, (int, float)) and 0.0 <= value <= 1.0):
            raise CollectError(f"--{name.replace('_', '-')} must be in 0..1, got {value}")
    if math.ceil(max(counts.values()) / config.shard_size) > ds.MAX_SHARDS:
        raise CollectError(f"--samples {max(counts.values())} needs more than {ds.MAX_SHARDS} shards; raise --shard-size")


def _fits(n: int) -> bool:
    """Can n blocks (all long: the worst case) be laid out? A few tries with fixed seeds."""
    for s in range(10):
        try:
            sample_layout([LONG] * n, np.random.default_rng(s))
            return True
        except ValueError:
            continue
    return False


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes): 0 done; 2 bad options or --out; 1 a collection
    that failed (finished shards are kept); 130 Ctrl-C / SIGTERM. One line on stderr."""
    return exit_code(PROG, _main, argv)


def _main(argv) -> int:
    try:
        config = config_from_args(argv)
        meta = collect(config)
    except CollectError as e:
        raise exit_with(PROG, e.code, e) from None
    total = meta["stats"]["total"]
    run = meta["runs"][-1]
    rate = run.get("interactions_per_s")
    print(
        f"{config.out}: {total['samples']} samples ({', '.join(f'{n} objects: {c}' for n, c in meta['counts'].items())}), "
        f"grasp success {total['grasp_success_rate']:.1%}, dropped {total['dropped']}"
        + (f", {rate:.1f} interactions/s this run" if rate else "")
    )
    return OK


if __name__ == "__main__":
    raise SystemExit(main())
