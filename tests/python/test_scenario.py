# vsing.Scenario from files and dicts: the same parser, the same errors (vsing.InputError, a ValueError, with
# the CLI's message, .field and, from a file, .line).
import textwrap

import numpy as np
import pytest

import vsing
from conftest import POINTS

GOOD = {
    "name": "t",
    "points": POINTS.tolist(),
    "noise": {"sigma": 0.5},
    "eval": {"poses": [{"name": "a", "centre": [0.05, 0.0, 0.5], "look_at": "centroid"}]},
}


def test_load_default_and_from_dict(data_dir):
    sc = vsing.Scenario.load(data_dir / "scenarios" / "default.yaml")
    assert sc.points.shape == (3, 3)
    assert "sweep" in sc.sections and sc.maps
    d = vsing.Scenario.from_dict(GOOD)
    assert d.name == "t" and d.file is None
    np.testing.assert_array_equal(d.points, POINTS)
    ev = d.evaluate()
    assert ev.valid.all() and len(ev) == 1
    # The eval poses at sigma 0.5: the same numbers as evaluate(points, poses, sigma=0.5).
    ev2 = vsing.evaluate(POINTS, d.eval_poses, sigma=0.5)
    np.testing.assert_array_equal(ev.sigma, ev2.sigma)


def _error_from_file(tmp_path, text):
    f = tmp_path / "s.yaml"
    f.write_text(textwrap.dedent(text))
    with pytest.raises(vsing.InputError) as e:
        vsing.Scenario.load(f)
    return e.value


def test_errors_carry_field_and_line(tmp_path):
    e = _error_from_file(tmp_path, """\
        name: t
        points:
          - [0.10, 0.00, 0.0]
          - [-0.05, 0.08, 0.0]
          - [-0.07, -0.06, 0.0]
        noise:
          sigma: -1.0
        """)
    assert isinstance(e, ValueError)
    assert e.field == "noise.sigma" and e.line == 7 and e.file.endswith("s.yaml")
    assert str(e).startswith(str(tmp_path / "s.yaml") + ":7:")
    d = dict(GOOD, noise={"sigma": -1.0})
    with pytest.raises(vsing.InputError) as e2:
        vsing.Scenario.from_dict(d)
    assert e2.value.field == e.field and e2.value.message == e.message and e2.value.line is None


def test_unknown_key_and_collinear_points(tmp_path):
    with pytest.raises(vsing.InputError) as e:
        vsing.Scenario.from_dict(dict(GOOD, pionts=[]))
    assert "pionts" in str(e.value)
    with pytest.raises(vsing.InputError) as e:
        vsing.Scenario.from_dict(dict(GOOD, points=[[0, 0, 0], [0.1, 0, 0], [0.2, 0, 0]]))
    assert e.value.field == "points" and "collinear" in e.value.message
    with pytest.raises(ValueError, match="d: expected a dict"):
        vsing.Scenario.from_dict([1, 2])
    with pytest.raises(vsing.InputError) as e:
        vsing.Scenario.load(tmp_path / "missing.yaml")
    assert "missing.yaml" in str(e.value)


def test_controller_dict_goes_through_the_servo_parser(data_dir):
    start = vsing.look_at(np.array([[0.3, 0.04, 0.5]]), POINTS.mean(axis=0))[0]
    desired = vsing.look_at(np.array([[-0.28, -0.04, 0.5]]), POINTS.mean(axis=0))[0]
    with pytest.raises(vsing.InputError) as e:
        vsing.simulate(POINTS, start, desired, controller={"visual": {"weight": 1.0, "gain": -1.0}})
    assert e.value.field == "controller.visual.gain"
    # The same mistake in a scenario file's experiment: the same message, the file's path.
    sc = {"name": "s", "points": POINTS.tolist(),
          "servo": {"start": {"centre": [0.3, 0.04, 0.5], "look_at": "centroid"},
                    "desired": {"centre": [-0.28, -0.04, 0.5], "look_at": "centroid"},
                    "experiments": [{"name": "x", "controller": {"visual": {"weight": 1.0, "gain": -1.0}}}]}}
    with pytest.raises(vsing.InputError) as e2:
        vsing.servo(vsing.Scenario.from_dict(sc), "x")
    assert e2.value.field == "servo.experiments[0].controller.visual.gain"
    assert e2.value.message == e.value.message
    with pytest.raises(vsing.InputError) as e3:
        vsing.simulate(POINTS, start, desired, controller={"active_vision": {"metric": "nope"}})
    assert e3.value.field == "controller.active_vision.metric"
    with pytest.raises(vsing.InputError) as e4:
        vsing.simulate(POINTS, start, desired, controller={"visul": {}})
    assert "visul" in str(e4.value)
