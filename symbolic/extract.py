"""From a trained model and a transition dataset to symbols, operators and PDDL.

    python -m symbolic.extract --run runs/NAME --data data/NAME --out domains/NAME \\
        [--max-depth D] [--min-support K] [--holdout 0.1] [--seed 0]

Writes to OUT: symbols.npz (the symbolic dataset), operators.json, domain.pddl,
domain_prob.pddl (PPDDL), report.md and config.json (the configuration it ran with).
Exit codes (common.exit_codes): 0 written; 2 bad input; 3 no operator learned; 130 Ctrl-C.

The model-dependent part is small and separate: ``load_encoder(run)`` turns the checkpoint
into ``encode_fn(features, mask, action) -> (bits, rel)`` (``learning.checkpoint.load_model``
and ``learning.symbols.encode``: deterministic symbols, a bit is on when its logit is
positive; the action is needed by models whose inputs are relative to the grasped object), and
``binarise`` only ever sees that function. ``load_transitions(dir)`` reads the transitions with
``perception.dataset.load`` (obj_pre, obj_post (S, N, F), action (S, 4), mask (S, N)).
"""
from __future__ import annotations

import contextlib
import json
import math
import os
import sys
import time
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Callable

import numpy as np

from common.cli import Parser, exit_code
from common.exit_codes import BAD_INPUT, FAILED, INTERRUPTED, NO_PLAN, OK

from .dataset import SymbolicDataset
from .operators import LIFTED_POST_CLASSES, LearnConfig, OperatorSet, exact_match, learn_operators, write_text_atomic
from .pddl import write_domain, write_prob_domain


PROG = "symbolic.extract"


@dataclass
class ExtractConfig:
    run: str
    data: str
    out: str
    max_depth: int | None = 10
    min_support: int = 5
    min_gain: float = 1e-3
    min_probability: float = 0.0
    merge_kinds: bool = True
    merge_tolerance: float = 0.01
    exists_bit_features: bool = False
    exists_negated_features: bool = False
    others_in_class: bool = False
    lifted_post_classes: str = "none"  # which of the object and pair trees classify post-state values
    reliability_depth: int = 0
    reliability_min_support: int = 50
    holdout: float = 0.1      # share of transitions kept out of learning to measure exact match
    pair_reading: str = "absolute"  # how the relation heads read a pair (learning.models); recorded
                              # in the domain, so that planning reads scenes the same way
    pair_cap: float | None = None  # "capped" / "topped": the lower / upper object's highest height
                              # read as it stands (None: the model's)
    batch_size: int = 4096
    seed: int = 0
    progress: bool = True


class ExtractError(Exception):
    """A user-facing, one-line error; ``code`` is the exit status (common.exit_codes)."""

    def __init__(self, message: str, code: int = BAD_INPUT):
        super().__init__(message)
        self.code = code


EncodeFn = Callable[[np.ndarray, np.ndarray, np.ndarray], tuple]


# ------------------------------------------------------------------------------------------
# Model- and data-dependent part
# ------------------------------------------------------------------------------------------
def load_encoder(run_dir: str | Path, pair_reading: str = "absolute", pair_cap: float | None = None) -> EncodeFn:
    """``encode_fn(features, mask, action) -> (bits, rel)`` from the checkpoint RUN/model.pt."""
    path = Path(run_dir) / "model.pt"
    if not path.is_file():
        raise ExtractError(f"{run_dir}: no checkpoint (expected {path})")
    try:
        from learning.checkpoint import load_model, set_pair_reading
        from learning.symbols import encode
    except ImportError as e:
        raise ExtractError(f"cannot import the model code ({e})") from None
    try:
        model, _meta = load_model(path)
    except ValueError as e:  # CheckpointError: one line naming the file
        raise ExtractError(str(e)) from None
    try:
        set_pair_reading(model, pair_reading, pair_cap)  # None: the model's height
    except ValueError as e:
        raise ExtractError(f"{run_dir}: {e}") from None
    from learning.checkpoint import fingerprint

    def encode_fn(features, mask, action):
        return encode(model, features, mask, action)

    encode_fn.fingerprint = fingerprint(model)  # recorded in the domain (operators.json stats)
    encode_fn.reading_stats = {"pair_reading": pair_reading} if pair_reading != "absolute" else {}
    from learning.models import PAIR_READING_HEIGHTS

    if pair_reading in PAIR_READING_HEIGHTS:
        name = PAIR_READING_HEIGHTS[pair_reading]
        encode_fn.reading_stats[name] = float(getattr(model.config, name))
    return encode_fn


