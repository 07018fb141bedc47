"""Physical models: fixed-base mechanisms and their mass matrices; locomotors and their media.

Locomotors (ch. 4, app. A) subclass :class:`Locomotor`, the extension point for a new
moving-base system (its docstring lists what to declare): :class:`LinkChain` (and
:class:`CoupledFluidChain`, the boundary-element ideal fluid) and :class:`Serpenoid` (and
:class:`CoupledSerpenoid`), each in a :class:`Medium`.
"""

from typing import TYPE_CHECKING

from geomotion._lazy import lazy_exports

#: public name → defining module; each loads on first use (geomotion._lazy)
_EXPORTS = {
    "MEDIA": "geomotion.mechanics.media",
    "Body": "geomotion.mechanics.mechanism",
    "ChainLink": "geomotion.mechanics.link_chain",
    "CompiledArray": "geomotion.mechanics.symbolic",
    "CoupledFluidChain": "geomotion.mechanics.link_chain",
    "CoupledSerpenoid": "geomotion.mechanics.coupled_serpenoid",
    "FixedBaseSystem": "geomotion.mechanics.fixed_base",
    "Link": "geomotion.mechanics.chains",
    "LinkChain": "geomotion.mechanics.link_chain",
    "Locomotor": "geomotion.mechanics.locomotor",
    "Mechanism": "geomotion.mechanics.mechanism",
    "Medium": "geomotion.mechanics.media",
    "PathConstraint": "geomotion.mechanics.mechanism",
    "Serpenoid": "geomotion.mechanics.serpenoid",
    "mass_matrix_of_bodies": "geomotion.mechanics.mechanism",
    "planar_serial_chain": "geomotion.mechanics.chains",
    "two_link_inverse_kinematics": "geomotion.mechanics.chains",
}
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

if TYPE_CHECKING:  # the static view of the lazy names, for mypy and editors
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
