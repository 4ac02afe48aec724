"""One point of a sweep (train flags, seed, run folder): train -> evaluate -> the caller's
further stages (e.g. extract -> score), each stage skipped when its output exists, so an
interrupted sweep resumes where it stopped. What benchmarks.effect_frames,
benchmarks.effect_prediction and benchmarks.symbol_training run for every point.

- ``Stage``: a name, what it does (given the outputs of the stages before it) and, where it
  has one, the file that holds its output: when that file exists the stage is skipped and
  its output read back;
- ``run_point(flags, seed, run, ...)``: training (``learning.train --resume``: a finished run
  stops at once, an interrupted one continues from last.pt), evaluation on the test split
  (``learning.evaluate``), then ``then``; -> {stage name: output}, with "curve" (the rows of
  RUN/metrics.jsonl);
- ``once(done, make)``: a point's row, read from its done-file, or made and written there.

Failures: learning.train / learning.evaluate raise their common.cli.Exit (one line already on
stderr); a training run that stopped before its end (--stop-after) is a ``SweepError``.
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Optional, Sequence

from common.cli import write_json


class SweepError(Exception):
    """A stage that did not produce its output (one line, for the user)."""


def read_json(path) -> Any:
    """The JSON in `path`, or None when there is no such file."""
    path = Path(path)
    return json.loads(path.read_text()) if path.is_file() else None


@dataclass
class Stage:
    name: str
    run: Callable[[dict], Any]          # {earlier stage: output} -> this stage's output
    output: Optional[Path] = None       # its output file: when it exists the stage is skipped (None: always runs)
    read: Callable[[Path], Any] = read_json  # how a skipped stage's output is read back from `output`


def run_stages(stages: Sequence[Stage]) -> dict:
    """Run `stages` in order -> {name: output}; a stage whose output file exists is read, not run."""
    outputs: dict = {}
    for stage in stages:
        if stage.output is not None and Path(stage.output).exists():
            outputs[stage.name] = stage.read(Path(stage.output))
        else:
            outputs[stage.name] = stage.run(outputs)
    return outputs


def train_argv(flags: Sequence[str], seed: int, run, threads: int = 1, extra: Sequence[str] = ()) -> list:
    """The learning.train arguments of a point: `flags`, then seed, run folder, threads and
    --resume, then `extra`, which come last so that they override any of these (as a
    variant's own flags do)."""
    return [*flags, "--seed", str(seed), "--out", str(run), "--threads", str(threads), "--resume", "--no-progress",
            *extra]


def run_point(flags: Sequence[str], seed: int, run, *, threads: int = 1, extra: Sequence[str] = (),
              evaluate_flags: Sequence[str] = (), reuse_evaluation: bool = False,
              then: Sequence[Stage] = ()) -> dict:
    """Train (resume) -> evaluate -> `then` for one point -> {"train": the training summary,
    "evaluate": the test metrics, "curve": the rows of RUN/metrics.jsonl, **then's outputs}.
    `evaluate_flags`: more learning.evaluate flags (e.g. --data); with `reuse_evaluation`
    RUN/eval/metrics.json, when it exists, is the evaluation (a folder only this sweep
    evaluates; elsewhere an earlier evaluation may have been on other data, so it runs again)."""
    from learning import evaluate as lev, train as ltrain

    run = Path(run)

    def train(_):
        summary = ltrain.run_argv(train_argv(flags, seed, run, threads, extra))
        if not summary.get("finished"):  # a stopped run is not a point: it would be kept as done
            raise SweepError(f"{run}: training did not finish")
        return summary

    def evaluate(_):
        return lev.run_argv(["--run", str(run), *evaluate_flags, "--no-plots", "--threads", str(threads)])

    def curve(_):
        with open(run / "metrics.jsonl") as f:
            return [json.loads(line) for line in f if line.strip()]

    return run_stages([Stage("train", train),
                       Stage("evaluate", evaluate, run / "eval" / "metrics.json" if reuse_evaluation else None),
                       Stage("curve", curve), *then])


def once(done, make: Callable[[], dict]) -> dict:
    """A finished point's row from its done-file `done`; else make() -> the row, written to
    `done` (atomically: a point killed while writing is not done)."""
    row = read_json(done)
    if row is None:
        row = make()
        os.makedirs(Path(done).parent, exist_ok=True)
        write_json(done, row)
    return row
