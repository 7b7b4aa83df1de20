"""Controllers written in Python, flown by quadsim's runs, suites and sweeps: the report is
the command line's, a suite and a sweep give the same bytes for any number of jobs, the
parameters are a scenario's keys with its messages, and a failing controller is reported,
not a crash. And quadsim.Spec: typed edits by key path, its YAML read back the same."""

import filecmp
import os
import xml.etree.ElementTree as ElementTree

import numpy as np
import pytest

import quadsim

SCENARIOS = os.path.join(quadsim.ASSET_ROOT, "scenarios")
HOVER_RAD_S = (0.468 * 9.81 / (4 * 2.98e-6)) ** 0.5


class Hold:
    """A PD on position and attitude, for the default airframe."""

    command = "control"

    def __init__(self, kp=4.0, kd=4.0):
        self.kp, self.kd = kp, kd

    def reset(self, seed):
        self.seed = seed

    def __call__(self, t_s, m):
        a = self.kp * (m.reference_p_W_m - m.p_W_m) - self.kd * m.v_W_m_s
        eta_d = np.array([np.clip(-a[1] / 9.81, -0.5, 0.5), np.clip(a[0] / 9.81, -0.5, 0.5), m.reference_psi_rad])
        thrust = 0.468 * (9.81 + a[2]) / (np.cos(m.eta_rad[0]) * np.cos(m.eta_rad[1]))
        tau = np.array([4.856e-3, 4.856e-3, 8.801e-3]) * (225.0 * (eta_d - m.eta_rad) - 30.0 * m.w_B_rad_s)
        return [thrust, *tau], eta_d


def hold_scenario(tmp_path, extra=""):
    file = tmp_path / "hold.yaml"
    file.write_text("duration_s: 3\ninitial: {p_W_m: [0.2, 0, 1]}\ncontroller: {type: hold" + extra + "}\n"
                    "reference: {type: axes, z: 1}\nexpectations:\n  - final_position: {p_W_m: [0, 0, 1], "
                    "tolerance_m: 0.02}\n")
    return file


def test_run_returns_the_command_lines_report(tmp_path):
    report = quadsim.run(hold_scenario(tmp_path), controllers={"hold": Hold}, out=tmp_path / "out")
    assert report["status"] == "ok" and report["exit_code"] == 0
    assert report["controller"] == "hold"
    assert [e["passed"] for e in report["expectations"]] == [True]
    assert report["metrics"]["x"]["max_error"] == pytest.approx(0.2)
    header = (tmp_path / "out" / "telemetry.csv").read_text().splitlines()[0].split(",")
    rows = np.loadtxt(tmp_path / "out" / "telemetry.csv", delimiter=",", skiprows=2)
    theta_cmd = rows[:, header.index("theta_cmd")]  # 0.2 m off in x: a pitch to come back
    assert np.isfinite(theta_cmd).all() and theta_cmd.min() < -0.05  # the attitude it returned, logged


def test_parameters_are_the_scenarios_keys(tmp_path):
    seen = {}

    def factory(kp=4.0, kd=4.0):
        seen.update(kp=kp, kd=kd)
        return Hold(kp, kd)

    quadsim.run(hold_scenario(tmp_path, ", kp: 6"), controllers={"hold": factory})
    assert seen == {"kp": 6.0, "kd": 4.0}
    with pytest.raises(quadsim.ScenarioError) as e:
        quadsim.run(hold_scenario(tmp_path, ", k_p: 6"), controllers={"hold": factory})
    assert str(e.value) == f"{tmp_path / 'hold.yaml'}:3:26: unknown key 'k_p' in 'controller'; did you mean 'kp'?"
    with pytest.raises(quadsim.ScenarioError) as e:
        quadsim.run(hold_scenario(tmp_path, ", kp: fast"), controllers={"hold": factory})
    assert str(e.value) == f"{tmp_path / 'hold.yaml'}:3:30: 'controller.kp' must be a finite number, got 'fast'"
    with pytest.raises(quadsim.ScenarioError) as e:
        quadsim.run(hold_scenario(tmp_path), controllers={"other": factory})
    assert "'controller.type' must be one of 'pd', 'fuzzy', 'open_loop', 'cascaded_pid', 'se3', 'sitl', 'other', got 'hold'" in str(e.value)


def test_reset_gets_the_runs_seed_and_each_run_its_own_object(tmp_path):
    made = []

    def factory():
        made.append(Hold())
        return made[-1]

    spec = quadsim.read_spec(hold_scenario(tmp_path), {"seed": "17"}, {"hold": factory})
    quadsim.run(spec)
    quadsim.run(spec)
    assert [c.seed for c in made] == [17, 17] and made[0] is not made[1]
    obj = Hold()
    obj.seed = None
    quadsim.run(hold_scenario(tmp_path), controllers={"hold": obj})
    assert obj.seed is None  # the run flew a deep copy of it


