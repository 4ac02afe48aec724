"""How often the fast and the full fidelity agree on the outcome of the same action.

    python -m benchmarks.fidelity_agreement [--quick] [--pairs P] [--workers W]

For each pair k (its own generator `default_rng(SeedSequence([seed, k]))`): a random scene
of 2, 3 or 4 objects (in turn) is reset and advanced by 0-3 random actions in the fast mode,
so that stacks appear; its poses and one random action are the pair's scene and action.
Both a fast and a full world then place exactly that scene (`TabletopWorld.place`), let it
settle and execute the action. The two outcomes agree on
- grasp: the same grasp_ok;
- moved: the same set of objects displaced by more than 2 cm (post vs pre);
- on: the same `perception.predicates.on` relation among the blocks in the post-state;
- all: the three at once.

Pairs are processed in fixed chunks with fresh worlds per chunk, so the result does not
depend on the worker count. Writes benchmarks/results/fidelity_agreement.json and .md.
"""

from __future__ import annotations

import dataclasses
import multiprocessing as mp
import os
import time

import numpy as np

from benchmarks.common import add_allow_dirty, check_out, git_head, write_results
from common.cli import Parser, exit_code
from perception.predicates import on
from perception.world import Action, TabletopWorld, WorldConfig

PROG = "benchmarks.fidelity_agreement"

RESULTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results")
MOVED_TOL = 0.02  # m
CHUNK = 25  # pairs per chunk (fresh worlds per chunk)
COUNTS = (2, 3, 4)


def _scene(world: TabletopWorld, k: int, seed: int):
    rng = np.random.default_rng(np.random.SeedSequence([seed, k]))
    n = COUNTS[k % len(COUNTS)]
    world.reset(n, rng)
    for _ in range(int(rng.integers(0, 4))):
        if not world.execute(Action.random(n, rng)).valid:
            world.reset(n, rng)
    obs = world.observe()
    return n, list(world.types), obs[:, 2:5].copy(), obs[:, 5:9].copy(), Action.random(n, rng)


def _outcome(world: TabletopWorld, types, positions, orientations, action: Action) -> dict:
    world.place(types, positions, orientations)
    world.settle()
    r = world.execute(action)
    moved = np.linalg.norm(r.post[:, 2:5] - r.pre[:, 2:5], axis=1) > MOVED_TOL
    return {"grasp_ok": bool(r.grasp_ok), "valid": bool(r.valid), "moved": moved.tolist(),
            "on": on(r.post).astype(int).tolist(), "pre_on": on(r.pre).astype(int).tolist(),
            "effect": r.effect.tolist()}


def run_chunk(args) -> list[dict]:
    start, stop, seed = args
    fast = TabletopWorld(WorldConfig(fidelity="fast"))
    full = TabletopWorld(WorldConfig(fidelity="full"))
    rows = []
    try:
        for k in range(start, stop):
            n, types, pos, orn, action = _scene(fast, k, seed)
            a = _outcome(fast, types, pos, orn, action)
            b = _outcome(full, types, pos, orn, action)
            rows.append({
                "pair": k, "objects": n, "action": [action.grasp_obj, action.grasp_offset, action.target_obj, action.release_offset],
                "stacked_before": bool(np.any(a["pre_on"])),
                "grasp": a["grasp_ok"] == b["grasp_ok"], "moved": a["moved"] == b["moved"], "on": a["on"] == b["on"],
                "valid_both": a["valid"] and b["valid"], "valid_fast": a["valid"], "valid_full": b["valid"],
                "fast_grasp_ok": a["grasp_ok"], "full_grasp_ok": b["grasp_ok"],
                "effect_abs_diff_cm": float(np.abs(np.array(a["effect"]) - np.array(b["effect"])).sum(axis=1).mean() * 100),
            })
            rows[-1]["all"] = rows[-1]["grasp"] and rows[-1]["moved"] and rows[-1]["on"]
    finally:
        fast.close()
        full.close()
    return rows


