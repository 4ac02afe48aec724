"""Scenes, goals, goal configurations and the physical success test.

Objects are `o0 .. o{N-1}`, in the scene's order. A `Goal` is either

- towers of named objects, bottom first: `"o2 o0 o3"` means o0 on o2, o3 on o0, o2 on the
  table; a one-block tower `"o1"` means o1 rests on the table. The goal configuration is
  built from the start scene (`build_goal_scene`): each tower centred at a free spot, the
  other objects where they are (those that were not on the table: at free table spots); or
- a goal scene (`load_goal_scene`, the JSON of `--scene`): the same blocks, placed as given
  and settled. It is reached when every block rests on what it rests on in the goal scene
  (the same `on` pairs and the same `on_table` blocks), wherever on the table that is.

Success is physical, read from the simulator's poses (`perception.predicates`), never from
the symbols a domain plans with. `Goal.distances` also measures how far each block ends from
its place in the goal configuration (the share within 5 cm: the authors' criterion).
"""

from __future__ import annotations

import itertools
import json
import pathlib
from dataclasses import dataclass

import numpy as np

from perception import predicates
from perception.world import (
    BLOCK_HALF,
    MAX_OBJECTS,
    TABLE_BODY_XY,
    TABLE_HALF_XY,
    TABLE_TOP_Z,
    TYPE_NAMES,
    WIDE_WORKSPACE,
    WORKSPACE,
    TabletopWorld,
    sample_layout,
    sample_piles,
)

ALIGN_TOL = 0.02  # m: a tower's blocks are centred on one another within this (x and y)
# random start scenes: every block on the table, random piles, or every block in one tower
STARTS = ("flat", "stacked", "tower")
REST_TOL = 0.005  # m: a goal scene's blocks move less than this while settling
NEAR = 0.05  # m: a block this close to its goal position counts as placed (the authors' criterion)
LIFTED_Z = 0.01  # m: a block whose centre is this far above a block resting on the table is not on the table


class GoalError(ValueError):
    """A goal or scene that cannot be used; the message is one line for the user."""


@dataclass(frozen=True)
class Scene:
    types: tuple[int, ...]
    positions: tuple[tuple[float, float, float], ...]
    orientations: tuple[tuple[float, float, float, float], ...] | None = None

    @property
    def names(self) -> list[str]:
        return [f"o{i}" for i in range(len(self.types))]

    def to_json(self) -> dict:
        out = {"types": [TYPE_NAMES[t] for t in self.types], "positions": [list(p) for p in self.positions]}
        if self.orientations is not None:
            out["orientations"] = [list(q) for q in self.orientations]
        return out

    @staticmethod
    def from_json(data: dict) -> "Scene":
        if not isinstance(data, dict) or "types" not in data or "positions" not in data:
            raise GoalError("scene JSON needs an object with 'types' (short/long) and 'positions' [x, y, z]")
        if not isinstance(data["types"], list) or not all(isinstance(t, str) for t in data["types"]):
            raise GoalError("scene JSON: 'types' must be a list of block types (short/long)")
        unknown = [t for t in data["types"] if t not in TYPE_NAMES]
        if unknown:
            raise GoalError(f"scene JSON: unknown block type {unknown[0]!r} (known: {', '.join(TYPE_NAMES)})")
        types = tuple(TYPE_NAMES.index(t) for t in data["types"])

        def numbers(rows, what):
            if not isinstance(rows, list) or not all(
                    isinstance(r, list) and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in r)
                    for r in rows):
                raise GoalError(f"scene JSON: '{what}' must be a list of lists of numbers")
            return tuple(tuple(float(v) for v in r) for r in rows)

        positions = numbers(data["positions"], "positions")
        orns = data.get("orientations")
        orientations = None if orns is None else numbers(orns, "orientations")
        if len(positions) != len(types) or any(len(p) != 3 for p in positions):
            raise GoalError("scene JSON: one [x, y, z] position per type is needed")
        if not np.all(np.isfinite(positions)):
            raise GoalError("scene JSON: positions must be finite numbers")
        if orientations is not None:
            if len(orientations) != len(types) or any(len(q) != 4 for q in orientations):
                raise GoalError("scene JSON: one [x, y, z, w] orientation per type is needed")
            if not np.all(np.isfinite(orientations)) or np.any(np.linalg.norm(orientations, axis=1) < 1e-6):
                raise GoalError("scene JSON: orientations must be finite, non-zero quaternions")
        if not 2 <= len(types) <= MAX_OBJECTS:
            raise GoalError(f"scene JSON: 2..{MAX_OBJECTS} objects are supported, got {len(types)}")
        return Scene(types, positions, orientations)