def domain_reading(ops: OperatorSet) -> tuple[str, float | None]:
    """(pair reading, its height) a domain was extracted with: ``load_encoder(run,
    *domain_reading(ops))`` reads scenes as the domain's atoms were read (absolute where it
    records none)."""
    from learning.models import PAIR_READING_HEIGHTS

    reading = str(ops.stats.get("pair_reading", "absolute"))
    return reading, ops.stats.get(PAIR_READING_HEIGHTS.get(reading, ""))


def load_transitions(data_dir: str | Path) -> dict:
    """obj_pre, obj_post, action, mask of a dataset folder (``perception.dataset.load``)."""
    if not Path(data_dir).is_dir():
        raise ExtractError(f"{data_dir}: no such data folder")
    try:
        from perception.dataset import load
    except ImportError as e:
        raise ExtractError(f"cannot import perception.dataset ({e})") from None
    try:
        data = load(data_dir)
    except ValueError as e:  # DatasetError: one line naming the file
        raise ExtractError(str(e)) from None
    return {k: getattr(data, k) for k in ("obj_pre", "obj_post", "action", "mask")}


# ------------------------------------------------------------------------------------------
# Binarisation
# ------------------------------------------------------------------------------------------
def _binary(a, name: str) -> np.ndarray:
    a = np.asarray(a)
    if a.dtype != bool:
        if a.size and not np.isin(a, (0, 1)).all():
            raise ValueError(f"encode_fn returned non-binary {name} (values in "
                             f"[{a.min():.3g}, {a.max():.3g}]); it must return 0/1 symbols")
        a = a.astype(bool)
    return a


def binarise(encode_fn: EncodeFn, obj_pre, obj_post, action, mask, batch_size: int = 4096,
             progress: bool = False, source: str = "binarise") -> SymbolicDataset:
    """Symbols of every pre- and post-state. ``encode_fn(features, mask, action)`` -> bits
    (S, N, B), rel (S, H, N, N), binary (bool or 0/1); it sees the transition's action with
    both the pre- and the post-state features. Padded objects' symbols and relations are
    cleared."""
    obj_pre, obj_post = np.asarray(obj_pre), np.asarray(obj_post)
    mask = np.asarray(mask, dtype=bool)
    action = np.asarray(action)
    if obj_pre.ndim != 3 or obj_post.shape != obj_pre.shape:
        raise ValueError(f"{source}: obj_pre and obj_post must be (S, N, F) of one shape, got "
                         f"{obj_pre.shape} and {obj_post.shape}")
    S, N, _ = obj_pre.shape
    if mask.shape != (S, N):
        raise ValueError(f"{source}: mask must be ({S}, {N}), got {mask.shape}")
    outs = {"pre": ([], []), "post": ([], [])}
    starts = range(0, S, max(1, batch_size))
    if progress:
        from tqdm import tqdm
        starts = tqdm(starts, desc="binarise", unit="batch")
    for a in starts:
        m = mask[a:a + batch_size]
        for key, feats in (("pre", obj_pre), ("post", obj_post)):
            bits, rel = encode_fn(feats[a:a + batch_size], m, action[a:a + batch_size])
            bits, rel = _binary(bits, "bits"), _binary(rel, "relations")
            n = len(m)
            if bits.ndim != 3 or bits.shape[:2] != (n, N):
                raise ValueError(f"{source}: encode_fn bits must be ({n}, {N}, B), got {bits.shape}")
            if rel.ndim != 4 or rel.shape[0] != n or rel.shape[2:] != (N, N):
                raise ValueError(f"{source}: encode_fn relations must be ({n}, H, {N}, {N}), got {rel.shape}")
            bits = bits & m[:, :, None]
            rel = rel & (m[:, None, :, None] & m[:, None, None, :])
            outs[key][0].append(bits)
            outs[key][1].append(rel)
    cat = lambda l: np.concatenate(l) if l else np.zeros((0,), dtype=bool)
    return SymbolicDataset(cat(outs["pre"][0]), cat(outs["pre"][1]), action,
                           cat(outs["post"][0]), cat(outs["post"][1]), mask, source=source)


