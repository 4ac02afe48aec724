"""Throughput of data collection (perception.collect) on this machine.

    python -m benchmarks.collect_throughput [--quick] [--repeats R]

Runs the real collection (`perception.collect.collect`, fresh world per shard, shards
written to a temporary folder) in the fast mode with 1 and 2 workers, for 2, 3 and 4
objects and for the paper's mix (samples in the ratio 120K : 180K : 240K), and the full
mode with 1 worker. Each configuration is repeated and the median is reported.

Per run it measures
- accepted samples/s: kept samples / wall time of the run (worker start-up, world
  building, collection, writing shards and meta.json: everything);
- interactions/s per worker: executed actions (kept + dropped) / wall time / workers;
- steady interactions/s per worker: interactions / the workers' time inside shards less
  world building (what a long run approaches);
and derives the 2-worker scaling factor, the time the paper's 540K samples take here, and
the comparison with the authors' environment measured on this machine (0.43 interactions/s
per core, 0.30 kept samples/s: about 500 core-hours for 540K samples).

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
from common.cli import Parser, exit_code
from perception.collect import CollectConfig, collect
from perception.world import WorldConfig

PROG = "benchmarks.collect_throughput"

RESULTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results")
PAPER_COUNTS = {2: 120_000, 3: 180_000, 4: 240_000}
PAPER_TOTAL = sum(PAPER_COUNTS.values())
AUTHORS = {"interactions_per_s_per_core": 0.43, "kept_samples_per_s": 0.30, "core_hours_540k": 500}
PRODUCTION_SHARD = CollectConfig().shard_size


def one_run(objects, samples, workers, fidelity, shard_size, seed) -> dict:
    with tempfile.TemporaryDirectory(prefix="collect-bench-") as tmp:
        cfg = CollectConfig(objects=tuple(objects), samples=samples, workers=workers, seed=seed,
                            out=os.path.join(tmp, "data"), fidelity=fidelity, shard_size=shard_size,
                            progress=False)
        t0 = time.perf_counter()
        meta = collect(cfg)
        wall = time.perf_counter() - t0
    shards = meta["shards"]
    inter = sum(s["stats"]["interactions"] for s in shards)
    kept = sum(s["samples"] for s in shards)
    busy = sum(s["seconds"] for s in shards)
    build = sum(s["build_seconds"] for s in shards)
    cpu = sum(s["cpu_seconds"] for s in shards)
    build_cpu = sum(s["build_cpu_seconds"] for s in shards)
    return {
        "wall_s": wall, "samples": kept, "interactions": inter, "dropped": sum(s["stats"]["dropped"] for s in shards),
        "shards": len(shards), "samples_per_s": kept / wall, "interactions_per_s_per_worker": inter / wall / workers,
        "steady_interactions_per_s_per_worker": inter / (busy - build),
        "steady_samples_per_s_per_worker": kept / (busy - build),
        "cpu_interactions_per_s": inter / cpu,
        "cpu_samples_per_s": kept / cpu,
        "steady_cpu_interactions_per_s": inter / (cpu - build_cpu),
        "world_build_cpu_s": build_cpu / len(shards),
        "cpu_share": cpu / busy,
        "world_build_s": build / len(shards),
        "grasp_success_rate": meta["stats"]["total"]["grasp_success_rate"],
    }


def median_of(runs: list[dict]) -> dict:
    keys = [k for k in runs[0] if isinstance(runs[0][k], (int, float))]
    out = {k: statistics.median(r[k] for r in runs) for k in keys}
    out["repeats"] = len(runs)
    out["samples_per_s_all"] = [round(r["samples_per_s"], 2) for r in runs]
    return out


def write(result: dict, out: str) -> str:
    md = markdown(result)
    write_results(PROG, out, "collect_throughput", result, md, sort_keys=True)
    return md


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes): 0 done, 2 bad input (one line on stderr), 130 Ctrl-C."""
    return exit_code(PROG, _main, argv)


