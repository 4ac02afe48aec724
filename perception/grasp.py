"""The grasp of `perception.world`: a grasped block is fixed to the palm by a rigid
constraint, with the finger contacts switched off while it is held, and the contact query
that tells whether anything but the fingers and its support touches it."""

from __future__ import annotations

import numpy as np
import pybullet as pb


def attach(client: int, arm, held: int) -> int:
    """Fix the held block to the palm of `arm` (perception.robot.Arm) in its current relative
    pose -> the constraint id."""
    cid = dict(physicsClientId=client)
    rel_pos, rel_orn = relative_to_palm(client, arm.gripper, held)
    grip = pb.createConstraint(
        arm.gripper, -1, held, -1, pb.JOINT_FIXED, (0, 0, 0), rel_pos, (0, 0, 0), rel_orn, **cid
    )
    pb.changeConstraint(grip, maxForce=200, **cid)
    # The grip is rigid, so the fingers and the held block cannot move relative to each
    # other: their contacts would only be extra work for the solver.
    finger_contacts(client, arm.gripper, held, enabled=False)
    # Without those contacts the fingers would close into the block: hold them where they stopped.
    stopped = [pb.getJointState(arm.gripper, f, **cid)[0] for f in (0, 1)]
    arm.set_fingers(float(np.mean(stopped)))
    return grip


def finger_contacts(client: int, gripper: int, body: int, enabled: bool) -> None:
    """Switch the contacts between the gripper (palm and both fingers) and `body` on or off."""
    for link in (-1, 0, 1):
        pb.setCollisionFilterPair(gripper, body, link, -1, int(enabled), physicsClientId=client)


def relative_to_palm(client: int, gripper: int, body: int):
    """The pose of `body` in the frame of the gripper's base (the palm)."""
    palm_pos, palm_orn = pb.getBasePositionAndOrientation(gripper, physicsClientId=client)
    obj_pos, obj_orn = pb.getBasePositionAndOrientation(body, physicsClientId=client)
    inv_pos, inv_orn = pb.invertTransform(palm_pos, palm_orn)
    return pb.multiplyTransforms(inv_pos, inv_orn, obj_pos, obj_orn)


def held_alone(client: int, gripper: int, table: int, held: int) -> bool:
    """True if nothing but the fingers and what it stands on touches the held block."""
    cid = dict(physicsClientId=client)
    bottom = pb.getAABB(held, **cid)[0][2]
    for contact in pb.getContactPoints(bodyA=held, **cid):
        other = contact[2]
        if other in (gripper, table):
            continue
        if pb.getAABB(other, **cid)[1][2] > bottom + 0.005:  # not merely underneath
            return False
    for contact in pb.getContactPoints(bodyA=gripper, **cid):
        if contact[2] != held:
            return False
    return True
