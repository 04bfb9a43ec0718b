#!/usr/bin/env python3
"""A real point-cloud client reads vsing's map PLY: CloudCompare (headless under xvfb-run) loads it with
every scalar field and the same values as the map's CSV.

usage: check_cloudcompare.py MAP.ply MAP.csv

CloudCompare exports what it loaded as ASCII (`-C_EXPORT_FMT ASC -ADD_HEADER -SAVE_CLOUDS`, 12 decimals);
every column of the CSV must be there, in any order, with the CSV's values to float32 precision (the PLY
stores float32: relative 2^-23, plus the export's 1e-12 absolute rounding). Exit 77 (ctest: skipped) only
when CloudCompare or xvfb-run is not installed.
"""
import csv
import glob
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def main(argv):
    if len(argv) != 2:
        print(__doc__)
        return 2
    ply, csv_path = argv
    for exe, pkg in (("CloudCompare", "cloudcompare"), ("xvfb-run", "xvfb")):
        if not shutil.which(exe):
            print("SKIP: %s not installed (Debian package %s)" % (exe, pkg))
            return 77
    with open(csv_path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        ref = np.array([[float(v) for v in row] for row in reader])
    with tempfile.TemporaryDirectory() as tmp:
        local = os.path.join(tmp, "map.ply")
        shutil.copy(ply, local)
        cmd = ["xvfb-run", "-a", "CloudCompare", "-SILENT", "-O", "map.ply", "-C_EXPORT_FMT", "ASC", "-ADD_HEADER", "-SAVE_CLOUDS"]
        r = subprocess.run(cmd, cwd=tmp, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=300)
        out = glob.glob(os.path.join(tmp, "map_*.asc"))
        if r.returncode != 0 or len(out) != 1:
            fail("CloudCompare did not export the cloud (exit %d): %s" % (r.returncode, r.stdout.decode()[-2000:]))
        with open(out[0]) as f:
            first = f.readline().strip()
            if not first.startswith("//"):
                fail("expected a //X Y Z ... header line, found %r" % first[:200])
            names = first[2:].split()
            data = np.loadtxt(f, ndmin=2)
    print("CloudCompare: %d points, %d columns: %s" % (data.shape[0], len(names), " ".join(names)))
    if data.shape[0] != ref.shape[0]:
        fail("CloudCompare loaded %d points, the CSV has %d" % (data.shape[0], ref.shape[0]))
    # CloudCompare upper-cases the coordinates; scalar fields keep the PLY's name without vsing's scalar_ prefix.
    cc = {n.lower() if n in ("X", "Y", "Z") else n: i for i, n in enumerate(names)}
    cc.update({n[len("scalar_"):]: i for n, i in list(cc.items()) if n.startswith("scalar_")})
    missing = [h for h in header if h not in cc]
    if missing:
        fail("fields missing in CloudCompare: %s" % missing)
    worst = 0.0
    for j, h in enumerate(header):
        a, b = data[:, cc[h]], ref[:, j]
        both_nan = np.isnan(a) & np.isnan(b)
        tol = 2.5e-7 * np.abs(b) + 1e-11
        bad = ~both_nan & ~(np.abs(a - b) <= tol)
        if bad.any():
            k = int(np.nonzero(bad)[0][0])
            fail("field %s, point %d: CloudCompare %r, CSV %r" % (h, k, a[k], b[k]))
        with np.errstate(invalid="ignore", divide="ignore"):
            rel = np.nanmax(np.where(np.abs(b) > 1e-6, np.abs(a - b) / np.abs(b), 0.0))
        worst = max(worst, float(rel))
    print("every one of the %d fields matches the CSV (worst relative difference %.2e)" % (len(header), worst))
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
