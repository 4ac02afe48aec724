"""The CART decision tree (Gini impurity) that operator learning grows on boolean feature
columns: ties between equally good splits go to the earlier (simpler) column, and sibling
leaves with the same majority class are merged back."""
from __future__ import annotations

import numpy as np


def best_split(F: np.ndarray, y: np.ndarray, rows: np.ndarray, min_leaf: int,
               min_gain: float = 0.0) -> int | None:
    """Column of ``F`` whose split of ``rows`` lowers the Gini impurity most, with at least
    ``min_leaf`` rows on each side and a decrease of the (row-weighted) impurity above
    ``min_gain``; among (numerically) equal splits the first column wins."""
    n = len(rows)
    if n < 2 * min_leaf:
        return None
    yr = y[rows]
    counts = np.bincount(yr)
    classes = np.flatnonzero(counts)
    if len(classes) < 2:
        return None
    Fr = F[rows]
    right = np.stack([Fr[yr == c].sum(0) for c in classes], axis=1).astype(np.float64)  # (F, C)
    counts = counts[classes]
    counts = counts.astype(np.float64)
    n_right = right.sum(1)
    n_left = n - n_right
    left = counts[None, :] - right

    def weighted_gini(c, tot):  # tot * gini(c / tot)
        return np.where(tot > 0, tot - (c ** 2).sum(1) / np.maximum(tot, 1), 0.0)

    gain = (n - (counts ** 2).sum() / n) - weighted_gini(left, n_left) - weighted_gini(right, n_right)
    gain[(n_left < min_leaf) | (n_right < min_leaf)] = -np.inf
    best = gain.max()
    tol = 1e-9 * n
    if not best > max(tol, min_gain):
        return None
    return int(np.flatnonzero(gain >= best - tol)[0])


def tree_leaves(F: np.ndarray, y: np.ndarray, max_depth: int | None, min_leaf: int,
                min_gain: float = 0.0, merge: bool = True):
    """A CART decision tree (Gini) on boolean features; returns its leaves as
    [(path, member rows)], path = [(column, value)]. A split must lower the impurity summed
    over all rows by more than ``min_gain`` times the number of rows (as scikit-learn's
    ``min_impurity_decrease``).

    The columns are ordered from simple to complex (a bound object's bits, then relations,
    then facts about other objects). Where two splits are equally good, the simpler one is
    taken; scikit-learn's DecisionTreeClassifier breaks such ties at random, which let
    operators learned from 2-3-object scenes test a relation or an existential that
    coincides with the right unary literal only in small scenes. Sibling leaves that
    predict the same class are merged back (same predictions, shorter preconditions), unless
    ``merge`` is off (where the leaves' class shares matter, not only their majorities)."""
    min_leaf = max(1, int(min_leaf))
    out, stack = [], [(np.arange(len(y)), ())]
    while stack:
        rows, path = stack.pop()
        j = (None if max_depth is not None and len(path) >= max_depth
             else best_split(F, y, rows, min_leaf, min_gain * len(y)))
        if j is None:
            out.append((path, rows))
            continue
        f = F[rows, j]
        stack.append((rows[~f], path + ((j, False),)))
        stack.append((rows[f], path + ((j, True),)))
    return merge_siblings(out, y) if merge else [(list(p), m) for p, m in sorted(out, key=lambda t: t[0])]


def majority(labels: np.ndarray) -> int:
    return int(np.argmax(np.bincount(labels)))


def merge_siblings(leaves, y):
    """Bottom-up pruning: two sibling leaves with the same majority class become their parent
    (same predictions, shorter preconditions, support pooled; splits that only isolate noise
    disappear)."""
    leaves = [(tuple(p), m) for p, m in leaves]
    changed = True
    while changed:
        changed = False
        by_path = {p: m for p, m in leaves}
        for p, m in leaves:
            if not p:
                continue
            sib = p[:-1] + ((p[-1][0], not p[-1][1]),)
            if sib in by_path and majority(y[m]) == majority(y[by_path[sib]]):
                merged = np.sort(np.concatenate([m, by_path[sib]]))
                leaves = [(q, n) for q, n in leaves if q not in (p, sib)] + [(p[:-1], merged)]
                changed = True
                break
    return [(list(p), m) for p, m in sorted(leaves, key=lambda t: t[0])]

