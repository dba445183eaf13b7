# Aβ, probabilistic blending (the paper's Eq. 7): a = a_r with probability β, else a_h.
# β is the top-level key `beta` (blendbench +arbitrator=abeta beta=0.7).
name: abeta
beta: ${beta}
