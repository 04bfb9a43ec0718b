#!/usr/bin/env python3
"""Checks the documentation's promises that can rot unnoticed.

Usage: check_readme.py SOURCE_DIR [PENDING ...]. Fails (exit 1, one line per problem) when
- README.md has more than 200 lines;
- a relative link of README.md, CONTRIBUTING.md or docs/*.md points to a file that does not exist
  (PENDING lists files written on other branches, tolerated while absent, checked once present);
- README.md lacks one of the two quick-start command lines, character for character;
- README.md's C++ example differs from examples/cpp/minimal.cpp (from its first #include on), which the
  tests build and run;
- a documentation file uses a project-history phrase ("this session", "issue 12", ...).
"""
import pathlib
import re
import sys

QUICK_START = [
    "bash .ci/install-deps && cmake --preset release && cmake --build --preset release && "
    "build/release/apps/vsing/vsing run",
    "cmake --build --preset all && ctest --preset release",
]
HISTORY = re.compile(r"this session|\bissue #?\d+|\bsee the note\b", re.IGNORECASE)
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")


def main(argv):
    root = pathlib.Path(argv[0])
    pending = set(argv[1:])
    problems = []
    readme = (root / "README.md").read_text(encoding="utf-8")
    lines = readme.splitlines()
    if len(lines) > 200:
        problems.append(f"README.md: {len(lines)} lines, expected at most 200")
    for cmd in QUICK_START:
        if cmd not in lines:
            problems.append(f"README.md: the quick-start line '{cmd}' is missing or changed")
    docs = [root / "README.md", root / "CONTRIBUTING.md"] + sorted((root / "docs").glob("*.md"))
    for doc in docs:
        if not doc.exists():
            problems.append(f"{doc.relative_to(root)}: missing")
            continue
        text = doc.read_text(encoding="utf-8")
        in_code = False
        for n, line in enumerate(text.splitlines(), 1):
            if line.startswith("```"):
                in_code = not in_code
            if in_code:
                continue
            for target in LINK.findall(line):
                if re.match(r"[a-z]+:", target) or target.startswith("#"):
                    continue  # a URL or an anchor in the same file
                path = (doc.parent / target.split("#")[0]).resolve()
                rel = path.relative_to(root.resolve()).as_posix() if path.is_relative_to(root.resolve()) else str(path)
                if not path.exists() and rel not in pending:
                    problems.append(f"{doc.relative_to(root)}:{n}: link '{target}' points to nothing")
            m = HISTORY.search(line)
            if m:
                problems.append(f"{doc.relative_to(root)}:{n}: project-history phrase '{m.group(0)}'")
    example = (root / "examples/cpp/minimal.cpp").read_text(encoding="utf-8").splitlines()
    first = next(i for i, l in enumerate(example) if l.startswith("#include"))
    blocks = re.findall(r"```cpp\n(.*?)```", readme, re.DOTALL)
    if len(blocks) != 1:
        problems.append(f"README.md: {len(blocks)} C++ blocks, expected the one example")
    elif blocks[0].splitlines() != example[first:]:
        problems.append("README.md: the C++ example differs from examples/cpp/minimal.cpp")
    for p in problems:
        print(p)
    missing = sorted(p for p in pending if not (root / p).exists())
    if missing:
        print("written on other branches, not checked yet:", ", ".join(missing))
    print(f"{len(docs)} documentation files checked, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
