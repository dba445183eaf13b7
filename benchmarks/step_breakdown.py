"""Where a batched shared-control step's time goes: eval_speed.py's (c), phase by phase.

    python benchmarks/step_breakdown.py [--episodes 40] [--lanes 16] [--reps 3]

Flies eval_speed.py's condition (abeta β=0.5, laggy pilot, shipped paper copilot)
with `run_episodes_batched`'s loop written out and a `perf_counter` around each
phase, the core's step and the lander step opened up into theirs (the same
functions they call). Prints µs per env step for each phase (median over the
repetitions, one core); the timers themselves add about 0.1 µs a phase a call.
"""

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import statistics  # noqa: E402
from collections import defaultdict  # noqa: E402
from time import perf_counter  # noqa: E402

import numpy as np  # noqa: E402

from blendbench.actions import check_actions  # noqa: E402
from blendbench.arbitrators import make_arbitrator  # noqa: E402
from blendbench.arbitrators.base import check_q_values  # noqa: E402
from blendbench.copilots.ddqn.copilot import Copilot  # noqa: E402
from blendbench.envs.core import SharedControlCore  # noqa: E402
from blendbench.envs.lander_step import POSITION_ITERATIONS, TIME_STEP, VELOCITY_ITERATIONS, _state, fire_engines  # noqa: E402
from blendbench.envs.shared_control import SharedLunarLander  # noqa: E402
from blendbench.evaluation.recording import LaneRecorder  # noqa: E402
from blendbench.pilots import make_pilot  # noqa: E402
from blendbench.seeding import PILOT_STREAM, child_seed, episode_seeds  # noqa: E402

ARBITRATOR = {"name": "abeta", "beta": 0.5}
PILOT = {"name": "laggy", "base": "optimal", "lag_prob": 0.8}


def fly(copilot, seeds, lanes: int) -> tuple[dict[str, float], int]:
    """Seconds spent in each phase, and the env steps flown."""
    spent = defaultdict(float)
    n = min(lanes, len(seeds))
    envs = [SharedLunarLander(make_arbitrator(ARBITRATOR)) for _ in range(n)]
    core = SharedControlCore.join([e.core for e in envs])
    pilots = [make_pilot(PILOT) for _ in range(n)]
    pending, steps = list(seeds)[::-1], 0
    recorder = LaneRecorder(n, core.task.obs_size, core.task.continuous)

    def start(lane):
        t = perf_counter()
        seed = pending.pop()
        obs, _ = core.reset(lane, seed)
        pilots[lane].start_episode(child_seed(seed, PILOT_STREAM))
        recorder.start(lane, seed, obs)
        spent["resets"] += perf_counter() - t

    for lane in range(n):
        start(lane)
    active = list(range(n))
    while active:
        t0 = perf_counter()
        states = core.states[active]
        a_h = type(pilots[0]).act_batch([pilots[i] for i in active], states)
        t1 = perf_counter()
        q = copilot.q_values_batch(core.copilot_observations(a_h, active))
        a_r = q.argmax(axis=1)
        t2 = perf_counter()
        h, r = check_actions("pilot", a_h), check_actions("copilot", a_r)
        qq = check_q_values(core.rule, q, len(active))
        executed, sources = core.rule.decide_batch([core.arbitrators[i] for i in active], h, r, qq)
        executed = np.asarray(executed).tolist()
        landers = [core.landers[i] for i in active]
        t3 = perf_counter()
        fuels = []
        for env, action in zip(landers, executed):
            m_power, direction, s_power = env.engines(action)
            fire_engines(env, m_power, direction, s_power)
            fuels.append(env.fuel(action, m_power, s_power))
        t4 = perf_counter()
        for env in landers:
            env.world.Step(TIME_STEP, VELOCITY_ITERATIONS, POSITION_ITERATIONS)
        t5 = perf_counter()
        rows = [_state(env) for env in landers]
        t6 = perf_counter()
        obs = np.array(rows, dtype=np.float32)
        core.states[active] = obs
        core.last_pilot_actions[active] = h
        t7 = perf_counter()
        results = [env.end_of_step(row, fuel) for env, row, fuel in zip(landers, obs.tolist(), fuels)]
        t8 = perf_counter()
        rewards, terminated, truncated, infos = zip(*results)
        recorder.record(active, a_h, a_r, executed, sources, rewards, q, obs)
        ended = [(j, lane) for j, lane in enumerate(active) if terminated[j] or truncated[j]]
        for j, lane in ended:
            recorder.finish(lane, envs[lane], infos[j])
        steps += len(active)
        t9 = perf_counter()
        for _, lane in ended:
            if pending:
                start(lane)
            else:
                active.remove(lane)
        for name, a, b in [("pilots", t0, t1), ("copilot (view + forward + argmax)", t1, t2), ("checks + arbitration", t2, t3),
                           ("engines (impulses)", t3, t4), ("Box2D world step", t4, t5), ("reading Box2D's state, observation", t5, t6),
                           ("float32 rounding, core's state", t6, t7), ("reward and outcome", t7, t8), ("recording, finishing episodes", t8, t9)]:
            spent[name] += b - a
    return spent, steps


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reps", type=int, default=3)
    parser.add_argument("--episodes", type=int, default=40)
    parser.add_argument("--lanes", type=int, default=16)
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    copilot, seeds = Copilot.load(None), episode_seeds(0, args.episodes)
    per_rep = defaultdict(list)
    for _ in range(args.reps):
        t = perf_counter()
        spent, steps = fly(copilot, seeds, args.lanes)
        per_rep["total (wall)"].append((perf_counter() - t) / steps * 1e6)
        for name, seconds in spent.items():
            per_rep[name].append(seconds / steps * 1e6)
    for name, values in sorted(per_rep.items(), key=lambda kv: -statistics.median(kv[1])):
        print(f"{statistics.median(values):7.2f} µs  {name}")


if __name__ == "__main__":
    main()
