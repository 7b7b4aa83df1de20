"""quadsim.envs and quadsim.VecEnv: the Gymnasium calling convention and spaces, episodes
that end as documented, reset(seed) replaying an episode, a VecEnv equal to sequential
environments for any thread count, and actions of the wrong shape refused by name."""

import numpy as np
import pytest

import quadsim
from quadsim import envs

HOVER_RAD_S = 620.6  # the default airframe's hover speed, about


def rollout(env, seed, actions):
    obs, info = env.reset(seed=seed)
    out = [obs]
    for a in actions:
        obs, reward, terminated, truncated, info = env.step(a)
        out.append(np.concatenate([obs, [reward, terminated, truncated]]))
        if terminated or truncated:
            break
    return np.array(out[1:]), info


def test_the_gymnasium_api_and_spaces():
    env = envs.HoverEnv()
    assert env.observation_space.shape == (17,) and env.action_space.shape == (4,)
    obs, info = env.reset(seed=3)
    assert obs.shape == (17,) and info["episode_seed"] == 3
    assert env.observation_space.contains(obs)
    assert np.all(env.action_space.low == 0) and np.all(env.action_space.high > HOVER_RAD_S)
    result = env.step(env.action_space.sample())
    assert len(result) == 5 and result[0].shape == (17,)
    for name in envs.ACTIONS:
        assert envs.ScenarioEnv("scenarios/envs/hover.yaml", action=name).action_space.shape == (4,)
    with pytest.raises(ValueError, match="^action must be one of 'rotor_speeds', 'thrust_rates', 'thrust_attitude', 'control', 'pilot', got 'rpm'$"):
        envs.ScenarioEnv("scenarios/envs/hover.yaml", action="rpm")


def test_hovering_truncates_at_the_duration_and_the_reward_is_the_documented_one():
    env = envs.HoverEnv(start_dispersion_m=0.0)
    env.reset(seed=1)
    for k in range(500):
        obs, reward, terminated, truncated, info = env.step(np.full(4, HOVER_RAD_S))
        assert not terminated
        assert truncated == (k == 499), k
    assert env._env.t_s == pytest.approx(5.0)
    # At the set point, still: the reward is minus dt times the small residual errors.
    assert -0.01 * 0.1 < reward <= 0.0


def test_a_crash_terminates_with_the_penalty_and_so_does_leaving_the_arena():
    env = envs.HoverEnv(start_dispersion_m=0.0)
    env.reset(seed=1)
    for _ in range(300):  # rotors stopped from 1 m: the ground within half a second
        obs, reward, terminated, truncated, info = env.step(np.zeros(4))
        if terminated:
            break
    assert terminated and not truncated and reward < -10.0 and env._env.t_s < 1.0
    env.reset(seed=1)
    for _ in range(300):  # full thrust: 3 m above the set point within a second
        obs, reward, terminated, truncated, info = env.step(env.action_space.high)
        if terminated:
            break
    assert terminated and np.linalg.norm(obs[:3]) > 3.0 and reward < -10.0


def test_reset_with_a_seed_replays_the_episode():
    env = envs.WaypointEnv()
    actions = np.random.default_rng(0).uniform(0.9, 1.1, size=(300, 4)) * HOVER_RAD_S
    a, _ = rollout(env, 11, actions)
    b, _ = rollout(env, 11, actions)
    c, _ = rollout(env, 12, actions)
    assert np.array_equal(a, b)
    assert not np.array_equal(a[:, :3], c[:, :3])  # another start


@pytest.mark.parametrize("threads", [1, 2, 3])
def test_a_vecenv_equals_sequential_environments(threads):
    n, steps, seed = 5, 700, 40
    rng = np.random.default_rng(5)
    actions = rng.uniform(0.85, 1.15, size=(steps, n, 4)) * HOVER_RAD_S
    vec = quadsim.VecEnv(n, threads=threads)
    obs = [vec.reset(seed).copy()]
    rewards, dones, finals = [], [], {}
    for t in range(steps):
        o, r, d, infos = vec.step(actions[t])
        obs.append(o.copy())
        rewards.append(r.copy())
        dones.append(d.copy())
        for i in np.flatnonzero(d):
            finals[(t, i)] = infos[i]["terminal_observation"].copy()
    assert any(np.any(d) for d in dones)  # episodes ended, and were reset
    for i in range(n):
        env = envs.HoverEnv()
        o, _ = env.reset(seed=seed + i)
        assert np.array_equal(o, obs[0][i])
        for t in range(steps):
            o, r, terminated, truncated, _ = env.step(actions[t, i])
            assert r == rewards[t][i] and (terminated or truncated) == dones[t][i], (i, t)
            if terminated or truncated:
                assert np.array_equal(o, finals[(t, i)])
                o, _ = env.reset()
            assert np.array_equal(o, obs[t + 1][i]), (i, t)


S1 = "scenarios/paper/s1_altitude_pd.yaml"


