"""Figures of the tethered-projectile studies of chapter 5 (figs. 5.5, 5.7, 5.9–5.12, 5.14–5.16).

Every function returns a complete :class:`~matplotlib.figure.Figure` built from the results of
:mod:`geomotion.impact`; nothing is shown or saved. Angles are drawn in degrees (axis labels say
"deg"), velocities in m/s, spins in rad/s. Frame conventions are those of
:mod:`geomotion.impact.puck`: the tether angle ``ψ`` is the pre-impact velocity's direction from
the tether direction ``r̂`` (``ψ = 0`` is the inline tether, ``ψ = 45°`` the dissertation's
45° tether) and the offset ``α`` is the attachment→centre direction from ``r̂``. World-frame
pictures put the pre-impact velocity along ``+y`` (fig. 5.3), so the tether direction is at the
world angle ``β = 90° − ψ``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from matplotlib import colormaps
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.impact import (
    BounceResult,
    BounceSweep,
    ConvergenceStudy,
    EnergyEllipse,
    HybridResult,
    OffsetLocus,
    RestitutionFrame,
    TetherErrorStudy,
    to_normalized,
)

__all__ = [
    "OffsetMark",
    "SweepPanel",
    "LocusPanel",
    "EllipseCase",
    "RestitutionSeries",
    "DeflectionCurve",
    "offset_sweep_figure",
    "offset_locus_figure",
    "bounce_hodograph_figure",
    "energy_ellipse_figure",
    "convergence_figure",
    "hybrid_trajectory_figure",
    "restitution_figure",
    "tether_error_figure",
    "experiment_comparison_figure",
]


_DEG_TICKS = np.arange(-180.0, 181.0, 45.0)


# --- small helpers -----------------------------------------------------------------------------


def _title(ax: Axes, letter: str, text: str) -> None:
    ax.set_title(f"({letter}) {text}", loc="left", fontsize=10)


def _break_jumps(x: FloatArray, y: FloatArray, jump: float) -> tuple[FloatArray, FloatArray]:
    """Insert NaNs where ``y`` jumps by more than ``jump`` so a line is not drawn across."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    cut = np.nonzero(np.abs(np.diff(y)) > jump)[0] + 1
    return np.insert(x, cut, np.nan), np.insert(y, cut, np.nan)


def _world_basis(tether_angle: float) -> tuple[FloatArray, FloatArray]:
    """World ``r̂`` and ``θ̂`` for a pre-impact velocity along ``+y`` (fig. 5.3)."""
    beta = 0.5 * math.pi - tether_angle
    r_hat = np.array([math.cos(beta), math.sin(beta)])
    return r_hat, np.array([-r_hat[1], r_hat[0]])


def _colored_line(
    ax: Axes, x: FloatArray, y: FloatArray, c: FloatArray, norm: Normalize, cmap: str, **kw: object
) -> LineCollection:
    pts = np.column_stack([x, y])
    segs = np.stack([pts[:-1], pts[1:]], axis=1)
    lc = LineCollection(list(segs), cmap=cmap, norm=norm, **kw)  # type: ignore[arg-type]
    lc.set_array(0.5 * (c[:-1] + c[1:]))
    ax.add_collection(lc)
    return lc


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


def offset_sweep_figure(panels: Sequence[SweepPanel], *, letters: str = "ab") -> Figure:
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

    Returns
    -------
    Figure
    """
    if not panels:
        raise InvalidParameterError("offset_sweep_figure needs at least one panel")
    n = len(panels)
    fig = Figure(figsize=(5.4 * n, 6.6), layout="constrained")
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
        xs, ys = _break_jumps(alpha, d, 90.0)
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
        _title(ax_top, letter_top, panel.title)
        ax_top.set_ylabel("bounce direction (deg)")
        lo = min(float(np.nanmin(d)) if np.any(np.isfinite(d)) else 0.0, 0.0)
        hi = float(np.nanmax(d)) if np.any(np.isfinite(d)) else 180.0
        pad = 0.06 * max(hi - lo, 10.0)
        ax_top.set_ylim(lo - pad, hi + pad)
        ax_bot.set_ylabel("ratio (–)")
        ax_bot.set_ylim(-1.08, 1.08)
        ax_bot.set_xlabel("offset angle α (deg)")
        ax_bot.set_xticks(_DEG_TICKS)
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


def offset_locus_figure(panels: Sequence[LocusPanel], *, letters: str = "cf") -> Figure:
    """Loci of maximal deceleration and of deadspin against ``I/(mR²)`` (fig. 5.7 c, f).

    The background is the speed ratio over (``κ``, ``α``); the branches ``sin²α = κ`` (eq. 5.10)
    are drawn on top, solid while they exist and dashed at ``α = 90°`` beyond their merge point.

    Parameters
    ----------
    panels : sequence of LocusPanel
    letters : str
        Panel letters.

    Returns
    -------
    Figure
    """
    if not panels:
        raise InvalidParameterError("offset_locus_figure needs at least one panel")
    fig = Figure(figsize=(5.6 * len(panels) + 0.8, 4.6), layout="constrained")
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
        _title(ax, letters[j] if j < len(letters) else chr(97 + j), panel.title)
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
    curves: Sequence[tuple[str, BounceSweep, BounceSweep | None]], *, title: str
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

    Returns
    -------
    Figure
    """
    if not curves:
        raise InvalidParameterError("bounce_hodograph_figure needs at least one curve")
    fig = Figure(figsize=(7.4, 6.2), layout="constrained")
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
        r_hat, t_hat = _world_basis(psi)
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
        lc = _colored_line(ax, vx, vy, a, norm, "viridis", linewidths=3.0)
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


