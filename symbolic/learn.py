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
   With ``LearnConfig.lifted_post_classes`` the class is read as a post-state instead: a row
   whose atoms already hold what a class sets joins that class (``_post_state_classes``), so a
   rule need not condition on the atom it writes.

3. **Pair tree** for changes of relations between two other objects ``?z``, ``?w`` (e.g. a
   riding block that becomes "above" every block of the target tower): rows are ordered pairs
   of other objects, features both objects' patterns plus ``r_h(?z,?w)``, ``r_h(?w,?z)``;
   class: the changes of ``r_h(?z,?w)``. Leaves become ``(forall (?z ?w) (when ...))`` effects.

The trees are CART trees (Gini impurity, ``max_depth``, ``min_support`` rows per leaf) grown by
``symbolic.cart.tree_leaves`` rather than scikit-learn's DecisionTreeClassifier: the features
(``symbolic.features``) are ordered from simple to complex (a bound object's bits, relations
among ?x and ?y, then facts about other objects) and equally good splits go to the simpler
feature, where scikit-learn picks one at random; sibling leaves with the same majority class
are merged.

Kinds are merged greedily (``merge_kinds``): a kind joins a group when the model learned on
the pooled transitions predicts each member kind's transitions (nearly, ``merge_tolerance``)
as exactly as that kind's own model. A merged operator lists every kind it stands for in
``offsets``; its name carries the one to execute (the most central offsets).

Every operator's ``reliability`` is the share of the transitions it fires on whose whole
post-state it predicts (``with_reliability``); with ``reliability_depth`` each operator is then
split, by one more CART tree on the same features, into copies that differ only in extra
preconditions and their reliability (``split_by_reliability``): what a plan's action costs
read (``symbolic.pddl.operator_cost``).

