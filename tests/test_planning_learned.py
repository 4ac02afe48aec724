"""planning.learned on the embedded default: goal literals and the centred-first action sets."""

from dataclasses import replace

import numpy as np
import pytest

from learning.checkpoint import load_model
from learning.default import DEFAULT_DOMAIN, DEFAULT_RUN
from perception.world import TabletopWorld
from planning import goals
from planning.learned import (RELIABILITY_FLOOR, LearnedAdapter, acyclic_order_heads, centred_only, reliable_only,
                              strict_order_heads)
from symbolic.operators import OperatorSet
from symbolic.pddl import operator_cost

pytestmark = pytest.mark.sim


@pytest.fixture(scope="module")
def default():
    model, _ = load_model(DEFAULT_RUN / "model.pt")
    ops = OperatorSet.load(DEFAULT_DOMAIN / "operators.json")
    scene = goals.random_scene(4, 2)
    towers = [(0, 1, 2, 3)]
    with TabletopWorld() as world:
        goal_features = goals.build_goal_scene(world, scene, towers, seed=2)
    return model, ops, goal_features, towers


def flat_start(n_objects: int, seed: int):
    """The settled features of a random flat scene."""
    scene = goals.random_scene(n_objects, seed)
    with TabletopWorld() as world:
        world.place(scene.types, scene.positions)
        world.settle()
        return world.observe()


def order_heads(model, ops, goal_features, towers):
    """The heads that order the encoded goal scene (the learned "above"), as the adapter finds them."""
    _, rel = LearnedAdapter(model, ops, goal_features, towers).encode(goal_features)
    return strict_order_heads(rel)


def test_adjacent_goal_names_only_neighbouring_pairs(default):
    model, ops, goal_features, towers = default
    heads = ops.n_heads
    order = order_heads(model, ops, goal_features, towers)
    assert 0 < len(order) < heads  # the tower is ordered by some heads, not by all
    adjacent = LearnedAdapter(model, ops, goal_features, towers, "adjacent").goal_literals
    every_pair = LearnedAdapter(model, ops, goal_features, towers, "relations").goal_literals
    # 3 neighbouring pairs, both directions, every head; and the bottom o0 pinned to the
    # table: its relations to o2 and o3 (to o1 it has them already) in the heads that order
    # the tower
    assert len(adjacent) == 3 * 2 * heads + 2 * len(order)
    assert len(every_pair) == 4 * 3 * heads and set(adjacent) <= set(every_pair)
    assert {l for l in adjacent if " o0 o3)" in l} == {l for l in every_pair if " o0 o3)" in l and
                                                      any(f"(r{h} " in l for h in order)}
    assert not any(" o2 o0)" in l or " o3 o0)" in l or " o1 o3)" in l for l in adjacent)


def test_one_block_tower_pins_it_to_the_table(default):
    model, ops, goal_features, _ = default
    order = order_heads(model, ops, goal_features, [(2,)])
    literals = LearnedAdapter(model, ops, goal_features, [(2,)]).goal_literals
    # o2's relations to the three others (the pin), and theirs to o2 (nothing on it), in the
    # heads that order the goal scene
    assert len(literals) == 2 * 3 * len(order) and all(" o2 o" in l or l.rstrip(")").endswith(" o2") for l in literals)
    heads_named = {int(l.removeprefix("(not ").removeprefix("(r").split()[0]) for l in literals}
    assert heads_named == set(order)


def test_tower_goal_says_nothing_else_stands_on_a_tower_block(default):
    model, ops, goal_features, _ = default
    order = order_heads(model, ops, goal_features, [(0, 1)])
    literals = LearnedAdapter(model, ops, goal_features, [(0, 1)]).goal_literals
    for outside in ("o2", "o3"):
        for block in ("o0", "o1"):
            assert sum(f" {outside} {block})" in l for l in literals) == len(order)
    assert not any(" o2 o3)" in l or " o3 o2)" in l for l in literals)  # the others' own relations are free
    # goal modes other than adjacent keep every head
    relations = LearnedAdapter(model, ops, goal_features, [(0, 1)], "relations").goal_literals
    assert sum(" o0 o2)" in l for l in relations) == ops.n_heads


