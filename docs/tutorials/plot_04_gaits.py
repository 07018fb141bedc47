"""
Gaits and their optimisation
============================

A gait is a closed curve in shape space. ``gm.displacement`` integrates its exact net motion
(and the Stokes estimate ∬D); ``gm.optimize_gait`` finds the most efficient gait (§4.6), here
for the low-Re swimmer with small settings (12 waypoints, no refinement).
"""

# %%

import geomotion as gm
from geomotion.locomotion.paced_gait import circle_start
from geomotion.plots.locomotion import (
    GAIT_ELLIPSE_GRID,
    GAIT_FIGURE_GRID,
    gait_figure,
    shape_unit,
)

# the optimiser works in minimum-perturbation coordinates, as ``geomotion gait`` does
model = gm.locomotion_model("low-re-swimmer", frame="minimum-perturbation")
circle = gm.CircleGait([0.0, 0.0], 1.0, clockwise=True)
print(gm.displacement(model.connection, circle).summary())

# %%
# Start from a clockwise circle of radius 1 rad paced by 12 waypoints
start = circle_start(-1.0, 12, shape_range=model.connection.shape_range)
result = gm.optimize_gait(model.connection, start, max_waypoints=12)
print(result.summary())

# %%
# The optimum over the constraint curvature (left) and the metric ellipses (right)
fig = gait_figure(
    gm.shape_field(model, "ccf", result.direction, grid=GAIT_FIGURE_GRID),
    gm.shape_field(model, "metric", "x", grid=GAIT_ELLIPSE_GRID),
    result,
    start,
    shape_unit=shape_unit(model.body),
)
