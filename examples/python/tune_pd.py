#!/usr/bin/env python3
"""Tune the PD controller's altitude loop on the paper's S1 by a cross-entropy search,
256 rollouts per generation through quadsim.VecEnv (docs/python.md).

    PYTHONPATH=build/python python3 examples/python/tune_pd.py [--generations 8]

S1 (assets/scenarios/paper/s1_altitude_pd.yaml) is a step from the ground to z = 5 m at
t = 1 s: it excites the altitude loop alone (x, y and the attitude hold zero), so the
search is over the z loop's design (assets/rules/pd.yaml): its closed-loop poles -slow
and -fast [rad/s] and its derivative filter N [rad/s], in log space; the other loops keep
the shipped design. Each candidate is a scenario of its own (a copy of S1's spec with
the z loop's keys set, `controller.config.loops.z.poles_rad_s`), flown by its own PD
(`action="pilot"`) in environment i of one VecEnv. A rollout's cost is minus its return: the integral of |e_p| + 0.1 |v| + 0.05
|w_B| + 0.3 |e_psi| over the 15 s, plus 10 on a crash (a contact at 0.5 m/s or more; S1
starts resting on the ground). The search keeps the best candidate flown and prints the
costs of the shipped design and of the best, with their overshoot and settling time.
"""

import argparse
import os

import numpy as np

import quadsim

S1 = quadsim.read_spec(os.path.join(quadsim.ASSET_ROOT, "scenarios", "paper", "s1_altitude_pd.yaml"))
POLES, FILTER = "controller.config.loops.z.poles_rad_s", "controller.config.loops.z.derivative_filter_rad_s"
SHIPPED_Z = np.array(S1.numbers(POLES) + S1.numbers(FILTER))  # the shipped design's [slow, fast, N] [rad/s]
STEP_M = 5.0 - 0.081  # S1's step in z [m]
STEP_T_S = 1.0


def scenario_with(z):
    """S1 with the z loop's poles [slow, fast] and filter N [rad/s] (slow <= fast)."""
    spec = S1.copy()
    spec[POLES] = sorted(z[:2])
    spec[FILTER] = float(z[2])
    return spec.compile()


def rollouts(designs, threads):
    """Each design's cost, overshoot [%] and 2 % settling time after the step [s]."""
    vec = quadsim.VecEnv(None, [scenario_with(z) for z in designs], threads=threads, action="pilot",
                         start_dispersion_m=0.0, arena_m=10.0, crash_speed_m_s=0.5)
    n = vec.num_envs
    vec.reset(seed=0)
    cost, alive = np.zeros(n), np.ones(n, dtype=bool)
    steps = int(round(vec.scenario.duration_s / (10 * vec.scenario.dt_s)))
    e_z = np.zeros((steps, n))
    for k in range(steps):
        observations, rewards, dones, _ = vec.step()
        cost -= np.where(alive, rewards, 0.0)
        e_z[k] = np.where(alive, observations[:, 2], np.nan)  # an ended rollout's error: unknown
        alive &= ~dones
    t_s = (np.arange(steps) + 1) * 10 * vec.scenario.dt_s
    after = t_s > STEP_T_S
    overshoot = 100.0 * np.max(e_z[after], axis=0) / STEP_M
    outside = np.abs(e_z[after]) > 0.02 * STEP_M
    last_out = np.where(outside.any(axis=0), outside.shape[0] - 1 - np.argmax(outside[::-1], axis=0), -1)
    settling = t_s[after][np.minimum(last_out + 1, outside.shape[0] - 1)] - STEP_T_S
    return cost, overshoot, settling


def describe(label, z, cost, overshoot, settling):
    slow, fast = sorted(z[:2])
    print(f"{label}: cost {cost:.4f}  (z poles [{slow:.3f}, {fast:.3f}] rad/s, N {z[2]:.2f} rad/s; "
          f"overshoot {overshoot:.2f} %, settling {settling:.2f} s)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--generations", type=int, default=8)
    parser.add_argument("--population", type=int, default=256, help="rollouts per generation")
    parser.add_argument("--elite", type=float, default=0.1, help="the fraction refitting the distribution")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    args = parser.parse_args()

    shipped = rollouts([SHIPPED_Z], 1)
    describe("shipped gains", SHIPPED_Z, *(a[0] for a in shipped))

    rng = np.random.default_rng(args.seed)
    mean, std = np.log(SHIPPED_Z), np.full(3, 0.4)  # log space: the poles stay positive
    elites = max(2, int(round(args.elite * args.population)))
    best = (shipped[0][0], SHIPPED_Z, shipped[1][0], shipped[2][0])
    for g in range(args.generations):
        designs = np.exp(mean + std * rng.standard_normal((args.population, 3)))
        cost, overshoot, settling = rollouts(designs, args.threads)
        order = np.argsort(cost, kind="stable")
        if cost[order[0]] < best[0]:
            best = (cost[order[0]], designs[order[0]], overshoot[order[0]], settling[order[0]])
        elite = np.log(designs[order[:elites]])
        mean, std = elite.mean(axis=0), np.maximum(elite.std(axis=0), 0.02)
        print(f"generation {g + 1}: best {cost[order[0]]:.4f}, elite mean {cost[order[:elites]].mean():.4f}")
    describe("best found", best[1], best[0], best[2], best[3])


if __name__ == "__main__":
    main()
