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
episode starts, as it does when a table placement finds no free spot (the world refuses it
before anything moves; the shard's meta entry counts these as `table_full`).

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

This module holds the config, the command line and the run; one shard (the worker's task) is
`perception.shards`, the process pool and Ray `perception.backends`, meta.json's content,
--out and resuming `perception.resume`.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import os
import signal
import sys
import time
from dataclasses import dataclass

import numpy as np

from common.cli import Parser, exit_code, exit_with
from common.exit_codes import FAILED, INTERRUPTED, OK
from perception import dataset as ds
from perception.backends import import_ray, in_main_thread, raise_interrupt, run_pool, run_ray
from perception.resume import IDENTITY_DEFAULTS, base_meta, prepare_out, resumable_entries, summarise
from perception.shards import CollectError, ShardTask, collect_shard
from perception.world import LONG, MAX_OBJECTS, WorldConfig, sample_layout

# The options that fix a dataset's content; `--resume` must agree with the stored ones.
IDENTITY = ("objects", "samples", "seed", "fidelity", "episode_length", "shard_size", "table_share", "stacked_share")
MAX_SHARD_SIZE = 100_000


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


# --- the run -------------------------------------------------------------------------------------
def _plan(config: CollectConfig) -> list[ShardTask]:
    tasks = []
    for n, samples in config.counts().items():
        for i in range(math.ceil(samples / config.shard_size)):
            size = min(config.shard_size, samples - i * config.shard_size)
            tasks.append(ShardTask(config.out, n, i, size, config.seed, config.fidelity, config.episode_length,
                                   config.table_share, config.stacked_share))
    return tasks


def collect(config: CollectConfig) -> dict:
    """Run (or resume) a collection; -> the final meta. Raises CollectError on failure."""
    _validate(config)
    stored = prepare_out(config)
    tasks = _plan(config)
    meta = base_meta(config, tasks)
    finished = {}
    if stored is not None:
        finished = resumable_entries(config, stored, tasks)
        meta["runs"] = list(stored.get("runs", []))
    entries = {t.file: finished.get(t.file) or {"file": t.file, "objects": t.objects, "index": t.index,
                                                "samples": t.samples, "done": False} for t in tasks}
    lift = WorldConfig(fidelity=config.fidelity).lift_height

    def save(complete: bool, run: dict) -> None:
        meta["shards"] = [entries[t.file] for t in tasks]
        meta["complete"] = complete
        meta["stats"] = summarise([e for e in meta["shards"] if e.get("done")], lift)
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

    old_term = signal.signal(signal.SIGTERM, raise_interrupt) if in_main_thread() else None
    try:
        if config.backend == "ray":
            if pending:
                run_ray(pending, config, on_progress, on_done, show_progress=bar is not None, run=run)
        elif config.workers == 1 or len(pending) <= 1:
            for t in pending:
                try:
                    entry = collect_shard(t, progress=on_progress)
                except (OSError, RuntimeError, ValueError) as e:
                    raise CollectError(f"collecting {t.file} failed: {type(e).__name__}: {e}", FAILED) from None
                on_done(entry)
        else:
            run_pool(pending, config.workers, on_progress, on_done)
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
                   help="process: a pool of --workers processes here; ray: one Ray task per shard (pip install -e '.[ray]')")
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
        import_ray()  # one line and BAD_INPUT before anything is written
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
