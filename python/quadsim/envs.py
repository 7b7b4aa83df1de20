"""Gymnasium-style environments over quadsim scenarios (docs/python.md).

Vehicle 0 of a scenario flies the caller's actions, each held for a control period
(`ticks_per_step` physics ticks: 10 at 1 kHz is 100 Hz), against the set point of the
scenario's reference. With `gymnasium` installed the environments are `gymnasium.Env`s
with its `Box` spaces; without it (Debian 12 has no package) they keep the same API with
a minimal `Box`.

Observation (17,): position error to the set point (3) [m], velocity (3) [m/s], q_WB
(w, x, y, z) (4), body rates (3) [rad/s], rotor speeds over the hover speed (4).
Reward per step: -dt (|e_p| + 0.1 |v| + 0.05 |w_B| + 0.3 |e_psi|), dt the control period,
and -10 more on the step that ends the episode by a crash.
Terminated: a contact at `crash_speed_m_s` or faster (0: any contact), the set point
more than `arena_m` away, or a divergence.
Truncated: the scenario's duration reached.
"""

import os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _quadsim
from ._paths import ASSET_ROOT

try:  # pragma: no cover - depends on what is installed
    import gymnasium as _gym
    from gymnasium.spaces import Box

    _EnvBase = _gym.Env
except ImportError:
    _EnvBase = object

    class Box:
        """A minimal stand-in for gymnasium.spaces.Box: low, high, shape, dtype,
        sample(), contains()."""

        def __init__(self, low, high, shape: Optional[Tuple[int, ...]] = None, dtype=np.float64,
                     seed: Optional[int] = None):
            self.dtype = np.dtype(dtype)
            shape = tuple(shape) if shape is not None else np.shape(low)
            self.low = np.broadcast_to(np.asarray(low, self.dtype), shape).copy()
            self.high = np.broadcast_to(np.asarray(high, self.dtype), shape).copy()
            self.shape = shape
            self._rng = np.random.default_rng(seed)

        def seed(self, seed: Optional[int] = None) -> None:
            self._rng = np.random.default_rng(seed)

        def sample(self) -> np.ndarray:
            low = np.where(np.isfinite(self.low), self.low, -1.0)
            high = np.where(np.isfinite(self.high), self.high, 1.0)
            return self._rng.uniform(low, high).astype(self.dtype)

        def contains(self, x) -> bool:
            x = np.asarray(x)
            return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

        def __repr__(self) -> str:
            return f"Box({self.low}, {self.high}, {self.shape}, {self.dtype})"


ACTIONS = ("rotor_speeds", "thrust_rates", "control", "pilot")
OBSERVATION_SIZE = 17


ScenarioLike = Union[str, _quadsim.Scenario]  # a Scenario, or a path (relative: under the assets)


def _scenario(scenario: ScenarioLike) -> _quadsim.Scenario:
    if isinstance(scenario, _quadsim.Scenario):
        return scenario
    path = scenario if os.path.exists(scenario) else os.path.join(ASSET_ROOT, scenario)
    return _quadsim.load_scenario(path)


def _spaces(env):
    low, high = env.action_bounds()
    action_space = Box(low, high, dtype=np.float64)
    observation_space = Box(-np.inf, np.inf, shape=(OBSERVATION_SIZE,), dtype=np.float64)
    return action_space, observation_space


class ScenarioEnv(_EnvBase):
    """Any scenario as an environment.

    action: 'rotor_speeds' (4,) [rad/s] in [0, w_max]; 'thrust_rates' (4,) collective
    thrust [N] and body rates p, q, r [rad/s] (a first-order body-rate loop, 0.05 s);
    'control' (4,) U = [T N, tau_phi, tau_theta, tau_psi N m]; or 'pilot', the scenario's
    own controller flying (the action space is [0, 0]^4). Actions are clipped to
    action_space; a wrong shape or a non-finite value raises ValueError.
    crash_speed_m_s: a contact this fast or faster [m/s] ends the episode as a crash (0:
    any contact; above 0 a vehicle may rest on the ground, as S1 starts)."""

    metadata = {"render_modes": []}

    def __init__(self, scenario: ScenarioLike, action: str = "rotor_speeds", ticks_per_step: int = 10,
                 start_dispersion_m: float = 0.0, arena_m: float = 5.0, crash_speed_m_s: float = 0.0):
        self.scenario = _scenario(scenario)
        self.options = _quadsim.EnvOptions(action, ticks_per_step, start_dispersion_m, arena_m, crash_speed_m_s)
        self._env = _quadsim.Env(self.scenario, self.options)
        self.action_space, self.observation_space = _spaces(self._env)

    def reset(self, seed: Optional[int] = None, options: Optional[dict] = None) -> Tuple[np.ndarray, Dict[str, Any]]:
        """A new episode: (observation, info). seed: the episode's (start dispersion,
        sensor noise, turbulence); without, the next of the last seed's stream."""
        if options:
            raise ValueError("reset() takes no options")
        observation = self._env.reset(seed)
        return observation, {"episode_seed": self._env.episode_seed}

    def step(self, action) -> Tuple[np.ndarray, float, bool, bool, Dict[str, Any]]:
        """(observation, reward, terminated, truncated, info); info is empty."""
        return self._env.step(action)

    def close(self) -> None:
        pass


