# vsing.evaluate, interaction_matrix, fisher, metric_gradient and singularity_cylinder: against `vsing eval`
# (17 significant digits, so equal doubles), against closed forms, both pose layouts, and every bad argument.
import math

import numpy as np
import pytest

import vsing
from conftest import POINTS, quat_to_matrix, read_csv, run_cli, write_points_csv, write_poses_csv


def random_poses(n, seed=3):
    rng = np.random.default_rng(seed)
    c = np.column_stack([rng.uniform(-0.3, 0.3, n), rng.uniform(-0.3, 0.3, n), rng.uniform(0.2, 0.8, n)])
    # Some exactly on the cylinder (radius of the default points) to reach the singular edge.
    r = vsing.singularity_cylinder(POINTS)
    k = np.arange(0, n, 7)
    ang = rng.uniform(0, 2 * np.pi, len(k))
    c[k, 0] = r.centre[0] + r.radius * np.cos(ang)
    c[k, 1] = r.centre[1] + r.radius * np.sin(ang)
    return vsing.look_at(c, POINTS.mean(axis=0))


def test_evaluate_equals_vsing_eval_bit_for_bit(tmp_path, vsing_bin):
    poses = random_poses(300)
    # Poses looking away from the points (optical axis +z from above): invalid in both.
    poses[5] = [0.1, 0.0, 0.5, 1.0, 0.0, 0.0, 0.0]
    poses[77] = [0.0, 0.1, 0.6, 1.0, 0.0, 0.0, 0.0]
    write_points_csv(tmp_path / "p.csv", POINTS)
    write_poses_csv(tmp_path / "poses.csv", poses)
    run_cli(vsing_bin, "eval", "--points", tmp_path / "p.csv", "--poses", tmp_path / "poses.csv", "-o",
            tmp_path / "eval.csv", "--sigma", "0.5")
    cli = read_csv(tmp_path / "eval.csv")
    ev = vsing.evaluate(POINTS, poses, sigma=0.5)
    d = ev.to_dict()
    assert list(d) == list(cli), "to_dict() has the columns of vsing eval, in order"
    assert not ev.valid[5] and not ev.valid[77] and ev.valid.sum() == 298
    assert ev.reason[5] == "behind_camera" and ev.reason[0] == ""
    for name, cells in cli.items():
        if name == "valid":
            assert [int(v) for v in d[name]] == [int(c) for c in cells]
            continue
        if name == "reason":
            assert list(d[name]) == list(cells)
            continue
        got = d[name]
        for k, c in enumerate(cells):
            if c == "nan":
                assert not ev.valid[k] and math.isnan(got[k]), (name, k)  # rank included: NaN, as the table
            else:
                assert float(c) == float(got[k]), (name, k, c, got[k])  # 17 digits: the same double