def _main(argv) -> int:
    p = Parser(prog=PROG, description=__doc__.split("\n\n")[0])
    p.add_argument("--quick", action="store_true", help="small runs, one repeat (about half a minute)")
    p.add_argument("--repeats", type=int, default=None, help="repeats per configuration (default 3, quick 1)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", default=RESULTS, help="results folder")
    add_allow_dirty(p)
    args = p.parse_args(argv)
    if args.repeats is not None and args.repeats < 1:
        p.error(f"--repeats must be at least 1, got {args.repeats}")
    if args.seed < 0:
        p.error(f"--seed must be >= 0, got {args.seed}")
    check_out(PROG, args.out, args.allow_dirty)
    repeats = args.repeats or (1 if args.quick else 3)
    shard = 40 if args.quick else 60  # samples per shard in these runs (production: PRODUCTION_SHARD)
    per_worker_shards = 2
    full_samples = 15 if args.quick else 20
    env = machine()
    print(f"machine: {env['nproc']} cores, {env['cpu_model']}, load {env['loadavg_1_5_15']}", file=sys.stderr)

    mixes = {"2": ([2], None), "3": ([3], None), "4": ([4], None), "mix": ([2, 3, 4], (2, 3, 4))}
    fast = {}
    t_start = time.perf_counter()
    for name, (objects, ratio) in mixes.items():
        for workers in (1, 2):
            total = shard * per_worker_shards * workers
            if ratio is None:
                samples = total
            else:  # the paper's 120K : 180K : 240K, scaled to the same total work
                samples = tuple(max(1, round(total * r / sum(ratio))) for r in ratio)
            runs = []
            for rep in range(repeats):
                r = one_run(objects, samples, workers, "fast", shard, args.seed + rep)
                runs.append(r)
                print(f"fast {name:>3} objects, {workers} worker(s), repeat {rep + 1}: "
                      f"{r['samples_per_s']:.1f} samples/s, {r['interactions_per_s_per_worker']:.1f} interactions/s/worker",
                      file=sys.stderr)
            fast[f"{name}/{workers}"] = median_of(runs)
    full = {}
    for n in (2, 3, 4):
        runs = []
        for rep in range(repeats):
            r = one_run([n], full_samples, 1, "full", full_samples, args.seed + rep)
            runs.append(r)
            print(f"full {n} objects, 1 worker, repeat {rep + 1}: {r['interactions_per_s_per_worker']:.1f} interactions/s",
                  file=sys.stderr)
        full[str(n)] = median_of(runs)

    # --- derived figures ---
    scaling = {name: fast[f"{name}/2"]["samples_per_s"] / fast[f"{name}/1"]["samples_per_s"] for name in mixes}
    build = statistics.median(v["world_build_s"] for v in fast.values())

    def paper_hours(workers: int) -> float:
        """Wall hours for 120K/180K/240K at the per-count rates measured with `workers`."""
        return sum(c / fast[f"{n}/{workers}"]["samples_per_s"] for n, c in PAPER_COUNTS.items()) / 3600

    def paper_hours_steady(workers: int) -> float:
        """Same at the steady per-worker rates, plus one world build per production shard."""
        seconds = 0.0
        for n, c in PAPER_COUNTS.items():
            seconds += c / fast[f"{n}/1"]["steady_samples_per_s_per_worker"] + (c / PRODUCTION_SHARD) * build
        return seconds / workers / 3600

    mix1, mix2 = fast["mix/1"], fast["mix/2"]
    core_hours = sum(c / fast[f"{n}/1"]["samples_per_s"] for n, c in PAPER_COUNTS.items()) / 3600
    cpu_hours = sum(c / fast[f"{n}/1"]["cpu_samples_per_s"] for n, c in PAPER_COUNTS.items()) / 3600
    summary = {
        "fast_interactions_per_s_per_worker_1w": mix1["interactions_per_s_per_worker"],
        "fast_interactions_per_s_per_worker_2w": mix2["interactions_per_s_per_worker"],
        "fast_steady_interactions_per_s_per_worker": mix1["steady_interactions_per_s_per_worker"],
        "fast_samples_per_s_1w": mix1["samples_per_s"],
        "fast_samples_per_s_2w": mix2["samples_per_s"],
        "scaling_2w": scaling,
        "full_interactions_per_s_per_worker": statistics.median(v["interactions_per_s_per_worker"] for v in full.values()),
        "world_build_s": build,
        "paper_540k_hours_1w": paper_hours(1),
        "paper_540k_hours_2w": paper_hours(2),
        "paper_540k_hours_2w_production_shards": paper_hours_steady(2),
        "paper_540k_core_hours": core_hours,
        "paper_540k_cpu_hours": cpu_hours,
        "fast_cpu_interactions_per_s": mix1["cpu_interactions_per_s"],
        "fast_steady_cpu_interactions_per_s": mix1["steady_cpu_interactions_per_s"],
        "cpu_share_1w": mix1["cpu_share"], "cpu_share_2w": mix2["cpu_share"],
        "speedup_vs_authors_interactions_per_core": mix1["interactions_per_s_per_worker"] / AUTHORS["interactions_per_s_per_core"],
        "speedup_vs_authors_core_hours": AUTHORS["core_hours_540k"] / core_hours,
        "speedup_vs_authors_cpu_hours": AUTHORS["core_hours_540k"] / cpu_hours,
        "target_interactions_per_s_per_core": 150, "target_scaling_2w": 1.8, "target_speedup": 300,
    }
    command = "python -m benchmarks.collect_throughput" + (" --quick" if args.quick else "") + (
        f" --repeats {args.repeats}" if args.repeats else "")
    result = {
        "benchmark": "collect_throughput", "command": command, "machine": env,
        "machine_after": machine()["loadavg_1_5_15"], "seconds": time.perf_counter() - t_start,
        "settings": {"repeats": repeats, "shard_size": shard, "shards_per_worker": per_worker_shards,
                     "episode_length": CollectConfig().episode_length, "full_samples": full_samples, "seed": args.seed,
                     "production_shard_size": PRODUCTION_SHARD},
        "authors": AUTHORS, "paper_counts": PAPER_COUNTS,
        "world_config": dataclasses.asdict(WorldConfig()), "git_head": git_head("perception"),
        "fast": fast, "full": full, "summary": summary,
    }
    print(write(result, args.out))
    return 0


