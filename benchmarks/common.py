"""What every benchmark records about where and from which code it ran, and the one writer of
its result envelope (<name>.json + <name>.md).

Provenance rule: a result written into the repository's results folders (benchmarks/results,
docs/results) comes from a clean commit. `check_out` (called at start, once the arguments
are checked and before any work) refuses such an output folder while tracked files outside
those folders have uncommitted changes, unless the benchmark was given --allow-dirty
(`add_allow_dirty`); the envelope then records "dirty": true. Other folders (e.g. /tmp) are
always allowed.
"""

from __future__ import annotations

import os
import platform
import subprocess
import sys
from pathlib import Path

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# what benchmarks write, not the code they measure: kept out of the "+dirty" flag
RESULT_FOLDERS = ("benchmarks/results", "docs/results")


def machine() -> dict:
    """Cores, CPU model, Python, platform and the load average (shared cores skew timings)."""
    model = None
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    load = os.getloadavg() if hasattr(os, "getloadavg") else None
    return {"nproc": os.cpu_count(), "cpu_model": model or platform.processor(), "python": platform.python_version(),
            "platform": platform.platform(), "loadavg_1_5_15": [round(x, 2) for x in load] if load else None}


def machine_text(m: dict) -> str:
    """One line for a results table: cores, CPU, load average."""
    return f"{m['nproc']} cores, {m['cpu_model']}, load average {m['loadavg_1_5_15']} (1/5/15 min)"


def git_head(*paths: str) -> str | None:
    """The commit the measured code comes from, with '+dirty' when tracked files under `paths`
    (default: the whole tree but RESULT_FOLDERS) have uncommitted changes (untracked files are
    not part of the commit's code and do not count); None outside a git checkout."""
    try:
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True, timeout=10)
        spec = list(paths) or [".", *(f":(exclude){f}" for f in RESULT_FOLDERS)]
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", *spec], cwd=ROOT,
                               capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return None
    if head.returncode != 0:
        return None
    return head.stdout.strip() + ("+dirty" if dirty.stdout.strip() else "")


# ------------------------------------------------------------------------------------------
# The result envelope and the provenance rule
# ------------------------------------------------------------------------------------------
_CHECKED: dict = {}  # realpath of a checked output folder -> record "dirty": true there


def add_allow_dirty(parser) -> None:
    """The --allow-dirty flag every benchmark has (see check_out)."""
    parser.add_argument("--allow-dirty", action="store_true",
                        help="write into benchmarks/results or docs/results although tracked files have "
                             "uncommitted changes (recorded as \"dirty\": true)")


def in_results(out) -> bool:
    """Whether folder `out` is (inside) one of the repository's RESULT_FOLDERS."""
    real = os.path.realpath(out)
    for folder in RESULT_FOLDERS:
        top = os.path.realpath(os.path.join(ROOT, folder))
        if real == top or real.startswith(top + os.sep):
            return True
    return False


def check_out(prog: str, out, allow_dirty: bool = False) -> None:
    """The provenance rule, checked at start (after the arguments, before any work): writing
    into RESULT_FOLDERS from a tree whose tracked files outside them have uncommitted changes
    (git_head's '+dirty') is refused with one line on stderr and common.cli.Exit(BAD_INPUT),
    unless `allow_dirty`; other folders always pass. So is an `out` that is a file, lies under
    one or is read-only. With `allow_dirty` on a dirty tree the
    envelope written into `out` by write_results records "dirty": true."""
    from common.cli import UsageError, exit_with, require_out_dir
    from common.exit_codes import BAD_INPUT

    try:  # a file, a path under a file or a read-only folder: one line now, not a traceback at the end
        require_out_dir(out, "output folder")
    except UsageError as e:
        raise exit_with(prog, BAD_INPUT, e) from None
    head = git_head()
    dirty = bool(head and head.endswith("+dirty"))
    if dirty and not allow_dirty and in_results(out):
        raise exit_with(prog, BAD_INPUT, f"{out} is a results folder and tracked files have uncommitted changes "
                                         "(git status): commit them first, write elsewhere, or pass --allow-dirty")
    _CHECKED[os.path.realpath(out)] = dirty and allow_dirty


