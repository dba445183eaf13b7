"""The run: a condition built once, its episodes flown one at a time or batched over lanes, their metrics."""
