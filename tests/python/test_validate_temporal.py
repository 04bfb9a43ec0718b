# vsing.validate against `vsing validate`'s runs.csv and aggregate.json, vsing.temporal against
# `vsing temporal`'s temporal.csv, vsing.reconstruct_cylinder against the analytic cylinder.
import json

import numpy as np
import pytest

import vsing
from conftest import POINTS, read_csv, run_cli, write_points_csv


def assert_columns_equal(got, cli, what):
    """Columns of a CSV the CLI wrote against a dict of arrays: the same names in order, the same numbers."""
    assert list(got) == list(cli), what
    for k, cells in cli.items():
        g = got[k]
        if g.dtype.kind in "iuf":
            np.testing.assert_array_equal(g, np.array(cells, dtype=float), err_msg=f"{what}: {k}")
        else:
            assert g.tolist() == cells, f"{what}: {k}"


def test_validate_equals_cli(tmp_path, vsing_bin, data_dir):
    f = data_dir / "scenarios" / "validate_small.yaml"
    run_cli(vsing_bin, "validate", f, "-o", tmp_path, "--no-figures")
    v = vsing.validate(vsing.Scenario.load(f), threads=2)
    cli = read_csv(tmp_path / "runs.csv")
    assert_columns_equal(v.records, cli, "runs.csv")
    assert v.runs == len(next(iter(cli.values())))
    assert v.aggregate == json.loads((tmp_path / "aggregate.json").read_text())
    # The pose check the campaign does (section pose_check: eq19_wF0, 2 runs, stride 5).
    assert_columns_equal(v.pose_check, read_csv(tmp_path / "pose_check.csv"), "pose_check.csv")
    assert v.pose_check_summary == json.loads((tmp_path / "pose_check.json").read_text())
    assert set(v.pose_check["controller"]) == {"eq19_wF0"} and set(v.pose_check["run"]) == {0, 1}
    # Every point has a verdict, and the summary counts them (with and without the non-converged runs).
    for col, key in (("verdict", "verdicts"), ("verdict_all", "verdicts_all")):
        tokens = list(v.pose_check[col])
        assert set(tokens) <= {"consistent", "above", "below", "undefined"}
        assert {t: tokens.count(t) for t in v.pose_check_summary[key]} == v.pose_check_summary[key]
    assert v.pose_check_summary["verdicts"]["consistent"] > 0
    assert "consistent with the bound at %d of %d" % (v.pose_check_summary["verdicts"]["consistent"],
                                                       v.pose_check_summary["points"]) in v.pose_check_summary["sentence"]
    assert ("consistent with the bound at %d of" % v.pose_check_summary["verdicts"]["consistent"]) in repr(v)
    assert v.grid is None and v.frontier is None  # no campaign grid in this scenario
    # Another thread count, without the pose check (as --no-pose-check): the same records.
    v1 = vsing.validate(vsing.Scenario.load(f), threads=1, pose_check=False)
    assert v1.pose_check is None and v1.pose_check_summary is None
    for k in cli:
        np.testing.assert_array_equal(v1.records[k], v.records[k])


GRID_CAMPAIGN = """name: grid_small
points: [[0.10, 0.00, 0.0], [-0.05, 0.08, 0.0], [-0.07, -0.06, 0.0]]
validate:
  seed: 3
  count: 6
  region: {kind: shell, distance: [0.03, 0.2], height: [0.4, 0.5], azimuth_deg: [0, 360]}
  desired: {centre: [-0.28, -0.04, 0.50], look_at: centroid}
  dt: 0.05
  duration: 4.0
  bootstrap: 50
  pose_check: {enabled: false}
  frontier: {axis: active_vision.weight, min_avoidance: 0.5, min_success: 0.5}
  controllers:
    - name: av
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 0.01, gain: 0.1, metric: lambda_min}
        position: {weight: 1.0, gain: 1.0, goal: desired}
      grid:
        active_vision.weight: [0.0, 0.05]
        active_vision.metric: [lambda_min, det]
"""


