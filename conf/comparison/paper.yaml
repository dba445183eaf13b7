# The paper's conditions (Singh & Heard 2023, Table I) and Reddy's qblend at the top-level `alpha`
# (blendbench-publish sets it to the pilot's best α): the conditions published for every copilot training seed.
conditions:
  - {name: bl}
  - {name: ai}
  - {name: hoai}
  - {name: abeta, beta: 0.3}
  - {name: abeta, beta: 0.5}
  - {name: abeta, beta: 0.7}
  - {name: qblend, alpha: "${alpha}"}
