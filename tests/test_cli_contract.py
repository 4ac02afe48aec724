"""The one CLI contract (common.cli, common.exit_codes), walked over every entry point: a bad
flag and a missing input folder each give exactly one line on stderr naming the flag or the
folder, exit code 2, and nothing written; `main(argv)` returns the code as an int. Every case
stops at argument checking (no simulation, no training). Also the atomic writers: files get
the umask's mode (0644), not mkstemp's 0600, and a failed write leaves the old file."""
from __future__ import annotations

import importlib
import json
import os
import pathlib
import re
import stat
import subprocess
import sys

import numpy as np
import pytest

from common import cli, exit_codes

ROOT = pathlib.Path(__file__).resolve().parent.parent
PACKAGES = ("common", "perception", "learning", "symbolic", "planning", "benchmarks")
MISSING = "{tmp}/no_such_folder"
OUT = "{tmp}/out"

# entry point -> (the arguments it needs to get as far as checking its input paths: a missing
# input folder among them, or None when it reads no input path, only --out)
ENTRY_POINTS = {
    "perception.collect": (["--out", OUT], None),
    "perception.render": ([], None),
    "learning.train": (["--data", MISSING, "--out", OUT], MISSING),
    "learning.evaluate": (["--run", MISSING], MISSING),
    "learning.export": (["--run", MISSING, "--domain", MISSING, "--out", OUT], MISSING),
    "symbolic.extract": (["--run", MISSING, "--data", MISSING, "--out", OUT], MISSING),
    "planning.solve": (["--run", MISSING, "--domain", MISSING, "--goal", "o0 o1", "--out", OUT], MISSING),
    "benchmarks.collect_throughput": (["--out", OUT], None),
    "benchmarks.effect_frames": (["--data", MISSING, "--runs", OUT, "--results", OUT], MISSING),
    "benchmarks.effect_prediction": (["--data", MISSING, "--results", OUT], MISSING),
    "benchmarks.fidelity_agreement": (["--out", OUT], None),
    "benchmarks.physics_settings": (["--out", OUT], None),
    "benchmarks.planning": (["--run", MISSING, "--domain", MISSING, "--out", OUT], MISSING),
    "benchmarks.planning_ablation": (["--run", MISSING, "--domain", MISSING, "--results", OUT], MISSING),
    "benchmarks.planner_search": (["--run", MISSING, "--domain", MISSING, "--out", OUT], MISSING),
    "benchmarks.planning_time": (["--run", MISSING, "--domain", MISSING, "--out", OUT], MISSING),
    "benchmarks.rearrangement": (["--run", MISSING, "--domain", MISSING, "--out", OUT], MISSING),
    "benchmarks.replay": (["--data", MISSING, "--out", OUT], MISSING),
    "benchmarks.reproduce": (["--out", OUT], None),
    "benchmarks.symbol_training": (["--data", MISSING, "--out", OUT], MISSING),
    "benchmarks.symbolic": (["--data", MISSING, "--out", OUT], MISSING),
    "benchmarks.symbolic_ceiling": (["--data", MISSING, "--out", OUT], MISSING),
    "benchmarks.trace_problem": (["--run", MISSING, "--domain", MISSING, "--out", OUT + "/t.json"], MISSING),
    "benchmarks.translator_phases": (["--run", MISSING, "--domain", MISSING, "--out", OUT], MISSING),
}


def _argv(module: str, tmp_path, *extra) -> list:
    args, _ = ENTRY_POINTS[module]
    return [a.format(tmp=tmp_path) for a in args] + list(extra)


def _run(module: str, argv: list) -> tuple[int, list]:
    proc = subprocess.run([sys.executable, "-m", module, *argv], cwd=ROOT, capture_output=True, text=True,
                          timeout=120)
    # pybullet prints its build time on import: not ours
    lines = [l for l in proc.stderr.splitlines() if l.strip() and not l.startswith("pybullet build time")]
    return proc.returncode, lines


def test_every_entry_point_is_walked():
    found = set()
    for pkg in PACKAGES:
        for path in sorted((ROOT / pkg).glob("*.py")):
            if re.search(r'^if __name__ == "__main__":', path.read_text(), re.M):
                found.add(f"{pkg}.{path.stem}")
    assert found == set(ENTRY_POINTS)


@pytest.mark.parametrize("module", sorted(ENTRY_POINTS))
def test_bad_flag_is_one_line_and_exit_2(module, tmp_path):
    code, lines = _run(module, _argv(module, tmp_path, "--no-such-flag"))
    assert code == exit_codes.BAD_INPUT, lines
    assert len(lines) == 1 and "--no-such-flag" in lines[0] and "usage" not in lines[0], lines
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("module", sorted(m for m, (_, missing) in ENTRY_POINTS.items() if missing))
def test_missing_input_folder_is_one_line_and_exit_2(module, tmp_path):
    code, lines = _run(module, _argv(module, tmp_path))
    assert code == exit_codes.BAD_INPUT, lines
    assert len(lines) == 1 and str(tmp_path / "no_such_folder") in lines[0] and "Traceback" not in lines[0], lines
    assert not (tmp_path / "out").exists()  # nothing written


