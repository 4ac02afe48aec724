"""The paper's action, one call of the pick-and-place skill (`perception.world` executes it):
grasp an object at its centre or OFFSET to the left/right of it (along y), release it above
another object at its centre or OFFSET to the left/right of it; and the table placement
(ours, `Action.put_down`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

OFFSET = 0.075  # metres per unit of grasp/release offset, along y


@dataclass(frozen=True)
class Action:
    """One skill call; offsets are in units of OFFSET along y.

    The paper's pick-and-place: grasp `grasp_obj` at `grasp_offset`, release it on
    `target_obj` at `release_offset`. The table placement (ours, `Action.put_down`) is written
    with `target_obj == grasp_obj` and `release_offset == 0`: release on the table at the free
    spot nearest to the object's own place (`free_table_spot`). That encoding keeps every
    index valid, and a model's per-object action row then marks the grasped object as its
    own target, which no pick-and-place does.
    """

    grasp_obj: int
    grasp_offset: int
    target_obj: int
    release_offset: int

    @property
    def to_table(self) -> bool:
        return self.grasp_obj == self.target_obj

    def as_array(self) -> np.ndarray:
        return np.array(
            (self.grasp_obj, self.grasp_offset, self.target_obj, self.release_offset), dtype=np.int64
        )

    @staticmethod
    def put_down(grasp_obj: int, grasp_offset: int = 0) -> "Action":
        return Action(int(grasp_obj), int(grasp_offset), int(grasp_obj), 0)

    @staticmethod
    def random(n_objects: int, rng: np.random.Generator, table_share: float = 0.0) -> "Action":
        """A uniform pick-and-place, or with probability `table_share` a table placement of a
        uniform object at a uniform grasp offset. `table_share == 0` draws exactly what the
        paper's action set alone drew before (same generator calls)."""
        if table_share > 0.0 and rng.random() < table_share:
            return Action.put_down(int(rng.integers(n_objects)), int(rng.integers(-1, 2)))
        grasp, target = rng.choice(n_objects, size=2, replace=False)
        offsets = rng.integers(-1, 2, size=2)
        return Action(int(grasp), int(offsets[0]), int(target), int(offsets[1]))
