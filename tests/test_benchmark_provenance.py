"""The result envelope (benchmarks.common.write_results, result_meta) and the provenance rule:
no benchmark writes into benchmarks/results or docs/results from a tree with uncommitted
changes to tracked files unless given --allow-dirty (then recorded as "dirty": true), and it
refuses at start, before any work. Other output folders are always allowed. The repository
is simulated (ROOT and git_head monkeypatched, or a temporary git repository)."""
from __future__ import annotations

import importlib
import json
import pathlib
import re
import subprocess

import pytest

from benchmarks import common
from common.cli import Exit
from common.exit_codes import BAD_INPUT

ROOT = pathlib.Path(__file__).resolve().parent.parent


@pytest.fixture
def repo(tmp_path, monkeypatch):
    """A fake checkout at tmp_path/repo whose tree is dirty: -> its benchmarks/results path."""
    monkeypatch.setattr(common, "ROOT", str(tmp_path / "repo"))
    monkeypatch.setattr(common, "git_head", lambda *paths: "abc1234+dirty")
    return tmp_path / "repo" / "benchmarks" / "results"


def test_write_results_writes_the_envelope(tmp_path):
    meta = common.result_meta("benchmarks.x", ["--a", "1"], planner="p")
    assert meta["command"] == "python -m benchmarks.x --a 1" and meta["planner"] == "p"
    assert {"nproc", "cpu_model", "loadavg_1_5_15"} <= set(meta["machine"]) and "git_head" in meta
    result = {"meta": meta, "summary": {"b": 2, "a": 1}}
    path = common.write_results("benchmarks.x", tmp_path / "out", "x", result, "# x\n")
    assert path == tmp_path / "out" / "x.json"
    assert json.loads(path.read_text()) == result and path.read_text().endswith("}\n")
    assert (tmp_path / "out" / "x.md").read_text() == "# x\n"
    assert "dirty" not in result["meta"]  # /tmp: allowed, nothing to record
    common.write_results("benchmarks.x", tmp_path / "out", "sorted", {"b": 1, "a": 2}, "", sort_keys=True)
    assert list(json.loads((tmp_path / "out" / "sorted.json").read_text())) == ["a", "b"]


def test_results_folders(repo):
    assert common.in_results(repo) and common.in_results(repo / "raw" / "x")
    assert common.in_results(repo.parent.parent / "docs" / "results" / "a")
    assert not common.in_results(repo.parent) and not common.in_results(repo.parent / "results_old")


def test_dirty_tree_into_results_is_refused_in_one_line(repo, capsys):
    with pytest.raises(Exit) as e:
        common.check_out("benchmarks.x", repo)
    assert e.value.code == BAD_INPUT
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("benchmarks.x: error: ") and "--allow-dirty" in err[0]
    with pytest.raises(Exit):  # a writer that skipped the check at start is refused too
        common.write_results("benchmarks.x", repo / "sub", "x", {"rows": []}, "")
    assert not repo.exists()


def test_allow_dirty_is_recorded(repo):
    common.check_out("benchmarks.x", repo, allow_dirty=True)
    nested = {"meta": {"command": "c"}, "rows": []}
    common.write_results("benchmarks.x", repo, "nested", nested, "md\n")
    assert json.loads((repo / "nested.json").read_text())["meta"] == {"command": "c", "dirty": True}
    common.check_out("benchmarks.x", repo / "flat", allow_dirty=True)
    common.write_results("benchmarks.x", repo / "flat", "flat", {"command": "c"}, "")
    assert json.loads((repo / "flat" / "flat.json").read_text()) == {"command": "c", "dirty": True}