@pytest.mark.parametrize("module", sorted(ENTRY_POINTS))
def test_main_returns_the_exit_code(module, tmp_path, capsys):
    mod = importlib.import_module(module)
    code = mod.main(_argv(module, tmp_path, "--no-such-flag"))
    assert type(code) is int and code == exit_codes.BAD_INPUT
    assert len(capsys.readouterr().err.strip().splitlines()) == 1


# --- common.cli ------------------------------------------------------------------------------
def test_exit_code_of_results_errors_and_interrupts(capsys):
    def interrupted():
        raise KeyboardInterrupt

    def bad():
        raise cli.UsageError("--x must be positive")

    assert cli.exit_code("p", lambda: {"a": 1}) == exit_codes.OK
    assert cli.exit_code("p", lambda: exit_codes.NOT_REACHED) == exit_codes.NOT_REACHED
    assert cli.exit_code("p", interrupted) == exit_codes.INTERRUPTED
    assert cli.exit_code("p", bad) == exit_codes.BAD_INPUT
    p = cli.Parser(prog="p")
    p.add_argument("--n", type=int)
    assert cli.exit_code("p", p.parse_args, ["--n", "x"]) == exit_codes.BAD_INPUT
    assert cli.exit_code("p", p.parse_args, ["--help"]) == exit_codes.OK
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["p: interrupted", "p: error: --x must be positive", "p: error: argument --n: invalid int value: 'x'"]
    with pytest.raises(SystemExit, match="invalid int value") as e:  # in-process callers: an Exit
        p.parse_args(["--n", "x"])
    assert e.value.code == exit_codes.BAD_INPUT


def _mode(path) -> int:
    return stat.S_IMODE(os.stat(path).st_mode)


def test_atomic_writes_get_the_umask_mode_not_0600(tmp_path):
    old = os.umask(0o022)
    try:
        text = cli.write_text(tmp_path / "a" / "b.txt", "hello\n")  # parent folders created
        js = cli.write_json(tmp_path / "c.json", {"x": 1})
        with cli.atomic_file(tmp_path / "d.bin", "wb") as f:
            f.write(b"\0")
        os.umask(0o027)
        other = cli.write_text(tmp_path / "e.txt", "x")
    finally:
        os.umask(old)
    assert text.read_text() == "hello\n" and json.loads(js.read_text()) == {"x": 1}
    assert _mode(text) == _mode(js) == _mode(tmp_path / "d.bin") == 0o644
    assert _mode(other) == 0o640
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a", "c.json", "d.bin", "e.txt"]  # no temporary left


def test_extraction_outputs_and_problem_are_not_0600(tmp_path):
    """issue 16: symbols.npz, operators.json, the PDDL files and problem.pddl were 0600."""
    from symbolic.dataset import SymbolicDataset
    from symbolic.operators import write_text_atomic

    old = os.umask(0o022)
    try:
        S = 3
        ds = SymbolicDataset(np.zeros((S, 2, 1), bool), np.zeros((S, 1, 2, 2), bool), np.tile([0, 0, 1, 0], (S, 1)),
                             np.zeros((S, 2, 1), bool), np.zeros((S, 1, 2, 2), bool), np.ones((S, 2), bool))
        npz = ds.save(tmp_path / "symbols.npz")
        pddl = write_text_atomic(tmp_path / "problem.pddl", "(define)\n")
    finally:
        os.umask(old)
    assert _mode(npz) == _mode(pddl) == 0o644
    assert SymbolicDataset.load(npz).n_samples == S


def test_a_failed_write_keeps_the_old_file(tmp_path):
    path = cli.write_text(tmp_path / "f.txt", "old")
    with pytest.raises(RuntimeError):
        with cli.atomic_file(path) as f:
            f.write("half")
            raise RuntimeError("disk full")
    assert path.read_text() == "old" and [p.name for p in tmp_path.iterdir()] == ["f.txt"]


def test_one_json_default():
    obj = {"i": np.int64(3), "f": np.float32(0.5), "b": np.bool_(True), "a": np.arange(3), "p": pathlib.Path("x/y"),
           "s": {2, 1}, "z": np.zeros(()), "t": (1, 2)}
    assert json.loads(cli.dumps(obj)) == {"i": 3, "f": 0.5, "b": True, "a": [0, 1, 2], "p": "x/y", "s": [1, 2],
                                          "z": 0.0, "t": [1, 2]}


def test_common_imports_nothing_from_the_project():
    for path in (ROOT / "common").glob("*.py"):
        src = path.read_text()
        for pkg in PACKAGES[1:]:
            assert f"import {pkg}" not in src and f"from {pkg}" not in src, (path.name, pkg)
