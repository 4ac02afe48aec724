"""Where the shards of a collection run: a pool of processes on this machine, or Ray tasks.

Neither backend changes a byte of the data: both run `perception.shards.collect_shard` per
pending shard and hand each finished entry to `on_done` (which records it in meta.json).
`run_pool` runs the shards in W worker processes (fork where available, a forkserver once Ray
has run in this process); a worker that fails
or dies is a CollectError(FAILED). `run_ray` runs each shard as one Ray task on a local Ray
with W CPUs or on the cluster at `--ray-address`; a task writes its shard in a temporary
folder of its node and sends the bytes back, and the driver checks their sha256 and writes
them into --out, so the cluster needs no shared file system, only this package on every node.
Starting or reaching Ray, and the line that says ray is missing, are common.parallel's (the
benchmark sweeps' --backend ray uses them too).
"""

from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import multiprocessing as mp
import os
import queue
import signal
import time
from typing import TYPE_CHECKING

from common import parallel
from common.cli import first_line
from common.exit_codes import FAILED
from perception import dataset as ds
from perception.shards import CollectError, ShardTask, collect_shard

if TYPE_CHECKING:  # only for annotations: perception.collect imports this module
    from perception.collect import CollectConfig


def raise_interrupt(signum, frame):
    """The SIGTERM handler: stop as Ctrl-C does, so that finished shards are kept."""
    raise KeyboardInterrupt


def in_main_thread() -> bool:
    """signal.signal may only be called from the main thread (a caller may run us in another)."""
    import threading

    return threading.current_thread() is threading.main_thread()


# --- the process pool -----------------------------------------------------------------------------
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


def run_pool(pending: list[ShardTask], workers: int, on_progress, on_done) -> None:
    """Run the tasks in `workers` processes; raises CollectError if a worker fails or dies."""
    # fork (quick to start) unless Ray has run in this process: a forked copy inherits the
    # state of Ray's threads and their locks, and such workers died with SIGSEGV (three runs of
    # benchmarks.collect_throughput --ray --ray-shards 5, the pool right after Ray runs); a
    # forkserver forks them from a clean server process instead
    methods = mp.get_all_start_methods()
    method = ("fork" if "fork" in methods and not parallel.ray_ran_here()
              else "forkserver" if "forkserver" in methods else "spawn")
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
def import_ray():
    """-> the ray module; CollectError(BAD_INPUT) in one line when it is not installed."""
    try:
        return parallel.import_ray()
    except parallel.ParallelError as e:
        raise CollectError(str(e), e.code) from None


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


def run_ray(pending: list[ShardTask], config: CollectConfig, on_progress, on_done, show_progress: bool,
             run: dict) -> None:
    """Run each task as one Ray task (local Ray with `workers` CPUs, or the cluster at
    --ray-address); write the shards into --out as they finish and call on_done; the seconds
    taken to start or reach Ray go to run["ray_start_seconds"]. Raises CollectError if a task
    fails or the cluster cannot be reached."""
    start = time.perf_counter()
    try:
        ray, started_here = parallel.start_ray(config.workers, config.ray_address)
    except parallel.ParallelError as e:
        raise CollectError(str(e), e.code) from None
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
        parallel.stop_ray(ray, list(refs), started_here)
