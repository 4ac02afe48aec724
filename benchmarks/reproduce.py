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
also copied to benchmarks/results/reproduce.{json,md}. --quick: 2 and 3 objects, 1500
samples each, 300 epochs (deterministic), --min-support 20, planning 2 and 3 objects with 8
problems each; OUT = runs/reproduce_quick, and the summary goes to
benchmarks/results/reproduce_quick.{json,md} only with --write-results.

At the end: OUT/summary.json and OUT/summary.md (one row per stage: its main figure and its
wall time), also printed.

Exit codes (common.exit_codes): 0 done; 2 bad input (one line on stderr, e.g. a negative
--samples or an OUT that holds something else); 1 a stage failed (one line naming the stage;
finished stages are kept, rerun the same command to resume); 130 Ctrl-C.
"""
from __future__ import annotations

import importlib
import json
import os
import shutil
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

from benchmarks.common import git_head, machine, machine_text
from common.cli import Exit, Parser, dumps, exit_code, exit_with, write_text
from common.exit_codes import BAD_INPUT, FAILED, INTERRUPTED, OK
from learning.models import RELATIONS

PROG = "benchmarks.reproduce"
RESULTS = Path(__file__).resolve().parent / "results"
STAGE_MODULES = {"collect": "perception.collect", "train": "learning.train", "evaluate": "learning.evaluate",
                 "extract": "symbolic.extract", "planning": "benchmarks.planning"}  # each has main(argv)
STAGES = tuple(STAGE_MODULES)
RECORD = "stages.json"


@dataclass
class ReproduceConfig:
    """What `python -m benchmarks.reproduce` runs with (the full-mode defaults; see QUICK)."""

    out: str = "runs/reproduce"  # one folder for every stage's output (data/, run/, domain/, planning/)
    quick: bool = False  # the small preset (QUICK below): minutes instead of an hour
    force: bool = False  # redo every stage, even finished ones
    write_results: bool = False  # with --quick: also write benchmarks/results/reproduce_quick.{json,md}
    progress: bool = True  # the stages' progress bars (stderr)
    # 1. collect
    objects: tuple[int, ...] = (2, 3, 4)  # object counts of the training data
    samples: int = 20000  # kept transitions per object count
    workers: int = 2  # collection worker processes (never changes the data)
    shard_size: int = 1000  # samples per shard (part of the data's identity)
    data_seed: int = 100  # root seed of the collection (planning problems use seeds >= 10000)
    # 2. train
    model_seed: int = 0  # initial weights, batch order, Gumbel noise
    relation: str = "pairwise"  # relation heads: "pairwise" (a pair MLP, ours) | "dot" (the paper's q.k)
    bits: int = 4  # object-symbol bits
    heads: int = 4  # relation heads
    symbolic_weight: float = 0.0  # weight of the transition loss (learning.transition; 0: the paper's loss)
    symbolic_targets: str = "frozen"  # its post-state targets: "frozen" | "trained"
    epochs: int | None = None  # fixed number of epochs (deterministic); None: use time_budget
    time_budget: float | None = 420.0  # seconds of training when epochs is None
    threads: int = 1  # torch threads (training and evaluation); 1: more on shared cores oversubscribes
                      # them (40x slower here), and weights are reproducible for a fixed count
    # 4. extract (compact settings, so that Fast Downward grounds the domain)
    max_depth: int = 5  # depth of every decision tree
    min_support: int = 200  # transitions per leaf (scaled with the data size: ~0.3% of it)
    min_probability: float = 0.5  # leaves whose main effect has a lower share give no operator
    extract_seed: int = 0  # the held-out split of the extraction
    # 5. planning benchmark (problem seeds 10000 + 1000 n + i: disjoint from the data seeds)
    plan_objects: tuple[int, ...] = (2, 3, 4, 5, 6)  # object counts of the planning problems
    problems: int = 20  # problems per object count (learned and reference domain each)
    planner: str = "fast-downward"  # or "pyperplan"
    timeout: float = 30.0  # planner time limit per call (s)


# The --quick preset: well under 10 minutes on 2 shared cores (about 2 minutes measured: collect
# ~35-50 s, 300 epochs ~65 s at 1 thread, evaluate + extract ~3 s, 32 planning problems ~12 s).
QUICK = dict(out="runs/reproduce_quick", objects=(2, 3), samples=1500, shard_size=750,
             epochs=300, time_budget=None, min_support=20, plan_objects=(2, 3), problems=8,
             timeout=20.0)


class BadInput(Exception):
    """Exit 2 with this one-line message."""


class StageFailed(Exception):
    """Exit 1 with this one-line message."""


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


def validate(cfg: ReproduceConfig) -> None:
    def positive(name, v):
        if v is not None and not v > 0:
            raise BadInput(f"--{name} must be positive, got {v}")

    for name in ("samples", "workers", "shard_size", "epochs", "time_budget", "threads", "min_support",
                 "problems", "timeout", "bits", "heads", "max_depth"):
        positive(name.replace("_", "-"), getattr(cfg, name))
    for name in ("data_seed", "model_seed"):
        if getattr(cfg, name) < 0:
            raise BadInput(f"--{name.replace('_', '-')} must be non-negative, got {getattr(cfg, name)}")
    if cfg.epochs is None and cfg.time_budget is None:
        raise BadInput("give --epochs or --time-budget")
    if cfg.symbolic_weight < 0:
        raise BadInput(f"--symbolic-weight must not be negative, got {cfg.symbolic_weight}")
    if cfg.relation not in RELATIONS:
        raise BadInput(f"--relation must be one of {', '.join(RELATIONS)}, got {cfg.relation!r}")
    for name in ("objects", "plan_objects"):
        counts = getattr(cfg, name)
        if not counts or len(set(counts)) != len(counts) or any(not 2 <= n <= 8 for n in counts):
            raise BadInput(f"--{name.replace('_', '-')} takes distinct object counts in 2..8, got "
                           f"{' '.join(map(str, counts)) or 'none'}")
    if not 0 < cfg.min_probability <= 1:
        raise BadInput(f"min_probability must be in (0, 1], got {cfg.min_probability}")
    out = Path(cfg.out)
    if out.exists() and not out.is_dir():
        raise BadInput(f"--out {cfg.out} exists and is not a folder")
    if out.is_dir() and any(out.iterdir()) and not (out / RECORD).is_file():
        raise BadInput(f"--out {cfg.out} is not empty and holds no {RECORD} (not a reproduce folder); "
                       "refusing to write into it")


# ------------------------------------------------------------------------------------------
# Stages
# ------------------------------------------------------------------------------------------
def paths(cfg: ReproduceConfig) -> dict:
    out = Path(cfg.out)
    return {"data": out / "data", "run": out / "run", "eval": out / "run" / "eval",
            "domain": out / "domain", "planning": out / "planning"}


def stage_argv(cfg: ReproduceConfig) -> dict[str, list[str]]:
    """Each stage's arguments (without progress flags: those do not change the result)."""
    p = {k: str(v) for k, v in paths(cfg).items()}
    train = ["--data", p["data"], "--out", p["run"], "--model", "relational", "--frame", "state",
             "--relation", cfg.relation, "--seed", str(cfg.model_seed), "--bits", str(cfg.bits),
             "--heads", str(cfg.heads), "--threads", str(cfg.threads)]
    train += ["--epochs", str(cfg.epochs)] if cfg.epochs is not None else ["--time-budget", str(cfg.time_budget)]
    if cfg.symbolic_weight > 0:  # only then: folders made with the paper's loss keep their recorded arguments
        train += ["--symbolic-weight", str(cfg.symbolic_weight), "--symbolic-targets", cfg.symbolic_targets]
    return {
        "collect": ["--objects", *map(str, cfg.objects), "--samples", str(cfg.samples), "--workers",
                    str(cfg.workers), "--seed", str(cfg.data_seed), "--shard-size", str(cfg.shard_size),
                    "--out", p["data"]],
        "train": train,
        "evaluate": ["--run", p["run"], "--data", p["data"], "--no-plots", "--threads", str(cfg.threads)],
        "extract": ["--run", p["run"], "--data", p["data"], "--out", p["domain"], "--max-depth",
                    str(cfg.max_depth), "--min-support", str(cfg.min_support), "--min-probability",
                    str(cfg.min_probability), "--seed", str(cfg.extract_seed)],
        "planning": ["--run", p["run"], "--domain", p["domain"], "--objects", *map(str, cfg.plan_objects),
                     "--problems", str(cfg.problems), "--planner", cfg.planner, "--timeout", str(cfg.timeout),
                     "--out", p["planning"]],
    }


