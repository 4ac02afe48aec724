"""The whole pipeline from scratch, in one folder: collect -> train -> evaluate -> extract -> plan.

    python -m benchmarks.reproduce [--quick] [--out DIR] [--force] [--write-results]
        [--samples N] [--data-seed S] [--model-seed S] [--relation dot|pairwise] [--epochs E] ...

Every stage is an in-process call of an existing entry point's ``main(argv)``, and every
stage reads the previous stage's output by explicit path (the way Fast Downward's driver
chains translate -> search):

    1. collect   perception.collect.main       -> OUT/data      (meta.json, n<k>/shard_*.npz)
    2. train     learning.train.main           -> OUT/run       (model.pt; relational model,
                                                                 state frame, --relation)
    3. evaluate  learning.evaluate.main        -> OUT/run/eval  (metrics.json: test effect error)
    4. extract   symbolic.extract.main         -> OUT/domain    (operators.json, domain.pddl;
                                                                 compact: --max-depth 5,
                                                                 --min-probability 0.5)
    5. planning  benchmarks.planning.main      -> OUT/planning  (planning.json: learned and
                                                                 reference domain)

Resuming: OUT/stages.json records, per stage, the arguments it runs with and whether it
finished. A finished stage whose outputs are present is skipped; an unfinished one is
continued (collect --resume, train --resume, the planning benchmark's own per-problem log);
once a stage has run, every later stage is redone from scratch. A stage recorded with other
arguments than the current ones is an error (pass --force, or another --out). --force
redoes everything.

Defaults (full mode): 2, 3, 4 objects, 20000 samples each, 420 s of training, --min-support
200, planning 2..6 objects with 20 problems each; OUT = runs/reproduce, and the summary is
also copied to benchmarks/results/reproduce.{json,md}. --quick: 2 and 3 objects, 3000
samples each, 300 epochs (deterministic), --min-support 20, planning 2 and 3 objects with 8
problems each; OUT = runs/reproduce_quick, and the summary goes to
benchmarks/results/reproduce_quick.{json,md} only with --write-results.

At the end: OUT/summary.json and OUT/summary.md (one row per stage: its main figure and its
wall time), also printed.

Exit codes (common.exit_codes): 0 done; 2 bad input (one line on stderr, e.g. a negative
--samples or an OUT that holds something else); 1 a stage failed (one line naming the stage;
finished stages are kept, rerun the same command to resume); 130 Ctrl-C.

The settings and the stage runner are in benchmarks.stages; this module is the command line
and the summary.
"""
from __future__ import annotations

if __name__ == "__main__":  # Ctrl-C while torch loads (seconds): one line and exit 130, not a traceback
    from common.cli import interrupt_quietly_while_importing

    interrupt_quietly_while_importing("benchmarks.reproduce")

import json
import sys
import time
from dataclasses import asdict
from pathlib import Path

from benchmarks.common import git_head, machine, machine_text
# the settings and the stage runner, importable from here as well
from benchmarks.stages import (PROG, QUICK, RECORD, STAGE_MODULES, STAGES, BadInput,  # noqa: F401
                               ReproduceConfig, StageFailed, _jsonable, _portable, _save_record, paths,
                               run_stages, stage_argv, validate)
from common.cli import Exit, Parser, dumps, exit_code, exit_with, write_text
from common.exit_codes import BAD_INPUT, FAILED, INTERRUPTED
from learning.models import RELATIONS

RESULTS = Path(__file__).resolve().parent / "results"


