"""Effect-prediction benchmark: the paper's Table I (and Fig. 3) on our data.

    python -m benchmarks.effect_prediction --data DIR            # one folder with 2, 3, 4 objects
    python -m benchmarks.effect_prediction --data-2 D2 --data-3 D3 --data-4 D4 [--data-2-4 D ...]
        [--seeds 0 1 2] [--models relational deepsym attentive] [--time-budget 600] [--quick]
        [--workers 2] [--backend process|ray] [--ray-address ADDR]

Datasets: "2", "3", "4" objects and "2-4" (their union, as in the paper). With --data, a
perception folder holding several object counts, they are its 2-, 3- and 4-object scenes
and all of them; --data-K / --data-2-4 name folders explicitly (--data-2-4 defaults to
the union of the three others). Every model is trained with `learning.train` (defaults:
its schedule, --time-budget seconds per run, the paper's frame: positions relative to the
grasped object, as Table I; --frame state writes *_state files) and scored with `learning.evaluate` on the
test split of its dataset. Welch's t-test (scipy.stats.ttest_ind, equal_var=False)
compares Relational DeepSym with each baseline over the seeds (needs 2 or more; one seed at a
time may be trained, e.g. on two cores in parallel, and tabulated together with --no-train).

Every run lives in RESULTS/raw/NAME/<t600s|e50>/<dataset>/<model>/seed<k>/ (NAME: --name, default
effect_prediction[_quick]; give each data folder its own name)
(by training length, so another --time-budget starts new runs) and is kept: a finished run (done.json) is skipped, an interrupted one resumes from its last.pt,
so re-running the command continues where it stopped. Outputs in RESULTS/:
NAME.json and .md (mean ± std over seeds, p-values, the paper's
Table I beside it, training time per run), _curves.png (validation error vs training
time) and _sequence.png (position error vs number of actions).

--no-train tabulates the finished runs only (e.g. while a long benchmark is still going).
--quick: 3 seeds, 15 s per run (about 12 minutes in all on 2 cores): a rough table.

--workers W trains W (dataset, model, seed) runs at once (processes, --threads each); --backend
ray runs each as a Ray task, on a local Ray with W CPUs or the cluster at --ray-address ADDR
(common.parallel; the data and RESULTS at the same paths on every node). With --epochs the
rows are the same whichever runs them (seeded); a time budget depends on the machine anyway.
"""
from __future__ import annotations

if __name__ == "__main__":  # Ctrl-C while torch loads (seconds): one line and exit 130, not a traceback
    from common.cli import interrupt_quietly_while_importing

    interrupt_quietly_while_importing("benchmarks.effect_prediction")

import os
import time
from dataclasses import asdict, dataclass, field
from typing import Optional

import numpy as np

from benchmarks.common import add_allow_dirty, check_out, machine_text, result_meta, write_results
from learning import evaluate as lev, sweep
from common import parallel
from common.cli import Parser, exit_code, exit_with, fail, note, write_json
from common.exit_codes import BAD_INPUT

PROG = "benchmarks.effect_prediction"
MODELS = ("deepsym", "attentive", "relational", "relational-pair")
LABELS = {"deepsym": "DeepSym", "attentive": "Attentive", "relational": "Relational",
          "relational-pair": "Relational, pair heads (ours)"}
# benchmark model name -> learning.train flags; "relational-pair" is Relational DeepSym with
# its relation heads computed by a pair MLP (learning.models, relation="pairwise")
TRAIN_FLAGS = {"deepsym": ["--model", "deepsym"], "attentive": ["--model", "attentive"],
               "relational": ["--model", "relational"],
               "relational-pair": ["--model", "relational", "--relation", "pairwise"]}
