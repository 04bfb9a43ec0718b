# Bad arguments to every public function and method of the vsing package: each raises ValueError,
# TypeError or vsing.InputError (docs/python.md) with a message that names the argument, and none crashes
# or hangs the interpreter. The cases run in a worker process (this file, imported by a child interpreter)
# so that a segfault, an abort or a hang fails one case, and the next case gets a fresh worker.
import json
import os
import select
import shutil
import signal
import subprocess
import sys
import tempfile
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest

HERE = Path(__file__).resolve().parent
POINTS = np.array([[0.10, 0.00, 0.0], [-0.05, 0.08, 0.0], [-0.07, -0.06, 0.0]])  # conftest.POINTS
CENTROID = POINTS.mean(axis=0)
TIMEOUT = 20.0  # seconds per case: every case here takes well under one; more is a hang

BEHIND = np.array([0, 0, 0.5, 1, 0, 0, 0.0])  # w_R_c = I: the camera above the points looks up, away from them
CASES = {}  # id -> (thunk, expected): expected is (exception class name, substring) or ("ok", check)


def bad(cid, thunk, exc, match):
    """A case that must raise `exc` (a class of ERRORS) with `match` in its message."""
    assert cid not in CASES, cid
    CASES[cid] = (thunk, (exc, match))


def either(cid, thunk):
    """A case at the edge of the supported range: a result or a documented exception, never a crash or a hang."""
    assert cid not in CASES, cid
    CASES[cid] = (thunk, ("any", None))


def ok(cid, thunk, check=lambda r: True):
    """A case that is accepted (a conversion the docs promise): `check(result)` must hold."""
    assert cid not in CASES, cid
    CASES[cid] = (thunk, ("ok", check))


# ---------------------------------------------------------------------------------------------------------
# Inputs, made in the worker only (the parent process never imports vsing).

def vs():
    import vsing
    return vsing


@lru_cache(maxsize=None)
def pose0():
    """A valid pose above the points, looking at the centroid (7,)."""
    return vs().look_at(np.array([[0.02, 0.01, 0.5]]), CENTROID)[0]


@lru_cache(maxsize=None)
def poses5():
    c = np.column_stack([np.linspace(-0.2, 0.2, 5), np.full(5, 0.03), np.full(5, 0.5)])
    return vs().look_at(c, CENTROID)


