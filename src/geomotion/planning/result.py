"""The result of a fixed-base plan (:func:`geomotion.planning.plan`) and the plan costs."""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.costs import TrajectoryCosts
from geomotion.errors import InvalidParameterError
from geomotion.mechanics import FixedBaseSystem
from geomotion.serialization import limits_or_none
from geomotion.trajectory import AnyTrajectory
from geomotion.validation import as_float_array

__all__ = [
    "PLAN_COSTS",
    "DEFAULT_PLAN_COST",
    "DEFAULT_DURATION",
    "DEFAULT_KNOTS",
    "PlanResult",
    "check_duration_and_knots",
]

PLAN_COSTS = ("torque", "geodesic", "joint-spline", "pathlength")
"""Costs :func:`~geomotion.planning.plan` minimises (see :mod:`geomotion.planning.optimal`)."""
DEFAULT_PLAN_COST = "torque"
"""The biased geodesic, ∫‖u‖² dt (eqs. 3.6, 3.12)."""
DEFAULT_DURATION = 1.0
"""Total time T of a plan, s."""
DEFAULT_KNOTS = 100
"""Time knots of the transcription."""


def check_duration_and_knots(duration: float, knots: int) -> tuple[float, int]:
    """Refuse a time that is not a positive number in range, or fewer than 3 knots.

    Parameters
    ----------
    duration : float
        Total time T, s (inside :data:`~geomotion.planning._arguments.DURATION_RANGE`).
    knots : int
        Time knots of a transcription (3 … ``GEOMOTION_MAX_KNOTS``, default 2000).

    Returns
    -------
    duration : float
    knots : int

    Raises
    ------
    InvalidParameterError
        Naming the bad argument.
    """
    from geomotion.planning._arguments import check_knots, check_plan_duration

    value = as_float_array(duration, "duration")
    if value.ndim != 0 or not float(value) > 0:
        raise InvalidParameterError(
            f"duration must be a positive number of seconds, got {duration}"
        )
    integral = isinstance(knots, int | np.integer) or (
        isinstance(knots, float) and math.isfinite(knots) and knots.is_integer()
    )
    if integral and not isinstance(knots, bool) and knots < 3:
        raise InvalidParameterError(f"knots must be an integer ≥ 3, got {knots}")
    return check_plan_duration(value), check_knots(knots)


