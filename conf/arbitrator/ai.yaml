# AI, solo AI (the paper's Eq. 5): a = a_r
name: ai
