"""
URDF robots: the Franka Panda
=============================

A robot read from its URDF (here example-robot-data's Panda) is a fixed-base mechanism like
any other: ``M(q)``, ``C q̇`` and ``g(q)`` come from adam-robotics, joint position and velocity
limits from the file, and gravity (9.81 m/s²) is on by default. Every planning front door
accepts it.
"""

# %%
import matplotlib.pyplot as plt
import numpy as np

import geomotion as gm
from geomotion.planning.task_ellipsoids import task_ellipsoids
from geomotion.plots.fixed_base.robot import plot_robot_motions
from geomotion.robots import load_robot

panda = load_robot("panda")
print(panda.home)  # rad
print(panda.gravity_torque([panda.home]))  # N·m holding the home pose

# %%
# A joint-spline plan (minimum ∫‖q̈‖² dt) is a convex problem: it solves at once
goal = panda.home + np.array([1.0, 1.0, 0.0, 0.75, 0.0, 1.0, 0.0])
spline = gm.plan(panda, start_q=panda.home, goal_q=goal, cost="joint-spline")
print(spline.summary())

# %%
# Its cost with and without gravity
# ---------------------------------
# The same trajectory scored on the robot with ``gravity=0``: what is left is the inertial
# part, the cost the metric alone sees.
weightless = load_robot("panda", gravity=0.0)
with_g = gm.trajectory_costs(panda, spline.trajectory)
without_g = gm.trajectory_costs(weightless, spline.trajectory)
print(f"∫‖τ‖² dt with gravity {with_g.torque_squared:.1f} N²m²s, "
      f"without {without_g.torque_squared:.1f} N²m²s")  # fmt: skip

# %%
# The motion, with the end-effector's everted (unit-effort) ellipsoids at 7 instants
instants = spline.trajectory.evaluate(spline.trajectory.sample(7))[0]
ellipsoids = task_ellipsoids(panda, instants, "everted")
fig = plot_robot_motions(panda, {"joint-spline": spline.trajectory}, ellipsoids, "Panda, T = 1 s")

# %%
# A torque plan (the biased geodesic)
# -----------------------------------
# Minimising ∫‖τ‖² dt needs the robot's dynamics in the NLP (CasADi code, compiled on first
# use); the two-link double pendulum of example-robot-data keeps it quick here.
pendulum = load_robot("double-pendulum")
start, end = np.array([0.0, 0.0]), np.array([1.2, -0.8])
torque = gm.plan(pendulum, start_q=start, goal_q=end, cost="torque", knots=25)
plain = gm.plan(pendulum, start_q=start, goal_q=end, cost="joint-spline", knots=25)
print(torque.summary())

t, q, _, _ = torque.dense(200)
ts, qs, _, _ = plain.dense(200)
fig, ax = plt.subplots(figsize=(6, 3.5))
for j in range(2):
    ax.plot(t, q[:, j], label=f"torque plan, joint {j + 1}")
    ax.plot(ts, qs[:, j], "--", label=f"joint spline, joint {j + 1}")
ax.set(xlabel="time (s)", ylabel="joint angle (rad)", title="double pendulum with gravity")
ax.legend(fontsize="small")
plt.show()
print("∫‖τ‖² dt:", torque.costs.torque_squared, "(torque plan) vs", plain.costs.torque_squared)
