"""Toy tasks for common.parallel's tests: module-level, so that a spawn pool and Ray workers
(which get the driver's sys.path) import them by name."""
from __future__ import annotations

import os

ENV = "RELDEEPSYM_PARALLEL_TEST_TAG"


def init(folder: str, tag: str) -> None:
    """A worker's initializer: leaves its tag in the environment and one mark per call in
    FOLDER/init_<pid> (so a test counts how often it ran in each process)."""
    os.environ[ENV] = tag
    with open(os.path.join(folder, f"init_{os.getpid()}"), "a") as f:
        f.write("x")


def square(x: int) -> tuple:
    """-> (x, x * x, this process's id, the tag its init left)."""
    return x, x * x, os.getpid(), os.environ.get(ENV)


def exits(x: int) -> int:
    """Exits as an entry point does on bad input (common.cli.Exit: one line on stderr, code 2)."""
    from common.cli import exit_with

    if x == 1:
        raise exit_with("toy", 2, "no such thing")
    return x


def fails(x: int) -> int:
    if x == 1:
        raise ValueError(f"bad task {x}")
    return x