def test_tall_tower_goal_holds_whatever_the_other_heads_say_between_towers(default):
    """Where the learned "above" of the goal scene misses far pairs (no head is a strict
    order), the planner is still asked for the pins in every head, but the run holds to them
    in the acyclic order heads alone: the other heads between blocks of different towers say
    where the towers stand, and a traced 9-block problem, reached physically, was torn down
    three times for them."""
    model, ops, _, _ = default
    towers = [(0, 1, 2, 3), (4, 5)]
    scene = goals.random_scene(6, 1)
    with TabletopWorld() as world:
        goal_features = goals.build_goal_scene(world, scene, towers, seed=1)
    adapter = LearnedAdapter(model, ops, goal_features, towers)
    _, rel = adapter.encode(goal_features)
    order = acyclic_order_heads(rel)
    assert strict_order_heads(rel) == [] and 0 < len(order) < ops.n_heads  # the case this is about

    def head(literal):
        return int(literal.removeprefix("(not ").removeprefix("(r").split()[0])

    def across(literals):  # those relating a block of one tower to one of the other
        return [l for l in literals if any(f" o{a} o{b})" in l or f" o{b} o{a})" in l
                                           for a in range(4) for b in (4, 5))]

    assert {head(l) for l in across(adapter.stop_literals)} == set(order)
    assert {head(l) for l in across(adapter.goal_literals)} == set(range(ops.n_heads))
    assert set(adapter.stop_literals) < set(adapter.goal_literals)
    atoms = adapter.atoms(goal_features)
    assert adapter.goal_holds(atoms)
    other = next(l for l in across(adapter.goal_literals) if head(l) not in order)
    name, *args = other.removeprefix("(not ").strip("()").split()
    flipped = atoms ^ {f"{name}({', '.join(args)})"}  # a cross-tower atom of another head, changed
    assert adapter.goal_holds(flipped)
    pin = next(l for l in across(adapter.stop_literals))
    name, *args = pin.removeprefix("(not ").strip("()").split()
    assert not adapter.goal_holds(atoms ^ {f"{name}({', '.join(args)})"})  # an order head's atom counts


def test_goal_scene_asks_for_every_pair_but_those_two_levels_apart(default):
    model, ops, goal_features, _ = default  # the goal scene: the tower o0 o1 o2 o3
    scene = goals.Scene((0, 0, 0, 0), tuple(map(tuple, goal_features[:, 2:5])))
    every = LearnedAdapter(model, ops, goal_features, goals.Goal(scene=scene), "relations").goal_literals
    assert len(every) == 4 * 3 * ops.n_heads
    literals = LearnedAdapter(model, ops, goal_features, goals.Goal(scene=scene)).goal_literals
    # the encoded "above" is an order on the tower: (o0, o2), (o0, o3), (o1, o3) and back are left out
    assert len(literals) == 3 * 2 * ops.n_heads and set(literals) <= set(every)
    assert not any(" o2 o0)" in l or " o0 o3)" in l or " o3 o1)" in l for l in literals)


def test_goal_scene_of_two_piles_relates_them_by_the_order_heads_only(default):
    model, ops, _, _ = default
    scene = goals.random_scene(4, 2)
    with TabletopWorld() as world:  # two piles: o1 on o0, o3 on o2
        two_piles = goals.build_goal_scene(world, scene, [(0, 1), (2, 3)], seed=2)
    goal = goals.Goal(scene=goals.Scene(scene.types, tuple(map(tuple, two_piles[:, 2:5]))))
    adapter = LearnedAdapter(model, ops, two_piles, goal)
    _, rel = adapter.encode(two_piles)
    order = strict_order_heads(rel)
    assert 0 < len(order) < ops.n_heads
    literals = adapter.goal_literals
    for a, b in (("o0", "o1"), ("o1", "o0"), ("o2", "o3")):  # within a pile: every head
        assert sum(f" {a} {b})" in l for l in literals) == ops.n_heads
    for a, b in (("o0", "o2"), ("o3", "o1"), ("o1", "o2")):  # across piles: the order heads only
        assert sum(f" {a} {b})" in l for l in literals) == len(order)


