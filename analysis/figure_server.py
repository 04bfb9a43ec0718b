#!/usr/bin/env python3
"""One long-lived Python process that draws every figure of a vsing run: vsing feeds it jobs over a pipe
so matplotlib is imported once, not once per picture set.

usage: figure_server.py --dir ANALYSIS_DIR --reply-fd N

Protocol (one JSON object per line):
  stdin (from vsing):  {"id": 7, "script": "servo_figures.py", "args": ["out/servo/eq7"]}
  fd N (to vsing):     first {"ready": true} (or {"ready": false, "error": "..."} when matplotlib or numpy
                       is missing), then per job {"id": 7, "rc": 0, "error": "", "seconds": 0.41, "cpu_seconds": 0.39}
End of stdin ends the server. Each script is imported once and called as main(argv) (argv without the
script name); stdout of the scripts is the server's stdout (vsing points it at its stderr).
"""
import importlib.util
import json
import os
import sys
import time
import traceback

sys.dont_write_bytecode = True  # the analysis directory may be a read-only install: no __pycache__ there


def load(modules, directory, script):
    if script not in modules:
        if os.sep in script or not script.endswith(".py"):
            raise ValueError("expected a script name like name.py, found %r" % script)
        path = os.path.join(directory, script)
        if not os.path.isfile(path):
            raise FileNotFoundError("%s: no such analysis script" % path)
        spec = importlib.util.spec_from_file_location("vsing_analysis_" + script[:-3], path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        if not callable(getattr(mod, "main", None)):
            raise AttributeError("%s: has no main(argv)" % path)
        modules[script] = mod
    return modules[script]


def run_job(modules, directory, job, plt, rc_defaults):
    import matplotlib

    t0, c0 = time.perf_counter(), time.process_time()
    rc, err = 0, ""
    try:
        r = load(modules, directory, job["script"]).main(list(job.get("args", [])))
        rc = int(r or 0)
        if rc:
            err = "main() returned %d" % rc
    except SystemExit as e:  # scripts may still sys.exit(message) on bad input
        if isinstance(e.code, int) or e.code is None:
            rc = e.code or 0
            err = "exit %d" % rc if rc else ""
        else:
            rc, err = 1, str(e.code)
    except Exception as e:  # noqa: BLE001 -- reported to vsing, which names the script
        rc = 1
        err = "%s: %s" % (type(e).__name__, e)
        # A bad input file (vsing_files.InputError) is the user's one-line error; anything else is a bug
        # of the script, whose traceback helps.
        if type(e).__name__ != "InputError":
            traceback.print_exc(file=sys.stderr)
    finally:
        # No state leaks from one job into the next: open figures and rc settings are reset.
        plt.close("all")
        matplotlib.rcParams.update(rc_defaults)
        sys.stdout.flush()
        sys.stderr.flush()
    return {"id": job.get("id"), "rc": rc, "error": err, "seconds": round(time.perf_counter() - t0, 4),
            "cpu_seconds": round(time.process_time() - c0, 4)}


def main(argv):
    directory, reply_fd = None, None
    it = iter(argv)
    for a in it:
        if a == "--dir":
            directory = next(it)
        elif a == "--reply-fd":
            reply_fd = int(next(it))
        else:
            sys.stderr.write(__doc__)
            return 2
    if directory is None or reply_fd is None:
        sys.stderr.write(__doc__)
        return 2
    reply = os.fdopen(reply_fd, "w", buffering=1)
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy  # noqa: F401
    except Exception as e:  # noqa: BLE001
        reply.write(json.dumps({"ready": False, "error": "%s: %s" % (type(e).__name__, e)}) + "\n")
        return 0
    reply.write(json.dumps({"ready": True, "python": sys.version.split()[0]}) + "\n")
    rc_defaults = dict(matplotlib.rcParams)
    modules = {}
    for line in sys.stdin:
        line = line.strip()
        if not line:
            continue
        try:
            job = json.loads(line)
        except ValueError as e:
            reply.write(json.dumps({"id": None, "rc": 1, "error": "bad job line: %s" % e}) + "\n")
            continue
        reply.write(json.dumps(run_job(modules, directory, job, plt, rc_defaults)) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
