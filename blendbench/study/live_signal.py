"""A live LSL channel as a named signal an arbitrator reads (`SharedControlCore.bind_signal`).

    signal = LiveSignal({"name": "blendbench-physio-sim"}, "HR")
    env.core.bind_signal("HR", signal.latest)      # +arbitrator=adaptive arbitrator.workload=HR

`latest()` takes whatever arrived since the last call without waiting and
returns the newest value of the channel (None before the first sample), so a
step never blocks on the sensor. The stream is found and opened as the study's
recorder opens it (`physio.open_inlet`).
"""

from __future__ import annotations

from collections.abc import Mapping

from blendbench.errors import BlendbenchError
from blendbench.study.physio import channel_labels, open_inlet


class LiveSignal:
    """The newest value of one channel of the one LSL stream `query` names."""

    def __init__(self, query: Mapping[str, str], channel: str, resolve_timeout_s: float = 5.0):
        self.inlet = open_inlet(query, resolve_timeout_s)
        labels = channel_labels(self.inlet.info(timeout=resolve_timeout_s))
        if channel not in labels:
            raise BlendbenchError(f"the LSL stream {dict(query)} has no channel {channel!r}: it has {', '.join(labels)}")
        self.column, self.value = labels.index(channel), None

    def latest(self) -> float | None:
        samples, _ = self.inlet.pull_chunk(timeout=0.0)
        if samples:
            self.value = float(samples[-1][self.column])
        return self.value

    def close(self) -> None:
        self.inlet.close_stream()
