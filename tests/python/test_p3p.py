# vsing.p3p against the independent Grunert solver of tests/reference/servo_reference.py (numpy only,
# Haralick et al. IJCV 1994): the same positive solutions on random views; the true pose among them; the
# danger cylinder's double root (Zhang & Hu 2006); bad arguments.
import sys
from pathlib import Path

import numpy as np
import pytest

import vsing

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "reference"))
import servo_reference as ref  # noqa: E402


def quat_to_R(q):
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def random_case(rng):
    pts = rng.normal(size=(3, 3)) * 0.1
    c = pts.mean(axis=0) + rng.normal(size=3) * 0.2 + np.array([0, 0, 0.6])
    z = pts.mean(axis=0) - c
    z /= np.linalg.norm(z)
    x = np.cross(z, rng.normal(size=3))
    x /= np.linalg.norm(x)
    R = np.column_stack([x, np.cross(z, x), z])
    return pts, R, c


def test_positive_solutions_match_an_independent_grunert_solver():
    rng = np.random.default_rng(31)
    compared = 0
    for _ in range(200):
        pts, R, c = random_case(rng)
        xy, Z = ref.observe(R, c, pts)
        if np.min(Z) < 0.05:
            continue
        r = vsing.p3p(pts, image=xy.reshape(3, 2))
        assert r["certified"] and not r["degenerate"]
        v = np.sort(r["v"])
        if len(v) > 1 and np.min(np.diff(v)) < 1e-4:
            continue  # near-double roots: np.roots in the reference cannot separate them
        compared += 1
        mine = r["poses"][r["positive"]]
        theirs = ref.p3p(pts, xy)
        assert len(mine) == len(theirs) == r["positive_count"]
        for Rs, cs in theirs:
            assert np.min(np.linalg.norm(mine[:, :3] - cs, axis=1)) < 1e-8
        assert np.min(np.linalg.norm(mine[:, :3] - c, axis=1)) < 1e-8  # the true pose
        for row in mine:
            Rq = quat_to_R(row[3:])
            assert np.max(np.abs(ref.observe(Rq, row[:3], pts)[0] - xy)) < 1e-9
        fast = vsing.p3p(pts, image=xy.reshape(3, 2), certified=False)
        assert fast["real"] == r["real"] and fast["positive_count"] == r["positive_count"]
    assert compared > 150


def test_pose_argument_gives_the_images_solutions():
    pts = np.array([[0.1, 0, 0], [-0.05, 0.08, 0], [-0.07, -0.06, 0]])
    pose = np.array([0.02, -0.03, 0.5, 0, 1, 0, 0])  # looking down −z
    r = vsing.p3p(pts, pose=pose)
    xy, _ = ref.observe(quat_to_R(pose[3:]), pose[:3], pts)
    s = vsing.p3p(pts, image=xy.reshape(3, 2))
    assert r["real"] == s["real"] >= 2
    assert np.allclose(r["poses"], s["poses"], atol=1e-12)
    assert np.min(np.linalg.norm(r["poses"][:, :3] - pose[:3], axis=1)) < 1e-10


def test_a_camera_on_the_danger_cylinder_is_one_double_root():
    # Camera at the origin, identity orientation; points on the circle (x − 5)² + y² = 25 at Z = 4, which
    # passes through the camera's foot: exactly on the circumcylinder; all numbers exact in binary.
    pts = np.array([[8, 4, 4], [2, 4, 4], [9, -3, 4]], dtype=float)
    r = vsing.p3p(pts, image=pts[:, :2] / pts[:, 2:])
    at = np.linalg.norm(r["poses"][:, :3], axis=1) < 1e-9
    assert at.sum() == 1
    assert r["multiplicity"][at][0] == 2 and r["positive"][at][0]


def test_bad_arguments():
    pts = np.array([[0.1, 0, 0], [-0.05, 0.08, 0], [-0.07, -0.06, 0]])
    img = np.array([[0.1, 0], [0, 0.1], [-0.1, 0]])
    with pytest.raises(ValueError, match="exactly one of image"):
        vsing.p3p(pts)
    with pytest.raises(ValueError, match="exactly one of image"):
        vsing.p3p(pts, image=img, pose=np.array([0, 0, 1, 1, 0, 0, 0.0]))
    with pytest.raises(ValueError, match=r"image: expected shape \(3, 2\)"):
        vsing.p3p(pts, image=np.zeros((2, 2)))
    bad = img.copy()
    bad[1, 0] = np.inf
    with pytest.raises(ValueError, match="image point 2 is not finite"):
        vsing.p3p(pts, image=bad)
    bad = img.copy()
    bad[2] = bad[0]
    with pytest.raises(ValueError, match="image points 1 and 3 coincide"):
        vsing.p3p(pts, image=bad)
    with pytest.raises(ValueError, match="collinear"):
        vsing.p3p(np.array([[0, 0, 0], [1, 1, 1], [2, 2, 2.0]]), image=img)
    with pytest.raises(ValueError, match="exactly three points"):
        vsing.p3p(np.vstack([pts, [[0, 0, 1.0]]]), image=img)
    with pytest.raises(TypeError, match="certified"):
        vsing.p3p(pts, image=img, certified="yes")
