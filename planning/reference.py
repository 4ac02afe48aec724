"""The reference domain: the robot's action over true predicates (on, on-table, clear).

It is planned and executed exactly like the learned domain, so a benchmark can separate
what the learned symbols lose from what execution in the simulator loses.

Actions (each maps to one `perception.world.Action`):
    stack ?x ?y         grasp ?x at its centre, release at ?y's centre
    put-beside ?x ?y    grasp ?x at its centre, release 7.5 cm beside ?y (?y on the table,
                        so ?x lands on the table next to it); the side is chosen at
                        execution time, where the landing spot is free
"""

from __future__ import annotations

import numpy as np
import unified_planning.shortcuts as up

from perception import predicates

BLOCK = up.UserType("block")


def reference_problem(features: np.ndarray, towers, names=None) -> up.Problem:
    """A UP problem over the true predicates of the observed scene, with the towers as goal."""
    n = len(features)
    names = names or [f"o{i}" for i in range(n)]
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

    beside = up.InstantaneousAction("put-beside", x=BLOCK, y=BLOCK)
    x, y = beside.parameters
    beside.add_precondition(up.Not(up.Equals(x, y)))
    beside.add_precondition(clear(x))
    beside.add_precondition(up.Not(on_table(x)))
    beside.add_precondition(on_table(y))
    beside.add_effect(on_table(x), True)
    beside.add_effect(on(x, z), False, condition=on(x, z), forall=[z])
    beside.add_effect(clear(z), True, condition=on(x, z), forall=[z])

    problem = up.Problem("stacking")
    for fluent in (on, on_table, clear):
        problem.add_fluent(fluent, default_initial_value=False)
    problem.add_action(stack)
    problem.add_action(beside)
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
    for tower in towers:
        problem.add_goal(on_table(objects[tower[0]]))
        for below, above in zip(tower[:-1], tower[1:]):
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
