"""A package's public names imported on first use (PEP 562), so a submodule loads alone.

``from geomotion.planning.result import DEFAULT_KNOTS`` used to run ``planning/__init__``,
which imported every planner and with them SciPy's integrators and sympy. A package built with
:func:`lazy_exports` maps each public name to its module and imports that module only when the
name is first read; ``import geomotion.planning.result`` then loads that module alone.
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable, Mapping
from typing import Any

__all__ = ["lazy_exports"]


def lazy_exports(
    package: str,
    exports: Mapping[str, str],
    fallback: Callable[[str], Any] | None = None,
) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """``__getattr__`` and ``__dir__`` for a package whose names load on first use.

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    exports : mapping of str to str
        Public name → the module (absolute name) that defines it.
    fallback : callable, optional
        ``__getattr__`` for other names (e.g. former names, :func:`geomotion._deprecation.
        renamed`); default an ``AttributeError``.

    Returns
    -------
    (callable, callable)
        The package's ``__getattr__`` and ``__dir__``.
    """

    def __getattr__(name: str) -> Any:
        home = exports.get(name)
        if home is None:
            if fallback is not None:
                return fallback(name)
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(home), name)
        setattr(sys.modules[package], name, value)  # later reads skip this function
        return value

    def __dir__() -> list[str]:
        return sorted(set(vars(sys.modules[package])) | set(exports))

    return __getattr__, __dir__
