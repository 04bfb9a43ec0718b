# vsing.singular_set against an independent numpy implementation of the stacked L (σ_min by numpy's SVD at
# the centres and on a dense grid around them) and the published IJCV 2021 scene 2.
import numpy as np
import pytest

import vsing

SCENE1 = np.array([[0, 0, 0], [1, 0, 0], [0.6, 0.4, 0], [0.3, 0.9, 0.3]], dtype=float)
SCENE2 = np.array([[0, 0, 0], [1, 0, 0], [0.7, 0.3, 0], [0.3, 0.8, 0.3]], dtype=float)


def look_at(c, target):
    z = target - c
    z /= np.linalg.norm(z)
    x = np.cross(z, [0.0, 0.0, 1.0]) if abs(z[2]) < 0.999 else np.cross(z, [1.0, 0.0, 0.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return np.column_stack([x, y, z])


def sigma(points, c):
    """(σ_min, σ_max) of the 2n × 6 L of eq. (4), look-at the centroid; numpy only."""
    R = look_at(c, points.mean(axis=0))
    rows = []
    for p in points:
        X, Y, Z = R.T @ (p - c)
        x, y = X / Z, Y / Z
        rows.append([-1 / Z, 0, x / Z, x * y, -(1 + x * x), y])
        rows.append([0, -1 / Z, y / Z, 1 + y * y, -x * y, -x])
    s = np.linalg.svd(np.array(rows), compute_uv=False)
    return s[-1], s[0]


def test_published_scene_two_and_numpy_sigma():
    s = vsing.singular_set(SCENE2)
    assert s.kind == "points" and s.certified, s.certificate
    assert len(s) == 2  # the sympy Gröbner reference (data/singular_set/ijcv_reference_centres.csv)
    # Pascual-Escudero et al., IJCV 2021, config.yaml scene 2, printed with 10 digits.
    d = np.linalg.norm(s.positions - [1.019461993, -0.3419832309, 2.546854000], axis=1)
    assert d.min() <= 1e-8
    for c in s.positions:
        assert sigma(SCENE2, c)[0] <= 1e-10
    # pairs C, 2O − C
    np.testing.assert_allclose(s.positions + s.positions[s.pair], np.tile(2 * s.sphere_centre, (len(s), 1)), atol=1e-12)
    np.testing.assert_allclose(s.mirror, s.positions[s.pair], atol=1e-12)


def test_no_grid_minimum_is_missed():
    # numpy grid of σ_min/σ_max (41³ over [-1.5, 2.5]³, every point well in front), batched SVDs: each local
    # minimum below 1e-2 lies within two grid steps of a returned centre (the ratio vanishes only there).
    s = vsing.singular_set(SCENE1)
    n = 41
    g = np.linspace(-1.5, 2.5, n)
    h = g[1] - g[0]
    C = np.stack(np.meshgrid(g, g, g, indexing="ij"), axis=-1).reshape(-1, 3)
    m = SCENE1.mean(axis=0)
    z = m - C
    dist = np.linalg.norm(z, axis=1)
    ok = dist > 1e-9
    z[ok] /= dist[ok, None]
    up = np.where(np.abs(z[:, 2:3]) < 0.999, [[0.0, 0.0, 1.0]], [[1.0, 0.0, 0.0]])
    x = np.cross(z, up)
    x /= np.linalg.norm(x, axis=1)[:, None]
    y = np.cross(z, x)
    P = SCENE1[None, :, :] - C[:, None, :]            # (N, 4, 3)
    X, Y, Z = (np.einsum("npk,nk->np", P, a) for a in (x, y, z))
    front = ok & (Z.min(axis=1) >= 0.05 * dist)
    Zs = np.where(front[:, None], Z, 1.0)
    u, v = X / Zs, Y / Zs
    L = np.zeros((len(C), 8, 6))
    L[:, 0::2, 0] = -1 / Zs
    L[:, 0::2, 2] = u / Zs
    L[:, 0::2, 3] = u * v
    L[:, 0::2, 4] = -(1 + u * u)
    L[:, 0::2, 5] = v
    L[:, 1::2, 1] = -1 / Zs
    L[:, 1::2, 2] = v / Zs
    L[:, 1::2, 3] = 1 + v * v
    L[:, 1::2, 4] = -u * v
    L[:, 1::2, 5] = -u
    sv = np.linalg.svd(L, compute_uv=False)
    V = np.where(front, sv[:, -1] / sv[:, 0], np.inf).reshape(n, n, n)
    # Refine every grid local minimum below 1e-2 with scipy's Nelder–Mead (an independent local search): the
    # ones that reach a singular point (ratio < 1e-9) must be returned centres; others are regular minima.
    from scipy.optimize import minimize

    def ratio(c):
        c = np.asarray(c, dtype=float)
        if np.min((SCENE1 - c) @ look_at(c, m)[:, 2]) < 0.05 * np.linalg.norm(c - m):
            return 1.0
        lo, hi = sigma(SCENE1, c)
        return lo / hi

    singular = 0
    for i, j, k in zip(*np.nonzero(V < 1e-2)):
        if 0 < i < n - 1 and 0 < j < n - 1 and 0 < k < n - 1 and V[i, j, k] <= V[i - 1:i + 2, j - 1:j + 2, k - 1:k + 2].min():
            r = minimize(ratio, [g[i], g[j], g[k]], method="Nelder-Mead",
                         options={"xatol": 1e-11, "fatol": 1e-16, "maxfev": 600})
            # (the singular minima converge in ~370 evaluations; the regular ones, on the edge of the
            # points-in-front region, stay above 1e-4: 600 evaluations separate them by 10 decades)
            if r.fun < 1e-9:
                assert np.linalg.norm(s.positions - r.x, axis=1).min() <= 1e-6, r.x
                singular += 1
    # and every returned centre (both are in the grid, every point in front) is such a refined minimum
    assert singular >= len(s)


def test_three_points_and_degenerate_inputs():
    s = vsing.singular_set(SCENE1[:3])
    assert s.kind == "cylinder" and len(s) == 0
    # closed form: circumradius of (0,0,0), (1,0,0), (0.6,0.4,0) = abc / (4A)
    a, b, c = 1.0, np.hypot(0.6, 0.4), np.hypot(0.4, 0.4)
    assert s.cylinder["radius"] == pytest.approx(a * b * c / (4 * 0.5 * 0.4), rel=1e-14)
    with pytest.raises(ValueError, match="collinear"):
        vsing.singular_set([[0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 1]])
    sq = vsing.singular_set([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    assert sq.kind == "none" and sq.degeneracy == "concyclic" and not sq.certified


def cylinder_distances(points, c):
    """Distance from c to every triple cylinder (axis normal to the triple's plane through its circumcentre),
    numpy float64 only."""
    import itertools
    out = []
    for i, j, k in itertools.combinations(range(len(points)), 3):
        a, u, v = points[i], points[j] - points[i], points[k] - points[i]
        w = np.cross(u, v)
        cc = a + (u @ u * np.cross(v, w) + v @ v * np.cross(w, u)) / (2 * (w @ w))
        d = c - cc
        out.append(abs(np.linalg.norm(d - w * (w @ d) / (w @ w)) - np.linalg.norm(a - cc)))
    return np.array(out)


def test_near_collinear_triple_centres_are_proved():
    # Issue 33: a triple 2.5e-8 from collinear (cylinder radius ~1e7) gave centres ~120 m off, "certified".
    # Reference: sympy Groebner, data/singular_set/near_collinear_reference.csv (30 digits).
    p = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 1e-7], [0.3, 0.9, 0.3]], dtype=float)
    s = vsing.singular_set(p)
    assert s.certified and s.centre_certified.all(), s.certificate
    d = np.linalg.norm(s.positions - [0.3000000314500007, 1.0000000148333328, -1.0500000628999905e-08], axis=1)
    assert d.min() <= 1e-12
    near = s.positions[d.argmin()]
    # independent float64 check on every cylinder: radius 1e7 rounds to ~1e-9 here
    assert cylinder_distances(p, near).max() <= 1e-8
    assert (s.residual <= s.error_bound * (1 + 1e-9)).all()
    assert (s.error_bound <= 1e-9 * (2 + np.linalg.norm(s.positions - s.sphere_centre, axis=1)) + 4e-16 * np.linalg.norm(s.positions, axis=1)).all()


def look_at_ratio(points, c):
    """σ_min/σ_max of the stacked L at the look-at pose from c to the centroid, numpy only (the measure of
    vsing's near-singular search, docs/design.md)."""
    z = points.mean(0) - c
    z /= np.linalg.norm(z)
    x = np.cross([0.0, 1.0, 0.0] if abs(z[1]) < 0.9 else [1.0, 0.0, 0.0], z)
    x /= np.linalg.norm(x)
    R = np.stack([x, np.cross(z, x), z], 1)
    rows = []
    for p in points:
        X, Y, Z = R.T @ (p - c)
        u, v = X / Z, Y / Z
        rows += [[-1 / Z, 0, u / Z, u * v, -(1 + u * u), v], [0, -1 / Z, v / Z, 1 + v * v, -u * v, -u]]
    s = np.linalg.svd(np.array(rows), compute_uv=False)
    return s[-1] / s[0]


def test_near_singular_centre_of_rounded_points_and_visibility():
    # Issue 30: scene 1 plus two points of the horopter through its mirror centre, written to 6 decimals: no
    # exact centre (certified), one near-singular centre where numpy's SVD gives a ratio ~1e-8 (generic
    # points: ~1e-2).
    pts = np.vstack([SCENE1, [[1.005084, -0.006314, -0.001671], [0.585464, 0.556386, 0.260497]]])
    s = vsing.singular_set(pts)
    assert len(s) == 0 and s.kind == "none" and s.certified
    assert s.near is not None and s.near["count"] == 1
    c = s.near_positions[0]
    assert look_at_ratio(pts, c) == pytest.approx(s.near_ratio[0], rel=1e-6)
    assert s.near_ratio[0] < 1e-7
    assert np.linalg.norm(c - vsing.singular_set(SCENE1).positions[0]) < 1e-5
    # near_tau = 0: no search
    assert vsing.singular_set(pts, near_tau=0).near is None
    with pytest.raises(ValueError, match="near_tau"):
        vsing.singular_set(pts, near_tau=2)
    # visibility of scene 1's two centres: the cone at each, checked against the directions by numpy
    s1 = vsing.singular_set(SCENE1)
    for k in range(len(s1)):
        d = SCENE1 - s1.positions[k]
        d /= np.linalg.norm(d, axis=1)[:, None]
        # the cone's axis lies in the directions' hull: a fine search over their convex combinations
        w = np.random.default_rng(k).dirichlet(np.ones(len(d)), 20000)
        a = w @ d
        a /= np.linalg.norm(a, axis=1)[:, None]
        best = np.degrees(np.arccos((a @ d.T).min(1).max()))
        assert s1.cone_half_angle_deg[k] <= best + 1e-9
        assert s1.cone_half_angle_deg[k] == pytest.approx(best, abs=0.5)
    assert s1.visibility["admissible"] == 2