def test_other_folders_and_clean_trees_are_allowed(repo, tmp_path, monkeypatch):
    common.check_out("benchmarks.x", tmp_path / "elsewhere")  # dirty, but not a results folder
    common.write_results("benchmarks.x", tmp_path / "elsewhere", "x", {"rows": []}, "")
    assert json.loads((tmp_path / "elsewhere" / "x.json").read_text()) == {"rows": []}
    monkeypatch.setattr(common, "git_head", lambda *paths: "abc1234")
    common.check_out("benchmarks.x", repo, allow_dirty=True)  # clean: the flag changes nothing
    common.write_results("benchmarks.x", repo, "x", {"rows": []}, "")
    assert json.loads((repo / "x.json").read_text()) == {"rows": []}


def test_git_head_dirty_means_tracked_changes_outside_the_results(tmp_path, monkeypatch):
    def git(*args):
        subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@t", *args], cwd=tmp_path, check=True,
                       capture_output=True)

    git("init", "-q")
    for path in ("code.py", "benchmarks/results/r.json", "docs/results/r.md"):
        (tmp_path / path).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / path).write_text("0\n")
    git("add", ".")
    git("commit", "-q", "-m", "init")
    monkeypatch.setattr(common, "ROOT", str(tmp_path))
    head = common.git_head()
    assert re.fullmatch(r"[0-9a-f]{4,}", head)
    for path in ("benchmarks/results/r.json", "docs/results/r.md", "benchmarks/results/new.json", "scratch.py"):
        (tmp_path / path).write_text("1\n")  # results, and untracked files: not the commit's code
    assert common.git_head() == head
    common.check_out("benchmarks.x", tmp_path / "benchmarks" / "results")
    (tmp_path / "code.py").write_text("1\n")
    assert common.git_head() == head + "+dirty"
    with pytest.raises(Exit):
        common.check_out("benchmarks.x", tmp_path / "docs" / "results")


# benchmark -> arguments that pass its input checks, with {out} its output folder: each must
# refuse there, at start (nothing written, no work done)
BENCHMARKS = {
    "collect_throughput": ["--out", "{out}"],
    "effect_frames": ["--data", "{tmp}", "--runs", "{tmp}/runs", "--results", "{out}"],
    "effect_prediction": ["--data", "{tmp}", "--results", "{out}"],
    "fidelity_agreement": ["--out", "{out}"],
    "physics_settings": ["--out", "{out}"],
    "planning": ["--reference-only", "--out", "{out}"],
    "planning_ablation": ["--run", "{tmp}", "--domain", "{tmp}", "--results", "{out}"],
    "planner_search": ["--out", "{out}"],
    "planning_time": ["--out", "{out}"],
    "rearrangement": ["--reference-only", "--out", "{out}"],
    "replay": ["--data", "{tmp}", "--out", "{out}"],
    "symbol_training": ["--data", "{tmp}", "--out", "{out}"],
    "symbolic": ["--data", "{tmp}", "--out", "{out}"],
    "symbolic_ceiling": ["--data", "{tmp}", "--out", "{out}"],
    "translator_phases": ["--out", "{out}"],
}


def test_every_benchmark_is_covered():
    found = {p.stem for p in (ROOT / "benchmarks").glob("*.py")
             if re.search(r'^if __name__ == "__main__":', p.read_text(), re.M)}
    # reproduce: not on the helper yet; trace_problem: a diagnostic that writes no results
    assert found - {"reproduce", "trace_problem"} == set(BENCHMARKS)


@pytest.mark.parametrize("name", sorted(BENCHMARKS))
def test_every_benchmark_refuses_a_dirty_tree_at_start(name, repo, tmp_path, capsys):
    mod = importlib.import_module(f"benchmarks.{name}")
    argv = [a.format(out=repo / "x", tmp=tmp_path) for a in BENCHMARKS[name]]
    assert mod.main(argv) == BAD_INPUT
    err = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
    assert err and "--allow-dirty" in err[-1] and "uncommitted" in err[-1], err
    assert not (tmp_path / "repo").exists() and not (tmp_path / "runs").exists()  # nothing written


