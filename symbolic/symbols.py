"""Predicates and literals over the learned symbols, each able to print its own PDDL.

Naming (stable; the generated domains document it in comments):

- ``b<i>``  unary   ``(b<i> ?a)``     object-symbol bit ``i`` of object ``?a`` is on.
- ``r<h>``  binary  ``(r<h> ?a ?b)``  relation head ``h`` holds from ``?a`` to ``?b``,
  i.e. ``rel[h, a, b]`` is on in the model's relation matrix of head ``h``.

Variables of the lifted operators: ``?x`` the grasped object, ``?y`` the object released on,
``?z`` / ``?w`` any other object (quantified in conditional effects and existential
preconditions). A literal's arguments are variable names (starting with ``?``) or object
names (in problems and goals).

Literals, existential literals and conditional forall effects round-trip through their
PDDL text (``Literal.from_pddl``) or a small dict (``to_json`` / ``from_json``).
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Iterable, Mapping, Sequence

import numpy as np

X, Y, Z, W = "?x", "?y", "?z", "?w"
BOUND_VARS = (X, Y)

_BIT_RE = re.compile(r"^b(\d+)$")
_REL_RE = re.compile(r"^r(\d+)$")


@dataclass(frozen=True, order=True)
class Predicate:
    """A learned predicate: one object-symbol bit (unary) or one relation head (binary)."""

    kind: str  # "bit" or "rel"
    index: int

    def __post_init__(self):
        if self.kind not in ("bit", "rel"):
            raise ValueError(f"predicate kind must be 'bit' or 'rel', got {self.kind!r}")
        if self.index < 0:
            raise ValueError(f"predicate index must be >= 0, got {self.index}")

    @property
    def name(self) -> str:
        return f"b{self.index}" if self.kind == "bit" else f"r{self.index}"

    @property
    def arity(self) -> int:
        return 1 if self.kind == "bit" else 2

    @property
    def doc(self) -> str:
        if self.kind == "bit":
            return f"object-symbol bit {self.index} is on (?a)"
        return f"relation head {self.index} holds (?a, ?b)"

    def pddl(self, typed: str | None = None) -> str:
        """Declaration, e.g. ``(r1 ?a ?b)`` or with ``typed='block'`` ``(r1 ?a - block ?b - block)``."""
        params = ["?a", "?b"][: self.arity]
        if typed:
            params = [f"{p} - {typed}" for p in params]
        return f"({self.name} {' '.join(params)})"

    def __call__(self, *args: str, positive: bool = True) -> "Literal":
        return Literal(self, tuple(args), positive)

    @staticmethod
    def from_name(name: str) -> "Predicate":
        m = _BIT_RE.match(name)
        if m:
            return Predicate("bit", int(m.group(1)))
        m = _REL_RE.match(name)
        if m:
            return Predicate("rel", int(m.group(1)))
        raise ValueError(f"not a learned predicate name: {name!r} (expected b<i> or r<h>)")


def bit(i: int) -> Predicate:
    return Predicate("bit", int(i))


def rel(h: int) -> Predicate:
    return Predicate("rel", int(h))


def make_predicates(n_bits: int, n_heads: int) -> list[Predicate]:
    """All predicates of a model with ``n_bits`` object bits and ``n_heads`` relation heads."""
    return [bit(i) for i in range(n_bits)] + [rel(h) for h in range(n_heads)]


def _index(binding: Mapping[str, np.ndarray], arg: str) -> np.ndarray:
    try:
        return binding[arg]
    except KeyError:
        raise KeyError(f"argument {arg} is not bound (bound: {sorted(binding)})") from None


@dataclass(frozen=True)
class Literal:
    """An atom ``(pred args...)``, positive or negated. As an effect: positive = add, negative = delete."""

    predicate: Predicate
    args: tuple[str, ...]
    positive: bool = True

    def __post_init__(self):
        if len(self.args) != self.predicate.arity:
            raise ValueError(
                f"{self.predicate.name} takes {self.predicate.arity} argument(s), got {self.args}"
            )

    @property
    def atom(self) -> "Literal":
        return self if self.positive else Literal(self.predicate, self.args, True)

    def __invert__(self) -> "Literal":
        return Literal(self.predicate, self.args, not self.positive)

    @property
    def variables(self) -> frozenset[str]:
        return frozenset(a for a in self.args if a.startswith("?"))

    def substitute(self, mapping: Mapping[str, str]) -> "Literal":
        return Literal(self.predicate, tuple(mapping.get(a, a) for a in self.args), self.positive)

    def pddl(self, typed: str | None = None) -> str:
        atom = f"({self.predicate.name} {' '.join(self.args)})"
        return atom if self.positive else f"(not {atom})"

    __str__ = pddl

    def sort_key(self) -> tuple:
        return (self.predicate.kind, self.predicate.index, self.args, not self.positive)

    def evaluate(self, bits: np.ndarray, rel: np.ndarray, rows: np.ndarray,
                 binding: Mapping[str, np.ndarray], mask: np.ndarray | None = None) -> np.ndarray:
        """Truth value per row. ``bits`` (S,N,B), ``rel`` (S,H,N,N); ``rows`` (R,) sample indices;
        ``binding`` maps each argument to an (R,) array of object indices."""
        p = self.predicate
        if p.kind == "bit":
            v = bits[rows, _index(binding, self.args[0]), p.index]
        else:
            v = rel[rows, p.index, _index(binding, self.args[0]), _index(binding, self.args[1])]
        return v if self.positive else ~v

    def to_json(self) -> str:
        return self.pddl()

    @staticmethod
    def from_pddl(text: str) -> "Literal":
        t = text.strip()
        positive = True
        m = re.fullmatch(r"\(\s*not\s+(\(.*\))\s*\)", t)
        if m:
            positive, t = False, m.group(1).strip()
        m = re.fullmatch(r"\(\s*([A-Za-z][\w-]*)((?:\s+[?\w-]+)*)\s*\)", t)
        if not m:
            raise ValueError(f"not a literal: {text!r}")
        return Literal(Predicate.from_name(m.group(1)), tuple(m.group(2).split()), positive)

    from_json = from_pddl


def _typed(var: str, typed: str | None) -> str:
    return f"{var} - {typed}" if typed else var


def _distinct_pddl(var: str, others: Iterable[str]) -> list[str]:
    return [f"(not (= {var} {o}))" for o in others]


@dataclass(frozen=True)
class ExistsLiteral:
    """``(exists (?z) (and (not (= ?z ?x)) (not (= ?z ?y)) body...))``, or its negation.

    ``?z`` ranges over the real objects other than ``distinct_from`` (the bound ``?x``, ``?y``).
    """

    var: str
    body: tuple[Literal, ...]
    positive: bool = True
    distinct_from: tuple[str, ...] = BOUND_VARS

    def __invert__(self) -> "ExistsLiteral":
        return ExistsLiteral(self.var, self.body, not self.positive, self.distinct_from)

    @property
    def atom(self) -> "ExistsLiteral":
        return self if self.positive else ~self

    @property
    def variables(self) -> frozenset[str]:
        return frozenset().union(*(lit.variables for lit in self.body)) - {self.var}

    def pddl(self, typed: str | None = None) -> str:
        parts = _distinct_pddl(self.var, self.distinct_from) + [lit.pddl() for lit in self.body]
        text = f"(exists ({_typed(self.var, typed)}) (and {' '.join(parts)}))"
        return text if self.positive else f"(not {text})"

    __str__ = pddl

    def sort_key(self) -> tuple:
        return ("~exists", tuple(l.sort_key() for l in self.body), not self.positive)

    def evaluate(self, bits: np.ndarray, rel: np.ndarray, rows: np.ndarray,
                 binding: Mapping[str, np.ndarray], mask: np.ndarray | None = None) -> np.ndarray:
        n_obj = bits.shape[1]
        found = np.zeros(len(rows), dtype=bool)
        for n in range(n_obj):
            z = np.full(len(rows), n, dtype=np.int64)
            ok = mask[rows, n].copy() if mask is not None else np.ones(len(rows), dtype=bool)
            for d in self.distinct_from:
                ok &= _index(binding, d) != n
            b = dict(binding)
            b[self.var] = z
            for lit in self.body:
                if not ok.any():
                    break
                ok &= lit.evaluate(bits, rel, rows, b, mask)
            found |= ok
        return found if self.positive else ~found

    def narrowed(self, alongside: Iterable) -> "ExistsLiteral":
        """The same condition, given the plain literals `alongside` it in a conjunction (an
        operator's preconditions), with `distinct_from` left without each object those
        literals already rule out as a witness (a body literal of ?z, with ?z that object,
        is negated among them): the planner's translator grounds this condition once per
        binding of its free variables, so ``(not (exists ?z (z != x, z != y, r0(z, x))))``
        beside ``(not (r0 ?y ?x))`` costs N^3 ground axioms, its narrowed form N^2."""
        plain = {c for c in alongside if isinstance(c, Literal)}
        keep = tuple(d for d in self.distinct_from
                     if not any(~lit.substitute({self.var: d}) in plain for lit in self.body))
        return self if keep == self.distinct_from else ExistsLiteral(self.var, self.body, self.positive, keep)

    def to_json(self) -> dict:
        return {"exists": self.var, "distinct_from": list(self.distinct_from),
                "body": [lit.pddl() for lit in self.body], "positive": self.positive}

    @staticmethod
    def from_json(d: Mapping) -> "ExistsLiteral":
        return ExistsLiteral(d["exists"], tuple(Literal.from_pddl(s) for s in d["body"]),
                             bool(d.get("positive", True)), tuple(d.get("distinct_from", BOUND_VARS)))


Condition = "Literal | ExistsLiteral"


def condition_from_json(d) -> "Literal | ExistsLiteral":
    return ExistsLiteral.from_json(d) if isinstance(d, Mapping) else Literal.from_pddl(d)


def evaluate_all(conditions: Sequence, bits, rel, rows, binding, mask=None) -> np.ndarray:
    """Conjunction of ``conditions`` per row (True for an empty conjunction)."""
    ok = np.ones(len(rows), dtype=bool)
    for c in conditions:
        if not ok.any():
            break
        ok &= c.evaluate(bits, rel, rows, binding, mask)
    return ok


@dataclass(frozen=True)
class ForallEffect:
    """Lifted conditional effect on objects other than ``?x`` and ``?y``::

        (forall (?z [?w]) (when (and <?z,?w distinct from ?x,?y and each other> condition...)
                                (and effects...)))

    ``effects``: positive literal = add, negative literal = delete. ``support`` is the number of
    training objects (or object pairs) in the tree leaf it came from, ``probability`` the share
    of them that showed exactly these changes.
    """

    vars: tuple[str, ...]
    condition: tuple[Literal, ...]
    effects: tuple[Literal, ...]
    support: int = 0
    probability: float = 1.0
    bound: tuple[str, ...] = BOUND_VARS  # the operator's parameters (just ?x for a put-down)

    def distinctness(self) -> list[str]:
        parts: list[str] = []
        for i, v in enumerate(self.vars):
            parts += _distinct_pddl(v, self.bound + self.vars[:i])
        return parts

    def pddl(self, typed: str | None = None) -> str:
        cond = self.distinctness() + [c.pddl() for c in self.condition]
        effs = [e.pddl() for e in self.effects]
        eff = effs[0] if len(effs) == 1 else f"(and {' '.join(effs)})"
        vars_ = " ".join(_typed(v, typed) for v in self.vars)
        return f"(forall ({vars_}) (when (and {' '.join(cond)}) {eff}))"

    __str__ = pddl

    def to_json(self) -> dict:
        out = {"forall": list(self.vars), "when": [c.pddl() for c in self.condition],
               "effects": [e.pddl() for e in self.effects], "support": int(self.support),
               "probability": float(self.probability)}
        if self.bound != BOUND_VARS:
            out["bound"] = list(self.bound)
        return out

    @staticmethod
    def from_json(d: Mapping) -> "ForallEffect":
        return ForallEffect(tuple(d["forall"]), tuple(Literal.from_pddl(s) for s in d["when"]),
                            tuple(Literal.from_pddl(s) for s in d["effects"]),
                            int(d.get("support", 0)), float(d.get("probability", 1.0)),
                            tuple(d.get("bound", BOUND_VARS)))


def sort_literals(lits: Iterable) -> tuple:
    return tuple(sorted(lits, key=lambda l: l.sort_key()))


def merge_y_into_x(c):
    """A condition or effect of a one-argument operator (the table placement, learned with
    ?y bound to ?x itself): ?y becomes ?x and duplicate distinctness goes."""
    to_x = {Y: X}
    if isinstance(c, Literal):
        return c.substitute(to_x)
    if isinstance(c, ExistsLiteral):
        body = tuple(dict.fromkeys(b.substitute(to_x) for b in c.body))
        distinct = tuple(dict.fromkeys(X if d == Y else d for d in c.distinct_from))
        return ExistsLiteral(c.var, body, c.positive, distinct)
    if isinstance(c, ForallEffect):
        return ForallEffect(c.vars, sort_literals(set(merge_y_into_x(l) for l in c.condition)),
                            sort_literals(set(merge_y_into_x(l) for l in c.effects)),
                            c.support, c.probability, (X,))
    raise TypeError(f"not a condition or effect: {c!r}")
