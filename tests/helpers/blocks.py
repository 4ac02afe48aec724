"""A toy blocks world with true blocksworld semantics, the ground truth of the symbolic tests
(tests/test_symbolic_blocksworld.py, tests/test_symbolic_put_down.py).

Symbols of object i:
  b0 = clear (nothing on it), b1 = on the table, b2 = "long" (a fixed type bit);
relation heads: r0 = on(a, b) (a directly on b), and in the "above" world also
  r1 = above(a, b) (a somewhere above b in the same tower).
Action (x, g, y, r): pick x at grasp offset g, release on y at offset r. Picking x lifts x with
the whole sub-tower standing on it (``lift_subtower``; otherwise, as in classic blocksworld,
picking a block that is not clear fails). If y is not clear, or y is part of the carried
sub-tower, nothing happens. Releasing with r != 0 on a short y (b2 off) makes the carried
sub-tower fall onto the table next to y. The grasp offset has no effect.
"""
from __future__ import annotations

import numpy as np


class Blocks:
    def __init__(self, towers, long, lift_subtower=True):
        self.towers = [list(t) for t in towers]  # bottom -> top
        self.long = list(long)
        self.lift_subtower = lift_subtower

    @property
    def n(self):
        return len(self.long)

    def copy(self):
        return Blocks(self.towers, self.long, self.lift_subtower)

    def where(self, o):
        for t in self.towers:
            if o in t:
                return t, t.index(o)
        raise KeyError(o)

    def subtower(self, o):
        t, i = self.where(o)
        return t[i:]

    def symbols(self, n_heads):
        n = self.n
        bits = np.zeros((n, 3), dtype=bool)
        rel = np.zeros((n_heads, n, n), dtype=bool)
        for t in self.towers:
            for i, o in enumerate(t):
                bits[o, 0] = i == len(t) - 1
                bits[o, 1] = i == 0
                if i > 0:
                    rel[0, o, t[i - 1]] = True
                if n_heads > 1:
                    for below in t[:i]:
                        rel[1, o, below] = True
        bits[:, 2] = self.long
        return bits, rel

    def step(self, x, g, y, r):
        s = self.copy()
        if x == y:
            raise ValueError("x == y")
        ty, iy = s.where(y)
        tx, ix = s.where(x)
        if iy != len(ty) - 1 or y in tx[ix:]:
            return s  # y not clear or carried: the release fails, nothing moves
        if not s.lift_subtower and ix != len(tx) - 1:
            return s  # x not clear
        moving = tx[ix:]
        del tx[ix:]
        if not tx:
            s.towers.remove(tx)
        if r != 0 and not s.long[y]:
            s.towers.append(moving)  # falls off the short block onto the table
        else:
            ty.extend(moving)
        return s

    @staticmethod
    def random(n, rng, lift_subtower=True):
        order = list(rng.permutation(n))
        towers, i = [], 0
        while i < n:
            h = int(rng.integers(1, n - i + 1))
            towers.append([int(o) for o in order[i:i + h]])
            i += h
        return Blocks(towers, rng.random(n) < 0.5, lift_subtower)


def random_action(state, rng):
    x, y = (int(v) for v in rng.choice(state.n, size=2, replace=False))
    return x, int(rng.integers(-1, 2)), y, int(rng.integers(-1, 2))


def goal_literals(goal_state, names):
    """PDDL goal literals (r0 a b) for every on(a, b) of goal_state."""
    _, rel = goal_state.symbols(1)
    return [f"(r0 {names[a]} {names[b]})" for a, b in np.argwhere(rel[0])]