# --- figs. 5.9–5.11: energy ellipses -----------------------------------------------------------


@dataclass(frozen=True)
class EllipseCase:
    """A pre-/post-impact pair in the ``(v_r, φ̇)`` plane and the ellipse of the post state.

    Attributes
    ----------
    label : str
    before, after : tuple of float
        ``(v_r, φ̇)`` in m/s and rad/s.
    ellipse_before, ellipse_after : EnergyEllipse
        Ellipses through the pre-impact state and of the post-impact energy.
    color : str
    """

    label: str
    before: tuple[float, float]
    after: tuple[float, float]
    ellipse_before: EnergyEllipse
    ellipse_after: EnergyEllipse
    color: str = "C3"


def _ellipse(ax: Axes, ellipse: EnergyEllipse, **kw: object) -> None:
    pts = ellipse.outline(240)
    ax.plot(pts[:, 0], pts[:, 1], **kw)  # type: ignore[arg-type]


def _chord(ax: Axes, case: EllipseCase, slope: float, *, extend: float = 0.25) -> None:
    (x0, y0), (x1, y1) = case.before, case.after
    lo, hi = min(x0, x1) - extend, max(x0, x1) + extend
    xs = np.array([lo, hi])
    ax.plot(xs, y0 + slope * (xs - x0), color=case.color, lw=0.9, alpha=0.6)
    ax.annotate(
        "",
        xy=(x1, y1),
        xytext=(x0, y0),
        arrowprops={"arrowstyle": "-|>", "color": case.color, "lw": 1.6, "shrinkA": 3},
    )
    ax.plot(x0, y0, "o", color=case.color, mfc="w", ms=7, zorder=5)
    ax.plot(x1, y1, "o", color=case.color, ms=7, zorder=5)


def _ellipse_axes(ax: Axes, slope: float, limit: tuple[float, float]) -> None:
    ax.axhline(0.0, color="0.75", lw=0.6, zorder=0)
    ax.axvline(0.0, color="0.75", lw=0.6, zorder=0)
    xs = np.array([-limit[0], limit[0]])
    ax.plot(xs, slope * xs, color="C0", lw=1.4, ls="--", label="line of action (eq. 5.13)")
    ax.set_xlim(-limit[0], limit[0])
    ax.set_ylim(-limit[1], limit[1])
    ax.set_xlabel("velocity along the tether v_r (m/s)")
    ax.set_ylabel("spin φ̇ (rad/s)")
    ax.grid(alpha=0.3)


