"""
Empirical models
================

When a robot's connection cannot be derived, it can be fitted from test motions (ch. 7): the
body velocities and the power recorded along shape trajectories. geomotion ships a SYNTHETIC
data set of a snake robot (generated, not measured) to show the pipeline.
"""

# %%

import geomotion as gm
from geomotion.empirical.fitted import fit_figure_data
from geomotion.plots.empirical import empirical_figure

run = gm.fit_dataset()  # the packaged synthetic CSV files
print(run.summary())

# %%
# The fitted constraint curvature and power metric (figs. 7.1–7.2)
fig = empirical_figure(fit_figure_data(run.fit))

# %%
# A saved fit is a locomotion model like any other: optimise a gait on it
import tempfile  # noqa: E402
from pathlib import Path  # noqa: E402

folder = Path(tempfile.mkdtemp())
saved = gm.fit_dataset(out=folder / "snake_fit.npz")
model = gm.locomotion_model(str(folder / "snake_fit.npz"))
circle = gm.CircleGait([0.0, 0.0], 1.0, clockwise=True)
print(gm.displacement(model.connection, circle).summary())
