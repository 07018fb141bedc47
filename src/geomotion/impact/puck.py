"""The tethered projectile of chapter 5: a planar rigid puck and its tension-only tether.

Conventions (fixed once for the whole :mod:`geomotion.impact` package, figs. 5.3–5.4)
--------------------------------------------------------------------------------------
* The anchor is the origin of the world frame. At the slack→taut transition the **tether
  direction** ``r̂`` points from the anchor to the attachment point and ``θ̂ = ẑ × r̂``; together
  they form the tether-aligned frame of fig. 5.4. Velocities ``(v_r, v_θ)`` are the centre of
  mass's components in that frame; the spin ``ω = φ̇`` is counter-clockwise positive (rad/s).
* The **tether angle** ``ψ`` is the direction of the pre-impact velocity measured from ``r̂``
  (counter-clockwise): ``v = s (cos ψ r̂ + sin ψ θ̂)``. ``ψ = 0`` is the inline tether anchored
  directly behind the puck. With the initial velocity along ``+y`` as in fig. 5.3, the
  dissertation's global tether angle is ``β = π/2 − ψ`` (so its "45° tether" is ``ψ = π/4`` and
  its "90° tether" of §5.5.2 is the inline tether ``ψ = 0``).
* The **offset angle** ``α`` is the direction of the line from the attachment point to the centre
  of mass, measured counter-clockwise from ``r̂``: ``R⃗ = ℓ (cos α r̂ + sin α θ̂)`` with ``ℓ`` the
  attachment radius. ``α = 0`` (anchor–attachment–centre collinear) and ``α = π`` put the line of
  action through the centre of mass; the signed moment arm about the centre of mass is
  ``d = ℓ sin α``, so that ``Δφ̇ / Δv_r = m ℓ sin α / I`` exactly as in eq. (5.13).

Defaults
--------
The radius ``R = 0.063 m`` is the one the worked example of §5.6.1–5.6.2 implies (see
:func:`geomotion.impact.implied_puck_radius`); the dissertation gives no mass, so ``m = 0.1 kg``
is assumed (impulse-model outputs do not depend on it). The tether defaults (``L₀ = 1 m``,
``k = 5·10⁴ N/m``) give ``ρ = √(k/m)·L₀/v_θ = 1000`` for a 1 m/s approach on the 45° tether,
inside the converged region ``ρ > 100`` of fig. 5.5 and comparable to the experiments' ``ρ > 850``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

from geomotion.errors import InvalidParameterError
from geomotion.validation import bounded_scalar, finite_scalar, positive_scalar

__all__ = [
    "DEFAULT_PUCK_MASS",
    "DEFAULT_PUCK_RADIUS",
    "DEFAULT_TETHER_LENGTH",
    "DEFAULT_TETHER_STIFFNESS",
    "DISK_INERTIA_RATIO",
    "PUCK_RANGES",
    "PUCK_SHAPES",
    "RING_INERTIA_RATIO",
    "TETHER_LENGTH_RANGE",
    "Puck",
    "Tether",
    "as_puck",
    "as_tether",
    "make_puck",
]

DEFAULT_PUCK_RADIUS = 0.063
"""Puck radius implied by the worked example of §5.6.1–5.6.2, m."""

DEFAULT_PUCK_MASS = 0.1
"""Assumed puck mass, kg (the dissertation gives none)."""

DEFAULT_TETHER_LENGTH = 1.0
"""Assumed unstretched tether length ``L₀``, m."""

DEFAULT_TETHER_STIFFNESS = 5.0e4
"""Assumed tether stiffness ``k``, N/m (``ρ = 1000`` at 1 m/s on the 45° tether)."""

DISK_INERTIA_RATIO = 0.5
"""``I / (m R²)`` of a solid disk."""

RING_INERTIA_RATIO = 1.0
"""``I / (m R²)`` of a thin ring."""

PUCK_SHAPES: dict[str, float] = {"disk": DISK_INERTIA_RATIO, "ring": RING_INERTIA_RATIO}
"""Named shapes and their ``I / (m R²)``; ``"disk"`` is the default shape."""

PUCK_RANGES: dict[str, tuple[float, float, str]] = {
    "radius": (1e-6, 1e6, "m"),
    "mass": (1e-9, 1e9, "kg"),
    "inertia_ratio": (1e-6, 1e6, ""),
}
"""Allowed ``(low, high, unit)`` of a puck's radius, mass and ``I/(mR²)``: energies
``m v²`` and ``κ m R² ω²`` then stay far inside the floating-point range."""

TETHER_LENGTH_RANGE = (1e-6, 1e6)
"""Allowed unstretched tether length ``L₀``, m."""


@dataclass(frozen=True)
class Puck:
    """A planar rigid projectile with a tether attachment point (§5.4, fig. 5.3).

    Parameters
    ----------
    radius : float
        Puck radius ``R``, m (> 0).
    mass : float
        Mass ``m``, kg (> 0).
    inertia_ratio : float
        ``κ = I / (m R²)`` (> 0): 1/2 for a solid disk, 1 for a thin ring.
    attachment_ratio : float
        Distance of the attachment point from the centre of mass in units of ``R`` (>= 0):
        1 attaches at the rim (outboard), 0 at the centre of mass.

    Notes
    -----
    The tether lies out of the puck's plane (footnote 1 of ch. 5), so any offset angle is allowed.
    """

    radius: float = DEFAULT_PUCK_RADIUS
    mass: float = DEFAULT_PUCK_MASS
    inertia_ratio: float = DISK_INERTIA_RATIO
    attachment_ratio: float = 1.0

    def __post_init__(self) -> None:
        for name, (low, high, unit) in PUCK_RANGES.items():
            value = positive_scalar(finite_scalar(getattr(self, name), name), name)
            object.__setattr__(self, name, bounded_scalar(value, name, low, high, unit))
        ratio = finite_scalar(finite_scalar(self.attachment_ratio, "attachment_ratio"),
                              "attachment_ratio")  # fmt: skip
        if ratio < 0.0:
            raise InvalidParameterError(f"`attachment_ratio` must be >= 0 (got {ratio:g})")
        object.__setattr__(
            self, "attachment_ratio", bounded_scalar(ratio, "attachment_ratio", 0.0, 1e3)
        )

    @classmethod
    def disk(cls, radius: float = DEFAULT_PUCK_RADIUS, mass: float = DEFAULT_PUCK_MASS) -> Puck:
        """A solid disk, ``I = ½ m R²``, tethered at its rim.

        Parameters
        ----------
        radius : float, optional
            Puck radius ``R``, m (> 0).
        mass : float, optional
            Puck mass ``m``, kg (> 0).

        Returns
        -------
        Puck
        """
        return cls(radius=radius, mass=mass, inertia_ratio=DISK_INERTIA_RATIO)

    @classmethod
    def ring(cls, radius: float = DEFAULT_PUCK_RADIUS, mass: float = DEFAULT_PUCK_MASS) -> Puck:
        """A thin ring, ``I = m R²``, tethered at its rim.

        Parameters
        ----------
        radius : float, optional
            Puck radius ``R``, m (> 0).
        mass : float, optional
            Puck mass ``m``, kg (> 0).

        Returns
        -------
        Puck
        """
        return cls(radius=radius, mass=mass, inertia_ratio=RING_INERTIA_RATIO)

    def at_center(self) -> Puck:
        """The same puck with the tether attached at its centre of mass.

        Returns
        -------
        Puck
            ``attachment_ratio = 0``; radius, mass and inertia ratio unchanged.
        """
        return replace(self, attachment_ratio=0.0)

    def with_inertia_ratio(self, inertia_ratio: float) -> Puck:
        """The same puck with another ``I / (m R²)``.

        Parameters
        ----------
        inertia_ratio : float
            ``κ = I / (m R²)`` (> 0).

        Returns
        -------
        Puck
        """
        return replace(self, inertia_ratio=inertia_ratio)

    @property
    def inertia(self) -> float:
        """Moment of inertia about the centre of mass ``I = κ m R²``, kg·m²."""
        return float(self.inertia_ratio * self.mass * self.radius**2)

    @property
    def attachment_radius(self) -> float:
        """Distance ``ℓ`` from the centre of mass to the attachment point, m."""
        return float(self.attachment_ratio * self.radius)

    @property
    def radius_of_gyration(self) -> float:
        """``√(I/m) = R √κ``, m (fig. 5.8)."""
        return float(self.radius * math.sqrt(self.inertia_ratio))

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe description.

        Returns
        -------
        dict
        """
        return {
            "radius": float(self.radius),
            "mass": float(self.mass),
            "inertia_ratio": float(self.inertia_ratio),
            "attachment_ratio": float(self.attachment_ratio),
            "inertia": self.inertia,
        }


