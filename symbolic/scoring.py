"""Score one learned domain: exact match of the predicted symbolic state on held-out
transitions, the domain's size, and what its symbols mean (grounding). What
benchmarks.symbolic reports and benchmarks.symbol_training scores every run with.

``score_domain(ScoreConfig(run, domain, data, ...))`` loads the model (RUN/model.pt), the
operators (DOMAIN/operators.json) and the data, and returns the scores (a JSON-able dict):

- exact match per object count on the data's test split (learning.data.load's 80/10/10 of
  the episodes), with the "strict" share also held out of operator learning where the domain
  allows it to be reproduced (``symbolic.evaluation.strict_holdout``), and on fresh
  transitions of larger scenes (collected once, cached in ``fresh_dir``);
- the domain's size (``symbolic.evaluation.domain_size``);
- the grounding of every symbol against the simulator's predicates over the evaluated
  pre-states (``symbolic.grounding``).

Bad input (a missing folder, a model, domain and data that do not fit together) is an
``InputError`` with a one-line message.
"""
from __future__ import annotations

import json
import os
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .evaluation import (InputError, domain_size, encode_transitions, exact_match_by_objects, fresh_transitions,
                         match_rows, strict_holdout, summarise_rows)
from .grounding import BINARY, UNARY, ground_truth, grounding, stack_states

TARGETS = {2: 0.95, 3: 0.95, 4: 0.95, 5: 0.90, 6: 0.90}  # issue 4, exact match of the whole state


@dataclass
class ScoreConfig:
    run: str                          # training run folder (model.pt)
    domain: str                       # symbolic.extract's domain folder (operators.json)
    data: str                         # the transition data the model was trained on (its test split is used)
    fresh_objects: tuple = (5, 6)     # object counts collected freshly (empty: none)
    fresh_samples: int = 500          # fresh transitions per object count
    fresh_seed: int = 9000            # root seed of the fresh collection
    fresh_dir: str | None = None      # cache of the fresh transitions (needed with fresh_objects)
    workers: int = 1                  # collection workers for the fresh transitions
    batch_size: int = 4096            # encoding batch


def fresh_folder(root, objects, samples: int, seed: int) -> Path:
    """The default cache of a fresh collection under `root`: ROOT/raw/symbolic_fresh/n5-6_s500_seed9000."""
    objects = sorted(set(objects))
    return Path(root) / "raw" / "symbolic_fresh" / f"n{'-'.join(map(str, objects))}_s{samples}_seed{seed}"


def _one_line(e: BaseException) -> str:
    return (str(e).strip().splitlines() or [type(e).__name__])[0]


def _read_json(path: Path):
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


def _pct(v) -> str:
    return "-" if v is None else f"{100 * v:.1f}%"


def load_inputs(run, domain, data):
    """-> (encode_fn, ops, data: learning.data.Data); InputError on bad input."""
    for flag, path in (("--run", run), ("--domain", domain), ("--data", data)):
        if not Path(path).is_dir():
            raise InputError(f"{flag} {path}: no such folder")
    from learning.data import DataError, load as load_data

    from .extract import ExtractError, domain_reading, load_encoder
    from .operators import OperatorSet

    try:
        encode_fn = load_encoder(run)
        ops = OperatorSet.load(Path(domain) / "operators.json")
        reading = domain_reading(ops)
        if reading[0] != "absolute":  # scenes read as the domain's atoms were (the model loaded again)
            encode_fn = load_encoder(run, *reading)
    except ExtractError as e:
        raise InputError(str(e)) from None
    except ValueError as e:
        raise InputError(_one_line(e)) from None
    try:
        loaded = load_data(data)
    except (DataError, ValueError) as e:
        raise InputError(_one_line(e)) from None
    return encode_fn, ops, loaded


def fresh_data(cfg: ScoreConfig, data_meta: dict):
    """Collect (or reuse) the fresh transitions; -> (TransitionData, folder, meta). Refused
    when they would repeat training scenes (the data's seed and object counts)."""
    objects = tuple(sorted(set(cfg.fresh_objects)))
    train_objects = set(int(n) for n in data_meta.get("objects", []) or [])
    if data_meta.get("seed") == cfg.fresh_seed and train_objects & set(objects):
        raise InputError(f"--fresh-seed {cfg.fresh_seed} is the data's seed and it has {sorted(train_objects & set(objects))}"
                         f"-object scenes: the fresh transitions would repeat training scenes")
    if cfg.fresh_dir is None:
        raise InputError("fresh transitions need a cache folder (fresh_dir)")
    return fresh_transitions(objects, cfg.fresh_samples, cfg.fresh_seed, Path(cfg.fresh_dir), cfg.workers)


