"""The Python module against the command line: the same scenario and seed give the same
telemetry bit for bit, resets are reproducible and do not grow memory, bad scenarios
raise ScenarioError with the command line's message, and bad actions raise ValueError
naming the shape expected. Run by CTest (python.tests) with PYTHONPATH=build/python."""

import os
import resource
import subprocess

import numpy as np
import pytest

import quadsim

SOURCE = os.environ["QUADSIM_SOURCE"]
CLI = os.environ["QUADSIM_CLI"]
SCENARIOS = os.path.join(SOURCE, "assets", "scenarios")
BAD = os.path.join(SOURCE, "tests", "data", "bad")


def cli_telemetry(scenario_file, out_dir):
    subprocess.run([CLI, "run", scenario_file, "--out", str(out_dir), "--no-plots", "--quiet"], check=True)
    with open(os.path.join(out_dir, "telemetry.csv")) as f:
        header = f.readline().strip().split(",")
    # Shortest round-trip numbers parse back to the same doubles.
    return header, np.loadtxt(os.path.join(out_dir, "telemetry.csv"), delimiter=",", skiprows=1)


def ticks(scenario):
    return int(round(scenario.duration_s / scenario.dt_s))


@pytest.mark.parametrize("name", ["hover_noisy.yaml", "collision/pole.yaml"])
def test_stepping_from_python_logs_the_command_lines_telemetry_bit_for_bit(name, tmp_path):
    file = os.path.join(SCENARIOS, name)
    header, expected = cli_telemetry(file, tmp_path / "cli")
    scenario = quadsim.load_scenario(file)
    sim = quadsim.Sim(scenario)
    for _ in range(ticks(scenario)):
        sim.step()
    columns = sim.telemetry()
    assert list(columns) == header
    got = np.column_stack([columns[c] for c in header])
    assert got.shape == expected.shape
    # every bit: == on doubles, NaN (a value not commanded, the first row's phi_cmd) equal to itself
    assert np.array_equal(got, expected, equal_nan=True)


def test_run_equals_stepping_and_reset_with_a_seed_replays_the_episode():
    scenario = quadsim.load_scenario(os.path.join(SCENARIOS, "hover_noisy.yaml"))
    sim = quadsim.Sim(scenario)
    sim.run(2.0)
    ran = sim.telemetry()
    sim.reset()
    for _ in range(2000):
        sim.step()
    stepped = sim.telemetry()
    assert all(np.array_equal(ran[c], stepped[c], equal_nan=True) for c in ran)
    episodes = []
    for seed in (7, 7, 8):
        sim.reset(seed=seed)
        sim.run(1.0)
        episodes.append(sim.telemetry()["x"])
    assert np.array_equal(episodes[0], episodes[1])
    assert not np.array_equal(episodes[0], episodes[2])  # the noise differs


def test_open_loop_commands_and_state():
    scenario = quadsim.Scenario.from_yaml("initial: {p_W_m: [0, 0, 5]}\nduration_s: 2\n", "drop.yaml")
    sim = quadsim.Sim(scenario)
    z0 = sim.state()["p_W_m"][2]
    for _ in range(500):
        sim.step(w_cmd=np.zeros(4))
    s = sim.state()
    assert s["w_cmd_rad_s"].tolist() == [0.0] * 4
    assert s["p_W_m"][2] < z0 - 0.5 and s["v_W_m_s"][2] < -2.0  # falling
    assert s["q_WB"].shape == (4,) and abs(np.linalg.norm(s["q_WB"]) - 1.0) < 1e-12
    sim.reset(state={"p_W_m": [1.0, 2.0, 3.0]})
    assert sim.state()["p_W_m"].tolist() == [1.0, 2.0, 3.0] and sim.t_s == 0.0


def test_sensors_read_the_site_exactly_without_noise():
    # The site's origin at 10 m up: the GPS reports its latitude and longitude, the
    # barometer the ISA altitude above sea level, the magnetometer the field's intensity.
    scenario = quadsim.Scenario.from_yaml(
        "initial: {p_W_m: [0, 0, 10]}\nworld: {site: {latitude_deg: -33.9, longitude_deg: 18.4, altitude_m: 20}}\n",
        "cape_town.yaml")
    sim = quadsim.Sim(scenario)
    sim.run(0.2)
    s = sim.sensors()
    assert s["gps"]["fix"] == 3 and s["gps"]["satellites"] == 12
    assert abs(s["gps"]["latitude_deg"] + 33.9) < 1e-6 and abs(s["gps"]["longitude_deg"] - 18.4) < 1e-6
    assert abs(s["gps"]["altitude_m"] - 30.0) < 0.01  # falling for the 0.1 s of latency
    assert abs(s["baro"]["altitude_m"] - (20.0 + sim.state()["p_W_m"][2])) < 1e-6
    assert abs(np.linalg.norm(s["mag"]["field_B_uT"]) - 48.0) < 1e-9


