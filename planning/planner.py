"""Off-the-shelf planners through unified-planning, and the symbolic successor function.

`solve()` runs Fast Downward (search `SEARCH`, or `COST_SEARCH` with action costs, translator
`TRANSLATE_OPTIONS`, through up-fast-downward) or pyperplan (with the problem compiled down to
what it supports) in a private working folder; `plan()` is the same for the known `PLANNERS`;
`search_stages()`: with action costs, `COST_SEARCH` for a share of the time, then `GREEDIER_COST_SEARCH`.
`plan_to_actions()` turns a plan into robot actions.
`predicted_trajectory()` (and `predicted_atoms()`) apply plan steps with unified-planning's SequentialSimulator: the
state the domain predicts, compared with what the robot then observes.
"""

from __future__ import annotations

import contextlib
import itertools
import math
import os
import tempfile
import time
import warnings
from dataclasses import dataclass, field
from typing import Sequence

import unified_planning.shortcuts as up

from symbolic.operators import OperatorSet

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


@dataclass
class PlanResult:
    status: str  # "solved" | "unsolvable" | "timeout" | "error"
    actions: list[tuple[str, tuple[str, ...]]] = field(default_factory=list)
    planner: str = ""
    time_s: float = 0.0
    message: str = ""

    @property
    def solved(self) -> bool:
        return self.status == "solved"

    def __str__(self):
        return "\n".join(f"({a} {' '.join(args)})" for a, args in self.actions)


def _compile_for(engine, problem):
    """Compile ``problem`` down to what ``engine`` supports: ground it, then remove
    quantifiers, conditional effects, disjunctions and negative conditions as needed."""
    from unified_planning.engines import CompilationKind
    steps = [(CompilationKind.GROUNDING, lambda k: True),
             (CompilationKind.QUANTIFIERS_REMOVING,
              lambda k: k.has_existential_conditions() or k.has_universal_conditions()
              or k.has_forall_effects()),
             (CompilationKind.CONDITIONAL_EFFECTS_REMOVING, lambda k: k.has_conditional_effects()),
             (CompilationKind.DISJUNCTIVE_CONDITIONS_REMOVING, lambda k: k.has_disjunctive_conditions()),
             (CompilationKind.NEGATIVE_CONDITIONS_REMOVING, lambda k: k.has_negative_conditions())]
    results = []
    kind = problem.kind
    for ck, needed in steps:
        if engine.supports(kind):
            break
        if not needed(kind):
            continue
        # unified-planning's own grounder: up-fast-downward's may list a ground action twice
        how = {"name": "up_grounder"} if ck == CompilationKind.GROUNDING else \
            {"problem_kind": problem.kind, "compilation_kind": ck}
        with up.Compiler(**how) as c:
            res = c.compile(problem, ck)
        results.append(res)
        problem = res.problem
        kind = problem.kind
    return problem, results


class _KindOnce(up.Problem):
    """A problem whose kind was computed once (`_kind_once`)."""

    @property
    def kind(self):
        return self._known_kind


@contextlib.contextmanager
def _kind_once(problem):
    """While one engine call runs, `problem.kind` returns the kind computed on entry.
    unified-planning recomputes the kind on every access (engine check, planner, PDDL writer:
    six times per Fast Downward call, each a walk over every expression; about a tenth of a
    10-object planning call); the problem does not change during the call. Afterwards the
    problem is a plain `Problem` again."""
    if type(problem) is not up.Problem:  # another problem class: leave it alone
        yield problem
        return
    problem._known_kind = problem.kind
    problem.__class__ = _KindOnce
    try:
        yield problem
    finally:
        problem.__class__ = up.Problem
        del problem._known_kind


@contextlib.contextmanager
def _private_cwd():
    """Run a planner in a fresh temporary working directory: Fast Downward's driver writes
    its intermediate ./output.sas into the current directory and deletes it, so two
    planner runs started from one folder (two benchmarks side by side) read each other's
    tasks and return plans for the wrong problem."""
    here = os.getcwd()
    with tempfile.TemporaryDirectory(prefix="reldeepsym-plan-") as tmp:
        os.chdir(tmp)
        try:
            yield tmp
        finally:
            os.chdir(here)


