"""Real robots from URDF files: fixed-base arms and legs for the planners (issue 17).

:func:`load_robot` reads a URDF — a catalogue robot of the installed ``example-robot-data``
package (:data:`ROBOTS`: ``panda``, ``ur5``, …) or a file of your own — and returns a
:class:`Robot`, a :class:`~geomotion.mechanics.FixedBaseSystem` whose mass matrix, bias and
gravity torque come from ``adam-robotics`` (CasADi, exact derivatives), so every fixed-base
front door (``plan``, ``track``, costs, ellipses) works on it as on the dissertation's
mechanisms.

Two checks that share nothing with the model: :mod:`geomotion.robots.rescoring` re-scores a
trajectory with Pinocchio, and :mod:`geomotion.robots.drake_peer` solves the same start–stop
problem with Drake (both imported on use: ``pip install 'geomotion[robots,peers]'``).
"""

from geomotion.robots.catalogue import ROBOTS, RobotEntry, example_robot_data_folder, load_robot
from geomotion.robots.model import STANDARD_GRAVITY_ROBOTS, JointLimit, Robot
from geomotion.robots.urdf import UrdfDescription, UrdfJoint

__all__ = [
    "ROBOTS",
    "STANDARD_GRAVITY_ROBOTS",
    "JointLimit",
    "Robot",
    "RobotEntry",
    "UrdfDescription",
    "UrdfJoint",
    "example_robot_data_folder",
    "load_robot",
]
