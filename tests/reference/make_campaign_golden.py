#!/usr/bin/env python3
"""Golden per-run outcomes of a small campaign with a grid (tests/reference/reference_campaign.yaml), from
the independent reference (servo_reference.py; PyYAML reads the scenario, nothing of vsing is imported).

Writes data/golden/campaign_outcomes.csv, one row per (controller cell, start): the controller's kind and
grid values (metric, w_F), the start index, steps, converged, outcome, crossings, min |d|, min sigma_min,
peak |v|, peak |v_classical|, final centre. The outcome follows docs/conventions.md (runs.csv): behind_camera
when a point went behind the camera, desired when the run converged and its final centre is nearest to the
same P3P solution as the desired pose (docs/paper-map.md Sec. IV), other_solution when it converged
elsewhere, else not_converged.

Run from the repository root: /usr/bin/python3 tests/reference/make_campaign_golden.py [--out DIR]
"""
import argparse
import itertools
import multiprocessing
import os
import sys

import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import make_servo_golden as servo  # noqa: E402
import servo_reference as ref  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(HERE))
SCENARIO = os.path.join(HERE, "reference_campaign.yaml")
COLUMNS = ["controller", "kind", "metric", "weight", "run", "steps", "converged", "outcome", "crossings",
           "min_abs_distance", "min_sigma_min", "peak_v", "peak_v_classical", "final_cx", "final_cy", "final_cz"]


def set_path(ctl, path, value):
    head, key = path.split(".")
    ctl[head] = dict(ctl[head], **{key: value})


def cells(entry, desired_centre):
    """A controller entry and its grid: the Cartesian product of the axes (docs/scenario.md `validate`)."""
    base = servo.normalize_controller(entry["controller"], desired_centre)
    grid = entry.get("grid") or {}
    axes = sorted(grid.items())
    for values in itertools.product(*[v for _, v in axes]):
        c = {k: (dict(v) if isinstance(v, dict) else v) for k, v in base.items()}
        for (path, _), value in zip(axes, values):
            set_path(c, path, value)
        yield c


def one(points, s, start, desired, ctl, sim, solutions, desired_index):
    (Rs, cs), (Rd, cd) = start, desired
    goal = ctl["position"]["goal"] if "position" in ctl else None
    steps, oc = ref.simulate(points, s, Rs, cs, Rd, cd, ctl, sim["dt"], sim["duration"], sim["threshold"], goal)
    if oc["behind_camera"]:
        outcome = "behind_camera"
    elif oc["converged"] and ref.nearest_solution(solutions, oc["final_c"]) == desired_index:
        outcome = "desired"
    elif oc["converged"]:
        outcome = "other_solution"
    else:
        outcome = "not_converged"
    return oc, outcome


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "data", "golden"))
    ap.add_argument("--jobs", type=int, default=0, help="worker processes (0: one per core); not in the output")
    a = ap.parse_args()
    with open(SCENARIO) as f:
        sc = yaml.safe_load(f)
    points = np.array(sc["points"], float)
    s = np.full(6, 1.0 / float(sc.get("noise", {}).get("sigma", 1.0)) ** 2)
    v = sc["validate"]
    desired = servo.resolve_pose(v["desired"], points)
    starts = [servo.resolve_pose(p, points) for p in v["region"]["poses"]][: int(v["count"])]
    sim = {"dt": float(v.get("dt", 0.01)), "duration": float(v.get("duration", 5.0)),
           "threshold": float(v.get("convergence_threshold", 1e-4))}
    desired_xy, _ = ref.observe(desired[0], desired[1], points)
    solutions = ref.p3p(points, desired_xy)
    desired_index = ref.nearest_solution(solutions, desired[1])
    jobs = []
    for entry in v["controllers"]:
        for ctl in cells(entry, desired[1]):
            for i, st in enumerate(starts):
                jobs.append((entry["name"], ctl, i, st))
    with multiprocessing.Pool(a.jobs or None) as pool:
        results = pool.starmap(one, [(points, s, st, desired, ctl, sim, solutions, desired_index)
                                     for _, ctl, _, st in jobs])
    lines = ["# produced by tests/reference/make_campaign_golden.py; reference implementation, imports nothing of "
             "vsing; from tests/reference/reference_campaign.yaml (%d P3P solutions of the desired image)"
             % len(solutions), ",".join(COLUMNS)]
    for (name, ctl, i, _), (oc, outcome) in zip(jobs, results):
        av = ctl.get("active_vision")
        row = [name, ctl.get("kind", "weighted"), av["metric"] if av else "", "%.17g" % av["weight"] if av else "",
               str(i), str(oc["steps"]), str(int(oc["converged"])), outcome, str(oc["crossings"])]
        row += [servo.fmt(oc[k], 12) for k in ("min_abs_distance", "min_sigma_min", "peak_v", "peak_v_classical")]
        row += [servo.fmt(float(x), 12) for x in oc["final_c"]]
        lines.append(",".join(row))
    with open(os.path.join(a.out, "campaign_outcomes.csv"), "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
