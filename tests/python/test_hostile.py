# Calls a hostile user makes (issue 22): arrays whose float64 copy or result cannot be allocated (MemoryError or
# the commands' memory refusal, never a segfault or the OOM killer), Ctrl-C during a long call (KeyboardInterrupt
# within a bound, not when the call returns), and out-of-range numbers refused by the library's own checks.
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import vsing
from conftest import POINTS

HERE = os.path.dirname(os.path.abspath(__file__))


def run_child(code, env_extra=None, timeout=120):
    """Runs `code` in a fresh interpreter (the same PYTHONPATH), returns the CompletedProcess."""
    env = dict(os.environ)
    for k, v in (env_extra or {}).items():  # None removes the variable
        if v is None:
            env.pop(k, None)
        else:
            env[k] = v
    env["PYTHONPATH"] = os.pathsep.join([HERE] + [p for p in [env.get("PYTHONPATH")] if p])
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True, env=env,
                          timeout=timeout)


# C1: the float64 copy of a large non-contiguous array fails to allocate. Under an address-space limit of
# 1.5 GB, a broadcast (N, 7) array of int64 whose float64 copy needs 2.8 GB cannot be copied: numpy's
# MemoryError must reach the caller (pybind11's array_t::ensure cleared it and returned a null array, which
# segfaulted, exit 139). The copy fits the machine's memory (the refusal of C2 would then answer first).
CALLS_TAKING_POSES = {
    "evaluate": "vsing.evaluate(POINTS, big)",
    "fisher": "vsing.fisher(POINTS, big)",
    "interaction_matrix": "vsing.interaction_matrix(POINTS, big)",
    "metric_gradient": "vsing.metric_gradient(POINTS, big)",
    "look_at": "vsing.look_at(big[:, :3], POINTS.mean(axis=0))",
    "temporal": "vsing.temporal((np.arange(len(big), dtype=float), big), POINTS)",
}


@pytest.mark.parametrize("call", sorted(CALLS_TAKING_POSES))
def test_a_copy_that_cannot_be_allocated_is_a_memory_error(call):
    r = run_child(f"""
        import resource
        import numpy as np
        import vsing
        from conftest import POINTS
        row = np.array([0, 0, 1, 0, 1, 0, 0], dtype=np.int64)  # int: a float64 copy is needed
        big = np.broadcast_to(row, (50_000_000, 7))           # 2.8 GB as float64, 56 bytes of data
        resource.setrlimit(resource.RLIMIT_AS, (1_500_000_000, 1_500_000_000))
        try:
            {CALLS_TAKING_POSES[call]}
        except MemoryError:
            print("MemoryError")
        except ValueError as e:  # the memory refusal (a machine with less than 2.8 GB): also no crash
            print("ValueError", e)
        """, env_extra={"VSING_MEMORY_LIMIT": None})
    assert r.returncode == 0, f"exit {r.returncode} (139 = segfault): {r.stderr[-2000:]}"
    assert r.stdout.startswith("MemoryError") or "needs about" in r.stdout, r.stdout + r.stderr[-2000:]


# C2: the result arrays of a call are refused up front when they exceed the memory limit, as vsing.sweep's
# samples are (VSING_MEMORY_LIMIT lowers it). 10⁶ poses of 3 points: evaluate's result is 24 float64 + 2 bytes
# per pose = 194 MB, fisher's 36 float64 = 288 MB, interaction_matrix's 36 = 288 MB, metric_gradient's
# 1 + 6 + 3 + 6 + 6 = 22 float64 = 176 MB, each above a 100 MB limit (the 56 MB input is not counted).
@pytest.mark.parametrize("call", ["evaluate", "fisher", "interaction_matrix", "metric_gradient"])
def test_results_beyond_the_memory_limit_are_refused(call):
    r = run_child(f"""
        import numpy as np
        import vsing
        from conftest import POINTS
        poses = np.tile([0.0, 0.0, 0.5, 0.0, 1.0, 0.0, 0.0], (1_000_000, 1))
        try:
            vsing.{call}(POINTS, poses)
            print("no refusal")
        except ValueError as e:
            print("ValueError", e)
        """, env_extra={"VSING_MEMORY_LIMIT": "100M"})
    assert r.returncode == 0, r.stderr[-2000:]
    assert r.stdout.startswith("ValueError pose"), r.stdout
    assert "needs about" in r.stdout and "MB are available" in r.stdout, r.stdout


