# The package after `cmake --install` into a temporary prefix: the compiled module, the pure-Python files,
# the stubs and py.typed land in the prefix's site directory, and that copy imports and computes alone (no
# build tree on the path) the same numbers as the build tree's.
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import vsing
from conftest import POINTS

CODE = """
import numpy as np, vsing
P = np.array({points})
ev = vsing.evaluate(P, vsing.look_at(np.array([[0.05, -0.02, 0.5]]), P.mean(axis=0)))
print(vsing.__file__)
print(repr(float(ev.sigma[0, 5])))
"""


def test_installed_package_imports_and_computes(tmp_path):
    build, cmake = os.environ.get("VSING_BUILD_DIR"), os.environ.get("VSING_CMAKE")
    if not build or not cmake:
        pytest.skip("VSING_BUILD_DIR / VSING_CMAKE not set: run through ctest")
    prefix = tmp_path / "prefix"
    r = subprocess.run([cmake, "--install", build, "--prefix", str(prefix)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    # Debian's layout: lib/python3/dist-packages under /usr, lib/python3.X/dist-packages elsewhere.
    pkgs = list(prefix.glob("lib/python3*/dist-packages/vsing"))
    assert len(pkgs) == 1, pkgs
    pkg = pkgs[0]
    for f in ("__init__.py", "_results.py", "_errors.py", "__init__.pyi", "_vsing.pyi", "py.typed"):
        assert (pkg / f).is_file(), f
    assert len(list(pkg.glob("_vsing*.so"))) == 1
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(pkg.parent)
    r = subprocess.run([sys.executable, "-c", CODE.format(points=POINTS.tolist())], capture_output=True, text=True,
                       env=env, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    where, value = r.stdout.split()
    assert Path(where).resolve().parent == pkg.resolve()
    here = vsing.evaluate(POINTS, vsing.look_at(np.array([[0.05, -0.02, 0.5]]), POINTS.mean(axis=0)))
    assert float(value) == float(here.sigma[0, 5])  # the same library: the same double
