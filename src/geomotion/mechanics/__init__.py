"""Physical models: fixed-base mechanisms and their mass matrices; locomotors and their media.

Locomotors (ch. 4, app. A) subclass :class:`Locomotor`, the extension point for a new
moving-base system (its docstring lists what to declare): :class:`LinkChain` (and
:class:`CoupledFluidChain`, the boundary-element ideal fluid) and :class:`Serpenoid` (and
:class:`CoupledSerpenoid`), each in a :class:`Medium`.
"""

from geomotion.mechanics.chains import Link, planar_serial_chain, two_link_inverse_kinematics
from geomotion.mechanics.coupled_serpenoid import CoupledSerpenoid
from geomotion.mechanics.fixed_base import FixedBaseSystem
from geomotion.mechanics.link_chain import ChainLink, CoupledFluidChain, LinkChain
from geomotion.mechanics.locomotor import Locomotor
from geomotion.mechanics.mechanism import Body, Mechanism, PathConstraint, mass_matrix_of_bodies
from geomotion.mechanics.media import MEDIA, Medium
from geomotion.mechanics.serpenoid import Serpenoid
from geomotion.mechanics.symbolic import CompiledArray

__all__ = [
    "MEDIA",
    "Body",
    "ChainLink",
    "CompiledArray",
    "CoupledFluidChain",
    "CoupledSerpenoid",
    "FixedBaseSystem",
    "Link",
    "LinkChain",
    "Locomotor",
    "Mechanism",
    "Medium",
    "PathConstraint",
    "Serpenoid",
    "mass_matrix_of_bodies",
    "planar_serial_chain",
    "two_link_inverse_kinematics",
]
