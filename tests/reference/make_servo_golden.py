#!/usr/bin/env python3
"""Golden servo trajectories from the independent reference (tests/reference/servo_reference.py).

Reads data/scenarios/paper_servo.yaml (or --scenario) with PyYAML (not with vsing) and writes into
data/golden/, with PREFIX = --prefix (servo; the experiments' file of the default is servo_paper.csv.gz):
  PREFIX_paper.csv.gz      every step (the first --steps of each run) of the experiments without inequalities
                           (eq7, eq19_no_av, eq19, eq19_adaptive, eq19_adaptive_trace): trajectory, step, pose
                           (cx, cy, cz, qw, qx, qy, qz), v, v_classical, sigma_min, cyl_distance, av_metric (the
                           active-vision metric m, empty without that task)
  PREFIX_variants.csv.gz   the same for the 20 metric x derivative x normalization variants of the experiment
                           with `variants: true` (eq19), named eq19:metric/derivative/normalization (when an
                           experiment has them)
  PREFIX_outcomes.csv      one row per whole run: steps, converged, crossings, min |d|, min sigma_min, peaks,
                           final centre, the number of P3P solutions of the desired image, at_desired_pose
                           (converged, and nearest to the same P3P solution as the desired pose)
Pose and v are written in fixed point with --decimals decimals (absolute), sigma_min and cyl_distance with
12 significant digits, v_classical and av_metric with 9. The .gz files are gzip (mtime 0) of a text whose
first line is the provenance line.

Experiments with inequalities (eq19_lambda_min_inequality: a QP) are not simulated here; their steps keep the
checks against CGAL's exact QP and NLopt (tests/servo/test_qp.cpp).

Run from the repository root: /usr/bin/python3 tests/reference/make_servo_golden.py [--out DIR] [--steps N]
"""
import argparse
import gzip
import math
import multiprocessing
import os
import sys

import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import servo_reference as ref  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(HERE))
SCENARIO = os.path.join(ROOT, "data", "scenarios", "paper_servo.yaml")
SPELL = {"derivative": {"paper": "depth_held", "depth_held": "depth_held", "full": "full"},
         "normalization": {"paper": "proportional", "proportional": "proportional", "log_rate": "log_rate"}}

COLUMNS = ["trajectory", "step", "cx", "cy", "cz", "qw", "qx", "qy", "qz", "vx", "vy", "vz", "wx", "wy", "wz",
           "vc_x", "vc_y", "vc_z", "vc_wx", "vc_wy", "vc_wz", "sigma_min", "cyl_distance", "av_metric"]
OUTCOME_COLUMNS = ["trajectory", "steps", "converged", "crossings", "min_abs_distance", "min_sigma_min",
                   "peak_v", "peak_v_classical", "final_cx", "final_cy", "final_cz", "p3p_solutions", "at_desired_pose"]


def fmt(x, digits):
    if isinstance(x, float) and math.isnan(x):
        return ""
    return "%.*g" % (digits, x)


def resolve_pose(p, points):
    """docs/scenario.md "Poses in a scenario": centre, look_at (centroid, circumcentre or a point), roll_deg."""
    centre = np.array(p["centre"], float)
    if "quaternion" in p:
        return ref.R_from_quat(p["quaternion"]), centre
    tgt = p.get("look_at", "centroid")
    if tgt == "centroid":
        target = points.mean(axis=0)
    elif tgt == "circumcentre":
        target = ref.cylinder(points)[0]
    else:
        target = np.array(tgt, float)
    return ref.look_at(centre, target, p.get("roll_deg", 0.0))


