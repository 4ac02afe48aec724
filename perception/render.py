"""Render a scene to PNG with pybullet's TinyRenderer (CPU only, no display needed).

    python -m perception.render --objects 4 --seed 0 --out scene.png
    python -m perception.render --objects 3 --seed 1 --actions 3 --out after.png

With `--actions K`, K random pick-and-place actions are executed first (same seed, same
scene and actions), so stacks appear in the picture.

The camera is framed on the workspace: from a fixed direction (YAW, PITCH: in front of the
table, a little to the side, looking down at the blocks with the robot behind them), its
target and distance are fitted so that the random scenes' area (perception.world.WORKSPACE,
at table height), the gripper at its waiting pose, every block and the room above the blocks
where the gripper grasps and releases (GRIPPER_ROOM) just fit in the picture; the blocks are
outlined, so that stacked blocks of one colour are told apart. `frame` fits one camera to
several scenes (planning.solve: the start and the goal, so every frame of a run has the same
view). `watch` paces a GUI world (WorldConfig(gui=True)) to real time, for planning.solve --gui.
"""

from __future__ import annotations

import argparse
import os
import pathlib
import subprocess
import sys
import time
from dataclasses import dataclass

import imageio.v3 as iio
import numpy as np
import pybullet as pb

from common.cli import Parser, atomic_file, exit_code
from common.exit_codes import BAD_INPUT, OK
from perception.robot import FINGER_HALF, PALM_HALF
from perception.world import (BLOCK_HALF, HOME_PALM, MAX_OBJECTS, TABLE_TOP_Z, WORKSPACE, Action, TabletopWorld,
                              WorldConfig)

YAW, PITCH = 70.0, -40.0  # degrees: the camera's direction (pybullet's yaw and pitch, z up)
FOV = 40.0  # vertical field of view (degrees)
MARGIN = 0.04  # share of the half-image kept free around what is framed
GRIPPER_ROOM = 0.15  # m above the blocks' tops kept in view: the palm and fingers at a grasp


@dataclass(frozen=True)
class Camera:
    target: tuple  # (x, y, z) the camera looks at
    distance: float  # m from the target
    yaw: float = YAW
    pitch: float = PITCH
    fov: float = FOV

    def matrices(self, width: int, height: int, client: int):
        cid = dict(physicsClientId=client)
        view = pb.computeViewMatrixFromYawPitchRoll(tuple(self.target), self.distance, self.yaw, self.pitch,
                                                    0.0, 2, **cid)
        proj = pb.computeProjectionMatrixFOV(self.fov, width / height, 0.05, 5.0, **cid)
        return view, proj


def block_corners(features) -> np.ndarray:
    """(8 N, 3) corners of the blocks of (N, 9) features (type one-hot, position, xyzw quaternion)."""
    features = np.asarray(features, dtype=float).reshape(-1, 9)
    corners = []
    for row in features:
        half = np.array(BLOCK_HALF[int(np.argmax(row[:2]))])
        x, y, z, w = row[5:9] / np.linalg.norm(row[5:9])
        rot = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
        corners.append(row[2:5] + (signs * half) @ rot.T)
    return np.concatenate(corners) if corners else np.zeros((0, 3))


def scene_features(types, positions, orientations=None) -> np.ndarray:
    """(N, 9) features (perception.world.TabletopWorld.observe's layout) of blocks not yet placed."""
    features = np.zeros((len(types), 9))
    features[np.arange(len(types)), np.asarray(types, dtype=int)] = 1.0
    features[:, 2:5] = np.asarray(positions, dtype=float).reshape(-1, 3)
    features[:, 5:9] = (0.0, 0.0, 0.0, 1.0) if orientations is None else np.asarray(orientations, dtype=float)
    return features


def view_points(*scenes) -> np.ndarray:
    """What a picture must show: the workspace at table height, the gripper where it waits
    between actions (HOME_PALM), and for each (N, 9) features array the blocks' corners and
    the room above them where the gripper works."""
    (x0, x1), (y0, y1) = WORKSPACE
    top, tips = HOME_PALM[2] + PALM_HALF[2], HOME_PALM[2] - PALM_HALF[2] - 2 * FINGER_HALF[2]
    points = [np.array([(x, y, TABLE_TOP_Z) for x in (x0, x1) for y in (y0, y1)]),
              np.array([(HOME_PALM[0] + sx * PALM_HALF[0], HOME_PALM[1] + sy * PALM_HALF[1], z)
                        for sx in (-1, 1) for sy in (-1, 1) for z in (top, tips)])]
    for features in scenes:
        corners = block_corners(features)
        if len(corners):
            points += [corners, corners + (0.0, 0.0, GRIPPER_ROOM)]
    return np.concatenate(points)


