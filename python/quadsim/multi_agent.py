"""quadsim.multi_agent: one agent per vehicle of a shared world, in PettingZoo's Parallel
API (docs/python.md; with pettingzoo installed it is a pettingzoo.ParallelEnv, without,
the same API), and n such worlds stepped in C++ worker threads with arrays indexed
[world, agent] (MultiAgentVecEnv)."""

import os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _quadsim
from .envs import EPISODE_ENDS, OBSERVATION_SIZE, RENDER_MODES, Box, ScenarioLike, _asset, _scenario, \
    check_render_mode, check_seed, env_options, randomization, view_of
from .vec_env import check_seeds_fit, episode_info, os_seed

try:  # pragma: no cover - depends on what is installed
    from pettingzoo import ParallelEnv as _ParallelBase
except ImportError:
    _ParallelBase = object


def agent_names(scenario, agents: Optional[Sequence[str]]) -> List[str]:
    """The agents' vehicle names: `agents`, each a vehicle of the scenario, or every vehicle."""
    names = list(scenario.vehicles)
    chosen = list(agents) if agents is not None else names
    for name in chosen:
        if name not in names:
            raise ValueError(f"agent {name!r} is not a vehicle of {scenario.name} ({', '.join(names)})")
    return chosen


def vehicles_of(scenario, names: Sequence[str]) -> List[int]:
    return [list(scenario.vehicles).index(name) for name in names]


def followed(scenario, follow: Optional[str], chosen: Sequence[str]) -> str:
    """The vehicle a render follows: `follow`, a vehicle of the scenario, or the first agent."""
    names = list(scenario.vehicles)
    if follow is not None and follow not in names:
        raise ValueError(f"follow {follow!r} is not a vehicle of {scenario.name} ({', '.join(names)})")
    return follow if follow is not None else chosen[0]


def agent_spaces(core, chosen: Sequence[str], normalize_actions: bool) -> Tuple[Dict[str, Box], Dict[str, Box]]:
    """Each agent's action space (its vehicle's bounds, or [-1, 1]^4) and observation space."""
    actions = {}
    for k, name in enumerate(chosen):
        low, high = core.action_bounds(k)
        actions[name] = (Box(-1.0, 1.0, shape=(4,), dtype=np.float64) if normalize_actions
                         else Box(low, high, dtype=np.float64))
    observations = {name: Box(-np.inf, np.inf, shape=(OBSERVATION_SIZE,), dtype=np.float64) for name in chosen}
    return actions, observations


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
        chosen = agent_names(self.scenario, agents)
        self.possible_agents: List[str] = chosen
        self.agents: List[str] = []
        self.options = env_options(action, ticks_per_step, start_dispersion_m, arena_m, crash_speed_m_s,
                                   normalize_actions, normalize_observations)
        self._env = _quadsim.Env(self.scenario, self.options, vehicles_of(self.scenario, chosen))
        self._action_spaces, self._observation_spaces = agent_spaces(self._env, chosen, normalize_actions)
        self.metadata = dict(type(self).metadata, render_fps=1.0 / (ticks_per_step * self.scenario.dt_s))
        self.camera, self.hud = _asset(camera), hud
        self.follow = followed(self.scenario, follow, chosen)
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
        vehicle = list(self.scenario.vehicles).index(self.follow)
        return view_of(lambda depth: core.render(self.camera, depth, self.hud, vehicle), self.render_mode)

    def close(self) -> None:
        self._env = None

    def _core(self) -> "_quadsim.Env":
        if self._env is None:
            raise RuntimeError("the environment is closed")
        return self._env


_ENDS = ("none",) + EPISODE_ENDS  # by the C++ EpisodeEnd's value


