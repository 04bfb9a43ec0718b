#!/usr/bin/env python3
"""Heat maps of a vsing campaign grid: avoidance and success rates over two axes of grid.csv, one panel
per value of the remaining axes. Usage: grid_plots.py DIR [--x AXIS] [--y AXIS]. DIR holds grid.csv;
writes DIR/grid_avoidance.png and DIR/grid_success.png. By default x is active_vision.weight (else the
first numeric axis that varies) and y the categorical values (metric/derivative/normalization) joined.
heat_map_figures(axes, rows) draws them from memory and returns {name: Figure}; vsing.plots.grid_heatmaps()
calls it on a vsing.Validation."""
import argparse
import csv
import os
import sys

import numpy as np
from matplotlib.figure import Figure

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # vsing_files beside this script
from vsing_files import open_input, save_figure  # noqa: E402

CATEGORICAL = ("active_vision.metric", "active_vision.derivative", "active_vision.normalization",
               "visual.interaction")
COMBINATION = "categorical values"
MAX_PANELS = 16


def read_grid(path):
    with open_input(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [dict(zip(header, r)) for r in reader]
    axes = header[header.index("cell") + 1:header.index("runs")]
    return axes, rows


def distinct(values, numeric):
    out = []
    for v in values:
        if v not in out:
            out.append(v)
    if numeric:
        out.sort(key=float)
    return out


def label(v, numeric):
    return "%.3g" % float(v) if numeric else v


def heat_maps(d, axes, rows, x_axis=None, y_axis=None):
    """Writes the two figures; returns the names of the files written."""
    figs = heat_map_figures(axes, rows, x_axis, y_axis)
    for name, fig in figs.items():
        save_figure(fig, os.path.join(d, name))
    return list(figs)


def heat_map_figures(axes, rows, x_axis=None, y_axis=None):
    """{"grid_avoidance.png", "grid_success.png"} -> Figure. axes: the grid's axis columns; rows: one dict per
    cell (its values as grid.csv holds them: text; the rates are read with float())."""
    figs = {}
    grids = distinct([r["grid"] for r in rows], False)
    for key, title in (("avoidance", "avoidance (no cylinder crossing)"),
                       ("success", "success (desired pose reached)")):
        panels = []
        for g in grids:
            sel = [r for r in rows if r["grid"] == g]
            varying = [a for a in axes if len(distinct([r[a] for r in sel], False)) > 1]
            cats = [a for a in varying if a in CATEGORICAL]
            nums = [a for a in varying if a not in CATEGORICAL]
            x = x_axis if x_axis else ("active_vision.weight" if "active_vision.weight" in nums else
                                       (nums[0] if nums else (varying[0] if varying else None)))
            if x is None:
                continue
            for r in sel:
                r[COMBINATION] = "/".join(r[a] for a in cats) if cats else "all"
            if y_axis:
                y = y_axis
            elif cats and x not in cats:
                y = COMBINATION
            else:
                rest = [a for a in varying if a != x]
                y = rest[0] if rest else None
            used = {x, y} | (set(cats) if y == COMBINATION else set())
            facets = [a for a in varying if a not in used]
            fvals = sorted({tuple(r[a] for a in facets) for r in sel},
                           key=lambda t: tuple(float(v) if a not in CATEGORICAL else v for a, v in zip(facets, t)))
            for fv in fvals:
                cell_rows = [r for r in sel if tuple(r[a] for a in facets) == fv]
                panels.append((g, x, y, facets, fv, cell_rows))
        if not panels:
            continue
        shown = panels[:MAX_PANELS]
        cols = min(4, len(shown))
        nrows = (len(shown) + cols - 1) // cols
        fig = Figure(figsize=(4.6 * cols, 0.9 + 3.9 * nrows), dpi=100)
        axs = fig.subplots(nrows, cols, squeeze=False)
        im = None
        for k, (g, x, y, facets, fv, cell_rows) in enumerate(shown):
            ax = axs[k // cols][k % cols]
            xnum = x not in CATEGORICAL and x != COMBINATION
            xs = distinct([r[x] for r in cell_rows], xnum)
            ynum = y is not None and y not in CATEGORICAL and y != COMBINATION
            ys = distinct([r[y] for r in cell_rows], ynum) if y else ["all"]
            m = np.full((len(ys), len(xs)), np.nan)
            for r in cell_rows:
                i = ys.index(r[y]) if y else 0
                m[i, xs.index(r[x])] = float(r[key])
            im = ax.imshow(m, vmin=0, vmax=1, cmap="RdYlGn", aspect="auto", origin="lower")
            if m.size <= 400:
                for i in range(len(ys)):
                    for j in range(len(xs)):
                        if not np.isnan(m[i, j]):
                            ax.text(j, i, "%d" % round(100 * m[i, j]), ha="center", va="center", fontsize=6)
            ax.set_xticks(range(len(xs)))
            ax.set_xticklabels([label(v, xnum) for v in xs], fontsize=6, rotation=45)
            ax.set_yticks(range(len(ys)))
            ax.set_yticklabels([label(v, ynum) for v in ys], fontsize=6)
            ax.set_xlabel(x, fontsize=7)
            ax.set_ylabel(y if y else "", fontsize=7)
            sub = ", ".join("%s=%s" % (a, label(v, a not in CATEGORICAL)) for a, v in zip(facets, fv))
            ax.set_title(g + (" (" + sub + ")" if sub else ""), fontsize=8)
        for k in range(len(shown), nrows * cols):
            axs[k // cols][k % cols].axis("off")
        more = "" if len(panels) <= MAX_PANELS else " (first %d of %d panels)" % (MAX_PANELS, len(panels))
        fig.suptitle(title + ", % of starts" + more, fontsize=9)
        fig.colorbar(im, ax=axs, shrink=0.8, label=key + " rate")
        figs["grid_%s.png" % key] = fig
    return figs


def main(argv):
    p = argparse.ArgumentParser(prog="grid_plots.py", description=__doc__.split("\n")[0])
    p.add_argument("dir")
    p.add_argument("--x", default=None, help="axis along x (a grid.csv column)")
    p.add_argument("--y", default=None, help="axis along y (a grid.csv column, or 'categorical values')")
    try:
        a = p.parse_args(argv)
    except SystemExit as e:  # usage errors are returned, not raised: the figure server calls main() in-process
        return e.code if isinstance(e.code, int) and e.code else 2
    path = os.path.join(a.dir, "grid.csv")
    if not os.path.exists(path):
        print("grid_plots.py: no grid.csv in %s (the campaign has no grid)" % a.dir)
        return 0
    axes, rows = read_grid(path)
    for opt in (a.x, a.y):
        if opt and opt not in axes and opt != COMBINATION:
            print("grid_plots.py: error: %s: no such axis, expected one of %s" % (opt, ", ".join(axes)))
            return 1
    heat_maps(a.dir, axes, rows, a.x, a.y)
    return 0


if __name__ == "__main__":
    import sys

    sys.exit(main(sys.argv[1:]))
