# Reddy et al.'s noop pilot: never gives any input (action 0).
name: noop