@dataclass(frozen=True)
class Tether:
    """A massless, tension-only elastic tether anchored at the world origin (eqs. 5.4–5.5).

    Parameters
    ----------
    length : float
        Unstretched length ``L₀``, m (> 0).
    stiffness : float
        Spring constant ``k``, N/m (> 0); tension ``k (L − L₀)`` while taut, zero while slack.
    restitution : float
        Coefficient of restitution ``e`` in ``(0, 1]`` the tether's damper realises at each
        bounce (ignored when ``damping`` is given). ``e = 1`` is a purely elastic tether.
    damping : float or None
        Fixed dashpot coefficient ``c``, N·s/m (>= 0). ``None`` (default) re-tunes the dashpot at
        every slack→taut transition to ``c = 2 ζ(e) √(k m_eff)`` with ``m_eff`` the puck's
        effective mass at the attachment point along the tether at that contact and ``ζ(e)`` the
        tension-only inversion of :func:`geomotion.impact.damping_ratio_from_restitution`
        (eqs. 5.30–5.31 corrected), so that each bounce realises ``e`` in the stiff limit.

    Notes
    -----
    While taut the tension is ``T = k (L − L₀) + c L̇``; the tether goes slack when ``T`` falls to
    zero (or, undamped, when ``L`` returns to ``L₀``): a rope cannot push.
    """

    length: float = DEFAULT_TETHER_LENGTH
    stiffness: float = DEFAULT_TETHER_STIFFNESS
    restitution: float = 1.0
    damping: float | None = None

    def __post_init__(self) -> None:
        length = positive_scalar(finite_scalar(self.length, "length"), "length")
        object.__setattr__(
            self, "length", bounded_scalar(length, "length", *TETHER_LENGTH_RANGE, "m")
        )
        positive_scalar(finite_scalar(self.stiffness, "stiffness"), "stiffness")
        e = finite_scalar(self.restitution, "restitution")
        if not 0.0 < e <= 1.0:
            raise InvalidParameterError(
                f"`restitution` of a spring-damper tether must be in (0, 1] (got {e:g}); "
                "e = 0 would need infinite damping"
            )
        if self.damping is not None:
            c = finite_scalar(self.damping, "damping")
            if c < 0.0:
                raise InvalidParameterError(f"`damping` must be >= 0 N·s/m (got {c:g})")

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe description (``damping`` is ``None`` when set from ``restitution``).

        Returns
        -------
        dict
        """
        return {
            "length": float(self.length),
            "stiffness": float(self.stiffness),
            "restitution": float(self.restitution),
            "damping": None if self.damping is None else float(self.damping),
        }


def make_puck(
    shape: str | None = None,
    inertia_ratio: float | None = None,
    *,
    radius: float = DEFAULT_PUCK_RADIUS,
    mass: float = DEFAULT_PUCK_MASS,
    at_center: bool = False,
) -> Puck:
    """A puck from a named shape or an inertia ratio (the options of ``geomotion bounce``).

    Parameters
    ----------
    shape : {"disk", "ring"}, optional
        A named shape of :data:`PUCK_SHAPES`; the disk when neither ``shape`` nor
        ``inertia_ratio`` is given.
    inertia_ratio : float, optional
        Any ``κ = I/(mR²) > 0`` instead of ``shape`` (not both).
    radius : float
        ``R``, m (> 0).
    mass : float
        ``m``, kg (> 0).
    at_center : bool
        Tether at the centre of mass instead of the rim.

    Returns
    -------
    Puck

    Raises
    ------
    InvalidParameterError
        When both ``shape`` and ``inertia_ratio`` are given, for an unknown shape, or a bad value.
    """
    if shape is not None and inertia_ratio is not None:
        raise InvalidParameterError("give either --shape or --inertia-ratio, not both")
    if not isinstance(at_center, bool):
        raise InvalidParameterError(f"`at_center` must be True or False, got {at_center!r:.40}")
    if shape is not None and (not isinstance(shape, str) or shape not in PUCK_SHAPES):
        raise InvalidParameterError(f"`shape` must be one of {sorted(PUCK_SHAPES)} (got {shape!r})")
    ratio = PUCK_SHAPES[shape or "disk"] if inertia_ratio is None else inertia_ratio
    puck = Puck(radius=radius, mass=mass, inertia_ratio=ratio)
    return puck.at_center() if at_center else puck


def as_puck(puck: object, default: Puck | None = None) -> Puck:
    """``puck`` itself, or ``default`` (the catalogue puck) for None; anything else refused.

    Parameters
    ----------
    puck : Puck or None
        The argument as given.
    default : Puck, optional
        What None stands for (default ``Puck()``).

    Returns
    -------
    Puck

    Raises
    ------
    InvalidParameterError
        ``puck`` is not a :class:`Puck`.
    """
    if puck is None:
        return Puck() if default is None else default
    if not isinstance(puck, Puck):
        raise InvalidParameterError(f"`puck` must be a Puck, got {type(puck).__name__}")
    return puck


def as_tether(tether: object) -> Tether:
    """``tether`` itself, or ``Tether()`` for None; anything else refused.

    Parameters
    ----------
    tether : Tether or None
        The argument as given.

    Returns
    -------
    Tether

    Raises
    ------
    InvalidParameterError
        ``tether`` is not a :class:`Tether`.
    """
    if tether is None:
        return Tether()
    if not isinstance(tether, Tether):
        raise InvalidParameterError(f"`tether` must be a Tether, got {type(tether).__name__}")
    return tether
