#!/usr/bin/env python3
"""The golden singularity map data/golden/map_slice_golden.csv, from scratch (numpy only, nothing of vsing).

A horizontal look-at map of data/points/default.csv: camera centres on z = 0.4, x, y in [-0.15, 0.15]
(11 x 11, x fastest), each looking at the centroid and rolled by 20 degrees about its optical axis; every
field of docs/conventions.md "Maps" for the look-at policy: u, v (the plane coordinates: x, y), the quaternion
of w_R_c (qw >= 0), the image points and depths (eqs. 1-2), the singular values of L (eq. 4) from LAPACK's
SVD (sigma_max, sigma_2 ... sigma_5, sigma_min: the map's names of sigma_1 ... sigma_6), rank (sigma_i > 1e-10 sigma_1), cond, det L and its sign, det_identity = (2A)^2 (r^2 - rho^2) from the
geometry, the metrics of F = L^T L (eq. 8, S = I: det F = det(L)^2, log det F = 2 log|det L|, lambda_min =
sigma_6^2, lambda_max = sigma_1^2), the signed distance to the cylinder, singular (sigma_6 / sigma_1 < 1e-3)
and valid. Values are stored as float32 printed with 9 significant digits, as vsing's map CSVs are, so the
check against `vsing sweep` is `vsing compare --rtol 1e-6 --atol 1e-12` (tests/map/test_cli.cpp).

Run from the repository root: /usr/bin/python3 tests/reference/make_map_golden.py [--out DIR]
"""
import argparse
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import servo_reference as ref  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(HERE))
FIELDS = ["x", "y", "z", "u", "v", "qw", "qx", "qy", "qz", "x1", "y1", "x2", "y2", "x3", "y3", "Z1", "Z2", "Z3",
          "sigma_max", "sigma_2", "sigma_3", "sigma_4", "sigma_5", "sigma_min", "rank", "cond", "det_L", "sign_det_L",
          "det_identity", "trace_F", "det_F", "logdet_F", "lambda_min_F", "lambda_max_F", "cyl_distance",
          "singular", "valid"]


def f32(x):
    """float32 with 9 significant digits (docs/conventions.md: map CSVs hold float32 values)."""
    x = float(np.float32(x))
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return "%.9g" % x


def read_points(path):
    rows = [l.strip() for l in open(path) if l.strip() and not l.startswith("#")]
    return np.array([[float(c) for c in r.split(",")] for r in rows[1:]])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "data", "golden"))
    a = ap.parse_args()
    points = read_points(os.path.join(ROOT, "data", "points", "default.csv"))
    centroid = points.mean(axis=0)
    cyl = ref.cylinder(points)
    area2 = np.linalg.norm(np.cross(points[1] - points[0], points[2] - points[0]))  # 2A
    n, height, lo, hi, roll = 11, 0.4, -0.15, 0.15, 20.0
    lines = ["# produced by tests/reference/make_map_golden.py; reference implementation, imports nothing of vsing; "
             "the map of `vsing sweep --points data/points/default.csv --slice z=0.4 --extent=-0.15,0.15,-0.15,0.15 "
             "--resolution 11 --roll 20`", ",".join(FIELDS)]
    for j in range(n):
        for i in range(n):
            # The grid values as float32 (the map stores them so); the camera centre is the double grid point.
            u = lo + (hi - lo) * i / (n - 1)
            v = lo + (hi - lo) * j / (n - 1)
            c = np.array([u, v, height])
            R, c = ref.look_at(c, centroid, roll)
            q = ref.quat_from_R(R)
            xy, Z = ref.observe(R, c, points)
            L = ref.interaction(xy, Z)
            s = np.linalg.svd(L, compute_uv=False)
            det = float(np.linalg.det(L))
            rank = int(np.sum(s > 1e-10 * s[0]))
            r = cyl[2]
            rho = ref.signed_distance(cyl, c) + r
            vals = [c[0], c[1], c[2], u, v] + list(q) + list(xy) + list(Z) + list(s) + [
                rank, s[0] / s[5] if s[5] > 0 else math.inf, det, float(np.sign(det)),
                area2 ** 2 * (r * r - rho * rho), float(np.sum(L * L)), det * det,
                2.0 * math.log(abs(det)) if det != 0 else -math.inf, s[5] ** 2, s[0] ** 2,
                ref.signed_distance(cyl, c), 1 if s[5] / s[0] < 1e-3 else 0, 1]
            lines.append(",".join(f32(x) for x in vals))
    with open(os.path.join(a.out, "map_slice_golden.csv"), "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
