"""The result of a simulated PD tracking run (:func:`~geomotion.planning.simulate_tracking`)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.planning.result import PlanResult
from geomotion.results import ClosedForm
from geomotion.serialization import jsonable

__all__ = ["TrackingResult", "TrackedPlan"]


@dataclass(frozen=True)
class TrackingResult(ClosedForm):
    """A simulated PD tracking run.

    Samples are taken ``samples_per_command`` times per hold interval, starting at each command
    instant (where the new command is already in force), plus the final instant. Errors compare
    the achieved motion with the plan itself (not with the held commands) over ``[t_0, t_0 + T]``.

    Attributes
    ----------
    system : str
        Name of the mechanism.
    label : str
        Name of the tracked trajectory (the plan's cost for a :class:`PlanResult`).
    duration : float
        Duration T of the tracked trajectory, s.
    t : ndarray, shape=(m,)
        Sample times, s (``t_0 … t_0 + T + settle_time``).
    q, qdot : ndarray, shape=(m, n)
        Achieved joint coordinates and velocities.
    q_command, qdot_command : ndarray, shape=(m, n)
        Angle and velocity commands held at each sample.
    q_planned : ndarray, shape=(m, n)
        The plan at the sample times (its final configuration after T).
    u : ndarray, shape=(m, n)
        Actuator effort of the PD law (e.g. motor torque, N·m).
    u_planned : ndarray, shape=(m, n)
        The plan's inverse-dynamics effort at the sample times; zero after T.
    torque_squared : float
        Achieved ``∫‖u‖² dt`` over ``[t_0, t_0 + T]`` (integrated with the dynamics), e.g. N²·m²·s.
    torque_squared_total : float
        Achieved ``∫‖u‖² dt`` including the settle time.
    planned_torque_squared : float
        The plan's ``∫‖u_planned‖² dt`` (Gauss–Legendre quadrature on its knot intervals).
    joint_error_rms : float
        ``√(∫‖q_planned − q‖² dt / T)`` over ``[t_0, t_0 + T]`` (trapezoid on the samples), rad
        for revolute joints.
    joint_error_max : float
        Largest ``|q_planned,i − q_i|`` over the joints and ``[t_0, t_0 + T]``, rad.
    joint_error_rms_per_joint, joint_error_max_per_joint : ndarray, shape=(n,)
        The same for each joint separately (each in its joint's unit).
    task_error_max : float or None
        Largest end-effector distance from the plan's over ``[t_0, t_0 + T]``, m; None without a
        task space.
    final_error : ndarray, shape=(n,)
        ``q_goal − q`` at the end of the simulation.
    constraint_violation : float
        Largest amount by which a sample exceeds one of the mechanism's path constraints (e.g.
        the convex kite ``ψ ≤ π/2`` of the Minitaur), in that constraint's units; 0 if none.
        A plan that rides a bound (the Minitaur's torque-optimal arc) gives a small positive value
        as soon as the tracking error pushes it over.
    parameters : dict
        The settings used (gains per joint, friction, commands, command interval, method, ...).
    elapsed_s : float
        Wall time of the simulation, s.
    coordinate_names : tuple of str
        The mechanism's joint names (for plots).
    coordinate_units : tuple of str
        The joints' units (e.g. "rad").
    effort_label : str
        What ``u`` is (e.g. "motor torque").
    effort_units : tuple of str
        Unit of each component of ``u`` (e.g. "N·m"); empty when the mechanism gives none.
    """

    system: str
    label: str
    duration: float
    t: FloatArray
    q: FloatArray
    qdot: FloatArray
    q_command: FloatArray
    qdot_command: FloatArray
    q_planned: FloatArray
    u: FloatArray
    u_planned: FloatArray
    torque_squared: float
    torque_squared_total: float
    planned_torque_squared: float
    joint_error_rms: float
    joint_error_max: float
    joint_error_rms_per_joint: FloatArray
    joint_error_max_per_joint: FloatArray
    task_error_max: float | None
    final_error: FloatArray
    constraint_violation: float
    parameters: dict[str, Any] = field(default_factory=dict)
    elapsed_s: float = 0.0
    coordinate_names: tuple[str, ...] = ()
    coordinate_units: tuple[str, ...] = ()
    effort_label: str = "effort"
    effort_units: tuple[str, ...] = ()

    @property
    def torque_ratio(self) -> float:
        """Achieved over planned ``∫‖u‖² dt`` on ``[t_0, t_0 + T]`` (nan if the plan costs 0)."""
        if self.planned_torque_squared == 0.0:
            return math.nan
        return self.torque_squared / self.planned_torque_squared

    @property
    def message(self) -> str:
        """How the run was simulated."""
        method = self.parameters.get("method", "DOP853")
        return f"forward dynamics integrated with {method} over every command interval"

    def scalars(self) -> dict[str, Any]:
        """The scalar results only (JSON-safe): costs, errors, parameters.

        Returns
        -------
        dict
            Everything of :meth:`to_dict` but the sampled arrays.
        """
        return {
            "system": self.system,
            "label": self.label,
            "duration": float(self.duration),
            "torque_squared": float(self.torque_squared),
            "torque_squared_total": float(self.torque_squared_total),
            "planned_torque_squared": float(self.planned_torque_squared),
            "joint_error_rms": float(self.joint_error_rms),
            "joint_error_max": float(self.joint_error_max),
            "joint_error_rms_per_joint": self.joint_error_rms_per_joint.tolist(),
            "joint_error_max_per_joint": self.joint_error_max_per_joint.tolist(),
            "task_error_max": None if self.task_error_max is None else float(self.task_error_max),
            "final_error": self.final_error.tolist(),
            "constraint_violation": float(self.constraint_violation),
            "parameters": jsonable(self.parameters),
            "elapsed_s": float(self.elapsed_s),
            "coordinate_names": list(self.coordinate_names),
            "coordinate_units": list(self.coordinate_units),
            "effort_label": self.effort_label,
            "effort_units": list(self.effort_units),
        }

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe document: :meth:`scalars` plus every sampled array as nested lists.

        Returns
        -------
        dict
            ``t`` ``shape=(m,)``; ``q``, ``qdot``, ``q_command``, ``qdot_command``,
            ``q_planned``, ``u``, ``u_planned`` ``shape=(m, n)``.
        """
        out = self.scalars()
        for name in ("t", "q", "qdot", "q_command", "qdot_command", "q_planned", "u", "u_planned"):
            out[name] = np.asarray(getattr(self, name), dtype=float).tolist()
        return out

    def summary(self) -> str:
        """Planned and achieved ``∫‖u‖² dt`` and the largest joint error.

        Returns
        -------
        str
        """
        return (
            f"  planned ∫‖τ‖²   {self.planned_torque_squared:.6g}\n"
            f"  achieved ∫‖τ‖²  {self.torque_squared:.6g}\n"
            f"  max joint error {self.joint_error_max:.4g} (joint units)"
        )


def _gains(values: list[float]) -> str:
    """A gain per joint as one number when all are equal, else a comma-separated list."""
    if all(v == values[0] for v in values):
        return f"{values[0]:g}"
    return ",".join(f"{v:g}" for v in values)


@dataclass(frozen=True, eq=False)
class TrackedPlan:
    """A plan and its simulated PD tracking (the ``track`` command, §3.4.3).

    Attributes
    ----------
    plan : PlanResult
        The tracked plan.
    tracking : TrackingResult
        The simulated run.
    """

    plan: PlanResult
    tracking: TrackingResult

    @property
    def success(self) -> bool:
        """Whether the plan was solved (a failed simulation raises)."""
        return bool(self.plan.success and self.tracking.success)

    @property
    def message(self) -> str:
        """The planner's status and how the run was simulated."""
        return f"plan: {self.plan.message}; tracking: {self.tracking.message}"

    def to_dict(self) -> dict[str, Any]:
        """The JSON document of ``geomotion track --json``.

        Returns
        -------
        dict
            ``system``, ``cost``, ``plan`` (:meth:`PlanResult.scalars`) and ``tracking``
            (:meth:`TrackingResult.to_dict`).
        """
        return {
            "system": self.plan.system.name,
            "cost": self.plan.cost,
            "plan": self.plan.scalars(),
            "tracking": self.tracking.to_dict(),
        }

    def summary(self) -> str:
        """A header with the gains, then :meth:`TrackingResult.summary`.

        Returns
        -------
        str
        """
        params = self.tracking.parameters
        return (
            f"{self.plan.system.name}: {self.plan.cost} plan tracked with "
            f"Kp={_gains(params['kp'])}, Kd={_gains(params['kd'])}\n{self.tracking.summary()}"
        )
