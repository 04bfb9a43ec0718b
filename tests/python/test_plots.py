# vsing.plots draws the report's figures from in-memory results with analysis/'s own functions: the data it
# hands them equals what `vsing servo` writes to steps.csv and scene.json (so a notebook and the report draw
# the same picture of the same numbers), and the figures show the numbers they claim to show.
import json
import math
import subprocess

import numpy as np
import pytest

import vsing
import vsing.plots
from conftest import POINTS

CAMERA = dict(fx=800, fy=800, u0=320, v0=240, width=640, height=480)  # paper_servo.yaml's camera


def circumradius(p):
    # R = abc / (4K), the triangle's circumradius by hand (Heron's area), independent of vsing.
    a, b, c = (np.linalg.norm(p[i] - p[j]) for i, j in ((1, 2), (0, 2), (0, 1)))
    s = (a + b + c) / 2
    return a * b * c / (4 * math.sqrt(s * (s - a) * (s - b) * (s - c)))


def circumcentre_xy(p):
    # The circumcentre of three points of the plane z = 0: the textbook determinant formula.
    (ax, ay), (bx, by), (cx, cy) = p[0, :2], p[1, :2], p[2, :2]
    d = 2 * (ax * (by - cy) + bx * (cy - ay) + cx * (ay - by))
    ux = ((ax * ax + ay * ay) * (by - cy) + (bx * bx + by * by) * (cy - ay) + (cx * cx + cy * cy) * (ay - by)) / d
    uy = ((ax * ax + ay * ay) * (cx - bx) + (bx * bx + by * by) * (ax - cx) + (cx * cx + cy * cy) * (bx - ax)) / d
    return np.array([ux, uy])