def _portable(cfg: ReproduceConfig, argv: list[str]) -> list[str]:
    """The argv as recorded in stages.json: OUT spelled {out}, so that the folder can move."""
    out = str(Path(cfg.out))
    return [a.replace(out, "{out}", 1) if a == out or a.startswith(out + os.sep) else a for a in argv]


def outputs_present(cfg: ReproduceConfig, stage: str) -> bool:
    """Does the stage's output look finished (its files on disk)?"""
    p = paths(cfg)
    if stage == "collect":
        try:
            meta = json.loads((p["data"] / "meta.json").read_text())
        except (OSError, ValueError):
            return False
        return bool(meta.get("complete"))
    if stage == "train":
        return all((p["run"] / f).is_file() for f in ("model.pt", "last.pt", "config.json"))
    if stage == "evaluate":
        return (p["eval"] / "metrics.json").is_file()
    if stage == "extract":
        return all((p["domain"] / f).is_file() for f in ("operators.json", "domain.pddl", "config.json"))
    return (p["planning"] / "planning.json").is_file()


def _clear(cfg: ReproduceConfig, stage: str) -> None:
    """Remove a stage's own output folder before it is redone from scratch."""
    p = paths(cfg)
    target = {"train": p["run"], "evaluate": p["eval"], "extract": p["domain"], "planning": p["planning"]}.get(stage)
    if target is not None and target.exists():
        shutil.rmtree(target)


