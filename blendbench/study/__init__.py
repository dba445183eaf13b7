"""The paper's human study (Singh & Heard 2023, §III.B.3): protocol, recording, NASA-TLX, physiology, analysis.

| module | what |
|---|---|
| `protocol` | the trials of a participant, counterbalanced by `latin_square` |
| `session` | flying a participant's trials, resuming where the last session stopped (`state`) |
| `recording` | every step of a trial as a Minari dataset, with wall-clock and LSL times |
| `tlx` | NASA-TLX after a trial |
| `physio`, `physio_sim` | recording Lab Streaming Layer streams; a synthetic one to try it with |
| `study_data`, `analysis`, `report`, `figures` | a study folder -> Tables I-III, tests, figures |
| `cloning` | training the `cloned` pilot on recorded trials |
| `blendbench.cli.study` | `blendbench-study run / analyze / clone / streams` |

How to run a study: docs/study.md. The heavy libraries (pygame, pylsl, minari,
scipy, pandas, matplotlib: the `study` extra) load only where they are used.
"""
