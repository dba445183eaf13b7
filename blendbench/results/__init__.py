"""What a run leaves behind: the per-episode records, their Parquet store, the leaderboard CSV, the output checks.

| module | what |
|---|---|
| `records` | one flat row per episode: the schema every summary and comparison reads |
| `setting_columns` | every setting of a condition as a column of its own, and a condition read back from its text |
| `episode_store` | the records as Parquet files beside the leaderboard; `read_records`, the newest per condition |
| `leaderboard` | one CSV row per condition, upserted atomically under a lock |
| `output_checks` | every file a run will write checked writable before the first episode |
"""


def __getattr__(name: str):
    """`blendbench.results.read_records` (`episode_store.read_records`), imported when first asked for: pyarrow loads only then."""
    if name == "read_records":
        from blendbench.results.episode_store import read_records

        return read_records
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
