# vsing.servo / vsing.simulate against `vsing servo`'s steps.csv and summary.json (17 significant digits:
# the same doubles), and the arrays' shapes.
import json

import numpy as np
import pytest

import vsing
from conftest import POINTS, read_csv, run_cli

STEP_COLUMNS = None


def compare_steps(tr, cli):
    n = tr.x.shape[1] // 2
    cols = {"t": tr.t}
    for i, c in enumerate(("cx", "cy", "cz", "qw", "qx", "qy", "qz")):
        cols[c] = tr.pose[:, i]
    for i in range(n):
        cols[f"x{i + 1}"], cols[f"y{i + 1}"] = tr.x[:, 2 * i], tr.x[:, 2 * i + 1]
        cols[f"e_x{i + 1}"], cols[f"e_y{i + 1}"] = tr.e[:, 2 * i], tr.e[:, 2 * i + 1]
    for i, c in enumerate(("vx", "vy", "vz", "wx", "wy", "wz")):
        cols[c] = tr.v[:, i]
    for i, c in enumerate(("vc_x", "vc_y", "vc_z", "vc_wx", "vc_wy", "vc_wz")):
        cols[c] = tr.v_classical[:, i]
    for c in ("e_norm", "sigma_min", "det_L", "trace_F", "det_F", "lambda_min_F", "cyl_distance", "av_metric",
              "av_weight", "solve_status", "singular_distance"):
        cols[c] = getattr(tr, c)
    assert len(tr) == len(cli["t"])
    for c, v in cols.items():
        np.testing.assert_array_equal(v, np.array(cli[c], dtype=float), err_msg=c)


@pytest.mark.parametrize("experiment", ["eq7", "eq19"])
def test_servo_equals_cli(tmp_path, vsing_bin, data_dir, experiment):
    f = data_dir / "scenarios" / "paper_servo.yaml"
    run_cli(vsing_bin, "servo", f, "-o", tmp_path, "--only", experiment, "--no-figures", "--no-variants", "--no-clouds")
    tr = vsing.servo(vsing.Scenario.load(f), experiment)
    compare_steps(tr, read_csv(tmp_path / experiment / "steps.csv"))
    summary = json.loads((tmp_path / experiment / "summary.json").read_text())["summary"]
    assert tr.summary == summary
    assert tr.experiment == experiment


def test_simulate_equals_the_scenario_experiment(data_dir):
    """simulate() from arrays and the controller mapping gives the experiment's run, bit for bit."""
    sc = vsing.Scenario.load(data_dir / "scenarios" / "paper_servo.yaml")
    ref = sc.servo("eq19")
    c = POINTS.mean(axis=0)
    start = vsing.look_at(np.array([[0.30, 0.04, 0.50]]), c)[0]
    desired = vsing.look_at(np.array([[-0.28, -0.04, 0.50]]), c)[0]
    ctrl = {"visual": {"weight": 1.0, "gain": 1.0},
            "active_vision": {"weight": 0.01, "gain": 0.1, "metric": "lambda_min", "derivative": "full",
                              "normalization": "log_rate"},
            "position": {"weight": 1.0, "gain": 1.0, "goal": "desired"}, "regularization": 1.0e-4}
    tr = vsing.simulate(POINTS, start, desired, controller=ctrl, dt=0.01, duration=15.0)
    # The poses reach simulate() as quaternion rows (rounded once), the scenario's as look-at rotations: equal
    # to ~1e-12 at the start; 1e-7 relative leaves room for the growth of that difference over the run.
    assert len(tr) == len(ref)
    for k in vsing.Trajectory.ARRAYS:
        np.testing.assert_allclose(getattr(tr, k), getattr(ref, k), rtol=1e-7, atol=1e-9, err_msg=k)
    assert tr.summary["crossings"] == ref.summary["crossings"] and tr.summary["converged"] == ref.summary["converged"]
    K = len(tr)
    assert tr.pose.shape == (K, 7) and tr.v.shape == (K, 6) and tr.e.shape == (K, 6) and tr.e_norm.shape == (K,)
    assert tr.summary["converged"] and tr.summary["crossings"] == 0
    # (4, 4) poses give the same run up to the rounding of R.
    from conftest import quat_to_matrix
    tr4 = vsing.simulate(POINTS, quat_to_matrix(start)[0], quat_to_matrix(desired)[0], controller=ctrl, duration=15.0)
    assert abs(len(tr4) - K) <= 1
    np.testing.assert_allclose(tr4.pose[-1, :3], tr.pose[-1, :3], atol=1e-6)


