# The compiled calls release the GIL (another Python thread runs during them; two calls overlap), and
# 10⁴ calls leak neither Python objects (tracemalloc) nor native memory (RSS).
import gc
import os
import threading
import time
import tracemalloc

import numpy as np
import pytest

import vsing
from conftest import POINTS


def many_poses(n):
    rng = np.random.default_rng(1)
    c = np.column_stack([rng.uniform(-0.3, 0.3, n), rng.uniform(-0.3, 0.3, n), rng.uniform(0.2, 0.8, n)])
    return vsing.look_at(c, POINTS.mean(axis=0))


def count_for(seconds, flag=None):
    """Increments of a pure-Python loop in `seconds` (or while `flag` is set)."""
    n, t_end = 0, time.perf_counter() + seconds
    while (flag.is_set() if flag else time.perf_counter() < t_end):
        n += 1
    return n


@pytest.mark.parametrize("call", ["evaluate", "fisher", "metric_gradient"])
def test_a_python_thread_runs_during_the_call(call):
    """While the call holds the GIL a pure-Python thread cannot advance, except for a switch interval (5 ms) at
    its edges; released, it runs at a good fraction of its rate alone (measured just before, under the same
    load). The call lasts ~1 s, so the two cases differ by ~100x; the threshold sits at 10 %."""
    n = {"evaluate": 400_000, "fisher": 200_000, "metric_gradient": 100_000}[call]
    poses = many_poses(n)
    work = {"evaluate": lambda: vsing.evaluate(POINTS, poses, threads=1), "fisher": lambda: vsing.fisher(POINTS, poses),
            "metric_gradient": lambda: vsing.metric_gradient(POINTS, poses)}[call]
    solo_rate = count_for(0.3) / 0.3
    running = threading.Event()
    result = {}

    def counter():
        running.wait()
        result["n"] = count_for(0, running)

    th = threading.Thread(target=counter)
    th.start()
    running.set()
    t0 = time.perf_counter()
    work()
    wall = time.perf_counter() - t0
    running.clear()
    th.join()
    rate = result["n"] / wall
    assert rate > 0.1 * solo_rate, f"the counter ran at {rate / solo_rate:.1%} of its solo rate during the call: GIL held?"


def two_threads_speedup(work):
    """Best of three: serial time of two calls over their time in two threads."""
    best = 0.0
    for _ in range(3):
        t0 = time.perf_counter()
        work()
        work()
        serial = time.perf_counter() - t0
        ths = [threading.Thread(target=work) for _ in range(2)]
        t0 = time.perf_counter()
        for t in ths:
            t.start()
        for t in ths:
            t.join()
        best = max(best, serial / (time.perf_counter() - t0))
    return best


# A timing check: the suite checks correctness (the GIL-release test above), so this one runs only when asked
# for (VSING_TIMING_TESTS=1, on a quiet machine): under ctest -j2 another test takes the second core.
@pytest.mark.skipif((os.cpu_count() or 1) < 2 or os.environ.get("VSING_TIMING_TESTS") != "1",
                    reason="timing check: set VSING_TIMING_TESTS=1 on a quiet machine with two cores")
def test_two_threads_evaluate_faster_than_one_after_the_other():
    """Two threads evaluating at once finish sooner than one after the other. The machine may be shared: the
    same measure on hashlib (which releases the GIL on large buffers) says how much two threads can gain right
    now; when it is too little to tell (< 1.6x), the test is skipped rather than guessed."""
    import hashlib
    blob = os.urandom(32 << 20)
    ref = two_threads_speedup(lambda: hashlib.sha256(blob).digest())
    if ref < 1.6:
        pytest.skip(f"the machine is too loaded to measure a speedup (hashlib: {ref:.2f}x with two threads)")
    poses = many_poses(300_000)
    got = two_threads_speedup(lambda: vsing.evaluate(POINTS, poses, threads=1))
    assert got > 1.2, f"two threads: {got:.2f}x the serial speed (hashlib: {ref:.2f}x)"


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def test_no_leak_over_ten_thousand_calls():
    poses = many_poses(64)
    sc = vsing.Scenario.from_points(POINTS)
    ev = vsing.evaluate(POINTS, poses)

    def calls():
        vsing.evaluate(POINTS, poses)
        vsing.evaluate(POINTS, poses, out=ev)
        vsing.fisher(POINTS, poses[:4])
        vsing.metric_gradient(POINTS, poses[0])
        try:
            vsing.evaluate(POINTS, poses[:, :6])
        except ValueError:
            pass
        try:
            vsing.fisher(POINTS, np.vstack([poses[:2], [[0, 0, 0.5, 1, 0, 0, 0]]]))  # behind: raised without the GIL
        except ValueError:
            pass
        try:
            vsing.Scenario.from_dict({"name": "x", "points": POINTS.tolist(), "noise": {"sigma": -1}})
        except vsing.InputError:
            pass

    for _ in range(1000):
        calls()
    gc.collect()
    tracemalloc.start()
    snap0 = tracemalloc.take_snapshot()
    rss0 = rss_bytes()
    for _ in range(10_000):
        calls()
    gc.collect()
    grown = sum(s.size_diff for s in tracemalloc.take_snapshot().compare_to(snap0, "filename"))
    tracemalloc.stop()
    rss1 = rss_bytes()
    assert grown < 200_000, f"Python allocations grew by {grown} bytes over 10⁴ calls"
    assert rss1 - rss0 < 8_000_000, f"RSS grew by {(rss1 - rss0) / 1e6:.1f} MB over 10⁴ calls"
    del sc
