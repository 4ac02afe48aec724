"""What a faster simulation costs in physics: speed against outcomes for settings of the fast mode.

    python -m benchmarks.physics_settings [--objects 2 3 4] [--samples 2000] [--pairs 200]
        [--settings default step240 iter100 ...] [--seed 0] [--workers 2]
        [--name physics_settings] [--out benchmarks/results]

The fast mode's speed is the simulation's: `stepSimulation` is about three quarters of a
collection's CPU time (docs/results/collection.md). This benchmark measures what each engine
setting that makes a step cheaper, or makes fewer of them, does to the outcomes the data is
about, against the default (`perception.world.WorldConfig()`) and against finer settings
than the default (half the time step, twice the solver iterations), which say whether the
default's outcomes are converged. Every duration of the world (the grasp's closing, the settles'
checks, the fingers' motor gain) is in seconds, so another time step changes the integration
alone; at 1/60 s the fingers' gain reaches pybullet's limit of the whole error in one step.

For every setting (SETTINGS) and object count:
- random play: `--samples` kept samples of the paper's action set, in blocks of 1000 (the
  production shard size), each block from its own generator `SeedSequence([seed, n, block])`,
  the same for every setting (the same first scene; the episodes part once an outcome does):
  kept samples per CPU-second of the worker (world building included), simulation steps per
  interaction, and the outcome statistics (grasp success, ride-along at the lift, another
  block moved more than 1 cm at the pick-up without riding, the held block on its target,
  another block (a rider included) moved more than 2 cm by the release, a tower of 3 or more in the post-state,
  dropped interactions), each with a bootstrap standard error over episodes and its z against
  the default;
- paired outcomes: `--pairs` (pre-state, action) pairs taken evenly from the default's play
  are placed (`TabletopWorld.place`), settled and executed in a fresh world of the setting;
  a pair agrees with the default's own replay when the grasp outcome, the set of blocks moved
  more than 2 cm and the `perception.predicates.on` relation of the post-state are the same.
  The noise floor: the default replayed with 0.1 mm of Gaussian noise on every block's x and y.

Speeds are CPU time per worker with `--workers` processes sharing the machine, every setting
interleaved in one pool; the machine line gives the load. Task results are cached under
OUT/raw/NAME/, so an interrupted run resumes. Writes OUT/NAME.json and OUT/NAME.md.
Bad input: one line, exit 2.
"""

from __future__ import annotations

import argparse
import dataclasses
import hashlib
import json
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from benchmarks.common import add_allow_dirty, check_out, machine_text, result_meta, write_results
from common.cli import Parser, exit_code

PROG = "benchmarks.physics_settings"
BLOCK = 1000  # samples per play task: the production shard size
EPISODE = 8  # actions per episode, as perception.collect
NOISE_FLOOR_M = 1e-4  # the paired noise floor: the default replayed with this xy noise
MOVED_PICKUP_M, MOVED_RELEASE_M, MOVED_PAIR_M = 0.01, 0.02, 0.02
BOOTSTRAP = 400

# name -> (what it is, WorldConfig overrides, pybullet engine parameters set after the world is built).
# The world's durations are in seconds (perception.world.WorldConfig.time_step); the settle's limit
# counts steps, so another step keeps it in seconds here.
SETTINGS = {
    "default": ("WorldConfig(): a 1/120 s step, 50 solver iterations, cone friction, multibody blocks", {}, {}),
    "step240": ("finer: a 1/240 s time step", {"time_step": 1 / 240, "max_settle_steps": 480}, {}),
    "iter100": ("finer: 100 solver iterations", {"solver_iterations": 100}, {}),
    "iter30": ("30 solver iterations", {"solver_iterations": 30}, {}),
    "step90": ("a 1/90 s time step", {"time_step": 1 / 90, "max_settle_steps": 180}, {}),
    "step60": ("a 1/60 s time step", {"time_step": 1 / 60, "max_settle_steps": 120}, {}),
    "pyramid": ("pyramid friction (enableConeFriction=0)", {}, {"enableConeFriction": 0}),
    "residual": ("the solver stops at a residual of 1e-4", {}, {"solverResidualThreshold": 1e-4}),
    "rigid": ("blocks and table as rigid bodies (rigid_blocks=True)", {"rigid_blocks": True}, {}),
    "step90-pyramid": ("a 1/90 s time step and pyramid friction", {"time_step": 1 / 90, "max_settle_steps": 180},
                       {"enableConeFriction": 0}),
    "step90-pyramid-iter30": ("a 1/90 s time step, pyramid friction and 30 solver iterations",
                              {"time_step": 1 / 90, "max_settle_steps": 180, "solver_iterations": 30},
                              {"enableConeFriction": 0}),
}
STATISTICS = ("grasp_success", "ride_along", "moved_at_pickup", "on_target", "moved_by_release", "tower_3_plus")


