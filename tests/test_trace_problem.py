"""benchmarks.trace_problem: a benchmark problem step by step, what each step did and how the
scene differs from the goal after it."""

import json

import pytest

from benchmarks import trace_problem

pytestmark = pytest.mark.sim


def test_a_problem_is_traced_step_by_step_to_its_outcome(tmp_path, capsys):
    out = tmp_path / "trace.json"
    argv = ["--family", "stacked-piles", "--objects", "3", "--index", "0", "--out", str(out)]
    assert trace_problem.main(argv) == 0
    text = capsys.readouterr().out
    trace = json.loads(out.read_text())
    steps = trace["steps"]
    assert steps and all(s["step"] in text for s in steps)  # every executed step is printed
    # the judge's verdict after each step: the last one reached the goal, and so did the run
    assert steps[-1]["reached"] and trace["report"]["success"] and "outcome: reached" in text
    assert not (steps[-1]["extra_on"] or steps[-1]["missing_on"] or steps[-1]["on_table_differs"])
    assert trace["seed"] == 50_000 + 10_000 * 2 + 1000 * 3 + 0  # the benchmark's own problem


def test_a_trace_is_not_written_over_a_file(tmp_path, capsys):
    out = tmp_path / "trace.json"
    out.write_text("mine")
    assert trace_problem.main(["--objects", "3", "--out", str(out)]) == 2
    assert capsys.readouterr().err.count("\n") == 1 and out.read_text() == "mine"


def test_resting_differences_name_the_pairs_and_table_blocks():
    import numpy as np

    from perception.world import TABLE_TOP_Z

    def scene(positions):  # short blocks, upright
        f = np.zeros((len(positions), 9))
        f[:, 0] = 1.0
        f[:, 2:5] = positions
        f[:, 8] = 1.0
        return f

    z0, z1 = TABLE_TOP_Z + 0.025, TABLE_TOP_Z + 0.075
    goal = scene([(0.7, 0.0, z0), (0.7, 0.0, z1)])      # o1 on o0
    apart = scene([(0.7, 0.0, z0), (0.7, 0.2, z0)])     # both on the table
    diff = trace_problem.resting_differences(apart, goal)
    assert diff == {"extra_on": [], "missing_on": [[1, 0]], "on_table_differs": [1]}
    assert trace_problem.resting_differences(goal, goal) == {"extra_on": [], "missing_on": [], "on_table_differs": []}