def test_centred_first_plans_with_centred_operators_then_all(default):
    model, ops, goal_features, towers = default
    adapter = LearnedAdapter(model, ops, goal_features, towers, actions="centred-first")
    first, second = adapter.action_sets
    assert all(op.offsets in (((0, 0),), ((0, 2),)) for op in first) and len(first) < len(second) == len(ops)
    adapter.problem(goal_features, fallback=1)
    assert adapter.operators is second  # the set that planned is the one to_action executes
    assert adapter.problem(goal_features, fallback=2) is None
    assert len(LearnedAdapter(model, ops, goal_features, towers, actions="all").action_sets) == 1


def test_a_domain_without_centred_operators(default):
    model, ops, goal_features, towers = default
    off_centre = replace(ops, operators=tuple(op for op in ops if (0, 0) not in op.offsets))
    with pytest.raises(ValueError, match="no operator for the centred action"):
        centred_only(off_centre)
    adapter = LearnedAdapter(model, off_centre, goal_features, towers)  # centred-first: all of them
    assert adapter.action_sets == [reliable_only(off_centre), off_centre]  # the reliable ones first
    assert LearnedAdapter(model, off_centre, goal_features, towers, actions="centred-first").action_sets == [off_centre]


def test_cost_action_set_plans_with_costs_from_outcome_probabilities(default):
    from planning.execute import plan_preferred
    from symbolic.pddl import operator_cost

    model, ops, goal_features, towers = default
    adapter = LearnedAdapter(model, ops, goal_features, towers, actions="cost")
    assert adapter.action_sets == [ops]
    (metric,) = adapter.domain.quality_metrics
    costs = {a.name: int(str(c)) for a, c in metric.costs.items()}
    assert costs == {op.name: operator_cost(op) for op in ops}
    op = replace(ops.operators[0], reliability=None)  # a domain without reliabilities: the leaf probability
    assert min(costs.values()) >= 1 and operator_cost(replace(op, probability=1.0)) == 1
    assert operator_cost(replace(op, probability=0.5)) == 8
    assert operator_cost(replace(op, probability=1.0, reliability=0.5)) == 8  # measured: the reliability
    start = flat_start(4, 2)
    _, result, _, _ = plan_preferred(adapter, start)
    assert result.status == "solved" and len(result.actions) >= 3  # a 4-tower from a flat scene
    assert {name for name, _ in result.actions} <= set(costs)


def test_centred_first_cost_keeps_the_preference_and_adds_costs(default):
    model, ops, goal_features, towers = default
    adapter = LearnedAdapter(model, ops, goal_features, towers, actions="centred-first-cost")
    first, second = adapter.action_sets
    assert all(op.offsets in (((0, 0),), ((0, 2),)) for op in first) and second is ops
    for domain, set_ in zip(adapter.domains, adapter.action_sets):
        (metric,) = domain.quality_metrics
        assert {a.name: int(str(c)) for a, c in metric.costs.items()} == {op.name: operator_cost(op) for op in set_}


def test_reliable_first_plans_without_unreliable_operators_first(default):
    from planning.execute import plan_preferred

    model, ops, goal_features, towers = default
    adapter = LearnedAdapter(model, ops, goal_features, towers, actions="reliable-first")
    centred_reliable, centred, every = adapter.action_sets
    assert every is ops and len(centred_reliable) < len(centred) < len(ops)
    assert all(op.reliability >= RELIABILITY_FLOOR for op in centred_reliable)
    assert {op.name for op in centred if op.reliability >= RELIABILITY_FLOOR} == {op.name for op in centred_reliable}
    for domain, set_ in zip(adapter.domains, adapter.action_sets):  # each set keeps its costs
        (metric,) = domain.quality_metrics
        assert {a.name: int(str(c)) for a, c in metric.costs.items()} == {op.name: operator_cost(op) for op in set_}
    _, result, _, fallback = plan_preferred(adapter, flat_start(4, 2))
    assert result.status == "solved" and fallback == 0  # a 4-tower from a flat scene: reliable steps suffice
    assert {name for name, _ in result.actions} <= {op.name for op in centred_reliable}
    # a domain without reliabilities (or one the floor leaves whole) adds no set
    assert reliable_only(replace(ops, operators=tuple(replace(op, reliability=None) for op in ops))) is None
    assert reliable_only(ops, floor=0.0) is None


