"""A robot's start–stop move planned by geomotion, by Drake and as the joint-space quintic.

The same problem for all three — endpoints, duration, velocity limits (the URDF's), position
limits, gravity, the cost ``∫‖τ‖² dt``, the number of knots — and every answer re-scored by
Pinocchio's inverse dynamics on 2001 samples of the solver's own trajectory (composite Simpson),
so that no solver grades its own discretisation. The quintic is the rest-to-rest
minimum-jerk polynomial ``q0 + Δq (10 s³ − 15 s⁴ + 6 s⁵)``, the motion a user writes by hand.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from geomotion.planning.result import PlanResult
from geomotion.results import ResultMixin
from geomotion.robots.model import Robot
from geomotion.trajectory import Trajectory

__all__ = ["PeerComparison", "compare_with_drake", "quintic_trajectory", "SCORE_SAMPLES"]

SCORE_SAMPLES = 2001


def quintic_trajectory(q_start: ArrayLike, q_goal: ArrayLike, duration: float) -> Trajectory:
    """The rest-to-rest minimum-jerk quintic from ``q_start`` to ``q_goal``.

    One quintic Hermite interval with zero end velocities and accelerations, which is exactly
    ``q0 + Δq (10 s³ − 15 s⁴ + 6 s⁵)``, ``s = t/T``.

    Parameters
    ----------
    q_start, q_goal : array_like, shape=(n,)
        rad or m.
    duration : float
        T, s.

    Returns
    -------
    Trajectory
    """
    q = np.array([q_start, q_goal], dtype=float)
    zeros = np.zeros_like(q)
    return Trajectory(np.array([0.0, float(duration)]), q, zeros, zeros.copy())


@dataclass(frozen=True)
class PeerComparison(ResultMixin):
    """geomotion's biased geodesic, Drake's optimum and the quintic, re-scored alike.

    Attributes
    ----------
    robot : str
    knots : int
    duration : float
        s.
    plan : PlanResult
        geomotion's ``torque`` plan.
    scores : dict of str to float
        ``∫‖τ‖² dt`` re-scored by Pinocchio (N²·m²·s): ``geomotion``, ``drake``, ``quintic``.
    peak_speed_ratio : dict of str to float
        ``max_i max_t |q̇_i| / v_max,i`` on the samples, per solver (> 1: over a limit between
        the points where it is enforced).
    times : dict of str to float
        ``geomotion_solve_s``, ``geomotion_build_s``, ``drake_solve_s``, ``drake_build_s``.
    iterations : dict of str to int
    drake_reported : float
        Drake's own objective (its trapezoidal rule).
    success : bool
    message : str
    """

    robot: str
    knots: int
    duration: float
    plan: PlanResult
    scores: dict[str, float]
    peak_speed_ratio: dict[str, float]
    times: dict[str, float]
    iterations: dict[str, int]
    drake_reported: float
    success: bool
    message: str

    @property
    def cost_gap(self) -> float:
        """Geomotion's re-scored cost over Drake's, minus one (negative: geomotion lower)."""
        return self.scores["geomotion"] / self.scores["drake"] - 1.0

    @property
    def speedup(self) -> float:
        """Drake's solve time over geomotion's."""
        return self.times["drake_solve_s"] / self.times["geomotion_solve_s"]

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe record (the plan's scalars, not its arrays).

        Returns
        -------
        dict
        """
        return {
            "robot": self.robot,
            "knots": self.knots,
            "duration": self.duration,
            "scores": dict(self.scores),
            "cost_gap": self.cost_gap,
            "speedup": self.speedup,
            "peak_speed_ratio": dict(self.peak_speed_ratio),
            "times": dict(self.times),
            "iterations": dict(self.iterations),
            "drake_reported": self.drake_reported,
            "plan": self.plan.scalars(),
            "success": self.success,
            "message": self.message,
        }


def compare_with_drake(
    robot: Robot,
    q_start: ArrayLike,
    q_goal: ArrayLike,
    duration: float = 1.0,
    knots: int = 50,
) -> PeerComparison:
    """Plan the move with geomotion and with Drake; re-score both and the quintic by Pinocchio.

    Parameters
    ----------
    robot : Robot
        Its URDF velocity limits and gravity are the problem's.
    q_start, q_goal : array_like, shape=(n,)
        Rest-to-rest endpoints, rad or m.
    duration : float
        T, s.
    knots : int
        Knots of both transcriptions.

    Returns
    -------
    PeerComparison
    """
    from geomotion.planning import plan
    from geomotion.robots.drake_peer import drake_start_stop
    from geomotion.robots.rescoring import PinocchioScorer, score_trajectory

    start, goal = np.asarray(q_start, dtype=float), np.asarray(q_goal, dtype=float)
    limits = robot.velocity_limit
    ours = plan(robot, start_q=start, goal_q=goal, duration=duration, knots=knots, cost="torque")
    t_drake = time.perf_counter()
    peer = drake_start_stop(
        robot.reduced_urdf, robot.joint_names, start, goal, duration, knots=knots,
        velocity_limits=np.where(np.isfinite(limits), limits, 1e6), gravity=robot.gravity,
    )  # fmt: skip
    drake_total = time.perf_counter() - t_drake
    scorer = PinocchioScorer(robot.reduced_urdf, robot.joint_names, gravity=robot.gravity)
    quintic = quintic_trajectory(start, goal, duration)
    runs: dict[str, Any] = {
        "geomotion": ours.trajectory.evaluate,
        "drake": peer.trajectory,
        "quintic": quintic.evaluate,
    }
    scores, peaks = {}, {}
    for name, evaluate in runs.items():
        score = score_trajectory(scorer, evaluate, duration, samples=SCORE_SAMPLES)
        scores[name] = float(score.torque_squared)
        peaks[name] = float(np.max(score.peak_velocity / limits))
    return PeerComparison(
        robot=robot.name,
        knots=knots,
        duration=float(duration),
        plan=ours,
        scores=scores,
        peak_speed_ratio=peaks,
        times={
            "geomotion_solve_s": float(ours.solve_time_s),
            "geomotion_build_s": float(ours.build_time_s),
            "drake_solve_s": float(peer.solve_time_s),
            "drake_build_s": float(drake_total - peer.solve_time_s),
        },
        iterations={"geomotion": int(ours.iterations), "drake": int(peer.iterations)},
        drake_reported=float(peer.reported_cost),
        success=bool(ours.success and peer.success),
        message=f"geomotion: {ours.message}; Drake: {peer.message}",
    )
