"""quadsim fit end to end: a log flown by quadsim from a known airframe
(fit/x500_excitation.yaml, the X500 moved away from its preset in every fitted
parameter), with Gaussian noise added to each logged
column, fitted from the preset: each parameter within 3 of its standard errors, the thrust
and torque coefficients within 2 %, the inertia within 5 %; the fitted airframe.yaml
flies as a scenario's airframe block; the held-out prediction error is printed for each
window and the fit's is below the base's; a log of another vehicle (a "+" base for an X
log) fits worse; the same log gives the same bytes; bad logs get one message, exit 2."""

import csv
import json
import os
import subprocess

import numpy as np
import pytest

import quadsim

CLI = os.environ["QUADSIM_CLI"]
SCENARIO = os.path.join(quadsim.ASSET_ROOT, "scenarios", "fit", "x500_excitation.yaml")
# The airframe the scenario flies, by the fit's keys.
SPEC = quadsim.read_spec(SCENARIO)
TRUTH = {"thrust_coeff_N_s2": SPEC["airframe.thrust_coeff_N_s2"],
         "drag_torque_coeff_Nm_s2": SPEC["airframe.drag_torque_coeff_Nm_s2"],
         **{f"inertia_kg_m2[{i}]": SPEC["airframe.inertia_kg_m2"][i] for i in range(3)},
         **{f"linear_drag_kg_s[{i}]": SPEC["airframe.linear_drag_kg_s"][i] for i in range(3)},
         "motor.time_constant_s": SPEC["airframe.motor.time_constant_s"],
         "motor.time_constant_down_s": SPEC["airframe.motor.time_constant_down_s"]}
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


def fitted(log, out, base="x500", extra=()):
    result = subprocess.run([CLI, "fit", str(log), "--airframe", base, "--fit", FIT, "--out", str(out), "--no-plots",
                             *extra], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    return json.loads((out / "fit.json").read_text()), result.stdout


def test_a_noisy_log_gives_each_parameter_within_three_standard_errors(noisy_log, tmp_path):
    fit, stdout = fitted(noisy_log, tmp_path)
    values = {p["key"]: p for p in fit["parameters"]}
    assert sorted(values) == sorted(TRUTH)
    for key, truth in TRUTH.items():
        v = values[key]
        assert abs(v["fitted"] - truth) < 3 * v["std_error"], (key, v)
        assert abs(v["fitted"] / truth - 1) < BANDS.get(key, 0.15), (key, v)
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
        f"{no_w3}:1:1: missing column 'w3'; map another name with --columns w3=NAME")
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