def test_reused_out_arrays_are_not_refused():
    """evaluate(out=...) allocates nothing: the same 3·10⁵ poses pass under the limit that refuses a new result
    (58 MB > 40 MB; the limit is then only about the input copy, none here: the poses are float64, C order)."""
    r = run_child("""
        import os
        import numpy as np
        import vsing
        from conftest import POINTS
        poses = np.tile([0.0, 0.0, 0.5, 0.0, 1.0, 0.0, 0.0], (300_000, 1))
        ev = vsing.evaluate(POINTS, poses)
        os.environ["VSING_MEMORY_LIMIT"] = "40M"
        again = vsing.evaluate(POINTS, poses, out=ev)
        print("reused", again is ev, bool(ev.valid.all()))
        try:
            vsing.evaluate(POINTS, poses)
            print("no refusal")
        except ValueError:
            print("refused")
        """)
    assert r.returncode == 0, r.stderr[-2000:]
    assert r.stdout.split() == ["reused", "True", "True", "refused"], r.stdout


# H3: Ctrl-C during a long call raises KeyboardInterrupt soon after the signal, not when the call returns.
# In a child interpreter, SIGINT comes 1 s into calls that run for minutes uninterrupted (sizes from the
# issue's measurements: a 60 × 60 map of 3000 cone orientations took 30 s, 400 Monte Carlo smoother runs 84 s on
# a loaded machine); the child must print KeyboardInterrupt and exit within the bound (generous: it checks that
# the signal is seen while the call runs, not how fast; the library polls every block, step or run).
LONG_CALLS = {
    "sweep": "vsing.sweep(POINTS, resolution=60, cone=(20000, 10.0), fields=['sigma_min_min'], threads=1)",
    "temporal": "vsing.temporal('crossing', POINTS, monte_carlo=2000)",
    "validate": "vsing.validate(vsing.Scenario.load(sys.argv[1]), pose_check=False)",
}
CAMPAIGN = """name: long
points:
  - [0.10, 0.00, 0.0]
  - [-0.05, 0.08, 0.0]
  - [-0.07, -0.06, 0.0]
validate:
  seed: 2
  count: 200000
  region: {kind: shell, distance: [0.03, 0.25], height: [0.35, 0.6]}
  desired: {centre: [-0.28, -0.04, 0.5]}
  duration: 10.0
  pose_check: {enabled: false}
  controllers:
    - {name: eq7, controller: {visual: {weight: 1.0, gain: 1.0}}}
"""
BOUND_S = 20.0


@pytest.mark.parametrize("call", sorted(LONG_CALLS))
def test_ctrl_c_interrupts_a_long_call(call, tmp_path):
    (tmp_path / "long.yaml").write_text(CAMPAIGN)
    code = f"""
        import os, sys, time
        import numpy as np
        import vsing
        from conftest import POINTS
        print("start", flush=True)
        try:
            {LONG_CALLS[call]}
            print("returned", flush=True)
        except KeyboardInterrupt:
            print("KeyboardInterrupt", flush=True)
        """
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([HERE] + [p for p in [env.get("PYTHONPATH")] if p])
    p = subprocess.Popen([sys.executable, "-c", textwrap.dedent(code), str(tmp_path / "long.yaml")], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=env)
    assert p.stdout.readline().strip() == "start"
    time.sleep(1.0)
    p.send_signal(signal.SIGINT)
    try:
        out, err = p.communicate(timeout=BOUND_S)
    except subprocess.TimeoutExpired:
        p.kill()
        p.communicate()
        pytest.fail(f"{call}: still running {BOUND_S} s after SIGINT (Ctrl-C ignored until the call returns)")
    assert p.returncode == 0, err[-2000:]
    assert out.strip() == "KeyboardInterrupt", f"{call}: {out!r} {err[-1000:]}"


