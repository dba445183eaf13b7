"""# Lunar Lander with a random landing pad (`blendbench/LunarLander-v0`)

gymnasium's Box2D Lunar Lander, changed as the shared-autonomy papers describe
(Reddy et al. 2018; Singh & Heard 2023). The world, the lander's bodies, the
reset and the rendering are gymnasium's; the step is blendbench's own
(`lander_step.py`, batched over landers), held bit-identical to gymnasium's
continuous-mode step by `tests/test_lander_equivalence.py`.

| | |
|---|---|
| Creation | `gymnasium.make("blendbench/LunarLander-v0", flat=False, throttle=0.75)` |
| Actions | `Discrete(6)`: `a = 3*main + steer`, main in {0 off, 1 on}, steer in {0 none, 1 left, 2 right} |
| Observation | `Box(9)`: gymnasium's 8 values, then the pad's normalised x |
| Episode end | crash or out of bounds, coming to rest, or `max_steps` (1000, truncation) |
| Outcomes | `info["outcome"]` at the end: `crash`, `success` (came to rest), `timeout`; `info["on_pad"]` |

**Actions.** Action 0 is "no input": both engines off, which the paper's HoAI
arbitrator reads as "the human suggests nothing". The engines are driven as in
Reddy's code, as gymnasium's continuous mode drives them with a fixed throttle
magnitude (0.75: main engine at 87.5% power, side engines at 75%). Steer 1 fires
the left orientation engine (gymnasium's discrete action 1), steer 2 the right one.

**Landing pad.** Each episode the pad sits on one of the 9 inner terrain chunks,
drawn from the env's seeded RNG (Reddy drew it from numpy's global RNG), and the
ground under the pad and one chunk either side is flat. `reset(seed=s)`
reproduces terrain, pad and the initial push exactly. The pad's x takes the
values (2k - 10)/10, k = 1..9, i.e. -0.8, -0.6, ..., 0.8.

**Reward** (the paper's Equation 2 as shaping, gymnasium's engine costs):
`shaping = -100*sqrt((x - pad_x)^2 + y^2) - 100*|v| - 100*|angle| + 10*leg_l + 10*leg_r`,
`r = shaping - previous shaping - 0.3*main_power - 0.03*side_power`. The last
step's reward is replaced by -100 on a crash or leaving the screen and by +100 on
coming to rest anywhere (as in gymnasium; Reddy's code gives +100 only when the
episode ends with the lander's x between the flags, and keeps the step's reward
elsewhere; `scoring=yoneda` gives +1000 at rest on the pad and no bonus at rest
elsewhere). A timeout is neither.

**Where it departs from gymnasium's code** (each pinned by a test in
`tests/test_lander_equivalence.py`, each kept because changing it would move
published numbers without a republish; docs/tasks.md):

- *The terrain's left edge.* gymnasium smooths the first vertex's height with
  `height[-1]`, the last random height, wrapping round from the right edge;
  blendbench repeats `height[0]` there instead. Every other vertex is smoothed as
  gymnasium's; only the leftmost chunk's slope differs.
- *A crash on the step the lander comes to rest* is a crash here (-100, outcome
  `crash`); gymnasium's later `if not awake` turns it into +100. A crash that
  falls asleep is still a crash; which of two `if`s runs last is not a rule.
- *The observation under the reward.* `|x| >= 1` and the shaping are computed
  from the float32 observation the agents see; gymnasium computes both from
  doubles before rounding. A step's reward differs from gymnasium's by at most
  4.1e-5 on the tests' flights, and an x within float32 rounding of ±1 counts
  as off screen one step sooner.

**Training variant** (`flat=True`, the paper's Fig. 3): flat ground, and the
distance term is -100*|y|, so a copilot learns to land anywhere.
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces
from gymnasium.envs.box2d.lunar_lander import LEG_DOWN, SCALE, VIEWPORT_H, VIEWPORT_W, LunarLander
from Box2D.b2 import edgeShape

from blendbench.actions import COMMAND_SIZE, N_ACTIONS, NO_INPUT, check_commands, is_action, split_action  # noqa: F401  (re-exported)
from blendbench.envs.lander_step import DIRECTION_OF, DispersionStream, shaping, step_landers
from blendbench.errors import BlendbenchError
from blendbench.settings import FLAG, number_in, one_of, whole_in

CHUNKS = 11
PAD_CHUNKS = tuple(range(1, CHUNKS - 1))  # the 9 inner chunks
OUTCOMES = ("crash", "success", "timeout")
# the end rewards (crash, success) of each scoring: blendbench's (gymnasium's and Reddy's +-100) and the
# diffusion-copilot papers' (+1000 for success; Yoneda et al. 2023, McMahan et al. 2024): lunar-reacher.md
END_REWARDS = {"blendbench": (-100.0, 100.0), "yoneda": (-100.0, 1000.0)}

_W = VIEWPORT_W / SCALE
_H = VIEWPORT_H / SCALE


def pad_x_of_chunk(chunk: int) -> float:
    """The normalised x of a pad centred on terrain chunk `chunk`."""
    return (2 * chunk - (CHUNKS - 1)) / (CHUNKS - 1)


class BlendLunarLander(LunarLander):
    """gymnasium's Lunar Lander with 6 actions, a random pad and the paper's reward."""

    metadata = {"render_modes": ["human", "rgb_array"], "render_fps": 50}
    SETTINGS = {  # an env config's lander settings (conf/env/*.yaml): their types and ranges (settings.py)
        "flat": FLAG,
        "throttle": number_in(0.5, 1.0, open_low=True, why="(the side engines fire above 0.5)"),
        "max_steps": whole_in(1),
        "scoring": one_of(*END_REWARDS),
    }
    DISCRETE_SETTINGS = ("throttle",)  # the engines' magnitude of the 6 actions: a continuous command sets its own

    def __init__(
        self,
        render_mode: str | None = None,
        flat: bool = False,
        throttle: float = 0.75,
        max_steps: int = 1000,
        continuous: bool = False,
        scoring: str = "blendbench",
    ):
        given = {"flat": flat, "throttle": throttle, "max_steps": max_steps, "scoring": scoring}
        flat, throttle, max_steps, scoring = (self.SETTINGS[k].check(k, v) for k, v in given.items())
        super().__init__(render_mode=render_mode, continuous=True)
        self.flat = flat
        self.throttle = throttle
        self.max_steps = max_steps
        self.continuous_actions = continuous  # (gymnasium's own `continuous` stays True: its reset steps in continuous mode)
        self.scoring = scoring
        self.crash_reward, self.success_reward = END_REWARDS[scoring]
        low = np.append(self.observation_space.low[:8], [b[0] for b in self.GOAL_BOUNDS]).astype(np.float32)
        high = np.append(self.observation_space.high[:8], [b[1] for b in self.GOAL_BOUNDS]).astype(np.float32)
        self.observation_space = spaces.Box(low, high, dtype=np.float32)
        self.action_space = spaces.Box(-1.0, 1.0, (COMMAND_SIZE,), dtype=np.float32) if continuous else spaces.Discrete(N_ACTIONS)
        self.main_power = (throttle + 1.0) * 0.5  # gymnasium's 0.5..1.0 throttle map
        self.side_power = throttle
        self.fuel_cost = [0.30 * self.main_power * (a // 3) + 0.03 * self.side_power * (a % 3 != 0) for a in range(N_ACTIONS)]
        # the engines of each discrete action: (main power, side direction -1 left / +1 right / 0, side power)
        self.engines_of = [(self.main_power * (a // 3), DIRECTION_OF[a], self.side_power * (a % 3 != 0)) for a in range(N_ACTIONS)]
        self._in_reset = False
        self.pad_chunk = CHUNKS // 2
        self.pad_x = 0.0
        self.steps = 0
        self.last_shaping = 0.0  # the previous step's Eq. 2 potential
        self.dispersion: DispersionStream | None = None

    # -- reset ------------------------------------------------------------------

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        if self.dispersion is not None:
            self.dispersion.sync()  # an unseeded reset draws on from the same generator
        self._in_reset = True  # gymnasium's reset ends with a step of its own
        try:
            state, _ = super().reset(seed=seed, options=options)
        finally:
            self._in_reset = False
        self.pad_chunk = int(self.np_random.choice(PAD_CHUNKS))
        self.pad_x = pad_x_of_chunk(self.pad_chunk)
        self._build_terrain()
        self.steps = 0
        self._draw_goal()
        obs = np.append(state, np.array(self.goal_obs, dtype=np.float32))
        self.last_shaping = self.shaping(*obs.tolist())
        self.dispersion = DispersionStream(self.np_random)
        return obs, self.goal_info()

    # -- the goal (a subclass with another goal overrides these) ---------------

    GOAL_NAMES: tuple[str, ...] = ("pad_x",)  # the observation's values after gymnasium's 8
    GOAL_BOUNDS: tuple[tuple[float, float], ...] = ((-1.0, 1.0),)  # their observation-space bounds

    def _draw_goal(self) -> None:
        """Draw the episode's goal from `np_random`, after the terrain (the pad is the lander's goal: drawn already)."""
        self.goal_obs = (self.pad_x,)

    def goal_info(self) -> dict:
        return {"pad_x": self.pad_x}

    def shaping(self, x, y, vx, vy, angle, spin, leg_l, leg_r, pad_x) -> float:
        """The potential of an observation's values (the paper's Eq. 2)."""
        return shaping(self.flat, x, y, vx, vy, angle, leg_l, leg_r, pad_x)

    def shaped_reward(self, row: list[float], fuel: float) -> float:
        """The step's reward before its end: the change in the potential, minus the engines' cost; counts the step."""
        potential = self.shaping(*row)
        reward = potential - self.last_shaping - fuel
        self.last_shaping = potential
        self.steps += 1
        return reward

    def end_of_step(self, row: list[float], fuel: float):
        """`(reward, terminated, truncated, info)` of a step that reached the observation `row` at engine cost `fuel`."""
        reward = self.shaped_reward(row, fuel)
        crashed = self.game_over or abs(row[0]) >= 1.0
        if crashed:
            return self.crash_reward, True, False, {"outcome": "crash", "on_pad": False}
        if not self.lander.awake:
            on_pad = self.over_pad()
            end = self.success_reward if on_pad or self.scoring == "blendbench" else reward  # yoneda: the bonus on the pad only
            return end, True, False, {"outcome": "success", "on_pad": on_pad}
        if self.steps >= self.max_steps:
            return reward, False, True, {"outcome": "timeout", "on_pad": False}
        return reward, False, False, {}

    def _terrain_heights(self) -> np.ndarray:
        if self.flat:
            return np.full(CHUNKS + 1, _H / 4)
        height = self.np_random.uniform(0, _H / 2, size=(CHUNKS + 1,))
        k = self.pad_chunk
        height[max(k - 2, 0) : k + 3] = _H / 4
        padded = np.concatenate([height[:1], height])  # no wrap-around at the left edge (gymnasium wraps: the module docstring)
        return (padded[:-2] + padded[1:-1] + padded[2:]) * 0.33

    def _build_terrain(self) -> None:
        """Replace gymnasium's centred-pad terrain with one around `pad_chunk`."""
        self.world.DestroyBody(self.moon)
        chunk_x = [_W / (CHUNKS - 1) * i for i in range(CHUNKS)]
        smooth_y = self._terrain_heights()
        self.helipad_x1 = chunk_x[self.pad_chunk - 1]
        self.helipad_x2 = chunk_x[self.pad_chunk + 1]
        self.helipad_y = _H / 4
        self.moon = self.world.CreateStaticBody(shapes=edgeShape(vertices=[(0, 0), (_W, 0)]))
        self.sky_polys = []
        for i in range(CHUNKS - 1):
            p1 = (chunk_x[i], smooth_y[i])
            p2 = (chunk_x[i + 1], smooth_y[i + 1])
            self.moon.CreateEdgeFixture(vertices=[p1, p2], density=0, friction=0.1)
            self.sky_polys.append([p1, p2, (p2[0], _H), (p1[0], _H)])
        self.moon.color1 = (0.0, 0.0, 0.0)
        self.moon.color2 = (0.0, 0.0, 0.0)

    def terrain(self) -> np.ndarray:
        """The ground as a (CHUNKS, 2) polyline in normalised observation coordinates."""
        pts = np.array([p[0] for p in self.sky_polys] + [self.sky_polys[-1][1]])
        return np.stack([self.world_to_obs_x(pts[:, 0]), self.world_to_obs_y(pts[:, 1])], axis=1)

    def pad_bounds(self) -> tuple[float, float]:
        """The flags' x in normalised observation coordinates."""
        return float(self.world_to_obs_x(self.helipad_x1)), float(self.world_to_obs_x(self.helipad_x2))

    @staticmethod
    def world_to_obs_x(x):
        return (x - _W / 2) / (_W / 2)

    def world_to_obs_y(self, y):
        return (y - (self.helipad_y + LEG_DOWN / SCALE)) / (_H / 2)

    # -- step -------------------------------------------------------------------

    def continuous_command(self, action: int) -> np.ndarray:
        """The [main, lateral] command gymnasium's continuous mode receives for `action`."""
        main, steer = split_action(action)
        lateral = (0.0, -self.throttle, self.throttle)[steer]
        return np.array([self.throttle if main else -1.0, lateral])

    def engines(self, action) -> tuple[float, float, float]:
        """`(main power, side direction, side power)` of `action`: powers 0 when off; direction -1 left, +1 right.

        A continuous command is read as gymnasium's continuous mode reads it:
        main power (clip(main, 0, 1) + 1)/2 when main > 0; side power clip(|lateral|, 0.5, 1) when |lateral| > 0.5.
        """
        if not self.continuous_actions:
            return self.engines_of[action]
        main, lateral = action
        m_power = (min(main, 1.0) + 1.0) * 0.5 if main > 0.0 else 0.0
        if abs(lateral) > 0.5:
            return m_power, (1.0 if lateral > 0 else -1.0), min(max(abs(lateral), 0.5), 1.0)
        return m_power, 0.0, 0.0

    def fuel(self, action, m_power: float, s_power: float) -> float:
        """The step's engine cost (gymnasium's): 0.30 a unit of main power, 0.03 of side power."""
        return self.fuel_cost[action] if not self.continuous_actions else 0.30 * m_power + 0.03 * s_power

    def step(self, action):
        if self._in_reset:
            return super().step(action)
        if self.continuous_actions:
            action = tuple(check_commands("the", [action])[0].tolist())
        elif not is_action(action):
            raise BlendbenchError(f"action {action!r} is not allowed: actions are integers 0..{N_ACTIONS - 1}")
        else:
            action = int(action)
        obs, rewards, terminated, truncated, infos = step_landers([self], [action])
        return obs[0], rewards[0], terminated[0], truncated[0], infos[0]

    def over_pad(self) -> bool:
        """True when the lander's centre is between the flags."""
        return bool(self.helipad_x1 <= self.lander.position.x <= self.helipad_x2)

