"""
Your own system
===============

Every front door takes a system you describe yourself, in five ways: a mechanism in Python
(sympy bodies), a planar chain in TOML, a locomotor chain in TOML, a model fitted from your own
CSV measurements, and a URDF file. This example writes each one into a temporary folder and
uses it; the same files work on the command line (``geomotion plan my_arm.toml …``).
"""

# %%
# A mechanism in Python
# ---------------------
# Give the joint coordinates as sympy symbols and each body's centre of mass (and, for a planar
# rigid body, its angle and inertia) as expressions of them: geomotion derives ``M(q)``, its
# derivatives and the Coriolis terms exactly. Here a point mass of 1.5 kg on a rotating,
# extending leg (the tip at radius r and angle θ).
import tempfile
from pathlib import Path

import numpy as np
import sympy as sp

import geomotion as gm
from geomotion.plots.fixed_base.plan import plot_plan
from geomotion.plots.locomotion import shape_field_figure

theta, r = sp.symbols("theta r", real=True)
leg = gm.Mechanism(
    name="my-leg",
    description="a 1.5 kg mass on a rotating, extending leg",
    coordinates=(theta, r),
    coordinate_names=("theta", "r"),
    coordinate_units=("rad", "m"),
    bodies=(gm.Body(1.5, sp.Matrix([r * sp.cos(theta), r * sp.sin(theta)])),),
    task_map=sp.Matrix([r * sp.cos(theta), r * sp.sin(theta)]),
)
print(leg.metric(np.array([0.0, 0.8])))  # diag(m r², m)
swing = gm.plan(leg, start_q=[0.0, 0.8], goal_q=[2.0, 0.8], duration=1.0, cost="torque")
print(swing.summary())
fig = plot_plan(swing)

# %%
# A planar chain in TOML
# ----------------------
# Links base first; ``com`` and ``inertia`` default to a uniform rod.
folder = Path(tempfile.mkdtemp())
(folder / "my_arm.toml").write_text(
    """
name = "my-arm"
tip_mass = 0.5
[[links]]
length = 0.4
mass = 1.2
com = 0.2
inertia = 0.016
[[links]]
length = 0.3
mass = 0.8
[bounds]
lower = [-3.0, -2.5]
upper = [3.0, 2.5]
"""
)
arm = gm.get_system(str(folder / "my_arm.toml"))
reach = gm.plan(arm, start=[0.5, 0.2], goal=[0.1, 0.5], cost="torque")
print(reach.summary())

# %%
# A locomotor in TOML
# -------------------
# A ``[locomotor]`` table makes a moving-base chain (links tail first): here three slender
# ellipses in an ideal fluid, with decoupled added mass.
(folder / "eel.toml").write_text(
    """
name = "eel"
[locomotor]
medium = "ideal-fluid"
density = 1.0
shape_range = [-2.0, 2.0]
[[links]]
length = 1.0
semi_axes = [0.45, 0.05]
[[links]]
length = 1.0
semi_axes = [0.45, 0.05]
[[links]]
length = 1.0
semi_axes = [0.45, 0.05]
"""
)
eel = gm.locomotion_model(str(folder / "eel.toml"))
fig = shape_field_figure(eel.body, gm.shape_field(eel, "ccf", "x", grid=21))

# %%
# A model fitted from your own CSV
# --------------------------------
# Test motions: at shape α, a small shape velocity α̇ and the measured body velocity ξ (m/s,
# rad/s); for the power metric a shape change dα over dt and the power P (W), with
# P² dt² = dαᵀ M_p dα. Here the "measurements" come from a made-up connection with 1 % noise.
rng = np.random.default_rng(3)
alpha = rng.uniform(-1.2, 1.2, size=(600, 2))
dalpha = rng.normal(size=(600, 2))
a_x = 0.3 * np.stack([-np.sin(alpha[:, 1]), np.sin(alpha[:, 0])], axis=1)  # A's x row
xi = np.stack([-np.sum(a_x * dalpha, axis=1), 0.0 * dalpha[:, 0], 0.05 * dalpha[:, 0]], axis=1)
xi *= 1 + 0.01 * rng.normal(size=xi.shape)
np.savetxt(
    folder / "conn.csv",
    np.hstack([alpha, dalpha, xi]),
    delimiter=",",
    header="alpha1,alpha2,dalpha1,dalpha2,xi_x,xi_y,xi_theta",
    comments="",
)
dt = 0.1
step = 0.05 * dalpha
weight = 1.0 + 0.2 * np.sum(alpha**2, axis=1)  # M_p = weight · I
power = np.sqrt(weight * np.sum(step**2, axis=1)) / dt
np.savetxt(
    folder / "power.csv",
    np.hstack([alpha, step, np.full((600, 1), dt), power[:, None]]),
    delimiter=",",
    header="alpha1,alpha2,dalpha1,dalpha2,dt,power",
    comments="",
)
fit = gm.fit_from_csv(folder / "conn.csv", folder / "power.csv", grid=11)
print(fit.summary())

# %%
# A URDF of your own
# ------------------
# Any fixed-base URDF: a vertical two-link arm (revolute joints about y, gravity along −z).
LINK = """
  <link name="{name}">
    <inertial><origin xyz="0 0 0.15"/><mass value="{mass}"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>"""
JOINT = """
  <joint name="{name}" type="revolute">
    <parent link="{parent}"/><child link="{child}"/><origin xyz="0 0 {z}"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="50" velocity="4"/>
  </joint>"""
urdf = "\n".join(
    [
        '<robot name="my-urdf-arm">',
        '  <link name="base"/>',
        LINK.format(name="upper", mass=1.0),
        LINK.format(name="fore", mass=0.6),
        '  <link name="tool"/>',
        JOINT.format(name="shoulder", parent="base", child="upper", z=0.0),
        JOINT.format(name="elbow", parent="upper", child="fore", z=0.3),
        '  <joint name="tool_fixed" type="fixed"><parent link="fore"/><child link="tool"/>'
        '<origin xyz="0 0 0.3"/></joint>',
        "</robot>",
    ]
)
(folder / "my_arm.urdf").write_text(urdf)

from geomotion.robots import load_robot  # noqa: E402

mine = load_robot(folder / "my_arm.urdf", tip="tool")
lift = gm.plan(mine, start_q=[1.2, 0.5], goal_q=[-0.4, 0.8], cost="joint-spline")
print(lift.summary())
