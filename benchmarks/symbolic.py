"""Symbolic benchmark: learned operators vs the encoded successor state, domain size, grounding.

    python -m benchmarks.symbolic --run RUN --domain DOMAIN_DIR --data DATA_DIR
        [--fresh-objects 5 6] [--fresh-samples 500] [--fresh-seed 9000] [--fresh-dir DIR]
        [--workers 1] [--out benchmarks/results]

e.g. ``python -m benchmarks.symbolic --run runs/main_rel --domain domains/main_rel --data data/main``.

1. **Exact match.** The model in RUN/model.pt (``symbolic.extract.load_encoder``; state-frame
   symbols need no action) encodes the pre- and post-state of every held-out transition; the
   operators in DOMAIN_DIR/operators.json (``symbolic.successor.predict``) are applied to the
   encoded pre-state and the result is compared with the encoded post-state. Reported per
   object count: exact match of the whole symbolic state (every bit and every relation), of
   the bits alone and of the relations alone, the share of transitions where an operator
   fired, the exact match among those, and the "nothing changes" baseline (post == pre).

   Held-out transitions: for 2-4 objects the *test split* of DATA_DIR as the learning package
   draws it (``learning.data.load``: 80/10/10 of the episodes by a permutation seeded with
   the data's meta seed): episodes the model never trained on. ``symbolic.extract`` fits the
   operators on a random 90% of *all* transitions of its data, so most test-split transitions
   were seen by the trees; the "strict" columns keep the test-split transitions that were also
   in the extraction's own held-out share (reproduced from DOMAIN_DIR/config.json, checked
   against DOMAIN_DIR/symbols.npz), held out from both. For 5 and 6 objects, transitions are
   collected freshly (``perception.collect``, root seed ``--fresh-seed``, cached under
   ``--fresh-dir``, default benchmarks/results/raw/symbolic_fresh/...): neither the model nor
   the operators ever saw a scene of that size.

2. **Domain size**: predicates (bits, relation heads), actions, precondition and effect
   literals (plain, existential, quantified conditional effects) from the OperatorSet; PDDL
   file sizes; extraction time where DOMAIN_DIR records it (else an estimate from file times).

3. **Grounding** (``symbolic.grounding``): every learned bit, self-relation and relation head
   against the simulator's predicates of the same pre-states: agreement (oriented: ``negated``
   when the symbol encodes the predicate's negation), MCC and F1; a symbol's best match is the
   predicate with the largest MCC (agreement alone favours rare predicates).

The scoring, inputs included, is library code (``symbolic.scoring``, on ``symbolic.evaluation``
and ``symbolic.grounding``); this module writes the report.

Writes OUT/symbolic.json, OUT/symbolic.md and OUT/symbolic_grounding.png.
Bad input (missing run, domain or data folder, a mismatch between them): one line, exit 2.
"""
from __future__ import annotations

import dataclasses
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from benchmarks.common import add_allow_dirty, check_out, command_line, git_head, machine, write_results
from common.cli import Parser, exit_code
from symbolic.evaluation import InputError
from symbolic.evaluation import domain_size, exact_match_by_objects  # noqa: F401 - part of this benchmark's API (tests)
from symbolic.grounding import heatmap
from symbolic.grounding import ground_truth, grounding  # noqa: F401 - part of this benchmark's API (tests)
from symbolic.scoring import ScoreConfig, fresh_folder, score_domain

PROG = "benchmarks.symbolic"

RESULTS = Path(__file__).resolve().parent / "results"


# ------------------------------------------------------------------------------------------
# Configuration
# ------------------------------------------------------------------------------------------
@dataclass
class BenchConfig:
    run: str
    domain: str
    data: str
    fresh_objects: tuple[int, ...] = (5, 6)
    fresh_samples: int = 500
    fresh_seed: int = 9000
    fresh_dir: str | None = None      # cache of the fresh transitions (default: under OUT/raw/)
    workers: int = 1                  # collection workers for the fresh transitions
    out: str = str(RESULTS)
    batch_size: int = 4096