@dataclass
class Config:
    objects: list = field(default_factory=lambda: [2, 3, 4])  # object counts
    samples: int = 2000  # kept samples per setting and count (blocks of 1000)
    pairs: int = 200  # paired replays per setting and count
    settings: list = field(default_factory=lambda: list(SETTINGS))  # names in SETTINGS; default always runs
    seed: int = 0
    workers: int = 2
    name: str = "physics_settings"  # OUT/NAME.json/.md and OUT/raw/NAME/
    out: str = "benchmarks/results"

    @classmethod
    def parser(cls) -> argparse.ArgumentParser:
        p = Parser(prog=PROG, description=__doc__.split("\n")[0])
        for f in dataclasses.fields(cls):
            default = f.default_factory() if f.default_factory is not dataclasses.MISSING else f.default
            if isinstance(default, list):
                kind = int if f.name == "objects" else str
                p.add_argument(f"--{f.name}", type=kind, nargs="+", default=default,
                               choices=list(SETTINGS) if f.name == "settings" else None)
            else:
                p.add_argument(f"--{f.name}", type=type(default), default=default)
        add_allow_dirty(p)
        return p


def parse(argv=None) -> Config:
    p = Config.parser()
    a = vars(p.parse_args(argv))
    allow_dirty = a.pop("allow_dirty")
    cfg = Config(**a)
    if cfg.samples < 1 or cfg.pairs < 1 or cfg.workers < 1:
        p.error("--samples, --pairs and --workers must be at least 1")
    if any(not 2 <= n <= 6 for n in cfg.objects):
        p.error(f"--objects must be in 2..6 (the action takes two blocks), got {cfg.objects}")
    if cfg.seed < 0:
        p.error(f"--seed must be >= 0, got {cfg.seed}")
    cfg.settings = ["default"] + [s for s in dict.fromkeys(cfg.settings) if s != "default"]
    cfg.objects = sorted(set(cfg.objects))
    check_out(PROG, cfg.out, allow_dirty)
    return cfg


# --- the simulator side (worker processes) ------------------------------------------------------
def make_world(setting: str):
    import pybullet as pb

    from perception.world import TabletopWorld, WorldConfig

    _, overrides, engine = SETTINGS[setting]
    world = TabletopWorld(WorldConfig(**overrides))
    if engine:
        pb.setPhysicsEngineParameter(**engine, physicsClientId=world.client)
    return world


def play(task) -> dict:
    """(setting, n, block, samples, seed) -> the block's kept samples, CPU seconds and steps."""
    from perception.shards import random_play

    setting, n, block, samples, seed = task
    cpu0 = time.thread_time()
    world = make_world(setting)
    rng = np.random.default_rng(np.random.SeedSequence([seed, n, block]))
    cols = {k: [] for k in ("pre", "post", "action", "effect", "grasp_ok", "episode")}
    interactions = dropped = steps = 0
    try:
        for episode, _, action, r in random_play(world, n, rng, EPISODE):
            interactions += 1
            steps += r.sim_steps
            if not r.valid:
                dropped += 1
                continue
            for key, value in (("pre", r.pre), ("post", r.post), ("action", action.as_array()),
                               ("effect", r.effect), ("grasp_ok", r.grasp_ok), ("episode", episode)):
                cols[key].append(value)
            if len(cols["pre"]) == samples:
                break
    finally:
        world.close()
    out = {k: np.asarray(v) for k, v in cols.items()}
    out.update(cpu_seconds=time.thread_time() - cpu0, interactions=interactions, dropped=dropped, steps=steps)
    return out


