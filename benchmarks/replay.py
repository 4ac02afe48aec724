"""How repeatable is a transition's symbolic outcome? Replays of recorded transitions.

    python -m benchmarks.replay --data data/main [--run RUN] [--domain DOMAIN_DIR]
        [--fresh-dir DIR] [--transitions 200] [--replays 4] [--noise-mm 0 1]
        [--seed 0] [--workers 2] [--name replay] [--out benchmarks/results]

benchmarks.symbolic asks the operators to predict the whole next symbolic state of a
recorded transition, and benchmarks.symbolic_ceiling asks how far any predictor over the
symbolic state could go from the data alone. This benchmark asks the simulator. It rebuilds
the pre-state of recorded transitions (the block types and poses stored in the data, each
block moved by Gaussian noise of NOISE_MM millimetres along x and y), runs the recorded action
again in a world built from the data's own world config, and encodes the replayed pre- and
post-state with the model (and with the simulator's predicates long, on_table, upright and
on(x, y)). For every replay whose encoded pre-state equals the recorded one (the same
symbolic state) it asks: is the encoded outcome the recorded outcome?

If the world were deterministic at the level of the symbols, every replay would agree. Where
it does not, no predictor that sees the state only to within the noise can be right every
time: for each transition, the share of its outcomes (recorded + replays) that are its most
frequent one estimates the best exact match any predictor can reach on it (biased upwards
with few replays, so it is an optimistic ceiling). With 0 mm of noise the pose is the
recorded one up to float32 rounding; the rest of the simulator state (contact caches, the
arm) is rebuilt, as any planner that replays a state must.

Transitions: a random sample (--seed) of the test split of learning.data.load for each object
count of --data, and of the fresh scenes in --fresh-dir (e.g. the 5- and 6-object cache of
benchmarks.symbolic). Replays are cached per source, object count and noise level under
OUT/raw/NAME/, so an interrupted run resumes. Writes OUT/NAME.json and OUT/NAME.md.
Bad input: one line, exit 2.
"""
from __future__ import annotations

import hashlib
import json
import math
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from benchmarks.common import add_allow_dirty, check_out, machine_text, result_meta, write_results
from common.cli import Parser, exit_code
from symbolic.evaluation import match_rows
from symbolic.grounding import truth_state

PROG = "benchmarks.replay"


@dataclass
class Config:
    data: str = ""                      # transition data folder (its test split is replayed)
    run: str | None = None              # model folder with model.pt (default: default_model/)
    domain: str | None = None           # operators.json folder: score the operators on the same transitions
    fresh_dir: str | None = None        # a second data folder (all of it is fresh), e.g. 5-6 objects
    transitions: int = 200              # transitions per object count and source
    replays: int = 4                    # replays per transition and noise level
    noise_mm: list = field(default_factory=lambda: [0.0, 1.0])  # std of the xy pose noise (mm)
    seed: int = 0                       # picks the transitions and draws the noise
    workers: int = 2                    # simulator processes
    name: str = "replay"                # OUT/NAME.json/.md and OUT/raw/NAME/
    out: str = "benchmarks/results"


class ReplayError(Exception):
    pass


def parse(argv=None) -> Config:
    p = Parser(prog=PROG, description=__doc__.split("\n")[0])
    p.add_argument("--data", required=True)
    p.add_argument("--run", default=None)
    p.add_argument("--domain", default=None)
    p.add_argument("--fresh-dir", default=None)
    p.add_argument("--transitions", type=int, default=200)
    p.add_argument("--replays", type=int, default=4)
    p.add_argument("--noise-mm", type=float, nargs="+", default=[0.0, 1.0])
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--name", default="replay")
    p.add_argument("--out", default="benchmarks/results")
    add_allow_dirty(p)
    a = vars(p.parse_args(argv))
    allow_dirty = a.pop("allow_dirty")
    cfg = Config(**a)
    if cfg.transitions < 1 or cfg.replays < 1 or cfg.workers < 1:
        p.error("--transitions, --replays and --workers must be at least 1")
    if any(not (math.isfinite(s) and s >= 0) for s in cfg.noise_mm):
        p.error("--noise-mm must be finite numbers of millimetres >= 0")
    check_out(PROG, cfg.out, allow_dirty)
    return cfg


