"""Reddy et al.'s tables across the copilots' training seeds: the α sweep and the cross-evaluation, mean ± sd over seeds.

Each Reddy copilot is trained with several seeds (`blendbench-train
agent=reddy_<pilot> seed=k`, flown as `copilot=reddy_<pilot> copilot.seed=k`;
docs/reddy.md). A seed's score is the mean of a metric over its episodes of
one condition, every evaluation seed pooled; a cell is the mean ± standard
deviation of those scores across the copilot seeds, and their range
(`markdown.spread`). The spread is between trained copilots, the quantity Reddy
et al. repeated their training runs for, not the sampling error of a seed's
episodes. Reddy's rule picks the best α by mean reward: once for the across-seed
mean, and once per seed.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from blendbench.reports.markdown import spread, table
from blendbench.reports.scope import pilot_order, rows_scope
from blendbench.stats.pooling import group_conditions, pool

Scores = dict[tuple, dict[int, dict[str, float]]]  # (pilot, copilot, α) -> copilot seed -> metric -> score


def copilot_seed(row: dict[str, str]) -> int:
    return int(row.get("copilot_seed") or 0)


def seed_scores(rows: Sequence[dict[str, str]], metrics: Sequence[str]) -> Scores:
    """Each qblend condition's score per copilot seed: its metrics pooled over the evaluation seeds."""
    scores: Scores = {}
    for group in group_conditions(r for r in rows if r["arbitrator"] == "qblend" and r["alpha"]).values():
        first = group[0]
        key = (first["pilot"], first["copilot"], float(first["alpha"]))
        scores.setdefault(key, {})[copilot_seed(first)] = {m: pool(group, m).mean for m in metrics}
    return scores


def intro(what: str, rows: Sequence[dict[str, str]]) -> list[str]:
    """The heading and words above a table over the copilots' training seeds."""
    seeds = ", ".join(str(k) for k in sorted({copilot_seed(r) for r in rows}))
    return [
        "",
        f"### The {what} over the copilots' training seeds",
        "",
        f"The same conditions flown by each training seed of each copilot (`copilot.seed=k`, k = {seeds}), {rows_scope(rows)}.",
        "A cell is the mean ± standard deviation across the copilot seeds of each seed's mean, and their range (min to",
        "max): the spread between trained copilots ([docs/reddy.md](../docs/reddy.md#tables)).",
    ]


def sweep_tables(rows: Sequence[dict[str, str]], metrics: Sequence[tuple[str, str]]) -> list[str]:
    """The α sweep over copilot seeds: each (pilot, copilot)'s best α, then every α, for the pairs flown by 2 seeds or more."""
    scores = seed_scores(rows, [m for m, _ in metrics])
    sweeps: dict[tuple[str, str], dict[float, dict[int, dict[str, float]]]] = {}
    for (pilot, copilot, alpha), by_seed in scores.items():
        sweeps.setdefault((pilot, copilot), {})[alpha] = by_seed
    pairs = sorted((k for k, s in sweeps.items() if len(_common_seeds(s.values())) > 1), key=lambda k: (pilot_order(k[0]), k[1]))
    summary, details = [], []
    for pair in pairs:
        seeds = _common_seeds(sweeps[pair].values())
        at = {alpha: [by_seed[k] for k in seeds] for alpha, by_seed in sweeps[pair].items()}
        best = max(at, key=lambda alpha: np.mean([s["reward"] for s in at[alpha]]))
        per_seed = [max(at, key=lambda alpha: at[alpha][i]["reward"]) for i in range(len(seeds))]
        summary.append([*pair, ", ".join(map(str, seeds)), f"{best:g}"] + [spread([s[m] for s in at[best]], m) for m, _ in metrics]
                       + [", ".join(f"{a:g}" for a in per_seed)])
        body = [[f"**{alpha:g}** (best)" if alpha == best else f"{alpha:g}"] + [spread([s[m] for s in at[alpha]], m) for m, _ in metrics]
                for alpha in sorted(at)]
        details += ["", f"### α sweep over training seeds: pilot = {pair[0]}, copilot = {pair[1]}", ""]
        details += table(["α"] + [name for _, name in metrics], body)
    if not summary:
        return []
    header = ["pilot", "copilot", "training seeds", "best α (mean reward)"] + [f"{name} at best α" for _, name in metrics]
    return intro("α sweep", rows) + [""] + table(header + ["each seed's best α"], summary) + details


def cross_tables(rows: Sequence[dict[str, str]]) -> list[str]:
    """The cross-evaluation over copilot seeds: copilot × pilot matrices of success and crash, mean ± sd across seeds."""
    metrics = ("success_rate", "crash_rate")
    scores = seed_scores(rows, metrics)
    if not any(len(by_seed) > 1 for by_seed in scores.values()):
        return []
    copilots = sorted({(copilot, alpha) for _, copilot, alpha in scores})
    pilots = sorted({pilot for pilot, _, _ in scores}, key=pilot_order)
    text = intro("cross-evaluation", rows)
    for metric, name in zip(metrics, ("success rate", "crash rate")):
        body = []
        for copilot, alpha in copilots:
            cells = [f"{copilot} (α {alpha:g})"]
            for pilot in pilots:
                by_seed = scores.get((pilot, copilot, alpha), {})
                value = spread([s[metric] for s in by_seed.values()], metric) if by_seed else "—"
                cells.append(f"**{value}**" if copilot == f"reddy_{pilot}" else value)
            body.append(cells)
        text += ["", f"### cross-evaluation over training seeds: {name}", ""] + table(["copilot \\ pilot"] + pilots, body)
    return text


def _common_seeds(by_alpha) -> list[int]:
    """The copilot seeds that flew every α of a sweep."""
    seeds = [set(by_seed) for by_seed in by_alpha]
    return sorted(set.intersection(*seeds)) if seeds else []
