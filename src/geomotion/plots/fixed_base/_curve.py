"""A labelled curve to draw, shared by the fixed-base figures."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from geomotion._typing import FloatArray

__all__ = ["Curve"]


@dataclass(frozen=True)
class Curve:
    """A labelled curve to draw: points plus Matplotlib line style.

    Attributes
    ----------
    label : str
        Legend entry.
    points : ndarray, shape=(m, d)
        Joint-chart points (``d = n``) or task/embedding points, depending on the function.
    style : mapping
        Keyword arguments for :meth:`~matplotlib.axes.Axes.plot` (colour, linestyle, …).
    ticks : ndarray, shape=(k, d), optional
        Points marked along the curve (e.g. equal time steps, to show pacing).
    """

    label: str
    points: FloatArray
    style: Mapping[str, Any] = field(default_factory=dict)
    ticks: FloatArray | None = None
