"""`blendbench-publish`'s and `blendbench-compare`'s work: the published sweeps, and the README of a folder of task boards, section by section.

| module | what |
|---|---|
| `sweeps` | the published sweeps: Hydra multiruns of `blendbench`, one subprocess each |
| `sections` | the README's sections in order (`LANDER_SECTIONS`) and `render` |
| `lander` | the discrete lander's board as its sections read it (built once; writes its paired CSV) |
| `intro`, `h1`, `paired_table`, `pilot_tables`, `copilot_spread`, `anchor`, `reddy_alpha`, `reddy_cross`, `novice_table1` | one section each |
| `other_tasks` | every other task's part (its paired table, its tables by pilot) |
| `comparisons` | the paired CSVs' rows: each condition against both baselines, Holm-corrected |
| `reddy_seeds` | Reddy's tables across the copilots' training seeds |
| `markdown`, `scope`, `plots` | the one markdown-table writer and its cells; a table's scope in words; the β plots |
| `selection` | picking and labelling the published conditions in the records |
| `compare`, `html` | `blendbench-compare`: the render with other baselines, its paired sections, the HTML report |
| `publish` | the old import path of `blendbench-publish` (`main`, `render`), kept for one release |

Adding a results table: a section module (a function of `lander.LanderBoard` that returns its lines) and its line in
`sections.LANDER_SECTIONS`.
"""
