# The paper's Table I conditions (Singh & Heard 2023) and the field's newer ones, for experiments/novice_table1.py:
# BL, AI, HoAI, A0.3, A0.5, A0.7, Reddy's qblend (at the top-level alpha), IDA and adaptive β (their defaults).
conditions:
  - {name: bl}
  - {name: ai}
  - {name: hoai}
  - {name: abeta, beta: 0.3}
  - {name: abeta, beta: 0.5}
  - {name: abeta, beta: 0.7}
  - {name: qblend, alpha: "${alpha}"}
  - {name: ida}
  - {name: adaptive}
