"""The figures of vsing's report, drawn from in-memory results: the same functions of analysis/ that
``vsing run`` calls (through its figure server) on the files it writes, so a notebook and the report show
the same picture of the same numbers. Each function returns ``{name: matplotlib.figure.Figure}``; a
Figure displays inline in Jupyter and saves with ``fig.savefig(path)``. matplotlib and numpy are needed
(Debian: python3-matplotlib).

- ``servo(trajectory, points, ...)``: the view down the cylinder's axis (a circle there) with the path and
  its crossings (isolated singular centres for n >= 4), image trajectories, errors,
  ‖v_classical‖ and the metric (``vsing servo``'s five PNGs; analysis/servo_figures.py).
- ``map_heatmaps(map)``: heat maps of a planar map with the cylinder's trace (analysis/map_heatmaps.py).
- ``cylinder(reconstruction)``: the singular samples and the fitted cylinder, top view and 3-D
  (analysis/reconstruct_plots.py).
- ``grid_heatmaps(validation)``: avoidance and success rates over a campaign grid (analysis/grid_plots.py).
- ``singular_set(s, points, profiles)``: the singular centres of n points in 3-D, and σ_min/σ_max profiles
  through them (analysis/singular_set_plots.py).

The analysis scripts are found in ``$VSING_ANALYSIS_DIR``, else where this package was built or installed
with them (the source tree's analysis/ for a build tree, ``<prefix>/share/vsing/analysis`` installed).
"""
from __future__ import annotations

import importlib.util
import os
import sys
from typing import Any, Dict, Optional

import numpy as np

from . import _layout
from ._results import Map, Reconstruction, SingularSet, Trajectory, Validation

__all__ = ["analysis_dir", "servo", "servo_columns", "servo_scene", "map_heatmaps", "cylinder", "grid_heatmaps", "singular_set"]


def analysis_dir() -> str:
    """The directory of the analysis scripts: $VSING_ANALYSIS_DIR, else the one this package was laid out with."""
    d = os.environ.get("VSING_ANALYSIS_DIR") or _layout.analysis_dir()
    if not os.path.isfile(os.path.join(d, "servo_figures.py")):
        raise FileNotFoundError(f"{d}: no analysis scripts there (servo_figures.py); set VSING_ANALYSIS_DIR")
    return d


_modules: Dict[str, Any] = {}


def _script(name: str) -> Any:
    """analysis/<name>.py as a module, loaded once (as the figure server loads it)."""
    if name not in _modules:
        path = os.path.join(analysis_dir(), name + ".py")
        spec = importlib.util.spec_from_file_location("vsing.plots._" + name, path)
        mod = importlib.util.module_from_spec(spec)
        dont_write = sys.dont_write_bytecode
        sys.dont_write_bytecode = True  # an installed analysis directory is read-only: no __pycache__ there
        try:
            spec.loader.exec_module(mod)
        finally:
            sys.dont_write_bytecode = dont_write
        _modules[name] = mod
    return _modules[name]


