"""Argument checks of the locomotion and empirical front doors (issue 12).

Each check takes the value as the caller gave it and the argument's name, and either returns it
converted or raises :class:`~geomotion.errors.InvalidParameterError` naming the argument. Unlike
``float()`` they never convert text (``"1.0"`` for a number is refused, as is ``None`` where a
value is required) and never accept a bool as a number.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import Any

import numpy as np

from geomotion.errors import InvalidParameterError
from geomotion.validation import bounded_scalar

__all__ = [
    "checked_connection",
    "checked_gait",
    "checked_metric_field",
    "checked_model",
    "checked_choice",
    "checked_flag",
    "checked_instance",
    "checked_path",
    "checked_array",
    "checked_span",
]


def _shown(value: Any) -> str:
    text = repr(value)
    return f"{type(value).__name__} {text[:60]}{'…' if len(text) > 60 else ''}"


def _is_real(value: Any) -> bool:
    return isinstance(value, int | float | np.integer | np.floating) and not isinstance(
        value, bool | np.bool_
    )


def checked_flag(value: Any, name: str) -> bool:
    """True or False (not a word or a number)."""
    if not isinstance(value, bool | np.bool_):
        raise InvalidParameterError(f"`{name}` must be True or False, got {_shown(value)}")
    return bool(value)


def checked_choice(value: Any, name: str, options: Sequence[str]) -> str:
    """One of ``options`` (strings)."""
    if not isinstance(value, str) or value not in options:
        raise InvalidParameterError(
            f"`{name}` must be one of {', '.join(options)}, got {_shown(value)}"
        )
    return value


def checked_instance(value: Any, name: str, kind: type | tuple[type, ...], hint: str = "") -> Any:
    """``value`` if it is a ``kind``; the message says what to pass instead."""
    if not isinstance(value, kind):
        kinds = kind if isinstance(kind, tuple) else (kind,)
        wanted = " or ".join(k.__name__ for k in kinds)
        raise InvalidParameterError(
            f"`{name}` must be a {wanted}{f' ({hint})' if hint else ''}, got {_shown(value)}"
        )
    return value


def checked_array(value: Any, name: str) -> np.ndarray:
    """A float array of finite entries (text and bools refused, also inside sequences)."""
    if isinstance(value, str | bytes) or value is None:
        raise InvalidParameterError(f"`{name}` must be numbers, got {_shown(value)}")
    try:
        raw = np.asarray(value)
    except (TypeError, ValueError) as exc:
        raise InvalidParameterError(f"`{name}` must be an array of numbers ({exc})") from None
    if raw.dtype.kind not in "iuf":
        raise InvalidParameterError(f"`{name}` must be real numbers, got {_shown(value)}")
    arr = raw.astype(float)
    if not np.all(np.isfinite(arr)):
        raise InvalidParameterError(f"all entries of `{name}` must be finite")
    return arr


def checked_span(value: Any, name: str) -> tuple[float, float]:
    """A pair ``(lo, hi)`` of finite numbers with ``lo < hi``."""
    if isinstance(value, str | bytes) or not isinstance(value, Sequence | np.ndarray):
        raise InvalidParameterError(f"`{name}` must be a pair (lo, hi), got {_shown(value)}")
    if len(value) != 2:
        raise InvalidParameterError(f"`{name}` must be a pair (lo, hi), got {len(value)} values")
    lo, hi = (bounded_scalar(v, name) for v in value)
    if not lo < hi:
        raise InvalidParameterError(f"`{name}` must have lo < hi, got ({lo:g}, {hi:g})")
    return lo, hi


def checked_path(value: Any, name: str) -> str | None:
    """``None`` or a file name (``str`` or path-like), as a string."""
    if value is None:
        return None
    if not isinstance(value, str | os.PathLike):
        raise InvalidParameterError(f"`{name}` must be a file name, got {_shown(value)}")
    text = os.fspath(value)
    if not isinstance(text, str) or not text.strip():
        raise InvalidParameterError(f"`{name}` must be a file name, got {value!r}")
    return text


_CONNECTION_PARTS = ("values", "metric", "metric_derivative", "dim", "name", "frame", "kind")


def checked_model(value: Any, name: str = "model") -> Any:
    """A :class:`~geomotion.locomotion.models.LocomotionModel`; a system name is resolved.

    A name (catalogue, ``.toml`` or saved fit) becomes ``locomotion_model(name)``, the system in
    its own body frame; anything else that is not a model is refused.
    """
    from geomotion.locomotion.models import LocomotionModel, locomotion_model

    if isinstance(value, str | os.PathLike):
        return locomotion_model(os.fspath(value))
    return checked_instance(
        value, name, LocomotionModel, "locomotion_model(system), or a system name"
    )


def checked_connection(value: Any, name: str = "connection") -> Any:
    """A connection (``A``, the metric and their derivatives); a model gives its connection.

    A name is refused with the call that builds the connection: which body frame is meant is
    the caller's choice.
    """
    from geomotion.locomotion.models import LocomotionModel

    if isinstance(value, LocomotionModel):
        return value.connection
    missing = [part for part in _CONNECTION_PARTS if not hasattr(value, part)]
    if missing:
        hint = (
            f"e.g. locomotion_model({os.fspath(value)!r}).connection"
            if isinstance(value, str | os.PathLike)
            else "e.g. locomotion_model(system).connection"
        )
        raise InvalidParameterError(f"`{name}` must be a Connection ({hint}), got {_shown(value)}")
    return value


def checked_metric_field(value: Any, name: str = "metric") -> Any:
    """A metric field (``metric`` and ``metric_derivative``); a model gives its connection."""
    from geomotion.locomotion.models import LocomotionModel

    if isinstance(value, LocomotionModel):
        return value.connection
    parts = ("metric", "metric_derivative")
    if not hasattr(value, "dim") or not all(callable(getattr(value, p, None)) for p in parts):
        raise InvalidParameterError(
            f"`{name}` must be a metric field such as a Connection "
            f"(locomotion_model(system).connection), got {_shown(value)}"
        )
    return value


def checked_gait(value: Any, name: str = "gait") -> Any:
    """A :class:`~geomotion.locomotion.gaits.Gait`."""
    from geomotion.locomotion.gaits import Gait

    return checked_instance(value, name, Gait, "e.g. CircleGait(centre, radius)")
