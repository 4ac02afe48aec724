"""Scenes, stacking goals, goal configurations and the physical success test.

A goal is one or more towers of named objects, bottom first: `"o2 o0 o3"` means o0 on o2,
o3 on o0, o2 on the table. Objects are `o0 .. o{N-1}`, in the scene's order.
"""

from __future__ import annotations

import json
import pathlib
from dataclasses import dataclass

import numpy as np

from perception import predicates
from perception.world import (
    BLOCK_HALF,
    MAX_OBJECTS,
    TABLE_TOP_Z,
    TYPE_NAMES,
    WORKSPACE,
    TabletopWorld,
    sample_layout,
)

ALIGN_TOL = 0.02  # m: a tower's blocks are centred on one another within this (x and y)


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
        try:
            types = tuple(TYPE_NAMES.index(t) for t in data["types"])
            positions = tuple(tuple(float(v) for v in p) for p in data["positions"])
            orns = data.get("orientations")
            orientations = None if orns is None else tuple(tuple(float(v) for v in q) for q in orns)
        except (KeyError, TypeError, ValueError) as err:
            raise GoalError(f"scene JSON needs 'types' (short/long) and 'positions' [x, y, z]: {err}") from None
        if len(positions) != len(types) or any(len(p) != 3 for p in positions):
            raise GoalError("scene JSON: one [x, y, z] position per type is needed")
        if not 2 <= len(types) <= MAX_OBJECTS:
            raise GoalError(f"scene JSON: 2..{MAX_OBJECTS} objects are supported, got {len(types)}")
        return Scene(types, positions, orientations)


def random_scene(n_objects: int, seed: int) -> Scene:
    if not 2 <= n_objects <= MAX_OBJECTS:
        raise GoalError(f"--objects must be in 2..{MAX_OBJECTS}, got {n_objects}")
    rng = np.random.default_rng(seed)
    types = rng.integers(0, 2, size=n_objects)
    try:
        positions = sample_layout(types, rng)
    except ValueError as err:
        raise GoalError(str(err)) from None
    return Scene(tuple(int(t) for t in types), tuple(tuple(map(float, p)) for p in positions))


def load_scene(path) -> Scene:
    path = pathlib.Path(path)
    try:
        return Scene.from_json(json.loads(path.read_text()))
    except OSError as err:
        raise GoalError(f"cannot read scene {path}: {err.strerror}") from None
    except json.JSONDecodeError as err:
        raise GoalError(f"scene {path} is not valid JSON: {err.msg} (line {err.lineno})") from None


def parse_goal(towers: list[str], n_objects: int) -> list[tuple[int, ...]]:
    """["o2 o0 o3", "o1 o4"] -> [(2, 0, 3), (1, 4)], checked against the scene."""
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
    if all(len(t) == 1 for t in parsed):
        raise GoalError("every goal tower has one block: nothing to stack")
    return parsed


def goal_positions(scene: Scene, towers: list[tuple[int, ...]], seed: int = 0) -> np.ndarray:
    """Base positions of the goal configuration: each tower centred at a free spot on the
    table, blocks centred on one another; objects in no tower keep their place."""
    positions = np.array(scene.positions, dtype=float)
    in_tower = {i for t in towers for i in t}
    rest = [i for i in range(len(scene.types)) if i not in in_tower]
    # A tower is as wide as its widest block; its spot keeps clear of the objects that stay.
    widths = [1 if any(scene.types[i] == 1 for i in tower) else 0 for tower in towers]
    rng = np.random.default_rng(seed)
    chosen = _free_spots(positions[rest], [scene.types[i] for i in rest], widths, rng)
    for tower, (x, y) in zip(towers, chosen):
        z = TABLE_TOP_Z
        for i in tower:
            half = BLOCK_HALF[scene.types[i]][2]
            positions[i] = (x, y, z + half)
            z += 2 * half + 0.001  # a millimetre of air: the tower settles, no initial overlap
    return positions


def _free_spots(fixed_pos, fixed_types, tower_widths, rng, tries: int = 5000):
    """(x, y) of tower bases that keep clear of the fixed objects and of each other."""
    placed = [(p[:2], np.array(BLOCK_HALF[t][:2])) for p, t in zip(fixed_pos, fixed_types)]
    spots = []
    margin = 0.05
    for width in tower_widths:
        half = np.array(BLOCK_HALF[width][:2])
        for _ in range(tries):
            xy = np.array(
                (rng.uniform(*WORKSPACE[0]), rng.uniform(WORKSPACE[1][0] + half[1], WORKSPACE[1][1] - half[1]))
            )
            if all(np.any(np.abs(xy - q) > half + h + margin) for q, h in placed):
                placed.append((xy, half))
                spots.append(xy)
                break
        else:
            raise GoalError("the goal towers do not fit on the table beside the other objects")
    return spots


def build_goal_scene(world: TabletopWorld, scene: Scene, towers, seed: int = 0) -> np.ndarray:
    """Place the goal configuration in `world` (a separate simulator), let it settle, and
    return its observed features; GoalError if the towers do not stand."""
    positions = goal_positions(scene, towers, seed)
    world.place(scene.types, positions)
    world.settle(max_steps=480)
    features = world.observe()
    if not towers_stand(features, towers):
        raise GoalError("the goal is physically impossible: its towers do not stand when built")
    return features


def towers_stand(features: np.ndarray, towers, tol: float = ALIGN_TOL) -> bool:
    """Physical success: in each tower every block rests on the one below it, centred
    within `tol` in x and y, and the bottom block is on the table."""
    on = predicates.on(features)
    on_table = predicates.on_table(features)
    for tower in towers:
        if not on_table[tower[0]]:
            return False
        for below, above in zip(tower[:-1], tower[1:]):
            if not on[above, below]:
                return False
            if np.abs(features[above, 2:4] - features[below, 2:4]).max() > tol:
                return False
    return True


def min_moves(features: np.ndarray, towers) -> int:
    """A lower bound on the actions needed: blocks of goal towers not yet in final place
    (a block is in place when the tower below it is complete and it rests on its goal
    support)."""
    on = predicates.on(features)
    on_table = predicates.on_table(features)
    moves = 0
    for tower in towers:
        ok = bool(on_table[tower[0]]) and not on[tower[0]].any()
        for below, above in zip(tower[:-1], tower[1:]):
            ok = ok and bool(on[above, below])
            moves += 0 if ok else 1
    return moves