RELATIONAL = ("relational", "relational-pair")  # each compared with the two baselines
DATASETS = ("2", "3", "4", "2-4")
PAPER = {  # Table I of the paper: mean, std over 5 seeds (cm)
    "2": {"deepsym": (2.22, 0.56), "attentive": (0.89, 0.10), "relational": (0.50, 0.03)},
    "3": {"deepsym": (3.06, 0.16), "attentive": (2.55, 0.09), "relational": (1.67, 0.02)},
    "4": {"deepsym": (4.26, 0.68), "attentive": (2.75, 0.12), "relational": (2.00, 0.04)},
    "2-4": {"deepsym": (2.38, 0.25), "attentive": (1.86, 0.12), "relational": (1.35, 0.04)},
}


@dataclass
class Config:
    data: Optional[str] = None          # one folder with all object counts
    data_2: list = field(default_factory=list)
    data_3: list = field(default_factory=list)
    data_4: list = field(default_factory=list)
    data_2_4: list = field(default_factory=list)
    datasets: list = field(default_factory=lambda: list(DATASETS))
    models: list = field(default_factory=lambda: list(MODELS))
    seeds: list = field(default_factory=lambda: [0, 1, 2])
    frame: str = "paper"                # input frame; the paper's Table I used "paper"
    time_budget: float = 600.0          # seconds of training per run
    epochs: Optional[int] = None        # fixed epochs instead of a budget (reproducible runs)
    quick: bool = False
    results: str = "benchmarks/results"
    threads: int = 2
    train_args: list = field(default_factory=list)  # extra learning.train flags
    no_train: bool = False              # only tabulate the runs already finished
    name: Optional[str] = None          # output name (default effect_prediction[_quick][_FRAME])
    workers: int = 1                    # runs trained at once (processes, or Ray CPUs)
    backend: str = "process"            # common.parallel: "process" (this machine) or "ray"
    ray_address: Optional[str] = None   # with "ray": the cluster (None: a local Ray with `workers` CPUs)


def parse(argv=None) -> Config:
    p = Parser(prog=PROG, description="Effect-prediction benchmark (see module docstring).")
    p.add_argument("--data")
    for k in ("2", "3", "4", "2-4"):
        p.add_argument(f"--data-{k}", nargs="+", default=[])
    p.add_argument("--datasets", nargs="+", choices=DATASETS, default=list(DATASETS))
    p.add_argument("--models", nargs="+", choices=MODELS, default=list(MODELS))
    p.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    p.add_argument("--frame", choices=("paper", "state"), default="paper")
    p.add_argument("--time-budget", type=float, default=600.0)
    p.add_argument("--epochs", type=int)
    p.add_argument("--quick", action="store_true")
    p.add_argument("--results", default="benchmarks/results")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--train-args", nargs="+", default=[], help="extra learning.train flags, e.g. --train-args=--lr=1e-3")
    p.add_argument("--no-train", action="store_true", help="tabulate finished runs only")
    p.add_argument("--name", help="output name: RESULTS/NAME.json/.md and RESULTS/raw/NAME/ "
                   "(default effect_prediction[_quick][_FRAME]); one name per data folder")
    d = Config()
    parallel.add_options(p, workers=d.workers, backend=d.backend)
    add_allow_dirty(p)
    a = vars(p.parse_args(argv))
    allow_dirty = a.pop("allow_dirty")
    cfg = Config(**a)
    if cfg.quick:
        cfg.time_budget, cfg.epochs = min(cfg.time_budget, 15.0), None
    if not cfg.data and not (cfg.data_2 or cfg.data_3 or cfg.data_4 or cfg.data_2_4):
        p.error("give --data DIR or --data-2/--data-3/--data-4 [--data-2-4]")
    if not (np.isfinite(cfg.time_budget) and cfg.time_budget > 0):  # checked here, not by each training run
        p.error(f"--time-budget must be a positive number of seconds, got {cfg.time_budget}")
    for flag, value in (("--epochs", cfg.epochs), ("--threads", cfg.threads)):
        if value is not None and value < 1:
            p.error(f"{flag} must be at least 1, got {value}")
    if any(s < 0 for s in cfg.seeds):
        p.error(f"--seeds must be >= 0, got {' '.join(map(str, cfg.seeds))}")
    if (message := parallel.option_error(cfg.backend, cfg.workers, cfg.ray_address)) is not None:
        p.error(message)
    for flag, folders in (("--data", [cfg.data] if cfg.data else []), ("--data-2", cfg.data_2),
                          ("--data-3", cfg.data_3), ("--data-4", cfg.data_4), ("--data-2-4", cfg.data_2_4)):
        for d in folders:
            if not os.path.isdir(d):
                raise exit_with(PROG, BAD_INPUT, f"{flag} {d}: no such data folder")
    check_out(PROG, cfg.results, allow_dirty)
    return cfg


