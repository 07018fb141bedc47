"""The fluid's (added) mass matrix of a locomotor at one shape, in its generalised velocities.

For a locomotor in an ideal fluid the reduced mass matrix (Pfaffian) is ``𝓜 = 𝓜_body + 𝓜_fluid``
for the generalised velocity ``u = (ξ_x, ξ_y, ξ_θ, ṙ₁, …, ṙₙ)``, ``ξ`` the body velocity of the
locomotor's body frame (its ``frame``: ``com``, ``middle``, ``link:K``, … — components along that
frame's axes, rotation about its origin) and ``ṙ`` the shape rates. :func:`locomotor_added_mass`
returns ``𝓜_fluid``: the fluid's kinetic energy is ``½ uᵀ 𝓜_fluid u``.

* Coupled chains (``ideal-fluid-coupled``, e.g. ``high-re-swimmer-coupled``): ``Jᵀ 𝓜_f J`` with
  ``𝓜_f`` the boundary-element matrix of all the ellipses together
  (:func:`~geomotion.mechanics.potential_flow.ellipse_chain_added_mass`, the chain's panel count)
  and ``J`` the stacked link Jacobians (each link's ``(vx, vy, ω)`` in its own axes, about its
  centre).
* Decoupled chains (``ideal-fluid``, e.g. ``high-re-swimmer``): ``Σ J_eᵀ A_e J_e`` with each
  link's own added mass ``A_e`` (eq. 4.41: the ellipse's, or the link's ``added_mass``).
* The coupled serpenoid: the boundary-element matrix of its deforming outline
  (:func:`~geomotion.mechanics.potential_flow.fluid_mass_matrix`).

Units of the entries: kg (translation–translation), kg·m (translation–rotation or shape),
kg·m² (rotation and shape pairs; shape rates in rad/s — kg·m⁴ and kg·m³ for a serpenoid's
curvature amplitudes in rad/m). The fluid density of the model is areal (kg/m², a 2-D flow).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.results import ClosedForm
from geomotion.serialization import jsonable
from geomotion.validation import as_float_array

__all__ = ["LocomotorAddedMass", "locomotor_added_mass"]

_UNITS = (
    "kg for translation pairs, kg·m for translation with rotation or a shape rate, kg·m² for "
    "rotation and shape-rate pairs (shape rates in rad/s)"
)


@dataclass(frozen=True)
class LocomotorAddedMass(ClosedForm):
    """The fluid's mass matrix of a locomotor at one shape (``connection --added-mass``).

    Attributes
    ----------
    system : str
        The locomotor's name.
    frame : str
        Its body frame: ``ξ`` has components along this frame's axes and the rotation is about
        its origin.
    model : str
        How the fluid was computed, in words.
    shape : ndarray, shape=(n,)
        The shape, rad (rad/m for serpenoid amplitudes).
    labels : tuple of str
        The generalised velocities, ``("x", "y", "theta", α1, …)``.
    matrix : ndarray, shape=(3+n, 3+n)
        ``𝓜_fluid``, symmetric positive semi-definite (units in :data:`units`).
    density : float
        Fluid density, kg/m² (areal, 2-D).
    units : str
        The units of the entries, in words.
    """

    system: str
    frame: str
    model: str
    shape: FloatArray
    labels: tuple[str, ...]
    matrix: FloatArray
    density: float
    units: str = _UNITS

    @property
    def message(self) -> str:
        """How the matrix was obtained."""
        return self.model

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe document.

        Returns
        -------
        dict
            ``matrix`` (nested lists), ``labels``, ``frame``, ``point`` (the origin of that
            frame), ``velocity`` (what ``u`` is), ``units``, ``density`` (kg/m²), ``model``.
        """
        return {
            "matrix": jsonable(self.matrix),
            "labels": list(self.labels),
            "frame": self.frame,
            "point": f"origin of the {self.frame} body frame (rotation ξ_θ about it)",
            "velocity": "u = (ξ_x, ξ_y, ξ_θ, ṙ…), ξ in the body frame's axes; fluid energy ½ uᵀMu",
            "units": self.units,
            "density": self.density,
            "model": self.model,
        }

    def summary(self) -> str:
        """The matrix with its labels, frame and units, as ``connection --added-mass`` prints.

        Returns
        -------
        str
        """
        width = max(len(label) for label in self.labels)
        lines = [
            f"  added mass (fluid, {self.model}), u = (ξ, ṙ) in the {self.frame} frame "
            f"about its origin; {self.units}:"
        ]
        for label, row in zip(self.labels, self.matrix, strict=True):
            lines.append(f"    {label:<{width}} " + "  ".join(f"{v: .6g}" for v in row))
        return "\n".join(lines)


