"""Energy-ellipse figures (figs. 5.9–5.11) and the one-bounce figure of ``geomotion bounce --plot``.

In the ``(v_r, φ̇)`` plane an impulse moves the state along the line of action (eq. 5.13); the
post-impact state lies on the energy ellipse of the post-impact energy (eqs. 5.11–5.12). The
figures draw :class:`~geomotion.impact.EllipseConstruction` and
:class:`~geomotion.impact.TetherBounce` results; they compute nothing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from geomotion.impact import EllipseConstruction, EllipsePrediction, EnergyEllipse, TetherBounce
from geomotion.plots.impact._common import new_figure, panel_title

__all__ = ["bounce_figure", "energy_ellipse_figure"]

_STYLES = ("-", "--", "-.", ":")
_FAMILY_COLOURS = ("C3", "C1", "C4", "C5")
_SPIN_COLOURS = ("C0", "C3", "C2", "C4")


@dataclass(frozen=True)
class _Case:
    """One pre-/post-impact pair of a construction, as drawn."""

    before: tuple[float, float]
    after: tuple[float, float]
    ellipse_before: EnergyEllipse
    ellipse_after: EnergyEllipse
    color: str


def _element(ellipse: EnergyEllipse, i: int | tuple[()]) -> EnergyEllipse:
    return EnergyEllipse(
        energy=np.asarray(ellipse.energy)[i],
        semi_axis_velocity=np.asarray(ellipse.semi_axis_velocity)[i],
        semi_axis_spin=np.asarray(ellipse.semi_axis_spin)[i],
    )


def _case(
    pred: EllipsePrediction, v_r: float, omega: float, color: str, i: int | tuple[()] = ()
) -> _Case:
    return _Case(
        (float(v_r), float(omega)),
        (float(np.asarray(pred.v_r)[i]), float(np.asarray(pred.omega)[i])),
        _element(pred.ellipse_before, i),
        _element(pred.ellipse_after, i),
        color,
    )


def _ellipse(ax: Axes, ellipse: EnergyEllipse, **kw: object) -> None:
    pts = ellipse.outline(240)
    ax.plot(pts[:, 0], pts[:, 1], **kw)  # type: ignore[arg-type]


def _chord(ax: Axes, case: _Case, slope: float, *, extend: float = 0.25) -> None:
    (x0, y0), (x1, y1) = case.before, case.after
    xs = np.array([min(x0, x1) - extend, max(x0, x1) + extend])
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


def _note(ax: Axes, text: str) -> None:
    ax.text(
        0.02,
        0.98,
        text,
        transform=ax.transAxes,
        va="top",
        fontsize=8,
        bbox={"boxstyle": "round", "fc": "w", "ec": "0.7", "alpha": 0.9},
    )


def _elastic_panel(
    ax: Axes, c: EllipseConstruction, limit: tuple[float, float], geometry: str
) -> None:
    case = _case(c.elastic, c.v_r, 0.0, "C3")
    _ellipse_axes(ax, c.slope, limit)
    _ellipse(ax, case.ellipse_before, color="k", lw=1.6, label="energy ellipse (eqs. 5.11–5.12)")
    _chord(ax, case, c.slope)
    (x0, y0), (x1, y1) = case.before, case.after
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
    panel_title(ax, "a", f"elastic bounce (fig. 5.9), {geometry}")


def _family_panel(ax: Axes, c: EllipseConstruction, limit: tuple[float, float]) -> None:
    _ellipse_axes(ax, c.slope, limit)
    lines = []
    for i, e in enumerate(c.restitutions):
        case = _case(c.dissipative, c.v_r, 0.0, _FAMILY_COLOURS[i % 4], i)
        _ellipse(
            ax,
            case.ellipse_after,
            color=case.color,
            lw=1.5,
            ls=_STYLES[i % len(_STYLES)],
            label=f"post-impact energy, e = {e:g}",
        )
        _chord(ax, case, c.slope)
        lines.append(f"e = {e:g}: ({case.after[0]:.3f}, {case.after[1]:.2f})")
    _note(ax, "post-impact (v_r⁺ m/s, φ̇⁺ rad/s)\n" + "\n".join(lines))
    jac = np.asarray(c.frame.jacobian, dtype=float)
    for col, name in ((0, "q̇₁"), (1, "q̇₂ (unchanged)")):
        d = jac[:, col]
        scale = 0.55 / math.hypot(d[0] / limit[0], d[1] / limit[1])
        tip = (scale * d[0], scale * d[1])
        ax.annotate(
            "",
            xy=tip,
            xytext=(0.0, 0.0),
            arrowprops={"arrowstyle": "-|>", "color": "C0", "lw": 2.0},
        )
        ax.annotate(name, xy=tip, xytext=(4, 0), textcoords="offset points", color="C0", fontsize=8)
    ax.legend(fontsize=8, loc="lower left", framealpha=0.9)
    panel_title(ax, "b", "restitution: family of ellipses (fig. 5.11)")


def _spin_panel(ax: Axes, c: EllipseConstruction, limit: tuple[float, float]) -> None:
    _ellipse_axes(ax, c.slope, limit)
    for i, w in enumerate(c.spins):
        case = _case(c.spinning, c.v_r, float(w), _SPIN_COLOURS[i % 4], i)
        _ellipse(ax, case.ellipse_before, color=case.color, lw=1.2, label=f"φ̇⁻ = {w:g} rad/s")
        _chord(ax, case, c.slope)
    ax.legend(fontsize=8, loc="lower left", framealpha=0.9)
    panel_title(ax, "c", "elastic bounces with pre-impact spin (§5.9, point 4)")


def _normalized_panel(ax: Axes, c: EllipseConstruction) -> None:
    t = np.linspace(0.0, 2.0 * math.pi, 240)
    w0 = (float(c.normalized_before[0]), float(c.normalized_before[1]))
    for i, e in enumerate(c.restitutions):
        colour, r = _FAMILY_COLOURS[i % 4], float(c.normalized_radius[i])
        ax.plot(
            r * np.cos(t),
            r * np.sin(t),
            color=colour,
            lw=1.5,
            ls=_STYLES[i % len(_STYLES)],
            label=f"post-impact energy, e = {e:g}",
        )
        wa = (float(c.normalized_after[i, 0]), float(c.normalized_after[i, 1]))
        ax.annotate(
            "",
            xy=wa,
            xytext=w0,
            arrowprops={"arrowstyle": "-|>", "color": colour, "lw": 1.4, "shrinkA": 3},
        )
        ax.plot(*wa, "o", color=colour, ms=7, zorder=5)
    ax.plot(*w0, "o", color="k", mfc="w", ms=7, zorder=6)
    ax.annotate("pre-impact w⁻", xy=w0, xytext=(6, 8), textcoords="offset points", fontsize=8)
    _note(ax, "impulse: w₁ → −e w₁, w₂ unchanged\ncircles: ½|w|² = KE (v_r, φ̇ part)")
    ax.axhline(w0[1], color="C0", lw=1.4, ls="--", label="line of action (w₁ only)")
    ax.axhline(0.0, color="0.75", lw=0.6, zorder=0)
    ax.axvline(0.0, color="0.75", lw=0.6, zorder=0)
    ax.set_aspect("equal")
    lim = 1.3 * math.hypot(*w0)
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_xlabel("normalised w₁ (√J = kg^½·m/s)")
    ax.set_ylabel("normalised w₂ (√J = kg^½·m/s)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower left", framealpha=0.9)
    panel_title(ax, "d", "normalised (Tissot) coordinates (fig. 5.10)")


def energy_ellipse_figure(
    construction: EllipseConstruction, *, geometry: str, fig: Figure | None = None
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
    construction : EllipseConstruction
        From :func:`geomotion.impact.ellipse_construction`.
    geometry : str
        Text describing the tether geometry, for the titles.
    fig : Figure, optional
        Draw on this figure (default: a new one, 11.5 × 10 in).

    Returns
    -------
    Figure
    """
    fig = new_figure(fig, (11.5, 10.0))
    axes = fig.subplots(2, 2)
    before = construction.elastic.ellipse_before
    limit = (
        1.3 * float(np.asarray(before.semi_axis_velocity)),
        1.3 * float(np.asarray(before.semi_axis_spin)),
    )
    _elastic_panel(axes[0, 0], construction, limit, geometry)
    _family_panel(axes[0, 1], construction, limit)
    _spin_panel(axes[1, 0], construction, limit)
    _normalized_panel(axes[1, 1], construction)
    return fig


