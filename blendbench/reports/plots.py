"""The published leaderboard's figures: each metric against β, per pilot."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

from blendbench.stats.pooling import Pooled

PANELS = (("reward", "reward"), ("success_rate", "success rate"), ("crash_rate", "crash rate"), ("pad_rate", "land-on-pad rate"))


def plot_beta_sweep(pilot: str, abeta: Sequence[tuple[float, Mapping[str, Pooled]]], solo_pilot: Mapping[str, Pooled],
                    solo_ai: Mapping[str, Pooled], path: Path, subtitle: str, panels: Sequence[tuple[str, str]] = PANELS) -> Path:
    """Aβ's metrics against β (95% intervals shaded), with the solo pilot (BL) and solo AI as reference lines; a panel a metric of `panels`."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    betas = [b for b, _ in abeta]
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.6), constrained_layout=True)
    for ax, (metric, label) in zip(axes, panels):
        means = [p[metric].mean for _, p in abeta]
        ax.plot(betas, means, "o-", color="tab:purple", label="Aβ")
        ax.fill_between(betas, [p[metric].ci_low for _, p in abeta], [p[metric].ci_high for _, p in abeta], color="tab:purple", alpha=0.2)
        for ref, name, color in ((solo_pilot, f"BL (solo {pilot})", "tab:orange"), (solo_ai, "AI (solo copilot)", "tab:blue")):
            ax.axhline(ref[metric].mean, color=color, linestyle="--", label=name)
            ax.axhspan(ref[metric].ci_low, ref[metric].ci_high, color=color, alpha=0.12)
        ax.set_xlabel("β (probability the copilot's action is executed)")
        ax.set_title(label)
        ax.set_xlim(0, 1)
        if metric != "reward":
            ax.set_ylim(-0.02, 1.02)
    axes[0].legend(fontsize=8, loc="best")
    fig.suptitle(f"pilot = {pilot}   ({subtitle})", fontsize=11)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