# ------------------------------------------------------------------------------------------
# Command line
# ------------------------------------------------------------------------------------------
def parse(argv=None) -> ReproduceConfig:
    p = Parser(prog=PROG, description=__doc__.split("\n\n")[0],
                epilog="See the module docstring for stages, resuming and exit codes.")
    p.add_argument("--quick", action="store_true", help="the small preset (minutes)")
    p.add_argument("--out", help="output folder (default runs/reproduce, or runs/reproduce_quick with --quick)")
    p.add_argument("--force", action="store_true", help="redo every stage")
    p.add_argument("--write-results", action="store_true",
                   help="with --quick: also write benchmarks/results/reproduce_quick.{json,md}")
    p.add_argument("--no-progress", dest="progress", action="store_false", help="no progress bars")
    p.add_argument("--objects", type=int, nargs="+", help="object counts of the training data")
    p.add_argument("--samples", type=int, help="samples per object count")
    p.add_argument("--workers", type=int)
    p.add_argument("--shard-size", type=int)
    p.add_argument("--data-seed", type=int)
    p.add_argument("--model-seed", type=int)
    p.add_argument("--relation", choices=RELATIONS)
    p.add_argument("--epochs", type=int, help="fixed epochs (replaces the time budget)")
    p.add_argument("--time-budget", type=float, help="seconds of training (replaces --epochs)")
    p.add_argument("--threads", type=int)
    p.add_argument("--symbolic-weight", type=float, help="transition-loss weight of learning.train (default 0)")
    p.add_argument("--symbolic-targets", choices=("frozen", "trained"), help="its targets (default frozen)")
    p.add_argument("--min-support", type=int)
    p.add_argument("--plan-objects", type=int, nargs="+", help="object counts of the planning problems")
    p.add_argument("--problems", type=int, help="planning problems per object count")
    p.add_argument("--planner", choices=("fast-downward", "pyperplan"))
    p.add_argument("--timeout", type=float, help="planner time limit per call (s)")
    a = p.parse_args(argv)
    values = dict(QUICK) if a.quick else {}
    values.update(quick=a.quick, force=a.force, write_results=a.write_results, progress=a.progress)
    given = {k: v for k, v in vars(a).items() if v is not None and k in ReproduceConfig.__dataclass_fields__
             and k not in ("quick", "force", "write_results", "progress")}
    if a.epochs is not None and a.time_budget is not None:
        p.error("give --epochs or --time-budget, not both")
    if a.epochs is not None:
        given["time_budget"] = None
    elif a.time_budget is not None:
        given["epochs"] = None
    for k in ("objects", "plan_objects"):
        if k in given:
            given[k] = tuple(given[k])
    values.update(given)
    cfg = ReproduceConfig(**values)
    try:
        validate(cfg)
    except BadInput as e:
        p.error(str(e))
    return cfg


