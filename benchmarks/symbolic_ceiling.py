"""How deterministic are symbolic transitions? The exact-match ceiling of any operator model.

    python -m benchmarks.symbolic_ceiling --data data/main [--run RUN] [--domain DOMAIN_DIR]
        [--out benchmarks/results]

benchmarks.symbolic asks learned operators to predict the *whole* next symbolic state. This
benchmark asks how well *anything* that sees only the current symbolic state and the action
can do. A lookup table is the most expressive such predictor: it maps the whole pre-state
(every bit and relation of every object, objects put in a canonical order: ?x, ?y, then the
others sorted by their symbols and their relations to ?x and ?y) and the offsets (g, r) to the
most frequent post-state seen with it. Fit on the training and validation episodes of
learning.data.load's split, scored on the test episodes whose key was seen ("covered"; a
table cannot generalise, so coverage falls with the number of objects). Its exact match on
the covered transitions estimates the share of transitions that are a deterministic function
of the symbolic state, i.e. what an operator set over the same symbols can reach there (it can
do better only where the table's estimate is noisy, on keys seen a few times, by pooling
similar states). The learned operators (DOMAIN_DIR/operators.json) are scored on the same transitions.

The same table is fit on the simulator's own predicates (perception.predicates: long,
on_table, upright per block; on(x, y) per pair), predicting the next state of those
predicates, once from them alone and once with two finer relations added to the key:
aligned_y(x, y) and offset_neighbour(x, y) (y's centre one action offset, 7.5 cm, from x's
along y, within 3 cm, and within 3 cm in x; symbolic.grounding.truth_state). They tell how
much of the remaining non-determinism lies in the physics at this granularity rather than in
the learned symbols (benchmarks.replay measures the physics' own repeatability directly).
Then the learned operators' exact match as a function of the amount of data (operators
learned from 1/8, 1/4, 1/2 and all of the fit transitions: data_size_curve). Last, for the
objects an action neither grasps nor releases on: how far they moved and how often one of
their bits changed (bystander_stability). With --domain, where the operators' wrong
predictions are wrong (error_breakdown: atoms by the roles of their objects).

Writes OUT/symbolic_ceiling.json and .md. Bad input: one line, exit 2.
"""
from __future__ import annotations

import sys
import time
from collections import Counter, defaultdict
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from benchmarks.common import add_allow_dirty, check_out, machine_text, result_meta, write_results
from common.cli import Parser, exit_code
from symbolic.evaluation import match_rows
from symbolic.grounding import truth_state

PROG = "benchmarks.symbolic_ceiling"

WELL_SEEN = 20  # a key fit on at least this many transitions has a well-estimated majority outcome


@dataclass
class Config:
    data: str = ""                  # transition data (perception.collect) the model was trained on
    run: str | None = None          # training run with model.pt (default: default_model/)
    domain: str | None = None       # symbolic.extract folder whose operators are scored (optional)
    out: str = "benchmarks/results"  # results folder


def parse(argv=None) -> Config:
    p = Parser(prog=PROG, description=__doc__.split("\n")[0])
    p.add_argument("--data", required=True, help="transition data folder")
    p.add_argument("--run", help="training run folder (default: the embedded default_model/)")
    p.add_argument("--domain", help="symbolic.extract output whose operators are scored on the same transitions")
    p.add_argument("--out", default=Config.out, help="results folder")
    add_allow_dirty(p)
    a = vars(p.parse_args(argv))
    allow_dirty = a.pop("allow_dirty")
    check_out(PROG, a["out"], allow_dirty)
    return Config(**a)


# ------------------------------------------------------------------------------------------
# The lookup table
# ------------------------------------------------------------------------------------------
def canonical_order(bits: np.ndarray, rel: np.ndarray, real: np.ndarray, x: int, y: int) -> list:
    """?x, ?y, then the other real objects sorted by (their bits, relations with ?x and ?y, self-relations).

    bits (N, B), rel (H, N, N) of one state; a stable sort, so ties keep index order."""
    others = [i for i in np.flatnonzero(real) if i not in (x, y)]
    sig = lambda i: np.concatenate([bits[i], rel[:, i, x], rel[:, x, i], rel[:, i, y], rel[:, y, i],
                                    rel[:, i, i]]).astype(np.uint8).tobytes()
    return [x, y] + sorted(others, key=sig)


