"""The UR10 arm and its two-finger gripper.

The UR10 model comes from the `example-robot-data` package (ur10_robot.urdf and its meshes,
read offline from site-packages). Its URDF names meshes with `package://` URIs, which
pybullet cannot resolve, so the file is rewritten once with absolute paths into a cache
folder.

The gripper is a small multibody of its own (a palm and two prismatic fingers). How it is
held depends on the fidelity:

- `fast`: the palm hangs from a user constraint fixed to the world, and moving the
  constraint's pivot drags it along a waypoint path. The palm therefore moves with real
  velocities and pushes whatever it touches. The UR10's joints are set kinematically from
  inverse kinematics so that its flange follows the palm (at every waypoint), and its links
  do not collide: in this mode only the gripper touches the blocks.
- `full`: the palm is fixed to the UR10's `tool0` flange, the arm's six joints are
  motor-controlled (position control with the URDF's effort limits) towards IK targets,
  and every arm link collides with the blocks.
"""

from __future__ import annotations

import functools
import hashlib
import pathlib
import sysconfig
import tempfile

import numpy as np
import pybullet as pb

ARM_JOINTS = (
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
)
# A comfortable elbow-up posture above the table, used as IK rest pose.
HOME_JOINTS = (0.0, -1.9, 1.9, -1.57, -1.57, 0.0)

PALM_HALF = (0.03, 0.05, 0.01)  # palm box half extents (m)
FINGER_HALF = (0.006, 0.012, 0.06)  # finger box half extents (m): 12 cm long, 1.2 cm thick
FINGER_OPEN = 0.045  # finger travel from the centre when open: 9 cm between the fingers
# Downward-pointing gripper: palm z axis points down (fingers hang below the palm).
DOWN = pb.getQuaternionFromEuler((np.pi, 0.0, 0.0))
DEFAULT_STEP = 1.0 / 120.0  # the time step (s) the gains and durations below were tuned at
# The fingers' position gain at DEFAULT_STEP: pybullet's motor closes this share of the error per
# step, so the gain is scaled with the step for the fingers to close at the same rate in time (at
# most 1, the whole error in one step, which a 1/60 s step reaches).
FINGER_GAIN = 0.5


def steps_for(seconds: float, time_step: float) -> int:
    """Simulation steps (at least 1) that last `seconds`."""
    return max(1, int(round(seconds / time_step)))


def _share_dir() -> pathlib.Path:
    for key in ("purelib", "platlib"):
        share = pathlib.Path(sysconfig.get_paths()[key]) / "cmeel.prefix" / "share"
        if (share / "example-robot-data").is_dir():
            return share
    raise FileNotFoundError(
        "example-robot-data is not installed (pip install example-robot-data): it ships the UR10 model"
    )


@functools.lru_cache(maxsize=1)
def ur10_urdf_path() -> str:
    """Path of a copy of ur10_robot.urdf whose mesh URIs are absolute paths."""
    share = _share_dir()
    src = share / "example-robot-data" / "robots" / "ur_description" / "urdf" / "ur10_robot.urdf"
    text = src.read_text().replace("package://", str(share) + "/")
    cache = pathlib.Path(tempfile.gettempdir()) / "reldeepsym-urdf"
    cache.mkdir(exist_ok=True)
    # A stable name per installation (str hashes change between processes).
    dst = cache / f"ur10_robot_{hashlib.sha1(str(share).encode()).hexdigest()[:12]}.urdf"
    if not dst.exists() or dst.read_text() != text:
        tmp = dst.with_suffix(f".{np.random.default_rng().integers(1 << 30)}.tmp")
        tmp.write_text(text)
        tmp.replace(dst)
    return str(dst)


