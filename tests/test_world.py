"""Physics outcomes of the pick-and-place action, in both fidelities."""

import numpy as np
import pytest

from perception import predicates
from perception.world import (
    LONG,
    OFFSET,
    SHORT,
    TABLE_TOP_Z,
    Action,
    TabletopWorld,
    WorldConfig,
    sample_layout,
)

pytestmark = pytest.mark.sim
Z = TABLE_TOP_Z


@pytest.fixture(scope="module", params=["fast", "full"])
def world(request):
    with TabletopWorld(WorldConfig(fidelity=request.param)) as w:
        yield w


def run(world, types, positions, action):
    world.place(types, positions)
    world.settle()
    return world.execute(action)


def test_short_on_short_centre_stacks(world):
    r = run(world, [SHORT, SHORT], [(0.6, -0.2, Z + 0.025), (0.75, 0.2, Z + 0.025)], Action(0, 0, 1, 0))
    assert r.grasp_ok and r.valid
    top, bottom = r.post[0, 2:5], r.post[1, 2:5]
    assert top[2] - Z == pytest.approx(0.075, abs=0.005)
    assert np.linalg.norm(top[:2] - bottom[:2]) < 0.015
    assert predicates.on(r.post)[0, 1]


def test_short_off_centre_on_short_falls_beside(world):
    r = run(world, [SHORT, SHORT], [(0.6, -0.2, Z + 0.025), (0.75, 0.2, Z + 0.025)], Action(0, 0, 1, 1))
    assert r.grasp_ok and r.valid
    assert r.post[0, 4] - Z == pytest.approx(0.025, abs=0.005)  # back on the table
    assert r.post[0, 3] - r.post[1, 3] == pytest.approx(OFFSET, abs=0.015)
    assert not predicates.on(r.post).any()


def test_short_off_centre_on_long_rests_on_its_end(world):
    r = run(world, [SHORT, LONG], [(0.6, -0.25, Z + 0.025), (0.75, 0.2, Z + 0.025)], Action(0, 0, 1, 1))
    assert r.grasp_ok and r.valid
    assert r.post[0, 4] - Z == pytest.approx(0.075, abs=0.005)
    assert r.post[0, 3] - r.post[1, 3] == pytest.approx(OFFSET, abs=0.015)
    assert predicates.on(r.post)[0, 1]


def test_lone_lift_effect_is_lift_height(world):
    r = run(world, [SHORT, SHORT], [(0.6, -0.2, Z + 0.025), (0.75, 0.2, Z + 0.025)], Action(0, 0, 1, 0))
    lift_height = world.config.lift_height
    assert r.effect[0, 2] == pytest.approx(lift_height, abs=0.01)
    assert np.abs(r.effect[0, :2]).max() < 0.01
    assert np.abs(r.effect[1]).max() < 0.005  # the other block does not move
    # the release effect: the drop from the hover gap onto the target
    assert r.effect[0, 5] == pytest.approx(-world.config.hover_gap, abs=0.005)


def test_block_on_lifted_block_rides_along(world):
    positions = [(0.6, -0.2, Z + 0.025), (0.6, -0.2, Z + 0.075), (0.75, 0.2, Z + 0.025)]
    r = run(world, [SHORT, SHORT, SHORT], positions, Action(0, 0, 2, 0))
    assert r.valid
    if r.grasp_ok:
        assert r.effect[1, 2] == pytest.approx(r.effect[0, 2], abs=0.01)
        # the whole two-block tower now stands on block 2
        assert predicates.on(r.post)[0, 2] and predicates.on(r.post)[1, 0]
        assert predicates.levels(r.post).tolist() == [2, 3, 1]
    else:  # allowed by the issue, but then nothing may have been lifted
        assert r.effect[:, 2].max() < 0.01


def test_long_held_at_its_end_topples_off_a_short_block(world):
    r = run(world, [LONG, SHORT], [(0.6, -0.2, Z + 0.025), (0.75, 0.25, Z + 0.025)], Action(0, 1, 1, 0))
    assert r.grasp_ok and r.valid
    assert not predicates.upright(r.post)[0]  # its centre of mass is 7.5 cm past the support


def test_short_block_grasped_off_centre_misses(world):
    r = run(world, [SHORT, SHORT], [(0.6, -0.2, Z + 0.025), (0.75, 0.2, Z + 0.025)], Action(0, 1, 1, 0))
    assert not r.grasp_ok and r.valid
    assert np.abs(r.effect).max() < 0.005


def test_invalid_actions_are_rejected(world):
    world.place([SHORT, SHORT], [(0.6, -0.2, Z + 0.025), (0.75, 0.2, Z + 0.025)])
    # grasp == target is the table placement, whose release offset must be 0
    for bad in (Action(0, 0, 0, 1), Action(0, 0, 2, 0), Action(0, 2, 1, 0)):
        with pytest.raises(ValueError):
            world.execute(bad)


def episode(seed, n=3, k=4):
    rng = np.random.default_rng(seed)
    out = []
    with TabletopWorld() as w:
        w.reset(n, rng)
        for _ in range(k):
            r = w.execute(Action.random(n, rng))
            out.append(np.concatenate([r.pre.ravel(), r.post.ravel(), r.effect.ravel(), r.carry]))
    return np.concatenate(out)


def test_same_seed_same_numbers():
    a, b, c = episode(7), episode(7), episode(8)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)


def test_random_layouts_do_not_overlap():
    rng = np.random.default_rng(0)
    for n in (2, 4, 6):
        types = rng.integers(0, 2, size=n)
        with TabletopWorld() as w:
            w.place(types, sample_layout(types, rng))
            before = w.observe()
            w.settle()
            assert np.abs(w.observe()[:, 2:5] - before[:, 2:5]).max() < 0.003
            assert not predicates.on(w.observe()).any()
