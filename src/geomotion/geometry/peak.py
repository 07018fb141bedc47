"""The maximum of a smooth scalar function of time: grid, then golden-section refinement.

Used for the time-optimal cost ``C∞ = T·√max‖τ‖`` (:mod:`geomotion.costs`,
:mod:`geomotion.locomotion.gait_costs`): the maximum over quadrature nodes is only a lower bound,
so every local maximum of the grid values is refined on its two neighbouring cells by nested
grids (65 samples, the bracket shrunk 32-fold around the best one, at most eight times: to
``1e-12`` of the cell width in time), all maxima at once (one vectorised call per level). The
levels stop early once the function varies by no more than rounding (``4·eps·|max|``) across
every bracket: the best sample of a bracket is then within rounding of its maximum, and further
levels could only change the value in its last bit. Only the local
maxima within 25 % of the largest grid value (at most the 16 largest) are refined: on a grid
that resolves the function, refinement raises a grid maximum by far less than that. At a
smooth maximum the value's error is quadratic in the time error, so the value is exact to
rounding; the one assumption is that the grid resolves the function (no peak narrower than a
grid cell hides between two samples below a neighbouring local maximum).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from geomotion._typing import FloatArray

__all__ = ["refined_maximum"]

_POINTS = 65  # samples per bracket and level: each level shrinks the bracket 32-fold
_LEVELS = 8  # 32**8 ≈ 1e12
_MARGIN = 0.25  # local maxima this far (relative) below the largest grid value are not refined
_CANDIDATES = 16  # at most this many local maxima are refined, the largest first
_FLAT = 4.0 * np.finfo(float).eps  # a bracket this flat (relative) holds its maximum to rounding


def _brackets(
    grid: FloatArray, values: FloatArray, period: float | None
) -> tuple[FloatArray, FloatArray]:
    """Brackets ``[t_{i−1}, t_{i+1}]`` (m, 2) around the local maxima, and their values."""
    if period is None:
        left = np.concatenate([[-np.inf], values[:-1]])
        right = np.concatenate([values[1:], [-np.inf]])
        peaks = np.flatnonzero((values >= left) & (values >= right))
        lo = grid[np.maximum(peaks - 1, 0)]
        hi = grid[np.minimum(peaks + 1, grid.size - 1)]
    else:
        peaks = np.flatnonzero((values >= np.roll(values, 1)) & (values >= np.roll(values, -1)))
        lo = np.where(peaks > 0, grid[peaks - 1], grid[-1] - period)
        hi = np.where(peaks < grid.size - 1, grid[(peaks + 1) % grid.size], grid[0] + period)
    return np.column_stack([lo, hi]), values[peaks]


def refined_maximum(
    function: Callable[[FloatArray], FloatArray],
    grid: FloatArray,
    period: float | None = None,
    values: FloatArray | None = None,
) -> tuple[float, float]:
    """Largest value of ``function`` over the span of ``grid`` (module docstring).

    Parameters
    ----------
    function : callable
        Vectorised ``t ↦ f(t)``: an array of times ``shape=(m,)`` (s) to values ``shape=(m,)``.
    grid : ndarray, shape=(k,)
        Increasing sample times, s, resolving ``f``; the search stays inside ``[grid[0],
        grid[-1]]`` (or, with ``period``, wraps around).
    period : float, optional
        ``f`` is periodic with this period, s (the grid spans one period, end excluded).
    values : ndarray, shape=(k,), optional
        ``f(grid)`` when already known (saves one call).

    Returns
    -------
    value : float
        ``max f``: at least the largest grid value.
    time : float
        Where it is attained, s (inside ``[grid[0], grid[0] + period)`` when periodic).
    """
    grid = np.asarray(grid, dtype=float)
    values = np.asarray(function(grid) if values is None else values, dtype=float)
    best = int(np.argmax(values))
    value, time = float(values[best]), float(grid[best])
    brackets, tops = _brackets(grid, values, period)
    keep = np.argsort(-tops)[:_CANDIDATES]
    keep = keep[tops[keep] >= value - _MARGIN * abs(value)]
    brackets = brackets[keep]
    lo, hi = brackets[:, :1], brackets[:, 1:]
    fraction = np.linspace(0.0, 1.0, _POINTS)[None, :]
    for _ in range(_LEVELS):
        times = lo + (hi - lo) * fraction  # (m, points)
        found = np.asarray(function(times.ravel()), dtype=float).reshape(times.shape)
        k = np.argmax(found, axis=1)[:, None]
        best_t = np.take_along_axis(times, k, axis=1)
        best_v = np.take_along_axis(found, k, axis=1)
        if best_v.size and float(best_v.max()) > value:
            j = int(np.argmax(best_v))
            value, time = float(best_v[j, 0]), float(best_t[j, 0])
        if not found.size or float(np.ptp(found, axis=1).max()) <= _FLAT * abs(value):
            break
        spacing = (hi - lo) / (_POINTS - 1)
        lo, hi = best_t - spacing, best_t + spacing
        if period is None:
            lo, hi = np.maximum(lo, grid[0]), np.minimum(hi, grid[-1])
    if period is not None:
        time = float(grid[0] + np.mod(time - grid[0], period))
    return value, time
