"""Independent tasks on this machine's cores or on Ray, their results taken as they finish:
what the benchmark sweeps run through (`--workers W --backend process|ray --ray-address ADDR`).

``map_unordered(fn, tasks, backend=, workers=, address=, init=, init_args=)`` yields
``fn(task)`` for every task, in the order the tasks finish (``map_dict(fn, {key: task})``:
``{key: fn(task)}`` once all have finished):

- ``backend="process"``: with ``workers`` == 1 (or one task) here, one task after another,
  after ``init(*init_args)``; with more in a spawn multiprocessing pool of that many
  processes, each starting with ``init(*init_args)`` (Ctrl-C is the main process's);
- ``backend="ray"``: one Ray task (1 CPU) per task, on a local Ray started with ``workers``
  CPUs or, with ``address`` (``auto``, ``HOST:PORT``, ``ray://HOST:10001``), on that cluster
  (every CPU it has; this package installed on every node); ``init`` runs once in each Ray
  worker process, before its first task of this map. Ray is shut down at the end only when
  this map started it; without ray installed: ParallelError ``RAY_MISSING`` (BAD_INPUT).

``fn``, ``init``, their arguments and the results must be picklable (module-level
functions). The caller writes each result as it comes (e.g. a JSON-lines log), so that
Ctrl-C keeps every finished one: results finished when it comes are still yielded before
KeyboardInterrupt goes on. A task that exits (SystemExit, e.g. the common.cli.Exit of an
entry point it calls) ends the map with the same exit and its one line on stderr; another
exception of a task is raised again here; a Ray that cannot be started or reached, or a Ray
worker that dies, is a ParallelError (FAILED, one line).

For the command lines: ``add_options(parser)`` adds --workers, --backend and --ray-address,
``option_error(backend, workers, address)`` is what is wrong with them (one line, ray missing
included) or None. ``import_ray``, ``start_ray`` and ``stop_ray`` are shared with
perception.backends (perception.collect --backend ray).
"""
from __future__ import annotations

import contextlib
import functools
import multiprocessing as mp
import os
import signal
import sys
import threading
import uuid

from common.exit_codes import BAD_INPUT, FAILED

BACKENDS = ("process", "ray")
RAY_MISSING = "ray is not installed: pip install -e '.[ray]'"


class ParallelError(Exception):
    """One line for the user; `code`: the exit code (common.exit_codes)."""

    def __init__(self, message: str, code: int = FAILED):
        super().__init__(message)
        self.code = code


def import_ray():
    """-> the ray module; ParallelError(RAY_MISSING, BAD_INPUT) when it is not installed."""
    try:
        import ray
    except ImportError:
        raise ParallelError(RAY_MISSING, BAD_INPUT) from None
    return ray


def add_options(parser, *, workers: int = 1, backend: str = "process") -> None:
    """--workers, --backend and --ray-address, with the caller's defaults."""
    parser.add_argument("--workers", type=int, default=workers, help="tasks run at once (processes or Ray CPUs)")
    parser.add_argument("--backend", choices=BACKENDS, default=backend,
                        help="process: a pool of --workers processes here; ray: one Ray task per run "
                             "(pip install -e '.[ray]')")
    parser.add_argument("--ray-address", default=None, metavar="ADDR",
                        help="with --backend ray: the cluster to run on (auto, HOST:PORT, ray://HOST:10001); "
                             "default: a local Ray with --workers CPUs")


def option_error(backend: str, workers: int, address: str | None) -> str | None:
    """What is wrong with --backend / --workers / --ray-address (one line), or None."""
    if backend not in BACKENDS:
        return f"--backend must be one of {', '.join(BACKENDS)}, got {backend!r}"
    if workers < 1:
        return f"--workers must be at least 1, got {workers}"
    if address is not None and backend != "ray":
        return "--ray-address needs --backend ray"
    if backend == "ray":
        try:
            import_ray()
        except ParallelError as e:
            return str(e)
    return None


