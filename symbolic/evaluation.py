"""Scoring learned operators on held-out transitions, shared by the benchmarks.

- exact match of the predicted symbolic state, per transition (``match_rows``) and summarised
  (``summarise_rows``, ``exact_match_by_objects``): the whole state, the bits alone, the
  relations alone, whether an operator fired, the "nothing changes" baseline;
- the size of a learned domain (``domain_size``) and its extraction time (``extraction_time``);
- encoding transitions with a model, checked against the operators (``encode_transitions``);
- which transitions symbolic.extract held out of operator learning (``extraction_holdout``,
  checked by ``reproduced_holdout``) and whether a domain's stored symbols come from this
  model and data (``check_domain_symbols``), and from both the test-split transitions that
  neither the model nor the operators saw (``strict_holdout``);
- fresh transitions of scenes no model or operator saw (``fresh_transitions``).

Bad input is an ``InputError`` with a one-line message.
"""
from __future__ import annotations

import dataclasses
import json
import re
import sys
import time
from pathlib import Path

import numpy as np

from .dataset import SymbolicDataset
from .successor import exact_match, predict
from .symbols import ExistsLiteral


class InputError(ValueError):
    """Inputs that do not fit together (one line, for the user)."""


def _one_line(e: BaseException) -> str:
    return (str(e).strip().splitlines() or [type(e).__name__])[0]


# ------------------------------------------------------------------------------------------
# Exact match
# ------------------------------------------------------------------------------------------
def match_rows(ops, ds, ignore_offsets: bool = False) -> dict:
    """Per transition of a SymbolicDataset: which parts of the predicted post-state match.

    -> dict of (S,) bool arrays: exact, bits, rel, fired, unchanged (post == pre, the
    'nothing changes' baseline), (S,) int objects (real objects per transition), and the
    predicted post-state itself: predicted_bits (S, N, B), predicted_rel (S, H, N, N)."""
    b, r, fired = predict(ops, ds.pre_bits, ds.pre_rel, ds.action, ds.mask, ignore_offsets)
    bits_ok = (b == ds.post_bits).all(axis=(1, 2))
    rel_ok = (r == ds.post_rel).all(axis=(1, 2, 3))
    unchanged = (ds.pre_bits == ds.post_bits).all(axis=(1, 2)) & (ds.pre_rel == ds.post_rel).all(axis=(1, 2, 3))
    return {"exact": bits_ok & rel_ok, "bits": bits_ok, "rel": rel_ok, "fired": fired >= 0,
            "unchanged": unchanged, "objects": ds.mask.sum(axis=1), "predicted_bits": b, "predicted_rel": r}


def summarise_rows(rows: dict, select=None) -> dict:
    """Rates over the transitions in `select` (bool or index array; default all)."""
    idx = np.arange(len(rows["exact"])) if select is None else np.asarray(select)
    if idx.dtype == bool:
        idx = np.flatnonzero(idx)
    n = int(idx.size)
    if n == 0:
        return {"n": 0}
    rate = lambda a: float(a[idx].mean())
    fired = rows["fired"][idx]
    return {"n": n, "exact": rate(rows["exact"]), "bits_exact": rate(rows["bits"]),
            "rel_exact": rate(rows["rel"]), "fired": rate(rows["fired"]),
            "exact_when_fired": float(rows["exact"][idx][fired].mean()) if fired.any() else None,
            "exact_when_not_fired": float(rows["exact"][idx][~fired].mean()) if (~fired).any() else None,
            "no_change_baseline": rate(rows["unchanged"]),
            "exact_count": int(rows["exact"][idx].sum())}


def exact_match_by_objects(ops, ds, select=None) -> dict:
    """{object count: summarise_rows(...)} over the transitions in `select`."""
    rows = match_rows(ops, ds)
    keep = np.ones(len(rows["exact"]), bool) if select is None else _as_mask(select, len(rows["exact"]))
    return {int(n): summarise_rows(rows, keep & (rows["objects"] == n))
            for n in sorted(set(rows["objects"][keep].tolist()))}


