#!/usr/bin/env python3
"""The contract of analysis/*.py that lets one long-lived process draw every figure: each script imports
without side effects, exposes main(argv) (argv without the script name), answers bad arguments with a
non-zero return instead of exiting the process, and gives the same pictures when called twice in a row in
the same interpreter (no state carried from one call to the next).

usage: check_analysis_scripts.py ANALYSIS_DIR RUN_DIR   (RUN_DIR: a `vsing run` output)
"""
import importlib.util
import inspect
import os
import shutil
import sys
import tempfile


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def load(path):
    spec = importlib.util.spec_from_file_location("check_" + os.path.basename(path)[:-3], path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def main(argv):
    if len(argv) != 2:
        print(__doc__)
        return 2
    adir, run = argv
    sys.dont_write_bytecode = True
    scripts = sorted(f for f in os.listdir(adir) if f.endswith(".py"))
    mods = {}
    for f in scripts:
        m = load(os.path.join(adir, f))
        if not callable(getattr(m, "main", None)):
            fail("%s: no main(argv)" % f)
        if len(inspect.signature(m.main).parameters) != 1:
            fail("%s: main must take exactly one argument (argv)" % f)
        mods[f] = m
        if f == "figure_server.py":
            continue
        try:
            rc = m.main([])  # no arguments: a usage message and a non-zero return, not SystemExit
        except SystemExit as e:
            fail("%s: main([]) raised SystemExit(%r) instead of returning" % (f, e.code))
        if not rc:
            fail("%s: main([]) returned %r, expected a non-zero usage error" % (f, rc))
    print("%d scripts import and expose main(argv): %s" % (len(scripts), ", ".join(scripts)))

    # Twice in one interpreter: identical bytes (matplotlib's Agg output is deterministic for equal input).
    servo = mods.get("servo_figures.py")
    exp = os.path.join(run, "servo", "eq19")
    if servo and os.path.isdir(exp):
        with tempfile.TemporaryDirectory() as tmp:
            outs = []
            for k in range(2):
                d = os.path.join(tmp, str(k))
                os.makedirs(d)
                for f in ("steps.csv", "scene.json"):
                    shutil.copy(os.path.join(exp, f), d)
                if servo.main([d]) != 0:
                    fail("servo_figures.main failed on %s" % d)
                outs.append({f: open(os.path.join(d, f), "rb").read() for f in sorted(os.listdir(d)) if f.endswith(".png")})
            if len(outs[0]) != 5 or outs[0] != outs[1]:
                fail("servo_figures.py: the second call in the same process drew different pictures (%s)" %
                     [f for f in outs[0] if outs[0].get(f) != outs[1].get(f)])
        print("servo_figures.main twice in one process: the same 5 PNGs, byte for byte")
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