def normalize_controller(c, desired_centre):
    """The controller mapping of docs/scenario.md with its defaults and spellings resolved."""
    c = {k: (dict(v) if isinstance(v, dict) else v) for k, v in c.items()}
    av = c.get("active_vision")
    if av is not None:
        av.setdefault("metric", "trace")
        av["derivative"] = SPELL["derivative"][av.get("derivative", "paper")]
        av["normalization"] = SPELL["normalization"][av.get("normalization", "paper")]
        av.setdefault("weight", 1.0)
        av.setdefault("gain", 1.0)
    pos = c.get("position")
    if pos is not None and pos.get("goal", "desired") == "desired":
        pos["goal"] = desired_centre
    c.setdefault("regularization", 1e-3)
    return c


def information_diagonal(sc, n):
    """S of eq. (12), docs/scenario.md `noise`: sigma (both axes, every point), sigma_px (divided by the
    camera's fx, fy), or per-point sigma_x, sigma_y lists; S = diag(1/sx1^2, 1/sy1^2, 1/sx2^2, ...)."""
    noise = sc.get("noise", {}) or {}
    if "sigma_x" in noise:
        sx, sy = np.array(noise["sigma_x"], float), np.array(noise["sigma_y"], float)
    elif "sigma_px" in noise:
        cam = sc.get("camera", {})
        sx = np.full(n, float(noise["sigma_px"]) / float(cam.get("fx", 800)))
        sy = np.full(n, float(noise["sigma_px"]) / float(cam.get("fy", 800)))
    else:
        sx = sy = np.full(n, float(noise.get("sigma", 1.0)))
    return np.column_stack([1.0 / sx ** 2, 1.0 / sy ** 2]).reshape(-1)


def load_experiments(path=SCENARIO):
    with open(path) as f:
        sc = yaml.safe_load(f)
    points = np.array(sc["points"], float)
    s = information_diagonal(sc, len(points))
    sv = sc["servo"]
    out = []
    for ex in sv["experiments"]:
        merged = {k: v for k, v in sv.items() if k != "experiments"}
        merged.update({k: v for k, v in ex.items() if k not in ("name", "description", "controller", "variants")})
        Rs, cs = resolve_pose(merged["start"], points)
        Rd, cd = resolve_pose(merged["desired"], points)
        ctl = normalize_controller(ex["controller"], cd)
        out.append({"name": ex["name"], "variants": bool(ex.get("variants", False)), "ctl": ctl,
                    "dt": float(merged.get("dt", 0.01)), "duration": float(merged.get("duration", 5.0)),
                    "threshold": float(merged.get("convergence_threshold", 1e-4)),
                    "stop": bool(merged.get("stop_at_convergence", True)),
                    "points": points, "s": s, "start": (Rs, cs), "desired": (Rd, cd)})
    return out


def has_inequalities(ctl):
    return any(k in ctl for k in ("velocity_bounds", "fov", "lambda_min"))


def variants_of(ctl):
    """src/vsing/servo/config.cpp active_vision_variants / docs/scenario.md: 5 metrics x 2 derivatives x
    2 normalizations, named metric/derivative/normalization, in that nesting order."""
    for m in ref.METRICS:
        for d in ref.DERIVATIVES:
            for nz in ref.NORMALIZATIONS:
                c = {k: (dict(v) if isinstance(v, dict) else v) for k, v in ctl.items()}
                c["active_vision"] = dict(c["active_vision"], metric=m, derivative=d, normalization=nz)
                yield "%s/%s/%s" % (m, d, nz), c


def run(ex, ctl):
    (Rs, cs), (Rd, cd) = ex["start"], ex["desired"]
    goal = ctl["position"]["goal"] if "position" in ctl else None
    return ref.simulate(ex["points"], ex["s"], Rs, cs, Rd, cd, ctl, ex["dt"], ex["duration"], ex["threshold"],
                        goal, ex["stop"])


def step_rows(name, steps, limit, decimals):
    for k, st in enumerate(steps[:limit]):
        q = ref.quat_from_R(st["R"])
        fixed = list(st["c"]) + list(q) + list(st["v"])
        yield [name, str(k)] + ["%.*f" % (decimals, float(x)) for x in fixed] + [
            fmt(float(x), 9) for x in st["v_classical"]] + [
            fmt(st["sigma_min"], 12), fmt(st["distance"], 12), fmt(st["metric"], 9)]


