"""`<task>-paired-copilots.csv`: the paper's conditions against both baselines with the copilot's training run as the unit.

The seed-0 paired table (`comparisons.py`) rests on one copilot. Here every pilot's paper conditions are compared
with the pilot alone (`bl`) and the copilot alone (`ai`) over every copilot training seed that flew them
(`stats/over_copilots.py`): a random-effects difference and interval over the copilots, the heterogeneity (τ, I²),
the stratified test over the episodes, Holm's correction within each pilot × metric, and the verdict read from the
random-effects interval at Holm's level (`judge_over_copilots`). The pilot's qblend α is the one chosen on the seed-0 copilot, as in the sweeps (a
task without qblend, the continuous lander, has the paper's other conditions). `copilot` is the copilot's name: `paper` on
the lander, the task's own elsewhere.
"""

from __future__ import annotations


from blendbench.reports.selection import Records, best_alpha, conditions_of, copilot_seeds, paper_labels, seed_extra
from blendbench.stats.over_copilots import judge_over_copilots, over_copilots
from blendbench.stats.paired import METRICS, pair_up

COLUMNS = ("pilot", "condition", "baseline", "metric", "difference", "ci_low", "ci_high", "p_random", "p_holm",
           "p_stratified", "p_stratified_holm", "verdict", "tau", "i2", "heterogeneity", "copilots", "pairs", "test")
TESTS = {True: "CMH over matched pairs; DerSimonian-Laird, Hartung-Knapp", False: "stratified sign-flip; DerSimonian-Laird, Hartung-Knapp"}


def _per_copilot(records: Records, pilot: str, copilot: str) -> tuple[list[str], list[dict[str, Records]]]:
    """The paper's labels for `pilot` and, for every seed of `copilot` that flew all of them, its conditions by label."""
    labels = paper_labels(best_alpha(conditions_of(records, pilot, copilot)))
    runs = [conditions_of(records, pilot, copilot, seed_extra(k)) for k in copilot_seeds(records, copilot)]
    return labels, [run for run in runs if all(label in run for label in labels)]


def pilot_rows(records: Records, pilot: str, copilot: str = "paper", resamples: int = 10_000) -> list[dict]:
    """The rows of one pilot: each paper condition against bl and ai, and ai against bl, Holm-corrected within each metric
    ([] unless at least two seeds of `copilot` flew every paper condition of the pilot)."""
    labels, runs = _per_copilot(records, pilot, copilot)
    if len(runs) < 2:
        return []
    tests = [(c, b) for c in labels if c not in ("bl", "ai") for b in ("bl", "ai")] + [("ai", "bl")]
    rows = []
    for name, metric, is_rate, higher_is_better in METRICS:
        results = [over_copilots([pair_up(run[c], run[b], metric) for run in runs], is_rate, 0, resamples) for c, b in tests]
        for (condition, baseline), judged in zip(tests, judge_over_copilots(results, higher_is_better)):
            result = judged.result
            rows.append({
                "pilot": pilot, "condition": condition, "baseline": baseline, "metric": name,
                "difference": result.difference, "ci_low": judged.ci_low, "ci_high": judged.ci_high,
                "p_random": result.p_random, "p_holm": judged.p_holm, "p_stratified": result.p_stratified,
                "p_stratified_holm": judged.p_stratified_holm, "verdict": judged.verdict, "tau": result.tau, "i2": result.i2,
                "heterogeneity": result.heterogeneity, "copilots": result.copilots, "pairs": result.pairs, "test": TESTS[is_rate],
            })
    return rows
