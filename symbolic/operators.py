"""Learning lifted operators from a symbolic dataset with decision trees.

The robot's pick-and-place is lifted over the grasped object ``?x``, the object released on ``?y``
and the discrete offsets (g, r). The table placement (``perception.world.Action.put_down``,
stored as ?x == ?y) is its own action kind (g, TABLE_R) and becomes one-argument operators
``put-down-g<g>-leaf<k>(?x)``: they are learned by the same trees with ?y bound to ?x, and
every ?y in what they learned is then read as ?x (``symbols.merge_y_into_x``); kinds of the
two skills are never merged. For every group of action kinds (g, r) (each kind alone, or
kinds merged because they behave alike, see ``LearnConfig.merge_kinds``) three trees are fit:

1. **Operator tree** on features of the bound objects: bits of ``?x`` and ``?y``, relations
   ``r_h(?x,?y)``, ``r_h(?y,?x)``, ``r_h(?x,?x)``, ``r_h(?y,?y)``, and existential features
   about the other objects, ``exists ?z: r_h(?z,?x)`` (and ``r_h(?x,?z)``, ``r_h(?z,?y)``,
   ``r_h(?y,?z)``), optionally with a bit of ``?z`` on or off in the body. Its class is the set
   of changes of the atoms over {?x, ?y} (add / delete literals); when none of them change
   but another object does, the class is "only others change"; "nothing changes" is the
   no-op class. Each leaf whose support reaches ``min_support`` and whose majority class is
   not "nothing changes" becomes an ``Operator``: the path's literals (positive and negated)
   are its preconditions, the majority class its effects.

2. **Object tree** for the lifted effects on every other object ``?z``: one row per (transition,
   other object) of the transitions that ended in their operator's majority class; features:
   the bound literals above (without existentials), ``?z``'s bits, ``?z``'s relations to and
   from ``?x``, ``?y`` and itself, and which operator leaf the transition fell in; class: the
   changes of ``?z``'s bits and of the relation atoms between ``?z`` and ``?x``/``?y``/itself.
   Each leaf with a non-empty majority class becomes a quantified conditional effect
   ``(forall (?z) (when (and <path>) (and <changes>)))`` of the operators it is consistent with.
   This is what moves the blocks riding on a lifted block, or frees the block it stood on.

3. **Pair tree** for changes of relations between two other objects ``?z``, ``?w`` (e.g. a
   riding block that becomes "above" every block of the target tower): rows are ordered pairs
   of other objects, features both objects' patterns plus ``r_h(?z,?w)``, ``r_h(?w,?z)``;
   class: the changes of ``r_h(?z,?w)``. Leaves become ``(forall (?z ?w) (when ...))`` effects.

The trees are CART trees (Gini impurity, ``max_depth``, ``min_support`` rows per leaf) grown by
``_tree_leaves`` rather than scikit-learn's DecisionTreeClassifier: the features are ordered
from simple to complex (a bound object's bits, relations among ?x and ?y, then facts about
other objects) and equally good splits go to the simpler feature, where scikit-learn picks one
at random; sibling leaves with the same majority class are merged.

Kinds are merged greedily (``merge_kinds``): a kind joins a group when the model learned on
the pooled transitions predicts each member kind's transitions (nearly, ``merge_tolerance``)
as exactly as that kind's own model. A merged operator lists every kind it stands for in
``offsets``; its name carries the one to execute (the most central offsets).

All effects are evaluated on the pre-state (PDDL semantics: deletes first, then adds). The
semantics is implemented once, in ``predict`` / ``apply_operators``, and the PDDL written by
``symbolic.pddl`` says the same thing.
"""
from __future__ import annotations

import json
import os
from collections import Counter
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from common.cli import write_text as write_text_atomic  # noqa: F401 - also imported from here by symbolic.*

from .dataset import SymbolicDataset
from .symbols import (BOUND_VARS, W, X, Y, Z, ExistsLiteral, ForallEffect, Literal, bit,
                      condition_from_json, evaluate_all, make_predicates, merge_y_into_x, rel,
                      sort_literals)

FORMAT = "symbolic-operators/1"
Kind = tuple[int, int]
TABLE_R = 2  # the "release offset" of a table placement's kind (g, TABLE_R)


