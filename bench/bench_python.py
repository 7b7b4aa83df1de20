#!/usr/bin/env python3
"""The Python module's speed, one run printing every figure (docs/python.md):
  1. one environment (HoverEnv: 1 kHz physics, 100 Hz control, rotor speeds from Python,
     no PD): environment steps per second from Python against the same loop in C++
     (bench_env), and the Python overhead (target <= 15 %);
  2. VecEnv(64): environment steps per second with 1 and 2 worker threads, and the
     scaling (targets: >= 100,000 steps/s, >= 1.8x); and on 2 threads, the arrays
     returned as new copies (the default, Stable-Baselines3's contract) against views of
     the buffers (copy=False) (target: >= 150,000 steps/s with the copies);
  3. a controller written in Python (quadsim.run): hover.yaml's 10 s at 500 Hz control
     flown by the built-in PD, by a Python controller that returns a constant command
     (what a call costs: the GIL, the measurement's copy, the command's conversion) and by
     a NumPy PD, and the cost per call against the built-in's.
  4. camera observations: HoverEnv's steps per second with the state alone and with the
     64x48 sensor's RGB and range at every step (observation="rgbd"), and the cost of a
     frame;
  5. domain randomization: VecEnv(64) on 2 threads with each episode's mass and wind drawn
     (a new world per episode, built on the workers) against the same without, episodes
     of 0.5 s (50 steps) so that resets weigh, and the cost of a randomized reset.
Each pair of figures is timed in alternating rounds (the machines here are shared and
their speed drifts): the best of each, and the median of the rounds' ratios. The two
cores of a shared virtual machine can differ in speed by a third (another tenant on
one), and two busy cores are each slower than one alone: part 1 runs on one core, and
part 2 also times two bench_env processes at once against one alone, the most that two
threads can scale there and then.
Usage: PYTHONPATH=build/python python3 bench/bench_python.py [--bench-env build/bench/bench_env]
       [--seconds S] [--rounds N]
"""

import argparse
import os
import subprocess
import time

import numpy as np

import quadsim
from quadsim import envs

HOVER = np.full(4, 620.6)


def python_env_steps_per_s(env, seconds):
    steps, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        for _ in range(1000):
            _, _, terminated, truncated, _ = env.step(HOVER)
            if terminated or truncated:
                env.reset()
        steps += 1000
    return steps / (time.perf_counter() - start)


def cpp_env_steps_per_s(bench_env, steps):
    return float(subprocess.run([bench_env, "--steps", str(steps)], check=True, capture_output=True, text=True).stdout)


def machine_pair_steps_per_s(bench_env, steps, cores):
    """Two bench_env processes at once, one pinned to each core: their summed rate."""
    runs = [subprocess.Popen(["taskset", "-c", str(core), bench_env, "--steps", str(steps)], stdout=subprocess.PIPE,
                             text=True) for core in cores[:2]]
    return sum(float(run.communicate()[0]) for run in runs)


def vec_env_steps_per_s(vec, seconds):
    actions = np.tile(HOVER, (vec.num_envs, 1))
    steps, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        for _ in range(20):
            vec.step(actions)
        steps += 20 * vec.num_envs
    return steps / (time.perf_counter() - start)


class Constant:
    """The least a Python controller can do: hover thrust, no torque."""

    command = "control"

    def __call__(self, t_s, m):
        return (0.468 * 9.81, 0.0, 0.0, 0.0)


class NumpyPd:
    """A PD on position and attitude in NumPy, as a user might write one."""

    command = "control"

    def __call__(self, t_s, m):
        a = 4.0 * (m.reference_p_W_m - m.p_W_m) - 4.0 * m.v_W_m_s
        eta_d = np.array([-a[1] / 9.81, a[0] / 9.81, m.reference_psi_rad])
        tau = np.array([4.856e-3, 4.856e-3, 8.801e-3]) * (225.0 * (eta_d - m.eta_rad) - 30.0 * m.w_B_rad_s)
        return [0.468 * (9.81 + a[2]) / (np.cos(m.eta_rad[0]) * np.cos(m.eta_rad[1])), *tau]


RANDOMIZE = [{"key": "airframe.mass_kg", "mode": "scale", "uniform": {"low": 0.8, "high": 1.2}},
             {"key": "world.wind.mean_W_m_s[0]", "normal": {"mean": 0.0, "std": 1.0}}]


def short_hover():
    """HoverEnv's scenario cut to 0.5 s."""
    spec = quadsim.read_spec(os.path.join(quadsim.ASSET_ROOT, "scenarios", "envs", "hover.yaml"))
    spec["duration_s"] = 0.5
    return spec.compile()


def run_seconds(scenario):
    start = time.perf_counter()
    quadsim.run(scenario)
    return time.perf_counter() - start


