"""`blendbench-physio-sim`: publish a synthetic physiological LSL stream, so anyone can try the pipeline without a sensor.

Three channels, like a chest strap's summary stream: HR (heart rate, beats/min),
HRV (heart-rate variability, ms), RR (respiration rate, breaths/min). Each is a
seeded Ornstein-Uhlenbeck process around a resting value (80 bpm, 50 ms, 17 /min:
the middle of the paper's Table III). The numbers mean nothing about anybody.
"""

from __future__ import annotations

import argparse
import threading
import time

import numpy as np

CHANNELS = ("HR", "HRV", "RR")
UNITS = ("bpm", "ms", "breaths/min")
MEANS = np.array([80.0, 50.0, 17.0])
SPREADS = np.array([8.0, 10.0, 3.0])  # stationary standard deviations
TIME_CONSTANT_S = 20.0


def synthetic_samples(rate: float, seed: int):
    """An endless iterator of [HR, HRV, RR] samples at `rate` Hz."""
    rng = np.random.default_rng(seed)
    keep = np.exp(-1.0 / (rate * TIME_CONSTANT_S))
    value = MEANS.copy()
    while True:
        value = MEANS + keep * (value - MEANS) + np.sqrt(1 - keep**2) * SPREADS * rng.standard_normal(3)
        yield value


def publish(name: str = "blendbench-physio-sim", rate: float = 1.0, seconds: float | None = None, seed: int = 0,
            stop: threading.Event | None = None) -> None:
    """Push samples at `rate` Hz for `seconds` (None: until `stop` is set or the process ends)."""
    import pylsl

    info = pylsl.StreamInfo(name, "Physio", len(CHANNELS), rate, pylsl.cf_float32, f"{name}-{seed}")
    info.set_channel_labels(list(CHANNELS))
    info.set_channel_units(list(UNITS))
    info.desc().append_child_value("manufacturer", "blendbench (synthetic)")
    outlet = pylsl.StreamOutlet(info)
    stop = stop or threading.Event()
    start, sent = time.perf_counter(), 0
    for sample in synthetic_samples(rate, seed):
        if stop.is_set() or (seconds is not None and sent >= seconds * rate):
            break
        outlet.push_sample(sample.tolist())
        sent += 1
        stop.wait(max(0.0, start + sent / rate - time.perf_counter()))


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(
        prog="blendbench-physio-sim", description=__doc__.splitlines()[0], formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="common command lines:\n"
        "  blendbench-physio-sim                        HR, HRV and RR once a second until Ctrl-C\n"
        "  blendbench-physio-sim --seconds 60 --rate 4  a minute at 4 samples a second\n"
        "  blendbench-physio-sim &                      in the background, then a session that records it (docs/study.md):\n"
        "  blendbench-study run participant=S01 pilot=laggy 'physio.streams=[{name: blendbench-physio-sim}]'",
    )
    parser.add_argument("--name", default="blendbench-physio-sim", help="the LSL stream name (default: %(default)s)")
    parser.add_argument("--rate", type=float, default=1.0, help="samples per second (default: %(default)s, a chest strap's summary rate)")
    parser.add_argument("--seconds", type=float, default=None, help="stop after this long (default: run until Ctrl-C)")
    parser.add_argument("--seed", type=int, default=0, help="fixes the three processes' noise (default: %(default)s)")
    args = parser.parse_args(argv)
    if args.rate <= 0:
        parser.error(f"--rate {args.rate:g} is not allowed: it must be > 0")
    print(f"publishing LSL stream {args.name!r} (type Physio; HR, HRV, RR) at {args.rate:g} Hz; Ctrl-C stops", flush=True)
    try:
        publish(args.name, args.rate, args.seconds, args.seed)
    except KeyboardInterrupt:
        pass
