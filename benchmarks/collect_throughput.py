"""Throughput of data collection (perception.collect) on this machine.

    python -m benchmarks.collect_throughput [--quick] [--repeats R] [--shard-size M] [--ray]

Runs the real collection (`perception.collect.collect`: a fresh world per shard, shards
written to a temporary folder) in the fast mode with 1 and 2 workers for 2, 3 and 4
objects, on production shards (`CollectConfig().shard_size` samples, so that world
building weighs what it weighs in a real collection; --quick: 100-sample shards), and the
full mode with 1 worker (small shards: it is about ten times slower). Each configuration is
repeated and the median is reported. With --ray the 2-worker fast runs are repeated on
`--backend ray` (a local Ray with 2 CPUs, started and stopped by each collection, as
`perception.collect --backend ray` does it), against the process pool. The paper's mix
(120K : 180K : 240K samples with 2 : 3 : 4 objects) is derived from the per-count rates:
total samples / the time each count's share takes at its own rate.

Two kinds of figures, kept apart:
- CPU time (what a core gives the collection, start-up aside): kept samples and
  interactions per CPU-second of the workers inside their shards, world building included
  (steady: left out), world building's CPU time, simulation steps per interaction. Less
  load-dependent than wall time but not free of it: on cores shared with other jobs a
  CPU-second does less (caches, memory bandwidth; seen here: tens of percent between a quiet
  and a loaded machine), so compare CPU-time figures measured under similar load;
- wall time (load-dependent: other jobs on the same cores slow them down): accepted
  samples/s (kept samples / wall time of the whole run: worker start-up, world building,
  collection, writing shards and meta.json), interactions/s per worker, the 2-worker scaling,
  and the CPU share (the workers' CPU time / their wall time inside shards: below 100%, the
  cores were shared).
The outcome statistics of the same runs (grasp success, ride-along, dropped interactions,
tallest tower) are reported with them, so that a speed-up that changes the physics shows.

The authors' figures (AUTHORS) are an external measurement, not made by this script: 0.43
interactions/s per process and 0.30 kept samples/s with 4 objects, about 3,425 simulation
steps and 2.3 s per interaction, measured on a 2-core Xeon with the authors' environment at
tag v1.0-reldeepsym (12 random actions).

Writes benchmarks/results/collect_throughput.json and collect_throughput.md.
"""

from __future__ import annotations

import dataclasses
import os
import statistics
import sys
import tempfile
import time

from benchmarks.common import add_allow_dirty, check_out, git_head, machine, write_results
from common.cli import Parser, exit_code, exit_with
from perception.collect import CollectConfig, collect
from perception.shards import CollectError
from perception.world import WorldConfig

PROG = "benchmarks.collect_throughput"

RESULTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results")
PAPER_COUNTS = {2: 120_000, 3: 180_000, 4: 240_000}
PAPER_TOTAL = sum(PAPER_COUNTS.values())
# An external measurement (not made by this script nor on this machine): the authors'
# environment at tag v1.0-reldeepsym, 12 random actions, on a 2-core Xeon; one process.
AUTHORS = {
    "interactions_per_s_per_process": 0.43, "kept_samples_per_s": 0.30, "objects": 4,
    "sim_steps_per_interaction": 3425, "seconds_per_interaction": 2.3, "core_hours_540k": 500,
    "source": "external measurement: the authors' environment at tag v1.0-reldeepsym (12 random actions), "
              "4 objects, one process, on a 2-core Xeon; not measured by this benchmark",
}
AUTHORS_TEXT = ("0.43 interactions/s per process and 0.30 kept samples/s with 4 objects, about 3,425 simulation "
                "steps and 2.3 s per interaction, measured on a 2-core Xeon with the authors' environment at tag "
                "v1.0-reldeepsym (12 random actions)")
PRODUCTION_SHARD = CollectConfig().shard_size
QUICK_SHARD = 100
TARGETS = {"cpu_kept_samples_per_s": 150, "scaling_2w": 1.8, "speedup_vs_authors": 300, "ray_vs_process": 0.9}