# ------------------------------------------------------------------------------------------
# Report and entry point
# ------------------------------------------------------------------------------------------
def report_markdown(cfg: ExtractConfig, ds: SymbolicDataset, ops: OperatorSet,
                    heldout: float | None, timing: dict | None = None) -> str:
    st = ops.stats
    lines = [f"# Symbolic domain from `{cfg.run}` on `{cfg.data}`", ""]
    if timing:
        lines += [f"Extraction time: {sum(timing.values()):.1f} s ("
                  + ", ".join(f"{k} {v:.1f} s" for k, v in timing.items()) + ").", ""]
    lines += [
             "## Symbolic dataset", "", ds.summary_markdown(), "",
             "## Operators", "",
             f"- {len(ops)} operators in {len(ops.groups)} groups of action kinds (g, r): "
             + "; ".join(" ".join(f"({g},{r})" for g, r in grp) for grp in ops.groups),
             f"- exact-match of predicted post-symbols, training transitions: "
             f"{st.get('train_exact_match', float('nan')):.4f}"
             + ("" if heldout is None else f"; held-out ({cfg.holdout:.0%}): {heldout:.4f}"),
             f"- per kind (training): {st.get('train_exact_match_per_kind', {})}", "",
             "p: share of the leaf's transitions with its effects on ?x, ?y; exact: share of the "
             "transitions it fires on whose whole post-state it predicts.", "",
             "| operator | offsets | support | p | exact | preconditions | effects | lifted effects |",
             "|---|---|---|---|---|---|---|---|"]
    for op in ops.operators:
        lines.append(f"| {op.name} | {' '.join(f'({g},{r})' for g, r in op.offsets)} | {op.support} "
                     f"| {op.probability:.3f} | {'-' if op.reliability is None else f'{op.reliability:.3f}'} "
                     f"| {' '.join(c.pddl() for c in op.preconditions)} "
                     f"| {' '.join(e.pddl() for e in op.effects)} | {len(op.lifted_effects)} |")
    return "\n".join(lines) + "\n"