All effects are evaluated on the pre-state (PDDL semantics: deletes first, then adds). The
semantics is implemented once, in ``symbolic.successor`` (``predict`` / ``apply_operators``),
and the PDDL written by ``symbolic.pddl`` says the same thing. The structs the learner builds
(``Operator``, ``OperatorSet``, ``LearnConfig``) are in ``symbolic.operators``.
"""
from __future__ import annotations

from collections import Counter
from dataclasses import asdict, dataclass, replace
from typing import Mapping, Sequence

import numpy as np

from .cart import tree_leaves
from .dataset import SymbolicDataset
from .features import (atom_changes, atom_values, bound_feature_specs, bound_literals, change_literals, feature_columns,
                       object_literals, others_changed, pair_literals, row_classes)
from .operators import (Kind, LearnConfig, Operator, OperatorSet, Outcome, action_kinds, is_table_kind,
                        jsonable, one_argument, operator_name)
from .successor import exact_match, predict
from .symbols import (BOUND_VARS, W, X, Y, Z, ExistsLiteral, ForallEffect, Literal, merge_y_into_x, rel,
                      sort_literals)


@dataclass(frozen=True)
class _InLeaf:
    """Tree feature of the object/pair trees: the transition fell in operator leaf ``k``."""

    k: int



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
                 others: np.ndarray, table: bool = False):
        self.ds, self.F, self.specs, self.cfg, self.others = ds, F, specs, cfg, others
        self.table = table  # a group of table placements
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
        C = atom_changes(self.bound_atoms, ds, rows, {X: xs, Y: ys})
        # the last column: "others changed" (every class with others_in_class; otherwise only
        # the class "only others change", where no atom over ?x, ?y does)
        others = self.others if cfg.others_in_class else (~C.any(1)) & self.others
        label_rows = np.concatenate([C, others[:, None].astype(np.int8)], axis=1)
        uniq, y = row_classes(label_rows)
        nothing = np.flatnonzero(~uniq.any(1))
        nothing = int(nothing[0]) if nothing.size else -1
        leaves = []  # (path, members, label counts, majority)
        for path, members in tree_leaves(self.F, y, cfg.max_depth, cfg.min_support, cfg.min_gain):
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
            return Outcome(count / total, count, change_literals(self.bound_atoms, row[:-1]),
                           bool(row[-1]) if self.cfg.others_in_class else bool(row.any()))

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
        pre = atom_values(atoms, ds.pre_bits, ds.pre_rel, rows, binding)
        C = atom_changes(atoms, ds, rows, binding, pre)
        if not C.any():
            return []
        uniq, y = row_classes(C)
        if self._post_classes(len(vars_)):
            y = _post_state_classes(uniq, y, C, pre)
        lits = list(pattern) + self.bound_atoms
        specs = lits + [_InLeaf(k) for k in range(n_ops)]
        F = np.concatenate([feature_columns(lits, ds.pre_bits, ds.pre_rel, rows, binding, ds.mask),
                            leaf_index[rows][:, None] == np.arange(n_ops)[None]], axis=1)
        rules = []
        min_leaf = cfg.min_support if cfg.lifted_min_leaf is None else cfg.lifted_min_leaf
        for path, members in tree_leaves(F, y, cfg.max_depth, min_leaf, cfg.lifted_min_gain):
            if len(members) < cfg.min_support:
                continue
            counts = Counter(y[members].tolist())
            major, n = max(counts.items(), key=lambda kv: (kv[1], -kv[0]))
            # what the path already says holds is not an effect (a post-state class often
            # "sets" atoms its rows already have); each atom is written by one leaf of one tree
            # only, so dropping such a write changes no prediction
            holds = {specs[f] if v else ~specs[f] for f, v in path if isinstance(specs[f], Literal)}
            effects = tuple(e for e in change_literals(atoms, uniq[major]) if e not in holds)
            if effects:
                rules.append(_Rule(tuple(vars_), [(specs[f], v) for f, v in path], effects,
                                   len(members), n / len(members)))
        return rules

    def _post_classes(self, n_vars: int) -> bool:
        """Whether the tree for ``n_vars`` other objects classifies post-state values."""
        mode = self.cfg.lifted_post_classes
        return mode == "all" or (n_vars == 1 and (mode == "objects" or (mode == "table" and self.table)))

    def _object_rules(self, leaf_index, n_ops):
        rows, objs = self._rows(leaf_index, 1)
        return self._tree_rules((Z,), rows, objs, self.z_atoms, self.z_atoms, leaf_index, n_ops)

    def _pair_rules(self, leaf_index, n_ops):
        rows, objs = self._rows(leaf_index, 2)
        specs = (pair_literals(self.H) + object_literals(self.B, self.H, Z)
                 + object_literals(self.B, self.H, W))
        return self._tree_rules((Z, W), rows, objs, self.pair_atoms, specs, leaf_index, n_ops)


def _post_state_classes(uniq: np.ndarray, y: np.ndarray, C: np.ndarray, pre: np.ndarray) -> np.ndarray:
    """Each row's class read as the post-state it leads to: the most frequent change class
    (``uniq`` (K, A), ``y`` (R,)) whose writes, applied to the row's pre-state ``pre`` (R, A),
    give its post-state, a class that writes something preferred to "nothing changes".

    A class u fits row i when the row changes only atoms u changes, in u's direction
    (C[i, j] != 0 -> u[j] == C[i, j]), and every other atom u writes already holds u's value.
    Then the rule "when <cond> set u" predicts row i as well as its own class does, and the tree
    may group it with u's rows: e.g. a put-down's "x is no longer above ?z" no longer needs the
    condition "x was above ?z" (an object already not below x takes the same rule)."""
    counts = np.bincount(y, minlength=len(uniq))
    order = sorted(range(len(uniq)), key=lambda k: (not uniq[k].any(), -counts[k], k))
    best = np.full(len(y), -1)
    for k in order:
        u = uniq[k]
        fits = ((C == 0) | (C == u[None])).all(1)
        w = u != 0
        if w.any():
            fits &= ((C[:, w] != 0) | (pre[:, w] == (u[w] > 0)[None])).all(1)
        best[(best < 0) & fits] = k
        if (best >= 0).all():
            break
    return best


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



def _group_model(ds, F, specs, kinds, cfg, others) -> list[Operator]:
    table = all(is_table_kind(k) for k in kinds)
    ops = _GroupLearner(ds, F, specs, cfg, others, table).learn()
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
    F = feature_columns(specs, ds.pre_bits, ds.pre_rel, rows,
                 {X: ds.action[:, 0], Y: ds.action[:, 2]}, ds.mask)
    others = others_changed(ds)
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
    operators = (split_by_reliability(operators, ds, F, specs, cfg) if cfg.reliability_depth
                 else with_reliability(operators, ds))
    result = OperatorSet(B, H, tuple(operators), tuple(group_tuples), jsonable(asdict(cfg)), {})
    per_kind = {f"{g},{r}": float(exact_match(result, part[(g, r)])) for g, r in kinds}
    stats["train_exact_match"] = float(exact_match(result, ds))
    stats["train_exact_match_per_kind"] = per_kind
    return OperatorSet(B, H, result.operators, result.groups, result.config, stats)


def _exact_where_fired(operators: Sequence[Operator], ds: SymbolicDataset):
    """(S,) whether the successor function predicts transition s exactly, (S,) the operator it fired."""
    b, r, fired = predict(operators, ds.pre_bits, ds.pre_rel, ds.action, ds.mask)
    ok = (b == ds.post_bits).all(axis=(1, 2)) & (r == ds.post_rel).all(axis=(1, 2, 3))
    return ok, fired


def with_reliability(operators: Sequence[Operator], ds: SymbolicDataset) -> list[Operator]:
    """The operators with ``reliability``: the share of the transitions each fires on (the
    successor function's choice) whose whole post-state it predicts exactly. The leaf's
    ``probability`` counts only the atoms over ?x and ?y; this counts what happens to every
    other object too (a block that rides along or drops when the one under it is picked)."""
    ok, fired = _exact_where_fired(operators, ds)
    out = []
    for k, op in enumerate(operators):
        on = fired == k
        out.append(replace(op, reliability=float(ok[on].mean()) if on.any() else None))
    return out


def split_by_reliability(operators: Sequence[Operator], ds: SymbolicDataset, F: np.ndarray, specs: list,
                         cfg: LearnConfig) -> list[Operator]:
    """Each operator as copies over a partition of its preconditions (a CART tree of depth
    ``cfg.reliability_depth`` on the operator-tree features ``F``, grown on the transitions it
    fires on, class: whether its whole predicted post-state held), each with its own
    ``reliability``; an operator the tree does not split keeps its name and gets its
    reliability as ``with_reliability`` gives it. The effects stay, so every prediction stays
    as it was; what changes is what a plan's cost knows (``symbolic.pddl.operator_cost``)."""
    ok, fired = _exact_where_fired(operators, ds)
    out = []
    for k, op in enumerate(operators):
        rows = np.flatnonzero(fired == k)
        leaves = tree_leaves(F[rows], ok[rows].astype(np.int64), cfg.reliability_depth,
                             cfg.reliability_min_support, cfg.min_gain, merge=False) if len(rows) else []
        if len(leaves) < 2:
            out.append(replace(op, reliability=float(ok[rows].mean()) if len(rows) else None))
            continue
        pre = set(op.preconditions)
        for i, (path, members) in enumerate(leaves):
            extra = [(specs[f] if v else ~specs[f]) for f, v in path]
            if op.to_table:  # learned with ?y bound to ?x (one_argument)
                extra = [merge_y_into_x(c) for c in extra]
            out.append(replace(op, name=f"{op.name}-ctx{i + 1}", preconditions=sort_literals(pre | set(extra)),
                               support=int(len(members)), reliability=float(ok[rows[members]].mean())))
    return out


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

