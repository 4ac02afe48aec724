"""What every entry point shares: the one-line argparse parser, one-line errors with the
project's exit codes (common.exit_codes), `main(argv) -> int`, and atomic file writes.

The contract of every `python -m ...` entry point:
- `main(argv=None) -> int` returns the exit code (`if __name__ == "__main__": raise
  SystemExit(main())`); an entry point whose work has a result (a training summary, an
  evaluation) also has `run_argv(argv) -> result`, which raises `Exit` instead of returning
  a code;
- a bad flag or value, or a missing input file or folder: one line on stderr,
  `<prog>: error: <what>` (no usage block), exit BAD_INPUT (2), nothing written;
- a stage that fails: one line, FAILED (1); Ctrl-C: one line, INTERRUPTED (130).

Files are written atomically: a temporary file in the same folder, renamed over the target
once complete, so a reader (or a run killed half-way) never sees half a file. The temporary
file is created with mode 0666 less the umask (0644 with the usual umask), as `open` would
create the file, not with mkstemp's 0600.
"""
from __future__ import annotations

import argparse
import contextlib
import json
import os
import secrets
import signal
import sys
import threading
from pathlib import Path

from .exit_codes import BAD_INPUT, FAILED, INTERRUPTED, OK


class Parser(argparse.ArgumentParser):
    """argparse that reports a bad flag in one line (`prog: error: message`, no usage block)
    and raises Exit(BAD_INPUT)."""

    def error(self, message):
        raise exit_with(self.prog, BAD_INPUT, message)


class UsageError(Exception):
    """Bad command-line input found after parsing (exit BAD_INPUT, like an argparse error)."""


class Exit(SystemExit):
    """SystemExit with an int code whose one-line message is already on stderr; str() gives
    the message (so in-process callers and pytest.raises(match=...) can read it)."""

    def __init__(self, code: int, message: str):
        super().__init__(code)
        self.message = message

    def __str__(self):
        return self.message


def first_line(message) -> str:
    text = str(message).strip()
    return text.splitlines()[0] if text else "failed"


def exit_with(prog: str, code: int, message) -> Exit:
    """Print `prog: error: <first line of message>` on stderr; -> the Exit to raise."""
    line = f"{prog}: error: {first_line(message)}"
    print(line, file=sys.stderr, flush=True)
    return Exit(code, line)


def fail(prog: str, message) -> Exit:
    """exit_with(prog, FAILED, message): a stage that failed."""
    return exit_with(prog, FAILED, message)


def note(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


def run_reporting(prog: str, run, cfg, path_hint: str, errors: tuple):
    """Call run(cfg); the expected errors and OSErrors become one-line FAILED exits."""
    try:
        return run(cfg)
    except errors as e:
        raise fail(prog, e) from None
    except OSError as e:
        raise fail(prog, f"{e.filename or path_hint}: {e.strerror or e}") from None


def require_dir(path, flag: str, what: str = "folder") -> None:
    """UsageError unless `path` (given with `flag`) is a folder."""
    if path is not None and not os.path.isdir(path):
        raise UsageError(f"{flag} {path}: no such {what}")


def require_file(path, flag: str, what: str = "file") -> None:
    """UsageError unless `path` (given with `flag`) is a file."""
    if path is not None and not os.path.isfile(path):
        raise UsageError(f"{flag} {path}: no such {what}")


def require_out_dir(path, flag: str = "--out") -> None:
    """UsageError unless `path` (given with `flag`) is a folder that can be written, or can be
    created as one: the nearest of it and its parents that exists must be a writable folder."""
    path = Path(path)
    for folder in (path, *path.parents):
        if folder.exists():
            if not folder.is_dir():
                raise UsageError(f"{flag} {path}: {folder} is a file, not a folder")
            if not os.access(folder, os.W_OK):
                raise UsageError(f"{flag} {path}: {folder} is not writable")
            return


def interrupt_quietly_while_importing(prog: str) -> None:
    """For an entry point whose imports take seconds (torch): called at the top of the module
    when it runs as __main__, it makes Ctrl-C / SIGTERM before main() starts one line and exit
    INTERRUPTED (nothing has been written yet) instead of a traceback from inside an import.
    exit_code() puts the usual handling back."""
    def handler(signum, frame):
        os.write(2, f"{prog}: interrupted\n".encode())
        os._exit(INTERRUPTED)

    handler.importing = True
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, handler)


def _end_import_guard() -> None:
    if getattr(signal.getsignal(signal.SIGINT), "importing", False):
        signal.signal(signal.SIGINT, signal.default_int_handler)
    if getattr(signal.getsignal(signal.SIGTERM), "importing", False):
        signal.signal(signal.SIGTERM, signal.SIG_DFL)


