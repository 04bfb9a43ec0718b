#!/usr/bin/env python3
"""The Debian packages of a build: `cpack -G DEB` writes vsing, python3-vsing and libvsing-dev
(<package>_<version>_amd64.deb); their control fields and file lists are what README and docs/commands.md
promise, and no file is in two of them; the manual pages cover every command and option that the program's
own --help lists; unpacked into scratch roots (dpkg-deb -x), vsing's `vsing run`, python3-vsing's
`import vsing`, and a find_package(vsing) consumer from libvsing-dev alone work; every Debian package that
the consumer's find_package(vsing) uses is among libvsing-dev's Depends (recursively); lintian reports no
error and no warning.

usage: check_deb.py BUILD_DIR VERSION WORK_DIR CONSUMER_SRC CXX CMAKE CPACK

Why the environment of each step is what it is (the packages are unpacked, not installed):
- vsing run: no variable at all. The binary links vsing's libraries statically and only Debian's shared
  libraries dynamically (no LD_LIBRARY_PATH), and finds the bundled scenario and the analysis scripts
  relative to its own path (<root>/usr/bin/../share/vsing), which is what makes it work from any directory.
- import vsing: PYTHONPATH=<root>/usr/lib/python3/dist-packages, since the scratch root is not on
  /usr/bin/python3's path the way /usr/lib/python3/dist-packages is once installed. Nothing else: the
  package finds <root>/usr/share/vsing (from the package vsing, unpacked into the same root) relative to itself.
- the consumer: CMAKE_FIND_ROOT_PATH=<devroot> re-roots CMake's search of the system prefix /usr into a root
  holding libvsing-dev only, so find_package(vsing) finds it exactly as it would under /usr: with no
  CMAKE_PREFIX_PATH. Its dependencies are this machine's Debian packages; the Depends check maps each file
  the configure found (CMakeCache.txt) to its package (dpkg -S) and that package to libvsing-dev's Depends
  closure (/var/lib/dpkg/status), which is what `apt install ./libvsing-dev_*.deb` on a clean machine installs.
"""
import gzip
import os
import re
import shutil
import subprocess
import sys
import time

failures = []
PACKAGES = ("vsing", "python3-vsing", "libvsing-dev")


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


def dep_names(field):
    """Package names of a Depends-like field, every alternative of an "a | b" included, ":any" dropped."""
    names = []
    for item in field.split(","):
        for alt in item.split("|"):
            alt = alt.strip()
            if alt:
                names.append(re.split(r"[\s(:]", alt, maxsplit=1)[0])
    return names


def installed_closure(roots):
    """The installed packages that installing `roots` pulls in: Depends and Pre-Depends, recursively
    (every installed alternative, virtual packages through Provides), from /var/lib/dpkg/status."""
    deps, provides = {}, {}
    for para in open("/var/lib/dpkg/status", encoding="utf-8", errors="replace").read().split("\n\n"):
        f = dict(re.findall(r"^([A-Za-z-]+): (.*)$", para, re.M))
        if "Package" not in f or "install ok installed" not in f.get("Status", ""):
            continue
        name = f["Package"]
        deps.setdefault(name, []).extend(dep_names(f.get("Depends", "") + "," + f.get("Pre-Depends", "")))
        for p in dep_names(f.get("Provides", "")):
            provides.setdefault(p, []).append(name)
    seen, todo = set(), list(roots)
    while todo:
        p = todo.pop()
        for q in [p] + provides.get(p, []):
            if q in deps and q not in seen:
                seen.add(q)
                todo.extend(deps[q])
    return seen


def owners(paths):
    """{path: [Debian packages that own it]} from dpkg -S (the path as given, then its real path: the
    alternatives' symlinks such as /usr/bin/mpicxx belong to no package)."""
    out = {}
    for attempt in (lambda p: p, os.path.realpath):
        todo = [p for p in paths if p not in out]
        if not todo:
            break
        r = subprocess.run(["dpkg", "-S"] + [attempt(p) for p in todo], capture_output=True, text=True)
        by_query = {}
        for ln in r.stdout.splitlines():
            if ln.startswith("diversion ") or ": " not in ln:
                continue
            pk, path = ln.rsplit(": ", 1)
            by_query[path] = [x.strip().split(":")[0] for x in pk.split(",")]
        for p in todo:
            if attempt(p) in by_query:
                out[p] = by_query[attempt(p)]
    return out


def man_text(path):
    """A manual page's roff source as plain words: fonts dropped, "\\-" as "-"."""
    t = gzip.open(path, "rt", encoding="utf-8").read()
    return re.sub(r"\\f[BIRP]|\\/|\\,", "", t).replace("\\-", "-")


