"""Lifted operators as data: ``LearnConfig``, ``Outcome``, ``Operator``, ``OperatorSet``, the
action kinds (g, r) they stand for, their names, and the operators.json format.

Learning them: ``symbolic.learn`` (the module docstring there says how); the CART trees:
``symbolic.cart``; the features the trees split on: ``symbolic.features``; the symbolic
successor function: ``symbolic.successor``. ``learn_operators``, ``predict``,
``apply_operators``, ``exact_match`` and the feature literals (``bound_literals`` ...) can
also be imported from here.
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Mapping

import numpy as np

from common.cli import write_text as write_text_atomic  # noqa: F401 - also imported from here by symbolic.*

from .symbols import (BOUND_VARS, X, ForallEffect, Literal, condition_from_json, make_predicates,
                      merge_y_into_x, sort_literals)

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
LIFTED_POST_CLASSES = ("none", "table", "objects", "all")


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
    # the operator tree's class also says whether any other object's atoms changed: a pick of
    # a block that something stands on (which moves or drops that block) then gets its own
    # leaves, and the undisturbing ones a precondition that reads "clear"
    others_in_class: bool = False
    # split each operator by where its whole predicted post-state holds (a tree of this depth
    # on the same features, on the transitions it fires on; 0: no split): copies with the same
    # effects, extra preconditions and their own reliability, so that action costs can tell
    # e.g. picking a clear block from picking one that something stands on
    reliability_depth: int = 0
    reliability_min_support: int = 50   # min transitions per reliability leaf
    merge_kinds: bool = True            # merge (g, r) kinds whose models predict each other
    merge_tolerance: float = 0.01       # allowed exact-match loss when merging kinds
    min_probability: float = 0.0        # leaves whose majority class is rarer yield no operator
    lifted_effects: bool = True         # learn the object and pair trees
    lifted_min_leaf: int | None = 1     # min rows per leaf of those trees (None: min_support)
    # which of the object trees (of the table placements: "table"; of all: "objects") and pair
    # trees ("all": every object and pair tree; "none") classify post-state
    # values, not changes: a row joins the most frequent class whose effects, applied to its
    # pre-state, give its post-state (an atom that already holds the value the class sets counts
    # as set), so that a rule need not condition on the atom it writes
    # (symbolic.learn._post_state_classes)
    lifted_post_classes: str = "none"
    seed: int = 0

    def __post_init__(self):
        if self.lifted_post_classes not in LIFTED_POST_CLASSES:
            raise ValueError(f"lifted_post_classes must be one of {', '.join(LIFTED_POST_CLASSES)}, "
                             f"got {self.lifted_post_classes!r}")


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
    exactly ``effects`` (+ ``lifted_effects``); ``outcomes``: every class seen in the leaf;
    ``reliability``: share of the training transitions it fires on whose whole post-state
    (every object, lifted effects included) it predicts exactly (None: not measured).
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
    reliability: float | None = None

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
                "group": int(self.group), "leaf": int(self.leaf),
                **({} if self.reliability is None else {"reliability": float(self.reliability)})}

    @staticmethod
    def from_json(d: Mapping) -> "Operator":
        return Operator(
            name=d["name"], offsets=tuple((int(g), int(r)) for g, r in d["offsets"]),
            preconditions=tuple(condition_from_json(c) for c in d["preconditions"]),
            effects=tuple(Literal.from_pddl(s) for s in d["effects"]),
            lifted_effects=tuple(ForallEffect.from_json(e) for e in d.get("lifted_effects", [])),
            support=int(d.get("support", 0)), probability=float(d.get("probability", 1.0)),
            outcomes=tuple(Outcome.from_json(o) for o in d.get("outcomes", [])),
            group=int(d.get("group", 0)), leaf=int(d.get("leaf", 0)),
            reliability=None if d.get("reliability") is None else float(d["reliability"]))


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
                "config": jsonable(dict(self.config)), "stats": jsonable(dict(self.stats)),
                "operators": [op.to_json() for op in self.operators]}

    @staticmethod
    def from_json(d: Mapping, source: str = "operators") -> "OperatorSet":
        if not isinstance(d, Mapping):
            raise ValueError(f"{source}: not an operator file (a JSON object is expected, got {type(d).__name__})")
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


def jsonable(o):
    if isinstance(o, dict):
        return {str(k): jsonable(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [jsonable(v) for v in o]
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


# names defined in the modules that build on these structs, importable from here as well;
# resolved on first use, so that those modules can import this one without a cycle
_ELSEWHERE = {"learn_operators": "learn", "predict": "successor", "apply_operators": "successor",
              "exact_match": "successor", "bound_feature_specs": "features", "bound_literals": "features",
              "exists_features": "features", "object_literals": "features", "pair_literals": "features"}


def __getattr__(name: str):
    if name in _ELSEWHERE:
        import importlib

        return getattr(importlib.import_module(f"{__package__}.{_ELSEWHERE[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
