# HoAI, human override (the paper's Eq. 6): a = a_r if a_h is 0 (no input), else a_h
name: hoai
