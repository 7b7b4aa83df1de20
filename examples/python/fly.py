#!/usr/bin/env python3
"""Load a scenario, fly it with its own pilot, then fly it again with your own rotor
commands from Python, and plot both altitudes with matplotlib (docs/python.md).

    PYTHONPATH=build/python python3 examples/python/fly.py [SCENARIO] [--out fly.png]
"""

import argparse

import matplotlib

matplotlib.use("Agg")  # files, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import quadsim  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default="assets/scenarios/hover.yaml")
    parser.add_argument("--out", default="fly.png")
    args = parser.parse_args()

    scenario = quadsim.load_scenario(args.scenario)
    sim = quadsim.Sim(scenario)
    sim.run(scenario.duration_s)  # the scenario's pilot: the flight `quadsim run` flies
    pilot = sim.telemetry()

    # Your own controller: rotor speeds from a proportional-derivative law on altitude.
    sim.reset()
    hover_rad_s, z_ref_m = pilot["w1"][-1], pilot["z_ref"][-1]
    for _ in range(int(round(scenario.duration_s / scenario.dt_s))):
        s = sim.state()
        w = hover_rad_s * (1.0 + 0.1 * (z_ref_m - s["p_W_m"][2]) - 0.05 * s["v_W_m_s"][2])
        sim.step(w_cmd=np.full(4, w))
    mine = sim.telemetry()

    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(pilot["t"], pilot["z_ref"], "k--", label="set point")
    ax.plot(pilot["t"], pilot["z"], label="the scenario's pilot")
    ax.plot(mine["t"], mine["z"], label="rotor speeds from Python")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("z [m]")
    ax.set_title(scenario.name)
    ax.legend()
    fig.savefig(args.out, dpi=100)
    print(f"{scenario.name}: final z {pilot['z'][-1]:.3f} m (pilot), {mine['z'][-1]:.3f} m (yours); plot in {args.out}")


if __name__ == "__main__":
    main()