def test_bad_simulate_arguments():
    c = POINTS.mean(axis=0)
    start = vsing.look_at(np.array([[0.30, 0.04, 0.50]]), c)[0]
    desired = vsing.look_at(np.array([[-0.28, -0.04, 0.50]]), c)[0]
    with pytest.raises(ValueError, match=r"start: expected one pose"):
        vsing.simulate(POINTS, np.vstack([start, start]), desired)
    with pytest.raises(ValueError, match=r"desired: quaternion norm"):
        vsing.simulate(POINTS, start, desired * np.r_[1, 1, 1, 2, 2, 2, 2])
    with pytest.raises(ValueError, match=r"dt: expected a number > 0, found 0"):
        vsing.simulate(POINTS, start, desired, dt=0)
    with pytest.raises(ValueError, match=r"start: point 1 is behind the camera"):
        vsing.simulate(POINTS, [0, 0, 0.5, 1, 0, 0, 0], desired)
    with pytest.raises(ValueError, match=r"desired: point 1 is behind"):
        vsing.simulate(POINTS, start, [0, 0, 0.5, 1, 0, 0, 0])
    with pytest.raises(ValueError, match=r"controller: expected a dict"):
        vsing.simulate(POINTS, start, desired, controller=[1])
    with pytest.raises(ValueError, match=r"experiment: no experiment named 'nope'"):
        vsing.servo(vsing.Scenario.from_dict({"name": "s", "points": POINTS.tolist(), "servo": {
            "start": {"centre": [0.3, 0.04, 0.5]}, "desired": {"centre": [-0.28, -0.04, 0.5]},
            "experiments": [{"name": "x", "controller": {}}]}}), "nope")


def test_simulate_keywords_are_the_scenarios_simulation_keys():
    """simulate()'s keywords are read by the servo section's declaration (SimConfig::schema): the same keys,
    defaults and bounds as docs/scenario.md's servo table (dt 0.01, duration 5, convergence_threshold 1e-4),
    a wrong type a TypeError, a bound a ValueError naming the key, an unknown keyword a TypeError listing them."""
    keys = {f["key"]: f for f in vsing._vsing.simulation_keys()}
    assert {"dt", "duration", "convergence_threshold", "stop_at_convergence", "classical_gain", "noise.image_sigma"} <= set(keys)
    assert (keys["dt"]["default"], keys["duration"]["default"], keys["convergence_threshold"]["default"]) == ("0.01", "5", "1e-04")
    assert "convergence_threshold" in vsing.simulate.__doc__ and "softmin_tau" in vsing.metric_gradient.__doc__
    start, desired = _poses()
    tr = vsing.simulate(POINTS, start, desired, dt=0.05)  # the defaults: duration 5 s at dt 0.05 is 101 steps at most
    assert len(tr.t) <= 101 and tr.t[1] == pytest.approx(0.05)
    with pytest.raises(ValueError, match=r"^dt: expected a number > 0, found 0$"):
        vsing.simulate(POINTS, start, desired, dt=0)
    with pytest.raises(ValueError, match=r"^noise\.image_sigma: expected a number in \[0, 1\], found 2$"):
        vsing.simulate(POINTS, start, desired, noise={"image_sigma": 2.0})
    with pytest.raises(TypeError, match="stop_at_convergence: expected a bool"):
        vsing.simulate(POINTS, start, desired, stop_at_convergence="no")
    with pytest.raises(TypeError, match=r"unexpected keyword 'durations', expected one of dt, duration, convergence_threshold"):
        vsing.simulate(POINTS, start, desired, durations=1.0)
    # The noise keyword reaches the simulator: a noisy run differs from the noise-free one, a seed repeats it.
    a = vsing.simulate(POINTS, start, desired, dt=0.05, duration=0.5, noise={"image_sigma": 1e-3, "seed": 3})
    b = vsing.simulate(POINTS, start, desired, dt=0.05, duration=0.5, noise={"image_sigma": 1e-3, "seed": 3})
    c = vsing.simulate(POINTS, start, desired, dt=0.05, duration=0.5)
    assert np.array_equal(a.v, b.v) and not np.array_equal(a.v, c.v)