def _as_mask(select, n: int) -> np.ndarray:
    select = np.asarray(select)
    if select.dtype == bool:
        return select
    m = np.zeros(n, bool)
    m[select] = True
    return m


# ------------------------------------------------------------------------------------------
# Domain size
# ------------------------------------------------------------------------------------------
def domain_size(ops, domain_dir: str | Path | None = None) -> dict:
    """Counts of the learned domain (from the OperatorSet) and, if known, its extraction time."""
    pre = sum(len(op.preconditions) for op in ops.operators)
    pre_exists = sum(isinstance(c, ExistsLiteral) for op in ops.operators for c in op.preconditions)
    eff = sum(len(op.effects) for op in ops.operators)
    lifted = [le for op in ops.operators for le in op.lifted_effects]
    lifted_cond = sum(len(le.condition) for le in lifted)
    lifted_eff = sum(len(le.effects) for le in lifted)
    out = {
        "predicates": ops.n_bits + ops.n_heads, "unary_predicates": ops.n_bits, "binary_predicates": ops.n_heads,
        "actions": len(ops), "action_groups": len(ops.groups),
        "precondition_literals": pre, "existential_preconditions": pre_exists,
        "effect_literals": eff, "lifted_effects": len(lifted),
        "lifted_condition_literals": lifted_cond, "lifted_effect_literals": lifted_eff,
        "total_literals": pre + eff + lifted_cond + lifted_eff,
        "support_total": sum(op.support for op in ops.operators),
        "mean_probability": float(np.mean([op.probability for op in ops.operators])) if len(ops) else None,
        "train_exact_match": ops.stats.get("train_exact_match"),
        "extract_heldout_exact_match": ops.stats.get("heldout_exact_match"),
    }
    if domain_dir is not None:
        d = Path(domain_dir)
        for name in ("domain.pddl", "domain_prob.pddl", "operators.json"):
            if (d / name).is_file():
                out[f"{name}_bytes"] = (d / name).stat().st_size
        out["extraction_time"] = extraction_time(d)
    return out


_TIME_KEY = re.compile(r"(second|time|wall|elapsed|duration)", re.I)
_TIME_MD = re.compile(r"(?:extraction|wall|took|elapsed|time)[^\n]*?(\d+(?:\.\d+)?)\s*(s|seconds|sec)\b", re.I)


def extraction_time(domain_dir: Path) -> dict:
    """Extraction time as recorded in config.json / report.md, else an estimate from file times.

    The estimate is config.json's mtime minus symbols.npz's mtime: operator learning and
    writing (binarisation, written before symbols.npz, is not in it)."""
    cfg = domain_dir / "config.json"
    if cfg.is_file():
        try:
            c = json.loads(cfg.read_text())
        except ValueError:
            c = {}
        stack = [("", c)]
        while stack:
            prefix, node = stack.pop()
            if isinstance(node, dict):
                for k, v in node.items():
                    if isinstance(v, dict):
                        stack.append((f"{prefix}{k}.", v))
                    elif _TIME_KEY.search(k) and isinstance(v, (int, float)) and not isinstance(v, bool):
                        return {"seconds": float(v), "source": f"config.json: {prefix}{k}"}
    rep = domain_dir / "report.md"
    if rep.is_file():
        with open(rep) as f:
            head = f.read(20000)
        m = _TIME_MD.search(head)
        if m:
            return {"seconds": float(m.group(1)), "source": f"report.md: {m.group(0).strip()[:80]}"}
    sym = domain_dir / "symbols.npz"
    if sym.is_file() and cfg.is_file():
        return {"seconds": None, "source": "not recorded",
                "estimate_seconds": round(cfg.stat().st_mtime - sym.stat().st_mtime, 1),
                "estimate_source": "mtime(config.json) - mtime(symbols.npz): operator learning + writing, "
                                   "binarisation excluded"}
    return {"seconds": None, "source": "not recorded"}


