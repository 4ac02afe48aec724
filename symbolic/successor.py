"""The symbolic successor function of an operator set, implemented once: ``predict`` (a batch
of states and actions), ``apply_operators`` (one state) and ``exact_match`` (the share of a
dataset's transitions predicted exactly). PDDL semantics: the first applicable operator
fires, every effect is evaluated on the pre-state, deletes first, then adds."""
from __future__ import annotations

from typing import Sequence

import numpy as np

from .dataset import SymbolicDataset
from .operators import Operator, OperatorSet, action_kinds, kind_code
from .symbols import X, Y, evaluate_all


def _ops(ops) -> Sequence[Operator]:
    return ops.operators if isinstance(ops, OperatorSet) else tuple(ops)


def predict(ops, pre_bits: np.ndarray, pre_rel: np.ndarray, action: np.ndarray,
            mask: np.ndarray | None = None, ignore_offsets: bool = False):
    """Batch successor function. Returns (post_bits, post_rel, fired) where ``fired[s]`` is the
    index of the operator applied to sample s, or -1 where none applies (the state is then
    unchanged). The first applicable operator (in ``ops`` order) is used."""
    ops = _ops(ops)
    pre_bits = np.asarray(pre_bits, dtype=bool)
    pre_rel = np.asarray(pre_rel, dtype=bool)
    action = np.asarray(action, dtype=np.int64)
    S, N, _ = pre_bits.shape
    if mask is None:
        mask = np.ones((S, N), dtype=bool)
    mask = np.asarray(mask, dtype=bool)
    xs, _, ys, _ = action.T
    g, r = action_kinds(action).T
    fired = np.full(S, -1)
    for k, op in enumerate(ops):
        cand = (fired < 0) & ((xs == ys) == op.to_table)
        if not ignore_offsets:
            cand &= np.isin(kind_code(g, r), [kind_code(a, b) for a, b in op.offsets])
        rows = np.flatnonzero(cand)
        if rows.size:
            ok = evaluate_all(op.preconditions, pre_bits, pre_rel, rows, {X: xs[rows], Y: ys[rows]}, mask)
            fired[rows[ok]] = k
    writes = []  # (effect literal, rows, binding of its arguments)
    for k, op in enumerate(ops):
        rows = np.flatnonzero(fired == k)
        if not rows.size:
            continue
        binding = {X: xs[rows], Y: ys[rows]}
        for e in op.effects:
            writes.append((e, rows, binding))
        for le in op.lifted_effects:
            for objs in _assignments(len(le.vars), N):
                b = dict(binding)
                ok = np.ones(len(rows), dtype=bool)
                for v, n in zip(le.vars, objs):
                    ok &= mask[rows, n] & (b[X] != n) & (b[Y] != n)
                    b[v] = np.full(len(rows), n)
                if not ok.any():
                    continue
                sel = np.flatnonzero(ok)
                sub_rows = rows[sel]
                sub_b = {v: a[sel] for v, a in b.items()}
                ok2 = evaluate_all(le.condition, pre_bits, pre_rel, sub_rows, sub_b, mask)
                if ok2.any():
                    fin = {v: a[ok2] for v, a in sub_b.items()}
                    for e in le.effects:
                        writes.append((e, sub_rows[ok2], fin))
    post_bits, post_rel = pre_bits.copy(), pre_rel.copy()
    for positive in (False, True):  # deletes first, then adds
        for e, rows, b in writes:
            if e.positive != positive:
                continue
            p = e.predicate
            if p.kind == "bit":
                post_bits[rows, b[e.args[0]], p.index] = positive
            else:
                post_rel[rows, p.index, b[e.args[0]], b[e.args[1]]] = positive
    return post_bits, post_rel, fired


def _assignments(n_vars: int, N: int):
    if n_vars == 1:
        return [(n,) for n in range(N)]
    return [(a, b) for a in range(N) for b in range(N) if a != b]


def apply_operators(ops, bits: np.ndarray, rel_: np.ndarray, action, mask=None):
    """Symbolic successor of one state: ``bits`` (N, B), ``rel`` (H, N, N), ``action``
    [x, g, y, r]. Returns (bits, rel) after the action (unchanged if no operator applies)."""
    b, r, _ = predict(ops, np.asarray(bits)[None], np.asarray(rel_)[None],
                      np.asarray(action)[None], None if mask is None else np.asarray(mask)[None])
    return b[0], r[0]


def exact_match(ops, ds: SymbolicDataset, ignore_offsets: bool = False) -> float:
    """Share of transitions whose predicted post-state equals the observed one exactly."""
    if ds.n_samples == 0:
        return float("nan")
    b, r, _ = predict(ops, ds.pre_bits, ds.pre_rel, ds.action, ds.mask, ignore_offsets)
    ok = (b == ds.post_bits).all(axis=(1, 2)) & (r == ds.post_rel).all(axis=(1, 2, 3))
    return float(ok.mean())