@dataclass(frozen=True)
class PlanResult:
    """An optimised trajectory and its costs.

    Attributes
    ----------
    system : FixedBaseSystem
        The planned mechanism.
    cost : str
        The minimised cost, one of :data:`PLAN_COSTS`.
    duration : float
        Total time T, s.
    knots : int
        Number of time knots of the transcription.
    trajectory : Trajectory or PiecewiseTrajectory
    waypoints : ndarray, shape=(S+1, n)
        Start, via points and goal in joint coordinates.
    passage_times : ndarray, shape=(S+1,)
        Times at which the waypoints are passed, s.
    costs : TrajectoryCosts
        ∫‖u‖² dt (inverse dynamics), IC_τ (everted-metric route), IC_F, path length, ∫‖q̈‖² dt,
        and the effort costs ``C_i ≤ C_ii ≤ C∞`` with ``max‖u‖`` (:mod:`geomotion.costs`).
    objective : float
        The optimiser's own value of the cost it minimised.
    solve_time_s, build_time_s : float
    iterations : int
    success : bool
        False when the optimum is not attained (``attained``).
    message : str
    attained : bool
        False when the plan presses on a path-constraint bound where the mass matrix is
        singular (:mod:`geomotion.planning.attainment`): the cost's infimum lies at that
        singularity and no admissible plan reaches it; ``message`` then says where.
    max_velocity : ndarray, shape=(n,), or None
        The joint speed limits enforced (rad/s or m/s, ``inf`` for none), None without any.
    max_effort : ndarray, shape=(n,), or None
        The limits on ``|u_i|`` that applied (enforced where the optimum reached them).
    """

    system: FixedBaseSystem
    cost: str
    duration: float
    knots: int
    trajectory: AnyTrajectory
    waypoints: FloatArray
    passage_times: FloatArray
    costs: TrajectoryCosts
    objective: float
    solve_time_s: float
    build_time_s: float
    iterations: int
    success: bool
    message: str
    attained: bool = True
    max_velocity: FloatArray | None = None
    max_effort: FloatArray | None = None

    @property
    def t(self) -> FloatArray:
        """Knot times, s."""
        return self.trajectory.t

    @property
    def q(self) -> FloatArray:
        """Joint coordinates at the knots, ``shape=(K, n)``."""
        return self.trajectory.q

    @property
    def tau(self) -> FloatArray:
        """Actuator efforts at the knots, ``shape=(K, n)``."""
        return self.system.actuator_effort(self.q, self.trajectory.qdot, self.trajectory.qddot)

    @property
    def task(self) -> FloatArray | None:
        """End-effector positions at the knots, ``shape=(K, d)``, or None."""
        return self.system.forward_kinematics(self.q) if self.system.has_task_space else None

    def dense(self, count: int = 401) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """``t, q, q̇, q̈`` at ``count`` equally spaced times.

        Parameters
        ----------
        count : int
            Number of samples, start and end included.

        Returns
        -------
        t : ndarray, shape=(count,)
            Times, s.
        q, qdot, qddot : ndarray, shape=(count, n)
            Configuration and its first two time derivatives.
        """
        t = self.trajectory.sample(count)
        q, qd, qdd = self.trajectory.evaluate(t)
        return t, q, qd, qdd

    @cached_property
    def _peaks(self) -> tuple[FloatArray, FloatArray]:
        """``max_t |q̇_i|`` and ``max_t |u_i|`` on one set of 2001 samples."""
        _t, q, qd, qdd = self.dense(2001)
        effort = self.system.actuator_effort(q, qd, qdd)
        return np.abs(qd).max(axis=0), np.asarray(np.abs(effort).max(axis=0), dtype=float)

    @property
    def peak_velocity(self) -> FloatArray:
        """Largest ``|q̇_i|`` of each joint over 2001 samples, ``shape=(n,)``, rad/s or m/s."""
        return self._peaks[0]

    @property
    def peak_joint_effort(self) -> FloatArray:
        """Largest ``|u_i|`` of each actuator over 2001 samples, ``shape=(n,)``."""
        return self._peaks[1]

    @property
    def max_elevation(self) -> float | None:
        """Largest height of the end effector or mass along the path, m (None if undefined)."""
        _t, q, _qd, _qdd = self.dense()
        z = self.system.elevation_of(q)
        return None if z is None else float(np.max(z))

    def task_extent(self) -> dict[str, float] | None:
        """Bounding box of the end-effector path, m.

        Returns
        -------
        dict or None
            ``x_min``, ``x_max``, ``y_min``, … of 401 samples; None without a task space.
        """
        if not self.system.has_task_space:
            return None
        _t, q, _qd, _qdd = self.dense()
        x = self.system.forward_kinematics(q)
        names = ("x", "y", "z")[: x.shape[1]]
        out: dict[str, float] = {}
        for i, name in enumerate(names):
            out[f"{name}_min"] = float(x[:, i].min())
            out[f"{name}_max"] = float(x[:, i].max())
        return out

    def to_dict(self) -> dict[str, Any]:
        """The JSON document of ``geomotion plan --json``.

        Returns
        -------
        dict
            Scalars and costs first, then knot arrays (``t`` ``shape=(K,)``; ``q``, ``qdot``,
            ``tau`` ``shape=(K, n)``), timings, status and the system's parameters. An explicit
            order (the CLI's contract), not the field order.
        """
        task = self.task
        elev = self.max_elevation
        return {
            "system": self.system.name,
            "cost": self.cost,
            "duration": float(self.duration),
            "knots": int(self.knots),
            "torque_squared": self.costs.torque_squared,
            "ic_tau": self.costs.ic_tau,
            "inertial_cost": self.costs.inertial_cost,
            "path_length": self.costs.path_length,
            "joint_spline_energy": self.costs.joint_spline_energy,
            "cost_pointwise": self.costs.cost_pointwise,
            "cost_mean_effort": self.costs.cost_mean_effort,
            "cost_time_optimal": self.costs.cost_time_optimal,
            "peak_torque": self.costs.peak_torque,
            "objective": float(self.objective),
            "max_elevation": None if elev is None else float(elev),
            "task_extent": self.task_extent(),
            "passage_times": self.passage_times.tolist(),
            "waypoints_q": self.waypoints.tolist(),
            "t": self.t.tolist(),
            "q": self.q.tolist(),
            "qdot": self.trajectory.qdot.tolist(),
            "task": None if task is None else task.tolist(),
            "tau": self.tau.tolist(),
            "solve_time_s": float(self.solve_time_s),
            "build_time_s": float(self.build_time_s),
            "iterations": int(self.iterations),
            "success": bool(self.success),
            "attained": bool(self.attained),
            "message": self.message,
            "parameters": {k: float(v) for k, v in self.system.params.items()},
            "max_velocity": None
            if self.max_velocity is None
            else limits_or_none(self.max_velocity),
            "peak_velocity": self.peak_velocity.tolist(),
            "max_effort": None if self.max_effort is None else limits_or_none(self.max_effort),
            "peak_joint_effort": self.peak_joint_effort.tolist(),
        }

    def summary(self) -> str:
        """The text of ``geomotion plan``: a header, the costs and the passage times.

        Returns
        -------
        str
        """
        data = self.to_dict()
        lines = [
            f"{self.system.name}: {self.cost} plan, T = {self.duration:g} s, {self.knots} knots "
            f"({self.iterations} iterations, {self.solve_time_s:.3f} s)"
        ]
        for key in ("torque_squared", "ic_tau", "inertial_cost", "path_length", "max_elevation"):
            if data[key] is not None:
                lines.append(f"  {key:<16} {data[key]:.6g}")
        lines.append(
            f"  time optimal     {self.costs.cost_time_optimal:.6g} s at a unit effort limit "
            f"(max ‖u‖ = {self.costs.peak_torque:.6g})"
        )
        if len(self.passage_times) > 2:
            lines.append("  passage times    " + ", ".join(f"{t:.4g}" for t in self.passage_times))
        if not self.attained:
            lines.append(f"  {self.message}")
        return "\n".join(lines)

    def scalars(self) -> dict[str, Any]:
        """:meth:`to_dict` without its lists (the ``plan`` block of ``geomotion track``).

        Returns
        -------
        dict
        """
        return {k: v for k, v in self.to_dict().items() if not isinstance(v, list)}