def frame(*scenes, width: int = 640, height: int = 480, yaw: float = YAW, pitch: float = PITCH,
          fov: float = FOV, margin: float = MARGIN) -> Camera:
    """The camera from (yaw, pitch) that fits `view_points(*scenes)` into a width x height
    picture, centred, with `margin` of the half-image free on the tighter side."""
    points = view_points(*scenes)
    m = np.array(pb.computeViewMatrixFromYawPitchRoll((0, 0, 0), 1.0, yaw, pitch, 0.0, 2)).reshape(4, 4).T
    right, up, forward = m[0, :3], m[1, :3], -m[2, :3]  # camera axes in the world frame
    ty = np.tan(np.radians(fov) / 2) * (1.0 - margin)
    tx = ty * width / height
    target = points.mean(axis=0)
    for _ in range(30):  # fit the distance, then move the target to centre what is framed
        rel = points - target
        x, y, z = rel @ right, rel @ up, rel @ forward
        distance = float(max(np.max(np.abs(x) / tx - z), np.max(np.abs(y) / ty - z)))
        nx, ny = x / ((distance + z) * tx), y / ((distance + z) * ty)  # -1..1 across the picture
        shift_x, shift_y = (nx.max() + nx.min()) / 2, (ny.max() + ny.min()) / 2
        if max(abs(shift_x), abs(shift_y)) < 1e-4:
            break
        target = target + 0.5 * distance * (shift_x * tx * right + shift_y * ty * up)
    return Camera(tuple(float(v) for v in target), distance, yaw, pitch, fov)


@dataclass
class Picture:
    rgb: np.ndarray  # (H, W, 3) uint8
    segmentation: np.ndarray  # (H, W) int: the pybullet body id seen at each pixel, -1 background


def capture(world: TabletopWorld, width: int = 640, height: int = 480, camera: Camera | None = None) -> Picture:
    """The world's current state seen by `camera` (default: `frame` on the world's blocks),
    the blocks outlined; the world steps on as if it had not been rendered (the arm's picture
    copy is removed again)."""
    camera = frame(world.observe(), width=width, height=height) if camera is None else camera
    view, proj = camera.matrices(width, height, world.client)
    world.arm.show_arm()
    try:
        _, _, rgba, _, seg = pb.getCameraImage(width, height, view, proj, renderer=pb.ER_TINY_RENDERER,
                                               lightDirection=(1.0, -1.0, 2.0), physicsClientId=world.client)
    finally:
        world.arm.hide_arm()
    rgb = np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3]
    seg = np.asarray(seg, dtype=np.int64).reshape(height, width)
    return Picture(outline(rgb, seg, world.bodies), seg)


def outline(rgb: np.ndarray, seg: np.ndarray, bodies, shade: float = 0.45) -> np.ndarray:
    """`rgb` with the blocks' outlines darkened: the pixels on either side of a change of
    body in the segmentation next to a block, so that stacked blocks of one colour (whose
    faces the renderer shades alike) are told apart."""
    block = np.isin(seg, list(bodies))
    edge = np.zeros(seg.shape, dtype=bool)
    for a, b in (((slice(1, None), slice(None)), (slice(None, -1), slice(None))),
                 ((slice(None), slice(1, None)), (slice(None), slice(None, -1)))):
        change = (seg[a] != seg[b]) & (block[a] | block[b])
        edge[a] |= change
        edge[b] |= change
    out = rgb.copy()
    out[edge] = (out[edge] * shade).astype(np.uint8)
    return out


def render(world: TabletopWorld, width: int = 640, height: int = 480, camera: Camera | None = None) -> np.ndarray:
    """(H, W, 3) uint8 image of the world's current state (`capture`)."""
    return capture(world, width, height, camera).rgb


def save_png(image: np.ndarray, path) -> None:
    with atomic_file(path, "wb") as f:
        iio.imwrite(f, image, extension=".png")