def replay(task) -> np.ndarray:
    """(setting, noise_m, pre (P, n, 9), action (P, 4), seed) -> (P, 2 + n + n*n) outcome rows:
    valid, grasp_ok, moved (n), on (n*n)."""
    from perception.predicates import on
    from perception.world import Action

    setting, noise_m, pre, action, seed = task
    rng = np.random.default_rng(seed)
    world = make_world(setting)
    rows = []
    try:
        for features, a in zip(pre, action):
            positions = features[:, 2:5].astype(np.float64).copy()
            positions[:, :2] += rng.normal(0.0, noise_m, size=(len(features), 2)) if noise_m else 0.0
            world.place(features[:, 1].round().astype(int), positions, features[:, 5:9].astype(np.float64))
            world.settle()
            r = world.execute(Action(*(int(v) for v in a)))
            moved = np.linalg.norm(r.post[:, 2:5] - r.pre[:, 2:5], axis=1) > MOVED_PAIR_M
            rows.append(np.concatenate([[r.valid, r.grasp_ok], moved, on(r.post).ravel()]).astype(np.int8))
    finally:
        world.close()
    return np.stack(rows)


# --- statistics --------------------------------------------------------------------------------
def sample_statistics(p: dict, lift_height: float) -> dict:
    """Per-sample 0/1 columns of the STATISTICS (NaN where a statistic does not apply)."""
    from perception.predicates import on, stack_heights

    S, n = p["effect"].shape[:2]
    grasp = p["action"][:, 0]
    target = p["action"][:, 2]
    others = np.ones((S, n), bool)
    others[np.arange(S), grasp] = False
    lift, release = p["effect"][:, :, :3], p["effect"][:, :, 3:]
    rode = (lift[:, :, 2] > 0.5 * lift_height) & others
    moved_pickup = (np.linalg.norm(lift, axis=2) > MOVED_PICKUP_M) & others & ~rode
    moved_release = (np.linalg.norm(release, axis=2) > MOVED_RELEASE_M) & others
    on_target = np.array([on(post)[g, t] for post, g, t in zip(p["post"], grasp, target)], float)
    on_target[~p["grasp_ok"].astype(bool)] = np.nan
    tall = np.array([max(stack_heights(post), default=0) >= 3 for post in p["post"]], float)
    return {"grasp_success": p["grasp_ok"].astype(float), "ride_along": rode.any(1).astype(float),
            "moved_at_pickup": moved_pickup.any(1).astype(float), "on_target": on_target,
            "moved_by_release": moved_release.any(1).astype(float), "tower_3_plus": tall}


def bootstrap_mean(values: np.ndarray, episodes: np.ndarray, rng: np.random.Generator) -> tuple[float, float]:
    """(mean, standard error) of `values` (NaN: left out), resampling whole episodes."""
    keep = ~np.isnan(values)
    values, episodes = values[keep], episodes[keep]
    ids, inverse = np.unique(episodes, return_inverse=True)
    sums = np.bincount(inverse, weights=values, minlength=len(ids))
    counts = np.bincount(inverse, minlength=len(ids))
    draws = rng.integers(0, len(ids), size=(BOOTSTRAP, len(ids)))
    means = sums[draws].sum(1) / np.maximum(counts[draws].sum(1), 1)
    return float(values.mean()), float(means.std(ddof=1))


def paper_mix(rates: dict) -> float | None:
    """Kept samples per CPU-second of the paper's 120K / 180K / 240K samples at 2 / 3 / 4 objects."""
    mix = {2: 120_000, 3: 180_000, 4: 240_000}
    if not all(n in rates for n in mix):
        return None
    return sum(mix.values()) / sum(k / rates[n] for n, k in mix.items())


# --- the run -----------------------------------------------------------------------------------
def _cache(cfg: Config, kind: str, *key) -> Path:
    digest = hashlib.sha256(json.dumps([kind, cfg.seed, *key]).encode()).hexdigest()[:12]
    return Path(cfg.out) / "raw" / cfg.name / f"{kind}_{digest}.npz"


def _run_cached(cfg: Config, pool, jobs: list) -> list:
    """jobs: [(cache path, fn, task)] -> their results, computed where not cached (then cached)."""
    from common.cli import atomic_file

    results, pending = [None] * len(jobs), {}
    for i, (path, fn, task) in enumerate(jobs):
        if path.is_file():
            with np.load(path) as z:
                results[i] = {k: z[k] for k in z.files}
        else:
            pending[pool.submit(fn, task)] = (i, path)
    for future in as_completed(pending):  # each one cached as it comes: an interrupted run keeps it
        i, path = pending[future]
        value = future.result()
        value = value if isinstance(value, dict) else {"rows": value}
        path.parent.mkdir(parents=True, exist_ok=True)
        with atomic_file(path, "wb") as f:
            np.savez(f, **value)
        results[i] = {k: np.asarray(v) for k, v in value.items()}
    return results