def _call(stage: str, argv: list[str], log: Path):
    """Run one entry point in-process (its run_argv when it has one: the result, else its
    main: the exit code); its one-line errors become StageFailed."""
    mod = importlib.import_module(STAGE_MODULES[stage])
    call = getattr(mod, "run_argv", mod.main)
    return _check(stage, mod, lambda: call(argv), log)


def _check(stage: str, mod, call, log: Path):
    try:
        result = call()
    except SystemExit as e:
        if e.code in (OK, None):
            return OK
        if e.code == INTERRUPTED:  # the stage was interrupted (Ctrl-C): the run stops as interrupted, resumable
            raise KeyboardInterrupt from None
        if isinstance(e, Exit):  # its line is on stderr already
            msg = e.message
        else:
            msg = str(e.code).strip().splitlines()[0] if isinstance(e.code, str) else f"exit code {e.code}"
        raise StageFailed(f"{stage} failed: {msg}") from None
    except (KeyboardInterrupt, StageFailed):
        raise
    except Exception as e:  # noqa: BLE001 - a crash inside a stage: one line, traceback to a file
        import traceback

        log.write_text(traceback.format_exc())
        first = str(e).strip().splitlines()[0] if str(e).strip() else ""
        raise StageFailed(f"{stage} crashed: {type(e).__name__}: {first} (traceback in {log})") from None
    if isinstance(result, int) and result == INTERRUPTED:
        raise KeyboardInterrupt
    if isinstance(result, int) and result != OK:
        raise StageFailed(f"{stage} failed: {mod.__name__}.main returned exit code {result} (see its message above)")
    return result


def _load_record(cfg: ReproduceConfig) -> dict:
    path = Path(cfg.out) / RECORD
    if not path.is_file():
        return {}
    try:
        return json.loads(path.read_text()).get("stages", {})
    except (OSError, ValueError) as e:
        raise BadInput(f"{path}: unreadable ({e}); pass --force") from None


def _save_record(cfg: ReproduceConfig, record: dict) -> None:
    write_text(Path(cfg.out) / RECORD, json.dumps({"config": _jsonable(asdict(cfg)), "stages": record}, indent=1) + "\n")


def _jsonable(d: dict) -> dict:
    return {k: list(v) if isinstance(v, tuple) else v for k, v in d.items()}


def run_stages(cfg: ReproduceConfig) -> dict:
    """Run (or skip, or resume) the five stages; -> the stage record."""
    argvs = stage_argv(cfg)
    portable = {k: _portable(cfg, v) for k, v in argvs.items()}
    out = Path(cfg.out)
    record = {} if cfg.force else _load_record(cfg)
    for stage in STAGES:  # refuse before doing anything if a stage was made differently
        old = record.get(stage)
        if old is not None and old.get("argv") != portable[stage]:
            raise BadInput(f"{out}: the {stage} stage was run with other arguments ({' '.join(old['argv'])}); "
                           "pass --force or another --out")
    out.mkdir(parents=True, exist_ok=True)
    _save_record(cfg, record)
    log = out.resolve() / "error.log"  # a crashing stage's traceback
    redo = cfg.force  # once a stage runs, later stages are redone from scratch
    for stage in STAGES:
        old = record.get(stage, {})
        if not redo and old.get("done") and outputs_present(cfg, stage):
            old["skipped"] = True
            print(f"{PROG}: {stage}: finished before ({old.get('wall_s', 0):.0f} s), skipped", file=sys.stderr)
            continue
        resume = not redo and bool(old) and not old.get("done")
        argv = list(argvs[stage])
        if stage == "collect":
            if (paths(cfg)["data"] / "meta.json").exists():
                argv.append("--resume" if resume else "--force")
        else:
            if stage == "train" and resume:
                argv.append("--resume")
            elif not resume:
                _clear(cfg, stage)
        if not cfg.progress and stage in ("collect", "train", "extract"):
            argv.append("--no-progress")
        entry = {"argv": portable[stage], "done": False, "resumed": resume,
                 "wall_s": old.get("wall_s", 0.0) if resume else 0.0}
        record[stage] = entry
        _save_record(cfg, record)
        print(f"{PROG}: {stage}: {'resuming' if resume else 'running'} "
              f"{STAGE_MODULES[stage]} {' '.join(argv)}", file=sys.stderr, flush=True)
        start = time.perf_counter()
        try:
            result = _call(stage, argv, log)
        finally:
            entry["wall_s"] = round(entry["wall_s"] + time.perf_counter() - start, 3)
            _save_record(cfg, record)
        if stage == "train" and isinstance(result, dict):
            entry["result"] = result
            if not result.get("finished", True):
                raise StageFailed("train stopped before the end of its schedule; rerun to resume")
        if not outputs_present(cfg, stage):
            raise StageFailed(f"{stage} finished but its outputs are missing in {out}")
        entry["done"] = True
        entry["skipped"] = False
        _save_record(cfg, record)
        redo = True
    return record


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
