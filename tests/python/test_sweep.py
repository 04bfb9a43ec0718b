# vsing.sweep and Scenario.sweep against `vsing sweep`: the same samples (the map files hold float32, here
# float64: float32(ours) equals theirs exactly), the same summary numbers.
import json
import subprocess

import numpy as np
import pytest

import vsing
from conftest import POINTS, read_csv, run_cli, write_points_csv


def read_pcd(path):
    """Binary PCD v0.7 with float32 fields (what vsing writes): (names, (M, k) float32 array)."""
    raw = path.read_bytes()
    header, _, body = raw.partition(b"DATA binary\n")
    fields = [l.split()[1:] for l in header.decode().splitlines() if l.startswith("FIELDS")][0]
    return fields, np.frombuffer(body, dtype="<f4").reshape(-1, len(fields))


def test_quick_slice_equals_cli(tmp_path, vsing_bin):
    write_points_csv(tmp_path / "p.csv", POINTS)
    run_cli(vsing_bin, "sweep", "--points", tmp_path / "p.csv", "--slice", "z=0.45", "--extent=-0.3,0.3,-0.25,0.25",
            "--resolution", "41,31", "-o", tmp_path / "out", "--formats", "pcd,csv", "--no-figures", "--sigma", "0.5")
    m = vsing.sweep(POINTS, slice="z=0.45", extent=(-0.3, 0.3, -0.25, 0.25), resolution=(41, 31), sigma=0.5)
    assert m.shape == (31, 41) and m.centres.shape == (41 * 31, 3)
    names, data = read_pcd(tmp_path / "out" / "slice.pcd")
    assert names == ["x", "y", "z"] + list(m.fields)
    np.testing.assert_array_equal(m.centres.astype(np.float32), data[:, :3])
    for i, f in enumerate(m.fields):
        assert m.fields[f].dtype == np.float64 and m.fields[f].shape == (41 * 31,)
        np.testing.assert_array_equal(m.fields[f].astype(np.float32), data[:, 3 + i], err_msg=f)
    csv = read_csv(tmp_path / "out" / "slice.csv")
    np.testing.assert_array_equal(np.float32(m.fields["sigma_min"]), np.array(csv["sigma_min"], dtype=np.float32))
    s = json.loads((tmp_path / "out" / "slice.summary.json").read_text())
    for k in ("map", "samples", "valid", "singular", "singular_threshold", "min_sigma_min", "ranges", "fields",
              "grid", "orientation", "scene"):
        assert m.summary[k] == s[k], k
    # The grid: first axis fastest, so reshape gives [v, u].
    g = m.grid("sigma_min")
    assert g.shape == (31, 41)
    u = -0.3 + 0.6 * np.arange(41) / 40  # lo + (hi - lo) i / (n - 1), the grid's formula
    np.testing.assert_array_equal(m.centres.reshape(31, 41, 3)[0, :, 0], u)
    np.testing.assert_array_equal(m.centres[:, 2], 0.45)


def test_field_selection_and_vertical_slice(tmp_path, vsing_bin):
    write_points_csv(tmp_path / "p.csv", POINTS)
    run_cli(vsing_bin, "sweep", "--points", tmp_path / "p.csv", "--slice", "x=0.05", "--extent=-0.3,0.3,0.1,0.6",
            "--resolution", "25", "--fields", "sigma_min,lambda_min_F", "--look-at", "circumcentre", "-o",
            tmp_path / "out", "--formats", "pcd", "--no-figures")
    m = vsing.sweep(POINTS, slice="x=0.05", extent=(-0.3, 0.3, 0.1, 0.6), resolution=25,
                    fields=["sigma_min", "lambda_min_F"], look_at="circumcentre")
    names, data = read_pcd(tmp_path / "out" / "slice.pcd")
    assert list(m.fields) == names[3:] == ["sigma_min", "lambda_min_F"]  # asked sigma_min, got sigma_min
    np.testing.assert_array_equal(np.float32(m.fields["sigma_min"]), data[:, 3])
    np.testing.assert_array_equal(m.fields["sigma_6"], m.fields["sigma_min"])  # the alias reads the same array


