"""Whether the keyboard window keeps real time: the flight's time (frames / fps) against the wall clock.

A person must fly at the env's 50 FPS, as in the paper. On a loaded machine the
window may draw slower than that (a 12.5 s episode taking 31 s is 40% of real
time), which changes the task. `RealTimeMeter` stamps every frame, and at the
end of each episode says how far behind it fell; the study writes its numbers
into the trial's recording, and the pilot warns when an episode ran below
`WARN_BELOW` of real time.
"""

from __future__ import annotations

import sys
import time

WARN_BELOW = 0.9  # an episode below 90% of real time is reported


class RealTimeMeter:
    """Frame stamps of the current episode and the real-time ratio of every finished one."""

    def __init__(self, fps: float):
        self.fps = fps
        self.ratios: list[float] = []
        self._stamps: list[float] = []

    def frame(self) -> None:
        """Stamp a frame (after its wait for the frame time)."""
        self._stamps.append(time.perf_counter())

    def finish(self, episode: int) -> float | None:
        """Close the episode's stamps: its ratio (None for fewer than 2 frames), warned about if it fell behind."""
        stamps, self._stamps = self._stamps, []
        if len(stamps) < 2:
            return None
        flight = (len(stamps) - 1) / self.fps
        elapsed = stamps[-1] - stamps[0]
        ratio = min(1.0, flight / elapsed) if elapsed > 0 else 1.0
        self.ratios.append(round(ratio, 3))
        if ratio < WARN_BELOW:
            print(f"warning: the keyboard window fell behind real time in episode {episode}: {flight:.1f} s of flight took "
                  f"{elapsed:.1f} s ({ratio:.0%} of real time); close other programs or lower pilot.scale", file=sys.stderr)
        return ratio

    def describe(self) -> dict:
        """For the recording: the frame rate asked for, each episode's ratio, and how many fell behind."""
        return {"fps": self.fps, "real_time_ratio": list(self.ratios), "behind": sum(r < WARN_BELOW for r in self.ratios),
                "warn_below": WARN_BELOW}
