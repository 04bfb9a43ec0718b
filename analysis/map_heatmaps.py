#!/usr/bin/env python3
"""Heat maps of a planar vsing map: log10 sigma_min, log10 lambda_min(F), log10 det F, trace F, log10 cond,
with the analytic singularity cylinder's trace on the plane drawn on top.

usage: map_heatmaps.py MAP.pcd MAP.summary.json OUT_PREFIX   (writes OUT_PREFIX.heat_<metric>.png)

The cylinder's trace is the zero set of rho(p)^2 - r^2 with p = origin + u e_u + v e_v, a conic in (u, v);
it is evaluated on a fine grid from the summary's cylinder and plane (not from the sampled map).

figures(fields, summary) draws them from memory (fields: the map's columns by name, summary: the dict of
MAP.summary.json) and returns {tag: Figure}; vsing.plots.map_heatmaps() calls it on a vsing.Map.
"""
import json
import os
import sys

import numpy as np
from matplotlib.figure import Figure

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # vsing_files beside this script
from vsing_files import open_input, save_figure  # noqa: E402


def read_pcd(path):
    with open_input(path, "rb") as f:
        fields, n = None, None
        while True:
            line = f.readline().decode("ascii").strip()
            if line.startswith("FIELDS"):
                fields = line.split()[1:]
            elif line.startswith("POINTS"):
                n = int(line.split()[1])
            elif line.startswith("DATA"):
                if line.split()[1] != "binary":
                    raise SystemExit(f"{path}: expected a binary PCD")
                break
        data = np.fromfile(f, dtype="<f4", count=n * len(fields)).reshape(n, len(fields))
    return {name: data[:, i] for i, name in enumerate(fields)}


PLOTS = [  # (file tag, candidate fields, transform, label)
    ("log10_sigma_min", ["sigma_min", "sigma_6", "sigma_min_min"], "log", r"$\log_{10}\sigma_{min}(L)$"),
    ("log10_lambda_min", ["lambda_min_F", "lambda_min_F_min"], "log", r"$\log_{10}\lambda_{min}(F)$"),
    ("log10_det_F", ["det_F", "det_F_min"], "log", r"$\log_{10}\det F$"),
    ("trace_F", ["trace_F", "trace_F_mean"], "lin", r"$\mathrm{tr}\,F$"),
    ("log10_cond", ["cond", "cond_max"], "log", r"$\log_{10}\mathrm{cond}(L)$"),
]


TITLES = {"log10_sigma_min": "smallest singular value of L", "log10_lambda_min": "smallest eigenvalue of F",
          "log10_det_F": "determinant of F", "trace_F": "trace of F", "log10_cond": "condition number of L"}


def axis_text(a):
    """A grid axis in words: "world x" for a unit axis, else its components."""
    a = np.asarray(a, float)
    for k, n in enumerate("xyz"):
        if abs(abs(a[k]) - 1) < 1e-12:
            return ("−" if a[k] < 0 else "") + "world " + n
    return "(%.3g, %.3g, %.3g)" % tuple(a)


def centres_in_slice(s):
    """The exact singular centres (n >= 4: the summary's scene.singular_centres) that lie in a planar map's
    slice: (u, w) in the map's coordinates of those within its extent and at most two grid steps off its plane
    (arrays, possibly empty)."""
    g = s["grid"]
    cs = np.asarray(s["scene"].get("singular_centres", []), float).reshape(-1, 3)
    if not len(cs) or not all(k in g for k in ("origin", "u_axis", "v_axis")):
        return np.zeros(0), np.zeros(0)
    o, eu, ev = (np.array(g[k], float) for k in ("origin", "u_axis", "v_axis"))
    n = np.cross(eu, ev)
    n /= np.linalg.norm(n)
    u, v, off = (cs - o) @ eu, (cs - o) @ ev, (cs - o) @ n
    du = (g["u"]["hi"] - g["u"]["lo"]) / max(1, g["u"]["n"] - 1)
    dv = (g["v"]["hi"] - g["v"]["lo"]) / max(1, g["v"]["n"] - 1)
    keep = ((np.abs(off) <= 2 * max(du, dv)) & (u >= g["u"]["lo"]) & (u <= g["u"]["hi"]) &
            (v >= g["v"]["lo"]) & (v <= g["v"]["hi"]))
    return u[keep], v[keep]


