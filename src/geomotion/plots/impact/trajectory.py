"""The figure of one full hybrid bounce: path, contact zoom, stretch and tension, velocities.

It draws a :class:`~geomotion.impact.TrajectoryView` (:func:`geomotion.impact.trajectory_view`),
which holds the attachment path, the flight after the bounce and the contact profile; nothing
is integrated or evaluated here.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from geomotion._typing import FloatArray
from geomotion.impact import BounceResult, TrajectoryView, attachment_points
from geomotion.plots.impact._common import new_figure, panel_title

__all__ = ["hybrid_trajectory_figure"]


def _puck_outline(ax: Axes, state: FloatArray, radius: float, ell: float, **kw: object) -> None:
    ax.add_patch(Circle((state[0], state[1]), radius, fill=False, **kw))  # type: ignore[arg-type]
    tip = attachment_points(state, ell)[0]
    ax.plot(
        [state[0], tip[0]],
        [state[1], tip[1]],
        color=str(kw.get("edgecolor", kw.get("color", "k"))),
        lw=0.8,
    )


def _paths(ax: Axes, view: TrajectoryView) -> None:
    """Centre and attachment paths, the tether at both transitions, the taut circle."""
    run, rec = view.run, view.run.first_bounce
    states, taut = np.asarray(run.states), np.asarray(run.phase) == 1
    post, att, att_post = view.after.states, view.attachment, view.attachment_after
    ax.plot(states[~taut, 0], states[~taut, 1], color="0.35", lw=1.4, label="centre, slack")
    ax.plot(states[taut, 0], states[taut, 1], color="C3", lw=2.6, label="centre, taut")
    ax.plot(post[:, 0], post[:, 1], color="0.35", lw=1.4, ls="--", label="centre, after")
    ax.plot(att[:, 0], att[:, 1], color="C0", lw=0.9, label="attachment point")
    ax.plot(att_post[:, 0], att_post[:, 1], color="C0", lw=0.9, ls="--")
    for row, colour in ((rec.state_taut, "C2"), (rec.state_slack, "C1")):
        a = attachment_points(row, run.puck.attachment_radius)[0]
        ax.plot([0.0, a[0]], [0.0, a[1]], color=colour, lw=1.0)
    tt = np.linspace(0.0, 2.0 * math.pi, 720)
    length = run.tether.length
    ax.plot(length * np.cos(tt), length * np.sin(tt), color="0.6", lw=0.7, ls=":")
    ax.plot(0.0, 0.0, "k^", ms=8)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.grid(alpha=0.3)


def _world_panel(ax: Axes, view: TrajectoryView, title: str) -> None:
    run, rec = view.run, view.run.first_bounce
    radius, ell = run.puck.radius, run.puck.attachment_radius
    _paths(ax, view)
    ax.plot([], [], color="C2", lw=1.0, label="tether at slack→taut")
    ax.plot([], [], color="C1", lw=1.0, label="tether at taut→slack")
    ax.plot([], [], "k^", ms=8, label="anchor")
    ax.plot([], [], color="0.6", lw=0.7, ls=":", label="|attachment| = L₀ (taut)")
    _puck_outline(ax, rec.state_taut, radius, ell, edgecolor="C2", lw=1.2)
    _puck_outline(ax, rec.state_slack, radius, ell, edgecolor="C1", lw=1.2)
    pts = np.vstack([np.asarray(run.states)[:, :2], view.after.states[:, :2], [[0.0, 0.0]]])
    lo, hi = pts.min(axis=0) - 2 * radius, pts.max(axis=0) + 2 * radius
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.legend(fontsize=7, loc="upper left", framealpha=0.9)
    panel_title(ax, "a", f"path in the plane: {title}")


def _zoom_panel(ax: Axes, view: TrajectoryView, snapshots: int) -> None:
    run, rec = view.run, view.run.first_bounce
    radius, ell = run.puck.radius, run.puck.attachment_radius
    states = np.asarray(run.states)
    _paths(ax, view)
    taut_idx = np.nonzero(np.asarray(run.phase) == 1)[0]
    pick = np.linspace(taut_idx[0], taut_idx[-1], snapshots).round().astype(int)[1:-1]
    for idx in pick:
        _puck_outline(ax, states[idx], radius, ell, edgecolor="0.55", lw=0.8)
    _puck_outline(ax, rec.state_taut, radius, ell, edgecolor="C2", lw=1.5)
    _puck_outline(ax, rec.state_slack, radius, ell, edgecolor="C1", lw=1.5)
    c, span = np.asarray(rec.state_taut[:2]), 3.0 * radius
    ax.set_xlim(c[0] - span, c[0] + span)
    ax.set_ylim(c[1] - span, c[1] + span)
    ax.plot([], [], color="C2", lw=1.5, label="puck at slack→taut")
    ax.plot([], [], color="C1", lw=1.5, label="puck at taut→slack")
    ax.plot([], [], color="0.55", lw=0.8, label="puck during the stretch")
    if view.after.next_contact is not None:
        post = view.after.states
        ax.plot(post[-1, 0], post[-1, 1], "x", color="k", ms=8, label="next contact")
    ax.legend(fontsize=7, loc="lower left", framealpha=0.9)
    panel_title(ax, "b", "zoom on the contact (line: centre → attachment)")


def _stretch_panel(ax: Axes, view: TrajectoryView) -> None:
    prof, rec = view.profile, view.run.first_bounce
    t_ms = 1e3 * prof.t
    ax.plot(t_ms, 1e3 * prof.stretch, "o-", color="C0", ms=3, lw=1.6, label="stretch L − L₀")
    ax.set_xlabel("time since slack→taut (ms)")
    ax.set_ylabel("stretch L − L₀ (mm)", color="C0")
    ax.grid(alpha=0.3)
    ax2 = ax.twinx()
    ax2.plot(t_ms, prof.tension, "s", color="C3", ms=3, mfc="none", label="tension k(L−L₀) + cL̇")
    ax2.set_ylabel("tension (N)", color="C3")
    top = 1.08 * max(float(np.max(prof.stretch)), 1e-12)
    ax.set_ylim(0.0, 1e3 * top)
    ax2.set_ylim(0.0, max(view.run.tether.stiffness * top, 1.08 * float(np.max(prof.tension))))
    handles = ax.get_legend_handles_labels()[0] + ax2.get_legend_handles_labels()[0]
    ax.legend(handles=handles, fontsize=8, loc="lower center")
    panel_title(
        ax,
        "c",
        f"stretch and tension: contact {1e3 * rec.duration:.1f} ms, tether turns "
        f"{math.degrees(rec.tether_rotation):.2f}°",
    )


def _velocity_panel(ax: Axes, view: TrajectoryView, impulse: BounceResult | None) -> None:
    prof = view.profile
    tf = 1e3 * prof.t_velocity
    ax.plot(tf, prof.v_r, color="C0", lw=1.6, label="v_r (along the contact tether)")
    ax.plot(tf, prof.v_theta, color="C2", lw=1.6, label="v_θ (across it)")
    ax.set_xlabel("time since slack→taut (ms)")
    ax.set_ylabel("centre velocity (m/s)")
    ax.grid(alpha=0.3)
    ax_w = ax.twinx()
    ax_w.plot(tf, prof.omega, color="C3", lw=1.6, label="spin φ̇")
    ax_w.set_ylabel("spin φ̇ (rad/s)", color="C3")
    if impulse is not None:
        for value, colour, axis in (
            (impulse.v_r, "C0", ax),
            (impulse.v_theta, "C2", ax),
            (impulse.omega, "C3", ax_w),
        ):
            axis.axhline(value, color=colour, ls="--", lw=1.0)
        ax.plot([], [], color="0.3", ls="--", lw=1.0, label="impulse-model post-impact")
    handles = ax.get_legend_handles_labels()[0] + ax_w.get_legend_handles_labels()[0]
    ax.legend(handles=handles, fontsize=8, loc="center right")
    panel_title(ax, "d", "velocities through the contact")


def hybrid_trajectory_figure(
    view: TrajectoryView,
    *,
    title: str,
    impulse: BounceResult | None = None,
    snapshots: int = 5,
    fig: Figure | None = None,
) -> Figure:
    """A full hybrid bounce: the puck's path, the stretch and tension, and the velocities.

    Parameters
    ----------
    view : TrajectoryView
        A run with at least one bounce, started before the slack→taut transition, with the
        flight after it (:func:`geomotion.impact.trajectory_view`).
    title : str
        Geometry description for the panel titles.
    impulse : BounceResult, optional
        The impulse-model bounce of the same geometry, drawn as dashed post-impact levels.
    snapshots : int
        Puck outlines drawn during the taut phase.
    fig : Figure, optional
        Draw on this figure (default: a new one, 11.5 × 9.6 in).

    Returns
    -------
    Figure
    """
    fig = new_figure(fig, (11.5, 9.6))
    axes = fig.subplots(2, 2)
    _world_panel(axes[0, 0], view, title)
    _zoom_panel(axes[0, 1], view, snapshots)
    _stretch_panel(axes[1, 0], view)
    _velocity_panel(axes[1, 1], view, impulse)
    return fig
