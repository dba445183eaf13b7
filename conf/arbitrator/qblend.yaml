# Reddy et al.'s Q-value blending with tolerance α (the top-level key `alpha`).
# Keeps a_h when Q'(a_h) >= (1 - α) max Q', else the closest acceptable action.
name: qblend
alpha: ${alpha}
