"""quadsim.MultiAgentEnv: PettingZoo's Parallel API, checked as pettingzoo.test's
parallel_api_test checks it (PettingZoo is not a Debian package), and the four-vehicle
corner swap flown by four agents: by their pilots, bit for bit the flight `quadsim run`
flies, and by a policy written here, each agent on its own set point."""

import numpy as np
import pytest

import quadsim

SWAP = "scenarios/swarm/swap_corners.yaml"
NAMES = ["high", "low", "east", "west"]


def parallel_api_test(env, num_cycles):
    """pettingzoo.test.parallel_api_test's checks: reset's signature and returns, the
    spaces' identity, the keys of every step's dicts, no agent revived, agents leaving
    as they end."""
    obs, _ = env.reset(seed=0, options={"options": 1})
    for agent in env.agents:
        assert env.observation_space(agent).contains(obs[agent])
    for _ in range(2):
        obs, infos = env.reset()
        assert isinstance(obs, dict) and isinstance(infos, dict)
        assert set(env.agents) <= set(obs) and set(env.agents) <= set(infos)
        terminated = dict.fromkeys(env.agents, False)
        truncated = dict.fromkeys(env.agents, False)
        live, finished = set(env.agents), set()
        for _ in range(num_cycles):
            actions = {a: env.action_space(a).sample() for a in env.agents if not (terminated[a] or truncated[a])}
            obs, rewards, terminated, truncated, info = env.step(actions)
            for agent in env.agents:
                assert agent not in finished, "agent cannot be revived once dead"
            for d in (obs, rewards, terminated, truncated, info):
                assert isinstance(d, dict) and set(d) == live
            assert set(env.agents) <= set(env.possible_agents)
            finished |= {a for a in live if terminated[a] or truncated[a]}
            for agent in env.agents:
                assert env.observation_space(agent).contains(obs[agent])
                assert env.observation_space(agent) is env.observation_space(agent)
                assert env.action_space(agent) is env.action_space(agent)
            live -= {a for a in live if terminated[a] or truncated[a]}
            assert set(env.agents) == live
            if not live:
                break
        assert not live and finished == set(env.possible_agents)


def test_the_parallel_api_holds():
    env = quadsim.MultiAgentEnv(SWAP, start_dispersion_m=0.1)
    assert env.possible_agents == NAMES and env.agents == []
    assert env.metadata["name"] == "quadsim_multi_agent_v0" and env.unwrapped is env
    parallel_api_test(env, num_cycles=2000)  # random rotor speeds: every vehicle falls or flies off
    with pytest.raises(RuntimeError, match=r"^step\(\) with no agents left: call reset\(\) first$"):
        env.step({})
    env.reset(seed=1)
    with pytest.raises(ValueError, match=r"^actions must be given for exactly the agents \['high', 'low', 'east', 'west'\], got \['high'\]$"):
        env.step({"high": np.zeros(4)})
    with pytest.raises(ValueError, match=r"^agent 'north' is not a vehicle of swarm_swap_corners \(high, low, east, west\)$"):
        quadsim.MultiAgentEnv(SWAP, agents=["high", "north"])
    env.close()
    env.close()
    with pytest.raises(RuntimeError, match="^the environment is closed$"):
        env.reset()


def test_four_pilots_fly_the_corner_swap_as_quadsim_run_does():
    scenario = quadsim.load_scenario(quadsim.ASSET_ROOT + "/" + SWAP)
    sim = quadsim.Sim(scenario)
    sim.run(scenario.duration_s)
    env = quadsim.MultiAgentEnv(SWAP, action="pilot", arena_m=10.0)
    obs, _ = env.reset(seed=scenario_seed(scenario))
    telemetry = [sim.telemetry(v) for v in range(4)]
    for k in range(1500):  # 15 s at 100 Hz
        obs, rewards, terminated, truncated, infos = env.step({a: np.zeros(4) for a in env.agents})
        for v, agent in enumerate(NAMES):
            row = [telemetry[v][c][10 * k + 10] for c in ("vx", "vy", "vz")]
            assert list(obs[agent][3:6]) == row, (agent, k)
    assert all(truncated.values()) and env.agents == []
    assert {a: i["episode_end"] for a, i in infos.items()} == dict.fromkeys(NAMES, "time_limit")


def scenario_seed(scenario):
    return int(scenario.spec["seed"])


