"""Render a scene to PNG with pybullet's TinyRenderer (CPU only, no display needed).

    python -m perception.render --objects 4 --seed 0 --out scene.png
    python -m perception.render --objects 3 --seed 1 --actions 3 --out after.png

With `--actions K`, K random pick-and-place actions are executed first (same seed, same
scene and actions), so stacks appear in the picture.
"""

from __future__ import annotations

import argparse
import pathlib
import sys

import imageio.v3 as iio
import numpy as np
import pybullet as pb

from common.cli import Parser, atomic_file, exit_code
from common.exit_codes import BAD_INPUT, OK
from perception.world import MAX_OBJECTS, TABLE_TOP_Z, Action, TabletopWorld, WorldConfig


def render(world: TabletopWorld, width: int = 640, height: int = 480, distance: float = 1.9,
           yaw: float = 55.0, pitch: float = -28.0, target=(0.5, 0.0, None)) -> np.ndarray:
    """(H, W, 3) uint8 image of the world's current state; the world steps on as if it had
    not been rendered (the arm's picture copy is removed again)."""
    world.arm.show_arm()
    cid = dict(physicsClientId=world.client)
    try:
        look_at = (target[0], target[1], TABLE_TOP_Z + 0.3 if target[2] is None else target[2])
        view = pb.computeViewMatrixFromYawPitchRoll(look_at, distance, yaw, pitch, 0.0, 2, **cid)
        proj = pb.computeProjectionMatrixFOV(50.0, width / height, 0.05, 5.0, **cid)
        _, _, rgba, _, _ = pb.getCameraImage(
            width, height, view, proj, renderer=pb.ER_TINY_RENDERER, lightDirection=(1.0, -1.0, 2.0), **cid
        )
    finally:
        world.arm.hide_arm()
    return np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3]


def save_png(image: np.ndarray, path) -> None:
    with atomic_file(path, "wb") as f:
        iio.imwrite(f, image, extension=".png")


PROG = "perception.render"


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
    if args.actions < 0 or args.width <= 0 or args.height <= 0:
        print("error: --actions must be >= 0 and the image size positive", file=sys.stderr)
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