def test_rotor_speed_and_thrust_rate_commands(tmp_path):
    class Spin:
        command = "rotor_speeds"

        def __call__(self, t_s, m):
            return [HOVER_RAD_S] * 4

    class Level:
        command = "thrust_rates"

        def __call__(self, t_s, m):
            return [0.468 * 9.81, 0.0, 0.0, 0.0]

    for name, c in (("spin", Spin), ("level", Level)):
        file = tmp_path / f"{name}.yaml"
        file.write_text(f"duration_s: 1\ninitial: {{p_W_m: [0, 0, 2]}}\ncontroller: {{type: {name}}}\n")
        report = quadsim.run(file, controllers={name: c}, out=tmp_path / name)
        rows = np.loadtxt(tmp_path / name / "telemetry.csv", delimiter=",", skiprows=1)
        # Thrust = weight with no drag on a still vehicle: it hovers (to rounding).
        assert report["status"] == "ok" and abs(rows[-1, 3] - 2.0) < 1e-6, name


def test_a_failing_controller_is_reported(tmp_path):
    class Broken:
        def __call__(self, t_s, m):
            if t_s > 0.5:
                raise ArithmeticError("gain scheduling out of range")
            return [HOVER_RAD_S] * 4

    class Short:
        def __call__(self, t_s, m):
            return [1.0, 2.0]

    with pytest.raises(RuntimeError, match=r"controller 'hold': .*ArithmeticError: gain scheduling out of range"):
        quadsim.run(hold_scenario(tmp_path), controllers={"hold": Broken})
    with pytest.raises(RuntimeError, match=r"controller 'hold' returned \[1.0, 2.0\]; it must return 4 finite numbers"):
        quadsim.run(hold_scenario(tmp_path), controllers={"hold": Short})
    suite = quadsim.check([hold_scenario(tmp_path)], controllers={"hold": Broken})
    assert [e["result"] for e in suite] == ["ERROR"] and "gain scheduling" in suite[0]["problem"]
    assert suite.exit_code == 2


def test_a_suite_is_the_same_bytes_for_any_jobs_with_junit(tmp_path):
    collision = os.path.join(SCENARIOS, "collision")
    runs = {}
    for jobs in (1, 2):
        suite = quadsim.check([collision], controllers={"hold": Hold}, overrides={"controller.type": "hold"},
                              jobs=jobs, junit=tmp_path / f"junit{jobs}.xml", out=tmp_path / f"out{jobs}")
        runs[jobs] = [(e["file"], e["result"], e["problem"]) for e in suite]
        cases = ElementTree.parse(tmp_path / f"junit{jobs}.xml").getroot().iter("testcase")
        assert len(list(cases)) == 7
    assert runs[1] == runs[2]
    for name in os.listdir(tmp_path / "out1"):
        assert filecmp.cmp(tmp_path / "out1" / name / "telemetry.csv", tmp_path / "out2" / name / "telemetry.csv",
                           shallow=False), name


def test_a_sweep_over_a_python_controllers_parameter_is_the_same_bytes_for_any_jobs(tmp_path):
    scenario = hold_scenario(tmp_path)
    spec = tmp_path / "kp_sweep.yaml"
    spec.write_text(f"scenario: {scenario}\nsamples: 6\nseed: 3\nvary:\n"
                    "  - {key: controller.kp, uniform: {low: 2, high: 8}}\n  - {key: 'initial.p_W_m[0]', normal: {mean: 0.2, std: 0.05}}\n")
    summaries = {}
    for jobs in (1, 2):
        summaries[jobs] = quadsim.sweep(spec, tmp_path / f"sweep{jobs}", controllers={"hold": Hold}, jobs=jobs)
    for f in ("samples.csv", "summary.json", "report.md", "junit.xml"):
        assert filecmp.cmp(tmp_path / "sweep1" / f, tmp_path / "sweep2" / f, shallow=False), f
    kp = np.loadtxt(tmp_path / "sweep1" / "samples.csv", delimiter=",", skiprows=1, usecols=2, dtype=float)
    assert len(set(kp)) == 6 and (kp >= 2).all() and (kp < 8).all()
    assert summaries[1]["exit_code"] == 0


def test_spec_typed_edits_and_yaml(tmp_path):
    spec = quadsim.read_spec(os.path.join(SCENARIOS, "hover.yaml"))
    assert spec["airframe.mass_kg"] == 0.468 and spec["controller.type"] == "pd"
    spec["airframe.mass_kg"] = 0.5
    spec["initial.p_W_m"] = np.array([0.0, 0.0, 2.0])
    spec["controller.config.loops.z.poles_rad_s"] = [3, 20]
    scenario = spec.compile()
    assert scenario.spec["airframe.mass_kg"] == 0.5
    assert spec.numbers("controller.config.loops.z.poles_rad_s") == [3.0, 20.0]
    again = tmp_path / "again.yaml"
    again.write_text(spec.yaml())
    assert quadsim.read_spec(again).yaml() == spec.yaml()
    with pytest.raises(quadsim.ScenarioError, match=r"unknown key path 'airframe.mas_kg'; did you mean 'airframe.mass_kg'\?"):
        spec["airframe.mas_kg"] = 1.0
    with pytest.raises(quadsim.ScenarioError, match=r"'airframe.mass_kg' must be a number"):
        spec["airframe.mass_kg"] = "heavy"
    spec["airframe.mass_kg"] = -1.0
    with pytest.raises(quadsim.ScenarioError, match=r"spec\['airframe.mass_kg'\]: 'airframe.mass_kg' must be > 0 \(got -1\)"):
        spec.compile()
