#!/usr/bin/env python3
"""report.html: one self-contained, offline, interactive page of a vsing output directory.

usage: report_html.py DIR [--out FILE] [--max-points N] [--allow-empty]

DIR is the output of `vsing run` or of `vsing sweep / cylinder / servo / validate / temporal`; the page
shows what it finds there (searched up to three levels deep):
  maps      <name>.summary.json + <name>.pcd (or .csv)   3-D cloud with a metric drop-down; planar heat maps
  cylinder  report.json + cylinder_mesh.ply               the reconstructed cylinder as a mesh
  servo     steps.csv + scene.json                        camera paths in 3-D; the paper's time plots
  validate  runs.csv + campaign.json (+ pose_check.csv)   outcomes by start, distributions, pose check
  temporal  temporal.csv + temporal_summary.json          single image vs batch / filter / window, log scale
plotly.js is inlined (Debian's python3-plotly), so the page loads nothing from the network. When every
Plotly.newPlot promise has resolved the page sets window.vsingReady = true and fills #vsing-status; a
JavaScript error is recorded in #vsing-errors. Maps with more than --max-points samples (default 200000
in all) are decimated by a stride, and the page says so. A directory with none of these is an error, or
with --allow-empty (vsing run --only ...) a page that says so.
"""
import csv
import html
import json
import math
import os
import re
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # vsing_files beside this script
from vsing_files import InputError, open_input, remove_output, write_atomic  # noqa: E402
import vsing_files  # noqa: E402
from top_view import cylinder_circle, project, top_view_frame  # noqa: E402

MAX_POINTS = 200000
METRICS = [  # key, label, candidate fields (first present wins), transform
    ("sigma_min", "σ_min(L)", ["sigma_min", "sigma_6", "sigma_min_min"], "log"),
    ("cond", "cond(L)", ["cond", "cond_max"], "log"),
    ("lambda_min", "λ_min(F)", ["lambda_min_F", "lambda_min_F_min"], "log"),
    ("logdet", "det F", ["logdet_F", "det_F", "det_F_min"], "log"),
    ("trace", "trace F", ["trace_F", "trace_F_mean"], "log"),
    ("sign_det", "sign det L", ["sign_det_L"], "lin"),
]
COLOURS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"]
OUTCOME_COLOURS = {"desired": "#2ca02c", "other_solution": "#ff7f0e", "not_converged": "#7f7f7f", "behind_camera": "#d62728"}


# --- reading -----------------------------------------------------------------------------------------------

def read_json(path):
    with open_input(path) as f:
        try:
            return json.load(f)
        except ValueError as e:
            raise InputError("%s: not valid JSON (%s), expected the file vsing wrote" % (path, e)) from None


def read_pcd(path):
    with open_input(path, "rb") as f:
        fields, n, types, sizes = None, None, None, None
        while True:
            raw = f.readline()
            if not raw:
                raise ValueError("%s: no DATA line" % path)
            line = raw.decode("ascii", "replace").strip()
            if line.startswith("FIELDS"):
                fields = line.split()[1:]
            elif line.startswith("SIZE"):
                sizes = line.split()[1:]
            elif line.startswith("TYPE"):
                types = line.split()[1:]
            elif line.startswith("POINTS"):
                n = int(line.split()[1])
            elif line.startswith("DATA"):
                kind = line.split()[1]
                break
        if kind != "binary" or any(t != "F" for t in types) or any(s != "4" for s in sizes):
            raise ValueError("%s: expected a binary float32 PCD" % path)
        data = np.fromfile(f, dtype="<f4", count=n * len(fields))
        if data.size != n * len(fields):
            raise ValueError("%s: expected %d points, the file is shorter" % (path, n))
        data = data.reshape(n, len(fields))
    return {name: data[:, i] for i, name in enumerate(fields)}