def test_scenario_sweep_equals_cli(tmp_path, vsing_bin, data_dir):
    sc_file = data_dir / "scenarios" / "default.yaml"
    sc = vsing.Scenario.load(sc_file)
    name = sc.maps[0]
    m = sc.sweep(name)
    run_cli(vsing_bin, "sweep", sc_file, "--map", name, "-o", tmp_path / "out", "--formats", "pcd", "--no-figures")
    names, data = read_pcd(tmp_path / "out" / f"{name}.pcd")
    assert names[3:] == list(m.fields)
    for i, f in enumerate(m.fields):
        np.testing.assert_array_equal(np.float32(m.fields[f]), data[:, 3 + i], err_msg=f)


def assert_same_as_cli(m, out, name="slice"):
    """Every sample and field of map m equals the CLI's PCD (float32 of ours = theirs), and the summary's numbers."""
    names, data = read_pcd(out / f"{name}.pcd")
    assert names == ["x", "y", "z"] + list(m.fields)
    assert len(data) == len(m.centres) == int(np.prod(m.shape))
    np.testing.assert_array_equal(m.centres.astype(np.float32), data[:, :3])
    for i, f in enumerate(m.fields):
        assert m.fields[f].dtype == np.float64
        np.testing.assert_array_equal(m.fields[f].astype(np.float32), data[:, 3 + i], err_msg=f)
    s = json.loads((out / f"{name}.summary.json").read_text())
    for k in ("samples", "valid", "singular", "singular_threshold", "min_sigma_min", "ranges", "fields", "grid",
              "orientation", "scene"):
        assert m.summary[k] == s[k], k


# The CLI's quick-map options and the keyword arguments that mean the same (vsing sweep --help).
QUICK = {
    "box": (["--box", "--extent=-0.2,0.2,-0.15,0.15,0.3,0.6", "--resolution", "9,7,4"],
            dict(slice="box", extent=(-0.2, 0.2, -0.15, 0.15, 0.3, 0.6), resolution=(9, 7, 4)), (4, 7, 9)),
    "cylindrical": (["--cylindrical", "--r", "0.05,0.2", "--z", "0.2,0.5", "--theta", "10,300", "--resolution", "5,12,3"],
                    dict(slice="cylindrical", r=(0.05, 0.2), z=(0.2, 0.5), theta_deg=(10, 300), resolution=(5, 12, 3)),
                    (3, 12, 5)),
    "vertical": (["--vertical", "--azimuth", "30", "--extent=-0.3,0.3,0.1,0.6", "--resolution", "13,9",
                  "--look-at", "0.01,0.02,0", "--roll", "15"],
                 dict(slice="vertical", azimuth_deg=30, extent=(-0.3, 0.3, 0.1, 0.6), resolution=(13, 9),
                      look_at=[0.01, 0.02, 0], roll_deg=15), (9, 13)),
    "cone": (["--slice", "z=0.4", "--extent=-0.2,0.2,-0.2,0.2", "--resolution", "6", "--cone", "5,20", "--seed", "7",
              "--singular-threshold", "0.01"],
             dict(slice="z=0.4", extent=(-0.2, 0.2, -0.2, 0.2), resolution=6, cone=(5, 20), seed=7,
                  singular_threshold=0.01), (6, 6)),
    "fixed": (["--slice", "y=0.02", "--extent=-0.2,0.2,0.3,0.6", "--resolution", "7,5", "--fixed", "0,1,0,0",
               "--fields", "sigma_min,rank,valid"],
              dict(slice="y=0.02", extent=(-0.2, 0.2, 0.3, 0.6), resolution=(7, 5), fixed=(0, 1, 0, 0),
                   fields=["sigma_min", "rank", "valid"]), (5, 7)),
}


@pytest.mark.parametrize("kind", sorted(QUICK))
def test_quick_maps_equal_cli(tmp_path, vsing_bin, kind):
    cli_args, kwargs, shape = QUICK[kind]
    write_points_csv(tmp_path / "p.csv", POINTS)
    run_cli(vsing_bin, "sweep", "--points", tmp_path / "p.csv", *cli_args, "--sigma", "0.25", "-o", tmp_path / "out",
            "--formats", "pcd", "--no-figures")
    m = vsing.sweep(POINTS, sigma=0.25, **kwargs)
    assert m.shape == shape
    assert_same_as_cli(m, tmp_path / "out")
    if kind == "cone":
        assert any(f.endswith("_min") for f in m.fields), list(m.fields)  # per-centre min/max/mean over the cone
    if kind == "cylindrical":
        # (r, θ, z) around the axis: the radial distance of every centre is on the r grid.
        cyl = vsing.singularity_cylinder(POINTS)
        rho = cyl.distance(m.centres) + cyl.radius
        np.testing.assert_allclose(np.unique(np.round(rho, 12)), np.linspace(0.05, 0.2, 5), rtol=1e-9)


