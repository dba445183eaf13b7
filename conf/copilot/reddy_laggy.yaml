# Reddy et al.'s copilot trained with the laggy pilot in the loop (blendbench-train agent=reddy_laggy, docs/reddy.md): conf/copilot/reddy.yaml's
# settings under a fixed name. It stays a file of its own because `copilot=reddy_laggy` flies that copilot beside any pilot
# (docs/reddy.md: `blendbench copilot=reddy_laggy pilot=noisy ...`), where copilot=reddy would pick the flying pilot's own.
#   blendbench copilot=reddy_laggy pilot=laggy +arbitrator=qblend alpha=...
defaults:
  - reddy
  - _self_
name: reddy_laggy
