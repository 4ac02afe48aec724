"""The learned domain as an execution adapter: the model's symbols are the state.

The scene is encoded with the trained model's deterministic symbol function
(`learning.symbols.encode`, state frame), giving per object the bits `b<k>` and per head the
relation atoms `r<h>(a, b)`. The goal is never written by hand: the goal configuration is
built and settled in a separate simulator, encoded the same way, and the goal literals are
taken from it:

Tower goals (`goal.towers`):

- `adjacent` (default): for each block of a goal tower and the block right below it, the
  atom of every relation head in both directions, positive or negated, as it is in the goal
  scene; and for each tower's bottom block b and every other object o, the atoms r_h(b, o)
  as they are in the goal scene, where b rests on the table: what pins the bottom to the
  table (a one-block tower is that pin alone); and for each tower block t and every object o
  outside the tower, the atoms r_h(o, t) as in the goal scene: nothing else stands on or above
  t (a block that rode along when t was moved would otherwise sit between two tower blocks
  while their own atoms, "above", still held). The pins and the "nothing else above" atoms
  are those of the heads that order the encoded goal scene (`strict_order_heads`: the
  learned "above"; every head where none does): the other heads between blocks of different
  towers depend on where the towers stand and how high, which a tower goal does not ask,
  and asking for them made plans fail on relations the operators do not predict. In a tower
  taller than the data's the learned "above" misses pairs far apart and is no strict order:
  the planner is still asked for every head (`goal_literals`; asking for less lost
  validation problems: the wider pins guide the search), but the run holds to the pins in
  the heads that are acyclic orders (`stop_literals`, `tower_order_heads`): it stops, and
  reads its symbolic success, once they hold (a traced 9-block problem reached its towers,
  was read as not reached in a head between the two towers, and was torn down). A tower is
  a chain of such pairs, and the atoms do not depend on where on the table it stands. Pairs
  two or more levels apart are left out: the operators were fit on 2-4 object scenes where
  such pairs are rare, and asking for them made every 4-high tower unsolvable in the default
  domain.
- `relations`: every ordered pair of objects in the same goal tower, every head (and the pins).
- `relations+bits`: those and every bit of every tower object, positive or negated.

Goal scenes (`goal.scene`, a whole configuration): every relation atom between every ordered
pair of objects, as it is in the encoded goal scene (bits are left out: they describe the
objects, not the configuration); with `adjacent` (the default) pairs two or more steps apart
in a head that the encoded goal scene shows as a strict order (transitive and antisymmetric:
"above"; or, as the learned "above" of a tall pile, antisymmetric and acyclic with some far
pairs missing) are left out, as in a tower goal (`chain_distant_pairs`): a pile is then a chain of
adjacent pairs, and the planner is not asked for patterns between far-apart blocks that the
operators, fit on 2-4 object scenes, rarely produce; and pairs that no order head relates
(blocks of different piles) keep the order heads' atoms only, as a tower goal's pins do.
"""

from __future__ import annotations

import numpy as np

from perception.world import Action
from symbolic.pddl import domain_problem, make_problem

GOAL_MODES = ("adjacent", "relations", "relations+bits")
# centred-first: the centred operators, then all (a hand-set preference); all / centred: one
# set; cost: all operators, each costing symbolic.pddl.operator_cost (from its measured
# reliability, else its leaf probability), and the planner minimises the plan's cost: a
# preference learned from data.
# centred-first-cost (the default): centred-first with those costs in each set, so that among
# the centred operators the planner prefers the steps the data says go as predicted (a domain
# extracted with --reliability-depth knows e.g. that picking a covered block rarely does).
# reliable-first: centred-first-cost, with the centred operators whose reliability is at least
# RELIABILITY_FLOOR (`reliable_only`) tried before them.
ACTION_SETS = ("centred-first", "all", "centred", "cost", "centred-first-cost", "reliable-first")
COSTED = ("cost", "centred-first-cost", "reliable-first")
# Selected on validation problems (benchmarks.rearrangement --first 200: stacked towers and
# piles at 6-10 objects, seeds disjoint from every reported problem) between 0.6 and 0.65, which
# give the embedded domain different first sets (docs/design.md, on `--actions`): a choice
# made on this domain's reliabilities, not a law.
RELIABILITY_FLOOR = 0.65
DEFAULT_ACTIONS = "reliable-first"
UNTAGGED_FLOOR = 0.6  # the floor of benchmark rows made before it was an option: their keys name none