def dataset_args(cfg: Config, name: str) -> Optional[list]:
    """learning.train data flags for one dataset, or None when not given."""
    if cfg.data:
        return ["--data", cfg.data] + ([] if name == "2-4" else ["--objects", name])
    explicit = {"2": cfg.data_2, "3": cfg.data_3, "4": cfg.data_4, "2-4": cfg.data_2_4}[name]
    if name == "2-4" and not explicit:
        explicit = cfg.data_2 + cfg.data_3 + cfg.data_4
    return ["--data", *explicit] if explicit else None


def data_text(cfg: Config) -> str:
    if cfg.data:
        return f"`{cfg.data}` (its 2-, 3- and 4-object scenes and their union)"
    return "; ".join(f"{k} objects: {' '.join(v)}" for k, v in
                     (("2", cfg.data_2), ("3", cfg.data_3), ("4", cfg.data_4), ("2-4", cfg.data_2_4)) if v)


def by_objects(res: dict) -> dict:
    """{object count: test error (cm)} of a mixed-count run's evaluation (empty otherwise)."""
    return {n: v["sum_cm"] for n, v in res.get("effect_by_objects", {}).items()}


def one_run(cfg: Config, data_args: list, model: str, seed: int, run_dir: str, mixed: bool = False) -> dict:
    """Train -> evaluate one run (learning.sweep) -> its row, kept in RUN/done.json."""
    def row() -> dict:
        length = ["--epochs", str(cfg.epochs)] if cfg.epochs else ["--time-budget", str(cfg.time_budget)]
        # --train-args come last: they override the benchmark's flags
        stages = sweep.run_point([*data_args, *TRAIN_FLAGS[model], *length, "--frame", cfg.frame], seed, run_dir,
                                 threads=cfg.threads, extra=cfg.train_args)
        summary, res, curve = stages["train"], stages["evaluate"], stages["curve"]
        return {"model": model, "seed": seed, "test_error_cm": res["effect"]["sum_cm"],
                "test_error_padded_cm": res["effect"]["sum_cm_padded"],
                "per_dim_cm": res["effect"]["per_dim_cm"], "train_s": summary["wall_s"],
                "epochs": summary["epochs"], "best_epoch": summary["best_epoch"],
                "samples_per_s": float(np.median([r["samples_per_s"] for r in curve])),
                "curve": [[r["wall_s"], r["val_error_cm"]] for r in curve],
                "sequence": {k: res["sequence"][k] for k in ("k", "model", "true_effects", "no_motion")},
                "by_objects": by_objects(res)}

    done_path = os.path.join(run_dir, "done.json")
    out = sweep.read_json(done_path)
    if out is None:
        return sweep.once(done_path, row)
    if mixed and "by_objects" not in out:  # finished before per-count scores existed: add them
        res = lev.run_argv(["--run", run_dir, "--no-plots", "--threads", str(cfg.threads)])
        out["by_objects"] = by_objects(res)
        write_json(done_path, out)
    return out


def _point(point) -> dict:
    """One (dataset, model, seed) run, wherever it runs -> its row; a failure is a SweepError
    naming the point."""
    position, cfg, data_args, ds, m, s, run_dir = point
    note(f"{PROG}: {position} {ds} objects, {m}, seed {s}")
    try:
        return one_run(cfg, data_args, m, s, run_dir, mixed=ds == "2-4")
    except (SystemExit, sweep.SweepError) as e:
        raise sweep.SweepError(f"{ds} objects, {m}, seed {s}: {e}") from None