def main(argv):
    if len(argv) != 7:
        print(__doc__)
        return 2
    build, version, work, consumer, cxx, cmake, cpack = argv
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)

    # 1. The packages, from the finished build (CPack re-runs the install rules into a staging directory).
    t0 = time.perf_counter()
    r = run([cpack, "-G", "DEB", "--config", os.path.join(build, "CPackConfig.cmake"), "-B", os.path.join(work, "cpack")],
            cwd=build)
    print(f"cpack -G DEB: {time.perf_counter() - t0:.1f} s")
    if not check(r.returncode == 0, "cpack -G DEB failed"):
        return 1
    debs = {p: os.path.join(work, "cpack", f"{p}_{version}_amd64.deb") for p in PACKAGES}
    written = sorted(f for f in os.listdir(os.path.join(work, "cpack")) if f.endswith(".deb"))
    check(written == sorted(os.path.basename(d) for d in debs.values()), f"cpack wrote {written}, expected the three of {PACKAGES}")
    if not all(check(os.path.isfile(d), f"cpack wrote no {os.path.basename(d)}") for d in debs.values()):
        return 1

    # 2. Control fields. Depends of vsing and python3-vsing: python3 + numpy + matplotlib by hand; libc6,
    # libstdc++6 and TBB come from dpkg-shlibdeps (the binary and the module link them), so their presence
    # shows that the shared-library scan ran. libvsing-dev's are checked against the consumer below.
    fields = {}
    for p, deb in debs.items():
        info = run(["dpkg-deb", "-f", deb]).stdout
        f = fields[p] = dict(re.findall(r"^([A-Za-z-]+): (.*)$", info, re.M))
        check(f.get("Package") == p, f"Package: {f.get('Package')!r}, expected {p}")
        check(f.get("Version") == version, f"{p}: Version {f.get('Version')!r}, expected {version}")
        check(f.get("Architecture") == "amd64", f"{p}: Architecture {f.get('Architecture')!r}, expected amd64")
        check(f.get("Maintainer", "").startswith("vsing project <"), f"{p}: Maintainer {f.get('Maintainer')!r}, expected the project")
        print(f"{p}: {os.path.getsize(deb)} bytes; Depends: {f.get('Depends', '')}")
    want_section = {"vsing": "science", "python3-vsing": "python", "libvsing-dev": "libdevel"}
    for p, s in want_section.items():
        check(fields[p].get("Section") == s, f"{p}: Section {fields[p].get('Section')!r}, expected {s}")
    synopses = [fields[p].get("Description", "") for p in PACKAGES]
    check(len(set(synopses)) == 3, f"the three packages share a synopsis: {synopses}")
    want_depends = {"vsing": ("python3", "python3-numpy", "python3-matplotlib", "libc6", "libstdc++6", "libtbb12"),
                    "python3-vsing": ("vsing", "python3", "python3-numpy", "python3-matplotlib", "libc6", "libtbb12")}
    for p, wants in want_depends.items():
        got = dep_names(fields[p].get("Depends", ""))
        for w in wants:
            check(w in got, f"{p}: Depends lacks {w}: {fields[p].get('Depends')}")
    check(f"vsing (= {version})" in fields["python3-vsing"].get("Depends", ""),
          "python3-vsing does not depend on vsing of its own version (it uses /usr/share/vsing)")

    # 3. The file lists: what each package holds, and no file in two.
    files = {}
    for p, deb in debs.items():
        listing = run(["dpkg-deb", "-c", deb]).stdout.splitlines()
        files[p] = [ln.split()[-1].lstrip(".") for ln in listing if not ln.startswith("d")]
        size = sum(int(ln.split()[2]) for ln in listing if not ln.startswith("d"))
        print(f"{p}: {len(files[p])} files, {size} bytes unpacked")
        for want in (f"/usr/share/doc/{p}/copyright", f"/usr/share/doc/{p}/changelog.gz"):
            check(want in files[p], f"{p} has no {want}")
        check(all(f.startswith("/usr/") for f in files[p]), f"{p}: files outside /usr")
        check(not [f for f in files[p] if "__pycache__" in f or f.endswith(".pyc")], f"{p} holds bytecode caches")
    wants = {
        "vsing": ("/usr/bin/vsing", "/usr/share/vsing/data/scenarios/default.yaml", "/usr/share/vsing/data/scenarios/paper_servo.yaml",
                  "/usr/share/vsing/analysis/servo_figures.py", "/usr/share/vsing/analysis/figure_server.py",
                  "/usr/share/doc/vsing/README.md", "/usr/share/doc/vsing/examples/notebooks/paper_servo.ipynb",
                  "/usr/share/man/man1/vsing.1.gz", "/usr/share/man/man1/vsing-servo.1.gz"),
        "python3-vsing": ("/usr/lib/python3/dist-packages/vsing/__init__.py", "/usr/lib/python3/dist-packages/vsing/plots.py",
                          "/usr/lib/python3/dist-packages/vsing/_layout.py"),
        "libvsing-dev": ("/usr/include/vsing/core/cylinder.h", "/usr/lib/cmake/vsing/vsingConfig.cmake",
                         "/usr/lib/cmake/vsing/vsingTargets.cmake", "/usr/lib/cmake/vsing/VsingImportedTargets.cmake"),
    }
    for p, ws in wants.items():
        for w in ws:
            check(w in files[p], f"{p} has no {w}")
    check(any(re.fullmatch(r"/usr/lib/python3/dist-packages/vsing/_vsing\..*\.so", f) for f in files["python3-vsing"]),
          "python3-vsing has no compiled module in /usr/lib/python3/dist-packages/vsing")
    check(any(re.fullmatch(r"/usr/lib/(x86_64-linux-gnu/)?libvsing_core\.a", f) for f in files["libvsing-dev"]),
          "libvsing-dev has no libvsing_core.a")
    check(not [f for f in files["python3-vsing"] if not f.startswith(("/usr/lib/python3/dist-packages/vsing/", "/usr/share/doc/python3-vsing/"))],
          "python3-vsing holds files outside its module and doc directories")
    check(not [f for f in files["libvsing-dev"] if f.startswith(("/usr/bin/", "/usr/share/vsing/", "/usr/lib/python3"))],
          "libvsing-dev holds the command, its data or the Python package")
    check(not [f for f in files["vsing"] if f.startswith(("/usr/include/", "/usr/lib/"))], "vsing holds headers or libraries")
    seen = {}
    for p in PACKAGES:
        for f in files[p]:
            check(f not in seen, f"{f} is in both {seen.get(f)} and {p}")
            seen[f] = p

    # The copyright file (the same in the three): machine-readable, GPL-3.0-or-later, the common licence.
    root = os.path.join(work, "root")  # vsing + python3-vsing
    devroot = os.path.join(work, "devroot")  # libvsing-dev only
    for p, dest in (("vsing", root), ("python3-vsing", root), ("libvsing-dev", devroot)):
        check(run(["dpkg-deb", "-x", debs[p], dest]).returncode == 0, f"dpkg-deb -x {p} failed")
    usr = os.path.join(root, "usr")
    cr = open(os.path.join(usr, "share", "doc", "vsing", "copyright")).read()
    check(cr.startswith("Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/\n"), "copyright: no DEP-5 Format line")
    check(re.search(r"^Files: \*\nCopyright: .*\nLicense: GPL-3.0-or-later$", cr, re.M) is not None, "copyright: no Files: * GPL-3.0-or-later stanza")
    check("/usr/share/common-licenses/GPL-3" in cr, "copyright does not point to /usr/share/common-licenses/GPL-3")
    for dep in ("CGAL", "Eigen", "PCL", "NLopt", "SuiteSparse", "oneTBB", "CLI11", "yaml-cpp", "nlohmann_json", "pybind11", "Boost", "GMP"):
        check(dep in cr, f"copyright does not list {dep}'s licence")

    elsewhere = os.path.join(work, "elsewhere")  # an empty working directory: nothing found relative to it
    os.makedirs(elsewhere)
    vsing = os.path.join(usr, "bin", "vsing")

    # 4. Manual pages: one per command that the unpacked program's --help lists (and vsing.1), each naming
    # every option of that command's --help.
    r = run([vsing, "--help"], cwd=elsewhere, env=clean_env())
    commands = re.findall(r"^  ([a-z][a-z0-9-]*)  +\S", r.stdout.split("Subcommands:", 1)[-1], re.M)
    check(len(commands) >= 10, f"vsing --help lists {len(commands)} commands: {commands}")
    man1 = "/usr/share/man/man1/"
    pages = sorted(f[len(man1):] for f in files["vsing"] if f.startswith(man1))
    check(pages == sorted(["vsing.1.gz"] + [f"vsing-{c}.1.gz" for c in commands]),
          f"manual pages {pages}, expected vsing.1.gz and vsing-<command>.1.gz for {commands}")
    for c in [None] + commands:
        page = os.path.join(usr, "share", "man", "man1", f"vsing-{c}.1.gz" if c else "vsing.1.gz")
        if not os.path.isfile(page):
            continue
        text = man_text(page)
        h = run([vsing] + ([c] if c else []) + ["--help"], cwd=elsewhere, env=clean_env()).stdout
        options = set(re.findall(r"^\s+(?:-\w,)?(--[a-z][a-z0-9-]*)", h, re.M))
        check(options, f"vsing {c} --help lists no option")
        missing = sorted(o for o in options if not re.search(re.escape(o) + r"(?![a-z0-9-])", text))
        check(not missing, f"{os.path.basename(page)} lacks the options {missing} of `vsing {c or ''} --help`")
        check(re.search(r"^\.TH VSING" + (f"-{c.upper()}" if c else "") + r" \"1\"", text, re.M) is not None,
              f"{os.path.basename(page)} has no .TH line of section 1")
    r = run(["man", "--warnings", "-E", "UTF-8", "-l", "-Tutf8", "-Z", os.path.join(usr, "share", "man", "man1", "vsing-servo.1.gz")],
            env=dict(clean_env(), LC_ALL="C.UTF-8"))
    check(r.returncode == 0 and not r.stderr.strip(), f"man vsing-servo: exit {r.returncode}, {r.stderr.strip()!r}")

    # 5. vsing run of the bundled default scenario, its eval and servo stages (the servo stage draws the servo
    # figures with the installed analysis scripts), with no VSING_* variable.
    out = os.path.join(elsewhere, "out")
    r = run([vsing, "run", "--only", "eval,servo", "-o", out], cwd=elsewhere, env=clean_env())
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

    # 6. find_package(vsing) from libvsing-dev alone, with no CMAKE_PREFIX_PATH, re-rooted into its root.
    cb = os.path.join(work, "consumer")
    r = run([cmake, "-S", consumer, "-B", cb, f"-DCMAKE_CXX_COMPILER={cxx}", f"-DCMAKE_FIND_ROOT_PATH={devroot}",
             "-DCMAKE_FIND_ROOT_PATH_MODE_PACKAGE=BOTH", "-DCMAKE_FIND_ROOT_PATH_MODE_INCLUDE=BOTH",
             "-DCMAKE_FIND_ROOT_PATH_MODE_LIBRARY=BOTH"], env=clean_env())
    if check(r.returncode == 0, "configuring the find_package consumer against the unpacked libvsing-dev failed"):
        cache = open(os.path.join(cb, "CMakeCache.txt")).read()
        m = re.search(r"^vsing_DIR:PATH=(.*)$", cache, re.M)
        check(m and os.path.realpath(m.group(1)).startswith(os.path.realpath(devroot)),
              f"find_package(vsing) found {m and m.group(1)}, not the unpacked libvsing-dev")
        if check(run([cmake, "--build", cb]).returncode == 0, "building the consumer failed"):
            r = run([os.path.join(cb, "c")])
            check(r.returncode == 0 and r.stdout.strip() == "0.25", f"consumer printed {r.stdout.strip()!r}, expected 0.25")
        # Every file or directory that vsing's CMake package found on this machine (the cache's PATH and
        # FILEPATH entries, the toolchain's CMAKE_* aside) belongs to a package that libvsing-dev pulls in.
        found = {}
        for key, typ, val in re.findall(r"^([A-Za-z0-9_.+-]+):(PATH|FILEPATH)=(.*)$", cache, re.M):
            if key.startswith("CMAKE_") or not val.startswith("/") or val.startswith((work, devroot)) or not os.path.exists(val):
                continue
            found[key] = val
        check(len(found) >= 15, f"the consumer's cache names only {sorted(found)}: the dependency check would test nothing")
        closure = installed_closure(dep_names(fields["libvsing-dev"].get("Depends", "")))
        own = owners(sorted(set(found.values())))
        uncovered = 0
        for key, val in sorted(found.items()):
            pk = own.get(val, [])
            ok = any(x in closure for x in pk) if os.path.isdir(val) else bool(pk) and all(x in closure for x in pk)
            uncovered += not check(ok, f"find_package(vsing) used {key}={val} (package {', '.join(pk) or 'none'}), "
                                       f"which libvsing-dev's Depends do not pull in")
        print(f"libvsing-dev's Depends ({len(closure)} packages with theirs) cover {len(found) - uncovered} of the "
              f"{len(found)} paths the consumer's find_package(vsing) found")

    # 7. lintian: no error and no warning (information and pedantic notes are printed, not fatal).
    if shutil.which("lintian"):
        r = subprocess.run(["lintian", "--tag-display-limit", "0"] + list(debs.values()), capture_output=True, text=True)
        print("lintian:\n" + (r.stdout + r.stderr).strip())
        bad = [ln for ln in (r.stdout + r.stderr).splitlines() if ln.startswith(("E: ", "W: "))]
        check(not bad, f"lintian reports {len(bad)} error(s) or warning(s)")
    else:
        check(False, "lintian is not installed (.ci/packages.txt lists it)")

    if failures:
        return 1
    shutil.rmtree(work, ignore_errors=True)
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
