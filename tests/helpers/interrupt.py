"""Start a command (a collection, a benchmark), wait for its first finished piece, then Ctrl-C it."""
from __future__ import annotations

import os
import signal
import subprocess
import time


def interrupt_after_first_shard(cmd, out, cwd, wait_s: float = 60.0) -> tuple[int, str]:
    """Run `cmd`; send SIGINT once OUT/n2 holds a shard (or after `wait_s`). -> (exit code, stderr)."""
    def ready() -> bool:
        return os.path.isdir(out / "n2") and any(f.endswith(".npz") for f in os.listdir(out / "n2"))

    return interrupt_when(cmd, cwd, ready, wait_s)


def interrupt_when(cmd, cwd, ready, wait_s: float = 60.0) -> tuple[int, str]:
    """Run `cmd`; send SIGINT once ready() is true (or after `wait_s`). -> (exit code, stderr)."""
    # A shell that runs the suite in the background starts it with SIGINT ignored, and Python
    # keeps an inherited SIG_IGN: restore the default so that Ctrl-C reaches the command.
    proc = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + wait_s
    while time.monotonic() < deadline and proc.poll() is None and not ready():
        time.sleep(0.02)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    return proc.returncode, err
