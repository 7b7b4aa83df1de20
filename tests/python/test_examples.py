"""examples/python runs: fly.py flies hover twice and writes its plot; tune_pd.py beats the
shipped PD design on its cost in two generations; my_controller.py's Python PID passes every
shipped collision scenario, with JUnit; train_hover.py writes its files in a few iterations
and reaches its criterion (95 % of 100 evaluation episodes within 10 cm) from seed 0."""

import csv
import json
import math
import os
import subprocess
import sys

SOURCE = os.environ["QUADSIM_SOURCE"]


def test_fly_writes_its_plot(tmp_path):
    out = tmp_path / "fly.png"
    result = subprocess.run([sys.executable, os.path.join(SOURCE, "examples", "python", "fly.py"),
                             os.path.join(SOURCE, "assets", "scenarios", "hover.yaml"), "--out", str(out)],
                            check=True, capture_output=True, text=True)
    assert "final z 1.000 m (pilot)" in result.stdout
    assert out.stat().st_size > 10000 and out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_tune_pd_beats_the_shipped_gains():
    result = subprocess.run([sys.executable, os.path.join(SOURCE, "examples", "python", "tune_pd.py"), "--generations", "2"],
                            check=True, capture_output=True, text=True)
    costs = {line.split(":")[0]: float(line.split("cost ")[1].split()[0]) for line in result.stdout.splitlines()
             if line.startswith(("shipped gains:", "best found:"))}
    assert set(costs) == {"shipped gains", "best found"}, result.stdout
    assert costs["best found"] < 0.95 * costs["shipped gains"], result.stdout


def test_my_controller_flies_the_collision_scenarios_with_junit(tmp_path):
    junit = tmp_path / "junit.xml"
    result = subprocess.run([sys.executable, os.path.join(SOURCE, "examples", "python", "my_controller.py"),
                             os.path.join(SOURCE, "assets", "scenarios", "collision"), "--junit", str(junit),
                             "--jobs", "2"], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "7 of 7 scenarios passed with the Python PID" in result.stdout
    assert f"JUnit {junit}: 7 tests, 0 failures, 0 errors" in result.stdout


def test_train_hover_runs_a_few_iterations_and_writes_its_files(tmp_path):
    result = subprocess.run([sys.executable, os.path.join(SOURCE, "examples", "python", "train_hover.py"),
                             "--out", str(tmp_path), "--iterations", "3", "--eval-every", "2", "--envs", "16",
                             "--steps", "16", "--camera", "cameras/sensor_64x48.yaml"],
                            capture_output=True, text=True)
    # Three iterations do not reach the criterion: exit 1, the files written all the same.
    assert result.returncode == 1, result.stdout + result.stderr
    with open(tmp_path / "learning_curve.csv") as f:
        rows = list(csv.DictReader(f))
    assert [int(r["iteration"]) for r in rows] == [1, 2, 3]
    assert [int(r["env_steps"]) for r in rows] == [256, 512, 768]
    assert all(math.isfinite(float(r["loss"])) for r in rows)
    assert [r["success"] != "" for r in rows] == [False, True, True]  # every 2nd and the last
    evaluation = json.loads((tmp_path / "evaluation.json").read_text())
    assert evaluation["iterations"] == 3 and evaluation["reached"] is False and 0 <= evaluation["success_rate"] < 0.95
    assert (tmp_path / "learning_curve.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (tmp_path / "policy.pt").stat().st_size > 10000
    mp4 = (tmp_path / "hover.mp4").read_bytes()
    assert mp4[4:8] == b"ftyp" and len(mp4) > 1000


def test_train_hover_reaches_its_criterion_from_seed_0(tmp_path):
    # Seed 0 reaches it at iteration 110 (225,280 env steps); the same on any machine with
    # Debian's torch on one thread, since the VecEnv is bit-identical for any thread count.
    result = subprocess.run([sys.executable, os.path.join(SOURCE, "examples", "python", "train_hover.py"),
                             "--out", str(tmp_path), "--iterations", "200", "--no-video"],
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
    evaluation = json.loads((tmp_path / "evaluation.json").read_text())
    assert evaluation["reached"] and evaluation["success_rate"] >= 0.95 and evaluation["terminated"] == 0
    assert evaluation["worst_late_error_m"] < 0.2