def command_line(prog: str, argv=None) -> str:
    """`python -m PROG ARGV...` (argv None: this process's arguments)."""
    return f"python -m {prog} " + " ".join(sys.argv[1:] if argv is None else argv)


def result_meta(prog: str, argv=None, **extra) -> dict:
    """The provenance part of a result envelope: {"command": command_line(prog, argv),
    "machine", "git_head" (the whole tree but the results folders), **extra}."""
    return {"command": command_line(prog, argv), "machine": machine(), "git_head": git_head(), **extra}


def write_results(prog: str, out, name: str, result: dict, markdown_text: str, *,
                  sort_keys: bool = False) -> Path:
    """Write the envelope `result` as OUT/NAME.json (indent 1) and `markdown_text` as
    OUT/NAME.md, both atomically; -> the JSON path. "dirty": true goes into result["meta"]
    (or the top level of a flat envelope) when check_out allowed a dirty tree for `out`. A
    folder check_out has not seen is checked here (without --allow-dirty), so no writer
    skips the rule."""
    from common.cli import write_json, write_text

    key = os.path.realpath(out)
    if key not in _CHECKED:
        check_out(prog, out)
    if _CHECKED[key]:
        meta = result.get("meta")
        (meta if isinstance(meta, dict) else result)["dirty"] = True
    out = Path(out)
    path = write_json(out / f"{name}.json", result, indent=1, sort_keys=sort_keys)
    write_text(out / f"{name}.md", markdown_text)
    return path


def add_learned_pair(parser) -> None:
    """--run and --domain: the learned pair `load_learned` reads (neither: the embedded default)."""
    parser.add_argument("--run", help="trained model folder (default: the embedded default model)")
    parser.add_argument("--domain", help="extracted domain folder (default: the embedded default domain)")


def load_learned(run: str | None, domain: str | None):
    """(model, operators) of `run` / `domain` (both None: the embedded default), as
    planning.solve loads them; None after printing a one-line error for the user."""
    import sys

    from planning.solve import SolveConfig, load_learned as load

    try:
        return load(SolveConfig(run=run, domain=domain))
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return None


# benchmarks.planning_time's scenes (and benchmarks.translator_phases', the same problems)
FLAT_TOWER_SEED_BASE = 70_000


def flat_scene(n: int, seed: int):
    """A random flat scene of `n` blocks of random types (seeded); 11+ blocks are laid out in
    perception.world.WIDE_WORKSPACE."""
    import numpy as np

    from perception.world import sample_layout
    from planning import goals

    rng = np.random.default_rng(seed)
    types = rng.integers(0, 2, size=n)
    positions = sample_layout(types, rng)
    return goals.Scene(tuple(int(t) for t in types), tuple(tuple(map(float, p)) for p in positions))


def flat_tower_problem(n: int, index: int, learned, worlds, actions: str):
    """Problem `index` with `n` blocks of the planning-time benchmarks: the flat scene of seed
    FLAT_TOWER_SEED_BASE + 100 n + index and one goal tower of its first six blocks (o0 at the
    bottom), built and settled in `worlds` (goal world, execution world) and encoded with the
    learned model -> (planning.learned.LearnedAdapter, start features, seed)."""
    from planning import goals
    from planning.learned import LearnedAdapter

    goal_world, world = worlds
    seed = FLAT_TOWER_SEED_BASE + 100 * n + index
    start = flat_scene(n, seed)
    towers = [tuple(range(min(6, n)))]
    goal_features = goals.build_goal_scene(goal_world, start, towers, seed=seed)
    world.place(start.types, start.positions)
    world.settle()
    features = world.observe()
    adapter = LearnedAdapter(learned[0], learned[1], goal_features, goals.Goal(towers=towers), actions=actions)
    return adapter, features, seed
