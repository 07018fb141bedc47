"""Costs of a fixed-base trajectory (eqs. 2.18, 3.6, 3.9–3.12).

Every cost is evaluated on a :class:`~geomotion.trajectory.Trajectory` by Gauss–Legendre
quadrature on each knot interval, from the exact ``q, q̇, q̈`` of the trajectory.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.geometry import decompose_trajectory, metric_speed
from geomotion.mechanics import Mechanism
from geomotion.trajectory import AnyTrajectory as Trajectory

__all__ = [
    "TrajectoryCosts",
    "trajectory_costs",
    "path_length",
    "joint_spline_energy",
    "inertial_cost",
    "torque_squared",
    "ic_tau",
]



def _nodes(
    traj: Trajectory, points: int
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
    t, w = traj.quadrature(points)
    q, qd, qdd = traj.evaluate(t)
    return t, w, q, qd, qdd


def path_length(system: Mechanism, traj: Trajectory, points: int = 6) -> float:
    """Metric path length ``∫ √(q̇ᵀ M q̇) dt`` (eq. 3.9), in √(kg)·m."""
    _t, w, q, qd, _qdd = _nodes(traj, points)
    return float(w @ metric_speed(system, q, qd))


def joint_spline_energy(traj: Trajectory, points: int = 6) -> float:
    """Joint-space spline energy ``∫ ‖q̈‖² dt`` (eq. 3.10)."""
    _t, w, _q, _qd, qdd = _nodes(traj, points)
    return float(w @ np.sum(qdd**2, axis=-1))


def inertial_cost(system: Mechanism, traj: Trajectory, points: int = 6) -> float:
    """IC_F ``= ∫ (a_t² + (κ_g v²)²) dt`` (eqs. 2.18, 3.11) through the tangential–normal frame."""
    _t, w, q, qd, qdd = _nodes(traj, points)
    return float(w @ decompose_trajectory(system, q, qd, qdd).inertial_cost_rate)


def torque_squared(system: Mechanism, traj: Trajectory, points: int = 6) -> float:
    """``∫ ‖u‖² dt`` with ``u`` from inverse dynamics ``τ = M q̈ + C q̇ = Bᵀ u`` (eq. 3.12)."""
    _t, w, q, qd, qdd = _nodes(traj, points)
    return float(w @ np.sum(system.actuator_effort(q, qd, qdd) ** 2, axis=-1))


def ic_tau(system: Mechanism, traj: Trajectory, points: int = 6) -> float:
    """IC_τ ``= ∫ [a_t, κ_g v²] J W Jᵀ [a_t, κ_g v²]ᵀ dt`` through the everted metric (eq. 3.6)."""
    _t, w, q, qd, qdd = _nodes(traj, points)
    parts = decompose_trajectory(system, q, qd, qdd, system.effort_weight(q))
    return float(w @ parts.torque_cost_rate)


@dataclass(frozen=True)
class TrajectoryCosts:
    """All costs of one trajectory (SI units)."""

    torque_squared: float
    ic_tau: float
    inertial_cost: float
    path_length: float
    joint_spline_energy: float

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dictionary."""
        return {k: float(v) for k, v in self.__dict__.items()}


def trajectory_costs(system: Mechanism, traj: Trajectory, points: int = 6) -> TrajectoryCosts:
    """Evaluate every cost of ``traj`` on ``system``."""
    return TrajectoryCosts(
        torque_squared=torque_squared(system, traj, points),
        ic_tau=ic_tau(system, traj, points),
        inertial_cost=inertial_cost(system, traj, points),
        path_length=path_length(system, traj, points),
        joint_spline_energy=joint_spline_energy(traj, points),
    )
