# No recording. `logger=rerun` records every episode for the Rerun viewer (docs/viewer.md).
name: none