def test_shapes_dtypes_and_both_layouts():
    poses = random_poses(50)
    ev = vsing.evaluate(POINTS, poses)
    assert ev.sigma.shape == (50, 6) and ev.x.shape == (50, 6) and ev.Z.shape == (50, 3)
    assert ev.rank.dtype == np.float64 and ev.valid.dtype == np.bool_ and ev.cond.dtype == np.float64
    assert ev.valid.all() and set(np.unique(ev.rank)) <= {5.0, 6.0}  # whole numbers where valid (some on the cylinder)
    for k in ("cond", "det_L", "trace_F", "det_F", "logdet_F", "lambda_min_F", "lambda_max_F", "cyl_distance"):
        assert getattr(ev, k).shape == (50,)
    # (N, 4, 4) w_T_c built by numpy from the same quaternions: equal up to the rounding of R.
    ev4 = vsing.evaluate(POINTS, quat_to_matrix(poses))
    np.testing.assert_allclose(ev4.sigma, ev.sigma, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(ev4.lambda_min_F, ev.lambda_min_F, rtol=1e-6, atol=1e-14)
    assert (ev4.rank == ev.rank).all()
    # int and float32 arrays are accepted (converted), lists too.
    ev_list = vsing.evaluate(POINTS.tolist(), poses.tolist())
    np.testing.assert_array_equal(ev_list.sigma, ev.sigma)
    # Threads do not change a bit.
    ev1 = vsing.evaluate(POINTS, poses, threads=1)
    np.testing.assert_array_equal(ev1.sigma, ev.sigma)
    # A single pose (7,) gives one row.
    assert vsing.evaluate(POINTS, poses[0]).sigma.shape == (1, 6)
    assert vsing.evaluate(POINTS, np.empty((0, 7))).sigma.shape == (0, 6)


def test_values_against_closed_forms():
    pose = vsing.look_at(np.array([[0.05, -0.02, 0.5]]), [0, 0, 0])[0]
    L = vsing.interaction_matrix(POINTS, pose)
    assert L.shape == (6, 6)
    ev = vsing.evaluate(POINTS, pose[None], sigma=0.1)
    # eq. (4) from the image point and depth the evaluation reports.
    x, y, Z = ev.x[0, 0], ev.x[0, 1], ev.Z[0, 0]
    np.testing.assert_allclose(L[0], [-1 / Z, 0, x / Z, x * y, -(1 + x * x), y], rtol=1e-14)
    np.testing.assert_allclose(L[1], [0, -1 / Z, y / Z, 1 + y * y, -x * y, -x], rtol=1e-14)
    F = vsing.fisher(POINTS, pose, sigma=0.1)
    np.testing.assert_allclose(F, L.T @ L / 0.01, rtol=1e-12, atol=1e-14 * np.abs(F).max())  # cancellations: ε‖F‖
    s = np.linalg.svd(L, compute_uv=False)
    np.testing.assert_allclose(ev.sigma[0], s, rtol=1e-10)
    np.testing.assert_allclose(ev.lambda_min_F[0], np.linalg.eigvalsh(F)[0], rtol=1e-8)
    np.testing.assert_allclose(ev.det_L[0], np.linalg.det(L), rtol=1e-10)
    # N poses: a leading N.
    P = vsing.look_at(np.array([[0.05, -0.02, 0.5], [0.1, 0.1, 0.4]]), [0, 0, 0])
    assert vsing.interaction_matrix(POINTS, P).shape == (2, 6, 6)
    assert vsing.fisher(POINTS, quat_to_matrix(P)).shape == (2, 6, 6)


def test_cylinder_distance_matches_evaluate():
    cyl = vsing.singularity_cylinder(POINTS)
    np.testing.assert_allclose(np.linalg.norm(cyl.axis), 1.0, rtol=1e-15)
    np.testing.assert_allclose(abs(cyl.axis[2]), 1.0, rtol=1e-15)  # points in z = 0: a vertical axis
    # circumradius of the triangle from a·b·c / (4A).
    a, b, c = (np.linalg.norm(POINTS[i] - POINTS[j]) for i, j in ((0, 1), (1, 2), (0, 2)))
    A = 0.5 * np.linalg.norm(np.cross(POINTS[1] - POINTS[0], POINTS[2] - POINTS[0]))
    np.testing.assert_allclose(cyl.radius, a * b * c / (4 * A), rtol=1e-12)
    poses = random_poses(40)
    ev = vsing.evaluate(POINTS, poses)
    np.testing.assert_array_equal(cyl.distance(poses[:, :3]), ev.cyl_distance)
    assert isinstance(cyl.distance(poses[0, :3]), float)


def test_metric_gradient_against_finite_differences():
    pose = vsing.look_at(np.array([[0.12, 0.03, 0.45]]), [0, 0, 0])[0]
    for metric in ("trace", "det", "logdet", "lambda_min", "softmin"):
        g = vsing.metric_gradient(POINTS, pose, metric=metric, sigma=0.5)
        assert g.image.shape == (6,) and g.depth.shape == (3,) and g.depth_held.shape == (6,) and g.full.shape == (6,)
        np.testing.assert_array_equal(g.L_F, g.image)
        # The full derivative along the camera velocity: m(pose moved by dt·v) by central differences.
        L = vsing.interaction_matrix(POINTS, pose)
        for j in range(6):
            h = 1e-6
            def m_at(sign):
                v = np.zeros(6)
                v[j] = sign * h
                return vsing.metric_gradient(POINTS, _moved(pose, v), metric=metric, sigma=0.5).value
            fd = (m_at(1) - m_at(-1)) / (2 * h)
            assert abs(fd - g.full[j]) <= 1e-5 * max(1.0, abs(fd)), (metric, j, fd, g.full[j])
        np.testing.assert_allclose(g.depth_held, g.image @ L, rtol=1e-10, atol=1e-12)


def _moved(p, v):
    """w_T_c · exp([v]) for a small v (first order is enough for a central difference of O(h²))."""
    T = quat_to_matrix(p)[0]
    w = v[3:]
    th = np.linalg.norm(w)
    K = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
    R = np.eye(3) + (np.sin(th) / th if th else 1) * K + ((1 - np.cos(th)) / th**2 if th else 0.5) * K @ K
    D = np.eye(4)
    D[:3, :3] = R
    D[:3, 3] = v[:3]
    return T @ D


@pytest.mark.parametrize("bad, match", [
    (np.zeros((5, 6)), r"poses: expected poses of shape \(N, 7\)"),
    (np.zeros((5, 3, 3)), r"poses: expected poses of shape"),
    (np.array([["a"] * 7]), r"poses: expected an array of real numbers"),
    (np.zeros((2, 7), dtype=complex), r"poses: expected an array of real numbers"),
])
def test_bad_pose_shapes_and_dtypes(bad, match):
    with pytest.raises(ValueError, match=match):
        vsing.evaluate(POINTS, bad)


def test_bad_pose_rows_are_named():
    p = random_poses(10)
    q = p.copy(); q[4, 1] = np.nan
    with pytest.raises(ValueError, match=r"poses\[4\]: expected finite numbers, found nan"):
        vsing.evaluate(POINTS, q)
    q = p.copy(); q[7, 0] = np.inf
    with pytest.raises(ValueError, match=r"poses\[7\]: expected finite"):
        vsing.evaluate(POINTS, q)
    q = p.copy(); q[3, 3:] *= 1.01
    with pytest.raises(ValueError, match=r"poses\[3\]: quaternion norm is 1.01, expected 1 within"):
        vsing.evaluate(POINTS, q)
    # Past the first block of 2048 poses: the lowest bad row is reported whichever thread meets it.
    big = np.repeat(p, 600, axis=0)
    big[5000, 3] = 2.0
    big[3000, 3] = 2.0
    with pytest.raises(ValueError, match=r"poses\[3000\]"):
        vsing.evaluate(POINTS, big)
    T = quat_to_matrix(p)
    T[2, :3, :3] *= 2
    with pytest.raises(ValueError, match=r"poses\[2\]: the rotation block is not a rotation"):
        vsing.evaluate(POINTS, T)
    T = quat_to_matrix(p)
    T[6, 3, 0] = 1
    with pytest.raises(ValueError, match=r"poses\[6\]: expected a homogeneous matrix"):
        vsing.evaluate(POINTS, T)
    T = quat_to_matrix(p)
    T[1, :3, 0] *= -1  # a reflection, det -1
    with pytest.raises(ValueError, match=r"poses\[1\]: the rotation block"):
        vsing.evaluate(POINTS, T)


def test_bad_points_and_options():
    p = random_poses(3)
    with pytest.raises(ValueError, match=r"points: expected an array of shape \(n, 3\) with n >= 3, got \(3, 2\)"):
        vsing.evaluate(np.zeros((3, 2)), p)
    with pytest.raises(ValueError, match=r"points\[1\]: expected finite numbers, found nan"):
        vsing.evaluate([[0, 0, 0], [np.nan, 0, 0], [0, 1, 0]], p)
    with pytest.raises(ValueError, match=r"points: .*collinear"):
        vsing.evaluate([[0, 0, 0], [0.1, 0, 0], [0.2, 0, 0]], p)
    with pytest.raises(ValueError, match=r"points: "):
        vsing.evaluate([[0, 0, 0], [0, 0, 0], [0.2, 0, 0]], p)
    with pytest.raises(ValueError, match=r"sigma: expected a finite number > 0"):
        vsing.evaluate(POINTS, p, sigma=0)
    with pytest.raises(ValueError, match=r"sigma"):
        vsing.evaluate(POINTS, p, sigma=float("nan"))
    with pytest.raises(ValueError, match=r"rank_rtol"):
        vsing.evaluate(POINTS, p, rank_rtol=-1)
    with pytest.raises(ValueError, match=r"threads"):
        vsing.evaluate(POINTS, p, threads=-2)
    with pytest.raises(ValueError, match=r"metric: .*lambda_min"):
        vsing.metric_gradient(POINTS, p[0], metric="nope")
    with pytest.raises(ValueError, match=r"exactly three points"):
        vsing.singularity_cylinder([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0.5]])