def score_domain(cfg: ScoreConfig) -> dict:
    """-> {"inputs", "split", "exact_match" (rows per object count and source),
    "exact_match_all", "exact_match_stored_symbols", "targets", "domain" (size), "grounding",
    "fresh", "notes"}; progress lines on stderr."""
    notes = []
    encode_fn, ops, data = load_inputs(cfg.run, cfg.domain, cfg.data)
    domain_dir = Path(cfg.domain)
    S = len(data)
    test = data.split["test"].numpy()
    np_ = lambda t: t.numpy()  # noqa: E731
    meta = data.metas[0] if data.metas else {}
    print(f"encoding the test split: {len(test)} of {S} transitions", file=sys.stderr)
    ds_test = encode_transitions(encode_fn, np_(data.obj_pre)[test], np_(data.obj_post)[test],
                                 np_(data.action)[test], np_(data.mask)[test], ops, cfg.batch_size, str(cfg.data))
    # which test transitions were also held out of operator learning
    held = strict_holdout(ops, domain_dir, ds_test, test, S)
    strict, chk, stored, reproduced, strict_how = (held[k] for k in ("mask", "check", "stored", "reproduced", "how"))
    notes += held["notes"]
    run_cfg = _read_json(Path(cfg.run) / "config.json") or {}
    trained_on = (run_cfg.get("train") or {}).get("data") or (run_cfg.get("data") or {}).get("sources")
    if trained_on and all(os.path.realpath(p) != os.path.realpath(cfg.data) for p in trained_on):
        notes.append(f"The run was trained on {trained_on}, not on {cfg.data}: the test split of {cfg.data} "
                     "may not be held out from the model.")

    print(f"applying {len(ops)} operators", file=sys.stderr)
    rows = match_rows(ops, ds_test)
    table = []
    for n in sorted(set(rows["objects"].tolist())):
        sel = rows["objects"] == n
        row = {"objects": int(n), "source": "data test split", **summarise_rows(rows, sel)}
        if strict is not None:
            row["strict"] = summarise_rows(rows, sel & strict)
        table.append(row)
    all_rows = {"test_split": summarise_rows(rows)}
    stored_match = None
    if stored is not None and not chk.get("same"):
        # diagnostic: the operators on the symbols they were learned from (the domain's own encoding)
        stored_match = {str(k): v for k, v in exact_match_by_objects(ops, stored).items()}
        notes.append("Exact match on the domain's stored symbols of the same test-split transitions (its own "
                     "encoding, not this model's): " + ", ".join(
                         f"{k} objects {_pct(v.get('exact'))} (n={v['n']})" for k, v in stored_match.items()))
    if strict is not None:
        all_rows["strict"] = summarise_rows(rows, strict)

    # grounding states: the test split's pre-states (+ the fresh ones below)
    g_states = [(np_(data.obj_pre)[test], np_(data.mask)[test], ds_test.pre_bits, ds_test.pre_rel, "test split")]
    fresh_info = None
    if cfg.fresh_objects:
        fd, folder, fmeta = fresh_data(cfg, meta)
        fobj_pre, fobj_post = np.asarray(fd.obj_pre), np.asarray(fd.obj_post)
        fmask, fact = np.asarray(fd.mask, bool), np.asarray(fd.action)
        print(f"encoding {len(fmask)} fresh transitions", file=sys.stderr)
        ds_fresh = encode_transitions(encode_fn, fobj_pre, fobj_post, fact, fmask, ops, cfg.batch_size, str(folder))
        frows = match_rows(ops, ds_fresh)
        for n in sorted(set(frows["objects"].tolist())):
            sel = frows["objects"] == n
            s = summarise_rows(frows, sel)
            table.append({"objects": int(n), "source": "fresh (never seen)", **s, "strict": s})
        all_rows["fresh"] = summarise_rows(frows)
        g_states.append((fobj_pre, fmask, ds_fresh.pre_bits, ds_fresh.pre_rel, "fresh"))
        fresh_info = {"folder": str(folder), "objects": list(sorted(set(cfg.fresh_objects))),
                      "samples_per_count": cfg.fresh_samples, "seed": cfg.fresh_seed,
                      "world_config": (fmeta or {}).get("world_config"),
                      "collect_seconds": sum(r.get("wall_seconds", 0) for r in (fmeta or {}).get("runs", []))}
        if (fmeta or {}).get("world_config") != meta.get("world_config"):
            notes.append("The fresh transitions were collected with the current world configuration, which differs "
                         f"from the data's (data: {meta.get('world_config')}; fresh: {(fmeta or {}).get('world_config')}).")
    for row in table:
        row["target"] = TARGETS.get(row["objects"], 0.90)
        row["meets_target"] = bool(row.get("n") and row["exact"] >= row["target"])

    print("grounding", file=sys.stderr)
    obj_g, mask_g, bits_g, rel_g = stack_states([x[:4] for x in g_states])
    tu, tb = ground_truth(obj_g, mask_g)
    scores = grounding(bits_g, rel_g, mask_g, tu, tb)
    return {
        "inputs": {"run": cfg.run, "domain": cfg.domain, "data": cfg.data, "run_trained_on": trained_on,
                   "model": run_cfg.get("model"), "domain_config": _read_json(domain_dir / "config.json")},
        "split": {"how": ("the test split of learning.data.load (80/10/10 of the episodes, permutation seeded with the "
                          f"data's meta seed {meta.get('seed')!r}): episodes the model never trained on; the operators "
                          "were fit on a random share of all transitions and saw most of these."),
                  "strict_how": strict_how, "extraction_holdout_check": reproduced, "test_transitions": int(len(test)),
                  "test_episodes": int(len(np.unique(np_(data.episode)[test]))), "data_transitions": S,
                  "domain_symbols_check": chk},
        "exact_match": table, "exact_match_all": all_rows, "exact_match_stored_symbols": stored_match,
        "targets": {str(k): v for k, v in TARGETS.items()},
        "domain": domain_size(ops, domain_dir),
        "grounding": {"states": int(len(mask_g)), "sources": ", ".join(f"{x[4]} ({len(x[1])})" for x in g_states),
                      "predicates": {"unary": list(UNARY), "binary": list(BINARY)},
                      "truth_rates": {k: float(v[mask_g].mean()) for k, v in tu.items()},
                      "scores": scores},
        "fresh": fresh_info, "notes": notes,
    }
