# Linear policy blending (Dragan & Srinivasa 2013), continuous tasks only: a = (1 - β)·a_h + β·a_r.
# β is the top-level key `beta`, as Aβ's (blendbench env=lunarlander_continuous +arbitrator=blend beta=0.5).
name: blend
beta: ${beta}
