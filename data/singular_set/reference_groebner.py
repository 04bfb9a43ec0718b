#!/usr/bin/env python3
"""Independent reference for the singular centres of four object points (imports nothing of vsing).

Every triple's singularity cylinder (axis = normal of the triple's plane through its circumcentre, radius =
circumradius) is written as a polynomial in (x, y, z) with exact rational coefficients (the doubles of the
input, exactly); sympy's lex Groebner basis of the four cylinders gives a univariate polynomial in z whose
real roots are back-substituted through the basis. Prints CSV: scene, index, x, y, z (17 digits).

Usage: /usr/bin/python3 data/singular_set/reference_groebner.py data/singular_set/ijcv_published.csv 1 2
       /usr/bin/python3 data/singular_set/reference_groebner.py --points P.csv NAME   (an X,Y,Z CSV of four points)
"""
import csv
import itertools
import sys

import sympy as sp


def cylinders(P, X):
    eqs = []
    for i, j, k in itertools.combinations(range(4), 3):
        a, b, c = P[i], P[j], P[k]
        u, v = b - a, c - a
        w = u.cross(v)
        N = w.dot(w)
        cc = a + (u.dot(u) * v.cross(w) + v.dot(v) * w.cross(u)) / (2 * N)
        r2 = (a - cc).dot(a - cc)
        d = X - cc
        eqs.append(sp.expand(N * d.dot(d) - d.dot(w) ** 2 - N * r2))
    return eqs


def centres(points):
    P = [sp.Matrix([sp.Rational(float(t)) for t in p]) for p in points]
    x, y, z = sp.symbols("x y z")
    G = sp.groebner(cylinders(P, sp.Matrix([x, y, z])), x, y, z, order="lex")
    uni = [g for g in G.exprs if g.free_symbols <= {z}]
    assert len(uni) == 1, "basis not in shape position"
    out = []
    for z0 in sp.Poly(uni[0], z).real_roots():
        sub = {z: z0}
        # the basis elements linear in y and in x give them from z (shape position)
        ylin = [g for g in G.exprs if sp.degree(g, x) == 0 and sp.degree(g, y) == 1]
        y0 = sp.solve(ylin[0].subs(sub), y)[0]
        xlin = [g for g in G.exprs if sp.degree(g, x) == 1]
        x0 = sp.solve(xlin[0].subs({z: z0, y: y0}), x)[0]
        out.append(tuple(sp.N(v, 30) for v in (x0, y0, z0)))
    return out


def main():
    if sys.argv[1] == "--points":
        pts = [tuple(float(t) for t in r) for r in list(csv.reader(open(sys.argv[2])))[1:] if r]
        print("scene,index,x,y,z")
        for i, c in enumerate(sorted(centres(pts), key=lambda c: float(c[0]))):
            print(f"{sys.argv[3]},{i}," + ",".join(f"{float(v):.17g}" for v in c))
        return
    rows = [r for r in csv.reader(l for l in open(sys.argv[1]) if not l.startswith("#"))]
    head, rows = rows[0], rows[1:]
    want = set(sys.argv[2:])
    print("scene,index,x,y,z")
    for r in rows:
        d = dict(zip(head, r))
        if want and d["scene"] not in want:
            continue
        f = [float(d[k]) for k in ("d1", "d2", "d3", "d4", "d5")]
        pts = [(0, 0, 0), (1, 0, 0), (f[0], f[1], 0), (f[2], f[3], f[4])]
        for i, c in enumerate(sorted(centres(pts), key=lambda c: float(c[0]))):
            print(f"{d['scene']},{i}," + ",".join(f"{float(v):.17g}" for v in c))


if __name__ == "__main__":
    main()