def random_scene(n_objects: int, seed: int, start: str = "flat") -> Scene:
    """A random scene of `n_objects` blocks of random types: `start="flat"`, every block on
    the table (`sample_layout`); `"stacked"`, random piles (`perception.world.sample_piles`);
    `"tower"`, one tower of them all, o0 at the bottom. The same seed gives the same types
    every way."""
    if not 2 <= n_objects <= MAX_OBJECTS:
        raise GoalError(f"--objects must be in 2..{MAX_OBJECTS}, got {n_objects}")
    if start not in STARTS:
        raise GoalError(f"unknown start {start!r}; expected one of {STARTS}")
    rng = np.random.default_rng(seed)
    types = rng.integers(0, 2, size=n_objects)
    try:
        if start == "flat":
            positions = sample_layout(types, rng)
        elif start == "stacked":
            positions = sample_piles(types, rng)
        else:
            positions = sample_piles(types, rng, p_new=0.0)  # one pile
    except ValueError as err:
        raise GoalError(str(err)) from None
    return Scene(tuple(int(t) for t in types), tuple(tuple(map(float, p)) for p in positions))


def load_scene(path, what: str = "scene") -> Scene:
    """A Scene from a JSON file; GoalError (one line, naming it `what`) when it cannot be used."""
    path = pathlib.Path(path)
    try:
        return Scene.from_json(json.loads(path.read_text()))
    except OSError as err:
        raise GoalError(f"cannot read {what} {path}: {err.strerror}") from None
    except json.JSONDecodeError as err:
        raise GoalError(f"{what} {path} is not valid JSON: {err.msg} (line {err.lineno})") from None


def parse_goal(towers: list[str], n_objects: int) -> list[tuple[int, ...]]:
    """["o2 o0 o3", "o1 o4"] -> [(2, 0, 3), (1, 4)], checked against the scene. A one-block
    tower ["o1"] -> [(1,)]: o1 on the table."""
    parsed, seen = [], set()
    if not towers:
        raise GoalError("no goal: give at least one --goal tower, bottom first")
    for text in towers:
        names = text.replace(",", " ").split()
        if not names:
            raise GoalError("an empty --goal tower")
        tower = []
        for name in names:
            if not (name.startswith("o") and name[1:].isdigit()) or int(name[1:]) >= n_objects:
                raise GoalError(f"unknown object {name!r}: the scene has o0..o{n_objects - 1}")
            index = int(name[1:])
            if index in seen:
                raise GoalError(f"object {name} appears twice in the goal")
            seen.add(index)
            tower.append(index)
        parsed.append(tuple(tower))
    return parsed


def lifted(scene: Scene) -> list[int]:
    """Objects of `scene` that do not rest on the table, read from its geometry: the centre
    more than LIFTED_Z above that of the same block resting on the table."""
    return [i for i, (t, p) in enumerate(zip(scene.types, scene.positions))
            if p[2] > TABLE_TOP_Z + BLOCK_HALF[t][2] + LIFTED_Z]


