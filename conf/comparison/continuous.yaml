# The continuous tasks' comparison: every arbitrator of continuous commands, Aβ and linear blending at three levels.
conditions:
  - {name: bl}
  - {name: ai}
  - {name: hoai}
  - {name: abeta, beta: 0.3}
  - {name: abeta, beta: 0.5}
  - {name: abeta, beta: 0.7}
  - {name: blend, beta: 0.3}
  - {name: blend, beta: 0.5}
  - {name: blend, beta: 0.7}
