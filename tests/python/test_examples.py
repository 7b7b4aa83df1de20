"""examples/python runs: fly.py flies hover twice and writes its plot; tune_pd.py beats the
shipped PD design on its cost in two generations; my_controller.py's Python PID passes every
shipped collision scenario, with JUnit."""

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
