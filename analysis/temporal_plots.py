#!/usr/bin/env python3
"""Single-image versus temporal pose uncertainty along a trajectory (vsing temporal).

usage: temporal_plots.py TEMPORAL_CSV SUMMARY_JSON OUT_PNG

Top: trace of the covariance per step (log scale): the single image F_k^-1 (infinite on the cylinder,
drawn clipped at the top), the batch smoother's marginal, the filter and the finite window; Monte Carlo
smoother trace when present. Middle: lambda_max of the same. Bottom: signed distance to the cylinder.
Cylinder crossings are marked by vertical lines.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # vsing_files beside this script
from vsing_files import open_input, save_figure  # noqa: E402


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    with open_input(argv[0], newline="") as f:
        rows = list(csv.DictReader(f))
    with open_input(argv[1]) as f:
        summary = json.load(f)
    if not rows:
        sys.stderr.write("temporal_plots.py: empty CSV\n")
        return 1
    t = [float(r["t"]) for r in rows]
    col = lambda name: [float(r[name]) for r in rows]  # noqa: E731
    finite_max = 0.0
    for g in ("single", "batch", "filter", "window"):
        for v in col(g + "_trace"):
            if math.isfinite(v):
                finite_max = max(finite_max, v)
    cap = finite_max * 10 if finite_max > 0 else 1.0

    def clipped(vals):
        return [v if math.isfinite(v) else cap for v in vals]

    fig, axes = plt.subplots(3, 1, figsize=(9, 8.5), sharex=True, gridspec_kw={"height_ratios": [3, 3, 1.4]})
    styles = [("single", "single image  F$_k^{-1}$", "tab:red", "-"),
              ("window", "window (W = %s)" % summary.get("window_steps", "?"), "tab:orange", "-"),
              ("filter", "filter (causal)", "tab:green", "-"),
              ("batch", "batch smoother", "tab:blue", "-")]
    for ax, metric, label in ((axes[0], "trace", "trace of covariance"), (axes[1], "lambda_max", "$\\lambda_{max}$ of covariance")):
        for g, name, color, ls in styles:
            ax.semilogy(t, clipped(col(g + "_" + metric)), ls, color=color, label=name, lw=1.3)
        if metric == "trace" and "mc_trace" in rows[0]:
            mc = [v if v > 0 else float("nan") for v in col("mc_trace")]
            ax.semilogy(t, mc, ".", color="black", ms=2.5, label="Monte Carlo smoother (%d runs)" % summary.get("monte_carlo", {}).get("runs", 0))
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(loc="best", fontsize=8, framealpha=0.85)
    d = col("cyl_distance")
    axes[2].plot(t, d, color="black", lw=1.2)
    axes[2].axhline(0.0, color="purple", lw=0.8, label="the cylinder (d = 0)")
    # An honest scale: the axis always holds the zero line, so a constant 0.048 m reads as 0.048 m, not as 0.
    fin = [v for v in d if v == v]
    if fin:
        lo, hi = min(0.0, min(fin)), max(0.0, max(fin))
        pad = 0.05 * (hi - lo or 1.0)
        axes[2].set_ylim(lo - pad, hi + pad)
    axes[2].set_ylabel("signed distance d\nto the cylinder (m)")
    axes[2].legend(loc="best", fontsize=7)
    axes[2].set_xlabel("t [s]")
    for c in summary.get("crossings", []):
        for ax in axes:
            ax.axvline(c["t"], color="purple", ls="--", lw=0.9)
    axes[0].set_title("%s prior, q = %g, sigma = %g: %d crossings (dashed)" % (
        summary.get("prior", "?"), summary.get("process_noise", {}).get("translation", float("nan")),
        summary.get("sigma", float("nan")), len(summary.get("crossings", []))))
    # fixed margins: tight_layout() would draw the figure once more just to measure it
    fig.subplots_adjust(left=0.1, right=0.98, bottom=0.07, top=0.95, hspace=0.08)
    save_figure(fig, argv[2], dpi=110)
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