def one_run(objects, samples, workers, fidelity, shard_size, seed, backend: str = "process") -> dict:
    with tempfile.TemporaryDirectory(prefix="collect-bench-") as tmp:
        cfg = CollectConfig(objects=tuple(objects), samples=samples, workers=workers, seed=seed,
                            out=os.path.join(tmp, "data"), fidelity=fidelity, shard_size=shard_size,
                            progress=False, backend=backend)
        t0 = time.perf_counter()
        try:
            meta = collect(cfg)
        except CollectError as e:  # a worker that died: one line naming the run, not a traceback
            # (its "continue with --resume" is for a user's --out: this run's folder is temporary)
            raise exit_with(PROG, e.code, f"{fidelity} mode, {list(objects)} objects, {workers} workers, "
                                          f"{backend}: {str(e).split(';')[0]}") from None
        wall = time.perf_counter() - t0
    shards = meta["shards"]
    inter = sum(s["stats"]["interactions"] for s in shards)
    kept = sum(s["samples"] for s in shards)
    busy = sum(s["seconds"] for s in shards)
    build = sum(s["build_seconds"] for s in shards)
    cpu = sum(s["cpu_seconds"] for s in shards)
    build_cpu = sum(s["build_cpu_seconds"] for s in shards)
    steps = sum(s.get("sim_steps", 0) for s in shards)
    total = meta["stats"]["total"]
    tallest = {k: v / kept for k, v in total["tallest_stack"].items()}
    return {
        # CPU time
        "cpu_s": cpu, "cpu_samples_per_s": kept / cpu, "cpu_interactions_per_s": inter / cpu,
        "steady_cpu_samples_per_s": kept / (cpu - build_cpu), "steady_cpu_interactions_per_s": inter / (cpu - build_cpu),
        "world_build_cpu_s": build_cpu / len(shards), "sim_steps_per_interaction": steps / inter,
        # wall time (load-dependent)
        "wall_s": wall, "samples_per_s": kept / wall, "interactions_per_s_per_worker": inter / wall / workers,
        "steady_samples_per_s_per_worker": kept / (busy - build), "world_build_s": build / len(shards),
        "cpu_share": cpu / busy,
        # what was collected
        "samples": kept, "interactions": inter, "shards": len(shards), "dropped": total["dropped"],
        "dropped_fraction": total["dropped_fraction"], "grasp_success_rate": total["grasp_success_rate"],
        "ride_along_fraction": total["ride_along_fraction"],
        **{f"tallest_{k}": v for k, v in tallest.items()},
    }


def median_of(runs: list[dict]) -> dict:
    keys = sorted({k for r in runs for k, v in r.items() if isinstance(v, (int, float))})
    out = {k: statistics.median(r.get(k, 0.0) for r in runs) for k in keys}
    out["repeats"] = len(runs)
    out["cpu_samples_per_s_all"] = [round(r["cpu_samples_per_s"], 2) for r in runs]
    out["samples_per_s_all"] = [round(r["samples_per_s"], 2) for r in runs]
    return out


def paper_mix(rates: dict) -> float:
    """Samples/s over the paper's 540K from per-count rates {n: samples/s}: 540K / the summed
    time each count's samples take at its rate."""
    return PAPER_TOTAL / sum(c / rates[n] for n, c in PAPER_COUNTS.items())


