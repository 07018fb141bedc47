"""Jump types (§6.4) and the initial-reaction test (§6.5.4, eq. 6.2, corrected).

Erratum (eq. 6.2)
-----------------
The dissertation prints the front foot's vertical reaction under a zero-displacement constraint as

``F_R = (m (ÿ x + g) − m ẍ y) / L``,

which adds ``g`` (m/s²) to ``ÿ x`` (m²/s²): it is not dimensionally consistent. Taking moments
about the rear foot (the origin; the rear leg's force and the rear reaction pass through it, the
body's weight acts at ``(x, y)``, the front reaction at ``(L, 0)``) gives

``L F_R = m (x ÿ − y ẍ) + m g x``, i.e. ``F_R = m ((ÿ + g) x − ẍ y) / L``,

where ``(x, y)`` is the body's position relative to the rear foot, ``(ẍ, ÿ)`` its acceleration
and ``L`` the distance between the feet: the ``g`` multiplies ``x``. Both are available here
(:func:`front_reaction_eq_6_2`, :func:`front_reaction_as_printed`); the library uses the corrected
form. It agrees identically with the front leg's compression of the vaulting dynamics,
``F_R = C sin φ`` (see :mod:`geomotion.jumping.dynamics`).

Jump types
----------
* ``"vaulting"``: the front foot carries load at release (``F_R > 0``); the mechanism pivots
  about it before launching off the rear leg.
* ``"unsupported"``: ``F_R ≤ 0``: the front foot lifts at once and the body is pushed off the
  rear foot while gravity tips it forward.
* ``"aiming"``: the ``ρ → ∞`` limit of an unsupported jump, which leaves along the spring's
  initial line of action (the aim angle ``β``). A simulated unsupported jump is reported as
  ``"aiming"`` when its launch angle is within ``aiming_tolerance`` of ``β``.
* ``"fall"``: the body touched the ground, or the rear knee folded flat, before take-off (too
  soft a spring for the start).
* ``"no_takeoff"``: the vault stopped and turned back before any transition; the 1-DOF vault is
  conservative and time-reversible, so the jumper rocks on both feet for ever without leaving.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import brentq

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.jumping._checks import FOOT_SPACING_MIN, FRONT_LEG_ANGLE_MARGIN
from geomotion.jumping.dynamics import vaulting_dynamics
from geomotion.jumping.model import Jumper
from geomotion.results import ClosedForm
from geomotion.serialization import dataclass_dict
from geomotion.validation import finite_scalar, non_negative_scalar, positive_scalar

__all__ = [
    "DEFAULT_AIMING_TOLERANCE",
    "JUMP_TYPES",
    "STIFF_LIMIT_BOUNDARY",
    "StartRegime",
    "classify_jump",
    "front_reaction_as_printed",
    "front_reaction_eq_6_2",
    "initial_front_reaction",
    "pinned_acceleration",
    "start_regime",
    "largest_front_leg_angle",
    "starts_with_vault",
    "vault_aim_boundary",
    "vaulting_boundary",
]


JUMP_TYPES = ("vaulting", "unsupported", "aiming", "fall", "no_takeoff")
"""The jump types :func:`classify_jump` returns."""

DEFAULT_AIMING_TOLERANCE = math.radians(1.0)
"""An unsupported jump within this of the aim angle counts as aiming, rad (1°)."""

STIFF_LIMIT_BOUNDARY = math.pi / 2
"""``α₁`` dividing vaulting from unsupported starts as ``ρ → ∞`` (§6.5.4, fig. 6.8), rad."""


def front_reaction_eq_6_2(
    position: ArrayLike,
    acceleration: ArrayLike,
    foot_spacing: ArrayLike,
    mass: float,
    gravity: float,
) -> FloatArray:
    """Vertical reaction on the front foot, eq. (6.2) corrected: ``m ((ÿ + g) x − ẍ y) / L``.

    Parameters
    ----------
    position : array_like, shape=(..., 2)
        Body position ``(x, y)`` relative to the rear foot, m.
    acceleration : array_like, shape=(..., 2)
        Body acceleration ``(ẍ, ÿ)`` with both feet held in place, m/s².
    foot_spacing : array_like, shape=(...)
        Distance ``L`` from the rear to the front foot, m (> 0).
    mass : float
        ``m``, kg.
    gravity : float
        ``g``, m/s².

    Returns
    -------
    ndarray, shape=(...)
        ``F_R``, N (> 0: the front foot is loaded and the jump starts with a vault).
    """
    p, a, spacing, m, g = _eq_args(position, acceleration, foot_spacing, mass, gravity)
    return np.asarray(m * ((a[..., 1] + g) * p[..., 0] - a[..., 0] * p[..., 1]) / spacing)


def front_reaction_as_printed(
    position: ArrayLike,
    acceleration: ArrayLike,
    foot_spacing: ArrayLike,
    mass: float,
    gravity: float,
) -> FloatArray:
    """Eq. (6.2) exactly as printed, ``(m (ÿ x + g) − m ẍ y) / L`` (dimensionally inconsistent).

    Kept to document the erratum; its value changes with the unit of length. Parameters and
    shapes as in :func:`front_reaction_eq_6_2`.

    Parameters
    ----------
    position, acceleration : array_like, shape=(..., 2)
    foot_spacing : array_like, shape=(...)
    mass, gravity : float

    Returns
    -------
    ndarray, shape=(...)
    """
    p, a, spacing, m, g = _eq_args(position, acceleration, foot_spacing, mass, gravity)
    return np.asarray((m * (a[..., 1] * p[..., 0] + g) - m * a[..., 0] * p[..., 1]) / spacing)


def _eq_args(
    position: ArrayLike, acceleration: ArrayLike, foot_spacing: ArrayLike, mass: float, g: float
) -> tuple[FloatArray, FloatArray, FloatArray, float, float]:
    p = np.asarray(position, dtype=float)
    a = np.asarray(acceleration, dtype=float)
    if p.shape[-1:] != (2,) or a.shape[-1:] != (2,):
        raise InvalidParameterError(
            f"`position` and `acceleration` must have shape (..., 2), got {p.shape}, {a.shape}"
        )
    spacing = np.asarray(foot_spacing, dtype=float)
    if np.any(~np.isfinite(spacing)) or np.any(spacing <= 0.0):
        raise InvalidParameterError("`foot_spacing` must be finite and > 0 m")
    return (
        p,
        a,
        spacing,
        positive_scalar(mass, "mass", "kg"),
        positive_scalar(g, "gravity", "m/s²"),
    )


def pinned_acceleration(jumper: Jumper) -> FloatArray:
    """Body acceleration at release with both feet pinned (the zero-displacement assumption).

    At rest the body can only start along the front leg's circle: ``B̈ = L₃ φ̈ ê_t`` with ``φ̈``
    from (J2) of :mod:`geomotion.jumping.dynamics`.

    Parameters
    ----------
    jumper : Jumper

    Returns
    -------
    ndarray, shape=(2,)
        ``(ẍ, ÿ)``, m/s².
    """
    phi = jumper.initial_pivot_angle
    accel, _ = vaulting_dynamics(phi, 0.0, jumper)
    tangential = jumper.lengths[2] * float(accel)
    return np.array([-tangential * math.sin(phi), tangential * math.cos(phi)])


def initial_front_reaction(jumper: Jumper) -> float:
    """The initial-reaction test of §6.5.4: front foot's vertical reaction at release, N.

    Evaluates the corrected eq. (6.2) with the pinned-feet acceleration
    (:func:`pinned_acceleration`). Positive: the jump starts with a vault; zero or negative: the
    front foot lifts at once (unsupported start). Equal to ``C₀ sin φ₀`` of (J3) with ``φ̇ = 0``;
    in closed form ``C₀ = P₀ cos α₁ + m g y₀ / L₃``, so every ``α₁ ≤ 90°`` vaults and, as
    ``ρ → ∞``, the division tends to ``α₁ = 90°``.

    Parameters
    ----------
    jumper : Jumper
        The jumper at release (both feet down, at rest).

    Returns
    -------
    float
        ``F_R``, N (positive: the front foot is loaded).
    """
    reaction = front_reaction_eq_6_2(
        jumper.initial_body_position,
        pinned_acceleration(jumper),
        jumper.foot_spacing,
        jumper.mass,
        jumper.gravity,
    )
    return float(reaction)


def starts_with_vault(jumper: Jumper) -> bool:
    """Whether the initial-reaction test (corrected eq. 6.2) predicts a vaulting start.

    Parameters
    ----------
    jumper : Jumper
        The jumper at release.

    Returns
    -------
    bool
        ``initial_front_reaction(jumper) > 0``.
    """
    return initial_front_reaction(jumper) > 0.0


def vaulting_boundary(jumper: Jumper) -> float:
    """The front-leg angle dividing vaulting from unsupported starts at this jumper's ``ρ``.

    The root in ``α₁`` of :func:`initial_front_reaction` with every other parameter held (the
    division of fig. 6.8). Starts with ``α₁`` below it vault; it lies in ``(90°, 180°)`` and
    decreases to :data:`STIFF_LIMIT_BOUNDARY` (90°) as ``ρ → ∞``. The root is unique (``F_R``
    has one sign change in ``α₁``, see :func:`vault_aim_boundary`).

    Parameters
    ----------
    jumper : Jumper
        Supplies every parameter but ``α₁`` (its own front-leg angle is ignored).

    Returns
    -------
    float
        ``α₁*``, rad, in ``(π/2, π)``.

    Raises
    ------
    InvalidParameterError
        If every admissible front-leg angle vaults (:func:`vault_aim_boundary` is ``None``).
    """
    boundary = vault_aim_boundary(jumper)
    if boundary is None:
        raise InvalidParameterError(
            "every admissible front-leg angle vaults for this jumper (up to "
            f"{math.degrees(largest_front_leg_angle(jumper)):.6g}°, where the feet meet): there "
            "is no vaulting boundary; stiffen the spring or change the front leg's length"
        )
    return boundary


def largest_front_leg_angle(jumper: Jumper) -> float:
    """The largest admissible ``α₁`` for this jumper's legs (the feet kept apart), rad.

    ``π − FRONT_LEG_ANGLE_MARGIN`` (capped at ``π (1 − 10⁻⁹)``) unless the front leg is nearly
    as long as the bent rear leg, where the feet would come closer than
    ``FOOT_SPACING_MIN`` (10⁻⁴) of the legs' size before ``α₁`` reaches it.

    Parameters
    ----------
    jumper : Jumper
        Supplies ``ℓ₀`` and ``L₃`` (its own ``α₁`` is ignored).

    Returns
    -------
    float
        rad, in ``(π/2, π)``.
    """
    l0, l3 = jumper.initial_leg_length, jumper.lengths[2]
    size = l0 * l0 + l3 * l3
    high = min(math.pi * (1.0 - 1e-9), math.pi - FRONT_LEG_ANGLE_MARGIN)
    closest = size * (1.0 - FOOT_SPACING_MIN**2)  # spacing² ≥ f² size ⟺ 2 ℓ₀ L₃ cos α₁ ≥ −this
    if closest < 2.0 * l0 * l3:  # (ℓ₀ = 0, a knee folded flat, never limits it)
        cos_min = -closest / (2.0 * l0 * l3)
        high = min(high, math.acos(min(1.0, cos_min * (1.0 - 1e-12))))
    return high


def vault_aim_boundary(jumper: Jumper) -> float | None:
    """The vault/aim boundary ``α₁*`` of this jumper's geometry, or ``None`` if it has none.

    ``F_R(α₁) ∝ C₀ = P₀ cos α₁ + m g ℓ₀ sin α₁ / L(α₁)`` is positive at ``α₁ = 90°`` and
    ``−cot α₁ · L(α₁)`` increases monotonically on ``(90°, 180°)``, so ``F_R`` changes sign at
    most once: the boundary is unique. It is searched (Brent's method) between 90° and
    :func:`largest_front_leg_angle`; if ``F_R`` is still positive there, every admissible start
    vaults and ``None`` is returned (a careful choice over reporting the end of the range).

    Parameters
    ----------
    jumper : Jumper
        Supplies every parameter but ``α₁`` (its own front-leg angle is ignored).

    Returns
    -------
    float or None
        ``α₁*``, rad, in ``(π/2, π)``, or ``None``.
    """

    def reaction(alpha1: float) -> float:
        return initial_front_reaction(jumper.with_front_leg_angle(alpha1))

    low, high = STIFF_LIMIT_BOUNDARY, largest_front_leg_angle(jumper)
    if reaction(low) <= 0.0:  # the root is within rounding of 90° (cos 90° is 6e-17, not 0)
        return low
    at_high = reaction(high)
    if at_high > 0.0:
        return None
    if at_high == 0.0:
        return high
    return float(brentq(reaction, low, high, xtol=1e-14, rtol=4 * np.finfo(float).eps))


def classify_jump(
    phase_names: tuple[str, ...] | list[str],
    launch_angle: float,
    aim_angle: float,
    *,
    failure: str | None = None,
    aiming_tolerance: float = DEFAULT_AIMING_TOLERANCE,
) -> str:
    """The jump type of §6.4 from a simulated jump's phases and launch direction.

    Parameters
    ----------
    phase_names : sequence of str
        Phases before take-off, in order (as in :attr:`JumpResult.phase_sequence`).
    launch_angle, aim_angle : float
        Take-off velocity direction and the spring's initial line of action, rad.
    failure : {None, "fall", "no_takeoff"}
        How the jump failed to take off, if it did.
    aiming_tolerance : float
        Largest ``|launch − aim|`` of an unsupported jump reported as ``"aiming"``, rad (>= 0).

    Returns
    -------
    str
        One of :data:`JUMP_TYPES`.
    """
    tol = non_negative_scalar(aiming_tolerance, "aiming_tolerance", "rad")
    if failure is not None:
        if failure not in ("fall", "no_takeoff"):
            raise InvalidParameterError(
                f"`failure` must be None, 'fall' or 'no_takeoff' (got {failure!r})"
            )
        return failure
    if phase_names and phase_names[0] == "vaulting":
        return "vaulting"
    gap = abs(math.remainder(finite_scalar(launch_angle, "launch_angle") - aim_angle, 2 * math.pi))
    return "aiming" if gap <= tol else "unsupported"


@dataclass(frozen=True)
class StartRegime(ClosedForm):
    """The initial-reaction test of one start (§6.5.4, fig. 6.8): vault or not, and the division.

    Attributes
    ----------
    front_leg_angle : float
        ``α₁`` of the start, rad.
    stiffness_ratio : float
        ``ρ`` (eq. 6.1).
    aim_angle : float
        ``β``, rad.
    initial_front_reaction : float
        ``F_R`` of the corrected eq. (6.2), N.
    starts_with_vault : bool
        ``F_R > 0``.
    vaulting_boundary : float
        ``α₁*`` at this ``ρ`` (the root of ``F_R`` in ``α₁``), rad.
    """

    front_leg_angle: float
    stiffness_ratio: float
    aim_angle: float
    initial_front_reaction: float
    starts_with_vault: bool
    vaulting_boundary: float

    @property
    def message(self) -> str:
        """How it was obtained."""
        return "closed-form initial front reaction (corrected eq. 6.2); boundary by Brent's method"

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe document.

        Returns
        -------
        dict
            The fields (rad, N), then ``front_leg_angle_deg`` and ``vaulting_boundary_deg``.
        """
        degrees = {
            "front_leg_angle_deg": math.degrees(self.front_leg_angle),
            "vaulting_boundary_deg": math.degrees(self.vaulting_boundary),
        }
        return dataclass_dict(self, extra=degrees)

    def summary(self) -> str:
        """One line: the predicted start and the boundary, angles in degrees.

        Returns
        -------
        str
        """
        kind = "vaulting" if self.starts_with_vault else "unsupported"
        return (
            f"{kind} start at α1 = {math.degrees(self.front_leg_angle):.2f}° (ρ = "
            f"{self.stiffness_ratio:.4g}): F_R = {self.initial_front_reaction:.4g} N, boundary "
            f"α1* = {math.degrees(self.vaulting_boundary):.3f}°"
        )


def start_regime(jumper: Jumper) -> StartRegime:
    """Which jump a start begins with, by the initial-reaction test, and the vaulting boundary.

    Parameters
    ----------
    jumper : Jumper
        The start to classify (its ``α₁``) and the parameters of the boundary (all but ``α₁``).

    Returns
    -------
    StartRegime
        :func:`initial_front_reaction`, :func:`starts_with_vault` and :func:`vaulting_boundary`
        of ``jumper`` together.
    """
    reaction = initial_front_reaction(jumper)
    return StartRegime(
        front_leg_angle=float(jumper.front_leg_angle),
        stiffness_ratio=jumper.stiffness_ratio,
        aim_angle=jumper.aim_angle,
        initial_front_reaction=reaction,
        starts_with_vault=reaction > 0.0,
        vaulting_boundary=vaulting_boundary(jumper),
    )
