"""Checkpoints that rebuild their model alone (nanoGPT style).

A checkpoint is a dict saved with torch.save (loadable with weights_only=True):
    model_config  dict of the model's config dataclass (kind, frame, sizes, Gumbel settings)
    model         state dict (normalisation statistics are buffers inside it)
    normaliser    the same statistics, readable without building the model
    optimizer     Adam state (for --resume), epoch, step, best_val, generator (RNG state)
    train_config  the training config as a dict; plus anything the trainer adds
Files are written atomically (temporary name, fsync, then rename): an interrupted save leaves
the previous file as it was.
"""
from __future__ import annotations

import contextlib
import os
import signal
import threading

import torch

from common.cli import atomic_file

from .models import PAIR_READING_HEIGHTS, EffectModel, build_model, check_pair_reading, config_dict


class CheckpointError(ValueError):
    pass


@contextlib.contextmanager
def _interrupts_deferred():
    """Ctrl-C (SIGINT) waits until the block is done, then raises KeyboardInterrupt: torch's
    zip writer interrupted mid-record raises its own RuntimeError or aborts the process.
    Only in the main thread (where Python handles signals); elsewhere the block runs as is."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    pending = []
    previous = signal.signal(signal.SIGINT, lambda signum, frame: pending.append(signum))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
    if pending and previous not in (signal.SIG_IGN, None):
        raise KeyboardInterrupt


def save(path, model: EffectModel, **extra) -> None:
    ckpt = {"model_config": config_dict(model.config), "model": model.state_dict(),
            "normaliser": model.normaliser(), **extra}
    with _interrupts_deferred():  # a Ctrl-C during the save is raised once the file is in place
        # fsync: on disk before it replaces the previous checkpoint; a failed write removes
        # the temporary file and leaves the previous checkpoint as it was
        with atomic_file(path, "wb", fsync=True) as f:
            torch.save(ckpt, f)


def load(path) -> dict:
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise CheckpointError(f"{path}: no such checkpoint")
    try:
        ckpt = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as e:  # a truncated or foreign file
        raise CheckpointError(f"{path}: not a readable checkpoint ({type(e).__name__})") from None
    if not isinstance(ckpt, dict) or "model_config" not in ckpt or "model" not in ckpt:
        raise CheckpointError(f"{path}: not a learning/ checkpoint (no model_config)")
    return ckpt


def load_model(path, expect_kind: str | None = None):
    """-> (model in eval mode, meta: the checkpoint dict without the state dicts)."""
    ckpt = load(path)
    kind = ckpt["model_config"].get("kind")
    if expect_kind is not None and kind != expect_kind:
        raise CheckpointError(f"{path}: checkpoint holds a {kind!r} model, not {expect_kind!r}")
    try:
        model = build_model(ckpt["model_config"])
        model.load_state_dict(ckpt["model"])
    except (ValueError, TypeError, KeyError, RuntimeError) as e:
        msg = str(e).splitlines()[0] if str(e) else type(e).__name__
        raise CheckpointError(f"{path}: cannot rebuild the model ({msg})") from None
    model.eval()
    meta = {k: v for k, v in ckpt.items() if k not in ("model", "optimizer", "generator")}
    return model, meta


def set_pair_reading(model, reading: str, cap: float | None = None) -> None:
    """Read the relation heads' pairs `reading` ("absolute", "lowered", "capped" or "topped",
    learning.models) from now on, `cap` metres being the reading's height (capped: the lower
    object's, topped: the upper object's; None keeps the model's); the weights, and so the
    fingerprint, stay as they are. ValueError where the model has no such reading."""
    from dataclasses import replace

    if reading == "absolute" and not hasattr(model.config, "pair_reading"):
        return  # every model reads pairs where they stand
    config = replace(model.config, pair_reading=reading)
    if cap is not None and reading in PAIR_READING_HEIGHTS:
        config = replace(config, **{PAIR_READING_HEIGHTS[reading]: float(cap)})
    check_pair_reading(config)
    model.config = config


def fingerprint(model) -> str:
    """First 16 hex digits of the sha256 of the model's weights (names and bytes, in state-dict
    order): the same for a run's model.pt and its export, different for any other weights.
    symbolic.extract records it in the domain so that planning refuses a mismatched pair."""
    import hashlib

    h = hashlib.sha256()
    for name, tensor in model.state_dict().items():
        h.update(name.encode())
        h.update(tensor.detach().cpu().contiguous().numpy().tobytes())
    return h.hexdigest()[:16]