def figures(f, s, tags=None):
    """{tag: Figure} of a planar map: f the fields by name (arrays of n_u * n_v samples, u fastest), s the
    summary (its grid, scene.cylinder and map name); tags: a subset of the PLOTS tags (None: all present)."""
    g = s["grid"]
    nu, nv = g["u"]["n"], g["v"]["n"]
    u0, u1, v0, v1 = g["u"]["lo"], g["u"]["hi"], g["v"]["lo"], g["v"]["hi"]
    cyl = s["scene"].get("cylinder")
    conic = None
    if cyl:
        o, eu, ev = (np.array(g[k]) for k in ("origin", "u_axis", "v_axis"))
        c, a, r = np.array(cyl["centre"]), np.array(cyl["axis"]), cyl["radius"]
        uu, vv = np.meshgrid(np.linspace(u0, u1, 600), np.linspace(v0, v1, 600))
        p = o[None, None, :] + uu[..., None] * eu + vv[..., None] * ev - c
        rho2 = (p ** 2).sum(-1) - (p @ a) ** 2
        conic = (uu, vv, rho2 - r * r)
    figs = {}
    for tag, cands, tr, label in PLOTS:
        if tags is not None and tag not in tags:
            continue
        name = next((c for c in cands if c in f), None)
        if name is None:
            continue
        z = f[name].astype(float).reshape(nv, nu)
        if "valid" in f:
            z = np.where(f["valid"].reshape(nv, nu) > 0, z, np.nan)
        if tr == "log":
            with np.errstate(divide="ignore", invalid="ignore"):
                z = np.log10(np.abs(z))
            z[~np.isfinite(z)] = np.nan
        fig = Figure(figsize=(6.4, 5.4), dpi=110)
        ax = fig.subplots()
        # Percentile limits: the few samples that fall exactly on the cylinder (1e-16) would flatten the rest.
        finite = z[np.isfinite(z)]
        lims = (np.percentile(finite, 1), np.percentile(finite, 99.5)) if finite.size else (None, None)
        im = ax.imshow(z, origin="lower", extent=(u0, u1, v0, v1), aspect="equal", cmap="viridis",
                       interpolation="nearest", vmin=lims[0], vmax=lims[1])
        fig.colorbar(im, ax=ax, label=label)
        if conic is not None and np.nanmin(conic[2]) < 0 < np.nanmax(conic[2]):
            ax.contour(conic[0], conic[1], conic[2], levels=[0.0], colors="red", linewidths=1.0)
            ax.plot([], [], color="red", label="analytic cylinder")
            ax.legend(loc="upper right", fontsize=8)
        cu, cv = centres_in_slice(s)
        if len(cu):
            ax.plot(cu, cv, "rx", ms=9, mew=2, label="singular centre (exact)")
            ax.legend(loc="upper right", fontsize=8)
        ax.set_xlabel("u (m)" + (" along " + axis_text(g["u_axis"]) if "u_axis" in g else ""))
        ax.set_ylabel("v (m)" + (" along " + axis_text(g["v_axis"]) if "v_axis" in g else ""))
        ax.set_title(f"{TITLES[tag]} on map '{s['map']}' ({g['shape']} slice, field {name})", fontsize=9)
        # fixed margins: tight_layout() would draw the figure once more just to measure it
        fig.subplots_adjust(left=0.1, right=0.96, bottom=0.1, top=0.93)
        figs[tag] = fig
    return figs


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    pcd, summary_path, prefix = argv
    with open_input(summary_path) as fh:
        s = json.load(fh)
    figs = figures(read_pcd(pcd), s)
    for tag, fig in figs.items():
        save_figure(fig, f"{prefix}.heat_{tag}.png")
    print(f"map_heatmaps: {len(figs)} pictures for {s['map']}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
