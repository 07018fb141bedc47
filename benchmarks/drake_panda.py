"""Drake's start–stop peer on the Franka Panda (prints measured figures; not a test).

Run:  .venv/bin/python benchmarks/drake_panda.py [--knots 50] [--samples 2001]

The seven arm joints move rest to rest in T = 1 s (fingers fixed in the URDF text), velocity
bounds from the URDF (2.175 rad/s joints 1–4, 2.61 rad/s joints 5–7) at every knot, joint limits
on. Printed: Drake's reported cost (its trapezoidal ∫uᵀu), the same trajectory re-scored by
Pinocchio's RNEA (∫‖τ‖² by Simpson on Drake's state spline), the solve and build times, IPOPT's
iterations and the peak |q̇|; and the joint-space quintic (zero end velocities and
accelerations), re-scored by Pinocchio, as the baseline — all in one run.
"""

from __future__ import annotations

import argparse
import platform
import re
from importlib import metadata
from pathlib import Path

import numpy as np

from geomotion.robots.drake_peer import drake_start_stop
from geomotion.robots.rescoring import PinocchioScorer, score_trajectory

JOINTS = [f"panda_joint{i}" for i in range(1, 8)]
VELOCITY_LIMITS = np.array([2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61])
Q_START = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])
MOVE = (1.0, 1.0, 0.0, 0.75, 0.0, 1.0, 0.0)  # joints 1, 2, 4, 6 (rad); --move changes it
DURATION = 1.0


def panda_text() -> str:
    """panda.urdf from example-robot-data with the two finger joints made ``fixed``."""
    robots = metadata.distribution("example-robot-data").locate_file(
        "cmeel.prefix/share/example-robot-data/robots"
    )
    text = Path(str(robots), "panda_description/urdf/panda.urdf").read_text(encoding="utf-8")
    fixed, count = re.subn(
        r'(<joint name="panda_finger_joint[12]" type=)"prismatic"', r'\1"fixed"', text
    )
    assert count == 2, "expected two prismatic finger joints in panda.urdf"
    return fixed


def quintic(q_goal: np.ndarray):  # type: ignore[no-untyped-def]
    """Rest-to-rest quintic from Q_START to ``q_goal`` in DURATION: t (K,) -> 3 × (K, 7)."""
    dq = q_goal - Q_START

    def evaluate(t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        s = (np.asarray(t) / DURATION)[:, None]
        q = Q_START + dq * (10 * s**3 - 15 * s**4 + 6 * s**5)
        qd = dq * (30 * s**2 - 60 * s**3 + 30 * s**4) / DURATION
        qdd = dq * (60 * s - 180 * s**2 + 120 * s**3) / DURATION**2
        return q, qd, qdd

    return evaluate


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--knots", type=int, default=50)
    parser.add_argument("--samples", type=int, default=2001)
    parser.add_argument("--move", type=float, nargs=7, default=MOVE, help="q_goal - q_start, rad")
    args = parser.parse_args()
    q_goal = Q_START + np.asarray(args.move)
    print(
        f"machine: {platform.processor() or platform.machine()}, python {platform.python_version()}"
    )
    print(f"Panda start {Q_START.tolist()}\n      goal  {np.round(q_goal, 3).tolist()}, T = 1 s")
    text = panda_text()
    scorer = PinocchioScorer(text, JOINTS)
    sol = drake_start_stop(
        text, JOINTS, Q_START, q_goal, DURATION, knots=args.knots, velocity_limits=VELOCITY_LIMITS
    )
    drake = score_trajectory(scorer, sol.trajectory, DURATION, samples=args.samples)
    base = score_trajectory(scorer, quintic(q_goal), DURATION, samples=args.samples)
    knot_tau = scorer.inverse_dynamics(*sol.trajectory(sol.t))
    print(f"\nDrake DirectCollocation + IPOPT, {args.knots} knots: {sol.message}")
    print(f"  reported cost (trapezoid of uᵀu)   {sol.reported_cost:10.2f} N²m²s")
    print(f"  Pinocchio re-scored ∫‖τ‖² dt       {drake.torque_squared:10.2f} N²m²s")
    print(f"  max |u - RNEA| at the knots        {np.max(np.abs(knot_tau - sol.u)):10.2e} N·m")
    print(
        f"  solve {sol.solve_time_s:.2f} s, build {sol.build_time_s:.2f} s, "
        f"{sol.iterations} iterations"
    )
    knot_peak = np.max(np.abs(sol.qdot), axis=0) / VELOCITY_LIMITS
    print(f"  peak |q̇| / limit at the knots     {np.round(knot_peak, 3)}")
    print(
        f"  peak |q̇| / limit on the spline    {np.round(drake.peak_velocity / VELOCITY_LIMITS, 3)}"
    )
    print(f"  peak |τ|, N·m                      {np.round(drake.peak_torque, 1)}")
    print("\nJoint-space quintic (rest to rest, zero end accelerations), re-scored by Pinocchio")
    print(f"  ∫‖τ‖² dt                           {base.torque_squared:10.2f} N²m²s")
    print(
        f"  peak |q̇| / limit                  {np.round(base.peak_velocity / VELOCITY_LIMITS, 3)}"
    )
    print(f"\nquintic / Drake (re-scored): {base.torque_squared / drake.torque_squared:.3f}")


if __name__ == "__main__":
    main()
