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
        want = np.log10(np.abs(m.grid("sigma_6")))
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