def run(cfg: Config, argv=None) -> dict:
    from perception.world import WorldConfig

    t0 = time.perf_counter()
    blocks = [(b, min(BLOCK, cfg.samples - b * BLOCK)) for b in range((cfg.samples + BLOCK - 1) // BLOCK)]
    with ProcessPoolExecutor(cfg.workers) as pool:
        # slowest settings first, so that the pool's two queues end together
        order = sorted(cfg.settings, key=lambda s: s not in ("step240", "iter100"))
        jobs = [(_cache(cfg, "play", s, n, b, k), play, (s, n, b, k, cfg.seed))
                for s in order for n in cfg.objects for b, k in blocks]
        plays = {}
        for (_, _, (s, n, b, _, _)), result in zip(jobs, _run_cached(cfg, pool, jobs)):
            plays.setdefault((s, n), []).append(result)
        # the pairs: evenly spaced samples of the default's play, the same for every setting
        pairs = {}
        for n in cfg.objects:
            p = plays[("default", n)]
            pre, action = np.concatenate([b["pre"] for b in p]), np.concatenate([b["action"] for b in p])
            pick = np.linspace(0, len(pre) - 1, min(cfg.pairs, len(pre))).round().astype(int)
            pairs[n] = (pre[pick], action[pick])
        variants = [(s, 0.0) for s in cfg.settings] + [("default", NOISE_FLOOR_M)]
        chunk = 50
        rjobs = [(_cache(cfg, "replay", s, noise, n, lo, cfg.samples, cfg.pairs), replay,
                  (s, noise, pairs[n][0][lo:lo + chunk], pairs[n][1][lo:lo + chunk], cfg.seed * 1000 + lo))
                 for s, noise in variants for n in cfg.objects for lo in range(0, len(pairs[n][0]), chunk)]
        replays = {}
        for (_, _, (s, noise, pre, _, _)), result in zip(rjobs, _run_cached(cfg, pool, rjobs)):
            replays.setdefault((s, noise, pre.shape[1]), []).append(result["rows"])

    lift_height = WorldConfig().lift_height
    rng = np.random.default_rng(cfg.seed)
    rows = []
    for s in cfg.settings:
        for n in cfg.objects:
            p = plays[(s, n)]
            merged = {k: np.concatenate([b[k] for b in p]) for k in ("pre", "post", "action", "effect", "grasp_ok")}
            # episode ids unique across blocks
            merged["episode"] = np.concatenate([b["episode"] + 1_000_000 * i for i, b in enumerate(p)])
            columns = sample_statistics(merged, lift_height)
            stats = {k: bootstrap_mean(v, merged["episode"], rng) for k, v in columns.items()}
            interactions = sum(int(b["interactions"]) for b in p)
            row = {"setting": s, "objects": n, "samples": int(len(merged["pre"])),
                   "kept_per_cpu_s": float(len(merged["pre"]) / sum(float(b["cpu_seconds"]) for b in p)),
                   "steps_per_interaction": sum(int(b["steps"]) for b in p) / interactions,
                   "dropped_per_interaction": sum(int(b["dropped"]) for b in p) / interactions,
                   **{k: m for k, (m, _) in stats.items()}, **{f"{k}_se": se for k, (_, se) in stats.items()}}
            ref = np.concatenate(replays[("default", 0.0, n)])
            mine = np.concatenate(replays[(s, 0.0, n)])
            row["paired_agreement"] = float(np.mean(np.all(ref[:, 1:] == mine[:, 1:], axis=1)))
            row["paired_grasp_agreement"] = float(np.mean(ref[:, 1] == mine[:, 1]))
            rows.append(row)
    default = {r["objects"]: r for r in rows if r["setting"] == "default"}
    for r in rows:
        d = default[r["objects"]]
        r["speedup"] = r["kept_per_cpu_s"] / d["kept_per_cpu_s"]
        for k in STATISTICS:
            se = np.hypot(r[f"{k}_se"], d[f"{k}_se"])
            r[f"{k}_z"] = float((r[k] - d[k]) / se) if r["setting"] != "default" and se > 0 else 0.0
    floor = {}
    for n in cfg.objects:
        ref = np.concatenate(replays[("default", 0.0, n)])
        noisy = np.concatenate(replays[("default", NOISE_FLOOR_M, n)])
        floor[str(n)] = float(np.mean(np.all(ref[:, 1:] == noisy[:, 1:], axis=1)))
    per_setting = {}
    for s in cfg.settings:
        mine = [r for r in rows if r["setting"] == s]
        rates = {r["objects"]: r["kept_per_cpu_s"] for r in mine}
        mix = paper_mix(rates)
        per_setting[s] = {"description": SETTINGS[s][0], "world_overrides": SETTINGS[s][1], "engine": SETTINGS[s][2],
                          "paper_mix_kept_per_cpu_s": mix,
                          "max_abs_z": max(abs(r[f"{k}_z"]) for r in mine for k in STATISTICS),
                          "paired_agreement": float(np.mean([r["paired_agreement"] for r in mine]))}
    base_mix = per_setting["default"]["paper_mix_kept_per_cpu_s"]
    for s, v in per_setting.items():
        v["paper_mix_speedup"] = v["paper_mix_kept_per_cpu_s"] / base_mix if base_mix and v["paper_mix_kept_per_cpu_s"] else None
    return {"benchmark": "physics_settings", "meta": result_meta(PROG, argv, seconds=time.perf_counter() - t0),
            "config": dataclasses.asdict(cfg), "world_config": dataclasses.asdict(WorldConfig()),
            "noise_floor_m": NOISE_FLOOR_M, "paired_noise_floor": floor, "settings": per_setting, "rows": rows}


# --- the report --------------------------------------------------------------------------------
def _pct(v: float) -> str:
    return f"{100 * v:.1f}%"


def markdown(r: dict) -> str:
    cfg, meta = r["config"], r["meta"]
    counts = cfg["objects"]
    lines = [
        "# Physics settings: speed against outcomes (fast mode)", "",
        f"Command: `{meta['command']}`; {machine_text(meta['machine'])}; code {meta['git_head']}; "
        f"{meta['seconds'] / 60:.1f} min. {cfg['samples']} kept samples of random play per setting and object "
        f"count ({counts}), {cfg['pairs']} paired replays; every setting interleaved in one pool of "
        f"{cfg['workers']} workers, so the speeds (CPU time per worker) compare under the same load.", "",
        "## Per setting", "",
        "Speed-up: of the paper's 2 / 3 / 4-object mix where all three counts ran, else of the mean of the counts. "
        "Largest |z|: the largest difference of an outcome statistic from the default's, in standard errors "
        "(bootstrapped over episodes), over the statistics and the counts. Paired agreement: the same grasp "
        f"outcome, moved blocks and `on` relation as the default on the same (pre-state, action); the default "
        f"itself with {r['noise_floor_m'] * 1000:g} mm of xy noise agrees in "
        + " / ".join(_pct(r["paired_noise_floor"][str(n)]) for n in counts) + f" ({' / '.join(map(str, counts))} objects).",
        "",
        "| setting | kept samples per CPU-second (mix) | speed-up | simulation steps per interaction | largest abs z | paired agreement |",
        "|---|---|---|---|---|---|",
    ]
    rows = r["rows"]
    for s, v in r["settings"].items():
        mine = [x for x in rows if x["setting"] == s]
        speed = v["paper_mix_speedup"] if v["paper_mix_speedup"] is not None else float(np.mean([x["speedup"] for x in mine]))
        mix = f"{v['paper_mix_kept_per_cpu_s']:.1f}" if v["paper_mix_kept_per_cpu_s"] else "-"
        steps = " / ".join(f"{x['steps_per_interaction']:.0f}" for x in mine)
        lines.append(f"| {s}: {v['description']} | {mix} | {speed:.2f}x | {steps} | {v['max_abs_z']:.1f} | "
                     f"{_pct(v['paired_agreement'])} |")
    lines += ["", "## Outcome statistics", "",
              "Each cell: the share, and (z against the default). On target: of the grasped.", "",
              "| setting | objects | kept/CPU-s | " + " | ".join(k.replace("_", " ") for k in STATISTICS)
              + " | dropped | paired agreement |",
              "|---|---|---|" + "---|" * len(STATISTICS) + "---|---|"]
    for x in rows:
        cells = [f"{_pct(x[k])} ({x[f'{k}_z']:+.1f})" for k in STATISTICS]
        lines.append(f"| {x['setting']} | {x['objects']} | {x['kept_per_cpu_s']:.1f} | " + " | ".join(cells)
                     + f" | {_pct(x['dropped_per_interaction'])} | {_pct(x['paired_agreement'])} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes): 0 done, 2 bad input (one line on stderr), 130 Ctrl-C."""
    return exit_code(PROG, _main, argv)


def _main(argv) -> int:
    cfg = parse(argv)
    result = run(cfg, argv)
    md = markdown(result)
    write_results(PROG, cfg.out, cfg.name, result, md)
    print(md)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
