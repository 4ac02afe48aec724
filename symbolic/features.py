"""Features the operator, object and pair trees split on (literals over ?x, ?y, other
objects ?z, ?w and existentials about them, simplest first), their columns over a dataset,
and the changes of atoms between pre- and post-state that the trees classify."""
from __future__ import annotations

from typing import Sequence

import numpy as np

from .dataset import SymbolicDataset
from .operators import LearnConfig
from .symbols import W, X, Y, Z, ExistsLiteral, Literal, bit, rel, sort_literals


def bound_literals(B: int, H: int) -> list[Literal]:
    out = [bit(i)(X) for i in range(B)] + [bit(i)(Y) for i in range(B)]
    for a, b in ((X, Y), (Y, X), (X, X), (Y, Y)):
        out += [rel(h)(a, b) for h in range(H)]
    return out


def exists_features(B: int, H: int, with_bits: bool, negated: bool = False) -> list[ExistsLiteral]:
    """``exists ?z: r_h(?z,?x)`` etc., then (``negated``) ``exists ?z: not r_h(?z,?x)`` etc.,
    then (``with_bits``) the positive ones with ``b_i(?z)`` or ``not b_i(?z)`` in the body."""
    rels = [rel(h)(a, b) for a, b in ((Z, X), (X, Z), (Z, Y), (Y, Z)) for h in range(H)]
    out = [ExistsLiteral(Z, (r,)) for r in rels]
    if negated:
        out += [ExistsLiteral(Z, (~r,)) for r in rels]
    if with_bits:
        out += [ExistsLiteral(Z, (b, r)) for r in rels for i in range(B)
                for b in (bit(i)(Z), ~bit(i)(Z))]
    return out


def object_literals(B: int, H: int, v: str) -> list[Literal]:
    """Pattern of another object ``v``: its bits and its relations with ?x, ?y and itself."""
    out = [bit(i)(v) for i in range(B)]
    for a, b in ((v, X), (X, v), (v, Y), (Y, v), (v, v)):
        out += [rel(h)(a, b) for h in range(H)]
    return out


def pair_literals(H: int) -> list[Literal]:
    return [rel(h)(Z, W) for h in range(H)] + [rel(h)(W, Z) for h in range(H)]


def feature_columns(specs, bits, rel_, rows, binding, mask) -> np.ndarray:
    F = np.zeros((len(rows), len(specs)), dtype=bool)
    for j, c in enumerate(specs):
        F[:, j] = c.evaluate(bits, rel_, rows, binding, mask)
    return F


def atom_values(atoms: Sequence[Literal], bits, rel_, rows, binding) -> np.ndarray:
    """(R, A) bool: each atom's truth in each row's state (``bits``, ``rel_``)."""
    V = np.zeros((len(rows), len(atoms)), dtype=bool)
    for j, a in enumerate(atoms):
        V[:, j] = a.evaluate(bits, rel_, rows, binding)
    return V


def atom_changes(atoms: Sequence[Literal], ds: SymbolicDataset, rows, binding, pre=None) -> np.ndarray:
    """(R, A) int8: +1 atom added, -1 deleted, 0 unchanged (``pre``: the atoms' pre-state
    values, when already evaluated)."""
    if pre is None:
        pre = atom_values(atoms, ds.pre_bits, ds.pre_rel, rows, binding)
    post = atom_values(atoms, ds.post_bits, ds.post_rel, rows, binding)
    return post.astype(np.int8) - pre.astype(np.int8)


def row_classes(C: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distinct rows of a change matrix (values -1/0/1) and each row's index among them
    (like ``np.unique(C, axis=0, return_inverse=True)``, faster: rows as base-3 numbers)."""
    if C.shape[1] <= 39:
        keys = (C.astype(np.int64) + 1) @ (3 ** np.arange(C.shape[1], dtype=np.int64))
        _, first, inv = np.unique(keys, return_index=True, return_inverse=True)
        return C[first], inv.reshape(-1)
    uniq, inv = np.unique(C, axis=0, return_inverse=True)
    return uniq, inv.reshape(-1)


def change_literals(atoms: Sequence[Literal], row: np.ndarray) -> tuple[Literal, ...]:
    return sort_literals(a if d > 0 else ~a for a, d in zip(atoms, row) if d)


def others_changed(ds: SymbolicDataset) -> np.ndarray:
    u = ds.untouched_mask()
    bch = (ds.pre_bits != ds.post_bits).any(axis=2)
    rch = (ds.pre_rel != ds.post_rel).any(axis=1)
    return (bch & u).any(1) | (rch & (u[:, :, None] | u[:, None, :])).any(axis=(1, 2))


def bound_feature_specs(B: int, H: int, cfg: LearnConfig) -> list:
    """Operator-tree features, simplest first (ties go to the earlier column): the bits of
    ?x and ?y, the relations among them, plain existentials, existentials with a bit of ?z."""
    specs: list = bound_literals(B, H)
    if cfg.exists_features:
        specs += exists_features(B, H, cfg.exists_bit_features, cfg.exists_negated_features)
    return specs
