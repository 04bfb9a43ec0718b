#!/usr/bin/env python3
"""The plotted data of report.html tell what the run's files tell, after the page's decimation and rounding.

usage: check_report_data.py ANALYSIS_DIR RUN_DIR

On the default scenario's run (the Report.DefaultRun fixture):
- report.html is at most 5 MB;
- for every servo experiment, the time plot's signed-distance trace drawn on the page (decoded from the
  page: inflated, references resolved, what the browser plots) has the minimum |d|, the number of sign
  changes and the crossing times of the full series in steps.csv (read here with the csv module) and of the
  experiment's summary.json; its σ_min(L) trace has the full series' minimum; the dashed lines are as
  many as summary.json's crossings;
- on the temporal trajectories, the same for the distance trace and temporal_summary.json's crossings.
And on series long enough to be decimated (analysis/report_html.py line_keep, 4 samples per pixel column
or more): a noisy signal with many crossings and a constant stretch keeps every column's minimum and
maximum, the global extremes and every crossing at the same interpolated time, and its size shrinks to
a few samples per column.
The tolerances are the page's rounding: 4 significant digits for a y value (relative 5e-4), 5 for t.
"""
import csv
import json
import math
import os
import sys

import numpy as np

ROUND_Y = 5e-4  # 4 significant digits: |rounded - x| <= 0.5e-3 |x|
FAILS = []


def check(cond, msg):
    print(("ok   " if cond else "FAIL ") + msg)
    if not cond:
        FAILS.append(msg)


def crossings(t, d):
    """Times where d changes sign, linearly interpolated (the run's convention: strict sign change)."""
    t, d = np.asarray(t, float), np.asarray(d, float)
    k = np.flatnonzero(np.sign(d[:-1]) * np.sign(d[1:]) < 0)
    return t[k] + d[k] / (d[k] - d[k + 1]) * (t[k + 1] - t[k])


def csv_columns(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) if r[k] not in ("",) else math.nan for r in rows]) for k in rows[0]}


def trace(fig, name):
    return next((d for d in fig["data"] if d.get("name") == name), None)


def synthetic(rh):
    rng = np.random.default_rng(7)
    n = 200000
    t = np.linspace(0, 100, n)
    d = 0.3 * np.sin(t * 1.3) + 0.05 * np.sin(t * 37) + 1e-3 * rng.standard_normal(n)
    d[50000:60000] = 0.048  # a constant stretch: one sample per column, not all of the ties
    d[120000:120010] = np.nan  # a gap
    d[150000] = -2.0  # a one-sample spike below everything
    k = rh.line_keep([d], 1000)
    check(len(k) < 4 * 1000 + 2 * len(crossings(t, d)) + 40, "line_keep: %d of %d samples kept (at most 4 per column + crossings)" % (len(k), n))
    check(np.nanmin(d[k]) == np.nanmin(d) and np.nanmax(d[k]) == np.nanmax(d), "line_keep: the global minimum and maximum are kept")
    edges = np.linspace(0, n, 1001).astype(int)
    kept = np.zeros(n, bool)
    kept[k] = True
    ok = True
    for a, b in zip(edges[:-1], edges[1:]):
        seg = d[a:b]
        if np.isfinite(seg).any():
            ks = seg[kept[a:b]]
            ok &= np.nanmin(ks) == np.nanmin(seg) and np.nanmax(ks) == np.nanmax(seg)
    check(ok, "line_keep: every pixel column keeps its minimum and maximum")
    full, drawn = crossings(t, d), crossings(t[k], d[k])
    check(len(full) > 50 and len(drawn) == len(full) and np.array_equal(full, drawn),
          "line_keep: %d crossings, the drawn line has %d at the same times" % (len(full), len(drawn)))
    check(np.isnan(d[k]).any(), "line_keep: the NaN gap is kept (the line is broken there)")
    short = rh.line_keep([d[:3000]], 1000)
    check(len(short) == 3000, "line_keep: a series with at most 4 samples per column is drawn whole")