def floor_tag(actions: str, floor: float) -> str:
    """The part of a benchmark row's key that names the reliability floor (resumed rows count
    only for the floor they were made with): empty where the floor plays no part or is the
    one rows made before the option had."""
    return "" if actions != "reliable-first" or floor == UNTAGGED_FLOOR else f"|floor={floor:g}"


def content_tag(learned) -> str:
    """The part of a benchmark row's key that names what the learned pair `learned` = (model,
    operators) is, not where it lies: the model's weights (learning.checkpoint.fingerprint) and
    the domain's operators.json content (its reading among them), so that a row made with
    another model or domain in the same folders does not count."""
    import hashlib
    import json

    from learning.checkpoint import fingerprint

    model, ops = learned
    text = json.dumps(ops.to_json(), sort_keys=True).encode()
    return f"|content={fingerprint(model)}-{hashlib.sha256(text).hexdigest()[:12]}"


def search_tag(actions: str) -> str:
    """The part of a benchmark row's key that names the search of a costed action set (w = 1,
    then w = 3: planning.planner.search_stages): rows made while it was w = 1 alone name none,
    so they rerun."""
    return "|cost-search=w1-then-w3" if actions in COSTED else ""


def centred_only(operators):
    """The operators learned for the centred action kind (g=0, r=0) and for the table
    placement grasped at the centre (g=0), executed as such.

    The goal scene is a centred tower, but the learned symbols barely tell a block resting
    centred on another from one resting 7.5 cm off its centre (on a long block's end, or
    leaning on a short one): a plan through off-centre operators then reaches the goal
    symbolically and not physically. Planning with the centred kind only is the
    stacking skill of the paper's action space; the operators themselves stay as learned.
    Without a put-down in the domain a centred action always puts the block on top of
    another, so a wrong stack cannot be undone with it alone: `actions="centred-first"` (and
    the default, "centred-first-cost") plans with the centred operators and falls back to all
    operators when that finds no plan.
    """
    from dataclasses import replace

    from symbolic.operators import TABLE_R

    centred = ((0, 0), (0, TABLE_R))  # the centred pick-and-place, the centred put-down
    keep = tuple(replace(op, offsets=(k,)) for op in operators.operators for k in centred if k in op.offsets)
    if not any(op.offsets == ((0, 0),) for op in keep):  # put-downs alone stack nothing
        raise ValueError("the domain has no operator for the centred action (g=0, r=0)")
    return replace(operators, operators=keep)


def reliable_only(operators, floor: float = RELIABILITY_FLOOR):
    """The operators whose measured reliability (`Operator.reliability`: the share of their
    training transitions whose whole post-state they predict) is at least `floor`; None when
    the domain carries no reliabilities or the floor removes nothing (the set would repeat).

    A plan is a chain of bets: a step that held in 2% of the data fails in execution, and
    the replan after it starts from a scene (a toppled tower) the data rarely shows. Costs
    alone (1 + round(-10 ln p)) leave such a step in reach of the weighted search when the
    reliable route is longer; planning first without it (a determinisation that drops the
    unlikely outcomes) keeps it for when nothing else reaches the goal."""
    from dataclasses import replace

    ops = operators.operators
    if any(op.reliability is None for op in ops):
        return None
    keep = tuple(op for op in ops if op.reliability >= floor)
    if len(keep) == len(ops) or not keep:
        return None
    return replace(operators, operators=keep)


def strict_order_heads(rel: np.ndarray) -> list[int]:
    """The heads of `rel` (H, N, N) whose relation among distinct objects is, in this scene, a
    strict order that holds somewhere: the acyclic orders (`acyclic_order_heads`) that are
    also transitive (e.g. a learned "above"; not "not on", nor a head that holds for every pair)."""
    distinct = ~np.eye(rel.shape[1], dtype=bool)
    heads = []
    for h in acyclic_order_heads(rel):
        R = rel[h].astype(bool) & distinct
        if not (((R.astype(np.int64) @ R.astype(np.int64)) > 0) & ~R & distinct).any():  # a -> c -> b: a -> b
            heads.append(h)
    return heads


def acyclic_order_heads(rel: np.ndarray) -> list[int]:
    """The heads of `rel` (H, N, N) whose relation among distinct objects holds somewhere and
    is, in this scene, antisymmetric and acyclic: a strict order, or one with pairs missing
    (the learned "above" of a tall pile misses some far pairs: it was fit on 2-4 objects)."""
    N = rel.shape[1]
    distinct = ~np.eye(N, dtype=bool)
    return [h for h, R in enumerate(rel.astype(bool) & distinct)
            if R.any() and not (R & R.T).any() and not (reachable(R) & ~distinct).any()]