def thrust_rates_policy(obs):
    """A cascade in NumPy, one agent: position PD to an acceleration, its direction to
    body rates, its size to thrust (the default airframe: 0.468 kg)."""
    e, v, q = obs[:3], obs[3:6], obs[6:10]
    w, x, y, z = q
    R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                  [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                  [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
    a = -4.0 * e - 3.0 * v + np.array([0.0, 0.0, 9.81])
    z_des_B = R.T @ (a / np.linalg.norm(a))
    rates = 8.0 * np.cross([0.0, 0.0, 1.0], z_des_B)
    psi = np.arctan2(R[1, 0], R[0, 0])
    return np.array([0.468 * a @ R[:, 2], rates[0], rates[1], -2.0 * psi])


def test_four_agents_fly_the_corner_swap_on_their_own_actions():
    env = quadsim.MultiAgentEnv(SWAP, action="thrust_rates")
    obs, _ = env.reset(seed=3)
    for _ in range(1500):
        obs, rewards, terminated, truncated, infos = env.step({a: thrust_rates_policy(obs[a]) for a in env.agents})
        assert not any(terminated.values()), infos
    assert all(truncated.values()) and env.agents == []
    final = {"high": [2, 2, 3.5], "low": [-2, -2, 2.0], "east": [-2, 2, 2.75], "west": [2, -2, 2.75]}
    state = env.state()
    for k, agent in enumerate(NAMES):
        assert np.linalg.norm(obs[agent][:3]) < 0.05, agent  # on its final set point
        assert np.array_equal(state[k], obs[agent])
    assert set(final) == set(NAMES)


def test_an_ended_agent_drops_and_the_others_fly_on():
    env = quadsim.MultiAgentEnv(SWAP, action="thrust_rates")
    obs, _ = env.reset(seed=3)
    for _ in range(300):
        actions = {a: thrust_rates_policy(obs[a]) for a in env.agents}
        if "high" in actions:
            actions["high"] = np.zeros(4)  # high cuts its thrust at 3.5 m
        obs, rewards, terminated, truncated, infos = env.step(actions)
    assert env.agents == ["low", "east", "west"]
    high_z = env.state()[0][2]
    assert high_z < -3.0, "high fell to the ground, 3.5 m below its set point"
    assert all(np.linalg.norm(obs[a][:3]) < 1.0 for a in env.agents), "the others track their moving set points"


# --- The vectorised form --------------------------------------------------------------------

def vec_actions(obs, cut):
    """The cascade for every agent of every world; world w's agents in cut[w] cut thrust."""
    out = np.array([[thrust_rates_policy(o) for o in world] for world in obs])
    for w, names in cut.items():
        for name in names:
            out[w, NAMES.index(name)] = 0.0
    return out


@pytest.mark.parametrize("threads", [1, 2])
def test_a_multi_agent_vecenv_is_multi_agent_envs_world_by_world(threads):
    # World 0 flies; in world 1 'high' cuts its thrust and drops; in world 2 every agent
    # does, so that world ends and resets while the others fly on.
    cut = {1: ["high"], 2: NAMES}
    vec = quadsim.MultiAgentVecEnv(3, SWAP, threads=threads, action="thrust_rates", start_dispersion_m=0.05)
    singles = [quadsim.MultiAgentEnv(SWAP, action="thrust_rates", start_dispersion_m=0.05) for _ in range(3)]
    obs = vec.reset(seed=11)
    assert obs.shape == (3, 4, 17) and vec.possible_agents == NAMES
    assert [info["episode_seed"] for info in vec.reset_infos] == [11, 12, 13]
    single_obs = [env.reset(seed=11 + w)[0] for w, env in enumerate(singles)]
    ended_in_world = {w: set() for w in range(3)}
    resets = 0
    for _ in range(250):
        actions = vec_actions(obs, cut)
        obs, rewards, terminated, truncated, infos = vec.step(actions)
        for w, env in enumerate(singles):
            live = list(env.agents)
            o, r, te, tr, inf = env.step({a: actions[w, NAMES.index(a)] for a in live})
            for a in NAMES:
                k = NAMES.index(a)
                if a in live:
                    assert rewards[w, k] == r[a] and terminated[w, k] == te[a] and truncated[w, k] == tr[a]
                    if te[a] or tr[a]:
                        assert infos[w]["episode_end"][a] == inf[a]["episode_end"]
                        ended_in_world[w].add(a)
                else:
                    assert rewards[w, k] == 0.0 and not terminated[w, k] and not truncated[w, k]
            if not env.agents:  # the world reset inside the vec's step
                assert vec.world_done[w] and np.array_equal(infos[w]["terminal_observation"], env.state())
                o, _ = env.reset()
                assert vec.reset_infos[w]["episode_seed"] == env._core().episode_seed
                resets += 1
                assert vec.alive[w].all()
            else:
                assert not vec.world_done[w] and "terminal_observation" not in infos[w]
                assert list(vec.alive[w]) == [a in env.agents for a in NAMES]
            assert all(np.array_equal(obs[w, NAMES.index(a)], o[a]) for a in o), w
    assert ended_in_world[0] == set() and ended_in_world[1] == {"high"} and resets >= 1


def test_a_multi_agent_vecenv_refuses_bad_input_by_name():
    with pytest.raises(ValueError, match="^agent 'nobody' is not a vehicle of swarm_swap_corners \\(high, low, east, west\\)$"):
        quadsim.MultiAgentVecEnv(2, SWAP, agents=["high", "nobody"])
    vec = quadsim.MultiAgentVecEnv(2, SWAP, agents=["high", "low"])
    vec.reset(seed=0)
    with pytest.raises(ValueError, match="^actions must have shape \\(2, 2, 4\\), got \\(2, 4\\)$"):
        vec.step(np.zeros((2, 4)))
    vec.close()
    vec.close()
    with pytest.raises(RuntimeError, match="^the MultiAgentVecEnv is closed$"):
        vec.reset(seed=0)
