"""Where a planning call's time goes: Fast Downward's translator, phase by phase, and without
the learned operators' conditional effects.

    python -m benchmarks.translator_phases [--run R --domain D] [--objects 10 16] [--scenes 3]

The problems of benchmarks.planning_time (benchmarks.common.flat_tower_problem: a random flat
scene, one goal tower of its first six blocks), over the first action set planning.solve plans
with (`--actions`). Each problem is written as PDDL by unified-planning's writer, as
planning.planner hands it to Fast Downward, and translated by Fast Downward's driver
(`--translate`, with planning.planner.TRANSLATE_OPTIONS) in three variants of the domain:

    as learned     the operators as they are
    no pair rules  without the lifted effects over pairs of other blocks (forall ?z ?w)
    no lifted      without any lifted (forall) effect: what the rest of the task costs
                   (an action left without effects is left out)

The variants are not domains to plan with (they predict less); they say how much of the
translator's time each kind of effect takes. Reported per count: the translator's wall time
(its own log, median over the scenes) and its phases (parsing, instantiating, translating the
task, the rest), the ground operators, axioms and task size. Fast Downward is the one
up-fast-downward installs (its `downward/fast-downward.py`). Wall-clock times depend on the load:
the machine line gives it. Writes <out>/translator_phases.json and .md.
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from benchmarks.common import (add_allow_dirty, add_learned_pair, check_out, flat_tower_problem, load_learned, machine_text,
                               result_meta, write_results)
from common.cli import Parser, exit_code
from planning.planner import rekey_action_costs

PROG = "benchmarks.translator_phases"
RESULTS = Path(__file__).resolve().parent / "results"
VARIANTS = ("as learned", "no pair rules", "no lifted")
# the translator's top-level phases in its log ("Instantiating: [0.220s CPU, 0.225s wall-clock]")
PHASES = ("Parsing", "Instantiating", "Translating task")
_PHASE = re.compile(r"^([A-Z][\w ]*?): \[([\d.]+)s CPU, ([\d.]+)s wall-clock\]$")
_COUNT = re.compile(r"^Translator (operators|axioms|task size): (\d+)$")


def fast_downward_driver() -> Path | None:
    """The driver script of the Fast Downward that up-fast-downward installs, or None."""
    try:
        import up_fast_downward
    except ImportError:
        return None
    path = Path(up_fast_downward.__file__).resolve().parent / "downward" / "fast-downward.py"
    return path if path.is_file() else None


def variant(problem, name: str):
    """A copy of `problem` whose actions keep the effects the variant `name` keeps; an action
    left without effects is left out (it would do nothing, and Fast Downward's parser wants an
    effect)."""
    if name == "as learned":
        return problem

    def dropped(effect) -> bool:
        return effect.is_forall() and (name == "no lifted" or len(effect.forall) >= 2)

    out = problem.clone()
    kept = []
    for action in out.actions:
        effects = [e for e in action.effects if not dropped(e)]
        if not effects:
            continue
        action.clear_effects()
        for e in effects:
            add = action.add_increase_effect if e.is_increase() else action.add_effect
            add(e.fluent, e.value, e.condition, e.forall)
        kept.append(action)
    out.clear_actions()
    out.add_actions(kept)
    rekey_action_costs(out)
    return out


def translate(problem, driver: Path) -> dict:
    """Fast Downward's translator on `problem` -> {"wall_s": its total, PHASES..., "operators",
    "axioms", "task size"} from its log (a private folder: the driver writes output.sas)."""
    from unified_planning.io import PDDLWriter

    from planning.planner import TRANSLATE_OPTIONS

    with tempfile.TemporaryDirectory(prefix="reldeepsym-translate-") as tmp:
        writer = PDDLWriter(problem)
        writer.write_domain(os.path.join(tmp, "domain.pddl"))
        writer.write_problem(os.path.join(tmp, "problem.pddl"))
        log = subprocess.run([sys.executable, str(driver), "--translate", "domain.pddl", "problem.pddl",
                              "--translate-options", *TRANSLATE_OPTIONS], cwd=tmp, capture_output=True, text=True)
    if log.returncode != 0:  # one line and the FAILED exit code (common.cli.exit_code)
        tail = " / ".join((log.stderr + log.stdout).strip().splitlines()[-3:])
        raise SystemExit(f"{PROG}: Fast Downward's translator failed (exit {log.returncode}): {tail}")
    out = {}
    for line in log.stdout.splitlines():
        line = line.strip()
        if (m := _PHASE.match(line)) and m.group(1) in PHASES:
            out[m.group(1)] = float(m.group(3))
        elif m := _COUNT.match(line):
            out[m.group(1)] = int(m.group(2))
        elif line.startswith("Done! ["):  # the translator's total
            out["wall_s"] = float(re.search(r"([\d.]+)s wall-clock", line).group(1))
    missing = {"wall_s", *PHASES, "operators", "axioms", "task size"} - set(out)
    if missing:
        raise SystemExit(f"{PROG}: Fast Downward's translator log lacks {sorted(missing)}: another version of it?")
    return out


def summarise(rows: list[dict]) -> dict:
    out = {}
    for n in sorted({r["objects"] for r in rows}):
        per = {}
        for v in VARIANTS:
            sel = [r for r in rows if r["objects"] == n and r["variant"] == v]
            per[v] = {k: float(np.median([r[k] for r in sel])) for k in ("wall_s", *PHASES, "operators", "axioms",
                                                                          "task size")}
        out[str(n)] = {"objects": n, "scenes": len({r["index"] for r in rows if r["objects"] == n}), "variants": per}
    return out


def markdown(summary: dict, meta: dict) -> str:
    lines = ["# Fast Downward's translator on the learned domain, phase by phase", "",
             f"Command: `{meta['command']}`  ",
             f"Machine: {machine_text(meta['machine'])}; code {meta['git_head']}; model "
             f"{meta['run'] or 'default_model'}, domain {meta['domain'] or 'default_model/domain'}, "
             f"--actions {meta['actions']} (the first action set).", "",
             "The problems of benchmarks.planning_time (one goal tower of six on a random flat scene). "
             "Translator wall seconds from its own log, medians over the scenes; the variants leave out "
             "effects to show what they cost (they are not domains to plan with).", "",
             "| objects | domain | translator s | parsing | instantiating | translating the task | the rest | "
             "ground operators | axioms | task size |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in summary.values():
        for v, m in r["variants"].items():
            rest = m["wall_s"] - sum(m[p] for p in PHASES)
            lines.append(f"| {r['objects']} | {v} | {m['wall_s']:.2f} | {m['Parsing']:.2f} | {m['Instantiating']:.2f} | "
                         f"{m['Translating task']:.2f} | {rest:.2f} | {m['operators']:.0f} | {m['axioms']:.0f} | "
                         f"{m['task size']:.0f} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes): 0 done, 2 bad input (one line on stderr), 130 Ctrl-C."""
    return exit_code(PROG, _main, argv)


