"""Figures of the spider-jumper studies of chapter 6 (figs. 6.4–6.8).

Every function returns a complete :class:`~matplotlib.figure.Figure` built from results of
:mod:`geomotion.jumping`; nothing is shown or saved. Angles are drawn in degrees, lengths in m,
forces in N and times in s. Conventions are those of :mod:`geomotion.jumping.model`: the rear
foot is the origin, the jump goes towards ``+x``, ``α₁`` is the front-leg angle measured at the
hip from the spring's line of action, ``ρ`` the non-dimensional stiffness (eq. 6.1).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from matplotlib import colormaps
from matplotlib.axes import Axes
from matplotlib.cm import ScalarMappable
from matplotlib.colors import BoundaryNorm, ListedColormap, LogNorm, TwoSlopeNorm
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from numpy.typing import ArrayLike

from geomotion.errors import InvalidParameterError
from geomotion.jumping import JUMP_TYPES, PHASE_NAMES, JumpResult, knee_position

__all__ = [
    "JUMP_TYPE_COLORS",
    "PHASE_COLORS",
    "RegimeCurve",
    "FlatnessCurve",
    "regime_figure",
    "sample_jump_figure",
    "region_map_figure",
    "flatness_figure",
]


JUMP_TYPE_COLORS: dict[str, str] = {
    "vaulting": "tab:blue",
    "unsupported": "tab:orange",
    "aiming": "tab:green",
    "fall": "0.55",
    "no_takeoff": "k",
}
"""Colour of each jump type (:data:`geomotion.jumping.JUMP_TYPES`)."""

_TYPE_MARKERS: dict[str, str] = {
    "vaulting": "o",
    "unsupported": "s",
    "aiming": "^",
    "fall": "x",
    "no_takeoff": "+",
}

PHASE_COLORS: dict[str, str] = {
    "vaulting": "tab:blue",
    "unsupported": "tab:orange",
    "pivoting": "tab:purple",
    "flight": "0.6",
}
"""Colour of each phase (:data:`geomotion.jumping.PHASE_NAMES`)."""


def _title(ax: Axes, letter: str, text: str) -> None:
    ax.set_title(f"({letter}) {text}", loc="left", fontsize=10)


def _letters(n: int, letters: str | None) -> str:
    out = letters if letters is not None else "abcdefghijklmnopqrstuvwxyz"[:n]
    if len(out) < n:
        raise InvalidParameterError(f"need {n} panel letters, got {out!r}")
    return out


# --- figs. 6.5–6.7: launch angle and jump type ---------------------------------------------------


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

    Returns
    -------
    Figure
    """
    if not curves:
        raise InvalidParameterError("`curves` must not be empty")
    tags = _letters(len(curves), letters)
    fig = Figure(figsize=(4.2 * len(curves), 4.0), layout="constrained")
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
                    _TYPE_MARKERS[kind],
                    color=JUMP_TYPE_COLORS[kind],
                    ms=5,
                    transform=ax.get_xaxis_transform(),
                    clip_on=False,
                )
                continue
            ax.plot(x[sel], y, _TYPE_MARKERS[kind], color=JUMP_TYPE_COLORS[kind], ms=4, zorder=2)
        if log_x:
            ax.set_xscale("log")
        ax.set_xlabel(xlabel)
        ax.grid(True, alpha=0.3)
        _title(ax, tag, curve.title)
    axes[0].set_ylabel("launch angle (deg above horizontal)")
    handles: list[Line2D] = [
        Line2D([], [], ls="none", marker=_TYPE_MARKERS[k], color=JUMP_TYPE_COLORS[k], label=k)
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


# --- fig. 6.4: a sample jump ---------------------------------------------------------------------


def _instants(result: JumpResult, count: int) -> list[int]:
    """Sample indices spread over the stance phases (release to take-off)."""
    traj = result.trajectory
    t = np.asarray(traj.t, dtype=float)
    stance = t <= result.takeoff_time + 1e-15
    targets = np.linspace(0.0, result.takeoff_time, count)
    idx = np.nonzero(stance)[0]
    return sorted({int(idx[np.argmin(np.abs(t[idx] - s))]) for s in targets})


def sample_jump_figure(result: JumpResult, *, instants: int = 5) -> Figure:
    """A jump's stages (fig. 6.4): legs at a few instants, the full path and ground reactions.

    Panel (a) is the stance close-up: the body path coloured by phase with the rear leg (foot,
    knee, hip) and, while its foot is down, the front leg drawn at ``instants`` times from
    release to take-off. Panel (b) is the whole path to landing. Panel (c) shows the normal and
    friction ground reactions on both feet against time, phases shaded.

    Parameters
    ----------
    result : JumpResult
        A jump from :func:`geomotion.jumping.simulate_jump`.
    instants : int
        How many leg configurations to draw (>= 2).

    Returns
    -------
    Figure
    """
    if instants < 2:
        raise InvalidParameterError(f"`instants` must be >= 2 (got {instants})")
    jumper = result.jumper
    traj = result.trajectory
    t = np.asarray(traj.t, dtype=float)
    pos = np.asarray(traj.position, dtype=float)
    phase = np.asarray(traj.phase)
    front = np.asarray(traj.front_reaction, dtype=float)
    rear = np.asarray(traj.rear_reaction, dtype=float)
    foot = np.asarray(result.front_foot_position, dtype=float)

    fig = Figure(figsize=(13.0, 4.3), layout="constrained")
    ax_s, ax_f, ax_r = fig.subplots(1, 3, gridspec_kw={"width_ratios": [1.0, 1.3, 1.2]})

    stance = t <= result.takeoff_time + 1e-15
    for ax, mask in ((ax_s, stance), (ax_f, np.ones_like(stance))):
        for k, name in enumerate(PHASE_NAMES):
            sel = (phase == k) & mask
            if np.any(sel):
                ax.plot(pos[sel, 0], pos[sel, 1], ".", ms=2.5, color=PHASE_COLORS[name])
        ax.axhline(0.0, color="0.3", lw=1.0)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(True, alpha=0.3)

    idx = _instants(result, instants)
    shades = np.linspace(0.85, 0.0, len(idx))
    for i, shade in zip(idx, shades, strict=True):
        body = pos[i]
        name = PHASE_NAMES[int(phase[i])]
        col = str(float(shade))
        if name in ("vaulting", "unsupported"):
            knee = knee_position(body, jumper)
            ax_s.plot([0.0, knee[0], body[0]], [0.0, knee[1], body[1]], "-", color=col, lw=1.6)
            ax_s.plot([knee[0]], [knee[1]], "o", color=col, ms=3)
        if name in ("vaulting", "pivoting"):
            ax_s.plot([body[0], foot[0]], [body[1], foot[1]], "-", color=col, lw=1.6)
        ax_s.plot([body[0]], [body[1]], "o", color=col, ms=6, mec="k")
    for i in (idx[0], idx[-1]):
        ax_s.annotate(
            f"{1e3 * t[i]:.0f} ms", pos[i], xytext=(5, -10), textcoords="offset points", fontsize=7
        )
    ax_s.plot([0.0, foot[0]], [0.0, 0.0], "k^", ms=7)
    _title(ax_s, "a", "stance: legs from release to take-off")
    beta = result.aim_angle
    reach = 1.3 * jumper.max_leg_length
    ax_s.plot(
        [0.0, reach * math.cos(beta)],
        [0.0, reach * math.sin(beta)],
        ":",
        color="k",
        lw=1.0,
        label=f"aim β = {math.degrees(beta):.0f}°",
    )
    ax_s.legend(fontsize=7, loc="upper left")
    pts = np.vstack([pos[stance], [[0.0, 0.0]], [foot]])
    pad = 0.15 * jumper.max_leg_length
    ax_s.set_xlim(float(pts[:, 0].min()) - pad, float(pts[:, 0].max()) + pad)
    ax_s.set_ylim(-0.3 * pad, float(pts[:, 1].max()) + 2.0 * pad)
    _title(ax_f, "b", f"path: launch {result.launch_angle_deg:.1f}°, {result.jump_type}")
    ax_f.plot([result.apex_position[0]], [result.apex_position[1]], "kv", ms=5)
    handles = [
        Line2D([], [], ls="none", marker="o", color=PHASE_COLORS[n], label=n)
        for k, n in enumerate(PHASE_NAMES)
        if np.any(phase == k)
    ]
    ax_f.legend(handles=handles, fontsize=8, loc="upper right")

    t_end = result.takeoff_time
    shown = t <= t_end * 1.1 + 1e-12
    for p in result.phases:
        ax_r.axvspan(1e3 * p.start, 1e3 * p.end, color=PHASE_COLORS[p.name], alpha=0.15, lw=0)
        ax_r.text(
            1e3 * 0.5 * (p.start + p.end),
            0.02,
            p.name,
            ha="center",
            va="bottom",
            fontsize=8,
            transform=ax_r.get_xaxis_transform(),
        )
    ms = 1e3 * t[shown]
    ax_r.plot(ms, front[shown, 1], "-", color="tab:blue", label="front foot, normal")
    ax_r.plot(ms, front[shown, 0], "--", color="tab:blue", label="front foot, friction")
    ax_r.plot(ms, rear[shown, 1], "-", color="tab:orange", label="rear foot, normal")
    ax_r.plot(ms, rear[shown, 0], "--", color="tab:orange", label="rear foot, friction")
    ax_r.axhline(0.0, color="0.3", lw=0.8)
    ax_r.axvline(1e3 * t_end, color="k", lw=0.8, ls=":")
    ax_r.set_xlabel("time from release (ms)")
    ax_r.set_ylabel("ground reaction (N)")
    ax_r.legend(fontsize=7, loc="upper right")
    ax_r.grid(True, alpha=0.3)
    _title(ax_r, "c", "ground reactions (take-off dotted)")
    return fig


# --- fig. 6.8: regions ---------------------------------------------------------------------------


def region_map_figure(
    front_leg_angle_deg: ArrayLike,
    stiffness_ratio: ArrayLike,
    jump_type: Sequence[Sequence[str]],
    boundary_rho: ArrayLike,
    boundary_deg: ArrayLike,
) -> Figure:
    """Where vaulting, unsupported and aiming jumps (and falls) occur over ``(α₁, ρ)`` (fig. 6.8).

    Parameters
    ----------
    front_leg_angle_deg : array_like, shape=(n,)
        ``α₁`` grid, deg (the ``x`` axis).
    stiffness_ratio : array_like, shape=(m,)
        ``ρ`` grid (log-spaced; the ``y`` axis).
    jump_type : sequence of sequences of str, shape=(m, n)
        Simulated jump type at each ``(ρ, α₁)``.
    boundary_rho, boundary_deg : array_like, shape=(k,)
        The vaulting boundary ``α₁*(ρ)`` (:func:`geomotion.jumping.vaulting_boundary`), deg.

    Returns
    -------
    Figure
    """
    a = np.asarray(front_leg_angle_deg, dtype=float)
    r = np.asarray(stiffness_ratio, dtype=float)
    codes = np.array([[JUMP_TYPES.index(s) for s in row] for row in jump_type], dtype=float)
    if codes.shape != (r.size, a.size):
        raise InvalidParameterError(
            f"`jump_type` must have shape (len(rho), len(alpha1)) = {(r.size, a.size)}, "
            f"got {codes.shape}"
        )
    cmap = ListedColormap([JUMP_TYPE_COLORS[k] for k in JUMP_TYPES])
    norm = BoundaryNorm(np.arange(len(JUMP_TYPES) + 1) - 0.5, cmap.N)
    fig = Figure(figsize=(7.5, 5.0), layout="constrained")
    ax = fig.subplots()
    ax.pcolormesh(a, r, codes, cmap=cmap, norm=norm, shading="nearest", alpha=0.75)
    ax.plot(np.asarray(boundary_deg, float), np.asarray(boundary_rho, float), "k-", lw=2.0)
    ax.axvline(90.0, color="k", ls="--", lw=1.0)
    ax.set_yscale("log")
    ax.set_xlabel("front-leg angle α₁ (deg)")
    ax.set_ylabel("stiffness ratio ρ = k / (m g (L₁+L₂))")
    present = {JUMP_TYPES[int(c)] for c in np.unique(codes)}
    handles: list[Patch | Line2D] = [
        Patch(color=JUMP_TYPE_COLORS[k], alpha=0.75, label=k) for k in JUMP_TYPES if k in present
    ]
    handles += [
        Line2D([], [], color="k", lw=2.0, label="vaulting boundary α₁*(ρ) (F_R = 0)"),
        Line2D([], [], color="k", ls="--", lw=1.0, label="stiff limit α₁ = 90°"),
    ]
    ax.legend(handles=handles, fontsize=8, loc="upper right", framealpha=0.9)
    ax.set_title("Jump type over front-leg angle and stiffness", fontsize=10)
    return fig


# --- §6.7's claim: launch against aim ----------------------------------------------------------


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

    Returns
    -------
    Figure
    """
    if not curves:
        raise InvalidParameterError("`curves` must not be empty")
    with_map = map_launch_minus_aim_deg is not None
    ncol = 3 if with_map else 2
    fig = Figure(figsize=(5.0 * ncol, 4.3), layout="constrained")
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
    _title(axes[0], "a", "vault vs aim direction (< 0: flatter)")
    _title(axes[1], "b", "vault vs jump without front leg")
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
        _title(ax, "c", "vault launch − aim (deg); blank: no vault")
        cb = fig.colorbar(mesh, ax=ax)
        cb.set_label("launch − aim (deg); blue: flatter")
    return fig
