"""perception.render: the camera framed on the workspace, the blocks outlined, and the picture
leaving the physics as it was."""

import numpy as np
import pybullet as pb
import pytest

from perception import render
from perception.world import HOME_PALM, TABLE_TOP_Z, WORKSPACE, TabletopWorld

pytestmark = pytest.mark.sim
W, H = 320, 240


def _pixels(camera: render.Camera, points, client: int) -> np.ndarray:
    """(P, 2) pixel coordinates (column, row) of world points in a W x H picture."""
    view, proj = camera.matrices(W, H, client)
    m = np.array(proj).reshape(4, 4).T @ np.array(view).reshape(4, 4).T
    clip = np.c_[points, np.ones(len(points))] @ m.T
    ndc = clip[:, :2] / clip[:, 3:]
    return np.c_[(ndc[:, 0] + 1) / 2 * W, (1 - ndc[:, 1]) / 2 * H]


@pytest.mark.parametrize("seed", [0, 1])
def test_the_picture_is_framed_on_the_workspace_and_the_blocks(seed):
    with TabletopWorld() as world:
        world.reset(4, np.random.default_rng(seed))
        features = world.observe()
        camera = render.frame(features, width=W, height=H)
        picture = render.capture(world, W, H, camera)
        old = render.capture(world, W, H, render.Camera((0.5, 0.0, TABLE_TOP_Z + 0.3), 1.9, 55.0, -28.0, 50.0))
        # everything framed lies inside the picture, and fills it on its tighter side
        px = _pixels(camera, render.view_points(features), world.client)
        assert np.all((px >= 0) & (px <= (W, H)))
        span = (px.max(axis=0) - px.min(axis=0)) / (W, H)
        assert span.max() > 0.9
        (x0, x1), (y0, y1) = WORKSPACE
        corners = [(x, y, TABLE_TOP_Z) for x in (x0, x1) for y in (y0, y1)]
        assert np.all((_pixels(camera, np.array(corners + [HOME_PALM]), world.client) >= 0))
        # every block shows, and the blocks cover several times what the wide frame gave them
        seg = picture.segmentation
        for body in world.bodies:
            assert (seg == body).sum() > 50, body
        share = np.isin(seg, world.bodies).mean()
        assert share > 0.03 and share > 3 * np.isin(old.segmentation, world.bodies).mean()
        assert (seg == world.arm.gripper).sum() > 20  # the gripper at its waiting pose
        assert picture.rgb.shape == (H, W, 3) and picture.rgb.dtype == np.uint8


def test_one_camera_frames_start_and_goal_and_stacks_are_outlined():
    with TabletopWorld() as world:
        z = TABLE_TOP_Z + 0.025
        world.place([0, 0, 0], [(0.6, -0.3, z), (0.6, -0.3, z + 0.05), (0.9, 0.4, z)])
        world.settle()
        start = world.observe()
        goal = render.scene_features([0, 0, 0], [(0.9, 0.4, z + 0.1 * k) for k in range(3)])
        camera = render.frame(start, goal, width=W, height=H)
        assert np.all(_pixels(camera, render.view_points(start, goal), world.client) >= 0)
        picture = render.capture(world, W, H, camera)
        # the stacked pair's boundary is drawn: darker than either block's faces around it
        seg = picture.segmentation
        lower, upper = world.bodies[0], world.bodies[1]
        cols = np.flatnonzero(((seg[:-1] == upper) & (seg[1:] == lower)).any(axis=0))
        assert len(cols) > 3
        col = cols[len(cols) // 2]
        row = np.flatnonzero((seg[:-1, col] == upper) & (seg[1:, col] == lower))[0]
        edge = picture.rgb[row, col].astype(int).sum()
        faces = picture.rgb[row - 4, col].astype(int).sum(), picture.rgb[row + 5, col].astype(int).sum()
        assert edge < 0.7 * min(faces)


def test_a_picture_leaves_the_physics_as_it_was():
    def run(pictures: bool):
        with TabletopWorld() as world:
            world.reset(3, np.random.default_rng(4))
            for _ in range(3):
                if pictures:
                    render.render(world, 64, 48)
                world.step(20)
            return world.observe(), pb.getNumBodies(physicsClientId=world.client)

    (plain, n_plain), (seen, n_seen) = run(False), run(True)
    assert np.array_equal(plain, seen) and n_plain == n_seen


def test_the_cli_writes_a_small_png(tmp_path):
    out = tmp_path / "scene.png"
    assert render.main(["--objects", "3", "--seed", "1", "--actions", "2", "--out", str(out)]) == 0
    assert 1000 < out.stat().st_size < 300_000


def test_no_display_is_one_line():
    import os

    if os.environ.get("DISPLAY"):
        pytest.skip("a display is set here")
    assert render.gui_problem() == "DISPLAY is not set"
