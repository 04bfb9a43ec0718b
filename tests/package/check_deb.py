#!/usr/bin/env python3
"""The Debian package of a build: `cpack -G DEB` writes vsing_<version>_amd64.deb; its control fields and
file list are what docs/commands.md promises; unpacked into a scratch root (dpkg-deb -x) its `vsing run`,
its `import vsing` and a find_package(vsing) consumer work from there; lintian reports no error.

usage: check_deb.py BUILD_DIR VERSION WORK_DIR CONSUMER_SRC CXX CMAKE CPACK

Why the environment of each step is what it is (the package is unpacked, not installed):
- vsing run: no variable at all. The binary links vsing's libraries statically and only Debian's shared
  libraries dynamically (no LD_LIBRARY_PATH), and finds the bundled scenario and the analysis scripts
  relative to its own path (<root>/usr/bin/../share/vsing), which is what makes it work from any directory.
- import vsing: PYTHONPATH=<root>/usr/lib/python3/dist-packages, since the scratch root is not on
  /usr/bin/python3's path the way /usr/lib/python3/dist-packages is once installed. Nothing else: the
  package finds <root>/usr/share/vsing relative to itself.
- the consumer: CMAKE_FIND_ROOT_PATH=<root> re-roots CMake's search of the system prefix /usr into the
  scratch root, so find_package(vsing) finds it exactly as it would under /usr: with no CMAKE_PREFIX_PATH.
"""
import os
import re
import shutil
import subprocess
import sys
import time

failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)
        print("FAIL: " + msg)
    return cond


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        print("$ " + " ".join(map(str, cmd)) + "\n" + r.stdout[-4000:] + r.stderr[-4000:])
    return r


def clean_env():
    return {k: v for k, v in os.environ.items() if not k.startswith("VSING_") and k not in ("PYTHONPATH", "LD_LIBRARY_PATH")}