def state_bytes(bits: np.ndarray, rel: np.ndarray, order: list) -> bytes:
    o = np.asarray(order)
    return np.packbits(bits[o]).tobytes() + b"|" + np.packbits(rel[:, o][:, :, o]).tobytes()


def keys_and_values(pre_bits, pre_rel, post_bits, post_rel, action, mask, key_rel=None):
    """Per transition: key (object count, offsets, canonical pre-state) and value (post-state, same order).

    key_rel (S, H', N, N), optional: extra relations that enter the key (and the ordering) only."""
    keys, values = [], []
    for s in range(len(mask)):
        x, g, y, r = (int(v) for v in action[s])
        krel = pre_rel[s] if key_rel is None else np.concatenate([pre_rel[s], key_rel[s]])
        order = canonical_order(pre_bits[s], krel, mask[s], x, y)
        keys.append(bytes([len(order), g + 1, r + 1]) + state_bytes(pre_bits[s], krel, order))
        values.append(state_bytes(post_bits[s], post_rel[s], order))
    return keys, values


def lookup_ceiling(keys, values, fit_idx, test_idx, min_seen: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """-> (covered (T,), correct (T,)) bool over test_idx: the key was seen at least min_seen
    times in fit_idx, and the most frequent value seen with it (ties: the first seen) is the
    test transition's value. A key seen a few times estimates its most frequent outcome
    poorly, so min_seen > 1 gives a less pessimistic (and less covering) estimate."""
    table: dict = defaultdict(Counter)
    for i in fit_idx:
        table[keys[i]][values[i]] += 1
    covered = np.zeros(len(test_idx), bool)
    correct = np.zeros(len(test_idx), bool)
    for t, i in enumerate(test_idx):
        c = table.get(keys[i])
        if c and sum(c.values()) >= min_seen:
            covered[t] = True
            correct[t] = c.most_common(1)[0][0] == values[i]
    return covered, correct


DATA_SHARES = (0.125, 0.25, 0.5, 1.0)


def data_size_curve(ds, keys, values, fit_idx, test_idx, objects, shares=DATA_SHARES, seed: int = 0) -> list:
    """Operators learned (symbolic.operators defaults) from a random share of the fit
    transitions, scored on the test transitions; with the lookup table's coverage at that
    share. Exact match that still grows with the data says more data would move it."""
    from symbolic.learn import learn_operators

    rng = np.random.default_rng(seed)
    order = rng.permutation(fit_idx)
    test_ds = ds.subset(test_idx)
    rows = []
    for share in shares:
        part = np.sort(order[: max(1, int(round(share * len(order))))])
        ops = learn_operators(ds.subset(part))
        exact = match_rows(ops, test_ds)["exact"]
        covered, _ = lookup_ceiling(keys, values, part, test_idx)
        for n in sorted(set(objects.tolist())):
            sel = objects == n
            rows.append({"share": share, "fit_transitions": int(len(part)), "objects": int(n), "operators": len(ops),
                         "exact": rate(exact[sel]), "covered": rate(covered[sel])})
    return rows


DISPLACEMENT_BINS_M = (0.0, 1e-4, 1e-3, 5e-3, 2e-2, np.inf)


def bystander_stability(obj_pre, obj_post, pre_bits, post_bits, action, mask) -> list:
    """For the objects an action neither grasps nor releases on: how far they moved (centre
    displacement) and how often one of their bits changed, per displacement bin. The symbols
    are a function of the pose, so a block that did not move cannot change a bit; the ones
    that change are the blocks that moved (riding on the lifted one, pushed, fallen)."""
    S, N = mask.shape
    idx = np.arange(N)[None, :]
    bystander = mask & (idx != action[:, :1]) & (idx != action[:, 2:3])  # (S, N)
    moved = np.linalg.norm(obj_post[..., 2:5] - obj_pre[..., 2:5], axis=-1)  # (S, N) m
    flipped = (pre_bits != post_bits).any(-1)  # (S, N)
    rows = []
    for lo, hi in zip(DISPLACEMENT_BINS_M[:-1], DISPLACEMENT_BINS_M[1:]):
        sel = bystander & (moved >= lo) & (moved < hi)
        rows.append({"from_m": lo, "to_m": None if np.isinf(hi) else hi, "objects": int(sel.sum()),
                     "share": float(sel.sum() / max(bystander.sum(), 1)), "bit_change_rate": rate(flipped[sel])})
    return rows


def error_breakdown(pred_bits, pred_rel, post_bits, post_rel, obj_pre, obj_post, action, mask, objects) -> list:
    """Where the operators' wrong predictions are wrong, per object count: wrong relation atoms
    by the roles of their two objects (among ?x and ?y, one of them with another object,
    among the others; an object's self-relation r(o, o) counts with o), wrong bits by role,
    and how many wrong transitions had a bystander (neither ?x nor ?y) move more than 2 cm
    (riding along, pushed, fallen)."""
    S, N = mask.shape
    idx = np.arange(N)[None, :]
    involved = (idx == action[:, :1]) | (idx == action[:, 2:3])  # (S, N) ?x or ?y
    bystander = mask & ~involved
    moved = np.linalg.norm(obj_post[..., 2:5] - obj_pre[..., 2:5], axis=-1) > 0.02  # (S, N)
    rel_wrong = (pred_rel != post_rel).any(1)  # (S, N, N)
    bit_wrong = (pred_bits != post_bits).any(-1) & mask  # (S, N)
    wrong = rel_wrong.any((1, 2)) | bit_wrong.any(1)  # (S,)
    n_inv = involved[:, :, None].astype(int) + involved[:, None, :]  # (S, N, N): 2 x-y, 1 with other, 0 others
    bystander_moved = (bystander & moved).any(1)  # (S,)
    rows = []
    for n in sorted(set(objects.tolist())):
        sel = objects == n
        atoms = {k: int((rel_wrong & (n_inv == v))[sel].sum()) for k, v in (("xy", 2), ("x_or_y_other", 1), ("others", 0))}
        rows.append({"objects": int(n), "n": int(sel.sum()), "wrong": rate(wrong[sel]),
                     "wrong_atoms": atoms, "wrong_bits_involved": int((bit_wrong & involved)[sel].sum()),
                     "wrong_bits_bystander": int((bit_wrong & bystander)[sel].sum()),
                     "wrong_only_bystanders": int((wrong & ~(rel_wrong & (n_inv > 0)).any((1, 2))
                                                   & ~(bit_wrong & involved).any(1))[sel].sum()),
                     "bystander_moved": rate(bystander_moved[sel]),
                     "wrong_when_bystander_moved": rate(wrong[sel & bystander_moved]),
                     "wrong_when_no_bystander_moved": rate(wrong[sel & ~bystander_moved]),
                     "wrong_transitions": int(wrong[sel].sum()),
                     "wrong_with_bystander_moved": int((wrong & bystander_moved)[sel].sum())})
    return rows


# ------------------------------------------------------------------------------------------
def rate(a: np.ndarray):
    return float(a.mean()) if a.size else None


def run(cfg: Config, argv=None) -> dict:
    from learning.data import DataError, load
    from learning.default import run_or_default
    from symbolic.extract import binarise, domain_reading, load_encoder
    from symbolic.operators import OperatorSet

    t0 = time.perf_counter()
    run_dir = run_or_default(cfg.run)
    if cfg.domain and not (Path(cfg.domain) / "operators.json").is_file():
        raise CeilingError(f"{cfg.domain}: no operators.json (a symbolic.extract output folder)")
    domain_ops = OperatorSet.load(Path(cfg.domain) / "operators.json") if cfg.domain else None
    reading = domain_reading(domain_ops) if domain_ops is not None else ()
    encode_fn = load_encoder(run_dir, *reading)  # ExtractError: no checkpoint; scenes read as the domain's were
    try:
        data = load([cfg.data])
    except DataError as e:
        raise CeilingError(str(e)) from None
    np_ = lambda t: t.numpy()
    obj_pre, obj_post, action, mask = np_(data.obj_pre), np_(data.obj_post), np_(data.action), np_(data.mask)
    print(f"encoding {len(mask)} transitions", file=sys.stderr)
    ds = binarise(encode_fn, obj_pre, obj_post, action, mask, source=str(cfg.data))
    fit_idx = np.concatenate([np_(data.split["train"]), np_(data.split["val"])])
    test_idx = np_(data.split["test"])
    objects = mask.sum(1)[test_idx]
    ops = None
    if cfg.domain:
        ops = domain_ops
        test = ds.subset(test_idx)
        matched = match_rows(ops, test)
        op_exact = matched["exact"]
        errors = error_breakdown(matched["predicted_bits"], matched["predicted_rel"], test.post_bits,
                                 test.post_rel, obj_pre[test_idx],
                                 obj_post[test_idx], action[test_idx], mask[test_idx], objects)

    print("ground-truth predicates", file=sys.stderr)
    t_bits, t_rel, t_fine = truth_state(obj_pre, mask)
    n_bits, n_rel, _ = truth_state(obj_post, mask)
    variants = {
        "learned symbols": dict(pre_bits=ds.pre_bits, pre_rel=ds.pre_rel, post_bits=ds.post_bits, post_rel=ds.post_rel),
        "simulator predicates": dict(pre_bits=t_bits, pre_rel=t_rel, post_bits=n_bits, post_rel=n_rel),
        "simulator predicates + aligned_y, offset_neighbour in the key":
            dict(pre_bits=t_bits, pre_rel=t_rel, post_bits=n_bits, post_rel=n_rel, key_rel=t_fine),
    }
    rows = []
    for name, arrays in variants.items():
        print(f"lookup table: {name}", file=sys.stderr)
        keys, values = keys_and_values(action=action, mask=mask, **arrays)
        if name == "learned symbols":
            keys_learned, values_learned = keys, values
        covered, correct = lookup_ceiling(keys, values, fit_idx, test_idx)
        well, well_correct = lookup_ceiling(keys, values, fit_idx, test_idx, min_seen=WELL_SEEN)
        for n in sorted(set(objects.tolist())):
            sel = objects == n
            row = {"state": name, "objects": int(n), "n": int(sel.sum()), "distinct_keys_fit":
                   len({keys[i] for i in fit_idx if mask[i].sum() == n}),
                   "covered": rate(covered[sel]), "ceiling_on_covered": rate(correct[sel & covered]),
                   "well_seen": rate(well[sel]), "ceiling_on_well_seen": rate(well_correct[sel & well])}
            if name == "learned symbols" and ops is not None:
                row["operators_on_covered"] = rate(op_exact[sel & covered])
                row["operators_on_well_seen"] = rate(op_exact[sel & well])
                row["operators_all"] = rate(op_exact[sel])
            rows.append(row)
    print("data-size curve", file=sys.stderr)
    curve = data_size_curve(ds, keys_learned, values_learned, fit_idx, test_idx, objects)
    stability = bystander_stability(obj_pre, obj_post, ds.pre_bits, ds.post_bits, action, mask)
    meta = result_meta(PROG, argv)
    result = {"benchmark": "symbolic_ceiling", "command": meta["command"], "config": asdict(cfg), "run": run_dir,
              "machine": meta["machine"], "git_head": meta["git_head"], "fit_transitions": int(len(fit_idx)),
              "test_transitions": int(len(test_idx)), "rows": rows, "data_size_curve": curve,
              "bystanders": stability, "errors": errors if ops is not None else None, "seconds": time.perf_counter() - t0}
    out = Path(cfg.out)
    write_results(PROG, out, "symbolic_ceiling", result, markdown(result))
    print(f"wrote {out / 'symbolic_ceiling.json'} and .md", file=sys.stderr)
    return result


def markdown(r: dict) -> str:
    pct = lambda v: "-" if v is None else f"{100 * v:.1f}%"
    lines = ["# Exact-match ceiling: how deterministic are symbolic transitions?", "",
             f"Command: `{r['command']}`  ", f"Machine: {machine_text(r['machine'])}; code {r['git_head']}; "
             f"{r['seconds']:.0f} s. Run `{r['run']}`.", "",
             f"A lookup table from (whole canonical pre-state, offsets) to the most frequent post-state, fit on "
             f"{r['fit_transitions']} transitions (training + validation episodes), scored on the "
             f"{r['test_transitions']} test-episode transitions whose key it has seen (covered). Its exact match "
             "there bounds what any operator model over the same state can reach on those transitions.", "",
             f"Well seen: keys fit on at least {WELL_SEEN} transitions, whose most frequent outcome is well "
             "estimated (a key seen once or twice makes the table look less deterministic than the world is).", "",
             "| state | objects | test n | covered | ceiling (covered) | learned operators (covered) "
             f"| well seen (>= {WELL_SEEN}) | ceiling (well seen) | learned operators (well seen) "
             "| learned operators (all) |", "|---|---|---|---|---|---|---|---|---|---|"]
    for row in r["rows"]:
        lines.append(f"| {row['state']} | {row['objects']} | {row['n']} | {pct(row['covered'])} | "
                     f"**{pct(row['ceiling_on_covered'])}** | {pct(row.get('operators_on_covered'))} | "
                     f"{pct(row['well_seen'])} | **{pct(row['ceiling_on_well_seen'])}** | "
                     f"{pct(row.get('operators_on_well_seen'))} | {pct(row.get('operators_all'))} |")
    curve = r["data_size_curve"]
    counts = sorted({c["objects"] for c in curve})
    lines += ["", "Operators learned (symbolic.extract's defaults) from a random share of the fit transitions, "
                  "exact match on the test transitions (and the share of test states the table has seen):", "",
              "| fit transitions | operators | " + " | ".join(f"{n} objects" for n in counts) + " |",
              "|---|---|" + "---|" * len(counts)]
    for share in sorted({c["share"] for c in curve}):
        cs = {c["objects"]: c for c in curve if c["share"] == share}
        first = next(iter(cs.values()))
        lines.append(f"| {first['fit_transitions']} | {first['operators']} | " + " | ".join(
            f"{pct(cs[n]['exact'])} ({pct(cs[n]['covered'])} seen)" for n in counts) + " |")
    lines += ["", "Objects the action neither grasps nor releases on (all transitions): how far they moved and how "
                  "often one of their learned bits changed:", "",
              "| centre displacement | objects | share | some bit changed |", "|---|---|---|---|"]
    cm = lambda m: f"{100 * m:g} cm"
    for b in r["bystanders"]:
        span = f">= {cm(b['from_m'])}" if b["to_m"] is None else f"{cm(b['from_m'])} - {cm(b['to_m'])}"
        lines.append(f"| {span} | {b['objects']} | {pct(b['share'])} | {pct(b['bit_change_rate'])} |")
    if r.get("errors"):
        lines += ["", "Where the learned operators are wrong (test transitions): wrong relation atoms by the roles of "
                      "their two objects, wrong bits, and the wrong transitions in which a bystander (neither ?x nor ?y) "
                      "moved more than 2 cm:", "",
                  "| objects | wrong | wrong atoms among ?x and ?y / between one of them and another object / among the "
                  "others (self-relations included) | wrong bits: ?x, ?y / "
                  "others | wrong with errors only among others | a bystander moved > 2 cm | wrong when one did "
                  "| wrong when none did | wrong transitions with a bystander moved |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for e in r["errors"]:
            a = e["wrong_atoms"]
            lines.append(f"| {e['objects']} | {pct(e['wrong'])} | {a['xy']} / {a['x_or_y_other']} / {a['others']} | "
                         f"{e['wrong_bits_involved']} / {e['wrong_bits_bystander']} | {e['wrong_only_bystanders']} | "
                         f"{pct(e['bystander_moved'])} | {pct(e['wrong_when_bystander_moved'])} | "
                         f"{pct(e['wrong_when_no_bystander_moved'])} | {e['wrong_with_bystander_moved']} of "
                         f"{e['wrong_transitions']} |")
    return "\n".join(lines) + "\n"


class CeilingError(Exception):
    """A one-line, user-facing error (exit 2)."""


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes): 0 done, 2 bad input (one line on stderr), 130 Ctrl-C."""
    return exit_code(PROG, _main, argv)


def _main(argv) -> int:
    from symbolic.extract import ExtractError

    cfg = parse(argv)
    try:
        r = run(cfg, argv)
    except (CeilingError, ExtractError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    for row in r["rows"]:
        if row["state"] == "learned symbols":
            pct = lambda v: "-" if v is None else f"{v:.1%}"
            print(f"{row['objects']} objects: lookup ceiling {pct(row['ceiling_on_covered'])} on the "
                  f"{pct(row['covered'])} of test transitions whose state was seen")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
