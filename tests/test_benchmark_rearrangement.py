"""benchmarks.rearrangement --quick: every family runs in both domains, a rerun resumes."""

import json

import pytest

from benchmarks import rearrangement

pytestmark = pytest.mark.sim


def test_quick_run_covers_every_family_and_resumes(tmp_path):
    assert rearrangement.main(["--quick", "--out", str(tmp_path)]) == 0
    result = json.loads((tmp_path / "rearrangement_quick.json").read_text())
    rows = result["rows"]
    families = {r["family"] for r in rows}
    assert families == {"flat-towers", "stacked-towers", "stacked-piles", "random-k2"}
    assert {r["domain"] for r in rows} == {"learned", "reference"} and len(rows) == 8
    assert all(r["objects"] == 3 for r in rows)
    # the reference domain is the bound on what execution allows: it reaches these small problems
    assert all(r["success"] for r in rows if r["domain"] == "reference")
    summary = result["summary"]
    assert summary["stacked-piles/3/reference"]["within_5cm"] is not None  # a goal scene
    assert summary["stacked-towers/3/reference"]["within_5cm"] is None  # towers: spots are arbitrary
    raw = tmp_path / "raw" / "rearrangement_quick.jsonl"
    lines = raw.read_text().splitlines()
    assert rearrangement.main(["--quick", "--out", str(tmp_path)]) == 0  # resumes: nothing rerun
    assert raw.read_text().splitlines() == lines
    assert "| stacked-piles | 3 | learned |" in (tmp_path / "rearrangement_quick.md").read_text()
    from planning.learned import RELIABILITY_FLOOR

    # a learned row names the floor it was planned with, so a run with another floor reruns it
    assert all(f"floor={RELIABILITY_FLOOR:g}" in r["model"] for r in rows if r["domain"] == "learned")


def test_row_keys_name_the_reliability_floor_where_it_plays_a_part():
    from planning.learned import RELIABILITY_FLOOR, UNTAGGED_FLOOR, floor_tag
    from planning.suite import SuiteConfig

    assert floor_tag("reliable-first", 0.7) == "|floor=0.7"
    assert floor_tag("reliable-first", UNTAGGED_FLOOR) == ""  # rows made before the option keep their keys
    assert floor_tag("centred-first-cost", 0.7) == ""  # no floor in that action set
    learned_id, reference_id = SuiteConfig().row_ids(learned=True)
    assert floor_tag("reliable-first", RELIABILITY_FLOOR) in learned_id and "floor" not in reference_id


def test_row_keys_name_the_search_of_costed_action_sets():
    from planning.learned import search_tag
    from planning.suite import SuiteConfig

    # rows planned with the w = 1 search alone (before the greedier second search) rerun
    assert search_tag("reliable-first") and search_tag("cost") and not search_tag("centred-first")
    learned_id, reference_id = SuiteConfig().row_ids(learned=True)
    assert learned_id.endswith(search_tag("reliable-first")) and "search" not in reference_id


def test_problems_are_deterministic_and_start_as_named():
    from perception import predicates
    from perception.world import TabletopWorld

    a = rearrangement.problem("stacked-towers", 5, 3)
    b = rearrangement.problem("stacked-towers", 5, 3)
    assert a[0] == b[0] and a[1] == b[1] and a[2] == b[2]
    seeds = {rearrangement.problem(f, n, i)[0] for f in rearrangement.FAMILIES for n in (2, 10) for i in (0, 999)}
    assert len(seeds) == len(rearrangement.FAMILIES) * 4  # no two problems share a seed
    stacked = 0
    with TabletopWorld() as world:
        for i in range(5):
            _, scene, _, _ = rearrangement.problem("stacked-piles", 4, i)
            world.place(scene.types, scene.positions)
            world.settle()
            stacked += max(predicates.stack_heights(world.observe())) > 1
    assert stacked >= 3


def test_tower_reversal_starts_from_one_standing_tower_and_asks_for_it_upside_down():
    from perception import predicates
    from perception.world import TabletopWorld
    from planning import goals

    _, scene, goal, goal_seed = rearrangement.problem("tower-reversal", 8, 0)
    assert goal_seed is None and goal.towers == ((7, 6, 5, 4, 3, 2, 1, 0),)
    with TabletopWorld() as world:
        world.place(scene.types, scene.positions)
        world.settle()
        f = world.observe()
        assert predicates.stack_heights(f) == [8]
        assert goals.towers_stand(f, [tuple(range(8))])  # o0 at the bottom, as the goal assumes


@pytest.mark.parametrize("argv", [["--objects", "11"], ["--problems", "0"], ["--run", "x"], ["--obs-noise", "-2"],
                                  ["--actions", "nope"]])
def test_bad_input_is_one_line_and_exit_2(tmp_path, capsys, argv):
    assert rearrangement.main([*argv, "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and "\n" not in err


def test_row_keys_name_what_the_learned_pair_is_not_only_where_it_lies():
    """A domain extracted again into the same folder (here: another reading recorded in its
    stats) gives other row keys, so a resumed benchmark does not count the old rows."""
    from planning.learned import content_tag
    from planning.solve import SolveConfig, load_learned
    from planning.suite import SuiteConfig
    from symbolic.operators import OperatorSet

    model, ops = load_learned(SolveConfig())
    tag = content_tag((model, ops))
    other = OperatorSet.from_json({**ops.to_json(), "stats": {**ops.stats, "pair_cap": 0.1}})
    assert content_tag((model, other)) != tag and content_tag((model, ops)) == tag
    learned_id, reference_id = SuiteConfig(content=tag).row_ids(learned=True)
    assert tag in learned_id and "content" not in reference_id


def test_a_reversal_whose_goal_tower_cannot_stand_is_drawn_again_elsewhere():
    # problem 18 at 10 objects: at its first goal spot the reversed tower of 10 falls when built
    from perception.world import TabletopWorld
    from planning import goals

    seed, scene, goal, _ = rearrangement.problem("tower-reversal", 10, 18)
    seed1, scene1, goal1, _ = rearrangement.problem("tower-reversal", 10, 18, attempt=1)
    assert scene1 == scene and goal1 == goal and seed1 != seed  # the same blocks, another spot
    with TabletopWorld() as world:
        with pytest.raises(goals.GoalError):
            goals.build_goal_scene(world, scene, list(goal.towers), seed=seed)
        assert goals.towers_stand(goals.build_goal_scene(world, scene, list(goal.towers), seed=seed1), goal.towers)
