"""What every benchmark records about where and from which code it ran."""

from __future__ import annotations

import os
import platform
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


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
    """The commit the measured code comes from, with '+dirty' when `paths` (default: the
    whole tree but benchmarks/results and docs/results) have local changes; None outside a
    git checkout."""
    try:
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True, timeout=10)
        # results and their pages are what benchmarks write, not the code they measure
        spec = list(paths) or [".", ":(exclude)benchmarks/results", ":(exclude)docs/results"]
        dirty = subprocess.run(["git", "status", "--porcelain", "--", *spec], cwd=ROOT, capture_output=True,
                               text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return None
    if head.returncode != 0:
        return None
    return head.stdout.strip() + ("+dirty" if dirty.stdout.strip() else "")


def median_p95(values) -> tuple[float | None, float | None]:
    """Median and 95th percentile of `values` (None, None when there are none)."""
    import numpy as np

    values = list(values)
    if not values:
        return None, None
    return float(np.median(values)), float(np.percentile(values, 95))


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
