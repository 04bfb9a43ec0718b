#!/usr/bin/env python3
"""Tests mirror sources: every src/vsing/<area>/<concept>.h has tests/<area>/test_<concept>.cpp.

Usage: check_test_layout.py SOURCE_DIR         check the tree; exit 1 listing each header without its test
       check_test_layout.py --self-test        check that the check itself catches a missing test file
"""
import pathlib
import shutil
import sys
import tempfile

# Headers allowed to have no test file of their name, each with the reason. An entry whose test file exists
# (or whose header is gone) is an error too, so that the list only ever shrinks.
ALLOWLIST = {
    # Internal headers of one concept, tested through its public header (the per-ISA kernels and the lane
    # types are reached only through eigen6.h's dispatch; test_eigen6.cpp runs every ISA the CPU has).
    "core/eigen6_kernels.h": "internal to eigen6: covered by tests/core/test_eigen6.cpp",
    "core/eigen6_lanes.h": "internal to eigen6: covered by tests/core/test_eigen6.cpp",
    # Type aliases and the error base classes, no behaviour of their own; BehindCameraError's text and
    # fields are checked in tests/core/test_projection.cpp where it is thrown.
    "core/types.h": "aliases and error classes: checked where they are used (test_projection.cpp)",
    # A plain struct of three strings: written and read back by the manifest (test_manifest.cpp's
    # OutputFilesRoundTripWithTheirPrefix) and returned by the writers (test_reconstruct.cpp, test_outputs.cpp).
    "io/output_file.h": "plain struct: checked where it is recorded and read (tests/io/test_manifest.cpp)",
    # Pure interfaces of the servo (no code of their own): every task and constraint implementing them is run
    # through the finite-difference tester of tests/support/check_servo_rows.h.
    "servo/constraint.h": "interface: exercised by tests/servo/test_{velocity_bounds,fov_constraint,"
                          "lambda_min_constraint}.cpp through tests/support/check_servo_rows.h",
    "servo/task.h": "interface: exercised by tests/servo/test_{visual,active_vision,position,regularization}_task.cpp "
                    "through tests/support/check_servo_rows.h",
}


def problems(root: pathlib.Path, allowlist: dict) -> list:
    """One line per violation of the rule or stale allowlist entry, sorted."""
    src = root / "src" / "vsing"
    out = []
    headers = sorted(h.relative_to(src).as_posix() for h in src.glob("*/*.h"))
    for rel in headers:
        area, concept = rel.split("/")[0], pathlib.Path(rel).stem
        test = root / "tests" / area / f"test_{concept}.cpp"
        if test.is_file():
            if rel in allowlist:
                out.append(f"tests/{area}/test_{concept}.cpp exists: delete '{rel}' from ALLOWLIST in "
                           "tests/layout/check_test_layout.py")
        elif rel not in allowlist:
            out.append(f"src/vsing/{rel}: no tests/{area}/test_{concept}.cpp, expected one test file per "
                       "header (or an ALLOWLIST entry in tests/layout/check_test_layout.py with its reason)")
    for rel in sorted(set(allowlist) - set(headers)):
        out.append(f"src/vsing/{rel} no longer exists: delete it from ALLOWLIST in tests/layout/check_test_layout.py")
    return out


def check(root: pathlib.Path) -> int:
    if not (root / "src" / "vsing").is_dir():
        print(f"check_test_layout: {root}: no src/vsing, expected the source directory", file=sys.stderr)
        return 1
    found = problems(root, ALLOWLIST)
    for p in found:
        print(f"check_test_layout: {p}", file=sys.stderr)
    return 1 if found else 0


def self_test() -> int:
    """A tree with two areas: passes as built, then fails for a new untested header, then for a stale entry."""
    failures = []
    with tempfile.TemporaryDirectory() as d:
        root = pathlib.Path(d)
        for f in ["src/vsing/core/pose.h", "tests/core/test_pose.cpp", "src/vsing/core/types.h",
                  "src/vsing/map/sweep.h", "tests/map/test_sweep.cpp"]:
            (root / f).parent.mkdir(parents=True, exist_ok=True)
            (root / f).touch()
        allow = {"core/types.h": "reason"}
        if problems(root, allow):
            failures.append(f"a conforming tree was refused: {problems(root, allow)}")
        (root / "src/vsing/map/compare.h").touch()  # a new header, no test
        got = problems(root, allow)
        if len(got) != 1 or not got[0].startswith("src/vsing/map/compare.h: no tests/map/test_compare.cpp"):
            failures.append(f"a header without its test was not named: {got}")
        (root / "tests/map/test_compare.cpp").touch()
        (root / "tests/core/test_types.cpp").touch()  # the allowlisted header got its test: entry is stale
        got = problems(root, allow)
        if len(got) != 1 or "delete 'core/types.h'" not in got[0]:
            failures.append(f"a stale allowlist entry was not named: {got}")
        shutil.rmtree(root / "tests/core")
        (root / "src/vsing/core/types.h").unlink()  # the allowlisted header is gone: entry is stale
        (root / "src/vsing/core/pose.h").unlink()
        got = problems(root, allow)
        if len(got) != 1 or "core/types.h no longer exists" not in got[0]:
            failures.append(f"an allowlist entry for a removed header was not named: {got}")
    for f in failures:
        print(f"check_test_layout --self-test: {f}", file=sys.stderr)
    return 1 if failures else 0


def main(argv: list) -> int:
    if argv == ["--self-test"]:
        return self_test()
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 1
    return check(pathlib.Path(argv[0]))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
