"""examples/python runs: fly.py flies hover twice and writes its plot."""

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
