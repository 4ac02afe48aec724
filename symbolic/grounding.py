"""Grounding: the learned symbols against the simulator's predicates of the same states.

``ground_truth`` computes the predicates from the objects' poses (``perception.predicates``):
on_table(x), clear(x), long(x) (block type), upright(x); on(x, y), on(y, x), same_stack(x, y),
aligned_y(x, y). ``grounding`` scores every learned bit ``b<k>(x)``, self-relation
``r<h>(x, x)`` and relation head ``r<h>(x, y)`` (x != y) against every predicate of its arity
(``score``: agreement, oriented by whether the symbol reads as the predicate or its negation,
MCC and F1); its best match is the predicate with the largest MCC (agreement alone favours
rare predicates: a constant symbol agrees with a rare one most of the time). With unbalanced
rates the oriented MCC can be negative: the agreement then comes from the base rates.

``truth_state`` writes the predicates as a symbolic state (bits and relations): the state a
perfect encoder with those predicates would give. ``stack_states`` pads and concatenates
states of sources with different object counts. ``heatmap`` draws ``grounding``'s scores as a
PNG (symbols x predicates).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

UNARY = ("on_table", "clear", "long", "upright")
BINARY = ("on(x,y)", "on(y,x)", "same_stack", "aligned_y")
NEAR_M = 0.03  # tolerance of offset_neighbour (m)


def ground_truth(obj: np.ndarray, mask: np.ndarray) -> tuple[dict, dict]:
    """Ground-truth predicates of states (perception.predicates on the real objects' poses).

    obj (S, N, 9) world-frame features, mask (S, N). -> (unary {name: (S, N) bool},
    binary {name: (S, N, N) bool}); binary[name][s, i, j] is the predicate with x = i, y = j."""
    from perception import predicates as P

    obj = np.asarray(obj, dtype=np.float64)
    mask = np.asarray(mask, dtype=bool)
    S, N = mask.shape
    un = {k: np.zeros((S, N), bool) for k in UNARY}
    bi = {k: np.zeros((S, N, N), bool) for k in BINARY}
    for s in range(S):
        real = np.flatnonzero(mask[s])
        f = obj[s, real]
        on = P.on(f)
        ix = np.ix_(real, real)
        un["on_table"][s, real] = P.on_table(f)
        un["clear"][s, real] = P.clear(f)
        un["long"][s, real] = P.block_types(f) == P.LONG
        un["upright"][s, real] = P.upright(f)
        bi["on(x,y)"][s][ix] = on
        bi["on(y,x)"][s][ix] = on.T
        bi["same_stack"][s][ix] = P.same_stack(f)
        bi["aligned_y"][s][ix] = P.aligned_y(f)
    return un, bi


def score(symbol: np.ndarray, truth: np.ndarray) -> dict:
    """Agreement of a binary symbol with a binary predicate over the same entries (1-D).

    agreement: the best of P(symbol == truth) and P(symbol != truth); negated: the latter won
    (the symbol encodes the predicate's negation); mcc, f1: of the (possibly negated) symbol
    against the predicate (mcc 0 when either is constant)."""
    s = np.asarray(symbol, dtype=bool).ravel()
    t = np.asarray(truth, dtype=bool).ravel()
    n = s.size
    if n == 0:
        return {"n": 0, "agreement": None, "negated": False, "mcc": None, "f1": None,
                "symbol_rate": None, "predicate_rate": None, "majority_baseline": None}
    a = float((s == t).mean())
    negated = (1.0 - a) > a
    if negated:
        s = ~s
    tp = float((s & t).sum())
    fp = float((s & ~t).sum())
    fn = float((~s & t).sum())
    tn = float(n) - tp - fp - fn
    den = np.sqrt((tp + fp) * (tp + fn) * (tn + fp) * (tn + fn))
    mcc = float((tp * tn - fp * fn) / den) if den > 0 else 0.0
    f1 = float(2 * tp / (2 * tp + fp + fn)) if (2 * tp + fp + fn) > 0 else 1.0
    p = float(t.mean())
    return {"n": int(n), "agreement": max(a, 1.0 - a), "negated": bool(negated), "mcc": mcc, "f1": f1,
            "symbol_rate": float(np.asarray(symbol, bool).mean()), "predicate_rate": p,
            "majority_baseline": max(p, 1.0 - p)}


def symbol_table(bits: np.ndarray, rel: np.ndarray, mask: np.ndarray) -> tuple[dict, dict]:
    """The learned symbols as flat value arrays over their valid entries.

    -> (unary {name: values over real objects}, binary {name: values over ordered pairs of
    distinct real objects}); unary: b<k>(x) and r<h>(x,x); binary: r<h>(x,y)."""
    bits, rel, mask = np.asarray(bits, bool), np.asarray(rel, bool), np.asarray(mask, bool)
    S, N = mask.shape
    pairs = mask[:, :, None] & mask[:, None, :] & ~np.eye(N, dtype=bool)[None]
    un = {f"b{k}(x)": bits[..., k][mask] for k in range(bits.shape[2])}
    diag = np.diagonal(rel, axis1=2, axis2=3)  # (S, H, N)
    un.update({f"r{h}(x,x)": diag[:, h][mask] for h in range(rel.shape[1])})
    bi = {f"r{h}(x,y)": rel[:, h][pairs] for h in range(rel.shape[1])}
    return un, bi


def grounding(bits, rel, mask, truth_unary: dict, truth_binary: dict) -> dict:
    """Score every learned symbol against every ground-truth predicate of its arity.

    -> {"unary": {symbol: {predicate: score}}, "binary": ..., "best": {symbol: {...}}};
    best: the predicate with the largest MCC of the oriented symbol (ties: higher agreement)."""
    mask = np.asarray(mask, bool)
    N = mask.shape[1]
    pairs = mask[:, :, None] & mask[:, None, :] & ~np.eye(N, dtype=bool)[None]
    su, sb = symbol_table(bits, rel, mask)
    tu = {k: np.asarray(v, bool)[mask] for k, v in truth_unary.items()}
    tb = {k: np.asarray(v, bool)[pairs] for k, v in truth_binary.items()}
    out = {"unary": {s: {p: score(v, t) for p, t in tu.items()} for s, v in su.items()},
           "binary": {s: {p: score(v, t) for p, t in tb.items()} for s, v in sb.items()}}
    best = {}
    for arity in ("unary", "binary"):
        for sym, row in out[arity].items():
            if not row:
                continue
            name = max(row, key=lambda p: (row[p]["mcc"] or 0.0, row[p]["agreement"] or 0.0))
            r = row[name]
            rate = r["symbol_rate"]
            if rate in (0.0, 1.0):  # a constant symbol means nothing, whatever it agrees with
                reads = f"constant ({'always' if rate else 'never'} on)"
            else:
                reads = ("not " if r["negated"] else "") + name
            best[sym] = {"predicate": name, "reads_as": reads, "constant": rate in (0.0, 1.0), **r}
    out["best"] = best
    return out


def truth_state(obj: np.ndarray, mask: np.ndarray):
    """-> bits (S, N, 3) long/on_table/upright, rel (S, 1, N, N) on(x, y), fine (S, 2, N, N)
    aligned_y, offset_neighbour: the simulator's predicates of every state."""
    from perception.world import OFFSET  # the action's offset unit along y (m)

    un, bi = ground_truth(obj, mask)
    bits = np.stack([un["long"], un["on_table"], un["upright"]], axis=-1)  # (S, N, 3)
    rel = bi["on(x,y)"][:, None]  # (S, 1, N, N)
    dx = obj[:, None, :, 2] - obj[:, :, None, 2]  # (S, N, N): x_j - x_i
    dy = obj[:, None, :, 3] - obj[:, :, None, 3]
    near = (np.abs(dx) < NEAR_M) & (np.abs(np.abs(dy) - OFFSET) < NEAR_M)
    pair = mask[:, :, None] & mask[:, None, :] & ~np.eye(mask.shape[1], dtype=bool)[None]
    fine = np.stack([bi["aligned_y"], near & pair], axis=1)  # (S, 2, N, N)
    return bits, rel, fine


def stack_states(states) -> tuple:
    """[(obj (S, N, F), mask (S, N), bits (S, N, B), rel (S, H, N, N)), ...] of sources with
    different N -> the same four arrays, padded to the largest N and concatenated."""
    N = max(x[1].shape[1] for x in states)
    pad2 = lambda a: np.pad(a, [(0, 0), (0, N - a.shape[1])] + [(0, 0)] * (a.ndim - 2))
    obj = np.concatenate([pad2(x[0]) for x in states])
    mask = np.concatenate([pad2(x[1]) for x in states])
    bits = np.concatenate([pad2(x[2]) for x in states])
    rel = np.concatenate([np.pad(x[3], [(0, 0), (0, 0), (0, N - x[3].shape[2]), (0, N - x[3].shape[3])])
                          for x in states])
    return obj, mask, bits, rel


def heatmap(g: dict, path: str | Path) -> Path:
    """Symbols x predicates: colour = signed MCC (negative: the symbol reads as the negation),
    text = agreement (with a leading '¬' when negated)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = [(a, list(g[a]), list(next(iter(g[a].values())).keys()) if g[a] else []) for a in ("unary", "binary")]
    panels = [p for p in panels if p[1]]
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels) + 1, 0.45 * max(len(p[1]) for p in panels) + 2),
                             squeeze=False)
    im = None
    for ax, (arity, syms, preds) in zip(axes[0], panels):
        m = np.array([[(-1 if g[arity][s][p]["negated"] else 1) * (g[arity][s][p]["mcc"] or 0.0) for p in preds]
                      for s in syms])
        im = ax.imshow(m, cmap="RdBu_r", vmin=-1, vmax=1, aspect="auto")
        for i, s in enumerate(syms):
            for j, p in enumerate(preds):
                r = g[arity][s][p]
                ax.text(j, i, ("¬" if r["negated"] else "") + f"{r['agreement']:.2f}", ha="center", va="center",
                        fontsize=8, color="white" if abs(m[i, j]) > 0.6 else "black")
        ax.set_xticks(range(len(preds)), preds, rotation=30, ha="right")
        ax.set_yticks(range(len(syms)), syms)
        ax.set_title(f"{arity} symbols")
    fig.colorbar(im, ax=axes[0].tolist(), label="MCC (sign: symbol = predicate or its negation)")
    fig.suptitle("Grounding: learned symbols vs ground-truth predicates (text: agreement)")
    path = Path(path)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return path