def goal_positions(scene: Scene, towers, seed: int = 0) -> np.ndarray:
    """Base positions of the goal configuration: each tower centred at a free spot on the
    table, blocks centred on one another; objects in no tower keep their place when they
    rest on the table in `scene`, and go to a free table spot when they do not (they may
    stand on a block that a tower moves)."""
    positions = np.array(scene.positions, dtype=float)
    in_tower = {i for t in towers for i in t}
    up = set(lifted(scene)) - in_tower
    rest = [i for i in range(len(scene.types)) if i not in in_tower and i not in up]
    moved = sorted(up)
    # A tower is as wide as its widest block; its spot keeps clear of the objects that stay.
    widths = [1 if any(scene.types[i] == 1 for i in tower) else 0 for tower in towers]
    widths += [scene.types[i] for i in moved]  # after the towers: flat starts draw what they always drew
    rng = np.random.default_rng(seed)
    chosen = _free_spots(positions[rest], [scene.types[i] for i in rest], widths, rng)
    for tower, (x, y) in zip(towers, chosen[: len(towers)]):
        z = TABLE_TOP_Z
        for i in tower:
            half = BLOCK_HALF[scene.types[i]][2]
            positions[i] = (x, y, z + half)
            z += 2 * half + 0.001  # a millimetre of air: the tower settles, no initial overlap
    for i, (x, y) in zip(moved, chosen[len(towers):]):
        positions[i] = (x, y, TABLE_TOP_Z + BLOCK_HALF[scene.types[i]][2])
    return positions


# m between a goal tower's footprint and every other tower or block, the first that fits: a
# tower goal says nothing about where its towers stand, so the goal scene stands them apart.
# The learned relations, fit on scenes of 2-4 blocks, read a block high on one tower as
# "above" a neighbour up to about 20 cm away, and such atoms in the goal no plan can reach
# (a 10-block goal of a 7- and a 3-block tower 11 cm apart: no plan in 30 s; 25 cm apart: a
# plan in 1 s). The narrower margin is what is left where the table holds no wider gaps.
GOAL_TOWER_MARGINS = (0.25, 0.05)
# m a goal tower's footprint keeps inside the table's far edge: WIDE_WORKSPACE reaches the edge,
# and a tower centred there hung half off and fell (WORKSPACE keeps 2.5 cm, and its draws are
# unchanged by this bound)
GOAL_EDGE_CLEARANCE = 0.02


def _free_spots(fixed_pos, fixed_types, tower_widths, rng, tries: int = 5000):
    """(x, y) of tower bases that keep clear of the fixed objects and of each other: by the
    first of GOAL_TOWER_MARGINS that fits, in WORKSPACE, or for a tower that finds no spot
    there, in WIDE_WORKSPACE."""
    placed = [(p[:2], np.array(BLOCK_HALF[t][:2])) for p, t in zip(fixed_pos, fixed_types)]
    spots = []
    for width in tower_widths:
        half = np.array(BLOCK_HALF[width][:2])
        for margin, area in itertools.product(GOAL_TOWER_MARGINS, (WORKSPACE, WIDE_WORKSPACE)):
            xy = _free_spot(placed, half, margin, area, rng, tries)
            if xy is not None:
                placed.append((xy, half))
                spots.append(xy)
                break
        else:
            raise GoalError("the goal towers do not fit on the table beside the other objects")
    return spots


def _free_spot(placed, half, margin, area, rng, tries):
    inner = TABLE_BODY_XY[0] + TABLE_HALF_XY[0] - GOAL_EDGE_CLEARANCE  # the footprint's farthest x
    x_hi = area[0][1] if area[0][1] + half[0] <= inner else inner - half[0]
    for _ in range(tries):
        xy = np.array((rng.uniform(area[0][0], x_hi), rng.uniform(area[1][0] + half[1], area[1][1] - half[1])))
        if all(np.any(np.abs(xy - q) > half + h + margin) for q, h in placed):
            return xy
    return None


def build_goal_scene(world: TabletopWorld, scene: Scene, towers, seed: int = 0) -> np.ndarray:
    """Place the goal configuration of `towers` from `scene` in `world` (a separate
    simulator), let it settle, and return its observed features; GoalError if the towers do
    not stand."""
    positions = goal_positions(scene, towers, seed)
    world.place(scene.types, positions)
    world.settle(max_steps=480)
    features = world.observe()
    if not towers_stand(features, towers):
        raise GoalError("the goal is physically impossible: its towers do not stand when built")
    return features