def action_kinds(action: np.ndarray) -> np.ndarray:
    """(S, 4) actions -> (S, 2) kinds (g, r); a table placement (x == y) is (g, TABLE_R)."""
    action = np.asarray(action, dtype=np.int64)
    r = np.where(action[:, 0] == action[:, 2], TABLE_R, action[:, 3])
    return np.stack([action[:, 1], r], axis=1)


def kind_code(g, r):
    return np.asarray(g) * 10 + np.asarray(r)


def is_table_kind(kind: Kind) -> bool:
    return int(kind[1]) == TABLE_R


# ------------------------------------------------------------------------------------------
# Data structures
# ------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class LearnConfig:
    max_depth: int | None = 10          # of every tree
    min_support: int = 5                # min samples per leaf; leaves below it yield nothing
    # min impurity decrease of a split, per row of the tree (scikit-learn's
    # min_impurity_decrease): keeps noisy symbols from splitting the data into hundreds of
    # tiny operators
    min_gain: float = 1e-3
    lifted_min_gain: float = 0.0        # the same for the object and pair trees (their changes are rare)
    exists_features: bool = True        # "exists ?z: r_h(?z, ?x)" etc.
    # "exists ?z: b_i(?z) and r_h(?z, ?x)" (and "not b_i"): off by default, because in 2-3
    # object scenes such a literal often stands in for two simple ones (e.g. "?x is not on
    # the table and ?y is clear") and the operator then fails in larger scenes
    exists_bit_features: bool = False
    # "exists ?z: not r_h(?z, ?y)" etc.: with a head that reads "not on", this is "something
    # is on ?y" (a block that is not clear), which the positive form cannot say
    exists_negated_features: bool = False
    merge_kinds: bool = True            # merge (g, r) kinds whose models predict each other
    merge_tolerance: float = 0.01       # allowed exact-match loss when merging kinds
    min_probability: float = 0.0        # leaves whose majority class is rarer yield no operator
    lifted_effects: bool = True         # learn the object and pair trees
    lifted_min_leaf: int | None = 1     # min rows per leaf of those trees (None: min_support)
    seed: int = 0


@dataclass(frozen=True)
class Outcome:
    """One effect class seen in an operator's leaf (for the probabilistic domain)."""

    probability: float
    count: int
    effects: tuple[Literal, ...]  # changes of atoms over ?x, ?y
    lifted: bool                  # whether the operator's lifted effects happen in this outcome

    def to_json(self) -> dict:
        return {"probability": float(self.probability), "count": int(self.count),
                "effects": [e.pddl() for e in self.effects], "lifted": bool(self.lifted)}

    @staticmethod
    def from_json(d: Mapping) -> "Outcome":
        return Outcome(float(d["probability"]), int(d["count"]),
                       tuple(Literal.from_pddl(s) for s in d["effects"]), bool(d["lifted"]))


@dataclass(frozen=True)
class Operator:
    """A lifted operator ``name(?x ?y)``; ``?x != ?y`` is always required.

    ``offsets``: the (g, r) action kinds it stands for; the first is the one to execute.
    ``support``: training transitions in its leaf; ``probability``: share of them that showed
    exactly ``effects`` (+ ``lifted_effects``); ``outcomes``: every class seen in the leaf.
    """

    name: str
    offsets: tuple[Kind, ...]
    preconditions: tuple  # Literal | ExistsLiteral, over ?x ?y
    effects: tuple[Literal, ...]
    lifted_effects: tuple[ForallEffect, ...] = ()
    support: int = 0
    probability: float = 1.0
    outcomes: tuple[Outcome, ...] = ()
    group: int = 0
    leaf: int = 0

    @property
    def offset(self) -> Kind:
        return self.offsets[0]

    @property
    def to_table(self) -> bool:
        """A table placement: one parameter, ?x."""
        return bool(self.offsets) and is_table_kind(self.offsets[0])

    @property
    def parameters(self) -> tuple[str, ...]:
        return (X,) if self.to_table else BOUND_VARS

    def to_json(self) -> dict:
        return {"name": self.name, "parameters": list(self.parameters),
                "offsets": [list(k) for k in self.offsets],
                "preconditions": [c.to_json() for c in self.preconditions],
                "effects": [e.pddl() for e in self.effects],
                "lifted_effects": [le.to_json() for le in self.lifted_effects],
                "support": int(self.support), "probability": float(self.probability),
                "outcomes": [o.to_json() for o in self.outcomes],
                "group": int(self.group), "leaf": int(self.leaf)}

    @staticmethod
    def from_json(d: Mapping) -> "Operator":
        return Operator(
            name=d["name"], offsets=tuple((int(g), int(r)) for g, r in d["offsets"]),
            preconditions=tuple(condition_from_json(c) for c in d["preconditions"]),
            effects=tuple(Literal.from_pddl(s) for s in d["effects"]),
            lifted_effects=tuple(ForallEffect.from_json(e) for e in d.get("lifted_effects", [])),
            support=int(d.get("support", 0)), probability=float(d.get("probability", 1.0)),
            outcomes=tuple(Outcome.from_json(o) for o in d.get("outcomes", [])),
            group=int(d.get("group", 0)), leaf=int(d.get("leaf", 0)))