def energy_ellipse_figure(
    elastic: EllipseCase,
    dissipative: Sequence[tuple[float, EllipseCase]],
    spinning: Sequence[EllipseCase],
    *,
    slope: float,
    frame: RestitutionFrame,
    geometry: str,
) -> Figure:
    """The energy-ellipse construction (figs. 5.9–5.11) and its normalised form (fig. 5.10).

    (a) elastic: the post-impact state is the second intersection of the line through the
    pre-impact state, parallel to the line of action, with the energy ellipse; (b) with
    restitution ``e`` it lies on the smaller ellipse of post-impact energy (blue arrows: the
    restitution coordinates ``q̇₁`` along the line of action and ``q̇₂`` mass-orthogonal to it);
    (c) pre-impact spin only moves the start point; (d) in the normalised (Tissot) coordinates
    ``w = T⁻¹ Ĵ⁻¹ (v_r, φ̇)`` the ellipses are circles ``|w|² = 2 KE_rφ`` and the line of action
    is horizontal: restitution maps ``w₁ → −e w₁``.

    Parameters
    ----------
    elastic : EllipseCase
    dissipative : sequence of (float, EllipseCase)
        ``(e, case)`` pairs from one pre-impact state.
    spinning : sequence of EllipseCase
        Elastic cases with pre-impact spin.
    slope : float
        ``tan γ`` of the line of action, (rad/s)/(m/s).
    frame : RestitutionFrame
        The coordinate change of the geometry (eqs. 5.16–5.29).
    geometry : str
        Text describing the tether geometry, for the titles.

    Returns
    -------
    Figure
    """
    fig = Figure(figsize=(11.5, 10.0), layout="constrained")
    axes = fig.subplots(2, 2)
    spin_scale = float(np.asarray(elastic.ellipse_before.semi_axis_spin))
    vel_scale = float(np.asarray(elastic.ellipse_before.semi_axis_velocity))
    limit = (1.3 * vel_scale, 1.3 * spin_scale)

    ax = axes[0, 0]
    _ellipse_axes(ax, slope, limit)
    _ellipse(ax, elastic.ellipse_before, color="k", lw=1.6, label="energy ellipse (eqs. 5.11–5.12)")
    _chord(ax, elastic, slope)
    (x0, y0), (x1, y1) = elastic.before, elastic.after
    ax.annotate(
        f"before ({x0:.2f} m/s, {y0:.2f} rad/s)",
        xy=(x0, y0),
        xytext=(-10, -22),
        textcoords="offset points",
        ha="right",
        fontsize=8,
    )
    ax.annotate(
        f"after ({x1:.2f} m/s, {y1:.2f} rad/s)",
        xy=(x1, y1),
        xytext=(10, 4),
        textcoords="offset points",
        fontsize=8,
    )
    ax.plot([], [], "o", color="k", mfc="w", label="pre-impact state")
    ax.plot([], [], "o", color="k", label="post-impact state")
    ax.legend(fontsize=8, loc="lower left", framealpha=0.9)
    _title(ax, "a", f"elastic bounce (fig. 5.9), {geometry}")

    ax = axes[0, 1]
    _ellipse_axes(ax, slope, limit)
    styles = ("-", "--", "-.", ":")
    for i, (e, case) in enumerate(dissipative):
        _ellipse(
            ax,
            case.ellipse_after,
            color=case.color,
            lw=1.5,
            ls=styles[i % len(styles)],
            label=f"post-impact energy, e = {e:g}",
        )
        _chord(ax, case, slope)
    ax.text(
        0.02,
        0.98,
        "post-impact (v_r⁺ m/s, φ̇⁺ rad/s)\n"
        + "\n".join(f"e = {e:g}: ({c.after[0]:.3f}, {c.after[1]:.2f})" for e, c in dissipative),
        transform=ax.transAxes,
        va="top",
        fontsize=8,
        bbox={"boxstyle": "round", "fc": "w", "ec": "0.7", "alpha": 0.9},
    )
    jac = np.asarray(frame.jacobian, dtype=float)
    for col, name in ((0, "q̇₁"), (1, "q̇₂ (unchanged)")):
        d = jac[:, col]
        scale = 0.55 / math.hypot(d[0] / limit[0], d[1] / limit[1])
        ax.annotate(
            "",
            xy=(scale * d[0], scale * d[1]),
            xytext=(0.0, 0.0),
            arrowprops={"arrowstyle": "-|>", "color": "C0", "lw": 2.0},
        )
        ax.annotate(
            name,
            xy=(scale * d[0], scale * d[1]),
            xytext=(4, 0),
            textcoords="offset points",
            color="C0",
            fontsize=8,
        )
    ax.legend(fontsize=8, loc="lower left", framealpha=0.9)
    _title(ax, "b", "restitution: family of ellipses (fig. 5.11)")

    ax = axes[1, 0]
    _ellipse_axes(ax, slope, limit)
    for case in spinning:
        _ellipse(ax, case.ellipse_before, color=case.color, lw=1.2, label=case.label)
        _chord(ax, case, slope)
    ax.legend(fontsize=8, loc="lower left", framealpha=0.9)
    _title(ax, "c", "elastic bounces with pre-impact spin (§5.9, point 4)")

    ax = axes[1, 1]
    t = np.linspace(0.0, 2.0 * math.pi, 240)
    w_before = to_normalized(elastic.before[0], elastic.before[1], frame)
    radius0 = float(np.hypot(w_before[0], w_before[1]))
    for i, (e, case) in enumerate(dissipative):
        r = math.sqrt(2.0 * float(np.asarray(case.ellipse_after.energy)))
        ax.plot(
            r * np.cos(t),
            r * np.sin(t),
            color=case.color,
            lw=1.5,
            ls=styles[i % len(styles)],
            label=f"post-impact energy, e = {e:g}",
        )
        wb = to_normalized(case.before[0], case.before[1], frame)
        wa = to_normalized(case.after[0], case.after[1], frame)
        ax.annotate(
            "",
            xy=(float(wa[0]), float(wa[1])),
            xytext=(float(wb[0]), float(wb[1])),
            arrowprops={"arrowstyle": "-|>", "color": case.color, "lw": 1.4, "shrinkA": 3},
        )
        ax.plot(float(wa[0]), float(wa[1]), "o", color=case.color, ms=7, zorder=5)
    ax.plot(float(w_before[0]), float(w_before[1]), "o", color="k", mfc="w", ms=7, zorder=6)
    ax.annotate(
        "pre-impact w⁻",
        xy=(float(w_before[0]), float(w_before[1])),
        xytext=(6, 8),
        textcoords="offset points",
        fontsize=8,
    )
    ax.text(
        0.02,
        0.98,
        "impulse: w₁ → −e w₁, w₂ unchanged\ncircles: ½|w|² = KE (v_r, φ̇ part)",
        transform=ax.transAxes,
        va="top",
        fontsize=8,
        bbox={"boxstyle": "round", "fc": "w", "ec": "0.7", "alpha": 0.9},
    )
    ax.axhline(float(w_before[1]), color="C0", lw=1.4, ls="--", label="line of action (w₁ only)")
    ax.axhline(0.0, color="0.75", lw=0.6, zorder=0)
    ax.axvline(0.0, color="0.75", lw=0.6, zorder=0)
    ax.set_aspect("equal")
    lim = 1.3 * radius0
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_xlabel("normalised w₁ (√J = kg^½·m/s)")
    ax.set_ylabel("normalised w₂ (√J = kg^½·m/s)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower left", framealpha=0.9)
    _title(ax, "d", "normalised (Tissot) coordinates (fig. 5.10)")
    return fig


# --- fig. 5.5: convergence ---------------------------------------------------------------------