# The per-pose functions and simulate, in this interpreter: _thread.interrupt_main() (what SIGINT does to the
# main thread) from a timer 0.2 s into a call sized to run >= 1.5 s. The call must raise KeyboardInterrupt
# well before its uninterrupted duration (measured just before, same size). Only calls whose work is large
# for their result can last 1.5 s in little memory: fisher of 1000 points (36 numbers per pose of ~30 µs),
# metric_gradient of 20 points, simulate with active vision; evaluate and interaction_matrix write ~24 bytes
# per point and pose, so 1.5 s of them is gigabytes: they share the same path (interruptible, a poll per
# block of 2048 poses / per 1024 poses) and are covered by the sweep above and these.
def _sized(call):
    rng = np.random.default_rng(1)
    many = rng.uniform(-0.5, 0.5, (1000, 3))
    pose = [0.0, 0.0, 5.0, 0.0, 1.0, 0.0, 0.0]
    start = vsing.look_at(np.array([[0.3, 0.2, 0.6]]), POINTS.mean(axis=0))[0]
    goal = vsing.look_at(np.array([[0.0, 0.0, 0.5]]), POINTS.mean(axis=0))[0]
    controller = {"visual": {"weight": 1.0, "gain": 1.0},
                  "active_vision": {"weight": 0.01, "gain": 0.1, "metric": "lambda_min", "derivative": "full"}}
    return {
        "fisher": lambda k: vsing.fisher(many, np.tile(pose, (8 * k, 1))),
        "metric_gradient": lambda k: vsing.metric_gradient(many[:20], np.tile(pose, (20 * k, 1))),
        "simulate": lambda k: vsing.simulate(POINTS, start, goal, controller, dt=1e-3, duration=0.1 * k,
                                             stop_at_convergence=False),
    }[call]


@pytest.mark.parametrize("call", ["fisher", "metric_gradient", "simulate"])
def test_an_interrupt_stops_a_long_call_in_this_interpreter(call):
    import _thread
    import threading
    work = _sized(call)
    k, full = 512, 0.0
    while full < 1.5 and k < 1 << 16:  # double the size until the uninterrupted call lasts 1.5 s (< 200 MB)
        k *= 2
        t0 = time.perf_counter()
        work(k)
        full = time.perf_counter() - t0
    timer = threading.Timer(0.2, _thread.interrupt_main)
    t0 = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        work(k)
        time.sleep(10)  # a call that ignored the interrupt returns here; the interrupt then lands in the sleep
    took = time.perf_counter() - t0
    timer.join()
    assert took < 0.5 * full + 0.2, f"{call}: interrupted after {took:.2f} s of a {full:.2f} s call"


# W7: singular_threshold outside (0, 1] is refused by the library (σ_min/σ_max <= 1: above 1 every valid
# sample is singular), for vsing.sweep as for the scenario key and the command line.
@pytest.mark.parametrize("t", [2.0, 0.0, -1e-3, 1.0000001])
def test_sweep_refuses_a_singular_threshold_outside_0_1(t):
    with pytest.raises((ValueError, vsing.InputError)) as e:
        vsing.sweep(POINTS, resolution=3, singular_threshold=t)
    assert "singular_threshold" in str(e.value) and "(0, 1]" in str(e.value), str(e.value)


def test_sweep_accepts_a_singular_threshold_of_1():
    """1 is the largest meaningful threshold: every valid sample has σ_min/σ_max <= 1, and < 1 off exact
    isotropy, so all 9 valid samples of this 3 × 3 grid above the points count as singular."""
    m = vsing.sweep(POINTS, resolution=3, singular_threshold=1.0)
    assert m.summary["singular"] == m.summary["valid"] == 9


# W3 (Python side): sigma beyond [1e-20, 1e20] makes S = 1/σ² or F overflow: refused with the range.
@pytest.mark.parametrize("sigma", [1e-300, 1e-21, 1e21])
def test_sigma_outside_the_range_f_can_be_formed_with_is_refused(sigma):
    with pytest.raises(ValueError, match=r"sigma: expected a number in \[1e-20, 1e20\]"):
        vsing.fisher(POINTS, [0, 0, 0.5, 0, 1, 0, 0], sigma=sigma)
    with pytest.raises(ValueError, match=r"sigma"):
        vsing.temporal("crossing", POINTS, sigma=sigma)


def test_sigma_at_the_bounds_gives_finite_information():
    """σ = 1e-20: F = Lᵀ L / σ² = 1e40 · Lᵀ L, finite. 1/σ² is rounded once (1 ulp) and each entry is a sum
    of products scaled by it: agreement to a few ulps of the largest entry (entries that cancel to near zero
    carry the absolute error of that sum), hence 1e-14 of max |F|."""
    p = [0, 0, 0.5, 0, 1, 0, 0]
    F1 = vsing.fisher(POINTS, p)
    F = vsing.fisher(POINTS, p, sigma=1e-20)
    assert np.isfinite(F).all()
    np.testing.assert_allclose(F, F1 * 1e40, rtol=0, atol=1e-14 * np.abs(F1).max() * 1e40)
