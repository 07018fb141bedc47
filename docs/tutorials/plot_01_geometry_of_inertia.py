"""
Geometry of inertia
===================

A mass matrix is a Riemannian metric on configuration space (ch. 2). Its geodesics are the
torque-free motions, and its ellipses show which velocities cost the same kinetic energy. Here
a point mass on a sphere, in (longitude, latitude) coordinates.
"""

# %%
# The metric
# ----------
# ``get_system`` returns a mechanism whose ``metric`` is vectorised over configurations.
import matplotlib.pyplot as plt
import numpy as np

import geomotion as gm
from geomotion.plots.fixed_base import Curve, plot_sphere_chart
from geomotion.plots.fixed_base.ellipses import plot_ellipse_grid

sphere = gm.get_system("sphere")
print(sphere.metric(np.array([[0.0, 0.0], [0.0, 1.0]])))  # diag(m R² cos² lat, m R²)

# %%
# A geodesic between two points
# -----------------------------
# The two-point problem (eq. 2.4) minimises the curve energy. On the chart the geodesic bends
# toward the pole: it is the great circle, shorter than the straight chart line.
result = gm.geodesic(sphere, [-1.2, 0.5], goal_q=[1.2, 0.5])
print(result.summary())
chart_line = np.linspace([-1.2, 0.5], [1.2, 0.5], 50)

fig, ax = plt.subplots(figsize=(6, 4))
plot_sphere_chart(
    ax,
    sphere,
    [
        Curve("straight chart line", chart_line, {"color": "tab:gray", "linestyle": "--"}),
        Curve("geodesic", result.path.q, {"color": "tab:red"}),
    ],
    lon_range=(-1.5, 1.5),
    lat_range=(-0.2, 1.3),
)
ax.legend(loc="lower center")
plt.show()

# %%
# Ellipse fields
# --------------
# ``ellipse_grid`` tabulates the metric's ellipses (unit kinetic energy velocities) on a
# lattice; the everted kind shows the accelerations reachable with unit effort.
grid = gm.ellipse_grid(sphere, kind="metric", grid=9)
ax = plot_ellipse_grid(grid)