def test_allow_dirty_reaches_every_variant_envelope(repo, tmp_path, monkeypatch):
    from benchmarks import planning_ablation
    from planning import suite

    calls = []

    def fake_suite(cfg, raw, learned, progress=True, workers=1):  # the rows a suite would give, without planning
        calls.append(cfg)
        return [{"domain": d, "objects": 2, "index": 0, "success": True, "symbolic_success": True,
                 "plan_found": True, "plan_length": 1, "min_moves": 1, "replans": 0, "first_planning_s": 0.1}
                for d in ("learned", "reference")]

    monkeypatch.setattr(suite, "run_suite", fake_suite)
    monkeypatch.setattr(planning_ablation, "load_learned", lambda run, domain: ("model", "operators"))
    monkeypatch.setattr(planning_ablation, "content_tag", lambda learned: "")  # no real pair to name
    monkeypatch.setattr(planning_ablation, "RESULTS", tmp_path / "main_results")  # no rows to seed from
    argv = ["--run", str(tmp_path), "--domain", str(tmp_path), "--results", str(repo), "--objects", "2",
            "--variants", "default", "actions_all", "--allow-dirty"]
    assert planning_ablation.main(argv) == 0
    assert [c.actions for c in calls] == ["reliable-first", "all"]
    for name, flags in (("default", ""), ("actions_all", " --actions all")):
        inner = json.loads((repo / "ablation" / name / "planning.json").read_text())["meta"]
        assert inner["dirty"] is True and inner["actions"] == calls[name == "actions_all"].actions
        # the folder as benchmarks.planning writes it, with the command that remakes it
        assert inner["command"] == (f"python -m benchmarks.planning --run {tmp_path} --domain {tmp_path} --problems 20 "
                                    f"--objects 2 --timeout 10.0 --out {repo / 'ablation' / name}{flags}")
    meta = json.loads((repo / "planning_ablation.json").read_text())["meta"]
    assert meta["dirty"] is True and meta["git_head"] == "abc1234+dirty"
    assert meta["command"] == "python -m benchmarks.planning_ablation " + " ".join(argv)
    assert (repo / "planning_ablation.md").read_text().startswith("# Planning ablation")


def test_ablation_variants_reuse_the_default_variants_reference_rows(tmp_path, monkeypatch):
    """The reference domain does not depend on the learned domain's choices: a variant starts
    from the default variant's reference rows of its problems, and only from rows made with its
    own row id (monitor_state's reference rows are made with that monitor)."""
    from benchmarks import planning_ablation
    from planning import suite

    results = tmp_path / "res"
    cfg = planning_ablation.Config(run="r", domain="d", problems=2, objects=[2])
    default, _ = planning_ablation.variant_suite(cfg, "default")
    learned_id, ref_id = default.row_ids(True)
    rows = [{"domain": "reference", "objects": 2, "index": i, "model": ref_id} for i in (0, 1, 5)]
    rows += [{"domain": "reference", "objects": 2, "index": 0, "model": "monitor=state"},
             {"domain": "learned", "objects": 2, "index": 0, "model": learned_id}]
    src = results / "ablation" / "default" / "raw" / "planning.jsonl"
    src.parent.mkdir(parents=True)
    src.write_text("".join(json.dumps(r) + "\n" for r in rows))
    for name, expected in (("costs_only", {("reference", 0), ("reference", 1)}), ("monitor_state", {("reference", 0)})):
        s, _ = planning_ablation.variant_suite(cfg, name)
        out = results / "ablation" / name
        planning_ablation._seed_rows(out, s, [tmp_path / "missing.jsonl", src])
        raw = out / "raw" / "planning.jsonl"
        seeded = [json.loads(line) for line in raw.read_text().splitlines()] if raw.exists() else []
        assert {(r["domain"], r["index"]) for r in seeded} == expected
        assert all(suite.row_key(r) in {suite.row_key(x) for x in rows} for r in seeded)
