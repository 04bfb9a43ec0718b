#!/usr/bin/env python3
"""The golden policy of data/golden/README.md, enforced.

Every file in data/golden/ (but README.md and the scripts) starts with a provenance line
    # produced by <script.py> [arguments]; reference implementation, imports nothing of vsing...
(for a .gz file: the first line of its decompressed text). The named script must exist in the repository,
and it and the local modules it imports may import only the standard library, numpy, scipy and yaml: not
vsing, and nothing that could run vsing (subprocess, ctypes, importlib, os.system / os.popen / os.exec*).
Then every script is re-run with its arguments and `--out TMP`, and each golden it names must come out equal:
same lines and cells, text cells exactly, numbers within |a - b| <= 1e-11 + 1e-7 |b| or one unit of their
last printed digit (the cross-platform tolerance: another LAPACK or libm changes the last digits, not the
1e-9 m of the servo's centres).

Usage: check_goldens.py REPO_ROOT       check the repository's goldens (exit 1 listing every problem)
       check_goldens.py --self-test     check that the check refuses a golden without provenance, a script
                                        that imports vsing, and a golden that differs from its script's output
"""
import ast
import gzip
import os
import pathlib
import re
import shlex
import subprocess
import sys
import tempfile

PROVENANCE = re.compile(r"^# produced by (\S+\.py)((?: [^;]*)?); reference implementation, imports nothing of vsing")
ALLOWED_THIRD_PARTY = {"numpy", "scipy", "yaml"}
FORBIDDEN = {"subprocess", "ctypes", "importlib", "vsing", "_vsing"}
FORBIDDEN_CALLS = re.compile(r"\bos\.(system|popen|exec\w*|spawn\w*)\b")
SKIP = {"README.md"}
# REL: the most sensitive run, the classical law started inside the cylinder (campaign_outcomes.csv, 7 crossings
# at sigma_min ~ 2e-4), moved its min |d| by 2.4e-8 relative under a rounding-level change of the reference.
ABS, REL = 1e-11, 1e-7


def read_text(path: pathlib.Path) -> str:
    data = path.read_bytes()
    if path.suffix == ".gz":
        data = gzip.decompress(data)
    return data.decode()


def golden_files(golden_dir: pathlib.Path):
    return sorted(p for p in golden_dir.iterdir() if p.is_file() and p.name not in SKIP and p.suffix != ".py")


def import_problems(script: pathlib.Path, seen=None) -> list:
    """Imports of a script and of its sibling modules, recursively: only stdlib, numpy, scipy, yaml."""
    seen = set() if seen is None else seen
    if script in seen:
        return []
    seen.add(script)
    out = []
    src = script.read_text()
    if FORBIDDEN_CALLS.search(src):
        out.append(f"{script}: calls {FORBIDDEN_CALLS.search(src).group(0)} (a reference script runs no program)")
    for node in ast.walk(ast.parse(src, str(script))):
        names = []
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                out.append(f"{script}: relative import, expected plain imports")
                continue
            names = [node.module or ""]
        for name in names:
            top = name.split(".")[0]
            local = script.parent / f"{top}.py"
            if name in FORBIDDEN or top in FORBIDDEN:
                out.append(f"{script}: imports {name}, expected only the standard library, numpy, scipy, yaml")
            elif local.is_file():
                out += import_problems(local, seen)
            elif top not in sys.stdlib_module_names and top not in ALLOWED_THIRD_PARTY:
                out.append(f"{script}: imports {name}, expected only the standard library, numpy, scipy, yaml")
    return out


def last_digit(text: str) -> float:
    """The value of one unit in the last printed digit of a number ("0.88991884" -> 1e-8, "1.5e-05" -> 1e-06)."""
    mant, _, exp = text.lower().partition("e")
    decimals = len(mant.partition(".")[2])
    return 10.0 ** ((int(exp) if exp else 0) - decimals)


def same_table(want: str, got: str, name: str) -> list:
    wl, gl = want.splitlines(), got.splitlines()
    if len(wl) != len(gl):
        return [f"{name}: {len(gl)} lines from the script, {len(wl)} committed"]
    worst = None
    for i, (a, b) in enumerate(zip(wl, gl)):
        if a == b:
            continue
        ca, cb = a.split(","), b.split(",")
        if len(ca) != len(cb) or a.startswith("#") or b.startswith("#"):
            return [f"{name}: line {i + 1} differs: committed '{a[:80]}', script '{b[:80]}'"]
        for j, (x, y) in enumerate(zip(ca, cb)):
            if x == y:
                continue
            try:
                fx, fy = float(x), float(y)
            except ValueError:
                return [f"{name}: line {i + 1} cell {j + 1}: committed '{x}', script '{y}'"]
            # Integers (steps, crossings, flags) exactly; other numbers within the tolerance, or one unit of the
            # last printed digit apart (a value on a rounding boundary).
            integers = not any(ch in x + y for ch in ".eEn")
            slack = 0.0 if integers else 1.01 * min(last_digit(x), last_digit(y))
            if not abs(fx - fy) <= max(0.0 if integers else ABS + REL * abs(fx), slack):
                return [f"{name}: line {i + 1} cell {j + 1}: committed {x}, script {y} (beyond {ABS:g} + {REL:g}|x|)"]
            worst = max(worst or 0.0, abs(fx - fy))
    return []


