#!/usr/bin/env python3
"""Figures of a vsing validation campaign: start positions coloured by outcome over the circumcircle,
distributions of the peaks and minima per controller, and the pose-estimation check against the
Cramer-Rao bound. Usage: validate_plots.py DIR (DIR holds runs.csv, campaign.json, pose_check.csv)."""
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
from vsing_files import open_input, save_figure  # noqa: E402

COLOURS = {"desired": "tab:green", "other_solution": "tab:orange", "not_converged": "tab:gray",
           "behind_camera": "tab:red"}


def read_csv(path):
    with open_input(path, newline="") as f:
        return list(csv.DictReader(f))


def outcomes_by_start(d, camp, runs):
    names = [c["name"] for c in camp["controllers"]]
    n = len(names)
    cols = min(4, n)
    rows = int(math.ceil(n / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(3.6 * cols, 3.6 * rows), squeeze=False)
    cyl = camp["cylinder"]
    cx, cy, r = cyl["center"][0], cyl["center"][1], cyl["radius"]
    t = np.linspace(0, 2 * np.pi, 200)
    des = camp["desired_centre"]
    for k, name in enumerate(names):
        ax = axes[k // cols][k % cols]
        ax.plot(cx + r * np.cos(t), cy + r * np.sin(t), "k-", lw=1, label="cylinder (circumcircle)")
        pts = np.array(camp["points"])
        ax.plot(pts[:, 0], pts[:, 1], "k^", ms=5)
        sel = [row for row in runs if row["controller"] == name]
        for oc, colour in COLOURS.items():
            xs = [float(row["cx"]) for row in sel if row["outcome"] == oc]
            ys = [float(row["cy"]) for row in sel if row["outcome"] == oc]
            if xs:
                ax.scatter(xs, ys, s=14, c=colour, label="reached " + oc if oc in ("desired", "other_solution") else oc)
        xs = [float(row["cx"]) for row in sel if int(row["crossings"]) > 0]
        ys = [float(row["cy"]) for row in sel if int(row["crossings"]) > 0]
        if xs:
            ax.scatter(xs, ys, s=40, facecolors="none", edgecolors="k", lw=0.7, label="crossed the cylinder")
        ax.plot(des[0], des[1], "b*", ms=10, label="desired pose")
        ax.set_aspect("equal")
        ax.set_title(name, fontsize=9)
        ax.tick_params(labelsize=7)
        if k == 0:
            ax.legend(fontsize=6, loc="upper right")
    for k in range(n, rows * cols):
        axes[k // cols][k % cols].axis("off")
    fig.suptitle("start positions (top view, x-y) by outcome", fontsize=10)
    # fixed margins: tight_layout() would draw the figure once more just to measure it
    fig.subplots_adjust(left=0.05, right=0.98, bottom=0.06, top=0.9, wspace=0.25, hspace=0.25)
    save_figure(fig, os.path.join(d, "outcomes_by_start.png"), dpi=110)
    plt.close(fig)


def distributions(d, camp, runs):
    names = [c["name"] for c in camp["controllers"]]
    keys = [("peak_v_classical", True, "peak |v_classical|"), ("peak_v", True, "peak |v|"),
            ("min_abs_distance", True, "min |distance to cylinder| (m)"), ("min_sigma_min", True, "min sigma_min(L)")]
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


def pose_check(d):
    path = os.path.join(d, "pose_check.csv")
    if not os.path.exists(path):
        return
    rows = read_csv(path)
    if not rows:
        return
    dist = np.array([abs(float(r["distance"])) for r in rows])
    ratio = np.array([float(r["trace_ratio"]) for r in rows])
    conv = np.array([float(r["converged"]) / max(1.0, float(r["samples"])) for r in rows])
    fig, ax = plt.subplots(figsize=(5.5, 4))
    sc = ax.scatter(np.maximum(dist, 1e-6), np.maximum(ratio, 1e-6), c=conv, cmap="viridis", vmin=0, vmax=1, s=16)
    ax.axhspan(0.8, 1.25, color="tab:green", alpha=0.15, label="bound holds (0.8-1.25)")
    ax.axhline(1.0, color="k", lw=0.8)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("|distance to the cylinder| (m)")
    ax.set_ylabel("tr(MSE) / tr(F^-1)")
    fig.colorbar(sc, ax=ax, label="fraction of Gauss-Newton estimates converged")
    ax.legend(fontsize=7)
    ax.set_title("pose estimation vs the Cramer-Rao bound", fontsize=9)
    # fixed margins: tight_layout() would draw the figure once more just to measure it
    fig.subplots_adjust(left=0.14, right=0.97, bottom=0.13, top=0.91)
    save_figure(fig, os.path.join(d, "pose_check.png"), dpi=110)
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
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
