"""Figures of learning/evaluate (matplotlib, Agg backend, PNG files).

- sequence_plot: position error vs number of actions (paper Fig. 3), with the two references.
- symbols_plot: one panel per object symbol (bit string, most frequent first), showing the
  x, y of the objects that take it in the model's input frame; circles = short blocks,
  triangles = long blocks, colour = z in that frame (paper Fig. 4).
- relations_plot: one panel per relation head, showing (dx, dy) = position of object j minus
  position of object i over the pairs i != j with relation[h, i, j] on; colour = dz (Fig. 5).
Points are subsampled (fixed seed) to keep the files small.
"""
from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

MAX_POINTS = 3000


def _grid(n: int, size: float = 3.0):
    cols = min(n, 4)
    rows = max(1, math.ceil(n / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(size * cols + 1.5, size * rows + 0.6), squeeze=False,
                             layout="constrained")
    for ax in axes.flat[n:]:
        ax.axis("off")
    return fig, list(axes.flat)


def _subsample(n: int, k: int = MAX_POINTS) -> np.ndarray:
    if n <= k:
        return np.arange(n)
    return np.sort(np.random.default_rng(0).choice(n, k, replace=False))


def sequence_plot(seq: dict, path: str, title: str = "") -> None:
    fig, ax = plt.subplots(figsize=(5, 3.6))
    k = np.asarray(seq["k"])
    ax.errorbar(k, seq["model"], yerr=seq["model_sem"], marker="o", capsize=3, label="model")
    ax.plot(k, seq["true_effects"], "s--", label="recorded effects")
    ax.plot(k, seq["no_motion"], "^:", label="no motion")
    ax.set_xlabel("number of actions")
    ax.set_ylabel("mean position error (cm)")
    ax.set_xticks(k)
    ax.set_title(title or "action-sequence prediction")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def symbols_plot(pos: np.ndarray, is_long: np.ndarray, codes: np.ndarray, path: str,
                 max_panels: int = 16, frame: str = "") -> list:
    """pos (R, 3) in the model's frame, is_long (R,), codes (R,) strings -> [(code, count)]."""
    values, counts = np.unique(codes, return_counts=True)
    order = np.argsort(-counts, kind="stable")[:max_panels]
    shown = [(str(values[i]), int(counts[i])) for i in order]
    fig, axes = _grid(max(len(shown), 1))
    lo, hi = (float(pos[:, 2].min()), float(pos[:, 2].max())) if len(pos) else (0.0, 1.0)
    sc = None
    for ax, (code, count) in zip(axes, shown):
        sel = np.flatnonzero(codes == code)
        sel = sel[_subsample(len(sel))]
        for long_, marker in ((False, "o"), (True, "^")):
            s = sel[is_long[sel] == long_]
            sc = ax.scatter(pos[s, 0], pos[s, 1], c=pos[s, 2], vmin=lo, vmax=hi, marker=marker,
                            s=10, cmap="viridis", alpha=0.7)
        ax.set_title(f"{code} ({count})", fontsize=9)
        ax.set_xlabel("x (m)", fontsize=8)
        ax.set_ylabel("y (m)", fontsize=8)
        ax.tick_params(labelsize=7)
    if sc is not None:
        fig.colorbar(sc, ax=axes[: len(shown)], label="z (m)")
    fig.suptitle(f"object symbols ({frame} frame; o short, ^ long)")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return shown


def relations_plot(dpos: np.ndarray, head: np.ndarray, n_heads: int, path: str,
                   totals: np.ndarray | None = None) -> None:
    """dpos (P, 3) = pos_j - pos_i of active pairs, head (P,) their head index."""
    fig, axes = _grid(max(n_heads, 1))
    if len(dpos):
        lim = float(np.percentile(np.abs(dpos[:, 2]), 99)) or 1e-3
    else:
        lim = 1.0
    sc = None
    for h, ax in zip(range(n_heads), axes):
        sel = np.flatnonzero(head == h)
        count = len(sel)
        sel = sel[_subsample(len(sel))]
        sc = ax.scatter(dpos[sel, 0], dpos[sel, 1], c=dpos[sel, 2], vmin=-lim, vmax=lim, s=8,
                        cmap="coolwarm", alpha=0.7)
        frac = f", {count / totals[h]:.0%} of pairs" if totals is not None and totals[h] else ""
        ax.set_title(f"R{h} ({count}{frac})", fontsize=9)
        ax.set_xlabel("dx (m)", fontsize=8)
        ax.set_ylabel("dy (m)", fontsize=8)
        ax.tick_params(labelsize=7)
    if sc is not None:
        fig.colorbar(sc, ax=axes[:n_heads], label="dz (m)")
    fig.suptitle("relation heads: (dx, dy, dz) = pos(j) - pos(i) over pairs with relation(i, j) on")
    fig.savefig(path, dpi=100)
    plt.close(fig)