def matrix(p):
    """(7,) pose → (4, 4) w_T_c."""
    w, x, y, z = p[3:]
    R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                  [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                  [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p[:3]
    return T


SERVO_DICT = {
    "name": "bad_args",
    "points": POINTS.tolist(),
    "servo": {"dt": 0.05, "duration": 0.5, "start": {"centre": [0.3, 0.04, 0.5], "look_at": "centroid"},
              "desired": {"centre": [-0.28, -0.04, 0.5], "look_at": "centroid"},
              "experiments": [{"name": "eq7", "controller": {"visual": {"weight": 1.0, "gain": 1.0}}}]},
    "sweep": {"maps": [{"name": "m", "type": "horizontal", "height": 0.5, "extent": [-0.2, 0.2, -0.2, 0.2],
                        "resolution": [5, 5]}]},
    "validate": {"seed": 1, "count": 1, "dt": 0.05, "duration": 0.5, "bootstrap": 10,
                 "region": {"kind": "shell", "distance": [0.03, 0.2], "height": [0.4, 0.5], "azimuth_deg": [0, 360]},
                 "desired": {"centre": [-0.28, -0.04, 0.5], "look_at": "centroid"}, "pose_check": {"enabled": False},
                 "controllers": [{"name": "eq7", "controller": {"visual": {"weight": 1.0, "gain": 1.0}}}]},
    "temporal": {"window": 3, "trajectories": [{"name": "line", "kind": "line", "n": 8, "duration": 1.0}]},
}


@lru_cache(maxsize=None)
def scen():
    """A scenario with small sweep, servo, validate and temporal sections."""
    return vs().Scenario.from_dict(SERVO_DICT)


@lru_cache(maxsize=None)
def bare():
    """A scenario of points alone (no sections)."""
    return vs().Scenario.from_points(POINTS)


@lru_cache(maxsize=None)
def small_map():
    return vs().sweep(POINTS, resolution=7, fields=["sigma_min"])


@lru_cache(maxsize=None)
def tmp():
    """A directory with a FIFO, a subdirectory, an empty file, binary junk and YAML that is not a mapping."""
    # Under the parent's directory (removed by the parent even when a worker crashed), one per worker.
    d = Path(tempfile.mkdtemp(prefix="files_", dir=os.environ.get("VSING_BADARGS_TMP")))
    os.mkfifo(d / "fifo.yaml")
    (d / "dir.yaml").mkdir()
    (d / "empty.yaml").write_text("")
    (d / "junk.yaml").write_bytes(bytes(range(256)) * 4)
    (d / "list.yaml").write_text("- 1\n- 2\n")
    (d / "deep.yaml").write_text("a: " + "[" * 5000 + "]" * 5000 + "\n")
    return d


def readonly(a):
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


def fortran(a):
    return np.asfortranarray(np.array(a, dtype=float))


def strided(a):
    """The same values, every other column of a wider array (not contiguous)."""
    a = np.asarray(a, dtype=float)
    w = np.zeros(a.shape[:-1] + (2 * a.shape[-1],))
    w[..., ::2] = a
    return w[..., ::2]


def nested(depth):
    d = {}
    cur = d
    for _ in range(depth):
        cur["a"] = {}
        cur = cur["a"]
    return d


def cyclic():
    d = {"name": "x"}
    d["self"] = d
    return d


def same(ref, rtol=0.0):
    """A check: the result's arrays equal those of the reference call (a converted input gives the same numbers;
    rtol > 0 for float32 input, rounded to float32 before the conversion)."""
    def check(r):
        a, b = (np.asarray(x.sigma if hasattr(x, "sigma") else x) for x in (r, ref()))
        if not rtol:
            return np.array_equal(a, b, equal_nan=True)
        return np.allclose(a, b, rtol=rtol, atol=rtol * np.nanmax(np.abs(b)), equal_nan=True)
    return check


# ---------------------------------------------------------------------------------------------------------
# The tables. `arg_points(prefix, call)` adds the bad and the accepted forms of an (n, 3) points argument to
# a function called as call(points); the same for poses and scalars.

def arg_points(prefix, call, ref, name="points"):
    bad(f"{prefix}-None", lambda: call(None), "ValueError", f"{name}: expected an array of real numbers")
    bad(f"{prefix}-str", lambda: call("abc"), "ValueError", f"{name}: expected an array of real numbers")
    bad(f"{prefix}-dict", lambda: call({}), "ValueError", f"{name}: expected an array of real numbers")
    bad(f"{prefix}-object", lambda: call(object()), "ValueError", f"{name}: expected an array of real numbers")
    bad(f"{prefix}-ragged", lambda: call([[0, 0, 0], [1, 0]]), "ValueError", f"{name}: expected an array of numbers")
    bad(f"{prefix}-empty", lambda: call(np.empty((0, 3))), "ValueError", f"{name}: expected an array of shape (n, 3)")
    bad(f"{prefix}-0d", lambda: call(np.float64(1.0)), "ValueError", f"{name}: expected an array of shape (n, 3)")
    bad(f"{prefix}-(3,)", lambda: call(np.zeros(3)), "ValueError", f"{name}: expected an array of shape (n, 3)")
    bad(f"{prefix}-(N,2)", lambda: call(POINTS[:, :2]), "ValueError", f"{name}: expected an array of shape (n, 3)")
    bad(f"{prefix}-(N,8)", lambda: call(np.zeros((3, 8))), "ValueError", f"{name}: expected an array of shape (n, 3)")
    bad(f"{prefix}-3d", lambda: call(POINTS[None]), "ValueError", f"{name}: expected an array of shape (n, 3)")
    bad(f"{prefix}-two", lambda: call(POINTS[:2]), "ValueError", "n >= 3, got (2, 3)")
    bad(f"{prefix}-complex", lambda: call(POINTS.astype(complex)), "ValueError", f"{name}: expected an array of real numbers")
    bad(f"{prefix}-bool", lambda: call(np.ones((3, 3), bool)), "ValueError", "got dtype bool")
    bad(f"{prefix}-objdtype", lambda: call(POINTS.astype(object)), "ValueError", "got dtype object")
    bad(f"{prefix}-nan", lambda: call(np.where(np.arange(9).reshape(3, 3) == 4, np.nan, POINTS)), "ValueError",
        f"{name}[1]: expected finite numbers, found nan")
    bad(f"{prefix}-inf", lambda: call(np.where(np.arange(9).reshape(3, 3) == 8, -np.inf, POINTS)), "ValueError",
        f"{name}[2]: expected finite numbers, found -inf")
    bad(f"{prefix}-1e308", lambda: call(POINTS * 1e308), "ValueError", f"{name}:")
    bad(f"{prefix}-duplicate", lambda: call(POINTS[[0, 1, 1]]), "ValueError", f"{name}:")
    bad(f"{prefix}-collinear", lambda: call([[0, 0, 0], [0.1, 0, 0], [0.2, 0, 0]]), "ValueError", "collinear")
    bad(f"{prefix}-same", lambda: call(np.zeros((3, 3))), "ValueError", f"{name}:")
    # Accepted and converted to float64 (C order): ints, float32 (then rounded), lists, Fortran order, strided, read-only.
    INT = np.array([[1, 0, 0], [0, 1, 0], [-1, -1, 0]])
    ok(f"{prefix}-int", lambda: call(INT), same(lambda: call(INT.astype(float))))
    ok(f"{prefix}-float32", lambda: call(POINTS.astype(np.float32)), same(ref, rtol=1e-4))
    ok(f"{prefix}-list", lambda: call(POINTS.tolist()), same(ref))
    ok(f"{prefix}-fortran", lambda: call(fortran(POINTS)), same(ref))
    ok(f"{prefix}-strided", lambda: call(strided(POINTS)), same(ref))
    ok(f"{prefix}-readonly", lambda: call(readonly(POINTS)), same(ref))


def arg_poses(prefix, call, name, many=True, none=True):
    if none:
        bad(f"{prefix}-None", lambda: call(None), "ValueError", f"{name}: expected an array of real numbers")
    bad(f"{prefix}-str", lambda: call("pose"), "ValueError", f"{name}: expected an array of real numbers")
    bad(f"{prefix}-dict", lambda: call({"centre": [0, 0, 1]}), "ValueError", f"{name}: expected an array of real numbers")
    bad(f"{prefix}-empty", lambda: call([]), "ValueError", f"{name}: expected poses of shape")
    bad(f"{prefix}-0d", lambda: call(1.0), "ValueError", f"{name}: expected poses of shape")
    bad(f"{prefix}-(3,)", lambda: call(np.zeros(3)), "ValueError", f"{name}: expected poses of shape")
    bad(f"{prefix}-(N,2)", lambda: call(np.zeros((5, 2))), "ValueError", f"{name}: expected poses of shape (N, 7) [cx, cy, cz, qw, qx, qy, qz] or (N, 4, 4) w_T_c, got (5, 2)")
    bad(f"{prefix}-(N,8)", lambda: call(np.zeros((5, 8))), "ValueError", "got (5, 8)")
    bad(f"{prefix}-(N,4,3)", lambda: call(np.zeros((2, 4, 3))), "ValueError", "got (2, 4, 3)")
    bad(f"{prefix}-4d", lambda: call(np.zeros((1, 2, 4, 4))), "ValueError", "got (1, 2, 4, 4)")
    bad(f"{prefix}-complex", lambda: call(pose0().astype(complex)), "ValueError", "got dtype complex128")
    bad(f"{prefix}-bool", lambda: call(np.ones(7, bool)), "ValueError", "got dtype bool")
    bad(f"{prefix}-objdtype", lambda: call(pose0().astype(object)), "ValueError", "got dtype object")
    bad(f"{prefix}-nan", lambda: call(np.r_[np.nan, pose0()[1:]]), "ValueError", f"{name}: expected finite numbers, found nan")
    bad(f"{prefix}-inf", lambda: call(np.r_[pose0()[:4], np.inf, pose0()[5:]]), "ValueError", f"{name}: expected finite numbers, found inf")
    bad(f"{prefix}-q1e308", lambda: call(np.r_[pose0()[:3], 1e308, 0, 0, 0]), "ValueError", f"{name}: quaternion")
    bad(f"{prefix}-qzero", lambda: call(np.r_[pose0()[:3], 0, 0, 0, 0]), "ValueError", f"{name}: quaternion norm is 0")
    bad(f"{prefix}-qnorm", lambda: call(np.r_[pose0()[:3], 1.01, 0, 0, 0]), "ValueError", f"{name}: quaternion norm is 1.01")
    bad(f"{prefix}-lastrow", lambda: call(matrix(pose0()) + np.diag([0, 0, 0, 1])), "ValueError", "last row [0, 0, 0, 1]")
    bad(f"{prefix}-notrotation", lambda: call(matrix(pose0()) * np.r_[2, 2, 2, 1][:, None] * np.r_[1, 1, 1, 1]),
        "ValueError", f"{name}: the rotation block is not a rotation")
    bad(f"{prefix}-reflection", lambda: call(matrix(pose0()) @ np.diag([1, 1, -1, 1])), "ValueError", "det +1")
    bad(f"{prefix}-matrixnan", lambda: call(np.full((4, 4), np.nan)), "ValueError", f"{name}: expected finite numbers")
    ok(f"{prefix}-list", lambda: call(pose0().tolist()), same(lambda: call(pose0())))
    ok(f"{prefix}-matrix", lambda: call(matrix(pose0())))
    ok(f"{prefix}-float32", lambda: call(pose0().astype(np.float32)))  # |q| - 1 of float32 rounding is within 1e-6
    ok(f"{prefix}-readonly", lambda: call(readonly(pose0())), same(lambda: call(pose0())))
    ok(f"{prefix}-strided", lambda: call(strided(pose0())), same(lambda: call(pose0())))
    if many:
        bad(f"{prefix}-row3nan", lambda: call(np.where(np.arange(35).reshape(5, 7) == 22, np.nan, poses5())), "ValueError",
            f"{name}[3]: expected finite numbers, found nan")
        bad(f"{prefix}-row4q", lambda: call(np.where(np.arange(35).reshape(5, 7) == 31, 1.5, poses5())), "ValueError",
            f"{name}[4]: quaternion norm")
        bad(f"{prefix}-matrix1", lambda: call(np.stack([matrix(poses5()[0]), np.eye(4) * 2])), "ValueError", f"{name}[1]:")
        ok(f"{prefix}-fortran", lambda: call(fortran(poses5())), same(lambda: call(poses5())))
        ok(f"{prefix}-int", lambda: call(np.array([[0, 0, 1, 0, 1, 0, 0]])))  # 180° about x: looks down at the points


def arg_real(prefix, call, name, positive=True, finite=True):
    """A real scalar: str/None/list are TypeError, non-finite and (if positive) <= 0 are ValueError."""
    bad(f"{prefix}-str", lambda: call("1"), "TypeError", f"{name}: expected a number")
    bad(f"{prefix}-None", lambda: call(None), "TypeError", f"{name}: expected a number")
    bad(f"{prefix}-list", lambda: call([1.0]), "TypeError", f"{name}: expected a number")
    bad(f"{prefix}-bigint", lambda: call(10 ** 400), "ValueError", f"{name}: expected a number within the range of a double")
    if finite:
        bad(f"{prefix}-nan", lambda: call(float("nan")), "ValueError", f"{name}:")
        bad(f"{prefix}-inf", lambda: call(float("inf")), "ValueError", f"{name}:")
    if positive:
        bad(f"{prefix}-neg", lambda: call(-1.0), "ValueError", f"{name}:")
        bad(f"{prefix}-zero", lambda: call(0), "ValueError", f"{name}:")
    ok(f"{prefix}-npfloat", lambda: call(np.float32(1.0)))


def arg_threads(prefix, call):
    bad(f"{prefix}-neg", lambda: call(-1), "ValueError", "threads: expected 0 (all cores) or a positive number, got -1")
    bad(f"{prefix}--2**63", lambda: call(-2 ** 63), "ValueError", "threads: expected 0 (all cores) or a positive number")
    bad(f"{prefix}-bigneg", lambda: call(-2 ** 100), "ValueError", "threads: expected 0 (all cores) or a positive number")
    bad(f"{prefix}-str", lambda: call("2"), "TypeError", "threads: expected an integer")
    bad(f"{prefix}-float", lambda: call(1.5), "TypeError", "threads: expected an integer")
    bad(f"{prefix}-None", lambda: call(None), "TypeError", "threads: expected an integer")
    # More threads than the machine has: clamped (the result does not depend on the count), not a crash.
    ok(f"{prefix}-65537", lambda: call(65537))
    ok(f"{prefix}-2**31-1", lambda: call(2 ** 31 - 1))
    ok(f"{prefix}-2**63", lambda: call(2 ** 63))
    ok(f"{prefix}-npint", lambda: call(np.int64(1)))


def arg_int(prefix, call, name, lo_bad, match_lo):
    bad(f"{prefix}-str", lambda: call("1"), "TypeError", f"{name}: expected an integer")
    bad(f"{prefix}-float", lambda: call(2.5), "TypeError", f"{name}: expected an integer")
    bad(f"{prefix}-None", lambda: call(None), "TypeError", f"{name}: expected an integer")
    bad(f"{prefix}-2**64", lambda: call(2 ** 64), "ValueError", f"{name}:")
    bad(f"{prefix}-low", lambda: call(lo_bad), "ValueError", match_lo)


def arg_str(prefix, call, name):
    bad(f"{prefix}-None", lambda: call(None), "TypeError", f"{name}: expected a string")
    bad(f"{prefix}-int", lambda: call(3), "TypeError", f"{name}: expected a string")


def build():
    v = vs  # the functions are looked up when a case runs (in the worker)

    # evaluate(points, poses, sigma, rank_rtol, threads, out)
    ev_ref = lambda: v().evaluate(POINTS, poses5())
    arg_points("evaluate-points", lambda p: v().evaluate(p, poses5()), ev_ref)
    arg_poses("evaluate-poses", lambda p: v().evaluate(POINTS, p), "poses")
    ok("evaluate-poses-(0,7)", lambda: v().evaluate(POINTS, np.empty((0, 7))), lambda r: len(r) == 0)
    ok("evaluate-poses-(0,4,4)", lambda: v().evaluate(POINTS, np.empty((0, 4, 4))), lambda r: len(r) == 0)
    ok("evaluate-poses-at-point", lambda: v().evaluate(POINTS, np.r_[POINTS[0], 1, 0, 0, 0]),
       lambda r: (not r.valid[0]) and r.reason[0] == "behind_camera")
    # Far, or on the points' plane: valid only with finite numbers (else valid = False, reason non_finite or behind).
    finite_or_invalid = lambda r: bool(np.all(np.isfinite(r.sigma[r.valid])) and np.all(np.isnan(r.sigma[~r.valid])))
    ok("evaluate-poses-1e308", lambda: v().evaluate(POINTS, np.r_[1e308, 0, 0.5, pose0()[3:]]), finite_or_invalid)
    ok("evaluate-poses-1e300-all", lambda: v().evaluate(POINTS, np.r_[1e300, -1e300, 1e300, pose0()[3:]]), finite_or_invalid)
    ok("evaluate-poses-on-plane", lambda: v().evaluate(POINTS, v().look_at([[0.3, 0, 0]], [0, 0, 0])), finite_or_invalid)
    ok("evaluate-poses-near-point", lambda: v().evaluate(POINTS, v().look_at([POINTS[0] + [0, 0, 1e-9]], CENTROID)),
       finite_or_invalid)
    arg_real("evaluate-sigma", lambda s: v().evaluate(POINTS, poses5(), sigma=s), "sigma")
    # S = 1/σ² underflows (and for tiny σ overflows): refused with the range (issue 22, W3).
    bad("evaluate-sigma-1e308", lambda: v().evaluate(POINTS, poses5(), sigma=1e308), "ValueError",
        "sigma: expected a number in [1e-20, 1e20]")
    arg_real("evaluate-rank_rtol", lambda s: v().evaluate(POINTS, poses5(), rank_rtol=s), "rank_rtol")
    arg_threads("evaluate-threads", lambda t: v().evaluate(POINTS, poses5(), threads=t))
    bad("evaluate-out-str", lambda: v().evaluate(POINTS, poses5(), out="x"), "ValueError", "out: expected a vsing.Evaluation")
    bad("evaluate-out-dict", lambda: v().evaluate(POINTS, poses5(), out={}), "ValueError", "out: expected a vsing.Evaluation")
    bad("evaluate-out-othern", lambda: v().evaluate(POINTS, poses5(), out=v().evaluate(POINTS, poses5()[:2])),
        "ValueError", "out.x: has another shape than this call's result, expected (5, 6)")
    bad("evaluate-out-otherpoints", lambda: v().evaluate(np.r_[POINTS, [[0, 0, 0.01]]], poses5(), out=ev_ref()),
        "ValueError", "out.x: has another shape")

    def out_with(k, f):
        e = ev_ref()
        setattr(e, k, f(getattr(e, k)))
        return e
    bad("evaluate-out-readonly", lambda: v().evaluate(POINTS, poses5(), out=out_with("sigma", readonly)), "ValueError",
        "out.sigma: expected a writeable C-contiguous array")
    bad("evaluate-out-fortran", lambda: v().evaluate(POINTS, poses5(), out=out_with("x", np.asfortranarray)), "ValueError",
        "out.x: expected a writeable C-contiguous array")
    bad("evaluate-out-float32", lambda: v().evaluate(POINTS, poses5(), out=out_with("cond", lambda a: a.astype(np.float32))),
        "ValueError", "out.cond: expected a numpy array of dtype float64")
    bad("evaluate-out-valid-int", lambda: v().evaluate(POINTS, poses5(), out=out_with("valid", lambda a: a.astype(np.uint8))),
        "ValueError", "out.valid: expected a numpy array of dtype bool")
    bad("evaluate-out-list", lambda: v().evaluate(POINTS, poses5(), out=out_with("rank", lambda a: a.tolist())),
        "ValueError", "out.rank: expected a numpy array of dtype float64")
    ok("evaluate-out-same", lambda: (lambda e: v().evaluate(POINTS, poses5(), out=e) is e)(ev_ref()))

    # interaction_matrix(points, pose), fisher(points, pose, sigma)
    for fn in ("interaction_matrix", "fisher"):
        ref = (lambda fn: lambda: getattr(v(), fn)(POINTS, poses5()))(fn)
        arg_points(f"{fn}-points", (lambda fn: lambda p: getattr(v(), fn)(p, poses5()))(fn), ref)
        arg_poses(f"{fn}-pose", (lambda fn: lambda p: getattr(v(), fn)(POINTS, p))(fn), "pose")
        bad(f"{fn}-pose-behind", (lambda fn: lambda: getattr(v(), fn)(POINTS, BEHIND))(fn),
            "ValueError", "pose: ")
        bad(f"{fn}-pose-row-behind", (lambda fn: lambda: getattr(v(), fn)(POINTS, np.r_[poses5(), [BEHIND]]))(fn),
            "ValueError", "pose[5]: ")
        bad(f"{fn}-pose-at-point", (lambda fn: lambda: getattr(v(), fn)(POINTS, np.r_[POINTS[1], pose0()[3:]]))(fn),
            "ValueError", "pose: ")
    arg_real("fisher-sigma", lambda s: v().fisher(POINTS, pose0(), sigma=s), "sigma")

    # metric_gradient(points, pose, metric, sigma, softmin_tau)
    mg = lambda **k: v().metric_gradient(POINTS, k.pop("pose", pose0()), **k)
    arg_points("metric_gradient-points", lambda p: v().metric_gradient(p, poses5()).image,
               lambda: v().metric_gradient(POINTS, poses5()).image)
    arg_poses("metric_gradient-pose", lambda p: mg(pose=p).image, "pose")
    bad("metric_gradient-metric-unknown", lambda: mg(metric="lambda_mni"), "ValueError", "metric: ")
    bad("metric_gradient-metric-empty", lambda: mg(metric=""), "ValueError", "metric: ")
    arg_str("metric_gradient-metric", lambda m: mg(metric=m), "metric")
    arg_real("metric_gradient-sigma", lambda s: mg(sigma=s), "sigma")
    arg_real("metric_gradient-softmin_tau", lambda s: mg(metric="softmin", softmin_tau=s), "softmin_tau")
    bad("metric_gradient-pose-behind", lambda: mg(pose=BEHIND), "ValueError", "pose: ")

    # singularity_cylinder(points), Cylinder(centre, axis, radius).distance(centres)
    arg_points("singularity_cylinder-points", lambda p: v().singularity_cylinder(p).centre,
               lambda: v().singularity_cylinder(POINTS).centre)
    bad("singularity_cylinder-four", lambda: v().singularity_cylinder(np.r_[POINTS, [[0, 0, 0.1]]]), "ValueError",
        "points: the singularity cylinder needs exactly three points, got 4")
    cyl = lambda **k: v().Cylinder(k.get("centre", [0, 0, 0]), k.get("axis", [0, 0, 1]), k.get("radius", 0.1))
    bad("Cylinder-centre-str", lambda: cyl(centre="abc"), "ValueError", "centre: expected")
    bad("Cylinder-centre-None", lambda: cyl(centre=None), "ValueError", "centre: expected")
    bad("Cylinder-centre-(2,)", lambda: cyl(centre=[0, 0]), "ValueError", "centre: expected")
    bad("Cylinder-centre-nan", lambda: cyl(centre=[0, np.nan, 0]), "ValueError", "centre: expected")
    bad("Cylinder-axis-zero", lambda: cyl(axis=[0, 0, 0]), "ValueError", "axis: expected")
    bad("Cylinder-axis-(3,3)", lambda: cyl(axis=np.eye(3)), "ValueError", "axis: expected")
    bad("Cylinder-radius-str", lambda: cyl(radius="r"), "TypeError", "radius: expected a number")
    bad("Cylinder-radius-neg", lambda: cyl(radius=-1), "ValueError", "radius: expected")
    bad("Cylinder-radius-nan", lambda: cyl(radius=float("nan")), "ValueError", "radius: expected")
    bad("Cylinder.distance-None", lambda: cyl().distance(None), "ValueError", "centres: expected")
    bad("Cylinder.distance-(M,2)", lambda: cyl().distance(np.zeros((4, 2))), "ValueError", "centres: expected camera centres of shape (M, 3)")
    bad("Cylinder.distance-nan", lambda: cyl().distance([[0, 0, 0], [np.nan, 0, 0]]), "ValueError", "centres[1]: expected finite")
    bad("Cylinder.distance-complex", lambda: cyl().distance(np.zeros(3, complex)), "ValueError", "centres: expected an array of real numbers")
    ok("Cylinder.distance-empty", lambda: cyl().distance(np.empty((0, 3))), lambda r: r.shape == (0,))
    ok("Cylinder.distance-int", lambda: cyl().distance([1, 0, 0]), lambda r: abs(r - 0.9) < 1e-15)

    # look_at(centres, target, roll)
    la = lambda **k: v().look_at(k.get("centres", [[0, 0, 0.5]]), k.get("target", CENTROID), k.get("roll", 0.0))
    bad("look_at-centres-None", lambda: la(centres=None), "ValueError", "centres: expected")
    bad("look_at-centres-(3,)", lambda: la(centres=[0, 0, 0.5]), "ValueError", "centres: expected camera centres of shape (M, 3)")
    bad("look_at-centres-(M,2)", lambda: la(centres=np.zeros((2, 2))), "ValueError", "centres: expected camera centres of shape (M, 3)")
    bad("look_at-centres-3d", lambda: la(centres=np.zeros((1, 2, 3))), "ValueError", "centres: expected camera centres")
    bad("look_at-centres-nan", lambda: la(centres=[[0, 0, 0.5], [0, np.inf, 0]]), "ValueError", "centres[1]: expected finite numbers")
    bad("look_at-centres-str", lambda: la(centres="c"), "ValueError", "centres: expected an array of real numbers")
    bad("look_at-centres-at-target", lambda: la(centres=[CENTROID]), "ValueError", "centres[0]: ")
    bad("look_at-target-(2,)", lambda: la(target=[0, 0]), "ValueError", "target: expected a point of shape (3,)")
    bad("look_at-target-str", lambda: la(target="centroid"), "ValueError", "target: expected")
    bad("look_at-target-None", lambda: la(target=None), "ValueError", "target: expected")
    bad("look_at-target-nan", lambda: la(target=[0, np.nan, 0]), "ValueError", "target: expected finite numbers")
    arg_real("look_at-roll", lambda r: la(roll=r), "roll", positive=False)
    ok("look_at-centres-empty", lambda: la(centres=np.empty((0, 3))), lambda r: r.shape == (0, 7))
    ok("look_at-straight-down", lambda: la(centres=[[CENTROID[0], CENTROID[1], 0.5]]),
       lambda r: np.isfinite(r).all() and abs(np.linalg.norm(r[0, 3:]) - 1) < 1e-12)
    ok("look_at-int", lambda: la(centres=[[1, 0, 1]], target=[0, 0, 0]), lambda r: np.isfinite(r).all())

    # sweep(points, slice, extent, resolution, fields, look_at, sigma, roll_deg, name, threads, ...)
    sw = lambda **k: v().sweep(k.pop("points", POINTS), **dict(dict(resolution=5), **k))
    arg_points("sweep-points", lambda p: sw(points=p).fields["sigma_6"], lambda: sw().fields["sigma_6"])
    # The values are checked by the library's quick map (vsing/map/quick_map.h): vsing.InputError, its field the
    # keyword, the message `vsing sweep` prints for the flag; the Python types here (TypeError, ValueError).
    for s in ("w=1", "z=abc", "z", "", "horizontal"):
        bad(f"sweep-slice-{s!r}", lambda s=s: sw(slice=s), "InputError", "'slice': expected x=VALUE, y=VALUE, z=VALUE, vertical")
    bad("sweep-slice-None", lambda: sw(slice=None), "TypeError", "slice: expected a string")
    bad("sweep-slice-int", lambda: sw(slice=5), "TypeError", "slice: expected a string")
    bad("sweep-extent-short", lambda: sw(extent=(0, 1)), "InputError", "'extent': expected 4 numbers")
    bad("sweep-extent-str", lambda: sw(extent="abcd"), "ValueError", "extent: expected")
    bad("sweep-extent-None", lambda: sw(extent=None), "ValueError", "extent: expected")
    bad("sweep-extent-nan", lambda: sw(extent=(0, np.nan, 0, 1)), "InputError", "extent")
    bad("sweep-extent-reversed", lambda: sw(extent=(1, 0, 0, 1)), "InputError", "extent")
    bad("sweep-extent-box-short", lambda: sw(slice="box", extent=(0, 1, 0, 1)), "InputError", "'extent': expected 6 numbers")
    bad("sweep-resolution-0", lambda: sw(resolution=0), "InputError", "resolution")
    bad("sweep-resolution--1", lambda: sw(resolution=-1), "InputError", "resolution")
    bad("sweep-resolution-2**63", lambda: sw(resolution=2 ** 63), "InputError", "resolution")
    bad("sweep-resolution-product", lambda: sw(resolution=(2 ** 31 - 1, 2 ** 31 - 1)), "InputError", "expected integer resolutions in [1, 1e9], found 2147483647")
    bad("sweep-resolution-huge-box", lambda: sw(slice="box", extent=(0, 1, 0, 1, 0.3, 1), resolution=(10 ** 6,) * 3), "InputError",
        "= 1000000000000000000 samples, expected at most 1e12")
    # Within the parser's 1e12 samples, beyond any memory: 2.116e9 samples × (34 fields + 3 coordinates) doubles
    # = 6.263e11 bytes (the columns and the centres, map/sweep.h sample_map).
    bad("sweep-resolution-memory", lambda: sw(resolution=(46000, 46000)), "ValueError",
        "resolution: needs about 626.3 GB of memory (2116000000 samples of 34 fields) but")
    bad("sweep-resolution-2**31", lambda: sw(resolution=(2 ** 16, 2 ** 16)), "ValueError",
        "resolution: 4294967296 samples do not fit in memory here")
    bad("sweep-resolution-str", lambda: sw(resolution="abc"), "ValueError", "resolution: expected")
    bad("sweep-resolution-None", lambda: sw(resolution=None), "ValueError", "resolution: expected")
    bad("sweep-resolution-float", lambda: sw(resolution=5.5), "ValueError", "resolution: expected")
    bad("sweep-resolution-4", lambda: sw(resolution=(3, 3, 3, 3)), "InputError", "resolution")
    bad("sweep-resolution-empty", lambda: sw(resolution=()), "ValueError", "resolution: expected a whole number")
    bad("sweep-fields-unknown", lambda: sw(fields=["sigma_mni"]), "InputError", "sigma_mni")
    ok("sweep-fields-empty", lambda: sw(fields=[]), lambda m: "sigma_min" in m.fields)  # an empty list: every field
    bad("sweep-fields-int", lambda: sw(fields=5), "TypeError", "fields: expected a field name or a list of names")
    bad("sweep-fields-list-int", lambda: sw(fields=["sigma_min", 5]), "TypeError", "fields: expected a field name")
    bad("sweep-look_at-name", lambda: sw(look_at="nowhere"), "InputError", "'look_at': expected 'centroid', 'circumcentre' or a point")
    bad("sweep-look_at-(2,)", lambda: sw(look_at=[0, 0]), "InputError", "'look_at': expected")
    bad("sweep-look_at-nan", lambda: sw(look_at=[0, np.nan, 0]), "InputError", "'look_at': expected a finite number")
    bad("sweep-look_at-None", lambda: sw(look_at=None), "ValueError", "look_at: expected")
    arg_real("sweep-sigma", lambda s: sw(sigma=s), "sigma")
    bad("sweep-roll_deg-nan", lambda: sw(roll_deg=float("nan")), "InputError", "'roll_deg': expected a finite number")
    bad("sweep-roll_deg-str", lambda: sw(roll_deg="a"), "TypeError", "roll_deg: expected a number, got str 'a'")
    bad("sweep-name-bad", lambda: sw(name="a/b"), "InputError", "name")
    bad("sweep-name-empty", lambda: sw(name=""), "InputError", "name")
    ok("sweep-name-None", lambda: sw(name=None), lambda m: m.name == "map1")  # the section's default name
    bad("sweep-name-int", lambda: sw(name=5), "TypeError", "name: expected a string")
    arg_threads("sweep-threads", lambda t: sw(threads=t))
    bad("sweep-azimuth-nan", lambda: sw(slice="vertical", extent=(0, 0.2, 0.2, 0.5), azimuth_deg=float("nan")), "InputError",
        "'azimuth_deg': expected a finite number")
    bad("sweep-cyl-missing", lambda: sw(slice="cylindrical"), "InputError", "'r': expected 2 numbers (lo, hi: radii")
    bad("sweep-cyl-r-(3,)", lambda: sw(slice="cylindrical", r=(0, 1, 2), z=(0, 1)), "InputError", "'r': expected 2 numbers")
    bad("sweep-cyl-r-str", lambda: sw(slice="cylindrical", r="ab", z=(0, 1)), "ValueError", "r: expected an array of real numbers")
    bad("sweep-cyl-z-nan", lambda: sw(slice="cylindrical", r=(0.01, 0.2), z=(0, np.nan)), "InputError", "'z': expected a finite")
    bad("sweep-cyl-r-neg", lambda: sw(slice="cylindrical", r=(-1, 0.2), z=(0.3, 0.5)), "InputError", "r")
    bad("sweep-cyl-theta-(1,)", lambda: sw(slice="cylindrical", r=(0.01, 0.2), z=(0.3, 0.5), theta_deg=(5,)),
        "InputError", "'theta_deg': expected 2 numbers")
    bad("sweep-cone-(1,)", lambda: sw(cone=(4,)), "InputError", "'cone': expected 2 numbers (K, half angle in degrees)")
    bad("sweep-cone-frac", lambda: sw(cone=(1.5, 10)), "InputError", "'cone': expected K, the orientations per centre, a whole number")
    bad("sweep-cone-nan", lambda: sw(cone=(np.nan, 10)), "InputError", "'cone': expected")
    bad("sweep-cone-0", lambda: sw(cone=(0, 10)), "InputError", "'cone': expected an integer in [1, 100000]")
    bad("sweep-cone--1", lambda: sw(cone=(-1, 10)), "InputError", "'cone': expected an integer in [1, 100000]")
    bad("sweep-cone-2**63", lambda: sw(cone=(2.0 ** 63, 10)), "InputError", "'cone': expected an integer")
    bad("sweep-cone-angle", lambda: sw(cone=(4, -10)), "InputError", "'cone': expected an angle in [0, 90) degrees")
    bad("sweep-cone-str", lambda: sw(cone="ab"), "ValueError", "cone: expected")
    bad("sweep-seed-neg", lambda: sw(cone=(2, 10), seed=-1), "InputError", "seed")
    bad("sweep-seed-2**64", lambda: sw(cone=(2, 10), seed=2 ** 64), "InputError", "seed")
    bad("sweep-seed-str", lambda: sw(cone=(2, 10), seed="s"), "TypeError", "seed: expected an integer, got str")
    bad("sweep-fixed-(3,)", lambda: sw(fixed=(1, 0, 0)), "InputError", "'fixed': expected 4 numbers (qw, qx, qy, qz of w_R_c)")
    bad("sweep-fixed-zero", lambda: sw(fixed=(0, 0, 0, 0)), "InputError", "quaternion")
    bad("sweep-fixed-nan", lambda: sw(fixed=(np.nan, 0, 0, 0)), "InputError", "'fixed': expected a finite number")
    bad("sweep-fixed-str", lambda: sw(fixed="abcd"), "ValueError", "fixed: expected")
    bad("sweep-singular_threshold-neg", lambda: sw(singular_threshold=-1), "InputError", "singular_threshold")
    bad("sweep-singular_threshold-nan", lambda: sw(singular_threshold=float("nan")), "InputError", "'singular_threshold': expected a number in (0, 1]")
    bad("sweep-singular_threshold-str", lambda: sw(singular_threshold="a"), "TypeError", "singular_threshold: expected a number")
    ok("sweep-resolution-numpy", lambda: sw(resolution=np.array([4, 3])), lambda m: m.shape == (3, 4))
    ok("sweep-fields-tuple", lambda: sw(fields=("sigma_min",)), lambda m: list(m.fields) == ["sigma_min"])

    # Scenario.load / from_dict / from_points
    S = lambda: v().Scenario
    bad("Scenario.load-missing", lambda: S().load(tmp() / "missing.yaml"), "InputError", "missing.yaml")
    bad("Scenario.load-dir", lambda: S().load(tmp() / "dir.yaml"), "InputError", "dir.yaml")
    bad("Scenario.load-fifo", lambda: S().load(tmp() / "fifo.yaml"), "InputError", "fifo.yaml")
    bad("Scenario.load-devzero", lambda: S().load("/dev/zero"), "InputError", "/dev/zero")
    bad("Scenario.load-empty", lambda: S().load(tmp() / "empty.yaml"), "InputError", "empty.yaml")
    bad("Scenario.load-junk", lambda: S().load(tmp() / "junk.yaml"), "InputError", "junk.yaml")
    bad("Scenario.load-list", lambda: S().load(tmp() / "list.yaml"), "InputError", "list.yaml")
    bad("Scenario.load-deep", lambda: S().load(tmp() / "deep.yaml"), "InputError", "deep.yaml")
    bad("Scenario.load-None", lambda: S().load(None), "TypeError", "path: expected a str or os.PathLike")
    bad("Scenario.load-int", lambda: S().load(5), "TypeError", "path: expected a str or os.PathLike")
    bad("Scenario.load-nul", lambda: S().load("a\0b.yaml"), "ValueError", "path: expected a file name without NUL characters")
    ok("Scenario.load-pathlike", lambda: S().load(HERE.parents[1] / "data" / "scenarios" / "default.yaml"))
    bad("Scenario.from_dict-None", lambda: S().from_dict(None), "ValueError", "d: expected a dict")
    bad("Scenario.from_dict-list", lambda: S().from_dict([1]), "ValueError", "d: expected a dict")
    bad("Scenario.from_dict-empty", lambda: S().from_dict({}), "InputError", "give exactly one of 'points' or 'points_file'")
    bad("Scenario.from_dict-nopoints", lambda: S().from_dict({"name": "x"}), "InputError", "points")
    bad("Scenario.from_dict-unknown", lambda: S().from_dict(dict(SERVO_DICT, pionts=1)), "InputError", "pionts")
    bad("Scenario.from_dict-points-str", lambda: S().from_dict({"name": "x", "points": "abc"}), "InputError", "points")
    bad("Scenario.from_dict-points-nan", lambda: S().from_dict({"name": "x", "points": [[0, 0, np.nan]] + POINTS[1:].tolist()}),
        "InputError", "points")
    bad("Scenario.from_dict-sigma-str", lambda: S().from_dict({"name": "x", "points": POINTS, "noise": {"sigma": "big"}}),
        "InputError", "noise.sigma")
    bad("Scenario.from_dict-sigma-neg", lambda: S().from_dict({"name": "x", "points": POINTS, "noise": {"sigma": -1}}),
        "InputError", "noise.sigma")
    bad("Scenario.from_dict-name-int", lambda: S().from_dict({"name": 5, "points": POINTS, "eval": 3}), "InputError", "eval")
    bad("Scenario.from_dict-object", lambda: S().from_dict({"name": "x", "points": POINTS, "noise": {"sigma": object()}}),
        "ValueError", "noise.sigma: cannot express a object in YAML")
    bad("Scenario.from_dict-key-int", lambda: S().from_dict({"name": "x", "points": POINTS, 5: 1}), "InputError", "5")
    bad("Scenario.from_dict-cyclic", lambda: S().from_dict(cyclic()), "ValueError",
        "self.self.self.self...: nested deeper than 64 levels")
    bad("Scenario.from_dict-cyclic-list", lambda: S().from_dict((lambda l: (l.append(l), {"points": l})[1])([])), "ValueError",
        "points[0][0][0]...: nested deeper than 64 levels")
    bad("Scenario.from_dict-deep", lambda: S().from_dict(dict(nested(100000), name="x", points=POINTS)), "ValueError",
        "a.a.a.a...: nested deeper than 64 levels")
    ok("Scenario.from_dict-sweep-empty", lambda: S().from_dict({"name": "x", "points": POINTS, "sweep": {}}))  # read when used
    bad("Scenario.from_dict-sweep-empty-used", lambda: S().from_dict({"name": "x", "points": POINTS, "sweep": {}}).sweep(),
        "InputError", "sweep")
    # Fewer than three points make L rank-deficient at every pose: refused by the scenario parser (issue 22, W10).
    bad("Scenario.from_dict-points-two", lambda: S().from_dict({"name": "x", "points": POINTS[:2]}),
        "InputError", "2 object points, expected at least 3")
    bad("Scenario.from_dict-points-many", lambda: S().from_dict({"name": "x", "points": np.random.default_rng(1).random((1001, 3))}),
        "InputError", "at most 1000")
    bad("Scenario.from_dict-eval-bad", lambda: S().from_dict({"name": "x", "points": POINTS, "eval": {"poses": [{"centre": [0, 0]}]}}),
        "InputError", "eval.poses")
    arg_points("Scenario.from_points-points", lambda p: S().from_points(p).points, lambda: POINTS)
    arg_real("Scenario.from_points-sigma", lambda s: S().from_points(POINTS, s), "sigma")

    # Scenario methods
    arg_poses("Scenario.evaluate-poses", lambda p: scen().evaluate(p), "poses", none=False)
    ok("Scenario.evaluate-poses-None", lambda: scen().evaluate(None), lambda r: len(r) == 0)  # the eval section's: none
    arg_threads("Scenario.evaluate-threads", lambda t: scen().evaluate(poses5(), threads=t))
    bad("Scenario.evaluate-out-str", lambda: scen().evaluate(poses5(), out="x"), "ValueError", "out: expected a vsing.Evaluation")
    ok("Scenario.evaluate-noeval", lambda: bare().evaluate(), lambda r: len(r) == 0)
    bad("Scenario.sweep-name-unknown", lambda: scen().sweep("nope"), "ValueError", "name: no map named 'nope'")
    bad("Scenario.sweep-nosection", lambda: bare().sweep(), "InputError", "sweep")
    bad("Scenario.sweep-section-list", lambda: scen().sweep(section=[1]), "ValueError", "sweep: expected a dict")
    bad("Scenario.sweep-section-empty", lambda: scen().sweep(section={}), "InputError", "sweep")
    bad("Scenario.sweep-section-unknown", lambda: scen().sweep(section={"maps": [], "mapz": 1}), "InputError", "mapz")
    bad("Scenario.sweep-section-type", lambda: scen().sweep(section={"maps": [{"name": "m", "type": 5}]}), "InputError", "type")
    bad("Scenario.sweep-section-object", lambda: scen().sweep(section={"maps": [{"name": object()}]}), "ValueError",
        "sweep.maps[0].name: cannot express")
    arg_threads("Scenario.sweep-threads", lambda t: scen().sweep(threads=t))
    bad("Scenario.sweep-name-int", lambda: scen().sweep(5), "TypeError", "name: expected a string")
    ok("Scenario.maps-none", lambda: bare().maps, lambda r: r == [])
    ok("Scenario.experiments-none", lambda: bare().experiments, lambda r: r == [])

    # servo(scenario, experiment)
    bad("servo-scenario-None", lambda: v().servo(None), "ValueError", "scenario: expected a vsing.Scenario or a path")
    bad("servo-scenario-int", lambda: v().servo(5), "ValueError", "scenario: expected")
    bad("servo-scenario-missing", lambda: v().servo(tmp() / "missing.yaml"), "InputError", "missing.yaml")
    bad("servo-scenario-fifo", lambda: v().servo(str(tmp() / "fifo.yaml")), "InputError", "fifo.yaml")
    bad("servo-experiment-unknown", lambda: scen().servo("eq99"), "ValueError", "experiment: no experiment named 'eq99'")
    arg_str("servo-experiment", lambda e: v().servo(scen(), e), "experiment")
    bad("servo-nosection", lambda: v().servo(bare()), "InputError", "servo")

    # simulate(points, start, desired, controller, dt, duration, sigma, convergence_threshold, stop_at_convergence)
    start = lambda: v().look_at(np.array([[0.3, 0.04, 0.5]]), CENTROID)[0]
    desired = lambda: v().look_at(np.array([[-0.28, -0.04, 0.5]]), CENTROID)[0]
    sim = lambda **k: v().simulate(k.pop("points", POINTS), k.pop("start", start()), k.pop("desired", desired()),
                                   **dict(dict(duration=0.2, dt=0.05), **k))
    arg_points("simulate-points", lambda p: sim(points=p).t, lambda: sim().t)
    arg_poses("simulate-start", lambda p: sim(start=p).t, "start", many=False)
    bad("simulate-start-many", lambda: sim(start=poses5()), "ValueError", "start: expected one pose")
    bad("simulate-desired-many", lambda: sim(desired=poses5()), "ValueError", "desired: expected one pose")
    bad("simulate-desired-nan", lambda: sim(desired=np.r_[np.nan, desired()[1:]]), "ValueError", "desired: expected finite")
    bad("simulate-desired-behind", lambda: sim(desired=BEHIND), "ValueError", "desired: ")
    bad("simulate-start-behind", lambda: sim(start=BEHIND), "ValueError", "start: ")
    bad("simulate-controller-list", lambda: sim(controller=[1]), "ValueError", "controller: expected a dict")
    bad("simulate-controller-str", lambda: sim(controller="eq7"), "ValueError", "controller: expected a dict")
    ok("simulate-controller-empty", lambda: sim(controller={}), lambda t: t.controller["visual"]["gain"] == 1.0)  # defaults
    bad("simulate-controller-unknown", lambda: sim(controller={"visual": {"weight": 1, "gain": 1}, "visuel": 1}),
        "InputError", "visuel")
    bad("simulate-controller-gain-str", lambda: sim(controller={"visual": {"weight": 1, "gain": "fast"}}), "InputError",
        "controller.visual.gain")
    bad("simulate-controller-visual-str", lambda: sim(controller={"visual": "on"}), "InputError", "controller.visual")
    bad("simulate-controller-metric", lambda: sim(controller={"visual": {"weight": 1, "gain": 1},
                                                               "active_vision": {"weight": 0.01, "gain": 0.1, "metric": "foo"}}),
        "InputError", "controller.active_vision.metric")
    bad("simulate-controller-object", lambda: sim(controller={"visual": {"weight": object()}}), "ValueError",
        "controller.visual.weight: cannot express")
    bad("simulate-controller-nan", lambda: sim(controller={"visual": {"weight": 1, "gain": float("nan")}}), "InputError",
        "controller.visual.gain")
    arg_real("simulate-dt", lambda x: sim(dt=x), "dt")
    arg_real("simulate-duration", lambda x: sim(duration=x), "duration")
    arg_real("simulate-sigma", lambda x: sim(sigma=x), "sigma")
    arg_real("simulate-convergence_threshold", lambda x: sim(convergence_threshold=x), "convergence_threshold", finite=False)
    bad("simulate-convergence_threshold-nan", lambda: sim(convergence_threshold=float("nan")), "ValueError", "convergence_threshold:")
    bad("simulate-steps-1e308", lambda: sim(duration=1e308), "ValueError", "duration")
    bad("simulate-steps-1e9", lambda: sim(duration=1e6, dt=1e-3), "ValueError", "duration")
    bad("simulate-stop-str", lambda: sim(stop_at_convergence="no"), "TypeError", "stop_at_convergence: expected a bool")

    # validate(scenario, threads, pose_check)
    bad("validate-scenario-None", lambda: v().validate(None), "ValueError", "scenario: expected")
    bad("validate-scenario-dir", lambda: v().validate(tmp() / "dir.yaml"), "InputError", "dir.yaml")
    bad("validate-nosection", lambda: v().validate(bare()), "InputError", "validate")
    arg_threads("validate-threads", lambda t: v().validate(scen(), threads=t, pose_check=False))
    def campaign(**k):
        d = dict(SERVO_DICT, validate=dict(SERVO_DICT["validate"], **k))
        return lambda: v().validate(S().from_dict(d), pose_check=False)
    for key, val in (("count", 0), ("count", -1), ("count", 2 ** 63), ("count", "many"), ("count", 2.5), ("block_size", 0),
                     ("bootstrap", -1), ("dt", 0), ("duration", 1e308), ("seed", -1), ("controllers", []),
                     ("region", {"kind": "torus"}), ("desired", {"centre": [0, 0]})):
        bad(f"validate-section-{key}-{val!r}", campaign(**{key: val}), "InputError", f"validate.{key}")
    def servo_section(**k):
        d = dict(SERVO_DICT, servo=dict(SERVO_DICT["servo"], **k))
        return lambda: v().servo(S().from_dict(d), "eq7")
    for key, val, want in (("dt", 0, "'servo.dt': expected a number > 0"), ("dt", "x", "'servo.dt': expected a number"),
                           ("duration", 1e308, "'servo.experiments[0].duration': duration / dt = inf steps, expected at most 1e7"),
                           ("dt", 1e-9, "'servo.experiments[0].duration': duration / dt = 5e+08 steps, expected at most 1e7"),
                           ("duration", -1, "'servo.duration': expected a number > 0"),
                           ("experiments", [], "the scenario has no servo section with experiments"),
                           ("start", {"centre": [0, 0, np.nan]}, "'servo.start.centre[2]': expected a finite number")):
        bad(f"servo-section-{key}-{val!r}", servo_section(**{key: val}), "InputError", want)
    bad("validate-pose_check-str", lambda: v().validate(scen(), pose_check="no"), "TypeError", "pose_check: expected a bool")

    # temporal(trajectory, points, prior, process_noise, process_noise_rot, sigma, window, monte_carlo, seed,
    # exclusion, options) and temporal_trajectories(points, options)
    traj = lambda: v().temporal_trajectories(scen())["line"]
    tp = lambda **k: v().temporal(k.pop("trajectory", traj()), k.pop("points", POINTS), **k)
    arg_points("temporal-points", lambda p: tp(points=p).batch_trace, lambda: tp().batch_trace)
    bad("temporal-points-four", lambda: tp(points=np.r_[POINTS, [[0, 0, 0.1]]]), "ValueError", "exactly three points, got 4")
    bad("temporal-trajectory-int", lambda: tp(trajectory=5), "ValueError", "trajectory: expected a vsing.Trajectory")
    bad("temporal-trajectory-None", lambda: tp(trajectory=None), "ValueError", "trajectory: expected a vsing.Trajectory")
    bad("temporal-trajectory-name", lambda: tp(trajectory="nope"), "ValueError", "trajectory: no generated trajectory named 'nope'")
    bad("temporal-trajectory-triple", lambda: tp(trajectory=(1, 2, 3)), "ValueError", "trajectory: expected")
    bad("temporal-t-str", lambda: tp(trajectory=("abc", traj()[1])), "ValueError", "t: expected an array of real numbers")
    bad("temporal-t-short", lambda: tp(trajectory=(traj()[0][:3], traj()[1])), "ValueError", "t: expected times of shape (N,)")
    bad("temporal-t-2d", lambda: tp(trajectory=(traj()[0][:, None], traj()[1])), "ValueError", "t: expected times of shape (N,)")
    bad("temporal-t-nan", lambda: tp(trajectory=(np.r_[traj()[0][:-1], np.nan], traj()[1])), "ValueError", "t: expected finite")
    bad("temporal-t-decreasing", lambda: tp(trajectory=(traj()[0][::-1], traj()[1])), "ValueError", "t[1]: expected strictly increasing")
    bad("temporal-t-equal", lambda: tp(trajectory=(np.zeros(8), traj()[1])), "ValueError", "t[1]: expected strictly increasing")
    bad("temporal-poses-one", lambda: tp(trajectory=([0.0], traj()[1][:1])), "ValueError", "poses: expected at least 2 poses")
    bad("temporal-poses-single", lambda: tp(trajectory=([0.0], pose0())), "ValueError", "t: expected times of shape (N,)")
    bad("temporal-poses-(N,6)", lambda: tp(trajectory=(traj()[0], traj()[1][:, :6])), "ValueError", "poses: expected poses of shape")
    bad("temporal-poses-nan", lambda: tp(trajectory=(traj()[0], np.where(np.arange(56).reshape(8, 7) == 50, np.nan, traj()[1]))),
        "ValueError", "poses[7]: expected finite")
    bad("temporal-poses-q", lambda: tp(trajectory=(traj()[0], traj()[1] * np.r_[1, 1, 1, 2, 2, 2, 2])), "ValueError", "poses[0]: quaternion")
    ok("temporal-poses-behind", lambda: tp(trajectory=(np.arange(3.0), np.r_[pose0(), [0.02, 0.01, -0.5, *pose0()[3:]], pose0()].reshape(3, 7))),
       lambda r: not r.observed[1])
    bad("temporal-poses-big-rotation", lambda: tp(trajectory=(np.arange(2.0), np.stack([pose0(), np.r_[pose0()[:3], 1, 0, 0, 0]]))),
        "ValueError", "trajectory: relative rotation of")
    bad("temporal-prior-unknown", lambda: tp(prior="brownian"), "ValueError", "prior: ")
    bad("temporal-prior-int", lambda: tp(prior=5), "ValueError", "prior: ")
    for name in ("process_noise", "process_noise_rot", "sigma", "exclusion"):
        bad(f"temporal-{name}-str", lambda name=name: tp(**{name: "a"}), "ValueError", f"{name}: expected a number")
        bad(f"temporal-{name}-neg", lambda name=name: tp(**{name: -1.0}), "ValueError", f"{name}: expected")
        bad(f"temporal-{name}-nan", lambda name=name: tp(**{name: float("nan")}), "ValueError", f"{name}: expected")
        bad(f"temporal-{name}-inf", lambda name=name: tp(**{name: float("inf")}), "ValueError", f"{name}: expected")
    for name, lo in (("window", 0), ("monte_carlo", -1)):
        bad(f"temporal-{name}-str", lambda name=name: tp(**{name: "3"}), "ValueError", f"{name}: expected an integer")
        bad(f"temporal-{name}-float", lambda name=name: tp(**{name: 2.5}), "ValueError", f"{name}: expected an integer")
        bad(f"temporal-{name}-low", lambda name=name, lo=lo: tp(**{name: lo}), "ValueError", f"{name}: expected an integer in [")
        bad(f"temporal-{name}-2**63", lambda name=name: tp(**{name: 2 ** 63}), "ValueError", f"{name}: expected an integer")
        bad(f"temporal-{name}-2**31", lambda name=name: tp(**{name: 2 ** 31}), "ValueError", f"{name}: expected an integer <= 2147483647")
        bad(f"temporal-{name}--2**63", lambda name=name: tp(**{name: -2 ** 63}), "ValueError", f"{name}: expected an integer in [")
    ok("temporal-window-huge", lambda: tp(window=10 ** 6))
    bad("temporal-seed-neg", lambda: tp(seed=-1), "ValueError", "seed: expected an integer >= 0")
    bad("temporal-seed-2**64", lambda: tp(seed=2 ** 64), "ValueError", "seed: expected an integer >= 0")
    bad("temporal-options-list", lambda: tp(options=[1]), "ValueError", "temporal: expected a dict")
    bad("temporal-options-unknown", lambda: tp(options={"windw": 3}), "InputError", "windw")
    bad("temporal-options-window-str", lambda: tp(options={"window": "x"}), "InputError", "temporal.window")
    bad("temporal-options-window-0", lambda: tp(options={"window": 0}), "InputError", "window")
    bad("temporal-options-object", lambda: tp(options={"window": object()}), "ValueError", "temporal.window: cannot express")
    ok("temporal-options-empty", lambda: tp(options={}))
    bad("temporal-scenario-nosection-name", lambda: v().temporal("line", bare()), "ValueError", "trajectory: no generated trajectory named 'line'")
    bad("Scenario.temporal-unknown-override", lambda: scen().temporal("line", windw=3), "TypeError", "windw")
    bad("Scenario.temporal-name", lambda: scen().temporal("nope"), "ValueError", "trajectory: no generated trajectory named 'nope'")
    tt = lambda o: v().temporal_trajectories(POINTS, {"trajectories": [o]})
    arg_points("temporal_trajectories-points", lambda p: v().temporal_trajectories(p)["crossing"][0],
               lambda: v().temporal_trajectories(POINTS)["crossing"][0])
    bad("temporal_trajectories-options-str", lambda: v().temporal_trajectories(POINTS, "x"), "ValueError", "temporal: expected a dict")
    bad("temporal_trajectories-kind", lambda: tt({"name": "a", "kind": "spiral"}), "InputError", "temporal.trajectories[0].kind")
    bad("temporal_trajectories-n-1", lambda: tt({"name": "a", "n": 1}), "InputError", "n")
    bad("temporal_trajectories-n-str", lambda: tt({"name": "a", "n": "many"}), "InputError", "temporal.trajectories[0].n")
    bad("temporal_trajectories-n-2**40", lambda: tt({"name": "a", "n": 2 ** 40}), "InputError", "temporal.trajectories[0].n")
    bad("temporal_trajectories-n-float", lambda: tt({"name": "a", "n": 2.5}), "InputError", "temporal.trajectories[0].n")
    bad("temporal_trajectories-duration", lambda: tt({"name": "a", "duration": -1}), "InputError", "duration")
    bad("temporal_trajectories-name-dup", lambda: v().temporal_trajectories(POINTS, {"trajectories": [{"name": "a"}, {"name": "a"}]}),
        "InputError", "name")
    bad("temporal_trajectories-list", lambda: v().temporal_trajectories(POINTS, {"trajectories": {"name": "a"}}), "InputError",
        "trajectories")

    # reconstruct_cylinder(points, samples, seed, field)
    rc = lambda **k: v().reconstruct_cylinder(**k)

    def map_with(**k):
        m = small_map()
        m2 = v().Map({"name": m.name, "centres": k.get("centres", m.centres), "shape": m.shape,
                      "fields": k.get("fields", m.fields), "summary": m.summary, "spec": m.spec})
        return m2
    bad("reconstruct_cylinder-nothing", lambda: rc(), "ValueError", "reconstruct_cylinder: give points=(3, 3) array or samples=Map")
    bad("reconstruct_cylinder-points-four", lambda: rc(points=np.r_[POINTS, [[0, 0, 0.1]]]), "ValueError", "exactly three points, got 4")
    bad("reconstruct_cylinder-points-str", lambda: rc(points="abc"), "ValueError", "points: expected an array of real numbers")
    bad("reconstruct_cylinder-points-nan", lambda: rc(points=np.where(np.eye(3) > 0, np.nan, POINTS)), "ValueError", "points[0]: expected finite")
    bad("reconstruct_cylinder-points-collinear", lambda: rc(points=[[0, 0, 0], [0.1, 0, 0], [0.2, 0, 0]]), "ValueError", "collinear")
    bad("reconstruct_cylinder-points-dup", lambda: rc(points=POINTS[[0, 0, 1]]), "ValueError", "points:")
    bad("reconstruct_cylinder-samples-str", lambda: rc(samples="map"), "ValueError", "samples: expected a vsing.Map")
    bad("reconstruct_cylinder-samples-dict", lambda: rc(samples={}), "ValueError", "samples: expected a vsing.Map")
    bad("reconstruct_cylinder-centres-(M,2)", lambda: rc(samples=map_with(centres=small_map().centres[:, :2])), "ValueError",
        "samples.centres: expected shape (M, 3)")
    bad("reconstruct_cylinder-centres-nan", lambda: rc(samples=map_with(centres=np.where(np.arange(small_map().centres.size).reshape(-1, 3) == 7, np.nan, small_map().centres))),
        "ValueError", "samples.centres[2]: expected finite")
    bad("reconstruct_cylinder-centres-empty", lambda: rc(samples=map_with(centres=np.empty((0, 3)), fields={"sigma_6": np.empty(0)})),
        "InputError", "'sigma_6': no finite value")
    bad("reconstruct_cylinder-fields-empty", lambda: rc(samples=map_with(fields={})), "InputError", "neither a signed field")
    bad("reconstruct_cylinder-fields-list", lambda: rc(samples=map_with(fields=[1, 2])), "ValueError", "samples.fields: expected a dict")
    bad("reconstruct_cylinder-fields-short", lambda: rc(samples=map_with(fields={"sigma_6": np.zeros(3)})), "ValueError",
        "samples.fields['sigma_6']: expected shape (M,) like the centres")
    bad("reconstruct_cylinder-fields-str", lambda: rc(samples=map_with(fields={"sigma_6": "abc"})), "ValueError",
        "samples.fields['sigma_6']: expected an array of real numbers")
    bad("reconstruct_cylinder-fields-allnan", lambda: rc(samples=map_with(fields={"sigma_6": np.full(49, np.nan)})), "InputError", "'sigma_6': no finite value")
    bad("reconstruct_cylinder-field-unknown", lambda: rc(samples=small_map(), field="nope"), "InputError", "'nope': no such field in the samples (fields: sigma_min)")
    bad("reconstruct_cylinder-field-int", lambda: rc(samples=small_map(), field=5), "TypeError", "field: expected a string")
    bad("reconstruct_cylinder-samples-points-bad", lambda: rc(samples=small_map(), points=np.zeros((3, 2))), "ValueError", "points: expected")
    # Degenerate samples: no fit ("none"), no crash in CGAL's or PCL's RANSAC.
    M = 49
    for label, centres, f in (("same", lambda: np.tile([[0.1, 0.2, 0.5]], (M, 1)), lambda: np.linspace(0, 1, M)),
                              ("line", lambda: np.c_[np.linspace(0, 1, M), np.zeros(M), np.zeros(M)], lambda: np.linspace(0, 1, M)),
                              ("one", lambda: small_map().centres[:1], lambda: np.ones(1)),
                              ("constant", lambda: small_map().centres, lambda: np.zeros(M))):
        ok(f"reconstruct_cylinder-samples-{label}",
           (lambda c, f: lambda: rc(samples=map_with(centres=c(), fields={"sigma_6": f()})))(centres, f),
           lambda r: r.result["fit"] == "none")
    either("reconstruct_cylinder-samples-inf", lambda: rc(samples=map_with(fields={"sigma_6": np.where(np.arange(M) % 2, np.inf, 1.0)})))
    either("reconstruct_cylinder-samples-1e300", lambda: rc(samples=map_with(centres=small_map().centres * 1e300)))
    arg_int("reconstruct_cylinder-seed", lambda s: rc(points=POINTS, seed=s), "seed", -1, "seed: expected an integer in [0, 4294967295], got -1")

    # Scenes at the ends of the supported scale (extent >= 1e-12, |coordinate| <= 1e12): results or messages.
    for scale in (1e-9, 1e9, 1e11):
        P = POINTS * scale
        either(f"scale-{scale:g}-evaluate", lambda P=P, k=scale: v().evaluate(P, v().look_at([[0.02 * k, 0.01 * k, 0.5 * k]], P.mean(0))))
        either(f"scale-{scale:g}-sweep", lambda P=P, k=scale: sw(points=P, slice=f"z={0.5 * k}", extent=np.r_[-0.3, 0.3, -0.3, 0.3] * k))
        either(f"scale-{scale:g}-reconstruct", lambda P=P: rc(points=P))
        either(f"scale-{scale:g}-temporal", lambda P=P: v().temporal("crossing", P))
        either(f"scale-{scale:g}-simulate", lambda P=P, k=scale: v().simulate(
            P, v().look_at(np.array([[0.3, 0.04, 0.5]]) * k, P.mean(0))[0], v().look_at(np.array([[-0.28, -0.04, 0.5]]) * k, P.mean(0))[0],
            duration=0.2, dt=0.05))
    bad("scale-1e14", lambda: v().evaluate(POINTS * 1e14, pose0()), "ValueError", "out of the supported scale")


build()
# Cases of the harness itself (not parametrized).
HARNESS = {"_segfault": (lambda: os.kill(os.getpid(), signal.SIGSEGV), ("ok", lambda r: True)),
           "_hang": (lambda: __import__("time").sleep(3600), ("ok", lambda r: True))}
# The expected classes: the names in the exception's MRO ("" for "any of the documented three").
DOCUMENTED = ("ValueError", "TypeError", "InputError")


# ---------------------------------------------------------------------------------------------------------
# The worker (a child interpreter running cases) and the parent side.

def run_case(cid):
    """In the worker: runs one case, returns None when it behaves as expected, else what went wrong."""
    thunk, (exc, want) = CASES[cid] if cid in CASES else HARNESS[cid]
    try:
        r = thunk()
    except BaseException as e:  # noqa: B902 (anything, reported)
        mro = [c.__name__ for c in type(e).__mro__]
        msg = str(e)
        if exc == "ok":
            return f"expected the input to be accepted, raised {type(e).__name__}: {msg}"
        if exc == "any":
            return None if any(c in mro for c in DOCUMENTED) else f"raised {type(e).__name__}: {msg}"
        if not (exc in mro if exc else any(c in mro for c in DOCUMENTED)):
            return f"expected {exc or '/'.join(DOCUMENTED)}, raised {type(e).__name__}: {msg}"
        if want not in msg:
            return f"{type(e).__name__} message {msg!r} does not contain {want!r}"
        return None
    if exc == "any":
        return None
    if exc != "ok":
        return f"expected {exc or 'an exception'} with {want!r}, returned {type(r).__name__}"
    try:
        good = want(r)
    except Exception as e:  # noqa: BLE001
        return f"the check of the result raised {type(e).__name__}: {e}"
    return None if good else "the result of the accepted input is not the expected one"


def serve():
    """The worker loop: a case id per line on stdin, one JSON line per answer on a private copy of stdout
    (the library's own output, if any, goes to stderr)."""
    out = os.fdopen(os.dup(1), "w")
    os.dup2(2, 1)
    __import__("vsing")  # before the first case: the import's time is no case's
    out.write("ready\n")
    out.flush()
    for line in sys.stdin:
        cid = line.strip()
        out.write(json.dumps({"id": cid, "error": run_case(cid)}) + "\n")
        out.flush()


class Worker:
    def __init__(self, tmp):
        self.p = None
        self.tmp = tmp

    def start(self):
        self.err = tempfile.TemporaryFile()  # not a pipe: a worker that writes much to stderr never blocks
        env = dict(os.environ, CI="1", VSING_BADARGS_TMP=str(self.tmp))
        self.p = subprocess.Popen([sys.executable, "-c", f"import sys; sys.path.insert(0, {str(HERE)!r}); "
                                   "import test_bad_arguments as t; t.serve()"], stdin=subprocess.PIPE,
                                  stdout=subprocess.PIPE, stderr=self.err, env=env)
        self.buf = b""
        line = self._line(60.0)
        assert line == b"ready", f"the worker did not start: {line!r} {self._stderr()}"

    def _line(self, timeout):
        fd = self.p.stdout.fileno()
        while b"\n" not in self.buf:
            r, _, _ = select.select([fd], [], [], timeout)
            if not r:
                return None  # a hang
            chunk = os.read(fd, 65536)
            if not chunk:
                return b""  # the worker died
            self.buf += chunk
        line, self.buf = self.buf.split(b"\n", 1)
        return line

    def _stderr(self):
        self.err.seek(0)
        return self.err.read().decode(errors="replace")[-3000:]

    def run(self, cid, timeout=TIMEOUT):
        if self.p is None or self.p.poll() is not None:
            self.start()
        self.p.stdin.write((cid + "\n").encode())
        self.p.stdin.flush()
        line = self._line(timeout)
        if line is None:
            self.p.kill()
            self.p.wait()
            self.p = None
            return f"hung: no answer within {timeout} s"
        if line == b"":
            rc = self.p.wait()
            err = self._stderr()
            self.p = None
            what = f"killed by signal {-rc} ({signal.Signals(-rc).name})" if rc < 0 else f"exited with status {rc}"
            return f"the interpreter {what}: {err}"
        return json.loads(line)["error"]

    def stop(self):
        if self.p is not None and self.p.poll() is None:
            self.p.stdin.close()
            self.p.wait(timeout=10)


@pytest.fixture(scope="module")
def worker():
    tmp = Path(tempfile.mkdtemp(prefix="vsing_badargs_"))
    w = Worker(tmp)
    yield w
    w.stop()
    shutil.rmtree(tmp, ignore_errors=True)


@pytest.mark.parametrize("cid", list(CASES))
def test_bad_argument(worker, cid):
    error = worker.run(cid)
    assert error is None, f"{cid}: {error}"


def test_a_hang_is_caught(worker):
    """A case that does not answer within the timeout is reported as a hang, and the worker is replaced."""
    error = worker.run("_hang", timeout=1.0)
    assert error is not None and error.startswith("hung")
    assert worker.run("evaluate-points-None") is None


def test_a_crash_is_caught(worker):
    """The harness itself: a case that kills the worker is reported (with its signal), and the next case runs in
    a fresh worker."""
    error = worker.run("_segfault")
    assert error is not None and "killed by signal 11 (SIGSEGV)" in error
    assert worker.run("evaluate-points-None") is None
