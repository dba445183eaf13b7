"""A live LSL channel as a named signal an arbitrator reads (`SharedControlCore.bind_signal`).

    signal = LiveSignal({"name": "blendbench-physio-sim"}, "HR")
    env.core.bind_signal("HR", signal.latest)      # +arbitrator=adaptive arbitrator.workload=HR

`latest()` takes whatever arrived since the last call without waiting and
returns the newest value of the channel (None before the first sample), so a
step never blocks on the sensor. The stream is found and opened as the study's
recorder opens it (`physio.open_inlet`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from blendbench.errors import BlendbenchError
from blendbench.study.physio import channel_labels, open_inlet


class LiveSignal:
    """The newest value of one channel of the one LSL stream `query` names."""

    def __init__(self, query: Mapping[str, str], channel: str, resolve_timeout_s: float = 5.0, inlet=None):
        self.inlet = inlet or open_inlet(query, resolve_timeout_s)  # `inlet`: one already opened on `query`'s stream
        labels = channel_labels(self.inlet.info(timeout=resolve_timeout_s))
        if channel not in labels:
            self.inlet.close_stream()
            raise BlendbenchError(f"the LSL stream {dict(query)} has no channel {channel!r}: it has {', '.join(labels)}")
        self.column, self.value = labels.index(channel), None

    def latest(self) -> float | None:
        samples, _ = self.inlet.pull_chunk(timeout=0.0)
        if samples:
            self.value = float(samples[-1][self.column])
        return self.value

    def close(self) -> None:
        self.inlet.close_stream()


def bind_live_signals(core, streams: Sequence[Mapping[str, str]], resolve_timeout_s: float) -> list[LiveSignal]:
    """Bind every live signal the core's arbitrators read to the channel of that name in the session's `streams`.

    The first stream that has the channel serves it. A signal no stream has is a one-line error before anything is flown.
    """
    bound = []
    for name in core.signal_names:
        signal = _first_with_channel(streams, name, resolve_timeout_s)
        core.bind_signal(name, signal.latest)
        bound.append(signal)
    return bound


def _first_with_channel(streams: Sequence[Mapping[str, str]], channel: str, resolve_timeout_s: float) -> LiveSignal:
    for query in streams:
        inlet = open_inlet(query, resolve_timeout_s)
        if channel in channel_labels(inlet.info(timeout=resolve_timeout_s)):
            return LiveSignal(query, channel, resolve_timeout_s, inlet=inlet)
        inlet.close_stream()
    raise BlendbenchError(
        f"the trial's arbitrator reads the live signal {channel!r}, but no physio stream has that channel "
        f"(physio.streams={[dict(q) for q in streams]}): name a stream that has it, or use workload=input_rate"
    )
