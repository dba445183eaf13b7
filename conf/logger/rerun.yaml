# Record every episode for the Rerun viewer (docs/viewer.md); open the file with `blendbench-view PATH`.
#   blendbench +arbitrator=abeta beta=0.5 logger=rerun logger.path=runs/abeta.rrd
name: rerun
sink: file      # file: write `path` | spawn: start a viewer and stream to it | connect: stream to the viewer at `url`
# One file per run: the run's output dir is Hydra's, one per job in a multirun.
# A path of your own is relative to where the command runs; in a multirun give each job its own,
# e.g. logger.path='runs/sweep_${hydra:job.num}.rrd' (single quotes keep the shell off the $).
path: ${hydra:runtime.output_dir}/episodes.rrd   # sink=file: the recording (default: in the run's Hydra folder)
url: rerun+http://127.0.0.1:9876/proxy          # sink=connect: the viewer streamed to