# ------------------------------------------------------------------------------------------
# Summary
# ------------------------------------------------------------------------------------------
def summarise(cfg: ReproduceConfig, record: dict, wall_s: float, argv: list[str]) -> dict:
    p = paths(cfg)
    meta = json.loads((p["data"] / "meta.json").read_text())
    total = meta["stats"]["total"]
    collect_wall = sum(float(r.get("wall_seconds") or 0) for r in meta.get("runs", []))
    interactions = total["interactions"]
    train_cfg = json.loads((p["run"] / "config.json").read_text())
    metrics_rows = [json.loads(l) for l in (p["run"] / "metrics.jsonl").read_text().splitlines() if l.strip()]
    best = min(metrics_rows, key=lambda r: r["val_error_cm"]) if metrics_rows else {}
    ev = json.loads((p["eval"] / "metrics.json").read_text())
    ops = json.loads((p["domain"] / "operators.json").read_text())
    st = ops.get("stats", {})
    operators = ops.get("operators", [])
    plan = json.loads((p["planning"] / "planning.json").read_text())["summary"]

    def plan_row(domain, n):
        row = plan.get(f"{domain}/{n}")
        return None if row is None else {k: row[k] for k in ("problems", "success_rate", "symbolic_success_rate",
                                                             "plan_found_rate", "planning_s_median")}

    stages = {
        "collect": {
            "samples": total["samples"], "per_objects": {n: s["samples"] for n, s in meta["stats"]["per_objects"].items()},
            "interactions": interactions, "interactions_per_s": interactions / collect_wall if collect_wall else None,
            "interactions_per_s_per_worker": total.get("interactions_per_s_per_worker"),
            "grasp_success_rate": total.get("grasp_success_rate"), "workers": cfg.workers, "path": str(p["data"]),
        },
        "train": {
            "model": f"relational ({train_cfg['model'].get('relation', 'dot')} relations, {train_cfg['model']['frame']} frame)",
            "epochs": len(metrics_rows), "best_epoch": best.get("epoch"), "best_val_error_cm": best.get("val_error_cm"),
            "n_parameters": train_cfg.get("n_parameters"), "path": str(p["run"]),
        },
        "evaluate": {
            "test_effect_error_cm": ev["effect"]["sum_cm"], "test_effect_error_cm_padded": ev["effect"]["sum_cm_padded"],
            "test_samples": ev["effect"].get("n_samples"), "path": str(p["eval"] / "metrics.json"),
        },
        "extract": {
            "operators": len(operators),
            "lifted_effects": sum(len(o.get("lifted_effects", [])) for o in operators),
            "domain_pddl_bytes": (p["domain"] / "domain.pddl").stat().st_size,
            "train_exact_match": st.get("train_exact_match"), "heldout_exact_match": st.get("heldout_exact_match"),
            "heldout_samples": st.get("heldout_samples"), "path": str(p["domain"]),
        },
        "planning": {
            "per_objects": {str(n): {"learned": plan_row("learned", n), "reference": plan_row("reference", n)}
                            for n in cfg.plan_objects},
            "path": str(p["planning"] / "planning.json"),
        },
    }
    for name, entry in record.items():
        stages[name]["wall_s"] = entry.get("wall_s")
        stages[name]["skipped"] = bool(entry.get("skipped"))
    return {"config": _jsonable(asdict(cfg)), "stages": stages, "wall_s": round(wall_s, 3),
            "stage_wall_s": round(sum(float(e.get("wall_s") or 0) for e in record.values()), 3),
            "machine": machine(), "git_head": git_head(),
            "command": " ".join(["python -m", PROG, *argv])}


def _pct(v) -> str:
    return "-" if v is None else f"{v:.0%}"


def _num(v, f="{:.2f}") -> str:
    return "-" if v is None else f.format(v)


def markdown(s: dict) -> str:
    st, cfg = s["stages"], s["config"]
    c, t, e, x, pl = (st[k] for k in STAGES)

    def wall(row):
        return f"{row['wall_s']:.0f}" + (" (earlier run)" if row.get("skipped") else "")

    per = ", ".join(f"{n} objects: {k}" for n, k in c["per_objects"].items())
    plan_bits, medians = [], []
    for n, row in pl["per_objects"].items():
        lr, rf = row["learned"], row["reference"]
        plan_bits.append(f"{n} objects {_pct(lr and lr['success_rate'])} vs {_pct(rf and rf['success_rate'])}")
        medians.append(f"{n}: {_num(lr and lr['planning_s_median'])} / {_num(rf and rf['planning_s_median'])} s")
    lines = [
        f"# Reproduce{' (quick)' if cfg['quick'] else ''}: collect -> train -> evaluate -> extract -> plan",
        "",
        f"Command: `{s['command']}`  ",
        f"Output folder: `{cfg['out']}`; machine: {machine_text(s['machine'])} at the end; code {s['git_head']}.  ",
        f"Seeds: data {cfg['data_seed']}, model {cfg['model_seed']}, extraction {cfg['extract_seed']}; "
        f"planning problems 10000 + 1000 n + i.",
        "",
        "| stage | main figure | wall s |",
        "|---|---|---|",
        f"| 1. collect | {c['samples']} samples ({per}), {_num(c['interactions_per_s'], '{:.1f}')} interactions/s "
        f"with {c['workers']} workers | {wall(c)} |",
        f"| 2. train | {t['model']}: {t['epochs']} epochs, best validation error {_num(t['best_val_error_cm'], '{:.3f}')} cm "
        f"(epoch {t['best_epoch']}) | {wall(t)} |",
        f"| 3. evaluate | test effect error **{_num(e['test_effect_error_cm'], '{:.3f}')} cm** "
        f"({e['test_samples']} test samples) | {wall(e)} |",
        f"| 4. extract | **{x['operators']} operators**, {x['lifted_effects']} quantified conditional effects, "
        f"domain.pddl {x['domain_pddl_bytes'] / 1024:.1f} KB; held-out exact match **{_pct(x['heldout_exact_match'])}** "
        f"(training {_pct(x['train_exact_match'])}) | {wall(x)} |",
        f"| 5. planning | physical success, learned vs reference: **{'; '.join(plan_bits)}**; "
        f"median planning s (learned / reference) {'; '.join(medians)} | {wall(pl)} |",
        f"| total | | {s['stage_wall_s']:.0f} |",
        "",
        f"Planning ({cfg['problems']} problems per object count, {cfg['planner']}, {cfg['timeout']:g} s per call):",
        "",
        "| objects | domain | problems | success (physical) | symbolic success | plan found | planning s median |",
        "|---|---|---|---|---|---|---|",
    ]
    for n, row in pl["per_objects"].items():
        for dom in ("learned", "reference"):
            r = row[dom]
            if r is None:
                continue
            lines.append(f"| {n} | {dom} | {r['problems']} | {_pct(r['success_rate'])} | "
                         f"{_pct(r['symbolic_success_rate'])} | {_pct(r['plan_found_rate'])} | "
                         f"{_num(r['planning_s_median'])} |")
    return "\n".join(lines) + "\n"