# --- the simulator side ----------------------------------------------------------------------
_WORLD = None


def _init_world(world_config: dict) -> None:
    global _WORLD
    from perception.world import TabletopWorld, WorldConfig

    _WORLD = TabletopWorld(WorldConfig(**{**world_config, "gui": False}))


def replay_one(task) -> tuple[np.ndarray, np.ndarray, bool]:
    """(pre (n, 9), action (4,), noise m, seed) -> replayed (pre, post, valid) in the worker's world."""
    pre, action, noise_m, seed = task
    from perception.world import Action

    rng = np.random.default_rng(seed)
    types = pre[:, 1].round().astype(int)  # one-hot (short, long)
    positions = pre[:, 2:5].astype(np.float64).copy()
    positions[:, :2] += rng.normal(0.0, noise_m, size=(len(pre), 2))
    _WORLD.place(types, positions, pre[:, 5:9].astype(np.float64))
    _WORLD.settle()
    result = _WORLD.execute(Action(*(int(a) for a in action)))
    return result.pre.astype(np.float32), result.post.astype(np.float32), bool(result.valid)


def replay_all(pre, action, noise_m: float, replays: int, seed: int, world_config: dict, workers: int):
    """pre (S, n, 9), action (S, 4) -> replayed pre, post (S, R, n, 9), valid (S, R)."""
    S = len(pre)
    seeds = np.random.SeedSequence([seed, int(round(noise_m * 1e6))]).generate_state(S * replays)
    tasks = [(pre[s], action[s], noise_m, int(seeds[s * replays + r])) for s in range(S) for r in range(replays)]
    if workers == 1:
        global _WORLD
        _init_world(world_config)
        try:
            results = [replay_one(t) for t in tasks]
        finally:
            _WORLD.close()
            _WORLD = None
    else:
        with ProcessPoolExecutor(workers, initializer=_init_world, initargs=(world_config,)) as pool:
            results = list(pool.map(replay_one, tasks, chunksize=8))
    rp = np.stack([r[0] for r in results]).reshape(S, replays, *pre.shape[1:])
    rq = np.stack([r[1] for r in results]).reshape(S, replays, *pre.shape[1:])
    valid = np.array([r[2] for r in results]).reshape(S, replays)
    return rp, rq, valid


# --- scoring ---------------------------------------------------------------------------------
def state_keys(bits: np.ndarray, rel: np.ndarray) -> np.ndarray:
    """One bytes key per state: bits (S, n, B), rel (S, H, n, n) -> (S,) object array."""
    flat = np.concatenate([bits.reshape(len(bits), -1), rel.reshape(len(rel), -1)], axis=1).astype(np.uint8)
    return np.array([row.tobytes() for row in flat], dtype=object)


def repeatability(rec_pre, rec_post, rep_pre, rep_post, valid) -> dict:
    """Keys of the recorded (S,) and replayed (S, R) pre/post-states -> agreement figures.

    A replay counts when it is valid and starts from the recorded symbolic pre-state."""
    S, R = rep_pre.shape
    same_pre = valid & (rep_pre == rec_pre[:, None])  # (S, R)
    agree = same_pre & (rep_post == rec_post[:, None])
    mode_share, all_agree, counted = [], [], 0
    for s in range(S):
        outcomes = [rec_post[s]] + [rep_post[s, r] for r in range(R) if same_pre[s, r]]
        if len(outcomes) < 2:
            continue
        counted += 1
        _, counts = np.unique(np.array(outcomes, dtype=object), return_counts=True)
        mode_share.append(counts.max() / len(outcomes))
        all_agree.append(len(counts) == 1)
    n_same = int(same_pre.sum())
    return {"replays": int(S * R), "valid": float(valid.mean()), "same_pre": float(same_pre.sum() / max(1, valid.sum())),
            "agree": float(agree.sum() / n_same) if n_same else None,
            "transitions_counted": counted,
            "mode_share": float(np.mean(mode_share)) if mode_share else None,
            "all_agree": float(np.mean(all_agree)) if all_agree else None}


