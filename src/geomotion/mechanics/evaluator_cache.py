"""Generated NumPy evaluators kept on disk, so a second process does not generate them again.

Turning a model's sympy expressions into NumPy functions (``lambdify`` with common
subexpressions, and the symbolic derivatives before it) takes most of a command's start: about
0.7 s for the Minitaur and 1 s for a three-link swimmer's Jacobians. The generated *source* of
each function is stored under a key: the SHA-256 of the expressions (``srepr``), the symbols,
the ``shared`` flag and the versions of sympy and of this generator; a derivative's key is its
parent's with ``.d`` appended, so its entries need not even be derived to look it up. A later
process executes the stored source in the namespace ``lambdify`` itself uses.

The files are geomotion's own output in the user's cache folder (``$GEOMOTION_CACHE/
evaluators``, else ``$XDG_CACHE_HOME/geomotion/evaluators``, default ``~/.cache/...``), written
atomically (a second process writing the same key is harmless); an unreadable or stale file is
ignored and written again. ``GEOMOTION_EVALUATOR_CACHE=0`` turns the cache off.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

__all__ = [
    "EVALUATOR_CACHE_VARIABLE",
    "evaluator_cache_folder",
    "expression_key",
    "load_functions",
    "store_functions",
]

#: set to 0 to generate every evaluator afresh (and store none)
EVALUATOR_CACHE_VARIABLE = "GEOMOTION_EVALUATOR_CACHE"
#: bump when the way evaluators are generated changes
_GENERATOR_VERSION = 1


def evaluator_cache_folder() -> Path:
    """Where generated evaluators are kept.

    Returns
    -------
    Path
        ``$GEOMOTION_CACHE/evaluators``, else ``$XDG_CACHE_HOME/geomotion/evaluators`` (default
        ``~/.cache/geomotion/evaluators``).
    """
    base = os.environ.get("GEOMOTION_CACHE")
    if base:
        return Path(base) / "evaluators"
    home = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(home) / "geomotion" / "evaluators"


def _enabled() -> bool:
    return os.environ.get(EVALUATOR_CACHE_VARIABLE, "1") != "0"


def expression_key(symbols: Sequence[Any], entries: Sequence[Any], shared: bool) -> str:
    """The cache key of a compiled array.

    Parameters
    ----------
    symbols : sequence of sympy.Symbol
        The coordinates.
    entries : sequence of sympy.Expr
        The flattened entries.
    shared : bool
        Whether the entries are compiled into one function.

    Returns
    -------
    str
        Hex digest.
    """
    import sympy as sp

    text = "|".join(
        [
            f"v{_GENERATOR_VERSION}",
            sp.__version__,
            sp.srepr(tuple(symbols)),
            sp.srepr(tuple(entries)),
            str(bool(shared)),
        ]
    )
    return hashlib.sha256(text.encode()).hexdigest()[:32]


def _namespace() -> dict[str, Any]:
    """The globals ``lambdify(..., modules="numpy")`` gives the functions it generates."""
    import sympy as sp

    global _NAMESPACE
    if _NAMESPACE is None:
        _NAMESPACE = dict(sp.lambdify((), 0, modules="numpy").__globals__)
    return _NAMESPACE


_NAMESPACE: dict[str, Any] | None = None


def _file(key: str) -> Path:
    # a derivative's key ends in ".d" (or ".d.d"): the same folder, one file per key
    return evaluator_cache_folder() / f"{key}.json"


def load_functions(key: str) -> list[Callable[..., Any]] | None:
    """The cached evaluators of ``key``, or ``None`` (not cached, unreadable, or cache off).

    Parameters
    ----------
    key : str
        From :func:`expression_key` (``.d`` appended for derivatives).

    Returns
    -------
    list of callable or None
    """
    if not _enabled():
        return None
    try:
        stored = json.loads(_file(key).read_text(encoding="utf-8"))
        if stored.get("key") != key:
            return None
        functions = []
        for source in stored["sources"]:
            scope = dict(_namespace())
            exec(compile(source, f"<geomotion evaluator {key}>", "exec"), scope)  # noqa: S102
            functions.append(scope["_lambdifygenerated"])
        return functions
    except (OSError, ValueError, KeyError, TypeError, SyntaxError):
        return None


def store_functions(key: str, functions: Sequence[Callable[..., Any]]) -> None:
    """Keep the source of generated evaluators under ``key`` (best effort, atomic).

    Parameters
    ----------
    key : str
        From :func:`expression_key`.
    functions : sequence of callable
        Functions made by ``sympy.lambdify``.
    """
    if not _enabled():
        return
    import builtins
    import inspect

    known = set(_namespace()) | set(dir(builtins))
    if any(set(fn.__code__.co_names) - known for fn in functions):
        return  # a name lambdify imported for this expression alone: not reproducible here
    try:
        sources = [inspect.getsource(fn) for fn in functions]
        folder = evaluator_cache_folder()
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(
            "w", dir=folder, suffix=".tmp", delete=False, encoding="utf-8"
        ) as handle:
            json.dump({"key": key, "sources": sources}, handle)
            temporary = handle.name
        os.replace(temporary, _file(key))
    except (OSError, TypeError):
        return  # a read-only or full cache folder costs only the time to generate again
