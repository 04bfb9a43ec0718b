#!/usr/bin/env python3
"""Checks `vsing eval` against an independent numpy implementation on random poses it has never seen.

Usage: independent_eval.py VSING_BINARY SEED. Draws a random triangle and random look-at poses (numpy,
seeded), writes them as CSV, runs `vsing eval`, and recomputes L (eq. 4), its SVD, det L, trace/det/λ_min
of F = Lᵀ S L (S = I / σ²) with numpy. Issue #2's tolerances: σ's, det L, trace to 1e-9 relative away
from the cylinder, det F and λ_min to 1e-6, σ_min/σ_max < 1e-10 exactly on it. Exits non-zero on any
mismatch, printing the worst cases.
"""
import csv
import os
import subprocess
import sys
import tempfile

import numpy as np


def look_at(c, t):
    z = (t - c) / np.linalg.norm(t - c)
    up = np.array([0.0, 0.0, 1.0])
    x = np.cross(z, up)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def quat(R):
    w = np.sqrt(max(0.0, 1 + R[0, 0] + R[1, 1] + R[2, 2])) / 2
    x = np.copysign(np.sqrt(max(0.0, 1 + R[0, 0] - R[1, 1] - R[2, 2])) / 2, R[2, 1] - R[1, 2])
    y = np.copysign(np.sqrt(max(0.0, 1 - R[0, 0] + R[1, 1] - R[2, 2])) / 2, R[0, 2] - R[2, 0])
    z = np.copysign(np.sqrt(max(0.0, 1 - R[0, 0] - R[1, 1] + R[2, 2])) / 2, R[1, 0] - R[0, 1])
    q = np.array([w, x, y, z])
    return q / np.linalg.norm(q)


def rot(q):
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def main():
    vsing, seed = sys.argv[1], int(sys.argv[2])
    rng = np.random.default_rng(seed)
    sigma = 0.01
    P = np.array([[0.1, 0.0, 0.0], [-0.05, 0.08, 0.0], [-0.07, -0.06, 0.0]]) + rng.normal(0, 0.02, (3, 3))
    a, b, c = P
    n = np.cross(b - a, c - a)
    centre = a + (np.dot(c - a, c - a) * np.cross(n, b - a) + np.dot(b - a, b - a) * np.cross(c - a, n)) / (2 * n @ n)
    axis = n / np.linalg.norm(n)
    r = np.linalg.norm(a - centre)
    e1 = np.cross(axis, [1.0, 0, 0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(axis, e1)
    poses = []
    for k in range(400):
        h = rng.uniform(0.3, 1.0)
        rho = rng.uniform(0, 2.5) * r
        if k % 10 == 0:
            rho = r  # exactly on the cylinder
        phi = rng.uniform(0, 2 * np.pi)
        cc = centre + h * axis + rho * (np.cos(phi) * e1 + np.sin(phi) * e2)
        poses.append((cc, quat(look_at(cc, P.mean(axis=0) + rng.normal(0, 0.01, 3)))))
    with tempfile.TemporaryDirectory() as d:
        pf, qf, of = (os.path.join(d, f) for f in ("p.csv", "q.csv", "m.csv"))
        with open(pf, "w") as f:
            f.write("X,Y,Z\n" + "".join(",".join(repr(float(v)) for v in p) + "\n" for p in P))
        with open(qf, "w") as f:
            f.write("id,cx,cy,cz,qw,qx,qy,qz\n")
            for i, (cc, q) in enumerate(poses):
                f.write(f"p{i}," + ",".join(repr(float(v)) for v in list(cc) + list(q)) + "\n")
        subprocess.run([vsing, "eval", "--points", pf, "--poses", qf, "-o", of, "--sigma", repr(sigma)], check=True)
        rows = list(csv.DictReader(open(of)))
    assert len(rows) == len(poses), "row count"
    worst = {}
    fails = 0
    on_cyl = 0

    def check(name, got, want, rtol, k):
        nonlocal fails
        err = abs(got - want) / max(abs(want), 1e-300)
        worst[name] = max(worst.get(name, 0.0), err)
        if err > rtol:
            fails += 1
            print(f"pose p{k}: {name} = {got!r}, numpy {want!r}, rel err {err:.3g} > {rtol:g}")

    for k, ((cc, q), row) in enumerate(zip(poses, rows)):
        R = rot(q)
        cP = (R.T @ (P - cc).T).T
        assert row["id"] == f"p{k}"
        assert row["valid"] == "1", f"pose p{k} should be valid"
        L = np.vstack([[[-1 / Z, 0, x / Z, x * y, -(1 + x * x), y], [0, -1 / Z, y / Z, 1 + y * y, -x * y, -x]]
                       for x, y, Z in ((p[0] / p[2], p[1] / p[2], p[2]) for p in cP)])
        s = np.linalg.svd(L, compute_uv=False)
        got = [float(row[f"sigma_{i}"]) for i in range(1, 7)]
        d = np.linalg.norm((cc - centre) - axis * np.dot(axis, cc - centre)) - r
        if k % 10 == 0:
            on_cyl += 1
            if not got[5] / got[0] < 1e-10:
                fails += 1
                print(f"pose p{k} on the cylinder: sigma_min/sigma_max = {got[5] / got[0]:.3g}")
            continue
        if abs(d) < 0.02 * r:
            continue
        for i in range(6):
            check(f"sigma_{i + 1}", got[i], s[i], 1e-9, k)
        check("det_L", float(row["det_L"]), np.linalg.det(L), 1e-9, k)
        check("trace_F", float(row["trace_F"]), np.sum(L * L) / sigma ** 2, 1e-9, k)
        check("det_F", float(row["det_F"]), np.linalg.det(L) ** 2 / sigma ** 12, 1e-6, k)
        check("lambda_min_F", float(row["lambda_min_F"]), s[5] ** 2 / sigma ** 2, 1e-6, k)
        check("cyl_distance", float(row["cyl_distance"]) + r, d + r, 1e-12, k)
    print("worst relative errors:", {k: f"{v:.2e}" for k, v in worst.items()}, f"; {on_cyl} poses on the cylinder")
    print(f"{len(poses) - fails} passed, {fails} failed")
    sys.exit(1 if fails else 0)


if __name__ == "__main__":
    main()
