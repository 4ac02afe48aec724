"""The stages of `benchmarks.reproduce` and their runner: the pipeline's settings
(`ReproduceConfig`, the `QUICK` preset, `validate`), each stage's entry point and arguments
(`STAGE_MODULES`, `stage_argv`), its outputs on disk, and `run_stages`, which runs, skips or
resumes each stage in-process as OUT/stages.json records it."""
from __future__ import annotations

import importlib
import json
import os
import shutil
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

from common.cli import Exit, write_text
from common.exit_codes import INTERRUPTED, OK
from learning.models import RELATIONS

PROG = "benchmarks.reproduce"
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
# 3000 samples per count: with the fast mode's checked free-space moves (more lifts simulated,
# more blocks ride along) 1500 gave a model whose operators reached 0 of 8 2-object goals
QUICK = dict(out="runs/reproduce_quick", objects=(2, 3), samples=3000, shard_size=1500,
             epochs=300, time_budget=None, min_support=20, plan_objects=(2, 3), problems=8,
             timeout=20.0)


class BadInput(Exception):
    """Exit 2 with this one-line message."""


class StageFailed(Exception):
    """Exit 1 with this one-line message."""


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