@dataclass(frozen=True)
class OperatorSet:
    n_bits: int
    n_heads: int
    operators: tuple[Operator, ...]
    groups: tuple[tuple[Kind, ...], ...] = ()
    config: Mapping = field(default_factory=dict)
    stats: Mapping = field(default_factory=dict)

    @property
    def predicates(self):
        return make_predicates(self.n_bits, self.n_heads)

    def __iter__(self):
        return iter(self.operators)

    def __len__(self):
        return len(self.operators)

    def by_name(self, name: str) -> Operator:
        for op in self.operators:
            if op.name == name:
                return op
        raise KeyError(f"no operator named {name!r}")

    def to_json(self) -> dict:
        return {"format": FORMAT, "n_bits": self.n_bits, "n_heads": self.n_heads,
                "predicates": [{"name": p.name, "arity": p.arity, "doc": p.doc} for p in self.predicates],
                "groups": [[list(k) for k in g] for g in self.groups],
                "config": _jsonable(dict(self.config)), "stats": _jsonable(dict(self.stats)),
                "operators": [op.to_json() for op in self.operators]}

    @staticmethod
    def from_json(d: Mapping, source: str = "operators") -> "OperatorSet":
        if d.get("format") != FORMAT:
            raise ValueError(f"{source}: not an operator file (format {d.get('format')!r}, expected {FORMAT!r})")
        try:
            return OperatorSet(int(d["n_bits"]), int(d["n_heads"]),
                               tuple(Operator.from_json(o) for o in d["operators"]),
                               tuple(tuple((int(g), int(r)) for g, r in grp) for grp in d.get("groups", [])),
                               dict(d.get("config", {})), dict(d.get("stats", {})))
        except (KeyError, TypeError, ValueError) as e:
            raise ValueError(f"{source}: malformed operator file ({type(e).__name__}: {e})") from None

    def save(self, path: str | os.PathLike) -> Path:
        return write_text_atomic(path, json.dumps(self.to_json(), indent=1) + "\n")

    @staticmethod
    def load(path: str | os.PathLike) -> "OperatorSet":
        path = Path(path)
        try:
            d = json.loads(path.read_text())
        except FileNotFoundError:
            raise ValueError(f"{path}: no such file") from None
        except json.JSONDecodeError as e:
            raise ValueError(f"{path}: not valid JSON ({e})") from None
        return OperatorSet.from_json(d, str(path))