def test_the_reliability_floor_chooses_the_first_set(default):
    model, ops, goal_features, towers = default
    strict = LearnedAdapter(model, ops, goal_features, towers, actions="reliable-first", reliability_floor=0.9)
    assert all(op.reliability >= 0.9 for op in strict.action_sets[0])
    loose = LearnedAdapter(model, ops, goal_features, towers, actions="reliable-first")
    assert len(strict.action_sets[0]) < len(loose.action_sets[0])  # the default floor keeps more
    with pytest.raises(ValueError, match="reliability floor"):
        LearnedAdapter(model, ops, goal_features, towers, reliability_floor=1.5)


def test_a_banned_step_keeps_the_action_costs(default):
    """`planner.forbid` adds a precondition to a copied action; the costs must follow it
    (they are keyed by the action, whose hash changes), or the PDDL writer fails."""
    from planning.execute import plan_preferred
    from planning.planner import forbid, local_context

    model, ops, goal_features, towers = default
    adapter = LearnedAdapter(model, ops, goal_features, towers, actions="centred-first-cost")
    start = flat_start(4, 2)
    problem, first, _, _ = plan_preferred(adapter, start)
    assert first.status == "solved", first.message
    name, args = first.actions[0]
    context = tuple(sorted(local_context(problem, adapter.atoms(start), args)))
    banned = forbid(problem, [(name, args, context)])
    (metric,) = banned.quality_metrics
    assert {a.name: int(str(c)) for a, c in metric.costs.items()} == {
        a.name: int(str(c)) for a, c in problem.quality_metrics[0].costs.items()}
    _, again, _, _ = plan_preferred(adapter, start, banned=[(name, args, context)])
    assert again.status == "solved", again.message
    assert again.actions[0] != first.actions[0]


def test_every_entry_point_plans_with_the_same_default_action_set():
    import inspect

    from benchmarks import rearrangement
    from planning import episode, suite
    from planning.learned import DEFAULT_ACTIONS
    from planning.solve import SolveConfig

    assert SolveConfig().actions == suite.SuiteConfig().actions == DEFAULT_ACTIONS
    for fn in (episode.run_problem, suite.run_one, LearnedAdapter.__init__):
        assert inspect.signature(fn).parameters["actions"].default == DEFAULT_ACTIONS
    assert rearrangement.parse_args([]).actions == DEFAULT_ACTIONS


