#!/usr/bin/env python3
"""Figures of one servo experiment, like the paper's Figs. 1-8: the view down the singularity cylinder's axis
(where it is a circle; world x-y for a horizontal plane, and with the isolated singular centres for n >= 4),
with the path, its crossings, the start cross and the desired pose; image-plane trajectories with the references; feature errors;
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
from top_view import cylinder_circle, project, top_view_frame  # noqa: E402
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
    fig.subplots_adjust(left=0.13, right=right, bottom=0.13, top=0.86)  # room for a two-line title
    return fig, fig.subplots()


def crossing_steps(s):
    """Indices k where the camera crosses the cylinder between logged steps k and k + 1: the side changes,
    inside being a signed distance < 0 (the rule of the servo's events, vsing/servo/events.cpp, whose count is
    the summary's crossings)."""
    if "cyl_distance" not in s:
        return np.zeros(0, int)
    d = np.asarray(s["cyl_distance"], float)
    ok = np.isfinite(d)
    inside = d < 0
    return np.flatnonzero((inside[1:] != inside[:-1]) & ok[1:] & ok[:-1])


def title_lines(*parts):
    """Joins the non-empty title parts on separate lines (a long title is wrapped, not clipped)."""
    import textwrap
    out = []
    for p in parts:
        if p:
            out.extend(textwrap.wrap(p, 70))
    return "\n".join(out)


def figures(s, sc):
    """The five figures of one servo run: {"top_view", "image", "errors", "v_classical", "metric"} -> Figure.
    s: per-step columns named as in steps.csv (t, cx, cy, x1, y1, ..., e_x1, ..., vc_x, ..., vc_norm,
    av_metric, trace_F, sigma_min, cyl_distance); sc: scene.json (points, cylinder, start/desired centres,
    desired_xy, singular_centres for n >= 4, ...)."""
    figs = {}
    t = s["t"]
    pts = np.array(sc["points"])
    n = len(pts)
    title = sc.get("title", "")

    # Top view: looking down the singularity cylinder's axis, where it is a circle (three points), or down
    # world z with the isolated singular centres (n >= 4, when the scene lists them). Every position is
    # projected into the same frame, so the path meets the circle exactly where its distance to the cylinder
    # changes sign (the summary's crossings, marked).
    fig, ax = new_figure((5.5, 5.2))
    frame = top_view_frame(sc.get("cylinder"), bool(sc.get("singular_centres")))

    def proj(p):
        return project(frame, p)

    if "cylinder" in sc:
        ax.plot(*cylinder_circle(frame, sc["cylinder"]), "b-", lw=1, label="singularity cylinder")
    for k, c in enumerate(sc.get("singular_centres", [])):
        u, w = proj(c)
        ax.plot(u, w, "b*", ms=10, label="isolated singular centre" if k == 0 else None)
    u, w = proj(pts)
    ax.plot(u, w, "ko", ms=4, label="object points")
    path = np.column_stack([s["cx"], s["cy"], s["cz"]])
    pu, pw = proj(path)
    ax.plot(pu, pw, "k.-", ms=2, lw=0.6, label="camera centre")
    k = crossing_steps(s)
    if len(k):
        # The crossing between steps k and k + 1, where the signed distance is zero (linear in between).
        d = s["cyl_distance"]
        f = d[k] / (d[k] - d[k + 1])
        cu, cw = pu[k] + f * (pu[k + 1] - pu[k]), pw[k] + f * (pw[k + 1] - pw[k])
        ax.plot(cu, cw, "mX", ms=8, ls="none", label="crossing (%d)" % len(k))
    u, w = proj(sc["start_centre"])
    ax.plot(u, w, "kx", ms=10, mew=2, label="start")
    if "desired_centre" in sc:
        u, w = proj(sc["desired_centre"])
        ax.plot(u, w, "r+", ms=10, mew=2, label="desired pose")
    if "goal" in sc:
        u, w = proj(sc["goal"])
        ax.plot(u, w, "g^", ms=7, label="position goal")
    ax.set_aspect("equal")
    ax.set_xlabel(frame["xlabel"])
    ax.set_ylabel(frame["ylabel"])
    ax.set_title(title_lines(title, frame["title"]), fontsize=8)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=3)  # below: never over the path
    fig.subplots_adjust(bottom=0.27)
    figs["top_view"] = fig

    # Image plane (normalized coordinates, y down).
    fig, ax = new_figure((5.5, 4.5))
    dx = sc["desired_xy"]
    for i in range(n):
        first = i == 0
        ax.plot(s["x%d" % (i + 1)], s["y%d" % (i + 1)], "k-", lw=0.8, label="image trajectories" if first else None)
        ax.plot([s["x%d" % (i + 1)][0]], [s["y%d" % (i + 1)][0]], "kx", ms=6, label="start image" if first else None)
        ax.plot([dx[2 * i]], [dx[2 * i + 1]], "r+", ms=12, mew=2, label="desired image (reference)" if first else None)
    if "camera" in sc:
        k = sc["camera"]
        x0, x1 = -k["u0"] / k["fx"], (k["width"] - k["u0"]) / k["fx"]
        y0, y1 = -k["v0"] / k["fy"], (k["height"] - k["v0"]) / k["fy"]
        ax.plot([x0, x1, x1, x0, x0], [y0, y0, y1, y1, y0], "b--", lw=0.8, label="image border")
    ax.legend(fontsize=7)
    ax.invert_yaxis()
    ax.set_xlabel("x = X/Z (normalized image units)")
    ax.set_ylabel("y = Y/Z (normalized image units, down)")
    ax.set_title(title_lines(title, "image points and their references"), fontsize=8)
    figs["image"] = fig

    # Feature errors.
    fig, ax = new_figure((6, 3.5))
    for i in range(n):
        ax.plot(t, s["e_x%d" % (i + 1)], label="e_x%d" % (i + 1))
        ax.plot(t, s["e_y%d" % (i + 1)], label="e_y%d" % (i + 1))
    ax.set_xlabel("t (s)")
    ax.set_ylabel("p − p* (normalized image units)")
    ax.set_title(title_lines(title, "feature errors"), fontsize=8)
    ax.legend(fontsize=7, ncol=3)
    ax.grid(alpha=0.3)
    figs["errors"] = fig

    # Classical velocities.
    fig, ax = new_figure((6, 3.5))
    for key, lab in [("vc_x", "vx"), ("vc_y", "vy"), ("vc_z", "vz"), ("vc_wx", "wx"), ("vc_wy", "wy"), ("vc_wz", "wz")]:
        ax.plot(t, s[key], label=lab, lw=0.9)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("−λ L⁺ e (m/s, rad/s)")
    ax.set_title(title_lines(title, "classical velocity (not applied), peak ‖v‖ = %.3g" % np.max(s["vc_norm"])), fontsize=8)
    ax.legend(fontsize=7, ncol=3)
    ax.grid(alpha=0.3)
    figs["v_classical"] = fig

    # Metric over time: the task's metric when active vision is on, trace F otherwise; and sigma_min.
    fig, ax = new_figure((6, 3.5), right=0.87)
    fig.subplots_adjust(left=0.16)  # room for the tick labels of small metrics
    if "metric" in sc and np.isfinite(s["av_metric"]).any():
        ax.plot(t, s["av_metric"], "k-", label="active-vision metric m(F) (%s)" % sc["metric"])
        ax.set_ylabel("m(F)")
    else:
        ax.plot(t, s["trace_F"], "k-", label="trace F")
        ax.set_ylabel("trace F")
    ax.set_xlabel("t (s)")
    ax2 = ax.twinx()
    ax2.plot(t, s["sigma_min"], "b-", lw=0.8, label="σ_min(L) (right axis)")
    ax2.set_ylabel("σ_min(L)", color="b")
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, fontsize=7, loc="upper left")
    ax.set_title(title_lines(title, "information metric and σ_min(L)"), fontsize=8)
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