def interleaved(rounds, a, b):
    """a() and b() in turn, `rounds` times: each one's best, and the median of b / a over
    the rounds. This machine is shared: its speed drifts by tens of percent over seconds,
    so the two sides of a ratio are timed in alternation, each round a pair close in time."""
    pairs = [(a(), b()) for _ in range(rounds)]
    return max(p[0] for p in pairs), max(p[1] for p in pairs), float(np.median([p[1] / p[0] for p in pairs]))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bench-env", default=os.path.join(here, "..", "build", "bench", "bench_env"))
    parser.add_argument("--seconds", type=float, default=0.5, help="time per figure per round [s]")
    parser.add_argument("--rounds", type=int, default=8)
    args = parser.parse_args()
    cores = sorted(os.sched_getaffinity(0))
    os.sched_setaffinity(0, cores[:1])  # Python and C++ on one core (bench_env inherits it): cores differ
    env = envs.HoverEnv()
    env.reset(seed=0)
    steps = int(python_env_steps_per_s(env, args.seconds) * args.seconds)
    py, cpp, ratio = interleaved(args.rounds, lambda: python_env_steps_per_s(env, args.seconds),
                                 lambda: cpp_env_steps_per_s(args.bench_env, steps))
    print(f"1. one environment (HoverEnv, 100 Hz control, rotor speeds from Python), best of {args.rounds} rounds")
    print(f"   Python  {py:10.0f} steps/s")
    print(f"   C++     {cpp:10.0f} steps/s   Python overhead {100 * (cpp / py - 1):.1f} % of the bests, "
          f"{100 * (ratio - 1):.1f} % the median round (target <= 15 %)")
    os.sched_setaffinity(0, cores)  # before the workers start: they inherit it
    one, two = quadsim.VecEnv(64, threads=1), quadsim.VecEnv(64, threads=2)
    one.reset(0)
    two.reset(0)
    one_rate, two_rate, scaling = interleaved(args.rounds, lambda: vec_env_steps_per_s(one, args.seconds),
                                              lambda: vec_env_steps_per_s(two, args.seconds))
    alone, together = interleaved(3, lambda: cpp_env_steps_per_s(args.bench_env, steps),
                                  lambda: machine_pair_steps_per_s(args.bench_env, steps, cores))[:2]
    print(f"2. VecEnv(64), best of {args.rounds} rounds")
    print(f"   1 thread  {one_rate:10.0f} steps/s")
    print(f"   2 threads {two_rate:10.0f} steps/s (target >= 100,000)   scaling {two_rate / one_rate:.2f}x of the bests, "
          f"{scaling:.2f}x the median round (target >= 1.8x)")
    print(f"   the machine: two bench_env processes at once, one per core, {together / alone:.2f}x one alone "
          f"({together:.0f} against {alone:.0f} steps/s): the most two threads can scale here now")
    views = quadsim.VecEnv(64, threads=2, copy=False)
    views.reset(0)
    copied, viewed, cost = interleaved(args.rounds, lambda: vec_env_steps_per_s(two, args.seconds),
                                       lambda: vec_env_steps_per_s(views, args.seconds))
    print(f"   2 threads, new arrays each step (copy=True) {copied:10.0f} steps/s (target >= 150,000)   "
          f"views (copy=False) {viewed:10.0f} steps/s   {viewed / copied:.3f}x of the bests, {cost:.3f}x the median round")
    hover = os.path.join(quadsim.ASSET_ROOT, "scenarios", "hover.yaml")
    builtin = quadsim.read_spec(hover).compile()
    calls = int(round(builtin.duration_s * 500))  # hover.yaml's control rate: 500 Hz
    print(f"3. a controller in Python: hover.yaml, {builtin.duration_s:g} s, {calls} control calls, best of {args.rounds}")
    for label, controller in (("constant", Constant), ("NumPy PD", NumpyPd)):
        python = quadsim.read_spec(hover, {"controller.type": "mine"}, {"mine": controller}).compile()
        pd_s, py_s = (1.0 / x for x in interleaved(args.rounds, lambda: 1.0 / run_seconds(builtin),
                                                   lambda: 1.0 / run_seconds(python))[:2])
        print(f"   built-in PD {1e3 * pd_s:7.1f} ms   Python ({label}) {1e3 * py_s:7.1f} ms   "
              f"{1e6 * (py_s - pd_s) / calls:5.2f} us more per call")
    state, images = envs.HoverEnv(), envs.HoverEnv(observation="rgbd")
    state.reset(seed=0)
    images.reset(seed=0)
    plain, seeing = interleaved(args.rounds, lambda: python_env_steps_per_s(state, args.seconds),
                                lambda: python_env_steps_per_s(images, args.seconds))[:2]
    print(f"4. camera observations (HoverEnv, the 64x48 sensor's RGB and range each step), best of {args.rounds}")
    print(f"   state only {plain:10.0f} steps/s   with images {seeing:8.0f} steps/s   "
          f"{1e6 * (1 / seeing - 1 / plain):.0f} us per frame")
    scenario = short_hover()
    fixed, drawn = (quadsim.VecEnv(64, scenario, threads=2, randomize=r) for r in (None, RANDOMIZE))
    fixed.reset(0)
    drawn.reset(0)
    same, randomized = interleaved(args.rounds, lambda: vec_env_steps_per_s(fixed, args.seconds),
                                   lambda: vec_env_steps_per_s(drawn, args.seconds))[:2]
    steps_per_episode = int(round(scenario.duration_s / (10 * scenario.dt_s)))
    print(f"5. domain randomization (VecEnv(64), 2 threads, episodes of {steps_per_episode} steps), best of {args.rounds}")
    print(f"   fixed plant {same:10.0f} steps/s   mass and wind drawn per episode {randomized:10.0f} steps/s   "
          f"{randomized / same:.3f}x, {1e6 * steps_per_episode * 2 * (1 / randomized - 1 / same):.0f} us per reset "
          f"on a thread")


if __name__ == "__main__":
    main()
