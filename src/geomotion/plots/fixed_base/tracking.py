"""Figure 3.5 of the dissertation: torques of PD-tracked start–stop trajectories.

One column per tracking run (e.g. the geodesic and the biased geodesic): the top row shows each
motor's achieved torque (solid) against the plan's inverse-dynamics torque (dashed), the middle
row the squared effort ``‖u‖²`` achieved and planned; a bottom panel across all columns overlays
the achieved ``‖u‖²`` of every run (fig. 3.5e), with the plans' dashed for reference.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from geomotion.errors import InvalidParameterError
from geomotion.planning.tracking import TrackingResult

__all__ = ["plot_tracking"]

_LETTERS = "abcdefghijklmnopqrstuvwxyz"
_JOINT_COLOURS = ("C0", "C3", "C2", "C4", "C1", "C5")
_RUN_COLOURS = ("C0", "C3", "C2", "C4", "C1", "C5", "C6", "C7")


def _pretty(name: str) -> str:
    """Display name of a coordinate (``theta1`` → ``θ1``)."""
    for word, symbol in (("theta", "θ"), ("phi", "φ"), ("psi", "ψ")):
        if name.startswith(word):
            return symbol + name[len(word) :]
    return name


def _units(result: TrackingResult) -> tuple[str, str, str]:
    """Units of ``u``, of ``‖u‖²`` and of ``∫‖u‖² dt`` (empty strings when unknown or mixed)."""
    units = set(result.effort_units)
    if len(units) != 1:
        return "", "", ""
    unit = units.pop()
    squared = f"({unit})²" if "·" in unit or "/" in unit else f"{unit}²"
    return unit, squared, f"{squared}·s"


def _bracket(unit: str) -> str:
    return f" [{unit}]" if unit else ""


def _letter(ax: Axes, index: int) -> None:
    ax.set_title(f"({_LETTERS[index % 26]})", loc="left", fontweight="bold")


def _planned(result: TrackingResult, values: np.ndarray) -> np.ndarray:
    """The plan's values, blanked after its end (the plan says nothing about the settle time)."""
    end = float(result.t[0]) + result.duration
    out = np.array(values, dtype=float)
    out[result.t > end * (1 + 1e-12)] = np.nan
    return out


def _mark_end(ax: Axes, result: TrackingResult) -> None:
    """Dotted line at the end of the plan when the run continues past it (settle time)."""
    end = float(result.t[0]) + result.duration
    if float(result.t[-1]) > end * (1 + 1e-9):
        ax.axvline(end, color="0.5", ls=":", lw=0.8)


def _gain_units(result: TrackingResult) -> tuple[str, str]:
    """Units of ``K_P`` and ``K_D`` (empty when the effort or joint units are mixed)."""
    efforts, joints = set(result.effort_units), set(result.coordinate_units)
    if len(efforts) != 1 or len(joints) != 1:
        return "", ""
    effort, joint = efforts.pop(), joints.pop()
    return f" {effort}/{joint}", f" {effort}·s/{joint}"


def _title(results: Sequence[TrackingResult]) -> str:
    first = results[0]
    head = f"PD tracking of the {first.system}" if first.system else "PD tracking"
    keys = ("commands", "kp", "kd", "velocity_command", "viscous_friction", "coulomb_friction")
    if not all(all(r.parameters.get(k) == first.parameters.get(k) for k in keys) for r in results):
        return head
    p = first.parameters
    try:
        kp_unit, kd_unit = _gain_units(first)
        kp = ", ".join(f"{g:.3g}" for g in sorted(set(p["kp"])))
        kd = ", ".join(f"{g:.3g}" for g in sorted(set(p["kd"])))
        line = (
            f"{p['commands']} held angle commands over T = {first.duration:.3g} s\n"
            f"$K_P$ = {kp}{kp_unit},  $K_D$ = {kd}{kd_unit}\n"
            f"velocity command: {p['velocity_command']}"
        )
        if any(p["viscous_friction"]) or any(p["coulomb_friction"]):
            line += "; with joint friction"
    except (KeyError, TypeError):
        return head
    return f"{head}\n{line}"


def _efforts_panel(
    ax: Axes, run: TrackingResult, name: str, first: bool, effort: str, unit: str
) -> None:
    """Each motor's effort, achieved solid and planned dashed."""
    joints = run.coordinate_names or tuple(f"q{i + 1}" for i in range(run.u.shape[1]))
    for i, joint in enumerate(joints):
        colour = _JOINT_COLOURS[i % len(_JOINT_COLOURS)]
        ax.plot(run.t, run.u[:, i], color=colour, lw=1.3, label=f"{_pretty(joint)} achieved")
        ax.plot(
            run.t,
            _planned(run, run.u_planned[:, i]),
            color=colour,
            lw=1.1,
            ls="--",
            label=f"{_pretty(joint)} planned",
        )
    ax.axhline(0.0, color="0.75", lw=0.6, zorder=0)
    _mark_end(ax, run)
    ax.set_title(name)
    if run.constraint_violation > 1e-6:
        ax.text(
            0.99,
            0.03,
            f"leaves the path constraints by {run.constraint_violation:.2g}",
            transform=ax.transAxes,
            ha="right",
            va="bottom",
            fontsize="small",
            style="italic",
            color="0.3",
        )
    if first:
        ax.set_ylabel(f"{effort}{_bracket(unit)}")
    ax.legend(loc="best", fontsize="small", ncols=2)


