"""Rotor layouts: the "x" airframe against the "+" one and the closed forms. With the same
U the two produce the same body wrench (the mixer inverts each layout's allocation), so
where nothing saturates, motors are ideal and the rotors carry no angular momentum (whose
gyroscopic term depends on the rotor speeds, not their squares) they fly the same
trajectory to round-off; every preset hovers at the closed-form rotor speed; the SITL
bridges, whose motor tables are "+" frames, refuse an X by name."""

import os
import subprocess

import numpy as np
import pytest

import quadsim

CLI = os.environ["QUADSIM_CLI"]
GENTLE = {"airframe.motor.time_constant_s": 0.0, "airframe.rotor_inertia_kg_m2": 0.0,
          "initial.p_W_m": [0.1, -0.1, 0.9], "initial.euler_deg": [0.0, 0.0, 0.0]}


def flown(layout, backend, overrides):
    spec = quadsim.read_spec(os.path.join(quadsim.ASSET_ROOT, "scenarios", "hover.yaml"))
    for key, value in {**overrides, "airframe.layout": layout, "backend": backend}.items():
        spec[key] = value
    sim = quadsim.Sim(spec.compile())
    sim.run(spec.compile().duration_s)
    return sim.telemetry()


# Bullet holds each tick's wrench; the analytical backend's RK4 ramps the rotor speeds
# within a tick (rotors_at: w + w' t), and the squares of a ramp, (w + w' t)^2, split
# between the rotors differently in the two layouts: there the yaw differs by 8.8e-8 rad
# and the position by 1.5e-9 m at most (during the first second's manoeuvre).
@pytest.mark.parametrize("backend, tolerance", [("analytical", 1e-6), ("bullet", 1e-12)])
def test_an_x_flies_the_plus_trajectory_where_their_wrenches_agree(backend, tolerance):
    x, plus = flown("x", backend, GENTLE), flown("plus", backend, GENTLE)
    assert max(np.max(x[w]) for w in ("w1", "w2", "w3", "w4")) < 900.0  # below w_max = 1000 rad/s
    assert not np.array_equal(x["w1"], plus["w1"])  # the rotors differ ...
    for signal in ("x", "y", "z", "phi", "theta", "psi"):
        assert np.max(np.abs(x[signal] - plus[signal])) < tolerance, signal  # ... the flight does not
    # With the rotors' angular momentum, I_m (w1 - w2 + w3 - w4) differs with the speeds:
    # a real, small difference.
    with_momentum = {k: v for k, v in GENTLE.items() if k != "airframe.rotor_inertia_kg_m2"}
    x, plus = flown("x", backend, with_momentum), flown("plus", backend, with_momentum)
    assert 1e-9 < np.max(np.abs(x["psi"] - plus["psi"])) < 1e-3


# Each preset's mass and thrust coefficient (docs/airframes.md) and the scenario that
# hovers it before its first step at t = 2 s.
PRESETS = [("x_layout_steps.yaml", 0.468, 2.980e-6), ("crazyflie2_steps.yaml", 0.027, 2.3e-8),
           ("x500_steps.yaml", 2.0, 8.54858e-6)]


@pytest.mark.parametrize("scenario, mass_kg, k_N_s2", PRESETS)
def test_each_airframe_hovers_at_the_closed_form_rotor_speed(scenario, mass_kg, k_N_s2):
    spec = quadsim.read_spec(os.path.join(quadsim.ASSET_ROOT, "scenarios", "vehicles", scenario))
    spec["backend"] = "analytical"
    sim = quadsim.Sim(spec.compile())
    sim.run(1.9)  # before the first step
    w = sim.state()["w_rad_s"]
    closed = np.sqrt(mass_kg * 9.81 / (4 * k_N_s2))  # sqrt(m g / 4 k)
    assert np.max(np.abs(w / closed - 1.0)) < 1e-9, w


def test_the_sitl_bridges_refuse_an_x_by_name(tmp_path):
    scenario = os.path.join(quadsim.ASSET_ROOT, "scenarios", "sitl", "betaflight_takeoff_hover_land.yaml")
    result = subprocess.run([CLI, "run", scenario, "--set", "airframe.layout=x", "--out", str(tmp_path)],
                            capture_output=True, text=True)
    assert result.returncode != 0
    assert ("controller (sitl, betaflight): airframe.layout x has no motor table in the SITL bridges "
            "(plus only; docs/sitl.md)") in result.stderr, result.stderr
