# A person at the keyboard (blendbench-study run): UP main engine, LEFT/RIGHT steer, no key = no input (action 0).
# On a continuous task: UP main +1 (else 0), LEFT lateral -1, RIGHT +1; no key = (0, 0).
# A pygame window shows the lander in real time; Esc or closing the window stops the session.
name: keyboard
fps: 50        # frames (= env steps) per second: the env's 50 FPS is real time
scale: 1.0     # window size relative to gymnasium's 600x400
outcome_s: 2.0     # how long each episode's outcome (crashed, landed, on the pad, time up) stays on screen
countdown_s: 3.0   # the countdown before each episode after the first