def problems(root: pathlib.Path, golden_dir: pathlib.Path = None, rerun=True) -> list:
    golden_dir = golden_dir or root / "data" / "golden"
    out = []
    commands = {}  # (script, args) -> goldens
    for g in golden_files(golden_dir):
        try:
            first = read_text(g).split("\n", 1)[0]
        except (OSError, UnicodeDecodeError, gzip.BadGzipFile) as e:
            out.append(f"{g.relative_to(root)}: unreadable ({e})")
            continue
        m = PROVENANCE.match(first)
        if not m:
            out.append(f"{g.relative_to(root)}: no provenance line, expected a first line '# produced by <script.py> "
                       "[args]; reference implementation, imports nothing of vsing'")
            continue
        script = root / m.group(1)
        if not script.is_file():
            out.append(f"{g.relative_to(root)}: names {m.group(1)}, which is not in the repository")
            continue
        out += import_problems(script)
        commands.setdefault((m.group(1), m.group(2).strip()), []).append(g)
    if out or not rerun:
        return sorted(set(out))
    for (script, args), goldens in sorted(commands.items()):
        with tempfile.TemporaryDirectory() as tmp:
            cmd = [sys.executable, str(root / script)] + shlex.split(args) + ["--out", tmp]
            r = subprocess.run(cmd, cwd=root, capture_output=True, text=True)
            if r.returncode != 0:
                out.append(f"{script} {args}: exit {r.returncode}: {r.stderr.strip()[-400:]}")
                continue
            for g in goldens:
                made = pathlib.Path(tmp) / g.name
                if not made.is_file():
                    out.append(f"{g.relative_to(root)}: {script} {args} does not write {g.name}")
                    continue
                out += same_table(read_text(g), read_text(made), str(g.relative_to(root)))
    return out


def check(root: pathlib.Path) -> int:
    found = problems(root)
    for p in found:
        print(f"check_goldens: {p}", file=sys.stderr)
    if not found:
        print(f"check_goldens: {len(golden_files(root / 'data' / 'golden'))} goldens, each reproduced by its script")
    return 1 if found else 0


def self_test() -> int:
    failures = []
    with tempfile.TemporaryDirectory() as d:
        root = pathlib.Path(d)
        (root / "data" / "golden").mkdir(parents=True)
        (root / "ref").mkdir()
        (root / "ref" / "helper.py").write_text("import math\nimport numpy as np\n")
        (root / "ref" / "make.py").write_text(
            "import argparse, gzip, os\nimport helper\n"
            "ap = argparse.ArgumentParser(); ap.add_argument('--scale', type=float, default=1.0)\n"
            "ap.add_argument('--out', default='data/golden'); a = ap.parse_args()\n"
            "line = '# produced by ref/make.py --scale %g; reference implementation, imports nothing of vsing\\n' % a.scale\n"
            "open(os.path.join(a.out, 'g.csv'), 'w').write(line + 'x,y\\n1,%.17g\\n' % (0.1 * a.scale))\n"
            "open(os.path.join(a.out, 'g.csv.gz'), 'wb').write(gzip.compress((line + 'x\\n2\\n').encode(), mtime=0))\n")
        subprocess.run([sys.executable, "ref/make.py", "--scale", "3"], cwd=root, check=True)
        if problems(root):
            failures.append(f"a conforming tree was refused: {problems(root)}")
        g = root / "data" / "golden" / "g.csv"
        text = g.read_text()
        g.write_text(text.replace("0.30000000000000004", "0.30001"))  # a hand-edited number
        got = problems(root)
        if len(got) != 1 or "cell 2" not in got[0]:
            failures.append(f"an edited golden was not caught: {got}")
        g.write_text(text.replace("1,0.3", "2,0.3"))  # an integer (a count) off by one
        got = problems(root)
        if len(got) != 1 or "cell 1" not in got[0]:
            failures.append(f"an edited count was not caught: {got}")
        g.write_text(text.replace("0.30000000000000004", "0.30000000000000010"))  # within the tolerance
        if problems(root):
            failures.append(f"a last-digit difference was refused: {problems(root)}")
        g.write_text(text)
        (root / "data" / "golden" / "h.csv").write_text("x\n1\n")  # no provenance
        got = problems(root)
        if len(got) != 1 or "h.csv: no provenance line" not in got[0]:
            failures.append(f"a golden without provenance was not caught: {got}")
        (root / "data" / "golden" / "h.csv").unlink()
        (root / "ref" / "helper.py").write_text("import vsing\n")  # the script's module imports vsing
        got = problems(root)
        if not got or "imports vsing" not in got[0]:
            failures.append(f"an import of vsing was not caught: {got}")
        (root / "ref" / "helper.py").write_text("import subprocess\n")
        got = problems(root)
        if not got or "imports subprocess" not in got[0]:
            failures.append(f"a script that may run vsing was not caught: {got}")
        (root / "ref" / "helper.py").write_text("import os\nos.system('vsing servo')\n")
        got = problems(root)
        if not got or "os.system" not in got[0]:
            failures.append(f"os.system was not caught: {got}")
        (root / "ref" / "helper.py").unlink()
        (root / "ref" / "make.py").unlink()
        got = problems(root)
        if not got or "not in the repository" not in got[0]:
            failures.append(f"a missing script was not caught: {got}")
    for f in failures:
        print(f"check_goldens --self-test: {f}", file=sys.stderr)
    if not failures:
        print("check_goldens --self-test: ok")
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) == 2 and sys.argv[1] == "--self-test":
        sys.exit(self_test())
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(check(pathlib.Path(sys.argv[1]).resolve()))