def main(argv):
    if len(argv) != 7:
        print(__doc__)
        return 2
    build, version, work, consumer, cxx, cmake, cpack = argv
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    deb_name = f"vsing_{version}_amd64.deb"

    # 1. The package, from the finished build (CPack re-runs the install rules into a staging directory).
    t0 = time.perf_counter()
    r = run([cpack, "-G", "DEB", "--config", os.path.join(build, "CPackConfig.cmake"), "-B", os.path.join(work, "cpack")],
            cwd=build)
    print(f"cpack -G DEB: {time.perf_counter() - t0:.1f} s")
    if not check(r.returncode == 0, "cpack -G DEB failed"):
        return 1
    deb = os.path.join(work, "cpack", deb_name)
    if not check(os.path.isfile(deb), f"cpack wrote no {deb_name} ({os.listdir(os.path.join(work, 'cpack'))})"):
        return 1

    # 2. Control fields.
    info = run(["dpkg-deb", "-f", deb]).stdout
    fields = dict(re.findall(r"^([A-Za-z-]+): (.*)$", info, re.M))
    check(fields.get("Package") == "vsing", f"Package: {fields.get('Package')!r}, expected vsing")
    check(fields.get("Version") == version, f"Version: {fields.get('Version')!r}, expected {version}")
    check(fields.get("Architecture") == "amd64", f"Architecture: {fields.get('Architecture')!r}, expected amd64")
    depends = [d.strip().split(" ")[0] for d in fields.get("Depends", "").split(",")]
    # python3 + numpy + matplotlib by hand; libc6, libstdc++6 and TBB come from dpkg-shlibdeps (the binary and the
    # module link them), so their presence shows that the shared-library scan ran.
    for want in ("python3", "python3-numpy", "python3-matplotlib", "libc6", "libstdc++6", "libtbb12"):
        check(want in depends, f"Depends lacks {want}: {fields.get('Depends')}")
    print("Depends: " + fields.get("Depends", ""))

    # 3. The file list.
    listing = run(["dpkg-deb", "-c", deb]).stdout.splitlines()
    files = [ln.split()[-1].lstrip(".") for ln in listing if not ln.startswith("d")]
    size = sum(int(ln.split()[2]) for ln in listing if not ln.startswith("d"))
    print(f"{deb_name}: {os.path.getsize(deb)} bytes, {len(files)} files, {size} bytes unpacked")
    for want in ("/usr/bin/vsing", "/usr/include/vsing/core/cylinder.h", "/usr/lib/cmake/vsing/vsingConfig.cmake",
                 "/usr/lib/cmake/vsing/vsingTargets.cmake", "/usr/lib/python3/dist-packages/vsing/__init__.py",
                 "/usr/lib/python3/dist-packages/vsing/plots.py", "/usr/lib/python3/dist-packages/vsing/_layout.py",
                 "/usr/share/vsing/data/scenarios/default.yaml", "/usr/share/vsing/data/scenarios/paper_servo.yaml",
                 "/usr/share/vsing/analysis/servo_figures.py", "/usr/share/vsing/analysis/figure_server.py",
                 "/usr/share/doc/vsing/copyright", "/usr/share/doc/vsing/changelog.gz", "/usr/share/doc/vsing/README.md",
                 "/usr/share/doc/vsing/examples/notebooks/paper_servo.ipynb"):
        check(want in files, f"the package has no {want}")
    check(any(re.fullmatch(r"/usr/lib/python3/dist-packages/vsing/_vsing\..*\.so", f) for f in files),
          "the package has no compiled module in /usr/lib/python3/dist-packages/vsing")
    check(any(re.fullmatch(r"/usr/lib/(x86_64-linux-gnu/)?libvsing_core\.a", f) for f in files), "no libvsing_core.a")
    check(not [f for f in files if "__pycache__" in f or f.endswith(".pyc")], "the package holds bytecode caches")
    check(not [f for f in files if re.match(r"/usr/lib/python3\.\d+/", f)], "a Python copy outside lib/python3/dist-packages")
    check(all(f.startswith("/usr/") for f in files), "files outside /usr")

    # 4. Unpacked into a scratch root.
    root = os.path.join(work, "root")
    check(run(["dpkg-deb", "-x", deb, root]).returncode == 0, "dpkg-deb -x failed")
    usr = os.path.join(root, "usr")
    elsewhere = os.path.join(work, "elsewhere")  # an empty working directory: nothing found relative to it
    os.makedirs(elsewhere)

    # vsing run of the bundled default scenario, its eval and servo stages (the servo stage draws the servo
    # figures with the installed analysis scripts), with no VSING_* variable.
    out = os.path.join(elsewhere, "out")
    r = run([os.path.join(usr, "bin", "vsing"), "run", "--only", "eval,servo", "-o", out], cwd=elsewhere, env=clean_env())
    if check(r.returncode == 0, f"the unpacked vsing run failed (exit {r.returncode})"):
        man = open(os.path.join(out, "manifest.json")).read()
        want = os.path.realpath(os.path.join(usr, "share", "vsing", "data", "scenarios", "default.yaml"))
        check(want in man, f"manifest.json does not name the unpacked default scenario {want} as the input")
        pngs = [f for _, _, fs in os.walk(out) for f in fs if f.endswith(".png")]
        check(len(pngs) >= 5, f"vsing run drew {len(pngs)} PNGs with the unpacked analysis scripts, expected the servo figures")
        check(os.path.isfile(os.path.join(out, "report.md")), "no report.md")

    # import vsing: 0.25 is the circumradius of the 3-4-5 right triangle scaled by 0.1 (hypotenuse 0.5 / 2).
    site = os.path.join(usr, "lib", "python3", "dist-packages")
    code = ("import numpy as np, vsing, vsing.plots\n"
            "print(vsing.__file__)\nprint(vsing.plots.analysis_dir())\nprint(vsing.data_dir())\n"
            "print(repr(vsing.singularity_cylinder(np.array([[0, 0, 0], [0.3, 0, 0], [0, 0.4, 0.]])).radius))\n")
    r = run([sys.executable, "-c", code], cwd=elsewhere, env=dict(clean_env(), PYTHONPATH=site))
    if check(r.returncode == 0, "import vsing from the unpacked package failed"):
        where, adir, ddir, radius = r.stdout.split()
        real = os.path.realpath
        check(real(where).startswith(real(site)), f"vsing imported from {where}, not from {site}")
        check(real(adir) == real(os.path.join(usr, "share", "vsing", "analysis")), f"vsing.plots.analysis_dir() is {adir}")
        check(real(ddir) == real(os.path.join(usr, "share", "vsing", "data")), f"vsing.data_dir() is {ddir}")
        check(abs(float(radius) - 0.25) < 1e-15, f"radius {radius}, expected 0.25")

    # find_package(vsing) with no CMAKE_PREFIX_PATH, re-rooted into the scratch root.
    cb = os.path.join(work, "consumer")
    r = run([cmake, "-S", consumer, "-B", cb, f"-DCMAKE_CXX_COMPILER={cxx}", f"-DCMAKE_FIND_ROOT_PATH={root}",
             "-DCMAKE_FIND_ROOT_PATH_MODE_PACKAGE=BOTH", "-DCMAKE_FIND_ROOT_PATH_MODE_INCLUDE=BOTH",
             "-DCMAKE_FIND_ROOT_PATH_MODE_LIBRARY=BOTH"], env=clean_env())
    if check(r.returncode == 0, "configuring the find_package consumer against the unpacked package failed"):
        cache = open(os.path.join(cb, "CMakeCache.txt")).read()
        m = re.search(r"^vsing_DIR:PATH=(.*)$", cache, re.M)
        check(m and os.path.realpath(m.group(1)).startswith(os.path.realpath(root)), f"find_package(vsing) found {m and m.group(1)}, not the unpacked root")
        if check(run([cmake, "--build", cb]).returncode == 0, "building the consumer failed"):
            r = run([os.path.join(cb, "c")])
            check(r.returncode == 0 and r.stdout.strip() == "0.25", f"consumer printed {r.stdout.strip()!r}, expected 0.25")

    # 5. lintian: no error (warnings and notes are printed, not fatal).
    if shutil.which("lintian"):
        r = subprocess.run(["lintian", "--tag-display-limit", "0", deb], capture_output=True, text=True)
        print("lintian:\n" + (r.stdout + r.stderr).strip())
        errors = [ln for ln in (r.stdout + r.stderr).splitlines() if ln.startswith("E: ")]
        check(not errors, f"lintian reports {len(errors)} error(s)")
    else:
        check(False, "lintian is not installed (.ci/packages.txt lists it)")

    if failures:
        return 1
    shutil.rmtree(work, ignore_errors=True)
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
