# vsing.sweep and Scenario.sweep against `vsing sweep`: the same samples (the map files hold float32, here
# float64: float32(ours) equals theirs exactly), the same summary numbers.
import json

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
    np.testing.assert_array_equal(np.float32(m.fields["sigma_6"]), np.array(csv["sigma_6"], dtype=np.float32))
    s = json.loads((tmp_path / "out" / "slice.summary.json").read_text())
    for k in ("map", "samples", "valid", "singular", "singular_threshold", "min_sigma_min", "ranges", "fields",
              "grid", "orientation", "scene"):
        assert m.summary[k] == s[k], k
    # The grid: first axis fastest, so reshape gives [v, u].
    g = m.grid("sigma_6")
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
    assert list(m.fields) == names[3:] == ["sigma_6", "lambda_min_F"]
    np.testing.assert_array_equal(np.float32(m.fields["sigma_6"]), data[:, 3])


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


def test_bad_sweep_arguments():
    with pytest.raises(ValueError, match=r"slice: expected 'x=VALUE'"):
        vsing.sweep(POINTS, slice="w=1")
    with pytest.raises(ValueError, match=r"extent: expected 4 numbers"):
        vsing.sweep(POINTS, extent=(0, 1))
    with pytest.raises(vsing.InputError) as e:
        vsing.sweep(POINTS, fields=["sigma_7"], resolution=5)
    assert "sigma_7" in str(e.value) and e.value.field.startswith("sweep.maps[0].fields")
    with pytest.raises(vsing.InputError) as e:
        vsing.sweep(POINTS, extent=(0.3, -0.3, -0.3, 0.3), resolution=5)
    assert e.value.field.startswith("sweep.maps[0]")
    with pytest.raises(ValueError, match=r"look_at: expected"):
        vsing.sweep(POINTS, look_at=[0, 0])
    with pytest.raises(ValueError, match=r"name: no map named 'nope'"):
        vsing.Scenario.load(vsing_data() / "scenarios" / "default.yaml").sweep("nope")


def vsing_data():
    from conftest import DATA
    return DATA