class HoverEnv(ScenarioEnv):
    """Hold (0, 0, 1) for 5 s (assets/scenarios/envs/hover.yaml) from a start dispersed by
    0.3 m per axis."""

    def __init__(self, action: str = "rotor_speeds", ticks_per_step: int = 10, start_dispersion_m: float = 0.3,
                 arena_m: float = 3.0):
        super().__init__("scenarios/envs/hover.yaml", action, ticks_per_step, start_dispersion_m, arena_m)


class WaypointEnv(ScenarioEnv):
    """Follow a 2 m square at 1.5 m, the set point moving at 0.8 m/s
    (assets/scenarios/envs/waypoints.yaml)."""

    def __init__(self, action: str = "rotor_speeds", ticks_per_step: int = 10, start_dispersion_m: float = 0.1,
                 arena_m: float = 3.0):
        super().__init__("scenarios/envs/waypoints.yaml", action, ticks_per_step, start_dispersion_m, arena_m)


class VecEnv:
    """n environments of one scenario, or one per scenario of a list (n its length, or
    None), stepped in C++ worker threads, the GIL released, in
    the Stable-Baselines3 VecEnv convention: step(actions) -> (observations, rewards,
    dones, infos); a finished env is reset at once, its last observation in
    infos[i]['terminal_observation'] and infos[i]['TimeLimit.truncated'] saying whether
    the time limit ended it.

    The arrays returned are views of buffers the C++ side owns and rewrites in place
    (`actions`, `observations`, `rewards`, `terminated`, `truncated`): no allocation per
    step; copy what you keep. Env i of a VecEnv reset with seed s is a ScenarioEnv reset
    with seed s + i, and its later episodes those of reset() without a seed, whatever
    the thread count."""

    def __init__(self, n: Optional[int], scenario: Union[ScenarioLike, Sequence[ScenarioLike]] = "scenarios/envs/hover.yaml",
                 threads: Optional[int] = None, action: str = "rotor_speeds", ticks_per_step: int = 10,
                 start_dispersion_m: float = 0.3, arena_m: float = 3.0, crash_speed_m_s: float = 0.0):
        if isinstance(scenario, (list, tuple)):
            if n is not None and n != len(scenario):
                raise ValueError(f"n is {n} but {len(scenario)} scenarios were given")
            self.scenarios = [_scenario(s) for s in scenario]
        else:
            self.scenarios = [_scenario(scenario)] * n
        n = len(self.scenarios)
        self.scenario = self.scenarios[0]
        threads = threads if threads is not None else (os.cpu_count() or 1)
        options = _quadsim.EnvOptions(action, ticks_per_step, start_dispersion_m, arena_m, crash_speed_m_s)
        self._core = _quadsim.VecEnvCore(self.scenarios, options, threads)
        buffers = self._core.buffers()
        self.actions = buffers["actions"]
        self.observations = buffers["observations"]
        self.rewards = buffers["rewards"]
        self.terminated = buffers["terminated"].view(bool)
        self.truncated = buffers["truncated"].view(bool)
        self._final = buffers["final_observations"]
        self.dones = np.zeros(n, dtype=bool)
        self.infos = [{} for _ in range(n)]
        self.num_envs = n
        self.action_space, self.observation_space = _spaces(_quadsim.Env(self.scenario, options))

    def reset(self, seed: int = 0) -> np.ndarray:
        """Every env; the observations (n, 17)."""
        self._core.reset(seed)
        return self.observations

    def step(self, actions=None) -> Tuple[np.ndarray, np.ndarray, np.ndarray, List[Dict[str, Any]]]:
        """actions (n, 4), or None to use what is already in self.actions."""
        if actions is not None:
            actions = np.asarray(actions, dtype=np.float64)
            if actions.shape != self.actions.shape:
                raise ValueError(f"actions must have shape {self.actions.shape}, got {actions.shape}")
            np.copyto(self.actions, actions)
        self._core.step()
        np.logical_or(self.terminated, self.truncated, out=self.dones)
        for i in np.flatnonzero(self.dones):
            self.infos[i] = {"terminal_observation": self._final[i].copy(), "TimeLimit.truncated": bool(self.truncated[i])}
        return self.observations, self.rewards, self.dones, self.infos

    def close(self) -> None:
        self._core = None