def load_goal_scene(path, start_scene: Scene, world: TabletopWorld) -> np.ndarray:
    """A goal scene from a JSON file (the format of `--scene`; or a Scene): as many blocks as
    `start_scene`, of the same types in the same order. It is placed in `world` (a separate
    simulator) and settled; GoalError when a block moves more than REST_TOL while settling
    (it floated, overlapped another, stood off the table or on a tower that cannot stand)
    or ends off the table. -> the settled goal features."""
    goal = path if isinstance(path, Scene) else load_scene(path, "goal scene")
    n, m = len(goal.types), len(start_scene.types)
    if n != m:
        raise GoalError(f"goal scene has {n} blocks, the start scene {m}")
    for i, (a, b) in enumerate(zip(goal.types, start_scene.types)):
        if a != b:
            raise GoalError(f"goal scene o{i} is {TYPE_NAMES[a]}, in the start scene {TYPE_NAMES[b]}")
    return place_resting(world, goal, "goal scene")


def place_resting(world: TabletopWorld, scene: Scene, what: str = "scene") -> np.ndarray:
    """Place `scene` in `world` and settle it; GoalError (naming `what`) when a block moves
    more than REST_TOL while settling (it floated, overlapped another, stood off the table
    or on a tower that cannot stand) or ends off the table. -> the settled features."""
    n = len(scene.types)
    world.place(scene.types, scene.positions, scene.orientations)
    placed = world.observe()
    world.step(60)  # half a second: a block that starts at rest but cannot stay so gets moving
    world.settle(max_steps=480)
    features = world.observe()
    moved = np.linalg.norm(features[:, 2:5] - placed[:, 2:5], axis=1)
    worst = int(np.argmax(moved))
    if not world.all_on_table():
        off = [f"o{i}" for i in range(n) if features[i, 4] <= TABLE_TOP_Z or not _over_table(features[i])]
        raise GoalError(f"{what}: {', '.join(off) or f'o{worst}'} falls off the table")
    if moved[worst] > REST_TOL:
        raise GoalError(f"{what} does not rest as given: o{worst} moves {moved[worst] * 100:.1f} cm while "
                        "settling (floating, overlapping, off the table, or a tower that cannot stand)")
    return features


def _over_table(row) -> bool:
    return bool(np.all(np.abs(row[2:4] - np.array(TABLE_BODY_XY)) < np.array(TABLE_HALF_XY)))


def towers_stand(features: np.ndarray, towers, tol: float = ALIGN_TOL) -> bool:
    """Physical success: in each tower every block rests on the one below it, centred
    within `tol` in x and y, and the bottom block is on the table with nothing under it
    (for a one-block tower that is all)."""
    on = predicates.on(features)
    on_table = predicates.on_table(features)
    for tower in towers:
        if not on_table[tower[0]] or on[tower[0]].any():
            return False
        for below, above in zip(tower[:-1], tower[1:]):
            if not on[above, below]:
                return False
            if np.abs(features[above, 2:4] - features[below, 2:4]).max() > tol:
                return False
    return True


def resting_relations_equal(features: np.ndarray, goal_features: np.ndarray) -> bool:
    """Every block rests on what it rests on in the goal scene: the same `on` pairs and the
    same blocks on the table."""
    return (np.array_equal(predicates.on(features), predicates.on(goal_features))
            and np.array_equal(predicates.on_table(features), predicates.on_table(goal_features)))