def check_reachable(address: str, timeout: float = 5.0) -> None:
    """Fail fast on a cluster address where nothing listens: ray.init would retry for minutes,
    deaf to Ctrl-C. Ray client addresses (ray://) and what ray cannot resolve are left to it."""
    import socket

    if "://" in address:
        return
    resolved = address
    if address == "auto":  # RAY_ADDRESS, or the cluster `ray start` last started on this machine
        try:
            from ray._private.services import canonicalize_bootstrap_address

            resolved = canonicalize_bootstrap_address(address)
        except Exception:  # noqa: BLE001 - ImportError or what ray.init reports better
            return
        if not resolved:
            return
    host, sep, port = resolved.rpartition(":")
    if not sep or not port.isdigit():
        return
    try:
        socket.create_connection((host.strip("[]"), int(port)), timeout=timeout).close()
    except OSError as e:
        raise ParallelError(f"cannot reach Ray at --ray-address {address}: nothing answers at {resolved} "
                            f"({e.strerror or type(e).__name__})") from None


_RAY_RAN_HERE = False  # set once ray.init has run in this process


def ray_ran_here() -> bool:
    """Whether Ray has been started or joined in this process (it may be shut down since):
    its threads' state lives on in a forked copy of the process (perception.backends)."""
    return _RAY_RAN_HERE


def start_ray(workers: int, address: str | None = None):
    """-> (ray, started here): a new local Ray with `workers` CPUs (whatever RAY_ADDRESS says),
    or this process joined to the cluster at `address`; nothing when Ray already runs here.
    The SIGTERM handler ray.init takes over is given back, and so is PYTHONBREAKPOINT (ray.init
    points it at Ray's remote debugger in this process). ParallelError when it fails."""
    import logging

    from common.cli import first_line

    ray = import_ray()
    if ray.is_initialized():
        return ray, False
    if address is not None:
        check_reachable(address)
    global _RAY_RAN_HERE
    _RAY_RAN_HERE = True
    main_thread = threading.current_thread() is threading.main_thread()
    old_term = signal.getsignal(signal.SIGTERM) if main_thread else None
    old_breakpoint = os.environ.get("PYTHONBREAKPOINT")
    quiet = dict(log_to_driver=False, logging_level=logging.ERROR)
    try:
        if address is None:
            ray.init(address="local", num_cpus=workers, include_dashboard=False, **quiet)
        elif "://" in address:  # Ray client (ray://HEAD:10001): no driver options
            ray.init(address=address)
        else:  # auto, HOST:PORT: this process joins the cluster as its driver
            ray.init(address=address, **quiet)
    except Exception as e:  # noqa: BLE001 - ConnectionError, ValueError, RuntimeError, ...
        where = f"at --ray-address {address}" if address else "locally"
        raise ParallelError(f"cannot start or reach Ray {where}: {type(e).__name__}: {first_line(e)}") from None
    finally:
        if old_breakpoint is None:
            os.environ.pop("PYTHONBREAKPOINT", None)
        else:
            os.environ["PYTHONBREAKPOINT"] = old_breakpoint
    if old_term is not None:
        signal.signal(signal.SIGTERM, old_term)
    return ray, True


def stop_ray(ray, refs, started_here: bool) -> None:
    """Cancel the tasks of `refs` still running; shut Ray down when start_ray started it."""
    for ref in refs:
        with contextlib.suppress(Exception):
            ray.cancel(ref, force=True)
    if started_here:
        with contextlib.suppress(Exception):
            ray.shutdown()


class _Exited:
    """A task's SystemExit, sent back as a result (a pool worker would die of it)."""

    def __init__(self, e: SystemExit):
        self.code, self.message = e.code, getattr(e, "message", None)

    def raise_here(self, echo: bool):
        from common.cli import Exit

        if self.message and echo:  # printed in a Ray worker, whose stderr does not reach us
            print(self.message, file=sys.stderr, flush=True)
        raise Exit(self.code, self.message) if isinstance(self.code, int) and self.message else SystemExit(self.code)


