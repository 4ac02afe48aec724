"""Learned operators as PDDL, through unified-planning: domains and problems, built, read and
written (the planners that solve them are in ``planning.planner``).

- ``domain_problem(ops)``: the domain as a unified-planning ``Problem`` (no objects): one user
  type ``block``, a boolean fluent per predicate (``b<i>(?a)``, ``r<h>(?a, ?b)``), one
  ``InstantaneousAction(?x, ?y)`` per operator with ``?x != ?y``, the operator's preconditions
  (negated literals and ``exists`` allowed), its effects, and its lifted effects as
  ``forall``-quantified conditional effects (``add_effect(..., condition=..., forall=[z])``).
- ``write_domain(ops, path)`` writes it with ``unified_planning.io.PDDLWriter`` and inserts
  ``;`` comments (the writer has no comment API): what each predicate means, and each
  action's offsets, support and probability. ``read_domain(path)`` is the mirror
  (``PDDLReader``); ``write_domain`` of the same operators always gives the same text.
- ``write_prob_domain(ops, path)``: PPDDL variant with ``(probabilistic p (and ...) ...)``
  effects over every outcome seen in the operator's leaf (text; unified-planning has no PPDDL).
- ``make_problem(domain, objects, init_bits, init_rel, goal_literals)``: a problem over the
  learned predicates; ``write_problem`` / ``read_problem`` write and read its PDDL.
"""
from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Iterable, Sequence

import numpy as np

from .operators import Operator, OperatorSet, write_text_atomic
from .symbols import W, X, Y, Z, ExistsLiteral, Literal, make_predicates

TYPE = "block"
DOMAIN_NAME = "learned"


def _up():
    import unified_planning.shortcuts as ups
    return ups


def _offsets_text(op: Operator) -> str:
    return " ".join(f"(g={g},r={r})" for g, r in op.offsets)


# ------------------------------------------------------------------------------------------
# Domain as unified-planning objects
# ------------------------------------------------------------------------------------------
def operator_cost(op: Operator) -> int:
    """Action cost from how reliably the operator predicts what happens:
    1 + round(-10 ln p) (p = 1: 1, p = 0.9: 2, p = 0.5: 8): a plan's cost is then about ten
    times its negative log-probability of going as predicted, plus its length. p is the
    operator's ``reliability`` (its whole predicted post-state, every object) where the domain
    measured it, else its leaf's ``probability`` (the atoms over ?x, ?y only)."""
    p = op.probability if op.reliability is None else op.reliability
    return 1 + int(round(-10.0 * math.log(max(float(p), 1e-3))))


def domain_problem(ops: OperatorSet, name: str = DOMAIN_NAME, costs: bool = False):
    """The learned domain as a unified-planning Problem without objects, init or goals;
    with `costs`, every action costs `operator_cost` and plans minimise the total."""
    ups = _up()
    env = ups.get_environment()
    env.credits_stream = None
    block = ups.UserType(TYPE)
    problem = ups.Problem(name)
    fluents = {}
    for p in make_predicates(ops.n_bits, ops.n_heads):
        params = {"a": block} if p.arity == 1 else {"a": block, "b": block}
        f = ups.Fluent(p.name, ups.BoolType(), **params)
        problem.add_fluent(f, default_initial_value=False)
        fluents[p.name] = f
    z, w = ups.Variable("z", block), ups.Variable("w", block)
    for op in ops.operators:
        if op.to_table:  # put-down(?x): one parameter
            act = ups.InstantaneousAction(op.name, x=block)
            (x,) = act.parameters
            y = x
        else:
            act = ups.InstantaneousAction(op.name, x=block, y=block)
            x, y = act.parameters
        terms = {X: x, Y: y, Z: z, W: w}
        lit = lambda l, t=terms: _literal(ups, fluents, l, t)
        if not op.to_table:
            act.add_precondition(ups.Not(ups.Equals(x, y)))
        for c in op.preconditions:
            if isinstance(c, ExistsLiteral):
                c = c.narrowed(op.preconditions)
                v = terms[c.var]
                body = [ups.Not(ups.Equals(v, terms[d])) for d in c.distinct_from]
                body += [lit(b) for b in c.body]
                e = ups.Exists(ups.And(*body), v)
                act.add_precondition(e if c.positive else ups.Not(e))
            else:
                act.add_precondition(lit(c))
        for e in op.effects:
            act.add_effect(lit(e.atom), e.positive)
        for le in op.lifted_effects:
            vs = [terms[v] for v in le.vars]
            cond = []
            for i, v in enumerate(le.vars):
                cond += [ups.Not(ups.Equals(terms[v], terms[o])) for o in le.bound + le.vars[:i]]
            cond += [lit(c) for c in le.condition]
            for e in le.effects:
                act.add_effect(lit(e.atom), e.positive, condition=ups.And(*cond), forall=vs)
        problem.add_action(act)
    if costs:
        problem.add_quality_metric(ups.MinimizeActionCosts(
            {act: ups.Int(operator_cost(op)) for act, op in zip(problem.actions, ops.operators)}))
    return problem


