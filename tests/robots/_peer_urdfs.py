"""URDF strings with closed-form dynamics, shared by the Pinocchio and Drake peer tests."""

INERTIA = """
    <inertial>
      <origin xyz="{x} 0 {z}"/>
      <mass value="{m}"/>
      <inertia ixx="{j}" ixy="0" ixz="0" iyy="{j}" iyz="0" izz="{j}"/>
    </inertial>"""


def pendulum(mass=1.5, length=0.7, inertia=0.02, joint_type="revolute"):
    """One link swinging about y; its centre of mass hangs ``length`` below the joint at q = 0.

    ``τ = (m l² + J) q̈ + m g l sin q``.
    """
    limit = '<limit lower="-3" upper="3" effort="100" velocity="10"/>'
    return f"""<?xml version="1.0"?>
<robot name="pendulum">
  <link name="base"/>
  <link name="arm">{INERTIA.format(x=0, z=-length, m=mass, j=inertia)}
  </link>
  <joint name="swing" type="{joint_type}">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0 0 1"/><axis xyz="0 1 0"/>
    {limit if joint_type != "continuous" else ""}
  </joint>
</robot>"""


def rotor(inertia=0.3):
    """A disc spinning about the vertical axis: gravity does no work, ``τ = I q̈``."""
    return f"""<?xml version="1.0"?>
<robot name="rotor">
  <link name="base"/>
  <link name="disc">{INERTIA.format(x=0, z=0, m=2.0, j=inertia)}
  </link>
  <joint name="spin" type="continuous">
    <parent link="base"/><child link="disc"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>"""


def two_link(m1=1.0, m2=0.8, l1=0.6, c1=0.3, c2=0.25, j1=0.03, j2=0.02, middle=False):
    """A planar double pendulum about y (links hang along -z; centres ``c1``, ``c2`` below
    their joints, second joint ``l1`` below the first).

    With ``middle`` a third, massless-tip revolute joint ``wrist`` (also about y) sits between
    the two links at the second joint's place, so locking it at 0 leaves the double pendulum.
    """
    wrist = ""
    parent = "upper"
    if middle:
        wrist = f"""
  <link name="knuckle"/>
  <joint name="wrist" type="revolute">
    <parent link="upper"/><child link="knuckle"/>
    <origin xyz="0 0 {-l1}"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="10"/>
  </joint>"""
        parent = "knuckle"
    elbow_origin = "0 0 0" if middle else f"0 0 {-l1}"
    return f"""<?xml version="1.0"?>
<robot name="two_link">
  <link name="base"/>
  <link name="upper">{INERTIA.format(x=0, z=-c1, m=m1, j=j1)}
  </link>
  <link name="lower">{INERTIA.format(x=0, z=-c2, m=m2, j=j2)}
  </link>
  <link name="tip"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 2"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="10"/>
  </joint>{wrist}
  <joint name="elbow" type="revolute">
    <parent link="{parent}"/><child link="lower"/>
    <origin xyz="{elbow_origin}"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="10"/>
  </joint>
  <joint name="tip_joint" type="fixed">
    <parent link="lower"/><child link="tip"/>
    <origin xyz="0 0 -0.5"/>
  </joint>
</robot>"""


def two_link_mass_matrix(q1, q2, m1=1.0, m2=0.8, l1=0.6, c1=0.3, c2=0.25, j1=0.03, j2=0.02):
    """Closed-form ``M`` of :func:`two_link` (relative angles; shoulder first)."""
    import numpy as np

    m11 = j1 + j2 + m1 * c1**2 + m2 * (l1**2 + c2**2 + 2 * l1 * c2 * np.cos(q2))
    m12 = j2 + m2 * (c2**2 + l1 * c2 * np.cos(q2))
    m22 = j2 + m2 * c2**2
    return np.array([[m11, m12], [m12, m22]])