def min_moves(features: np.ndarray, towers) -> int:
    """A lower bound on the actions needed: blocks of goal towers not yet in final place
    (the bottom block is in place when it is on the table with nothing under it, a block
    above when the tower below it is complete and it rests on its goal support)."""
    on = predicates.on(features)
    on_table = predicates.on_table(features)
    moves = 0
    for tower in towers:
        ok = bool(on_table[tower[0]]) and not on[tower[0]].any()
        moves += 0 if ok else 1
        for below, above in zip(tower[:-1], tower[1:]):
            ok = ok and bool(on[above, below])
            moves += 0 if ok else 1
    return moves


def min_moves_scene(features: np.ndarray, goal_features: np.ndarray) -> int:
    """A lower bound on the actions needed to reach a goal scene: the blocks not in final
    place, where a block is in final place when it rests on the same supports (table or
    blocks) as in the goal scene and those blocks are in final place. Every other block
    must move at least once."""
    on, goal_on = predicates.on(features), predicates.on(goal_features)
    table, goal_table = predicates.on_table(features), predicates.on_table(goal_features)
    n = len(features)
    same = [bool(table[i] == goal_table[i]) and np.array_equal(on[i], goal_on[i]) for i in range(n)]
    placed = [False] * n
    for _ in range(n):  # supports before what rests on them: n passes suffice
        placed = [same[i] and all(placed[j] for j in np.flatnonzero(goal_on[i])) for i in range(n)]
    return n - sum(placed)


@dataclass(frozen=True)
class Goal:
    """What to reach: towers (bottom first; a one-block tower: that block on the table) or
    a goal scene (the blocks resting as in it). Exactly one of the two is set."""

    towers: tuple[tuple[int, ...], ...] = ()
    scene: Scene | None = None

    def __post_init__(self):
        towers = tuple(tuple(int(i) for i in t) for t in self.towers)
        object.__setattr__(self, "towers", towers)
        if bool(towers) == (self.scene is not None):
            raise ValueError("a Goal has either towers or a goal scene")
        if any(not t for t in towers):
            raise ValueError("a goal tower has at least one block")

    @staticmethod
    def of(goal) -> "Goal":
        """A Goal as it is, or towers (a sequence of index tuples) as a tower Goal."""
        return goal if isinstance(goal, Goal) else Goal(towers=tuple(goal))

    @property
    def kind(self) -> str:
        return "towers" if self.towers else "scene"

    def to_json(self):
        """The towers as names, bottom first, or "scene"."""
        return [[f"o{i}" for i in t] for t in self.towers] if self.towers else "scene"

    def blocks(self, n_objects: int) -> list[int]:
        """The blocks the goal names: those of its towers, or every block of a goal scene."""
        return sorted({i for t in self.towers for i in t}) if self.towers else list(range(n_objects))

    def reached(self, final_features: np.ndarray, goal_features: np.ndarray | None = None) -> bool:
        """Physical success on the final poses: the towers stand (`towers_stand`), or every
        block rests as in the goal scene (`resting_relations_equal`; needs its features)."""
        if self.towers:
            return towers_stand(final_features, self.towers)
        if goal_features is None:
            raise ValueError("a goal scene is reached or not by its features: give goal_features")
        return resting_relations_equal(final_features, goal_features)

    def min_moves(self, features: np.ndarray, goal_features: np.ndarray | None = None) -> int | None:
        """A lower bound on the actions needed (None for a scene goal without its features)."""
        if self.towers:
            return min_moves(features, self.towers)
        return None if goal_features is None else min_moves_scene(features, goal_features)

    def distances(self, final_features: np.ndarray, goal_features: np.ndarray) -> dict:
        """How far each block's centre ends from its place in the goal configuration (the
        goal scene, or for towers the one `build_goal_scene` built), in metres, and the share
        of blocks within NEAR (5 cm)."""
        d = np.linalg.norm(np.asarray(final_features)[:, 2:5] - np.asarray(goal_features)[:, 2:5], axis=1)
        return {
            "per_object_m": {f"o{i}": round(float(v), 4) for i, v in enumerate(d)},
            "mean_m": round(float(d.mean()), 4),
            "max_m": round(float(d.max()), 4),
            "within_5cm": float(np.mean(d <= NEAR)),
        }