def _sigterm_as_ctrl_c():
    """While an entry point runs, SIGTERM (kill, a scheduler ending a job) is Ctrl-C: it raises
    KeyboardInterrupt, so the same clean-up runs and the exit is INTERRUPTED in one line. Only
    in the main thread and when nobody else has taken SIGTERM over; a process forked from
    this one (a pool worker) keeps the default (dies). -> a function that restores it."""
    if threading.current_thread() is not threading.main_thread() or \
            signal.getsignal(signal.SIGTERM) is not signal.SIG_DFL:
        return lambda: None
    owner = os.getpid()

    def handler(signum, frame):
        if os.getpid() != owner:  # inherited through fork: die as SIGTERM's default would
            signal.signal(signal.SIGTERM, signal.SIG_DFL)
            os.kill(os.getpid(), signal.SIGTERM)
            return
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, handler)

    def restore():
        if signal.getsignal(signal.SIGTERM) is handler:
            signal.signal(signal.SIGTERM, signal.SIG_DFL)
    return restore


def exit_code(prog: str, call, *args) -> int:
    """What `main` returns: call(*args) -> its int result, or OK for any other result.
    An Exit (or argparse's SystemExit for --help) -> its code; a SystemExit with a text
    code -> that line on stderr, FAILED; a UsageError -> one line, BAD_INPUT; Ctrl-C (or
    SIGTERM, see _sigterm_as_ctrl_c) not handled by the call -> one line, INTERRUPTED."""
    _end_import_guard()
    restore = _sigterm_as_ctrl_c()
    try:
        return _exit_code(prog, call, *args)
    finally:
        restore()


def _exit_code(prog: str, call, *args) -> int:
    try:
        result = call(*args)
    except SystemExit as e:
        if e.code is None:
            return OK
        if isinstance(e.code, int):
            return e.code
        note(first_line(e.code))
        return FAILED
    except UsageError as e:
        exit_with(prog, BAD_INPUT, e)
        return BAD_INPUT
    except KeyboardInterrupt:
        note(f"{prog}: interrupted")
        return INTERRUPTED
    if isinstance(result, int) and not isinstance(result, bool):
        return result
    return OK


# ------------------------------------------------------------------------------------------
# Atomic writes
# ------------------------------------------------------------------------------------------
@contextlib.contextmanager
def atomic_file(path, mode: str = "w", *, fsync: bool = False):
    """Open a temporary file next to `path` for writing (mode "w" or "wb"); when the block
    ends without an error it replaces `path` (after an fsync with fsync=True); on any error,
    Ctrl-C included, it is removed and `path` stays as it was. Parent folders are created.
    The temporary name is `<name>.<pid>.<random>.tmp`."""
    if mode not in ("w", "wb"):
        raise ValueError(f"atomic_file: mode must be 'w' or 'wb', got {mode!r}")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f"{path.name}.{os.getpid()}.{secrets.token_hex(4)}.tmp")
    # os.open with 0o666: the umask applies, as for a file that open() creates
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_BINARY", 0), 0o666)
    try:
        with os.fdopen(fd, mode, **({} if "b" in mode else {"encoding": "utf-8"})) as f:
            yield f
            if fsync:
                f.flush()
                os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def write_text(path, text: str, *, fsync: bool = False) -> Path:
    """Write `text` to `path` atomically; -> the path."""
    with atomic_file(path, "w", fsync=fsync) as f:
        f.write(text)
    return Path(path)


def write_json(path, obj, *, indent: int | None = 2, sort_keys: bool = False, fsync: bool = False) -> Path:
    """Write `obj` as JSON (numpy scalars and arrays, paths: see json_default) and a final
    newline to `path` atomically; -> the path."""
    return write_text(path, dumps(obj, indent=indent, sort_keys=sort_keys) + "\n", fsync=fsync)


def dumps(obj, *, indent: int | None = 2, sort_keys: bool = False) -> str:
    return json.dumps(obj, indent=indent, sort_keys=sort_keys, default=json_default)


def json_default(o):
    """The one JSON default: numpy scalars -> Python numbers, numpy arrays (anything with
    tolist) -> lists, paths -> strings, sets -> sorted lists; anything else -> str(o)."""
    if hasattr(o, "item") and getattr(o, "shape", None) == ():  # numpy scalar / 0-d array
        return o.item()
    if hasattr(o, "tolist"):
        return o.tolist()
    if isinstance(o, os.PathLike):
        return os.fspath(o)
    if isinstance(o, (set, frozenset)):
        return sorted(o, key=str)
    return str(o)
