"""Physics outcomes of the pick-and-place action, in both fidelities."""

import numpy as np
import pytest

from perception import predicates
from perception.world import (
    LONG,
    OFFSET,
    SHORT,
    TABLE_TOP_Z,
    Action,
    TabletopWorld,
    WorldConfig,
    sample_layout,
)

pytestmark = pytest.mark.sim
Z = TABLE_TOP_Z


@pytest.fixture(scope="module", params=["fast", "full"])
def world(request):
    with TabletopWorld(WorldConfig(fidelity=request.param)) as w:
        yield w


def run(world, types, positions, action):
    world.place(types, positions)
    world.settle()
    return world.execute(action)


def test_short_on_short_centre_stacks(world):
    r = run(world, [SHORT, SHORT], [(0.6, -0.2, Z + 0.025), (0.75, 0.2, Z + 0.025)], Action(0, 0, 1, 0))
    assert r.grasp_ok and r.valid
    top, bottom = r.post[0, 2:5], r.post[1, 2:5]
    assert top[2] - Z == pytest.approx(0.075, abs=0.005)
    assert np.linalg.norm(top[:2] - bottom[:2]) < 0.015
    assert predicates.on(r.post)[0, 1]


def test_short_off_centre_on_short_falls_beside(world):
    r = run(world, [SHORT, SHORT], [(0.6, -0.2, Z + 0.025), (0.75, 0.2, Z + 0.025)], Action(0, 0, 1, 1))
    assert r.grasp_ok and r.valid
    assert r.post[0, 4] - Z == pytest.approx(0.025, abs=0.005)  # back on the table
    assert r.post[0, 3] - r.post[1, 3] == pytest.approx(OFFSET, abs=0.015)
    assert not predicates.on(r.post).any()


def test_short_off_centre_on_long_rests_on_its_end(world):
    r = run(world, [SHORT, LONG], [(0.6, -0.25, Z + 0.025), (0.75, 0.2, Z + 0.025)], Action(0, 0, 1, 1))
    assert r.grasp_ok and r.valid
    assert r.post[0, 4] - Z == pytest.approx(0.075, abs=0.005)
    assert r.post[0, 3] - r.post[1, 3] == pytest.approx(OFFSET, abs=0.015)
    assert predicates.on(r.post)[0, 1]


