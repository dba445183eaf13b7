"""The README's novice section: the paper's Table I with simulated novices beside the paper's, and adaptive β against A0.5.

Written by `experiments/novice_table1.py` into `lunarlander-novice.csv` (six seeds,
the six "participants", 100 episodes each, the last 30 scored) and
`lunarlander-adaptive.csv` (laggy and noisy), with their per-episode folders;
rendered here from the per-episode records when they are there.

- The table: per condition the mean (sd) across the six seeds of each seed's
  mean over its scored episodes, as the paper's Table I averages its six people,
  and what differs from the paper's row (`like for like`).
- The verdicts: each condition against BL and AI, paired on the same episode
  seeds, Holm-corrected within each throttle × metric family (`comparisons.paired_rows`).
- The ordering, point by point: for each (condition, baseline) pair of the paper's
  conditions, the paper's direction (the sign of its Table I difference) against
  blendbench's paired verdict.
  The paper's central claim (A0.5 and A0.7 above AI) comes first, each point linked to its row.
- adaptive against A0.5 in reward, paired, Holm over the three pilots.

Both sets of verdicts are written beside the board, as the other paired CSVs:
`lunarlander-novice-paired.csv` (pilot `novice`, or `novice env.throttle=1` at full power)
and `lunarlander-adaptive-paired.csv` (adaptive against `abeta beta=0.5`, a row a pilot).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from blendbench.reports.comparisons import paired_row, paired_rows, write_paired
from blendbench.reports.lander import LanderBoard
from blendbench.reports.markdown import claim_link, mean_sd, table
from blendbench.results.episode_store import read_store, store_path
from blendbench.stats.paired import judge, pair_up, paired_reward, verdict
from blendbench.reports.selection import Records, conditions_of, paper_labels

NOVICE_BOARD, ADAPTIVE_BOARD = "lunarlander-novice.csv", "lunarlander-adaptive.csv"
NOVICE_PAIRED, ADAPTIVE_PAIRED = "lunarlander-novice-paired.csv", "lunarlander-adaptive-paired.csv"
CENTRAL = {("abeta beta=0.5", "ai"), ("abeta beta=0.7", "ai")}  # the paper's central claim: A0.5 and A0.7 beat AI
NOVICE_SEEDS = (0, 1, 2, 3, 4, 5)  # six "participants"
THROTTLES = (0.75, 1.0)
QBLEND_ALPHA = 0.5  # the CLI's default α (conf/config.yaml); the novice's own best α is not searched
# The paper's Table I (Singh & Heard 2023): reward, crash, success, on pad; BL is its BL1
PAPER = {
    "bl": (-183.66, 0.91, 0.02, 0.02),
    "ai": (-60.14, 0.67, 0.28, 0.19),
    "hoai": (-117.80, 0.81, 0.18, 0.16),
    "abeta beta=0.3": (-105.27, 0.82, 0.16, 0.13),
    "abeta beta=0.5": (-25.58, 0.65, 0.32, 0.27),
    "abeta beta=0.7": (-13.03, 0.63, 0.29, 0.22),
}
# The table's `like for like` column: what differs between the paper's number and blendbench's, by condition
UNLIKE = {"bl": "no: the paper's six people against the novice model fitted to them",
          "ai": "no: the paper's copilot in its env against blendbench's shipped copilot"}
UNLIKE_TEAM = "no: people with the paper's copilot against the novice with blendbench's"
SHOWN = (("reward", "reward", 1), ("crash_rate", "crash", 2), ("success_rate", "success", 2), ("pad_rate", "on pad", 2))
NAMES = {"bl": "BL", "ai": "AI", "hoai": "HoAI", "abeta beta=0.3": "A0.3", "abeta beta=0.5": "A0.5", "abeta beta=0.7": "A0.7",
         f"qblend alpha={QBLEND_ALPHA:g}": f"qblend α{QBLEND_ALPHA:g}", "ida": "ida", "adaptive": "adaptive"}


def labels() -> list[str]:
    return paper_labels(QBLEND_ALPHA) + ["ida", "adaptive"]


def throttle_extra(throttle: float) -> list[str]:
    return [] if throttle == THROTTLES[0] else [f"env.throttle={throttle:g}"]


def across_seeds(records: Records, metric: str) -> tuple[float, float]:
    """Mean and sd (n - 1) across seeds of each seed's mean over its scored episodes."""
    per_seed = {}
    for r in records:
        if r["scored"]:
            per_seed.setdefault(r["seed"], []).append(float(r[metric]))
    return mean_sd([np.mean(v) for v in per_seed.values()])