def select(mask: np.ndarray, pool: np.ndarray, per_count: int, rng: np.random.Generator) -> dict:
    """Object count -> sorted indices: up to per_count random transitions of each count in pool."""
    counts = mask.sum(1)
    picked = {}
    for n in sorted(set(counts[pool].tolist())):
        idx = pool[counts[pool] == n]
        picked[int(n)] = np.sort(rng.choice(idx, size=min(per_count, len(idx)), replace=False))
    return picked


def _cache_key(cfg: Config, source: str, n: int, noise: float, idx: np.ndarray) -> str:
    h = hashlib.sha256(json.dumps([source, n, noise, cfg.replays, cfg.seed, idx.tolist()]).encode()).hexdigest()[:12]
    return f"{Path(source).name}_n{n}_noise{noise:g}mm_{h}.npz"


def run(cfg: Config, argv=None) -> dict:
    from learning.data import DataError, load as load_split
    from learning.default import run_or_default
    from perception.dataset import DatasetError, load as load_data
    from symbolic.extract import ExtractError, binarise, domain_reading, load_encoder

    t0 = time.perf_counter()
    run_dir = run_or_default(cfg.run)
    ops = None
    if cfg.domain:
        if not (Path(cfg.domain) / "operators.json").is_file():
            raise ReplayError(f"{cfg.domain}: no operators.json (a symbolic.extract output folder)")
        from symbolic.operators import OperatorSet
        ops = OperatorSet.load(Path(cfg.domain) / "operators.json")
    try:
        encode_fn = load_encoder(run_dir, *(domain_reading(ops) if ops is not None else ()))
    except ExtractError as e:
        raise ReplayError(str(e)) from None
    sources = [(cfg.data, "test split")] + ([(cfg.fresh_dir, "fresh scenes")] if cfg.fresh_dir else [])
    for source, _ in sources:
        if not Path(source).is_dir():
            raise ReplayError(f"{source}: no such data folder")
    rng = np.random.default_rng(cfg.seed)
    raw = Path(cfg.out) / "raw" / cfg.name
    raw.mkdir(parents=True, exist_ok=True)
    rows = []
    for source, kind in sources:
        try:
            d = load_data(source)
            pool = (load_split([source]).split["test"].numpy() if kind == "test split" else np.arange(len(d)))
        except (DatasetError, DataError, ValueError) as e:
            raise ReplayError(f"{source}: {str(e).splitlines()[0]}") from None
        world_config = d.meta.get("world_config")
        if not world_config:
            raise ReplayError(f"{source}: meta.json has no world_config to rebuild the world from")
        for n, idx in select(d.mask, pool, cfg.transitions, rng).items():
            pre, post, act = d.obj_pre[idx][:, :n], d.obj_post[idx][:, :n], d.action[idx]
            mask = np.ones((len(idx), n), bool)
            rec = binarise(encode_fn, pre, post, act, mask, source=source)
            rec_keys = (state_keys(rec.pre_bits, rec.pre_rel), state_keys(rec.post_bits, rec.post_rel))
            t_pre, t_post = truth_state(pre, mask)[:2], truth_state(post, mask)[:2]
            truth_keys = (state_keys(*t_pre), state_keys(*t_post))
            op_exact = float(match_rows(ops, rec)["exact"].mean()) if ops is not None else None
            for noise in cfg.noise_mm:
                cache = raw / _cache_key(cfg, source, n, noise, idx)
                if cache.is_file():
                    z = np.load(cache)
                    rp, rq, valid = z["pre"], z["post"], z["valid"]
                else:
                    print(f"replaying {len(idx)} {n}-object transitions of {source} x {cfg.replays}, "
                          f"noise {noise:g} mm", file=sys.stderr)
                    rp, rq, valid = replay_all(pre, act, noise * 1e-3, cfg.replays, cfg.seed + 1000 * n,
                                               world_config, cfg.workers)
                    tmp = cache.with_suffix(".tmp.npz")
                    np.savez_compressed(tmp, pre=rp, post=rq, valid=valid)
                    tmp.replace(cache)
                S, R = valid.shape
                flat = lambda a: a.reshape(S * R, n, -1)
                rmask = np.ones((S * R, n), bool)
                rep = binarise(encode_fn, flat(rp), flat(rq), np.repeat(act, R, axis=0), rmask, source=source)
                learned = repeatability(*rec_keys, state_keys(rep.pre_bits, rep.pre_rel).reshape(S, R),
                                        state_keys(rep.post_bits, rep.post_rel).reshape(S, R), valid)
                tp, tq = truth_state(flat(rp), rmask)[:2], truth_state(flat(rq), rmask)[:2]
                truth = repeatability(*truth_keys, state_keys(*tp).reshape(S, R), state_keys(*tq).reshape(S, R), valid)
                rows.append({"source": kind, "data": source, "objects": n, "transitions": int(S), "noise_mm": noise,
                             "learned": learned, "truth": truth, "operators_exact": op_exact})
                print(f"{kind}, {n} objects, {noise:g} mm: learned agree {learned['agree']}, mode share "
                      f"{learned['mode_share']}; predicates agree {truth['agree']}", file=sys.stderr)
    meta = result_meta(PROG, argv)
    result = {"benchmark": "replay", "command": meta["command"], "config": asdict(cfg), "run": str(run_dir),
              "machine": meta["machine"], "git_head": meta["git_head"], "rows": rows,
              "seconds": time.perf_counter() - t0}
    out = Path(cfg.out)
    write_results(PROG, out, cfg.name, result, markdown(result))
    print(f"wrote {out / (cfg.name + '.json')} and .md", file=sys.stderr)
    return result