def _after(result: TetherBounce) -> tuple[float, float, float, float]:
    """``(v_r, v_θ, ω, deflection°)`` after the bounce, from the model the result names."""
    record = result.record
    source: Any = result.impulse if record is None else record
    return (
        float(source.v_r),
        float(source.v_theta),
        float(source.omega),
        float(source.deflection_deg),
    )


def _bounce_geometry_panel(ax: Axes, result: TetherBounce) -> None:
    """The puck, its tether and the velocities before/after, in the tether frame (fig. 5.4)."""
    res = result.impulse
    puck = res.puck
    ell = puck.attachment_radius
    centre = np.array([ell * math.cos(res.offset_angle), ell * math.sin(res.offset_angle)])
    ax.add_patch(Circle(tuple(centre), puck.radius, fill=False, lw=1.5, color="0.3"))
    ax.plot([-3 * puck.radius, 0.0], [0.0, 0.0], color="k", lw=2, label="tether (to anchor)")
    ax.plot(*centre, "k+", ms=10)
    ax.plot(0, 0, "ko", ms=5, label="attachment point")
    scale = 2.5 * puck.radius / max(res.speed, 1e-12)
    v_before = res.speed * np.array([math.cos(res.tether_angle), math.sin(res.tether_angle)])
    after = _after(result)
    v_after = np.array([after[0], after[1]])
    for vec, color, name in (
        (v_before, "tab:blue", "velocity before"),
        (v_after, "tab:red", "velocity after"),
    ):
        ax.annotate(
            "",
            xy=tuple(centre + scale * vec),
            xytext=tuple(centre),
            arrowprops={"arrowstyle": "->", "color": color, "lw": 2},
        )
        ax.plot([], [], color=color, lw=2, label=name)
    ax.set(aspect="equal", xlabel="along tether r̂ (m)", ylabel="across tether θ̂ (m)")
    ax.set_xlim(-3.2 * puck.radius, 4 * puck.radius)
    ax.set_ylim(-3.2 * puck.radius, 3.2 * puck.radius)
    ax.legend(fontsize=8, loc="lower left")
    ax.set_title(
        f"(a) tether angle {math.degrees(res.tether_angle):.1f}°, offset "
        f"{math.degrees(res.offset_angle):.1f}°: deflection {after[3]:.2f}°, "
        f"ω⁺ = {after[2]:.3g} rad/s ({result.model} model)",
        fontsize=10,
    )


