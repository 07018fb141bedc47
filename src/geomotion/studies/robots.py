"""The geometry of ch. 3 on real arms: Panda and UR5 from their URDFs, with gravity and limits.

For a start–stop move of each arm (T = 1 s, URDF velocity limits, gravity 9.81 m/s²): the
biased geodesic (min ∫‖τ‖², gravity included), the geodesic (min IC_F, the inertial metric's),
the biased geodesic planned without gravity, and the joint-space quintic a user would write —
every cost of each side by side; the end-effector paths in 3-D with the torque ellipsoids of the
end effector along the biased geodesic; and the same Panda problem solved by Drake, both answers
re-scored by Pinocchio.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from geomotion.costs import trajectory_costs
from geomotion.planning import plan
from geomotion.planning.task_ellipsoids import task_ellipsoids
from geomotion.plots.fixed_base.robot import plot_robot_motions
from geomotion.studies.section import CHAPTERS, Claim, FigureItem, Section, Study, Table
from geomotion.trajectory import AnyTrajectory

__all__ = ["robot_arms_study", "robot_claims", "MOVES", "STUDIES"]

MOVES: dict[str, tuple[float, ...]] = {
    "panda": (1.0, 1.0, 0.0, 0.75, 0.0, 1.0, 0.0),  # joints 1, 2, 4, 6 (rad) from home
    "ur5": (1.2, 0.6, -0.9, 0.6, 0.8, 0.0),
}
"""Each arm's move, ``q_goal − home`` (rad)."""
_DURATION = 1.0
#: how the arms are written in prose
_DISPLAY = {"panda": "Panda", "ur5": "UR5"}
_HEADER = ("plan", "∫‖τ‖² (g) [N²m²s]", "∫‖τ‖² (no g) [N²m²s]", "IC_F [N²m²s]",
           "path length [√(kg)·m]", "peak speed / limit")  # fmt: skip


def _motions(name: str, knots: int, quick: bool) -> tuple[Any, dict[str, AnyTrajectory], Any]:
    """The robot, its plans by label, and the weightless twin (for the no-gravity costs)."""
    from geomotion.robots import load_robot

    robot, weightless = load_robot(name), load_robot(name, gravity=0.0)
    start = robot.home
    goal = start + np.asarray(MOVES[name])
    common = {"start_q": start, "goal_q": goal, "duration": _DURATION, "knots": knots}
    from geomotion.robots.comparison import quintic_trajectory

    motions: dict[str, AnyTrajectory] = {
        "biased geodesic": plan(robot, cost="torque", jit=not quick, **common).trajectory
    }
    if not quick:
        motions["geodesic"] = plan(robot, cost="geodesic", jit=False, **common).trajectory
        motions["biased geodesic without gravity"] = plan(
            weightless, cost="torque", jit=False, **common
        ).trajectory
        motions["biased geodesic, no speed limits"] = plan(
            robot, cost="torque", max_velocity=np.inf, **common
        ).trajectory
    motions["joint-space quintic"] = quintic_trajectory(start, goal, _DURATION)
    return robot, motions, weightless


def _rows(robot: Any, weightless: Any, motions: dict[str, AnyTrajectory]) -> list[list[Any]]:
    rows = []
    limits = robot.velocity_limit
    for label, traj in motions.items():
        heavy, light = trajectory_costs(robot, traj), trajectory_costs(weightless, traj)
        _q, qd, _a = traj.evaluate(traj.sample(2001))
        rows.append([label, heavy.torque_squared, light.torque_squared, heavy.inertial_cost,
                     heavy.path_length, float(np.max(np.abs(qd) / limits))])  # fmt: skip
    return rows


def robot_claims(
    rows: dict[str, list[list[Any]]], equality: float, weightless_arm: str = "panda"
) -> list[Claim]:
    """The thesis of §3.3 checked on real arms.

    Parameters
    ----------
    rows : dict of str to list of rows
        Per robot, the rows of the cost table (:data:`_HEADER` order).
    equality : float
        ``|∫‖τ‖² − IC_τ| / IC_τ`` of the weightless biased geodesic of ``weightless_arm``.
    weightless_arm : str
        The arm whose weightless twin gave ``equality``.

    Returns
    -------
    list of Claim
    """
    claims = []
    for name, table in rows.items():
        costs = {row[0]: row[1] for row in table if row[5] <= 1.05}  # within the speed limits
        best = min(costs, key=costs.__getitem__)
        claims.append(
            Claim.holds(
                f"on the {_DISPLAY.get(name, name)}, the biased geodesic needs the least ∫‖τ‖² "
                "(gravity included)",
                "§3.3, eq. (3.12), on a URDF arm",
                condition=best == "biased geodesic",
                ours=", ".join(f"{k} {v:.5g}" for k, v in costs.items()),
                dissertation="the biased geodesic minimises actuator effort",
            )
        )
        inertial = {row[0]: row[3] for row in table}
        if "geodesic" in inertial:
            claims.append(
                Claim.holds(
                    f"on the {_DISPLAY.get(name, name)}, the geodesic has the least IC_F",
                    "§3.3, eq. (3.11), on a URDF arm",
                    condition=min(inertial, key=inertial.__getitem__) == "geodesic",
                    ours=", ".join(f"{k} {v:.5g}" for k, v in inertial.items()),
                    dissertation="geodesics minimise the inertial cost",
                )
            )
    claims.append(
        Claim.holds(
            f"without gravity, ∫‖τ‖² of a {_DISPLAY.get(weightless_arm, weightless_arm)} motion "
            "equals its everted-metric "
            "cost IC_τ",
            "eq. (3.6), on a URDF arm",
            condition=equality < 1e-8,
            ours=f"relative difference {equality:.2g}",
            dissertation="IC_τ = ∫‖τ‖² dt",
        )
    )
    return claims


