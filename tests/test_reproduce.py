"""benchmarks.reproduce: the quick pipeline end to end, and its bad-input handling.

The quick run (2 and 3 objects, 3000 samples each, a few minutes on 2 cores) is part of the
default suite: it checks that every stage's output feeds the next and that the learned
domain plans and executes a non-trivial share of 2-object stacking problems.
"""

import json

import pytest

# Learned-domain physical success on the quick pipeline's 2-object problems (8 problems;
# data seed 100). Measured on this machine (2 shared cores, torch 2.13 CPU, 1 thread): 8/8
# with model seed 0 (7/8 with 3 objects), 3000 samples per count. With 1500 (the preset
# until the fast mode checked its free-space moves) it was 5/8, then 0/8 on the new physics.
# The threshold leaves room for another machine's numerics (which act like another model
# seed) but not for a broken pipeline: a domain with no operators stops at extract, and one
# whose operators never reach a goal literal scores 0 (1/8 by luck).
MIN_2_OBJECT_SUCCESS = 0.25  # 2 of 8 problems


@pytest.mark.sim
def test_quick_pipeline(tmp_path):
    from benchmarks import reproduce
    from symbolic.pddl import read_domain

    out = tmp_path / "repro"
    summary = reproduce.run_argv(["--quick", "--out", str(out)])
    cfg = summary["config"]

    # 1 -> 2: the collected data is complete and is what training read
    meta = json.loads((out / "data" / "meta.json").read_text())
    assert meta["complete"] and meta["stats"]["total"]["samples"] == cfg["samples"] * len(cfg["objects"])
    train_cfg = json.loads((out / "run" / "config.json").read_text())
    assert train_cfg["data"]["sources"] == [str(out / "data")]
    assert train_cfg["model"]["relation"] == "pairwise" and train_cfg["model"]["frame"] == "state"
    assert (out / "run" / "model.pt").is_file()

    # 2 -> 3: the evaluation is of that run, on its test split
    metrics = json.loads((out / "run" / "eval" / "metrics.json").read_text())
    assert metrics["run"] == str(out / "run") and metrics["split"] == "test"
    assert 0 < summary["stages"]["evaluate"]["test_effect_error_cm"] == metrics["effect"]["sum_cm"] < 20

    # 3 -> 4: the domain was extracted from that run and reads back as PDDL
    extract_cfg = json.loads((out / "domain" / "config.json").read_text())
    assert extract_cfg["run"] == str(out / "run") and extract_cfg["data"] == str(out / "data")
    domain = read_domain(out / "domain" / "domain.pddl")
    ops = json.loads((out / "domain" / "operators.json").read_text())["operators"]
    assert len(domain.actions) == len(ops) == summary["stages"]["extract"]["operators"] > 0
    # its held-out exact match is the operators' on the transitions extract held out, recomputed
    from symbolic.dataset import SymbolicDataset
    from symbolic.evaluation import extraction_holdout, reproduced_holdout
    from symbolic.operators import OperatorSet
    n_symbols = SymbolicDataset.load(out / "domain" / "symbols.npz").n_samples
    held, _ = extraction_holdout(out / "domain", n_symbols)
    assert held is not None and len(held) == summary["stages"]["extract"]["heldout_samples"] > 0
    recomputed = reproduced_holdout(OperatorSet.load(out / "domain" / "operators.json"), out / "domain", held)
    assert recomputed["recomputed"] == recomputed["recorded"] == summary["stages"]["extract"]["heldout_exact_match"] > 0

    # 4 -> 5: the planning benchmark used that run and domain, for every object count
    planning = json.loads((out / "planning" / "planning.json").read_text())
    assert planning["meta"]["run"] == str(out / "run") and planning["meta"]["domain"] == str(out / "domain")
    for n in cfg["plan_objects"]:
        for dom in ("learned", "reference"):
            row = planning["summary"][f"{dom}/{n}"]
            assert row["problems"] == cfg["problems"]
    rows = [json.loads(l) for l in (out / "planning" / "raw" / "planning.jsonl").read_text().splitlines()]
    assert len(rows) == 2 * cfg["problems"] * len(cfg["plan_objects"])

    # the summary, written and printed
    for name in ("summary.json", "summary.md", "stages.json"):
        assert (out / name).is_file()
    assert json.loads((out / "summary.json").read_text())["stages"]["planning"] == summary["stages"]["planning"]
    assert all(json.loads((out / "stages.json").read_text())["stages"][s]["done"] for s in reproduce.STAGES)

    # the reference domain over true predicates solves (nearly) everything: the simulator,
    # goal scenes and execution work; the learned domain reaches a non-trivial share
    per = summary["stages"]["planning"]["per_objects"]
    assert all(per[str(n)]["reference"]["success_rate"] >= 0.75 for n in cfg["plan_objects"])
    assert per["2"]["learned"]["success_rate"] >= MIN_2_OBJECT_SUCCESS, per

    # a rerun skips every finished stage and gives the same summary
    again = reproduce.run_argv(["--quick", "--out", str(out), "--no-progress"])
    assert all(again["stages"][s]["skipped"] for s in reproduce.STAGES)
    assert again["stages"]["planning"]["per_objects"] == per