def test_validate_grid_and_frontier_equal_cli(tmp_path, vsing_bin):
    f = tmp_path / "grid.yaml"
    f.write_text(GRID_CAMPAIGN)
    run_cli(vsing_bin, "validate", f, "-o", tmp_path / "out", "--no-figures")
    v = vsing.validate(f)
    assert v.pose_check is None  # the section disables it
    assert_columns_equal(v.records, read_csv(tmp_path / "out" / "runs.csv"), "runs.csv")
    assert_columns_equal(v.grid, read_csv(tmp_path / "out" / "grid.csv"), "grid.csv")
    assert len(v.grid["cell"]) == 4
    assert v.frontier == json.loads((tmp_path / "out" / "frontier.json").read_text())


def test_validate_bisection_and_search_equal_cli(tmp_path, vsing_bin):
    # The grid campaign with its frontier bisected over w_F and a 4-evaluation search in the paper's ordering:
    # vsing.validate returns what `vsing validate` writes to frontier.json, search.json and search.csv.
    text = GRID_CAMPAIGN.replace(
        "frontier: {axis: active_vision.weight, min_avoidance: 0.5, min_success: 0.5}",
        "frontier: {axis: active_vision.weight, search: bisect, range: [1.0e-3, 1.0e-1], resolution_decades: 0.5, "
        "min_avoidance: 0.5, min_success: 0.5}")
    text += """    - name: s
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 0.01, gain: 0.1, metric: trace}
        position: {weight: 0.001, gain: 1.0, goal: desired}
      search:
        space: {active_vision.weight: {log: [1.0e-4, 1]}, position.weight: {log: [1.0e-4, 1]}}
        constraints: ["active_vision.weight > position.weight"]
        budget: 4
"""
    f = tmp_path / "bisect.yaml"
    f.write_text(text)
    run_cli(vsing_bin, "validate", f, "-o", tmp_path / "out", "--no-figures")
    v = vsing.validate(f, threads=2)
    assert v.frontier == json.loads((tmp_path / "out" / "frontier.json").read_text())
    assert v.frontier["search"] == "bisect"
    assert [r["combination"] for r in v.frontier["rows"]] == ["lambda_min", "det"]
    assert v.search == json.loads((tmp_path / "out" / "search.json").read_text())
    assert v.search[0]["evaluations"] == 4
    assert_columns_equal(v.search_trace, read_csv(tmp_path / "out" / "search.csv"), "search.csv")
    w = v.search_trace["active_vision.weight"]
    assert np.all(w > v.search_trace["position.weight"])  # the constraint held at every evaluated point


def test_validate_without_section(data_dir):
    with pytest.raises(vsing.InputError) as e:
        vsing.validate(vsing.Scenario.from_points(POINTS))
    assert e.value.field == "validate"


def write_tum(path, t, poses):
    with open(path, "w") as f:
        for tk, p in zip(t, poses):
            f.write(" ".join(repr(float(v)) for v in (tk, p[0], p[1], p[2], p[4], p[5], p[6], p[3])) + "\n")


def crossing_line(n=120):
    cyl = vsing.singularity_cylinder(POINTS)
    s = np.linspace(-2 * cyl.radius, 2 * cyl.radius, n)
    c = np.column_stack([cyl.centre[0] + s, cyl.centre[1] + 0.5 * cyl.radius + 0 * s, 0.5 + 0 * s])
    return np.linspace(0, 4, n), vsing.look_at(c, POINTS.mean(axis=0))


@pytest.mark.parametrize("prior", ["random_walk", "constant_velocity"])
def test_temporal_equals_cli(tmp_path, vsing_bin, prior):
    t, poses = crossing_line()
    write_tum(tmp_path / "traj.tum", t, poses)
    write_points_csv(tmp_path / "p.csv", POINTS)
    run_cli(vsing_bin, "temporal", "--trajectory", tmp_path / "traj.tum", "--points", tmp_path / "p.csv", "--prior", prior,
            "--process-noise", "1e-3", "--sigma", "0.002", "--window", "8", "--no-figures", "-o", tmp_path / "out")
    cli = read_csv(tmp_path / "out" / "temporal.csv")
    r = vsing.temporal((t, poses), POINTS, prior=prior, process_noise=1e-3, sigma=0.002, window=8)
    assert list(r.to_dict()) == list(cli)
    for k, cells in cli.items():
        np.testing.assert_array_equal(np.asarray(r.to_dict()[k], dtype=float), np.array(cells, dtype=float), err_msg=k)
    s = json.loads((tmp_path / "out" / "temporal_summary.json").read_text())
    assert r.summary["crossings"] == s["crossings"]
    assert len(r.crossings) == 2  # the line crosses the cylinder twice


