"""The result protocol every front door returns.

A result is a frozen dataclass that says whether it succeeded (``success``, ``message``),
converts itself to the JSON document the CLI prints (``to_dict``) and to the few lines the CLI
prints without ``--json`` (``summary``). Closed-form results are always successful; their
``message`` says how they were obtained.

:class:`ResultMixin` gives a dataclass the protocol: ``to_dict`` converts every field through
:func:`geomotion.serialization.jsonable` (override ``_dict_exclude``/``_dict_extra`` to leave
fields out or add derived ones) and ``summary`` lists the scalar entries.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, ClassVar, Protocol, runtime_checkable

from geomotion.serialization import dataclass_dict

__all__ = ["ClosedForm", "Result", "ResultMixin", "format_summary", "require_finite"]


@runtime_checkable
class Result(Protocol):
    """What every front door returns."""

    @property
    def success(self) -> bool:
        """Whether the computation reached its answer."""
        ...

    @property
    def message(self) -> str:
        """How it ended, in words (a solver's status, or how a closed form was evaluated)."""
        ...

    def to_dict(self) -> dict[str, Any]:
        """The JSON document of the CLI's ``--json``: plain floats in SI units.

        Returns
        -------
        dict
        """
        ...

    def summary(self) -> str:
        """The CLI's text output: a few lines, no trailing newline.

        Returns
        -------
        str
        """
        ...


class ResultMixin:
    """Default ``to_dict``/``summary`` for a dataclass result.

    ``_dict_exclude`` names fields left out of ``to_dict``; ``_dict_extra()`` returns derived
    entries appended after the fields.
    """

    _dict_exclude: ClassVar[tuple[str, ...]] = ()

    def _dict_extra(self) -> Mapping[str, Any]:
        return {}

    def to_dict(self) -> dict[str, Any]:
        """Every field (less ``_dict_exclude``) as JSON-safe data, then the derived entries.

        Returns
        -------
        dict
        """
        return dataclass_dict(self, exclude=self._dict_exclude, extra=self._dict_extra())

    def summary(self) -> str:
        """One line per scalar entry of :meth:`to_dict`.

        Returns
        -------
        str
        """
        return format_summary(type(self).__name__, self.to_dict())


class ClosedForm:
    """A result computed in closed form (or one that raises on failure): always successful.

    Subclasses set ``_how``, the sentence :attr:`message` returns.
    """

    _how: ClassVar[str] = "closed form"

    @property
    def success(self) -> bool:
        """Always True: the computation raises instead of failing.

        Returns
        -------
        bool
        """
        return True

    @property
    def message(self) -> str:
        """How the result was obtained.

        Returns
        -------
        str
        """
        return self._how


def format_summary(title: str, data: Mapping[str, Any], digits: int = 6) -> str:
    """``title`` then ``  key  value`` for each scalar entry of ``data`` (lists are skipped).

    Parameters
    ----------
    title : str
        First line.
    data : mapping
        JSON-safe entries; floats are printed with ``digits`` significant figures.
    digits : int
        Significant figures of floats.

    Returns
    -------
    str
    """
    width = max((len(k) for k in data), default=0)
    lines = [title]
    for key, value in data.items():
        if isinstance(value, float):
            lines.append(f"  {key:<{width}}  {value:.{digits}g}")
        elif isinstance(value, bool | int | str) or value is None:
            lines.append(f"  {key:<{width}}  {value}")
    return "\n".join(lines)


def require_finite(result: Any, what: str, hint: str = "") -> Any:
    """``result`` unless its JSON document holds a NaN or an infinity (then a SolverError).

    Every front door passes its result through here, so a non-finite number is never returned
    (or printed) as a success.

    Parameters
    ----------
    result : Result
        A front door's result (``to_dict``).
    what : str
        What was computed, for the message.
    hint : str, optional
        Appended to the message after a colon (e.g. the likely cause).

    Returns
    -------
    Result
        ``result``.

    Raises
    ------
    SolverError
        Naming the first non-finite fields.
    """
    import numpy as np

    from geomotion.errors import SolverError
    from geomotion.serialization import jsonable, non_finite_paths

    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        bad = non_finite_paths(jsonable(result.to_dict()))
    if bad:
        cause = f": {hint}" if hint else ""
        raise SolverError(f"{what} produced non-finite numbers ({', '.join(bad[:3])}){cause}")
    return result
