"""What training into a run folder means (`learning.train`): a folder that holds a run is
refused unless --resume continues it (with the run's own settings: `_resume_config`) or
--force clears the run's own files (`RUN_FILES`, eval/); the metrics rows on disk before
each checkpoint, and those past the checkpoint dropped on --resume."""
from __future__ import annotations

import hashlib
import json
import os
import shutil
from dataclasses import asdict, fields
from typing import Optional

from common.cli import UsageError, note, require_out_dir, write_text

from . import checkpoint
from .train_config import PROG, Config, _flag, _show

# a run's own files: what --force clears; any of the first four in --out means "holds a run"
RUN_FILES = ("model.pt", "last.pt", "config.json", "metrics.jsonl")
OWN = RUN_FILES + ("eval",)
FOREIGN = ("meta.json", "operators.json")  # a dataset's, a domain's: never a run folder
LENGTH = ("epochs", "time_budget")     # may change on --resume (replaced together)
MAY_CHANGE = LENGTH + ("threads", "stop_after", "progress")
NOT_SETTINGS = ("out", "resume", "force")


class Interrupted(Exception):
    """Ctrl-C during training; `saved` is the epoch last.pt holds."""

    def __init__(self, out: str, saved: int):
        self.out, self.saved = out, saved
        kept = f"{os.path.join(out, 'last.pt')} holds epoch {saved}" if saved else "no epoch had finished"
        super().__init__(f"{PROG}: interrupted at epoch {saved + 1}; resume with --resume ({kept})")


def _own(name: str) -> bool:
    """One of the run's own files, or a temporary file of one (common.cli.atomic_file's
    `<name>.<pid>.<random>.tmp`, or `<name>.tmp`)."""
    return name in OWN or (name.endswith(".tmp") and any(name.startswith(o + ".") for o in OWN))


def _fingerprint(folder: str) -> Optional[str]:
    """sha256 of a dataset's meta.json when it pins every shard by its own sha256, else None."""
    try:
        with open(os.path.join(folder, "meta.json"), "rb") as f:
            raw = f.read()
        shards = json.loads(raw).get("shards")
    except (OSError, ValueError, AttributeError):
        return None
    if not shards or not all(isinstance(x, dict) and x.get("sha256") for x in shards):
        return None
    return hashlib.sha256(raw).hexdigest()


def _load_resumable(path: str) -> dict:
    try:
        ckpt = checkpoint.load(path)
    except checkpoint.CheckpointError as e:
        raise checkpoint.CheckpointError(f"{e}; pass --force (without --resume) to start over") from None
    missing = [k for k in ("optimizer", "generator", "state", "train_config") if k not in ckpt]
    if missing:
        raise checkpoint.CheckpointError(f"{path}: not a resumable checkpoint (no {', '.join(missing)}); "
                                         "pass --force (without --resume) to start over")
    return ckpt


def _resume_config(cfg: Config, given: set, ckpt: dict) -> tuple[Config, dict]:
    """The run's settings from its checkpoint, with what this command line may change ->
    (config, {setting: [old, new]} for the changed ones). A setting given on the command
    line that differs from the run's, or other --data, raises UsageError."""
    names = {f.name for f in fields(Config)}
    saved = Config(**{k: v for k, v in ckpt["train_config"].items() if k in names})
    saved.model = ckpt["model_config"].get("kind", saved.model)
    redo = "start over with --force (without --resume)"
    for name in sorted(given - set(NOT_SETTINGS) - set(MAY_CHANGE) - {"data"}):
        new, old = getattr(cfg, name), getattr(saved, name)
        if name == "objects":
            new, old = (sorted(set(v)) if v else None for v in (new, old))
        if new != old:
            if isinstance(old, bool):
                was = f"{'with' if old else 'without'} {_flag(name)}"
            else:
                was = f"with {_flag(name)} {_show(old)}, not {_show(new)}"
            raise UsageError(f"{cfg.out}: the run was trained {was}; resume without {_flag(name)} or {redo}")
    rec = [str(d) for d in (saved.data or [])]
    rec_real = ckpt.get("data_realpaths") or [os.path.realpath(d) for d in rec]
    if "data" in given:
        fps = ckpt.get("data_fingerprints")
        same = [os.path.realpath(d) for d in cfg.data] == list(rec_real) or (
            fps is not None and len(fps) == len(cfg.data)
            and all(fp is not None and fp == _fingerprint(d) for fp, d in zip(fps, cfg.data)))
        if not same:
            raise UsageError(f"{cfg.out}: the run was trained on --data {_show(rec)}, not {_show(cfg.data)}; "
                             f"resume without --data or {redo}")
        data = list(cfg.data)
    else:  # where the data is now: its absolute path, else the path as it was given
        data = [r if os.path.isdir(r) else d for d, r in zip(rec, rec_real)]
    new = Config(**{**asdict(saved), "out": cfg.out, "resume": True, "force": False, "data": data,
                    "stop_after": cfg.stop_after, "progress": cfg.progress})
    if given & set(LENGTH):
        new.epochs, new.time_budget = cfg.epochs, cfg.time_budget
    if "threads" in given:
        new.threads = cfg.threads
    changed = {k: [getattr(saved, k), getattr(new, k)] for k in MAY_CHANGE
               if (k in given or (k in LENGTH and given & set(LENGTH))) and getattr(saved, k) != getattr(new, k)}
    done = ckpt["state"]["epoch"]
    if new.epochs is not None and new.epochs < done:
        raise UsageError(f"{cfg.out}: --epochs {new.epochs} is fewer than the {done} epochs the run has done")
    return new, changed