def test_goal_scene_of_a_pile_leaves_out_pairs_two_levels_apart():
    from planning.learned import chain_distant_pairs

    above = np.zeros((4, 4), dtype=bool)  # a pile: 3 on 2 on 1 on 0
    for a, b in [(3, 2), (3, 1), (3, 0), (2, 1), (2, 0), (1, 0)]:
        above[a, b] = True
    not_on = ~np.eye(4, dtype=bool) & ~np.array([[0, 0, 0, 0], [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], bool)
    everything = ~np.eye(4, dtype=bool)  # a head that holds for every pair is no order
    far = chain_distant_pairs(np.stack([above, not_on, everything]))
    assert {(int(a), int(b)) for a, b in np.argwhere(far)} == {(3, 1), (1, 3), (3, 0), (0, 3), (2, 0), (0, 2)}
    assert not chain_distant_pairs(np.stack([not_on, everything])).any()  # no order, nothing left out
    gappy = above.copy()
    gappy[3, 0] = False  # the learned "above" of a tall pile misses a far pair: still an order
    assert np.array_equal(chain_distant_pairs(gappy[None]), far)
    cyclic = above | above.T  # a head that holds both ways is no order
    assert not chain_distant_pairs(cyclic[None]).any()


def test_goal_towers_stand_apart_in_the_goal_scene():
    # two goal towers on a table with room: their footprints keep the wide margin
    from perception.layouts import BLOCK_HALF

    scene = goals.random_scene(6, 11)
    towers = [(0, 1, 2), (3, 4, 5)]
    positions = goals.goal_positions(scene, towers, seed=11)
    half = [np.array(BLOCK_HALF[max(scene.types[i] for i in t)][:2]) for t in towers]  # (2,) each
    gap = np.abs(positions[0, :2] - positions[3, :2]) - half[0] - half[1]  # (2,) along x, y
    assert gap.max() >= goals.GOAL_TOWER_MARGINS[0] - 1e-9


def test_goal_towers_keep_inside_the_tables_far_edge():
    """Where the workspace holds no wide gap a goal tower goes to the wider area, which reaches
    the table's far edge; a tower centred there hung half off and fell (benchmarks.planning,
    5 blocks, problem 63, stopped on it)."""
    from perception.layouts import BLOCK_HALF, TABLE_BODY_XY, TABLE_HALF_XY
    from planning.suite import make_problem

    far_edge = TABLE_BODY_XY[0] + TABLE_HALF_XY[0]
    reach = []
    for n, index in [(5, 63)] + [(n, i) for n in (4, 5, 6) for i in range(30)]:
        seed, scene, towers = make_problem(n, index)
        positions = goals.goal_positions(scene, towers, seed)
        reach += [positions[i, 0] + BLOCK_HALF[scene.types[i]][0] for t in towers for i in t]
    assert max(reach) <= far_edge - goals.GOAL_EDGE_CLEARANCE + 1e-9
    with TabletopWorld() as world:  # and that problem's towers now stand
        seed, scene, towers = make_problem(5, 63)
        goals.build_goal_scene(world, scene, towers, seed)


def test_a_tall_two_tower_goal_is_reachable_in_the_learned_domain(default):
    """A 10-block stacked start with goal towers of 7 and 3 (a benchmark problem): the goal
    scene encoded with the towers side by side asked for relations no plan reaches (Fast
    Downward: no plan in 30 s); with the towers apart the first action set plans it."""
    from benchmarks.rearrangement import problem
    from planning.planner import plan

    model, ops = default[0], default[1]
    seed, scene, goal, _ = problem("stacked-towers", 10, 1)
    assert [len(t) for t in goal.towers] == [7, 3]
    with TabletopWorld() as goal_world, TabletopWorld() as world:
        target = goals.build_goal_scene(goal_world, scene, list(goal.towers), seed=seed)
        world.place(scene.types, scene.positions, scene.orientations)
        world.settle()
        adapter = LearnedAdapter(model, ops, target, goal)
        result = plan(adapter.problem(world.observe()), timeout=30.0)
    assert result.status == "solved" and len(result.actions) >= 9


def test_the_last_scene_encoded_is_kept_and_another_scene_is_encoded_afresh(default):
    from learning.symbols import encode

    model, ops, goal_features, towers = default
    adapter = LearnedAdapter(model, ops, goal_features, towers)
    start = flat_start(4, 3)
    bits, rel = adapter.encode(start)
    again = adapter.encode(start.copy())
    assert again[0] is bits and again[1] is rel  # the same scene: not encoded again
    with pytest.raises(ValueError):  # the kept symbols cannot be changed by a caller
        bits[0, 0] = not bits[0, 0]
    other = goal_features.copy()  # the goal tower
    mask = np.ones((1, len(other)), dtype=bool)
    fresh_bits, fresh_rel = encode(model, other[None].astype(np.float32), mask)
    assert np.array_equal(adapter.encode(other)[0], fresh_bits[0])
    assert np.array_equal(adapter.encode(other)[1], fresh_rel[0])
    assert not np.array_equal(adapter.encode(start)[1], fresh_rel[0])  # the start scene's own, again