def welch(a, b) -> Optional[float]:
    from scipy.stats import ttest_ind
    if len(a) < 2 or len(b) < 2:
        return None
    p = ttest_ind(a, b, equal_var=False).pvalue
    return None if not np.isfinite(p) else float(p)


def summarise(runs: dict) -> dict:
    table = {}
    for ds, by_model in runs.items():
        row = {}
        for m, rs in by_model.items():
            err = [r["test_error_cm"] for r in rs]
            row[m] = {"mean": float(np.mean(err)), "std": float(np.std(err, ddof=1)) if len(err) > 1 else 0.0,
                      "errors": err, "n": len(rs), "padded_mean": float(np.mean([r["test_error_padded_cm"] for r in rs])),
                      "train_s": float(np.mean([r["train_s"] for r in rs])),
                      "epochs": float(np.mean([r["epochs"] for r in rs])),
                      "samples_per_s": float(np.mean([r["samples_per_s"] for r in rs]))}
            seq = [r["sequence"] for r in rs if r.get("sequence", {}).get("k")]
            if seq:  # position error after the longest action chain (paper Fig. 3)
                row[m]["sequence_last"] = {"k": seq[0]["k"][-1], "mean": float(np.mean([q["model"][-1] for q in seq])),
                                           "true_effects": seq[0]["true_effects"][-1],
                                           "no_motion": seq[0]["no_motion"][-1]}
            counts = sorted({n for r in rs for n in r.get("by_objects", {})}, key=int)
            if counts:  # a mixed-count run scored on each count's test scenes
                row[m]["by_objects"] = {n: {"mean": float(np.mean([r["by_objects"][n] for r in rs])),
                                            "std": float(np.std([r["by_objects"][n] for r in rs], ddof=1))
                                            if len(rs) > 1 else 0.0} for n in counts}
        for r in RELATIONAL:
            if r in row:
                for m in ("deepsym", "attentive"):
                    if m in row:
                        row[r][f"p_vs_{m}"] = welch(row[r]["errors"], row[m]["errors"])
        table[ds] = row
    return table


