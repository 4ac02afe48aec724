"""The README's demo (`make demo`) on the embedded default model and domain."""

import json
import shlex
from pathlib import Path

import pytest

from learning.default import DEFAULT_DOMAIN, DEFAULT_RUN
from planning import solve

pytestmark = pytest.mark.sim
ROOT = Path(__file__).resolve().parents[1]


def demo_argv() -> list[str]:
    """The planning.solve flags of the Makefile's demo target: the test runs what users run."""
    lines = (ROOT / "Makefile").read_text().splitlines()
    start = lines.index("demo: venv")
    command = next(l for l in lines[start + 1:] if "-m planning.solve" in l)
    argv = shlex.split(command.split("-m planning.solve", 1)[1])
    return argv[: argv.index("--out")] + argv[argv.index("--out") + 2:]


def test_embedded_default_is_small_and_complete():
    assert (DEFAULT_RUN / "model.pt").stat().st_size < 2_000_000
    for name in ("operators.json", "domain.pddl", "domain_prob.pddl", "report.md"):
        assert (DEFAULT_DOMAIN / name).is_file(), name
    total = sum(p.stat().st_size for p in DEFAULT_RUN.rglob("*") if p.is_file())
    assert total < 3_000_000


def test_demo_reaches_the_goal_and_runs_twice(tmp_path, capsys):
    argv = demo_argv()
    assert "--run" not in argv and "--domain" not in argv  # the embedded default
    out = tmp_path / "demo"
    for _ in range(2):  # a second run over the same output folder works as well
        assert solve.main(argv + ["--out", str(out)]) == solve.EXIT_REACHED
    printed = capsys.readouterr().out
    assert "plan: pick-place" in printed and "outcome: reached" in printed
    report = json.loads((out / "report.json").read_text())
    assert report["success"] and len(report["towers"][0]) == 4
    # the pictures do not change the physics: without --render, the same final poses
    plain = [a for a in argv if a != "--render"] + ["--out", str(tmp_path / "plain")]
    assert solve.main(plain) == solve.EXIT_REACHED
    assert json.loads((tmp_path / "plain" / "report.json").read_text())["final_positions"] == report["final_positions"]
    for name in ("initial.png", "goal.png", "final.png", "execution.gif", "problem.pddl", "plan.txt"):
        assert (out / name).stat().st_size > 0, name


def test_export_rebuilds_the_model_alone(tmp_path):
    import torch

    from learning.checkpoint import CheckpointError, load_model
    from learning.export import export

    out = export(DEFAULT_RUN, DEFAULT_DOMAIN, tmp_path / "copy")
    model, _ = load_model(out / "model.pt")
    assert model.config.kind == "relational" and model.config.frame == "state"
    ckpt = torch.load(out / "model.pt", weights_only=True)
    assert "optimizer" not in ckpt and "generator" not in ckpt
    assert (out / "domain" / "operators.json").read_bytes() == (DEFAULT_DOMAIN / "operators.json").read_bytes()
    with pytest.raises(CheckpointError, match="not a domain folder"):
        export(DEFAULT_RUN, tmp_path, tmp_path / "bad")
