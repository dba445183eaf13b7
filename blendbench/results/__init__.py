"""What a run leaves behind: the per-episode records, their Parquet store, the leaderboard CSV, the output checks.

| module | what |
|---|---|
| `records` | one flat row per episode: the schema every summary and comparison reads |
| `episode_store` | the records as Parquet files beside the leaderboard |
| `leaderboard` | one CSV row per condition, upserted atomically under a lock |
| `output_checks` | every file a run will write checked writable before the first episode |
"""
