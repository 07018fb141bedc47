"""Where each jump type occurs over ``(α₁, ρ)`` (fig. 6.8; ``geomotion jump-sweep --plot``).

The figures take simulated jump types (a :class:`~geomotion.jumping.JumpSweepResult` or the
grid of types) and the vaulting boundary computed by the studies; nothing is simulated or
solved here. ``α₁`` is drawn in degrees, ``ρ`` on a log scale.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.axes import Axes
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from numpy.typing import ArrayLike

from geomotion.errors import InvalidParameterError
from geomotion.jumping import JUMP_TYPES, JumpSweepResult
from geomotion.plots.jumping._style import JUMP_TYPE_COLORS, figure, title

__all__ = ["jump_type_axes", "region_map_figure", "sweep_region_figure"]

_ALPHA_LABEL = "front-leg angle α₁ (deg)"


def jump_type_axes(
    ax: Axes,
    front_leg_angle_deg: ArrayLike,
    stiffness_ratio: ArrayLike,
    jump_type: Sequence[Sequence[str]],
    *,
    boundary: tuple[ArrayLike, ArrayLike] | None = None,
) -> Axes:
    """Colour each ``(α₁, ρ)`` cell by its jump type, with the stiff limit ``α₁ = 90°``.

    Parameters
    ----------
    ax : Axes
        Where to draw.
    front_leg_angle_deg : array_like, shape=(n,)
        ``α₁`` grid, deg (the ``x`` axis).
    stiffness_ratio : array_like, shape=(m,)
        ``ρ`` grid (log-spaced; the ``y`` axis).
    jump_type : sequence of sequences of str, shape=(m, n)
        Jump type at each ``(ρ, α₁)`` (one of :data:`geomotion.jumping.JUMP_TYPES`).
    boundary : (array_like, array_like), optional
        ``(ρ, α₁*)`` of the vaulting boundary, shape=(k,) each (α₁* in deg), drawn solid.

    Returns
    -------
    Axes
        ``ax``, with a legend of the types present.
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
    ax.pcolormesh(a, r, codes, cmap=cmap, norm=norm, shading="nearest", alpha=0.75)
    ax.axvline(90.0, color="k", ls="--", lw=1.0)
    ax.set_yscale("log")
    ax.set_xlabel(_ALPHA_LABEL)
    ax.set_ylabel("stiffness ratio ρ = k / (m g (L₁+L₂))")
    present = {JUMP_TYPES[int(c)] for c in np.unique(codes)}
    handles: list[Patch | Line2D] = [
        Patch(color=JUMP_TYPE_COLORS[k], alpha=0.75, label=k) for k in JUMP_TYPES if k in present
    ]
    if boundary is not None:
        ax.plot(np.asarray(boundary[1], float), np.asarray(boundary[0], float), "k-", lw=2.0)
        handles.append(
            Line2D([], [], color="k", lw=2.0, label="vaulting boundary α₁*(ρ) (F_R = 0)")
        )
    handles.append(Line2D([], [], color="k", ls="--", lw=1.0, label="stiff limit α₁ = 90°"))
    ax.legend(handles=handles, fontsize=8, loc="upper right", framealpha=0.9)
    return ax


def region_map_figure(
    front_leg_angle_deg: ArrayLike,
    stiffness_ratio: ArrayLike,
    jump_type: Sequence[Sequence[str]],
    boundary_rho: ArrayLike,
    boundary_deg: ArrayLike,
    *,
    ax: Axes | None = None,
) -> Figure:
    """Where vaulting, unsupported and aiming jumps (and falls) occur over ``(α₁, ρ)`` (fig. 6.8).

    Parameters
    ----------
    front_leg_angle_deg : array_like, shape=(n,)
        ``α₁`` grid, deg (the ``x`` axis).
    stiffness_ratio : array_like, shape=(m,)
        ``ρ`` grid (log-spaced; the ``y`` axis).
    jump_type : sequence of sequences of str, shape=(m, n)
        Simulated jump type at each ``(ρ, α₁)`` (e.g. :meth:`JumpSweepResult.jump_types`).
    boundary_rho, boundary_deg : array_like, shape=(k,)
        The vaulting boundary ``α₁*(ρ)`` (:func:`geomotion.jumping.vaulting_boundary`), deg.
    ax : Axes, optional
        Where to draw (default: a new 7.5 × 5 in figure).

    Returns
    -------
    Figure
        The figure of ``ax``.
    """
    if ax is None:
        ax = figure(None, (7.5, 5.0)).subplots()
    jump_type_axes(
        ax, front_leg_angle_deg, stiffness_ratio, jump_type, boundary=(boundary_rho, boundary_deg)
    )
    ax.set_title("Jump type over front-leg angle and stiffness", fontsize=10)
    fig = ax.get_figure()
    assert isinstance(fig, Figure)
    return fig


def sweep_region_figure(sweep: JumpSweepResult, *, fig: Figure | None = None) -> Figure:
    """An ``α₁ × ρ`` sweep: (a) the jump types, (b) launch minus aim angle (fig. 6.8-like).

    Parameters
    ----------
    sweep : JumpSweepResult
        From :func:`geomotion.jumping.run_jump_sweep`.
    fig : Figure, optional
        Figure to draw on (default: a new 11 × 4.4 in one).

    Returns
    -------
    Figure
    """
    alpha, rho = sweep.front_leg_angle_deg, sweep.stiffness_ratio
    gap = sweep.launch_minus_aim_deg()
    fig = figure(fig, (11.0, 4.4))
    ax_kind, ax_gap = fig.subplots(1, 2, sharey=True)
    jump_type_axes(ax_kind, alpha, rho, sweep.jump_types())
    title(ax_kind, "a", "jump type")
    limit = float(np.nanmax(np.abs(gap))) if np.any(np.isfinite(gap)) else 1.0
    mesh = ax_gap.pcolormesh(
        alpha, rho, gap, cmap="RdBu_r", shading="nearest", vmin=-limit, vmax=limit
    )
    fig.colorbar(mesh, ax=ax_gap, label="launch − aim (deg); > 0 steeper than the aim")
    ax_gap.set(xlabel=_ALPHA_LABEL, yscale="log")
    title(ax_gap, "b", "launch angle relative to the spring's line of action")
    return fig