def _literal(ups, fluents, lit: Literal, terms):
    args = [terms[a] if a.startswith("?") else a for a in lit.args]
    atom = fluents[lit.predicate.name](*args)
    return atom if lit.positive else ups.Not(atom)


# ------------------------------------------------------------------------------------------
# Writing and reading
# ------------------------------------------------------------------------------------------
def _header(ops: OperatorSet, what: str) -> list[str]:
    lines = [f"; {what} learned by symbolic.operators from binarised Relational DeepSym symbols.",
             f"; {ops.n_bits} object-symbol bits, {ops.n_heads} relation heads, {len(ops)} operators.",
             "; Predicates: (b<i> ?a) = object-symbol bit i of ?a is on;",
             ";             (r<h> ?a ?b) = relation head h holds from ?a to ?b.",
             "; Actions: pick ?x at grasp offset g, release on ?y at release offset r; the name",
             ";   carries the offsets to execute (gm1 = -1); other offsets it stands for are listed.",
             ";   support = training transitions in the tree leaf, p = share with exactly these effects."]
    return lines


def _action_comment(op: Operator) -> list[str]:
    g, r = op.offset
    lines = [f" ; {op.name}: execute with g={g} r={r}; stands for offsets {_offsets_text(op)}",
             f" ;   support={op.support} p={op.probability:.4f} lifted effects={len(op.lifted_effects)}"]
    if len(op.outcomes) > 1:
        other = ", ".join(f"{o.probability:.3f}:{{{' '.join(e.pddl() for e in o.effects) or '-'}}}"
                          for o in op.outcomes[1:4])
        lines.append(f" ;   other outcomes: {other}" + (" ..." if len(op.outcomes) > 4 else ""))
    return lines


def _annotate(text: str, ops: OperatorSet, what: str) -> str:
    docs = {p.name: p.doc for p in make_predicates(ops.n_bits, ops.n_heads)}
    comments = {op.name: _action_comment(op) for op in ops.operators}
    out = _header(ops, what)
    in_predicates = False
    for line in text.splitlines():
        s = line.strip()
        if s.startswith("(:predicates"):
            in_predicates = True
        elif in_predicates:
            m = re.match(r"\((\S+)\s", s)
            if m and m.group(1) in docs:
                line = f"{line}  ; {docs[m.group(1)]}"
            elif s == ")":
                in_predicates = False
        m = re.match(r"\s*\(:action\s+(\S+)", line)
        if m and m.group(1) in comments:
            out += comments[m.group(1)]
        out.append(line)
    return "\n".join(out) + "\n"


def domain_text(ops: OperatorSet, name: str = DOMAIN_NAME) -> str:
    from unified_planning.io import PDDLWriter
    text = PDDLWriter(domain_problem(ops, name)).get_domain()
    return _annotate(text, ops, "Domain")


def write_domain(ops: OperatorSet, path, name: str = DOMAIN_NAME) -> Path:
    """Write domain.pddl (deterministic: each operator's majority outcome)."""
    return write_text_atomic(path, domain_text(ops, name))


def read_domain(path):
    """Read a domain file back into a unified-planning Problem (no objects)."""
    from unified_planning.io import PDDLReader
    _up().get_environment().credits_stream = None
    return PDDLReader().parse_problem(str(path))


def read_problem(domain_path, problem_path):
    from unified_planning.io import PDDLReader
    _up().get_environment().credits_stream = None
    return PDDLReader().parse_problem(str(domain_path), str(problem_path))


def write_problem(problem, path, domain_name: str = f"{DOMAIN_NAME}-domain") -> Path:
    """Write the problem file of a unified-planning Problem; its ``(:domain ...)`` names
    ``domain_name``, the name ``write_domain`` gives the domain by default."""
    from unified_planning.io import PDDLWriter
    text = PDDLWriter(problem).get_problem()
    text = re.sub(r"\(:domain [^)]*\)", f"(:domain {domain_name})", text, count=1)
    return write_text_atomic(path, text)


