"""quadsim fit end to end: logs flown by quadsim from known airframes, with Gaussian
noise added to each measured column. fit/x500_excitation.yaml (the X500 moved away from
its preset in every fitted parameter) is fitted from its rotor speeds, and
fit/crazyflie2_excitation.yaml from its throttles and battery voltage through the
electric motor, each from its preset: each parameter within 3 of its standard errors,
the thrust and torque coefficients within 2 %, the inertia within 5 %. The fitted
airframe.yaml flies as a scenario's airframe block; the held-out prediction error is
printed for each window and the fit's is below the base's; a log of another vehicle (a
"+" base for an X log) fits worse; the same log gives the same bytes; bad logs get one
message, exit 2."""

import csv
import json
import os
import subprocess

import numpy as np
import pytest

import quadsim

CLI = os.environ["QUADSIM_CLI"]
SCENARIO = os.path.join(quadsim.ASSET_ROOT, "scenarios", "fit", "x500_excitation.yaml")
def truth_of(scenario, keys):
    """The airframe `scenario` flies, at the fit's keys ("inertia_kg_m2[2]", "motor.time_constant_s")."""
    spec = quadsim.read_spec(scenario)
    def value(key):
        name, _, index = key.partition("[")
        v = spec["airframe." + name]
        return v[int(index[:-1])] if index else v
    return {key: value(key) for key in keys}


TRUTH = truth_of(SCENARIO, ["thrust_coeff_N_s2", "drag_torque_coeff_Nm_s2", "inertia_kg_m2[0]", "inertia_kg_m2[1]",
                            "inertia_kg_m2[2]", "linear_drag_kg_s[0]", "linear_drag_kg_s[1]", "linear_drag_kg_s[2]",
                            "motor.time_constant_s", "motor.time_constant_down_s"])
BANDS = {"thrust_coeff_N_s2": 0.02, "drag_torque_coeff_Nm_s2": 0.02, "inertia_kg_m2[0]": 0.05,
         "inertia_kg_m2[1]": 0.05, "inertia_kg_m2[2]": 0.05}
# The noise added to the logged columns: mocap-grade pose, a gyro's rate noise, rotor
# speeds from ESC telemetry.
NOISE = {"x": 1e-3, "y": 1e-3, "z": 1e-3, "vx": 0.01, "vy": 0.01, "vz": 0.01, "phi": np.radians(0.1),
         "theta": np.radians(0.1), "psi": np.radians(0.1), "p": 5e-3, "q": 5e-3, "r": 5e-3,
         "w1": 0.5, "w2": 0.5, "w3": 0.5, "w4": 0.5}
FIT = "k_thrust,k_torque,inertia,drag,motor_time_constant"


@pytest.fixture(scope="module")
def noisy_log(tmp_path_factory):
    run = tmp_path_factory.mktemp("run")
    subprocess.run([CLI, "run", SCENARIO, "--no-plots", "-q", "--out", str(run)], check=True)
    with open(run / "telemetry.csv") as f:
        rows = list(csv.DictReader(f))
    rng = np.random.default_rng(11)
    for row in rows:
        for column, sigma in NOISE.items():
            row[column] = repr(float(row[column]) + rng.normal(0.0, sigma))
    log = run / "noisy.csv"
    with open(log, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)
    return log