def servo_columns(trajectory: Trajectory) -> Dict[str, np.ndarray]:
    """The columns of steps.csv that the servo figures read, from a Trajectory: t, cx, cy, cz, x1, y1, ...,
    e_x1, e_y1, ..., vc_x .. vc_wz, vc_norm (‖v_classical‖), av_metric, trace_F, sigma_min, cyl_distance."""
    tr = trajectory
    s = {"t": tr.t, "cx": tr.pose[:, 0], "cy": tr.pose[:, 1], "cz": tr.pose[:, 2]}
    for i in range(tr.x.shape[1] // 2):
        s[f"x{i + 1}"], s[f"y{i + 1}"] = tr.x[:, 2 * i], tr.x[:, 2 * i + 1]
        s[f"e_x{i + 1}"], s[f"e_y{i + 1}"] = tr.e[:, 2 * i], tr.e[:, 2 * i + 1]
    for k, name in enumerate(("vc_x", "vc_y", "vc_z", "vc_wx", "vc_wy", "vc_wz")):
        s[name] = tr.v_classical[:, k]
    s["vc_norm"] = np.linalg.norm(tr.v_classical, axis=1)
    s["av_metric"], s["trace_F"], s["sigma_min"] = tr.av_metric, tr.trace_F, tr.sigma_min
    s["cyl_distance"] = tr.cyl_distance
    return s


def servo_scene(trajectory: Trajectory, points, desired=None, camera: Optional[Dict[str, float]] = None,
                title: str = "") -> Dict[str, Any]:
    """The scene.json dict of the servo figures: points, the cylinder (three points) or the isolated singular
    centres (n >= 4, vsing.singular_set, as ``vsing servo`` writes them), the start (the first
    pose), the desired image (x − e at the first step), the desired pose's centre (``desired``: a pose (7,)
    or a centre (3,); else the position task's goal when there is one), the goal, the active-vision metric,
    the camera (fx, fy, u0, v0, width, height: the image border) and a title."""
    from . import singularity_cylinder

    tr = trajectory
    pts = np.asarray(points.points if hasattr(points, "points") else points, float)
    sc: Dict[str, Any] = {"points": pts.tolist(), "title": title,
                          "start_centre": tr.pose[0, :3].tolist(), "desired_xy": (tr.x[0] - tr.e[0]).tolist()}
    if len(pts) == 3:
        cyl = singularity_cylinder(pts)
        sc["cylinder"] = {"center": cyl.centre.tolist(), "axis": cyl.axis.tolist(), "radius": float(cyl.radius)}
    elif len(pts) >= 4:
        from . import singular_set
        try:
            sc["singular_centres"] = np.asarray(singular_set(pts).positions, float).reshape(-1, 3).tolist()
        except ValueError:  # repeated points, a collinear triple: no centres to draw
            pass
    c = tr.controller if isinstance(tr.controller, dict) else {}
    pos = c.get("position") or {}
    goal = pos.get("goal") if pos.get("enabled", True) and pos.get("weight", 0) else None
    if goal is not None and not isinstance(goal, str):
        sc["goal"] = [float(g) for g in goal]
    if desired is not None:
        sc["desired_centre"] = [float(x) for x in np.asarray(desired, float).ravel()[:3]]
    elif "goal" in sc:
        sc["desired_centre"] = sc["goal"]
    av = c.get("active_vision") or {}
    if av.get("enabled", True) and av.get("metric"):  # the resolved controller lists active_vision when it is on
        sc["metric"] = av["metric"]
    if camera is not None:
        sc["camera"] = {k: float(camera[k]) for k in ("fx", "fy", "u0", "v0", "width", "height")}
    return sc


def servo(trajectory: Trajectory, points, desired=None, camera: Optional[Dict[str, float]] = None,
          title: str = "") -> Dict[str, Any]:
    """The five servo figures of ``vsing servo`` for a Trajectory: {"top_view", "image", "errors",
    "v_classical", "metric"} -> Figure. points: (n, 3) or a vsing.Scenario; the rest as in servo_scene()."""
    if not isinstance(trajectory, Trajectory):
        raise TypeError(f"trajectory: expected a vsing.Trajectory, got {type(trajectory).__name__}")
    return _script("servo_figures").figures(servo_columns(trajectory),
                                            servo_scene(trajectory, points, desired, camera, title))


def map_heatmaps(m: Map, tags=None) -> Dict[str, Any]:
    """Heat maps of a planar Map (a slice of vsing.sweep) with the analytic cylinder's trace:
    {"log10_sigma_min", "log10_lambda_min", "log10_det_F", "trace_F", "log10_cond"} -> Figure, those whose
    field the map has; ``tags`` selects some."""
    if not isinstance(m, Map):
        raise TypeError(f"m: expected a vsing.Map, got {type(m).__name__}")
    if len(m.shape) != 2:
        raise ValueError(f"m: expected a planar map (shape of 2 axes), got shape {m.shape}")
    return _script("map_heatmaps").figures(m.fields, m.summary, tags)


def cylinder(r: Reconstruction, samples: Optional[np.ndarray] = None) -> Dict[str, Any]:
    """The singular samples projected along the axis with the fitted circle and the analytic circumcircle
    ("cylinder_top"), and in 3-D with the fitted cylinder ("cylinder_3d"). samples: (M, 3) points to draw
    (default: the reconstruction's own samples when it carries them); colour: signed distance to the fit."""
    if not isinstance(r, Reconstruction):
        raise TypeError(f"r: expected a vsing.Reconstruction, got {type(r).__name__}")
    rep = r.report
    if samples is None:
        samples = rep.get("sample_points", np.zeros((0, 3)))
    xyz = np.asarray(samples, float).reshape(-1, 3)
    fit = rep["result"].get("cylinder")
    dist = np.zeros(len(xyz))
    if fit is not None and len(xyz):
        a = np.asarray(fit["axis_direction"], float)
        a = a / np.linalg.norm(a)
        p = xyz - np.asarray(fit["axis_point"], float)
        dist = np.sqrt(np.maximum((p ** 2).sum(1) - (p @ a) ** 2, 0.0)) - fit["radius"]
    return _script("reconstruct_plots").figures(rep, xyz, dist)


def grid_heatmaps(v: Validation, x: Optional[str] = None, y: Optional[str] = None) -> Dict[str, Any]:
    """Avoidance and success rates over a campaign grid (``vsing validate``'s grid_avoidance.png and
    grid_success.png): {"grid_avoidance", "grid_success"} -> Figure. x, y: axes (grid.csv columns) as
    grid_plots.py --x/--y."""
    if not isinstance(v, Validation):
        raise TypeError(f"v: expected a vsing.Validation, got {type(v).__name__}")
    if v.grid is None:
        raise ValueError("v: the campaign has no grid (no controller with a grid:)")
    cols = list(v.grid)
    axes = cols[cols.index("cell") + 1:cols.index("runs")]
    n = len(v.grid["cell"])

    def text(a):
        return [repr(float(e)) if isinstance(e, (float, np.floating)) else str(e) for e in np.asarray(a).tolist()]

    columns = {k: text(a) for k, a in v.grid.items()}
    rows = [{k: columns[k][i] for k in cols} for i in range(n)]
    figs = _script("grid_plots").heat_map_figures(axes, rows, x, y)
    return {k[:-4] if k.endswith(".png") else k: f for k, f in figs.items()}


def singular_set(s: SingularSet, points, profiles: Optional[Dict[str, Any]] = None) -> Dict[str, Any]:
    """The singular set of vsing.singular_set in 3-D ("singular_set_3d": the points, every centre, filled when
    admissible, the sphere centre O and each mirror pair) and, with ``profiles`` = {label: (s (K,), ratio (K,))},
    σ_min/σ_max of L against the distance along a line through a centre ("singular_profile", log scale)."""
    if not isinstance(s, SingularSet):
        raise TypeError(f"s: expected a vsing.SingularSet, got {type(s).__name__}")
    return _script("singular_set_plots").figures(np.asarray(points, float), s.report, profiles)