def test_point_behind_camera():
    up = np.array([[0.0, 0.0, 0.5, 1.0, 0.0, 0.0, 0.0]])  # optical axis +z, the points are below: behind
    ev = vsing.evaluate(POINTS, up)
    assert not ev.valid[0] and np.isnan(ev.rank[0]) and np.isnan(ev.sigma[0]).all() and np.isfinite(ev.cyl_distance[0])
    with pytest.raises(ValueError, match=r"pose: point 1 is behind the camera"):
        vsing.interaction_matrix(POINTS, up[0])
    with pytest.raises(ValueError, match=r"pose\[1\]: point 1 is behind"):
        vsing.fisher(POINTS, np.vstack([random_poses(1), up]))


def test_four_points():
    pts = np.vstack([POINTS, [[0.02, 0.03, 0.05]]])
    poses = random_poses(20)
    ev = vsing.evaluate(pts, poses)
    assert ev.x.shape == (20, 8) and ev.Z.shape == (20, 4)
    assert np.isnan(ev.cyl_distance).all() and np.isnan(ev.det_L).all()
    assert "cyl_distance" not in ev.to_dict()
    L = vsing.interaction_matrix(pts, poses[0])
    np.testing.assert_allclose(ev.sigma[0], np.linalg.svd(L, compute_uv=False), rtol=1e-10)


