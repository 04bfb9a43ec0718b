"""Checks of the reference implementation itself (servo_reference.py), against the paper's closed forms,
central finite differences and scipy: a golden is only as good as the script that wrote it.

Run: /usr/bin/python3 -m pytest tests/reference   (ctest: reference_self_test)
"""
import math
import os
import sys

import numpy as np
import pytest
import scipy.linalg

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import servo_reference as ref  # noqa: E402

POINTS = np.array([[0.10, 0.00, 0.0], [-0.05, 0.08, 0.0], [-0.07, -0.06, 0.0]])


def scene(seed):
    rng = np.random.default_rng(seed)
    pts = rng.uniform(-0.1, 0.1, (3, 3))
    c = pts.mean(axis=0) + np.array([rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(0.3, 0.6)])
    R, c = ref.look_at(c, pts.mean(axis=0) + rng.uniform(-0.02, 0.02, 3), rng.uniform(-30, 30))
    s = rng.uniform(0.5, 2.0, 6)
    return pts, s, R, c


def test_se3_exp_equals_the_matrix_exponential():
    # Closed form against scipy's expm of the 4x4 twist matrix [[w]x, nu; 0, 0].
    rng = np.random.default_rng(1)
    for scale in (1e-10, 1e-3, 0.3, 2.0):
        xi = rng.normal(size=6) * scale
        M = np.zeros((4, 4))
        M[:3, :3] = ref.skew(xi[3:])
        M[:3, 3] = xi[:3]
        E = scipy.linalg.expm(M)
        R, t = ref.se3_exp(xi)
        assert np.max(np.abs(R - E[:3, :3])) < 1e-14
        assert np.max(np.abs(t - E[:3, 3])) < 1e-14


def test_interaction_is_the_derivative_of_the_image_under_the_motion():
    # Eq. (3): d(xy)/dt = L v under w_T_c exp(dt [v]), central differences.
    for seed in range(5):
        pts, _, R, c = scene(seed)
        xy, Z = ref.observe(R, c, pts)
        L = ref.interaction(xy, Z)
        h = 1e-6
        for j in range(6):
            v = np.zeros(6)
            v[j] = 1.0
            xp, _ = ref.observe(*ref.move(R, c, v, h), pts)
            xm, _ = ref.observe(*ref.move(R, c, v, -h), pts)
            assert np.max(np.abs((xp - xm) / (2 * h) - L[:, j])) < 1e-7


def test_eq13_and_eq14_equal_the_general_trace_gradient():
    # Eq. (13) and (14) transcribed term by term, for one point with sigma_x != sigma_y.
    x, y, Z, sx, sy = 0.13, -0.21, 0.7, 0.8, 1.3
    s = np.array([1 / sx ** 2, 1 / sy ** 2])
    m, LF, _, _, _ = ref.metric_derivatives(np.array([x, y]), np.array([Z]), s, "trace")
    assert abs(m - ref.trace_F_eq13(x, y, Z, sx, sy)) < 1e-12 * m
    assert np.max(np.abs(LF - ref.LF_eq14(x, y, Z, sx, sy))) < 1e-12 * np.max(np.abs(LF))


@pytest.mark.parametrize("metric", ref.METRICS)
def test_metric_derivatives_match_finite_differences(metric):
    # L_F (eq. 11) by central differences of m in each image coordinate with depths held; d_paper = L_F L
    # (eq. 15); d_full against central differences of m along the motion (depths move).
    for seed in range(4):
        pts, s, R, c = scene(seed)
        xy, Z = ref.observe(R, c, pts)
        m, LF, dZ, d_paper, d_full = ref.metric_derivatives(xy, Z, s, metric)

        def val(xy_, Z_):
            return ref.metric_and_G(ref.interaction(xy_, Z_), s, metric)[0]

        h = 1e-6
        scale = max(abs(m), 1e-12)
        for i in range(6):
            e = np.zeros(6)
            e[i] = h
            fd = (val(xy + e, Z) - val(xy - e, Z)) / (2 * h)
            assert abs(fd - LF[i]) < 1e-6 * scale + 1e-6 * abs(LF[i])
        for i in range(3):
            e = np.zeros(3)
            e[i] = h
            fd = (val(xy, Z + e) - val(xy, Z - e)) / (2 * h)
            assert abs(fd - dZ[i]) < 1e-6 * scale + 1e-6 * abs(dZ[i])
        assert np.max(np.abs(d_paper - LF @ ref.interaction(xy, Z))) < 1e-12 * max(1.0, np.max(np.abs(d_paper)))
        for j in range(6):
            v = np.zeros(6)
            v[j] = 1.0
            mp = val(*ref.observe(*ref.move(R, c, v, h), pts))
            mm = val(*ref.observe(*ref.move(R, c, v, -h), pts))
            fd = (mp - mm) / (2 * h)
            assert abs(fd - d_full[j]) < 1e-6 * scale + 1e-6 * abs(d_full[j])


def test_metrics_match_their_definitions():
    # Eigenvalues of F = L^T S L formed explicitly (eq. 8) at a regular pose.
    pts, s, R, c = scene(3)
    xy, Z = ref.observe(R, c, pts)
    L = ref.interaction(xy, Z)
    lam = np.linalg.eigvalsh(ref.fisher(L, s))
    tau = 0.05
    want = {"trace": lam.sum(), "det": lam.prod(), "logdet": np.log(lam).sum(), "lambda_min": lam[0],
            "softmin": -tau * math.log(np.sum(np.exp(-lam / tau)))}
    for k, w in want.items():
        assert abs(ref.metric_and_G(L, s, k)[0] - w) < 1e-9 * max(1.0, abs(w)), k


