"""`blendbench-publish`: the published boards, their tables, paired comparisons, plots and the generated README.

`publish` runs the sweeps and renders; the other modules are its sections and
the selection of conditions from the records.
"""
