"""Reddy et al.'s Tables 1 and 2 on blendbench: the α sweep and the cross-evaluation of the Reddy copilots.

    python experiments/reddy_tables.py [--episodes 100] [--seed 0] [--copilot-seeds 0 1 2 3 4]

- α sweep (Table 1 style), `leaderboards/lunarlander-qblend.csv`: each pilot (laggy,
  noisy, noop, sensor) with its own Reddy copilot (`reddy_<pilot>`) under `qblend`,
  α = 0, 0.1, ..., 1.0. The best α of a pilot is the one with the best mean reward
  (Reddy's rule).
- Cross-evaluation (Table 2), `leaderboards/lunarlander-cross.csv`: each Reddy
  copilot, at the α it was trained with, with each pilot.

Both are run for each training seed of the copilots (`--copilot-seeds`: the
shipped `reddy_<pilot>[_seed<k>]_copilot.pt`); the README shows seed 0's tables
with their intervals, then the mean ± sd across the seeds (`reddy_seeds.py`).

Every condition is `episodes` seeded episodes of the real env (held out: Reddy's
Table 1 read its training curves instead), evaluated, upserted and stored per episode exactly as
`blendbench` does; the pilots are the conf/pilot configs (their base: `optimal`).
Plots the sweep (`leaderboards/lunarlander-qblend.png`), then re-renders
`leaderboards/README.md` (`blendbench-publish --render-only`), which shows both
tables and the plot, and prints the two tables as they are there.
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
from importlib.resources import files  # noqa: E402
from pathlib import Path  # noqa: E402

from omegaconf import OmegaConf  # noqa: E402
from tqdm import tqdm  # noqa: E402

from blendbench.copilots.ddqn.copilot import Copilot  # noqa: E402
from blendbench.evaluation import condition as run  # noqa: E402
from blendbench.results.episode_store import store_path, write_run  # noqa: E402
from blendbench.results.leaderboard import upsert  # noqa: E402
from blendbench.reports import reddy_alpha, reddy_cross  # noqa: E402
from blendbench.reports.sections import render  # noqa: E402

PILOTS = ("laggy", "noisy", "noop", "sensor")
ALPHAS = tuple(round(0.1 * i, 1) for i in range(11))
LEADERBOARDS = Path(__file__).resolve().parents[1] / "leaderboards"


def config(path: str) -> dict:
    return OmegaConf.to_container(OmegaConf.load(files("blendbench.conf").joinpath(path)), resolve=True)


def reddy_copilot(pilot: str, seed: int) -> dict:
    """`copilot=reddy_<pilot>` as Hydra composes it (conf/copilot/reddy.yaml under that name), at training seed `seed`."""
    from hydra import compose, initialize_config_module

    with initialize_config_module("blendbench.conf", version_base="1.3"):
        composed = compose("config", overrides=[f"copilot=reddy_{pilot}", f"pilot={pilot}"])
    return {**OmegaConf.to_container(composed.copilot, resolve=True), "seed": seed}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--copilot-seeds", type=int, nargs="+", default=[0, 1, 2, 3, 4], help="the copilots' training seeds")
    args = parser.parse_args()
    env = config("env/lunarlander.yaml")
    pilots = {name: config(f"pilot/{name}.yaml") for name in PILOTS}
    bar = tqdm(total=(len(ALPHAS) + len(PILOTS)) * len(PILOTS) * args.episodes * len(args.copilot_seeds), unit="episode")

    def evaluate(pilot: str, copilot: Copilot, alpha: float):
        return run.evaluate(run.Condition(env, pilots[pilot], {"name": "qblend", "alpha": alpha}, seed=args.seed, episodes=args.episodes), copilot,
                        on_episode=lambda _: bar.update())

    for copilot_seed in args.copilot_seeds:
        copilots = {name: Copilot.from_config(reddy_copilot(name, copilot_seed)) for name in PILOTS}
        sweep = {(p, a): evaluate(p, copilots[p], a) for p in PILOTS for a in ALPHAS}
        publish(LEADERBOARDS / "lunarlander-qblend.csv", list(sweep.values()))
        cross = {(c, p): evaluate(p, copilots[c], copilots[c].metadata["alpha"]) for c in PILOTS for p in PILOTS}
        publish(LEADERBOARDS / "lunarlander-cross.csv", list(cross.values()))
        if copilot_seed == 0:
            plot_sweep(sweep, LEADERBOARDS / "lunarlander-qblend.png", f"training seed 0, {args.episodes} episodes per point, seed {args.seed}")
    bar.close()
    readme = render(LEADERBOARDS)
    print("\n".join(reddy_alpha.lines(LEADERBOARDS) + reddy_cross.lines(LEADERBOARDS)))
    print(f"wrote {readme}")


def publish(board: Path, results: list) -> None:
    """Upsert the rows into `board` and write their episodes beside it (`<stem>-episodes/`), as `blendbench` does."""
    write_run(store_path(board), results)
    upsert(board, results)


def plot_sweep(sweep: dict, path: Path, subtitle: str) -> None:
    """Reward, success, on-pad and crash rates against α, one line per pilot (95% bootstrap intervals shaded)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = (("reward", "reward"), ("success_rate", "success rate"), ("pad_rate", "land-on-pad rate"), ("crash_rate", "crash rate"))
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.6), constrained_layout=True)
    for ax, (metric, label) in zip(axes, panels):
        for pilot in PILOTS:
            summaries = [sweep[pilot, a].summaries[metric] for a in ALPHAS]
            ax.plot(ALPHAS, [m.mean for m in summaries], "o-", markersize=3, label=f"{pilot} + reddy_{pilot}")
            ax.fill_between(ALPHAS, [m.ci_low for m in summaries], [m.ci_high for m in summaries], alpha=0.15)
        ax.set_xlabel("α (qblend tolerance; 1 = the pilot alone)")
        ax.set_title(label)
        if metric != "reward":
            ax.set_ylim(-0.02, 1.02)
    axes[0].legend(fontsize=8)
    fig.suptitle(f"Reddy's Q-value blending: each pilot with its own copilot ({subtitle})", fontsize=11)
    fig.savefig(path, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
