"""Former public names kept working, with a warning, after a rename (PEP 562 ``__getattr__``)."""

from __future__ import annotations

import importlib
import warnings
from collections.abc import Callable
from typing import Any

__all__ = ["renamed"]


def renamed(module: str, aliases: dict[str, tuple[str, str]]) -> Callable[[str], Any]:
    """A module ``__getattr__`` that resolves former names with a ``DeprecationWarning``.

    Parameters
    ----------
    module : str
        Name of the module that installs it (for the error message).
    aliases : dict of str to (str, str)
        Former name → (module that now defines it, its new name).

    Returns
    -------
    callable
        ``__getattr__(name)`` for the module.
    """

    def __getattr__(name: str) -> Any:
        if name not in aliases:
            raise AttributeError(f"module {module!r} has no attribute {name!r}")
        home, new = aliases[name]
        warnings.warn(
            f"{module}.{name} is deprecated; use {home}.{new}",
            DeprecationWarning,
            stacklevel=2,
        )
        return getattr(importlib.import_module(home), new)

    return __getattr__