def text_of(header_line, columns, rows):
    return header_line + "\n" + ",".join(columns) + "\n" + "".join(",".join(r) + "\n" for r in rows)


def write(path, text):
    data = text.encode()
    if path.endswith(".gz"):
        data = gzip.compress(data, compresslevel=9, mtime=0)
    with open(path, "wb") as f:
        f.write(data)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "data", "golden"))
    ap.add_argument("--steps", type=int, default=1001, help="steps kept per trajectory (all of a shorter run)")
    ap.add_argument("--decimals", type=int, default=12, help="decimals of pose and v (fixed point)")
    ap.add_argument("--scenario", default="data/scenarios/paper_servo.yaml", help="relative to the repository")
    ap.add_argument("--prefix", default="servo", help="output file prefix")
    ap.add_argument("--jobs", type=int, default=0, help="worker processes (0: one per core); not in the output")
    a = ap.parse_args()
    extra = ""
    if a.scenario != "data/scenarios/paper_servo.yaml" or a.prefix != "servo":
        extra = " --scenario %s --prefix %s" % (a.scenario, a.prefix)
    prov = ("# produced by tests/reference/make_servo_golden.py --steps %d --decimals %d%s; reference implementation, "
            "imports nothing of vsing; from %s" % (a.steps, a.decimals, extra, a.scenario))
    jobs = []  # (name, experiment, controller, is a variant)
    for ex in load_experiments(os.path.join(ROOT, a.scenario)):
        if has_inequalities(ex["ctl"]):
            continue
        jobs.append((ex["name"], ex, ex["ctl"], False))
        if ex["variants"]:
            jobs += [(ex["name"] + ":" + vname, ex, c, True) for vname, c in variants_of(ex["ctl"])]
    # Independent runs: in worker processes (the results are the same numbers in the same order).
    with multiprocessing.Pool(a.jobs or None) as pool:
        results = pool.starmap(run, [(ex, c) for _, ex, c, _ in jobs])
    outcomes, paper_rows, variant_rows = [], [], []
    for (name, _, _, is_variant), (steps, oc) in zip(jobs, results):
        outcomes.append((name, oc))
        (variant_rows if is_variant else paper_rows).extend(step_rows(name, steps, a.steps, a.decimals))
    write(os.path.join(a.out, a.prefix + "_paper.csv.gz"), text_of(prov, COLUMNS, paper_rows))
    if variant_rows:
        write(os.path.join(a.out, a.prefix + "_variants.csv.gz"), text_of(prov, COLUMNS, variant_rows))
    orows = []
    p3p = {}  # per experiment: the P3P solutions of the desired image (Grunert) and the desired pose's index
    for _, ex, _, _ in jobs:
        if ex["name"] not in p3p:
            Rd, cd = ex["desired"]
            sols = ref.p3p(ex["points"], ref.observe(Rd, cd, ex["points"])[0])
            p3p[ex["name"]] = (sols, ref.nearest_solution(sols, cd))
    for (_, ex, _, _), (name, oc) in zip(jobs, outcomes):
        sols, want = p3p[ex["name"]]
        # at the desired pose: converged, and the final centre is nearest to the desired pose's P3P solution
        at_desired = oc["converged"] and ref.nearest_solution(sols, oc["final_c"]) == want
        orows.append([name, str(oc["steps"]), str(int(oc["converged"])), str(oc["crossings"])] +
                     [fmt(oc[k], 12) for k in ("min_abs_distance", "min_sigma_min", "peak_v", "peak_v_classical")] +
                     [fmt(float(x), 12) for x in oc["final_c"]] + [str(len(sols)), str(int(at_desired))])
    write(os.path.join(a.out, a.prefix + "_outcomes.csv"), text_of(prov, OUTCOME_COLUMNS, orows))


if __name__ == "__main__":
    main()