def main(argv):
    if len(argv) != 2:
        print(__doc__)
        return 2
    adir, run = argv
    sys.path.insert(0, adir)
    import report_html as rh

    synthetic(rh)
    page = os.path.join(run, "report.html")
    size = os.path.getsize(page)
    check(size <= 5e6, "report.html is %.2f MB (at most 5 MB)" % (size / 1e6))
    with open(page, encoding="utf-8") as f:
        specs, plotly_js = rh.read_page_payload(f.read())
    check(plotly_js.lstrip().startswith("/**") and "plotly.js v" in plotly_js[:200], "the page carries plotly.js (%.1f MB inflated)" % (len(plotly_js) / 1e6))
    titled = {}
    for s in specs:
        titled[(s["layout"].get("title") or {}).get("text", "")] = s

    servo = sorted(d for d in os.listdir(os.path.join(run, "servo")) if os.path.exists(os.path.join(run, "servo", d, "steps.csv")))
    check(len(servo) == 6, "6 servo experiments in the run (%s)" % ", ".join(servo))
    for name in servo:
        d = os.path.join(run, "servo", name)
        full = csv_columns(os.path.join(d, "steps.csv"))
        with open(os.path.join(d, "summary.json")) as f:
            summ = json.load(f)["summary"]
        fig = next((s for t, s in titled.items() if t.split(":")[0] == name), None)
        check(fig is not None, "%s: its time plots are on the page" % name)
        if fig is None:
            continue
        dist = trace(fig, "signed distance to the cylinder (m)")
        pt, pd = np.array(dist["x"], float), np.array([math.nan if v is None else v for v in dist["y"]], float)
        fmin, pmin = np.nanmin(np.abs(full["cyl_distance"])), np.nanmin(np.abs(pd))
        check(abs(pmin - fmin) <= ROUND_Y * fmin and abs(fmin - summ["min_abs_distance"]) <= 1e-12 * max(1, fmin),
              "%s: plotted min |d| %.6g = steps.csv's %.6g = summary's %.6g" % (name, pmin, fmin, summ["min_abs_distance"]))
        fc, pc = crossings(full["t"], full["cyl_distance"]), crossings(pt, pd)
        check(len(pc) == len(fc) == summ["crossings"], "%s: %d crossings plotted, %d in steps.csv, %d in summary.json" % (name, len(pc), len(fc), summ["crossings"]))
        dt = float(np.median(np.diff(full["t"])))
        check(len(pc) == len(fc) and np.all(np.abs(pc - fc) <= dt) and
              all(abs(a - b) <= dt for a, b in zip(sorted(pc), sorted(summ.get("crossing_times", [])))),
              "%s: the plotted crossing times match steps.csv and summary.json within one step (%g s)" % (name, dt))
        check(len(fig["layout"].get("shapes", [])) == summ["crossings"], "%s: %d dashed crossing lines" % (name, len(fig["layout"].get("shapes", []))))
        sig = trace(fig, "σ_min(L)")
        smin = np.nanmin(np.abs(full["sigma_min"]))
        psmin = np.nanmin(np.array([math.nan if v is None else v for v in sig["y"]], float))
        check(abs(psmin - smin) <= ROUND_Y * smin and abs(smin - summ["min_sigma_min"]) <= 1e-12,
              "%s: plotted min σ_min %.6g = steps.csv's %.6g = summary's %.6g" % (name, psmin, smin, summ["min_sigma_min"]))
        path = next((t for t in titled.get("camera paths", {}).get("data", []) if t.get("name") == name), None)
        check(path is not None and np.allclose([path["x"][0], path["y"][0], path["z"][0]], [full["cx"][0], full["cy"][0], full["cz"][0]], atol=1e-4)
              and np.allclose([path["x"][-1], path["y"][-1], path["z"][-1]], [full["cx"][-1], full["cy"][-1], full["cz"][-1]], atol=1e-4),
              "%s: the 3-D camera path starts and ends where steps.csv does" % name)

    tdir = os.path.join(run, "temporal")
    for name in sorted(os.listdir(tdir)):
        d = os.path.join(tdir, name)
        if not os.path.exists(os.path.join(d, "temporal.csv")):
            continue
        full = csv_columns(os.path.join(d, "temporal.csv"))
        with open(os.path.join(d, "temporal_summary.json")) as f:
            summ = json.load(f)
        fig = next((s for t, s in titled.items() if t.startswith("trajectory '%s'" % name)), None)
        check(fig is not None, "temporal %s: its plot is on the page" % name)
        if fig is None:
            continue
        dist = trace(fig, "signed distance to the cylinder")
        pt, pd = np.array(dist["x"], float), np.array(dist["y"], float)
        fmin, pmin = np.nanmin(np.abs(full["cyl_distance"])), np.nanmin(np.abs(pd))
        check(abs(pmin - fmin) <= ROUND_Y * fmin, "temporal %s: plotted min |d| %.6g = temporal.csv's %.6g" % (name, pmin, fmin))
        fc, pc = crossings(full["t"], full["cyl_distance"]), crossings(pt, pd)
        check(len(pc) == len(fc) == len(summ["crossings"]) == len(fig["layout"]["shapes"]),
              "temporal %s: %d crossings plotted, %d in temporal.csv, %d in temporal_summary.json, %d dashed lines" % (
                  name, len(pc), len(fc), len(summ["crossings"]), len(fig["layout"]["shapes"])))
    print("FAILED: %d check(s)" % len(FAILS) if FAILS else "OK")
    return 1 if FAILS else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