def markdown(r: dict) -> str:
    s, m = r["summary"], r["machine"]
    lines = [
        "# Data collection throughput",
        "",
        f"Command: `{r['command']}`; machine: {m['nproc']} cores, {m['cpu_model']}; "
        f"load average (1/5/15 min) {m['loadavg_1_5_15']} at the start, {r['machine_after']} at the end "
        "(other jobs share these cores, so the figures are noisy). "
        f"Median of {r['settings']['repeats']} repeats; shards of {r['settings']['shard_size']} samples, "
        f"{r['settings']['shards_per_worker']} per worker, episodes of {r['settings']['episode_length']} actions; "
        f"world: {r['world_config']['solver_iterations']} solver iterations, time step {r['world_config']['time_step']:.4f} s "
        f"(code {r['git_head']}).",
        "",
        "| mode | objects | workers | accepted samples/s | interactions/s per worker | steady interactions/s per worker "
        "| interactions per CPU-second (steady) | CPU share | dropped | 2-worker scaling |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for key, v in r["fast"].items():
        name, w = key.split("/")
        label = "2,3,4 (paper's mix)" if name == "mix" else name
        scale = f"{s['scaling_2w'][name]:.2f}x" if w == "2" else ""
        lines.append(f"| fast | {label} | {w} | {v['samples_per_s']:.1f} | {v['interactions_per_s_per_worker']:.1f} | "
                     f"{v['steady_interactions_per_s_per_worker']:.1f} | {v['cpu_interactions_per_s']:.1f} ({v['steady_cpu_interactions_per_s']:.1f}) | {v['cpu_share']:.0%} | "
                     f"{v['dropped'] / max(v['interactions'], 1):.1%} | {scale} |")
    for n, v in r["full"].items():
        lines.append(f"| full | {n} | 1 | {v['samples_per_s']:.1f} | {v['interactions_per_s_per_worker']:.1f} | "
                     f"{v['steady_interactions_per_s_per_worker']:.1f} | {v['cpu_interactions_per_s']:.1f} ({v['steady_cpu_interactions_per_s']:.1f}) | {v['cpu_share']:.0%} | "
                     f"{v['dropped'] / max(v['interactions'], 1):.1%} | |")
    a = r["authors"]
    lines += [
        "",
        "The paper's 540K samples (120K / 180K / 240K with 2 / 3 / 4 objects), at the rates above:",
        "",
        "| | this project | authors' environment (same machine) |",
        "|---|---|---|",
        f"| interactions/s per core (fast, mix, 1 worker) | {s['fast_interactions_per_s_per_worker_1w']:.1f} | {a['interactions_per_s_per_core']} |",
        f"| kept samples/s, 1 worker | {s['fast_samples_per_s_1w']:.1f} | {a['kept_samples_per_s']} |",
        f"| kept samples/s, 2 workers | {s['fast_samples_per_s_2w']:.1f} | |",
        f"| 540K samples: core-hours | {s['paper_540k_core_hours']:.2f} | about {a['core_hours_540k']} |",
        f"| 540K samples: CPU-hours (time on a core) | {s['paper_540k_cpu_hours']:.2f} | |",
        f"| 540K samples: wall hours with 2 workers | {s['paper_540k_hours_2w']:.2f} "
        f"({s['paper_540k_hours_2w_production_shards']:.2f} with {r['settings']['production_shard_size']}-sample shards) | |",
        f"| speed-up in core-hours (in CPU-hours) | {s['speedup_vs_authors_core_hours']:.0f}x "
        f"({s['speedup_vs_authors_cpu_hours']:.0f}x) | 1x |",
        "",
        "Columns: accepted samples/s = kept samples / wall time of the whole run; interactions/s per worker = "
        "executed actions / wall time / workers; steady = the same over the time inside shards less world building; "
        "interactions per CPU-second = executed actions / the workers' CPU time (what a free core gives; "
        "steady: world building left out); "
        "CPU share = the workers' CPU time / their wall time inside shards (below 100%: the cores were shared "
        "with other jobs, which is what holds back the 2-worker scaling here).",
        "",
        f"Full (motor-controlled) mode: {s['full_interactions_per_s_per_worker']:.1f} interactions/s per worker. "
        f"Building a world (loading the UR10) costs {s['world_build_s']:.2f} s per shard. "
        f"Targets: >= {s['target_interactions_per_s_per_core']} interactions/s per core in the fast mode, "
        f">= {s['target_scaling_2w']}x with 2 workers, >= {s['target_speedup']}x the authors' environment.",
        "",
    ]
    return "\n".join(lines)


if __name__ == "__main__":
    raise SystemExit(main())