def test_bad_scenarios_raise_scenario_error_with_the_command_lines_message(monkeypatch):
    with open(os.path.join(BAD, "expected.txt")) as f:
        rows = [line.rstrip("\n").split("\t") for line in f if line.strip() and not line.startswith("#")]
    monkeypatch.chdir(BAD)  # the corpus names its files relative to its folder, as the command line runs them
    for file, rc, message in rows:
        with pytest.raises(quadsim.ScenarioError) as e:
            quadsim.load_scenario(file)
        assert message in str(e.value), file
    assert len(rows) >= 30
    with pytest.raises(quadsim.ScenarioError, match=r"^<yaml>.yaml:1:21: 'airframe.mass_kg' must be > 0 \(got -1\)$"):
        quadsim.Scenario.from_yaml("airframe: {mass_kg: -1}\n")
    assert issubclass(quadsim.ScenarioError, ValueError)


def test_relative_paths_follow_the_command_lines_rule(monkeypatch, tmp_path):
    # The current directory first, then the asset root (world/assets.hpp find_file).
    monkeypatch.chdir(tmp_path)
    shipped = quadsim.load_scenario("scenarios/hover.yaml")
    assert os.path.realpath(shipped.file) == os.path.realpath(os.path.join(quadsim.ASSET_ROOT, "scenarios/hover.yaml"))
    os.mkdir("scenarios")
    with open(os.path.join(SCENARIOS, "hover.yaml")) as f:
        text = f.read().replace("name: hover", "name: my_hover")
    with open("scenarios/hover.yaml", "w") as f:
        f.write(text)
    assert quadsim.load_scenario("scenarios/hover.yaml").name == "my_hover"
    with pytest.raises(quadsim.ScenarioError) as e:
        quadsim.load_scenario("scenarios/nowhere.yaml")
    assert str(e.value).startswith(
        "scenarios/nowhere.yaml: scenario file not found (looked for scenarios/nowhere.yaml, then "), str(e.value)


def test_wrong_actions_raise_value_error_naming_the_shape():
    sim = quadsim.Sim(quadsim.load_scenario(os.path.join(SCENARIOS, "hover.yaml")))
    with pytest.raises(ValueError, match=r"^w_cmd must have shape \(4,\), got \(3,\)$"):
        sim.step(w_cmd=[1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match=r"^U must have shape \(4,\), got \(2, 2\)$"):
        sim.step(U=np.zeros((2, 2)))
    with pytest.raises(ValueError, match=r"^w_cmd must be finite"):
        sim.step(w_cmd=[600.0, np.nan, 600.0, 600.0])
    with pytest.raises(ValueError, match="not both"):
        sim.step(w_cmd=np.zeros(4), U=np.zeros(4))
    assert sim.tick == 0  # nothing stepped


def test_ten_thousand_resets_keep_peak_memory_flat():
    sim = quadsim.Sim(quadsim.load_scenario(os.path.join(SCENARIOS, "hover.yaml")))

    def episodes(n):
        for i in range(n):
            sim.reset(seed=i)
            for _ in range(10):
                sim.step()
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # KiB

    after_1000 = episodes(1000)
    after_10000 = episodes(9000)
    assert after_10000 - after_1000 < 2048, (after_1000, after_10000)


def test_render_puts_the_vehicle_where_the_pinhole_camera_projects_it(tmp_path):
    camera = tmp_path / "side.yaml"
    camera.write_text("rig: look_at\nwidth_px: 320\nheight_px: 240\nfov_y_deg: 60\neye_W: [3, 0, 1]\ntarget_W: [0, 0, 1]\n")
    sim = quadsim.Sim(quadsim.Scenario.from_yaml("initial: {p_W_m: [0, 0, 1]}\n", "side.yaml"))
    sim.reset(state={"p_W_m": [0.0, 0.4, 1.0]})
    seen, range_m = sim.render(str(camera), depth=True)
    sim.reset(state={"p_W_m": [0.0, -40.0, 1.0]})  # out of the picture
    empty = sim.render(str(camera))
    assert seen.shape == (240, 320, 3) and seen.dtype == np.uint8 and range_m.shape == (240, 320)
    # Camera x (right) is world +y seen from +x: u = cx + f y / d, v = cy, f = (H / 2) / tan(fov / 2).
    f_px = 120.0 / np.tan(np.radians(30.0))
    u, v = 160.0 + f_px * 0.4 / 3.0, 120.0
    changed = np.abs(seen.astype(int) - empty.astype(int)).sum(axis=2) > 30
    assert changed[int(v), int(u)]
    columns = np.flatnonzero(changed[int(v)])
    assert abs(0.5 * (columns.min() + columns.max() + 1) - u) < 3.0  # the hub's row is centred on u
    assert 2.7 < range_m[int(v), int(u)] < 3.0  # the airframe's near side, under 0.3 m before the centre