def convergence_figure(
    studies: Sequence[tuple[str, ConvergenceStudy]],
    *,
    converged_rho: float = 100.0,
    experiment_rho: float = 850.0,
) -> Figure:
    """Full spring-tether bounce direction against ``ρ`` and its error (fig. 5.5).

    Parameters
    ----------
    studies : sequence of (label, ConvergenceStudy)
    converged_rho, experiment_rho : float
        ``ρ`` values to mark (the dissertation's "converged for ρ > 100" and the experiment's
        ``ρ > 850``).

    Returns
    -------
    Figure
    """
    if not studies:
        raise InvalidParameterError("convergence_figure needs at least one study")
    fig = Figure(figsize=(11.5, 4.6), layout="constrained")
    ax_dir, ax_err = fig.subplots(1, 2)
    rho_all = np.concatenate([np.asarray(s.rho) for _, s in studies])
    for i, (label, st) in enumerate(studies):
        colour = f"C{i}"
        ax_dir.semilogx(
            st.rho, np.degrees(st.direction_full), "o-", color=colour, ms=3.5, lw=1.3, label=label
        )
        ax_dir.axhline(math.degrees(st.direction_impulse), color=colour, ls="--", lw=1.0)
        ax_err.loglog(
            st.rho, np.degrees(np.abs(st.error)), "o-", color=colour, ms=3.5, lw=1.3, label=label
        )
    ax_dir.plot([], [], "k--", lw=1.0, label="impulse model")
    rho_line = np.geomspace(float(np.min(rho_all)), float(np.max(rho_all)), 50)
    ax_err.loglog(rho_line, np.degrees(math.pi / rho_line), "k:", lw=1.6, label="π/ρ reference")
    for ax in (ax_dir, ax_err):
        ax.axvline(converged_rho, color="0.4", lw=0.9, ls="-.")
        ax.axvline(experiment_rho, color="C2", lw=0.9, ls="-.")
        ax.set_xlabel("ρ = √(k/m)·L₀/v_θ (–)")
        ax.grid(alpha=0.3, which="both")
    ax_dir.text(converged_rho, 0.95, " ρ = 100", transform=ax_dir.get_xaxis_transform(), fontsize=8)
    ax_dir.text(
        experiment_rho,
        0.88,
        " experiment ρ > 850",
        transform=ax_dir.get_xaxis_transform(),
        fontsize=8,
        color="C2",
    )
    ax_dir.set_ylabel("bounce direction (deg)")
    ax_err.set_ylabel("|full − impulse| bounce direction (deg)")
    _title(ax_dir, "a", "post-bounce direction, 45° tether (fig. 5.5)")
    _title(ax_err, "b", "convergence to the impulse model")
    ax_dir.legend(fontsize=8, loc="center right")
    ax_err.legend(fontsize=8, loc="lower left")
    return fig


# --- a sample hybrid trajectory ----------------------------------------------------------------


def _attachment(states: FloatArray, ell: float) -> FloatArray:
    return np.column_stack(
        [states[:, 0] + ell * np.cos(states[:, 2]), states[:, 1] + ell * np.sin(states[:, 2])]
    )


def _free_flight(
    state: FloatArray, ell: float, length: float, duration: float, samples: int = 400
) -> tuple[FloatArray, FloatArray, float | None]:
    """Free flight from ``state``; cut where the attachment point reaches ``length`` again."""
    t = np.linspace(0.0, duration, samples)
    st = np.tile(state, (samples, 1))
    st[:, 0] += state[3] * t
    st[:, 1] += state[4] * t
    st[:, 2] += state[5] * t
    dist = np.linalg.norm(_attachment(st, ell), axis=1)
    over = np.nonzero((dist > length) & (t > 1e-9))[0]
    # skip the first few samples where the tether is still at (numerically) its length
    over = over[over > 2]
    if over.size:
        stop = int(over[0])
        return t[: stop + 1], st[: stop + 1], float(t[stop])
    return t, st, None


def _puck_outline(ax: Axes, state: FloatArray, radius: float, ell: float, **kw: object) -> None:
    ax.add_patch(Circle((state[0], state[1]), radius, fill=False, **kw))  # type: ignore[arg-type]
    ax.plot(
        [state[0], state[0] + ell * math.cos(state[2])],
        [state[1], state[1] + ell * math.sin(state[2])],
        color=str(kw.get("edgecolor", kw.get("color", "k"))),
        lw=0.8,
    )


