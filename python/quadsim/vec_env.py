"""quadsim.VecEnv: n environments stepped in C++ worker threads, in Stable-Baselines3's
VecEnv contract (docs/python.md). With stable_baselines3 installed it is one of its
VecEnvs; without, the same API."""

import os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _quadsim
from .envs import EPISODE_ENDS, MAX_SEED, RENDER_MODES, ScenarioLike, _asset, _scenario, check_render_mode, \
    check_seed, env_options, randomization, randomized_values, spaces, view_of

try:  # pragma: no cover - depends on what is installed
    from stable_baselines3.common.vec_env import VecEnv as _VecEnvBase
except ImportError:
    _VecEnvBase = object

_ENDS = ("none",) + EPISODE_ENDS  # by the C++ EpisodeEnd's value


def tile_images(images: Sequence[np.ndarray]) -> np.ndarray:
    """Images of one shape on a near-square grid, row by row, the rest black (as
    Stable-Baselines3's tile_images)."""
    images = np.asarray(images)
    n = images.shape[0]
    rows = int(np.ceil(np.sqrt(n)))
    cols = int(np.ceil(n / rows))
    padded = np.concatenate([images, np.zeros((rows * cols - n, *images.shape[1:]), images.dtype)])
    grid = padded.reshape(rows, cols, *images.shape[1:])
    grid = np.moveaxis(grid, 2, 1)  # (rows, h, cols, w, ...)
    return grid.reshape(rows * images.shape[1], cols * images.shape[2], *images.shape[3:])


def os_seed() -> int:
    """A seed from the OS's entropy, for a reset without one."""
    return int(np.random.SeedSequence().entropy % 2 ** 32)


def check_seeds_fit(seed: int, n: int) -> None:
    """Env i is seeded with seed + i: each must be below 2**64."""
    if seed + n - 1 > MAX_SEED:
        raise ValueError(f"seed + {n - 1} must be below 2**64, got {seed}")


def episode_info(core: "_quadsim.VecEnvCore", i: int, spec) -> Dict[str, Any]:
    """reset_infos[i]: env i's present episode's seed, and what its randomization drew."""
    info: Dict[str, Any] = {"episode_seed": core.episode_seed(int(i))}
    if spec is not None:
        info["randomized"] = randomized_values(spec.keys, core.drawn(int(i)))
    return info


class SubEnv:
    """Env i of a VecEnv as get_attr, set_attr and env_method see it: its scenario, spaces,
    render mode, episode seed and time, its render(), and any attribute set_attr gives it."""

    def __init__(self, vec: "VecEnv", i: int):
        self._vec, self._i = vec, i

    @property
    def scenario(self) -> _quadsim.Scenario:
        return self._vec.scenarios[self._i]

    @property
    def observation_space(self):
        return self._vec.observation_space

    @property
    def action_space(self):
        return self._vec.action_space

    @property
    def render_mode(self) -> Optional[str]:
        return self._vec.render_mode

    @property
    def metadata(self) -> dict:
        return self._vec.metadata

    @property
    def episode_seed(self) -> int:
        return self._vec._open().episode_seed(self._i)

    @property
    def t_s(self) -> float:
        return self._vec._open().t_s(self._i)

    def render(self):
        return self._vec._image(self._i, self.render_mode)