def prob_domain_text(ops: OperatorSet, name: str = DOMAIN_NAME) -> str:
    """PPDDL: every outcome of an operator's leaf with its empirical probability; the mass of
    the "nothing changes" outcome (and of rounding) is left implicit, as PPDDL allows."""
    preds = make_predicates(ops.n_bits, ops.n_heads)
    lines = _header(ops, "Probabilistic domain (PPDDL)")
    lines += [f"(define (domain {name}-prob)",
              " (:requirements :typing :negative-preconditions :equality :conditional-effects"
              " :existential-preconditions :universal-preconditions :probabilistic-effects)",
              f" (:types {TYPE})", " (:predicates"]
    lines += [f"  {p.pddl(TYPE)}  ; {p.doc}" for p in preds]
    lines.append(" )")
    for op in ops.operators:
        lines += _action_comment(op)
        pre = ([] if op.to_table else ["(not (= ?x ?y))"]) + [c.pddl(TYPE) for c in op.preconditions]
        params = " ".join(f"{v} - {TYPE}" for v in op.parameters)
        lines += [f" (:action {op.name}", f"  :parameters ({params})",
                  f"  :precondition (and {' '.join(pre)})"]
        lifted = [le.pddl(TYPE) for le in op.lifted_effects]
        branches = []
        for o in op.outcomes:
            effs = [e.pddl() for e in o.effects] + (lifted if o.lifted else [])
            if effs:
                p = np.floor(o.probability * 1e6) / 1e6
                branches.append(f"   {p:.6f} (and {' '.join(effs)})")
        lines.append("  :effect (probabilistic")
        lines += branches
        lines.append("  ))")
    lines.append(")")
    return "\n".join(lines) + "\n"


def write_prob_domain(ops: OperatorSet, path, name: str = DOMAIN_NAME) -> Path:
    return write_text_atomic(path, prob_domain_text(ops, name))


# ------------------------------------------------------------------------------------------
# Problems
# ------------------------------------------------------------------------------------------
def make_problem(domain, objects: Sequence[str], init_bits, init_rel, goal_literals: Iterable):
    """A planning problem over the learned predicates.

    ``domain``: an OperatorSet, or a unified-planning Problem from ``domain_problem`` /
    ``read_domain``. ``objects``: N object names. ``init_bits`` (N, B), ``init_rel`` (H, N, N)
    bool: the initial symbols (closed world). ``goal_literals``: Literals (or their PDDL text,
    e.g. ``"(r0 o1 o2)"``, ``"(not (b0 o3))"``) over the object names.
    """
    ups = _up()
    if isinstance(domain, OperatorSet):
        problem = domain_problem(domain)
    else:
        problem = domain.clone()
    objects = list(objects)
    if len(set(objects)) != len(objects):
        raise ValueError("make_problem: object names must be unique")
    bad = [o for o in objects if not re.fullmatch(r"[A-Za-z][\w-]*", o)]
    if bad:
        raise ValueError(f"make_problem: object names must be PDDL names, got {bad}")
    block = problem.user_type(TYPE)
    objs = {o: ups.Object(o, block) for o in objects}
    problem.add_objects(objs.values())
    bits = np.asarray(init_bits, dtype=bool)
    rel = np.asarray(init_rel, dtype=bool)
    N = len(objects)
    n_bits = sum(1 for f in problem.fluents if f.arity == 1)
    n_heads = sum(1 for f in problem.fluents if f.arity == 2)
    if bits.shape != (N, n_bits):
        raise ValueError(f"make_problem: init_bits must be ({N}, {n_bits}), got {bits.shape}")
    if rel.shape != (n_heads, N, N):
        raise ValueError(f"make_problem: init_rel must be ({n_heads}, {N}, {N}), got {rel.shape}")
    for i, b in np.argwhere(bits):
        problem.set_initial_value(problem.fluent(f"b{b}")(objs[objects[i]]), True)
    for h, i, j in np.argwhere(rel):
        problem.set_initial_value(problem.fluent(f"r{h}")(objs[objects[i]], objs[objects[j]]), True)
    for g in goal_literals:
        lit = Literal.from_pddl(g) if isinstance(g, str) else g
        missing = [a for a in lit.args if a not in objs]
        if missing:
            raise ValueError(f"make_problem: goal {lit.pddl()} names unknown objects {missing}")
        atom = problem.fluent(lit.predicate.name)(*(objs[a] for a in lit.args))
        problem.add_goal(atom if lit.positive else ups.Not(atom))
    return problem