@pytest.mark.parametrize("n", [8, 10])
def test_a_tall_tower_stands(world, n):
    # 8 or 10 blocks, short and long, one on another, stand (with 50 solver iterations for
    # every scene these 10 toppled, and so did 8 short blocks; bigger scenes now get more)
    types = [SHORT, LONG] * (n // 2)
    world.place(types, [(0.7, 0.0, Z + 0.025 + 0.0505 * i) for i in range(n)])
    world.settle(max_steps=2400)
    world.step(600)
    f = world.observe()
    assert predicates.stack_heights(f) == [n]
    assert np.abs(f[:, 2:4] - (0.7, 0.0)).max() < 0.01  # upright, not leaning


def test_scenes_of_up_to_six_blocks_keep_the_base_solver_iterations():
    config = WorldConfig()
    with TabletopWorld(config) as w:
        assert [w.solver_iterations(n) for n in range(1, 7)] == [config.solver_iterations] * 6
        assert w.solver_iterations(10) > w.solver_iterations(8) > config.solver_iterations


def test_lone_lift_effect_is_lift_height(world):
    r = run(world, [SHORT, SHORT], [(0.6, -0.2, Z + 0.025), (0.75, 0.2, Z + 0.025)], Action(0, 0, 1, 0))
    lift_height = world.config.lift_height
    assert r.effect[0, 2] == pytest.approx(lift_height, abs=0.01)
    assert np.abs(r.effect[0, :2]).max() < 0.01
    assert np.abs(r.effect[1]).max() < 0.005  # the other block does not move
    # the release effect: the drop from the hover gap onto the target
    assert r.effect[0, 5] == pytest.approx(-world.config.hover_gap, abs=0.005)


def test_block_on_lifted_block_rides_along(world):
    positions = [(0.6, -0.2, Z + 0.025), (0.6, -0.2, Z + 0.075), (0.75, 0.2, Z + 0.025)]
    r = run(world, [SHORT, SHORT, SHORT], positions, Action(0, 0, 2, 0))
    assert r.valid and r.grasp_ok  # a centred grasp of a short block holds it
    assert r.effect[0, 2] == pytest.approx(world.config.lift_height, abs=0.01)
    assert r.effect[1, 2] == pytest.approx(r.effect[0, 2], abs=0.01)  # block 1 rode along
    assert np.abs(r.effect[2]).max() < 0.005  # the target does not move
    # the whole two-block tower now stands on block 2
    assert predicates.on(r.post)[0, 2] and predicates.on(r.post)[1, 0]
    assert predicates.levels(r.post).tolist() == [2, 3, 1]


def test_long_held_at_its_end_topples_off_a_short_block(world):
    r = run(world, [LONG, SHORT], [(0.6, -0.2, Z + 0.025), (0.75, 0.25, Z + 0.025)], Action(0, 1, 1, 0))
    assert r.grasp_ok and r.valid
    assert not predicates.upright(r.post)[0]  # its centre of mass is 7.5 cm past the support


def test_short_block_grasped_off_centre_misses(world):
    r = run(world, [SHORT, SHORT], [(0.6, -0.2, Z + 0.025), (0.75, 0.2, Z + 0.025)], Action(0, 1, 1, 0))
    assert not r.grasp_ok and r.valid
    assert np.abs(r.effect).max() < 0.005


def test_invalid_actions_are_rejected(world):
    world.place([SHORT, SHORT], [(0.6, -0.2, Z + 0.025), (0.75, 0.2, Z + 0.025)])
    # grasp == target is the table placement, whose release offset must be 0
    for bad in (Action(0, 0, 0, 1), Action(0, 0, 2, 0), Action(0, 2, 1, 0)):
        with pytest.raises(ValueError):
            world.execute(bad)


def episode(seed, n=3, k=4):
    rng = np.random.default_rng(seed)
    out = []
    with TabletopWorld() as w:
        w.reset(n, rng)
        for _ in range(k):
            r = w.execute(Action.random(n, rng))
            out.append(np.concatenate([r.pre.ravel(), r.post.ravel(), r.effect.ravel(), r.carry]))
    return np.concatenate(out)


@pytest.mark.parametrize("action", [Action(1, 0, 0, 0), Action(0, 0, 1, 0), Action.put_down(1)])
def test_a_block_off_the_table_is_out_of_reach(world, action):
    # o1 lies on the floor beside the table (it fell): grasping it or releasing onto it is refused
    world.place([SHORT, SHORT], [(0.6, -0.2, Z + 0.025), (0.6, 2.5, 0.03)])
    world.step(10)
    before = world.observe()
    r = world.execute(action)
    assert not r.valid and not r.grasp_ok and r.sim_steps == 0
    assert np.array_equal(r.post, before) and np.array_equal(world.observe(), before)


def test_same_seed_same_numbers():
    a, b, c = episode(7), episode(7), episode(8)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)


def test_random_layouts_do_not_overlap():
    rng = np.random.default_rng(0)
    for n in (2, 4, 6):
        types = rng.integers(0, 2, size=n)
        with TabletopWorld() as w:
            w.place(types, sample_layout(types, rng))
            before = w.observe()
            w.settle()
            assert np.abs(w.observe()[:, 2:5] - before[:, 2:5]).max() < 0.003
            assert not predicates.on(w.observe()).any()


# --- fast mode's free-space moves are checked (issue 14, item 2) ------------------------------
STACK_X = 0.65 + 0.051  # a tall stack 1 mm beside the target: the fingers at the hover pose reach into it


def _target_scene(world, stack: bool):
    positions = [(0.6, -0.2, Z + 0.025), (0.65, 0.1, Z + 0.025)]
    if stack:
        positions += [(STACK_X, 0.1, Z + 0.025 + 0.051 * k) for k in range(3)]
    world.place([SHORT] * len(positions), positions)
    world.settle()