def read_csv_columns(path):
    with open_input(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return {}, 0
    header, body = rows[0], rows[1:]
    cols = {}
    for i, h in enumerate(header):
        vals = [r[i] if i < len(r) else "" for r in body]
        try:
            cols[h] = np.array([float(v) if v not in ("", "nan", "inf", "-inf") else float(v or "nan") for v in vals])
        except ValueError:
            cols[h] = np.array(vals, dtype=object)
    return cols, len(body)


def read_ascii_ply_mesh(path):
    """Vertices and triangles of an ASCII PLY (the CGAL-written cylinder mesh); None for anything else."""
    with open_input(path, "rb") as f:
        if f.readline().strip() != b"ply":
            return None
        nv = nf = 0
        props = 0
        in_vertex = False
        while True:
            line = f.readline().decode("ascii", "replace").strip()
            if line.startswith("format") and "ascii" not in line:
                return None
            if line.startswith("element vertex"):
                nv, in_vertex = int(line.split()[2]), True
            elif line.startswith("element face"):
                nf, in_vertex = int(line.split()[2]), False
            elif line.startswith("property") and in_vertex:
                props += 1
            elif line == "end_header":
                break
        v = np.loadtxt(f, max_rows=nv, ndmin=2)[:, :3] if nv else np.zeros((0, 3))
        faces = np.loadtxt(f, max_rows=nf, dtype=int, ndmin=2) if nf else np.zeros((0, 4), int)
    tri = faces[faces[:, 0] == 3][:, 1:4] if len(faces) else np.zeros((0, 3), int)
    return v, tri


def discover(root):
    found = {"maps": [], "cylinder": [], "servo": [], "validate": [], "temporal": []}
    root = os.path.abspath(root)
    for d, dirs, files in os.walk(root):
        depth = os.path.relpath(d, root).count(os.sep) + (0 if d == root else 1)
        dirs[:] = sorted(x for x in dirs if not x.endswith(".parts") and x != "blocks") if depth < 3 else []
        fs = set(files)
        rel = os.path.relpath(d, root)
        rel = "" if rel == "." else rel
        for f in sorted(fs):
            if f.endswith(".summary.json"):
                name = f[: -len(".summary.json")]
                data = name + ".pcd" if name + ".pcd" in fs else name + ".csv" if name + ".csv" in fs else None
                if data:
                    found["maps"].append((rel, name, os.path.join(d, f), os.path.join(d, data)))
        if "report.json" in fs and ("samples.csv" in fs or "cylinder_mesh.ply" in fs):
            found["cylinder"].append((rel, d))
        elif "report.json" in fs:  # n >= 4 points: the exact singular set and the grid search's minima
            found.setdefault("exact", []).append((rel, d))
        if "steps.csv" in fs and "scene.json" in fs:
            found["servo"].append((rel, d))
        if "runs.csv" in fs and "campaign.json" in fs:
            found["validate"].append((rel, d))
        if "temporal.csv" in fs:
            found["temporal"].append((rel, d))
    return found


# --- geometry ----------------------------------------------------------------------------------------------

def cylinder_from(obj):
    """(centre, unit axis, radius) from any of the files' spellings, or None."""
    if not obj:
        return None
    c = obj.get("centre", obj.get("center", obj.get("axis_point")))
    a = obj.get("axis", obj.get("axis_direction"))
    r = obj.get("radius")
    if c is None or a is None or r is None:
        return None
    a = np.asarray(a, float)
    return np.asarray(c, float), a / np.linalg.norm(a), float(r)


def perp_frame(a):
    t = np.array([1.0, 0, 0]) if abs(a[0]) < 0.9 else np.array([0, 1.0, 0])
    u = t - (t @ a) * a
    u /= np.linalg.norm(u)
    return u, np.cross(a, u)


def cylinder_mesh(cyl, s0, s1, n=64):
    c, a, r = cyl
    u, v = perp_frame(a)
    th = np.linspace(0, 2 * np.pi, n, endpoint=False)
    ring = c + r * (np.cos(th)[:, None] * u + np.sin(th)[:, None] * v)
    pts = np.vstack([ring + s0 * a, ring + s1 * a])
    i, j, k = [], [], []
    for q in range(n):
        q1 = (q + 1) % n
        i += [q, q1]
        j += [q1, n + q1]
        k += [n + q, n + q]
    return pts, np.array(i), np.array(j), np.array(k)


# --- compact JSON --------------------------------------------------------------------------------------------

_TOKEN = re.compile(r'"@@A(\d+)@@"')


class Arrays:
    """Numeric arrays written as short decimal lists (7 significant digits: float32 data loses nothing)."""

    def __init__(self):
        self.items = []

    def __call__(self, arr, digits=7):
        a = np.asarray(arr)
        if a.dtype.kind in "iub":
            text = "[" + ",".join(map(str, a.astype(np.int64).ravel().tolist())) + "]"
        elif a.dtype.kind == "f":
            a = a.astype(float)
            if a.ndim == 2:
                return [self(row, digits) for row in a]
            s = np.char.mod("%." + str(digits) + "g", a).astype(object)
            s[~np.isfinite(a)] = "null"
            text = "[" + ",".join(s.tolist()) + "]"
        else:
            return [str(x) for x in a.tolist()]
        self.items.append(text)
        return "@@A%d@@" % (len(self.items) - 1)

    def dumps(self, obj):
        text = json.dumps(obj, separators=(",", ":"), allow_nan=False, default=_default)
        return _TOKEN.sub(lambda m: self.items[int(m.group(1))], text)


def _default(o):
    if isinstance(o, (np.floating,)):
        return float(o) if np.isfinite(o) else None
    if isinstance(o, (np.integer,)):
        return int(o)
    if isinstance(o, np.ndarray):
        return o.tolist()
    raise TypeError(type(o))


def finite_float(x):
    return float(x) if x is not None and np.isfinite(x) else None


# --- the page ----------------------------------------------------------------------------------------------

class Page:
    def __init__(self):
        self.sections = []  # (anchor, title, [blocks])
        self.figures = 0
        self.A = Arrays()

    def section(self, anchor, title, intro=""):
        self.sections.append((anchor, title, [("p", intro)] if intro else []))

    def note(self, text):
        self.sections[-1][2].append(("p", text))

    def plot(self, data, layout, caption, height=520):
        self.figures += 1
        layout = dict(layout)
        layout.setdefault("height", height)
        layout.setdefault("margin", {"l": 60, "r": 30, "t": 50, "b": 50})
        layout.setdefault("template", None)
        self.sections[-1][2].append(("plot", "vsing-plot-%d" % self.figures, data, layout, caption))

    def render(self, title, header_html, plotly_js):
        toc = "".join('<li><a href="#%s">%s</a></li>' % (a, html.escape(t)) for a, t, _ in self.sections)
        body, specs = [], []
        for anchor, t, blocks in self.sections:
            body.append('<section id="%s"><h2>%s</h2>' % (anchor, html.escape(t)))
            for b in blocks:
                if b[0] == "p":
                    body.append("<p>%s</p>" % b[1])
                else:
                    _, div, data, layout, caption = b
                    body.append('<figure><div id="%s" class="vsing-plot"></div><figcaption>%s</figcaption></figure>' % (div, html.escape(caption)))
                    specs.append('{"div":"%s","data":%s,"layout":%s}' % (div, self.A.dumps(data), self.A.dumps(layout)))
            body.append("</section>")
        return PAGE.format(title=html.escape(title), header=header_html, toc=toc, body="\n".join(body),
                           plotly=plotly_js.replace("</script", "<\\/script"), specs=",\n".join(specs), count=self.figures)


PAGE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{title}</title>
<style>
body {{ font-family: sans-serif; margin: 0 auto; max-width: 1200px; padding: 0 1em 3em; color: #222; }}
h1 {{ font-size: 1.6em; }} h2 {{ border-bottom: 1px solid #ccc; padding-top: .5em; }}
figure {{ margin: 1em 0 2em; }} figcaption {{ font-size: .9em; color: #444; }}
table {{ border-collapse: collapse; font-size: .9em; }} td, th {{ border: 1px solid #ddd; padding: 2px 6px; text-align: right; }}
th:first-child, td:first-child {{ text-align: left; }}
#vsing-errors {{ color: #b00; white-space: pre-wrap; }} #vsing-status {{ color: #555; font-size: .85em; }}
nav ul {{ columns: 3; }}
</style>
<script>
window.vsingErrors = [];
window.onerror = function (msg, src, line, col) {{
  window.vsingErrors.push(msg + " (" + src + ":" + line + ":" + col + ")");
  var e = document.getElementById("vsing-errors"); if (e) e.textContent = "JavaScript error: " + window.vsingErrors.join("; ");
}};
window.addEventListener("unhandledrejection", function (ev) {{ window.onerror(String(ev.reason), "promise", 0, 0); }});
</script>
<script>{plotly}</script>
</head><body>
<h1>{title}</h1>
{header}
<div id="vsing-status">rendering {count} plots…</div><div id="vsing-errors"></div>
<nav><ul>{toc}</ul></nav>
{body}
<script>
(function () {{
  var specs = [{specs}];
  var config = {{responsive: true, displaylogo: false, typesetMath: false}};
  var jobs = specs.map(function (s) {{ return Plotly.newPlot(s.div, s.data, s.layout, config); }});
  Promise.all(jobs).then(function () {{
    // Anything the page fetched beyond itself (there should be nothing) is named here.
    var ext = performance.getEntriesByType("resource").map(function (r) {{ return r.name; }})
      .filter(function (n) {{ return !/^(data|blob|about):/.test(n); }});
    var st = document.getElementById("vsing-status");
    st.textContent = "rendered " + jobs.length + " of {count} plots; external requests: " + ext.length + (ext.length ? " (" + ext.join(", ") + ")" : "");
    st.setAttribute("data-rendered", String(jobs.length));
    st.setAttribute("data-external", String(ext.length));
    window.vsingReady = true;
    document.documentElement.setAttribute("data-vsing-ready", "1");
  }}, function (err) {{ window.onerror("Plotly.newPlot failed: " + err, "report", 0, 0); }});
}})();
</script>
</body></html>
"""


# --- sections ----------------------------------------------------------------------------------------------

def log_colour(vals):
    with np.errstate(divide="ignore", invalid="ignore"):
        z = np.log10(np.abs(vals))
    z[~np.isfinite(z)] = np.nan
    return z


def metric_values(cols, key, fields, tr):
    name = next((f for f in fields if f in cols), None)
    if name is None:
        return None, None
    v = np.asarray(cols[name], float)
    if name == "logdet_F":
        z = v / math.log(10.0)
    elif tr == "log":
        z = log_colour(v)
    else:
        z = v.copy()
    return z, name


def log_ticks(lo, hi):
    if lo is None or hi is None or not (hi > lo):
        return None
    k0, k1 = int(math.floor(lo)), int(math.ceil(hi))
    step = max(1, (k1 - k0) // 8)
    vals = list(range(k0, k1 + 1, step))
    return {"tickvals": vals, "ticktext": ["1e%d" % k for k in vals]}


def scene_section(page, found, scene_info, stride_note):
    maps, cyl, points = scene_info["maps"], scene_info["cylinder"], scene_info["points"]
    page.section("scene", "Scene in 3-D",
                 "Object points, the analytic singularity cylinder (circumcircle of the points, axis normal to their plane)"
                 " and the reconstructed one as meshes, and the map samples coloured by a metric (drop-down; colour bar in"
                 " powers of ten). Drag to rotate, scroll to zoom, click a legend entry to hide it. " + stride_note)
    data, zs_by_metric, sample_traces = [], {m[0]: [] for m in METRICS}, []
    for name, cols in maps:
        keep = cols["_keep"]
        x, y, z = cols["x"][keep], cols["y"][keep], cols["z"][keep]
        zs = {}
        for key, label, fields, tr in METRICS:
            vals, _ = metric_values(cols, key, fields, tr)
            zs[key] = vals[keep] if vals is not None else np.full(len(x), np.nan)
            zs_by_metric[key].append(zs[key])
        sample_traces.append(len(data))
        data.append({"type": "scatter3d", "mode": "markers", "name": "map '%s' (%d samples)" % (name, len(x)),
                     "x": page.A(x), "y": page.A(y), "z": page.A(z),
                     "marker": {"size": 2, "opacity": 0.55, "color": page.A(zs["sigma_min"], 4), "colorscale": "Viridis",
                                "showscale": len(sample_traces) == 1},
                     "hovertemplate": "x %{x:.3f}, y %{y:.3f}, z %{z:.3f}<br>log10 value %{marker.color:.3f}<extra>" + name + "</extra>"})
    # Metric limits over every map: 1 % / 99.5 % percentiles so the few exact zeros on the cylinder do not
    # flatten the rest (the same choice as the PNG heat maps).
    buttons, limits = [], {}
    for key, label, fields, tr in METRICS:
        allv = np.concatenate(zs_by_metric[key]) if zs_by_metric[key] else np.zeros(0)
        fin = allv[np.isfinite(allv)]
        if fin.size == 0:
            continue
        lo, hi = (float(np.percentile(fin, 1)), float(np.percentile(fin, 99.5))) if tr == "log" else (float(fin.min()), float(fin.max()))
        if hi <= lo:
            hi = lo + 1.0
        limits[key] = (lo, hi)
        cb = {"title": {"text": label + (" (log scale)" if tr == "log" else "")}}
        if tr == "log":
            cb.update(log_ticks(lo, hi) or {})
        buttons.append({"label": label, "method": "restyle",
                        "args": [{"marker.color": [page.A(c, 4) for c in zs_by_metric[key]], "marker.cmin": lo, "marker.cmax": hi,
                                  "marker.colorbar": cb}, sample_traces]})
    if "sigma_min" in limits:
        lo, hi = limits["sigma_min"]
        for idx in sample_traces:
            data[idx]["marker"].update({"cmin": lo, "cmax": hi})
        data[sample_traces[0]]["marker"]["colorbar"] = dict({"title": {"text": "σ_min(L) (log scale)"}}, **(log_ticks(lo, hi) or {}))
    zmax = max([float(np.nanmax(c["z"][c["_keep"]])) for _, c in maps if c["_keep"].any()] + [scene_info["zmax"]])
    if cyl is not None:
        c, a, r = cyl
        s0 = min(0.0, float(((np.asarray(points, float) - c) @ a).min()) if len(points) else 0.0)
        s1 = max(zmax - float(c @ a) if abs(a[2]) > 0.9 else 1.0, 0.2)
        pts, i, j, k = cylinder_mesh(cyl, s0, s1)
        data.append({"type": "mesh3d", "name": "analytic cylinder", "showlegend": True, "x": page.A(pts[:, 0]), "y": page.A(pts[:, 1]),
                     "z": page.A(pts[:, 2]), "i": page.A(i), "j": page.A(j), "k": page.A(k), "color": "#d62728", "opacity": 0.18,
                     "hoverinfo": "name"})
    for rel, d in found["cylinder"]:
        mesh_path = os.path.join(d, "cylinder_mesh.ply")
        if not os.path.exists(mesh_path):
            continue
        m = read_ascii_ply_mesh(mesh_path)
        if m is None or len(m[1]) == 0:
            continue
        v, tri = m
        data.append({"type": "mesh3d", "name": "reconstructed cylinder (%s)" % (rel or "."), "showlegend": True,
                     "x": page.A(v[:, 0]), "y": page.A(v[:, 1]), "z": page.A(v[:, 2]), "i": page.A(tri[:, 0]), "j": page.A(tri[:, 1]),
                     "k": page.A(tri[:, 2]), "color": "#1f77b4", "opacity": 0.25, "hoverinfo": "name"})
    for rel, d in found.get("exact", []):
        ex = (read_json(os.path.join(d, "report.json")) or {}).get("exact") or {}
        cs = [c["position"] for c in ex.get("centres", [])]
        if cs:
            c = np.asarray(cs, float)
            data.append({"type": "scatter3d", "mode": "markers", "name": "exact singular centres (%d, %s)" % (
                len(c), "certified" if ex.get("certified") else "not certified"),
                "x": page.A(c[:, 0]), "y": page.A(c[:, 1]), "z": page.A(c[:, 2]),
                "marker": {"size": 7, "color": "#d62728", "symbol": "x"}})
        missed = (ex.get("grid_cross_check") or {}).get("missed_by_grid") or []
        if missed:
            m = np.asarray(missed, float)
            data.append({"type": "scatter3d", "mode": "markers", "name": "missed by the grid search (%d)" % len(m),
                         "x": page.A(m[:, 0]), "y": page.A(m[:, 1]), "z": page.A(m[:, 2]),
                         "marker": {"size": 10, "color": "#ff7f0e", "symbol": "circle-open"}})
    if len(points):
        p = np.asarray(points, float)
        data.append({"type": "scatter3d", "mode": "markers", "name": "object points", "x": page.A(p[:, 0]), "y": page.A(p[:, 1]),
                     "z": page.A(p[:, 2]), "marker": {"size": 5, "color": "black", "symbol": "diamond"}})
    layout = {"title": {"text": "scene: points, cylinders, map samples"},
              "scene": {"aspectmode": "data", "xaxis": {"title": {"text": "x (m)"}}, "yaxis": {"title": {"text": "y (m)"}},
                        "zaxis": {"title": {"text": "z (m)"}}},
              "legend": {"x": 0, "y": 1}}
    if buttons:
        layout["updatemenus"] = [{"buttons": buttons, "direction": "down", "x": 1.0, "xanchor": "right", "y": 1.08, "showactive": True}]
    page.plot(data, layout, "The map samples in 3-D around the analytic (red) and reconstructed (blue) cylinders; "
              "the drop-down switches the colour between σ_min, cond, λ_min(F), det F, trace F and sign det L.", height=700)


def heatmap_section(page, planar, cyl):
    page.section("maps", "Planar maps", "Each planar map as a heat map (drop-down: the metric, log₁₀ for all but sign det L), "
                 "with the analytic cylinder's trace on the plane in red.")
    for name, summ, cols in planar:
        g = summ["grid"]
        nu, nv = g["u"]["n"], g["v"]["n"]
        if len(cols["x"]) != nu * nv:
            page.note("map '%s': %d samples, expected %d × %d: heat map skipped." % (html.escape(name), len(cols["x"]), nu, nv))
            continue
        u = np.linspace(g["u"]["lo"], g["u"]["hi"], nu)
        v = np.linspace(g["v"]["lo"], g["v"]["hi"], nv)
        valid = cols["valid"].reshape(nv, nu) > 0 if "valid" in cols else np.ones((nv, nu), bool)
        grids, buttons = {}, []
        for key, label, fields, tr in METRICS:
            vals, field = metric_values(cols, key, fields, tr)
            if vals is None:
                continue
            zz = np.where(valid, vals.reshape(nv, nu), np.nan)
            fin = zz[np.isfinite(zz)]
            if fin.size == 0:
                continue
            lo, hi = (float(np.percentile(fin, 1)), float(np.percentile(fin, 99.5))) if tr == "log" else (float(fin.min()), float(fin.max()))
            grids[key] = (zz, lo, hi if hi > lo else lo + 1, label + (" (log₁₀)" if tr == "log" else ""))
        if not grids:
            continue
        first = "sigma_min" if "sigma_min" in grids else next(iter(grids))
        zz, lo, hi, lab = grids[first]
        data = [{"type": "heatmap", "x": page.A(u), "y": page.A(v), "z": page.A(zz, 4), "zmin": lo, "zmax": hi, "colorscale": "Viridis",
                 "colorbar": {"title": {"text": lab}}, "hovertemplate": "u %{x:.3f}, v %{y:.3f}: %{z:.3f}<extra></extra>"}]
        for key, (z2, l2, h2, lab2) in grids.items():
            buttons.append({"label": lab2, "method": "restyle",
                            "args": [{"z": [page.A(z2, 4)], "zmin": l2, "zmax": h2, "colorbar.title.text": lab2}, [0]]})
        if cyl is not None and all(k in g for k in ("origin", "u_axis", "v_axis")):
            c, a, r = cyl
            o, eu, ev = (np.asarray(g[k], float) for k in ("origin", "u_axis", "v_axis"))
            tu, tv = conic_trace(o, eu, ev, cyl, (u[0], u[-1]), (v[0], v[-1]))
            if len(tu):
                data.append({"type": "scatter", "mode": "markers", "x": page.A(tu, 5), "y": page.A(tv, 5), "name": "analytic cylinder",
                             "marker": {"color": "red", "size": 2.5}, "hoverinfo": "skip"})
        layout = {"title": {"text": "map '%s' (%s)" % (name, g.get("shape", ""))},
                  "xaxis": {"title": {"text": "u (m)"}, "zeroline": False, "constrain": "domain"},
                  "yaxis": {"title": {"text": "v (m)"}, "scaleanchor": "x", "zeroline": False, "constrain": "domain"},
                  "legend": {"x": 0, "y": -0.15, "orientation": "h"},
                  "updatemenus": [{"buttons": buttons, "direction": "down", "x": 1.0, "xanchor": "right", "y": 1.12}]}
        page.plot(data, layout, "Map '%s': the selected metric over the plane; the red curve is where the plane cuts the analytic "
                  "singularity cylinder." % name, height=600)


def conic_trace(o, eu, ev, cyl, ur, vr, n=500):
    """Points where the plane o + u eu + v ev cuts the cylinder: zero crossings of rho^2 - r^2 along the rows
    and columns of an n x n grid, linearly interpolated (a few thousand points, not a dense grid)."""
    c, a, r = cyl
    uu, vv = np.linspace(ur[0], ur[1], n), np.linspace(vr[0], vr[1], n)
    U, V = np.meshgrid(uu, vv)
    p = o + U[..., None] * eu + V[..., None] * ev - c
    f = (p ** 2).sum(-1) - (p @ a) ** 2 - r * r
    pu, pv = [], []
    for F, X, Y, axis in ((f, U, V, 1), (f.T, U.T, V.T, 1)):
        a0, a1 = F[:, :-1], F[:, 1:]
        i, j = np.nonzero(a0 * a1 < 0)
        w = a0[i, j] / (a0[i, j] - a1[i, j])
        pu.append(X[i, j] + w * (X[i, j + 1] - X[i, j]))
        pv.append(Y[i, j] + w * (Y[i, j + 1] - Y[i, j]))
    return np.concatenate(pu), np.concatenate(pv)


def crossings_from(t, d):
    s = np.sign(d)
    idx = np.nonzero((s[:-1] * s[1:]) < 0)[0]
    out = []
    for k in idx:
        w = d[k] / (d[k] - d[k + 1])
        out.append((k, t[k] + w * (t[k + 1] - t[k])))
    return out


def servo_section(page, found, cyl, points):
    page.section("servo", "Servo experiments", "Every experiment's camera path in 3-D around the cylinder (crossings marked ×), "
                 "then the time plots the paper draws: image errors, the applied velocity v, ‖v_classical‖ = ‖−λL⁺e‖ "
                 "(not applied), σ_min(L) and the active-vision metric, with the cylinder crossings as dashed lines.")
    runs = []
    for rel, d in found["servo"]:
        cols, n = read_csv_columns(os.path.join(d, "steps.csv"))
        if n == 0:
            continue
        runs.append((rel, os.path.basename(d) or rel, cols, read_json(os.path.join(d, "scene.json"))))
    data = []
    for q, (rel, name, s, sc) in enumerate(runs):
        col = COLOURS[q % len(COLOURS)]
        data.append({"type": "scatter3d", "mode": "lines", "name": name, "x": page.A(s["cx"]), "y": page.A(s["cy"]), "z": page.A(s["cz"]),
                     "line": {"color": col, "width": 5}, "customdata": page.A(s["t"], 5),
                     "hovertemplate": "t %{customdata:.2f} s<br>x %{x:.3f}, y %{y:.3f}, z %{z:.3f}<extra>" + name + "</extra>"})
        cr = crossings_from(s["t"], s["cyl_distance"]) if "cyl_distance" in s else []
        if cr:
            k = np.array([c[0] for c in cr])
            data.append({"type": "scatter3d", "mode": "markers", "name": name + ": crossings", "legendgroup": name,
                         "x": page.A(s["cx"][k]), "y": page.A(s["cy"][k]), "z": page.A(s["cz"][k]),
                         "marker": {"size": 6, "color": col, "symbol": "x"}})
    if runs:
        sc = runs[0][3]
        data.append({"type": "scatter3d", "mode": "markers+text", "name": "start / desired", "x": [sc["start_centre"][0], sc["desired_centre"][0]],
                     "y": [sc["start_centre"][1], sc["desired_centre"][1]], "z": [sc["start_centre"][2], sc["desired_centre"][2]],
                     "text": ["start", "desired"], "marker": {"size": 5, "color": "black"}})
    if cyl is not None and runs:
        zmax = max(float(np.nanmax(r[2]["cz"])) for r in runs)
        c, a, rr = cyl
        pts, i, j, k = cylinder_mesh(cyl, 0.0, max(zmax - float(c @ a), 0.2) if abs(a[2]) > 0.9 else 1.0)
        data.append({"type": "mesh3d", "name": "analytic cylinder", "showlegend": True, "x": page.A(pts[:, 0]), "y": page.A(pts[:, 1]),
                     "z": page.A(pts[:, 2]), "i": page.A(i), "j": page.A(j), "k": page.A(k), "color": "#d62728", "opacity": 0.18, "hoverinfo": "name"})
    if len(points):
        p = np.asarray(points, float)
        data.append({"type": "scatter3d", "mode": "markers", "name": "object points", "x": page.A(p[:, 0]), "y": page.A(p[:, 1]),
                     "z": page.A(p[:, 2]), "marker": {"size": 4, "color": "black", "symbol": "diamond"}})
    if runs:
        page.plot(data, {"title": {"text": "camera paths"}, "scene": {"aspectmode": "data", "xaxis": {"title": {"text": "x (m)"}},
                  "yaxis": {"title": {"text": "y (m)"}}, "zaxis": {"title": {"text": "z (m)"}}}},
                  "Camera centre of every servo experiment from start to end around the analytic cylinder (red); × marks a crossing.",
                  height=650)
    for rel, name, s, sc in runs:
        t = s["t"]
        npts = len(sc.get("points", []))
        rows = [("image error p − p*", [("e_x%d" % (i + 1), "e_x%d" % (i + 1)) for i in range(npts)] + [("e_y%d" % (i + 1), "e_y%d" % (i + 1)) for i in range(npts)], "linear"),
                ("v (m/s, rad/s)", [(k, k) for k in ("vx", "vy", "vz", "wx", "wy", "wz")], "linear"),
                ("‖v_classical‖", [("vc_norm", "‖v_classical‖"), ("v_norm", "‖v‖ applied")], "log"),
                ("σ_min(L)", [("sigma_min", "σ_min(L)")], "log"),
                ("d (m)", [("cyl_distance", "signed distance to the cylinder (m)")] if "cylinder" in sc or "singular_distance" not in s
                 else [("singular_distance", "distance to the nearest singular centre (m)")], "distance"),
                ("metric", [("av_metric", "active-vision metric (%s)" % sc.get("metric", "")) if "metric" in sc and np.isfinite(s.get("av_metric", np.array([np.nan]))).any()
                            else ("trace_F", "trace F")], "log")]
        # scene.json's title is "<experiment>: <description>": the name once, not "eq19: eq19: ...".
        full = sc.get("title") or name
        data, layout = [], {"title": {"text": full if full.split(":")[0] == name else "%s: %s" % (name, full)}, "hovermode": "x unified",
                            "legend": {"font": {"size": 10}}, "showlegend": True}
        n = len(rows)
        gap = 0.03
        hgt = (1 - gap * (n - 1)) / n
        for r, (label, series, scale) in enumerate(rows):
            ax = "" if r == 0 else str(r + 1)
            top = 1 - r * (hgt + gap)
            layout["yaxis" + ax] = {"domain": [top - hgt, top], "title": {"text": label, "font": {"size": 10}},
                                    "type": "linear" if scale == "distance" else scale}
            if scale == "distance":  # the zero line (the cylinder) always in view, not an auto-scale around the data
                layout["yaxis" + ax].update({"zeroline": True, "zerolinecolor": "purple", "zerolinewidth": 1.5, "rangemode": "tozero"})
            layout["xaxis" + ax] = {"anchor": "y" + ax, "matches": "x" if r else None, "showticklabels": r == n - 1}
            if r == n - 1:
                layout["xaxis" + ax]["title"] = {"text": "t (s)"}
            for q, (key, lab) in enumerate(series):
                if key not in s:
                    continue
                yv = np.abs(s[key]) if scale == "log" else s[key]
                data.append({"type": "scatter", "mode": "lines", "x": page.A(t, 5), "y": page.A(yv, 5), "name": lab,
                             "xaxis": "x" + ax, "yaxis": "y" + ax, "line": {"width": 1.3, "color": COLOURS[q % len(COLOURS)]},
                             "legendgroup": str(r)})
        shapes = []
        if "cyl_distance" in s:
            for _, tc in crossings_from(t, s["cyl_distance"]):
                shapes.append({"type": "line", "xref": "x", "yref": "paper", "x0": tc, "x1": tc, "y0": 0, "y1": 1,
                               "line": {"color": "purple", "dash": "dash", "width": 1}})
        for a in list(layout):
            if a.startswith("xaxis") and layout[a].get("matches") is None:
                layout[a].pop("matches", None)
        layout["shapes"] = shapes
        page.plot(data, layout, "Servo '%s': the paper's time plots; %d cylinder crossing(s) (dashed)." % (name, len(shapes)), height=900)


def validate_section(page, found):
    page.section("validate", "Validation campaign", "Start positions coloured by outcome, per controller; distributions of the "
                 "peaks and minima; the pose-estimation check against the Cramér–Rao bound.")
    for rel, d in found["validate"]:
        camp = read_json(os.path.join(d, "campaign.json"))
        with open_input(os.path.join(d, "runs.csv"), newline="") as f:
            runs = list(csv.DictReader(f))
        names = [c["name"] for c in camp.get("controllers", [])]
        if not runs or not names:
            continue
        cyl = cylinder_from(camp.get("cylinder"))
        # The view down the cylinder's axis (world x-y for a horizontal plane): the cylinder is the circle drawn.
        centres = np.asarray(camp.get("singular_centres", []), float).reshape(-1, 3)  # n >= 4: isolated centres
        frame = top_view_frame(camp.get("cylinder") if cyl is not None else None, len(centres) > 0)
        data, layout = [], {"title": {"text": "start positions by outcome: " + frame["title"]},
                            "legend": {"orientation": "h", "y": -0.25}, "margin": {"t": 90}}
        n = len(names)
        for q, name in enumerate(names):
            ax = "" if q == 0 else str(q + 1)
            x0, x1 = q / n + 0.01, (q + 1) / n - 0.01
            layout["xaxis" + ax] = {"domain": [x0, x1], "anchor": "y" + ax, "title": {"text": frame["xlabel"], "font": {"size": 10}}}
            layout["yaxis" + ax] = {"anchor": "x" + ax, "scaleanchor": "x" + ax,
                                    "title": {"text": frame["ylabel"], "font": {"size": 10}} if q == 0 else None}
            # The controller's name over its panel (an annotation: the axis title holds the unit).
            layout.setdefault("annotations", []).append({"text": name, "xref": "paper", "yref": "paper", "x": (x0 + x1) / 2,
                                                         "y": 1.02, "xanchor": "center", "yanchor": "bottom", "showarrow": False})
            sel = [r for r in runs if r["controller"] == name]
            for oc, colour in OUTCOME_COLOURS.items():
                pts = [r for r in sel if r["outcome"] == oc]
                if not pts:
                    continue
                pu, pw = project(frame, np.array([[float(r[k]) for k in ("cx", "cy", "cz")] for r in pts]))
                data.append({"type": "scatter", "mode": "markers", "x": page.A(pu, 5), "y": page.A(pw, 5),
                             "marker": {"color": colour, "size": 7, "line": {"width": [1.5 if int(r["crossings"]) > 0 else 0 for r in pts], "color": "black"}},
                             "name": oc, "legendgroup": oc, "showlegend": q == 0, "xaxis": "x" + ax, "yaxis": "y" + ax,
                             "text": ["run %s, crossings %s, peak ‖v_cl‖ %.3g" % (r["run"], r["crossings"], float(r["peak_v_classical"])) for r in pts],
                             "hovertemplate": "%{text}<extra>" + name + "</extra>"})
            if cyl is not None:
                cu, cw = cylinder_circle(frame, camp["cylinder"], 121)
                data.append({"type": "scatter", "mode": "lines", "x": page.A(cu, 5), "y": page.A(cw, 5),
                             "line": {"color": "black", "width": 1}, "name": "cylinder", "legendgroup": "cyl", "showlegend": q == 0,
                             "xaxis": "x" + ax, "yaxis": "y" + ax, "hoverinfo": "skip"})
            if len(centres):
                cu, cw = project(frame, centres)
                data.append({"type": "scatter", "mode": "markers", "x": page.A(cu, 5), "y": page.A(cw, 5),
                             "marker": {"color": "#d62728", "symbol": "x", "size": 10}, "name": "singular centres",
                             "legendgroup": "centres", "showlegend": q == 0, "xaxis": "x" + ax, "yaxis": "y" + ax})
        page.plot(data, layout, "Start positions seen from above, one panel per controller, coloured by outcome; a black ring marks "
                  "a run that crossed the cylinder" + (" (n >= 4: that came within the near-miss radius of a singular centre, "
                  "marked x)" if len(centres) else "") + ".", height=420)
        keys = [("peak_v_classical", "peak ‖v_classical‖"), ("peak_v", "peak ‖v‖"), ("min_abs_distance", "min |d| (m)"), ("min_sigma_min", "min σ_min(L)")]
        data, layout = [], {"title": {"text": "distributions (log₁₀ of the value)"}, "barmode": "overlay"}
        for q, (key, label) in enumerate(keys):
            ax = "" if q == 0 else str(q + 1)
            layout["xaxis" + ax] = {"domain": [q / 4 + 0.02, (q + 1) / 4 - 0.02], "anchor": "y" + ax, "title": {"text": "log₁₀ " + label}}
            layout["yaxis" + ax] = {"anchor": "x" + ax, "title": {"text": "runs"} if q == 0 else None}
            for k, name in enumerate(names):
                v = [float(r[key]) for r in runs if r["controller"] == name and float(r[key]) > 0]
                data.append({"type": "histogram", "x": page.A(np.log10(v), 5), "name": name, "legendgroup": name, "showlegend": q == 0,
                             "opacity": 0.55, "marker": {"color": COLOURS[k % len(COLOURS)]}, "xaxis": "x" + ax, "yaxis": "y" + ax, "nbinsx": 25})
        page.plot(data, layout, "Per controller, the distributions of peak ‖v_classical‖, peak ‖v‖, the closest approach to the "
                  "cylinder and the smallest σ_min(L) over the runs.", height=380)
        pc = os.path.join(d, "pose_check.csv")
        if os.path.exists(pc):
            with open_input(pc, newline="") as f:
                rows = list(csv.DictReader(f))
            if rows:
                dist = np.maximum(np.abs([float(r["distance"]) for r in rows]), 1e-6)
                ratio = np.maximum([float(r["trace_ratio"]) for r in rows], 1e-6)
                lo = np.minimum(np.maximum([float(r["ratio_lo"]) for r in rows], 1e-6), ratio)
                hi = np.maximum(np.maximum([float(r["ratio_hi"]) for r in rows], 1e-6), ratio)
                ratio_all = np.maximum([float(r["trace_ratio_all"]) for r in rows], 1e-6)
                verdict = np.array([r["verdict"] for r in rows])
                conv = np.array([float(r["converged"]) / max(1.0, float(r["samples"])) for r in rows])
                colours = {"consistent": "green", "above": "red", "below": "blue", "undefined": "gray"}
                words = {"consistent": "consistent with the bound", "above": "above the bound (not efficient)",
                         "below": "below the bound", "undefined": "undefined"}
                data = []
                for v, colour in colours.items():
                    m = verdict == v
                    if not m.any():
                        continue
                    data.append({"type": "scatter", "mode": "markers", "x": page.A(dist[m], 5), "y": page.A(ratio[m], 5),
                                 "name": "%s (%d)" % (words[v], m.sum()), "marker": {"color": colour, "size": 7},
                                 "error_y": {"type": "data", "symmetric": False, "array": page.A(hi[m] - ratio[m], 5),
                                             "arrayminus": page.A(ratio[m] - lo[m], 5), "thickness": 1, "width": 0},
                                 "customdata": page.A(conv[m], 3),
                                 "hovertemplate": "|d| %{x:.3g} m, MSE/CRB %{y:.3g}, converged %{customdata:.0%}<extra></extra>"})
                data.append({"type": "scatter", "mode": "markers", "x": page.A(dist, 5), "y": page.A(ratio_all, 5),
                             "name": "with the non-converged runs", "marker": {"color": "black", "size": 6, "symbol": "circle-open"},
                             "hovertemplate": "|d| %{x:.3g} m, MSE/CRB with the non-converged runs %{y:.3g}<extra></extra>"})
                layout = {"title": {"text": "pose estimation vs the Cramér–Rao bound"}, "xaxis": {"type": "log", "title": {"text": "|distance to the cylinder| (m)"}},
                          "yaxis": {"type": "log", "title": {"text": "tr(MSE) / tr(F⁻¹), 95 % interval"}},
                          "shapes": [{"type": "line", "xref": "paper", "x0": 0, "x1": 1, "yref": "y", "y0": 1, "y1": 1,
                                      "line": {"color": "black", "width": 1}}]}
                page.plot(data, layout, "Empirical pose-estimation MSE over the Cramér–Rao bound along trajectories against the distance "
                          "to the cylinder, with each point's 95 % interval for its number of estimates (Satterthwaite χ²): "
                          "consistent with the bound (green), above it (red: not efficient), below it (blue: the bias of keeping "
                          "only converged estimates); open circles: the ratio with the non-converged runs.", height=450)
        exploration_plots(page, d)


def exploration_plots(page, d):
    """The frontier bisections (frontier.json with search: bisect) and the searches (search.json, search.csv)."""
    fp = os.path.join(d, "frontier.json")
    fr = read_json(fp) if os.path.exists(fp) else None
    if fr and fr.get("search") == "bisect" and fr.get("rows"):
        data = []
        for k, row in enumerate(fr["rows"]):
            x = [p["value"] for p in row["probes"]]
            name = row["combination"] + "".join(" %s=%s" % kv for kv in sorted(row.get("other_axes", {}).items()))
            for key, dash in (("avoidance", "solid"), ("success", "dot")):
                data.append({"type": "scatter", "mode": "lines+markers", "x": x, "y": [p[key]["value"] for p in row["probes"]],
                             "name": name + " " + key, "legendgroup": name, "line": {"dash": dash, "color": COLOURS[k % len(COLOURS)]},
                             "visible": True if k < 4 else "legendonly"})
        page.plot(data, {"title": {"text": "frontier bisection: rates of every probe"},
                         "xaxis": {"type": "log", "title": {"text": fr["axis"]}}, "yaxis": {"title": {"text": "rate"}, "range": [-0.03, 1.03]}},
                  "Per combination (legend; the first four shown), the avoidance (solid) and success (dotted) rate of every probe of "
                  "the bisection against %s; frontier.md has the brackets with Wilson intervals." % fr["axis"], height=480)
    sp = os.path.join(d, "search.json")
    if os.path.exists(sp):
        rows = []
        for srch in read_json(sp):
            b = srch.get("best") or {}
            vals = ", ".join("%s = %.3g" % kv for kv in sorted((b.get("values") or {}).items()))
            def ci(e):
                return "%.0f %% [%.1f, %.1f]" % (100 * e["value"], 100 * e["ci95"][0], 100 * e["ci95"][1]) if e else "—"
            rows.append("<tr><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td></tr>" % (
                html.escape(srch["name"]), srch.get("evaluations", 0), html.escape(vals), ci(b.get("success")), ci(b.get("avoidance")),
                "yes" if srch.get("best_meets_subject_to") else "no"))
        page.note("<table><tr><th>search</th><th>evaluations</th><th>best setting</th><th>success</th><th>avoidance</th>"
                  "<th>meets subject_to</th></tr>%s</table>" % "".join(rows))
        tp = os.path.join(d, "search.csv")
        if os.path.exists(tp):
            with open_input(tp, newline="") as f:
                tr = list(csv.DictReader(f))
            fixed = {"search", "index", "phase", "runs", "success", "success_lo", "success_hi", "avoidance", "avoidance_lo",
                     "avoidance_hi", "median_min_distance", "worst_min_distance", "median_peak_v_classical",
                     "max_peak_v_classical", "clearance", "surrogate", "meets", "best"}
            keys = [k for k in (tr[0].keys() if tr else []) if k not in fixed]
            if len(keys) >= 2:
                data = []
                for k, name in enumerate(sorted(set(r["search"] for r in tr))):
                    pts = [r for r in tr if r["search"] == name and r[keys[0]] and r[keys[1]]]
                    data.append({"type": "scatter", "mode": "markers", "name": name,
                                 "x": [float(r[keys[0]]) for r in pts], "y": [float(r[keys[1]]) for r in pts],
                                 "marker": {"color": [float(r["avoidance"]) for r in pts], "colorscale": "Viridis", "cmin": 0, "cmax": 1,
                                            "symbol": ["circle" if r["meets"] == "1" else "x" for r in pts], "size": 7,
                                            "colorbar": {"title": {"text": "avoidance"}} if k == 0 else None},
                                 "text": ["success %.2f, avoidance %.2f" % (float(r["success"]), float(r["avoidance"])) for r in pts],
                                 "hovertemplate": "%{text}<extra>" + name + "</extra>"})
                page.plot(data, {"title": {"text": "searches: evaluated points"}, "xaxis": {"type": "log", "title": {"text": keys[0]}},
                                 "yaxis": {"type": "log", "title": {"text": keys[1]}}},
                          "Every evaluation of every search in (%s, %s), coloured by avoidance; circles meet subject_to, crosses "
                          "do not (search.csv)." % (keys[0], keys[1]), height=480)


def temporal_section(page, found):
    page.section("temporal", "Temporal uncertainty", "Trace of the pose covariance along each trajectory (log scale): the single "
                 "image F⁻¹ (infinite on the cylinder, drawn at the top), the finite window, the causal filter and the batch "
                 "smoother; Monte Carlo smoother runs as dots; crossings dashed.")
    for rel, d in found["temporal"]:
        cols, n = read_csv_columns(os.path.join(d, "temporal.csv"))
        if n == 0:
            continue
        summ = read_json(os.path.join(d, "temporal_summary.json")) if os.path.exists(os.path.join(d, "temporal_summary.json")) else {}
        name = os.path.basename(d) or rel or "trajectory"
        t = cols["t"]
        fin = np.concatenate([cols[g + "_trace"][np.isfinite(cols[g + "_trace"])] for g in ("single", "batch", "filter", "window") if g + "_trace" in cols])
        cap = float(fin.max()) * 10 if fin.size else 1.0
        data = []
        for q, (g, lab) in enumerate([("single", "single image F⁻¹"), ("window", "window (W = %s)" % summ.get("window_steps", "?")),
                                      ("filter", "filter (causal)"), ("batch", "batch smoother")]):
            if g + "_trace" not in cols:
                continue
            y = np.where(np.isfinite(cols[g + "_trace"]), cols[g + "_trace"], cap)
            data.append({"type": "scatter", "mode": "lines", "x": page.A(t, 5), "y": page.A(y, 5), "name": lab,
                         "line": {"color": ["#d62728", "#ff7f0e", "#2ca02c", "#1f77b4"][q]}})
        if "mc_trace" in cols:
            mc = np.where(cols["mc_trace"] > 0, cols["mc_trace"], np.nan)
            data.append({"type": "scatter", "mode": "markers", "x": page.A(t, 5), "y": page.A(mc, 5), "name": "Monte Carlo smoother",
                         "marker": {"size": 3, "color": "black"}})
        if "cyl_distance" in cols:
            data.append({"type": "scatter", "mode": "lines", "x": page.A(t, 5), "y": page.A(cols["cyl_distance"], 5), "name": "signed distance to the cylinder",
                         "yaxis": "y2", "line": {"color": "gray", "width": 1}})
        shapes = [{"type": "line", "xref": "x", "yref": "paper", "x0": c["t"], "x1": c["t"], "y0": 0, "y1": 1,
                   "line": {"color": "purple", "dash": "dash", "width": 1}} for c in summ.get("crossings", [])]
        layout = {"title": {"text": "trajectory '%s': %d crossing(s)" % (name, len(shapes))}, "shapes": shapes,
                  "xaxis": {"title": {"text": "t (s)"}}, "yaxis": {"type": "log", "title": {"text": "trace of the covariance"}, "domain": [0.3, 1]},
                  # The distance with its zero line (the cylinder) in view: a constant 0.048 m reads as 0.048, not 0.
                  "yaxis2": {"domain": [0, 0.22], "anchor": "x", "title": {"text": "d (m)"}, "zeroline": True,
                             "zerolinecolor": "purple", "rangemode": "tozero"}, "hovermode": "x unified"}
        page.plot(data, layout, "Trajectory '%s': single-image versus temporal pose uncertainty; %d crossing(s) of the cylinder (dashed)." % (name, len(shapes)), height=560)


# --- main --------------------------------------------------------------------------------------------------

def decimate(maps, max_points):
    total = sum(int(c["_valid"].sum()) for _, c in maps)
    stride = max(1, int(math.ceil(total / max_points))) if max_points > 0 else 1
    shown = 0
    for _, c in maps:
        idx = np.nonzero(c["_valid"])[0][::stride]
        keep = np.zeros(len(c["_valid"]), bool)
        keep[idx] = True
        c["_keep"] = keep
        shown += len(idx)
    return total, shown, stride


def main(argv):
    """The page of DIR; a file of DIR that is not what vsing writes is one InputError line naming it."""
    vsing_files.last_input = None
    try:
        return make_page(argv)
    except InputError:
        raise
    except (KeyError, ValueError, TypeError, IndexError, AttributeError, OverflowError) as e:
        where = vsing_files.last_input or (argv[0] if argv else "report")
        raise InputError("%s: unexpected content (%s: %s), expected the file vsing wrote" % (where, type(e).__name__, e)) from None


def make_page(argv):
    args = list(argv)
    out, max_points = None, MAX_POINTS
    allow_empty = "--allow-empty" in args
    args = [a for a in args if a != "--allow-empty"]
    try:
        if "--out" in args:
            k = args.index("--out")
            out = args[k + 1]
            del args[k:k + 2]
        if "--max-points" in args:
            k = args.index("--max-points")
            max_points = int(args[k + 1])
            del args[k:k + 2]
    except (IndexError, ValueError):
        sys.stderr.write(__doc__)
        return 2
    if len(args) != 1 or max_points < 1:
        sys.stderr.write(__doc__)
        return 2
    root = args[0]
    if not os.path.isdir(root):
        sys.stderr.write("report_html.py: %s: expected a vsing output directory\n" % root)
        return 1
    out = out or os.path.join(root, "report.html")
    vsing_files.check_output(out)  # before any work: a link at report.html is refused, not replaced
    try:
        import plotly.offline
    except ImportError:
        remove_output(out)  # a page of an earlier run would describe other results (a link there: refused)
        sys.stderr.write("report_html.py: python3-plotly is not installed: report.html skipped\n")
        return 0
    t0 = time.perf_counter()
    found = discover(root)
    summary = read_json(os.path.join(root, "summary.json")) if os.path.exists(os.path.join(root, "summary.json")) else {}

    # The scene (points, analytic cylinder) from whichever file has it.
    points, cyl = [], None
    maps, planar = [], []
    for rel, name, sj, data_path in found["maps"]:
        s = read_json(sj)
        if not isinstance(s, dict) or not isinstance(s.get("grid", {}), dict) or not isinstance(s.get("scene", {}), dict):
            raise InputError("%s: expected the map summary vsing writes (an object with 'grid' and 'scene' objects)" % sj)
        if "grid" not in s:
            continue
        cols = read_pcd(data_path) if data_path.endswith(".pcd") else read_csv_columns(data_path)[0]
        if not all(k in cols for k in ("x", "y", "z")):
            continue
        cols["_valid"] = (cols["valid"] > 0) if "valid" in cols else np.ones(len(cols["x"]), bool)
        label = name if not rel or rel == "maps" else rel + "/" + name
        maps.append((label, cols))
        if "u" in s["grid"]:
            planar.append((label, s, cols))
        sc = s.get("scene", {})
        points = points or sc.get("points", [])
        cyl = cyl or cylinder_from(sc.get("cylinder"))
    for rel, d in found["cylinder"]:
        rep = read_json(os.path.join(d, "report.json"))
        points = points or rep.get("object_points", [])
        cyl = cyl or cylinder_from(rep.get("analytic"))
    for rel, d in found["servo"] + found["validate"]:
        f = os.path.join(d, "scene.json") if os.path.exists(os.path.join(d, "scene.json")) else os.path.join(d, "campaign.json")
        sc = read_json(f)
        points = points or sc.get("points", [])
        cyl = cyl or cylinder_from(sc.get("cylinder"))
    total, shown, stride = decimate(maps, max_points)
    stride_note = ("Showing all %d valid map samples (invalid poses, with a point behind the camera, are left out)." % total if stride == 1 else
                   "Showing %d of %d valid map samples (every %d-th, to keep the page under ~%d points; invalid poses left out)." % (shown, total, stride, max_points))

    page = Page()
    if maps or points:
        scene_section(page, found, {"maps": maps, "cylinder": cyl, "points": points, "zmax": 1.0}, stride_note)
    if planar:
        heatmap_section(page, planar, cyl)
    if found["servo"]:
        servo_section(page, found, cyl, points)
    if found["validate"]:
        validate_section(page, found)
    if found["temporal"]:
        temporal_section(page, found)
    if not page.sections and allow_empty:
        page.section("empty", "Nothing to plot", "This run wrote no maps, cylinder, servo, validation or temporal outputs "
                     "(only some stages ran): the numbers are in summary.json.")
    if not page.sections:
        sys.stderr.write("report_html.py: %s: no vsing outputs found (maps, cylinder, servo, validate or temporal)\n" % root)
        return 1
    name = summary.get("scenario", os.path.basename(os.path.abspath(root)))
    header = "<p>vsing output directory <code>%s</code>%s. Numbers: <code>summary.json</code>, curated tables: " \
             "<a href=\"report.md\">report.md</a>.</p>" % (html.escape(os.path.basename(os.path.abspath(root))),
                                                          (", scenario <b>%s</b>" % html.escape(str(name))) if summary else "")
    text = page.render("vsing report: %s" % name, header, plotly.offline.get_plotlyjs())
    write_atomic(out, text)  # through a vsing temporary; a link or FIFO at report.html is refused
    print("report_html: %s (%d plots, %.1f MB, %.1f s)" % (out, page.figures, len(text.encode()) / 1e6, time.perf_counter() - t0), file=sys.stderr)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except InputError as e:
        sys.stderr.write("report_html.py: %s\n" % e)
        sys.exit(1)