def write_summary(cfg: ReproduceConfig, summary: dict) -> list[Path]:
    out = Path(cfg.out)
    text_json = dumps(summary, indent=1) + "\n"
    text_md = markdown(summary)
    targets = [out]
    if not cfg.quick:
        targets.append(("reproduce", RESULTS))
    elif cfg.write_results:
        targets.append(("reproduce_quick", RESULTS))
    written = []
    for t in targets:
        name, folder = ("summary", t) if isinstance(t, Path) else t
        folder.mkdir(parents=True, exist_ok=True)
        for ext, text in (("json", text_json), ("md", text_md)):
            path = folder / f"{name}.{ext}"
            write_text(path, text)
            written.append(path)
    return written


# ------------------------------------------------------------------------------------------
# Entry point
# ------------------------------------------------------------------------------------------
def run_argv(argv=None) -> dict:
    """Run the pipeline; -> the summary dict. Failures raise common.cli.Exit, its one line
    already on stderr: bad input 2, a failed stage 1, Ctrl-C 130."""
    argv = list(sys.argv[1:] if argv is None else argv)
    cfg = parse(argv)
    start = time.perf_counter()
    import torch  # the training stage sets torch's thread count and determinism for the process

    torch_state = torch.get_num_threads(), torch.are_deterministic_algorithms_enabled()
    try:
        record = run_stages(cfg)
        summary = summarise(cfg, record, time.perf_counter() - start, argv)
        written = write_summary(cfg, summary)
    except BadInput as e:
        raise exit_with(PROG, BAD_INPUT, e) from None
    except StageFailed as e:
        raise exit_with(PROG, FAILED, f"{e}; finished stages are kept in {cfg.out}, rerun to resume") from None
    except KeyboardInterrupt:
        msg = f"{PROG}: interrupted; finished stages are kept in {cfg.out}, rerun to resume"
        print(msg, file=sys.stderr)
        raise Exit(INTERRUPTED, msg) from None
    finally:
        torch.set_num_threads(torch_state[0])
        torch.use_deterministic_algorithms(torch_state[1])
    print(markdown(summary))
    print(f"wrote {', '.join(str(w) for w in written)}")
    return summary


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes) of run_argv(argv)."""
    return exit_code(PROG, run_argv, argv)


if __name__ == "__main__":
    raise SystemExit(main())