def hybrid_trajectory_figure(
    run: HybridResult,
    *,
    post_time: float,
    title: str,
    impulse: BounceResult | None = None,
    snapshots: int = 5,
) -> Figure:
    """A full hybrid bounce: the puck's path, the stretch and tension, and the velocities.

    Parameters
    ----------
    run : HybridResult
        A run with at least one bounce, started before the slack→taut transition.
    post_time : float
        Free flight drawn after the bounce, s (cut where the attachment point would reach the
        tether length again — the next bounce would start there).
    title : str
        Geometry description for the panel titles.
    impulse : BounceResult, optional
        The impulse-model bounce of the same geometry, drawn as dashed post-impact levels.
    snapshots : int
        Puck outlines drawn during the taut phase.

    Returns
    -------
    Figure
    """
    if not run.bounces:
        raise InvalidParameterError("hybrid_trajectory_figure needs a run with a bounce")
    rec = run.first_bounce
    puck, tether = run.puck, run.tether
    ell, length, radius = puck.attachment_radius, tether.length, puck.radius
    states = np.asarray(run.states, dtype=float)
    phase = np.asarray(run.phase)
    t = np.asarray(run.t, dtype=float)
    taut = phase == 1
    _, post, t_next = _free_flight(rec.state_slack, ell, length, post_time)
    att = _attachment(states, ell)
    att_post = _attachment(post, ell)

    fig = Figure(figsize=(11.5, 9.6), layout="constrained")
    axes = fig.subplots(2, 2)
    ax_world, ax_zoom = axes[0, 0], axes[0, 1]
    ax_time, ax_vel = axes[1, 0], axes[1, 1]
    for ax in (ax_world, ax_zoom):
        ax.plot(states[~taut, 0], states[~taut, 1], color="0.35", lw=1.4, label="centre, slack")
        ax.plot(states[taut, 0], states[taut, 1], color="C3", lw=2.6, label="centre, taut")
        ax.plot(post[:, 0], post[:, 1], color="0.35", lw=1.4, ls="--", label="centre, after")
        ax.plot(att[:, 0], att[:, 1], color="C0", lw=0.9, label="attachment point")
        ax.plot(att_post[:, 0], att_post[:, 1], color="C0", lw=0.9, ls="--")
        for st, colour in ((rec.state_taut, "C2"), (rec.state_slack, "C1")):
            a = _attachment(st[None, :], ell)[0]
            ax.plot([0.0, a[0]], [0.0, a[1]], color=colour, lw=1.0)
        tt = np.linspace(0.0, 2.0 * math.pi, 720)
        ax.plot(length * np.cos(tt), length * np.sin(tt), color="0.6", lw=0.7, ls=":")
        ax.plot(0.0, 0.0, "k^", ms=8)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.grid(alpha=0.3)
    ax_world.plot([], [], color="C2", lw=1.0, label="tether at slack→taut")
    ax_world.plot([], [], color="C1", lw=1.0, label="tether at taut→slack")
    ax_world.plot([], [], "k^", ms=8, label="anchor")
    ax_world.plot([], [], color="0.6", lw=0.7, ls=":", label="|attachment| = L₀ (taut)")
    _puck_outline(ax_world, rec.state_taut, radius, ell, edgecolor="C2", lw=1.2)
    _puck_outline(ax_world, rec.state_slack, radius, ell, edgecolor="C1", lw=1.2)
    pts = np.vstack([states[:, :2], post[:, :2], [[0.0, 0.0]]])
    lo, hi = pts.min(axis=0) - 2 * radius, pts.max(axis=0) + 2 * radius
    ax_world.set_xlim(lo[0], hi[0])
    ax_world.set_ylim(lo[1], hi[1])
    ax_world.legend(fontsize=7, loc="upper left", framealpha=0.9)
    _title(ax_world, "a", f"path in the plane: {title}")

    c = np.asarray(rec.state_taut[:2])
    span = 3.0 * radius
    taut_idx = np.nonzero(taut)[0]
    pick = np.linspace(taut_idx[0], taut_idx[-1], snapshots).round().astype(int)[1:-1]
    for idx in pick:
        _puck_outline(ax_zoom, states[idx], radius, ell, edgecolor="0.55", lw=0.8)
    _puck_outline(ax_zoom, rec.state_taut, radius, ell, edgecolor="C2", lw=1.5)
    _puck_outline(ax_zoom, rec.state_slack, radius, ell, edgecolor="C1", lw=1.5)
    ax_zoom.set_xlim(c[0] - span, c[0] + span)
    ax_zoom.set_ylim(c[1] - span, c[1] + span)
    ax_zoom.plot([], [], color="C2", lw=1.5, label="puck at slack→taut")
    ax_zoom.plot([], [], color="C1", lw=1.5, label="puck at taut→slack")
    ax_zoom.plot([], [], color="0.55", lw=0.8, label="puck during the stretch")
    if t_next is not None:
        ax_zoom.plot(post[-1, 0], post[-1, 1], "x", color="k", ms=8, label="next contact")
    ax_zoom.legend(fontsize=7, loc="lower left", framealpha=0.9)
    _title(ax_zoom, "b", "zoom on the contact (line: centre → attachment)")

    st = states[taut]
    ts = t[taut]
    a = _attachment(st, ell)
    vel = np.column_stack(
        [st[:, 3] - st[:, 5] * ell * np.sin(st[:, 2]), st[:, 4] + st[:, 5] * ell * np.cos(st[:, 2])]
    )
    dist = np.linalg.norm(a, axis=1)
    ldot = np.sum(a * vel, axis=1) / dist
    stretch = dist - length
    tension = np.maximum(tether.stiffness * stretch + rec.damping * ldot, 0.0)
    t_ms = 1e3 * (ts - rec.t_taut)
    ax_time.plot(t_ms, 1e3 * stretch, "o-", color="C0", ms=3, lw=1.6, label="stretch L − L₀")
    ax_time.set_xlabel("time since slack→taut (ms)")
    ax_time.set_ylabel("stretch L − L₀ (mm)", color="C0")
    ax_time.grid(alpha=0.3)
    ax_t2 = ax_time.twinx()
    ax_t2.plot(t_ms, tension, "s", color="C3", ms=3, mfc="none", label="tension k(L−L₀) + cL̇")
    ax_t2.set_ylabel("tension (N)", color="C3")
    top = 1.08 * max(float(np.max(stretch)), 1e-12)
    ax_time.set_ylim(0.0, 1e3 * top)
    ax_t2.set_ylim(0.0, max(tether.stiffness * top, 1.08 * float(np.max(tension))))
    handles = ax_time.get_legend_handles_labels()[0] + ax_t2.get_legend_handles_labels()[0]
    ax_time.legend(handles=handles, fontsize=8, loc="lower center")
    _title(
        ax_time,
        "c",
        f"stretch and tension: contact {1e3 * rec.duration:.1f} ms, tether turns "
        f"{math.degrees(rec.tether_rotation):.2f}°",
    )

    ux, uy = math.cos(rec.tether_direction), math.sin(rec.tether_direction)
    pad = 0.15 * rec.duration
    t_full = np.concatenate([[ts[0] - pad], ts, [ts[-1] + pad]])
    st_full = np.vstack([rec.state_taut, st, rec.state_slack])
    vr = st_full[:, 3] * ux + st_full[:, 4] * uy
    vt = -st_full[:, 3] * uy + st_full[:, 4] * ux
    w = st_full[:, 5]
    tf = 1e3 * (t_full - rec.t_taut)
    ax_vel.plot(tf, vr, color="C0", lw=1.6, label="v_r (along the contact tether)")
    ax_vel.plot(tf, vt, color="C2", lw=1.6, label="v_θ (across it)")
    ax_vel.set_xlabel("time since slack→taut (ms)")
    ax_vel.set_ylabel("centre velocity (m/s)")
    ax_vel.grid(alpha=0.3)
    ax_w = ax_vel.twinx()
    ax_w.plot(tf, w, color="C3", lw=1.6, label="spin φ̇")
    ax_w.set_ylabel("spin φ̇ (rad/s)", color="C3")
    if impulse is not None:
        for value, colour, axis in (
            (impulse.v_r, "C0", ax_vel),
            (impulse.v_theta, "C2", ax_vel),
            (impulse.omega, "C3", ax_w),
        ):
            axis.axhline(value, color=colour, ls="--", lw=1.0)
        ax_vel.plot([], [], color="0.3", ls="--", lw=1.0, label="impulse-model post-impact")
    handles = ax_vel.get_legend_handles_labels()[0] + ax_w.get_legend_handles_labels()[0]
    ax_vel.legend(handles=handles, fontsize=8, loc="center right")
    _title(ax_vel, "d", "velocities through the contact")
    return fig


