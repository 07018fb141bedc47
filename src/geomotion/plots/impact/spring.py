"""Figures of the full spring tether against the impulse model (figs. 5.5, 5.12, 5.14).

They draw :class:`~geomotion.impact.ConvergenceStudy`, :class:`~geomotion.impact.RestitutionStudy`
and :class:`~geomotion.impact.TetherErrorStudy` results; nothing is simulated here.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from matplotlib import colormaps
from matplotlib.axes import Axes
from matplotlib.colors import Normalize
from matplotlib.figure import Figure

from geomotion.errors import InvalidParameterError
from geomotion.impact import ConvergenceStudy, RestitutionStudy, TetherErrorStudy
from geomotion.plots.impact._common import new_figure, panel_title

__all__ = ["convergence_figure", "restitution_figure", "tether_error_figure"]


def convergence_figure(
    studies: Sequence[tuple[str, ConvergenceStudy]],
    *,
    converged_rho: float = 100.0,
    experiment_rho: float = 850.0,
    fig: Figure | None = None,
) -> Figure:
    """Full spring-tether bounce direction against ``ρ`` and its error (fig. 5.5).

    Parameters
    ----------
    studies : sequence of (label, ConvergenceStudy)
        One curve per study (:func:`geomotion.impact.convergence_study`).
    converged_rho, experiment_rho : float
        ``ρ`` values to mark (the dissertation's "converged for ρ > 100" and the experiment's
        ``ρ > 850``).
    fig : Figure, optional
        Draw on this figure (default: a new one, 11.5 × 4.6 in).

    Returns
    -------
    Figure
    """
    if not studies:
        raise InvalidParameterError("convergence_figure needs at least one study")
    fig = new_figure(fig, (11.5, 4.6))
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
    panel_title(ax_dir, "a", "post-bounce direction, 45° tether (fig. 5.5)")
    panel_title(ax_err, "b", "convergence to the impulse model")
    ax_dir.legend(fontsize=8, loc="center right")
    ax_err.legend(fontsize=8, loc="lower left")
    return fig


def _realised_panel(ax: Axes, study: RestitutionStudy) -> None:
    ax.plot([0, 1], [0, 1], color="0.6", lw=0.9, ls=":", label="realised = requested")
    markers = (
        ("corrected c = 2ζ(e)√(k m_eff), centred tether (sim.)", study.corrected_center, "o", "C0"),
        ("corrected, rim tether α = −90° (sim.)", study.corrected_offset, "s", "C2"),
        ("as printed c = ζ√(km), centred tether (sim.)", study.printed_center, "^", "C3"),
    )
    for label, realised, marker, colour in markers:
        ax.plot(
            study.requested, realised, marker, color=colour, mfc="none", ms=7, mew=1.4, label=label
        )
    ax.plot(study.fine, study.printed_line, color="C3", lw=1.4, label="as printed (analytic)")
    ax.plot(
        study.fine,
        study.factor_only_line,
        color="C1",
        lw=1.4,
        label="c = 2ζ₅.₃₀√(km): factor 2 fixed, length-termination ζ (analytic)",
    )
    ax.set_xlabel("requested coefficient of restitution e (–)")
    ax.set_ylabel("realised e = −L̇⁺/L̇⁻ of the spring tether (–)")
    ax.set_xlim(0.0, 1.02)
    ax.set_ylim(0.0, 1.02)
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7.5, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncols=2)
    panel_title(ax, "a", "dashpot from eqs. 5.30–5.31: corrected vs as printed")


def _worked_panel(ax: Axes, study: RestitutionStudy, geometry: str) -> None:
    e_line, pred = study.fine, study.ellipse
    ax.plot(e_line, np.asarray(pred.v_r), color="C0", lw=1.6, label="v_r⁺, energy ellipse")
    ax.plot(
        study.requested,
        study.v_r_sim,
        "o",
        color="C0",
        mfc="none",
        ms=7,
        mew=1.4,
        label="v_r⁺, simulation",
    )
    ax.set_xlabel("coefficient of restitution e (–)")
    ax.set_ylabel("post-impact v_r⁺ (m/s)", color="C0")
    ax.grid(alpha=0.3)
    ax_w = ax.twinx()
    ax_w.plot(e_line, np.asarray(pred.omega), color="C3", lw=1.6, label="φ̇⁺, energy ellipse")
    ax_w.plot(
        study.requested,
        study.omega_sim,
        "s",
        color="C3",
        mfc="none",
        ms=7,
        mew=1.4,
        label="φ̇⁺, simulation",
    )
    ax_w.set_ylabel("post-impact spin φ̇⁺ (rad/s)", color="C3")
    handles = ax.get_legend_handles_labels()[0] + ax_w.get_legend_handles_labels()[0]
    ax.legend(handles=handles, fontsize=8, loc="center right")
    panel_title(ax, "b", f"simulation vs energy ellipse (fig. 5.12), {geometry}")


def restitution_figure(
    study: RestitutionStudy, *, geometry: str = "worked example", fig: Figure | None = None
) -> Figure:
    """Spring–dashpot tether against the restitution model (eqs. 5.30–5.31, fig. 5.12).

    (a) realised ``e`` of the full model against the requested ``e``: corrected dashpot on a
    centred and a rim tether, the dashpot as printed, and the closed-form curves; (b) post-impact
    ``v_r`` and ``φ̇`` of the worked example, simulation against the energy ellipse.

    Parameters
    ----------
    study : RestitutionStudy
        From :func:`geomotion.impact.restitution_study`.
    geometry : str
        Geometry of panel (b), for its title.
    fig : Figure, optional
        Draw on this figure (default: a new one, 12 × 5.8 in).

    Returns
    -------
    Figure
    """
    fig = new_figure(fig, (12.0, 5.8))
    ax_e, ax_v = fig.subplots(1, 2)
    _realised_panel(ax_e, study)
    _worked_panel(ax_v, study, geometry)
    return fig


def _duration_panel(ax: Axes, study: TetherErrorStudy, printed: TetherErrorStudy | None) -> None:
    psi = np.degrees(np.asarray(study.tether_angle, dtype=float))
    durations = np.asarray(study.duration, dtype=float)
    err, est = np.asarray(study.error), np.asarray(study.estimate)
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
    panel_title(ax, "a", "tangential error vs impact duration")


def _angle_panel(ax: Axes, study: TetherErrorStudy, duration_index: int | None) -> None:
    psi = np.degrees(np.asarray(study.tether_angle, dtype=float))
    durations = np.asarray(study.duration, dtype=float)
    nominal = 1e3 * np.asarray(study.nominal_duration, dtype=float)
    err, est = np.asarray(study.error), np.asarray(study.estimate)
    j = durations.shape[1] // 2 if duration_index is None else int(duration_index)
    curvature = np.asarray(study.curvature_term)[:, j]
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
    panel_title(ax, "b", f"error components at T ≈ {nominal[j]:.3g} ms")


def _discrepancy_panels(fig: Figure, axes: Any, study: TetherErrorStudy) -> None:
    psi = np.degrees(np.asarray(study.tether_angle, dtype=float))
    nominal = 1e3 * np.asarray(study.nominal_duration, dtype=float)
    rel_total = np.asarray(study.relative_error, dtype=float)
    rel_tan = np.asarray(study.tangential_relative_error)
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
        panel_title(ax, letter, text)


def tether_error_figure(
    study: TetherErrorStudy,
    printed: TetherErrorStudy | None = None,
    *,
    duration_index: int | None = None,
    fig: Figure | None = None,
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
    fig : Figure, optional
        Draw on this figure (default: a new one, 11.5 × 9 in).

    Returns
    -------
    Figure
    """
    fig = new_figure(fig, (11.5, 9.0))
    axes = fig.subplots(2, 2)
    _duration_panel(axes[0, 0], study, printed)
    _angle_panel(axes[0, 1], study, duration_index)
    _discrepancy_panels(fig, axes, study)
    return fig