def test_a_camera_too_far_for_the_numbers_is_invalid_non_finite():
    # Finite input whose metrics overflow (1e150 m away): invalid with reason non_finite, as in `vsing eval`.
    poses = np.array([[0.0, 0.0, 1e150, 0.0, 1.0, 0.0, 0.0], [0.02, 0.01, 0.5, 0.0, 1.0, 0.0, 0.0]])
    ev = vsing.evaluate(POINTS, poses)
    assert list(ev.valid) == [False, True]
    assert list(ev.reason) == ["non_finite", ""]
    assert np.isnan(ev.sigma[0]).all() and np.isnan(ev.rank[0]) and ev.rank[1] == 6


def test_out_reuses_the_arrays_of_an_earlier_result():
    poses = random_poses(120)
    poses[9] = [0.1, 0.0, 0.5, 1.0, 0.0, 0.0, 0.0]  # behind: invalid
    ev = vsing.evaluate(POINTS, poses[::-1].copy())
    arrays = {k: getattr(ev, k) for k in vsing.Evaluation.ARRAYS}
    assert ev.reason[110] == "behind_camera"
    got = vsing.evaluate(POINTS, poses, out=ev)
    assert got is ev
    for k, a in arrays.items():
        assert getattr(ev, k) is a, f"{k}: a new array, expected the earlier one overwritten"
    fresh = vsing.evaluate(POINTS, poses)
    for k in vsing.Evaluation.ARRAYS:
        np.testing.assert_array_equal(getattr(ev, k), getattr(fresh, k), err_msg=k)
    assert ev.reason[9] == "behind_camera" and ev.reason[110] == ""  # the reasons follow the new values
    sc = vsing.Scenario.from_points(POINTS)
    assert sc.evaluate(poses[::-1].copy(), out=ev) is ev
    np.testing.assert_array_equal(ev.sigma[::-1], fresh.sigma)
    # Bad out: another size, a foreign object, an array of another dtype or read-only.
    with pytest.raises(ValueError, match=r"out.x: has another shape than this call's result, expected \(119, 6\)"):
        vsing.evaluate(POINTS, poses[1:], out=ev)
    with pytest.raises(ValueError, match=r"out: expected a vsing.Evaluation, got dict"):
        vsing.evaluate(POINTS, poses, out={})
    # A bad pose raises after some blocks were written: the reasons follow what the arrays now hold.
    many = random_poses(5000)
    ev = vsing.evaluate(POINTS, many)
    many[:, 3] = 1.0
    many[:, 4:] = 0.0  # looking up (+z): every point behind the camera
    many[4500, 3] = 2.0  # the last block: a non-unit quaternion
    assert ev.reason[0] == ""
    with pytest.raises(ValueError, match=r"poses\[4500\]: quaternion norm is 2"):
        vsing.evaluate(POINTS, many, out=ev, threads=1)
    assert ev.reason[0] == "behind_camera" and not ev.valid[0]
    bad = vsing.evaluate(POINTS, poses)
    bad.sigma = bad.sigma.astype(np.float32)
    with pytest.raises(ValueError, match=r"out.sigma: expected a numpy array of dtype float64"):
        vsing.evaluate(POINTS, poses, out=bad)
    bad = vsing.evaluate(POINTS, poses)
    bad.cond.flags.writeable = False
    with pytest.raises(ValueError, match=r"out.cond: expected a writeable C-contiguous array"):
        vsing.evaluate(POINTS, poses, out=bad)
    bad = vsing.evaluate(POINTS, poses)
    bad.Z = np.asfortranarray(bad.Z)
    with pytest.raises(ValueError, match=r"out.Z: expected a writeable C-contiguous array"):
        vsing.evaluate(POINTS, poses, out=bad)
