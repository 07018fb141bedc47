"""Figures of impulse-model sweeps (fig. 5.7 a–f, the hodograph, ``bounce-sweep --plot``).

Angles are drawn in degrees, velocities in m/s. The tether angle ``ψ`` is the pre-impact
velocity's direction from the tether (``ψ = 0`` inline, 45° the dissertation's 45° tether); the
offset ``α`` is the attachment→centre direction from the tether (:mod:`geomotion.impact.puck`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from matplotlib.colors import Normalize
from matplotlib.figure import Figure

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.impact import BounceScan, BounceSweep, OffsetLocus
from geomotion.plots.impact._common import (
    DEG_TICKS,
    break_jumps,
    colored_line,
    new_figure,
    panel_title,
    world_basis,
)

__all__ = [
    "LocusPanel",
    "OffsetMark",
    "SweepPanel",
    "bounce_hodograph_figure",
    "offset_locus_figure",
    "offset_sweep_figure",
    "sweep_figure",
]


# --- fig. 5.7: offset sweeps -------------------------------------------------------------------


@dataclass(frozen=True)
class OffsetMark:
    """A vertical marker at an offset angle (a critical point of §5.9).

    Attributes
    ----------
    angle : float
        ``α``, rad.
    label : str
        Legend entry (marks sharing a label share one entry).
    color : str
    linestyle : str
    """

    angle: float
    label: str
    color: str = "k"
    linestyle: str = ":"


@dataclass(frozen=True)
class SweepPanel:
    """One column of :func:`offset_sweep_figure`: a sweep over ``α`` and its marks.

    Attributes
    ----------
    title : str
    sweep : BounceSweep
        A 1-D sweep over ``offset_angle`` (rad) at one tether angle and inertia ratio.
    marks : sequence of OffsetMark
    """

    title: str
    sweep: BounceSweep
    marks: Sequence[OffsetMark] = field(default_factory=tuple)


def offset_sweep_figure(
    panels: Sequence[SweepPanel], *, letters: str = "ab", fig: Figure | None = None
) -> Figure:
    """Bounce direction and speed change against the offset angle (fig. 5.7 a, b, d, e).

    One column per panel. Top row: the signed bounce direction (angle from the pre- to the
    post-impact velocity, deg; breaks mark the direction jumps of an inline tether, and hollow
    circles the deadspins, where it is undefined). Bottom row: the translational speed ratio
    ``|v⁺|/|v⁻|``, the signed along-tether velocity ``v_r⁺/|v⁻|`` and the share of the post-impact
    kinetic energy in spin.

    Parameters
    ----------
    panels : sequence of SweepPanel
    letters : str
        Panel letters, one per column.
    fig : Figure, optional
        Draw on this figure (default: a new one, 5.4·n × 6.6 in).

    Returns
    -------
    Figure
    """
    if not panels:
        raise InvalidParameterError("offset_sweep_figure needs at least one panel")
    n = len(panels)
    fig = new_figure(fig, (5.4 * n, 6.6))
    axes = fig.subplots(2, n, squeeze=False, sharex=True)
    for j, panel in enumerate(panels):
        sw = panel.sweep
        alpha = np.degrees(np.asarray(sw.offset_angle).ravel())
        order = np.argsort(alpha)
        alpha = alpha[order]
        direction = np.degrees(np.asarray(sw.bounce_direction).ravel()[order])
        dead = np.asarray(sw.deadspin).ravel()[order]
        speed = np.asarray(sw.speed_ratio).ravel()[order]
        v_r = (np.asarray(sw.v_r) / np.asarray(sw.speed)).ravel()[order]
        rot = np.asarray(sw.rotational_energy_fraction).ravel()[order]
        ax_top, ax_bot = axes[0, j], axes[1, j]
        d = np.where(dead, np.nan, direction)
        xs, ys = break_jumps(alpha, d, 90.0)
        ax_top.plot(xs, ys, color="k", lw=1.8, label="bounce direction")
        ax_bot.plot(alpha, speed, color="C0", lw=1.8, label="speed ratio |v⁺|/|v⁻|")
        ax_bot.plot(alpha, v_r, color="C0", lw=1.2, ls="--", label="along-tether v_r⁺/|v⁻|")
        ax_bot.plot(alpha, rot, color="C3", lw=1.6, label="rotational share of KE⁺ (spin/total)")
        ax_bot.axhline(0.0, color="0.6", lw=0.6, zorder=0)
        seen: set[str] = set()
        for mark in panel.marks:
            a = math.degrees(mark.angle)
            for ax in (ax_top, ax_bot):
                ax.axvline(
                    a,
                    color=mark.color,
                    ls=mark.linestyle,
                    lw=1.2,
                    label=None if (mark.label in seen or ax is ax_bot) else mark.label,
                )
            seen.add(mark.label)
        if np.any(dead):
            ax_top.plot(
                alpha[dead],
                np.zeros(int(np.sum(dead))),
                "o",
                mfc="none",
                mec="C3",
                ms=9,
                mew=1.8,
                label="deadspin (direction undefined)",
            )
            ax_bot.plot(alpha[dead], speed[dead], "o", mfc="none", mec="C3", ms=9, mew=1.8)
        letter_top = letters[j] if j < len(letters) else chr(97 + j)
        panel_title(ax_top, letter_top, panel.title)
        ax_top.set_ylabel("bounce direction (deg)")
        lo = min(float(np.nanmin(d)) if np.any(np.isfinite(d)) else 0.0, 0.0)
        hi = float(np.nanmax(d)) if np.any(np.isfinite(d)) else 180.0
        pad = 0.06 * max(hi - lo, 10.0)
        ax_top.set_ylim(lo - pad, hi + pad)
        ax_bot.set_ylabel("ratio (–)")
        ax_bot.set_ylim(-1.08, 1.08)
        ax_bot.set_xlabel("offset angle α (deg)")
        ax_bot.set_xticks(DEG_TICKS)
        ax_bot.set_xlim(float(alpha[0]), float(alpha[-1]))
        for ax in (ax_top, ax_bot):
            ax.grid(alpha=0.3)
        ax_top.legend(fontsize=8, loc="best", framealpha=0.9)
    handles, labels = axes[1, 0].get_legend_handles_labels()
    keep = [i for i, lab in enumerate(labels) if not lab.startswith("_")]
    fig.legend(
        [handles[i] for i in keep],
        [labels[i] for i in keep],
        loc="outside lower center",
        ncols=3,
        fontsize=9,
        frameon=False,
    )
    return fig


@dataclass(frozen=True)
class LocusPanel:
    """One panel of :func:`offset_locus_figure`.

    Attributes
    ----------
    title : str
    inertia_ratio : ndarray, shape=(n,)
        ``κ = I/(mR²)`` grid.
    offset_angle : ndarray, shape=(m,)
        ``α`` grid, rad.
    speed_ratio : ndarray, shape=(m, n)
        ``|v⁺|/|v⁻|`` over the grid (the background colour).
    locus : OffsetLocus
        Branches over ``inertia_ratio`` (rad).
    locus_label : str
        Legend entry of the branches where ``locus.exists``.
    beyond_label : str
        Legend entry of ``α = 90°`` where the branches have merged or do not exist.
    markers : sequence of (float, str)
        ``κ`` values to mark with a labelled vertical line (e.g. disk, ring).
    """

    title: str
    inertia_ratio: FloatArray
    offset_angle: FloatArray
    speed_ratio: FloatArray
    locus: OffsetLocus
    locus_label: str
    beyond_label: str
    markers: Sequence[tuple[float, str]] = field(default_factory=tuple)


def offset_locus_figure(
    panels: Sequence[LocusPanel], *, letters: str = "cf", fig: Figure | None = None
) -> Figure:
    """Loci of maximal deceleration and of deadspin against ``I/(mR²)`` (fig. 5.7 c, f).

    The background is the speed ratio over (``κ``, ``α``); the branches ``sin²α = κ`` (eq. 5.10)
    are drawn on top, solid while they exist and dashed at ``α = 90°`` beyond their merge point.

    Parameters
    ----------
    panels : sequence of LocusPanel
    letters : str
        Panel letters.
    fig : Figure, optional
        Draw on this figure (default: a new one).

    Returns
    -------
    Figure
    """
    if not panels:
        raise InvalidParameterError("offset_locus_figure needs at least one panel")
    fig = new_figure(fig, (5.6 * len(panels) + 0.8, 4.6))
    axes = fig.subplots(1, len(panels), squeeze=False)[0]
    norm = Normalize(vmin=0.0, vmax=1.0)
    mesh = None
    for j, panel in enumerate(panels):
        ax = axes[j]
        kappa = np.asarray(panel.inertia_ratio, dtype=float)
        alpha = np.degrees(np.asarray(panel.offset_angle, dtype=float))
        mesh = ax.pcolormesh(
            kappa, alpha, panel.speed_ratio, cmap="viridis", norm=norm, shading="gouraud"
        )
        loc = panel.locus
        k = np.asarray(loc.inertia_ratio, dtype=float)
        exists = np.asarray(loc.exists, dtype=bool)
        lower = np.degrees(np.asarray(loc.lower, dtype=float))
        upper = np.degrees(np.asarray(loc.upper, dtype=float))
        below = exists & (lower < 90.0 - 1e-9)
        # the branches, up to and including their merge point at 90°
        branch_mask = below | np.concatenate([[False], below[:-1]])
        for branch, label in ((lower, panel.locus_label), (upper, None)):
            ax.plot(k[branch_mask], branch[branch_mask], color="w", lw=3.6, zorder=3)
            ax.plot(k[branch_mask], branch[branch_mask], color="C3", lw=2.0, zorder=4, label=label)
        merged = ~below
        if np.any(merged):
            ax.plot(
                k[merged],
                np.full(int(np.sum(merged)), 90.0),
                color="C1",
                lw=2.2,
                ls="--",
                zorder=4,
                label=panel.beyond_label,
            )
        for value, text in panel.markers:
            ax.axvline(value, color="w", lw=1.0, ls=":", zorder=2)
            ax.text(
                value,
                178.0,
                f" {text}",
                color="w",
                fontsize=8,
                va="top",
                ha="left",
                rotation=90,
            )
        panel_title(ax, letters[j] if j < len(letters) else chr(97 + j), panel.title)
        ax.set_xlabel("inertia ratio I/(mR²) (–)")
        ax.set_ylabel("offset angle α (deg)")
        ax.set_yticks(np.arange(0.0, 181.0, 45.0))
        ax.set_xlim(float(kappa[0]), float(kappa[-1]))
        ax.set_ylim(float(alpha[0]), float(alpha[-1]))
        ax.legend(fontsize=8, loc="lower right", framealpha=0.9)
    if mesh is not None:
        fig.colorbar(mesh, ax=list(axes), label="translational speed ratio |v⁺|/|v⁻| (–)")
    return fig


def bounce_hodograph_figure(
    curves: Sequence[tuple[str, BounceSweep, BounceSweep | None]],
    *,
    title: str,
    fig: Figure | None = None,
) -> Figure:
    """Post-bounce velocities reachable by moving the attachment point (world frame).

    For each tether angle the tip of the post-impact centre-of-mass velocity traces a segment
    parallel to the tether as ``α`` sweeps ``[0°, 90°]`` (colour): ``v_θ`` is fixed and only
    ``v_r`` changes. Without pre-impact spin, ``α``, ``−α`` and ``180° − α`` give the same
    translation. The pre-impact velocity is ``+y`` (black arrow).

    Parameters
    ----------
    curves : sequence of (label, sweep, other)
        ``sweep`` is a 1-D sweep over ``α`` (coloured segment); ``other`` (optional) a second
        puck at the same tether angle whose ``α = 90°`` end is marked (e.g. the ring).
    title : str
    fig : Figure, optional
        Draw on this figure (default: a new one).

    Returns
    -------
    Figure
    """
    if not curves:
        raise InvalidParameterError("bounce_hodograph_figure needs at least one curve")
    fig = new_figure(fig, (7.4, 6.2))
    ax = fig.subplots()
    norm = Normalize(vmin=0.0, vmax=90.0)
    t = np.linspace(0.0, 2.0 * math.pi, 200)
    ax.plot(np.cos(t), np.sin(t), color="0.7", lw=0.8, ls="--", label="|v⁺| = |v⁻|")
    ax.annotate(
        "",
        xy=(0.0, 1.0),
        xytext=(0.0, 0.0),
        arrowprops={"arrowstyle": "-|>", "color": "k", "lw": 1.2},
    )
    ax.text(0.03, 1.03, "pre-impact v⁻", fontsize=8)

    def tips(sw: BounceSweep) -> tuple[FloatArray, FloatArray, FloatArray]:
        psi = float(np.ravel(sw.tether_angle)[0])
        r_hat, t_hat = world_basis(psi)
        alpha = np.degrees(np.ravel(sw.offset_angle))
        keep = (alpha >= -1e-9) & (alpha <= 90.0 + 1e-9)
        order = np.argsort(alpha[keep])
        s = np.ravel(sw.speed)[keep][order]
        vr = np.ravel(sw.v_r)[keep][order] / s
        vt = np.ravel(sw.v_theta)[keep][order] / s
        return (
            vr * r_hat[0] + vt * t_hat[0],
            vr * r_hat[1] + vt * t_hat[1],
            alpha[keep][order],
        )

    lc = None
    for label, sw, other in curves:
        vx, vy, a = tips(sw)
        lc = colored_line(ax, vx, vy, a, norm, "viridis", linewidths=3.0)
        ax.plot(vx[0], vy[0], "*", color="k", ms=10, zorder=5)
        ax.annotate(
            label,
            xy=(vx[0], vy[0]),
            xytext=(-8, 0),
            textcoords="offset points",
            ha="right",
            va="center",
            fontsize=8,
        )
        if other is not None:
            ox, oy, _ = tips(other)
            ax.plot(ox[-1], oy[-1], "D", color="C3", mfc="w", ms=6, mew=1.4, zorder=6)
    ax.plot([], [], "*", color="k", ms=10, label="α = 0: mirror reflection")
    if any(other is not None for _, _, other in curves):
        ax.plot([], [], "D", color="C3", mfc="w", ms=6, mew=1.4, label="ring at α = 90° (its end)")
    ax.set_aspect("equal")
    ax.set_xlim(-1.45, 1.15)
    ax.set_ylim(-1.15, 1.2)
    ax.set_xlabel("post-impact v_x / |v⁻| (–)")
    ax.set_ylabel("post-impact v_y / |v⁻| (–)")
    ax.grid(alpha=0.3)
    ax.set_title(title, loc="left", fontsize=10)
    ax.legend(fontsize=8, loc="lower right", framealpha=0.9)
    if lc is not None:
        fig.colorbar(lc, ax=ax, label="offset angle α (deg)", ticks=np.arange(0, 91, 15))
    return fig


_SWEEP_LABELS = {
    "offset": "offset angle α (deg)",
    "tether-angle": "tether angle ψ (deg)",
    "inertia-ratio": "I / (m R²)",
}


def sweep_figure(scan: BounceScan, *, fig: Figure | None = None) -> Figure:
    """Bounce direction, speed ratio and spin-energy share against the swept quantity.

    The figure of ``geomotion bounce-sweep --plot``.

    Parameters
    ----------
    scan : BounceScan
        A sweep over one quantity (:func:`geomotion.impact.bounce_scan`).
    fig : Figure, optional
        Draw on this figure (default: a new one, 11 × 3.8 in).

    Returns
    -------
    Figure
    """
    sweep = scan.sweep
    label = _SWEEP_LABELS[scan.vary]
    x = scan.axis_values
    fig = new_figure(fig, (11, 3.8))
    axes = fig.subplots(1, 3, sharex=True)
    series = [
        (np.ravel(np.degrees(sweep.bounce_direction)), "bounce direction (deg)"),
        (np.ravel(sweep.speed_ratio), "speed ratio |v⁺|/|v⁻|"),
        (np.ravel(sweep.rotational_energy_fraction), "spin share of kinetic energy"),
    ]
    for ax, (y, name) in zip(axes, series, strict=True):
        ax.plot(x, y, color="tab:blue", lw=1.5)
        ax.set(xlabel=label, ylabel=name)
        ax.grid(alpha=0.3)
    fig.suptitle(f"impulse-model bounces over {scan.vary} ({x.size} points)", fontsize=11)
    return fig
