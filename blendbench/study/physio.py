"""Recording physiological streams (Lab Streaming Layer) beside the episodes.

A chest strap's app (e.g. a BioHarness LSL app) publishes an LSL stream;
`blendbench-physio-sim` publishes a synthetic one. The config names the
streams to record by their LSL properties (`{name: ...}`, `{type: ...}`,
`{source_id: ...}`; several properties must all match).

Each stream is read in its own thread while a trial runs. Inlets are opened
with LSL's clock synchronisation (`proc_clocksync`), so every sample's
timestamp is in this machine's LSL clock, `pylsl.local_clock()`: the same
clock the recording stamps every step with (`lsl_time`). Aligning a sample to
a step is then a comparison of two numbers.
"""

from __future__ import annotations

import csv
import re
import threading
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from blendbench.errors import BlendbenchError

QUERY_KEYS = ("name", "type", "source_id")


@dataclass
class StreamRecording:
    """One stream's samples; `timestamps` in `pylsl.local_clock()` seconds, `values` one column per channel."""

    name: str
    type: str
    source_id: str
    nominal_srate: float
    labels: list[str]
    timestamps: np.ndarray = field(repr=False)
    values: np.ndarray = field(repr=False)

    @property
    def file_name(self) -> str:
        return re.sub(r"[^-\w.]", "_", self.name) + ".csv"

    def write_csv(self, folder: Path) -> Path:
        """`lsl_time` then one column per channel label."""
        path = folder / self.file_name
        with open(path, "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(["lsl_time", *self.labels])
            writer.writerows([repr(float(t)), *map(float, row)] for t, row in zip(self.timestamps, self.values))
        return path

    def describe(self) -> dict:
        return {
            "name": self.name, "type": self.type, "source_id": self.source_id, "nominal_srate": self.nominal_srate,
            "labels": self.labels, "samples": len(self.timestamps), "file": self.file_name,
        }


def predicate(query: Mapping[str, str]) -> str:
    """The LSL (XPath) predicate of a stream query: `{name: X, type: Y}` -> `name='X' and type='Y'`."""
    unknown = set(query) - set(QUERY_KEYS)
    if not query or unknown:
        raise BlendbenchError(f"physio stream {dict(query)} is not allowed: name it by one or more of {', '.join(QUERY_KEYS)}")
    return " and ".join(f"{key}='{value}'" for key, value in query.items())


def channel_labels(info) -> list[str]:
    """The stream's channel labels, or ch0, ch1, ... where it has none."""
    labels = info.get_channel_labels() or []
    if len(labels) != info.channel_count():
        labels = [None] * info.channel_count()
    return [label or f"ch{i}" for i, label in enumerate(labels)]


def open_inlet(query: Mapping[str, str], timeout_s: float):
    """An inlet on the one stream `query` names, clock-synchronised to this machine."""
    import pylsl

    found = pylsl.resolve_bypred(predicate(query), 1, timeout_s)
    if not found:
        raise BlendbenchError(
            f"no LSL stream with {predicate(query)} found within {timeout_s:g} s: is the sensor's LSL app running "
            "(or blendbench-physio-sim)? `blendbench-study streams` lists the streams in reach"
        )
    _refuse_ambiguous(query, found + pylsl.resolve_bypred(predicate(query), 2, min(0.5, timeout_s)))
    if found[0].channel_format() == pylsl.cf_string:
        raise BlendbenchError(f"LSL stream {found[0].name()!r} carries text: physiology streams must be numeric")
    inlet = pylsl.StreamInlet(found[0], processing_flags=pylsl.proc_clocksync)
    inlet.open_stream(timeout=timeout_s)
    return inlet


def _refuse_ambiguous(query: Mapping[str, str], found) -> None:
    """One line listing the candidates when more than one stream matches `query` (recording one of them would be a guess)."""
    streams = {info.uid(): info for info in found}
    if len(streams) > 1:
        candidates = "; ".join(f"name={i.name()!r} type={i.type()!r} source_id={i.source_id()!r} host={i.hostname()}"
                               for i in streams.values())
        raise BlendbenchError(
            f"physio stream {dict(query)} is ambiguous: {len(streams)} LSL streams match ({candidates}); "
            "name the one to record by more properties, e.g. add its source_id"
        )


class _Reader(threading.Thread):
    """Pulls one inlet's samples until told to stop."""

    def __init__(self, inlet, info):
        super().__init__(daemon=True)
        self.inlet = inlet
        self.info = info
        self.stopping = threading.Event()
        self.timestamps: list[float] = []
        self.samples: list[list[float]] = []

    def run(self) -> None:
        while not self.stopping.is_set():
            self._pull(timeout=0.05)
        self._pull(timeout=0.0)  # what arrived before stop()

    def _pull(self, timeout: float) -> None:
        samples, timestamps = self.inlet.pull_chunk(timeout=timeout)
        self.samples += samples
        self.timestamps += timestamps


class PhysioRecorder:
    """Records the named LSL streams between `start()` and `stop()`; one recorder serves a whole session."""

    def __init__(self, queries: Sequence[Mapping[str, str]], resolve_timeout_s: float = 5.0):
        self.inlets = [open_inlet(q, resolve_timeout_s) for q in queries]
        self.infos = [inlet.info(timeout=resolve_timeout_s) for inlet in self.inlets]  # with the channel labels
        self._readers: list[_Reader] = []

    def start(self) -> None:
        for inlet in self.inlets:
            inlet.flush()  # drop what queued up since the last trial
        self._readers = [_Reader(inlet, info) for inlet, info in zip(self.inlets, self.infos)]
        for reader in self._readers:
            reader.start()

    def stop(self) -> list[StreamRecording]:
        for reader in self._readers:
            reader.stopping.set()
        for reader in self._readers:
            reader.join()
        return [_recording(r) for r in self._readers]

    def close(self) -> None:
        for inlet in self.inlets:
            inlet.close_stream()


def _recording(reader: _Reader) -> StreamRecording:
    info = reader.info
    channels = info.channel_count()
    return StreamRecording(
        name=info.name(),
        type=info.type(),
        source_id=info.source_id(),
        nominal_srate=info.nominal_srate(),
        labels=channel_labels(info),
        timestamps=np.asarray(reader.timestamps, dtype=np.float64),
        values=np.asarray(reader.samples, dtype=np.float64).reshape(-1, channels),
    )


def read_csv(path: Path) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """A stream file `write_csv` wrote: (lsl timestamps, {channel label: values}); a broken one is a one-line error."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
        header, data = rows[0], np.array(rows[1:], dtype=np.float64).reshape(-1, len(rows[0]))
    except (OSError, UnicodeDecodeError, IndexError, ValueError) as err:
        raise BlendbenchError(f"physiology file {path} is not the CSV blendbench writes (lsl_time, then one number per "
                              f"channel a row): {err.strerror if isinstance(err, OSError) else err}") from None
    return data[:, 0], {label: data[:, i + 1] for i, label in enumerate(header[1:])}
