"""Export a trained run and its extracted domain as a small, self-contained model folder.

    python -m learning.export --run runs/main_pair --domain domains/main_pair --out default_model

Writes OUT/model.pt (model config, weights with their normalisation statistics, the
training config and the best epoch: no optimizer state, no RNG state, about a third of a
training checkpoint), OUT/run.json (the run's config.json and, when present, its
eval/metrics.json), and OUT/domain/ (operators.json, domain.pddl, domain_prob.pddl,
report.md, config.json of the extraction; symbols.npz is left out: it is data, not model).
This is how the embedded default_model/ is made (see default_model/README.md); OUT is then
a run folder for `--run` and OUT/domain a domain folder for `--domain`.
"""
from __future__ import annotations

if __name__ == "__main__":  # Ctrl-C while torch loads (seconds): one line and exit 130, not a traceback
    from common.cli import interrupt_quietly_while_importing

    interrupt_quietly_while_importing("learning.export")

import json
import os
import shutil
import sys
from pathlib import Path

import torch

from common.cli import (Parser, UsageError, atomic_file, exit_code, exit_with, require_dir, require_out_dir,
                        run_reporting, write_json)
from common.exit_codes import BAD_INPUT

from . import checkpoint

PROG = "learning.export"
DOMAIN_FILES = ("operators.json", "domain.pddl", "domain_prob.pddl", "report.md", "config.json")
KEEP = ("model_config", "model", "normaliser", "train_config", "state")
OWN = ("model.pt", "run.json", "domain", "README.md")  # what an export folder holds (README.md: default_model's)


def export(run: str | os.PathLike, domain: str | os.PathLike, out: str | os.PathLike) -> Path:
    run, domain, out = Path(run), Path(domain), Path(out)
    model, meta = checkpoint.load_model(run / "model.pt")  # it must rebuild before we ship it
    missing = [f for f in DOMAIN_FILES if not (domain / f).is_file()]
    if missing:
        raise checkpoint.CheckpointError(f"{domain}: not a domain folder (missing {', '.join(missing)})")
    from symbolic.operators import OperatorSet

    try:
        ops = OperatorSet.load(domain / "operators.json")
    except ValueError as e:
        raise checkpoint.CheckpointError(str(e)) from None
    recorded, mine = ops.stats.get("model_fingerprint"), checkpoint.fingerprint(model)
    if recorded is not None and recorded != mine:  # domains extracted before fingerprints pass
        raise UsageError(f"--domain {domain} was extracted from another model (weights {recorded}; "
                         f"{run / 'model.pt'} has {mine}): give the run the domain was extracted from")
    (out / "domain").mkdir(parents=True, exist_ok=True)
    slim = {**{k: meta[k] for k in KEEP if k in meta}, "model": model.state_dict()}
    with atomic_file(out / "model.pt", "wb") as f:
        torch.save(slim, f)
    info = {"source_run": str(run), "source_domain": str(domain)}
    for name, path in (("config", run / "config.json"), ("eval", run / "eval" / "metrics.json")):
        if path.is_file():
            data = json.loads(path.read_text())
            if name == "eval":  # the headline figures only; the per-sample arrays stay behind
                data = {k: data[k] for k in ("effect", "sequence", "split", "epoch") if k in data}
            info[name] = data
    write_json(out / "run.json", info, indent=1)
    for f in DOMAIN_FILES:
        shutil.copyfile(domain / f, out / "domain" / f)
    return out


def run_argv(argv=None) -> Path:
    """Parse argv and export -> the output folder. Failures raise common.cli.Exit, its one
    line already on stderr: 2 bad input (flags, a missing run or domain folder), 1 an
    unreadable checkpoint, an incomplete domain folder, OS errors."""
    p = Parser(prog=PROG, description="Export a run and its domain as a small model folder.")
    p.add_argument("--run", required=True, help="training run folder (model.pt)")
    p.add_argument("--domain", required=True, help="symbolic.extract output folder")
    p.add_argument("--out", required=True, help="output folder, e.g. default_model")
    a = p.parse_args(argv)
    try:
        require_dir(a.run, "--run", "run folder")
        require_dir(a.domain, "--domain", "domain folder")
        require_out_dir(a.out)
        require_out_dir(Path(a.out) / "domain")
        others = sorted(set(os.listdir(a.out)) - set(OWN)) if os.path.isdir(a.out) else []
        if others:  # a training run, a dataset, ...: exporting there would mix or replace its files
            more = f" and {len(others) - 3} more" if len(others) > 3 else ""
            raise UsageError(f"--out {a.out} holds other files ({', '.join(others[:3])}{more}); "
                             "export into an empty folder or an earlier export")
    except UsageError as e:
        raise exit_with(PROG, BAD_INPUT, e) from None
    out = run_reporting(PROG, lambda _: export(a.run, a.domain, a.out), None, a.out,
                        (checkpoint.CheckpointError,))
    print(f"{PROG}: wrote {out}/model.pt, {out}/run.json, {out}/domain/", file=sys.stderr)
    return out


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes) of run_argv(argv)."""
    return exit_code(PROG, run_argv, argv)


if __name__ == "__main__":
    raise SystemExit(main())
