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
    returned = evaluate.run_argv(["--run", str(run), "--data", str(data), "--no-plots"])
    metrics = json.loads((run / "eval" / "metrics.json").read_text())
    assert metrics == json.loads(json.dumps(returned))  # the file is what evaluate returned
    # of this run's best checkpoint (model.pt), on the test split of both object counts
    assert metrics["run"] == str(run) and metrics["split"] == "test" and metrics["model_kind"] == "relational"
    assert metrics["epoch"] == summary["best_epoch"]
    effect, by_n = metrics["effect"], metrics["effect_by_objects"]
    assert len(effect["names"]) == len(effect["per_dim_cm"]) == 6
    assert effect["sum_cm"] == pytest.approx(sum(effect["per_dim_cm"]))
    assert set(by_n) == {"2", "3"} and sum(v["n_samples"] for v in by_n.values()) == effect["n_samples"] > 0
    assert effect["n_objects"] == 2 * by_n["2"]["n_samples"] + 3 * by_n["3"]["n_samples"]
    symbols = metrics["symbols"]
    assert sum(symbols["codes"].values()) == symbols["n_objects"] == effect["n_objects"]
    assert len(symbols["bit_on_rate"]) == symbols["n_bits"]
    # one action ahead, the trained model predicts the effects better than "nothing moves"
    sequence = metrics["sequence"]
    assert sequence["k"][0] == 1 and sequence["n_chains"][0] == effect["n_samples"]
    assert sequence["model"][0] < sequence["no_motion"][0]

    assert extract.main(["--run", str(run), "--data", str(data), "--out", str(domain), "--no-progress",
                         "--max-depth", "4", "--min-support", "20"]) == 0
    read_domain(domain / "domain.pddl")  # unified-planning reads the written domain back

    code = solve.main(["--run", str(run), "--domain", str(domain), "--objects", "3", "--seed", "1",
                       "--goal", "o2 o0", "--execute", "--timeout", "60", "--out", str(plans)])
    report = json.loads((plans / "report.json").read_text())
    # a small learned domain may reach the goal, find no plan, or execute plans that do not
    # reach it; the planner itself must not fail (exit 4), and the code is the report's status
    expected = {"reached": solve.EXIT_REACHED, "no-plan": solve.EXIT_NO_PLAN, "not-reached": solve.EXIT_NOT_REACHED}
    assert report["status"] in expected, report["message"]
    assert code == expected[report["status"]]
    assert report["towers"] == [["o2", "o0"]] and report["success"] is (code == solve.EXIT_REACHED)
    if report["status"] != "no-plan":
        assert report["plans"] and len(report["planning_seconds"]) == report["replans"] + 1
        assert all(step["action"] and isinstance(step["grasp_ok"], bool) for step in report["steps"])
    assert (plans / "problem.pddl").read_text().startswith("(define")