def tower_order_heads(rel: np.ndarray) -> list[int]:
    """The heads that order an encoded tower goal scene: the strict orders
    (`strict_order_heads`), else the acyclic ones (`acyclic_order_heads`: the learned "above"
    of a tower taller than the data's misses pairs far apart, so it is not transitive)."""
    return strict_order_heads(rel) or acyclic_order_heads(rel)


def reachable(R: np.ndarray) -> np.ndarray:
    """(N, N) pairs joined by a path of one or more steps of R (N, N): its transitive closure."""
    C = R.astype(bool).copy()
    for _ in range(max(1, int(np.ceil(np.log2(max(len(R), 2)))))):
        C |= (C.astype(np.int64) @ C.astype(np.int64)) > 0
    return C


def chain_distant_pairs(rel: np.ndarray) -> np.ndarray:
    """(N, N) pairs (a, b) joined by a path of two or more steps, in either direction, in some
    head of `rel` (H, N, N) that orders this scene (`acyclic_order_heads`); heads that do not
    mark nothing."""
    N = rel.shape[1]
    far = np.zeros((N, N), dtype=bool)
    for h in acyclic_order_heads(rel):
        R = rel[h].astype(bool) & ~np.eye(N, dtype=bool)
        far |= (R.astype(np.int64) @ reachable(R).astype(np.int64)) > 0  # a -> c -> ... -> b
    return far | far.T


