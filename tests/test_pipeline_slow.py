"""The whole pipeline on small data: every stage's output feeds the next (make test-slow)."""

import json

import pytest

pytestmark = [pytest.mark.slow, pytest.mark.sim]


def test_collect_train_extract_solve(tmp_path):
    from learning import evaluate, train
    from perception import collect
    from perception.dataset import load
    from planning import solve
    from symbolic import extract
    from symbolic.pddl import read_domain

    data, run, domain, plans = (tmp_path / name for name in ("data", "run", "domain", "plans"))
    assert collect.main(["--objects", "2", "3", "--samples", "600", "--workers", "2", "--seed", "3",
                         "--out", str(data), "--shard-size", "300", "--no-progress"]) == 0
    transitions = load(data)
    assert transitions.obj_pre.shape == (1200, 3, 9) and transitions.mask.sum() == 600 * 2 + 600 * 3

    summary = train.run_argv(["--data", str(data), "--model", "relational", "--seed", "0", "--epochs", "15",
                              "--out", str(run), "--no-progress"])
    assert summary["epochs"] == 15 and (run / "model.pt").is_file()
    evaluate.run_argv(["--run", str(run), "--data", str(data), "--no-plots"])
    metrics = json.loads((run / "eval" / "metrics.json").read_text())
    assert json.dumps(metrics)  # written and parseable

    assert extract.main(["--run", str(run), "--data", str(data), "--out", str(domain), "--no-progress",
                         "--max-depth", "4", "--min-support", "20"]) == 0
    read_domain(domain / "domain.pddl")  # unified-planning reads the written domain back

    code = solve.main(["--run", str(run), "--domain", str(domain), "--objects", "3", "--seed", "1",
                       "--goal", "o2 o0", "--execute", "--timeout", "60", "--out", str(plans)])
    assert code in (solve.EXIT_REACHED, solve.EXIT_NO_PLAN, solve.EXIT_PLANNER, solve.EXIT_NOT_REACHED)
    report = json.loads((plans / "report.json").read_text())
    assert report["towers"] == [["o2", "o0"]] and "success" in report
    assert (plans / "problem.pddl").read_text().startswith("(define")