def _record_at_hover(world, monkeypatch) -> dict:
    """After each lift/carry (simulated or teleported): the fingers' lowest point and x reach
    towards the stack, the stack's top, and the deepest gripper-stack penetration."""
    import pybullet as pb

    cid = dict(physicsClientId=world.client)
    seen = {}

    def measure():
        fingers = [pb.getAABB(world.arm.gripper, link, **cid) for link in (0, 1)]
        stack = [pb.getAABB(b, **cid) for b in world.bodies[2:]]
        seen["fingertip_z"] = min(lo[2] for lo, _ in fingers)
        seen["finger_reach_x"] = max(hi[0] for _, hi in fingers)
        seen["stack_top"] = max(hi[2] for _, hi in stack)
        seen["stack_face_x"] = min(lo[0] for lo, _ in stack)
        seen["depth"] = min([p[8] for b in world.bodies[2:] for p in pb.getClosestPoints(world.arm.gripper, b, 0.0, **cid)], default=0.0)

    for name in ("carry", "teleport_holding"):  # the gripper's moves (perception.motion)
        original = getattr(world.motion, name)

        def wrapped(*args, _original=original, **kwargs):
            out = _original(*args, **kwargs)
            measure()
            return out

        monkeypatch.setattr(world.motion, name, wrapped)
    return seen


def test_clear_scene_teleports_in_fast_mode(world):
    _target_scene(world, stack=False)
    r = world.execute(Action(0, 0, 1, 0))
    assert r.grasp_ok and r.valid and predicates.on(r.post)[0, 1]
    assert r.simulated == (("approach", "lift", "carry") if world.config.fidelity == "full" else ())


def test_stack_beside_the_target_gives_a_simulated_carry(world, monkeypatch):
    _target_scene(world, stack=True)
    before = world.positions()
    seen = _record_at_hover(world, monkeypatch)
    r = world.execute(Action(0, 0, 1, 0))
    assert r.grasp_ok and r.valid
    assert "carry" in r.simulated
    if world.config.fidelity == "fast":
        assert r.simulated == ("carry",)  # the approach and the lift were clear
    # At the hover pose the fingers rest on the stack's top (the guarded descent stopped there,
    # a few mm of contact penetration) instead of reaching 8 cm down into it...
    assert seen["fingertip_z"] > seen["stack_top"] - 0.01
    assert seen["depth"] > -0.008
    # ...and after the release the stack still stands where it stood.
    on = predicates.on(r.post)
    assert on[3, 2] and on[4, 3]
    assert np.abs(r.post[2:, 2:5] - before[2:]).max() < 0.02


def test_forced_teleport_would_put_the_fingers_inside_the_stack(monkeypatch):
    """The scene above bites: teleported (the old fast mode), the fingers end inside the stack."""
    with TabletopWorld() as w:
        _target_scene(w, stack=True)
        seen = _record_at_hover(w, monkeypatch)
        monkeypatch.setattr(w.motion, "sweep_clear", lambda *args, **kwargs: True)
        r = w.execute(Action(0, 0, 1, 0))
    assert r.simulated == ()
    assert seen["fingertip_z"] < seen["stack_top"] - 0.05  # 5 cm and more below its top...
    assert seen["finger_reach_x"] > seen["stack_face_x"] + 0.003  # ...and more than 3 mm inside it


# --- the fast mode's time savings (issue 14, item 1) --------------------------------------------
def test_fingers_closing_on_nothing_simulate_nothing():
    """A grasp 7.5 cm off a short block's centre closes on nothing: in the fast mode it fails in
    no simulated time, and the scene is left as it was (no release, no settle: nothing moves
    but by the contact solver's micrometres)."""
    with TabletopWorld() as w:
        w.place([SHORT, SHORT], [(0.6, -0.2, Z + 0.025), (0.75, 0.2, Z + 0.025)])
        w.settle()
        r = w.execute(Action(0, 1, 1, 0))
    assert not r.grasp_ok and r.valid and r.simulated == ()
    assert r.sim_steps <= 4  # the two teleports' steps, no grasp, release or settle steps
    assert np.abs(r.post - r.pre).max() < 1e-5 and np.abs(r.effect).max() < 1e-5


