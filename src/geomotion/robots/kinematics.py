"""Inverse kinematics of a robot's tip position: joint solutions, or the workspace reason why not.

``q* = argmin ‖q − q_ref‖²`` subject to ``x(q) = x_target`` and the joint position limits
(IPOPT with CasADi's exact derivatives of the forward kinematics): of all the joint solutions of
a redundant arm, the one nearest the reference posture (the catalogue's home pose, or the middle
of the limits), so start and goal are resolved on the same branch.

A target that cannot be reached is refused with the workspace reason: beyond the chain's reach
(the sum of the distances between consecutive joints bounds how far the tip gets from the first
joint, exactly so for revolute joints), or within reach of the links but not inside the joint
limits (with the distance of the nearest tip position found).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, UnreachableError
from geomotion.native_output import captured_native_output

if TYPE_CHECKING:
    from geomotion.robots.model import Robot

__all__ = ["reach_bound", "solve_tip_position"]

_TOLERANCE = 1e-9  # m, the tip's allowed miss


def reach_bound(robot: Robot) -> tuple[FloatArray, float]:
    """The first joint's position and an upper bound on the tip's distance from it.

    Parameters
    ----------
    robot : Robot

    Returns
    -------
    origin : ndarray, shape=(3,)
        m, in the root frame.
    reach : float
        m; exact bound for revolute chains, ``inf`` with a prismatic joint.
    """
    if any(j.kind == "prismatic" for j in robot.joints):
        origin = robot.linkage_points(np.zeros(robot.dim))[0][1]
        return origin, float("inf")
    (points,) = robot.linkage_points(np.zeros(robot.dim))
    return points[1], float(np.linalg.norm(np.diff(points[1:], axis=0), axis=1).sum())


def _solver(robot: Robot) -> Any:
    n = robot.dim
    q, target, reference = ca.MX.sym("q", n), ca.MX.sym("x", 3), ca.MX.sym("r", n)
    miss = robot.casadi_task(q) - target
    problem = {"x": q, "p": ca.vertcat(target, reference), "f": ca.sumsqr(q - reference),
               "g": miss}  # fmt: skip
    options: dict[str, Any] = {"print_time": 0, "ipopt.print_level": 0, "ipopt.sb": "yes",
                               "ipopt.tol": 1e-12, "ipopt.max_iter": 500}  # fmt: skip
    return ca.nlpsol("inverse_kinematics", "ipopt", problem, options)


def _nearest(robot: Robot, target: FloatArray, start: FloatArray, bounds: Any) -> FloatArray:
    """The reachable tip position closest to ``target`` (least squares within the limits)."""
    n = robot.dim
    q = ca.MX.sym("q", n)
    problem = {"x": q, "f": ca.sumsqr(robot.casadi_task(q) - ca.DM(target))}
    options: dict[str, Any] = {"print_time": 0, "ipopt.print_level": 0, "ipopt.sb": "yes"}
    solver = ca.nlpsol("nearest", "ipopt", problem, options)
    with captured_native_output():
        sol = solver(x0=start, lbx=bounds[0], ubx=bounds[1])
    return robot.forward_kinematics(np.asarray(sol["x"]).ravel())


def solve_tip_position(
    robot: Robot, position: ArrayLike, reference: ArrayLike | None = None
) -> FloatArray:
    """Joint positions that put the tip at ``position``, nearest ``reference``.

    Parameters
    ----------
    robot : Robot
    position : array_like, shape=(3,)
        Target of the tip link's origin in the root frame, m.
    reference : array_like, shape=(n,), optional
        Preferred posture (default: the robot's ``home``).

    Returns
    -------
    ndarray, shape=(n,)
        rad or m; within the joint limits, the tip within 1e-9 m of ``position``.

    Raises
    ------
    UnreachableError
        Beyond the chain's reach, or not reachable inside the joint limits.
    """
    target = np.asarray(position, dtype=float).reshape(-1)
    if target.shape != (3,) or not np.all(np.isfinite(target)):
        raise InvalidParameterError(f"a tip position of {robot.name} is 3 finite numbers (m)")
    ref = robot.home if reference is None else np.asarray(reference, dtype=float)
    origin, reach = reach_bound(robot)
    distance = float(np.linalg.norm(target - origin))
    where = f"target ({', '.join(f'{v:.4g}' for v in target)}) m"
    if distance > reach + _TOLERANCE:
        raise UnreachableError(
            f"{where} is {distance:.4g} m from {robot.joints[0].name}, beyond {robot.name}'s "
            f"reach ({reach:.4g} m at most)"
        )
    lower, upper = robot.position_limits
    if robot.ik_solver is None:
        robot.ik_solver = _solver(robot)
    solver = robot.ik_solver
    with captured_native_output():
        sol = solver(x0=np.clip(ref, lower, upper), p=np.concatenate([target, ref]),
                     lbx=lower, ubx=upper, lbg=0.0, ubg=0.0)  # fmt: skip
    q = np.asarray(sol["x"]).ravel()
    miss = float(np.linalg.norm(robot.forward_kinematics(q) - target))
    if miss > _TOLERANCE or not solver.stats().get("success", False):
        closest = _nearest(robot, target, np.clip(ref, lower, upper), (lower, upper))
        gap = float(np.linalg.norm(closest - target))
        raise UnreachableError(
            f"{where} is within {robot.name}'s reach ({distance:.4g} of {reach:.4g} m) but not "
            f"reachable inside its joint limits (the nearest tip position found is {gap:.3g} m "
            "away)"
        )
    return q
