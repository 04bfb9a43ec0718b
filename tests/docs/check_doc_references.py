#!/usr/bin/env python3
"""Checks that the documentation's references to code and tests name things that exist.

Usage: check_doc_references.py SOURCE_DIR. Reads README.md, CONTRIBUTING.md and docs/*.md and fails
(exit 1, one line per problem) when
- a backticked source path (`servo/solver.h`, `src/vsing/core/pose.h`, `apps/vsing/cmd_run.cpp`,
  `tests/servo/test_solver.cpp`, `analysis/servo_figures.py`, ...) names no file of the repository;
- a backticked test file (`test_solver.cpp`) names no file under tests/;
- a test named right after a test file (`test_solver.cpp`: ServoSolvers.ClosedFormEqualsTheQpWithoutConstraints,
  ...) is not a TEST/TEST_F/TEST_P of that file;
- the first backticked symbol after a source header (`servo/solver.h`: `WeightedLeastSquares`, or
  `Controller::step`) is not declared in that header (a type, alias, function or member of that name).
So a renamed test, a moved class or a file split cannot leave the docs pointing at nothing.
"""
import pathlib
import re
import sys

PATH = re.compile(r"`((?:src/vsing/|apps/|tests/|analysis/|python/|examples/|data/)?"
                  r"(?:[\w.-]+/)*[\w.-]+\.(?:h|cpp|py|yaml|csv|cmake))`")
TEST_FILE_WITH_NAMES = re.compile(r"`(test_\w+\.cpp)`:?((?:\s*,?\s*(?:and\s+)?[A-Z]\w*\.[A-Z]\w*(?:\s*\([^)]*\))?)+)")
TEST_NAME = re.compile(r"\b([A-Z]\w*)\.([A-Z]\w*)\b")
HEADER_SYMBOL = re.compile(r"`((?:[\w-]+/)+[\w-]+\.h)`:\s*`([A-Za-z_][\w:]*)")
ROOTS = ("src", "apps", "tests", "analysis", "python", "examples", "data", "docs", "cmake", ".ci")
AREAS = ("core", "runtime", "io", "config", "export", "map", "reconstruct", "servo", "temporal", "validate")


def resolve(root, rel):
    """The repository file a doc's path means: as written, or under src/vsing/ for area paths."""
    candidates = [root / rel]
    if rel.split("/")[0] in AREAS:
        candidates.append(root / "src" / "vsing" / rel)
    if "/" not in rel:
        candidates += [p for p in root.glob("*/**/" + rel) if "build" not in p.parts]
    return [c for c in candidates if c.is_file()]


def declares(header, symbol):
    """Whether a header declares symbol: a type, an alias, a function or a member/constant of that name."""
    s = re.escape(symbol)
    return bool(re.search(r"\b(?:struct|class|enum(?:\s+class)?|using|namespace)\s+" + s + r"\b", header)
                or re.search(r"\b" + s + r"\s*(?:\(|=|;|\{|\[|,)", header))


def tests_in(path):
    text = path.read_text(encoding="utf-8", errors="replace")
    return {(m.group(1), m.group(2)) for m in re.finditer(r"\bTEST(?:_F|_P)?\(\s*(\w+)\s*,\s*(\w+)\s*\)", text)}


def main(argv):
    root = pathlib.Path(argv[0]).resolve()
    docs = [root / "README.md", root / "CONTRIBUTING.md"] + sorted((root / "docs").glob("*.md"))
    test_files = {}
    for p in (root / "tests").rglob("test_*.cpp"):
        test_files.setdefault(p.name, []).append(p)
    problems = []
    for doc in docs:
        text = doc.read_text(encoding="utf-8")
        name = doc.relative_to(root)
        for m in PATH.finditer(text):
            rel = m.group(1)
            first = rel.split("/")[0]
            if "/" in rel and first not in ROOTS + AREAS:
                continue  # an output path (OUT/steps.csv, study/frontier.md), not the repository's
            if "/" not in rel and not rel.endswith((".h", ".cpp", ".py")):
                continue  # a bare output file name (steps.csv, scenario.resolved.yaml)
            if not resolve(root, rel):
                problems.append(f"{name}: `{rel}` names no file of the repository")
        for m in TEST_FILE_WITH_NAMES.finditer(text):
            files = test_files.get(m.group(1), [])
            if not files:
                problems.append(f"{name}: `{m.group(1)}` names no test file under tests/")
                continue
            defined = set().union(*(tests_in(f) for f in files))
            for t in TEST_NAME.finditer(m.group(2)):
                if (t.group(1), t.group(2)) not in defined:
                    problems.append(f"{name}: {t.group(1)}.{t.group(2)} is not a test of {m.group(1)}")
        for m in HEADER_SYMBOL.finditer(text):
            found = resolve(root, m.group(1))
            if not found:
                continue  # reported above
            header = found[0].read_text(encoding="utf-8", errors="replace")
            for part in m.group(2).split("::"):
                if not declares(header, part):
                    problems.append(f"{name}: `{m.group(2)}` is not declared in `{m.group(1)}`")
                    break
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
