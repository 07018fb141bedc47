"""
Jumping: the spider
===================

A jumping spider extends a spring-loaded rear leg while its pin-jointed front leg vaults the
body (ch. 6). ``Jumper.from_options`` takes the front-leg angle in degrees and the
non-dimensional stiffness ρ = k / (m g (L1 + L2)); ``jump_report`` simulates the phases to
landing.
"""

# %%

import geomotion as gm
from geomotion.plots.jumping import jump_figure

vault = gm.jump_report(gm.Jumper.from_options(front_leg_angle_deg=60, stiffness_ratio=10))
print(vault.summary())
fig = jump_figure(vault.result)

# %%
# A stiff spring and a front leg beyond 90°: the front foot lifts at once and the body aims
aim = gm.jump_report(gm.Jumper.from_options(front_leg_angle_deg=100, stiffness_ratio=1000))
print(aim.summary())
fig = jump_figure(aim.result)
