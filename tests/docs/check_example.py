#!/usr/bin/env python3
"""Runs README's C++ example (examples/cpp/minimal.cpp) and checks what it prints against numpy.

Usage: check_example.py EXAMPLE_BINARY. The reference is computed here from the conventions alone
(docs/conventions.md), no vsing code: the circumradius abc/(4A) and circumcentre of the triangle, the
look-at rotation (z toward the target, x = z × up normalized, y = z × x), L from eq. (4) of the paper, its
SVD (LAPACK) and determinant, λ_min of F = LᵀL = σ_min² (S = I), and the signed distance ρ − r of the
centre to the axis. Tolerance 1e-12 relative for each: the pose is 0.2 r or more from the cylinder, where
L's condition number is ~1e2, so both sides are accurate to ~1e-14 (measured: 3e-14 on σ_min).
"""
import subprocess
import sys

import numpy as np


def main(argv):
    out = subprocess.run([argv[0]], check=True, capture_output=True, text=True).stdout
    got = {k: float(v) for k, v in (line.split() for line in out.splitlines())}
    P = np.array([[0.10, 0.0, 0.0], [-0.05, 0.08, 0.0], [-0.07, -0.06, 0.0]])
    a, b, c = P
    n = np.cross(b - a, c - a)
    area = np.linalg.norm(n) / 2
    r = np.linalg.norm(b - c) * np.linalg.norm(c - a) * np.linalg.norm(a - b) / (4 * area)
    centre = a + (np.dot(c - a, c - a) * np.cross(n, b - a) + np.dot(b - a, b - a) * np.cross(c - a, n)) / (2 * n @ n)
    axis = n / np.linalg.norm(n)
    cam = np.array([0.2, 0.1, 0.5])
    z = -cam / np.linalg.norm(cam)  # toward the target (0, 0, 0)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    R = np.column_stack([x, np.cross(z, x), z])  # w_R_c
    L = []
    for p in P:
        X, Y, Z = R.T @ (p - cam)
        u, v = X / Z, Y / Z
        L += [[-1 / Z, 0, u / Z, u * v, -(1 + u * u), v], [0, -1 / Z, v / Z, 1 + v * v, -u * v, -u]]
    L = np.array(L)
    s = np.linalg.svd(L, compute_uv=False)
    d = cam - centre
    rho = np.linalg.norm(d - axis * (axis @ d))
    ref = {"radius": r, "sigma_min": s[-1], "det_L": np.linalg.det(L),
           "lambda_min_F": s[-1] ** 2, "cyl_distance": rho - r}
    tol = {}
    bad = 0
    for k, v in ref.items():
        err = abs(got[k] - v) / abs(v)
        ok = err <= tol.get(k, 1e-12)
        bad += not ok
        print(f"{k}: example {got[k]:.17g}, numpy {v:.17g}, relative difference {err:.2g}{'' if ok else '  <-- too large'}")
    if abs(ref["cyl_distance"]) < 0.2 * r:
        print("the pose is too close to the cylinder for these tolerances")
        bad += 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