def locomotor_added_mass(body: Any, shape: ArrayLike) -> LocomotorAddedMass:
    """The fluid's (added) mass matrix of a locomotor in an ideal fluid at one shape.

    Parameters
    ----------
    body : Locomotor
        A :class:`~geomotion.mechanics.LinkChain` in ``ideal-fluid`` (decoupled), a
        :class:`~geomotion.mechanics.CoupledFluidChain` or a
        :class:`~geomotion.mechanics.CoupledSerpenoid`.
    shape : array_like, shape=(n,)
        The shape, rad (rad/m for serpenoid amplitudes).

    Returns
    -------
    LocomotorAddedMass
        ``𝓜_fluid``, shape=(3+n, 3+n), for ``u = (ξ, ṙ)`` in the body's frame.

    Raises
    ------
    InvalidParameterError
        For a body with no potential-flow fluid (vacuum, viscous, strip theory), or a bad shape.
    SingularConfigurationError
        Where the coupled flow is undefined (links overlapping, a body folding onto itself).
    """
    from geomotion.mechanics.coupled_serpenoid import CoupledSerpenoid
    from geomotion.mechanics.link_chain import CoupledFluidChain, LinkChain

    medium = getattr(getattr(body, "medium", None), "name", None)
    point = as_float_array(shape, "shape").ravel()
    if isinstance(body, CoupledFluidChain):
        body.check_shape(point)
        matrix = _coupled_chain(body, body.points(point))
        model = f"coupled boundary-element flow, {body.panels} panels per link"
    elif isinstance(body, CoupledSerpenoid):
        body.check_shape(point)
        matrix = _coupled_serpenoid(body, body.points(point))
        model = "coupled boundary-element flow of the deforming outline"
    elif isinstance(body, LinkChain) and medium == "ideal-fluid":
        matrix = _decoupled_chain(body, body.points(point))
        model = "decoupled: each link's own added mass (eq. 4.41)"
    else:
        name = getattr(body, "name", type(body).__name__)
        raise InvalidParameterError(
            f"--added-mass: {name} has no potential-flow added mass (medium {medium}); it is "
            "defined for ideal-fluid chains (decoupled or coupled) and the coupled serpenoid"
        )
    labels = ("x", "y", "theta", *body.shape_labels)
    return LocomotorAddedMass(
        system=body.name,
        frame=body.frame,
        model=model,
        shape=point,
        labels=labels,
        matrix=0.5 * (matrix + matrix.T),
        density=float(body.medium.density),
    )


def _coupled_chain(body: Any, point: FloatArray) -> FloatArray:
    from geomotion.mechanics.potential_flow import ellipse_chain_added_mass

    poses = body.element_poses(point)
    axes = np.array([link.semi_axes for link in body.links], dtype=float)
    fluid = ellipse_chain_added_mass(
        poses[:, :2], poses[:, 2], axes, body.medium.density, panels=body.panels
    )
    jac = body.element_jacobians(point)
    return np.asarray(jac.T @ fluid @ jac, dtype=float)


def _decoupled_chain(body: Any, point: FloatArray) -> FloatArray:
    jac = body.element_jacobians(point)
    blocks = [
        np.diag(link.decoupled_added_mass(body.medium.density) or (0.0, 0.0, 0.0))
        for link in body.links
    ]
    out = np.zeros((jac.shape[1], jac.shape[1]))
    for index, block in enumerate(blocks):
        rows = jac[3 * index : 3 * index + 3]
        out += rows.T @ block @ rows
    return out


def _coupled_serpenoid(body: Any, point: FloatArray) -> FloatArray:
    from geomotion.mechanics.potential_flow import fluid_mass_matrix

    polygon, velocity = body._outline(point)
    return fluid_mass_matrix([polygon], [velocity], body.medium.density)