_INIT_FAILED: list = []  # a pool worker's init error, raised by each of its tasks


def _call(fn, task):
    try:
        if _INIT_FAILED:
            raise _INIT_FAILED[0]
        return fn(task)
    except SystemExit as e:
        return _Exited(e)


def _pool_init(init, init_args) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the main process's; it ends the pool
    try:
        if init is not None:
            init(*init_args)
    except (Exception, SystemExit) as e:  # a worker dying here would be started again, forever
        _INIT_FAILED.append(e)


_READY: set = set()  # the maps whose init has run in this (Ray worker) process


def _ray_task(shared, task):
    token, fn, init, init_args = shared
    if init is not None and token not in _READY:
        try:
            init(*init_args)
        except SystemExit as e:
            return _Exited(e)
        _READY.add(token)
    return _call(fn, task)


def map_unordered(fn, tasks, *, backend: str = "process", workers: int = 1, address: str | None = None,
                  init=None, init_args: tuple = ()):
    """fn(task) for every task, yielded as each finishes (see the module docstring)."""
    tasks = list(tasks)
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {BACKENDS}, got {backend!r}")
    if backend == "process" and (workers == 1 or len(tasks) <= 1):
        if init is not None and tasks:
            init(*init_args)
        yield from map(fn, tasks)
        return
    results = _ray_map if backend == "ray" else _pool_map
    for r in results(fn, tasks, workers, address, init, init_args):
        if isinstance(r, _Exited):
            r.raise_here(echo=backend == "ray")
        yield r


def map_dict(fn, tasks: dict, **options) -> dict:
    """{key: fn(task)} for {key: task}, run as map_unordered(**options) runs them."""
    return dict(map_unordered(functools.partial(_keyed, fn), list(tasks.items()), **options))


def _keyed(fn, item):
    key, task = item
    return key, fn(task)


def _pool_map(fn, tasks, workers, _address, init, init_args):
    with mp.get_context("spawn").Pool(min(workers, len(tasks)), _pool_init, (init, init_args)) as pool:
        it = pool.imap_unordered(functools.partial(_call, fn), tasks)
        try:
            yield from it
        except KeyboardInterrupt:
            with contextlib.suppress(Exception):
                while True:  # what has finished already; mp.TimeoutError / StopIteration end it
                    yield it.next(timeout=0)
            raise


def _ray_map(fn, tasks, workers, address, init, init_args):
    from common.cli import first_line

    if not tasks:
        return
    ray, started_here = start_ray(workers, address)
    refs: list = []
    try:
        shared = ray.put((uuid.uuid4().hex, fn, init, init_args))
        remote = ray.remote(num_cpus=1)(_ray_task)
        refs = [remote.remote(shared, t) for t in tasks]

        def take(ref):
            refs.remove(ref)
            try:
                return ray.get(ref)
            except ray.exceptions.RayTaskError as e:
                cause = getattr(e, "cause", None)
                if isinstance(cause, Exception) and not isinstance(cause, ray.exceptions.RayError):
                    raise cause from None
                what = f"{type(cause).__name__}: {first_line(cause)}" if cause is not None else first_line(e)
                raise ParallelError(f"a Ray task failed: {what}") from None
            except ray.exceptions.RayError as e:  # a worker or node died, the cluster went away, ...
                raise ParallelError(f"Ray failed with {len(refs) + 1} tasks left: "
                                    f"{type(e).__name__}: {first_line(e)}") from None

        try:
            while refs:
                ready, _ = ray.wait(refs, num_returns=1, timeout=1.0)
                for ref in ready:
                    yield take(ref)
        except KeyboardInterrupt:
            with contextlib.suppress(Exception):
                ready, _ = ray.wait(refs, num_returns=len(refs), timeout=0)
                for ref in ready:
                    yield take(ref)
            raise
    finally:
        stop_ray(ray, refs, started_here)
