"""Figure 2.1 of the dissertation: pacing a point mass around a racetrack.

Panel (a) shows the track in the plane, one lane per speed profile, coloured by speed; the other
panels show, for each profile, the speed and the instantaneous cost rate against time, with the
straight/curve transitions marked.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection
from matplotlib.colors import Normalize
from matplotlib.figure import Figure

from geomotion.errors import InvalidParameterError
from geomotion.planning.racetrack import PacingResult, Racetrack, RacetrackComparison

__all__ = ["plot_racetrack"]

_TITLES = {
    "pathlength": r"path length: $\int \|\dot{x}\|\,\mathrm{d}t$",
    "linear": r"linear: $\int (|a_t| + |a_n|)\,\mathrm{d}t$",
    "squared": r"squared: $\int (a_t^2 + a_n^2)\,\mathrm{d}t$",
}
_RATE_UNITS = {"pathlength": r"kg$^{1/2}$ m/s", "linear": "N", "squared": r"N$^2$"}
_COST_UNITS = {"pathlength": r"kg$^{1/2}$ m", "linear": "N s", "squared": r"N$^2$ s"}
_SPEED_COLOUR = "C0"
_RATE_COLOUR = "C3"
_LETTERS = "abcdefghijklmnopqrstuvwxyz"


def _closed(a: np.ndarray, end: float | None = None) -> np.ndarray:
    """Append the point that closes the lap (``end``, or the first entry again)."""
    return np.append(a, a[0] if end is None else end)


def _transition_times(result: PacingResult, track: Racetrack) -> list[float]:
    """Times at which ``result`` passes the four transitions (``0`` and the lap time included)."""
    times: list[float] = []
    for s_tr in track.transitions:
        i = int(np.argmin(np.abs(result.s - s_tr)))
        times.append(float(result.t[i]))
    times.append(float(result.lap_time))
    return sorted(set(times))


def _plot_track(
    ax: Axes, results: Sequence[PacingResult], track: Racetrack, norm: Normalize
) -> Any:
    """Panel (a): one lane per result around the centreline, coloured by speed."""
    n = len(results)
    width = 0.14 * track.radius
    offsets = (np.arange(n) - 0.5 * (n - 1)) * width
    s_line = np.linspace(0.0, track.length, 721)
    centre = track.position(s_line)
    ax.plot(centre[:, 0], centre[:, 1], color="0.6", lw=0.6, ls="--", zorder=1)
    mappable = None
    for res, off in zip(results, offsets, strict=True):
        s = _closed(res.s, track.length)
        v = _closed(res.speed)
        theta = track.heading(s)
        outward = np.stack([np.sin(theta), -np.cos(theta)], axis=-1)
        xy = track.position(s) + off * outward
        xy[-1] = xy[0]
        segments = np.stack([xy[:-1], xy[1:]], axis=1)
        lc = LineCollection(
            list(segments), cmap="viridis", norm=norm, linewidths=3.2, capstyle="butt", zorder=2
        )
        lc.set_array(0.5 * (v[:-1] + v[1:]))
        ax.add_collection(lc)
        mappable = lc
    # Transitions: short ticks across all lanes.
    half_span = 0.5 * (n * width) + 0.08 * track.radius
    for s_tr in track.transitions:
        p = track.position(s_tr)
        th = float(track.heading(s_tr))
        d = np.array([math.sin(th), -math.cos(th)]) * half_span
        ax.plot([p[0] - d[0], p[0] + d[0]], [p[1] - d[1], p[1] + d[1]], color="k", lw=0.8)
    # Start and direction of travel.
    start = track.position(0.0)
    ax.annotate(
        "",
        xy=(start[0] + 0.45 * track.radius, start[1]),
        xytext=(start[0], start[1]),
        arrowprops={"arrowstyle": "->", "color": "k", "lw": 1.0},
        zorder=3,
    )
    ax.annotate(
        "start",
        xy=(start[0], start[1] - half_span),
        xytext=(0, -3),
        textcoords="offset points",
        ha="center",
        va="top",
        fontsize=8,
    )
    names = ", ".join(r.cost for r in results)
    order = "inner → outer: " if n > 1 else ""
    ax.text(
        0.0,
        0.0,
        f"lanes {order}\n{names}" if n > 1 else f"{names}",
        ha="center",
        va="center",
        fontsize=8,
        color="0.25",
    )
    pad = 0.5 * n * width + 0.35 * track.radius
    half = 0.5 * track.straight_length + track.radius
    ax.set_xlim(-half - pad, half + pad)
    ax.set_ylim(-track.radius - pad, track.radius + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"(a) track: R = {track.radius:g} m, L = {track.straight_length:g} m")
    return mappable


def _plot_profile(
    ax: Axes, result: PacingResult, track: Racetrack, letter: str, v_max: float
) -> None:
    """Panels (b)–(d): speed and cost rate of one result against time."""
    t = _closed(result.t, result.lap_time)
    v = _closed(result.speed)
    rate = _closed(result.cost_rate)
    # Shade the curves, mark every transition.
    times = _transition_times(result, track)
    for s_tr, s_end in ((track.transitions[1], track.transitions[2]), (track.transitions[3], None)):
        i0 = int(np.argmin(np.abs(result.s - s_tr)))
        t0 = float(result.t[i0])
        t1 = (
            result.lap_time
            if s_end is None
            else float(result.t[np.argmin(np.abs(result.s - s_end))])
        )
        if t1 > t0:
            ax.axvspan(t0, t1, color="0.93", lw=0, zorder=0)
    for tt in times:
        ax.axvline(tt, color="0.55", lw=0.6, zorder=1)
    (speed_line,) = ax.plot(t, v, color=_SPEED_COLOUR, lw=1.6, label="speed $v$", zorder=3)
    ax.set_xlim(0.0, result.lap_time)
    ax.set_ylim(0.0, v_max)
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("speed (m/s)", color=_SPEED_COLOUR)
    ax.tick_params(axis="y", colors=_SPEED_COLOUR)
    twin = ax.twinx()
    (rate_line,) = twin.plot(
        t, rate, color=_RATE_COLOUR, lw=1.0, label="cost rate", zorder=2, alpha=0.9
    )
    top = float(np.max(rate))
    twin.set_ylim(0.0, 1.3 * top if top > 0.0 else 1.0)
    twin.set_ylabel(f"cost rate ({_RATE_UNITS.get(result.cost, '')})", color=_RATE_COLOUR)
    twin.tick_params(axis="y", colors=_RATE_COLOUR)
    unit = _COST_UNITS.get(result.cost, "")
    title = _TITLES.get(result.cost, result.cost)
    ax.set_title(f"({letter}) {title}")
    ax.legend(
        [speed_line, rate_line],
        ["speed", f"cost rate (total {result.total_cost:.3g} {unit})"],
        loc="upper center",
        ncols=2,
        fontsize=8,
        framealpha=0.9,
    ).set_zorder(5)


def _wide_layout(count: int) -> list[Axes]:
    """Fig. 2.1 laid out for a long track: the track across the top, one profile per column."""
    fig = Figure(figsize=(4.6 * count, 8.0), layout="constrained")
    grid = fig.add_gridspec(2, count, height_ratios=[1.0, 1.25])
    return [fig.add_subplot(grid[0, :])] + [fig.add_subplot(grid[1, k]) for k in range(count)]


def plot_racetrack(
    results: RacetrackComparison | Sequence[PacingResult],
    track: Racetrack | None = None,
    axes: Sequence[Axes] | np.ndarray | None = None,
    layout: str = "grid",
) -> Figure:
    """Reproduce fig. 2.1: the track coloured by speed and each cost's speed and cost rate.

    Parameters
    ----------
    results : RacetrackComparison or sequence of PacingResult
        The speed profiles to show, usually one per cost (``'pathlength'``, ``'linear'``,
        ``'squared'``), all on the same track; at least one.
    track : Racetrack, optional
        The track; default ``results[0].track``.
    axes : sequence of matplotlib.axes.Axes, optional
        At least ``1 + len(results)`` axes of one figure (a 2-D array is flattened): the track
        goes into the first, the profiles into the next ones, in order. By default a new
        figure is made in ``layout``.
    layout : {"grid", "wide"}
        Layout of a new figure: ``"grid"``, a 2-column grid (2 × 2 for three results);
        ``"wide"``, the track across the top and one profile per column (for long tracks).

    Returns
    -------
    matplotlib.figure.Figure
        The figure holding the panels; nothing is shown or saved.

    Raises
    ------
    InvalidParameterError
        If ``results`` is empty or ``axes`` has too few axes.
    """
    if isinstance(results, RacetrackComparison):
        track = results.track if track is None else track
        results = results.results
    results = list(results)
    if not results:
        raise InvalidParameterError("results must hold at least one PacingResult")
    if track is None:
        track = results[0].track
    n_panels = 1 + len(results)
    if layout not in ("grid", "wide"):
        raise InvalidParameterError(f"layout must be 'grid' or 'wide', got {layout!r}")
    if axes is None and layout == "wide":
        axes = _wide_layout(len(results))
    if axes is None:
        n_rows = math.ceil(n_panels / 2)
        fig = Figure(figsize=(11.0, 4.1 * n_rows), layout="constrained")
        ax_grid = fig.subplots(n_rows, 2, squeeze=False)
        ax_list: list[Axes] = list(ax_grid.ravel())
        for extra in ax_list[n_panels:]:
            extra.set_visible(False)
    else:
        ax_list = list(np.asarray(axes, dtype=object).ravel())
        if len(ax_list) < n_panels:
            raise InvalidParameterError(
                f"axes must hold at least {n_panels} Axes (1 + len(results)), got {len(ax_list)}"
            )
        root = ax_list[0].get_figure(root=True)
        if not isinstance(root, Figure):
            raise InvalidParameterError("axes must belong to a matplotlib Figure")
        fig = root
    speeds = np.concatenate([r.speed for r in results])
    v_lo, v_hi = float(np.min(speeds)), float(np.max(speeds))
    if v_hi - v_lo < 1e-9 * max(v_hi, 1.0):
        v_lo, v_hi = 0.9 * v_lo, 1.1 * v_hi
    norm = Normalize(vmin=v_lo, vmax=v_hi)
    mappable = _plot_track(ax_list[0], results, track, norm)
    if mappable is not None:
        fig.colorbar(
            mappable, ax=ax_list[0], label="speed (m/s)", location="bottom", shrink=0.7, aspect=30
        )
    for k, res in enumerate(results):
        _plot_profile(ax_list[1 + k], res, track, _LETTERS[(k + 1) % 26], 1.3 * v_hi)
    return fig
