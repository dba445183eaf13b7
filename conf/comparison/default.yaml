# The default comparison: every built-in arbitrator, the paper's three Aβ levels.
conditions:
  - {name: bl}
  - {name: ai}
  - {name: hoai}
  - {name: abeta, beta: 0.3}
  - {name: abeta, beta: 0.5}
  - {name: abeta, beta: 0.7}
  - {name: qblend, alpha: "${alpha}"}
