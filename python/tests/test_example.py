"""python/examples/sweep_friction.py runs and draws its figure (a short
duration and two friction values: the script, not the study, is under test)."""
import os
import subprocess
import sys

from conftest import SOURCE


def test_sweep_friction_example(tmp_path):
    script = os.path.join(SOURCE, "python", "examples", "sweep_friction.py")
    p = subprocess.run([sys.executable, script, "--out", str(tmp_path / "f"), "--duration", "0.3",
                        "--friction", "20e3,60e3", "--speeds", "7"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    png = tmp_path / "f" / "roll_vs_friction.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    rows = (tmp_path / "f" / "sweep.csv").read_text().splitlines()
    assert len(rows) == 3 and rows[1].startswith("7,20kN,completed")
