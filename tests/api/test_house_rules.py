"""House rules that keep the library navigable: numpydoc sections, module and function sizes.

Read from the source with :mod:`ast` (nothing is imported), so a violation names the file and
the function. The limits are the architecture's: no module over 600 lines, no function over 120.
"""

import ast
from pathlib import Path

import pytest

import geomotion

SOURCE = Path(geomotion.__file__).parent
MODULE_LINES = 600
FUNCTION_LINES = 120
FILES = sorted(SOURCE.rglob("*.py"))


def _is_public(path: Path) -> bool:
    parts = path.relative_to(SOURCE).with_suffix("").parts
    private = any(part.startswith("_") and part != "__init__" for part in parts)
    return not private and parts[0] != "cli"  # commands document themselves through click


def _is_property(fn: ast.FunctionDef) -> bool:
    return any(
        isinstance(d, ast.Name) and d.id in ("property", "cached_property")
        for d in fn.decorator_list
    )


def _docstring_problems(fn: ast.FunctionDef, where: str, method: bool) -> list[str]:
    doc = ast.get_docstring(fn)
    if not doc:
        return [f"{where}.{fn.name}: no docstring"]
    if _is_property(fn):
        return []
    args = fn.args.posonlyargs + fn.args.args + fn.args.kwonlyargs
    names = [a.arg for a in args]
    if method and names and names[0] in ("self", "cls"):
        names = names[1:]
    names += [a.arg for a in (fn.args.vararg, fn.args.kwarg) if a is not None]
    problems = []
    if names and "Parameters" not in doc:
        problems.append(f"{where}.{fn.name}: no Parameters section")
    returns = fn.returns
    returns_none = returns is None or (isinstance(returns, ast.Constant) and returns.value is None)
    if not returns_none and fn.name != "__init__" and "Returns" not in doc and "Yields" not in doc:
        problems.append(f"{where}.{fn.name}: no Returns section")
    return problems


def _public_functions(tree: ast.Module):
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and not node.name.startswith("_"):
            yield node, "", False
        elif isinstance(node, ast.ClassDef) and not node.name.startswith("_"):
            yield node, "", False
            for member in node.body:
                if isinstance(member, ast.FunctionDef) and not member.name.startswith("_"):
                    yield member, f".{node.name}", True


@pytest.mark.parametrize("path", [f for f in FILES if _is_public(f)], ids=str)
def test_public_functions_have_numpydoc_parameters_and_returns(path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    where = str(path.relative_to(SOURCE))
    assert ast.get_docstring(tree), f"{where}: no module docstring"
    problems = []
    for node, owner, method in _public_functions(tree):
        if isinstance(node, ast.ClassDef):
            if not ast.get_docstring(node):
                problems.append(f"{where}.{node.name}: no docstring")
            continue
        problems += _docstring_problems(node, where + owner, method)
    assert not problems, "\n".join(problems)


def test_no_module_is_over_600_lines():
    big = {
        str(f.relative_to(SOURCE)): n
        for f in FILES
        if (n := f.read_text(encoding="utf-8").count("\n")) > MODULE_LINES
    }
    assert not big, big


def test_no_function_is_over_120_lines():
    long = {}
    for f in FILES:
        for node in ast.walk(ast.parse(f.read_text(encoding="utf-8"))):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                length = node.end_lineno - node.lineno + 1
                if length > FUNCTION_LINES:
                    long[f"{f.relative_to(SOURCE)}:{node.name}"] = length
    assert not long, long


def test_the_checks_can_fail():
    bad = ast.parse("def f(x) -> int:\n    'One line.'\n    return x\n").body[0]
    assert len(_docstring_problems(bad, "m", method=False)) == 2
    good = ast.parse(
        "def f(x) -> int:\n    '''Doc.\n\n    Parameters\n    ----------\n    x : int\n\n"
        "    Returns\n    -------\n    int\n    '''\n    return x\n"
    ).body[0]
    assert _docstring_problems(good, "m", method=False) == []