def _rewrite_metrics(path: str, upto_epoch: int) -> None:
    """Keep the rows of epochs 1..upto_epoch (the checkpoint's): rows of an epoch whose
    checkpoint was never written, and a line torn by a kill, are dropped."""
    if not os.path.isfile(path):
        return
    rows = {}
    with open(path) as f:
        for line in f:
            try:
                row = json.loads(line)
                epoch = int(row["epoch"])
            except (ValueError, KeyError, TypeError):
                continue
            if 1 <= epoch <= upto_epoch:
                rows[epoch] = line if line.endswith("\n") else line + "\n"
    write_text(path, "".join(rows[k] for k in sorted(rows)), fsync=True)


def _append_row(path: str, row: dict) -> None:
    with open(path, "a") as f:
        f.write(json.dumps(row) + "\n")
        f.flush()
        os.fsync(f.fileno())  # on disk before the checkpoint that records this epoch


def _clear_run(out: str) -> None:
    for name in os.listdir(out):
        if _own(name):
            target = os.path.join(out, name)
            if os.path.isdir(target) and not os.path.islink(target):
                shutil.rmtree(target)
            else:
                os.remove(target)


def _prepare(cfg: Config, given: set):
    """Decide what training into cfg.out means -> (config, checkpoint or None, changed
    settings, clear: whether the run's own files are to be cleared before training)."""
    out = cfg.out
    if not out.strip():
        raise UsageError("--out must name a folder")
    if os.path.exists(out) and not os.path.isdir(out):
        raise UsageError(f"--out {out} is a file, not a folder")
    require_out_dir(out)  # under a file, or read-only
    foreign = [n for n in FOREIGN if os.path.exists(os.path.join(out, n))]
    if foreign:
        raise UsageError(f"--out {out} holds another stage's files ({', '.join(foreign)}), not a run; "
                         "choose another folder")
    last_path = os.path.join(out, "last.pt")
    present = [f for f in RUN_FILES if os.path.exists(os.path.join(out, f))]
    ckpt, changed, clear = None, {}, False
    if cfg.resume and os.path.isfile(last_path):
        ckpt = _load_resumable(last_path)
        cfg, changed = _resume_config(cfg, given, ckpt)
    elif cfg.resume and "model.pt" in present:
        raise UsageError(f"{out} holds model.pt but no last.pt to resume from; "
                         "pass --force (without --resume) to start over")
    elif cfg.resume:  # nothing finished yet: a new run
        note(f"{PROG}: {last_path} not found; starting a new run")
        clear = bool(present)  # config.json / metrics.jsonl of a run killed in its first epoch
    elif present and not cfg.force:
        raise UsageError(f"{out} already holds a run ({', '.join(present)}); "
                         "pass --resume to continue it or --force to start over")
    elif cfg.force and os.path.isdir(out):
        names = os.listdir(out)
        others = sorted(n for n in names if not _own(n))
        if others and any(_own(n) for n in names):
            more = f" and {len(others) - 3} more" if len(others) > 3 else ""
            raise UsageError(f"{out}: --force clears only a run's own files ({', '.join(RUN_FILES)}, eval/) but the folder "
                             f"also holds {', '.join(others[:3])}{more}; remove them or choose another --out")
        clear = any(_own(n) for n in names)
    if not cfg.data:
        raise UsageError("--data is required (it may be left out only with --resume of a run that has last.pt)")
    for d in cfg.data:
        if not os.path.isdir(d):
            hint = " (the run's data; pass --data where it is now)" if ckpt is not None and "data" not in given else ""
            raise UsageError(f"{d}: no such data folder{hint}")
    return cfg, ckpt, changed, clear
