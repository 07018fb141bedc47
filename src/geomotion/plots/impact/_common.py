"""Drawing helpers shared by the chapter-5 figures (no physics)."""

from __future__ import annotations

import math

import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection
from matplotlib.colors import Normalize
from matplotlib.figure import Figure

from geomotion._typing import FloatArray

__all__ = ["DEG_TICKS", "break_jumps", "colored_line", "new_figure", "panel_title", "world_basis"]

DEG_TICKS = np.arange(-180.0, 181.0, 45.0)
"""Ticks every 45° over a full turn."""


def new_figure(fig: Figure | None, figsize: tuple[float, float]) -> Figure:
    """The figure to draw on.

    Parameters
    ----------
    fig : Figure or None
        A caller's figure, used as is.
    figsize : tuple of float
        ``(width, height)`` in inches of the new figure made when ``fig`` is ``None``.

    Returns
    -------
    Figure
        ``fig``, or a new constrained-layout figure.
    """
    return Figure(figsize=figsize, layout="constrained") if fig is None else fig


def panel_title(ax: Axes, letter: str, text: str) -> None:
    """Title a panel ``(letter) text``, left-aligned.

    Parameters
    ----------
    ax : Axes
    letter : str
        Panel letter.
    text : str
        Title text.
    """
    ax.set_title(f"({letter}) {text}", loc="left", fontsize=10)


def break_jumps(x: FloatArray, y: FloatArray, jump: float) -> tuple[FloatArray, FloatArray]:
    """Insert NaNs where ``y`` jumps by more than ``jump`` so a line is not drawn across.

    Parameters
    ----------
    x, y : ndarray, shape=(n,)
        The curve.
    jump : float
        Largest step of ``y`` drawn as a line, in ``y``'s unit.

    Returns
    -------
    x, y : ndarray, shape=(n + k,)
        With a NaN inserted before each of the ``k`` jumps.
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    cut = np.nonzero(np.abs(np.diff(y)) > jump)[0] + 1
    return np.insert(x, cut, np.nan), np.insert(y, cut, np.nan)


def world_basis(tether_angle: float) -> tuple[FloatArray, FloatArray]:
    """World ``r̂`` and ``θ̂`` for a pre-impact velocity along ``+y`` (fig. 5.3).

    Parameters
    ----------
    tether_angle : float
        ``ψ``, rad; the tether direction is at the world angle ``β = π/2 − ψ``.

    Returns
    -------
    r_hat, theta_hat : ndarray, shape=(2,)
        Unit vectors.
    """
    beta = 0.5 * math.pi - tether_angle
    r_hat = np.array([math.cos(beta), math.sin(beta)])
    return r_hat, np.array([-r_hat[1], r_hat[0]])


def colored_line(
    ax: Axes, x: FloatArray, y: FloatArray, c: FloatArray, norm: Normalize, cmap: str, **kw: object
) -> LineCollection:
    """Draw ``(x, y)`` as a line coloured by ``c`` (segment midpoints).

    Parameters
    ----------
    ax : Axes
    x, y, c : ndarray, shape=(n,)
        The curve and the colour value at each point.
    norm : Normalize
        Colour normalisation of ``c``.
    cmap : str
        Colour map name.
    **kw
        Passed to :class:`~matplotlib.collections.LineCollection`.

    Returns
    -------
    LineCollection
        The drawn collection (for a colour bar).
    """
    pts = np.column_stack([x, y])
    segs = np.stack([pts[:-1], pts[1:]], axis=1)
    lc = LineCollection(list(segs), cmap=cmap, norm=norm, **kw)  # type: ignore[arg-type]
    lc.set_array(0.5 * (c[:-1] + c[1:]))
    ax.add_collection(lc)
    return lc