def _bounce_ellipse_panel(ax: Axes, result: TetherBounce) -> None:
    """Energy ellipse, line of action and the predicted post-impact state (figs. 5.9, 5.11)."""
    res, pred = result.impulse, result.ellipse
    v_r0 = res.speed * math.cos(res.tether_angle)
    outline = pred.ellipse_before.outline(240)
    _ellipse(ax, pred.ellipse_before, color="0.5", lw=1, label="energy ellipse (pre-impact)")
    if res.restitution < 1:
        _ellipse(
            ax,
            pred.ellipse_after,
            color="tab:red",
            lw=1,
            ls=":",
            label="energy ellipse (post-impact)",
        )
    slope = float(np.asarray(pred.slope))
    span = np.linspace(-1.2 * abs(v_r0) - 0.1, 1.2 * abs(v_r0) + 0.1, 2)
    ax.plot(
        span,
        res.spin + slope * (span - v_r0),
        color="k",
        lw=1,
        ls="--",
        label="line of action (eq. 5.13)",
    )
    ax.plot(v_r0, res.spin, "o", color="tab:blue", label="before")
    ax.plot(
        float(np.asarray(pred.v_r)),
        float(np.asarray(pred.omega)),
        "s",
        color="tab:red",
        label="after (prediction)",
    )
    ax.plot(res.v_r, res.omega, "x", color="k", ms=9, label="after (impulse model)")
    if result.record is not None:
        after = _after(result)
        ax.plot(after[0], after[2], "D", color="tab:green", ms=6, label="after (spring model)")
    pad = 0.25 * np.ptp(outline[..., 1])
    ax.set_ylim(outline[..., 1].min() - pad, outline[..., 1].max() + pad)
    ax.set(xlabel="v_r (m/s)", ylabel="φ̇ (rad/s)")
    ax.legend(fontsize=8)
    ax.set_title(f"(b) energy ellipse, e = {res.restitution:g}", fontsize=10)


def bounce_figure(result: TetherBounce, *, fig: Figure | None = None) -> Figure:
    """One bounce: (a) puck, tether and velocities; (b) the energy-ellipse construction.

    The figure of ``geomotion bounce --plot``. Panel (b) draws, in the ``(v_r, φ̇)`` plane, the
    ellipse through the pre-impact state, the line of action of the impulse through it
    (eq. 5.13) and the predicted post-impact state (figs. 5.9, 5.11) beside the impulse model's.

    Parameters
    ----------
    result : TetherBounce
        From :func:`geomotion.impact.tether_bounce` (its impulse bounce and ellipse are drawn).
    fig : Figure, optional
        Draw on this figure (default: a new one, 11 × 4.6 in).

    Returns
    -------
    Figure
    """
    fig = new_figure(fig, (11, 4.6))
    ax_geo, ax_ell = fig.subplots(1, 2)
    _bounce_geometry_panel(ax_geo, result)
    _bounce_ellipse_panel(ax_ell, result)
    return fig