# ------------------------------------------------------------------------------------------
# Encoded transitions, the extraction's holdout, fresh transitions
# ------------------------------------------------------------------------------------------
def encode_transitions(encode_fn, obj_pre, obj_post, action, mask, ops, batch_size: int, source: str):
    """Encoded pre/post symbols (symbolic.extract.binarise), checked against the operator set;
    InputError where the data does not fit the model or the model not the operators."""
    from .extract import binarise

    try:
        ds = binarise(encode_fn, obj_pre, obj_post, action, mask, batch_size, source=source)
    except ValueError as e:
        raise InputError(_one_line(e)) from None
    except Exception as e:  # noqa: BLE001 - a shape mismatch inside the model etc.
        raise InputError(f"{source}: does not match the model ({type(e).__name__}: {_one_line(e)})") from None
    if (ds.n_bits, ds.n_heads) != (ops.n_bits, ops.n_heads):
        raise InputError(f"{source}: the model gives {ds.n_bits} bits / {ds.n_heads} heads, the domain has "
                         f"{ops.n_bits} / {ops.n_heads}: not the model the domain was extracted from")
    return ds


def extraction_holdout(domain_dir: Path, n_samples: int) -> tuple[np.ndarray | None, str]:
    """Indices of the transitions symbolic.extract held out of operator learning (its random
    `holdout` share, ``SymbolicDataset.split([holdout, 1 - holdout], default_rng(seed))``)."""
    try:
        c = json.loads((domain_dir / "config.json").read_text())
    except (OSError, ValueError):
        return None, "no readable config.json in the domain folder"
    h, seed = c.get("holdout"), c.get("seed", 0)
    if not isinstance(h, (int, float)) or not 0 < h < 1 or n_samples < 20:
        return None, f"extraction held nothing out (holdout {h!r})"
    perm = np.random.default_rng(seed).permutation(n_samples)
    return np.sort(perm[: int(round(h * n_samples))]), f"random {h:.0%} of the transitions (seed {seed})"


def reproduced_holdout(ops, domain_dir: Path, holdout: np.ndarray) -> dict:
    """The extraction's own held-out exact match recomputed on the share ``extraction_holdout``
    reproduced, next to the one it recorded: equal when the share is the one it held out."""
    held = SymbolicDataset.load(Path(domain_dir) / "symbols.npz").subset(holdout)
    return {"recomputed": exact_match(ops, held), "recorded": ops.stats.get("heldout_exact_match"),
            "n": int(held.n_samples), "recorded_n": ops.stats.get("heldout_samples")}


def check_domain_symbols(domain_dir: Path, ds_test, test_idx: np.ndarray, n_samples: int):
    """Do the domain's stored symbols (symbols.npz) equal ours at the test-split indices?
    Tells whether the domain was extracted with this model from this data (same order).
    -> (info dict, the stored symbols of the test split or None)."""
    path = domain_dir / "symbols.npz"
    if not path.is_file():
        return {"checked": False, "why": "no symbols.npz"}, None
    try:
        stored = SymbolicDataset.load(path)
    except ValueError as e:
        return {"checked": False, "why": _one_line(e)}, None
    if stored.n_samples != n_samples or stored.n_objects != ds_test.n_objects:
        return {"checked": True, "same": False,
                "why": f"symbols.npz has {stored.n_samples} samples x {stored.n_objects} objects, "
                       f"the data {n_samples} x {ds_test.n_objects}"}, None
    sub = stored.subset(test_idx)
    same = ((sub.pre_bits == ds_test.pre_bits).all(axis=(1, 2)) & (sub.pre_rel == ds_test.pre_rel).all(axis=(1, 2, 3))
            & (sub.post_bits == ds_test.post_bits).all(axis=(1, 2))
            & (sub.post_rel == ds_test.post_rel).all(axis=(1, 2, 3)) & (sub.action == ds_test.action).all(axis=1))
    frac = float(same.mean()) if same.size else float("nan")
    return {"checked": True, "same": bool(frac >= 0.999), "identical_fraction": frac}, sub


