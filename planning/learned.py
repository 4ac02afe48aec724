"""The learned domain as an execution adapter: the model's symbols are the state.

The scene is encoded with the trained model's deterministic symbol function
(`learning.symbols.encode`, state frame), giving per object the bits `b<k>` and per head the
relation atoms `r<h>(a, b)`. The goal is never written by hand: the goal configuration is
built and settled in a separate simulator, encoded the same way, and the goal literals are
taken from it:

- `relations` (default): for every ordered pair of objects in the same goal tower and every
  relation head, the atom as it is in the goal scene (positive or negated). These are the
  facts that make a tower a tower in the model's own vocabulary, and they do not depend on
  where on the table the tower stands.
- `relations+bits`: also every bit of every tower object, positive or negated.
"""

from __future__ import annotations

import numpy as np

from perception.world import Action
from symbolic.pddl import domain_problem, make_problem

GOAL_MODES = ("relations", "relations+bits")


class LearnedAdapter:
    def __init__(self, model, operators, goal_features: np.ndarray, towers, goal_mode: str = "relations"):
        if goal_mode not in GOAL_MODES:
            raise ValueError(f"unknown goal mode {goal_mode!r}; expected one of {GOAL_MODES}")
        if model.config.frame != "state":
            raise ValueError("planning needs a model trained in the state frame (--frame state)")
        self.model, self.operators, self.towers = model, operators, towers
        self.domain = domain_problem(operators)
        n_bits = sum(1 for f in self.domain.fluents if f.arity == 1)
        n_heads = sum(1 for f in self.domain.fluents if f.arity == 2)
        bits, rel = self.encode(goal_features)
        if bits.shape[1] != n_bits or rel.shape[0] != n_heads:
            raise ValueError(
                f"the domain has {n_bits} bits and {n_heads} relation heads but the model gives "
                f"{bits.shape[1]} and {rel.shape[0]}: domain and model do not match"
            )
        self.goal_literals = self._goal_literals(bits, rel, towers, goal_mode)

    def encode(self, features: np.ndarray):
        from learning.symbols import encode

        mask = np.ones((1, len(features)), dtype=bool)
        bits, rel = encode(self.model, features[None].astype(np.float32), mask)
        return bits[0], rel[0]  # (N, B), (H, N, N)

    @staticmethod
    def _goal_literals(bits, rel, towers, goal_mode) -> list[str]:
        literals = []

        def add(atom: str, value: bool):
            literals.append(atom if value else f"(not {atom})")

        for tower in towers:
            for a in tower:
                for b in tower:
                    if a != b:
                        for h in range(rel.shape[0]):
                            add(f"(r{h} o{a} o{b})", bool(rel[h, a, b]))
                if goal_mode == "relations+bits":
                    for k in range(bits.shape[1]):
                        add(f"(b{k} o{a})", bool(bits[a, k]))
        return literals

    # --- the adapter interface of planning.execute ----------------------------------------
    def atoms(self, features) -> set[str]:
        bits, rel = self.encode(features)
        atoms = {f"b{k}(o{i})" for i, k in np.argwhere(bits)}
        atoms |= {f"r{h}(o{i}, o{j})" for h, i, j in np.argwhere(rel)}
        return atoms

    def goal_holds(self, atoms: set[str]) -> bool:
        for literal in self.goal_literals:
            positive = not literal.startswith("(not ")
            body = literal[5:-1] if not positive else literal
            name, *args = body.strip("()").split()
            if ((f"{name}({', '.join(args)})" in atoms) != positive):
                return False
        return True

    def problem(self, features):
        bits, rel = self.encode(features)
        names = [f"o{i}" for i in range(len(features))]
        return make_problem(self.domain, names, bits, rel, self.goal_literals)

    def to_action(self, step, features) -> Action:
        name, args = step
        grasp_offset, release_offset = self.operators.by_name(name).offset
        x, y = (int(a[1:]) for a in args)
        return Action(x, int(grasp_offset), y, int(release_offset))