class Arm:
    """UR10 + gripper. Every pybullet call passes physicsClientId."""

    def __init__(self, client: int, base_position, fidelity: str, time_step: float = DEFAULT_STEP):
        self.client = client
        self.fidelity = fidelity
        self.finger_gain = min(1.0, FINGER_GAIN * time_step / DEFAULT_STEP)
        self.base_position = tuple(base_position)
        cid = dict(physicsClientId=client)
        # Fast mode: the kinematic arm lives in a client of its own (IK and FK only), since
        # a multibody in the physics client costs about 30 us per step even when nothing
        # touches it. A visual copy joins the physics client only for rendering.
        self.arm_client = pb.connect(pb.DIRECT) if fidelity == "fast" else client
        self.ur10 = pb.loadURDF(
            ur10_urdf_path(), basePosition=base_position, useFixedBase=True, physicsClientId=self.arm_client
        )
        acid = dict(physicsClientId=self.arm_client)
        names = {
            pb.getJointInfo(self.ur10, j, **acid)[1].decode(): j
            for j in range(pb.getNumJoints(self.ur10, **acid))
        }
        self.joints = [names[n] for n in ARM_JOINTS]
        self.tool = names["wrist_3_link-tool0_fixed_joint"]
        self.max_forces = [pb.getJointInfo(self.ur10, j, **acid)[10] for j in self.joints]
        for j, q in zip(self.joints, HOME_JOINTS):
            pb.resetJointState(self.ur10, j, q, **acid)
        self.visual_ur10 = None  # fast mode's visual copy in the physics client, once rendered

        palm_col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=PALM_HALF, **cid)
        palm_vis = pb.createVisualShape(
            pb.GEOM_BOX, halfExtents=PALM_HALF, rgbaColor=(0.2, 0.2, 0.2, 1), **cid
        )
        finger_col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=FINGER_HALF, **cid)
        finger_vis = pb.createVisualShape(
            pb.GEOM_BOX, halfExtents=FINGER_HALF, rgbaColor=(0.4, 0.4, 0.4, 1), **cid
        )
        # Finger frames in the palm frame (palm z points down, towards the fingertips).
        finger_z = PALM_HALF[2] + FINGER_HALF[2]
        start = self.flange_pose()[0]
        self.gripper = pb.createMultiBody(
            baseMass=0.5,
            baseCollisionShapeIndex=palm_col,
            baseVisualShapeIndex=palm_vis,
            basePosition=start,
            baseOrientation=DOWN,
            linkMasses=[0.05, 0.05],
            linkCollisionShapeIndices=[finger_col, finger_col],
            linkVisualShapeIndices=[finger_vis, finger_vis],
            linkPositions=[(0, 0, finger_z), (0, 0, finger_z)],
            linkOrientations=[(0, 0, 0, 1), (0, 0, 0, 1)],
            linkInertialFramePositions=[(0, 0, 0), (0, 0, 0)],
            linkInertialFrameOrientations=[(0, 0, 0, 1), (0, 0, 0, 1)],
            linkParentIndices=[0, 0],
            linkJointTypes=[pb.JOINT_PRISMATIC, pb.JOINT_PRISMATIC],
            linkJointAxis=[(1, 0, 0), (-1, 0, 0)],
            **cid,
        )
        for f in (0, 1):
            pb.changeDynamics(self.gripper, f, lateralFriction=1.0, **cid)
            pb.resetJointState(self.gripper, f, FINGER_OPEN, **cid)
        pb.changeDynamics(self.gripper, -1, linearDamping=0.0, angularDamping=0.0, **cid)
        if fidelity == "fast":
            self.mount = pb.createConstraint(
                self.gripper, -1, -1, -1, pb.JOINT_FIXED, (0, 0, 0), (0, 0, 0), start, (0, 0, 0, 1), DOWN, **cid
            )
            pb.changeConstraint(self.mount, maxForce=2000, **cid)
        else:
            # Palm centre sits PALM_HALF[2] beyond the flange, along the flange's z axis.
            self.mount = pb.createConstraint(
                self.ur10, self.tool, self.gripper, -1, pb.JOINT_FIXED, (0, 0, 0),
                (0, 0, PALM_HALF[2]), (0, 0, 0), (0, 0, 0, 1), (0, 0, 0, 1), **cid
            )
            pb.changeConstraint(self.mount, maxForce=5000, **cid)
            # The palm is bolted to the flange: the two never collide with each other.
            for arm_link in range(-1, pb.getNumJoints(self.ur10, **cid)):
                for gripper_link in (-1, 0, 1):
                    pb.setCollisionFilterPair(self.ur10, self.gripper, arm_link, gripper_link, 0, **cid)
        self.finger_target = FINGER_OPEN
        self.set_fingers(FINGER_OPEN)

    # --- kinematics -------------------------------------------------------------------
    def flange_pose(self):
        state = pb.getLinkState(self.ur10, self.tool, computeForwardKinematics=True, physicsClientId=self.arm_client)
        return np.array(state[4]), np.array(state[5])

    def palm_position(self) -> np.ndarray:
        return np.array(pb.getBasePositionAndOrientation(self.gripper, physicsClientId=self.client)[0])

    def ik(self, palm_position) -> list[float]:
        """Joint angles that put the palm centre at `palm_position`, gripper pointing down."""
        flange = np.asarray(palm_position) + np.array((0.0, 0.0, PALM_HALF[2]))
        solution = pb.calculateInverseKinematics(
            self.ur10, self.tool, flange, DOWN,
            restPoses=list(HOME_JOINTS),
            maxNumIterations=50, residualThreshold=1e-4, physicsClientId=self.arm_client,
        )
        return list(solution[:6])

    def set_arm_joints(self, q) -> None:
        for j, angle in zip(self.joints, q):
            pb.resetJointState(self.ur10, j, angle, physicsClientId=self.arm_client)
            if self.visual_ur10 is not None:
                pb.resetJointState(self.visual_ur10, j, angle, physicsClientId=self.client)

    def show_arm(self) -> None:
        """Fast mode: put a non-colliding copy of the arm in the physics client, for pictures."""
        if self.fidelity != "fast" or self.visual_ur10 is not None:
            return
        cid = dict(physicsClientId=self.client)
        self.visual_ur10 = pb.loadURDF(ur10_urdf_path(), basePosition=self.base_position, useFixedBase=True, **cid)
        for link in range(-1, pb.getNumJoints(self.visual_ur10, **cid)):
            pb.setCollisionFilterGroupMask(self.visual_ur10, link, 0, 0, **cid)
        for j in self.joints:
            angle = pb.getJointState(self.ur10, j, physicsClientId=self.arm_client)[0]
            pb.resetJointState(self.visual_ur10, j, angle, **cid)

    def hide_arm(self) -> None:
        """Remove the picture copy again: a body left in the physics client changes how the
        world steps (an extra multibody in the solver and in the bounding-box checks)."""
        if self.visual_ur10 is not None:
            pb.removeBody(self.visual_ur10, physicsClientId=self.client)
            self.visual_ur10 = None

    def close(self) -> None:
        if self.arm_client != self.client and pb.isConnected(self.arm_client):
            pb.disconnect(self.arm_client)

    # --- commands (take effect at the next stepSimulation) ------------------------------
    def command_palm(self, palm_position, q=None) -> None:
        """Drive the palm towards `palm_position`; `q` is the IK solution if known."""
        if self.fidelity == "fast":
            pb.changeConstraint(
                self.mount, jointChildPivot=tuple(palm_position), jointChildFrameOrientation=DOWN,
                maxForce=2000, physicsClientId=self.client,
            )
            if q is not None:
                self.set_arm_joints(q)
        else:
            q = self.ik(palm_position) if q is None else q
            pb.setJointMotorControlArray(
                self.ur10, self.joints, pb.POSITION_CONTROL, targetPositions=q,
                forces=self.max_forces, positionGains=[0.3] * 6, physicsClientId=self.client,
            )

    def teleport_palm(self, palm_position) -> None:
        """Place the empty gripper (and the arm) at a pose instantly: free-space moves only."""
        q = self.ik(palm_position)
        self.set_arm_joints(q)
        if self.fidelity == "fast":
            pb.resetBasePositionAndOrientation(self.gripper, palm_position, DOWN, physicsClientId=self.client)
        else:
            flange, orn = self.flange_pose()
            pos, _ = pb.multiplyTransforms(flange, orn, (0, 0, PALM_HALF[2]), (0, 0, 0, 1))
            pb.resetBasePositionAndOrientation(self.gripper, pos, orn, physicsClientId=self.client)
            pb.setJointMotorControlArray(
                self.ur10, self.joints, pb.POSITION_CONTROL, targetPositions=q,
                forces=self.max_forces, physicsClientId=self.client,
            )
        pb.resetBaseVelocity(self.gripper, (0, 0, 0), (0, 0, 0), physicsClientId=self.client)
        self.command_palm(palm_position, q)

    def set_fingers(self, opening: float, force: float = 40.0) -> None:
        self.finger_target = opening
        pb.setJointMotorControlArray(
            self.gripper, [0, 1], pb.POSITION_CONTROL, targetPositions=[opening, opening],
            forces=[force, force], positionGains=[self.finger_gain] * 2, physicsClientId=self.client,
        )

    def reset_home(self, palm_position) -> None:
        """Open the fingers and put the gripper at its waiting pose (a free-space move)."""
        self.set_arm_joints(HOME_JOINTS)
        self.set_fingers(FINGER_OPEN)
        for f in (0, 1):
            pb.resetJointState(self.gripper, f, FINGER_OPEN, physicsClientId=self.client)
        self.teleport_palm(palm_position)
