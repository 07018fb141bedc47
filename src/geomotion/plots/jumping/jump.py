"""Figures of one simulated jump (fig. 6.4; ``geomotion jump --plot``).

Every function takes a :class:`~geomotion.jumping.JumpResult`, draws its sampled trajectory and
ground reactions (nothing is simulated here) and returns the Axes or Figure it drew on.
Lengths in m, forces in N, times in ms, angles in degrees.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from geomotion.errors import InvalidParameterError
from geomotion.jumping import PHASE_NAMES, JumpResult, knee_position
from geomotion.plots.jumping._style import PHASE_COLORS, figure, title

__all__ = [
    "ground_reaction_axes",
    "jump_figure",
    "jump_path_axes",
    "phase_path_axes",
    "sample_jump_figure",
    "stance_axes",
]


def _stance(result: JumpResult) -> np.ndarray:
    """Mask of the trajectory samples from release to take-off."""
    return np.asarray(result.trajectory.t, dtype=float) <= result.takeoff_time + 1e-12


def jump_path_axes(result: JumpResult, ax: Axes) -> Axes:
    """The body's path through stance and flight, the aim direction and both feet.

    Parameters
    ----------
    result : JumpResult
        A simulated jump (its trajectory holds the flight arc).
    ax : Axes
        Where to draw.

    Returns
    -------
    Axes
        ``ax``, equal aspect, x and height in m.
    """
    traj = result.trajectory
    pos = np.asarray(traj.position, dtype=float)
    stance = _stance(result)
    flight = np.asarray(traj.phase) == PHASE_NAMES.index("flight")
    ax.plot(pos[stance, 0], pos[stance, 1], color="k", lw=1.5, label="body (stance)")
    ax.plot(pos[flight, 0], pos[flight, 1], color="tab:blue", lw=1.2, label="flight")
    start = np.asarray(result.initial_body_position, dtype=float)
    reach = 6.0 * float(np.hypot(*(np.asarray(result.takeoff_body_position) - start)))
    aim = result.aim_angle
    ax.plot(
        [start[0], start[0] + reach * math.cos(aim)],
        [start[1], start[1] + reach * math.sin(aim)],
        "--",
        color="tab:green",
        label=f"aim {result.aim_angle_deg:.1f}°",
    )
    ax.plot(*np.asarray(result.front_foot_position), "k^", label="front foot")
    ax.plot(0, 0, "ks", label="rear foot")
    ax.set(xlabel="x (m)", ylabel="height y (m)", aspect="equal")
    ax.legend(fontsize=8)
    ax.set_title(
        f"(a) {result.jump_type} jump: launch {result.launch_angle_deg:.1f}°, "
        f"distance {result.distance:.2f} m",
        fontsize=10,
    )
    return ax


def ground_reaction_axes(result: JumpResult, ax: Axes, *, letter: str = "b") -> Axes:
    """Normal and friction ground reactions on both feet against time, phases shaded.

    Parameters
    ----------
    result : JumpResult
        A simulated jump; its trajectory's ``front_reaction`` and ``rear_reaction`` are drawn.
    ax : Axes
        The panel to draw the forces on.
    letter : str
        Panel letter of the title.

    Returns
    -------
    Axes
        ``ax``: time from release in ms (to 1.1 × the take-off time), force in N.
    """
    traj = result.trajectory
    t = np.asarray(traj.t, dtype=float)
    front = np.asarray(traj.front_reaction, dtype=float)
    rear = np.asarray(traj.rear_reaction, dtype=float)
    t_end = result.takeoff_time
    shown = t <= t_end * 1.1 + 1e-12
    for p in result.phases:
        ax.axvspan(1e3 * p.start, 1e3 * p.end, color=PHASE_COLORS[p.name], alpha=0.15, lw=0)
        ax.text(
            1e3 * 0.5 * (p.start + p.end),
            0.02,
            p.name,
            ha="center",
            va="bottom",
            fontsize=8,
            transform=ax.get_xaxis_transform(),
        )
    ms = 1e3 * t[shown]
    ax.plot(ms, front[shown, 1], "-", color="tab:blue", label="front foot, normal")
    ax.plot(ms, front[shown, 0], "--", color="tab:blue", label="front foot, friction")
    ax.plot(ms, rear[shown, 1], "-", color="tab:orange", label="rear foot, normal")
    ax.plot(ms, rear[shown, 0], "--", color="tab:orange", label="rear foot, friction")
    ax.axhline(0.0, color="0.3", lw=0.8)
    ax.axvline(1e3 * t_end, color="k", lw=0.8, ls=":")
    ax.set_xlabel("time from release (ms)")
    ax.set_ylabel("ground reaction (N)")
    ax.legend(fontsize=7, loc="upper right")
    ax.grid(True, alpha=0.3)
    title(ax, letter, "ground reactions (take-off dotted)")
    return ax


def jump_figure(result: JumpResult, *, fig: Figure | None = None) -> Figure:
    """One jump (``geomotion jump --plot``): (a) the path to landing, (b) the ground reactions.

    Parameters
    ----------
    result : JumpResult
        A simulated jump.
    fig : Figure, optional
        Figure to draw on (default: a new 11 × 4.2 in one).

    Returns
    -------
    Figure
    """
    fig = figure(fig, (11.0, 4.2))
    ax_path, ax_force = fig.subplots(1, 2)
    jump_path_axes(result, ax_path)
    ground_reaction_axes(result, ax_force)
    return fig


def _instants(result: JumpResult, count: int) -> list[int]:
    """Sample indices spread over the stance phases (release to take-off)."""
    t = np.asarray(result.trajectory.t, dtype=float)
    targets = np.linspace(0.0, result.takeoff_time, count)
    idx = np.nonzero(t <= result.takeoff_time + 1e-15)[0]
    return sorted({int(idx[np.argmin(np.abs(t[idx] - s))]) for s in targets})


def phase_path_axes(result: JumpResult, ax: Axes, *, stance_only: bool = False) -> Axes:
    """The body path as dots coloured by phase, over the ground line.

    Parameters
    ----------
    result : JumpResult
        A simulated jump; its trajectory's ``position`` and ``phase`` are drawn.
    ax : Axes
        The panel to draw the path on.
    stance_only : bool
        Only the samples from release to take-off.

    Returns
    -------
    Axes
        ``ax``, x and y in m, equal aspect.
    """
    traj = result.trajectory
    pos = np.asarray(traj.position, dtype=float)
    phase = np.asarray(traj.phase)
    mask = _stance(result) if stance_only else np.ones(len(phase), dtype=bool)
    for k, name in enumerate(PHASE_NAMES):
        sel = (phase == k) & mask
        if np.any(sel):
            ax.plot(pos[sel, 0], pos[sel, 1], ".", ms=2.5, color=PHASE_COLORS[name])
    ax.axhline(0.0, color="0.3", lw=1.0)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    return ax


def stance_axes(result: JumpResult, ax: Axes, *, instants: int = 5) -> Axes:
    """Stance close-up: the legs at ``instants`` times from release to take-off, and the aim.

    Parameters
    ----------
    result : JumpResult
        A simulated jump.
    ax : Axes
        Where to draw (on top of :func:`phase_path_axes` with ``stance_only=True``).
    instants : int
        How many leg configurations to draw (>= 2), light (release) to dark (take-off).

    Returns
    -------
    Axes
        ``ax``, limits set around the stance path and both feet, m.
    """
    if instants < 2:
        raise InvalidParameterError(f"`instants` must be >= 2 (got {instants})")
    jumper, traj = result.jumper, result.trajectory
    t, pos = np.asarray(traj.t, dtype=float), np.asarray(traj.position, dtype=float)
    phase = np.asarray(traj.phase)
    foot = np.asarray(result.front_foot_position, dtype=float)
    idx = _instants(result, instants)
    for i, shade in zip(idx, np.linspace(0.85, 0.0, len(idx)), strict=True):
        body, name, col = pos[i], PHASE_NAMES[int(phase[i])], str(float(shade))
        if name in ("vaulting", "unsupported"):
            knee = knee_position(body, jumper)
            ax.plot([0.0, knee[0], body[0]], [0.0, knee[1], body[1]], "-", color=col, lw=1.6)
            ax.plot([knee[0]], [knee[1]], "o", color=col, ms=3)
        if name in ("vaulting", "pivoting"):
            ax.plot([body[0], foot[0]], [body[1], foot[1]], "-", color=col, lw=1.6)
        ax.plot([body[0]], [body[1]], "o", color=col, ms=6, mec="k")
    for i in (idx[0], idx[-1]):
        ax.annotate(
            f"{1e3 * t[i]:.0f} ms", pos[i], xytext=(5, -10), textcoords="offset points", fontsize=7
        )
    ax.plot([0.0, foot[0]], [0.0, 0.0], "k^", ms=7)
    title(ax, "a", "stance: legs from release to take-off")
    beta, reach = result.aim_angle, 1.3 * jumper.max_leg_length
    ax.plot(
        [0.0, reach * math.cos(beta)],
        [0.0, reach * math.sin(beta)],
        ":",
        color="k",
        lw=1.0,
        label=f"aim β = {math.degrees(beta):.0f}°",
    )
    ax.legend(fontsize=7, loc="upper left")
    pts = np.vstack([pos[_stance(result)], [[0.0, 0.0]], [foot]])
    pad = 0.15 * jumper.max_leg_length
    ax.set_xlim(float(pts[:, 0].min()) - pad, float(pts[:, 0].max()) + pad)
    ax.set_ylim(-0.3 * pad, float(pts[:, 1].max()) + 2.0 * pad)
    ax.set_aspect("equal", adjustable="box")  # keep both limits; the panel's box adapts
    return ax


def sample_jump_figure(
    result: JumpResult, *, instants: int = 5, fig: Figure | None = None
) -> Figure:
    """A jump's stages (fig. 6.4): legs at a few instants, the full path and ground reactions.

    Panel (a) is the stance close-up (:func:`stance_axes`), (b) the whole path to landing
    coloured by phase (:func:`phase_path_axes`), (c) the ground reactions on both feet
    (:func:`ground_reaction_axes`).

    Parameters
    ----------
    result : JumpResult
        A jump from :func:`geomotion.jumping.simulate_jump`.
    instants : int
        How many leg configurations to draw (>= 2).
    fig : Figure, optional
        Figure to draw on (default: a new 13 × 4.3 in one).

    Returns
    -------
    Figure
    """
    if instants < 2:
        raise InvalidParameterError(f"`instants` must be >= 2 (got {instants})")
    fig = figure(fig, (13.0, 4.3))
    ax_s, ax_f, ax_r = fig.subplots(1, 3, gridspec_kw={"width_ratios": [1.0, 1.3, 1.2]})
    phase_path_axes(result, ax_s, stance_only=True)
    phase_path_axes(result, ax_f)
    stance_axes(result, ax_s, instants=instants)
    title(ax_f, "b", f"path: launch {result.launch_angle_deg:.1f}°, {result.jump_type}")
    ax_f.plot([result.apex_position[0]], [result.apex_position[1]], "kv", ms=5)
    phase = np.asarray(result.trajectory.phase)
    handles = [
        Line2D([], [], ls="none", marker="o", color=PHASE_COLORS[n], label=n)
        for k, n in enumerate(PHASE_NAMES)
        if np.any(phase == k)
    ]
    ax_f.legend(handles=handles, fontsize=8, loc="upper right")
    ground_reaction_axes(result, ax_r, letter="c")
    return fig