def rates(rows: list[dict]) -> dict:
    if not rows:
        return {"pairs": 0}
    out = {"pairs": len(rows)}
    for key in ("grasp", "moved", "on", "all"):
        out[key] = sum(r[key] for r in rows) / len(rows)
    out["fast_grasp_success"] = sum(r["fast_grasp_ok"] for r in rows) / len(rows)
    out["full_grasp_success"] = sum(r["full_grasp_ok"] for r in rows) / len(rows)
    valid = [r["effect_abs_diff_cm"] for r in rows if r["valid_both"]]
    out["invalid_pairs"] = len(rows) - len(valid)  # an object left the table in one mode or both
    out["mean_effect_abs_diff_cm"] = float(np.mean(valid)) if valid else None
    out["median_effect_abs_diff_cm"] = float(np.median(valid)) if valid else None
    return out


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes): 0 done, 2 bad input (one line on stderr), 130 Ctrl-C."""
    return exit_code(PROG, _main, argv)


def _main(argv) -> int:
    p = Parser(prog=PROG, description=__doc__.split("\n\n")[0])
    p.add_argument("--quick", action="store_true", help="50 pairs")
    p.add_argument("--pairs", type=int, default=None, help="paired interactions (default 300, quick 50)")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", default=RESULTS)
    add_allow_dirty(p)
    args = p.parse_args(argv)
    for flag, value in (("--pairs", args.pairs), ("--workers", args.workers)):
        if value is not None and value < 1:
            p.error(f"{flag} must be at least 1, got {value}")
    if args.seed < 0:
        p.error(f"--seed must be >= 0, got {args.seed}")
    check_out(PROG, args.out, args.allow_dirty)
    pairs = args.pairs or (50 if args.quick else 300)
    chunks = [(s, min(s + CHUNK, pairs), args.seed) for s in range(0, pairs, CHUNK)]
    t0 = time.perf_counter()
    if args.workers > 1:
        with mp.get_context("fork" if "fork" in mp.get_all_start_methods() else "spawn").Pool(args.workers) as pool:
            rows = [r for chunk in pool.map(run_chunk, chunks) for r in chunk]
    else:
        rows = [r for c in chunks for r in run_chunk(c)]
    seconds = time.perf_counter() - t0
    result = {
        "benchmark": "fidelity_agreement",
        "command": "python -m benchmarks.fidelity_agreement" + (" --quick" if args.quick else "")
        + (f" --pairs {args.pairs}" if args.pairs else "") + (f" --seed {args.seed}" if args.seed else ""),
        "machine": {"nproc": os.cpu_count()},
        "seconds": seconds, "seed": args.seed, "moved_tolerance_m": MOVED_TOL,
        "world_config": dataclasses.asdict(WorldConfig()), "git_head": git_head("perception"),
        "total": rates(rows),
        "per_objects": {str(n): rates([r for r in rows if r["objects"] == n]) for n in COUNTS},
        "stacked_before": rates([r for r in rows if r["stacked_before"]]),
        "not_stacked_before": rates([r for r in rows if not r["stacked_before"]]),
        "disagreements": [r for r in rows if not r["all"]][:40],
    }
    md = markdown(result)
    write_results(PROG, args.out, "fidelity_agreement", result, md, sort_keys=True)
    print(md)
    return 0


def markdown(r: dict) -> str:
    lines = [
        "# Fast vs full fidelity: agreement on the outcome",
        "",
        f"Command: `{r['command']}`. Each pair: the same scene (2/3/4 objects, after 0-3 random fast-mode "
        "actions so that stacks occur) and the same action, executed once in the fast mode (kinematic arm) "
        "and once in the full mode (motor-controlled UR10). Agreement = same grasp_ok; same set of objects "
        f"moved by more than {r['moved_tolerance_m'] * 100:.0f} cm; same `on` relation in the post-state; all three. "
        f"World: {r['world_config']['solver_iterations']} solver iterations (code {r['git_head']}).",
        "",
        "| pairs | n | grasp | moved | on | all | grasp success fast / full | effect difference (cm, mean / median) | invalid pairs |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    groups = [("all scenes", r["total"])] + [(f"{n} objects", v) for n, v in r["per_objects"].items()] + [
        ("stack in the scene", r["stacked_before"]), ("no stack in the scene", r["not_stacked_before"])]
    for name, v in groups:
        if not v["pairs"]:
            continue
        lines.append(f"| {name} | {v['pairs']} | {v['grasp']:.1%} | {v['moved']:.1%} | {v['on']:.1%} | {v['all']:.1%} | "
                     f"{v['fast_grasp_success']:.0%} / {v['full_grasp_success']:.0%} | "
                     f"{v['mean_effect_abs_diff_cm']:.2f} / {v['median_effect_abs_diff_cm']:.2f} | {v['invalid_pairs']} |")
    lines += ["", "Effect difference: |effect_fast - effect_full| summed over the 6 effect numbers, averaged over "
              f"the objects, in cm (the paper's error measure), over the pairs valid in both modes; invalid pairs: an object "
              f"left the table in at least one mode (such samples are dropped by the collection). {r['seconds']:.0f} s.", ""]
    return "\n".join(lines)


if __name__ == "__main__":
    raise SystemExit(main())