def _table(conditions: Mapping[str, Records]) -> list[str]:
    header = ["condition"] + [f"{title} (paper)" if i % 2 == 0 else f"{title} (blendbench)" for _, title, _ in SHOWN for i in range(2)] + [
        "like for like"]
    body = []
    for name in labels():
        if name not in conditions:
            continue
        paper = PAPER.get(name)
        cells = [NAMES[name]]
        for k, (metric, _, digits) in enumerate(SHOWN):
            mean, sd = across_seeds(conditions[name], metric)
            cells += ["–" if paper is None else f"{paper[k]:.{digits}f}", f"{mean:.{digits}f} ({sd:.{digits}f})"]
        body.append(cells + ["blendbench's own" if paper is None else UNLIKE.get(name, UNLIKE_TEAM)])
    return table(header, body)


def _verdicts(rows: Sequence[dict]) -> list[str]:
    at = {(r["condition"], r["baseline"], r["metric"]): r for r in rows}
    header = ["condition", "reward vs BL", "reward vs AI", "on pad vs BL", "on pad vs AI", "crash vs BL", "crash vs AI"]
    body = []
    for name in labels():
        cells = [at.get((name, b, m)) for m in ("reward", "on_pad", "crash") for b in ("bl", "ai")]
        if all(c is None for c in cells):
            continue
        body.append([NAMES[name]] + ["" if c is None else f"{c['difference']:+.{1 if c['metric'] == 'reward' else 2}f}, "
                                     f"p<sub>Holm</sub> {c['p_holm']:.2g}: {c['verdict']}" for c in cells])
    return table(header, body)


def ordering_points(rows: Sequence[dict]) -> list[tuple[str, str, str, str, str, dict]]:
    """(condition, baseline, metric, the paper's direction, blendbench's verdict and whether they match, the row) for the
    paper's pairs: the central claim's (`CENTRAL`) first."""
    at = {(r["condition"], r["baseline"], r["metric"]): r for r in rows}
    points = []
    for metric, k, higher in (("reward", 0, True), ("on_pad", 3, True), ("crash", 1, False)):
        for condition in ("hoai", "abeta beta=0.3", "abeta beta=0.5", "abeta beta=0.7", "ai"):
            for baseline in ("bl", "ai"):
                row = at.get((condition, baseline, metric))
                if row is None:
                    continue
                paper = verdict(PAPER[condition][k] - PAPER[baseline][k], 0.0, higher)
                match = "matches" if row["verdict"] == paper else ("not confirmed (n.s.)" if row["verdict"] == "no difference" else "opposite")
                points.append((NAMES[condition], NAMES[baseline], metric, paper, f"{row['verdict']}: {match}", row))
    return sorted(points, key=lambda p: (p[5]["condition"], p[5]["baseline"]) not in CENTRAL)


def adaptive_rows(adaptive_records: Records, novice: Mapping[str, Records]) -> list[dict]:
    """adaptive minus A0.5 in reward for laggy, noisy and novice, paired, Holm over the three: paired CSV rows."""
    groups = {p: conditions_of(adaptive_records, p) for p in ("laggy", "noisy")} | {"novice": novice}
    tests = []
    for pilot, conditions in groups.items():
        if "adaptive" in conditions and "abeta beta=0.5" in conditions:
            x, y = pair_up(conditions["adaptive"], conditions["abeta beta=0.5"], "reward")
            tests.append((pilot, paired_reward(x, y)))
    return [paired_row(p, "adaptive", "abeta beta=0.5", "reward", j) for (p, _), j in zip(tests, judge([t for _, t in tests], True))]


def _point(point: tuple) -> str:
    """A point's line: blendbench's verdict linked to its row, then the paper's direction (a sentence of its own)."""
    condition, baseline, metric, paper, verdict_match, row = point
    match = verdict_match.split(": ", 1)[1]
    return f"- {condition} vs {baseline}, {metric}: blendbench {claim_link(NOVICE_PAIRED, row)}; the paper's direction \"{paper}\": {match}"


