"""Golden test: the committed default domain (default_model/domain/) is what the writers make
from its operators.json, byte for byte. A change to symbolic.pddl's output, or an edit of one
committed file without the others, fails here; re-extract (symbolic.extract) or rewrite the
PDDL from operators.json and commit them together."""
from __future__ import annotations

from pathlib import Path

import pytest

from symbolic.operators import OperatorSet
from symbolic.pddl import read_domain, write_domain, write_prob_domain

DOMAIN = Path(__file__).resolve().parent.parent / "default_model" / "domain"


@pytest.fixture(scope="module")
def ops():
    return OperatorSet.load(DOMAIN / "operators.json")


@pytest.mark.parametrize("name, writer", [("domain.pddl", write_domain), ("domain_prob.pddl", write_prob_domain)])
def test_committed_pddl_is_what_the_writer_makes(ops, tmp_path, name, writer):
    written = writer(ops, tmp_path / name)
    assert written.read_text() == (DOMAIN / name).read_text(), f"default_model/domain/{name} is stale"


def test_operators_json_round_trips(ops, tmp_path):
    assert ops.save(tmp_path / "operators.json").read_text() == (DOMAIN / "operators.json").read_text()


def test_committed_domain_reads_back_with_one_action_per_operator(ops):
    domain = read_domain(DOMAIN / "domain.pddl")
    assert sorted(a.name for a in domain.actions) == sorted(op.name for op in ops.operators)
    assert len(ops.operators) > 0