def write(result: dict, out: str) -> str:
    md = markdown(result)
    write_results(PROG, out, "collect_throughput", result, md, sort_keys=True)
    return md


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes): 0 done, 2 bad input (one line on stderr), 130 Ctrl-C."""
    return exit_code(PROG, _main, argv)


def _main(argv) -> int:
    p = Parser(prog=PROG, description=__doc__.split("\n\n")[0])
    p.add_argument("--quick", action="store_true",
                   help=f"{QUICK_SHARD}-sample shards, one repeat (a few minutes; world building then weighs more)")
    p.add_argument("--repeats", type=int, default=None, help="repeats per configuration (default 3, quick 1)")
    p.add_argument("--shard-size", type=int, default=None,
                   help=f"samples per shard in the fast-mode runs (default {PRODUCTION_SHARD}, the production size; "
                        f"quick {QUICK_SHARD})")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--ray", action="store_true", help="also the 2-worker fast runs on --backend ray (needs ray)")
    p.add_argument("--ray-shards", type=int, default=1, metavar="S",
                   help="shards per worker in the Ray comparison; above 1, the process pool is run again at that "
                        "size beside it (a longer collection, over which Ray's start-up weighs what it weighs)")
    p.add_argument("--out", default=RESULTS, help="results folder")
    add_allow_dirty(p)
    args = p.parse_args(argv)
    if args.repeats is not None and args.repeats < 1:
        p.error(f"--repeats must be at least 1, got {args.repeats}")
    if args.shard_size is not None and args.shard_size < 1:
        p.error(f"--shard-size must be at least 1, got {args.shard_size}")
    if args.seed < 0:
        p.error(f"--seed must be >= 0, got {args.seed}")
    if args.ray_shards < 1:
        p.error(f"--ray-shards must be at least 1, got {args.ray_shards}")
    check_out(PROG, args.out, args.allow_dirty)
    if args.ray:  # no ray installed: one line and its exit code now, not after the process runs
        from common import parallel

        try:
            parallel.import_ray()
        except parallel.ParallelError as e:
            print(f"error: {e}", file=sys.stderr)
            return e.code
    repeats = args.repeats or (1 if args.quick else 3)
    shard = args.shard_size or (QUICK_SHARD if args.quick else PRODUCTION_SHARD)
    per_worker_shards = 1
    full_samples = 10 if args.quick else 20
    env = machine()
    print(f"machine: {env['nproc']} cores, {env['cpu_model']}, load {env['loadavg_1_5_15']}", file=sys.stderr)

    fast = {}
    t_start = time.perf_counter()
    for n in (2, 3, 4):
        for workers in (1, 2):
            runs = []
            for rep in range(repeats):
                r = one_run([n], shard * per_worker_shards * workers, workers, "fast", shard, args.seed + rep)
                runs.append(r)
                print(f"fast {n} objects, {workers} worker(s), repeat {rep + 1}: {r['cpu_samples_per_s']:.1f} kept "
                      f"samples per CPU-second, {r['samples_per_s']:.1f} samples/s wall, CPU share {r['cpu_share']:.0%}",
                      file=sys.stderr)
            fast[f"{n}/{workers}"] = median_of(runs)
    ray = {}  # objects -> the 2-worker fast runs on Ray, with the process runs' seeds (the same shards)
    ray_process = {}  # with --ray-shards > 1: the process pool on the same, longer collections
    for n in (2, 3, 4) if args.ray else ():
        runs, process_runs = [], []
        for rep in range(repeats):
            for backend in ("process", "ray") if args.ray_shards > 1 else ("ray",):
                r = one_run([n], shard * args.ray_shards * 2, 2, "fast", shard, args.seed + rep, backend=backend)
                (runs if backend == "ray" else process_runs).append(r)
                print(f"{backend} {n} objects, 2 workers, {args.ray_shards * 2} shards, repeat {rep + 1}: "
                      f"{r['samples_per_s']:.1f} samples/s wall", file=sys.stderr)
        ray[str(n)] = median_of(runs)
        if process_runs:
            ray_process[str(n)] = median_of(process_runs)
    full = {}
    for n in (2, 3, 4):
        runs = []
        for rep in range(repeats):
            r = one_run([n], full_samples, 1, "full", full_samples, args.seed + rep)
            runs.append(r)
            print(f"full {n} objects, 1 worker, repeat {rep + 1}: {r['cpu_samples_per_s']:.1f} kept samples per CPU-second",
                  file=sys.stderr)
        full[str(n)] = median_of(runs)

    # --- derived figures: the paper's mix from the per-count rates ---
    def mix(key: str, workers: int = 1) -> float:
        return paper_mix({n: fast[f"{n}/{workers}"][key] for n in PAPER_COUNTS})

    cpu_mix, steady_cpu_mix = mix("cpu_samples_per_s"), mix("steady_cpu_samples_per_s")
    wall1, wall2 = mix("samples_per_s", 1), mix("samples_per_s", 2)
    scaling = {str(n): fast[f"{n}/2"]["samples_per_s"] / fast[f"{n}/1"]["samples_per_s"] for n in PAPER_COUNTS}
    scaling["mix"] = wall2 / wall1
    four_cpu, four_wall = fast["4/1"]["cpu_samples_per_s"], fast["4/1"]["samples_per_s"]
    summary = {
        "cpu_samples_per_s_mix": cpu_mix, "steady_cpu_samples_per_s_mix": steady_cpu_mix,
        "cpu_samples_per_s_4_objects": four_cpu,
        "paper_540k_cpu_hours": PAPER_TOTAL / cpu_mix / 3600,
        "samples_per_s_mix_1w": wall1, "samples_per_s_mix_2w": wall2, "scaling_2w": scaling,
        "paper_540k_hours_2w": PAPER_TOTAL / wall2 / 3600,
        "cpu_share_1w": statistics.median(fast[f"{n}/1"]["cpu_share"] for n in PAPER_COUNTS),
        "cpu_share_2w": statistics.median(fast[f"{n}/2"]["cpu_share"] for n in PAPER_COUNTS),
        "world_build_cpu_s": statistics.median(v["world_build_cpu_s"] for v in fast.values()),
        "world_build_s": statistics.median(v["world_build_s"] for v in fast.values()),
        "full_cpu_samples_per_s": statistics.median(v["cpu_samples_per_s"] for v in full.values()),
        # against the authors' external figure (4 objects, one process, wall time on their machine)
        "speedup_vs_authors_4_objects_cpu": four_cpu / AUTHORS["kept_samples_per_s"],
        "speedup_vs_authors_4_objects_wall": four_wall / AUTHORS["kept_samples_per_s"],
        "targets": TARGETS,
    }
    if ray:
        base = ray_process or {n: fast[f"{n}/2"] for n in ray}  # the process runs of the same shards
        summary["ray_vs_process_2w"] = {n: v["samples_per_s"] / base[n]["samples_per_s"] for n, v in ray.items()}
        summary["ray_vs_process_2w"]["mix"] = (paper_mix({int(n): v["samples_per_s"] for n, v in ray.items()})
                                               / paper_mix({int(n): v["samples_per_s"] for n, v in base.items()}))
        summary["ray_vs_process_2w_steady"] = {
            n: v["steady_samples_per_s_per_worker"] / base[n]["steady_samples_per_s_per_worker"] for n, v in ray.items()}
    command = ("python -m benchmarks.collect_throughput" + (" --quick" if args.quick else "")
               + (f" --repeats {args.repeats}" if args.repeats else "") + (f" --shard-size {args.shard_size}" if args.shard_size else "")
               + (f" --seed {args.seed}" if args.seed else "") + (" --ray" if args.ray else "")
               + (f" --ray-shards {args.ray_shards}" if args.ray_shards > 1 else ""))
    result = {
        "benchmark": "collect_throughput", "command": command, "machine": env,
        "machine_after": machine()["loadavg_1_5_15"], "seconds": time.perf_counter() - t_start,
        "settings": {"repeats": repeats, "shard_size": shard, "shards_per_worker": per_worker_shards,
                     "episode_length": CollectConfig().episode_length, "full_samples": full_samples, "seed": args.seed,
                     "production_shard_size": PRODUCTION_SHARD, "ray_shards_per_worker": args.ray_shards},
        "authors": AUTHORS, "paper_counts": PAPER_COUNTS,
        "world_config": dataclasses.asdict(WorldConfig()), "git_head": git_head("perception"),
        "fast": fast, "full": full, "ray": ray, "ray_process": ray_process, "summary": summary,
    }
    print(write(result, args.out))
    return 0


def markdown(r: dict) -> str:
    s, m, st = r["summary"], r["machine"], r["settings"]
    production = "the production size" if st["shard_size"] == st["production_shard_size"] else \
        f"production: {st['production_shard_size']}"
    lines = [
        "# Data collection throughput",
        "",
        f"Command: `{r['command']}`; machine: {m['nproc']} cores, {m['cpu_model']}; "
        f"load average (1/5/15 min) {m['loadavg_1_5_15']} at the start, {r['machine_after']} at the end. "
        f"Median of {st['repeats']} repeats; fast mode: shards of {st['shard_size']} samples ({production}), "
        f"{st['shards_per_worker']} per worker; full mode: {st['full_samples']}-sample shards; episodes of "
        f"{st['episode_length']} actions; world: {r['world_config']['solver_iterations']} solver iterations, "
        f"time step {r['world_config']['time_step']:.4f} s (code {r['git_head']}).",
        "",
        "## CPU time",
        "",
        "Per CPU-second of the workers inside their shards (world building included; steady: left out). Less "
        "load-dependent than the wall-time figures below, not free of it: on shared cores a CPU-second does less "
        "(caches, memory bandwidth), so compare runs made under similar load (see the load averages above).",
        "",
        "| mode | objects | workers | kept samples per CPU-second (steady) | interactions per CPU-second | "
        "world building, CPU s | simulation steps per interaction |",
        "|---|---|---|---|---|---|---|",
    ]
    # (mode, objects, workers, measurements) of every configuration, for each table below
    rows = [("fast", *k.split("/"), v) for k, v in r["fast"].items()] + [("full", k, "1", v) for k, v in r["full"].items()]
    for mode, n, w, v in rows:
        lines.append(f"| {mode} | {n} | {w} | {v['cpu_samples_per_s']:.1f} ({v['steady_cpu_samples_per_s']:.1f}) | "
                     f"{v['cpu_interactions_per_s']:.1f} | {v['world_build_cpu_s']:.2f} | {v['sim_steps_per_interaction']:.0f} |")
    lines += [
        "",
        f"The paper's mix (2 / 3 / 4 objects as 120K / 180K / 240K), fast mode, 1 worker: "
        f"**{s['cpu_samples_per_s_mix']:.1f} kept samples per CPU-second** ({s['steady_cpu_samples_per_s_mix']:.1f} "
        f"steady; target >= {s['targets']['cpu_kept_samples_per_s']}); the 540K samples take "
        f"{s['paper_540k_cpu_hours']:.2f} CPU-hours.",
        "",
        "## Wall time (load-dependent)",
        "",
        "Accepted samples/s = kept samples / wall time of the whole run (worker start-up, world building, collection, "
        "writing the shards and meta.json); CPU share = the workers' CPU time / their wall time inside shards (below "
        "100%: other jobs held the cores, which also holds back the 2-worker scaling).",
        "",
        "| mode | objects | workers | accepted samples/s | interactions/s per worker | CPU share | 2-worker scaling |",
        "|---|---|---|---|---|---|---|",
    ]
    for mode, n, w, v in rows:
        scale = f"{s['scaling_2w'][n]:.2f}x" if mode == "fast" and w == "2" else ""
        lines.append(f"| {mode} | {n} | {w} | {v['samples_per_s']:.1f} | {v['interactions_per_s_per_worker']:.1f} | "
                     f"{v['cpu_share']:.0%} | {scale} |")
    lines += [
        "",
        f"The paper's mix: {s['samples_per_s_mix_1w']:.1f} accepted samples/s with 1 worker, "
        f"{s['samples_per_s_mix_2w']:.1f} with 2 ({s['scaling_2w']['mix']:.2f}x; target >= {s['targets']['scaling_2w']}x), "
        f"so {s['paper_540k_hours_2w']:.2f} wall hours for the 540K samples with 2 workers; median CPU share "
        f"{s['cpu_share_1w']:.0%} (1 worker) and {s['cpu_share_2w']:.0%} (2 workers).",
        "",
        "## What was collected",
        "",
        "| mode | objects | workers | samples | grasp success | ride-along | dropped | tallest tower 1 / 2 / 3 / 4 |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for mode, n, w, v in rows:
        tall = " / ".join(f"{v.get(f'tallest_{h}', 0.0):.0%}" for h in ("1", "2", "3", "4"))
        lines.append(f"| {mode} | {n} | {w} | {v['samples']:.0f} | {v['grasp_success_rate']:.1%} | "
                     f"{v['ride_along_fraction']:.1%} | {v['dropped_fraction']:.1%} | {tall} |")
    a = r["authors"]
    lines += [
        "",
        "## Against the authors' environment",
        "",
        f"The authors' figures are an external measurement, not made by this benchmark nor on this machine: "
        f"{AUTHORS_TEXT}. They are wall-time figures of one process (about {a['core_hours_540k']} core-hours for 540K "
        f"samples). With 4 objects and 1 worker this project gives {s['cpu_samples_per_s_4_objects']:.1f} kept samples "
        f"per CPU-second, {s['speedup_vs_authors_4_objects_cpu']:.0f}x their 0.30 kept samples/s "
        f"({s['speedup_vs_authors_4_objects_wall']:.0f}x in wall time on this machine under its load; target >= "
        f"{s['targets']['speedup_vs_authors']}x).",
        "",
        f"Full (motor-controlled) mode: {s['full_cpu_samples_per_s']:.1f} kept samples per CPU-second. Building a world "
        f"(loading the UR10) costs {s['world_build_cpu_s']:.2f} CPU-s ({s['world_build_s']:.2f} s wall) per shard.",
        "",
    ]
    if r.get("ray"):
        base = r.get("ray_process") or {n: r["fast"][f"{n}/2"] for n in r["ray"]}
        n_shards = 2 * st.get("ray_shards_per_worker", 1)
        lines += [
            "## Ray against the process pool (2 workers, fast mode)",
            "",
            f"The same {n_shards} shards per object count (the process runs' seeds) collected as Ray tasks on a local "
            "Ray with 2 CPUs that each collection starts and stops, as `perception.collect --backend ray` does, and by "
            "the process pool: accepted samples/s include each backend's start-up; steady = samples per second per "
            "worker inside the shards.",
            "",
            "| objects | process, accepted samples/s | Ray, accepted samples/s | Ray / process | Ray / process, steady |",
            "|---|---|---|---|---|",
        ]
        for n, v in r["ray"].items():
            lines.append(f"| {n} | {base[n]['samples_per_s']:.1f} | {v['samples_per_s']:.1f} | "
                         f"{s['ray_vs_process_2w'][n]:.2f} | {s['ray_vs_process_2w_steady'][n]:.2f} |")
        lines += ["", f"The paper's mix: Ray gives {s['ray_vs_process_2w']['mix']:.2f} of the process pool's accepted "
                      f"samples/s (target >= {s['targets']['ray_vs_process']}, within 10%).", ""]
    return "\n".join(lines)


if __name__ == "__main__":
    raise SystemExit(main())
