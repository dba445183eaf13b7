"""The statistics: pure functions of arrays and records, no files.

| module | what |
|---|---|
| `intervals` | Wilson intervals for rates, the percentile bootstrap for continuous metrics |
| `paired` | paired comparisons of two conditions flown on the same episode seeds, and the verdict beside each interval |
| `pooling` | a condition's seeds pooled into one estimate |
| `across_copilots` | aggregates over copilot training runs (rliable's IQM, probability of improvement) |
"""
