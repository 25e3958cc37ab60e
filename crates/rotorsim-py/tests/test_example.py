"""The README's notebook example runs as a script (with or without matplotlib and pandas)."""

import os
import subprocess
import sys

from conftest import ROOT


def test_the_notebook_example_runs(tmp_path):
    script = ROOT / "examples" / "python" / "tour.py"
    env = dict(os.environ, MPLBACKEND="Agg")
    p = subprocess.run([sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=300, env=env)
    assert p.returncode == 0, p.stderr
    assert "dry-whip" in p.stdout and "stator.clearance_m" in p.stdout
