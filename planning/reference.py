"""The reference domain: the robot's skills over true predicates (on, on-table, clear).

It is planned and executed exactly like the learned domain, so a benchmark can separate
what the learned symbols lose from what execution in the simulator loses.

Actions (each maps to one `perception.world.Action`):
    stack ?x ?y      grasp ?x at its centre, release it at ?y's centre (?x lands on ?y)
    put-down ?x      grasp ?x at its centre, release it on the table at the free spot
                     nearest its place (`Action.put_down`, `TabletopWorld.free_table_spot`)

The goal is either towers (bottom first: the bottom on the table, each block on the one
below it) or a goal scene: every `on` pair and every `on-table` block of the goal scene's
true predicates. The latter fixes what every block rests on, so no negated goal is needed.
"""

from __future__ import annotations

import numpy as np
import unified_planning.shortcuts as up

from perception import predicates

BLOCK = up.UserType("block")


def goal_relations(towers=None, goal_features: np.ndarray | None = None):
    """The goal as index sets -> (blocks on the table, (above, below) pairs): from towers, or
    (when `goal_features` is given) from a goal scene's true predicates."""
    if goal_features is not None:
        on_goal = predicates.on(goal_features)
        table = [int(i) for i in np.flatnonzero(predicates.on_table(goal_features))]
        return table, [(int(a), int(b)) for a, b in np.argwhere(on_goal)]
    if not towers:
        raise ValueError("the reference goal needs towers or a goal scene's features")
    table = [int(t[0]) for t in towers]
    pairs = [(int(above), int(below)) for t in towers for below, above in zip(t[:-1], t[1:])]
    return table, pairs


def goal_atoms(towers=None, goal_features: np.ndarray | None = None, names=None) -> set[str]:
    """The goal as atom strings, in the form of `observed_atoms`."""
    table, pairs = goal_relations(towers, goal_features)
    name = (lambda i: names[i]) if names else (lambda i: f"o{i}")
    return {f"on-table({name(i)})" for i in table} | {f"on({name(a)}, {name(b)})" for a, b in pairs}


def reference_problem(features: np.ndarray, towers=None, names=None,
                      goal_features: np.ndarray | None = None) -> up.Problem:
    """A UP problem over the true predicates of the observed scene; the goal: `towers`, or
    with `goal_features` the goal scene's resting relations."""
    n = len(features)
    names = names or [f"o{i}" for i in range(n)]
    table_goal, on_goal = goal_relations(towers, goal_features)
    on = up.Fluent("on", up.BoolType(), x=BLOCK, y=BLOCK)
    on_table = up.Fluent("on-table", up.BoolType(), x=BLOCK)
    clear = up.Fluent("clear", up.BoolType(), x=BLOCK)

    stack = up.InstantaneousAction("stack", x=BLOCK, y=BLOCK)
    x, y = stack.parameters
    z = up.Variable("z", BLOCK)
    stack.add_precondition(up.Not(up.Equals(x, y)))
    stack.add_precondition(clear(x))
    stack.add_precondition(clear(y))
    stack.add_effect(on(x, y), True)
    stack.add_effect(clear(y), False)
    stack.add_effect(on_table(x), False)
    stack.add_effect(on(x, z), False, condition=on(x, z), forall=[z])
    stack.add_effect(clear(z), True, condition=on(x, z), forall=[z])

    put_down = up.InstantaneousAction("put-down", x=BLOCK)
    (x,) = put_down.parameters
    put_down.add_precondition(clear(x))
    put_down.add_precondition(up.Not(on_table(x)))
    put_down.add_effect(on_table(x), True)
    put_down.add_effect(on(x, z), False, condition=on(x, z), forall=[z])
    put_down.add_effect(clear(z), True, condition=on(x, z), forall=[z])

    problem = up.Problem("stacking")
    for fluent in (on, on_table, clear):
        problem.add_fluent(fluent, default_initial_value=False)
    problem.add_action(stack)
    problem.add_action(put_down)
    objects = [up.Object(name, BLOCK) for name in names]
    problem.add_objects(objects)
    on_now = predicates.on(features)
    for i in range(n):
        if predicates.on_table(features)[i]:
            problem.set_initial_value(on_table(objects[i]), True)
        if predicates.clear(features)[i]:
            problem.set_initial_value(clear(objects[i]), True)
        for j in range(n):
            if on_now[i, j]:
                problem.set_initial_value(on(objects[i], objects[j]), True)
    for i in table_goal:
        problem.add_goal(on_table(objects[i]))
    for above, below in on_goal:
        problem.add_goal(on(objects[above], objects[below]))
    return problem


def observed_atoms(features: np.ndarray, names=None) -> set[str]:
    """The true atoms of a scene as strings, e.g. 'on(o1, o0)', to compare with predictions."""
    n = len(features)
    names = names or [f"o{i}" for i in range(n)]
    atoms = set()
    on_now, table, clear = predicates.on(features), predicates.on_table(features), predicates.clear(features)
    for i in range(n):
        if table[i]:
            atoms.add(f"on-table({names[i]})")
        if clear[i]:
            atoms.add(f"clear({names[i]})")
        for j in range(n):
            if on_now[i, j]:
                atoms.add(f"on({names[i]}, {names[j]})")
    return atoms
