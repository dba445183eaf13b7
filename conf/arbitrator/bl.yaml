# BL, solo human (the paper's Eq. 4): a = a_h
name: bl