TEMPORAL_SCENARIO = """name: temporal_small
points: [[0.10, 0.00, 0.0], [-0.05, 0.08, 0.0], [-0.07, -0.06, 0.0]]
noise: {sigma: 0.01}
temporal:
  prior: constant_velocity
  process_noise: 2.0e-3
  process_noise_rot: 5.0e-4
  sigma: 1.5e-3
  window: 6
  monte_carlo: 4
  seed: 3
  trajectories:
    - {name: line, kind: line, n: 50, duration: 2.0, height: 0.45, offset: 0.3, half_length: 2.0}
    - {name: ring, kind: circle, n: 40, duration: 2.0, height: 0.5, radius: 1.4, turns: 0.5}
"""
SECTION = {"prior": "constant_velocity", "process_noise": 2.0e-3, "process_noise_rot": 5.0e-4, "sigma": 1.5e-3,
           "window": 6, "monte_carlo": 4, "seed": 3}


def assert_temporal_equal(r, out):
    cli = read_csv(out / "temporal.csv")
    assert list(r.to_dict()) == list(cli)
    for k, cells in cli.items():
        np.testing.assert_array_equal(np.asarray(r.to_dict()[k], dtype=float), np.array(cells, dtype=float), err_msg=k)
    s = json.loads((out / "temporal_summary.json").read_text())
    del s["seconds"], r.summary["seconds"]  # timings
    assert r.summary == s


def test_temporal_of_a_scenario_section_equals_cli(tmp_path, vsing_bin):
    """The scenario's temporal section as the defaults, flags over it, and the same section as a dict."""
    f = tmp_path / "s.yaml"
    f.write_text(TEMPORAL_SCENARIO)
    t, poses = crossing_line(60)
    write_tum(tmp_path / "traj.tum", t, poses)
    run_cli(vsing_bin, "temporal", f, "--trajectory", tmp_path / "traj.tum", "--no-figures", "-o", tmp_path / "a")
    sc = vsing.Scenario.load(f)
    r = vsing.temporal((t, poses), sc)
    assert r.options == {"prior": "constant_velocity", "process_noise": 2e-3, "process_noise_rot": 5e-4, "sigma": 1.5e-3,
                         "window": 6, "monte_carlo": 4, "seed": 3, "exclusion": 0.1 * vsing.singularity_cylinder(POINTS).radius}
    assert "mc_trace" in r.to_dict()  # the section's Monte Carlo runs
    assert_temporal_equal(r, tmp_path / "a")
    # The same section as a dict, with three points (no scenario): the same numbers.
    assert_temporal_equal(vsing.temporal((t, poses), POINTS, options=SECTION), tmp_path / "a")
    # Flags override the section; --process-noise sets the rotation's too unless given.
    run_cli(vsing_bin, "temporal", f, "--trajectory", tmp_path / "traj.tum", "--no-figures", "-o", tmp_path / "b",
            "--window", "3", "--process-noise", "1e-3", "--prior", "random_walk", "--monte-carlo", "0", "--sigma", "0.002")
    r = sc.temporal((t, poses), window=3, process_noise=1e-3, prior="random_walk", monte_carlo=0, sigma=0.002)
    assert r.options["process_noise_rot"] == 1e-3 and "mc_trace" not in r.to_dict()
    assert_temporal_equal(r, tmp_path / "b")


def test_generated_trajectories_equal_vsing_run(tmp_path, vsing_bin):
    """A name picks a generated trajectory of the section: the numbers of vsing run's temporal stage."""
    f = tmp_path / "s.yaml"
    f.write_text(TEMPORAL_SCENARIO)
    run_cli(vsing_bin, "run", f, "--only", "temporal", "--no-figures", "-o", tmp_path / "run")
    sc = vsing.Scenario.load(f)
    gen = vsing.temporal_trajectories(sc)
    assert list(gen) == ["line", "ring"] and gen["line"][1].shape == (50, 7) and gen["ring"][0].shape == (40,)
    for name in gen:
        assert_temporal_equal(sc.temporal(name), tmp_path / "run" / "temporal" / name)
    # Without trajectories in the section: vsing run's two (a line crossing twice, a circle around).
    d = vsing.temporal_trajectories(POINTS)
    assert list(d) == ["crossing", "around"]
    assert len(vsing.temporal("crossing", POINTS, sigma=1e-3).crossings) == 2
    assert len(vsing.temporal("around", POINTS, sigma=1e-3).crossings) == 0


