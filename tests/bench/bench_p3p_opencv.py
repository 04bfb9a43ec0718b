#!/usr/bin/env python3
"""OpenCV's solveP3P (flags P3P and AP3P) against vsing's certified P3P on the same images (run by hand, not
by ctest; OpenCV is a bench-only dependency: Debian python3-opencv).

Cases: random views of random triangles, and cameras at relative distance eps = 1e-3 ... 1e-8 (and 0, up to
rounding) from the danger cylinder (the circumcylinder, axis normal to the points' plane). The truth is the
certified set of positive solutions (vsing.p3p, certified=True; a double root counts once). For each solver:
  missed     certified positive solutions with no returned pose within TOL of them,
  duplicate  returned poses that match a certified solution another returned pose already matched,
  spurious   returned poses that match no certified solution (beyond TOL); 'spur reproducing' counts those
             that nonetheless reproduce the image to 1e-9 (a solution the certified set would have missed).
TOL = 1e-6 relative to the camera's distance to the centroid, on the centre (and the same count at 1e-3:
'missed@1e-3'). vsing's fast path (certified=False) is counted the same way.
Usage: PYTHONPATH=build/release/python /usr/bin/python3 tests/bench/bench_p3p_opencv.py [--cases N] [--seed S] [--json F]
"""
import argparse
import json
import sys

import numpy as np

import vsing

try:
    import cv2
except ImportError:
    sys.exit("bench_p3p_opencv: needs OpenCV's Python module (Debian: apt-get install python3-opencv)")


def random_triangle(rng):
    while True:
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        w, x, y, z = q
        R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                      [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                      [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
        P = rng.normal(size=3) * 0.2 + (R @ np.column_stack([rng.normal(size=(3, 2)) * 0.1, np.zeros(3)]).T).T
        a, b = P[1] - P[0], P[2] - P[0]
        if np.linalg.norm(np.cross(a, b)) > 0.05 * max(np.linalg.norm(a), np.linalg.norm(b), np.linalg.norm(P[2] - P[1])) ** 2:
            return P


def circumcylinder(P):
    a, b = P[1] - P[0], P[2] - P[0]
    n = np.cross(a, b)
    centre = P[0] + (np.dot(a, a) * np.cross(b, n) + np.dot(b, b) * np.cross(n, a)) / (2 * np.dot(n, n))
    return centre, n / np.linalg.norm(n), np.linalg.norm(P[0] - centre)


def look_at(c, target, rng):
    z = target - c
    z /= np.linalg.norm(z)
    x = np.cross(z, rng.normal(size=3))
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def observe(R, c, P):
    cp = (P - c) @ R
    return cp[:, :2] / cp[:, 2:], cp[:, 2]


def opencv_centres(P, img, flag):
    try:
        n, rvecs, tvecs = cv2.solveP3P(P.astype(np.float64), img.astype(np.float64), np.eye(3), None, flags=flag)
    except cv2.error:
        return []
    out = []
    for r, t in zip(rvecs, tvecs):
        Rcw, _ = cv2.Rodrigues(r)
        c = -Rcw.T @ t.reshape(3)
        cp = (P - c) @ Rcw.T
        if np.all(cp[:, 2] > 0) and np.all(np.isfinite(c)):
            out.append(c)
    return out


FALLBACKS = [0]  # fast-path calls that the exact path answered (roots merging at floating-point level)


def vsing_fast_centres(P, img):
    r = vsing.p3p(P, image=img, certified=False)
    FALLBACKS[0] += bool(r["certified"])
    return list(r["poses"][r["positive"]][:, :3])


def genuine(P, img, c, tol=1e-9):
    """Whether some pose with centre c reproduces the image: the rotation from the centre alone (Kabsch on the
    bearings scaled to the distances from c), so that a spurious return is told from a solution vsing missed."""
    X = P - c
    B = np.column_stack([img, np.ones(3)])
    B /= np.linalg.norm(B, axis=1)[:, None]
    Y = B * np.linalg.norm(X, axis=1)[:, None]
    U, _, Vt = np.linalg.svd(Y.T @ X)
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(U @ Vt))])
    Rcw = U @ D @ Vt
    cp = X @ Rcw.T
    return bool(np.all(cp[:, 2] > 0) and np.max(np.abs(cp[:, :2] / cp[:, 2:] - img)) < tol)