# --- eqs. 5.30–5.31 and fig. 5.12: restitution -------------------------------------------------


@dataclass(frozen=True)
class RestitutionSeries:
    """Realised against requested restitution for one way of setting the dashpot.

    Attributes
    ----------
    label : str
    requested : ndarray, shape=(n,)
    realised : ndarray, shape=(n,)
    style : str
        ``"line"`` (analytic curve) or ``"markers"`` (simulation).
    color : str
    """

    label: str
    requested: FloatArray
    realised: FloatArray
    style: str = "markers"
    color: str = "C0"


def restitution_figure(
    series: Sequence[RestitutionSeries],
    e_line: FloatArray,
    v_r_line: FloatArray,
    omega_line: FloatArray,
    e_sim: FloatArray,
    v_r_sim: FloatArray,
    omega_sim: FloatArray,
    *,
    geometry: str,
) -> Figure:
    """Spring–dashpot tether against the restitution model (eqs. 5.30–5.31, fig. 5.12).

    Parameters
    ----------
    series : sequence of RestitutionSeries
        Panel (a): realised ``e`` of the full model against the requested ``e``.
    e_line, v_r_line, omega_line : ndarray, shape=(n,)
        Panel (b): post-impact ``v_r`` (m/s) and ``φ̇`` (rad/s) of the energy-ellipse / impulse
        model over ``e``.
    e_sim, v_r_sim, omega_sim : ndarray, shape=(k,)
        The same from the full simulation.
    geometry : str
        Geometry of panel (b), for its title.

    Returns
    -------
    Figure
    """
    fig = Figure(figsize=(12.0, 5.8), layout="constrained")
    ax_e, ax_v = fig.subplots(1, 2)
    ax_e.plot([0, 1], [0, 1], color="0.6", lw=0.9, ls=":", label="realised = requested")
    markers = ("o", "s", "^", "D")
    k = 0
    for s in series:
        if s.style == "line":
            ax_e.plot(s.requested, s.realised, color=s.color, lw=1.4, label=s.label)
        else:
            ax_e.plot(
                s.requested,
                s.realised,
                markers[k % len(markers)],
                color=s.color,
                mfc="none",
                ms=7,
                mew=1.4,
                label=s.label,
            )
            k += 1
    ax_e.set_xlabel("requested coefficient of restitution e (–)")
    ax_e.set_ylabel("realised e = −L̇⁺/L̇⁻ of the spring tether (–)")
    ax_e.set_xlim(0.0, 1.02)
    ax_e.set_ylim(0.0, 1.02)
    ax_e.set_aspect("equal")
    ax_e.grid(alpha=0.3)
    ax_e.legend(fontsize=7.5, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncols=2)
    _title(ax_e, "a", "dashpot from eqs. 5.30–5.31: corrected vs as printed")

    ax_v.plot(e_line, v_r_line, color="C0", lw=1.6, label="v_r⁺, energy ellipse")
    ax_v.plot(e_sim, v_r_sim, "o", color="C0", mfc="none", ms=7, mew=1.4, label="v_r⁺, simulation")
    ax_v.set_xlabel("coefficient of restitution e (–)")
    ax_v.set_ylabel("post-impact v_r⁺ (m/s)", color="C0")
    ax_v.grid(alpha=0.3)
    ax_w = ax_v.twinx()
    ax_w.plot(e_line, omega_line, color="C3", lw=1.6, label="φ̇⁺, energy ellipse")
    ax_w.plot(e_sim, omega_sim, "s", color="C3", mfc="none", ms=7, mew=1.4, label="φ̇⁺, simulation")
    ax_w.set_ylabel("post-impact spin φ̇⁺ (rad/s)", color="C3")
    handles = ax_v.get_legend_handles_labels()[0] + ax_w.get_legend_handles_labels()[0]
    ax_v.legend(handles=handles, fontsize=8, loc="center right")
    _title(ax_v, "b", f"simulation vs energy ellipse (fig. 5.12), {geometry}")
    return fig


