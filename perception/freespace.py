"""The fast mode's free-space checks (`perception.world`): whether the volume the gripper
(and the block it holds) sweeps along a move meets another block's bounding box, the highest
surface under a footprint, and the carry's waypoints. Pure queries of one pybullet client:
nothing moves."""

from __future__ import annotations

import numpy as np
import pybullet as pb

from perception.layouts import TABLE_TOP_Z
from perception.robot import FINGER_HALF, FINGER_OPEN, PALM_HALF


def top_under(client: int, bodies, xy, half_xy, exclude=()) -> float:
    """Highest surface z among `bodies` whose footprint overlaps the box at xy."""
    cid = dict(physicsClientId=client)
    top = TABLE_TOP_Z
    lo, hi = np.asarray(xy) - half_xy, np.asarray(xy) + half_xy
    for body in bodies:
        if body in exclude:
            continue
        amin, amax = pb.getAABB(body, **cid)
        if amin[0] < hi[0] and amax[0] > lo[0] and amin[1] < hi[1] and amax[1] > lo[1]:
            top = max(top, amax[2])
    return top


def path_clear(client: int, bodies, palm_from, palm_to) -> bool:
    """No AABB of `bodies` meets the volume the open gripper sweeps from one pose to the other."""
    cid = dict(physicsClientId=client)
    lo_z = min(palm_from[2], palm_to[2]) - PALM_HALF[2] - 2 * FINGER_HALF[2]
    hi_z = max(palm_from[2], palm_to[2]) + PALM_HALF[2]
    x, y = palm_to[0], palm_to[1]
    boxes = [  # (min xyz, max xyz): the two finger columns and the palm column
        ((x + s * FINGER_OPEN - FINGER_HALF[0], y - FINGER_HALF[1], lo_z),
         (x + s * FINGER_OPEN + FINGER_HALF[0], y + FINGER_HALF[1], hi_z))
        for s in (-1.0, 1.0)
    ]
    boxes.append(((x - PALM_HALF[0], y - PALM_HALF[1], lo_z + 2 * FINGER_HALF[2]), (x + PALM_HALF[0], y + PALM_HALF[1], hi_z)))
    for body in bodies:
        amin, amax = pb.getAABB(body, **cid)
        for bmin, bmax in boxes:
            if all(amin[k] < bmax[k] - 1e-3 and amax[k] > bmin[k] + 1e-3 for k in range(3)):
                return False
    return True


def finger_span_clear(client: int, bodies, palm) -> bool:
    """Does the box between the open fingers of a gripper with its palm at `palm` (both
    fingers and the gap between them, from the palm down to the fingertips: what the fingers
    sweep when they close from open, or open from closed) meet no block's bounding box by more
    than 1 mm?"""
    cid = dict(physicsClientId=client)
    x, y, z = (float(v) for v in palm)
    half_x = FINGER_OPEN + FINGER_HALF[0]
    lo = (x - half_x, y - FINGER_HALF[1], z - PALM_HALF[2] - 2 * FINGER_HALF[2])
    hi = (x + half_x, y + FINGER_HALF[1], z - PALM_HALF[2])
    for body in bodies:
        amin, amax = pb.getAABB(body, **cid)
        if all(amin[k] < hi[k] - 1e-3 and amax[k] > lo[k] + 1e-3 for k in range(3)):
            return False
    return True


def sweep_clear(client: int, gripper: int, palm, bodies, held: int | None, waypoints, exclude=()) -> bool:
    """Does the gripper (palm and both fingers, at their present opening; its palm now at
    `palm`) and the block it holds (if any), carried with the palm along the straight
    segments between the palm `waypoints`, stay clear of the bounding box of every one of
    `bodies` (`exclude` aside)?

    Each part's bounding box now, relative to the palm, is swept along each segment: the
    box spanning it at both ends of the segment (exact for the vertical segments, a
    little conservative for the horizontal one), the last waypoint (the hover pose)
    included. Boxes that meet by less than 1 mm (resting contacts) do not count.
    """
    cid = dict(physicsClientId=client)
    px, py, pz = (float(v) for v in palm)
    parts = [pb.getAABB(gripper, link, **cid) for link in (-1, 0, 1)]
    if held is not None:
        parts.append(pb.getAABB(held, **cid))
    parts = [((lo[0] - px, lo[1] - py, lo[2] - pz), (hi[0] - px, hi[1] - py, hi[2] - pz)) for lo, hi in parts]
    others = []
    for body in bodies:
        if body not in exclude:
            lo, hi = pb.getAABB(body, **cid)
            others.append(((lo[0] + 1e-3, lo[1] + 1e-3, lo[2] + 1e-3), (hi[0] - 1e-3, hi[1] - 1e-3, hi[2] - 1e-3)))
    points = [tuple(float(v) for v in p) for p in waypoints]
    for a, b in zip(points[:-1], points[1:]):
        seg_lo = (min(a[0], b[0]), min(a[1], b[1]), min(a[2], b[2]))
        seg_hi = (max(a[0], b[0]), max(a[1], b[1]), max(a[2], b[2]))
        for rel_lo, rel_hi in parts:
            s_lo = (seg_lo[0] + rel_lo[0], seg_lo[1] + rel_lo[1], seg_lo[2] + rel_lo[2])
            s_hi = (seg_hi[0] + rel_hi[0], seg_hi[1] + rel_hi[1], seg_hi[2] + rel_hi[2])
            for lo, hi in others:
                if (lo[0] < s_hi[0] and lo[1] < s_hi[1] and lo[2] < s_hi[2]
                        and hi[0] > s_lo[0] and hi[1] > s_lo[1] and hi[2] > s_lo[2]):
                    return False
    return True


def carry_path(client: int, bodies, held: int, riders, start, hover) -> list:
    """Palm waypoints of the carry: up to a height where what moves (`held` and `riders`)
    clears every other stack of `bodies` by 3 cm (if higher than the palm is), across, and
    down to the hover pose."""
    cid = dict(physicsClientId=client)
    moving = {held, *riders}
    tallest = max([pb.getAABB(b, **cid)[1][2] for b in bodies if b not in moving], default=TABLE_TOP_Z)
    lowest_moving = min(pb.getAABB(b, **cid)[0][2] for b in moving)
    palm_z = np.asarray(start)[2]
    safe_z = max(palm_z, palm_z + (tallest + 0.03 - lowest_moving), hover[2])
    above_target = np.array((hover[0], hover[1], safe_z))
    path = [start]
    if safe_z > palm_z + 1e-6:
        path.append(np.array((start[0], start[1], safe_z)))
    return [*path, above_target, hover]