def markdown(cfg: Config, table: dict, elapsed: float, meta: dict) -> str:
    fmt = lambda c: f"{c['mean']:.2f} ± {c['std']:.2f}" if c else "-"
    pfmt = lambda p: "-" if p is None else (f"{p:.1e}" if p < 1e-3 else f"{p:.3f}")
    budget = f"{cfg.epochs} epochs" if cfg.epochs else f"{cfg.time_budget:g} s"
    lines = ["# Effect prediction (test split; cm, absolute error summed over the 6 effect dims)", "",
             f"{len(cfg.seeds)} seeds ({', '.join(map(str, cfg.seeds))}), {budget} of training per run on "
             f"{cfg.threads} CPU threads, {cfg.frame} frame{' (--quick: rough)' if cfg.quick else ''}; mean ± std over seeds. "
             "p: Welch's t-test of that relational model against that baseline. Relational, pair heads: "
             "our variant whose relation heads are a pair MLP over (o_i, o_j, o_j - o_i) instead of the paper's "
             "q.k (learning.models). Paper: Table I (5 seeds, 4000 epochs, GPU).", "",
             f"Data: {data_text(cfg)}. Machine: {machine_text(meta['machine'])}; code {meta['git_head']}.", "",
             "| dataset | DeepSym | Attentive | Relational | Relational, pair heads (ours) "
             "| p Rel. vs DeepSym | p Rel. vs Attentive | p pair vs DeepSym | p pair vs Attentive "
             "| paper DeepSym | paper Attentive | paper Relational |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for ds, row in table.items():
        paper = PAPER[ds]
        cells = [fmt(row.get(m)) for m in MODELS]
        ps = [pfmt(row.get(r, {}).get(f"p_vs_{m}")) for r in RELATIONAL for m in ("deepsym", "attentive")]
        pcells = [f"{paper[m][0]:.2f} ± {paper[m][1]:.2f}" for m in ("deepsym", "attentive", "relational")]
        lines.append(f"| {ds} objects | " + " | ".join(cells + ps + pcells) + " |")
    header = "| dataset | " + " | ".join(LABELS[m] for m in MODELS) + " |"
    rule = "|---|" + "---|" * len(MODELS)
    lines += ["", "Padded slots counted in the average (the authors' code's measure):", "",
              header, rule]
    for ds, row in table.items():
        lines.append(f"| {ds} objects | " + " | ".join(
            f"{row[m]['padded_mean']:.2f}" if m in row else "-" for m in MODELS) + " |")
    lines += ["", "Training per run (mean over seeds): seconds, epochs, training samples/s:", "",
              header, rule]
    for ds, row in table.items():
        lines.append(f"| {ds} objects | " + " | ".join(
            f"{row[m]['train_s']:.0f} s, {row[m]['epochs']:.0f} ep, {row[m]['samples_per_s']:.0f}/s"
            if m in row else "-" for m in MODELS) + " |")
    seq_rows = {ds: row for ds, row in table.items() if any("sequence_last" in c for c in row.values())}
    if seq_rows:
        lines += ["", "Sequence prediction (paper Fig. 3): mean position error (cm) after the longest chain of actions "
                      "rolled out with the predicted effects, mean over seeds; recorded effects = the same "
                      "composition with the simulator's effects (the floor), no motion = predicting nothing moves:", "",
                  "| dataset | actions | " + " | ".join(LABELS[m] for m in MODELS) + " | recorded effects | no motion |",
                  "|---|---|" + "---|" * (len(MODELS) + 2)]
        for ds, row in seq_rows.items():
            first = next(c["sequence_last"] for c in row.values() if "sequence_last" in c)
            lines.append(f"| {ds} objects | {first['k']} | " + " | ".join(
                f"{row[m]['sequence_last']['mean']:.2f}" if "sequence_last" in row.get(m, {}) else "-" for m in MODELS)
                + f" | {first['true_effects']:.2f} | {first['no_motion']:.2f} |")
    mixed = {ds: row for ds, row in table.items() if any("by_objects" in c for c in row.values())}
    for ds, row in mixed.items():
        counts = sorted({n for c in row.values() for n in c.get("by_objects", {})}, key=int)
        lines += ["", f"Trained on the {ds} objects dataset, scored on the test scenes of each object count "
                      "(mean ± std over seeds), beside the paper's models trained on that count alone:", "",
                  "| test scenes | " + " | ".join(LABELS[m] for m in MODELS) + " | paper Relational (trained on that count) |",
                  "|---|" + "---|" * (len(MODELS) + 1)]
        for n in counts:
            cells = [fmt(row[m]["by_objects"].get(n)) if m in row and "by_objects" in row[m] else "-" for m in MODELS]
            paper = PAPER.get(n, {}).get("relational")
            lines.append(f"| {n} objects | " + " | ".join(cells) + f" | {paper[0]:.2f} ± {paper[1]:.2f} |"
                         if paper else f"| {n} objects | " + " | ".join(cells) + " | - |")
    total = sum(c["train_s"] * c["n"] for row in table.values() for c in row.values())
    lines += ["", f"Training time summed over all {sum(c['n'] for row in table.values() for c in row.values())} "
              f"runs: {total / 60:.0f} min; this invocation: {elapsed:.0f} s (finished runs are reused)."]
    return "\n".join(lines) + "\n"


def plots(runs: dict, prefix: str) -> list:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    colours = {"deepsym": "tab:blue", "attentive": "tab:orange", "relational": "tab:green",
               "relational-pair": "tab:red"}
    out = []
    for what in ("curves", "sequence"):
        fig, axes = plt.subplots(1, len(runs), figsize=(4 * len(runs), 3.4), squeeze=False, layout="constrained")
        for ax, (ds, by_model) in zip(axes[0], runs.items()):
            for m, rs in by_model.items():
                for i, r in enumerate(rs):
                    label = LABELS[m] if i == 0 else None
                    if what == "curves":
                        c = np.asarray(r["curve"])
                        ax.plot(c[:, 0], c[:, 1], color=colours[m], alpha=0.7, lw=1, label=label)
                    else:
                        ax.plot(r["sequence"]["k"], r["sequence"]["model"], "o-", color=colours[m],
                                alpha=0.7, lw=1, label=label)
            if what == "sequence":
                first = next(iter(by_model.values()))[0]["sequence"]
                ax.plot(first["k"], first["true_effects"], "k--", lw=1, label="recorded effects")
            if what == "curves":
                ax.set_xlabel("training time (s)")
                ax.set_ylabel("validation error (cm)")
                ax.set_yscale("log")
            else:
                ax.set_xlabel("number of actions")
                ax.set_ylabel("position error (cm)")
            ax.set_title(f"{ds} objects")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
        path = f"{prefix}_{what}.png"
        fig.savefig(path, dpi=100)
        plt.close(fig)
        out.append(os.path.basename(path))
    return out


def run_argv(argv=None) -> dict:
    """Parse argv, train, evaluate and tabulate -> the result; failures raise common.cli.Exit
    (bad input 2, a failed run 1)."""
    cfg = parse(argv)
    t0 = time.perf_counter()
    name = cfg.name
    if name is None:
        name = "effect_prediction_quick" if cfg.quick else "effect_prediction"
        if cfg.frame != "paper":
            name += f"_{cfg.frame}"
    length = f"e{cfg.epochs}" if cfg.epochs else f"t{cfg.time_budget:g}s"
    raw = os.path.join(cfg.results, "raw", name, length + "".join(f"_{a}" for a in cfg.train_args))
    os.makedirs(raw, exist_ok=True)
    todo = [(ds, m, s) for ds in cfg.datasets for m in cfg.models for s in cfg.seeds]
    order, points = [], {}  # every run's key in table order; one point (one run folder) per key
    for i, (ds, m, s) in enumerate(todo):
        data_args = dataset_args(cfg, ds)
        if data_args is None:
            continue
        run_dir = os.path.join(raw, ds, m, f"seed{s}")
        if cfg.no_train and not os.path.isfile(os.path.join(run_dir, "done.json")):
            continue
        points.setdefault((ds, m, s), (f"[{i + 1}/{len(todo)}]", cfg, data_args, ds, m, s, run_dir))
        order.append((ds, m, s))
    try:
        rows = parallel.map_dict(_point, points, backend=cfg.backend, workers=cfg.workers, address=cfg.ray_address)
    except sweep.SweepError as e:
        raise fail(PROG, e) from None
    except parallel.ParallelError as e:
        raise exit_with(PROG, e.code, e) from None
    runs: dict = {}
    for ds, m, s in order:  # whichever finished first
        runs.setdefault(ds, {}).setdefault(m, []).append(rows[ds, m, s])
    if not runs:
        raise fail(PROG, "no dataset to run")
    table = summarise(runs)
    prefix = os.path.join(cfg.results, name)
    figures = plots(runs, prefix)
    elapsed = time.perf_counter() - t0
    meta = result_meta(PROG, argv)
    result = {**meta, "config": asdict(cfg), "table": table, "paper": PAPER, "figures": figures,
              "runs": runs, "wall_s": elapsed}
    write_results(PROG, cfg.results, name, result, markdown(cfg, table, elapsed, meta))
    note(f"{PROG}: wrote {prefix}.json and .md")
    return result


def main(argv=None) -> int:
    """-> the exit code (common.exit_codes) of run_argv(argv)."""
    return exit_code(PROG, run_argv, argv)


if __name__ == "__main__":
    raise SystemExit(main())
