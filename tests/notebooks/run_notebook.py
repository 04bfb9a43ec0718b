#!/usr/bin/env python3
"""Executes one notebook of examples/notebooks/ with nbclient, as a reader who opens it would, and fails on
the first failing cell (nbclient's CellExecutionError names the cell and prints its traceback).

usage: run_notebook.py NOTEBOOK.ipynb MIN_FIGURES [--save EXECUTED.ipynb]

The kernel is the interpreter running this script (CMake's VSING_PYTHON, /usr/bin/python3), through a
kernel spec written into a temporary JUPYTER_PATH, so a user's own kernels cannot stand in for it; it
inherits this process's environment, so the PYTHONPATH that ctest sets (the build tree's python/) is the
vsing it imports. The notebook runs in a temporary directory (its working directory), with its own
IPYTHONDIR and Jupyter runtime directory. MIN_FIGURES: the executed notebook must hold at least this many
inline PNG figures (a notebook whose plotting silently drew nothing fails). Prints the wall time.
"""
import json
import os
import sys
import tempfile
import time


def main(argv):
    if len(argv) not in (2, 4) or (len(argv) == 4 and argv[2] != "--save"):
        print(__doc__)
        return 2
    path, min_figures = argv[0], int(argv[1])
    save = argv[3] if len(argv) == 4 else None
    import nbformat
    from nbclient import NotebookClient

    nb = nbformat.read(path, as_version=4)
    with tempfile.TemporaryDirectory(prefix="vsing-nb-") as tmp:
        spec = os.path.join(tmp, "jupyter", "kernels", "vsing-test")
        os.makedirs(spec)
        with open(os.path.join(spec, "kernel.json"), "w") as f:
            json.dump({"argv": [sys.executable, "-Xfrozen_modules=off", "-m", "ipykernel_launcher", "-f", "{connection_file}"],
                       "display_name": "vsing test kernel", "language": "python"}, f)
        os.environ["JUPYTER_PATH"] = os.path.join(tmp, "jupyter")
        os.environ["JUPYTER_RUNTIME_DIR"] = os.path.join(tmp, "runtime")
        os.environ["IPYTHONDIR"] = os.path.join(tmp, "ipython")
        os.environ.setdefault("MPLBACKEND", "module://matplotlib_inline.backend_inline")
        work = os.path.join(tmp, "work")
        os.makedirs(work)
        client = NotebookClient(nb, timeout=120, kernel_name="vsing-test", resources={"metadata": {"path": work}})
        t0 = time.perf_counter()
        client.execute()
        seconds = time.perf_counter() - t0
    figures = sum(1 for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
                  if "image/png" in o.get("data", {}))
    if save:
        nbformat.write(nb, save)
    name = os.path.basename(path)
    print(f"{name}: {len(nb.cells)} cells executed in {seconds:.1f} s, {figures} inline figures")
    if figures < min_figures:
        print(f"FAIL: {name}: {figures} inline PNG figures, expected at least {min_figures}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
