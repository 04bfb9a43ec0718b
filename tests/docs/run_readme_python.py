#!/usr/bin/env python3
"""Runs README's Python example as written (the first ```python block) against the built package: a
README example that no longer runs fails the suite. Usage: run_readme_python.py README.md"""
import pathlib
import re
import sys

text = pathlib.Path(sys.argv[1]).read_text(encoding="utf-8")
m = re.search(r"```python\n(.*?)```", text, re.S)
if not m:
    sys.exit("README.md has no ```python block")
exec(compile(m.group(1), "README.md (python example)", "exec"), {"__name__": "__main__"})
print("README python example ran")
