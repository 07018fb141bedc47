"""Generated NumPy evaluators kept on disk, so a second process does not generate them again.

Turning a model's sympy expressions into NumPy functions (``lambdify`` with common
subexpressions, and the symbolic derivatives before it) takes most of a command's start: about
0.7 s for the Minitaur and 1 s for a three-link swimmer's Jacobians. The generated *source* of
each function is stored under a key: the SHA-256 of the expressions (``srepr``), the symbols,
the ``shared`` flag and the versions of sympy and of this generator; a derivative's key is its
parent's with ``.d`` appended, so its entries need not even be derived to look it up. With the
source go the globals it uses, each as where it comes from (``numpy.sin``, ``builtins.abs``, the
constant ``1j``), checked at store time to be the very objects ``lambdify``'s namespace gives;
a later process executes the source with those globals alone, without building sympy's
namespace (which imports NumPy's lazily loaded submodules: 0.17 s).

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
    "enabled",
    "evaluator_cache_folder",
    "expression_key",
    "load_functions",
    "store_functions",
]

#: set to 0 to generate every evaluator afresh (and store none)
EVALUATOR_CACHE_VARIABLE = "GEOMOTION_EVALUATOR_CACHE"
#: bump when the way evaluators are generated changes
_GENERATOR_VERSION = 2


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


def enabled() -> bool:
    """Whether the cache is on (``GEOMOTION_EVALUATOR_CACHE`` is not ``0``).

    Returns
    -------
    bool
    """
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


def _origins(names: set[str]) -> dict[str, list[str]] | None:
    """Where each global of generated code comes from, or None if one is not reproducible.

    ``[module, attribute]`` for ``numpy``, ``numpy.linalg`` and ``builtins`` attributes (the
    very object ``lambdify``'s namespace holds), ``["module", name]`` for a module itself and
    ``["complex", repr]`` for a constant such as ``I``.
    """
    import builtins

    import numpy

    namespace = _namespace()
    out: dict[str, list[str]] = {}
    for name in sorted(names):
        value = namespace.get(name, getattr(builtins, name, None))
        if value is numpy or value is builtins:
            out[name] = ["module", value.__name__]
        elif isinstance(value, complex):
            out[name] = ["complex", repr(value)]
        else:
            home = next(
                (
                    module.__name__
                    for module in (numpy, numpy.linalg, builtins)
                    if any(getattr(module, attr, None) is value for attr in (name, name.lower()))
                ),
                None,
            )
            if home is None:
                return None
            module = {"numpy": numpy, "numpy.linalg": numpy.linalg, "builtins": builtins}[home]
            attr = name if getattr(module, name, None) is value else name.lower()
            out[name] = [home, attr]
    return out


def _globals(origins: dict[str, list[str]]) -> dict[str, Any]:
    """The globals recorded by :func:`_origins`, rebuilt without sympy."""
    import importlib

    scope: dict[str, Any] = {}
    for name, (home, what) in origins.items():
        if home == "module":
            scope[name] = importlib.import_module(what)
        elif home == "complex":
            scope[name] = complex(what)
        elif home in ("numpy", "numpy.linalg", "builtins"):
            scope[name] = getattr(importlib.import_module(home), what)
        else:
            raise ValueError(f"unknown origin {home!r}")
    return scope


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
    if not enabled():
        return None
    try:
        stored = json.loads(_file(key).read_text(encoding="utf-8"))
        if stored.get("key") != key:
            return None
        scope = _globals(stored["globals"])
        functions = []
        for source in stored["sources"]:
            local = dict(scope)
            exec(compile(source, f"<geomotion evaluator {key}>", "exec"), local)  # noqa: S102
            functions.append(local["_lambdifygenerated"])
        return functions
    except (OSError, ValueError, KeyError, TypeError, SyntaxError, AttributeError):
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
    if not enabled():
        return
    import inspect

    origins = _origins({name for fn in functions for name in fn.__code__.co_names})
    if origins is None:
        return  # a name lambdify imported for this expression alone: not reproducible here
    try:
        sources = [inspect.getsource(fn) for fn in functions]
        folder = evaluator_cache_folder()
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(
            "w", dir=folder, suffix=".tmp", delete=False, encoding="utf-8"
        ) as handle:
            json.dump({"key": key, "sources": sources, "globals": origins}, handle)
            temporary = handle.name
        os.replace(temporary, _file(key))
    except (OSError, TypeError):
        return  # a read-only or full cache folder costs only the time to generate again