def _adaptive(out_dir: Path, novice_075: Mapping[str, Records]) -> list[str]:
    """The adaptive-against-A0.5 part; writes `ADAPTIVE_PAIRED`; [] without the adaptive board."""
    adaptive_store = store_path(out_dir / ADAPTIVE_BOARD)
    if not adaptive_store.is_dir():
        return []
    rows = adaptive_rows(read_store(adaptive_store), novice_075)
    write_paired(out_dir / ADAPTIVE_PAIRED, rows)
    body = [[r["pilot"], f"{r['difference']:+.1f} [{r['ci_low']:+.1f}, {r['ci_high']:+.1f}]", str(r["pairs"]), f"{r['p_holm']:.2g}", r["verdict"]]
            for r in rows]
    return ["", "## adaptive β against A0.5, one setting for every pilot", "",
            "Reward, adaptive minus A0.5, paired on the same episode seeds (laggy, noisy: seeds 0-2 × 100 episodes;",
            "novice: the Table I runs at throttle 0.75, last 30 of each seed's 100), sign-flip test of the mean, Holm over the three pilots;",
            f"the interval at Holm's level. The rows: [`{ADAPTIVE_PAIRED}`]({ADAPTIVE_PAIRED}).", ""] + table(
        ["pilot", "difference [CI at Holm's level]", "pairs", "p<sub>Holm</sub>", "verdict"], body)


def novice_section(out_dir: Path) -> list[str]:
    """The README's lines (none when the novice board is not there); writes `NOVICE_PAIRED` and `ADAPTIVE_PAIRED`."""
    store = store_path(out_dir / NOVICE_BOARD)
    if not store.is_dir():
        return []
    records = read_store(store)
    text = ["", "## The paper's Table I with simulated novices", "",
            "`pilot=novice` (conf/pilot/novice.yaml, fitted to the paper's BL1 by `blendbench-calibrate pilot=novice target=paper_bl1`),",
            f"six seeds for the six participants, 100 episodes each, the last 30 scored; mean (sd) across the six. qblend at α {QBLEND_ALPHA:g}.",
            "The paper's numbers are its Table I (BL is its BL1). Verdicts: paired on the same episode seeds, Holm within each",
            "throttle × metric family (reward: sign-flip permutation test of the mean; rates: the test Newcombe's interval inverts); \"better\" / \"worse\"",
            "at 0.05 where the interval at Holm's level is on that side of 0 too (`blendbench/stats/paired.py`).",
            f"Every row is in [`{NOVICE_PAIRED}`]({NOVICE_PAIRED}). Made by `python experiments/novice_table1.py`."]
    novice_075, every_row = {}, []
    for throttle in THROTTLES:
        conditions = conditions_of(records, "novice", extra=throttle_extra(throttle))
        if not conditions:
            continue
        novice_075 = novice_075 or conditions
        rows = paired_rows(" ".join(["novice", *throttle_extra(throttle)]), conditions, labels())
        every_row += rows
        text += ["", f"### env.throttle {throttle:g}" + (" (Reddy's; blendbench's default)" if throttle == 0.75 else " (the paper's stated −0.3 a frame: full power)"), ""]
        points = ordering_points(rows)
        tally = {word: sum(v.endswith(word) for _, _, _, _, v, _ in points) for word in ("matches", "opposite", "(n.s.)")}
        central = sum(1 for *_, row in points if (row["condition"], row["baseline"]) in CENTRAL)
        text += _table(conditions) + [""] + _verdicts(rows) + [
            "", f"Where the ordering matches the paper's, point by point: {tally['matches']} of {len(points)} pairs match, "
            f"{tally['opposite']} go the opposite way, {tally['(n.s.)']} are not confirmed (\"no difference\" after Holm). "
            f"The first {central} are the paper's central claim, A0.5 and A0.7 above AI.", ""]
        text += [_point(p) for p in points]
    write_paired(out_dir / NOVICE_PAIRED, every_row)
    return text + _adaptive(out_dir, novice_075)


def section(lander: LanderBoard) -> list[str]:
    return novice_section(lander.out_dir)