class VecEnv(_VecEnvBase):
    """n environments of one scenario, or one per scenario of a list (n its length, or
    None), stepped in C++ worker threads with the GIL released.

    Stable-Baselines3's VecEnv: reset() -> observations; step(actions) -> (observations,
    rewards, dones, infos), or step_async(actions) then step_wait(); an env whose episode
    ends is reset at once, and that step's infos[i] holds its last observation
    ('terminal_observation'), whether the time limit ended it ('TimeLimit.truncated'), why
    ('episode_end') and a crash's contact ('contact'); infos is a new list each step, its
    other dicts empty. seed(s) makes the next reset() seed env i with s + i (as
    DummyVecEnv); reset(seed=s) does so at once; a reset with neither draws s from the OS.
    Env i reset with seed s + i is a ScenarioEnv reset with that seed, and its later
    episodes those of reset() without one, whatever the thread count.

    copy=True (the default): every array returned is new. copy=False: observations,
    rewards and dones are views of buffers rewritten in place by the next step (no
    allocation per step), for loops that consume them before stepping again.
    render_mode 'rgb_array' or 'depth_array': get_images() gives each env's view through
    `camera`, render() the images tiled. randomize: as ScenarioEnv's, over each env's
    scenario, each episode's world built anew from its seed's draws on the workers;
    reset_infos[i] holds env i's present episode's seed and draws ('randomized'), renewed
    when it resets inside a step (as DummyVecEnv's). Other arguments: as ScenarioEnv's."""

    def __init__(self, n: Optional[int], scenario: Union[ScenarioLike, Sequence[ScenarioLike]] = "scenarios/envs/hover.yaml",
                 threads: Optional[int] = None, action: str = "rotor_speeds", ticks_per_step: int = 10,
                 start_dispersion_m: float = 0.3, arena_m: float = 3.0, crash_speed_m_s: float = 0.0,
                 normalize_actions: bool = False, normalize_observations: bool = False, copy: bool = True,
                 render_mode: Optional[str] = None, camera: str = "cameras/chase_720p.yaml",
                 hud: Optional[bool] = None, randomize: Optional[Union[str, List[dict]]] = None):
        if isinstance(scenario, (list, tuple)):
            if n is not None and n != len(scenario):
                raise ValueError(f"n is {n} but {len(scenario)} scenarios were given")
            self.scenarios = [_scenario(s) for s in scenario]
        else:
            if n is None or n < 1:
                raise ValueError(f"n must be at least 1 for one scenario, got {n}")
            self.scenarios = [_scenario(scenario)] * n
        n = len(self.scenarios)
        self.scenario = self.scenarios[0]
        self.copy = copy
        self.camera, self.hud = _asset(camera), hud
        threads = threads if threads is not None else (os.cpu_count() or 1)
        self.options = env_options(action, ticks_per_step, start_dispersion_m, arena_m, crash_speed_m_s,
                                   normalize_actions, normalize_observations)
        specs = {id(s): randomization(s, randomize) for s in self.scenarios}  # one per distinct scenario
        self._randomizations = [specs[id(s)] for s in self.scenarios] if randomize is not None else []
        self._core = _quadsim.VecEnvCore(self.scenarios, self.options, threads, self._randomizations)
        buffers = self._core.buffers()
        self.actions = buffers["actions"]
        self.observations = buffers["observations"]
        self.rewards = buffers["rewards"]
        self.terminated = buffers["terminated"].view(bool)
        self.truncated = buffers["truncated"].view(bool)
        self._final = buffers["final_observations"]
        self._ends = buffers["ends"]
        self.dones = np.zeros(n, dtype=bool)
        self._views = [SubEnv(self, i) for i in range(n)]
        action_space, observation_space = spaces(_quadsim.Env(self.scenario, self.options), self.options)
        self.render_mode = check_render_mode(render_mode)
        control_period_s = ticks_per_step * self.scenario.dt_s
        self.metadata = {"render_modes": list(RENDER_MODES), "render_fps": 1.0 / control_period_s}
        if _VecEnvBase is not object:  # pragma: no cover - with stable_baselines3 installed
            super().__init__(n, observation_space, action_space)
            self.metadata = {"render_modes": list(RENDER_MODES), "render_fps": 1.0 / control_period_s}
        self.num_envs = n
        self.observation_space, self.action_space = observation_space, action_space
        self.reset_infos: List[Dict[str, Any]] = [{} for _ in range(n)]
        self._seeds: List[Optional[int]] = [None] * n
        self._options: List[Dict[str, Any]] = [{} for _ in range(n)]

    # --- Stable-Baselines3's VecEnv ------------------------------------------------------

    def seed(self, seed: Optional[int] = None) -> List[int]:
        """The next reset() seeds env i with seed + i (without a seed, one drawn from the OS);
        returns those seeds."""
        seed = check_seed(seed)
        if seed is None:
            seed = os_seed()
        check_seeds_fit(seed, self.num_envs)
        self._seeds = [seed + i for i in range(self.num_envs)]
        return list(self._seeds)

    def reset(self, seed: Optional[int] = None) -> np.ndarray:
        """Every env; the observations (n, 17). seed: env i's is seed + i; without, those of
        seed(), or one drawn from the OS. reset_infos[i] holds env i's episode seed."""
        core = self._open()
        seed = check_seed(seed)
        if seed is None:
            seed = self._seeds[0] if self._seeds[0] is not None else self.seed()[0]
        check_seeds_fit(seed, self.num_envs)
        core.reset(seed)
        self.reset_infos = [self._reset_info(i) for i in range(self.num_envs)]
        self._seeds = [None] * self.num_envs
        return self.observations.copy() if self.copy else self.observations

    def step_async(self, actions) -> None:
        """Takes the actions (n, 4), or None to use what is already in self.actions; the
        step runs in step_wait()."""
        self._open()
        if actions is not None:
            actions = np.asarray(actions, dtype=np.float64)
            if actions.shape != self.actions.shape:
                raise ValueError(f"actions must have shape {self.actions.shape}, got {actions.shape}")
            np.copyto(self.actions, actions)

    def step_wait(self) -> Tuple[np.ndarray, np.ndarray, np.ndarray, List[Dict[str, Any]]]:
        core = self._open()
        core.step()
        dones = np.logical_or(self.terminated, self.truncated, out=None if self.copy else self.dones)
        infos: List[Dict[str, Any]] = [{} for _ in range(self.num_envs)]
        for i in np.flatnonzero(dones):
            info = infos[i]
            info["terminal_observation"] = self._final[i].copy()
            info["TimeLimit.truncated"] = bool(self.truncated[i] and not self.terminated[i])
            info["episode_end"] = _ENDS[self._ends[i]]
            contact = core.end_contact(int(i))
            if contact is not None:
                info["contact"] = contact
            self.reset_infos[i] = self._reset_info(i)
        if self.copy:
            return self.observations.copy(), self.rewards.copy(), dones, infos
        return self.observations, self.rewards, dones, infos

    def _reset_info(self, i: int) -> Dict[str, Any]:
        return episode_info(self._open(), i, self._randomizations[i] if self._randomizations else None)

    def step(self, actions=None) -> Tuple[np.ndarray, np.ndarray, np.ndarray, List[Dict[str, Any]]]:
        """step_async(actions), then step_wait()."""
        self.step_async(actions)
        return self.step_wait()

    def close(self) -> None:
        """Stops the workers and frees the worlds; again does nothing. Afterwards reset,
        step and render raise RuntimeError."""
        self._core = None

    def get_attr(self, attr_name: str, indices=None) -> List[Any]:
        return [getattr(view, attr_name) for view in self._chosen(indices)]

    def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
        for view in self._chosen(indices):
            setattr(view, attr_name, value)

    def env_method(self, method_name: str, *method_args, indices=None, **method_kwargs) -> List[Any]:
        return [getattr(view, method_name)(*method_args, **method_kwargs) for view in self._chosen(indices)]

    def env_is_wrapped(self, wrapper_class, indices=None) -> List[bool]:
        """False for each: the envs are quadsim's own, not wrapped gymnasium.Envs."""
        return [False for _ in self._chosen(indices)]

    def get_images(self) -> List[Optional[np.ndarray]]:
        """Each env's view through the camera per render_mode; None each without one."""
        return [self._image(i, self.render_mode) for i in range(self.num_envs)]

    def render(self, mode: Optional[str] = None) -> Optional[np.ndarray]:
        """get_images() tiled on a near-square grid (mode: render_mode's, or another of
        RENDER_MODES); None without a mode."""
        mode = check_render_mode(mode if mode is not None else self.render_mode)
        if mode is None:
            return None
        return tile_images([self._image(i, mode) for i in range(self.num_envs)])

    # --- quadsim's ------------------------------------------------------------------------

    def _image(self, i: int, mode: Optional[str]):
        core = self._open()
        return view_of(lambda depth: core.render(i, self.camera, depth, self.hud), mode)

    def _chosen(self, indices) -> List[SubEnv]:
        if indices is None:
            return self._views
        if isinstance(indices, (int, np.integer)):
            return [self._views[indices]]
        return [self._views[i] for i in indices]

    def _open(self) -> "_quadsim.VecEnvCore":
        if self._core is None:
            raise RuntimeError("the VecEnv is closed")
        return self._core