def _peer_table(comparison: Any) -> Table:
    data = comparison.to_dict()
    met = "met" if data["cost_gap"] <= 1e-3 and data["speedup"] >= 10 else "not met"
    rows = [
        ["geomotion (exact Hessian, compiled)", data["scores"]["geomotion"],
         data["times"]["geomotion_solve_s"], data["iterations"]["geomotion"],
         data["peak_speed_ratio"]["geomotion"]],
        ["Drake DirectCollocation + IPOPT (gradients)", data["scores"]["drake"],
         data["times"]["drake_solve_s"], data["iterations"]["drake"],
         data["peak_speed_ratio"]["drake"]],
        ["joint-space quintic", data["scores"]["quintic"], float("nan"), 0,
         data["peak_speed_ratio"]["quintic"]],
    ]  # fmt: skip
    return Table(
        f"Panda start–stop, T = 1 s, {comparison.knots} knots, URDF velocity limits: "
        f"∫‖τ‖² re-scored by Pinocchio (2001 samples). geomotion/Drake − 1 = "
        f"{data['cost_gap']:+.2%}, Drake's solve time / geomotion's = {data['speedup']:.1f}× "
        f"(target: ≤ +0.1 % and ≥ 10×: {met})",
        ("solver", "∫‖τ‖² [N²m²s]", "solve [s]", "iterations", "peak speed / limit"),
        rows,
    )


def robot_arms_study(quick: bool = False) -> Section:
    """Biased geodesics, geodesics and quintics on the Panda and the UR5, and the Drake peer.

    Parameters
    ----------
    quick : bool
        The UR5 only (6 joints: interpreted, no compile), 25 knots, biased geodesic and
        quintic, no peer (a smoke test of the pipeline).

    Returns
    -------
    Section
    """
    knots = 25 if quick else 50
    names = ("ur5",) if quick else ("panda", "ur5")
    section = Section("URDF arms: the biased geodesic on the Panda and the UR5")
    section.paragraphs.append(
        "The arms come from example-robot-data's URDFs; adam-robotics gives M(q), C(q, q̇) q̇ "
        "and g(q) as CasADi functions (checked against Pinocchio to 1e-10 in the tests). Each "
        f"arm moves rest to rest from its home pose in T = {_DURATION:g} s with its URDF "
        "velocity limits (enforced at the knots and quadrature nodes) and joint limits. "
        "∫‖τ‖² (g) includes the weight the motors hold; (no g) is the inertial part, the "
        "dissertation's geometry. Peak speed over the limit is on 2001 samples; the plan "
        "without speed limits shows why they are essential (and is left out of the "
        "comparison of torque costs, which is among motions within the limits)."
    )
    all_rows: dict[str, list[list[Any]]] = {}
    equality = float("nan")
    for name in names:
        robot, motions, weightless = _motions(name, knots, quick)
        rows = _rows(robot, weightless, motions)
        all_rows[name] = rows
        label = _DISPLAY.get(name, name)
        section.tables.append(Table(f"{label}: the same move, {len(rows)} plans", _HEADER, rows))
        biased = motions["biased geodesic"]
        instants = biased.evaluate(np.linspace(0.0, _DURATION, 7))[0]
        ellipsoids = task_ellipsoids(robot, instants, "everted")
        drawn = {k: v for k, v in motions.items() if "no speed limits" not in k}
        figure = plot_robot_motions(robot, drawn, ellipsoids, f"{label}: start–stop, T = 1 s")
        section.figures.append(
            FigureItem(
                f"fig_robot_{name}",
                figure,
                f"{label}: end-effector paths of the plans "
                "with the torque ellipsoids along the biased geodesic; ‖τ‖ and the "
                "fastest joint over its limit.",
            )  # fmt: skip
        )
        section.numbers[name] = {row[0]: dict(zip(_HEADER[1:], row[1:], strict=True))
                                 for row in rows}  # fmt: skip
        if name == names[0]:
            light = motions.get("biased geodesic without gravity", biased)
            costs = trajectory_costs(weightless, light)
            equality = abs(costs.torque_squared - costs.ic_tau) / costs.ic_tau
    section.claims.extend(robot_claims(all_rows, equality, names[0]))
    if not quick:
        from geomotion.robots import load_robot
        from geomotion.robots.comparison import compare_with_drake

        panda = load_robot("panda")
        comparison = compare_with_drake(
            panda, panda.home, panda.home + np.asarray(MOVES["panda"]), _DURATION, knots
        )
        section.tables.append(_peer_table(comparison))
        section.numbers["drake_comparison"] = {
            k: v for k, v in comparison.to_dict().items() if k != "plan"
        }
    return section


STUDIES: list[Study] = [Study(CHAPTERS[1], robot_arms_study, alongside=True)]
"""This module's report study (chapter 3), run beside the others: its gcc compiles and Drake's
solve keep one core busy for most of two minutes from cold caches."""
