"""Where the embedded default model and its extracted domain live.

`default_model/` at the repository root holds a small trained Relational DeepSym
(`model.pt`: config and weights only) and the PDDL domain extracted from it
(`domain/`: operators.json, domain.pddl, domain_prob.pddl, report.md). The planning and
symbolic CLIs use them when no --run / --domain is given. default_model/README.md gives
the commands that regenerate both and the figures they reach.
"""
from __future__ import annotations

import pathlib

DEFAULT_DIR = pathlib.Path(__file__).resolve().parent.parent / "default_model"
DEFAULT_RUN = DEFAULT_DIR  # a run folder: holds model.pt
DEFAULT_DOMAIN = DEFAULT_DIR / "domain"  # a domain folder: holds operators.json


def run_or_default(run: str | None) -> str:
    return str(DEFAULT_RUN) if run is None else run


def domain_or_default(domain: str | None) -> str:
    return str(DEFAULT_DOMAIN) if domain is None else domain
