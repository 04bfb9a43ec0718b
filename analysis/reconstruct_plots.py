#!/usr/bin/env python3
"""Pictures of a `vsing cylinder` result directory: cylinder_top.png (samples projected along the axis, the
fitted circle, the analytic circumcircle) and cylinder_3d.png (samples and the fitted cylinder).

Usage: reconstruct_plots.py DIR   (DIR holds report.json and samples.csv)

figures(report, xyz, dist) draws both from memory (report: the dict of report.json, xyz: (M, 3) singular
samples, dist: (M,) their signed distance to the fitted cylinder) and returns {"cylinder_top",
"cylinder_3d"} -> Figure (empty without a cylinder); vsing.plots.cylinder() calls it on a vsing.Reconstruction.
"""
import json
import os
import sys

import numpy as np
from matplotlib.figure import Figure

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # vsing_files beside this script
from vsing_files import open_input, save_figure  # noqa: E402


def frame(axis):
    a = np.asarray(axis, float)
    a /= np.linalg.norm(a)
    # u: world x projected on the plane normal to the axis (world y when x is nearly along the axis), so a
    # vertical axis gives the usual x-y top view.
    t = np.array([1.0, 0, 0]) if abs(a[0]) < 0.9 else np.array([0, 1.0, 0])
    u = t - (t @ a) * a
    u /= np.linalg.norm(u)
    return a, u, np.cross(a, u)


def figures(rep, xyz, dist):
    """{"cylinder_top", "cylinder_3d"} -> Figure; {} when the report has neither a fitted nor an analytic cylinder."""
    xyz = np.asarray(xyz, float).reshape(-1, 3)
    dist = np.asarray(dist, float).reshape(-1)
    fit = rep["result"].get("cylinder")
    ana = rep.get("analytic")
    ref = ana or fit
    if ref is None:
        return {}
    a, u, v = frame(ref["axis_direction"])
    o = np.asarray(ref["axis_point"], float)
    P = xyz - o
    pu, pv = P @ u, P @ v

    figs = {}
    fig = Figure(figsize=(6.4, 6), dpi=110)
    ax = fig.subplots()
    sc = ax.scatter(pu, pv, c=dist, s=4, cmap="coolwarm", label="singular samples")
    if len(xyz):
        fig.colorbar(sc, ax=ax, label="signed distance to the fitted cylinder (m)")
    th = np.linspace(0, 2 * np.pi, 400)
    for cyl, style, name in ((fit, "k-", "fitted (%s)" % rep["result"]["fit"]), (ana, "g--", "analytic circumcircle")):
        if cyl is None:
            continue
        c = np.asarray(cyl["axis_point"], float) - o
        ax.plot(c @ u + cyl["radius"] * np.cos(th), c @ v + cyl["radius"] * np.sin(th), style, lw=1.2, label=name)
    pts = np.asarray(rep.get("object_points", []), float).reshape(-1, 3)
    if len(pts):
        ax.plot((pts - o) @ u, (pts - o) @ v, "k^", ms=7, label="object points")
    ax.set_aspect("equal")
    ax.set_xlabel("u (m): world x projected on the plane normal to the axis")
    ax.set_ylabel("v (m) = axis × u")
    title = "singular samples, top view (%d)" % len(pu)
    if "vs_analytic" in rep["result"]:
        e = rep["result"]["vs_analytic"]
        title += "\nradius err %.2e rel, axis %.2e°, offset %.2e" % (e["radius_error_rel"], e["axis_angle_deg"], e["axis_offset"])
    ax.set_title(title, fontsize=9)
    ax.legend(loc="upper right", fontsize=7)
    fig.tight_layout()
    figs["cylinder_top"] = fig

    fig = Figure(figsize=(6.4, 6), dpi=110)
    ax3 = fig.add_subplot(projection="3d")
    step = max(1, len(xyz) // 4000)
    sc3 = ax3.scatter(xyz[::step, 0], xyz[::step, 1], xyz[::step, 2], s=2, c=dist[::step], cmap="coolwarm",
                      label="singular samples (colour: signed distance to the fit; red outside, blue inside)")
    if len(xyz):
        fig.colorbar(sc3, ax=ax3, shrink=0.6, pad=0.1, label="signed distance to the fitted cylinder (m)")
    if fit is not None:
        fa, fu, fv = frame(fit["axis_direction"])
        fo = np.asarray(fit["axis_point"], float)
        s = (xyz - fo) @ fa if len(xyz) else np.array([-1.0, 1.0]) * fit["radius"]
        for t in np.linspace(0, 2 * np.pi, 24, endpoint=False):
            p0 = fo + fit["radius"] * (np.cos(t) * fu + np.sin(t) * fv)
            seg = np.stack([p0 + s.min() * fa, p0 + s.max() * fa])
            ax3.plot(seg[:, 0], seg[:, 1], seg[:, 2], "k-", lw=0.4, label="fitted cylinder" if t == 0 else None)
    ax3.set_xlabel("x (m)")
    ax3.set_ylabel("y (m)")
    ax3.set_zlabel("z (m)")
    ax3.legend(loc="upper left", fontsize=7)
    ax3.set_title("singular samples and the fitted cylinder", fontsize=9)
    fig.tight_layout()
    figs["cylinder_3d"] = fig
    return figs


def main(argv):
    if len(argv) != 1:
        sys.stderr.write(__doc__)
        return 2
    d = argv[0]
    with open_input(os.path.join(d, "report.json")) as fh:
        rep = json.load(fh)
    with open_input(os.path.join(d, "samples.csv")) as fh:
        data = np.atleast_1d(np.genfromtxt(fh, delimiter=",", names=True))
    xyz = np.stack([data["x"], data["y"], data["z"]], axis=1) if data.size else np.zeros((0, 3))
    dist = data["dist_fitted"] if data.size else np.zeros(0)
    figs = figures(rep, xyz, dist)
    if not figs:
        print("reconstruct_plots: no cylinder in the report, nothing to draw", file=sys.stderr)
    for name, fig in figs.items():
        save_figure(fig, os.path.join(d, name + ".png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
