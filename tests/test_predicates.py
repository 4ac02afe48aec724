"""Ground-truth predicates on hand-made poses."""

import numpy as np
import pytest

from perception import predicates
from perception.world import TABLE_TOP_Z

Z = TABLE_TOP_Z
IDENTITY = (0.0, 0.0, 0.0, 1.0)


def block(kind, x, y, z, q=IDENTITY):
    return [1.0 - kind, float(kind), x, y, z, *q]


def test_tower_and_single():
    f = np.array(
        [
            block(0, 0.6, 0.0, Z + 0.025),
            block(1, 0.6, 0.05, Z + 0.075),  # a long block across the short one
            block(0, 0.6, 0.12, Z + 0.125),  # near the long block's end
            block(0, 0.8, -0.3, Z + 0.025),
        ]
    )
    on = predicates.on(f)
    assert on[1, 0] and on[2, 1] and on.sum() == 2
    assert predicates.on_table(f).tolist() == [True, False, False, True]
    assert predicates.clear(f).tolist() == [False, False, True, True]
    assert predicates.levels(f).tolist() == [1, 2, 3, 1]
    assert sorted(predicates.stack_heights(f)) == [1, 3]
    same = predicates.same_stack(f)
    assert same[0, 2] and same[2, 0] and not same[0, 3]


def test_padded_rows_take_no_part():
    f = np.array([block(0, 0.6, 0.0, Z + 0.025), [0.0] * 9])
    assert predicates.block_types(f).tolist() == [0, -1]
    assert not predicates.on(f).any()
    assert predicates.clear(f).tolist() == [True, False]


def test_toppled_long_block_is_not_upright():
    q = (np.sin(np.pi / 4), 0.0, 0.0, np.cos(np.pi / 4))  # 90 degrees about x
    f = np.array([block(1, 0.6, 0.0, Z + 0.125, q)])
    assert not predicates.upright(f)[0]
    lo, hi = predicates.aabbs(f)
    assert hi[0, 2] - lo[0, 2] == pytest.approx(0.25)
