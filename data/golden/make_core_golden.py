#!/usr/bin/env python3
"""Independent reference values for vsing's core (numpy + LAPACK, no vsing code).

Writes core_golden_points.csv, core_golden_poses.csv and core_golden.csv: for a fixed scalene triangle and
fixed camera poses (look-at and explicit), L (eq. 4) is built from scratch here, and its SVD, det, and the
FIM metrics of F = L^T L (S = I) come from numpy.linalg. det F and lambda_min F use the stable forms
det(L)^2 and sigma_min^2 (numpy's SVD is backward stable: sigma_min keeps ~eps*sigma_max absolute accuracy).

Each file starts with its provenance line (data/golden/README.md).

Run: /usr/bin/python3 data/golden/make_core_golden.py [--out DIR]   (from the repository root)
"""
import argparse
import csv
import os

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
POINTS = np.array([[0.12, -0.01, 0.02], [-0.04, 0.09, -0.01], [-0.08, -0.07, 0.03]])


def look_at(c, target, up=np.array([0.0, 0.0, 1.0])):
    z = target - c
    z /= np.linalg.norm(z)
    if np.linalg.norm(np.cross(z, up)) < 1e-9:
        up = np.array([1.0, 0.0, 0.0])
    x = np.cross(z, up)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return np.column_stack([x, y, z])


def quat_from_R(R):
    # Shepperd's method; qw >= 0.
    t = np.trace(R)
    if t > 0:
        s = np.sqrt(t + 1.0) * 2
        q = [0.25 * s, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s]
    else:
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = np.sqrt(1.0 + R[i, i] - R[j, j] - R[k, k]) * 2
        q = [0.0] * 4
        q[0] = (R[k, j] - R[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (R[j, i] + R[i, j]) / s
        q[1 + k] = (R[k, i] + R[i, k]) / s
    q = np.array(q)
    q /= np.linalg.norm(q)
    return q if q[0] >= 0 else -q


def R_from_quat(q):
    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def circumcircle(P):
    a, b, c = P
    ab, ac = b - a, c - a
    n = np.cross(ab, ac)
    centre = a + (np.dot(ac, ac) * np.cross(n, ab) + np.dot(ab, ab) * np.cross(ac, n)) / (2 * np.dot(n, n))
    return centre, n / np.linalg.norm(n), np.linalg.norm(a - centre)


def interaction(x, y, Z):
    return np.array([[-1 / Z, 0, x / Z, x * y, -(1 + x * x), y], [0, -1 / Z, y / Z, 1 + y * y, -x * y, -x]])


PROVENANCE = "# produced by data/golden/make_core_golden.py; reference implementation, imports nothing of vsing\n"


def main():
    ap = argparse.ArgumentParser(description="independent reference values for vsing's core")
    ap.add_argument("--out", default=HERE)
    out = ap.parse_args().out
    centre, axis, r = circumcircle(POINTS)
    centroid = POINTS.mean(axis=0)
    e1 = POINTS[0] - centre
    e1 -= axis * np.dot(axis, e1)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(axis, e1)
    poses = []
    # On the axis, at several heights; off axis inside and outside; on and near the cylinder; far away.
    for h in (0.3, 0.6):
        poses.append((f"axis_h{h}", centre + h * axis + 1e-3 * e1, centroid))
    for i, (d, phi) in enumerate([(-0.05, 0.3), (0.05, 1.1), (0.2, 2.5), (-1e-3, 4.0), (1e-3, 4.0),
                                  (0.0, 0.7), (0.0, 3.3), (1e-6, 5.5)]):
        c = centre + 0.5 * axis + (r + d) * (np.cos(phi) * e1 + np.sin(phi) * e2)
        poses.append((f"ring{i}_d{d:g}", c, centroid))
    poses.append(("far", centre + 4.0 * axis + 0.3 * e2, centroid))
    poses.append(("behind", centre + 0.5 * axis, centre + 1.5 * axis))

    with open(os.path.join(out, "core_golden_points.csv"), "w", newline="") as f:
        f.write(PROVENANCE)
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["X", "Y", "Z"])
        for p in POINTS:
            w.writerow([repr(float(v)) for v in p])
    rows, pose_rows = [], []
    for name, c, target in poses:
        q = quat_from_R(look_at(c, target))
        pose_rows.append([name] + [repr(float(v)) for v in c] + [repr(float(v)) for v in q])
        R = R_from_quat(q)  # the rotation exactly as the CSV states it
        cP = (R.T @ (POINTS - c).T).T
        if np.any(cP[:, 2] <= 1e-9):
            rows.append([name] + ["nan"] * 10 + [repr(float(np.linalg.norm((c - centre) - axis * np.dot(axis, c - centre)) - r)), 0])
            continue
        L = np.vstack([interaction(p[0] / p[2], p[1] / p[2], p[2]) for p in cP])
        s = np.linalg.svd(L, compute_uv=False)
        det = np.linalg.det(L)
        rho = np.linalg.norm((c - centre) - axis * np.dot(axis, c - centre))
        rows.append([name] + [repr(float(v)) for v in s] + [repr(float(det)), repr(float(np.sum(L * L))),
                     repr(float(det * det)), repr(float(s[-1] ** 2)), repr(float(rho - r)), 1])
    with open(os.path.join(out, "core_golden_poses.csv"), "w", newline="") as f:
        f.write(PROVENANCE)
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["id", "cx", "cy", "cz", "qw", "qx", "qy", "qz"])
        w.writerows(pose_rows)
    with open(os.path.join(out, "core_golden.csv"), "w", newline="") as f:
        f.write(PROVENANCE)
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["id"] + [f"sigma_{i}" for i in range(1, 7)] + ["det_L", "trace_F", "det_F", "lambda_min_F", "cyl_distance", "valid"])
        w.writerows(rows)


if __name__ == "__main__":
    main()