class LearnedAdapter:
    def __init__(self, model, operators, goal_features: np.ndarray, goal, goal_mode: str = "adjacent",
                 actions: str = DEFAULT_ACTIONS, reliability_floor: float = RELIABILITY_FLOOR):
        if goal_mode not in GOAL_MODES:
            raise ValueError(f"unknown goal mode {goal_mode!r}; expected one of {GOAL_MODES}")
        if actions not in ACTION_SETS:
            raise ValueError(f"unknown action set {actions!r}; expected one of {ACTION_SETS}")
        if not 0.0 <= reliability_floor <= 1.0:
            raise ValueError(f"the reliability floor must be in [0, 1], got {reliability_floor}")
        if model.config.frame != "state":
            raise ValueError("planning needs a model trained in the state frame (--frame state)")
        # operator sets to plan with, in order of preference; self.operators: the active one
        if actions in ("all", "cost"):
            self.action_sets = [operators]
        elif actions == "centred":
            self.action_sets = [centred_only(operators)]  # raises when there is none
        elif any((0, 0) in op.offsets for op in operators.operators):  # centred-first(-cost)
            self.action_sets = [centred_only(operators), operators]
        else:  # centred-first without centred operators: all of them
            self.action_sets = [operators]
        if actions == "reliable-first":  # the reliable ones of the preferred set first
            first = reliable_only(self.action_sets[0], reliability_floor)
            self.action_sets = [s for s in (first, *self.action_sets) if s is not None]
        self.domains = [domain_problem(ops, costs=actions in COSTED) for ops in self.action_sets]
        from planning.goals import Goal

        self.model, self.goal = model, Goal.of(goal)
        self._last_encoded = None  # (scene key, symbols): `encode`
        self.operators, self.domain = self.action_sets[0], self.domains[0]
        n_bits = sum(1 for f in self.domain.fluents if f.arity == 1)
        n_heads = sum(1 for f in self.domain.fluents if f.arity == 2)
        bits, rel = self.encode(goal_features)
        if bits.shape[1] != n_bits or rel.shape[0] != n_heads:
            raise ValueError(
                f"the domain has {n_bits} bits and {n_heads} relation heads but the model gives "
                f"{bits.shape[1]} and {rel.shape[0]}: domain and model do not match"
            )
        towers = tuple(self.goal.towers)
        # planned for: the pins in the strict order heads, else every head; held to (the run
        # stops, goal_holds): in the heads that order the scene (tower_order_heads), which for
        # a tower taller than the data's ask less (`stop_literals`)
        self.goal_literals = self._goal_literals(bits, rel, towers, goal_mode, strict_order_heads)
        self.stop_literals = self._goal_literals(bits, rel, towers, goal_mode, tower_order_heads)

    def encode(self, features: np.ndarray):
        """The scene's symbols, (N, B) bits and (H, N, N) relations (read-only). A run asks for
        one scene's symbols many times (its atoms, each problem, the goal test): the last
        scene's are kept."""
        from learning.symbols import encode

        features = np.asarray(features, dtype=np.float32)
        key = (features.shape, features.tobytes())
        if self._last_encoded is None or self._last_encoded[0] != key:
            mask = np.ones((1, len(features)), dtype=bool)
            bits, rel = encode(self.model, features[None], mask)
            bits, rel = bits[0], rel[0]  # (N, B), (H, N, N)
            bits.setflags(write=False)
            rel.setflags(write=False)
            self._last_encoded = (key, (bits, rel))
        return self._last_encoded[1]

    @staticmethod
    def _goal_literals(bits, rel, towers, goal_mode, order_heads=strict_order_heads) -> list[str]:
        literals = []

        def add(atom: str, value: bool):
            literals.append(atom if value else f"(not {atom})")

        N = bits.shape[0]
        every_head = list(range(rel.shape[0]))
        if not towers:  # a goal scene: the whole relational configuration
            far = chain_distant_pairs(rel) if goal_mode == "adjacent" else np.zeros((N, N), dtype=bool)
            order = (acyclic_order_heads(rel) or every_head) if goal_mode == "adjacent" else every_head
            ordered = rel[order].astype(bool).any(axis=0)  # (N, N) one above the other, in some order head
            for a in range(N):
                for b in range(N):
                    if a != b and not far[a, b]:
                        # a pile's adjacent pairs in every head; pairs of different piles in the
                        # order heads only (the others say where the piles stand, as for towers)
                        for h in (every_head if ordered[a, b] or ordered[b, a] else order):
                            add(f"(r{h} o{a} o{b})", bool(rel[h, a, b]))
            return literals
        # the pins and "nothing else above" in the heads that order the goal's towers (the
        # learned "above"): the other heads between a tower block and a block elsewhere say
        # where the towers stand and how high, which no tower goal asks for
        # (`order_heads`: strict_order_heads, what the planner is asked for, or tower_order_heads,
        # what the run holds to; every head where it finds none)
        order = (order_heads(rel) or every_head) if goal_mode == "adjacent" else every_head
        for tower in towers:
            bottom = tower[0]
            for o in range(N):
                if o != bottom and not (len(tower) > 1 and o == tower[1]):  # (bottom, next): below
                    for h in order:
                        add(f"(r{h} o{bottom} o{o})", bool(rel[h, bottom, o]))
            if goal_mode == "adjacent":  # nothing else stands on (or above) a tower block
                for t in tower:
                    for o in range(N):
                        if o not in tower:
                            for h in order:
                                add(f"(r{h} o{o} o{t})", bool(rel[h, o, t]))
            adjacent = {(a, b) for a, b in zip(tower[:-1], tower[1:])}
            adjacent |= {(b, a) for a, b in adjacent}
            for a in tower:
                for b in tower:
                    if a != b and (goal_mode != "adjacent" or (a, b) in adjacent):
                        for h in range(rel.shape[0]):
                            add(f"(r{h} o{a} o{b})", bool(rel[h, a, b]))
                if goal_mode == "relations+bits":
                    for k in range(bits.shape[1]):
                        add(f"(b{k} o{a})", bool(bits[a, k]))
        return list(dict.fromkeys(literals))  # pins and tower pairs may name the same atom

    # --- the adapter interface of planning.execute ----------------------------------------
    def atoms(self, features) -> set[str]:
        bits, rel = self.encode(features)
        atoms = {f"b{k}(o{i})" for i, k in np.argwhere(bits)}
        atoms |= {f"r{h}(o{i}, o{j})" for h, i, j in np.argwhere(rel)}
        return atoms

    def goal_holds(self, atoms: set[str]) -> bool:
        for literal in self.stop_literals:
            positive = not literal.startswith("(not ")
            body = literal[5:-1] if not positive else literal
            name, *args = body.strip("()").split()
            if ((f"{name}({', '.join(args)})" in atoms) != positive):
                return False
        return True

    def problem(self, features, fallback: int = 0):
        """The problem over the `fallback`-th preferred operator set (None when there is
        no such set); it becomes the active one that `to_action` executes."""
        if fallback >= len(self.domains):
            return None
        self.operators, self.domain = self.action_sets[fallback], self.domains[fallback]
        bits, rel = self.encode(features)
        names = [f"o{i}" for i in range(len(features))]
        return make_problem(self.domain, names, bits, rel, self.goal_literals)

    def to_action(self, step, features) -> Action:
        name, args = step
        op = self.operators.by_name(name)
        grasp_offset, release_offset = op.offset
        if op.to_table:  # put-down(?x)
            return Action.put_down(int(args[0][1:]), int(grasp_offset))
        x, y = (int(a[1:]) for a in args)
        return Action(x, int(grasp_offset), y, int(release_offset))
