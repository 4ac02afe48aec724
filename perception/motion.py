"""The gripper's moves in `perception.world`: simulated straight-line moves (guarded or not)
and the carry along its waypoints, and the free-space moves that take no simulated time
(the palm put at a pose, with or without the block it holds, the fingers set, the way home).

In the fast mode the UR10 is kinematic and touches nothing: the gripper alone is dragged
along, and the arm's joints follow it (IK) only where the arm is on view (a GUI or a
picture's copy of it); elsewhere the move home at the end of an action sets them. In the
full mode the arm is motor-controlled through its joints. Simulated time passes only
through the world's own `step` (which counts the simulated steps); every pybullet call
passes the world's client.
"""

from __future__ import annotations

import math

import numpy as np
import pybullet as pb

from perception import freespace, grasp
from perception.robot import DEFAULT_STEP, DOWN, FINGER_OPEN, Arm, steps_for


class Motion:
    """The moves of one world's gripper (`arm`), waiting at `home_palm` between actions.

    `step(n)` advances the world's simulation; `wake(bodies)` wakes sleeping blocks that a
    free-space move put elsewhere by hand (`perception.settle.Sleepers.wake`)."""

    def __init__(self, arm: Arm, config, home_palm, step, wake):
        self.arm = arm
        self.config = config
        self.home_palm = home_palm
        self._step = step
        self._wake = wake
        self._cid = dict(physicsClientId=arm.client)
        self._home_q = None  # the fast mode's home posture of the arm, once solved (`home`)

    # --- contacts ---------------------------------------------------------------------------
    def touching(self, other: int, link: int | None = None) -> bool:
        kwargs = {} if link is None else dict(linkIndexA=link)
        return len(pb.getContactPoints(self.arm.gripper, other, **kwargs, **self._cid)) > 0

    def touches_any(self, ignore=()) -> bool:
        """Does the gripper touch a block (`ignore` aside) or the table?"""
        arm = self.arm.ur10 if self.config.fidelity == "full" else None  # fast: not in this client
        return any(c[2] != arm and c[2] not in ignore for c in pb.getContactPoints(bodyA=self.arm.gripper, **self._cid))

    def sweep_clear(self, bodies, held: int | None, waypoints, exclude=()) -> bool:
        """Do the gripper and the block it holds (if any), carried along the palm `waypoints`,
        stay clear of every block's bounding box (`exclude` aside)? (perception.freespace)"""
        return freespace.sweep_clear(self.arm.client, self.arm.gripper, self.arm.palm_position(), bodies,
                                     held, waypoints, exclude)

    # --- simulated moves --------------------------------------------------------------------
    def move(self, start, goal, guarded: bool = False, speed: float | None = None, max_accel: float | None = None,
             ignore=()) -> bool:
        """Drive the palm along a straight line with a smooth (cosine) position profile.

        The duration is set by the average `speed`, or, with `max_accel`, by the profile's
        peak acceleration pi^2 d / (2 T^2). With `guarded`, stop as soon as the gripper
        touches anything but the bodies in `ignore`; returns False then.
        """
        start, goal = np.asarray(start, float), np.asarray(goal, float)
        distance = float(np.linalg.norm(goal - start))
        if max_accel is not None:
            duration = np.pi * np.sqrt(distance / (2.0 * max_accel))
        else:
            duration = distance / (self.config.speed if speed is None else speed)
        n = max(2, int(np.ceil(duration / self.config.time_step)))
        fast = self.config.fidelity == "fast"
        # The fast mode's arm is kinematic and touches nothing: its joints follow the palm (IK at
        # a few waypoints) only where it is shown (a GUI or a picture's copy of the arm); else
        # the free-space move home at the end of the action sets them.
        q_every = (max(1, n // 4) if self.shown() else 0) if fast else 1
        for k in range(1, n + 1):
            s = 0.5 - 0.5 * math.cos(math.pi * k / n)
            target = start + s * (goal - start)
            q = self.arm.ik(target) if q_every and (k % q_every == 0 or k == n) else None
            self.arm.command_palm(target, q)
            self._step()
            if guarded and self.touches_any(ignore):
                return False
        if not fast:  # let the motor-controlled arm catch up with the last target
            for _ in range(60):
                self._step()
                if np.linalg.norm(self.arm.palm_position() - goal) < 2e-3:
                    break
        return True

    def carry(self, path, moving) -> None:
        """Drive the palm along the carry's waypoints (simulated), gently. The last segment, the
        descent to the hover pose, is guarded: it stops where the gripper first touches
        anything new (neither what it carries, `moving`, nor what touched it already), e.g. a
        stack beside the target that the fingers reach over, and holds there rather than
        pressing into it."""
        last = len(path) - 2
        for k, (a, b) in enumerate(zip(path[:-1], path[1:])):
            guarded = k == last and float(np.linalg.norm(np.subtract(a, b))) > 1e-6
            ignore = set(moving)
            if guarded:
                ignore |= {c[2] for c in pb.getContactPoints(bodyA=self.arm.gripper, **self._cid)}
            if not self.move(a, b, max_accel=self.config.gentle_accel, guarded=guarded, ignore=ignore):
                # Stop there and hold, not pressing on: the palm backs off by the depth the gripper
                # went into what it touched during the step that found the contact.
                depth = min([c[8] for c in pb.getContactPoints(bodyA=self.arm.gripper, **self._cid)
                             if c[2] not in ignore], default=0.0)
                self.arm.command_palm(self.arm.palm_position() + (0.0, 0.0, max(0.0, -depth)))
        self._step(steps_for(4 * DEFAULT_STEP, self.config.time_step))

    # --- free-space moves (no simulated time, unless said) ----------------------------------
    def shown(self) -> bool:
        """Is the arm on view (a GUI, or the fast mode's picture copy of it)?"""
        return self.config.gui or self.arm.visual_ur10 is not None

    def put_palm(self, palm_position) -> None:
        """Place the gripper (and the arm) at a pose instantly (`Arm.teleport_palm`): free-space
        moves only. The fast mode's kinematic arm touches nothing, so where it is not on view its
        joints are left for the move home at the end of the action to set (no IK here)."""
        if self.config.fidelity != "fast" or self.shown():
            self.arm.teleport_palm(palm_position)
            return
        cid = self._cid
        pb.resetBasePositionAndOrientation(self.arm.gripper, palm_position, DOWN, **cid)
        pb.resetBaseVelocity(self.arm.gripper, (0, 0, 0), (0, 0, 0), **cid)
        self.arm.command_palm(palm_position)

    def teleport_holding(self, held: int | None, palm_position) -> None:
        """Free-space move of the gripper and (if any) the block it holds, in no time (then two
        simulated steps)."""
        cid = self._cid
        if held is not None:
            rel_pos, rel_orn = grasp.relative_to_palm(self.arm.client, self.arm.gripper, held)
        self.put_palm(palm_position)
        if held is not None:
            palm_orn = pb.getBasePositionAndOrientation(self.arm.gripper, **cid)[1]
            new_pos, new_orn = pb.multiplyTransforms(palm_position, palm_orn, rel_pos, rel_orn)
            pb.resetBasePositionAndOrientation(held, new_pos, new_orn, **cid)
            pb.resetBaseVelocity(held, (0, 0, 0), (0, 0, 0), **cid)
            self._wake([held])
        self._step(steps_for(2 * DEFAULT_STEP, self.config.time_step))

    def set_finger_joints(self, opening: float) -> None:
        """Put both fingers at `opening` in no time (a free-space move of the fingers)."""
        for f in (0, 1):
            pb.resetJointState(self.arm.gripper, f, opening, **self._cid)

    def home(self) -> None:
        """Open the fingers and put the gripper (and the arm) at its waiting pose, a free-space
        move (`Arm.reset_home`). The fast mode's kinematic arm takes the same posture there every
        time (IK from the same start), so its IK is solved once per world."""
        arm = self.arm
        if self.config.fidelity != "fast" or self._home_q is None:
            arm.reset_home(self.home_palm)
            if self.config.fidelity == "fast":
                self._home_q = [pb.getJointState(arm.ur10, j, physicsClientId=arm.arm_client)[0] for j in arm.joints]
            return
        arm.set_arm_joints(self._home_q)
        arm.set_fingers(FINGER_OPEN)
        self.set_finger_joints(FINGER_OPEN)
        cid = self._cid
        pb.resetBasePositionAndOrientation(arm.gripper, self.home_palm, DOWN, **cid)
        pb.resetBaseVelocity(arm.gripper, (0, 0, 0), (0, 0, 0), **cid)
        arm.command_palm(self.home_palm, self._home_q)
