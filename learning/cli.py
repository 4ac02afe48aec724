"""Small helpers shared by the entry points: one-line errors, atomic file writes."""
from __future__ import annotations

import argparse
import json
import os
import sys


class Parser(argparse.ArgumentParser):
    """argparse that reports a bad flag in one line (no usage block) and exits with 2."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}\n")


def fail(prog: str, message: str) -> SystemExit:
    first = str(message).strip().splitlines()[0] if str(message).strip() else "failed"
    return SystemExit(f"{prog}: error: {first}")


def run_reporting(prog: str, run, cfg, path_hint: str, errors: tuple):
    """Call run(cfg); turn the expected errors and OSErrors into one-line exits."""
    try:
        return run(cfg)
    except errors as e:
        raise fail(prog, e) from None
    except OSError as e:
        raise fail(prog, f"{e.filename or path_hint}: {e.strerror or e}") from None


def write_json(path, obj) -> None:
    tmp = f"{path}.tmp"
    with open(tmp, "w") as f:
        json.dump(obj, f, indent=2, default=_default)
        f.write("\n")
    os.replace(tmp, path)


def write_text(path, text: str) -> None:
    tmp = f"{path}.tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def _default(o):
    if hasattr(o, "tolist"):
        return o.tolist()
    return str(o)


def note(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)