# Fast Downward's configuration (the engine splits these strings at spaces: none inside).
# Search: lazy greedy best-first on FF with preferred operators, i.e. lama-first without its
# landmark heuristic, whose reasonable orderings took seconds on the learned domains'
# conditional effects at 12+ objects while the search itself took milliseconds. With action
# costs: lazy A* (w = 1) on the cost-sensitive FF (lama-first treats every cost as 1). The
# search is a small share of the planning time (the translator takes most), and w = 1 gave
# plans 0.68-1.0 times as long as w = 3's at 7-9 objects (medians, benchmarks.planner_search),
# in the same time: every step saved is one fewer chance for the physics to go otherwise.
SEARCH = "let(hff,ff(),lazy_greedy([hff],preferred=[hff]))"
COST_SEARCH = "let(hff,ff(),lazy_wastar([hff],preferred=[hff],w=1))"
# w = 1 can spend its whole limit where a greedier weight finds a plan in seconds (reversing a
# tower of 10 with the learned domain's centred operators: no plan in 30 s at w = 1, 30 steps
# in 4.5 s at w = 3): `search_stages` gives w = 1 COST_SEARCH_SHARE of the limit, then w = 3 the
# rest (planning.execute.plan_preferred: w = 1 over every action set first, as its plans are shorter).
GREEDIER_COST_SEARCH = "let(hff,ff(),lazy_wastar([hff],preferred=[hff],w=3))"
COST_SEARCH_SHARE = 0.5
# Translator: existential preconditions become axioms, not extra action parameters (which
# multiplied every put-down, with its quantified effects, by the number of objects); and no
# variable reordering: it serves heuristics that the FF searches here do not use, and took a
# fifth of the translator's time on 16-object learned problems (ties in the search may then
# break otherwise: another plan).
TRANSLATE_OPTIONS = ["--condition-normalization-strategy", "axiomatize_disjunctions_existentials",
                     "--skip-variable-reordering"]

_STATUS = {"SOLVED_SATISFICING": "solved", "SOLVED_OPTIMALLY": "solved",
           "UNSOLVABLE_PROVEN": "unsolvable", "UNSOLVABLE_INCOMPLETELY": "unsolvable",
           "TIMEOUT": "timeout"}


def solve(problem, planner: str = "fast-downward", timeout: float | None = None, search: str | None = None) -> PlanResult:
    """Solve with a unified-planning one-shot planner ("fast-downward" or "pyperplan", or any
    installed engine name). Problems the engine cannot take (pyperplan: no quantifiers or
    conditional effects) are grounded and compiled first; the plan is mapped back to the
    lifted actions. `search`: Fast Downward's search configuration (default: SEARCH, or
    COST_SEARCH for a problem with action costs). Never raises for planner trouble: see
    ``PlanResult.status``."""
    problem.environment.credits_stream = None
    t0 = time.perf_counter()
    try:
        params = {}
        if planner == "fast-downward":
            if search is None:
                search = COST_SEARCH if problem.quality_metrics else SEARCH
            params = {"fast_downward_search_config": search,
                      "fast_downward_translate_options": list(TRANSLATE_OPTIONS)}
            if timeout is not None:
                # unified-planning's timeout ends Fast Downward's driver, not the search process
                # it started (which then ran on, orphaned, for an hour with 6 GB): the driver's
                # own limit (CPU seconds) ends the search as well
                params["fast_downward_search_time_limit"] = f"{max(1, math.ceil(timeout))}s"
        with up.OneshotPlanner(name=planner, params=params) as engine, _kind_once(problem):
            compiled, steps = problem, []
            if not engine.supports(problem.kind):  # the kind computed once, on entry
                compiled, steps = _compile_for(engine, problem)
                if not engine.supports(compiled.kind):
                    return PlanResult("error", planner=planner, time_s=time.perf_counter() - t0,
                                      message=f"{planner} does not support this problem kind")
            with warnings.catch_warnings(), _private_cwd():
                warnings.simplefilter("ignore")
                res = engine.solve(compiled, timeout=timeout)
    except Exception as e:  # engine missing or crashed
        return PlanResult("error", planner=planner, time_s=time.perf_counter() - t0,
                          message=f"{type(e).__name__}: {e}".splitlines()[0])
    status = _STATUS.get(res.status.name, "error")
    out = PlanResult(status, planner=planner, time_s=time.perf_counter() - t0,
                     message=res.status.name)
    if status == "solved":
        plan = res.plan
        for step in reversed(steps):
            plan = plan.replace_action_instances(step.map_back_action_instance)
        out.actions = [(ai.action.name, tuple(str(p) for p in ai.actual_parameters))
                       for ai in plan.actions]
    return out


