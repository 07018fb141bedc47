"""Bounce outcomes of the impulse model: one bounce and vectorised sweeps (§5.5, fig. 5.7).

These are the results the CLI's ``geomotion bounce`` and ``bounce-sweep`` print. The pre-impact
state is given by a speed, a tether angle ``ψ`` (the velocity's direction from the tether
direction ``r̂``) and a spin; see :mod:`geomotion.impact.puck` for the frame conventions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.impact._results import Evaluated
from geomotion.impact._validation import check_magnitudes, numbers_only, restitution
from geomotion.impact.impulse import tether_impulse
from geomotion.impact.puck import Puck, as_puck
from geomotion.serialization import dataclass_dict
from geomotion.validation import as_float_array, positive

__all__ = [
    "BounceResult",
    "BounceSweep",
    "bounce",
    "bounce_sweep",
    "pre_impact_velocity",
    "turn_angle",
    "velocity_outcomes",
]


#: Post-impact translational speed below this fraction of the pre-impact speed is a deadspin.
DEADSPIN_TOLERANCE = 1e-9


@numbers_only(
    "tether_angle",
    "offset_angle",
    "inertia_ratio",
    "speed",
    "spin",
    "restitution_coefficient",
    arrays=True,
)
def pre_impact_velocity(
    tether_angle: ArrayLike, speed: ArrayLike = 1.0
) -> tuple[FloatArray, FloatArray]:
    """Tether-frame components of a pre-impact velocity.

    Parameters
    ----------
    tether_angle : array_like, shape=(...)
        ``ψ``, the velocity's direction measured from the tether direction ``r̂``, rad
        (``ψ = π/2 − β`` with the dissertation's global tether angle ``β`` of fig. 5.3).
    speed : array_like, shape=(...)
        Pre-impact translational speed ``s``, m/s (> 0).

    Returns
    -------
    v_r, v_theta : ndarray, shape=(...)
        ``s cos ψ`` and ``s sin ψ``, m/s.
    """
    psi = as_float_array(tether_angle, "tether_angle")
    s = positive(speed, "speed")
    return np.asarray(s * np.cos(psi), dtype=float), np.asarray(s * np.sin(psi), dtype=float)


def _wrap(angle: FloatArray) -> FloatArray:
    """Angles in ``(−π, π]`` (``atan2`` returns ``−π`` for a negative zero)."""
    return np.asarray(np.where(angle <= -np.pi, angle + 2.0 * np.pi, angle), dtype=float)


def turn_angle(
    v_r_before: ArrayLike, v_theta_before: ArrayLike, v_r_after: ArrayLike, v_theta_after: ArrayLike
) -> FloatArray:
    """Signed angle from the pre- to the post-impact velocity (the bounce direction).

    Parameters
    ----------
    v_r_before, v_theta_before : array_like, shape=(...)
        Pre-impact velocity along / across the tether, m/s.
    v_r_after, v_theta_after : array_like, shape=(...)
        Post-impact velocity in the same frame, m/s.

    Returns
    -------
    ndarray, shape=(...)
        rad in ``(−π, π]``, counter-clockwise positive.
    """
    vr0, vt0, vr1, vt1 = (
        np.asarray(x, dtype=float) for x in (v_r_before, v_theta_before, v_r_after, v_theta_after)
    )
    return _wrap(np.arctan2(vr0 * vt1 - vt0 * vr1, vr0 * vr1 + vt0 * vt1))


def velocity_outcomes(
    v_r_before: ArrayLike, v_theta_before: ArrayLike, v_r_after: ArrayLike, v_theta_after: ArrayLike
) -> dict[str, FloatArray]:
    """The direction and speed fields of a bounce from its pre- and post-impact velocities.

    One definition for every bounce model (the impulse model here, the spring tether in
    :func:`geomotion.impact.tether_bounce`), so that each reported angle is exactly its
    definition evaluated at the velocities the same result reports.

    Parameters
    ----------
    v_r_before, v_theta_before : array_like, shape=(...)
        Pre-impact velocity along / across the tether, m/s (not both zero).
    v_r_after, v_theta_after : array_like, shape=(...)
        Post-impact velocity in the same tether-aligned frame, m/s.

    Returns
    -------
    dict of str to ndarray, shape=(...)
        ``speed_ratio`` (post over pre speed), ``bounce_direction`` (:func:`turn_angle`, rad in
        ``(−π, π]``, 0 at a deadspin), ``deflection_deg`` (``|bounce_direction|`` in degrees),
        ``exit_angle`` (``atan2(v_θ, v_r)`` of the post-impact velocity, rad in ``(−π, π]``) and
        ``deadspin`` (post speed at most :data:`DEADSPIN_TOLERANCE` times the pre speed).
    """
    vr0, vt0, vr1, vt1 = (
        np.asarray(x, dtype=float) for x in (v_r_before, v_theta_before, v_r_after, v_theta_after)
    )
    speed_before, speed_after = np.hypot(vr0, vt0), np.hypot(vr1, vt1)
    deadspin = speed_after <= DEADSPIN_TOLERANCE * speed_before
    direction = np.asarray(np.where(deadspin, 0.0, turn_angle(vr0, vt0, vr1, vt1)), dtype=float)
    return {
        "speed_ratio": speed_after / speed_before,
        "bounce_direction": direction,
        "deflection_deg": np.degrees(np.abs(direction)),
        "exit_angle": _wrap(np.arctan2(vt1, vr1)),
        "deadspin": deadspin,
    }


def _outcomes(
    puck: Puck,
    offset_angle: ArrayLike,
    tether_angle: ArrayLike,
    inertia_ratio: ArrayLike,
    speed: ArrayLike,
    spin: ArrayLike,
    restitution_coefficient: ArrayLike,
) -> dict[str, FloatArray]:
    alpha = as_float_array(offset_angle, "offset_angle")
    kappa = positive(inertia_ratio, "inertia_ratio")
    v_r, v_theta = pre_impact_velocity(tether_angle, speed)
    w = as_float_array(spin, "spin")
    e = restitution(restitution_coefficient, "restitution")
    check_magnitudes(
        alpha, as_float_array(tether_angle, "tether_angle"), kappa, positive(speed, "speed"), w,
        puck.radius,
    )  # fmt: skip
    try:
        alpha, kappa, v_r, v_theta, w, e = np.broadcast_arrays(alpha, kappa, v_r, v_theta, w, e)
    except ValueError as exc:
        shapes = ", ".join(str(np.shape(a)) for a in (alpha, kappa, v_r, w, e))
        raise InvalidParameterError(
            f"the offset angle, inertia ratio, velocity, spin and restitution arrays must "
            f"broadcast together, got shapes {shapes}"
        ) from exc
    inertia = kappa * puck.mass * puck.radius**2
    response = tether_impulse(
        v_r,
        v_theta,
        w,
        alpha,
        mass=puck.mass,
        inertia=inertia,
        attachment_radius=puck.attachment_radius,
        restitution_coefficient=e,
    )
    directions = velocity_outcomes(v_r, v_theta, response.v_r, response.v_theta)
    rotational = 0.5 * inertia * response.omega**2
    energy_after = response.energy_after
    fraction = np.divide(
        rotational, energy_after, out=np.zeros_like(rotational), where=energy_after > 0.0
    )
    return {
        "offset_angle": np.array(alpha, dtype=float),
        "tether_angle": _wrap(np.arctan2(v_theta, v_r)),
        "inertia_ratio": np.array(kappa, dtype=float),
        "speed": np.hypot(v_r, v_theta),
        "spin": np.array(w, dtype=float),
        "restitution": np.array(e, dtype=float),
        "v_r_before": np.array(v_r, dtype=float),
        "v_theta_before": np.array(v_theta, dtype=float),
        "v_r": response.v_r,
        "v_theta": response.v_theta,
        "omega": response.omega,
        "impulse": response.impulse,
        "speed_ratio": directions["speed_ratio"],
        "bounce_direction": directions["bounce_direction"],
        "deflection_deg": directions["deflection_deg"],
        "exit_angle": directions["exit_angle"],
        "rotational_energy_fraction": fraction,
        "kinetic_energy_ratio": energy_after / response.energy_before,
        "attachment_velocity_before": response.attachment_velocity_before,
        "attachment_velocity_after": response.attachment_velocity_after,
        "energy_before": response.energy_before,
        "energy_after": energy_after,
        "deadspin": directions["deadspin"],
    }


@dataclass(frozen=True)
class BounceResult(Evaluated):
    """One tether bounce predicted by the impulse model (figs. 5.4, 5.6, 5.9).

    Attributes
    ----------
    puck : Puck
    tether_angle : float
        ``ψ``, direction of the pre-impact velocity from the tether direction, rad.
    offset_angle : float
        ``α``, rad.
    speed, spin, restitution : float
        Pre-impact speed (m/s), pre-impact spin (rad/s), coefficient of restitution.
    v_r, v_theta, omega : float
        Post-impact centre-of-mass velocity along / across the tether (m/s) and spin (rad/s), in
        the tether-aligned frame of fig. 5.4.
    impulse : float
        Tether impulse magnitude, N·s.
    speed_ratio : float
        Post- over pre-impact translational speed (0 at a deadspin).
    bounce_direction : float
        Signed angle from the pre- to the post-impact velocity, rad in ``(−π, π]`` (0 by
        convention at a deadspin, where the direction is undefined).
    deflection_deg : float
        ``|bounce_direction|`` in degrees — the only degree-valued field.
    exit_angle : float
        Direction of the post-impact velocity from the tether direction ``r̂``,
        ``atan2(v_θ, v_r)``, rad (eq. 5.14 corrected; see the package notes).
    rotational_energy_fraction : float
        Share of the post-impact kinetic energy in the spin mode.
    kinetic_energy_ratio : float
        Post- over pre-impact kinetic energy (1 for ``e = 1``).
    attachment_velocity_before, attachment_velocity_after : float
        Attachment point's velocity along the tether, m/s (``after = −e · before``).
    deadspin : bool
        Whether the puck leaves with (numerically) zero translational velocity.
    """

    puck: Puck
    tether_angle: float
    offset_angle: float
    speed: float
    spin: float
    restitution: float
    v_r: float
    v_theta: float
    omega: float
    impulse: float
    speed_ratio: float
    bounce_direction: float
    deflection_deg: float
    exit_angle: float
    rotational_energy_fraction: float
    kinetic_energy_ratio: float
    attachment_velocity_before: float
    attachment_velocity_after: float
    deadspin: bool

    _how = "closed-form impulse model (eqs. 5.7–5.8, 5.15)"


@numbers_only(  # arrays are refused below, by name
    "tether_angle", "offset_angle", "speed", "spin", "restitution_coefficient", arrays=True
)
def bounce(
    puck: Puck | None = None,
    tether_angle: float = 0.0,
    offset_angle: float = math.pi / 2,
    *,
    speed: float = 1.0,
    spin: float = 0.0,
    restitution_coefficient: float = 1.0,
) -> BounceResult:
    """Impulse-model bounce of a puck against its tether (eqs. 5.7–5.8, 5.15–5.26).

    Parameters
    ----------
    puck : Puck, optional
        Defaults to the catalogue puck (disk, ``R = 0.063 m``, tethered at the rim).
    tether_angle : float
        ``ψ``, rad; 0 is the inline tether anchored directly behind the puck.
    offset_angle : float
        ``α``, rad.
    speed : float
        Pre-impact translational speed, m/s (> 0).
    spin : float
        Pre-impact spin, rad/s.
    restitution_coefficient : float
        ``e`` in ``[0, 1]`` at the attachment point along the tether.

    Returns
    -------
    BounceResult

    Raises
    ------
    InvalidParameterError
        On a bad parameter, or a pre-impact state that slackens the tether.
    """
    puck = as_puck(puck)
    out = _outcomes(
        puck, offset_angle, tether_angle, puck.inertia_ratio, speed, spin, restitution_coefficient
    )
    values: dict[str, Any] = {}
    for name, arr in out.items():
        if np.ndim(arr) != 0:
            raise InvalidParameterError(
                f"`bounce` takes scalars; use `bounce_sweep` for an array `{name}`"
            )
        values[name] = bool(arr) if name == "deadspin" else float(arr)
    fields = BounceResult.__dataclass_fields__
    return BounceResult(puck=puck, **{k: v for k, v in values.items() if k in fields})


@dataclass(frozen=True)
class BounceSweep(Evaluated):
    """Impulse-model bounces over a broadcast grid of offset angle × tether angle × ``I/(mR²)``.

    Attributes
    ----------
    puck : Puck
        Supplies ``R``, ``m`` and the attachment ratio (the inertia ratio comes from the grid).
    offset_angle, tether_angle, inertia_ratio : ndarray, shape=(...)
        The grid, broadcast (rad, rad, dimensionless).
    speed, spin, restitution : ndarray, shape=(...)
    v_r, v_theta, omega, impulse : ndarray, shape=(...)
        As in :class:`BounceResult`.
    speed_ratio, bounce_direction, deflection_deg, exit_angle : ndarray, shape=(...)
    rotational_energy_fraction, kinetic_energy_ratio : ndarray, shape=(...)
    deadspin : ndarray of bool, shape=(...)
    """

    puck: Puck
    offset_angle: FloatArray
    tether_angle: FloatArray
    inertia_ratio: FloatArray
    speed: FloatArray
    spin: FloatArray
    restitution: FloatArray
    v_r: FloatArray
    v_theta: FloatArray
    omega: FloatArray
    impulse: FloatArray
    speed_ratio: FloatArray
    bounce_direction: FloatArray
    deflection_deg: FloatArray
    exit_angle: FloatArray
    rotational_energy_fraction: FloatArray
    kinetic_energy_ratio: FloatArray
    deadspin: NDArray[np.bool_]

    @property
    def shape(self) -> tuple[int, ...]:
        """The broadcast grid shape."""
        return tuple(self.v_r.shape)

    @property
    def message(self) -> str:
        """How the bounces were obtained."""
        return f"closed-form impulse model over a grid of shape {self.shape}"

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe document: the puck, the grid ``shape``, then every array as nested lists.

        Returns
        -------
        dict
        """
        return {
            "puck": self.puck.to_dict(),
            "shape": list(self.shape),
            **dataclass_dict(self, exclude=("puck",)),
        }

    def ranges(self) -> str:
        """The ranges of the deflection (deg) and of the speed ratio over the grid, in words.

        Returns
        -------
        str
            ``"deflection 0–90°, speed ratio 0.7071–1"`` (4 significant figures).
        """
        return (
            f"deflection {np.min(self.deflection_deg):.4g}–{np.max(self.deflection_deg):.4g}°, "
            f"speed ratio {np.min(self.speed_ratio):.4g}–{np.max(self.speed_ratio):.4g}"
        )

    def summary(self) -> str:
        """The number of bounces and :meth:`ranges`.

        Returns
        -------
        str
        """
        return f"{self.v_r.size} bounces: {self.ranges()}"


@numbers_only(
    "tether_angle",
    "offset_angle",
    "inertia_ratio",
    "speed",
    "spin",
    "restitution_coefficient",
    arrays=True,
)
def bounce_sweep(
    puck: Puck | None = None,
    *,
    offset_angle: ArrayLike,
    tether_angle: ArrayLike = 0.0,
    inertia_ratio: ArrayLike | None = None,
    speed: ArrayLike = 1.0,
    spin: ArrayLike = 0.0,
    restitution_coefficient: ArrayLike = 1.0,
) -> BounceSweep:
    """Vectorised impulse-model bounces for ``bounce-sweep`` and figs. 5.7 a–f.

    Every argument broadcasts against the others (build grids with ``np.meshgrid`` or
    ``[:, None]`` axes); e.g. fig. 5.7a is ``offset_angle=np.linspace(0, np.pi, n)``,
    ``tether_angle=np.pi/4``, fig. 5.7d the same with ``tether_angle=0``, and figs. 5.7b/e swap in
    ``inertia_ratio=1``.

    Parameters
    ----------
    puck : Puck, optional
        Supplies ``R``, ``m`` and the attachment ratio; defaults to the catalogue puck.
    offset_angle : array_like, shape=(...)
        ``α``, rad.
    tether_angle : array_like, shape=(...)
        ``ψ``, rad.
    inertia_ratio : array_like, shape=(...), optional
        ``I/(mR²)`` (> 0); defaults to the puck's.
    speed, spin, restitution_coefficient : array_like, shape=(...)
        Pre-impact speed (m/s, > 0), spin (rad/s), and ``e`` in ``[0, 1]``.

    Returns
    -------
    BounceSweep

    Raises
    ------
    InvalidParameterError
        On a bad parameter, or if any grid point's pre-impact state slackens the tether.
    """
    puck = as_puck(puck)
    kappa = puck.inertia_ratio if inertia_ratio is None else inertia_ratio
    out = _outcomes(puck, offset_angle, tether_angle, kappa, speed, spin, restitution_coefficient)
    shape = np.broadcast_shapes(*(np.shape(v) for v in out.values()))
    fields = BounceSweep.__dataclass_fields__
    arrays: dict[str, Any] = {
        k: np.broadcast_to(v, shape).copy() for k, v in out.items() if k in fields
    }
    return BounceSweep(puck=puck, **arrays)
