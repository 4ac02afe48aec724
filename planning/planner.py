"""Off-the-shelf planners through unified-planning, and the symbolic successor function.

`plan()` runs Fast Downward (`symbolic.pddl.SEARCH`, through up-fast-downward) or pyperplan (with the
problem compiled down to what it supports) by way of `symbolic.pddl.solve`.
`predicted_trajectory()` (and `predicted_atoms()`) apply plan steps with unified-planning's SequentialSimulator: the
state the domain predicts, compared with what the robot then observes.
"""

from __future__ import annotations

import itertools

import unified_planning.shortcuts as up

from symbolic.pddl import PlanResult, solve

PLANNERS = ("fast-downward", "pyperplan")
up.get_environment().credits_stream = None  # the engines' banners would clutter the CLI


INSTALL_HINT = {"fast-downward": "pip install up-fast-downward", "pyperplan": "pip install up-pyperplan"}


def check_installed(planner: str) -> None:
    """Raise RuntimeError with the fix to apply when `planner`'s engine is not installed."""
    if planner not in PLANNERS:
        raise ValueError(f"unknown planner {planner!r}; expected one of {PLANNERS}")
    if planner not in up.get_environment().factory.engines:
        other = next(p for p in PLANNERS if p != planner)
        raise RuntimeError(f"planner {planner!r} is not installed: run `{INSTALL_HINT[planner]}` "
                           f"(or make venv), or use --planner {other}")


def plan(problem: up.Problem, planner: str = "fast-downward", timeout: float = 30.0) -> PlanResult:
    """Solve `problem`; the result's status is solved, unsolvable, timeout or error."""
    if planner not in PLANNERS:
        raise ValueError(f"unknown planner {planner!r}; expected one of {PLANNERS}")
    return solve(problem, planner, timeout)


def pretty(result: PlanResult) -> list[str]:
    return [f"{name}({', '.join(args)})" for name, args in result.actions]


def atom_string(fluent_exp) -> str:
    args = ", ".join(str(a) for a in fluent_exp.args)
    return f"{fluent_exp.fluent().name}({args})"


def true_atoms(state, problem: up.Problem) -> set[str]:
    """Every ground boolean fluent true in a simulator state, as 'name(a, b)' strings."""
    atoms = set()
    for fluent in problem.fluents:
        domains = [list(problem.objects(p.type)) for p in fluent.signature]
        for combo in itertools.product(*domains):
            fluent_exp = fluent(*combo)
            if state.get_value(fluent_exp).bool_constant_value():
                atoms.add(atom_string(fluent_exp))
    return atoms


def _apply_steps(sim, problem: up.Problem, steps):
    """The state after `steps` ((name, args)) from the initial state, or (None, the first
    step that does not apply)."""
    state = sim.get_initial_state()
    for name, args in steps:
        act, params = problem.action(name), [problem.object(a) for a in args]
        state = sim.apply(state, act, params) if sim.is_applicable(state, act, params) else None
        if state is None:
            return None, (name, args)
    return state, None


def plan_reaches_goal(problem: up.Problem, steps) -> bool:
    """Whether `steps` ((name, args)) apply one after another from the problem's initial
    state and end in a state where its goals hold."""
    with up.SequentialSimulator(problem) as sim:
        state, _ = _apply_steps(sim, problem, steps)
        return state is not None and bool(sim.is_goal(state))


def predicted_trajectory(problem: up.Problem, steps) -> list[set[str]]:
    """The atoms the domain predicts after each of `steps` ((name, args)) applied one after
    another from the initial state (one simulator pass: the same as `predicted_atoms` of every
    prefix, without simulating each prefix again)."""
    out = []
    with up.SequentialSimulator(problem) as sim:
        state = sim.get_initial_state()
        for name, args in steps:
            act, params = problem.action(name), [problem.object(a) for a in args]
            if not sim.is_applicable(state, act, params):
                raise ValueError(f"plan step {name}{tuple(args)} is not applicable in the domain")
            state = sim.apply(state, act, params)
            out.append(true_atoms(state, problem))
    return out


def predicted_atoms(problem: up.Problem, plan_prefix) -> set[str]:
    """Atoms the domain predicts after applying `plan_prefix` ((name, args) steps) to the
    problem's initial state."""
    with up.SequentialSimulator(problem) as sim:
        state, failed = _apply_steps(sim, problem, plan_prefix)
        if state is None:
            name, args = failed
            raise ValueError(f"plan step {name}{tuple(args)} is not applicable in the domain")
        return true_atoms(state, problem)


def local_context(problem: up.Problem, atoms: set[str], args) -> tuple[tuple[str, bool], ...]:
    """Every ground atom of `problem`'s fluents that names one of `args`, with its truth in
    `atoms` ('name(a, b)' strings): what an action on those objects sees of the state."""
    args = set(args)
    out = []
    for fluent in problem.fluents:
        domains = [list(problem.objects(p.type)) for p in fluent.signature]
        for combo in itertools.product(*domains):
            names = [o.name for o in combo]
            if args & set(names):
                text = f"{fluent.name}({', '.join(names)})"
                out.append((text, text in atoms))
    return tuple(sorted(out))


def forbid(problem: up.Problem, steps) -> up.Problem:
    """A copy of `problem` in which the ground actions `steps` cannot be applied: each step
    is (name, args), banned everywhere, or (name, args, context) with `context` pairs
    (atom 'name(a, b)', truth) from `local_context`, banned only in states where every one of
    those atoms has that truth (an extra precondition on the lifted action: not all its
    parameters equal those arguments and the context holds). Steps of actions the problem
    does not have are ignored; `problem` itself is left as it is."""
    names = {a.name for a in problem.actions}
    steps = [step for step in steps if step[0] in names]
    if not steps:
        return problem
    out = problem.clone()
    fluents = {f.name: f for f in out.fluents}
    for step in steps:
        name, args = step[0], step[1]
        context = step[2] if len(step) > 2 else ()
        act = out.action(name)
        same = [up.Equals(p, out.object(a)) for p, a in zip(act.parameters, args)]
        for text, value in context:
            fname, rest = text.split("(", 1)
            objs = [out.object(o.strip()) for o in rest.rstrip(")").split(",") if o.strip()]
            atom = fluents[fname](*objs)
            same.append(atom if value else up.Not(atom))
        act.add_precondition(up.Not(up.And(*same)))
    return out