def parse_args(argv=None) -> BenchConfig:
    d = BenchConfig("", "", "")
    p = Parser(prog=PROG, description=__doc__.split("\n")[0])
    p.add_argument("--run", default=None, help="training run folder with model.pt (default: default_model/)")
    p.add_argument("--domain", default=None,
                   help="domain folder of symbolic.extract (default: default_model/domain)")
    p.add_argument("--data", required=True, help="transition data the model was trained on (its test split is used)")
    p.add_argument("--fresh-objects", type=int, nargs="*", default=list(d.fresh_objects),
                   help="object counts collected freshly (none: skip)")
    p.add_argument("--fresh-samples", type=int, default=d.fresh_samples, help="fresh transitions per object count")
    p.add_argument("--fresh-seed", type=int, default=d.fresh_seed, help="root seed of the fresh collection")
    p.add_argument("--fresh-dir", default=None, help="cache folder of the fresh transitions")
    p.add_argument("--workers", type=int, default=d.workers, help="collection workers")
    p.add_argument("--out", default=d.out, help="results folder")
    p.add_argument("--batch-size", type=int, default=d.batch_size)
    add_allow_dirty(p)
    a = p.parse_args(argv)
    if a.fresh_samples < 1:
        p.error("--fresh-samples must be >= 1")
    if any(n < 2 for n in a.fresh_objects):
        p.error("--fresh-objects must be >= 2")
    for flag, value in (("--batch-size", a.batch_size), ("--workers", a.workers)):
        if value < 1:
            p.error(f"{flag} must be at least 1, got {value}")
    from learning.default import domain_or_default, run_or_default

    if (a.run is None) != (a.domain is None):
        p.error("give both --run and --domain (a model and the domain extracted from it), or neither")
    check_out(PROG, a.out, a.allow_dirty)
    return BenchConfig(run_or_default(a.run), domain_or_default(a.domain), a.data, tuple(a.fresh_objects), a.fresh_samples, a.fresh_seed,
                       a.fresh_dir, max(1, a.workers), a.out, a.batch_size)


class BenchError(Exception):
    """A one-line, user-facing error (exit 2)."""


# ------------------------------------------------------------------------------------------
# Report
# ------------------------------------------------------------------------------------------
def _pct(v) -> str:
    return "-" if v is None else f"{100 * v:.1f}%"