def count(truth, got, tol, P=None, img=None):
    used = [0] * len(truth)
    spurious = unmatched_genuine = 0
    for c in got:
        d = [np.linalg.norm(c - t) for t in truth]
        k = int(np.argmin(d)) if d else -1
        if k < 0 or d[k] > tol:
            spurious += 1
            unmatched_genuine += P is not None and genuine(P, img, c)
        else:
            used[k] += 1
    missed = sum(u == 0 for u in used)
    duplicate = sum(max(u - 1, 0) for u in used)
    return missed, duplicate, spurious, unmatched_genuine


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cases", type=int, default=500)
    ap.add_argument("--seed", type=int, default=20261225)
    ap.add_argument("--json", default="")
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    solvers = {"opencv_p3p": lambda P, img: opencv_centres(P, img, cv2.SOLVEPNP_P3P),
               "opencv_ap3p": lambda P, img: opencv_centres(P, img, cv2.SOLVEPNP_AP3P),
               "vsing_fast": vsing_fast_centres}
    families = [("random", None)] + [(f"cylinder eps={e:g}", e) for e in (1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 0.0)]
    table = {}
    for name, eps in families:
        tot = {s: [0, 0, 0, 0, 0] for s in solvers}
        FALLBACKS[0] = 0
        cases = doubles = truth_n = 0
        while cases < args.cases:
            P = random_triangle(rng)
            centre, axis, r = circumcylinder(P)
            if eps is None:
                c = P.mean(axis=0) + rng.normal(size=3) * 0.3
                c += axis * (abs(np.dot(c - centre, axis)) + 0.2 * r - np.dot(c - centre, axis))
            else:
                e1 = P[0] - centre
                e1 /= np.linalg.norm(e1)
                e2 = np.cross(axis, e1)
                phi = rng.uniform(0, 2 * np.pi)
                c = centre + r * (1 + eps) * (np.cos(phi) * e1 + np.sin(phi) * e2) + axis * r * rng.uniform(0.8, 3.0)
            R = look_at(c, P.mean(axis=0), rng)
            img, Z = observe(R, c, P)
            if np.min(Z) < 0.1 * r:
                continue
            res = vsing.p3p(P, image=img)
            if res["degenerate"]:
                continue
            cases += 1
            truth = list(res["poses"][res["positive"]][:, :3])
            truth_n += len(truth)
            doubles += int(np.sum(res["multiplicity"][res["positive"]] >= 2))
            scale = np.linalg.norm(c - P.mean(axis=0))
            for s, f in solvers.items():
                got = f(P, img)
                m, d, sp, g = count(truth, got, 1e-6 * scale, P, img)
                m3 = count(truth, got, 1e-3 * scale)[0]
                for i, v in enumerate((m, d, sp, m3, g)):
                    tot[s][i] += v
        table[name] = {"cases": cases, "certified_positive": truth_n, "double_roots": doubles,
                       "fast_exact_fallbacks": FALLBACKS[0],
                       **{s: dict(zip(("missed", "duplicate", "spurious", "missed@1e-3", "spurious_reproducing_image"), v))
                          for s, v in tot.items()}}
        row = ", ".join(f"{s}: miss {v[0]} dup {v[1]} spur {v[2]} (miss@1e-3 {v[3]}, spur reproducing {v[4]})"
                        for s, v in tot.items())
        print(f"{name:22s} cases {cases}, certified positive {truth_n} (double {doubles}, fast->exact "
              f"{FALLBACKS[0]}); {row}", flush=True)
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"seed": args.seed, "opencv": cv2.__version__, "families": table}, f, indent=2)


if __name__ == "__main__":
    main()