def _jsonable(o):
    if isinstance(o, dict):
        return {str(k): _jsonable(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_jsonable(v) for v in o]
    if isinstance(o, np.generic):
        return o.item()
    return o


def offset_tag(v: int) -> str:
    return f"m{-v}" if v < 0 else str(v)


def operator_name(kind: Kind, leaf: int) -> str:
    if is_table_kind(kind):
        return f"put-down-g{offset_tag(kind[0])}-leaf{leaf}"
    return f"pick-place-g{offset_tag(kind[0])}-r{offset_tag(kind[1])}-leaf{leaf}"


def one_argument(op: "Operator") -> "Operator":
    """A table-placement operator as learned with ?y bound to ?x, written over ?x alone."""
    return replace(
        op,
        preconditions=sort_literals(set(merge_y_into_x(c) for c in op.preconditions)),
        effects=sort_literals(set(merge_y_into_x(e) for e in op.effects)),
        lifted_effects=tuple(dict.fromkeys(merge_y_into_x(le) for le in op.lifted_effects)),
        outcomes=tuple(replace(o, effects=sort_literals(set(merge_y_into_x(e) for e in o.effects)))
                       for o in op.outcomes))


# ------------------------------------------------------------------------------------------
# Features and change atoms
# ------------------------------------------------------------------------------------------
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


@dataclass(frozen=True)
class _InLeaf:
    """Tree feature of the object/pair trees: the transition fell in operator leaf ``k``."""

    k: int


def _columns(specs, bits, rel_, rows, binding, mask) -> np.ndarray:
    F = np.zeros((len(rows), len(specs)), dtype=bool)
    for j, c in enumerate(specs):
        F[:, j] = c.evaluate(bits, rel_, rows, binding, mask)
    return F


def _changes(atoms: Sequence[Literal], ds: SymbolicDataset, rows, binding) -> np.ndarray:
    """(R, A) int8: +1 atom added, -1 deleted, 0 unchanged."""
    C = np.zeros((len(rows), len(atoms)), dtype=np.int8)
    for j, a in enumerate(atoms):
        pre = a.evaluate(ds.pre_bits, ds.pre_rel, rows, binding)
        post = a.evaluate(ds.post_bits, ds.post_rel, rows, binding)
        C[:, j] = post.astype(np.int8) - pre.astype(np.int8)
    return C


def _row_classes(C: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distinct rows of a change matrix (values -1/0/1) and each row's index among them
    (like ``np.unique(C, axis=0, return_inverse=True)``, faster: rows as base-3 numbers)."""
    if C.shape[1] <= 39:
        keys = (C.astype(np.int64) + 1) @ (3 ** np.arange(C.shape[1], dtype=np.int64))
        _, first, inv = np.unique(keys, return_index=True, return_inverse=True)
        return C[first], inv.reshape(-1)
    uniq, inv = np.unique(C, axis=0, return_inverse=True)
    return uniq, inv.reshape(-1)


def _change_literals(atoms: Sequence[Literal], row: np.ndarray) -> tuple[Literal, ...]:
    return sort_literals(a if d > 0 else ~a for a, d in zip(atoms, row) if d)


def _others_changed(ds: SymbolicDataset) -> np.ndarray:
    u = ds.untouched_mask()
    bch = (ds.pre_bits != ds.post_bits).any(axis=2)
    rch = (ds.pre_rel != ds.post_rel).any(axis=1)
    return (bch & u).any(1) | (rch & (u[:, :, None] | u[:, None, :])).any(axis=(1, 2))


def _best_split(F: np.ndarray, y: np.ndarray, rows: np.ndarray, min_leaf: int,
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


def _tree_leaves(F: np.ndarray, y: np.ndarray, max_depth: int | None, min_leaf: int,
                 min_gain: float = 0.0):
    """A CART decision tree (Gini) on boolean features; returns its leaves as
    [(path, member rows)], path = [(column, value)]. A split must lower the impurity summed
    over all rows by more than ``min_gain`` times the number of rows (as scikit-learn's
    ``min_impurity_decrease``).

    The columns are ordered from simple to complex (a bound object's bits, then relations,
    then facts about other objects). Where two splits are equally good, the simpler one is
    taken; scikit-learn's DecisionTreeClassifier breaks such ties at random, which let
    operators learned from 2-3-object scenes test a relation or an existential that
    coincides with the right unary literal only in small scenes. Sibling leaves that
    predict the same class are merged back (same predictions, shorter preconditions)."""
    min_leaf = max(1, int(min_leaf))
    out, stack = [], [(np.arange(len(y)), ())]
    while stack:
        rows, path = stack.pop()
        j = (None if max_depth is not None and len(path) >= max_depth
             else _best_split(F, y, rows, min_leaf, min_gain * len(y)))
        if j is None:
            out.append((path, rows))
            continue
        f = F[rows, j]
        stack.append((rows[~f], path + ((j, False),)))
        stack.append((rows[f], path + ((j, True),)))
    return _merge_siblings(out, y)


def _majority(labels: np.ndarray) -> int:
    return int(np.argmax(np.bincount(labels)))


def _merge_siblings(leaves, y):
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
            if sib in by_path and _majority(y[m]) == _majority(y[by_path[sib]]):
                merged = np.sort(np.concatenate([m, by_path[sib]]))
                leaves = [(q, n) for q, n in leaves if q not in (p, sib)] + [(p[:-1], merged)]
                changed = True
                break
    return [(list(p), m) for p, m in sorted(leaves, key=lambda t: t[0])]


# ------------------------------------------------------------------------------------------
# Learning
# ------------------------------------------------------------------------------------------
@dataclass
class _Rule:
    vars: tuple[str, ...]
    path: list  # (spec, value) pairs; spec is a Literal or _InLeaf
    effects: tuple[Literal, ...]
    support: int
    probability: float


class _GroupLearner:
    """Fits the operator, object and pair trees for one group of action kinds."""

    def __init__(self, ds: SymbolicDataset, F: np.ndarray, specs: list, cfg: LearnConfig,
                 others: np.ndarray):
        self.ds, self.F, self.specs, self.cfg, self.others = ds, F, specs, cfg, others
        B, H = ds.n_bits, ds.n_heads
        self.B, self.H = B, H
        self.bound_atoms = bound_literals(B, H)
        self.z_atoms = object_literals(B, H, Z)
        self.pair_atoms = [rel(h)(Z, W) for h in range(H)]

    def learn(self) -> list[Operator]:
        ds, cfg = self.ds, self.cfg
        S = ds.n_samples
        rows = np.arange(S)
        xs, ys = ds.action[:, 0], ds.action[:, 2]
        C = _changes(self.bound_atoms, ds, rows, {X: xs, Y: ys})
        only_others = (~C.any(1)) & self.others
        label_rows = np.concatenate([C, only_others[:, None].astype(np.int8)], axis=1)
        uniq, y = _row_classes(label_rows)
        nothing = np.flatnonzero(~uniq.any(1))
        nothing = int(nothing[0]) if nothing.size else -1
        leaves = []  # (path, members, label counts, majority)
        for path, members in _tree_leaves(self.F, y, cfg.max_depth, cfg.min_support, cfg.min_gain):
            if len(members) < cfg.min_support:
                continue
            counts = Counter(y[members].tolist())
            major = max(counts.items(), key=lambda kv: (kv[1], kv[0] != nothing, -kv[0]))[0]
            if major == nothing or counts[major] < cfg.min_probability * len(members):
                continue
            leaves.append((path, members, counts, major))
        leaves.sort(key=lambda t: (-len(t[1]), t[0]))

        def outcome(label: int, count: int, total: int) -> Outcome:
            row = uniq[label]
            return Outcome(count / total, count, _change_literals(self.bound_atoms, row[:-1]),
                           bool(row.any()))

        ops, leaf_index = [], np.full(S, -1)
        for k, (path, members, counts, major) in enumerate(leaves):
            pre = sort_literals((self.specs[f] if v else ~self.specs[f]) for f, v in path)
            total = len(members)
            outs = tuple(outcome(l, c, total) for l, c in
                         sorted(counts.items(), key=lambda kv: (-kv[1], kv[0])))
            main = outs[0]
            ops.append(Operator(name="", offsets=(), preconditions=pre, effects=main.effects,
                                support=total, probability=main.probability, outcomes=outs,
                                leaf=k + 1))
            ok = members[y[members] == major]
            leaf_index[ok] = k
        if not ops:
            return []

        rules: list[_Rule] = []
        if cfg.lifted_effects:
            rules += self._object_rules(leaf_index, len(ops))
            rules += self._pair_rules(leaf_index, len(ops))
        out = []
        for k, op in enumerate(ops):
            lifted = [le for r in rules if (le := _attach(r, k, op.preconditions)) is not None]
            lifted = tuple(sorted(lifted, key=lambda le: (len(le.vars), -le.support, le.pddl())))
            if not op.effects and not lifted:
                continue  # "only others change" but no lifted rule survived: a no-op
            out.append(replace(op, lifted_effects=lifted))
        return out

    def _rows(self, leaf_index: np.ndarray, n_vars: int):
        """Rows (sample, z[, w]) of the other objects of transitions in an operator leaf."""
        ds = self.ds
        samples = np.flatnonzero(leaf_index >= 0)
        u = ds.untouched_mask()[samples]
        if n_vars == 1:
            s, z = np.nonzero(u)
            return samples[s], (z,)
        pair = u[:, :, None] & u[:, None, :] & ~np.eye(ds.n_objects, dtype=bool)[None]
        s, z, w = np.nonzero(pair)
        return samples[s], (z, w)

    def _tree_rules(self, vars_, rows, objs, atoms, pattern, leaf_index, n_ops) -> list[_Rule]:
        """Rules for the other objects: a tree on their own pattern first, refined with the
        bound objects' literals and the operator leaf where still impure."""
        ds, cfg = self.ds, self.cfg
        if len(rows) == 0:
            return []
        binding = {X: ds.action[rows, 0], Y: ds.action[rows, 2]}
        binding.update(dict(zip(vars_, objs)))
        C = _changes(atoms, ds, rows, binding)
        if not C.any():
            return []
        uniq, y = _row_classes(C)
        lits = list(pattern) + self.bound_atoms
        specs = lits + [_InLeaf(k) for k in range(n_ops)]
        F = np.concatenate([_columns(lits, ds.pre_bits, ds.pre_rel, rows, binding, ds.mask),
                            leaf_index[rows][:, None] == np.arange(n_ops)[None]], axis=1)
        rules = []
        min_leaf = cfg.min_support if cfg.lifted_min_leaf is None else cfg.lifted_min_leaf
        for path, members in _tree_leaves(F, y, cfg.max_depth, min_leaf, cfg.lifted_min_gain):
            if len(members) < cfg.min_support:
                continue
            counts = Counter(y[members].tolist())
            major, n = max(counts.items(), key=lambda kv: (kv[1], -kv[0]))
            effects = _change_literals(atoms, uniq[major])
            if effects:
                rules.append(_Rule(tuple(vars_), [(specs[f], v) for f, v in path], effects,
                                   len(members), n / len(members)))
        return rules

    def _object_rules(self, leaf_index, n_ops):
        rows, objs = self._rows(leaf_index, 1)
        return self._tree_rules((Z,), rows, objs, self.z_atoms, self.z_atoms, leaf_index, n_ops)

    def _pair_rules(self, leaf_index, n_ops):
        rows, objs = self._rows(leaf_index, 2)
        specs = (pair_literals(self.H) + object_literals(self.B, self.H, Z)
                 + object_literals(self.B, self.H, W))
        return self._tree_rules((Z, W), rows, objs, self.pair_atoms, specs, leaf_index, n_ops)


def _attach(rule: _Rule, k: int, preconditions: Sequence) -> ForallEffect | None:
    """The rule as a conditional effect of operator ``k``, simplified against its
    preconditions; None where the rule cannot fire for this operator."""
    pre = set(preconditions)
    cond = []
    for spec, v in rule.path:
        if isinstance(spec, _InLeaf):
            if (spec.k == k) != v:
                return None
            continue
        lit = spec if v else ~spec
        if lit.variables <= set(BOUND_VARS):
            if lit in pre:
                continue
            if ~lit in pre:
                return None
        cond.append(lit)
    cond_set = set(cond)
    for c in preconditions:  # "no ?z with <body>" makes a rule on such a ?z vacuous
        if isinstance(c, ExistsLiteral) and not c.positive:
            for v in rule.vars:
                if {b.substitute({c.var: v}) for b in c.body} <= cond_set:
                    return None
    return ForallEffect(rule.vars, sort_literals(cond_set), rule.effects, rule.support,
                        rule.probability)


def bound_feature_specs(B: int, H: int, cfg: LearnConfig) -> list:
    """Operator-tree features, simplest first (ties go to the earlier column): the bits of
    ?x and ?y, the relations among them, plain existentials, existentials with a bit of ?z."""
    specs: list = bound_literals(B, H)
    if cfg.exists_features:
        specs += exists_features(B, H, cfg.exists_bit_features, cfg.exists_negated_features)
    return specs


def _group_model(ds, F, specs, kinds, cfg, others) -> list[Operator]:
    ops = _GroupLearner(ds, F, specs, cfg, others).learn()
    return [replace(op, offsets=tuple(kinds)) for op in ops]


def _representative(kinds: Sequence[Kind], counts: Mapping[Kind, int]) -> Kind:
    return min(kinds, key=lambda k: (abs(k[0]) + abs(k[1]), -counts.get(k, 0), k))


def learn_operators(ds: SymbolicDataset, config: LearnConfig = LearnConfig(),
                    progress: bool = False) -> OperatorSet:
    """Learn an OperatorSet from a symbolic dataset (pick-and-place and table placements)."""
    cfg = config
    skipped = 0
    if ds.n_samples == 0:
        raise ValueError(f"{ds.source}: no transition to learn from")
    B, H = ds.n_bits, ds.n_heads
    specs = bound_feature_specs(B, H, cfg)
    rows = np.arange(ds.n_samples)
    F = _columns(specs, ds.pre_bits, ds.pre_rel, rows,
                 {X: ds.action[:, 0], Y: ds.action[:, 2]}, ds.mask)
    others = _others_changed(ds)
    kind_arr = action_kinds(ds.action)
    counts = Counter(map(tuple, kind_arr.tolist()))
    kinds = sorted(counts)
    idx = {k: np.flatnonzero((kind_arr == k).all(1)) for k in kinds}
    part = {k: ds.subset(idx[k]) for k in kinds}

    bar = _progress(progress, desc="operator trees (kinds fitted)")

    def model(kset):
        sel = np.concatenate([idx[k] for k in kset])
        sel.sort()
        sub = ds.subset(sel)
        ops = _group_model(sub, F[sel], specs, kset, cfg, others[sel])
        bar.update(len(kset))
        return ops

    stats: dict = {"samples": int(ds.n_samples), "skipped_same_object": int(skipped),
                   "kind_counts": {f"{g},{r}": int(c) for (g, r), c in counts.items()}}
    group_models: list[list[Operator]] = []
    groups: list[list[Kind]] = []
    if cfg.merge_kinds and len(kinds) > 1:
        # Greedy merging: a kind joins a group when the model learned on the pooled data
        # predicts every member kind (nearly) as well as that kind's own model does.
        single = {k: model((k,)) for k in kinds}
        own = {k: exact_match(single[k], part[k], ignore_offsets=True) for k in kinds}
        for k in sorted(kinds, key=lambda k: (-counts[k], k)):
            for gi, grp in enumerate(groups):
                if is_table_kind(grp[0]) != is_table_kind(k):
                    continue  # a put-down and a pick-and-place never share operators
                pooled = model(tuple(grp) + (k,))
                if all(exact_match(pooled, part[m], ignore_offsets=True)
                       >= own[m] - cfg.merge_tolerance for m in grp + [k]):
                    grp.append(k)
                    group_models[gi] = pooled
                    break
            else:
                groups.append([k])
                group_models.append(single[k])
        stats["single_kind_exact_match"] = {f"{g},{r}": float(own[(g, r)]) for g, r in kinds}
    else:
        groups = [[k] for k in kinds]
        group_models = [model((k,)) for k in kinds]

    operators = []
    group_tuples = []
    for gi, (grp, ops) in enumerate(zip(groups, group_models)):
        grp = sorted(grp, key=lambda k: (k != _representative(grp, counts), k))
        group_tuples.append(tuple(grp))
        for op in ops:
            op = replace(op, name=operator_name(grp[0], op.leaf), offsets=tuple(grp), group=gi)
            operators.append(one_argument(op) if op.to_table else op)
    bar.close()
    names = [op.name for op in operators]
    assert len(set(names)) == len(names), "duplicate operator names"
    result = OperatorSet(B, H, tuple(operators), tuple(group_tuples), _jsonable(asdict(cfg)), {})
    per_kind = {f"{g},{r}": float(exact_match(result, part[(g, r)])) for g, r in kinds}
    stats["train_exact_match"] = float(exact_match(result, ds))
    stats["train_exact_match_per_kind"] = per_kind
    return OperatorSet(B, H, result.operators, result.groups, result.config, stats)


class _NoBar:
    def update(self, n=1):
        pass

    def close(self):
        pass


def _progress(enabled: bool, **kw):
    if not enabled:
        return _NoBar()
    from tqdm import tqdm
    return tqdm(**kw)


# ------------------------------------------------------------------------------------------
# Symbolic successor function
# ------------------------------------------------------------------------------------------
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
