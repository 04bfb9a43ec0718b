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


def test_scenario_by_name(tmp_path, monkeypatch, data_dir):
    # vsing.scenarios() lists data_dir()/scenarios/*.yaml with their descriptions (read here with a regex, not
    # with vsing's parser); Scenario.load("NAME") reads the bundled file from any working directory.
    import re
    files = sorted(data_dir.glob("scenarios/*.yaml"))
    want = {}
    for f in files:
        m = re.search(r"^description:\s*(.*\S)\s*$", f.read_text(), re.M)
        want[f.stem] = m.group(1) if m else ""
    assert vsing.scenarios() == want and list(vsing.scenarios()) == sorted(want)
    assert {"paper_servo", "four_points", "default"} <= set(want)
    monkeypatch.chdir(tmp_path)
    sc = vsing.Scenario.load("paper_servo")
    assert sc.name == "paper_servo" and sc.file == str(data_dir / "scenarios" / "paper_servo.yaml")
    assert sc.experiments[:3] == ["eq7", "eq19_no_av", "eq19"]
    assert vsing.Scenario.load("four_points").points.shape == (4, 3)
    # An unknown name: vsing.InputError listing the bundled names.
    with pytest.raises(vsing.InputError, match=r"no bundled scenario of that name .*one of: default, four_points") as e:
        vsing.Scenario.load("paper_sevro")
    assert e.value.field == "path"
    # A path stays a path (a missing file is named as such); an existing file of that name comes first.
    with pytest.raises(vsing.InputError, match="no such file"):
        vsing.Scenario.load("paper_servo.yaml")
    (tmp_path / "paper_servo").write_text("name: mine\n" + textwrap.dedent(f"points: {POINTS.tolist()}\n"))
    assert vsing.Scenario.load("paper_servo").name == "mine"
    # $VSING_DATA_DIR moves the bundle (as for the command line).
    other = tmp_path / "data" / "scenarios"
    other.mkdir(parents=True)
    (other / "solo.yaml").write_text("name: solo\ndescription: just one\n" + f"points: {POINTS.tolist()}\n")
    monkeypatch.setenv("VSING_DATA_DIR", str(tmp_path / "data"))
    assert vsing.scenarios() == {"solo": "just one"}
    assert vsing.Scenario.load("solo").description == "just one"
    # Functions that take a scenario take a name too (vsing.servo resolves through Scenario.load).
    monkeypatch.delenv("VSING_DATA_DIR")
    with pytest.raises(vsing.InputError, match="one of: default"):
        vsing.servo("no_such_scenario")


def test_namespace_is_clean():
    # dir(vsing): __all__, the submodules and dunders; no helpers imported for the implementation.
    import types
    public = {n for n in dir(vsing) if not n.startswith("_")}
    modules = {n for n in public if isinstance(getattr(vsing, n), types.ModuleType)}
    assert public - modules == set(vsing.__all__), (public - modules) ^ set(vsing.__all__)
    for name in ("np", "os", "Any", "Dict", "Optional", "Union", "Sequence", "Tuple", "annotations"):
        assert name not in dir(vsing), name
    assert modules <= {"plots"}, modules
    for name in vsing.__all__:
        assert hasattr(vsing, name), name