@pytest.fixture(scope="module")
def eq19(tmp_path_factory, vsing_bin, data_dir):
    scenario = data_dir / "scenarios" / "paper_servo.yaml"
    out = tmp_path_factory.mktemp("servo")
    r = subprocess.run([vsing_bin, "servo", str(scenario), "-o", str(out), "--only", "eq19", "--no-figures",
                        "--no-variants", "--no-clouds"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return vsing.Scenario.load(scenario).servo("eq19"), out / "eq19"


def test_servo_columns_are_steps_csv(eq19):
    tr, d = eq19
    steps = vsing.plots._script("servo_figures").load_csv(str(d / "steps.csv"))
    cols = vsing.plots.servo_columns(tr)
    assert len(cols["t"]) == len(steps["t"]) > 100
    for k, v in cols.items():
        # steps.csv prints 17 significant digits (round trip); vc_norm is Eigen's norm there, numpy's here.
        np.testing.assert_allclose(v, steps[k], rtol=1e-14, atol=1e-300, err_msg=k)


def test_servo_scene_is_scene_json(eq19):
    tr, d = eq19
    ref = json.loads((d / "scene.json").read_text())
    sc = vsing.plots.servo_scene(tr, POINTS, desired=ref["desired_centre"], camera=CAMERA, title=ref["title"])
    for k in ("points", "start_centre", "desired_centre", "desired_xy", "goal"):
        np.testing.assert_allclose(np.asarray(sc[k], float), np.asarray(ref[k], float), rtol=1e-12, atol=1e-15, err_msg=k)
    assert sc["camera"] == {k: float(v) for k, v in ref["camera"].items()}
    assert sc["metric"] == ref["metric"] == "lambda_min"
    np.testing.assert_allclose(sc["cylinder"]["center"], ref["cylinder"]["center"], atol=1e-15)
    assert abs(sc["cylinder"]["radius"] - ref["cylinder"]["radius"]) < 1e-15
    # Without `desired`, the position task's goal stands for the desired pose (eq19's goal is the desired pose).
    np.testing.assert_allclose(vsing.plots.servo_scene(tr, POINTS)["desired_centre"], ref["desired_centre"], atol=1e-12)


def test_servo_figures_draw_the_circumcircle_and_the_path(eq19):
    tr, _ = eq19
    figs = vsing.plots.servo(tr, POINTS, camera=CAMERA)
    assert list(figs) == ["top_view", "image", "errors", "v_classical", "metric"]
    lines = {ln.get_label(): ln for ln in figs["top_view"].axes[0].get_lines()}
    circle = np.column_stack(lines["singularity cylinder"].get_data())
    np.testing.assert_allclose(np.linalg.norm(circle - circumcentre_xy(POINTS), axis=1), circumradius(POINTS), rtol=1e-9)
    path = np.column_stack(lines["camera centre"].get_data())
    np.testing.assert_array_equal(path, tr.pose[:, :2])
    # ‖v_classical‖'s peak in the title is the trajectory's.
    title = figs["v_classical"].axes[0].get_title()
    assert f"{np.linalg.norm(tr.v_classical, axis=1).max():.3g}" in title


def test_map_heatmap_shows_log10_sigma_min():
    m = vsing.sweep(POINTS, slice="z=0.5", extent=(-0.2, 0.2, -0.2, 0.2), resolution=41, fields=["sigma_min", "valid"])
    figs = vsing.plots.map_heatmaps(m)
    assert "log10_sigma_min" in figs
    img = figs["log10_sigma_min"].axes[0].get_images()[0].get_array()
    with np.errstate(divide="ignore"):
        want = np.log10(np.abs(m.grid("sigma_min")))
    want[~np.isfinite(want)] = np.nan  # a sample exactly on the cylinder (σ_min = 0) is left blank
    np.testing.assert_allclose(np.ma.filled(img, np.nan), want, rtol=1e-12, equal_nan=True)
    with pytest.raises(ValueError, match="planar"):
        vsing.plots.map_heatmaps(vsing.sweep(POINTS, slice="box", extent=(-0.1, 0.1, -0.1, 0.1, 0.4, 0.5),
                                             resolution=(5, 5, 3), fields=["sigma_min"]))


def test_cylinder_figure_draws_the_fitted_radius():
    r = vsing.reconstruct_cylinder(points=POINTS)
    figs = vsing.plots.cylinder(r)
    assert set(figs) == {"cylinder_top", "cylinder_3d"}
    lines = {ln.get_label(): ln for ln in figs["cylinder_top"].axes[0].get_lines()}
    # The top view is drawn in the frame (u, v) of the plane normal to the axis, centred on the analytic axis
    # point: the circumcircle is a circle of the circumradius about the origin.
    ana = np.column_stack(lines["analytic circumcircle"].get_data())
    np.testing.assert_allclose(np.linalg.norm(ana, axis=1), circumradius(POINTS), rtol=1e-9)


def tiny_campaign(controller):
    return vsing.Scenario.from_dict({
        "name": "plots_grid", "points": POINTS.tolist(),
        "validate": {"seed": 3, "count": 2, "dt": 0.05, "duration": 2.0, "cloud_stride": 0, "bootstrap": 20,
                     "region": {"kind": "shell", "distance": [0.03, 0.25], "height": [0.35, 0.6]},
                     "desired": {"centre": [-0.28, -0.04, 0.50], "look_at": "centroid"},
                     "pose_check": {"enabled": False}, "controllers": [controller]}})


def test_grid_heatmaps_show_the_grid_rates():
    ctrl = {"visual": {"weight": 1, "gain": 1}, "active_vision": {"weight": 0.01, "gain": 0.1}}
    v = tiny_campaign({"name": "av", "grid": {"active_vision.weight": [0.001, 0.01, 0.1]}, "controller": ctrl}).validate()
    figs = vsing.plots.grid_heatmaps(v)
    assert set(figs) == {"grid_avoidance", "grid_success"}
    img = np.ma.filled(figs["grid_avoidance"].axes[0].get_images()[0].get_array(), np.nan)
    order = np.argsort(np.asarray(v.grid["active_vision.weight"], float))
    np.testing.assert_allclose(img.ravel(), np.asarray(v.grid["avoidance"], float)[order])
    with pytest.raises(ValueError, match="no grid"):
        vsing.plots.grid_heatmaps(tiny_campaign({"name": "av", "controller": ctrl}).validate())


def test_singular_set_figure_draws_every_centre():
    pts = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.6, 0.4, 0.0], [0.3, 0.9, 0.3]])  # IJCV 2021 scene 1
    s = vsing.singular_set(pts)
    t = np.linspace(-0.1, 0.1, 5)
    figs = vsing.plots.singular_set(s, pts, {"line": (t, np.abs(t) + 1e-16)})
    assert set(figs) == {"singular_set_3d", "singular_profile"}
    ax = figs["singular_set_3d"].axes[0]
    # One scatter for the points, one for O, one per centre: the centres drawn are the set's positions.
    drawn = [np.asarray(c._offsets3d, float).T for c in ax.collections]
    centres = np.vstack([d for d in drawn if d.shape == (1, 3)])
    for p in s.positions:
        assert np.min(np.linalg.norm(centres - p, axis=1)) < 1e-12
    line = figs["singular_profile"].axes[0].get_lines()[0]
    np.testing.assert_allclose(line.get_xdata(), t)
    with pytest.raises(TypeError, match="SingularSet"):
        vsing.plots.singular_set(pts, pts)


