"""
Fixed-base planning: the biased geodesic
========================================

The Minitaur leg (§3.4) moves its toe from one side to the other in 0.42 s. The geodesic is the
path of least inertial cost; the *biased geodesic* (eq. 3.6) minimises the actuator effort
∫‖τ‖² dt instead, and leaves the geodesic where the everted metric makes acceleration cheap.
"""

# %%

import geomotion as gm
from geomotion.planning.ellipses import plan_ellipses
from geomotion.plots.fixed_base.plan import plot_plan

leg = gm.get_system("minitaur")
move = dict(start=[0.14, -0.24], goal=[-0.14, -0.24], duration=0.42)
biased = gm.plan(leg, cost="torque", **move)
straight = gm.plan(leg, cost="geodesic", **move)
print(biased.summary())
print(straight.summary())
print("torque cost ratio:", biased.costs.torque_squared / straight.costs.torque_squared)

# %%
# The biased geodesic over the everted (unit-effort) ellipses, with its motor torques
fig = plot_plan(biased, plan_ellipses(biased))

# %%
# The geodesic: a straight toe path, but more effort
fig = plot_plan(straight, plan_ellipses(straight))
