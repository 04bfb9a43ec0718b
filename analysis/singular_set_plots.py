#!/usr/bin/env python3
"""Figures of the singular set of n object points (`vsing singular-set`'s singular_set.json).

usage: singular_set_plots.py DIR POINTS_CSV   (DIR holds singular_set.json; POINTS_CSV the X,Y,Z object points;
       writes DIR/singular_set_3d.png)

figures(points, report, profiles=None) draws, from in-memory data (the notebooks call it through
vsing.plots.singular_set):
- "singular_set_3d": the object points and their hull edges, every singular centre (filled: admissible, some
  orientation sees every point in front; open: not), the centre O of their sphere and the segment joining
  each centre to its mirror partner 2O - C;
- "singular_profile" (when profiles are given): sigma_min / sigma_max of L against the distance from each
  centre along a line through it, one curve per centre: {label: (s (K,), ratio (K,))}, on a log scale.
"""
import json
import os
import sys

import numpy as np
from matplotlib.figure import Figure

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # vsing_files beside this script
from vsing_files import open_input, save_figure  # noqa: E402


def figures(points, report, profiles=None):
    """{name: Figure}; points (n, 3), report the dict of singular_set.json."""
    pts = np.asarray(points, float).reshape(-1, 3)
    centres = report.get("centres", [])
    figs = {}
    fig = Figure(figsize=(6.4, 5.2), dpi=100)
    ax = fig.add_subplot(projection="3d")
    ax.scatter(pts[:, 0], pts[:, 1], pts[:, 2], color="black", s=30, label="object points")
    for i in range(len(pts)):
        for j in range(i + 1, len(pts)):
            ax.plot(*zip(pts[i], pts[j]), color="0.6", lw=0.8)
    o = report.get("sphere_centre")
    if o is not None:
        ax.scatter([o[0]], [o[1]], [o[2]], marker="x", color="tab:blue", s=40, label="sphere centre O")
    for k, c in enumerate(centres):
        p = np.asarray(c["position"], float)
        adm = bool(c.get("admissible"))
        ax.scatter([p[0]], [p[1]], [p[2]], s=60, marker="o", edgecolors="tab:red",
                   facecolors="tab:red" if adm else "none",
                   label=("admissible singular centre" if adm else "inadmissible singular centre")
                   if k == next(i for i, cc in enumerate(centres) if bool(cc.get("admissible")) == adm) else None)
        pair = c.get("pair", -1)
        if pair is not None and pair > k:
            q = np.asarray(centres[pair]["position"], float)
            ax.plot(*zip(p, q), color="tab:red", lw=0.6, ls=":")
    every = np.vstack([pts] + [np.asarray(c["position"], float).reshape(1, 3) for c in centres])
    ax.set_box_aspect(np.maximum(np.ptp(every, axis=0), 1e-3 * np.ptp(every)))  # metres the same on every axis
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.set_title("%d singular camera centres (%s)" % (len(centres),
                 "certified" if report.get("certified") else "not certified"))
    ax.legend(loc="upper left", fontsize=8)
    figs["singular_set_3d"] = fig
    if profiles:
        fig = Figure(figsize=(6.4, 3.8), dpi=100)
        ax = fig.add_subplot()
        for label, (s, ratio) in profiles.items():
            ax.semilogy(np.asarray(s, float), np.asarray(ratio, float), label=label)
        ax.set_xlabel("signed distance from the singular centre along the line (m)")
        ax.set_ylabel("σ_min(L) / σ_max(L)")
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=8)
        fig.subplots_adjust(left=0.13, right=0.97, bottom=0.14, top=0.95)
        figs["singular_profile"] = fig
    return figs


def main(argv):
    if len(argv) != 2:
        sys.stderr.write(__doc__)
        return 2
    d, points_csv = argv
    with open_input(os.path.join(d, "singular_set.json")) as fh:
        rep = json.load(fh)
    with open_input(points_csv) as fh:
        pts = np.loadtxt(fh, delimiter=",", skiprows=1, ndmin=2)
    for name, fig in figures(pts, rep).items():
        save_figure(fig, os.path.join(d, name + ".png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
