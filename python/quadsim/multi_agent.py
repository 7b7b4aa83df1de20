"""quadsim.multi_agent: one agent per vehicle of a shared world, in PettingZoo's Parallel
API (docs/python.md). With pettingzoo installed it is a pettingzoo.ParallelEnv; without,
the same API."""

from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from . import _quadsim
from .envs import OBSERVATION_SIZE, RENDER_MODES, Box, ScenarioLike, _asset, _scenario, check_render_mode, \
    check_seed, env_options

try:  # pragma: no cover - depends on what is installed
    from pettingzoo import ParallelEnv as _ParallelBase
except ImportError:
    _ParallelBase = object


class MultiAgentEnv(_ParallelBase):
    """Every vehicle of a scenario (or those named in `agents`), each flown by its agent's
    actions, in one world: PettingZoo's ParallelEnv.

    Agents are the vehicles' names. Each agent's observation (17,), reward, termination and
    truncation are a ScenarioEnv's, against its own vehicle's set point; a contact between
    two vehicles ends both as crashes. An agent whose episode ended leaves `agents`; its
    vehicle's rotors are commanded to stop (it drops), and it takes no more actions. A
    divergence, or the scenario's duration, ends every agent. The other keywords are
    ScenarioEnv's (start_dispersion_m disperses every agent's start); render() follows
    `follow` (default: the first agent)."""

    metadata = {"render_modes": list(RENDER_MODES), "name": "quadsim_multi_agent_v0", "render_fps": None}

    def __init__(self, scenario: ScenarioLike = "scenarios/swarm/swap_corners.yaml",
                 agents: Optional[Sequence[str]] = None, action: str = "rotor_speeds", ticks_per_step: int = 10,
                 start_dispersion_m: float = 0.0, arena_m: float = 5.0, crash_speed_m_s: float = 0.0,
                 normalize_actions: bool = False, normalize_observations: bool = False,
                 render_mode: Optional[str] = None, camera: str = "cameras/chase_720p.yaml",
                 hud: Optional[bool] = None, follow: Optional[str] = None):
        self.render_mode = check_render_mode(render_mode)
        self.scenario = _scenario(scenario)
        names = list(self.scenario.vehicles)
        chosen = list(agents) if agents is not None else names
        for name in chosen:
            if name not in names:
                raise ValueError(f"agent {name!r} is not a vehicle of {self.scenario.name} ({', '.join(names)})")
        self.possible_agents: List[str] = chosen
        self.agents: List[str] = []
        self.options = env_options(action, ticks_per_step, start_dispersion_m, arena_m, crash_speed_m_s,
                                   normalize_actions, normalize_observations)
        self._vehicle = {name: names.index(name) for name in chosen}
        self._env = _quadsim.Env(self.scenario, self.options, [self._vehicle[a] for a in chosen])
        self._action_spaces = {}
        for k, name in enumerate(chosen):
            low, high = self._env.action_bounds(k)
            self._action_spaces[name] = (Box(-1.0, 1.0, shape=(4,), dtype=np.float64) if normalize_actions
                                         else Box(low, high, dtype=np.float64))
        self._observation_spaces = {name: Box(-np.inf, np.inf, shape=(OBSERVATION_SIZE,), dtype=np.float64)
                                    for name in chosen}
        self.metadata = dict(type(self).metadata, render_fps=1.0 / (ticks_per_step * self.scenario.dt_s))
        self.camera, self.hud = _asset(camera), hud
        if follow is not None and follow not in names:
            raise ValueError(f"follow {follow!r} is not a vehicle of {self.scenario.name} ({', '.join(names)})")
        self.follow = follow if follow is not None else chosen[0]
        self._last = np.zeros((len(chosen), OBSERVATION_SIZE))
        self._seeded = False
        self._rng = np.random.default_rng()

    def observation_space(self, agent: str) -> Box:
        return self._observation_spaces[agent]

    def action_space(self, agent: str) -> Box:
        return self._action_spaces[agent]

    @property
    def unwrapped(self) -> "MultiAgentEnv":
        return self

    def reset(self, seed: Optional[int] = None, options: Optional[dict] = None) -> Tuple[Dict[str, np.ndarray], Dict[str, dict]]:
        """Every agent back: (observations, infos) by agent. seed: as ScenarioEnv.reset's,
        and the agents' action spaces are seeded with seed + k; options are not read."""
        seed = check_seed(seed)
        core = self._core()
        if seed is None and not self._seeded:
            seed = int(self._rng.integers(0, 2 ** 63))
        if seed is not None:
            self._seeded = True
            for k, agent in enumerate(self.possible_agents):
                self._action_spaces[agent].seed(seed + k)
        self._last = core.reset_agents(seed)
        self.agents = list(self.possible_agents)
        observations = {agent: self._last[k].copy() for k, agent in enumerate(self.possible_agents)}
        infos = {agent: {"episode_seed": core.episode_seed} for agent in self.possible_agents}
        return observations, infos

    def step(self, actions: Dict[str, Any]):
        """One control period for every agent in `agents`, each with its action (4,):
        (observations, rewards, terminations, truncations, infos), each keyed by those
        agents; the agents whose episode ended leave `agents`."""
        core = self._core()
        if not self.agents:
            raise RuntimeError("step() with no agents left: call reset() first")
        if set(actions) != set(self.agents):
            raise ValueError(f"actions must be given for exactly the agents {self.agents}, got {sorted(actions)}")
        rows = np.zeros((len(self.possible_agents), 4))
        for k, agent in enumerate(self.possible_agents):
            if agent in actions:
                rows[k] = np.asarray(actions[agent], dtype=np.float64).reshape(4)
        obs, rewards, terminated, truncated, infos = core.step_agents(rows)
        self._last = obs
        live = [(k, a) for k, a in enumerate(self.possible_agents) if a in self.agents]
        out = ({a: obs[k].copy() for k, a in live}, {a: rewards[k] for k, a in live},
               {a: terminated[k] for k, a in live}, {a: truncated[k] for k, a in live}, {a: infos[k] for k, a in live})
        self.agents = [a for k, a in live if not (terminated[k] or truncated[k])]
        return out

    def state(self) -> np.ndarray:
        """Every agent's latest observation, stacked ((n, 17), an ended agent's last)."""
        return self._last.copy()

    def render(self):
        """The world through the camera, following `follow`: as ScenarioEnv.render."""
        core = self._core()
        if self.render_mode is None:
            return None
        vehicle = list(self.scenario.vehicles).index(self.follow)
        image = core.render(self.camera, self.render_mode == "depth_array", self.hud, vehicle)
        return image if self.render_mode == "rgb_array" else image[1]

    def close(self) -> None:
        self._env = None

    def _core(self) -> "_quadsim.Env":
        if self._env is None:
            raise RuntimeError("the environment is closed")
        return self._env
