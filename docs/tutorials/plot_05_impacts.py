"""
Impacts: the tethered puck
==========================

A puck sliding on a table is caught by a tether (ch. 5). The impulse the taut tether applies
lies along a line in the energy ellipse of (radial velocity, spin), so the post-impact state is
a chord of that ellipse (eq. 5.13). Angles are in radians in Python (the command line takes
degrees).
"""

# %%
import numpy as np

import geomotion as gm
from geomotion.plots.impact import bounce_figure

# the worked example of §5.6.1: an inline tether, the attachment 90° behind the centre
worked = gm.tether_bounce(gm.Puck.disk(), tether_angle=0.0, offset_angle=-np.pi / 2)
print(worked.summary())
fig = bounce_figure(worked)

# %%
# A ring-shaped puck on a 45° tether, spinning at 5 rad/s
ring = gm.tether_bounce(gm.Puck.ring(), tether_angle=np.pi / 4, offset_angle=np.pi / 2, spin=5.0)
print(ring.summary())
fig = bounce_figure(ring)