def test_quick_map_of_a_scenario_equals_cli(tmp_path, vsing_bin, data_dir):
    """A Scenario for points: its points, noise and camera (fov), as `vsing sweep SCENARIO --box ...`."""
    f = data_dir / "scenarios" / "default.yaml"
    run_cli(vsing_bin, "sweep", f, "--box", "--extent=-0.25,0.25,-0.25,0.25,0.2,0.5", "--resolution", "6,6,3", "--fov",
            "--name", "vol", "-o", tmp_path / "out", "--formats", "pcd", "--no-figures")
    m = vsing.sweep(vsing.Scenario.load(f), slice="box", extent=(-0.25, 0.25, -0.25, 0.25, 0.2, 0.5),
                    resolution=(6, 6, 3), fov=True, name="vol")
    assert m.name == "vol" and m.summary["map"] == "vol"
    assert_same_as_cli(m, tmp_path / "out", "vol")


def test_bad_sweep_arguments():
    # The quick map's checks are the library's (vsing/map/quick_map.h): the field is the keyword.
    def field_of(**kw):
        with pytest.raises(vsing.InputError) as e:
            vsing.sweep(POINTS, **kw)
        return e.value.field, e.value.message
    assert field_of(slice="w=1") == ("slice", "expected x=VALUE, y=VALUE, z=VALUE, vertical, box or cylindrical, found 'w=1'")
    assert field_of(extent=(0, 1)) == ("extent", "expected 4 numbers (u_lo, u_hi, v_lo, v_hi), found 2: [0, 1]")
    assert field_of(slice="box") == ("extent", "expected 6 numbers (x_lo, x_hi, y_lo, y_hi, z_lo, z_hi), found 4: "
                                               "[-0.3, 0.3, -0.3, 0.3]")  # the default extent is a plane's
    assert field_of(slice="cylindrical", z=(0, 1))[0] == "r"
    assert field_of(slice="cylindrical", r=(0.1, 0.2), z=(0, 1), theta_deg=(0, np.inf)) == \
        ("theta_deg", "expected a finite number, found 'inf'")
    assert field_of(slice="cylindrical", r=(0.2, 0.1), z=(0, 1), resolution=3)[0] == "r"
    assert field_of(cone=(2.5, 10), resolution=3)[0] == "cone"
    assert field_of(cone=(0, 10), resolution=3) == ("cone", "expected an integer in [1, 100000], found 0")
    assert field_of(fixed=(1, 0, 0), resolution=3)[0] == "fixed"
    assert field_of(fixed=(2, 0, 0, 0), resolution=3)[0] == "fixed"
    assert field_of(singular_threshold=0, resolution=3)[0] == "singular_threshold"
    f, msg = field_of(fields=["sigma_7"], resolution=5)
    assert f == "fields" and "sigma_7" in msg
    assert field_of(extent=(0.3, -0.3, -0.3, 0.3), resolution=5) == ("extent", "inverted range [0.3, -0.3]: expected lo < hi")
    assert field_of(look_at=[0, 0])[0] == "look_at"
    with pytest.raises(ValueError, match=r"name: no map named 'nope'"):
        vsing.Scenario.load(vsing_data() / "scenarios" / "default.yaml").sweep("nope")


def vsing_data():
    from conftest import DATA
    return DATA


QUICK_MAP_ERRORS = [
    # (vsing.sweep keywords, the same request as `vsing sweep` flags, the member = the keyword)
    (dict(slice="w=1"), ["--slice", "w=1", "--extent=-0.3,0.3,-0.3,0.3"], "slice"),
    (dict(extent=(0, 1)), ["--slice", "z=0.5", "--extent=0,1"], "extent"),
    (dict(cone=(2.5, 10), resolution=3), ["--slice", "z=0.5", "--extent=-0.3,0.3,-0.3,0.3", "--resolution", "3",
                                          "--cone", "2.5,10"], "cone"),
    (dict(look_at="nowhere", resolution=3), ["--slice", "z=0.5", "--extent=-0.3,0.3,-0.3,0.3", "--resolution", "3",
                                             "--look-at", "nowhere"], "look_at"),
    (dict(singular_threshold=2, resolution=3), ["--slice", "z=0.5", "--extent=-0.3,0.3,-0.3,0.3", "--resolution",
                                                "3", "--singular-threshold", "2"], "singular_threshold"),
    (dict(slice="cylindrical", z=(0, 1), resolution=3), ["--cylindrical", "--z", "0,1", "--resolution", "3"], "r"),
    (dict(slice="box", extent=(0, 1, 0, 1), resolution=3), ["--box", "--extent=0,1,0,1", "--resolution", "3"], "extent"),
    (dict(roll_deg=float("nan"), resolution=3), None, "roll_deg"),
]