def markdown(r: dict) -> str:
    m = r["machine"]
    lines = [
        "# Symbolic benchmark: learned operators, domain size, grounding", "",
        f"Command: `{r['command']}`  ",
        f"Machine: {m['nproc']} cores, {m['cpu_model']}; load average {m['loadavg_1_5_15']} (shared cores); "
        f"code {r['git_head']}; {r['seconds']:.0f} s.  ",
        f"Run `{r['inputs']['run']}`, domain `{r['inputs']['domain']}`, data `{r['inputs']['data']}` "
        f"(test split: {r['split']['test_transitions']} transitions of {r['split']['test_episodes']} episodes).", "",
        "## Exact match of the predicted symbolic state", "",
        "Operators applied to the encoded pre-state vs the encoded post-state. "
        f"Held out: {r['split']['how']} Strict: {r['split']['strict_how']}", "",
        "| objects | source | n | exact (whole state) | target | met | bits only | relations only | operator fired "
        "| exact when fired | no-change baseline | strict n | strict exact |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for row in r["exact_match"]:
        if not row.get("n"):
            continue
        st = row.get("strict") or {}
        lines.append(
            f"| {row['objects']} | {row['source']} | {row['n']} | **{_pct(row['exact'])}** | >= {row['target']:.0%} "
            f"| {'yes' if row['meets_target'] else 'no'} | {_pct(row['bits_exact'])} | {_pct(row['rel_exact'])} "
            f"| {_pct(row['fired'])} | {_pct(row['exact_when_fired'])} | {_pct(row['no_change_baseline'])} "
            f"| {st.get('n', '-')} | {_pct(st.get('exact'))} |")
    chk = r["split"].get("domain_symbols_check", {})
    lines += ["", "Columns: exact = every bit and relation of the predicted post-state equals the encoded one; "
              "bits only / relations only = the same for one part; operator fired = some operator's preconditions "
              "held (otherwise the state is predicted unchanged); no-change baseline = share of transitions whose "
              "encoded state does not change at all (what predicting 'nothing happens' scores). "
              f"Domain's stored symbols vs this run's encoding of the test split: {chk}.", ""]
    d = r["domain"]
    et = d.get("extraction_time", {})
    et_s = (f"{et['seconds']:.1f} s ({et['source']})" if et.get("seconds") is not None else
            f"not recorded; estimate {et['estimate_seconds']} s ({et['estimate_source']})"
            if et.get("estimate_seconds") is not None else "not recorded")
    lines += [
        "## Domain size", "",
        "| predicates (unary bits + binary heads) | actions (groups of kinds) | precondition literals (existential) "
        "| effect literals | quantified conditional effects (condition / effect literals) | total literals "
        "| domain.pddl | extraction time |",
        "|---|---|---|---|---|---|---|---|",
        f"| {d['predicates']} ({d['unary_predicates']} + {d['binary_predicates']}) | {d['actions']} ({d['action_groups']}) "
        f"| {d['precondition_literals']} ({d['existential_preconditions']}) | {d['effect_literals']} "
        f"| {d['lifted_effects']} ({d['lifted_condition_literals']} / {d['lifted_effect_literals']}) "
        f"| {d['total_literals']} | {d.get('domain.pddl_bytes', 0) / 1e6:.2f} MB | {et_s} |",
        "",
        f"Exact match recorded by the extraction: training {_pct(d['train_exact_match'])}, its random held-out "
        f"share {_pct(d['extract_heldout_exact_match'])}.", "",
    ]
    g = r["grounding"]
    lines += [
        "## Grounding: what the learned symbols mean", "",
        f"Over the pre-states of the evaluated transitions ({g['states']} states: {g['sources']}); "
        "unary symbols over real objects, binary over ordered pairs of distinct real objects. "
        "Orientation: a symbol is read as 'not P' when it disagrees with P more often than it agrees. "
        "Best match = the predicate with the largest MCC of the oriented symbol (a negative MCC: the agreement "
        "comes from base rates only). Majority baseline = the agreement a constant symbol would get.", "",
        "| symbol | on-rate | best match | agreement | MCC | F1 | predicate rate | majority baseline |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for sym, b in g["scores"]["best"].items():
        lines.append(f"| {sym} | {_pct(b['symbol_rate'])} | {b['reads_as']} | {b['agreement']:.3f} | {b['mcc']:.3f} "
                     f"| {b['f1']:.3f} | {_pct(b['predicate_rate'])} | {b['majority_baseline']:.3f} |")
    for arity in ("unary", "binary"):
        tab = g["scores"][arity]
        if not tab:
            continue
        preds = list(next(iter(tab.values())).keys())
        lines += ["", f"All {arity} pairs (agreement / MCC; ¬ = negated):", "",
                  "| symbol | " + " | ".join(preds) + " |", "|---|" + "---|" * len(preds)]
        for sym, row in tab.items():
            lines.append(f"| {sym} | " + " | ".join(
                f"{'¬' if row[p]['negated'] else ''}{row[p]['agreement']:.3f} / {row[p]['mcc']:.2f}" for p in preds) + " |")
    lines += ["", f"Heatmap: `{Path(r['files']['heatmap']).name}`.", ""]
    if r.get("notes"):
        lines += ["## Notes", ""] + [f"- {n}" for n in r["notes"]] + [""]
    return "\n".join(lines)


# ------------------------------------------------------------------------------------------
# The run
# ------------------------------------------------------------------------------------------
def run(cfg: BenchConfig, argv=None) -> dict:
    t_start = time.perf_counter()
    env = machine()
    fresh_dir = cfg.fresh_dir or str(fresh_folder(cfg.out, cfg.fresh_objects, cfg.fresh_samples, cfg.fresh_seed))
    scores = score_domain(ScoreConfig(cfg.run, cfg.domain, cfg.data, cfg.fresh_objects, cfg.fresh_samples,
                                      cfg.fresh_seed, fresh_dir, cfg.workers, cfg.batch_size))
    out = Path(cfg.out)
    out.mkdir(parents=True, exist_ok=True)
    files = {"json": str(out / "symbolic.json"), "markdown": str(out / "symbolic.md"),
             "heatmap": str(heatmap(scores["grounding"]["scores"], out / "symbolic_grounding.png"))}
    inputs = scores.pop("inputs")
    result = {
        "benchmark": "symbolic", "command": command_line(PROG, argv), "machine": env, "git_head": git_head("symbolic", "learning", "perception", "benchmarks/symbolic.py"),
        "inputs": inputs, "config": dataclasses.asdict(cfg), **scores, "files": files,
        "seconds": time.perf_counter() - t_start,
    }
    write_results(PROG, out, "symbolic", result, markdown(result))
    return result


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes): 0 done, 2 bad input (one line on stderr), 130 Ctrl-C."""
    return exit_code(PROG, _main, argv)


def _main(argv) -> int:
    cfg = parse_args(argv)
    try:
        r = run(cfg, argv)
    except (BenchError, InputError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    for row in r["exact_match"]:
        if row.get("n"):
            print(f"{row['objects']} objects ({row['source']}, n={row['n']}): exact {_pct(row['exact'])} "
                  f"(target {row['target']:.0%}), bits {_pct(row['bits_exact'])}, relations {_pct(row['rel_exact'])}, "
                  f"fired {_pct(row['fired'])}")
    for sym, b in r["grounding"]["scores"]["best"].items():
        print(f"{sym}: {b['reads_as']} (agreement {b['agreement']:.3f}, MCC {b['mcc']:.3f})")
    print(f"wrote {', '.join(r['files'].values())}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