def test_the_pilot_flies_the_scenarios_flight_and_resting_on_the_ground_is_no_crash():
    scenario = quadsim.load_scenario(quadsim.ASSET_ROOT + "/" + S1)
    sim = quadsim.Sim(scenario)
    sim.run(scenario.duration_s)
    z = sim.telemetry()["z"]
    env = envs.ScenarioEnv(S1, action="pilot", arena_m=10.0, crash_speed_m_s=0.5)
    assert np.all(env.action_space.low == 0) and np.all(env.action_space.high == 0)
    env.reset(seed=0)
    for k in range(1500):  # 15 s at 100 Hz, the step to 5 m at 1 s
        obs, reward, terminated, truncated, _ = env.step(np.full(4, 123.0))  # ignored: clipped to zeros
        assert not terminated, k
        assert obs[2] == z[10 * k + 10] - (0.081 if k < 99 else 5.0), k  # the run's rows, at 1 kHz
    assert truncated
    strict = envs.ScenarioEnv(S1, action="pilot", arena_m=10.0)  # any contact: the rest on the ground
    strict.reset(seed=0)
    assert strict.step(np.zeros(4))[2]
    with pytest.raises(ValueError, match="^crash_speed_m_s must be >= 0$"):
        envs.ScenarioEnv(S1, crash_speed_m_s=-1.0)


@pytest.mark.parametrize("threads", [1, 2])
def test_a_vecenv_of_scenarios_flies_scenario_i_in_env_i(threads):
    scenarios = ["scenarios/envs/hover.yaml", "scenarios/envs/waypoints.yaml", "scenarios/envs/hover.yaml"]
    vec = quadsim.VecEnv(None, scenarios, threads=threads, start_dispersion_m=0.1)
    vec.reset(7)
    actions = np.full((3, 4), HOVER_RAD_S)
    steps = [vec.step(actions)[0].copy() for _ in range(50)]
    for i, name in enumerate(scenarios):
        env = envs.ScenarioEnv(name, start_dispersion_m=0.1, arena_m=3.0)
        env.reset(seed=7 + i)
        for t in range(50):
            assert np.array_equal(env.step(actions[i])[0], steps[t][i]), (i, t)
    with pytest.raises(ValueError, match="^n is 2 but 3 scenarios were given$"):
        quadsim.VecEnv(2, scenarios)


def test_wrong_actions_are_refused_naming_the_shape():
    env = envs.HoverEnv()
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"^action must have shape \(4,\), got \(2,\)$"):
        env.step([1.0, 2.0])
    with pytest.raises(ValueError, match="must be finite"):
        env.step([np.inf, 0, 0, 0])
    vec = quadsim.VecEnv(3, threads=2)
    vec.reset(0)
    with pytest.raises(ValueError, match=r"^actions must have shape \(3, 4\), got \(4, 3\)$"):
        vec.step(np.zeros((4, 3)))
    bad = np.zeros((3, 4))
    bad[1, 2] = np.nan
    with pytest.raises(ValueError, match="the actions must be finite"):
        vec.step(bad)


def euler_of(q):
    """Roll, pitch, yaw [rad] of q_WB (w, x, y, z), Z-Y-X as models/rigid_body.hpp's."""
    w, x, y, z = q
    return (np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)), np.arcsin(2 * (w * y - x * z)),
            np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)))


def test_thrust_attitude_holds_the_commanded_roll_and_pitch_and_turns_at_the_yaw_rate():
    env = envs.ScenarioEnv("scenarios/envs/hover.yaml", action="thrust_attitude")
    assert np.allclose(env.action_space.low[1:], [-0.5, -0.5, -6.0]) and np.allclose(env.action_space.high[1:],
                                                                                        [0.5, 0.5, 6.0])
    weight_N = 0.468 * 9.81
    env.reset(seed=1)
    phi_d, theta_d = 0.2, -0.1
    # Thrust that keeps the vertical component at the weight once tilted (E12's 1/(C C)).
    thrust_N = weight_N / (np.cos(phi_d) * np.cos(theta_d))
    for _ in range(150):  # 1.5 s at 100 Hz: the loops (0.15 s over 0.05 s, zeta 0.87) settled
        obs, *_ = env.step(np.array([thrust_N, phi_d, theta_d, 0.0]))
    phi, theta, _ = euler_of(obs[6:10])
    # The yaw rate asked for is the body rate r (the Euler yaw moved by q sin(phi) while
    # both tilted, 0.01 rad), held at 0.
    assert abs(phi - phi_d) < 2e-3 and abs(theta - theta_d) < 2e-3 and abs(obs[12]) < 1e-3
    assert abs(obs[5]) < 0.05  # the weight held: no climb or sink [m/s]
    env.reset(seed=1)
    for _ in range(100):
        obs, *_ = env.step(np.array([weight_N, 0.0, 0.0, 1.0]))
    assert abs(obs[12] - 1.0) < 1e-2  # r [rad/s]
    assert abs(euler_of(obs[6:10])[0]) < 2e-3  # level while it turns
