"""A study folder read back as three tables (pandas), the input of the analysis.

| table | one row per | columns |
|---|---|---|
| `episodes` | episode | participant, condition, episode (0-based), source, and the benchmark's per-episode metrics (`evaluation/metrics.py`) |
| `trials` | trial | participant, condition, index (the config's order), position, human, arbitrator, source, TLX (six subscales, raw, weighted, `tlx_by`: person, model or script), and one column per physiological measure: its mean over the trial |

Practice trials (the training block) are left out. A trial's physiology is the
mean of the samples whose LSL time falls between the trial's first and last step.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from blendbench.errors import BlendbenchError
from blendbench.evaluation.metrics import episode_metrics
from blendbench.study.files import read_json
from blendbench.study.physio import read_csv
from blendbench.study.protocol import dataset_name
from blendbench.study.recording import RecordedEpisode, read_dataset
from blendbench.study.state import STATE_FILE, read_state
from blendbench.study.tlx import SUBSCALES, TLX


@dataclass
class StudyData:
    episodes: pd.DataFrame
    trials: pd.DataFrame

    @property
    def conditions(self) -> list[str]:
        """The conditions in the config's order."""
        return list(self.trials.sort_values("index").condition.drop_duplicates())


def load_study(study_dir: Path, physio_channels: Mapping[str, str]) -> StudyData:
    """Every recorded, non-practice trial of every participant under `study_dir`.

    `physio_channels` maps a measure's column (HR) to the channel label it is read from.
    """
    state_files = sorted(Path(study_dir).glob(f"*/{STATE_FILE}"))
    if not state_files:
        raise BlendbenchError(f"no participants in {study_dir}: expected <participant>/{STATE_FILE} folders written by blendbench-study run")
    episodes, trials = [], []
    for state_file in state_files:
        for trial in read_state(state_file, state_file.parent.name)["plan"]:
            folder = state_file.parent / dataset_name(str(trial.get("name")))
            if trial.get("practice") or not folder.is_dir():
                continue
            metadata, recorded = read_dataset(folder)
            record = metadata["blendbench"]
            row = _trial_row(record, metadata["source"], folder, recorded, physio_channels)
            trials.append(row)
            episodes += [
                {"participant": row["participant"], "condition": row["condition"], "episode": i, "source": row["source"], **episode_metrics(r.episode)}
                for i, r in enumerate(recorded)
            ]
    if not trials:
        raise BlendbenchError(f"no recorded trials in {study_dir} (practice blocks are not analysed)")
    return StudyData(pd.DataFrame(episodes), pd.DataFrame(trials))


def _trial_row(record: Mapping, source: str, folder: Path, recorded: list[RecordedEpisode], channels: Mapping[str, str]) -> dict:
    trial = record["trial"]
    row = {
        "participant": record["participant"],
        "condition": trial["name"],
        "index": trial["index"],
        "position": record["position"],
        "human": trial["human"],
        "arbitrator": _label(trial["arbitrator"]),
        "source": source,
    }
    row.update(_tlx_columns(folder / "tlx.json"))
    start = recorded[0].lsl_time[0]
    end = recorded[-1].lsl_time[-1]
    row.update(_physio_means(folder, record.get("physio", []), channels, start, end))
    return row


def _label(arbitrator: Mapping) -> str:
    params = " ".join(f"{k}={v:g}" if isinstance(v, (int, float)) else f"{k}={v}" for k, v in arbitrator.items() if k != "name")
    return f"{arbitrator.get('name', arbitrator.get('_target_', '?'))} {params}".strip()


def _tlx_columns(path: Path) -> dict[str, float | str]:
    """The TLX ratings and scores, and `tlx_by`: who answered (person, model, script; '' without a TLX)."""
    if not path.is_file():
        return {**{s: np.nan for s in SUBSCALES}, "tlx_raw": np.nan, "tlx_weighted": np.nan, "tlx_by": ""}
    data = read_json(path, "NASA-TLX file")
    try:
        tlx = TLX.from_dict(data)
    except BlendbenchError as err:
        raise BlendbenchError(f"NASA-TLX file {path} is not a blendbench TLX: {err}") from None
    weighted = tlx.weighted
    answered_by = data.get("answered_by")
    by = answered_by.get("by", "person") if isinstance(answered_by, dict) else "person"
    return {**tlx.ratings, "tlx_raw": tlx.raw, "tlx_weighted": np.nan if weighted is None else weighted, "tlx_by": by}


def _physio_means(folder: Path, streams: list[Mapping], channels: Mapping[str, str], start: float, end: float) -> dict[str, float]:
    means = {column: np.nan for column in channels}
    for stream in streams:
        times, values = read_csv(folder / "physio" / stream["file"])
        inside = (times >= start) & (times <= end)
        for column, label in channels.items():
            if label in values and inside.any():
                means[column] = float(values[label][inside].mean())
    return means
