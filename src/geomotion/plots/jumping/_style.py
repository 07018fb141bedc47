"""Colours, markers and panel helpers shared by the chapter-6 figures."""

from __future__ import annotations

from matplotlib.axes import Axes
from matplotlib.figure import Figure

from geomotion.errors import InvalidParameterError
from geomotion.jumping import JUMP_TYPES, PHASE_NAMES

__all__ = ["JUMP_TYPE_COLORS", "JUMP_TYPE_MARKERS", "PHASE_COLORS"]

JUMP_TYPE_COLORS: dict[str, str] = dict(
    zip(JUMP_TYPES, ("tab:blue", "tab:orange", "tab:green", "0.55", "k"), strict=True)
)
"""Colour of each jump type (:data:`geomotion.jumping.JUMP_TYPES`)."""

JUMP_TYPE_MARKERS: dict[str, str] = dict(zip(JUMP_TYPES, ("o", "s", "^", "x", "+"), strict=True))
"""Marker of each jump type in the launch-angle panels."""

PHASE_COLORS: dict[str, str] = dict(
    zip(PHASE_NAMES, ("tab:blue", "tab:orange", "tab:purple", "0.6"), strict=True)
)
"""Colour of each phase (:data:`geomotion.jumping.PHASE_NAMES`)."""


def title(ax: Axes, letter: str, text: str) -> None:
    """Set a panel title ``(letter) text``, left-aligned."""
    ax.set_title(f"({letter}) {text}", loc="left", fontsize=10)


def letter_sequence(n: int, given: str | None) -> str:
    """``n`` panel letters: ``given`` or ``"abc…"``."""
    out = given if given is not None else "abcdefghijklmnopqrstuvwxyz"[:n]
    if len(out) < n:
        raise InvalidParameterError(f"need {n} panel letters, got {out!r}")
    return out


def figure(fig: Figure | None, figsize: tuple[float, float]) -> Figure:
    """``fig``, or a new constrained-layout Figure of ``figsize`` (inches)."""
    return Figure(figsize=figsize, layout="constrained") if fig is None else fig
