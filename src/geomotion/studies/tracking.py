"""PD tracking of the Minitaur's geodesic and biased-geodesic plans (§3.4.3, fig. 3.5)."""

from __future__ import annotations

import os
from typing import Any

import geomotion as gm
from geomotion.planning.tracking import TrackingResult, simulate_tracking
from geomotion.plots.fixed_base.tracking import plot_tracking
from geomotion.studies.section import CHAPTERS, Claim, FigureItem, Section, Study, Table
from geomotion.sweeps import run_sweep

__all__ = ["tracking_study", "tracking_claims"]

_START, _GOAL, _DURATION = (0.14, -0.24), (-0.14, -0.24), 0.42


def _row(label: str, gains: str, run: TrackingResult) -> list[Any]:
    task = run.task_error_max
    return [
        label,
        gains,
        run.planned_torque_squared,
        run.torque_squared,
        run.torque_squared / run.planned_torque_squared,
        run.joint_error_max,
        float("nan") if task is None else task,
        run.constraint_violation,
    ]


_PLANS = {"geodesic": "geodesic", "biased geodesic": "torque"}
"""The tracked plans: their names in the section and their costs."""


def _plan_and_track(job: dict[str, Any], seed: int) -> dict[str, Any]:
    """Plan one Minitaur trajectory and track it at every ``(Kp, Kd, b)`` of ``job``.

    A sweep point (:func:`geomotion.sweeps.run_sweep`): the two plans run side by side on a
    two-core machine, each in its own process.
    """
    leg = gm.get_system("minitaur")
    p = gm.plan(leg, start=_START, goal=_GOAL, duration=_DURATION, cost=job["cost"],
                knots=job["knots"])  # fmt: skip
    return {
        "runs": [
            simulate_tracking(
                leg,
                p,
                commands=job["commands"],
                kp=kp,
                kd=kd,
                viscous_friction=friction,
                label=job["name"],
            )  # fmt: skip
            for kp, kd, friction in job["settings"]
        ]
    }


def _track_plans(jobs: list[dict[str, Any]]) -> dict[str, list[TrackingResult]]:
    """Each job's runs by plan name, the jobs side by side where there are the cores.

    One worker process per job (each with one BLAS thread, :mod:`geomotion.sweep_executors`),
    or one job after the other on one core; a worker runs the same code, so the same numbers.
    """
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not on Linux
        cores = os.cpu_count() or 1
    workers = min(cores, len(jobs))
    gm.get_system("minitaur")  # built (or kept) here: forked workers inherit it
    executor = "process" if workers > 1 else "serial"
    rows = run_sweep(_plan_and_track, jobs, executor=executor,
                     workers=workers if workers > 1 else None, progress=False)  # fmt: skip
    return {job["name"]: row["runs"] for job, row in zip(jobs, rows, strict=True)}


def tracking_claims(
    default: dict[str, TrackingResult], stiff: dict[str, TrackingResult], stiff_gains: str
) -> list[Claim]:
    """Fig. 3.5's statement, checked at the published and at stiffer gains.

    Parameters
    ----------
    default, stiff : dict of str to TrackingResult
        The ``"geodesic"`` and ``"biased geodesic"`` runs at the dissertation's gains and at
        stiffer ones.
    stiff_gains : str
        How the stiffer gains are named in the claim.

    Returns
    -------
    list of Claim
        Whether the tracked biased geodesic needs less ∫‖u‖² than the tracked geodesic, and
        whether the published gains track the plans closely (max joint error below 0.05 rad).
    """
    claims = []
    for runs, gains in ((default, "Kp = 0.9, Kd = 0.025"), (stiff, stiff_gains)):
        geo, biased = runs["geodesic"].torque_squared, runs["biased geodesic"].torque_squared
        claims.append(
            Claim.holds(
                f"tracked with {gains}, the biased geodesic needs less squared torque",
                "§3.4.3, fig. 3.5e",
                condition=biased < geo,
                ours=f"∫‖u‖² {biased:.4f} against {geo:.4f} (N·m)²·s",
            )
        )
    worst = max(r.joint_error_max for r in default.values())
    claims.append(
        Claim.holds(
            "PD control at the published gains follows the plans",
            "§3.4.3, fig. 3.5",
            condition=worst < 0.05,
            ours=f"max joint error {worst:.2f} rad (threshold 0.05 rad)",
            note="the published gains may be in motor-driver units",
        )
    )
    return claims