def test_det_identity_and_cylinder():
    # domain notes: det(L) (Z1 Z2 Z3)^3 = (2A)^2 (r^2 - rho^2); the three points lie on the cylinder.
    cyl = ref.cylinder(POINTS)
    for p in POINTS:
        assert abs(ref.signed_distance(cyl, p)) < 1e-15
    area2 = np.linalg.norm(np.cross(POINTS[1] - POINTS[0], POINTS[2] - POINTS[0]))
    rng = np.random.default_rng(5)
    for _ in range(20):
        c = np.array([rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(0.2, 0.8)])
        R, c = ref.look_at(c, POINTS.mean(axis=0), rng.uniform(-40, 40))
        xy, Z = ref.observe(R, c, POINTS)
        lhs = np.linalg.det(ref.interaction(xy, Z)) * np.prod(Z) ** 3
        r = cyl[2]
        rho = ref.signed_distance(cyl, c) + r
        assert abs(lhs - area2 ** 2 * (r * r - rho * rho)) < 1e-12


def test_weighted_velocity_minimizes_the_paper_cost():
    # Eq. (19): the gradient of sum_k w_k 1/2 |J_k v - r_k|^2 + w |v|^2 vanishes at the solution, and every
    # perturbation raises the cost (a strictly convex quadratic).
    rng = np.random.default_rng(2)
    rows = [(rng.uniform(0.1, 3), rng.normal(size=(k, 6)), rng.normal(size=k)) for k in (6, 1, 3)]
    w = 1e-2
    v = ref.weighted_velocity(rows, w)

    def cost(u):
        return sum(wk * 0.5 * np.sum((J @ u - r) ** 2) for wk, J, r in rows) + w * u @ u

    grad = sum(wk * J.T @ (J @ v - r) for wk, J, r in rows) + 2 * w * v
    assert np.max(np.abs(grad)) < 1e-12
    for _ in range(10):
        assert cost(v + 1e-4 * rng.normal(size=6)) > cost(v)


def test_classical_law_decays_the_error_at_rate_lambda():
    # -lambda L^+ e with a regular square L: L v = -lambda e exactly (eq. 5's constraint).
    pts, _, R, c = scene(4)
    xy, Z = ref.observe(R, c, pts)
    L = ref.interaction(xy, Z)
    e = np.random.default_rng(0).normal(size=6) * 1e-2
    assert np.max(np.abs(L @ ref.classical_velocity(L, e, 0.7) + 0.7 * e)) < 1e-13


def test_position_task_moves_towards_the_goal():
    # Eq. (18) with e_pos = c_R_w (c_goal - c): the least-squares v moves the centre at rate lambda to the goal.
    pts, _, R, c = scene(6)
    goal = c + np.array([0.1, -0.2, 0.05])
    J, r = ref.position_rows(R, c, goal, 2.0)
    v = np.concatenate([np.linalg.lstsq(J[:, :3], r, rcond=None)[0], np.zeros(3)])
    h = 1e-6
    _, c1 = ref.move(R, c, v, h)
    assert np.max(np.abs((c1 - c) / h - 2.0 * (goal - c))) < 1e-6


def test_active_vision_rows_ask_for_growth():
    # e_F = 1/m, de_F/dt = -lambda e_F <=> dm/dt = lambda m: the least-squares v of eq. (16) alone raises m.
    pts, s, R, c = scene(7)
    xy, Z = ref.observe(R, c, pts)
    for metric in ref.METRICS:
        for nz in ref.NORMALIZATIONS:
            av = {"metric": metric, "derivative": "full", "normalization": nz, "gain": 0.5}
            J, r, m = ref.active_vision_rows(xy, Z, s, av)
            v = np.linalg.pinv(J) @ r
            h = 1e-5
            m1 = ref.metric_and_G(ref.interaction(*ref.observe(*ref.move(R, c, v, h), pts)), s, metric)[0]
            rate = (m1 - m) / h
            # proportional: dm/dt = lambda |m|; log_rate: d log|m|/dt = lambda, i.e. the same rate, except
            # for logdet, already a log: dm/dt = lambda.
            want = 0.5 if (nz == "log_rate" and metric == "logdet") else 0.5 * abs(m)
            assert abs(rate - want) < 1e-3 * abs(want), (metric, nz)


def test_crossings_count_sign_changes():
    assert ref.count_crossings([0.1, 0.05, -0.01, -0.02, 0.0, 0.3]) == 2
    assert ref.count_crossings([0.1, 0.2]) == 0
    assert ref.adaptive_factor(0.01, 0.03, 2, 10000) == pytest.approx(9.0)
    assert ref.adaptive_factor(0.5, 0.03, 2, 10000) == 1.0
    assert ref.adaptive_factor(1e-9, 0.03, 2, 10000) == 10000


def test_p3p_finds_the_pose_of_its_own_image():
    # Grunert's quartic: the true pose is among the (at most four) solutions, each of which reproduces the image.
    found = 0
    for seed in range(100):
        pts, _, R, c = scene(seed)
        xy, _ = ref.observe(R, c, pts)
        sols = ref.p3p(pts, xy)
        assert 1 <= len(sols) <= 4
        for Rs, cs in sols:
            assert np.max(np.abs(ref.observe(Rs, cs, pts)[0] - xy)) < 1e-9
            assert abs(np.linalg.det(Rs) - 1) < 1e-12
        best = min(np.linalg.norm(cs - c) for _, cs in sols)
        found += best < 1e-8
    assert found == 100