def _pct(v) -> str:
    return "-" if v is None else f"{100 * v:.1f}%"


def markdown(r: dict) -> str:
    c = r["config"]
    lines = ["# Replays: how repeatable is a transition's symbolic outcome?", "",
             f"Command: `{r['command']}`  ",
             f"Machine: {machine_text(r['machine'])}; code {r['git_head']}; {r['seconds']:.0f} s. Model `{r['run']}`"
             + (f", operators `{c['domain']}`" if c["domain"] else "") + ".", "",
             f"Each transition's recorded pre-state rebuilt in the simulator {c['replays']} times (block poses from the "
             "data, each block moved by Gaussian xy noise of the given std), the recorded action run again. "
             "Counted: valid replays whose encoded pre-state equals the recorded one. Agree = the encoded outcome "
             "equals the recorded outcome. Best possible = mean over transitions of the share of its outcomes "
             "(recorded + counted replays) that are its most frequent one: what a perfect predictor that sees the "
             "state only to within the noise could reach (optimistic with few replays). All agree = transitions "
             "whose outcomes are all the same.", "",
             "| source | objects | transitions | noise (mm) | same symbolic pre-state | learned symbols: agree "
             "| best possible | all agree | simulator predicates: agree | best possible | operators' exact match "
             "(recorded) |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for row in r["rows"]:
        L, T = row["learned"], row["truth"]
        lines.append(f"| {row['source']} | {row['objects']} | {row['transitions']} | {row['noise_mm']:g} | "
                     f"{_pct(L['same_pre'])} | {_pct(L['agree'])} | **{_pct(L['mode_share'])}** | "
                     f"{_pct(L['all_agree'])} | {_pct(T['agree'])} | {_pct(T['mode_share'])} | "
                     f"{_pct(row['operators_exact'])} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes): 0 done, 2 bad input (one line on stderr), 130 Ctrl-C."""
    return exit_code(PROG, _main, argv)


def _main(argv) -> int:
    try:
        cfg = parse(argv)
        run(cfg, argv)
    except ReplayError as e:
        print(f"benchmarks.replay: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
