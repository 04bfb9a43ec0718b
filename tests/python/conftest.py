# Fixtures of the Python package's tests: the vsing binary (to compare with the command line), the data
# directory and the default points. ctest sets VSING_BINARY, VSING_DATA_DIR and PYTHONPATH.
import csv
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

DATA = Path(os.environ.get("VSING_DATA_DIR", Path(__file__).resolve().parents[2] / "data"))
POINTS = np.array([[0.10, 0.00, 0.0], [-0.05, 0.08, 0.0], [-0.07, -0.06, 0.0]])


@pytest.fixture(scope="session")
def vsing_bin():
    b = os.environ.get("VSING_BINARY")
    if not b or not Path(b).exists():
        pytest.skip("VSING_BINARY not set: run through ctest")
    return b


@pytest.fixture(scope="session")
def data_dir():
    return DATA


@pytest.fixture
def points():
    return POINTS.copy()


def run_cli(vsing_bin, *args):
    env = dict(os.environ, CI="1", VSING_DATA_DIR=str(DATA))
    r = subprocess.run([vsing_bin, *map(str, args)], capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    return r


def read_csv(path):
    """Columns of a CSV as lists of strings."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return {name: [r[i] for r in rows[1:]] for i, name in enumerate(rows[0])}


def write_poses_csv(path, poses):
    """A pose CSV with 17 significant digits (what the CLI reads back into the same doubles)."""
    with open(path, "w") as f:
        f.write("cx,cy,cz,qw,qx,qy,qz\n")
        for p in poses:
            f.write(",".join(repr(float(v)) for v in p) + "\n")


def write_points_csv(path, pts):
    with open(path, "w") as f:
        f.write("X,Y,Z\n")
        for p in pts:
            f.write(",".join(repr(float(v)) for v in p) + "\n")


def quat_to_matrix(p):
    """(N, 7) poses → (N, 4, 4) w_T_c (numpy, independent of the library)."""
    p = np.atleast_2d(p)
    w, x, y, z = p[:, 3], p[:, 4], p[:, 5], p[:, 6]
    R = np.empty((len(p), 3, 3))
    R[:, 0, 0] = 1 - 2 * (y * y + z * z); R[:, 0, 1] = 2 * (x * y - w * z); R[:, 0, 2] = 2 * (x * z + w * y)
    R[:, 1, 0] = 2 * (x * y + w * z); R[:, 1, 1] = 1 - 2 * (x * x + z * z); R[:, 1, 2] = 2 * (y * z - w * x)
    R[:, 2, 0] = 2 * (x * z - w * y); R[:, 2, 1] = 2 * (y * z + w * x); R[:, 2, 2] = 1 - 2 * (x * x + y * y)
    T = np.zeros((len(p), 4, 4))
    T[:, :3, :3] = R
    T[:, :3, 3] = p[:, :3]
    T[:, 3, 3] = 1
    return T
