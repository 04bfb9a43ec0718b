#!/usr/bin/env python3
"""The notebooks are committed without outputs: no code cell has outputs or an execution count, and no
notebook carries a widget state. Output belongs to whoever runs the notebook (ctest executes each one);
a committed output would show numbers no test checked and bloat every diff.

usage: check_notebooks_clean.py DIR          every DIR/*.ipynb (at least one must exist)
       check_notebooks_clean.py --self-test  the check flags a notebook with an output, one with an
                                             execution count, and passes a clean one
"""
import json
import pathlib
import sys
import tempfile


def problems(path: pathlib.Path) -> list:
    nb = json.loads(path.read_text())
    out = []
    for i, c in enumerate(nb.get("cells", [])):
        if c.get("cell_type") != "code":
            continue
        if c.get("outputs"):
            out.append(f"{path.name}: cell {i} has {len(c['outputs'])} output(s); clear them "
                       "(jupyter nbconvert --clear-output --inplace)")
        if c.get("execution_count") is not None:
            out.append(f"{path.name}: cell {i} has execution_count {c['execution_count']}, expected null")
    if "widgets" in nb.get("metadata", {}):
        out.append(f"{path.name}: metadata holds a widget state")
    return out


def self_test() -> int:
    clean = {"cells": [{"cell_type": "code", "execution_count": None, "metadata": {}, "outputs": [], "source": "1"},
                       {"cell_type": "markdown", "metadata": {}, "source": "text"}],
             "metadata": {}, "nbformat": 4, "nbformat_minor": 5}
    with tempfile.TemporaryDirectory() as tmp:
        d = pathlib.Path(tmp)
        (d / "clean.ipynb").write_text(json.dumps(clean))
        dirty = json.loads(json.dumps(clean))
        dirty["cells"][0]["outputs"] = [{"output_type": "stream", "name": "stdout", "text": "1\n"}]
        (d / "output.ipynb").write_text(json.dumps(dirty))
        counted = json.loads(json.dumps(clean))
        counted["cells"][0]["execution_count"] = 3
        (d / "count.ipynb").write_text(json.dumps(counted))
        ok = (problems(d / "clean.ipynb") == [] and len(problems(d / "output.ipynb")) == 1
              and len(problems(d / "count.ipynb")) == 1)
    print("self-test " + ("passed" if ok else "FAILED"))
    return 0 if ok else 1


def main(argv) -> int:
    if argv == ["--self-test"]:
        return self_test()
    if len(argv) != 1:
        print(__doc__)
        return 2
    books = sorted(pathlib.Path(argv[0]).glob("*.ipynb"))
    if not books:
        print(f"FAIL: no notebook in {argv[0]}")
        return 1
    found = [p for b in books for p in problems(b)]
    for p in found:
        print("FAIL: " + p)
    if not found:
        print(f"{len(books)} notebooks without outputs: " + ", ".join(b.name for b in books))
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
