# The file rules of the analysis scripts (analysis/vsing_files.py, used by report_html.py and every figure
# script): only regular files are read (a FIFO is refused at once, never waited on), outputs go through a
# vsing temporary and never replace or write through a link, and a bad file is one InputError line naming it.
import os
import subprocess
import sys
from pathlib import Path

import pytest

ANALYSIS = Path(__file__).resolve().parents[2] / "analysis"
sys.path.insert(0, str(ANALYSIS))
import vsing_files  # noqa: E402
from vsing_files import InputError  # noqa: E402


def test_a_fifo_is_refused_without_blocking(tmp_path):
    fifo = tmp_path / "steps.csv"
    os.mkfifo(fifo)
    # open() would block here until a writer appears; open_input returns at once with the file's name.
    with pytest.raises(InputError, match=r"steps.csv: is a FIFO \(named pipe\), expected a regular file"):
        vsing_files.open_input(str(fifo))
    with pytest.raises(InputError, match="is a directory"):
        vsing_files.open_input(str(tmp_path))
    (tmp_path / "ok.csv").write_text("a,b\n1,2\n")
    with vsing_files.open_input(str(tmp_path / "ok.csv")) as f:
        assert f.read() == "a,b\n1,2\n"
    assert vsing_files.check_input(str(tmp_path / "ok.csv")) == 8  # bytes of "a,b\n1,2\n"


def test_outputs_never_replace_or_follow_a_link(tmp_path):
    target = tmp_path / "elsewhere.png"
    target.write_bytes(b"precious")
    link = tmp_path / "top_view.png"
    link.symlink_to(target)
    with pytest.raises(InputError, match="the output path is a symbolic link"):
        vsing_files.write_atomic(str(link), "x")
    with pytest.raises(InputError, match="symbolic link"):
        vsing_files.remove_output(str(link))
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure()
    with pytest.raises(InputError, match="symbolic link"):
        vsing_files.save_figure(fig, str(link))
    assert link.is_symlink() and target.read_bytes() == b"precious"
    # A regular file is replaced whole; no temporary is left beside it.
    out = tmp_path / "fig.png"
    vsing_files.save_figure(fig, str(out), dpi=20)
    plt.close(fig)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"  # the PNG signature (RFC 2083)
    vsing_files.write_atomic(str(tmp_path / "r.html"), "<p>")
    assert (tmp_path / "r.html").read_text() == "<p>"
    assert not [p for p in os.listdir(tmp_path) if p.startswith(".vsing-tmp-")]


def test_temporaries_have_the_names_vsing_cleans_up(tmp_path):
    t = vsing_files.temporary_for(str(tmp_path / "report.html"))
    name = os.path.basename(t)
    prefix = ".vsing-tmp-report.html-%d-" % os.getpid()
    assert name.startswith(prefix) and len(name) == len(prefix) + 16
    assert len(os.path.basename(vsing_files.temporary_for(str(tmp_path / ("n" * 255))))) == 255  # NAME_MAX


def run_report(directory):
    return subprocess.run([sys.executable, str(ANALYSIS / "report_html.py"), str(directory)], capture_output=True, text=True,
                          timeout=60)


def test_report_html_refuses_a_fifo_and_a_linked_page(tmp_path):
    pytest.importorskip("plotly")
    d = tmp_path / "exp"
    d.mkdir()
    (d / "scene.json").write_text('{"points": [[0.1, 0, 0]], "start_centre": [0, 0, 1], "desired_centre": [0, 0, 1]}')
    os.mkfifo(d / "steps.csv")
    with pytest.raises(InputError, match=r"steps.csv: is a FIFO"):
        import importlib.util

        spec = importlib.util.spec_from_file_location("report_html_under_test", ANALYSIS / "report_html.py")
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        mod.main([str(tmp_path)])
    os.remove(d / "steps.csv")
    (d / "steps.csv").write_text("t,cx,cy,cz\n0,0,0,1\n0.1,0,0,0.9\n")
    (tmp_path / "elsewhere.html").write_text("precious")
    (tmp_path / "report.html").symlink_to(tmp_path / "elsewhere.html")
    r = run_report(tmp_path)
    assert r.returncode != 0
    assert "report.html: the output path is a symbolic link" in r.stderr
    assert (tmp_path / "elsewhere.html").read_text() == "precious"
    os.remove(tmp_path / "report.html")
    r = run_report(tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "report.html").read_text().startswith("<!DOCTYPE html>")


def test_a_campaign_whose_every_controller_is_a_grid_draws_its_figures(tmp_path):
    # validate_plots.py divided by the number of plain controllers (zero here: the only entry is a grid), so
    # `vsing validate` of such a campaign failed in its figures. Now it draws the grid's heat maps, exit 0.
    binary = os.environ.get("VSING_BINARY")
    if not binary:
        pytest.skip("VSING_BINARY is not set (run through ctest)")
    (tmp_path / "g.yaml").write_text(
        "name: grid_only\npoints: [[0.10, 0.0, 0.0], [-0.05, 0.08, 0.0], [-0.07, -0.06, 0.0]]\n"
        "validate:\n  seed: 3\n  count: 2\n  dt: 0.05\n  duration: 1.0\n  bootstrap: 10\n"
        "  region: {kind: shell, distance: [0.03, 0.25], height: [0.35, 0.6]}\n"
        "  desired: {centre: [-0.28, -0.04, 0.50], look_at: centroid}\n  pose_check: {enabled: false}\n"
        "  controllers:\n    - name: av\n      grid: {active_vision.weight: [0.001, 0.01]}\n"
        "      controller: {visual: {weight: 1, gain: 1}, active_vision: {weight: 0.01, gain: 0.1}}\n")
    r = subprocess.run([binary, "validate", str(tmp_path / "g.yaml"), "-o", str(tmp_path / "out")],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "out" / "grid_avoidance.png").is_file() and (tmp_path / "out" / "grid_success.png").is_file()