def test_temporal_of_a_trajectory_and_bad_arguments(monkeypatch):
    c = POINTS.mean(axis=0)
    tr = vsing.simulate(POINTS, vsing.look_at(np.array([[0.3, 0.04, 0.5]]), c)[0],
                        vsing.look_at(np.array([[0.2, -0.1, 0.5]]), c)[0], duration=1.0)
    r = vsing.temporal(tr, POINTS, sigma=1e-3)
    assert r.t.shape == (len(tr),) and r.batch_trace.shape == (len(tr),)
    assert (r.batch_trace <= r.single_trace * (1 + 1e-9)).all()  # a prior can only add information
    t, poses = crossing_line(10)
    with pytest.raises(ValueError, match=r"t\[3\]: expected strictly increasing"):
        vsing.temporal((np.r_[t[:3], t[2], t[4:]], poses), POINTS)
    with pytest.raises(ValueError, match=r"prior: "):
        vsing.temporal((t, poses), POINTS, prior="brownian")
    with pytest.raises(ValueError, match=r"t: expected times of shape \(N,\)"):
        vsing.temporal((t[:5], poses), POINTS)
    with pytest.raises(ValueError, match=r"trajectory: expected"):
        vsing.temporal(42, POINTS)
    with pytest.raises(ValueError, match=r"trajectory: no generated trajectory named 'loop' \(the section has: crossing, around\)"):
        vsing.temporal("loop", POINTS)
    with pytest.raises(ValueError, match=r"window: expected an integer in \[1, 2147483647\], found 0"):
        vsing.temporal((t, poses), POINTS, window=0)
    with pytest.raises(ValueError, match=r"window: expected an integer in \[1, 2147483647\], found -5$"):
        vsing.temporal((t, poses), POINTS, window=-5)
    with pytest.raises(ValueError, match=r"window: expected an integer <= 2147483647"):
        vsing.temporal((t, poses), POINTS, window=2**40)
    with pytest.raises(ValueError, match=r"seed: expected an integer >= 0, got -1"):
        vsing.temporal((t, poses), POINTS, seed=-1)
    with pytest.raises(ValueError, match=r"window: expected an integer, got 2.5"):
        vsing.temporal((t, poses), POINTS, window=2.5)
    with pytest.raises(ValueError, match=r"process_noise: "):
        vsing.temporal((t, poses), POINTS, process_noise=-1)
    with pytest.raises(ValueError, match=r"sigma: expected a number in \[1e-20, 1e20\]"):
        vsing.temporal((t, poses), POINTS, sigma=0)
    with pytest.raises(ValueError, match=r"points: the temporal analysis needs exactly three points, got 4"):
        vsing.temporal((t, poses), vsing.Scenario.from_points(np.vstack([POINTS, [[0, 0, 0.1]]])))
    # The Monte Carlo keeps every run's error (48 bytes a step + 64 a run): refused up front, as --monte-carlo.
    with pytest.raises(ValueError, match=r"monte_carlo: needs about 1\.1 TB of memory \(2000000000 runs x 10 steps\)"):
        vsing.temporal((t, poses), POINTS, monte_carlo=2_000_000_000)
    with monkeypatch.context() as m:
        m.setenv("VSING_MEMORY_LIMIT", "1M")  # 1e6 / (48 * 10 + 64) = 1838.2 runs fit
        with pytest.raises(ValueError, match=r"monte_carlo: needs about 5\.4 MB of memory \(10000 runs x 10 steps\) "
                                             r"but 1\.0 MB are available, expected monte_carlo <= 1838$"):
            vsing.temporal((t, poses), POINTS, monte_carlo=10000)
        m.setenv("VSING_MEMORY_LIMIT", "lots")
        with pytest.raises(ValueError, match=r"VSING_MEMORY_LIMIT: found 'lots', expected a size such as 2G"):
            vsing.temporal((t, poses), POINTS, monte_carlo=1)
    with pytest.raises(vsing.InputError) as e:
        vsing.temporal((t, poses), POINTS, options={"window": 0})
    assert e.value.field == "temporal.window" and e.value.line is None
    with pytest.raises(vsing.InputError) as e:
        vsing.temporal((t, poses), POINTS, options={"windows": 3})
    assert e.value.field == "temporal.windows"
    with pytest.raises(vsing.InputError) as e:
        vsing.temporal_trajectories(POINTS, options={"trajectories": [{"name": "a", "kind": "line", "n": 1}]})
    assert e.value.field == "temporal.trajectories[0].n"