@pytest.mark.parametrize("kwargs,flags,member", QUICK_MAP_ERRORS, ids=[c[2] + "-" + str(i) for i, c in enumerate(QUICK_MAP_ERRORS)])
def test_quick_map_errors_are_the_clis(tmp_path, vsing_bin, kwargs, flags, member):
    """One owner of the quick map (vsing/map/quick_map.h): the same bad request is a vsing.InputError whose
    field is the keyword, with the message `vsing sweep` prints after the flag of that keyword."""
    with pytest.raises(vsing.InputError) as e:
        vsing.sweep(POINTS, **kwargs)
    assert e.value.field == member, e.value.field
    if flags is None:  # no flag takes a NaN (CLI11 refuses it before the library sees it)
        return
    write_points_csv(tmp_path / "p.csv", POINTS)
    r = subprocess.run([vsing_bin, "sweep", "--points", str(tmp_path / "p.csv"), *flags, "--no-figures", "-o",
                        str(tmp_path / "out")], capture_output=True, text=True)
    flag = {"roll_deg": "--roll", "azimuth_deg": "--azimuth", "theta_deg": "--theta"}.get(member, "--" + member.replace("_", "-"))
    assert r.returncode == 1, r.stderr
    assert r.stderr == f"vsing: error: command line: '{flag}': {e.value.message}\n"
    assert not (tmp_path / "out").exists()


def test_map_fields_one_name():
    # Asking for sigma_min gives a field named sigma_min (not sigma_6); the alias reads it; an unknown name is
    # a KeyError listing the fields; the hints are true for the map (no "aggregated over orientations" on a
    # single-orientation map).
    m = vsing.sweep(POINTS, slice="z=0.5", extent=(-0.2, 0.2, -0.2, 0.2), resolution=5, fields=["sigma_min"])
    assert list(m.fields) == ["sigma_min"]
    ev = vsing.evaluate(POINTS, vsing.look_at(m.centres, POINTS.mean(axis=0)))
    # σ_min = the 6th singular value (a sample next to the cylinder, σ_min ~ 1e-14, differs by rounding: atol)
    np.testing.assert_allclose(m.fields["sigma_min"], ev.sigma[:, 5], rtol=1e-12, atol=1e-12)
    assert m.fields["sigma_6"] is m.fields["sigma_min"] and "sigma_6" in m.fields and m.fields.get("sigma_6") is not None
    with pytest.raises(KeyError, match=r"'lambda_min': no such field of this map; fields: sigma_min"):
        m.fields["lambda_min"]
    full = vsing.sweep(POINTS, slice="z=0.5", extent=(-0.2, 0.2, -0.2, 0.2), resolution=3)
    assert "sigma_6" not in list(full.fields) and "sigma_1" not in list(full.fields)
    assert {"sigma_min", "sigma_max"} <= set(full.fields)
    with pytest.raises(KeyError, match=r"did you mean lambda_min_F\?\); fields: u, v, qw") as e:
        full.fields["lambda_min"]
    assert "aggregated" not in str(e.value)
    with pytest.raises(vsing.InputError, match=r"unknown metric 'lambda_min' \(did you mean lambda_min_F\?\); available: ") as e:
        vsing.sweep(POINTS, resolution=3, fields=["lambda_min"])
    assert "aggregated" not in str(e.value)
    cone = vsing.sweep(POINTS, resolution=3, cone=(2, 5))
    with pytest.raises(KeyError, match="aggregated over orientations: sigma_min_min, sigma_min_max, sigma_min_mean"):
        cone.fields["sigma_min"]
    with pytest.raises(vsing.InputError, match="aggregated over orientations: lambda_min_F_min"):
        vsing.sweep(POINTS, resolution=3, cone=(2, 5), fields=["lambda_min"])