@pytest.mark.parametrize("argv, message", [
    (["--samples", "-5"], "--samples must be positive"),
    (["--relation", "softmax"], "invalid choice"),
    (["--plan-objects", "1", "3"], "--plan-objects takes distinct object counts in 2..8"),
    (["--epochs", "10", "--time-budget", "5"], "not both"),
    (["--symbolic-weight", "-1"], "--symbolic-weight must not be negative"),
])
def test_bad_input_exits_2_with_one_line(argv, message, tmp_path, capsys):
    from benchmarks import reproduce

    with pytest.raises(SystemExit) as exc:
        reproduce.run_argv(["--quick", "--out", str(tmp_path / "repro"), *argv])
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip()
    assert message in err and len(err.splitlines()) == 1
    assert not (tmp_path / "repro").exists()  # nothing was started


def test_out_that_is_not_a_reproduce_folder_is_refused(tmp_path, capsys):
    from benchmarks import reproduce

    (tmp_path / "notes.txt").write_text("mine")
    with pytest.raises(SystemExit) as exc:
        reproduce.run_argv(["--quick", "--out", str(tmp_path)])
    assert exc.value.code == 2
    assert "not a reproduce folder" in capsys.readouterr().err
    assert (tmp_path / "notes.txt").read_text() == "mine"


def test_a_stage_made_with_other_arguments_is_refused(tmp_path, capsys):
    from benchmarks import reproduce

    out = tmp_path / "repro"
    cfg = reproduce.parse(["--quick", "--out", str(out), "--samples", "100"])
    out.mkdir()
    argv = reproduce._portable(cfg, reproduce.stage_argv(cfg)["collect"])
    reproduce._save_record(cfg, {"collect": {"argv": argv, "done": True, "wall_s": 1.0}})
    with pytest.raises(SystemExit) as exc:  # the default --samples differs from the recorded 100
        reproduce.run_argv(["--quick", "--out", str(out)])
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip()
    assert "collect stage was run with other arguments" in err and "--force" in err
    assert len(err.splitlines()) == 1 and sorted(p.name for p in out.iterdir()) == ["stages.json"]


def test_transition_loss_reaches_the_training_stage_only_when_asked():
    from benchmarks import reproduce

    plain = reproduce.stage_argv(reproduce.parse(["--quick"]))["train"]
    assert "--symbolic-weight" not in plain  # folders made before the option keep their recorded arguments
    weighted = reproduce.stage_argv(reproduce.parse(["--quick", "--symbolic-weight", "0.3",
                                                     "--symbolic-targets", "trained"]))["train"]
    assert weighted[len(plain):] == ["--symbolic-weight", "0.3", "--symbolic-targets", "trained"]