def test_reconstruct_cylinder_from_points_and_from_a_map():
    cyl = vsing.singularity_cylinder(POINTS)
    r = vsing.reconstruct_cylinder(points=POINTS)
    assert "fits" in r.report and "result" in r.report
    res = r.result["cylinder"]
    assert abs(res["radius"] - cyl.radius) < 1e-6 * cyl.radius, res
    assert r.result["vs_analytic"]["axis_angle_deg"] < 1e-3
    # From a 3-D map's samples (a box, through Scenario.sweep with a sweep-section dict): a slice alone is a
    # ring of coplanar samples, which leaves the axis undetermined.
    sc = vsing.Scenario.from_points(POINTS)
    m = sc.sweep(section={"maps": [{"name": "box", "type": "box", "extent": [-0.2, 0.2, -0.2, 0.2, 0.3, 0.6],
                                    "resolution": [31, 31, 7], "fields": ["det_identity", "sigma_min"]}]})
    assert m.shape == (7, 31, 31)
    r2 = vsing.reconstruct_cylinder(samples=m, points=POINTS)
    assert r2.field == "det_identity"
    assert abs(r2.result["cylinder"]["radius"] - cyl.radius) < 1e-6 * cyl.radius, r2.result
    assert r2.result["vs_analytic"]["axis_angle_deg"] < 1e-3
    with pytest.raises(ValueError, match="samples: expected a vsing.Map"):
        vsing.reconstruct_cylinder(samples={"x": 1})
    with pytest.raises(ValueError, match="give points"):
        vsing.reconstruct_cylinder()


def test_validate_records_are_typed_by_the_schema(tmp_path, vsing_bin):
    """The records come from the typed runs by RunRecord's schema (validate/engine.h), not from the CSV's text:
    each column has its declared type whatever its values. Here no run converges in 0.1 s, so convergence_time
    is -1 for every run: a number column all the same (float64; read back from runs.csv's text it was int64),
    with runs.csv's values."""
    text = GRID_CAMPAIGN.replace("duration: 4.0", "duration: 0.1").split("  frontier:")[0] + """  controllers:
    - name: eq7
      controller: {visual: {weight: 1.0, gain: 1.0}}
"""
    f = tmp_path / "short.yaml"
    f.write_text(text)
    run_cli(vsing_bin, "validate", f, "-o", tmp_path / "out", "--no-figures")
    v = vsing.validate(f)
    cli = read_csv(tmp_path / "out" / "runs.csv")
    assert_columns_equal(v.records, cli, "runs.csv")
    assert cli["convergence_time"] == ["-1"] * 6 and cli["converged"] == ["0"] * 6
    kinds = {k: a.dtype.kind for k, a in v.records.items()}
    assert kinds["convergence_time"] == "f" and kinds["final_error"] == "f" and kinds["cx"] == "f"
    assert kinds["converged"] == "i" and kinds["run"] == "i" and kinds["left_fov"] == "i" and kinds["steps"] == "i"
    assert kinds["controller"] == "U" and kinds["outcome"] == "U"
    assert set(v.records["outcome"]) == {"not_converged"}


def test_four_point_validate_equals_cli(tmp_path, vsing_bin, data_dir):
    # Issue 30: a campaign around isolated singular centres (four_points.yaml, IJCV 2021 scene 1) from Python
    # gives the CLI's runs; its crossings count entries into a centre's near-miss ball (0: avoided).
    f = data_dir / "scenarios" / "four_points.yaml"
    run_cli(vsing_bin, "validate", f, "-o", tmp_path, "--no-figures", "--no-pose-check")
    v = vsing.validate(vsing.Scenario.load(f), threads=2, pose_check=False)
    cli = read_csv(tmp_path / "runs.csv")
    assert_columns_equal(v.records, cli, "runs.csv")
    assert v.runs == 32
    d = np.asarray(v.records["min_abs_distance"], float)
    assert ((np.asarray(v.records["crossings"]) == 0) == (d > 0.01)).all()