class MultiAgentVecEnv:
    """n worlds of a multi-vehicle scenario stepped together in C++ worker threads with the
    GIL released, every vehicle (or those named in `agents`) an agent in each: arrays
    indexed [world, agent], for parameter-shared training of k agents n worlds at a time.

    reset(seed) -> observations (n, k, 17); step(actions (n, k, 4)) -> (observations,
    rewards (n, k), terminated (n, k), truncated (n, k), infos). Each agent's observation,
    reward and end are a MultiAgentEnv's: the flags are set on the step its episode ends;
    from then its vehicle's rotors are stopped, its reward is 0 and `alive[i, a]` is False.
    A world whose agents have all ended is reset at once: that step's observations[i] are
    its new episode's, infos[i]['terminal_observation'] (k, 17) its last, and
    world_done[i] is True. infos is a new list of n dicts each step; infos[i] gains
    'episode_end' and 'contact', dicts by agent, for the agents that ended in that step.
    World i reset with seed s is a MultiAgentEnv reset with seed s + i, its later episodes
    those of reset() without one, whatever the thread count. copy=False returns views of
    buffers the next step rewrites. randomize: as ScenarioEnv's; reset_infos[i] holds
    world i's episode seed and draws. render_mode: get_images() each world's view
    following `follow` (default the first agent). The other keywords are ScenarioEnv's."""

    metadata = {"render_modes": list(RENDER_MODES), "render_fps": None}

    def __init__(self, n: int, scenario: ScenarioLike = "scenarios/swarm/swap_corners.yaml",
                 agents: Optional[Sequence[str]] = None, threads: Optional[int] = None, action: str = "rotor_speeds",
                 ticks_per_step: int = 10, start_dispersion_m: float = 0.0, arena_m: float = 5.0,
                 crash_speed_m_s: float = 0.0, normalize_actions: bool = False, normalize_observations: bool = False,
                 copy: bool = True, render_mode: Optional[str] = None, camera: str = "cameras/chase_720p.yaml",
                 hud: Optional[bool] = None, follow: Optional[str] = None,
                 randomize: Optional[Union[str, List[dict]]] = None):
        if n is None or n < 1:
            raise ValueError(f"n must be at least 1, got {n}")
        self.render_mode = check_render_mode(render_mode)
        self.scenario = _scenario(scenario)
        self.possible_agents: List[str] = agent_names(self.scenario, agents)
        self.num_envs, self.num_agents = n, len(self.possible_agents)
        self.options = env_options(action, ticks_per_step, start_dispersion_m, arena_m, crash_speed_m_s,
                                   normalize_actions, normalize_observations)
        vehicles = vehicles_of(self.scenario, self.possible_agents)
        self._action_spaces, self._observation_spaces = agent_spaces(
            _quadsim.Env(self.scenario, self.options, vehicles), self.possible_agents, normalize_actions)
        self.camera, self.hud, self.copy = _asset(camera), hud, copy
        self.follow = followed(self.scenario, follow, self.possible_agents)
        self.metadata = dict(type(self).metadata, render_fps=1.0 / (ticks_per_step * self.scenario.dt_s))
        self._randomization = randomization(self.scenario, randomize)
        specs = [self._randomization] * n if self._randomization is not None else []
        self._core = _quadsim.VecEnvCore([self.scenario] * n, self.options, threads or os.cpu_count() or 1, specs,
                                         vehicles)
        buffers = self._core.buffers()
        k = self.num_agents
        self.actions = buffers["actions"].reshape(n, k, 4)
        self.observations = buffers["observations"].reshape(n, k, OBSERVATION_SIZE)
        self.rewards = buffers["rewards"].reshape(n, k)
        self.terminated = buffers["terminated"].view(bool).reshape(n, k)
        self.truncated = buffers["truncated"].view(bool).reshape(n, k)
        self.world_done = buffers["world_done"].view(bool)
        self._final = buffers["final_observations"].reshape(n, k, OBSERVATION_SIZE)
        self._ends = buffers["ends"].reshape(n, k)
        self.alive = np.ones((n, k), dtype=bool)
        self.reset_infos: List[Dict[str, Any]] = [{} for _ in range(n)]

    def observation_space(self, agent: str) -> Box:
        return self._observation_spaces[agent]

    def action_space(self, agent: str) -> Box:
        return self._action_spaces[agent]

    def reset(self, seed: Optional[int] = None) -> np.ndarray:
        """Every world: the observations (n, k, 17). seed: world i's is seed + i; without,
        one drawn from the OS."""
        core = self._open()
        seed = check_seed(seed)
        seed = os_seed() if seed is None else seed
        check_seeds_fit(seed, self.num_envs)
        core.reset(seed)
        self.alive[:] = True
        self.reset_infos = [self._reset_info(i) for i in range(self.num_envs)]
        return self.observations.copy() if self.copy else self.observations

    def step(self, actions) -> Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, List[Dict[str, Any]]]:
        """One control period of every world: (observations, rewards, terminated,
        truncated, infos) as the class says."""
        core = self._open()
        actions = np.asarray(actions, dtype=np.float64)
        if actions.shape != self.actions.shape:
            raise ValueError(f"actions must have shape {self.actions.shape}, got {actions.shape}")
        np.copyto(self.actions, actions)
        core.step()
        infos: List[Dict[str, Any]] = [{} for _ in range(self.num_envs)]
        for i, a in zip(*np.nonzero(self.terminated | self.truncated)):
            name = self.possible_agents[a]
            infos[i].setdefault("episode_end", {})[name] = _ENDS[self._ends[i, a]]
            contact = core.end_contact(int(i * self.num_agents + a))
            if contact is not None:
                infos[i].setdefault("contact", {})[name] = contact
            self.alive[i, a] = False
        for i in np.flatnonzero(self.world_done):
            infos[i]["terminal_observation"] = self._final[i].copy()
            self.alive[i] = True
            self.reset_infos[i] = self._reset_info(i)
        if self.copy:
            return (self.observations.copy(), self.rewards.copy(), self.terminated.copy(), self.truncated.copy(),
                    infos)
        return self.observations, self.rewards, self.terminated, self.truncated, infos

    def get_images(self) -> List[Optional[np.ndarray]]:
        """Each world's view through the camera, following `follow`, per render_mode."""
        core = self._open()
        vehicle = list(self.scenario.vehicles).index(self.follow)
        return [view_of(lambda depth: core.render(i, self.camera, depth, self.hud, vehicle), self.render_mode)
                for i in range(self.num_envs)]

    def close(self) -> None:
        """Stops the workers and frees the worlds; again does nothing."""
        self._core = None

    def _reset_info(self, i: int) -> Dict[str, Any]:
        return episode_info(self._open(), i, self._randomization)

    def _open(self) -> "_quadsim.VecEnvCore":
        if self._core is None:
            raise RuntimeError("the MultiAgentVecEnv is closed")
        return self._core
