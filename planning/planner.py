"""Off-the-shelf planners through unified-planning, and the symbolic successor function.

`plan()` runs Fast Downward (lama-first by default, through up-fast-downward) or pyperplan
as a context-managed OneshotPlanner. `successor()` applies one plan step with
unified-planning's SequentialSimulator, which gives the state the domain predicts.
"""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass, field

import unified_planning.shortcuts as up
from unified_planning.engines import CompilationKind
from unified_planning.engines import PlanGenerationResultStatus as Status

PLANNERS = {"fast-downward": "fast-downward", "pyperplan": "pyperplan"}
up.get_environment().credits_stream = None  # the engines' banners would clutter the CLI


@dataclass
class PlanResult:
    status: str  # "solved", "unsolvable", "failed" (error or timeout)
    actions: list = field(default_factory=list)  # unified-planning ActionInstances
    seconds: float = 0.0
    message: str = ""

    def pretty(self) -> list[str]:
        return [f"{a.action.name}({', '.join(str(p) for p in a.actual_parameters)})" for a in self.actions]


def plan(problem: up.Problem, planner: str = "fast-downward", timeout: float = 30.0, alias: str | None = None) -> PlanResult:
    if planner not in PLANNERS:
        raise ValueError(f"unknown planner {planner!r}; expected one of {sorted(PLANNERS)}")
    # up-fast-downward runs the lama-first alias unless told otherwise.
    params = {"fast_downward_alias": alias} if planner == "fast-downward" and alias else {}
    start = time.perf_counter()
    try:
        compiled, back = _compile_for(problem, planner)
        with up.OneshotPlanner(name=PLANNERS[planner], params=params) as engine:
            result = engine.solve(compiled, timeout=timeout)
    except Exception as err:  # an engine that is missing or crashes: report, never a traceback
        return PlanResult("failed", seconds=time.perf_counter() - start, message=f"{planner}: {err}")
    seconds = time.perf_counter() - start
    if result.status in (Status.SOLVED_SATISFICING, Status.SOLVED_OPTIMALLY):
        actions = [back(a) for a in result.plan.actions]
        return PlanResult("solved", actions, seconds)
    if result.status in (Status.UNSOLVABLE_PROVEN, Status.UNSOLVABLE_INCOMPLETELY):
        return PlanResult("unsolvable", seconds=seconds, message=str(result.status.name))
    return PlanResult("failed", seconds=seconds, message=f"{planner}: {result.status.name}")


def _compile_for(problem: up.Problem, planner: str):
    """pyperplan knows neither quantifiers nor conditional effects: compile them away
    (and map the plan back to the original actions); Fast Downward takes the problem as is."""
    if planner != "pyperplan":
        return problem, lambda a: a
    backs = []
    for kind in (CompilationKind.QUANTIFIERS_REMOVING, CompilationKind.GROUNDING, CompilationKind.CONDITIONAL_EFFECTS_REMOVING,
                 CompilationKind.NEGATIVE_CONDITIONS_REMOVING):
        with up.Compiler(problem_kind=problem.kind, compilation_kind=kind) as compiler:
            result = compiler.compile(problem, kind)
        problem = result.problem
        backs.append(result.map_back_action_instance)

    def back(action):
        for step in reversed(backs):
            action = step(action)
        return action

    return problem, back


def true_atoms(state, problem: up.Problem) -> set[str]:
    """Every ground boolean fluent true in a simulator state, as 'name(a, b)' strings."""
    atoms = set()
    for fluent_exp in _ground_fluents(problem):
        if state.get_value(fluent_exp).bool_constant_value():
            atoms.add(atom_string(fluent_exp))
    return atoms


def atom_string(fluent_exp) -> str:
    args = ", ".join(str(a) for a in fluent_exp.args)
    return f"{fluent_exp.fluent().name}({args})"


def _ground_fluents(problem: up.Problem):
    for fluent in problem.fluents:
        domains = [list(problem.objects(p.type)) for p in fluent.signature]
        for combo in itertools.product(*domains):
            yield fluent(*combo)


def predicted_atoms(problem: up.Problem, plan_prefix) -> set[str]:
    """Atoms the domain predicts after applying `plan_prefix` to the problem's initial state."""
    with up.SequentialSimulator(problem) as sim:
        state = sim.get_initial_state()
        for step in plan_prefix:
            state = sim.apply(state, step.action, step.actual_parameters)
            if state is None:
                raise ValueError(f"plan step {step} is not applicable in the domain")
        return true_atoms(state, problem)
