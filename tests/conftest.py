"""Shared test fixtures. Shared helper code lives in tests/helpers/ (imported as `helpers`):
  helpers.transitions  synthetic transition data shaped like perception's, and its writer;
  helpers.blocks       the toy blocks world that is the ground truth of the symbolic tests.
No test file imports another test file.
"""
from __future__ import annotations

import os
import sys

import pytest

# pytest's default import mode puts tests/ on sys.path already; this keeps `import helpers`
# working under --import-mode=importlib too.
_HERE = os.path.dirname(os.path.abspath(__file__))
if _HERE not in sys.path:
    sys.path.insert(0, _HERE)

from helpers.transitions import make_transitions, write_dataset  # noqa: E402


@pytest.fixture(scope="module")
def data_dir(tmp_path_factory):
    """A small synthetic dataset on disk (30 episodes x 4 steps, 2-3 objects, seed 11), one per
    test module, in perception's shard format."""
    return write_dataset(make_transitions(30, 4, (2, 3), seed=11), tmp_path_factory.mktemp("d") / "syn")
