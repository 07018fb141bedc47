"""The ``pathlength`` plan: geodesic boundary-value problems paced by a cubic in arc length.

The shortest path (eq. 3.9) between consecutive waypoints, paced with minimum ``∫ a_t² dt``,
stopping at every waypoint (see :mod:`geomotion.planning.optimal`).
"""

from __future__ import annotations

import time

import numpy as np

from geomotion._typing import FloatArray
from geomotion.costs import trajectory_costs
from geomotion.errors import InvalidParameterError
from geomotion.geometry import christoffel, geodesic_bvp
from geomotion.mechanics import FixedBaseSystem
from geomotion.planning.result import PlanResult
from geomotion.trajectory import AnyTrajectory, PiecewiseTrajectory, Trajectory

__all__ = ["check_paced_limits", "pathlength_plan", "validate_path"]


def validate_path(system: FixedBaseSystem, traj: AnyTrajectory) -> None:
    """Raise unless 801 samples of ``traj`` satisfy the path constraints (tolerance 1e-3).

    Parameters
    ----------
    system : FixedBaseSystem
    traj : Trajectory or PiecewiseTrajectory
    """
    t = traj.sample(801)
    q, _qd, _qdd = traj.evaluate(t)
    system.validate(q, what="the planned path", tol=1e-3)


def _allocate(total: int, durations: FloatArray, segments: int) -> list[int]:
    from geomotion.planning.optimal import _allocate_intervals

    return _allocate_intervals(total, durations, segments)


def pathlength_plan(
    system: FixedBaseSystem,
    waypoints: FloatArray,
    duration: float,
    knots: int,
    seg_fixed: FloatArray | None,
) -> PlanResult:
    """The shortest-path plan through ``waypoints`` in time ``duration``.

    Parameters
    ----------
    system : FixedBaseSystem
    waypoints : ndarray, shape=(S+1, n)
    duration : float
        s.
    knots : int
        Samples of the paced path (intervals are shared among segments).
    seg_fixed : ndarray, shape=(S,), optional
        Segment durations, s (default ∝ √length, the minimum of Σ 12 Lᵢ²/Tᵢ³).

    Returns
    -------
    PlanResult
    """
    t_solve = time.perf_counter()
    segments = len(waypoints) - 1
    lengths = np.array(
        [geodesic_bvp(system, waypoints[s], waypoints[s + 1]).length for s in range(segments)]
    )
    # minimum Σ ∫ a_t² = Σ 12 Lᵢ² / Tᵢ³ under Σ Tᵢ = T gives Tᵢ ∝ √Lᵢ
    seg_d = duration * np.sqrt(lengths) / np.sqrt(lengths).sum() if seg_fixed is None else seg_fixed
    intervals = _allocate(knots - 1, seg_d, segments)
    pieces = []
    t0 = 0.0
    for s in range(segments):
        d = float(seg_d[s])
        tau = np.linspace(0.0, 1.0, intervals[s] + 1)
        sigma = 3 * tau**2 - 2 * tau**3
        dsigma = (6 * tau - 6 * tau**2) / d
        ddsigma = (6 - 12 * tau) / d**2
        # the geodesic at the paced parameters; q'' from the geodesic equation itself
        path = geodesic_bvp(system, waypoints[s], waypoints[s + 1], nodes=61, tol=1e-10, at=sigma)
        q, qprime = path.q, path.qdot
        gamma = christoffel(system.metric(q), system.metric_derivative(q))
        qsecond = -np.einsum("kijl,kj,kl->ki", gamma, qprime, qprime)
        qd = qprime * dsigma[:, None]
        qdd = qsecond * dsigma[:, None] ** 2 + qprime * ddsigma[:, None]
        pieces.append(Trajectory(t0 + d * tau, q, qd, qdd))
        t0 += d
    traj: AnyTrajectory = pieces[0] if segments == 1 else PiecewiseTrajectory(tuple(pieces))
    solve_time = time.perf_counter() - t_solve
    validate_path(system, traj)
    passage = np.concatenate([[0.0], np.cumsum(seg_d)])
    costs = trajectory_costs(system, traj)
    return PlanResult(
        system=system,
        cost="pathlength",
        duration=duration,
        knots=knots,
        trajectory=traj,
        waypoints=waypoints,
        passage_times=passage,
        costs=costs,
        objective=float(lengths.sum()),
        solve_time_s=solve_time,
        build_time_s=0.0,
        iterations=0,
        success=True,
        message="geodesic boundary-value problems solved",
    )


def check_paced_limits(result: PlanResult, vmax: FloatArray, emax: FloatArray) -> None:
    """Refuse a ``pathlength`` plan (paced, not optimised) that breaks a speed or effort limit.

    Parameters
    ----------
    result : PlanResult
        The paced plan.
    vmax, emax : ndarray, shape=(n,)
        Speed and effort limits (``inf``: none).
    """
    for peak, limit, what, lift in (
        (result.peak_velocity, vmax, "speed", "max_velocity=inf, --no-velocity-limits"),
        (result.peak_joint_effort, emax, "effort", "max_effort=inf, --no-effort-limits"),
    ):
        over = peak > limit * (1 + 1e-9)
        if np.any(over):
            worst = int(np.argmax(np.where(over, peak / limit, 0.0)))
            raise InvalidParameterError(
                f"the pathlength plan is paced, not optimised, and needs {peak[worst]:.4g} "
                f"{what} on {result.system.coordinate_names[worst]} (limit {limit[worst]:.4g}): "
                f"choose another cost, a longer duration, or lift the limits ({lift})"
            )