# --- fig. 5.14: non-ideal tether ---------------------------------------------------------------


def tether_error_figure(
    study: TetherErrorStudy,
    printed: TetherErrorStudy | None = None,
    *,
    duration_index: int | None = None,
) -> Figure:
    """Position error of a stretching tether against its Lie-bracket estimate (fig. 5.14).

    (a) tangential error against the impact duration (log–log) for each tether angle: simulation
    (markers) and estimate (lines; dotted: eq. 5.33 as printed, half the size); (b) radial and
    tangential error against the tether angle at one duration, with the radial curvature term
    ``−(v_θ T)²/(2 L₀)`` the bracket omits; (c) total relative discrepancy
    ``|error − estimate| / |error|``; (d) the same for the tangential component only.

    Parameters
    ----------
    study : TetherErrorStudy
    printed : TetherErrorStudy, optional
        The same grid with ``tangential_field="constant"`` (eq. 5.33 as printed).
    duration_index : int, optional
        Column of panel (b); defaults to the middle duration.

    Returns
    -------
    Figure
    """
    psi = np.degrees(np.asarray(study.tether_angle, dtype=float))
    durations = np.asarray(study.duration, dtype=float)
    nominal = 1e3 * np.asarray(study.nominal_duration, dtype=float)
    err = np.asarray(study.error, dtype=float)
    est = np.asarray(study.estimate, dtype=float)
    fig = Figure(figsize=(11.5, 9.0), layout="constrained")
    axes = fig.subplots(2, 2)
    ax = axes[0, 0]
    norm = Normalize(vmin=float(psi.min()), vmax=float(psi.max()))
    cmap = colormaps["plasma"]
    for i, angle in enumerate(psi):
        colour = cmap(0.85 * norm(angle))
        t_ms = 1e3 * durations[i]
        ax.loglog(t_ms, 1e3 * np.abs(err[i, :, 1]), "o", color=colour, ms=5, mfc="none")
        ax.loglog(
            t_ms, 1e3 * np.abs(est[i, :, 1]), "-", color=colour, lw=1.3, label=f"ψ = {angle:.0f}°"
        )
        if printed is not None:
            ax.loglog(
                t_ms,
                1e3 * np.abs(np.asarray(printed.estimate)[i, :, 1]),
                ":",
                color=colour,
                lw=1.1,
            )
    ax.plot([], [], "o", color="0.3", mfc="none", label="full simulation")
    ax.plot([], [], "-", color="0.3", label="Lie-bracket estimate")
    if printed is not None:
        ax.plot([], [], ":", color="0.3", label="eq. 5.33 as printed")
    ax.set_xlabel("impact (stretch) duration T (ms)")
    ax.set_ylabel("|tangential error| (mm)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, ncols=2, loc="lower right")
    _title(ax, "a", "tangential error vs impact duration")

    ax = axes[0, 1]
    j = durations.shape[1] // 2 if duration_index is None else int(duration_index)
    t_j = durations[:, j]
    v_theta = study.speed * np.sin(np.radians(psi))
    curvature = -((v_theta * t_j) ** 2) / (2.0 * study.length)
    ax.plot(
        psi, 1e3 * err[:, j, 1], "o", color="C0", mfc="none", ms=6, label="tangential, simulation"
    )
    ax.plot(psi, 1e3 * est[:, j, 1], "-", color="C0", lw=1.5, label="tangential, Lie bracket")
    ax.plot(psi, 1e3 * err[:, j, 0], "s", color="C3", mfc="none", ms=6, label="radial, simulation")
    ax.plot(psi, 1e3 * est[:, j, 0], "-", color="C3", lw=1.5, label="radial, Lie bracket (0)")
    ax.plot(psi, 1e3 * curvature, "--", color="C3", lw=1.2, label="radial curvature −(v_θT)²/2L₀")
    ax.axhline(0.0, color="0.6", lw=0.6)
    ax.set_xlabel("tether angle ψ from the velocity (deg)")
    ax.set_ylabel("error (mm)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="lower left")
    _title(ax, "b", f"error components at T ≈ {nominal[j]:.3g} ms")

    rel_total = np.asarray(study.relative_error, dtype=float)
    rel_tan = np.abs(err[..., 1] - est[..., 1]) / np.maximum(np.abs(err[..., 1]), 1e-300)
    for ax, rel, letter, text in (
        (axes[1, 0], rel_total, "c", "total relative discrepancy |err − est|/|err|"),
        (axes[1, 1], rel_tan, "d", "tangential-component relative discrepancy"),
    ):
        mesh = ax.pcolormesh(nominal, psi, 100.0 * rel, cmap="magma_r", shading="nearest")
        ax.set_xscale("log")
        ax.set_xlabel("nominal impact duration π√(m/k) (ms)")
        ax.set_ylabel("tether angle ψ (deg)")
        fig.colorbar(mesh, ax=ax, label="relative discrepancy (%)")
        for i in range(rel.shape[0]):
            for jj in range(rel.shape[1]):
                value = 100.0 * rel[i, jj]
                ax.text(
                    nominal[jj],
                    psi[i],
                    f"{value:.2g}",
                    ha="center",
                    va="center",
                    fontsize=6,
                    color="w" if rel[i, jj] > 0.6 * rel.max() else "k",
                )
        _title(ax, letter, text)
    return fig


# --- figs. 5.15–5.16: experiment comparison ----------------------------------------------------


@dataclass(frozen=True)
class DeflectionCurve:
    """A predicted deflection curve.

    Attributes
    ----------
    label : str
    x : ndarray, shape=(n,)
        Abscissa, rad (tether angle ``β`` or offset ``α``).
    deflection_deg : ndarray, shape=(n,)
    color : str
    linestyle : str
    band : tuple of ndarray, optional
        Lower and upper deflection (deg) of a shaded sensitivity band.
    """

    label: str
    x: FloatArray
    deflection_deg: FloatArray
    color: str = "C0"
    linestyle: str = "-"
    band: tuple[FloatArray, FloatArray] | None = None


def _deflection_axes(ax: Axes, curves: Sequence[DeflectionCurve]) -> None:
    for c in curves:
        x = np.degrees(np.asarray(c.x, dtype=float))
        if c.band is not None:
            ax.fill_between(x, c.band[0], c.band[1], color=c.color, alpha=0.15, lw=0)
            for edge in c.band:
                ax.plot(x, edge, color=c.color, lw=0.6, alpha=0.7)
        ax.plot(x, c.deflection_deg, color=c.color, ls=c.linestyle, lw=1.7, label=c.label)
    ax.grid(alpha=0.3)
    ax.set_ylabel("predicted deflection (deg)")


def experiment_comparison_figure(
    tether_curves: Sequence[DeflectionCurve],
    offset_curves: Sequence[DeflectionCurve],
) -> Figure:
    """Predicted deflections the experiments of §5.8 were compared against (figs. 5.15–5.16).

    Parameters
    ----------
    tether_curves : sequence of DeflectionCurve
        Deflection against the global tether angle ``β = 90° − ψ`` (``x`` in rad).
    offset_curves : sequence of DeflectionCurve
        Deflection against the offset ``α`` on the 45° tether (``x`` in rad).

    Returns
    -------
    Figure
    """
    fig = Figure(figsize=(11.5, 4.8), layout="constrained")
    ax_t, ax_o = fig.subplots(1, 2)
    beta = np.linspace(0.0, 90.0, 2)
    _deflection_axes(ax_t, tether_curves)
    ax_t.plot(
        beta, 2.0 * beta, color="k", lw=1.0, ls=":", zorder=5, label="2:1 line, deflection = 2β"
    )
    ax_t.set_xlabel("tether angle β from the velocity normal (deg)")
    ax_t.set_xlim(0.0, 90.0)
    ax_t.set_ylim(0.0, 185.0)
    ax_t.set_xticks(np.arange(0.0, 91.0, 15.0))
    ax_t.set_yticks(np.arange(0.0, 181.0, 30.0))
    inset = ax_t.inset_axes((0.62, 0.12, 0.35, 0.3))
    for c in tether_curves:
        b = np.degrees(np.asarray(c.x, dtype=float))
        inset.plot(b, np.asarray(c.deflection_deg) - 2.0 * b, color=c.color, ls=c.linestyle)
    inset.axhline(0.0, color="k", lw=0.8, ls=":")
    inset.set_xlim(0.0, 90.0)
    inset.set_xticks(np.arange(0.0, 91.0, 30.0))
    inset.set_xlabel("β (deg)", fontsize=7, labelpad=1)
    inset.set_ylabel("deflection − 2β (deg)", fontsize=7, labelpad=1)
    inset.tick_params(labelsize=7)
    inset.grid(alpha=0.3)
    top = ax_t.secondary_xaxis("top", functions=(lambda x: 90.0 - x, lambda x: 90.0 - x))
    top.set_xlabel("ψ = 90° − β, velocity from the tether (deg)")
    ax_t.legend(fontsize=8, loc="upper left")
    _title(ax_t, "a", "centre-of-mass tether, tether angle varied (fig. 5.15)")
    _deflection_axes(ax_o, offset_curves)
    ax_o.set_xlabel("offset angle α (deg)")
    ax_o.set_xlim(0.0, 180.0)
    ax_o.set_xticks(np.arange(0.0, 181.0, 30.0))
    ax_o.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncols=2)
    _title(ax_o, "b", "45° tether, offset angle varied (fig. 5.16)")
    return fig