def run(cfg: ExtractConfig) -> dict:
    t0 = time.perf_counter()
    encode_fn = load_encoder(cfg.run, cfg.pair_reading, cfg.pair_cap)
    data = load_transitions(cfg.data)
    try:
        ds = binarise(encode_fn, data["obj_pre"], data["obj_post"], data["action"], data["mask"],
                      cfg.batch_size, cfg.progress, source=str(cfg.data))
    except ValueError as e:
        raise ExtractError(str(e)) from None
    except Exception as e:  # shape mismatch inside the model, etc.
        msg = str(e).splitlines()[0] if str(e) else type(e).__name__
        raise ExtractError(f"{cfg.data}: does not match the model in {cfg.run} ({type(e).__name__}: {msg})") from None
    timing = {"binarisation": time.perf_counter() - t0}
    t0 = time.perf_counter()
    rng = np.random.default_rng(cfg.seed)
    train, test = ds, None
    if 0 < cfg.holdout < 1 and ds.n_samples >= 20:
        test, train = ds.split([cfg.holdout, 1 - cfg.holdout], rng)
    lc = LearnConfig(max_depth=cfg.max_depth, min_support=cfg.min_support, min_gain=cfg.min_gain,
                     min_probability=cfg.min_probability,
                     exists_bit_features=cfg.exists_bit_features,
                     exists_negated_features=cfg.exists_negated_features,
                     others_in_class=cfg.others_in_class, lifted_post_classes=cfg.lifted_post_classes,
                     reliability_depth=cfg.reliability_depth,
                     reliability_min_support=cfg.reliability_min_support, merge_kinds=cfg.merge_kinds,
                     merge_tolerance=cfg.merge_tolerance, seed=cfg.seed)
    try:
        ops = learn_operators(train, lc, progress=cfg.progress)
    except ValueError as e:
        raise ExtractError(str(e)) from None
    if len(ops) == 0:
        raise ExtractError(f"{cfg.data}: the decision trees yield no operator (every leaf is "
                           f"'no change' or has fewer than --min-support {cfg.min_support} "
                           f"transitions)", code=NO_PLAN)
    if getattr(encode_fn, "fingerprint", None):
        ops = replace(ops, stats={**ops.stats, "model_fingerprint": encode_fn.fingerprint})
    if getattr(encode_fn, "reading_stats", None):  # none recorded: absolute (every older domain)
        ops = replace(ops, stats={**ops.stats, **encode_fn.reading_stats})
    heldout = None if test is None else exact_match(ops, test)
    if heldout is not None:
        ops = replace(ops, stats={**ops.stats, "heldout_exact_match": heldout,
                                  "heldout_samples": test.n_samples})
    timing["operator learning"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    out = Path(cfg.out)  # written only now: a run that fails or is interrupted before leaves --out as it was
    out.mkdir(parents=True, exist_ok=True)
    _clear(out)  # an earlier extraction's outputs go first: no mix of two runs is ever left
    paths = {"symbols": ds.save(out / "symbols.npz")}
    paths["operators"] = ops.save(out / "operators.json")
    paths["domain"] = write_domain(ops, out / "domain.pddl")
    paths["domain_prob"] = write_prob_domain(ops, out / "domain_prob.pddl")
    timing["writing"] = time.perf_counter() - t0
    paths["report"] = write_text_atomic(out / "report.md", report_markdown(cfg, ds, ops, heldout, timing))
    paths["config"] = write_text_atomic(out / "config.json", json.dumps(asdict(cfg), indent=1) + "\n")
    return paths


def parse_args(argv=None) -> ExtractConfig:
    d = ExtractConfig("", "", "")
    p = Parser(prog=PROG, description=__doc__.split("\n")[0])
    p.add_argument("--run", default=None,
                   help="training run folder with model.pt (default: the embedded default_model/)")
    p.add_argument("--data", required=True, help="transition dataset folder (perception.collect)")
    p.add_argument("--out", required=True, help="output folder (e.g. domains/NAME)")
    p.add_argument("--max-depth", type=int, default=d.max_depth, help="max depth of every tree (0: unlimited)")
    p.add_argument("--min-support", type=int, default=d.min_support,
                   help="min transitions per leaf; smaller leaves yield no operator")
    p.add_argument("--min-gain", type=float, default=d.min_gain,
                   help="min impurity decrease of a split per transition (0: split while it helps)")
    p.add_argument("--min-probability", type=float, default=d.min_probability,
                   help="leaves whose most frequent effect has a lower share yield no operator")
    p.add_argument("--no-merge-kinds", action="store_true", help="one model per (g, r) kind")
    p.add_argument("--merge-tolerance", type=float, default=d.merge_tolerance)
    p.add_argument("--exists-bit-features", action="store_true",
                   help="also existential features with a bit of the other object")
    p.add_argument("--exists-negated-features", action="store_true",
                   help="also existential features with a negated relation (exists ?z: not r(?z, ?y))")
    p.add_argument("--others-in-class", action="store_true",
                   help="the operator trees' classes also say whether another object's atoms changed")
    p.add_argument("--lifted-post-classes", choices=LIFTED_POST_CLASSES, default=d.lifted_post_classes,
                   help="which trees for the other objects classify post-state values, not changes (an atom "
                        "that already holds the value a rule sets joins that rule's rows): table: ?z of the "
                        "table placements; objects: every ?z; all: ?z and pairs ?z ?w")
    p.add_argument("--reliability-depth", type=int, default=d.reliability_depth,
                   help="split each operator by where its whole prediction holds, to this depth (0: no split); "
                        "the copies' reliability sets the action costs of --actions centred-first-cost")
    p.add_argument("--reliability-min-support", type=int, default=d.reliability_min_support,
                   help="min transitions per reliability leaf")
    p.add_argument("--holdout", type=float, default=d.holdout)
    p.add_argument("--pair-reading", choices=("absolute", "lowered", "capped", "topped"), default=d.pair_reading,
                   help="relation heads read each pair where it stands (absolute), lowered to the table "
                        "(lowered), lowered to --pair-cap where its lower object stands higher (capped), "
                        "or lowered until its upper object stands at --pair-cap, its lower object at most "
                        "to the table (topped); pairwise relational models only; planning reads scenes "
                        "the same way")
    p.add_argument("--pair-cap", type=float, default=d.pair_cap,
                   help="capped / topped: the lower / upper object's highest height above the table read "
                        "as it stands (m; default: the model's, 0.10 / 0.15)")
    p.add_argument("--batch-size", type=int, default=d.batch_size)
    p.add_argument("--seed", type=int, default=d.seed)
    p.add_argument("--no-progress", action="store_true")
    a = p.parse_args(argv)
    checks = [(a.min_support >= 1, "--min-support must be >= 1"),
              (a.max_depth >= 0, "--max-depth must be >= 0 (0: unlimited)"),
              (a.reliability_depth >= 0, "--reliability-depth must be >= 0 (0: no split)"),
              (a.reliability_min_support >= 1, "--reliability-min-support must be >= 1"),
              (math.isfinite(a.min_gain) and a.min_gain >= 0, "--min-gain must be a finite number >= 0"),
              (0 <= a.min_probability <= 1, "--min-probability must be in 0..1"),
              (0 <= a.merge_tolerance <= 1, "--merge-tolerance must be in 0..1"),
              (0 <= a.holdout < 1, "--holdout must be in [0, 1) (0: no held-out share)"),
              (a.pair_cap is None or (math.isfinite(a.pair_cap) and a.pair_cap >= 0),
               "--pair-cap must be a finite number >= 0"),
              (a.batch_size >= 1, "--batch-size must be >= 1"),
              (a.seed >= 0, "--seed must be >= 0")]
    for ok, message in checks:
        if not ok:
            p.error(message)
    out = Path(a.out)
    for folder in (out, *out.parents):
        if folder.exists():
            if not folder.is_dir():
                p.error(f"--out {a.out}: {folder} is a file, not a folder")
            if not os.access(folder, os.W_OK):
                p.error(f"--out {a.out}: {folder} is not writable")
            break
    if out.is_dir():  # a dataset, a training run or an export: extracting there would replace its files
        foreign = [n for n in FOREIGN if (out / n).exists()]
        config = out / "config.json"
        if config.is_file() and not _extraction_config(config):
            foreign.append("config.json")
        if foreign:
            p.error(f"--out {a.out} holds another stage's files ({', '.join(foreign)}), not a domain; "
                    "choose another folder")
    from learning.default import run_or_default

    return ExtractConfig(run=run_or_default(a.run), data=a.data, out=a.out,
                         max_depth=None if a.max_depth == 0 else a.max_depth,
                         min_support=a.min_support, min_gain=a.min_gain,
                         min_probability=a.min_probability, merge_kinds=not a.no_merge_kinds,
                         merge_tolerance=a.merge_tolerance,
                         exists_bit_features=a.exists_bit_features,
                         exists_negated_features=a.exists_negated_features,
                         others_in_class=a.others_in_class, lifted_post_classes=a.lifted_post_classes,
                         reliability_depth=a.reliability_depth,
                         reliability_min_support=a.reliability_min_support, holdout=a.holdout,
                         pair_reading=a.pair_reading, pair_cap=a.pair_cap, batch_size=a.batch_size,
                         seed=a.seed, progress=not a.no_progress)


OUTPUTS = ("symbols.npz", "operators.json", "domain.pddl", "domain_prob.pddl", "report.md", "config.json")
FOREIGN = ("meta.json", "model.pt", "last.pt", "metrics.jsonl", "run.json")  # a dataset's, a run's, an export's
_CLEARED: set = set()  # output folders this process has cleared (a failure or Ctrl-C empties only those)


def _extraction_config(path: Path) -> bool:
    try:
        config = json.loads(path.read_text())
    except (OSError, ValueError):
        return False
    return isinstance(config, dict) and {"run", "data", "min_support", "holdout"} <= set(config)


def _clear(out: Path) -> None:
    for name in OUTPUTS:
        (out / name).unlink(missing_ok=True)
    _CLEARED.add(out.resolve())


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes): 0 written; 2 bad input (flags, numbers, a missing
    or unreadable run or data folder, data that does not match the model); 3 no operator
    learned (a domain that can plan nothing); 130 Ctrl-C (no half domain is left). One line
    on stderr."""
    return exit_code(PROG, _main, argv)


def _main(argv) -> int:
    cfg = parse_args(argv)
    try:
        paths = run(cfg)
    except ExtractError as e:
        if Path(cfg.out).resolve() in _CLEARED:  # no symbols.npz without its domain
            _clear(Path(cfg.out))
        print(f"error: {e}", file=sys.stderr)
        return e.code
    except OSError as e:  # a write that failed (disk full, the folder removed meanwhile, ...)
        if Path(cfg.out).resolve() in _CLEARED:
            with contextlib.suppress(OSError):
                _clear(Path(cfg.out))
        print(f"{PROG}: error: {e.filename or cfg.out}: {e.strerror or e}", file=sys.stderr)
        return FAILED
    except KeyboardInterrupt:  # no half domain (operators.json without domain.pddl) is left behind
        out = Path(cfg.out)
        if out.resolve() in _CLEARED:  # interrupted while writing; before that an earlier domain stays
            _clear(out)
        print(f"{PROG}: interrupted; nothing of this run was kept in {cfg.out}", file=sys.stderr)
        return INTERRUPTED
    print(f"wrote {', '.join(str(p) for p in paths.values())}")
    return OK


if __name__ == "__main__":
    raise SystemExit(main())