def _poses():
    c = POINTS.mean(axis=0)
    return (vsing.look_at(np.array([[0.30, 0.04, 0.50]]), c)[0], vsing.look_at(np.array([[-0.28, -0.04, 0.50]]), c)[0])


def test_plan_check_is_the_clis(tmp_path, vsing_bin):
    """One owner of the checks before a servo run (vsing/servo/plan_check.h): a start the simulator cannot project
    (every point 1e-10 m in front of the camera, accepted by the scenario's eval.z_min = 1e-12 but not by the
    simulator's 1e-9) is the same vsing.InputError, with the same text, in vsing.servo as in `vsing servo` (it
    was a ValueError "start: ..." here); and so is an experiment of more than 1e7 steps."""
    import subprocess
    import yaml

    def scenario(start, dt):
        return {"name": "plan", "points": POINTS.tolist(), "eval": {"z_min": 1.0e-12},
                "servo": {"dt": dt, "duration": 0.5, "start": start, "desired": {"centre": [-0.28, -0.04, 0.5]},
                          "experiments": [{"name": "x", "controller": {"visual": {"weight": 1.0, "gain": 1.0}}}]}}

    # The step count is refused where the experiment is read (at its key, servo.experiments[0].duration), the
    # projection where the plan is checked (at the experiment, by name).
    for start, dt, field, part in (
            ({"centre": [0.0, 0.0, -1.0e-10], "quaternion": [1, 0, 0, 0]}, 0.01, "servo.experiments.x", "behind the camera"),
            ({"centre": [0.3, 0.04, 0.5]}, 1.0e-9, "servo.experiments[0].duration",
             "duration / dt = 5e+08 steps, expected at most 1e7")):
        f = tmp_path / "plan.yaml"
        f.write_text(yaml.safe_dump(scenario(start, dt)))
        with pytest.raises(vsing.InputError) as e:
            vsing.servo(vsing.Scenario.load(f), "x")
        assert e.value.field == field and e.value.file == str(f), (e.value.field, e.value.file)
        assert part in e.value.message, e.value.message
        r = subprocess.run([vsing_bin, "servo", str(f), "--no-figures", "-o", str(tmp_path / "out")], capture_output=True,
                           text=True)
        assert r.returncode == 1, r.stderr
        assert r.stderr == f"vsing: error: {e.value}\n"
        assert not (tmp_path / "out").exists()


def test_docs_cover_every_summary_key_and_the_classical_law(points):
    # docs/python.md documents every key of Trajectory.summary (a table row each), SingularSet's attributes and
    # the classical law: a key added to the summary without its row fails here.
    from pathlib import Path
    doc = (Path(__file__).resolve().parents[2] / "docs" / "python.md").read_text()
    c = points.mean(axis=0)
    start = vsing.look_at(np.array([[0.30, 0.04, 0.5]]), c)[0]
    desired = vsing.look_at(np.array([[0.25, 0.02, 0.5]]), c)[0]
    tr = vsing.simulate(points, start, desired, duration=0.2, controller={"kind": "classical", "visual": {"gain": 1}})
    assert tr.controller["kind"] == "classical"
    # The classical law is v = -λ L⁺ e: the applied velocity equals the logged classical one.
    np.testing.assert_allclose(tr.v, tr.v_classical, rtol=1e-12, atol=1e-15)
    for key in tr.summary:
        assert f"| `{key}` |" in doc, f"Trajectory.summary['{key}'] is not in docs/python.md"
    s = vsing.singular_set([[0, 0, 0], [1, 0, 0], [0.6, 0.4, 0], [0.3, 0.9, 0.3]])
    for attr in ("kind", "certified", "certificate", "degeneracy", "warnings", "sphere_centre", "cylinder", "positions",
                 "sigma_min", "sigma_ratio", "admissible", "mirror", "pair", "residual"):
        assert hasattr(s, attr), attr
        assert f"| `{attr}` |" in doc, f"SingularSet.{attr} is not in docs/python.md"
    assert '"classical"' in doc and "kind" in doc
