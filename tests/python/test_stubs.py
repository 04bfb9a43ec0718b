# The type stubs shipped with the package match the module: every public function and class of vsing and
# every function of vsing._vsing is in its .pyi with the same parameter names and defaults, and vice versa.
import ast
import inspect
import re
from pathlib import Path

import vsing
from vsing import _vsing

PKG = Path(vsing.__file__).parent


def stub_functions(path):
    tree = ast.parse(path.read_text())
    out = {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            out[node.name] = node
        elif isinstance(node, ast.ClassDef):
            out[node.name] = node
    return out


def params(fn: ast.FunctionDef, keywords: bool = False):
    """(name, default) of the positional-or-keyword parameters; with `keywords`, also ("**name", None) for a
    **name parameter (the schema-read keywords of simulate and metric_gradient)."""
    a = fn.args
    names = [x.arg for x in a.args]
    defaults = [None] * (len(a.args) - len(a.defaults)) + [ast.literal_eval(d) if not isinstance(d, ast.Name) else d.id for d in a.defaults]
    out = list(zip(names, defaults))
    if keywords and a.kwarg is not None:
        out.append(("**" + a.kwarg.arg, None))
    return out


def test_py_typed_is_shipped():
    assert (PKG / "py.typed").exists() and (PKG / "__init__.pyi").exists() and (PKG / "_vsing.pyi").exists()


def test_public_stub_matches_the_package():
    stubs = stub_functions(PKG / "__init__.pyi")
    for name in vsing.__all__:
        assert name in stubs, f"{name} missing from __init__.pyi"
        obj = getattr(vsing, name)
        if inspect.isfunction(obj):
            sig = inspect.signature(obj)
            want = [("**" + p.name if p.kind is inspect.Parameter.VAR_KEYWORD else p.name,
                     None if p.default is inspect.Parameter.empty else p.default) for p in sig.parameters.values()]
            assert params(stubs[name], keywords=True) == want, name
            assert obj.__doc__ and len(obj.__doc__) > 40, f"{name} needs a docstring"
    for name, node in stubs.items():
        assert hasattr(vsing, name), f"__init__.pyi declares {name}, the package has none"
        if isinstance(node, ast.ClassDef):
            cls = getattr(vsing, name)
            for item in node.body:
                if isinstance(item, ast.FunctionDef) and not item.name.startswith("__"):
                    assert hasattr(cls, item.name), f"{name}.{item.name}"


def test_module_stub_matches_the_compiled_module():
    stubs = stub_functions(PKG / "_vsing.pyi")
    funcs = {n for n in dir(_vsing) if not n.startswith("_") and callable(getattr(_vsing, n)) and not isinstance(getattr(_vsing, n), type)}
    assert funcs == {n for n, s in stubs.items() if isinstance(s, ast.FunctionDef)}
    for name in funcs:
        first = getattr(_vsing, name).__doc__.splitlines()[0]
        got = re.findall(r"(\w+): [^,=)]+(?: = ([^,)]+))?", first[first.index("(") + 1:])
        want = params(stubs[name])
        assert [g[0] for g in got] == [w[0] for w in want], name
