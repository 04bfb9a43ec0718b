#!/usr/bin/env python3
"""Figures of a vsing validation campaign: start positions coloured by outcome over the circumcircle,
distributions of the peaks and minima per controller, the pose-estimation check against the
Cramer-Rao bound, the frontier bisections (frontier.json with search: bisect: every probe's rates against
the axis) and the searches (search.csv: the explored points, coloured by avoidance, the best one marked).
Usage: validate_plots.py DIR (DIR holds runs.csv, campaign.json, pose_check.csv, frontier.json, search.csv)."""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # vsing_files beside this script
from top_view import cylinder_circle, project, top_view_frame  # noqa: E402
from vsing_files import open_input, save_figure  # noqa: E402

COLOURS = {"desired": "tab:green", "other_solution": "tab:orange", "not_converged": "tab:gray",
           "behind_camera": "tab:red"}


def read_csv(path):
    with open_input(path, newline="") as f:
        return list(csv.DictReader(f))


def outcomes_by_start(d, camp, runs):
    names = [c["name"] for c in camp["controllers"]]
    n = len(names)
    if n == 0:  # every controller entry is a grid or a search: grid_plots.py / the frontier figures draw them
        return
    cols = min(4, n)
    rows = int(math.ceil(n / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(3.6 * cols, 3.6 * rows), squeeze=False)
    cyl = camp.get("cylinder")  # three points; n >= 4: the isolated centres (campaign.json's singular_centres)
    centres = np.array(camp.get("singular_centres", []), float).reshape(-1, 3)
    # The view down the cylinder's axis (world x-y for a horizontal plane of points): there the cylinder is
    # the circle drawn, whatever the tilt of the points' plane (analysis/top_view.py). Without: world x-y.
    frame = top_view_frame(cyl, singular_centres=len(centres) > 0)
    circle = cylinder_circle(frame, cyl, 200) if cyl else None
    near = "crossed the cylinder" if cyl else "came within the near-miss radius of a centre"
    des = project(frame, camp["desired_centre"])
    pts = project(frame, np.array(camp["points"]))

    def starts(rows):
        if not rows:
            return np.zeros(0), np.zeros(0)
        return project(frame, np.array([[float(row[k]) for k in ("cx", "cy", "cz")] for row in rows]))

    for k, name in enumerate(names):
        ax = axes[k // cols][k % cols]
        if circle is not None:
            ax.plot(*circle, "k-", lw=1, label="singularity cylinder")
        if len(centres):
            ax.plot(*project(frame, centres), "rx", ms=7, mew=1.5, label="singular centres")
        ax.plot(*pts, "k^", ms=5, label="object points")
        sel = [row for row in runs if row["controller"] == name]
        for oc, colour in COLOURS.items():
            xs, ys = starts([row for row in sel if row["outcome"] == oc])
            if len(xs):
                ax.scatter(xs, ys, s=14, c=colour, label="reached " + oc if oc in ("desired", "other_solution") else oc)
        xs, ys = starts([row for row in sel if int(row["crossings"]) > 0])
        if len(xs):
            ax.scatter(xs, ys, s=40, facecolors="none", edgecolors="k", lw=0.7, label=near)
        ax.plot(*des, "b*", ms=10, label="desired pose")
        ax.set_aspect("equal")
        ax.set_title(name, fontsize=9)
        ax.set_xlabel(frame["xlabel"], fontsize=7)
        ax.set_ylabel(frame["ylabel"], fontsize=7)
        ax.tick_params(labelsize=7)
        if k == 0:
            ax.legend(fontsize=6, loc="upper right")
    for k in range(n, rows * cols):
        axes[k // cols][k % cols].axis("off")
    fig.suptitle("start positions by outcome: " + frame["title"], fontsize=10)
    # fixed margins: tight_layout() would draw the figure once more just to measure it
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.09, top=0.9, wspace=0.3, hspace=0.35)
    save_figure(fig, os.path.join(d, "outcomes_by_start.png"), dpi=110)
    plt.close(fig)


def distributions(d, camp, runs):
    names = [c["name"] for c in camp["controllers"]]
    if not names:
        return
    keys = [("peak_v_classical", True, "peak |v_classical|"), ("peak_v", True, "peak |v|"),
            ("min_abs_distance", True, "closest approach to the singular set (m)"), ("min_sigma_min", True, "min sigma_min(L)")]
    fig, axes = plt.subplots(1, 4, figsize=(16, 3.6))
    for ax, (key, logx, label) in zip(axes, keys):
        allv = [float(r[key]) for r in runs if float(r[key]) > 0]
        if not allv:
            continue
        lo, hi = min(allv), max(allv)
        bins = np.geomspace(lo, hi * 1.0001, 30) if logx and hi > lo else 30
        for name in names:
            v = [float(r[key]) for r in runs if r["controller"] == name and float(r[key]) > 0]
            if v:
                ax.hist(v, bins=bins, histtype="step", lw=1.2, label=name)
        if logx:
            ax.set_xscale("log")
        ax.set_xlabel(label, fontsize=8)
        ax.tick_params(labelsize=7)
    axes[0].set_ylabel("runs", fontsize=8)
    axes[0].legend(fontsize=6)
    # fixed margins: tight_layout() would draw the figure once more just to measure it
    fig.subplots_adjust(left=0.04, right=0.99, bottom=0.16, top=0.95, wspace=0.2)
    save_figure(fig, os.path.join(d, "distributions.png"), dpi=110)
    plt.close(fig)


VERDICT_COLOURS = {"consistent": "tab:green", "above": "tab:red", "below": "tab:blue", "undefined": "tab:gray"}
VERDICT_LABELS = {"consistent": "consistent with the bound", "above": "above the bound (not efficient)",
                  "below": "below the bound", "undefined": "undefined"}


def pose_check(d):
    path = os.path.join(d, "pose_check.csv")
    if not os.path.exists(path):
        return
    rows = read_csv(path)
    if not rows:
        return
    dist = np.maximum(np.array([abs(float(r["distance"])) for r in rows]), 1e-6)
    ratio = np.maximum(np.array([float(r["trace_ratio"]) for r in rows]), 1e-6)
    lo = np.maximum(np.array([float(r["ratio_lo"]) for r in rows]), 1e-6)
    hi = np.maximum(np.array([float(r["ratio_hi"]) for r in rows]), 1e-6)
    ratio_all = np.maximum(np.array([float(r["trace_ratio_all"]) for r in rows]), 1e-6)
    verdict = np.array([r["verdict"] for r in rows])
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for v, colour in VERDICT_COLOURS.items():
        m = verdict == v
        if not m.any():
            continue
        # each point's 95 % interval of the true ratio for its number of estimates
        ax.errorbar(dist[m], ratio[m], yerr=[ratio[m] - np.minimum(lo[m], ratio[m]), np.maximum(hi[m], ratio[m]) - ratio[m]],
                    fmt="o", ms=3.5, lw=0.7, color=colour, label="%s (%d)" % (VERDICT_LABELS[v], m.sum()))
    ax.scatter(dist, ratio_all, s=14, facecolors="none", edgecolors="k", lw=0.5, label="with the non-converged runs")
    ax.axhline(1.0, color="k", lw=0.8)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("|distance to the singular set| (m)")
    ax.set_ylabel("tr(MSE) / tr(F^-1), 95 % interval")
    ax.legend(fontsize=6)
    ax.set_title("pose estimation vs the Cramer-Rao bound", fontsize=9)
    # fixed margins: tight_layout() would draw the figure once more just to measure it
    fig.subplots_adjust(left=0.14, right=0.97, bottom=0.13, top=0.91)
    save_figure(fig, os.path.join(d, "pose_check.png"), dpi=110)
    plt.close(fig)


def frontier_bisection(d):
    path = os.path.join(d, "frontier.json")
    if not os.path.exists(path):
        return
    with open_input(path) as f:
        fr = json.load(f)
    if fr.get("search") != "bisect" or not fr.get("rows"):
        return
    rows = fr["rows"]
    n = len(rows)
    cols = min(4, n)
    nr = int(math.ceil(n / cols))
    fig, axes = plt.subplots(nr, cols, figsize=(3.8 * cols, 2.9 * nr), squeeze=False)
    for k, row in enumerate(rows):
        ax = axes[k // cols][k % cols]
        x = np.array([p["value"] for p in row["probes"]])
        for key, colour, label in (("avoidance", "tab:blue", "avoidance"), ("success", "tab:green", "success")):
            v = np.array([p[key]["value"] for p in row["probes"]])
            lo = np.array([p[key]["ci95"][0] for p in row["probes"]])
            hi = np.array([p[key]["ci95"][1] for p in row["probes"]])
            ax.errorbar(x, v, yerr=[v - lo, hi - v], fmt="o-", ms=3, lw=1, color=colour, capsize=2, label=label)
        ax.axhline(fr["min_avoidance"], color="tab:blue", lw=0.6, ls=":")
        ax.axhline(fr["min_success"], color="tab:green", lw=0.6, ls=":")
        if row.get("below") is not None and row.get("above") is not None:
            ax.axvspan(row["below"], row["above"], color="tab:red", alpha=0.25, label="bracket")
        ax.set_xscale("log")
        ax.set_ylim(-0.03, 1.03)
        others = "".join(" %s=%s" % (k.split(".")[-1], v) for k, v in sorted(row.get("other_axes", {}).items()))
        title = row["combination"] + others + ("" if row.get("monotone", True) else " (not monotone)")
        ax.set_title(title, fontsize=8)
        ax.tick_params(labelsize=7)
        if k == 0:
            ax.legend(fontsize=6, loc="lower right")
            ax.set_ylabel("rate (Wilson 95 %)", fontsize=7)
        if k // cols == nr - 1:
            ax.set_xlabel(fr["axis"], fontsize=7)
    for k in range(n, nr * cols):
        axes[k // cols][k % cols].axis("off")
    fig.suptitle("frontier bisection: rates of every probe against %s" % fr["axis"], fontsize=10)
    h = 2.9 * nr  # fixed margins in inches: a tall figure keeps a thin title band
    fig.subplots_adjust(left=0.06, right=0.98, bottom=0.5 / h, top=1 - 0.7 / h, wspace=0.25, hspace=0.45)
    save_figure(fig, os.path.join(d, "frontier.png"), dpi=100)
    plt.close(fig)


def search_points(d):
    path = os.path.join(d, "search.csv")
    if not os.path.exists(path):
        return
    rows = read_csv(path)
    if not rows:
        return
    fixed = {"search", "index", "phase", "runs", "success", "success_lo", "success_hi", "avoidance", "avoidance_lo",
             "avoidance_hi", "median_min_distance", "worst_min_distance", "median_peak_v_classical",
             "max_peak_v_classical", "clearance", "surrogate", "meets", "best"}
    keys = [k for k in rows[0].keys() if k not in fixed]
    names = []
    for r in rows:
        if r["search"] not in names:
            names.append(r["search"])
    pairs = [(keys[i], keys[j]) for i in range(len(keys)) for j in range(i + 1, len(keys))] or [(keys[0], None)]
    fig, axes = plt.subplots(len(names), len(pairs), figsize=(3.9 * len(pairs), 3.4 * len(names)), squeeze=False)
    for a, name in enumerate(names):
        sel = [r for r in rows if r["search"] == name]
        for b, (kx, ky) in enumerate(pairs):
            ax = axes[a][b]
            pts = [r for r in sel if r[kx] != "" and (ky is None or r[ky] != "")]
            if not pts:
                ax.axis("off")
                continue
            x = np.array([float(r[kx]) for r in pts])
            y = np.array([float(r[ky]) for r in pts]) if ky else np.array([float(r["surrogate"]) for r in pts])
            c = np.array([float(r["avoidance"]) for r in pts])
            meets = np.array([r["meets"] == "1" for r in pts])
            sc = ax.scatter(x[meets], y[meets], c=c[meets], cmap="viridis", vmin=0, vmax=1, s=16, marker="o",
                            label="meets subject_to")
            ax.scatter(x[~meets], y[~meets], c=c[~meets], cmap="viridis", vmin=0, vmax=1, s=16, marker="x",
                       label="misses subject_to")
            best = [r for r in pts if r["best"] == "1"]
            if best:
                ax.plot(float(best[0][kx]), float(best[0][ky]) if ky else float(best[0]["surrogate"]), "r*", ms=14,
                        mfc="none", label="best")
            ax.set_xscale("log")
            if ky:
                ax.set_yscale("log")
            ax.set_xlabel(kx, fontsize=7)
            ax.set_ylabel(ky or "surrogate", fontsize=7)
            ax.tick_params(labelsize=6)
            ax.set_title(name, fontsize=8)
            if a == 0 and b == 0:
                ax.legend(fontsize=6)
        fig.colorbar(sc, ax=axes[a][-1], label="avoidance")
    fig.suptitle("searches: the evaluated points (colour: avoidance rate)", fontsize=10)
    fig.subplots_adjust(left=0.07, right=0.93, bottom=0.08, top=0.92, wspace=0.35, hspace=0.45)
    save_figure(fig, os.path.join(d, "search.png"), dpi=100)
    plt.close(fig)


def main(argv):
    if len(argv) != 1:
        sys.stderr.write(__doc__ + "\n")
        return 2
    d = argv[0]
    with open_input(os.path.join(d, "campaign.json")) as f:
        camp = json.load(f)
    runs = read_csv(os.path.join(d, "runs.csv"))
    outcomes_by_start(d, camp, runs)
    distributions(d, camp, runs)
    pose_check(d)
    frontier_bisection(d)
    search_points(d)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