def segment_crossings(path, polygon):
    """Points where the polyline `path` (K, 2) meets the closed polygon `polygon` (M, 2), both in plotted
    coordinates: proper segment-segment intersections, by orientation tests (plain numpy, independent of vsing
    and of the figure code)."""
    p0, p1 = path[:-1], path[1:]
    q0, q1 = polygon[:-1], polygon[1:]

    def orient(a, b, c):  # sign of (b - a) x (c - a), broadcast over (K, M)
        return (b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1]) - (b[..., 1] - a[..., 1]) * (c[..., 0] - a[..., 0])

    P0, P1 = p0[:, None, :], p1[:, None, :]
    Q0, Q1 = q0[None, :, :], q1[None, :, :]
    d1, d2 = orient(Q0, Q1, P0), orient(Q0, Q1, P1)
    d3, d4 = orient(P0, P1, Q0), orient(P0, P1, Q1)
    hit = (d1 * d2 < 0) & (d3 * d4 < 0)
    return np.argwhere(hit)


@pytest.fixture(scope="module")
def tilted(vsing_bin):
    sc = vsing.Scenario.load("tilted_servo")
    return sc, {name: sc.servo(name) for name in ("eq7", "eq19_no_av", "eq19")}


def test_tilted_top_view_is_true_to_the_summary(tilted):
    # The bundled tilted scenario: its cylinder's axis leans 35° from the vertical.
    sc, runs = tilted
    p = sc.points
    n = np.cross(p[1] - p[0], p[2] - p[0])
    assert abs(np.degrees(np.arccos(abs(n[2]) / np.linalg.norm(n))) - 35) < 1e-3  # the file rounds to 1e-6 m
    crossings = {name: tr.summary["crossings"] for name, tr in runs.items()}
    assert crossings["eq19"] == 0 and crossings["eq19_no_av"] >= 2, crossings  # one that goes around, one across
    for name, tr in runs.items():
        figs = vsing.plots.servo(tr, sc, title=name)
        ax = figs["top_view"].axes[0]
        lines = {ln.get_label(): ln for ln in ax.get_lines()}
        circle = np.column_stack(lines["singularity cylinder"].get_data())
        path = np.column_stack(lines["camera centre"].get_data())
        # The drawn circle is the cylinder seen down its axis: every path point's distance to the drawn circle's
        # centre, minus the drawn radius, is its distance to the cylinder (vsing's cyl_distance of each step).
        centre = circle[:-1].mean(axis=0)  # the closed polygon repeats its first point
        radius = np.linalg.norm(circle - centre, axis=1)
        np.testing.assert_allclose(radius, radius[0], rtol=1e-12)
        np.testing.assert_allclose(np.linalg.norm(path - centre, axis=1) - radius[0], tr.cyl_distance, atol=1e-9)
        # The crossings visible in the plotted data are the summary's, and a path that never crossed does not
        # meet the drawn circle.
        hits = segment_crossings(path, circle)
        assert len(hits) == tr.summary["crossings"], (name, len(hits), tr.summary["crossings"])
        if tr.summary["crossings"] == 0:
            assert "crossing (0)" not in lines and not any(k.startswith("crossing") for k in lines)
            # and it keeps clear of it by the summary's min |d| (the plotted geometry, no tolerance games)
            gap = np.abs(np.linalg.norm(path - centre, axis=1) - radius[0]).min()
            assert abs(gap - tr.summary["min_abs_distance"]) < 1e-9
        else:
            marks = np.column_stack(lines["crossing (%d)" % tr.summary["crossings"]].get_data())
            assert len(marks) == tr.summary["crossings"]
            np.testing.assert_allclose(np.linalg.norm(marks - centre, axis=1), radius[0], rtol=1e-3)
        # Every marker has its legend entry; the axes have units; the title is the experiment's once.
        legend = [t.get_text() for t in ax.get_legend().get_texts()]
        for label in lines:
            if not label.startswith("_"):
                assert label in legend, label
        assert "(m)" in ax.get_xlabel() and "(m)" in ax.get_ylabel()
        assert "35.0° from vertical" in ax.get_title() and ax.get_title().count(name) == 1


