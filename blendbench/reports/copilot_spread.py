"""The paper's conditions across the paper copilot's training seeds: the spread, rliable's aggregates, the plots.

A run is one copilot training seed (`blendbench-train seed=k`, `copilot=paper
copilot.seed=k`), a task one pilot, a score the mean of a metric over the run's
episodes of that pilot and condition (every evaluation seed pooled). Writes
`lunarlander-copilots.csv` (every score), `lunarlander-copilots.png` (one point
per copilot) and `lunarlander-profiles.png` (performance profiles of the on-pad
rate), and returns the README's section.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from blendbench.files import atomic_write
from blendbench.stats.across_copilots import iqm, performance_profile, probability_of_improvement, stratified_bootstrap
from blendbench.reports.lander import LanderBoard
from blendbench.reports.markdown import spread, table
from blendbench.reports.selection import Records, conditions_of, copilot_seeds, paper_labels, seed_extra

SCORES = (("reward", "reward"), ("success_rate", "success"), ("pad_rate", "on pad"), ("crash_rate", "crash"))
CSV_NAME, PLOT_NAME, PROFILE_NAME = "lunarlander-copilots.csv", "lunarlander-copilots.png", "lunarlander-profiles.png"
IMPROVEMENTS = (("abeta beta=0.5", "bl"), ("abeta beta=0.5", "ai"), ("abeta beta=0.7", "bl"), ("abeta beta=0.7", "ai"))

Scores = dict[str, dict[str, np.ndarray]]  # label -> metric -> (runs, tasks)


BEST_QBLEND = "qblend best α"


def _shown(pilot_labels: Sequence[str]) -> dict[str, str]:
    """Each label as shown -> the pilot's own: the paper's fixed conditions as they are, its qblend at its best α
    (the one label `paper_labels(None)` lacks) as `qblend best α`."""
    fixed = paper_labels(None)
    return {(label if label in fixed else BEST_QBLEND): label for label in pilot_labels}


def common_eval_seeds(records: Sequence[Mapping], seeds: Sequence[int]) -> set[int]:
    """The evaluation seeds that every copilot training seed in `seeds` flew (so every run is scored on the same episodes)."""
    flown: dict[int, set[int]] = {k: set() for k in seeds}
    for r in records:
        if r["copilot"] == "paper" and (k := int(r["copilot_seed"] or 0)) in flown:
            flown[k].add(r["seed"])
    return set.intersection(*flown.values()) if flown else set()


def collect(records: Sequence[Mapping], seeds: Sequence[int], labels_of: Mapping[str, Sequence[str]]) -> tuple[list[str], Scores, int]:
    """The pilots with every label (`labels_of`: pilot -> its paper labels) flown by every copilot seed, the scores, and the episodes per score."""
    pilots = list(labels_of)
    labels = list(_shown(next(iter(labels_of.values()))))
    actual = {p: _shown(labels_of[p]) for p in pilots}
    common = common_eval_seeds(records, seeds)
    of_pilot: dict[str, Records] = {p: [] for p in pilots}
    for r in records:
        if r["seed"] in common and r["pilot"] in of_pilot:
            of_pilot[r["pilot"]].append(r)
    flown: dict[tuple[str, int], dict[str, Records]] = {(p, s): conditions_of(of_pilot[p], p, extra=seed_extra(s)) for p in pilots for s in seeds}
    full = [p for p in pilots if all(actual[p].get(l) in flown[p, s] for s in seeds for l in labels)]
    scores: Scores = {l: {m: np.zeros((len(seeds), len(full))) for m, _ in SCORES} for l in labels}
    episodes = 0
    for t, pilot in enumerate(full):
        for r, seed in enumerate(seeds):
            for l in labels:
                scored = [e for e in flown[pilot, seed][actual[pilot][l]] if e["scored"]]
                episodes = len(scored)
                for m, _ in SCORES:
                    scores[l][m][r, t] = np.mean([e[m] for e in scored])
    return full, scores, episodes


def write_scores(path: Path, pilots: Sequence[str], seeds: Sequence[int], scores: Scores) -> None:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["pilot", "condition", "copilot_seed"] + [m for m, _ in SCORES])
    for t, pilot in enumerate(pilots):
        for label, by_metric in scores.items():
            for r, seed in enumerate(seeds):
                writer.writerow([pilot, label, seed] + [f"{by_metric[m][r, t]:.6g}" for m, _ in SCORES])
    atomic_write(path, lambda f: f.write(out.getvalue()), mode="w")


def _spread_rows(pilots, scores: Scores) -> list[list[str]]:
    return [[pilot, label] + [spread(by_metric[m][:, t], m) for m, _ in SCORES] for t, pilot in enumerate(pilots) for label, by_metric in scores.items()]


def _aggregate_rows(scores: Scores, resamples: int) -> list[list[str]]:
    rows = []
    for label, by_metric in scores.items():
        if label == "bl":
            continue  # the pilot alone: no copilot, the same episodes for every copilot seed
        cells = [label]
        for m in ("success_rate", "pad_rate"):
            low, high = stratified_bootstrap(iqm, by_metric[m], resamples=resamples)
            cells.append(f"{iqm(by_metric[m]):.2f} [{low:.2f}, {high:.2f}]")
        rows.append(cells)
    return rows


def _improvement_rows(scores: Scores, resamples: int) -> list[list[str]]:
    rows = []
    for x, y in IMPROVEMENTS:
        if x not in scores or y not in scores:
            continue
        cells = [f"{x} over {y}"]
        for m in ("reward", "pad_rate"):
            a, b = scores[x][m], scores[y][m]
            low, high = stratified_bootstrap(probability_of_improvement, a, b, resamples=resamples)
            cells.append(f"{probability_of_improvement(a, b):.2f} [{low:.2f}, {high:.2f}]")
        rows.append(cells)
    return rows


def plot_points(path: Path, pilots: Sequence[str], seeds: Sequence[int], scores: Scores) -> None:
    """Reward and on-pad rate of each condition, one point per copilot seed, one column of panels per pilot."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = list(scores)
    fig, axes = plt.subplots(2, len(pilots), figsize=(3.4 * len(pilots), 6.4), constrained_layout=True, squeeze=False)
    for t, pilot in enumerate(pilots):
        for row, (m, name) in enumerate((("reward", "reward"), ("pad_rate", "on-pad rate"))):
            ax = axes[row][t]
            for i, label in enumerate(labels):
                values = scores[label][m][:, t]
                ax.scatter(np.full(len(values), i) + np.linspace(-0.2, 0.2, len(values)), values, s=14, color="tab:purple")
                ax.hlines(values.mean(), i - 0.3, i + 0.3, color="black", linewidth=1)
            ax.set_xticks(range(len(labels)), labels, rotation=60, ha="right", fontsize=7)
            ax.set_title(f"pilot = {pilot}: {name}", fontsize=9)
            if m == "pad_rate":
                ax.set_ylim(-0.02, 1.02)
    fig.suptitle(f"the paper's conditions, one point per copilot training seed ({', '.join(map(str, seeds))}); bar: their mean", fontsize=10)
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_profiles(path: Path, scores: Scores) -> None:
    """Performance profiles of the on-pad rate: the fraction of copilot × pilot runs above each τ, one line per condition."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    taus = np.linspace(0, 1, 101)
    fig, ax = plt.subplots(figsize=(6, 4), constrained_layout=True)
    for label, by_metric in scores.items():
        ax.plot(taus, performance_profile(by_metric["pad_rate"], taus), label=label)
    ax.set_xlabel("on-pad rate τ")
    ax.set_ylabel("fraction of copilot × pilot runs with rate > τ")
    ax.legend(fontsize=7)
    fig.savefig(path, dpi=100)
    plt.close(fig)


def copilot_section(records: Sequence[Mapping], seeds: Sequence[int], labels_of: Mapping[str, Sequence[str]],
                    out_dir: Path, resamples: int = 2000) -> list[str]:
    """The README's section on the copilot seeds (and its CSV and plots); [] with fewer than two seeds.

    `labels_of`: each pilot's paper conditions (its qblend at its own best α, shown as `qblend best α`).
    """
    if len(seeds) < 2 or not labels_of:
        return []
    full, scores, episodes = collect(records, seeds, labels_of)
    if not full:
        return []
    write_scores(out_dir / CSV_NAME, full, seeds, scores)
    plot_points(out_dir / PLOT_NAME, full, seeds, scores)
    plot_profiles(out_dir / PROFILE_NAME, scores)
    return [
        "",
        "## Across copilot training seeds",
        "",
        f"The paper's conditions with each of the paper copilot's {len(seeds)} training seeds ({', '.join(map(str, seeds))};",
        f"`copilot=paper copilot.seed=k`), each score the mean over the same {episodes} episodes (evaluation seed(s)",
        f"{', '.join(map(str, sorted(common_eval_seeds(records, seeds))))}, flown by every copilot). `qblend best α` is each pilot's",
        "best α with the seed-0 copilot (chosen on the same episodes, so it flatters qblend a little). Every score is in",
        f"[`{CSV_NAME}`]({CSV_NAME}). Method: Agarwal et al. 2021 (rliable's estimators, written on scipy:",
        "`blendbench/stats/across_copilots.py` says why); runs = copilot seeds, tasks = pilots.",
        "",
        f"![one point per copilot]({PLOT_NAME})",
        "",
        "### Spread between copilots: mean ± sd across copilots (min to max)",
        "",
        *table(["pilot", "condition"] + [name for _, name in SCORES], _spread_rows(full, scores)),
        "",
        f"### Interquartile mean over copilots × pilots ({', '.join(full)}), 95% stratified bootstrap intervals",
        "",
        "(`bl`, the pilot alone, is left out: it flies no copilot, so its runs are one run repeated.)",
        "",
        *table(["condition", "IQM success", "IQM on pad"], _aggregate_rows(scores, resamples)),
        "",
        "### Probability of improvement: P(a copilot run of the first scores above one of the second), averaged over pilots",
        "",
        *table(["comparison", "reward", "on pad"], _improvement_rows(scores, resamples)),
        "",
        f"![performance profiles of the on-pad rate]({PROFILE_NAME})",
    ]


def section(lander: LanderBoard) -> list[str]:
    return copilot_section(lander.records, copilot_seeds(lander.records), lander.labels_of, lander.out_dir)