def strict_holdout(ops, domain_dir: Path, ds_test, test_idx: np.ndarray, n_samples: int) -> dict:
    """Which test-split transitions symbolic.extract also kept out of operator learning, so that
    neither the model nor the operators saw them. Known only when the domain's symbols.npz
    equals this encoding (``check_domain_symbols``: same model and data) and its config.json
    records the holdout (``extraction_holdout``, checked by ``reproduced_holdout``).
    -> {"mask": (T,) bool over the test split or None, "how": one sentence for the report,
    "notes": warnings for the report, "check": the symbols check, "stored": the domain's
    symbols of the test split or None, "reproduced": reproduced_holdout's dict or None}."""
    chk, stored = check_domain_symbols(domain_dir, ds_test, test_idx, n_samples)
    ext_hold, ext_how = extraction_holdout(domain_dir, n_samples)
    notes = []
    strict = None
    reproduced = None
    if ext_hold is not None and chk.get("same"):
        strict = np.isin(test_idx, ext_hold)
        reproduced = reproduced_holdout(ops, domain_dir, ext_hold)
        strict_how = (f"the test-split transitions that symbolic.extract also kept out of operator learning "
                      f"({ext_how}; the domain's symbols.npz equals this encoding, so it came from this model and "
                      f"data; the extraction's held-out exact match recomputed on the reproduced share: "
                      f"{_pct(reproduced['recomputed'])} over {reproduced['n']}, recorded {_pct(reproduced['recorded'])}).")
        if reproduced["recorded"] is not None and abs(reproduced["recomputed"] - reproduced["recorded"]) > 1e-9:
            notes.append("The reproduced extraction holdout does not give the extraction's recorded held-out exact "
                         "match: the strict columns may include transitions the operators were fit on.")
    elif ext_hold is None:
        strict_how = f"not available ({ext_how})."
    else:
        strict_how = ("not available: the domain's symbols.npz does not match this model's encoding of this data "
                      f"({chk.get('why', chk)}), so which transitions the operators saw is unknown.")
        notes.append("The domain does not seem to come from this run and data (or the model code changed since "
                     "the extraction): " + strict_how)
    return {"mask": strict, "how": strict_how, "notes": notes, "check": chk, "stored": stored, "reproduced": reproduced}


def _pct(v) -> str:
    return "-" if v is None else f"{100 * v:.1f}%"


def fresh_transitions(objects, samples: int, seed: int, folder: str | Path, workers: int = 1):
    """Collect (or reuse) `samples` fresh transitions per object count in `objects` with root
    seed `seed` into `folder` (perception.collect, fast fidelity; an incomplete collection
    there is resumed, a stale one redone); -> (TransitionData, folder, meta). InputError where
    the collection fails or its data cannot be read."""
    from perception.collect import CollectConfig, CollectError, collect
    from perception.dataset import DatasetError, load as load_perception, read_meta
    from perception.world import WorldConfig

    objects = tuple(sorted(set(objects)))
    folder = Path(folder)
    cc = CollectConfig(objects=objects, samples=samples, workers=workers, seed=seed,
                       out=str(folder), resume=True, fidelity="fast", progress=sys.stderr.isatty())
    world = dataclasses.asdict(WorldConfig(fidelity="fast"))
    meta = None
    if (folder / "meta.json").is_file():
        try:
            meta = read_meta(str(folder))
        except DatasetError:
            meta = None
    fresh = (meta is not None and meta.get("complete") and meta.get("config") == cc.identity()
             and meta.get("world_config") == world)
    if not fresh:
        stale = meta is not None and (meta.get("config") != cc.identity() or meta.get("world_config") != world)
        cc = dataclasses.replace(cc, resume=not stale, force=stale)
        print(f"collecting {samples} fresh transitions per object count {list(objects)} "
              f"(seed {seed}) into {folder}", file=sys.stderr)
        t0 = time.perf_counter()
        try:
            meta = collect(cc)
        except CollectError as e:
            raise InputError(f"fresh collection: {_one_line(e)}") from None
        print(f"collected in {time.perf_counter() - t0:.0f} s", file=sys.stderr)
    try:
        d = load_perception(str(folder))
    except (DatasetError, ValueError) as e:
        raise InputError(_one_line(e)) from None
    return d, folder, meta
