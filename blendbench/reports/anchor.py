"""A published anchor: blendbench's laggy pilot at lag_prob 0.85 beside the diffusion-for-shared-autonomy repository's.

Yoneda et al.'s repository (`ripl/diffusion-for-shared-autonomy`, evaluation
summaries `Landing-0215-{0,1,2}.csv`, 3 groups × 100 episodes, forward diffusion
ratio γ 0.4) gives for a laggy pilot repeating its last action with probability
0.85: alone, success 19/21/24% and crash 80/74/76%; with its diffusion copilot,
success 77/78/70% and crash 8/6/15%. It is not like-for-like: continuous actions,
its own lander, an expert pilot of its own (SAC), success = resting on the pad.
blendbench's nearest metric to that success is its on-pad rate.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from blendbench.reports.lander import LanderBoard
from blendbench.reports.markdown import table
from blendbench.reports.selection import Records, conditions_of
from blendbench.stats.pooling import pool_records

ANCHOR_PILOT = ("laggy", ["pilot.lag_prob=0.85"])  # the pilot and its setting flown beside the anchor (`sweeps.py`'s third sweep)
ANCHOR = (
    ("the pilot alone (laggy 0.85)", "19–24%", "74–80%"),
    ("with the diffusion copilot (γ 0.4)", "70–78%", "6–15%"),
)
# What differs between the repository's numbers and blendbench's: the anchor table's `like for like` column
NOT_LIKE_FOR_LIKE = ("no: continuous actions in its own lander, its own SAC expert under the lag, success = resting on the pad"
                     " (blendbench's nearest: on pad)")
DIFFUSION_COPILOT = "; its copilot a diffusion model trained on a goal-seeing expert's demonstrations (blendbench's: goal-blind)"


def _rate(records: Records, metric: str) -> str:
    p = pool_records(records, metric)
    return f"{100 * p.mean:.0f}% [{100 * p.ci_low:.0f}, {100 * p.ci_high:.0f}]"


def anchor_section(conditions: Mapping[str, Records], labels: Sequence[str]) -> list[str]:
    """The README's anchor section from the laggy 0.85 conditions (label -> records); [] if there are none."""
    present = [l for l in labels if l in conditions]
    if not present:
        return []
    seeds = sorted({r["seed"] for l in present for r in conditions[l]})
    episodes = sum(1 for r in conditions[present[0]] if r["scored"])
    body = [[f"diffusion repo: {name}", success, "—", crash, "—", NOT_LIKE_FOR_LIKE + (DIFFUSION_COPILOT if i else "")]
            for i, (name, success, crash) in enumerate(ANCHOR)]
    body += [[f"blendbench: {l}", _rate(conditions[l], "success_rate"), _rate(conditions[l], "pad_rate"),
              _rate(conditions[l], "crash_rate"), _rate(conditions[l], "timeout_rate"), "blendbench's own"] for l in present]
    return [
        "",
        "## A published anchor: the laggy pilot at 0.85 (not like-for-like)",
        "",
        "The diffusion-for-shared-autonomy repository (Yoneda et al. 2023, `ripl/diffusion-for-shared-autonomy`, its",
        "evaluation summaries `Landing-0215-{0,1,2}.csv`: 3 groups × 100 episodes, the range over the groups) against",
        f"blendbench's laggy pilot with `pilot.lag_prob=0.85` ({episodes} episodes × seeds {', '.join(map(str, seeds))}, Wilson 95% intervals).",
        "**Not like-for-like:** the repository flies continuous actions in its own lander with its own expert, and its",
        "success means resting on the pad (blendbench's nearest metric is its on-pad rate; its success is resting anywhere).",
        "The `like for like` column says, row by row, what differs.",
        "",
        *table(["condition", "success", "on pad", "crash", "timeout", "like for like"], body),
    ]


def section(lander: LanderBoard) -> list[str]:
    """The anchor from the laggy pilot's paper conditions at 0.85; [] without the laggy pilot."""
    pilot, extra = ANCHOR_PILOT
    if pilot not in lander.labels_of:
        return []
    return anchor_section(conditions_of(lander.records, pilot, extra=extra), lander.labels_of[pilot])
