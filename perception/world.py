"""The tabletop world: a UR10 on a table with short and long blocks, and the paper's action.

One `TabletopWorld` owns one pybullet client (DIRECT unless `gui=True`). The blocks are
always dynamic; what moves when a block is lifted or released is what the physics engine
computes. The action is the paper's single pick-and-place skill:

    grasp object i at its centre or 7.5 cm to the left/right of it (along y),
    lift it, carry it, release it above object j at j's centre or 7.5 cm left/right of it.

Phases of one action and what is measured:

1. approach: the open gripper is placed above the grasp point, clear of every object
   (a free-space move), then descends with a guarded move: it stops early if a finger or
   the palm touches anything (and the grasp may then fail). In the fast mode the descent is
   instantaneous when the open gripper's swept volume meets no object's bounding box.
2. grasp: the fingers close until they stop. The grasp succeeds only if both fingers touch
   the commanded object; the object is then fixed to the palm (a rigid constraint, as a
   firm grip would hold it). In the fast mode fingers that close on nothing (no object's
   bounding box in the box between the open fingers) close instantly and the grasp fails.
3. lift: the palm rises `lift_height`; blocks resting on the grasped one ride along or
   slide off as friction decides. `effect[:, :3]` = position change over this phase.
   In the fast mode the lift is instantaneous when nothing but the fingers and its support
   touches the held block (or the grasp failed) and the volume swept by the gripper (palm
   and both fingers, as they are) and the held block meets no other block's bounding box;
   otherwise (e.g. failed fingers closed on a neighbour) it is simulated, as always in the
   full mode.
   The table placement (`Action.put_down`, ours) is the same skill with another target: the
   free table spot nearest to the block's own place (`free_table_spot`).
4. carry: up to a safe height, across, down to the hover pose above the target: the held
   block's bottom `hover_gap` above the highest object under it. In the fast mode this
   free-space move is instantaneous when nothing rides on the held block and the boxes
   swept by the gripper (palm and fingers, which reach beyond the held block's footprint)
   and the held block along the three segments, the hover pose included, meet no other
   block's bounding box; otherwise, and always in the full mode, it is simulated. The
   simulated descent to the hover pose is guarded: it stops (and the block is released
   there) where the gripper first touches something new, e.g. the top of a stack beside
   the target that the fingers reach over, and backs off by the depth it went in during
   that step, so that the opening fingers do not drag what they rest on. `carry` = palm
   displacement from the end of the lift to the commanded hover pose.
5. release: the fingers open, the gripper retracts (the full mode rises 8 cm first; then,
   in both modes, it is put back home), the blocks settle. In the fast mode an empty
   gripper that touched nothing (fingers closed on nothing, every move teleported) and
   whose fingers open on nothing leaves the scene as it was: nothing is simulated unless
   something still moves.
   `effect[:, 3:]` = position change from the hover pose to the settled state.

The two fidelities (`WorldConfig.fidelity`):

- fast: the gripper alone is dragged by a constraint along waypoint paths (the UR10 is
  kinematic and touches nothing); free-space moves whose path is clear are instantaneous.
  Blocks found at rest by a settle are put to sleep (`WorldConfig.sleep_at_rest`): the
  solver skips them, and they stay exactly where they are, until something awake touches
  them (which wakes them in the same step) or they are moved by hand between actions
  (`execute` and `settle` wake those).
- full: every contact phase (the approach's descent, grasp, lift, carry, release and the
  first 8 cm of the retreat) is motor-controlled through the UR10's joints and simulated,
  every arm link colliding; the free-space moves before the approach (to above the grasp
  point) and back home are teleports, in both modes.

`StepResult.simulated` names the moves ("approach", "lift", "carry") that were simulated
rather than teleported in one action.

The engine sorts its overlapping pairs every step, so the solver meets the contacts in an
order that does not depend on the world's history: the same scene placed again and the same
action give the same numbers in a fresh world and in a used one.

Positions are metres in the world frame; the table top is at z = TABLE_TOP_Z. The table's
and the blocks' geometry, the random scenes and the table placement's spot are in
perception.layouts, the action in perception.action (both importable from here as well);
the fast mode's free-space checks in perception.freespace, the grip in perception.grasp,
the gripper's moves (simulated and free-space) in perception.motion, and the settling and
the fast mode's sleeping blocks in perception.settle.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pybullet as pb

from perception import freespace, grasp, layouts
from perception.action import OFFSET, Action  # noqa: F401 - also imported from here
from perception.freespace import carry_path, path_clear, top_under
from perception.layouts import (BLOCK_HALF, LONG, SHORT, TABLE_BODY_XY, TABLE_CENTER_XY, TABLE_GRID,  # noqa: F401
                                TABLE_HALF_XY, TABLE_MARGIN, TABLE_TOP_Z, TYPE_NAMES, WIDE_WORKSPACE,
                                WORKSPACE, TableFullError, sample_layout, sample_piles)
from perception.motion import Motion
from perception.robot import DEFAULT_STEP, FINGER_HALF, FINGER_OPEN, PALM_HALF, Arm, steps_for
from perception.settle import Sleepers, max_speed, until_calm, until_rest

ROBOT_BASE = (0.0, 0.0, TABLE_TOP_Z)
HOME_PALM = (0.45, 0.0, TABLE_TOP_Z + 0.45)  # where the gripper waits between actions

BLOCK_MASS = 0.1

FEATURES = ("short", "long", "x", "y", "z", "qx", "qy", "qz", "qw")
N_FEATURES = len(FEATURES)
MAX_OBJECTS = 10
FIDELITIES = ("fast", "full")  # WorldConfig.fidelity (see the module docstring)
CHECK_EVERY = 4 * DEFAULT_STEP  # seconds between the settles' speed checks


@dataclass(frozen=True)
class WorldConfig:
    # "fast": kinematic arm, dragged gripper, clear free-space moves teleported; "full":
    # motor-controlled arm through every contact phase (see the module docstring).
    fidelity: str = "fast"
    gui: bool = False
    # The fast mode's durations are in seconds (the fingers' motor gain scaled with the step), so
    # there a time step is an integration setting alone; max_settle_steps, the solver's settings
    # and the full mode's arm motors are per step (benchmarks.physics_settings measures other
    # steps and solvers).
    time_step: float = DEFAULT_STEP
    solver_iterations: int = 50  # fewer lets tall towers sag and topple within seconds
    # ...and a scene of more than `tall_scene_blocks` blocks this many more per extra block:
    # the solver passes a contact's impulse about one block per iteration, and at 50 a tower
    # of 8 short blocks toppled (8 needed about 60, 9 about 80, 10 about 100-120;
    # docs/results/rearrangement.md). Scenes of up to 6 blocks, all the data and the figures
    # at 2-6 objects, are unchanged.
    tall_scene_blocks: int = 6
    solver_iterations_per_extra_block: int = 20
    lift_height: float = 0.15  # palm rise during the lift phase (m)
    hover_gap: float = 0.01  # held block's bottom above the surface below it at release (m)
    speed: float = 0.6  # palm speed on the guarded approach (m/s)
    # Peak palm acceleration when something rides on the held block, below the friction
    # limit (mu g ~ 5.9 m/s^2) so that a block resting on it rides along.
    gentle_accel: float = 4.0
    settle_tol: float = 5e-3  # settled when every block moves less than this (m/s)...
    max_settle_steps: int = 240  # ...or after this many steps
    friction: float = 0.6
    # Fast mode only (the full mode ignores both): blocks at rest after a settle are put to
    # sleep (the solver skips them until something awake touches them); and, off by default,
    # the blocks and the table as rigid bodies (maximal coordinates) rather than multibodies:
    # about 1.35x faster per step, but another contact model (the rigid-body solver's
    # friction is not the multibodies' friction cone), which changes individual outcomes
    # beyond noise (docs/results/collection.md).
    sleep_at_rest: bool = True
    rigid_blocks: bool = False

    def __post_init__(self):
        if self.fidelity not in FIDELITIES:
            raise ValueError(f"fidelity must be 'fast' or 'full', got {self.fidelity!r}")


@dataclass
class StepResult:
    pre: np.ndarray  # (N, 9) object features before the action
    post: np.ndarray  # (N, 9) after the action, settled
    effect: np.ndarray  # (N, 6) lift displacement, release displacement (m)
    carry: np.ndarray  # (3,) palm displacement from after-lift to hover
    grasp_ok: bool
    valid: bool  # every object still on the table, nothing exploded
    sim_steps: int
    # The moves simulated rather than teleported, of ("approach", "lift", "carry"): all
    # three in the full mode; in the fast mode those whose path was not clear.
    simulated: tuple = ()


class TabletopWorld:
    """A UR10, a table and N blocks in one pybullet client."""

    def __init__(self, config: WorldConfig = WorldConfig()):
        self.config = config
        self.client = pb.connect(pb.GUI if config.gui else pb.DIRECT)
        cid = self._cid = dict(physicsClientId=self.client)
        pb.setGravity(0, 0, -9.81, **cid)
        # Overlapping pairs sorted every step: the solver then meets the contacts in an order that
        # does not depend on the world's history (which bodies came and went before), so the same
        # scene and action give the same result in a fresh world and in a used one.
        pb.setPhysicsEngineParameter(
            fixedTimeStep=config.time_step, numSolverIterations=config.solver_iterations,
            deterministicOverlappingPairs=1, **cid
        )
        table_half = (TABLE_HALF_XY[0], TABLE_HALF_XY[1], TABLE_TOP_Z / 2)
        self.table = pb.createMultiBody(
            0,
            pb.createCollisionShape(pb.GEOM_BOX, halfExtents=table_half, **cid),
            pb.createVisualShape(pb.GEOM_BOX, halfExtents=table_half, rgbaColor=(0.75, 0.6, 0.45, 1), **cid),
            basePosition=(*TABLE_BODY_XY, TABLE_TOP_Z / 2),
            useMaximalCoordinates=config.fidelity == "fast" and config.rigid_blocks, **cid,
        )
        pb.changeDynamics(self.table, -1, lateralFriction=config.friction, **cid)
        self.arm = Arm(self.client, ROBOT_BASE, config.fidelity, config.time_step)
        self._shapes = {}
        for kind, half in BLOCK_HALF.items():
            color = (0.85, 0.3, 0.25, 1) if kind == SHORT else (0.25, 0.45, 0.85, 1)
            self._shapes[kind] = (
                pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, **cid),
                pb.createVisualShape(pb.GEOM_BOX, halfExtents=half, rgbaColor=color, **cid),
            )
        self.bodies: list[int] = []
        self.types: list[int] = []
        self.sim_steps = 0
        # The fast mode's sleeping blocks (perception.settle) and the gripper's moves (perception.motion).
        self.sleepers = Sleepers(self.client, config.fidelity == "fast" and config.sleep_at_rest)
        self.motion = Motion(self.arm, config, HOME_PALM, self.step, self.sleepers.wake)

    # --- scene ---------------------------------------------------------------------------
    def place(self, types, positions, orientations=None) -> None:
        """Build a scene from explicit block types and base positions (and quaternions)."""
        for body in self.bodies:
            pb.removeBody(body, **self._cid)
        self.bodies, self.types = [], [int(t) for t in types]
        self.sleepers.forget()
        pb.setPhysicsEngineParameter(numSolverIterations=self.solver_iterations(len(self.types)), **self._cid)
        rigid = self.config.fidelity == "fast" and self.config.rigid_blocks
        for i, kind in enumerate(self.types):
            if kind not in BLOCK_HALF:
                raise ValueError(f"unknown block type {kind} (0 short, 1 long)")
            col, vis = self._shapes[kind]
            orn = (0, 0, 0, 1) if orientations is None else tuple(orientations[i])
            body = pb.createMultiBody(BLOCK_MASS, col, vis, basePosition=tuple(positions[i]), baseOrientation=orn,
                                      useMaximalCoordinates=rigid, **self._cid)
            pb.changeDynamics(body, -1, lateralFriction=self.config.friction, **self._cid)
            self.sleepers.allow(body)
            self.bodies.append(body)
        self.motion.home()

    def solver_iterations(self, n_blocks: int) -> int:
        """The solver iterations per step for a scene of `n_blocks` blocks (WorldConfig)."""
        extra = max(0, n_blocks - self.config.tall_scene_blocks)
        return self.config.solver_iterations + self.config.solver_iterations_per_extra_block * extra

    def reset(self, n_objects: int, rng: np.random.Generator, types=None, stacked: bool = False) -> None:
        """A random scene: random types (unless given) and non-overlapping poses, all on the
        table, or with `stacked` in random piles (`sample_piles`)."""
        if not 1 <= n_objects <= MAX_OBJECTS:
            raise ValueError(f"n_objects must be in 1..{MAX_OBJECTS}, got {n_objects}")
        types = rng.integers(0, 2, size=n_objects) if types is None else np.asarray(types)
        positions = sample_piles(types, rng) if stacked else sample_layout(types, rng)
        self.place(types, positions)
        self.settle()

    def observe(self) -> np.ndarray:
        """(N, 9) features: type one-hot, position, orientation quaternion (xyzw)."""
        obs = np.zeros((len(self.bodies), N_FEATURES), dtype=np.float64)
        for i, body in enumerate(self.bodies):
            pos, orn = pb.getBasePositionAndOrientation(body, **self._cid)
            obs[i, self.types[i]] = 1.0
            obs[i, 2:5] = pos
            obs[i, 5:9] = orn
        return obs

    def positions(self) -> np.ndarray:
        return np.array([pb.getBasePositionAndOrientation(b, **self._cid)[0] for b in self.bodies])

    def over_table(self) -> np.ndarray:
        """(N,) each block's centre above the table top and inside its outline."""
        pos = self.positions()
        inside = np.all(np.abs(pos[:, :2] - np.array(TABLE_BODY_XY)) < np.array(TABLE_HALF_XY), axis=1)
        return inside & (pos[:, 2] > TABLE_TOP_Z)

    def all_on_table(self) -> bool:
        return bool(np.all(self.over_table()))

    # --- simulation helpers ----------------------------------------------------------------
    def step(self, n: int = 1) -> None:
        for _ in range(n):
            pb.stepSimulation(**self._cid)
        self.sim_steps += n

    def settle(self, max_steps: int | None = None) -> None:
        """Step until every block is (nearly) at rest at two checks in a row; the fast mode then
        puts them to sleep (`perception.settle.Sleepers`)."""
        max_steps = self.config.max_settle_steps if max_steps is None else max_steps
        self.sleepers.wake_moved()
        if until_rest(self.step, self.client, self.bodies, self.config.settle_tol, max_steps, every=self._steps(CHECK_EVERY)):
            self.sleepers.sleep(self.bodies)

    def _steps(self, seconds: float) -> int:
        return steps_for(seconds, self.config.time_step)

    # --- the action ------------------------------------------------------------------------
    def execute(self, action: Action) -> StepResult:
        n = len(self.bodies)
        if not (0 <= action.grasp_obj < n and 0 <= action.target_obj < n):
            raise ValueError(f"invalid action {action} for {n} objects")
        if action.grasp_offset not in (-1, 0, 1) or action.release_offset not in (-1, 0, 1):
            raise ValueError(f"offsets must be in {{-1, 0, 1}}: {action}")
        if action.to_table and action.release_offset != 0:
            raise ValueError(f"a table placement has release offset 0: {action}")
        cfg, cid, motion = self.config, self._cid, self.motion
        fast = cfg.fidelity == "fast"
        if action.to_table:  # before anything moves: a full table is refused with the scene untouched
            self.free_table_spot(action.grasp_obj)
        steps_before = self.sim_steps
        self.sleepers.wake_moved()
        pre = self.observe()
        reachable = self.over_table()
        if not reachable[action.grasp_obj] or not (action.to_table or reachable[action.target_obj]):
            # a block that left the table (fallen to the floor) is out of the arm's reach, and a
            # move to it would simulate a descent of metres: the step is refused, nothing moves
            return StepResult(pre, pre.copy(), np.zeros((n, 6)), np.zeros(3), False, False, 0)
        held = self.bodies[action.grasp_obj]
        finger_reach = 2 * FINGER_HALF[2]  # palm bottom to fingertip

        # 1. approach: above everything under the gripper's footprint, then guarded descent.
        gmin, gmax = pb.getAABB(held, **cid)
        grasp_xy = pre[action.grasp_obj, 2:4] + (0.0, action.grasp_offset * OFFSET)
        fingertip_z = 0.5 * (gmin[2] + gmax[2]) - 0.015
        palm_grasp = np.array((*grasp_xy, fingertip_z + finger_reach + PALM_HALF[2]))
        footprint = (FINGER_OPEN + FINGER_HALF[0], max(FINGER_HALF[1], PALM_HALF[1]))
        palm_above = palm_grasp.copy()
        palm_above[2] = max(palm_grasp[2], top_under(self.client, self.bodies, grasp_xy, footprint) + 0.01 + finger_reach + PALM_HALF[2])
        self.arm.set_fingers(FINGER_OPEN)
        simulated = []
        if fast and path_clear(self.client, self.bodies, palm_above, palm_grasp):
            motion.put_palm(palm_grasp)  # nothing in the swept volume of the gripper
        else:
            motion.put_palm(palm_above)
            self.step(self._steps(2 * DEFAULT_STEP))
            motion.move(palm_above, palm_grasp, guarded=palm_above[2] > palm_grasp[2] + 1e-6)
            simulated.append("approach")

        # 2. grasp: close until the fingers stop; success needs both fingers on the block. In the
        # fast mode, fingers that close on nothing (no block in the box between them) fail in no time.
        self.arm.set_fingers(0.0)
        closed_free = fast and freespace.finger_span_clear(self.client, self.bodies, self.arm.palm_position())
        if closed_free:
            motion.set_finger_joints(0.0)
            grasp_ok = False
        else:
            self.step(self._steps(0.06))
            grasp_ok = motion.touching(held, 0) and motion.touching(held, 1)
        # Read the contacts before attaching: changing collision filters clears them.
        alone = grasp_ok and grasp.held_alone(self.client, self.arm.gripper, self.table, held)
        grip = grasp.attach(self.client, self.arm, held) if grasp_ok else None

        # 3. lift, then wait for what it set in motion.
        palm_now = self.arm.palm_position()
        palm_lift = palm_now + (0.0, 0.0, cfg.lift_height)
        holding = held if grasp_ok else None
        # After a failed grasp the commanded block stays behind: the empty gripper must clear it too.
        mine = [held] if grasp_ok else []
        may_teleport = fast and (alone or not grasp_ok)
        if may_teleport and motion.sweep_clear(self.bodies, holding, [palm_now, palm_lift], exclude=mine):
            motion.teleport_holding(holding, palm_lift)
        else:
            motion.move(palm_now, palm_lift, max_accel=cfg.gentle_accel)
            until_calm(self.step, self.client, [b for b in self.bodies if b != held], max_steps=self._steps(0.5),
                       every=self._steps(CHECK_EVERY))
            simulated.append("lift")
        after_lift = self.positions()
        lift = after_lift - pre[:, 2:5]

        # 4. carry to the hover pose above the target (the table placement: above a free spot).
        riders = [b for i, b in enumerate(self.bodies) if b != held and lift[i, 2] > 0.5 * cfg.lift_height]
        if action.to_table:
            target_xy = self.free_table_spot(action.grasp_obj, exclude=[held, *riders], origin=pre[action.grasp_obj, 2:4])
        else:
            target_xy = after_lift[action.target_obj, :2] + (0.0, action.release_offset * OFFSET)
        palm_start = self.arm.palm_position()
        if grasp_ok:
            hmin, hmax = pb.getAABB(held, **cid)
            below_palm = palm_start[2] - hmin[2]  # palm centre to the held block's bottom
            half_xy = 0.5 * (np.array(hmax[:2]) - np.array(hmin[:2]))
            surface = top_under(self.client, self.bodies, target_xy, half_xy, exclude=[held, *riders])
            palm_hover = np.array((*target_xy, surface + cfg.hover_gap + below_palm))
        else:
            palm_hover = np.array((*target_xy, palm_lift[2]))
        carry = palm_hover - palm_start
        path = carry_path(self.client, self.bodies, held, riders, palm_start, palm_hover)
        if fast and not riders and motion.sweep_clear(self.bodies, holding, path, exclude=mine):
            # Nothing rides on the held block and the free-space path touches nothing.
            motion.teleport_holding(holding, palm_hover)
        else:
            motion.carry(path, moving=[held, *riders])
            simulated.append("carry")
        at_hover = self.positions()

        # 5. release, retract, settle. In the fast mode an empty gripper that touched nothing all
        # along (its fingers closed in free space, every move teleported) and whose fingers open
        # in free space again leaves the scene as it was: it settles only if something moves.
        untouched = closed_free and not simulated and freespace.finger_span_clear(self.client, self.bodies, self.arm.palm_position())
        if grip is not None:
            pb.removeConstraint(grip, **cid)
        self.arm.set_fingers(FINGER_OPEN)
        if not untouched:
            self.step(self._steps(0.04))
        if grip is not None:  # the fingers are clear of the block again
            grasp.finger_contacts(self.client, self.arm.gripper, held, enabled=True)
        palm_now = self.arm.palm_position()
        if not fast:
            motion.move(palm_now, palm_now + (0.0, 0.0, 0.08), speed=1.0)
        motion.home()  # a free-space move back to the home posture
        if not untouched or max_speed(self.client, self.bodies) >= cfg.settle_tol:
            self.settle()
        post = self.observe()
        release = post[:, 2:5] - at_hover
        effect = np.concatenate([lift, release], axis=1)
        valid = self.all_on_table() and bool(np.all(np.abs(effect) < 1.0))
        return StepResult(pre, post, effect, carry, bool(grasp_ok), valid, self.sim_steps - steps_before, tuple(simulated))

    def free_table_spot(self, index: int, exclude=(), origin=None, margin: float = TABLE_MARGIN) -> np.ndarray:
        """(x, y) for the centre of block `index` on the table: the free spot nearest to
        `origin` (default: where the block is now), blocks in `exclude` aside
        (`perception.layouts.free_table_spot`); TableFullError when no spot is free."""
        return layouts.free_table_spot(self.client, self.bodies, index, exclude, origin, margin)

    # --- lifetime ----------------------------------------------------------------------------
    def close(self) -> None:
        self.arm.close()
        if self.client is not None and pb.isConnected(self.client):
            pb.disconnect(self.client)
        self.client = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
