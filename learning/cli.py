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


class UsageError(Exception):
    """Bad command-line input found after parsing (exit code 2, like an argparse error)."""


class Exit(SystemExit):
    """SystemExit with an int code whose one-line message is already on stderr; str() gives
    the message (so in-process callers and pytest.raises(match=...) can read it)."""

    def __init__(self, code: int, message: str):
        super().__init__(code)
        self.message = message

    def __str__(self):
        return self.message


def exit_with(prog: str, code: int, message) -> Exit:
    """Print `prog: error: <first line of message>` on stderr; -> the Exit to raise."""
    line = f"{prog}: error: {_first_line(message)}"
    print(line, file=sys.stderr, flush=True)
    return Exit(code, line)


def _first_line(message) -> str:
    text = str(message).strip()
    return text.splitlines()[0] if text else "failed"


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
