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

import json
import os
import shutil
import sys
from pathlib import Path

import torch

from . import checkpoint
from .cli import Parser, run_reporting

PROG = "learning.export"
DOMAIN_FILES = ("operators.json", "domain.pddl", "domain_prob.pddl", "report.md", "config.json")
KEEP = ("model_config", "model", "normaliser", "train_config", "state")


def export(run: str | os.PathLike, domain: str | os.PathLike, out: str | os.PathLike) -> Path:
    run, domain, out = Path(run), Path(domain), Path(out)
    model, meta = checkpoint.load_model(run / "model.pt")  # it must rebuild before we ship it
    missing = [f for f in DOMAIN_FILES if not (domain / f).is_file()]
    if missing:
        raise checkpoint.CheckpointError(f"{domain}: not a domain folder (missing {', '.join(missing)})")
    (out / "domain").mkdir(parents=True, exist_ok=True)
    slim = {**{k: meta[k] for k in KEEP if k in meta}, "model": model.state_dict()}
    tmp = out / "model.pt.tmp"
    torch.save(slim, tmp)
    os.replace(tmp, out / "model.pt")
    info = {"source_run": str(run), "source_domain": str(domain)}
    for name, path in (("config", run / "config.json"), ("eval", run / "eval" / "metrics.json")):
        if path.is_file():
            data = json.loads(path.read_text())
            if name == "eval":  # the headline figures only; the per-sample arrays stay behind
                data = {k: data[k] for k in ("effect", "sequence", "split", "epoch") if k in data}
            info[name] = data
    (out / "run.json").write_text(json.dumps(info, indent=1, default=str) + "\n")
    for f in DOMAIN_FILES:
        shutil.copyfile(domain / f, out / "domain" / f)
    return out


def main(argv=None) -> Path:
    p = Parser(prog=PROG, description="Export a run and its domain as a small model folder.")
    p.add_argument("--run", required=True, help="training run folder (model.pt)")
    p.add_argument("--domain", required=True, help="symbolic.extract output folder")
    p.add_argument("--out", required=True, help="output folder, e.g. default_model")
    a = p.parse_args(argv)
    out = run_reporting(PROG, lambda _: export(a.run, a.domain, a.out), None, a.out,
                        (checkpoint.CheckpointError,))
    print(f"{PROG}: wrote {out}/model.pt, {out}/run.json, {out}/domain/", file=sys.stderr)
    return out


if __name__ == "__main__":
    main()
