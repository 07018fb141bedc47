"""
Locomotion geometry: connection and constraint curvature
========================================================

For a moving-base system the local connection maps shape velocities to body velocities,
ξ = −A(r) ṙ (ch. 4). Its constraint curvature D (the exterior derivative plus the Lie bracket)
tells, by Stokes' theorem, how much net motion a small gait enclosing a region produces. Here
the three-link swimmer at low Reynolds number.
"""

# %%

import geomotion as gm
from geomotion.plots.locomotion import shape_field_figure

model = gm.locomotion_model("low-re-swimmer")
print(gm.connection_at(model, [0.3, -0.5]).summary())

# %%
# The constraint curvature of the forward (x) motion over shape space
ccf = gm.shape_field(model, "ccf", "x", grid=21)
fig = shape_field_figure(model.body, ccf)

# %%
# The connection's x row as arrows: the shape motions that push the body forward
arrows = gm.shape_field(model, "connection", "x", grid=13)
fig = shape_field_figure(model.body, arrows)