def _squared_panel(
    ax: Axes, run: TrackingResult, first: bool, squared_unit: str, integral_unit: str
) -> None:
    """``‖u‖²`` achieved and planned of one run."""
    achieved = np.sum(run.u**2, axis=1)
    planned = _planned(run, np.sum(run.u_planned**2, axis=1))
    ax.plot(
        run.t,
        achieved,
        color="k",
        lw=1.3,
        label=f"achieved, ∫ = {run.torque_squared:.4g} {integral_unit}".rstrip(),
    )
    ax.plot(
        run.t,
        planned,
        color="0.45",
        lw=1.1,
        ls="--",
        label=f"planned, ∫ = {run.planned_torque_squared:.4g} {integral_unit}".rstrip(),
    )
    _mark_end(ax, run)
    if first:
        ax.set_ylabel(f"‖u‖²{_bracket(squared_unit)}")
    ax.set_ylim(bottom=0.0)
    ax.legend(loc="best", fontsize="small")


def _all_runs_panel(
    bottom: Axes,
    runs: Sequence[TrackingResult],
    names: Sequence[str],
    unit: str,
    squared_unit: str,
    integral_unit: str,
) -> None:
    """The achieved and planned ``‖u‖²`` of every run on one panel."""
    for j, (run, name) in enumerate(zip(runs, names, strict=True)):
        colour = _RUN_COLOURS[j % len(_RUN_COLOURS)]
        bottom.plot(
            run.t,
            np.sum(run.u**2, axis=1),
            color=colour,
            lw=1.4,
            label=f"{name} achieved, ∫ = {run.torque_squared:.4g} {integral_unit}".rstrip(),
        )
        bottom.plot(
            run.t,
            _planned(run, np.sum(run.u_planned**2, axis=1)),
            color=colour,
            lw=1.0,
            ls="--",
            alpha=0.7,
            label=f"{name} planned, ∫ = {run.planned_torque_squared:.4g} {integral_unit}".rstrip(),
        )
    _mark_end(bottom, runs[0])
    bottom.set_ylim(bottom=0.0)
    bottom.set_ylabel(f"‖u‖²{_bracket(squared_unit)}")
    bottom.set_xlabel("time [s]")
    quantity = "torque" if unit == "N·m" else "effort"
    bottom.set_title(f"squared {quantity} of all runs")
    bottom.legend(loc="best", fontsize="small", ncols=min(len(runs), 3))


def plot_tracking(
    results: Sequence[TrackingResult],
    labels: Sequence[str] | None = None,
    *,
    figsize: tuple[float, float] | None = None,
    fig: Figure | None = None,
) -> Figure:
    """Draw fig. 3.5: achieved vs planned torques and squared torques of tracking runs.

    Parameters
    ----------
    results : sequence of TrackingResult
        One column per run (e.g. geodesic and biased geodesic), all of the same mechanism.
    labels : sequence of str, optional
        Column titles and legend names; default each run's ``label``.
    figsize : (float, float), optional
        Figure size in inches; default ``(4.6 k + 0.6, 8.6)`` for ``k > 1`` runs, ``(5.2, 6.4)``
        for one.
    fig : Figure, optional
        Figure to draw into; default a new one of ``figsize``.

    Returns
    -------
    matplotlib.figure.Figure
        Rows: (1) torque of each motor, achieved solid and planned dashed, N·m; (2) ``‖u‖²``
        achieved and planned, (N·m)²; (3) for more than one run, across all columns, the achieved
        ``‖u‖²`` of every run with its ``∫‖u‖² dt`` in the legend. Time in s on shared axes.

    Raises
    ------
    InvalidParameterError
        No results, or a ``labels`` of the wrong length.
    """
    runs = list(results)
    if not runs:
        raise InvalidParameterError("plot_tracking needs at least one TrackingResult")
    if not all(isinstance(r, TrackingResult) for r in runs):
        raise InvalidParameterError("results must be TrackingResult objects")
    if labels is None:
        names = [r.label for r in runs]
    else:
        names = [str(x) for x in labels]
        if len(names) != len(runs):
            raise InvalidParameterError(
                f"labels must give one name per result ({len(runs)}), got {len(names)}"
            )
    k = len(runs)
    compare = k > 1  # the all-runs panel only compares; for one run it would repeat (b)
    if fig is None:
        height = 8.6 if compare else 6.4
        fig = Figure(figsize=figsize or (4.6 * k + 0.6, height), layout="constrained")
    grid = fig.add_gridspec(
        3 if compare else 2, k, height_ratios=(1.0, 1.0, 1.1) if compare else (1.0, 1.0)
    )
    top: list[Axes] = []
    mid: list[Axes] = []
    for j in range(k):
        share_x = top[0] if top else None
        top.append(fig.add_subplot(grid[0, j], sharex=share_x, sharey=top[0] if top else None))
        mid.append(fig.add_subplot(grid[1, j], sharex=top[0], sharey=mid[0] if mid else None))
    bottom = fig.add_subplot(grid[2, :], sharex=top[0]) if compare else mid[0]

    unit, squared_unit, integral_unit = _units(runs[0])
    effort = runs[0].effort_label or "effort"
    for j, (run, name) in enumerate(zip(runs, names, strict=True)):
        _efforts_panel(top[j], run, name, j == 0, effort, unit)
        _letter(top[j], 2 * j)
        _squared_panel(mid[j], run, j == 0, squared_unit, integral_unit)
        _letter(mid[j], 2 * j + 1)
    if compare:
        _all_runs_panel(bottom, runs, names, unit, squared_unit, integral_unit)
        _letter(bottom, 2 * k)
    else:
        bottom.set_xlabel("time [s]")
    for ax in top + (mid if compare else []):
        ax.tick_params(labelbottom=False)
    for ax in top[1:] + mid[1:]:
        ax.tick_params(labelleft=False)
    t_min = min(float(r.t[0]) for r in runs)
    t_max = max(float(r.t[-1]) for r in runs)
    bottom.set_xlim(t_min, t_max)
    fig.suptitle(_title(runs))
    return fig
