"""A pytest regression test of metric values against a golden file (run: python3 -m pytest test_golden_metrics.py).

data/golden/core_golden.csv holds σ_1..σ_6 of L, det L, tr F, det F, λ_min F (S = I) and the signed distance
to the cylinder at 12 poses, computed by an independent numpy/LAPACK script (data/golden/make_core_golden.py).
"""
import csv
import os
from pathlib import Path

import numpy as np
import pytest
import vsing

GOLDEN = Path(os.environ.get("VSING_DATA_DIR", Path(__file__).resolve().parents[1] / "data")) / "golden"


def read(name):
    with open(GOLDEN / name, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))  # the provenance line


@pytest.fixture(scope="module")
def evaluation():
    points = np.array([[float(r[k]) for k in ("X", "Y", "Z")] for r in read("core_golden_points.csv")])
    poses = np.array([[float(r[k]) for k in ("cx", "cy", "cz", "qw", "qx", "qy", "qz")] for r in read("core_golden_poses.csv")])
    return vsing.evaluate(points, poses).to_dict()


@pytest.mark.parametrize("row", read("core_golden.csv"), ids=lambda r: r["id"])
def test_metrics_match_the_golden_file(evaluation, row):
    k = [r["id"] for r in read("core_golden.csv")].index(row["id"])
    assert bool(evaluation["valid"][k]) == (row["valid"] == "1")
    if row["valid"] != "1":
        return
    # The tolerances of the C++ golden test: 1e-9 relative against LAPACK away from the cylinder; next to it
    # σ_min and det L carry ε·cond(L) relative error in either implementation, det F and λ_min twice that.
    small = max(1e-9, 1e-15 * evaluation["cond"][k])
    rel = {"sigma_6": small, "det_L": small, "det_F": max(1e-6, 2 * small), "lambda_min_F": max(1e-6, 2 * small)}
    for name in ("sigma_1", "sigma_2", "sigma_3", "sigma_4", "sigma_5", "sigma_6", "det_L", "trace_F", "det_F",
                 "lambda_min_F"):
        assert evaluation[name][k] == pytest.approx(float(row[name]), rel=rel.get(name, 1e-9)), name
    assert evaluation["cyl_distance"][k] == pytest.approx(float(row["cyl_distance"]), abs=1e-14)