# --- pybullet's GUI -------------------------------------------------------------------------
_GUI_PROBE = ("import pybullet as pb\n"
              "c = pb.connect(pb.GUI)\n"
              "assert c >= 0, 'pybullet.connect(pybullet.GUI) returned -1'\n"
              "pb.disconnect(c)\n")


def gui_problem(timeout: float = 60.0) -> str | None:
    """Why pybullet's GUI cannot open a window here (one line), or None when it can. On Linux
    without DISPLAY the answer is immediate; otherwise a child process opens (and closes) a
    window, since pybullet ends the whole process when it finds no X server."""
    if sys.platform.startswith("linux") and not os.environ.get("DISPLAY"):
        return "DISPLAY is not set"
    try:
        probe = subprocess.run([sys.executable, "-c", _GUI_PROBE], capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return f"opening a window took over {timeout:g} s"
    if probe.returncode == 0:
        return None
    lines = [line.strip() for line in (probe.stderr + "\n" + probe.stdout).splitlines() if line.strip()]
    telling = [line for line in lines if any(w in line.lower() for w in ("cannot", "error", "fail", "unable"))]
    return (telling or lines or [f"the probe exited with code {probe.returncode}"])[0]


def watch(world: TabletopWorld, camera: Camera, speed: float = 1.0) -> None:
    """Make a GUI world (WorldConfig(gui=True)) watchable: its viewer looks along `camera`
    (the viewer's side panels hidden), and from now on each simulated step waits until
    `speed` times real time has caught up with it. The physics is what it is without."""
    cid = dict(physicsClientId=world.client)
    pb.configureDebugVisualizer(pb.COV_ENABLE_GUI, 0, **cid)
    pb.resetDebugVisualizerCamera(camera.distance, camera.yaw, camera.pitch, camera.target, **cid)
    step, seconds = world.step, world.config.time_step / speed
    clock = [time.perf_counter()]

    def paced_step(n: int = 1) -> None:
        for _ in range(n):
            step(1)
            clock[0] = max(clock[0] + seconds, time.perf_counter())  # time lost is not caught up
            time.sleep(max(0.0, clock[0] - time.perf_counter()))

    world.step = paced_step


PROG = "perception.render"
MAX_SIDE = 8192  # pixels: the largest --width / --height (a huge one would only exhaust memory)


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes): 0 written, 2 bad input (one line on stderr)."""
    return exit_code(PROG, _main, argv)


def _main(argv) -> int:
    parser = Parser(prog=PROG, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--objects", type=int, default=4, help="number of blocks in the random scene")
    parser.add_argument("--seed", type=int, default=0, help="seed of the scene (types, poses) and actions")
    parser.add_argument("--actions", type=int, default=0, help="random actions to execute before rendering")
    parser.add_argument("--fidelity", choices=("fast", "full"), default="fast")
    parser.add_argument("--width", type=int, default=640)
    parser.add_argument("--height", type=int, default=480)
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("scene.png"), help="PNG to write")
    args = parser.parse_args(argv)
    if not 1 <= args.objects <= MAX_OBJECTS:
        print(f"error: --objects must be in 1..{MAX_OBJECTS}, got {args.objects}", file=sys.stderr)
        return BAD_INPUT
    for flag, value, low, high in (("--actions", args.actions, 0, None), ("--seed", args.seed, 0, None),
                                   ("--width", args.width, 1, MAX_SIDE), ("--height", args.height, 1, MAX_SIDE)):
        if value < low or (high is not None and value > high):
            bounds = f"in {low}..{high}" if high is not None else f">= {low}"
            print(f"error: {flag} must be {bounds}, got {value}", file=sys.stderr)
            return BAD_INPUT

    rng = np.random.default_rng(args.seed)
    with TabletopWorld(WorldConfig(fidelity=args.fidelity)) as world:
        try:
            world.reset(args.objects, rng)
        except ValueError as err:
            print(f"error: {err}", file=sys.stderr)
            return BAD_INPUT
        for _ in range(args.actions) if args.objects >= 2 else ():
            world.execute(Action.random(args.objects, rng))
        image = render(world, args.width, args.height)
    try:
        save_png(image, args.out)
    except OSError as err:
        print(f"error: cannot write {args.out}: {err.strerror}", file=sys.stderr)
        return BAD_INPUT
    print(f"wrote {args.out}")
    return OK


if __name__ == "__main__":
    raise SystemExit(main())
