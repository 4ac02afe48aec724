"""Where blocks go on the table: the table's and the blocks' geometry, the random scenes
(`sample_layout`: blocks side by side; `sample_piles`: random piles) and the table
placement's target (`free_table_spot`: the free spot nearest to a block's place).

Positions are metres in the world frame; the table top is at z = TABLE_TOP_Z.
"""

from __future__ import annotations

import numpy as np
import pybullet as pb

TABLE_TOP_Z = 0.70
TABLE_CENTER_XY = (0.70, 0.0)
TABLE_HALF_XY = (0.55, 0.75)
# the table box's centre: it reaches 0.25 m further under the robot than TABLE_CENTER_XY
TABLE_BODY_XY = (TABLE_CENTER_XY[0] - 0.25, TABLE_CENTER_XY[1])
# Where random scenes place blocks (x range, y range), in front of the robot; scenes that do
# not fit there (e.g. 10 long blocks) and table placements may use the wider area.
WORKSPACE = ((0.50, 0.95), (-0.45, 0.45))
WIDE_WORKSPACE = ((0.45, 1.00), (-0.60, 0.60))

SHORT, LONG = 0, 1
TYPE_NAMES = ("short", "long")
BLOCK_HALF = {SHORT: (0.025, 0.025, 0.025), LONG: (0.025, 0.125, 0.025)}

TABLE_MARGIN = 0.03  # m: a table placement keeps at least this clear of every other block
TABLE_GRID = 0.01  # m: spacing of the candidate spots of a table placement
# m: how far a long block put on a short one reaches past it on each side, along y (the long
# blocks' axis). A table placement keeps this much more clear along y for each short block of
# the pair (the placed one and its neighbour), so that long blocks stacked on them later do
# not land on the neighbour, nor on each other.
LONG_REACH = BLOCK_HALF[LONG][1] - BLOCK_HALF[SHORT][1]


class TableFullError(ValueError):
    """No spot on the table is free for a table placement."""


def _short(half_xy) -> bool:
    """A footprint (half extents in x, y) shorter than a long block's, however it is turned."""
    return half_xy.max() < BLOCK_HALF[LONG][1] - 1e-3


def free_table_spot(client: int, bodies, index: int, exclude=(), origin=None,
                    margin: float = TABLE_MARGIN) -> np.ndarray:
    """(x, y) for the centre of block `bodies[index]` of pybullet client `client` on the
    table: of the spots on a TABLE_GRID grid over WIDE_WORKSPACE where its footprint (as it
    is oriented now) keeps `margin` clear of every other block's bounding box (blocks in
    `exclude` aside), the one nearest to `origin` (default: where the block is now); ties go
    to the lower x, then y. For each of the two blocks that is short, the clearance along y
    grows by LONG_REACH: a long block later put on a short one reaches that far past it. At
    `margin` alone it landed on the neighbour too and tilted (piles of 7+ blocks); with one
    LONG_REACH for a pair of short blocks, long blocks later put on both piles met, and the
    upper one rested on both piles (a pile of 10 traced: the same bridge after 8 replans).
    The footprint also keeps `margin` inside the table's far edge
    (WIDE_WORKSPACE reaches it: a block centred there hung half off the table and fell at the
    next touch). Deterministic; TableFullError when no spot is free."""
    cid = dict(physicsClientId=client)
    body = bodies[index]
    amin, amax = pb.getAABB(body, **cid)
    half = 0.5 * (np.array(amax[:2]) - np.array(amin[:2]))
    here = 0.5 * (np.array(amin[:2]) + np.array(amax[:2])) if origin is None else np.asarray(origin, float)[:2]
    (x0, x1), (y0, y1) = WIDE_WORKSPACE
    far_edge = TABLE_BODY_XY[0] + TABLE_HALF_XY[0]
    xs = np.arange(x0, min(x1, far_edge - half[0] - margin) + 1e-9, TABLE_GRID)
    ys = np.arange(y0 + half[1], y1 - half[1] + 1e-9, TABLE_GRID)
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    spots = np.stack([gx.ravel(), gy.ravel()], axis=1)  # (G, 2)
    free = np.ones(len(spots), bool)
    skip = set(exclude) | {body}
    for other in bodies:
        if other in skip:
            continue
        omin, omax = pb.getAABB(other, **cid)
        lo, hi = np.array(omin[:2]) - half - margin, np.array(omax[:2]) + half + margin
        # a long block may later go on each short one of the two
        reach = LONG_REACH * (int(_short(half)) + int(_short(0.5 * (np.array(omax[:2]) - np.array(omin[:2])))))
        lo[1], hi[1] = lo[1] - reach, hi[1] + reach
        free &= ~np.all((spots > lo) & (spots < hi), axis=1)
    if not free.any():
        raise TableFullError(f"no free spot on the table for o{index} (every spot is within {margin * 100:.0f} cm "
                             "of a block, or of a short block's long-block reach)")
    spots = spots[free]
    d = np.round(np.linalg.norm(spots - here, axis=1), 6)
    best = np.lexsort((spots[:, 1], spots[:, 0], d))[0]
    return spots[best]


