#!/usr/bin/env python3
"""Figures of one servo experiment, like the paper's Figs. 1-8: top view with the circumcircle (the cylinder
seen from above) and the start cross; image-plane trajectories with the references; feature errors;
classical velocities (-lambda L^+ e); the active-vision metric (or trace F) over time.

Usage: servo_figures.py DIR   (DIR holds steps.csv and scene.json written by `vsing servo`)

figures(steps, scene) draws the same five figures from memory (steps: the columns of steps.csv by name,
scene: the dict of scene.json) and returns them by name; vsing.plots.servo() calls it on a vsing.Trajectory.
The figures are made without pyplot, so drawing them leaves no open figure and needs no backend.
"""
import json
import os
import sys

import numpy as np
from matplotlib.figure import Figure

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # vsing_files beside this script
from vsing_files import open_input, save_figure  # noqa: E402

NAMES = ("top_view", "image", "errors", "v_classical", "metric")


def load_csv(path):
    with open_input(path) as f:
        header = f.readline().strip().split(",")
        data = np.loadtxt(f, delimiter=",", ndmin=2)
    return {h: data[:, i] for i, h in enumerate(header)}


def new_figure(figsize, right=0.97):
    # Fixed margins instead of tight_layout(): the figures have fixed sizes and labels, and tight_layout
    # draws each figure once more just to measure it (a third of the drawing time).
    fig = Figure(figsize=figsize, dpi=110)
    fig.subplots_adjust(left=0.13, right=right, bottom=0.13, top=0.91)
    return fig, fig.subplots()


def figures(s, sc):
    """The five figures of one servo run: {"top_view", "image", "errors", "v_classical", "metric"} -> Figure.
    s: per-step columns named as in steps.csv (t, cx, cy, x1, y1, ..., e_x1, ..., vc_x, ..., vc_norm,
    av_metric, trace_F, sigma_min); sc: scene.json (points, cylinder, start/desired centres, desired_xy, ...)."""
    figs = {}
    t = s["t"]
    pts = np.array(sc["points"])
    n = len(pts)
    title = sc.get("title", "")

    # Top view (world x-y): points, circumcircle, trajectory, start cross, desired/goal.
    fig, ax = new_figure((5.5, 5))
    if "cylinder" in sc:
        c = sc["cylinder"]["center"]
        r = sc["cylinder"]["radius"]
        a = np.linspace(0, 2 * np.pi, 361)
        ax.plot(c[0] + r * np.cos(a), c[1] + r * np.sin(a), "b-", lw=1, label="singularity cylinder")
    ax.plot(pts[:, 0], pts[:, 1], "ko", ms=4, label="object points")
    ax.plot(s["cx"], s["cy"], "k.-", ms=2, lw=0.6, label="camera centre")
    ax.plot([sc["start_centre"][0]], [sc["start_centre"][1]], "kx", ms=10, mew=2, label="start")
    if "desired_centre" in sc:
        ax.plot([sc["desired_centre"][0]], [sc["desired_centre"][1]], "r+", ms=10, mew=2, label="desired pose")
    if "goal" in sc:
        ax.plot([sc["goal"][0]], [sc["goal"][1]], "g^", ms=7, label="position goal")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title, fontsize=8)
    ax.legend(fontsize=7, loc="best")
    figs["top_view"] = fig

    # Image plane (normalized coordinates, y down).
    fig, ax = new_figure((5.5, 4.5))
    dx = sc["desired_xy"]
    for i in range(n):
        ax.plot(s["x%d" % (i + 1)], s["y%d" % (i + 1)], "k-", lw=0.8)
        ax.plot([s["x%d" % (i + 1)][0]], [s["y%d" % (i + 1)][0]], "kx", ms=6)
        ax.plot([dx[2 * i]], [dx[2 * i + 1]], "r+", ms=12, mew=2)
    if "camera" in sc:
        k = sc["camera"]
        x0, x1 = -k["u0"] / k["fx"], (k["width"] - k["u0"]) / k["fx"]
        y0, y1 = -k["v0"] / k["fy"], (k["height"] - k["v0"]) / k["fy"]
        ax.plot([x0, x1, x1, x0, x0], [y0, y0, y1, y1, y0], "b--", lw=0.8, label="image border")
        ax.legend(fontsize=7)
    ax.invert_yaxis()
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_title("image points (black) and references (red)", fontsize=8)
    figs["image"] = fig

    # Feature errors.
    fig, ax = new_figure((6, 3.5))
    for i in range(n):
        ax.plot(t, s["e_x%d" % (i + 1)], label="e_x%d" % (i + 1))
        ax.plot(t, s["e_y%d" % (i + 1)], label="e_y%d" % (i + 1))
    ax.set_xlabel("t (s)")
    ax.set_ylabel("p - p*")
    ax.legend(fontsize=7, ncol=3)
    ax.grid(alpha=0.3)
    figs["errors"] = fig

    # Classical velocities.
    fig, ax = new_figure((6, 3.5))
    for key, lab in [("vc_x", "vx"), ("vc_y", "vy"), ("vc_z", "vz"), ("vc_wx", "wx"), ("vc_wy", "wy"), ("vc_wz", "wz")]:
        ax.plot(t, s[key], label=lab, lw=0.9)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("-lambda L+ e (m/s, rad/s)")
    ax.set_title("classical velocity (not applied), peak |v| = %.3g" % np.max(s["vc_norm"]), fontsize=8)
    ax.legend(fontsize=7, ncol=3)
    ax.grid(alpha=0.3)
    figs["v_classical"] = fig

    # Metric over time: the task's metric when active vision is on, trace F otherwise; and sigma_min.
    fig, ax = new_figure((6, 3.5), right=0.87)
    if "metric" in sc and np.isfinite(s["av_metric"]).any():
        ax.plot(t, s["av_metric"], "k-", label="active-vision metric (%s)" % sc["metric"])
    else:
        ax.plot(t, s["trace_F"], "k-", label="trace F")
    ax.set_xlabel("t (s)")
    ax.legend(fontsize=7, loc="upper left")
    ax2 = ax.twinx()
    ax2.plot(t, s["sigma_min"], "b-", lw=0.8, label="sigma_min(L)")
    ax2.set_ylabel("sigma_min(L)", color="b")
    ax.grid(alpha=0.3)
    figs["metric"] = fig
    return figs


def main(argv):
    if len(argv) != 1:
        sys.stderr.write(__doc__)
        return 2
    d = argv[0]
    s = load_csv(os.path.join(d, "steps.csv"))
    with open_input(os.path.join(d, "scene.json")) as f:
        sc = json.load(f)
    for name, fig in figures(s, sc).items():
        save_figure(fig, os.path.join(d, name + ".png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