def tracking_study(
    quick: bool = False,
    knots: int = 100,
    commands: int = 384,
    gains: tuple[tuple[float, float], ...] = ((0.9, 0.025), (27.0, 0.41)),
    viscous_friction: float = 0.002,
) -> Section:
    """Simulate PD tracking (no feed-forward) of both Minitaur plans at several gains.

    Parameters
    ----------
    quick : bool
        Use 30-knot plans.
    knots : int
        Knots of the plans.
    commands : int
        Angle commands over 0.42 s (384 in the dissertation).
    gains : tuple of (Kp, Kd)
        The dissertation's gains (N·m/rad, N·m·s/rad) first, then stiffer ones.
    viscous_friction : float
        Joint friction of the friction run, N·m·s/rad.

    Returns
    -------
    Section
    """
    k = 30 if quick else knots
    settings = [(kp, kd, 0.0) for kp, kd in gains] + [
        (gains[-1][0], gains[-1][1], viscous_friction)
    ]
    tracked = _track_plans(
        [{"name": name, "cost": cost, "knots": k, "commands": commands, "settings": settings}
         for name, cost in _PLANS.items()]
    )  # fmt: skip
    rows: list[list[Any]] = []
    figures: list[FigureItem] = []
    numbers: dict[str, Any] = {}
    runs: dict[tuple[float, float, float], dict[str, TrackingResult]] = {}
    for index, (kp, kd, friction) in enumerate(settings):
        pair = {name: tracked[name][index] for name in _PLANS}
        runs[(kp, kd, friction)] = pair
        tag = f"Kp={kp:g}, Kd={kd:g}" + (f", b={friction:g}" if friction else "")
        for name, run in pair.items():
            rows.append(_row(name, tag, run))
            numbers[f"{name} | {tag}"] = {
                "planned_torque_squared": run.planned_torque_squared,
                "achieved_torque_squared": run.torque_squared,
                "joint_error_max": run.joint_error_max,
                "task_error_max": run.task_error_max,
            }
    for index, (kp, kd, friction) in enumerate(settings[: len(gains)]):
        pair = runs[(kp, kd, friction)]
        which = "the dissertation's gains" if index == 0 else "stiffer gains"
        figures.append(
            FigureItem(
                f"fig_3_5_tracking_kp{kp:g}",
                plot_tracking(list(pair.values())),
                f"PD tracking without feed-forward, {commands} angle commands held over 0.42 s, "
                f"{which} (Kp = {kp:g} N·m/rad, Kd = {kd:g} N·m·s/rad): achieved motor torques "
                "(solid) against each plan's inverse-dynamics torques (dashed), the squared "
                "torque, and both runs' achieved squared torque overlaid (fig. 3.5e). The width "
                "of the "
                "achieved curves is the ripple of the held commands through the P term.",
            )
        )
    default = runs[settings[0]]
    stiff = runs[settings[len(gains) - 1]]
    claims = tracking_claims(default, stiff, f"Kp = {gains[-1][0]:g}, Kd = {gains[-1][1]:g}")
    paragraphs = [
        "Each plan is sampled into joint-angle commands held between instants and tracked by "
        "joint PD control around the command (velocity reference: the backward difference of "
        "consecutive commands), with no torque feed-forward, through the full forward dynamics "
        "M q̈ + C q̇ = τ (§3.4.3).",
        "At the dissertation's gains the loop is slower than the motion (rotation-mode period "
        "≈ 1.1 s against 0.42 s), so both runs lag far behind their plans "
        f"(max joint error {default['geodesic'].joint_error_max:.2f} and "
        f"{default['biased geodesic'].joint_error_max:.2f} rad) and the achieved torque reflects "
        "the lag rather than the plan. The published gains may be in motor-driver units; with "
        f"stiffer gains (Kp = {gains[-1][0]:g}, Kd = {gains[-1][1]:g}) tracking is close "
        f"(max joint error {stiff['biased geodesic'].joint_error_max:.3f} rad) and the "
        f"biased geodesic {'needs' if claims[1].verdict == 'reproduced' else 'does not need'} "
        f"less squared torque than the geodesic, as in fig. 3.5 ({claims[1].ours}; "
        f"{claims[1].verdict}), also with joint friction. At the published gains the "
        f"comparison is {claims[0].verdict} ({claims[0].ours}).",
    ]
    return Section(
        title="PD tracking of the Minitaur trajectories (fig. 3.5)",
        paragraphs=paragraphs,
        tables=[
            Table(
                "Tracking 384 commands over 0.42 s (∫‖u‖² in (N·m)²·s; errors in rad and m)",
                [
                    "plan",
                    "gains",
                    "planned ∫‖u‖²",
                    "achieved ∫‖u‖²",
                    "achieved/planned",
                    "max joint error",
                    "max toe error",
                    "constraint violation",
                ],
                rows,
            )
        ],
        figures=figures,
        numbers=numbers,
        claims=claims,
    )


STUDIES: list[Study] = [
    Study(CHAPTERS[1], tracking_study),  # chapter 3
]
"""This module's report studies, in report order."""