@pytest.mark.parametrize("config", [WorldConfig(), WorldConfig(rigid_blocks=True), WorldConfig(fidelity="full")],
                         ids=["fast", "fast-rigid", "full"])
def test_a_sleeping_block_moved_by_hand_is_woken(config):
    """Settled blocks sleep in the fast mode; one put elsewhere by hand (here in the air) is
    woken by the next settle and falls, as in the full mode (a rigid body, unlike a multibody,
    is not woken by the move itself)."""
    import pybullet as pb

    with TabletopWorld(config) as world:
        _moved_by_hand(world, pb)


def _moved_by_hand(world, pb):
    world.place([SHORT, SHORT], [(0.6, -0.2, Z + 0.025), (0.75, 0.2, Z + 0.025)])
    world.settle()
    pb.resetBasePositionAndOrientation(world.bodies[1], (0.75, 0.2, Z + 0.2), (0, 0, 0, 1), physicsClientId=world.client)
    world.settle(max_steps=480)
    assert world.positions()[1, 2] == pytest.approx(Z + 0.025, abs=0.002)
    # and an action right after a move by hand sees it where it was put
    pb.resetBasePositionAndOrientation(world.bodies[1], (0.75, 0.2, Z + 0.1), (0, 0, 0, 1), physicsClientId=world.client)
    r = world.execute(Action(0, 0, 1, 0))
    assert r.pre[1, 4] == pytest.approx(Z + 0.1, abs=1e-6)
    assert r.post[1, 4] == pytest.approx(Z + 0.025, abs=0.002)


@pytest.mark.parametrize("fidelity", ["fast", "full"])
def test_the_same_scene_gives_the_same_numbers_in_a_used_world(fidelity):
    """No hidden state carries over from one scene to the next (the engine sorts its overlapping
    pairs every step): a scene placed in a used world gives what it gives in a fresh one."""
    scene = ([SHORT, SHORT, LONG], [(0.6, -0.2, Z + 0.025), (0.75, 0.2, Z + 0.025), (0.85, -0.1, Z + 0.025)])
    results = []
    with TabletopWorld(WorldConfig(fidelity=fidelity)) as used:
        rng = np.random.default_rng(3)
        used.reset(3, rng)
        for _ in range(2):
            used.execute(Action.random(3, rng))
        results.append(run(used, *scene, Action(0, 0, 2, 1)))
    with TabletopWorld(WorldConfig(fidelity=fidelity)) as fresh:
        results.append(run(fresh, *scene, Action(0, 0, 2, 1)))
    assert np.array_equal(results[0].post, results[1].post)
    assert np.array_equal(results[0].effect, results[1].effect)


@pytest.mark.parametrize("time_step", [1 / 240, 1 / 480])
def test_a_finer_time_step_changes_the_integration_not_the_durations(time_step):
    # The fingers' gain and the world's waits are set in seconds: the grasp, the lift with its
    # rider and the placement come out the same as at the default step.
    scene = [SHORT, SHORT, SHORT], [(0.6, -0.2, Z + 0.025), (0.6, -0.2, Z + 0.075), (0.75, 0.2, Z + 0.025)]
    results = []
    for step in (WorldConfig().time_step, time_step):
        with TabletopWorld(WorldConfig(time_step=step, max_settle_steps=round(2 / step))) as w:
            r = run(w, *scene, Action(0, 0, 2, 0))
            results.append((r, w.arm.finger_gain))
    (base, gain), (other, other_gain) = results
    assert other_gain == pytest.approx(gain * time_step / WorldConfig().time_step)  # a share of the error per step
    assert base.grasp_ok and other.grasp_ok
    assert base.effect[1, 2] > 0.1 and other.effect[1, 2] > 0.1  # the top block rode along in both
    assert np.abs(other.post[:, 2:5] - base.post[:, 2:5]).max() < 0.01
    assert predicates.levels(other.post).tolist() == predicates.levels(base.post).tolist() == [2, 3, 1]
