"""Launch angle against the swept parameters (figs. 6.5–6.7) and against the aim (§6.7).

The figures take curves the studies computed from simulated jumps (:class:`RegimeCurve`,
:class:`FlatnessCurve`); nothing is simulated here. Angles in degrees.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from matplotlib import colormaps
from matplotlib.cm import ScalarMappable
from matplotlib.colors import LogNorm, TwoSlopeNorm
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from numpy.typing import ArrayLike

from geomotion.errors import InvalidParameterError
from geomotion.jumping import JUMP_TYPES
from geomotion.plots.jumping._style import (
    JUMP_TYPE_COLORS,
    JUMP_TYPE_MARKERS,
    figure,
    letter_sequence,
    title,
)

__all__ = ["FlatnessCurve", "RegimeCurve", "flatness_figure", "regime_figure"]


@dataclass(frozen=True)
class RegimeCurve:
    """One panel of :func:`regime_figure`: a fine sweep at one coarse parameter value.

    Attributes
    ----------
    title : str
        Panel title (the coarse and fixed parameters).
    x : array_like, shape=(n,)
        The finely sampled parameter, in the units of the figure's ``xlabel``.
    launch_deg : array_like, shape=(n,)
        Launch angle of the jump with the front leg, deg (NaN where it did not take off).
    jump_type : sequence of str, length n
        Jump type of each point (:data:`geomotion.jumping.JUMP_TYPES`).
    hypothetical_deg : array_like, shape=(n,)
        Launch angle of the hypothetical unsupported jump (front leg removed), deg (NaN where it
        did not take off).
    aim_deg : array_like, shape=(n,)
        Aim angle ``β`` (the aiming jump's launch), deg.
    """

    title: str
    x: ArrayLike
    launch_deg: ArrayLike
    jump_type: Sequence[str]
    hypothetical_deg: ArrayLike
    aim_deg: ArrayLike


def regime_figure(
    curves: Sequence[RegimeCurve],
    *,
    xlabel: str,
    log_x: bool = False,
    suptitle: str | None = None,
    letters: str | None = None,
    fig: Figure | None = None,
) -> Figure:
    """Launch angle and jump type against a finely sampled parameter (figs. 6.5–6.7).

    One panel per coarse value: the launch angle with the front leg (markers coloured and shaped
    by jump type), the hypothetical unsupported jump (dashed) and the aim direction (dotted).

    Parameters
    ----------
    curves : sequence of RegimeCurve
    xlabel : str
        Label (with units) of the fine parameter.
    log_x : bool
        Logarithmic ``x`` axis (for ``ρ``).
    suptitle : str, optional
    letters : str, optional
        Panel letters (default ``"abc…"``).
    fig : Figure, optional
        Figure to draw on (default: a new one, 4.2 in wide per panel).

    Returns
    -------
    Figure
        One panel per curve, sharing the launch-angle axis (deg).
    """
    if not curves:
        raise InvalidParameterError("`curves` must not be empty")
    tags = letter_sequence(len(curves), letters)
    fig = figure(fig, (4.2 * len(curves), 4.0))
    axes = fig.subplots(1, len(curves), sharey=True, squeeze=False)[0]
    seen: set[str] = set()
    for ax, curve, tag in zip(axes, curves, tags, strict=False):
        x = np.asarray(curve.x, dtype=float)
        launch = np.asarray(curve.launch_deg, dtype=float)
        types = np.asarray(list(curve.jump_type), dtype=object)
        if not (x.shape == launch.shape == types.shape):
            raise InvalidParameterError("a RegimeCurve's arrays must have equal lengths")
        ax.plot(x, np.asarray(curve.aim_deg, float), ":", color="k", lw=1.2)
        ax.plot(x, np.asarray(curve.hypothetical_deg, float), "--", color="tab:red", lw=1.2)
        ax.plot(x, launch, "-", color="0.7", lw=0.8, zorder=1)
        for kind in JUMP_TYPES:
            sel = types == kind
            if not np.any(sel):
                continue
            seen.add(kind)
            y = np.where(np.isfinite(launch[sel]), launch[sel], np.nan)
            if kind in ("fall", "no_takeoff"):
                # no launch: marked on the lower edge
                y = np.full(int(np.sum(sel)), np.nan)
                ax.plot(
                    x[sel],
                    np.zeros(int(np.sum(sel))),
                    JUMP_TYPE_MARKERS[kind],
                    color=JUMP_TYPE_COLORS[kind],
                    ms=5,
                    transform=ax.get_xaxis_transform(),
                    clip_on=False,
                )
                continue
            ax.plot(
                x[sel], y, JUMP_TYPE_MARKERS[kind], color=JUMP_TYPE_COLORS[kind], ms=4, zorder=2
            )
        if log_x:
            ax.set_xscale("log")
        ax.set_xlabel(xlabel)
        ax.grid(True, alpha=0.3)
        title(ax, tag, curve.title)
    axes[0].set_ylabel("launch angle (deg above horizontal)")
    handles: list[Line2D] = [
        Line2D([], [], ls="none", marker=JUMP_TYPE_MARKERS[k], color=JUMP_TYPE_COLORS[k], label=k)
        for k in JUMP_TYPES
        if k in seen
    ]
    handles += [
        Line2D([], [], ls="--", color="tab:red", label="hypothetical unsupported"),
        Line2D([], [], ls=":", color="k", label="aim direction β"),
    ]
    axes[-1].legend(handles=handles, fontsize=8, loc="best")
    if suptitle:
        fig.suptitle(suptitle, fontsize=11)
    return fig


@dataclass(frozen=True)
class FlatnessCurve:
    """Vault launch angles at one ``ρ`` for :func:`flatness_figure`.

    Attributes
    ----------
    rho : float
        Stiffness ratio.
    alpha_deg : array_like, shape=(n,)
        ``α₁`` of the vaults, deg.
    launch_minus_aim_deg : array_like, shape=(n,)
        Vault launch angle minus aim angle, deg (< 0: flatter than the aim).
    launch_minus_hypothetical_deg : array_like, shape=(n,)
        Vault launch angle minus the hypothetical unsupported jump's, deg (NaN where the
        hypothetical jump did not take off).
    """

    rho: float
    alpha_deg: ArrayLike
    launch_minus_aim_deg: ArrayLike
    launch_minus_hypothetical_deg: ArrayLike


def flatness_figure(
    curves: Sequence[FlatnessCurve],
    *,
    map_alpha_deg: ArrayLike | None = None,
    map_rho: ArrayLike | None = None,
    map_launch_minus_aim_deg: ArrayLike | None = None,
    fig: Figure | None = None,
) -> Figure:
    """Is a vault flatter than its aim? Launch − aim and vault − unsupported against ``α₁``.

    Panels (a) and (b): one line per ``ρ`` (coloured by ``log ρ``, with a colour bar). Optional
    panel (c): a map of launch − aim over ``(α₁, ρ)`` for vaults (blank elsewhere), diverging
    about zero, with the zero contour.

    Parameters
    ----------
    curves : sequence of FlatnessCurve
    map_alpha_deg : array_like, shape=(n,), optional
    map_rho : array_like, shape=(m,), optional
    map_launch_minus_aim_deg : array_like, shape=(m, n), optional
        NaN where the jump is not a vault.
    fig : Figure, optional
        Figure to draw on (default: a new one, 5 in wide per panel).

    Returns
    -------
    Figure
        Two panels, three with the map.
    """
    if not curves:
        raise InvalidParameterError("`curves` must not be empty")
    with_map = map_launch_minus_aim_deg is not None
    ncol = 3 if with_map else 2
    fig = figure(fig, (5.0 * ncol, 4.3))
    axes = fig.subplots(1, ncol)
    rhos = np.array([c.rho for c in curves], dtype=float)
    lo, hi = float(rhos.min()), float(rhos.max())
    norm = LogNorm(vmin=lo, vmax=hi if hi > lo else lo * 10.0)
    cmap = colormaps["viridis"]
    for c in curves:
        col = cmap(norm(c.rho))
        a = np.asarray(c.alpha_deg, dtype=float)
        axes[0].plot(
            a, np.asarray(c.launch_minus_aim_deg, float), "-", color=col, label=f"ρ = {c.rho:g}"
        )
        axes[1].plot(a, np.asarray(c.launch_minus_hypothetical_deg, float), "-", color=col)
    for ax in axes[:2]:
        ax.axhline(0.0, color="k", lw=0.8)
        ax.axvline(90.0, color="k", ls="--", lw=0.8)
        ax.set_xlabel("front-leg angle α₁ (deg)")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("vault launch − aim β (deg)")
    axes[1].set_ylabel("vault launch − hypothetical unsupported (deg)")
    title(axes[0], "a", "vault vs aim direction (< 0: flatter)")
    title(axes[1], "b", "vault vs jump without front leg")
    axes[0].legend(fontsize=7, loc="best")
    sm = fig.colorbar(ScalarMappable(norm=norm, cmap=cmap), ax=axes[1])
    sm.set_label("stiffness ratio ρ")
    if with_map:
        ma = np.asarray(map_alpha_deg, dtype=float)
        mr = np.asarray(map_rho, dtype=float)
        z = np.asarray(map_launch_minus_aim_deg, dtype=float)
        if z.shape != (mr.size, ma.size):
            raise InvalidParameterError(
                f"`map_launch_minus_aim_deg` must have shape {(mr.size, ma.size)}, got {z.shape}"
            )
        finite = z[np.isfinite(z)]
        span = float(np.max(np.abs(finite))) if finite.size else 1.0
        dnorm = TwoSlopeNorm(vcenter=0.0, vmin=-span, vmax=span)
        ax = axes[2]
        mesh = ax.pcolormesh(ma, mr, z, cmap="RdBu_r", norm=dnorm, shading="nearest")
        if finite.size and np.nanmin(z) < 0.0 < np.nanmax(z):
            ax.contour(ma, mr, z, levels=[0.0], colors="k", linewidths=1.2)
        ax.set_yscale("log")
        ax.set_xlabel("front-leg angle α₁ (deg)")
        ax.set_ylabel("stiffness ratio ρ")
        title(ax, "c", "vault launch − aim (deg); blank: no vault")
        cb = fig.colorbar(mesh, ax=ax)
        cb.set_label("launch − aim (deg); blue: flatter")
    return fig
