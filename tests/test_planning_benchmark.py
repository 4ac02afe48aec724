"""benchmarks.planning: which problems it runs (--first), and its bad input."""
import json

import pytest

from benchmarks import planning as bench


def test_problem_sets_are_disjoint_per_count_and_index():
    seeds = {bench.make_problem(n, i)[0] for n in (2, 3) for i in (0, 99, 100, 999)}
    assert len(seeds) == 8


@pytest.mark.parametrize("argv", [["--first", "-1"], ["--first", "950", "--problems", "60"]])
def test_bad_first_is_a_one_line_error(argv, tmp_path, capsys):
    assert bench.main(["--reference-only", "--out", str(tmp_path), *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert "--first must be in" in err and len(err.splitlines()) == 1


@pytest.mark.sim
def test_first_moves_the_problems(tmp_path):
    assert bench.main(["--reference-only", "--problems", "1", "--objects", "2", "--first", "100",
                       "--timeout", "20", "--out", str(tmp_path)]) == 0
    (row,) = [json.loads(l) for l in (tmp_path / "raw" / "planning.jsonl").read_text().splitlines()]
    assert row["index"] == 100 and row["seed"] == bench.make_problem(2, 100)[0] == 10_000 + 2000 + 100
    meta = json.loads((tmp_path / "planning.json").read_text())["meta"]
    assert meta["problem_indices"] == [100, 100]


def test_a_goal_that_cannot_stand_is_drawn_again(monkeypatch):
    """A problem whose goal towers do not stand when built gets other towers for the same
    start (as in benchmarks.rearrangement) instead of stopping the benchmark."""
    from planning import episode, goals

    tried = []

    def run_problem(worlds, domain, scene, goal, seed, *args, **options):
        tried.append(goal.towers)
        if len(tried) == 1:
            raise goals.GoalError("the goal is physically impossible: its towers do not stand when built")
        return {"domain": domain, "objects": len(scene.types), "seed": seed, "goal": [list(t) for t in goal.towers]}

    monkeypatch.setattr(episode, "run_problem", run_problem)
    row = bench.run_one((None, None), "reference", 5, 3, None, "fast-downward", 1.0)
    assert row["attempt"] == 1 and row["towers"] == [list(t) for t in tried[1]]
    assert bench.make_problem(5, 3)[1] == bench.make_problem(5, 3, attempt=1)[1]  # the same start
