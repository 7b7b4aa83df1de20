#!/usr/bin/env python3
"""The Python module's speed, one run printing every figure (docs/python.md):
  1. one environment (HoverEnv: 1 kHz physics, 100 Hz control, rotor speeds from Python,
     no PD): environment steps per second from Python against the same loop in C++
     (bench_env), and the Python overhead (target <= 15 %);
  2. VecEnv(64): environment steps per second with 1 and 2 worker threads, and the
     scaling (targets: >= 100,000 steps/s, >= 1.8x).
Usage: PYTHONPATH=build/python python3 bench/bench_python.py [--bench-env build/bench/bench_env] [--seconds S]
"""

import argparse
import os
import subprocess
import time

import numpy as np

import quadsim
from quadsim import envs

HOVER = np.full(4, 620.6)


def python_env_steps_per_s(seconds):
    env = envs.HoverEnv()
    env.reset(seed=0)
    steps, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        for _ in range(1000):
            _, _, terminated, truncated, _ = env.step(HOVER)
            if terminated or truncated:
                env.reset()
        steps += 1000
    return steps / (time.perf_counter() - start)


def vec_env_steps_per_s(threads, seconds, n=64):
    vec = quadsim.VecEnv(n, threads=threads)
    vec.reset(0)
    actions = np.tile(HOVER, (n, 1))
    steps, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        for _ in range(20):
            vec.step(actions)
        steps += 20 * n
    return steps / (time.perf_counter() - start)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bench-env", default=os.path.join(here, "..", "build", "bench", "bench_env"))
    parser.add_argument("--seconds", type=float, default=3.0, help="time per figure [s]")
    args = parser.parse_args()
    py = python_env_steps_per_s(args.seconds)
    cpp = float(subprocess.run([args.bench_env, "--steps", str(int(py * args.seconds))], check=True,
                               capture_output=True, text=True).stdout)
    py_again = python_env_steps_per_s(args.seconds)  # either side of the C++ run, for the noise
    print("1. one environment (HoverEnv, 100 Hz control, rotor speeds from Python)")
    print(f"   Python  {py:10.0f} and {py_again:10.0f} steps/s")
    print(f"   C++     {cpp:10.0f} steps/s   Python overhead {100 * (cpp / max(py, py_again) - 1):.1f} % (target <= 15 %)")
    one = vec_env_steps_per_s(1, args.seconds)
    two = vec_env_steps_per_s(2, args.seconds)
    print("2. VecEnv(64)")
    print(f"   1 thread  {one:10.0f} steps/s")
    print(f"   2 threads {two:10.0f} steps/s (target >= 100,000)   scaling {two / one:.2f}x (target >= 1.8x)")


if __name__ == "__main__":
    main()
