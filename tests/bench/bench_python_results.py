#!/usr/bin/env python3
"""Wall time of the two Python calls whose results are built from the typed C++ results (run by hand, not
by ctest): vsing.sweep on a 301 x 301 (--resolution) horizontal slice (all fields) and vsing.validate on the bundled
default scenario with its campaign cut to --count starts per controller (pose check and frontier as the
scenario has them). Prints the median and the spread of --repeats runs of each, after one warm-up run.
docs/performance.md records the numbers before and after the results stopped going through JSON.

On a shared machine compare builds by alternating runs of this script (docs/performance.md).
Usage: PYTHONPATH=build/release/python /usr/bin/python3 tests/bench/bench_python_results.py [--repeats 7]
       [--resolution 301] [--count 4] [--threads 2] [--only sweep|validate]
"""
import argparse
import os
import statistics
import time

import numpy as np
import yaml

import vsing

POINTS = np.array([[0.10, 0.00, 0.0], [-0.05, 0.08, 0.0], [-0.07, -0.06, 0.0]])


def timed(fn, repeats):
    fn()  # warm-up: first touch of the module, the thread pool, the pages
    t = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        t.append(time.perf_counter() - t0)
    return statistics.median(t), min(t), max(t)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--count", type=int, default=4, help="campaign starts per controller")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--resolution", type=int, default=301, help="samples per axis of the sweep's slice")
    ap.add_argument("--only", choices=("sweep", "validate"), help="time only this call")
    a = ap.parse_args()
    with open(os.path.join(vsing.data_dir(), "scenarios", "default.yaml")) as f:
        d = yaml.safe_load(f)
    d["validate"]["count"] = a.count
    sc = vsing.Scenario.from_dict(d)
    sweep = lambda: vsing.sweep(POINTS, slice="z=0.5", extent=(-0.3, 0.3, -0.3, 0.3), resolution=a.resolution,
                           threads=a.threads)
    validate = lambda: vsing.validate(sc, threads=a.threads)
    if a.only != "validate":
        m = sweep()
        print(f"sweep: {len(m.centres)} samples, {len(m.fields)} fields")
    if a.only != "sweep":
        v = validate()
        print(f"validate: {v.runs} runs, {v.total_steps} steps")
    for name, fn in (("vsing.sweep %dx%d" % (a.resolution, a.resolution), sweep), ("vsing.validate default count=%d" % a.count, validate)):
        if a.only and not name.startswith("vsing." + a.only):
            continue
        med, lo, hi = timed(fn, a.repeats)
        print(f"{name}: median {med * 1e3:.1f} ms (min {lo * 1e3:.1f}, max {hi * 1e3:.1f}) over {a.repeats} runs, "
              f"threads={a.threads}")


if __name__ == "__main__":
    main()