def fitted(log, out, base="x500", extra=(), fit=FIT):
    result = subprocess.run([CLI, "fit", str(log), "--airframe", base, "--fit", fit, "--out", str(out), "--no-plots",
                             *extra], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    return json.loads((out / "fit.json").read_text()), result.stdout


def assert_recovered(fit, truth, other_band):
    """Each of the truth's values within 3 standard errors, and within BANDS (other_band for the rest)."""
    values = {p["key"]: p for p in fit["parameters"]}
    assert sorted(values) == sorted(truth)
    for key, value in truth.items():
        v = values[key]
        assert abs(v["fitted"] - value) < 3 * v["std_error"], (key, v)
        assert abs(v["fitted"] / value - 1) < BANDS.get(key, other_band), (key, v)


def test_a_noisy_log_gives_each_parameter_within_three_standard_errors(noisy_log, tmp_path):
    fit, stdout = fitted(noisy_log, tmp_path)
    assert_recovered(fit, TRUTH, 0.15)
    for window, row in zip((0.5, 1.0, 2.0), fit["prediction"]):
        assert row["window_s"] == window
        assert row["fitted"]["position_rms_m"] < 0.2 * row["base"]["position_rms_m"], row
        assert row["fitted"]["attitude_rms_deg"] < 0.2 * row["base"]["attitude_rms_deg"], row
    for window in ("0.5 s", "1 s", "2 s"):
        assert any(line.startswith(window + " ") for line in stdout.splitlines()), stdout
    assert fit["training"]["rows"] == 21000 and fit["held_out"]["rows"] == 9001


def test_the_fitted_airframe_block_flies_in_a_scenario_with_the_fitted_values(noisy_log, tmp_path):
    fit, _ = fitted(noisy_log, tmp_path)
    block = (tmp_path / "airframe.yaml").read_text()
    assert block.startswith("# quadsim fit ") and "\nairframe:\n  preset: x500\n" in block, block
    with open(SCENARIO) as f:
        text = f.read()
    start, end = text.index("airframe:\n"), text.index("initial:\n")
    scenario = text[:start] + block.split("\n", 1)[1] + text[end:]
    path = tmp_path / "fitted.yaml"
    path.write_text(scenario)
    spec = quadsim.read_spec(str(path))
    values = {p["key"]: p["fitted"] for p in fit["parameters"]}
    assert spec["airframe.thrust_coeff_N_s2"] == values["thrust_coeff_N_s2"]
    assert spec["airframe.inertia_kg_m2"][2] == values["inertia_kg_m2[2]"]
    assert spec["airframe.motor.time_constant_down_s"] == values["motor.time_constant_down_s"]
    result = subprocess.run([CLI, "run", str(path), "--set", "duration_s=2", "--no-plots", "-q", "--out",
                             str(tmp_path / "run")], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr


def test_a_plus_base_fits_the_x_log_worse(noisy_log, tmp_path):
    right, _ = fitted(noisy_log, tmp_path / "right")
    plus = tmp_path / "x500_plus.yaml"
    plus.write_text("name: x500_plus\nairframe:\n  preset: x500\n  layout: plus\n")
    wrong, _ = fitted(noisy_log, tmp_path / "wrong", base=str(plus))
    for r, w in zip(right["prediction"], wrong["prediction"]):
        assert w["fitted"]["position_rms_m"] > 3 * r["fitted"]["position_rms_m"], (r, w)
        assert w["fitted"]["attitude_rms_deg"] > 3 * r["fitted"]["attitude_rms_deg"], (r, w)


def test_the_same_log_gives_the_same_bytes_and_columns_map(noisy_log, tmp_path):
    fitted(noisy_log, tmp_path / "a")
    renamed = tmp_path / "renamed.csv"
    text = noisy_log.read_text()
    header, rest = text.split("\n", 1)
    renamed.write_text(header.replace("w1,", "m1,").replace(",p,", ",gyro_x,") + "\n" + rest)
    fitted(renamed, tmp_path / "b", extra=("--columns", "w1=m1,p=gyro_x"))
    a = json.loads((tmp_path / "a" / "fit.json").read_text())
    b = json.loads((tmp_path / "b" / "fit.json").read_text())
    assert a["parameters"] == b["parameters"] and a["prediction"] == b["prediction"]
    fitted(noisy_log, tmp_path / "c")
    for name in ("fit.json", "airframe.yaml", "prediction.csv"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "c" / name).read_bytes(), name


def bad(args, tmp_path):
    result = subprocess.run([CLI, "fit", *args, "--out", str(tmp_path / "out"), "--no-plots"], capture_output=True,
                            text=True)
    assert result.returncode == 2, (result.stdout, result.stderr)
    assert not (tmp_path / "out" / "fit.json").exists()
    return result.stderr.strip()


def test_bad_logs_and_options_get_one_message_and_exit_2(noisy_log, tmp_path):
    no_w3 = tmp_path / "no_w3.csv"
    no_w3.write_text(noisy_log.read_text().replace(",w3,", ",w_3,", 1))
    assert bad([str(no_w3), "--airframe", "x500", "--fit", "k_thrust"], tmp_path) == (
        f"{no_w3}:1:1: missing column 'w3' (or u1 .. u4 and battery_V); map another name with --columns w3=NAME")
    lines = noisy_log.read_text().split("\n")
    short = tmp_path / "short.csv"
    short.write_text("\n".join(lines[:1001]) + "\n")
    fields = lines[5].split(",")
    fields[13] = "-1"
    lines[5] = ",".join(fields)
    negative = tmp_path / "negative.csv"
    negative.write_text("\n".join(lines))
    message = bad([str(negative), "--airframe", "x500", "--fit", "k_thrust"], tmp_path)
    assert message.startswith(f"{negative}:6:") and message.endswith(": a rotor speed must be >= 0 [rad/s]"), message
    assert bad([str(short), "--airframe", "x500", "--fit", "k_thrust"], tmp_path) == (
        f"{short}: the held-out part (the log's last 30 %, t = 0.7 .. 0.999 s) is shorter than the 2 s "
        "prediction window; log a longer flight")
    assert bad([str(noisy_log), "--airframe", "x501", "--fit", "k_thrust"], tmp_path).startswith(
        "no airframe preset named 'x501' (")
    assert "--fit: k_trust not in" in bad([str(noisy_log), "--airframe", "x500", "--fit", "k_trust"], tmp_path)
    assert bad([str(tmp_path / "none.csv"), "--airframe", "x500", "--fit", "k_thrust"], tmp_path) == (
        f"{tmp_path / 'none.csv'}: flight log not found")


CF_SCENARIO = os.path.join(quadsim.ASSET_ROOT, "scenarios", "fit", "crazyflie2_excitation.yaml")


@pytest.fixture(scope="module")
def throttle_log(tmp_path_factory):
    """The Crazyflie's flight as a log of throttles and battery voltage, no rotor speeds:
    telemetry.csv's pose, velocity and rates with power.csv's u1..u4 and battery_V, noise
    on every measured column (a 10 mV voltage sense; the throttles are the ESCs' own)."""
    run = tmp_path_factory.mktemp("cf")
    subprocess.run([CLI, "run", CF_SCENARIO, "--no-plots", "-q", "--out", str(run)], check=True)
    with open(run / "telemetry.csv") as f:
        telemetry = list(csv.DictReader(f))
    with open(run / "power.csv") as f:
        power = list(csv.DictReader(f))
    state = ["t", "x", "y", "z", "vx", "vy", "vz", "phi", "theta", "psi", "p", "q", "r"]
    rng = np.random.default_rng(12)
    log = run / "throttles.csv"
    with open(log, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(state + ["u1", "u2", "u3", "u4", "battery_V"])
        for t, p in zip(telemetry, power):
            assert t["t"] == p["t"]
            row = [float(t[c]) + rng.normal(0.0, NOISE.get(c, 0.0)) for c in state]
            row += [float(p[c]) for c in ("u1", "u2", "u3", "u4")] + [float(p["battery_V"]) + rng.normal(0.0, 0.01)]
            writer.writerow([repr(v) for v in row])
    return log


def test_a_log_of_throttles_and_battery_voltage_fits_through_the_electric_motor(throttle_log, tmp_path):
    truth = truth_of(CF_SCENARIO, ["thrust_coeff_N_s2", "drag_torque_coeff_Nm_s2", "inertia_kg_m2[0]",
                                   "inertia_kg_m2[1]", "inertia_kg_m2[2]", "motor.time_constant_s",
                                   "motor.time_constant_down_s"])
    fit, _ = fitted(throttle_log, tmp_path, base="crazyflie2", fit="k_thrust,k_torque,inertia,motor_time_constant")
    assert_recovered(fit, truth, 0.05)
    for row in fit["prediction"]:
        assert row["fitted"]["position_rms_m"] < 0.1 * row["base"]["position_rms_m"], row
    # 10 motor time constants (0.72 s) are left for the rotors' unknown initial speeds.
    assert fit["training"]["equation_error"]["windows"] == 200, fit["training"]
    plus_no_motor = bad([str(throttle_log), "--airframe", "x500", "--fit", "k_thrust"], tmp_path)
    assert plus_no_motor == (f"{throttle_log}: a log of throttles and battery voltages (u1 .. u4, battery_V) needs "
                             "the base's motor.electric to turn them into rotor speeds (docs/propulsion.md)")
