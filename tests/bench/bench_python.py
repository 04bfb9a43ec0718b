#!/usr/bin/env python3
"""The Python package against the C++ it wraps, in the same run (run by hand, not by ctest):

1. vsing.evaluate on 10⁶ look-at poses, one thread, against the C++ batched throughput per core
   (bench_core: the same rows converted and evaluated by evaluate_poses), like for like: into arrays of an
   earlier result (``out=ev``) against BM_EvaluatePosesBatched (arrays reused), and a new result per call
   against BM_EvaluatePosesBatchedFresh (arrays allocated per call, first touch of fresh pages included);
   and against the numpy reference a user would write (L stacked as (N, 6, 6), np.linalg.svd). Also the
   wall-time speedup of threads=2 over threads=1 (the GIL released, TBB's workers).
2. vsing.simulate of 1000 steps against the C++ simulate (bench_servo's BM_Simulate1000Steps).

Runs alternate, medians of --repeats of CPU time (the machine may be loaded: compare ratios).
Usage: PYTHONPATH=build/release/python /usr/bin/python3 tests/bench/bench_python.py --build build/release
"""
import argparse
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

import vsing

POINTS = np.array([[0.10, 0.00, 0.0], [-0.05, 0.08, 0.0], [-0.07, -0.06, 0.0]])
TARGET = np.array([-0.0067, 0.0067, 0.0])
CONTROLLER = {"visual": {"weight": 1.0, "gain": 1.0},
              "active_vision": {"weight": 0.01, "gain": 0.1, "metric": "lambda_min", "derivative": "full",
                                "normalization": "log_rate"},
              "position": {"weight": 1.0, "gain": 1.0, "goal": "desired"}, "regularization": 1.0e-4}


def grid_poses(n):
    k = np.arange(n)
    u, v = (k % 1000) / 999.0, (k // 1000 % 1000) / 999.0
    return vsing.look_at(np.column_stack([-0.3 + 0.6 * u, -0.3 + 0.6 * v, np.full(n, 0.5)]), TARGET)


def numpy_reference(points, poses):
    """What a user writes without vsing: project, stack L (N, 6, 6), np.linalg.svd, F's eigenvalues."""
    c, q = poses[:, :3], poses[:, 3:]
    w, x, y, z = q.T
    R = np.stack([np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
                  np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
                  np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1)], 1)
    cp = np.einsum("nji,nmj->nmi", R, points[None, :, :] - c[:, None, :])  # c_p = R^T (p - c)
    Z = cp[..., 2]
    xs, ys = cp[..., 0] / Z, cp[..., 1] / Z
    iz = 1 / Z
    L = np.zeros((len(poses), 6, 6))
    L[:, 0::2, 0], L[:, 0::2, 2], L[:, 0::2, 3] = -iz, xs * iz, xs * ys
    L[:, 0::2, 4], L[:, 0::2, 5] = -(1 + xs * xs), ys
    L[:, 1::2, 1], L[:, 1::2, 2], L[:, 1::2, 3] = -iz, ys * iz, 1 + ys * ys
    L[:, 1::2, 4], L[:, 1::2, 5] = -xs * ys, -xs
    s = np.linalg.svd(L, compute_uv=False)
    det = np.linalg.det(L)
    return s, det, (s * s).sum(1), s[:, 5] ** 2


def cpp_bench(binary, flt):
    out = subprocess.run([binary, f"--benchmark_filter={flt}", "--benchmark_format=json", "--benchmark_repetitions=1"],
                         capture_output=True, text=True, check=True).stdout
    b = json.loads(out)["benchmarks"][0]
    scale = {"ms": 1e-3, "us": 1e-6, "ns": 1e-9, "s": 1.0}[b["time_unit"]]
    return b["cpu_time"] * scale  # CPU time: the machine may be shared, wall time then measures the others


def timed(f):
    """CPU time of the process (the calls run on one thread), like the C++ side's cpu_time."""
    t0 = time.process_time()
    f()
    return time.process_time() - t0


def wall(f):
    t0 = time.perf_counter()
    f()
    return time.perf_counter() - t0


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default="build/release")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--n", type=int, default=1_000_000)
    a = ap.parse_args(argv)
    bench = Path(a.build) / "tests" / "bench"
    poses = grid_poses(a.n)
    ev = vsing.evaluate(POINTS, poses, threads=1)
    py_new, py_out, cpp_out, cpp_new, np_t = [], [], [], [], []
    for _ in range(a.repeats):
        py_new.append(timed(lambda: vsing.evaluate(POINTS, poses, threads=1)))
        py_out.append(timed(lambda: vsing.evaluate(POINTS, poses, threads=1, out=ev)))
        cpp_out.append(cpp_bench(str(bench / "bench_core"), "BM_EvaluatePosesBatched/"))
        cpp_new.append(cpp_bench(str(bench / "bench_core"), "BM_EvaluatePosesBatchedFresh/"))
        np_t.append(timed(lambda: numpy_reference(POINTS, poses)))
    small = vsing.evaluate(POINTS, poses[:1000])
    s_ref = numpy_reference(POINTS, poses[:1000])[0]
    assert np.allclose(small.sigma, s_ref, rtol=1e-6, atol=1e-12), "the numpy reference computes the same σ's"
    m_new, m_out, c_out, c_new, m_np = (statistics.median(t) for t in (py_new, py_out, cpp_out, cpp_new, np_t))
    rate = lambda t: f"{a.n / t / 1e6:.2f} M/s"
    print(f"evaluate {a.n} poses, 1 thread, CPU time, medians of {a.repeats}:")
    print(f"  into earlier arrays: python out=ev {m_out:.3f} s ({rate(m_out)}), C++ {c_out:.3f} s ({rate(c_out)}): "
          f"python / C++ throughput = {c_out / m_out:.3f} (target >= 0.90)")
    print(f"  new arrays per call: python {m_new:.3f} s ({rate(m_new)}), C++ {c_new:.3f} s ({rate(c_new)}): "
          f"python / C++ throughput = {c_new / m_new:.3f}")
    print(f"  numpy svd reference {m_np:.3f} s: python (new arrays) / numpy = {m_np / m_new:.1f}x (target >= 10)")
    w1, w2 = [], []
    for _ in range(a.repeats):
        w1.append(wall(lambda: vsing.evaluate(POINTS, poses, threads=1, out=ev)))
        w2.append(wall(lambda: vsing.evaluate(POINTS, poses, threads=2, out=ev)))
    print(f"  wall time threads=1 {statistics.median(w1):.3f} s, threads=2 {statistics.median(w2):.3f} s: "
          f"speedup {statistics.median(w1) / statistics.median(w2):.2f}x (2 cores, shared)")

    c = POINTS.mean(axis=0)
    start = vsing.look_at(np.array([[0.30, 0.04, 0.5]]), c)[0]
    desired = vsing.look_at(np.array([[-0.28, -0.04, 0.5]]), c)[0]
    run = lambda: vsing.simulate(POINTS, start, desired, controller=CONTROLLER, dt=0.01, duration=10.0,
                                 stop_at_convergence=False)
    steps = len(run())
    sp, sc = [], []
    for _ in range(a.repeats):
        sp.append(timed(run))
        sc.append(cpp_bench(str(bench / "bench_servo"), "BM_Simulate1000Steps"))
    mp, mc = statistics.median(sp), statistics.median(sc)
    print(f"simulate {steps} steps: python {mp * 1e3:.1f} ms, C++ {mc * 1e3:.1f} ms, python / C++ time = {mp / mc:.3f} "
          f"(target <= 1.2)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
