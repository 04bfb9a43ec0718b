# The scripts of examples/ run as a user would run them (the same interpreter), and say what they claim.
import os
import subprocess
import sys
from pathlib import Path

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def run(*args, cwd=None):
    env = dict(os.environ, MPLBACKEND="Agg")
    r = subprocess.run([sys.executable, *map(str, args)], capture_output=True, text=True, env=env, cwd=cwd)
    assert r.returncode == 0, r.stdout + r.stderr
    return r.stdout


def test_singularity_map(tmp_path):
    out = run(EXAMPLES / "singularity_map.py", tmp_path / "map.png")
    assert (tmp_path / "map.png").stat().st_size > 10_000
    assert out.startswith("min sigma_min ")


def test_active_vision_avoids_what_w_f_zero_crosses():
    out = run(EXAMPLES / "active_vision.py").splitlines()
    assert len(out) == 2
    wf0 = dict(kv.split(" ", 1) for kv in out[0].split(": ", 1)[1].split(", ") if " " in kv)
    lmin = dict(kv.split(" ", 1) for kv in out[1].split(": ", 1)[1].split(", ") if " " in kv)
    assert int(wf0["crossings"]) >= 1 and int(lmin["crossings"]) == 0


def test_golden_regression_example(tmp_path):
    out = run("-m", "pytest", "-q", "-p", "no:cacheprovider", EXAMPLES / "test_golden_metrics.py", cwd=tmp_path)
    assert "12 passed" in out
