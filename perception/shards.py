"""One shard of a collection: the unit of work that `perception.collect` hands to a backend.

A shard is an independent task (`ShardTask`): `collect_shard` builds a fresh `TabletopWorld`,
draws from its own generator `default_rng(SeedSequence([seed, n, shard_index]))`, runs
episodes of up to K random actions after `world.reset(n, rng)` and writes the kept
transitions atomically as one shard file (`perception.dataset.write_shard`), so its bytes
depend only on the task, never on the process or Ray node that ran it. `CollectError` is the
one-line error that ends a collection, raised by every part of it.
"""

from __future__ import annotations

import os
import time
from collections import Counter
from dataclasses import dataclass

import numpy as np

from common.exit_codes import BAD_INPUT
from perception import dataset as ds
from perception.world import FEATURES, Action, TableFullError, TabletopWorld, WorldConfig

PROGRESS_EVERY = 20  # samples between a worker's progress messages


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


def random_play(world: TabletopWorld, n: int, rng: np.random.Generator, episode_length: int,
                table_share: float = 0.0, stacked_share: float = 0.0):
    """Episodes of random actions in `world`, without end: each from `world.reset(n, rng)` (in
    random piles with probability `stacked_share`), then up to `episode_length` actions
    (`Action.random(n, rng, table_share)`); -> yields (episode, step, action, result) for every
    action, result None for a table placement refused on a full table. An episode ends after
    such a refusal or an invalid result. Stop by leaving the loop."""
    episode = 0
    while True:
        for attempt in range(100):  # a random layout may (rarely) not fit: draw again
            try:
                # No generator call for the start kind when every episode starts flat, so that
                # datasets of the paper's action set keep their bytes.
                stacked = stacked_share > 0.0 and rng.random() < stacked_share
                world.reset(n, rng, stacked=stacked)
                break
            except ValueError:
                if attempt == 99:
                    raise
        for step in range(episode_length):
            action = Action.random(n, rng, table_share)
            try:
                result = world.execute(action)
            except TableFullError:
                yield episode, step, action, None
                break
            yield episode, step, action, result
            if not result.valid:
                break
        episode += 1


def collect_shard(task: ShardTask, progress=None) -> dict:
    """Run one shard in a fresh world, write it atomically; -> its meta.json entry."""
    start, cpu_start = time.perf_counter(), time.thread_time()
    rng = np.random.default_rng(np.random.SeedSequence([task.seed, task.objects, task.index]))
    config = WorldConfig(fidelity=task.fidelity)
    world = TabletopWorld(config)
    build_seconds, build_cpu = time.perf_counter() - start, time.thread_time() - cpu_start
    n, K = task.objects, task.episode_length
    cols = {k: [] for k in ("obj_pre", "obj_post", "action", "effect", "carry", "grasp_ok", "episode", "step")}
    interactions = dropped = table_full = kept = reported = sim_steps = 0
    max_dropped = 10 * task.samples + 1000
    try:
        for local_episode, step, action, result in random_play(world, n, rng, K, task.table_share, task.stacked_share):
            if result is None:  # refused before anything moved (a crowded table with 6+ blocks): no
                table_full += 1  # interaction; the episode restarts, as on a drop
                continue
            interactions += 1
            sim_steps += result.sim_steps
            if not result.valid:
                dropped += 1
                if dropped > max_dropped:
                    raise RuntimeError(f"{dropped} invalid interactions for {kept} kept samples")
                continue
            cols["obj_pre"].append(result.pre)
            cols["obj_post"].append(result.post)
            cols["action"].append(action.as_array())
            cols["effect"].append(result.effect)
            cols["carry"].append(result.carry)
            cols["grasp_ok"].append(result.grasp_ok)
            cols["episode"].append(ds.episode_id(n, task.index, local_episode))
            cols["step"].append(step)
            kept += 1
            if progress is not None and kept - reported >= PROGRESS_EVERY:
                progress(kept - reported)
                reported = kept
            if kept == task.samples:
                break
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
        "sim_steps": int(sim_steps), "table_full": int(table_full), "stats": shard_stats(arrays, config.lift_height),
    }
