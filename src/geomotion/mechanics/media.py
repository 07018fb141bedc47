"""Media a locomotor moves through, as per-element 3×3 tensors in the element's own frame.

An element is a rigid link (or a short piece of a continuous backbone) whose body velocity is
``ζ = (ζx, ζy, ζθ)`` along, across and about its own axis. An *inertial* medium gives the
element's kinetic energy ``½ ζᵀ C ζ`` (body inertia plus added mass, eqs. 4.41–4.42); a
*viscous* medium gives its drag ``F = −C ζ`` and so its dissipated power ``ζᵀ C ζ``
(resistive-force theory, eqs. A.3–A.5).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError

__all__ = [
    "MEDIA",
    "MEDIUM_SCALE_RANGE",
    "Medium",
    "ellipse_added_mass_diagonal",
    "link_tensor",
    "strip_tensor",
]


#: medium name → "inertial" or "viscous"
#: a medium's density, drag and drag ratio lie in this range (SI): twelve decades either side
MEDIUM_SCALE_RANGE = (1e-12, 1e12)

MEDIA: dict[str, str] = {
    "vacuum": "inertial",
    "ideal-fluid": "inertial",
    "ideal-fluid-coupled": "inertial",
    "viscous": "viscous",
    "viscous-contact": "viscous",
    "empirical": "viscous",
}


@dataclass(frozen=True)
class Medium:
    """A medium and its parameters.

    Attributes
    ----------
    name : str
        One of :data:`MEDIA`.
    density : float
        Fluid density ρ, kg/m² (2-D), for the ideal fluids.
    drag : float
        Longitudinal drag coefficient c per unit length, N·s/m², for the viscous media.
    drag_ratio : float
        Lateral/longitudinal drag ratio k (2 for slender bodies at low Reynolds number).
    """

    name: str
    density: float = 1.0
    drag: float = 1.0
    drag_ratio: float = 2.0

    def __post_init__(self) -> None:
        if self.name not in MEDIA:
            known = ", ".join(MEDIA)
            raise InvalidParameterError(f"unknown medium {self.name!r}; known media: {known}")
        lo, hi = MEDIUM_SCALE_RANGE
        for key in ("density", "drag", "drag_ratio"):
            value = getattr(self, key)
            if isinstance(value, bool) or not isinstance(value, int | float | np.number):
                raise InvalidParameterError(f"medium {key} must be a number, got {value!r}")
            if not np.isfinite(value) or value <= 0:
                raise InvalidParameterError(f"medium {key} must be > 0, got {value}")
            if not lo <= value <= hi:
                raise InvalidParameterError(
                    f"medium {key} must be within [{lo:g}, {hi:g}] (SI), got {value:g}"
                )

    @property
    def kind(self) -> str:
        """``inertial`` (momentum conserved) or ``viscous`` (zero net force)."""
        return MEDIA[self.name]


def ellipse_added_mass_diagonal(a: float, b: float, density: float) -> FloatArray:
    """2-D potential-flow added mass of an ellipse in its own frame (eq. 4.42).

    Surge (along the semi-axis ``a``) ``πρb²``, sway ``πρa²``, rotation ``πρ(a² − b²)²/8``.

    Parameters
    ----------
    a, b : float
        Semi-axes, m.
    density : float
        Fluid density, kg/m² (2-D).

    Returns
    -------
    ndarray, shape=(3,)
        Surge, sway (kg), rotation (kg·m²).
    """
    return np.array(
        [np.pi * density * b**2, np.pi * density * a**2, np.pi * density * (a**2 - b**2) ** 2 / 8]
    )


def link_tensor(
    medium: Medium,
    length: float,
    mass: float,
    inertia: float,
    added_mass: tuple[float, float, float] | None = None,
) -> FloatArray:
    """The 3×3 tensor of a rigid link of ``length`` in ``medium``.

    ``vacuum`` and ``ideal-fluid-coupled`` (whose fluid part is solved for the whole chain):
    ``diag(m, m, I)``. ``ideal-fluid``: plus the decoupled ``added_mass`` (surge, sway,
    rotation). ``viscous``: drag integrated along the link, lateral velocity ``ζy + lζθ`` at
    ``l ∈ [−L/2, L/2]``, giving ``diag(cL, kcL, kcL³/12)`` (eqs. A.3–A.5 derived; see Errata).

    Parameters
    ----------
    medium : Medium
        The medium.
    length : float
        Link length ``L``, m.
    mass : float
        Link mass, kg.
    inertia : float
        Rotational inertia about the centre, kg·m².
    added_mass : (float, float, float), optional
        Decoupled added mass (ideal fluid).

    Returns
    -------
    ndarray, shape=(3, 3)
        Inertia (kg, kg·m²) or drag (N·s/m, N·m·s) tensor ``C_e``.
    """
    if medium.kind == "viscous":
        c, k = medium.drag, medium.drag_ratio
        return np.diag([c * length, k * c * length, k * c * length**3 / 12.0])
    body = np.diag([mass, mass, inertia])
    if medium.name == "ideal-fluid":
        if added_mass is None:
            raise InvalidParameterError("an ideal-fluid link needs semi-axes or an added mass")
        return body + np.diag(np.asarray(added_mass, dtype=float))
    return body


def strip_tensor(medium: Medium, line_density: float, half_width: FloatArray) -> FloatArray:
    """Per-unit-length tensor of a backbone element (continuum).

    A thin cross-section has no rotational inertia or drag of its own; turning is resisted
    through the lateral terms integrated along the backbone. ``viscous``: ``diag(c, kc, 0)``.
    ``vacuum``: ``diag(μ, μ, 0)``. ``ideal-fluid`` (strip theory, the continuum limit of
    eq. 4.42 for a slender body): sway added mass ``πρw²`` of the local half-width ``w``.

    Parameters
    ----------
    medium : Medium
        The medium.
    line_density : float
        Body mass per unit length ``μ``, kg/m.
    half_width : ndarray, shape=(...)
        Local half-width ``w``, m.

    Returns
    -------
    ndarray, shape=(..., 3, 3)
        Per unit length (kg/m or N·s/m²).
    """
    w = np.asarray(half_width, dtype=float)
    out = np.zeros(w.shape + (3, 3))
    if medium.kind == "viscous":
        out[..., 0, 0] = medium.drag
        out[..., 1, 1] = medium.drag * medium.drag_ratio
        return out
    out[..., 0, 0] = line_density
    out[..., 1, 1] = line_density
    if medium.name == "ideal-fluid":
        out[..., 1, 1] += np.pi * medium.density * w**2
    return out