def plan_to_actions(ops: OperatorSet, plan: PlanResult, objects: Sequence[str]) -> list[tuple[int, int, int, int]]:
    """Planned steps as robot actions [x index, g, y index, r] (offsets: the operator's first)."""
    index = {o: i for i, o in enumerate(objects)}
    out = []
    for name, args in plan.actions:
        op = ops.by_name(name)
        g, r = op.offset
        if op.to_table:  # put-down(?x): perception.world.Action.put_down
            out.append((index[args[0]], g, index[args[0]], 0))
        else:
            out.append((index[args[0]], g, index[args[1]], r))
    return out


def plan(problem: up.Problem, planner: str = "fast-downward", timeout: float = 30.0,
         search: str | None = None) -> PlanResult:
    """Solve `problem` (`search`: as in `solve`); the result's status is solved, unsolvable,
    timeout or error."""
    if planner not in PLANNERS:
        raise ValueError(f"unknown planner {planner!r}; expected one of {PLANNERS}")
    return solve(problem, planner, timeout, search)


def search_stages(problem, planner: str = "fast-downward", timeout: float | None = 30.0,
                  search: str | None = None) -> list[tuple[str | None, float | None]]:
    """[(search, time limit)] to try in turn: with action costs and no `search` given, Fast
    Downward's COST_SEARCH for COST_SEARCH_SHARE of `timeout`, then GREEDIER_COST_SEARCH for
    the rest; otherwise `search` alone, for all of it."""
    if planner != "fast-downward" or search is not None or timeout is None or not problem.quality_metrics:
        return [(search, timeout)]
    return [(COST_SEARCH, timeout * COST_SEARCH_SHARE), (GREEDIER_COST_SEARCH, timeout * (1 - COST_SEARCH_SHARE))]


def pretty(result: PlanResult) -> list[str]:
    return [f"{name}({', '.join(args)})" for name, args in result.actions]


def atom_string(fluent_exp) -> str:
    args = ", ".join(str(a) for a in fluent_exp.args)
    return f"{fluent_exp.fluent().name}({args})"


def ground_atoms(problem: up.Problem):
    """Every ground boolean fluent of `problem`: (fluent expression, its objects' names)."""
    for fluent in problem.fluents:
        domains = [list(problem.objects(p.type)) for p in fluent.signature]
        for combo in itertools.product(*domains):
            yield fluent(*combo), [o.name for o in combo]


def true_atoms(state, problem: up.Problem) -> set[str]:
    """Every ground boolean fluent true in a simulator state, as 'name(a, b)' strings."""
    return {atom_string(exp) for exp, _ in ground_atoms(problem)
            if state.get_value(exp).bool_constant_value()}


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


def plan_applies(problem: up.Problem, steps) -> bool:
    """Whether `steps` ((name, args)) apply one after another from the problem's initial
    state (whatever the domain predicts of the goal)."""
    with up.SequentialSimulator(problem) as sim:
        return _apply_steps(sim, problem, steps)[0] is not None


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
    texts = [atom_string(exp) for exp, names in ground_atoms(problem) if args & set(names)]
    return tuple(sorted((text, text in atoms) for text in texts))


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
    rekey_action_costs(out)
    return out


def rekey_action_costs(problem: up.Problem) -> None:
    """Key `problem`'s action costs anew by action name, in place. They are keyed by the action
    objects, whose hash changes with a precondition or an effect: after changing an action, the
    PDDL writer would find no cost for it. The costs of actions no longer in `problem` go."""
    metrics = list(problem.quality_metrics)
    problem.clear_quality_metrics()
    for metric in metrics:
        if metric.is_minimize_action_costs():
            by_name = {a.name: c for a, c in metric.costs.items()}
            metric = up.MinimizeActionCosts({problem.action(n): c for n, c in by_name.items() if problem.has_action(n)},
                                            default=metric.default, environment=problem.environment)
        problem.add_quality_metric(metric)