def sample_piles(types, rng: np.random.Generator, p_new: float = 0.3, max_tries: int = 100) -> np.ndarray:
    """Random piles: the first block starts a pile; each later block starts a new pile with
    probability `p_new`, else goes on top of a uniformly chosen pile, centred on its top
    block (1 mm of air per level, so nothing overlaps before settling). The piles' bases are
    laid out on the table like `sample_layout`'s blocks, as wide as their widest block.
    -> base positions (N, 3) in the order of `types`."""
    types = [int(t) for t in types]
    for _ in range(max_tries):
        piles: list[list[int]] = []
        for i in range(len(types)):
            if not piles or rng.random() < p_new:
                piles.append([i])
            else:
                piles[int(rng.integers(len(piles)))].append(i)
        widest = [LONG if any(types[i] == LONG for i in pile) else SHORT for pile in piles]
        try:
            bases = sample_layout(widest, rng)
        except ValueError:
            continue
        positions = np.zeros((len(types), 3))
        for pile, base in zip(piles, bases):
            z = TABLE_TOP_Z
            for i in pile:
                half = BLOCK_HALF[types[i]][2]
                positions[i] = (base[0], base[1], z + half)
                z += 2 * half + 0.001
        return positions
    raise ValueError(f"{len(types)} blocks in piles do not fit on the table workspace")


def sample_layout(types, rng: np.random.Generator, max_tries: int = 2000) -> np.ndarray:
    """Random non-overlapping base positions (on the table top) for blocks of `types`, in
    WORKSPACE, or where they do not fit there, in WIDE_WORKSPACE (the same generator goes
    on, so every scene that fits in WORKSPACE is what it always was)."""
    try:
        return _layout(types, rng, WORKSPACE, max_tries)
    except ValueError:
        return _layout(types, rng, WIDE_WORKSPACE, max_tries)


def _layout(types, rng: np.random.Generator, area, max_tries: int) -> np.ndarray:
    positions: list[np.ndarray] = []
    margin = 0.04
    for kind in types:
        half = np.array(BLOCK_HALF[int(kind)])
        for _ in range(max_tries):
            x = rng.uniform(area[0][0], area[0][1])
            y = rng.uniform(area[1][0] + half[1], area[1][1] - half[1])
            ok = all(
                abs(x - p[0]) > half[0] + h[0] + margin or abs(y - p[1]) > half[1] + h[1] + margin
                for p, h in positions
            )
            if ok:
                positions.append((np.array((x, y, TABLE_TOP_Z + half[2])), half))
                break
        else:
            raise ValueError(f"{len(types)} blocks do not fit on the table workspace")
    return np.array([p for p, _ in positions])
