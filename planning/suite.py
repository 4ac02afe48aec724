"""A suite of seeded stacking problems, each planned and executed as `planning.solve --execute`
runs it, resumable from a row log: what benchmarks.planning measures and what
benchmarks.planning_ablation runs once per variant.

- ``make_problem(n, index)``: the seeded start scene and goal towers of one problem;
- ``SuiteConfig``: which problems (object counts, indices) and how the learned domain is used;
- ``run_suite(cfg, raw, learned, workers=, backend=, address=)``: every problem in the
  learned (when given) and the reference domain, appending each finished row to the
  JSON-lines file `raw` and reusing the rows already there that were made with the same model
  and options; the problems run one after another here, in a pool of `workers` processes or
  as Ray tasks (common.parallel), and give the same rows whichever: every problem is run in
  fresh simulators (the physics engine keeps state across resets, so reused worlds made a
  row depend on the problems run before it in the same process);
- ``summarise(rows)`` and ``markdown(summary, meta)``: the per-domain, per-count table.

Problem seeds are 10_000 + 1000 n + index (index < 1000), away from the collection seeds.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

from common import parallel

SEED_BASE = 10_000


def make_problem(n_objects: int, index: int, attempt: int = 0):
    """-> (seed, start Scene, towers) of problem `index` with `n_objects` blocks; a random
    flat scene and one tower of random height, or for N >= 4 in every odd problem two.
    `attempt` > 0 draws other towers for the same start (when the first cannot stand)."""
    import numpy as np

    from planning import goals
    from planning.episode import random_towers

    seed = SEED_BASE + 1000 * n_objects + index
    scene = goals.random_scene(n_objects, seed)
    rng = np.random.default_rng(seed if attempt == 0 else [seed, attempt])
    towers = random_towers(n_objects, rng, two_towers=index % 2 == 1)
    return seed, scene, towers


def run_one(worlds, domain: str, n_objects: int, index: int, learned, planner: str, timeout: float,
            goal_mode: str = "adjacent", actions: str = "reliable-first", monitor: str = "next") -> dict:
    """One problem, run as `planning.solve --execute` runs it (planning.episode)."""
    from planning import goals
    from planning.episode import run_drawn

    def draw(attempt):  # goal towers that cannot stand when built are drawn again
        seed, scene, towers = make_problem(n_objects, index, attempt)
        return scene, goals.Goal(towers=towers), seed

    row = run_drawn(draw, worlds, domain, learned, planner=planner, timeout=timeout, goal_mode=goal_mode,
                    actions=actions, monitor=monitor)
    row.update(index=index, towers=row["goal"])
    return row


@dataclass
class SuiteConfig:
    objects: list = field(default_factory=lambda: [2, 3, 4, 5, 6])  # object counts
    problems: int = 100                # problems per object count
    first: int = 0                     # index of the first problem: FIRST..FIRST+N-1 per count
    planner: str = "fast-downward"
    timeout: float = 30.0              # seconds per planner call
    goal_mode: str = "adjacent"        # planning.learned: which goal-scene literals form the goal
    actions: str = "reliable-first"  # planning.learned.DEFAULT_ACTIONS: which learned operators the planner may use
    monitor: str = "next"              # planning.execute.DEFAULT_MONITOR: when to replan
    fidelity: str = "fast"             # execution world (perception.world)
    run: str | None = None             # the learned model's run and domain folders, as given:
    domain: str | None = None          # part of a learned row's key
    content: str = ""                  # planning.learned.content_tag of the pair loaded from them

    def meta(self) -> dict:
        """What a result envelope records about the suite (beside its provenance)."""
        return dict(planner=self.planner, run=self.run, domain=self.domain, goal_mode=self.goal_mode,
                    actions=self.actions, monitor=self.monitor, fidelity=self.fidelity,
                    problem_indices=[self.first, self.first + self.problems - 1])

    def row_ids(self, learned: bool) -> tuple[str, str]:
        """(learned id, reference id): a row counts only for the experiment it was made in,
        model, domain and choices; the defaults add nothing, so rows made before an option
        existed keep their keys."""
        ref_id = "|".join(filter(None, ("" if self.monitor == "plan" else f"monitor={self.monitor}",
                                        "" if self.fidelity == "fast" else f"fidelity={self.fidelity}")))
        from planning.learned import RELIABILITY_FLOOR, floor_tag, search_tag

        model_id = "|".join(filter(None, (self.run, self.domain, self.goal_mode, self.actions, ref_id))) \
            + floor_tag(self.actions, RELIABILITY_FLOOR) + search_tag(self.actions) + self.content if learned else ""
        return model_id, ref_id


def row_key(row: dict) -> tuple:
    """(domain, objects, index, row id): what a finished row is reused for (`run_suite`)."""
    return row["domain"], row["objects"], row["index"], row.get("model", "")


_WORKER: dict = {}  # what a process running problems needs: the suite and the learned pair


def _init_worker(cfg: SuiteConfig, learned) -> None:
    _WORKER.update(cfg=cfg, learned=learned)


def _run_problem(task) -> dict:
    """One problem (domain, object count, index, row id) in fresh simulators -> its row."""
    from perception.world import TabletopWorld, WorldConfig

    d, n, i, model = task
    cfg = _WORKER["cfg"]
    with TabletopWorld() as goal_world, TabletopWorld(WorldConfig(fidelity=cfg.fidelity)) as world:
        row = run_one((goal_world, world), d, n, i, _WORKER["learned"], cfg.planner, cfg.timeout, cfg.goal_mode,
                      cfg.actions, cfg.monitor)
    row["model"] = model
    row["fidelity"] = cfg.fidelity
    return row


def run_suite(cfg: SuiteConfig, raw: str | Path, learned=None, progress: bool = True, *, workers: int = 1,
              backend: str = "process", address: str | None = None) -> list[dict]:
    """Every problem of `cfg` in the learned domain (`learned` = (model, operators); None:
    the reference domain only) and the reference domain -> the rows, in problem order.
    Finished rows are appended to `raw` (JSON lines) as they come, so an interrupted suite
    resumes; rows already there with the same key are reused. `workers`, `backend`,
    `address`: where the problems run (common.parallel.map_unordered; the learned pair is
    sent to each worker); a Ray that cannot be started is a common.parallel.ParallelError."""
    from tqdm import tqdm

    raw = Path(raw)
    raw.parent.mkdir(parents=True, exist_ok=True)
    if learned is not None and not cfg.content:  # rows count for what the pair is, not where it lies
        from dataclasses import replace

        from planning.learned import content_tag

        cfg = replace(cfg, content=content_tag(learned))
    domains = ["reference"] if learned is None else ["learned", "reference"]
    model_id, ref_id = cfg.row_ids(learned is not None)
    done = {}
    if raw.exists():
        for line in raw.read_text().splitlines():
            row = json.loads(line)
            done[row_key(row)] = row
    todo = [(d, n, i, model_id if d == "learned" else ref_id)
            for n in cfg.objects for i in range(cfg.first, cfg.first + cfg.problems) for d in domains]
    pending = [k for k in todo if k not in done]
    rows = parallel.map_unordered(_run_problem, pending, backend=backend, workers=workers, address=address,
                                  init=_init_worker, init_args=(cfg, learned))
    with raw.open("a") as log:
        for row in tqdm(rows, total=len(pending), desc="problems", disable=not progress):
            log.write(json.dumps(row) + "\n")
            log.flush()
            done[row_key(row)] = row
    return [done[k] for k in todo]


def median_p95(values) -> tuple[float | None, float | None]:
    """Median and 95th percentile of `values` (None, None when there are none)."""
    import numpy as np

    values = list(values)
    if not values:
        return None, None
    return float(np.median(values)), float(np.percentile(values, 95))


def summarise(rows: list[dict]) -> dict:
    """{"<domain>/<n>": success, symbolic success, plan found, plan length over the minimum
    number of moves, replans, first planning time median / p95} over the rows."""
    import numpy as np

    out = {}
    for domain in sorted({r["domain"] for r in rows}):
        for n in sorted({r["objects"] for r in rows}):
            sel = [r for r in rows if r["domain"] == domain and r["objects"] == n]
            if not sel:
                continue
            times = [r["first_planning_s"] for r in sel if r["first_planning_s"] is not None]
            found = [r for r in sel if r["plan_found"]]
            out[f"{domain}/{n}"] = {
                "domain": domain, "objects": n, "problems": len(sel),
                "success_rate": float(np.mean([r["success"] for r in sel])),
                "symbolic_success_rate": float(np.mean([r["symbolic_success"] for r in sel])),
                "plan_found_rate": len(found) / len(sel),
                "plan_length_over_min": float(np.mean([r["plan_length"] / max(r["min_moves"], 1) for r in found])) if found else None,
                "mean_replans": float(np.mean([r["replans"] for r in sel])),
                **dict(zip(("planning_s_median", "planning_s_p95"), median_p95(times))),
            }
    return out


def markdown(summary: dict, meta: dict, machine: str) -> str:
    """The summary as a markdown table; `meta`: the envelope's command, git head and
    SuiteConfig.meta(); `machine`: one line about the machine it ran on."""
    lines = [
        "# Planning: stacking goals planned and executed in the simulator",
        "",
        f"Command: `{meta['command']}`  ",
        f"Machine: {machine}; code {meta['git_head']}; planner {meta['planner']}; "
        f"learned domain with --goal-mode {meta.get('goal_mode')} --actions {meta.get('actions')} "
        f"--monitor {meta.get('monitor')}; executed in the {meta.get('fidelity', 'fast')} fidelity.",
        "",
        "| domain | objects | problems | success (physical) | symbolic success | plan found | plan length / min moves | replans | planning s median | p95 |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    fmt = lambda v, f="{:.2f}": "-" if v is None else f.format(v)  # noqa: E731
    for row in summary.values():
        lines.append(
            f"| {row['domain']} | {row['objects']} | {row['problems']} | {fmt(row['success_rate'], '{:.0%}')} | "
            f"{fmt(row['symbolic_success_rate'], '{:.0%}')} | {fmt(row['plan_found_rate'], '{:.0%}')} | "
            f"{fmt(row['plan_length_over_min'])} | {fmt(row['mean_replans'])} | {fmt(row['planning_s_median'])} | "
            f"{fmt(row['planning_s_p95'])} |"
        )
    return "\n".join(lines) + "\n"