def test_world_xy_circumcircle_would_have_lied(tilted):
    # What the old top view drew (the points' circumcircle in world x-y): for this scenario it misses the
    # crossings of eq19_no_av, so the test above can fail for the drawing it replaced.
    sc, runs = tilted
    tr = runs["eq19_no_av"]
    cyl = vsing.singularity_cylinder(sc.points)
    a = np.linspace(0, 2 * np.pi, 721)
    # circumcircle in the world plane of the points, seen from above (its x-y projection is an ellipse; the old
    # figure drew the circle of that radius around the centre's x-y)
    old = np.column_stack([cyl.centre[0] + cyl.radius * np.cos(a), cyl.centre[1] + cyl.radius * np.sin(a)])
    assert len(segment_crossings(tr.pose[:, :2], old)) != tr.summary["crossings"]


def test_four_point_top_view_shows_the_isolated_centres(vsing_bin):
    sc = vsing.Scenario.load("four_points")
    tr = sc.servo(sc.experiments[0])
    figs = vsing.plots.servo(tr, sc)
    ax = figs["top_view"].axes[0]
    lines = {ln.get_label(): ln for ln in ax.get_lines()}
    want = vsing.singular_set(sc.points).positions
    drawn = np.array([ln.get_data() for ln in ax.get_lines() if ln.get_marker() == "*"]).reshape(-1, 2)
    np.testing.assert_allclose(drawn, want[:, :2], atol=1e-12)
    assert "isolated singular centre" in lines
    # The published centre of IJCV 2021 scene 1 (data/scenarios/four_points.yaml) is among them.
    assert np.min(np.linalg.norm(drawn - [1.009595331, -0.082319529], axis=1)) < 1e-8
    assert "singularity cylinder" not in lines


def test_map_heatmap_marks_the_exact_singular_centres_of_four_points():
    # Issue 30: a slice through the IJCV 2021 scene 1's published centre C (Pascual-Escudero et al.) marks it
    # where it is, and the map's singular_distance field is the distance to the nearer of the two centres.
    pts = [[0, 0, 0], [1, 0, 0], [0.6, 0.4, 0], [0.3, 0.9, 0.3]]
    C = np.array([1.009595331, -0.082319529, 2.504038525])
    m = vsing.sweep(pts, slice="z=%.9f" % C[2], extent=(0.8, 1.2, -0.3, 0.1), resolution=21,
                    fields=["sigma_min", "singular_distance", "valid"])
    figs = vsing.plots.map_heatmaps(m)
    lines = {ln.get_label(): ln for ln in figs["log10_sigma_min"].axes[0].get_lines()}
    mark = np.column_stack(lines["singular centre (exact)"].get_data())
    np.testing.assert_allclose(mark, [C[:2]], atol=1e-8)
    s = vsing.singular_set(pts)
    xy = np.stack(np.meshgrid(np.linspace(0.8, 1.2, 21), np.linspace(-0.3, 0.1, 21)), -1).reshape(-1, 2)
    centres = np.column_stack([xy, np.full(len(xy), C[2])])
    want = np.linalg.norm(centres[:, None, :] - s.positions[None], axis=2).min(1)
    np.testing.assert_allclose(m.grid("singular_distance").reshape(-1), want, atol=1e-12)
