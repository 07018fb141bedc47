"""The planar spider jumper of §6.3 (figs. 6.3–6.4): parameters and the initial configuration.

Conventions (fixed once for the whole :mod:`geomotion.jumping` package)
----------------------------------------------------------------------
* World frame: the ground is the line ``y = 0``, the **rear foot** ``R`` is the origin and the
  jump goes towards ``+x``; the **front foot** ``F`` stands on the ground at ``(L, 0)``, ``L > 0``
  the *foot spacing* (the "toe's distance" of eq. 6.2). Angles are counter-clockwise from ``+x``.
* The **body** is a point mass ``m`` at ``B = (x, y)``, ``y > 0`` while it stands.
* The **rear leg** is two massless segments, ``L₁`` (foot–knee) and ``L₂`` (knee–hip), pinned at
  the foot, the knee and the hip. The knee's bend ``α₂`` is zero when the leg is straight (the
  torsional spring's rest angle) and ``π`` when it is folded flat, so the foot–hip distance is
  ``ℓ(α₂) = √(L₁² + L₂² + 2 L₁ L₂ cos α₂)``. The spring stores ``½ k α₂²`` (``k`` in N·m/rad).
  Only ``ℓ`` enters the dynamics; for drawing, the knee sits on the counter-clockwise side of the
  foot→hip line (:func:`knee_position`).
* The **front leg** is a massless rod of length ``L₃`` pinned freely at the body and at ``F``.
* The **front-leg angle** ``α₁`` is the angle at the hip between the rear leg's line of action
  (the foot→hip direction, extended beyond the hip) and the front leg (hip→front foot), measured
  clockwise from the former. ``α₁ = 0`` puts the front leg along the line of action (the spring
  pushes straight into it), ``α₁ = π/2`` perpendicular to it; the interior angle between the legs
  at the hip is ``π − α₁``. With this convention the stiff-limit boundary between vaulting and
  unsupported starts is ``α₁ = 90°``, as §6.5.4 states.
* **Initial configuration**: the spring is compressed to ``α₂ = α₂₀`` (2.2 rad by default) and
  both feet stand on the ground, so the triangle ``R B F`` has sides ``ℓ₀ = ℓ(α₂₀)`` and ``L₃``
  enclosing ``π − α₁``. That fixes the foot spacing ``L = √(ℓ₀² + L₃² + 2 ℓ₀ L₃ cos α₁)``, the
  body's start ``B₀ = (ℓ₀/L) (ℓ₀ + L₃ cos α₁, L₃ sin α₁)`` and the **aim angle**
  ``β = atan2(L₃ sin α₁, ℓ₀ + L₃ cos α₁)``: the direction of the spring's initial line of action,
  along which an aiming jump leaves (§6.4). The start can also be set by the aim angle
  (:meth:`Jumper.from_aim_angle`) or by the foot spacing (:meth:`Jumper.from_foot_spacing`).

Defaults
--------
``L₁ = L₂ = 82.5 mm`` and ``L₃ = L₁ + L₂ = 165 mm`` are the physical model's legs (§6.6: both legs
165 mm, the rear one jointed at its midpoint); ``α₂₀ = 2.2 rad`` is §6.5's compression. The
dissertation gives no mass or spring constant: ``m = 0.1 kg`` and ``k = 1 N·m/rad`` (``ρ ≈ 6.2``)
are assumed. Launch angles and jump types depend only on ``ρ``, ``α₁``, ``α₂₀`` and the length
ratios; speeds scale with ``√(g (L₁ + L₂))``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.jumping._checks import (
    FRONT_LEG_ANGLE_MARGIN,
    JUMPER_LENGTH_RATIO_RANGE,
    JUMPER_SCALE_RANGE,
    KNEE_ANGLE_MIN,
    STIFFNESS_RATIO_RANGE,
    check_jumper,
    stiffness_ratio_value,
)
from geomotion.validation import bounded_scalar, open_angle, positive_scalar

__all__ = [
    "DEFAULT_FRONT_LEG_ANGLE",
    "DEFAULT_GRAVITY",
    "DEFAULT_KNEE_ANGLE",
    "DEFAULT_KNEE_STIFFNESS",
    "DEFAULT_MASS",
    "DEFAULT_SEGMENT_LENGTH",
    "DEFAULT_STIFFNESS_RATIO",
    "FRONT_LEG_ANGLE_MARGIN",
    "JUMPER_LENGTH_RATIO_RANGE",
    "JUMPER_SCALE_RANGE",
    "KNEE_ANGLE_MIN",
    "OPTION_FRONT_LEG_ANGLE_DEG",
    "STIFFNESS_RATIO_RANGE",
    "Jumper",
    "knee_position",
    "knee_stiffness_for_ratio",
    "stiffness_ratio",
]


DEFAULT_MASS = 0.1
"""Assumed body mass, kg (the dissertation gives none)."""

DEFAULT_GRAVITY = 9.81
"""Gravitational acceleration, m/s²."""

DEFAULT_SEGMENT_LENGTH = 0.0825
"""Rear-leg segment length ``L₁ = L₂``, m (half the 165 mm leg of §6.6)."""

DEFAULT_KNEE_STIFFNESS = 1.0
"""Assumed torsional knee-spring constant ``k``, N·m/rad (``ρ ≈ 6.2`` with the other defaults)."""

DEFAULT_KNEE_ANGLE = 2.2
"""Initial knee bend (spring compression) ``α₂₀`` of §6.5, rad."""

DEFAULT_FRONT_LEG_ANGLE = math.pi / 3
"""Default front-leg angle ``α₁`` (60°, a vaulting start), rad."""

OPTION_FRONT_LEG_ANGLE_DEG = 60.0
"""Default ``α₁`` of :meth:`Jumper.from_options` (and ``geomotion jump``), deg."""

DEFAULT_STIFFNESS_RATIO = 10.0
"""Default ``ρ`` of :meth:`Jumper.from_options` (and ``geomotion jump``), dimensionless."""


def stiffness_ratio(knee_stiffness: float, mass: float, gravity: float, leg_length: float) -> float:
    """Non-dimensional stiffness ``ρ`` of a torsional knee spring (eq. 6.1).

    Eq. (6.1) writes ``ρ = ω_n² / θ̈ = (k/m) (L₁ + L₂)/g``, which is dimensionless for a *linear*
    spring (N/m). For the torsional spring of the model (N·m/rad) the linear stiffness it presents
    at the leg's length scale ``L₁ + L₂`` is ``k / (L₁ + L₂)²``, so

    ``ρ = k / (m g (L₁ + L₂))``:

    the spring's torque per radian over the weight's torque at a lever of one leg length, i.e.
    ``ω_n² = k / (m (L₁ + L₂)²)`` (spring release) over ``θ̈ = g / (L₁ + L₂)`` (falling forward).
    With ``L₁ = L₂`` the initial leg force is ``2 ρ α₂₀ / sin(α₂₀/2) ≈ 4.9 ρ`` body weights at
    ``α₂₀ = 2.2 rad`` and ``4 ρ`` at full extension; the stored energy is ``½ α₂₀² ρ`` times
    ``m g (L₁ + L₂)``.

    Parameters
    ----------
    knee_stiffness : float
        ``k``, N·m/rad (> 0).
    mass : float
        ``m``, kg (> 0).
    gravity : float
        ``g``, m/s² (> 0).
    leg_length : float
        ``L₁ + L₂``, the straight rear leg, m (> 0).

    Returns
    -------
    float
        ``ρ``, dimensionless.
    """
    k = positive_scalar(knee_stiffness, "knee_stiffness", "N·m/rad")
    m = positive_scalar(mass, "mass", "kg")
    g = positive_scalar(gravity, "gravity", "m/s²")
    length = positive_scalar(leg_length, "leg_length", "m")
    return k / (m * g * length)


def knee_stiffness_for_ratio(rho: float, mass: float, gravity: float, leg_length: float) -> float:
    """The knee stiffness ``k = ρ m g (L₁ + L₂)`` (N·m/rad) that gives ``ρ`` (inverse of eq. 6.1).

    Parameters
    ----------
    rho : float
        Non-dimensional stiffness (> 0).
    mass, gravity, leg_length : float
        As in :func:`stiffness_ratio`.

    Returns
    -------
    float
        ``k``, N·m/rad.
    """
    r = positive_scalar(rho, "stiffness_ratio")
    m = positive_scalar(mass, "mass", "kg")
    g = positive_scalar(gravity, "gravity", "m/s²")
    length = positive_scalar(leg_length, "leg_length", "m")
    return r * m * g * length


@dataclass(frozen=True)
class Jumper:
    """The spider jumper of §6.3 (fig. 6.3) in its pre-loaded starting configuration.

    Parameters
    ----------
    mass : float
        Body mass ``m``, kg (> 0).
    gravity : float
        ``g``, m/s² (> 0).
    rear_lower_length : float
        Rear-leg segment ``L₁`` (foot–knee), m (> 0).
    rear_upper_length : float
        Rear-leg segment ``L₂`` (knee–hip), m (> 0).
    front_leg_length : float or None
        Front leg ``L₃``, m (> 0); ``None`` (default) means ``L₁ + L₂`` as in §6.3. It reads back
        as the resolved length.
    knee_stiffness : float
        Torsional spring constant ``k``, N·m/rad (> 0); see :func:`stiffness_ratio` for ``ρ``.
    knee_angle : float
        Initial knee bend ``α₂₀`` (the spring's compression), rad, in ``(0, π)``.
    front_leg_angle : float
        ``α₁``, rad, in ``(0, π)`` (see the module conventions).

    Raises
    ------
    InvalidParameterError
        On a non-positive mass, ``g``, length or stiffness, or an angle outside ``(0, π)``.

    Notes
    -----
    See :mod:`geomotion.jumping.model` for the frame, the angle conventions and the initial
    configuration. Every length and the stiffness enter the dynamics; the launch direction and
    jump type depend on them only through ``ρ``, ``α₁``, ``α₂₀`` and ``L₂/L₁``, ``L₃/(L₁ + L₂)``.
    """

    mass: float = DEFAULT_MASS
    gravity: float = DEFAULT_GRAVITY
    rear_lower_length: float = DEFAULT_SEGMENT_LENGTH
    rear_upper_length: float = DEFAULT_SEGMENT_LENGTH
    front_leg_length: float | None = None
    knee_stiffness: float = DEFAULT_KNEE_STIFFNESS
    knee_angle: float = DEFAULT_KNEE_ANGLE
    front_leg_angle: float = DEFAULT_FRONT_LEG_ANGLE

    def __post_init__(self) -> None:
        l3 = check_jumper(
            self.mass,
            self.gravity,
            (self.rear_lower_length, self.rear_upper_length, self.front_leg_length),
            self.knee_stiffness,
            (self.knee_angle, self.front_leg_angle),
        )
        object.__setattr__(self, "front_leg_length", l3)

    # ------------------------------------------------------------------ constructors

    @classmethod
    def from_stiffness_ratio(cls, rho: float, **fields: Any) -> Jumper:
        """A jumper with knee stiffness set from ``ρ`` (eq. 6.1, see :func:`stiffness_ratio`).

        Parameters
        ----------
        rho : float
            Non-dimensional stiffness (> 0).
        **fields
            Any other :class:`Jumper` field except ``knee_stiffness``.

        Returns
        -------
        Jumper
        """
        if "knee_stiffness" in fields:
            raise InvalidParameterError(
                "give either `stiffness_ratio` or `knee_stiffness`, not both"
            )
        r = stiffness_ratio_value(rho)
        low, high = JUMPER_SCALE_RANGE
        mass = bounded_scalar(fields.get("mass", DEFAULT_MASS), "mass", low, high, "kg")
        gravity = bounded_scalar(
            fields.get("gravity", DEFAULT_GRAVITY), "gravity", low, high, "m/s²"
        )
        legs = [
            bounded_scalar(fields.get(key, DEFAULT_SEGMENT_LENGTH), key, low, high, "m")
            for key in ("rear_lower_length", "rear_upper_length")
        ]
        k = knee_stiffness_for_ratio(r, mass, gravity, sum(legs))
        return cls(**fields, knee_stiffness=k)

    @classmethod
    def from_options(
        cls,
        *,
        front_leg_angle_deg: float = OPTION_FRONT_LEG_ANGLE_DEG,
        stiffness_ratio: float = DEFAULT_STIFFNESS_RATIO,
        front_leg_length: float | None = None,
        knee_angle: float = DEFAULT_KNEE_ANGLE,
        mass: float = DEFAULT_MASS,
        segment_length: float = DEFAULT_SEGMENT_LENGTH,
    ) -> Jumper:
        """A jumper from the physical options of ``geomotion jump`` (``α₁`` in degrees, ``ρ``).

        Parameters
        ----------
        front_leg_angle_deg : float
            ``α₁``, deg, in ``(0, 180)``.
        stiffness_ratio : float
            ``ρ = k / (m g (L₁ + L₂))`` (eq. 6.1), dimensionless (> 0).
        front_leg_length : float or None
            ``L₃``, m (> 0); ``None`` means ``L₁ + L₂``.
        knee_angle : float
            Initial knee bend ``α₂₀``, rad, in ``(0, π)``.
        mass : float
            ``m``, kg (> 0).
        segment_length : float
            Rear-leg segments ``L₁ = L₂``, m (> 0).

        Returns
        -------
        Jumper
            With ``g`` = :data:`DEFAULT_GRAVITY` and the knee stiffness that gives ``ρ``.
        """
        margin = math.degrees(FRONT_LEG_ANGLE_MARGIN)
        degrees = bounded_scalar(
            front_leg_angle_deg, "front_leg_angle_deg", margin, 180 - margin, "deg"
        )
        return cls.from_stiffness_ratio(
            stiffness_ratio,
            front_leg_angle=math.radians(degrees),
            front_leg_length=front_leg_length,
            knee_angle=knee_angle,
            mass=mass,
            rear_lower_length=segment_length,
            rear_upper_length=segment_length,
        )

    @classmethod
    def from_aim_angle(cls, aim_angle: float, **fields: Any) -> Jumper:
        """A jumper whose spring initially points along ``aim_angle``, front foot ahead.

        The body starts at ``ℓ₀ (cos β, sin β)``, height ``h = ℓ₀ sin β``; the front leg reaches
        down and forward to the ground, ``F = (ℓ₀ cos β + √(L₃² − h²), 0)``, so
        ``α₁ = β + arcsin(h / L₃)``.

        Parameters
        ----------
        aim_angle : float
            ``β``, rad, in ``(0, π)``.
        **fields
            Any other :class:`Jumper` field except ``front_leg_angle``.

        Returns
        -------
        Jumper
            Standing with the rear leg along ``β`` and the front foot on the ground ahead.

        Raises
        ------
        InvalidParameterError
            If the front leg cannot reach the ground from that start (``ℓ₀ sin β > L₃``) or the
            resulting ``α₁`` is not below ``π``.
        """
        if "front_leg_angle" in fields:
            raise InvalidParameterError("give either `aim_angle` or `front_leg_angle`, not both")
        beta = open_angle(aim_angle, "aim_angle")
        base = cls(**fields)
        l3 = base.lengths[2]
        height = base.initial_leg_length * math.sin(beta)
        if height > l3:
            raise InvalidParameterError(
                f"the front leg cannot reach the ground from the chosen start: aiming at "
                f"{math.degrees(beta):.4g}° puts the body {height:.6g} m above the ground, more "
                f"than the front leg's length L3 = {l3:.6g} m; lower the aim below "
                f"{math.degrees(math.asin(min(1.0, l3 / base.initial_leg_length))):.4g}° or "
                "lengthen the front leg"
            )
        alpha1 = beta + math.asin(height / l3)
        if not alpha1 < math.pi:
            raise InvalidParameterError(
                f"`aim_angle` = {math.degrees(beta):.4g}° leans the rear leg so far back that the "
                f"front-leg angle would be {math.degrees(alpha1):.4g}° >= 180°"
            )
        return replace(base, front_leg_angle=alpha1)

    @classmethod
    def from_foot_spacing(cls, foot_spacing: float, **fields: Any) -> Jumper:
        """A jumper whose feet start ``foot_spacing`` apart (front foot ahead of the rear foot).

        The hip angle ``π − α₁`` follows from the law of cosines on the triangle of sides
        ``ℓ₀``, ``L₃`` and ``L``.

        Parameters
        ----------
        foot_spacing : float
            ``L``, m, in ``(|L₃ − ℓ₀|, L₃ + ℓ₀)``.
        **fields
            Any other :class:`Jumper` field except ``front_leg_angle``.

        Returns
        -------
        Jumper
            Whose :attr:`foot_spacing` is ``foot_spacing``.

        Raises
        ------
        InvalidParameterError
            If the legs cannot span that distance with both feet on the ground.
        """
        if "front_leg_angle" in fields:
            raise InvalidParameterError("give either `foot_spacing` or `front_leg_angle`, not both")
        spacing = positive_scalar(foot_spacing, "foot_spacing", "m")
        base = cls(**fields)
        l0, l3 = base.initial_leg_length, base.lengths[2]
        low, high = abs(l3 - l0), l3 + l0
        if not low < spacing < high:
            raise InvalidParameterError(
                f"the front leg cannot reach the ground at that spacing: `foot_spacing` must be in "
                f"({low:.6g}, {high:.6g}) m for a compressed rear leg of {l0:.6g} m and a front "
                f"leg of {l3:.6g} m (got {spacing:.6g} m)"
            )
        cos_hip = (l0 * l0 + l3 * l3 - spacing * spacing) / (2.0 * l0 * l3)
        return replace(base, front_leg_angle=math.pi - math.acos(cos_hip))

    def with_stiffness_ratio(self, rho: float) -> Jumper:
        """The same jumper with the knee stiffness that gives ``ρ`` (eq. 6.1).

        Parameters
        ----------
        rho : float
            Non-dimensional stiffness ``ρ`` (> 0).

        Returns
        -------
        Jumper
            With ``knee_stiffness = ρ m g (L₁ + L₂)``, N·m/rad.
        """
        r = stiffness_ratio_value(rho)
        k = knee_stiffness_for_ratio(r, self.mass, self.gravity, self.max_leg_length)
        return replace(self, knee_stiffness=k)

    def with_front_leg_angle(self, front_leg_angle: float) -> Jumper:
        """The same jumper started at another front-leg angle.

        Parameters
        ----------
        front_leg_angle : float
            ``α₁``, rad, in ``(0, π)``.

        Returns
        -------
        Jumper
        """
        return replace(self, front_leg_angle=front_leg_angle)

    # ------------------------------------------------------------------ derived geometry

    @property
    def lengths(self) -> tuple[float, float, float]:
        """``(L₁, L₂, L₃)``, m."""
        l3 = self.front_leg_length
        assert l3 is not None  # resolved in __post_init__
        return float(self.rear_lower_length), float(self.rear_upper_length), float(l3)

    @property
    def max_leg_length(self) -> float:
        """``L₁ + L₂``, the fully extended rear leg (spring at rest), m."""
        return float(self.rear_lower_length + self.rear_upper_length)

    @property
    def initial_leg_length(self) -> float:
        """``ℓ₀ = ℓ(α₂₀)``, the compressed rear leg's foot–hip distance, m."""
        l1, l2, _ = self.lengths
        c = math.cos(self.knee_angle)
        return math.sqrt(l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * c)

    @property
    def stiffness_ratio(self) -> float:
        """``ρ = k / (m g (L₁ + L₂))`` (eq. 6.1 for a torsional spring)."""
        return stiffness_ratio(self.knee_stiffness, self.mass, self.gravity, self.max_leg_length)

    @property
    def foot_spacing(self) -> float:
        """``L = √(ℓ₀² + L₃² + 2 ℓ₀ L₃ cos α₁)``, the distance between the feet, m."""
        l0, l3 = self.initial_leg_length, self.lengths[2]
        return math.sqrt(l0 * l0 + l3 * l3 + 2.0 * l0 * l3 * math.cos(self.front_leg_angle))

    @property
    def aim_angle(self) -> float:
        """``β``, the direction of the spring's initial line of action (rear foot→hip), rad."""
        l0, l3 = self.initial_leg_length, self.lengths[2]
        a1 = self.front_leg_angle
        return math.atan2(l3 * math.sin(a1), l0 + l3 * math.cos(a1))

    @property
    def rear_foot_position(self) -> FloatArray:
        """``R = (0, 0)``, m, shape=(2,)."""
        return np.zeros(2)

    @property
    def front_foot_position(self) -> FloatArray:
        """``F = (L, 0)``, m, shape=(2,)."""
        return np.array([self.foot_spacing, 0.0])

    @property
    def initial_body_position(self) -> FloatArray:
        """``B₀ = ℓ₀ (cos β, sin β)``, m, shape=(2,)."""
        l0, beta = self.initial_leg_length, self.aim_angle
        return np.array([l0 * math.cos(beta), l0 * math.sin(beta)])

    @property
    def initial_pivot_angle(self) -> float:
        """``φ₀``, the direction of the front foot→body line at the start, rad, in ``(0, π)``."""
        l0, l3 = self.initial_leg_length, self.lengths[2]
        a1 = self.front_leg_angle
        return math.atan2(l0 * math.sin(a1), -(l3 + l0 * math.cos(a1)))

    @property
    def spring_energy(self) -> float:
        """Energy stored in the knee spring at release, ``½ k α₂₀²``, J."""
        return 0.5 * self.knee_stiffness * self.knee_angle**2

    @property
    def time_scale(self) -> float:
        """``√((L₁ + L₂)/g)``, the falling-forward time scale of eq. (6.1), s."""
        return math.sqrt(self.max_leg_length / self.gravity)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe description: the parameters (SI, rad, and degrees) and derived geometry.

        Returns
        -------
        dict
            The fields (``front_leg_length`` resolved), ``stiffness_ratio`` after
            ``knee_stiffness``, the angles also in degrees, then the derived geometry (m, J).
        """
        l1, l2, l3 = self.lengths
        return {
            "mass": float(self.mass),
            "gravity": float(self.gravity),
            "rear_lower_length": l1,
            "rear_upper_length": l2,
            "front_leg_length": l3,
            "knee_stiffness": float(self.knee_stiffness),
            "stiffness_ratio": self.stiffness_ratio,
            "knee_angle": float(self.knee_angle),
            "front_leg_angle": float(self.front_leg_angle),
            "front_leg_angle_deg": math.degrees(self.front_leg_angle),
            "aim_angle": self.aim_angle,
            "aim_angle_deg": math.degrees(self.aim_angle),
            "foot_spacing": self.foot_spacing,
            "initial_leg_length": self.initial_leg_length,
            "max_leg_length": self.max_leg_length,
            "spring_energy": self.spring_energy,
            "initial_body_position": self.initial_body_position.tolist(),
            "front_foot_position": self.front_foot_position.tolist(),
        }


def knee_position(body_position: ArrayLike, jumper: Jumper) -> FloatArray:
    """Knee positions for hip positions ``body_position`` with the rear foot at the origin.

    The knee is at ``L₁`` from the foot and ``L₂`` from the hip, on the counter-clockwise side of
    the foot→hip line (up and back for a forward-leaning leg). Only for drawing: the dynamics do
    not depend on the side. Hips beyond the leg's reach get the straight-leg knee.

    Parameters
    ----------
    body_position : array_like, shape=(..., 2)
        Hip (body) positions, m.
    jumper : Jumper

    Returns
    -------
    ndarray, shape=(..., 2)
        Knee positions, m.
    """
    p = np.asarray(body_position, dtype=float)
    if p.shape[-1:] != (2,):
        raise InvalidParameterError(f"`body_position` must have shape (..., 2), got {p.shape}")
    l1, l2, _ = jumper.lengths
    dist = np.hypot(p[..., 0], p[..., 1])
    safe = np.where(dist > 0.0, dist, 1.0)
    cos_g = np.clip((l1 * l1 + dist * dist - l2 * l2) / (2.0 * l1 * safe), -1.0, 1.0)
    gamma = np.arccos(cos_g)
    heading = np.arctan2(p[..., 1], p[..., 0]) + gamma
    return np.stack([l1 * np.cos(heading), l1 * np.sin(heading)], axis=-1)