def _main(argv) -> int:
    from planning.learned import ACTION_SETS, DEFAULT_ACTIONS

    p = Parser(prog=PROG, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_learned_pair(p)
    p.add_argument("--objects", type=int, nargs="+", default=[10, 16])
    p.add_argument("--scenes", type=int, default=3)
    p.add_argument("--actions", default=DEFAULT_ACTIONS, choices=ACTION_SETS,
                   help="learned operators (planning.learned): the first set")
    p.add_argument("--out", default=str(RESULTS))
    add_allow_dirty(p)
    args = p.parse_args(argv)
    if args.scenes < 1 or any(not 2 <= n <= 20 for n in args.objects):
        print("error: --scenes must be positive, --objects in 2..20", file=sys.stderr)
        return 2
    driver = fast_downward_driver()
    if driver is None:
        print("error: Fast Downward is not installed: run `pip install up-fast-downward` (or make venv)",
              file=sys.stderr)
        return 2
    learned = load_learned(args.run, args.domain)
    if learned is None:
        return 2
    check_out(PROG, args.out, args.allow_dirty)
    from perception.world import TabletopWorld

    rows = []
    with TabletopWorld() as goal_world, TabletopWorld() as world:
        for n in args.objects:
            for i in range(args.scenes):
                adapter, features, seed = flat_tower_problem(n, i, learned, (goal_world, world), args.actions)
                problem = adapter.problem(features)
                for v in VARIANTS:
                    rows.append({"objects": n, "index": i, "seed": seed, "variant": v,
                                 **translate(variant(problem, v), driver)})
                    print(rows[-1], flush=True)
    summary = summarise(rows)
    meta = result_meta(PROG, argv, run=args.run, domain=args.domain, actions=args.actions)
    write_results(PROG, args.out, "translator_phases", {"meta": meta, "summary": summary, "rows": rows},
                  markdown(summary, meta))
    print(markdown(summary, meta))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
