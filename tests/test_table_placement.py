"""The table placement skill (Action.put_down) and random piles, in the fast world."""

import numpy as np
import pytest

from perception import predicates
from perception.layouts import LONG_REACH
from perception.world import (SHORT, LONG, TABLE_BODY_XY, TABLE_HALF_XY, TABLE_GRID, TABLE_MARGIN, TABLE_TOP_Z, Action,
                              TableFullError, TabletopWorld, sample_piles)

pytestmark = pytest.mark.sim
Z = TABLE_TOP_Z


@pytest.fixture(scope="module")
def world():
    with TabletopWorld() as w:
        yield w


def tower(world, types):
    positions = [(0.7, 0.0, Z + 0.025 + 0.051 * i) for i in range(len(types))]
    world.place(types, positions)
    world.settle()


def test_put_down_unstacks_the_top_block_onto_a_free_spot(world):
    tower(world, [SHORT, LONG, SHORT])
    r = world.execute(Action.put_down(2))
    assert r.grasp_ok and r.valid
    f = world.observe()
    assert predicates.on_table(f)[2] and not predicates.on(f)[2].any()
    assert predicates.on(f)[1, 0]  # the rest of the tower stands
    lo, hi = predicates.aabbs(f)
    gap = np.maximum(lo[2, :2] - hi[:2, :2], lo[:2, :2] - hi[2, :2]).max(axis=1)  # (2,) separation
    assert (gap > 0.02).all()  # clear of the tower by about the margin
    assert np.linalg.norm(f[2, 2:4] - (0.7, 0.0)) < 0.25  # near where it was


def test_put_down_is_deterministic(world):
    finals = []
    for _ in range(2):
        tower(world, [SHORT, SHORT])
        world.execute(Action.put_down(1, 1))
        finals.append(world.observe()[:, 2:5])
    np.testing.assert_allclose(finals[0], finals[1], atol=1e-6)


def test_table_placement_is_encoded_as_grasp_equals_target():
    a = Action.put_down(3, -1)
    assert a.to_table and a.as_array().tolist() == [3, -1, 3, 0]
    assert not Action(0, 0, 1, 0).to_table


def test_full_table_is_a_clear_error(world):
    tower(world, [SHORT, SHORT])
    with pytest.raises(TableFullError, match="no free spot"):
        world.free_table_spot(1, margin=1.0)


def test_table_spot_keeps_the_block_on_the_table(world):
    # the nearest spot to a point past the table's far edge: the whole footprint, and the
    # margin, stay on the table (a spot on the edge left half the block hanging, and it fell)
    far_edge = TABLE_BODY_XY[0] + TABLE_HALF_XY[0]
    for types in ([SHORT, SHORT], [SHORT, LONG]):
        tower(world, types)
        x, _ = world.free_table_spot(1, origin=(far_edge + 0.2, 0.3))
        lo, hi = predicates.aabbs(world.observe())
        assert x + 0.5 * (hi[1, 0] - lo[1, 0]) + TABLE_MARGIN <= far_edge + 1e-9


@pytest.mark.parametrize("types,shorts", [([SHORT, SHORT], 2), ([LONG, SHORT], 1), ([SHORT, LONG], 1),
                                           ([LONG, LONG], 0)])
def test_table_spot_keeps_a_long_blocks_reach_clear_of_short_blocks(world, types, shorts):
    # o1 goes down beside o0, asked for the spot nearest a point beside o0 along y: for each
    # short block of the two, the spot keeps LONG_REACH more clear along y (a long block put
    # on a short one later reaches that far past it: on two short neighbours, two long blocks
    # would otherwise meet); two long blocks keep the margin alone
    world.place(types, [(0.7, 0.0, Z + 0.025), (0.7, 0.5, Z + 0.025)])
    world.settle()
    lo, hi = predicates.aabbs(world.observe())
    half_sum_y = 0.5 * ((hi[0, 1] - lo[0, 1]) + (hi[1, 1] - lo[1, 1]))
    # asked for a spot just short of the clearance along y: the nearest free one is a little
    # further out along y (sideways along x it would be the width of both blocks away)
    want = TABLE_MARGIN + shorts * LONG_REACH
    origin_y = half_sum_y + want - 0.005
    x, y = world.free_table_spot(1, origin=(0.7, origin_y))
    gap_y = abs(y) - half_sum_y
    assert abs(x - 0.7) < TABLE_GRID + 1e-9  # straight out along y, the nearest way clear
    assert want - 1e-6 <= gap_y <= want + TABLE_GRID + 1e-6


def test_random_piles_stand(world):
    rng = np.random.default_rng(4)
    tallest = []
    for _ in range(5):
        types = rng.integers(0, 2, size=5)
        world.place(types, sample_piles(types, rng))
        world.settle(max_steps=480)
        f = world.observe()
        assert world.all_on_table()
        assert sum(predicates.stack_heights(f)) == 5  # every block rests in some pile
        tallest.append(max(predicates.stack_heights(f)))
    assert max(tallest) >= 3


def test_ten_objects_fit(world):
    world.reset(10, np.random.default_rng(0), types=[LONG] * 10)
    assert world.all_on_table() and len(world.observe()) == 10
