"""One bounce and one sweep from physical options: the library side of ``geomotion bounce``.

:func:`tether_bounce` and :func:`bounce_scan` take the quantities the commands ``bounce`` and
``bounce-sweep`` read (a puck, angles, speed, spin, restitution; for the spring tether its
characteristic ratio ``ρ`` and length) and return one result whose ``to_dict()`` is the command's
JSON and whose ``summary()`` is its text. The defaults below are the commands' defaults: the
dissertation's 45° tether with the offset perpendicular to it, a 1 m/s approach without spin, an
elastic tether, and ``ρ = 1000`` (converged, fig. 5.5) for the spring model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SolverError
from geomotion.impact.convergence import tether_stiffness
from geomotion.impact.ellipse import EllipsePrediction, ellipse_of_bounce
from geomotion.impact.hybrid import BounceRecord, HybridResult, simulate_bounce
from geomotion.impact.outcomes import (
    BounceResult,
    BounceSweep,
    bounce,
    bounce_sweep,
    velocity_outcomes,
)
from geomotion.impact.puck import DEFAULT_TETHER_LENGTH, TETHER_LENGTH_RANGE, Puck, Tether
from geomotion.limits import check_size
from geomotion.results import ClosedForm
from geomotion.serialization import jsonable, non_finite_paths
from geomotion.validation import bounded_scalar, finite_scalar

__all__ = [
    "DEFAULT_OFFSET_ANGLE",
    "DEFAULT_RESTITUTION",
    "DEFAULT_SPEED",
    "DEFAULT_SPIN",
    "DEFAULT_TETHER_STIFFNESS_RATIO",
    "DEFAULT_SWEEP_POINTS",
    "DEFAULT_TETHER_ANGLE",
    "MAX_BOUNCE_SWEEP_POINTS",
    "MIN_SPRING_RESTITUTION",
    "TETHER_STIFFNESS_RATIO_RANGE",
    "MODELS",
    "SWEEP_SPANS",
    "BounceScan",
    "TetherBounce",
    "bounce_scan",
    "tether_bounce",
]

DEFAULT_TETHER_ANGLE = math.pi / 4
"""``ψ`` of the commands, rad: the dissertation's 45° tether."""

DEFAULT_OFFSET_ANGLE = math.pi / 2
"""``α`` of the commands, rad: attachment→centre line perpendicular to the tether."""

DEFAULT_SPEED = 1.0
"""Pre-impact speed of the commands, m/s."""

DEFAULT_SPIN = 0.0
"""Pre-impact spin of the commands, rad/s."""

DEFAULT_RESTITUTION = 1.0
"""Coefficient of restitution of the commands (elastic)."""

DEFAULT_TETHER_STIFFNESS_RATIO = 1000.0
"""``ρ = √(k/m)·L/v_θ`` of the spring model (eq. 5.9), inside the converged ``ρ > 100``."""

DEFAULT_SWEEP_POINTS = 181
"""Points of a sweep."""

MAX_BOUNCE_SWEEP_POINTS = 100_000
"""Ceiling of ``bounce-sweep --points`` (``GEOMOTION_MAX_BOUNCE_SWEEP_POINTS``).

The sweep is computed in memory: measured, 10⁵ points take 0.05 s, about 270 MB and 28 MB of
``--json`` (1 s to print); 10⁶ take 1.5 GB and 280 MB of JSON. A figure or a table needs far
fewer (the default is 181).
"""

SWEEP_SPANS: dict[str, tuple[float, float]] = {
    "offset": (-180.0, 180.0),
    "tether-angle": (-89.0, 89.0),
    "inertia-ratio": (0.05, 2.0),
}
"""Default range of each swept quantity, in its unit (degrees for the angles)."""

TETHER_STIFFNESS_RATIO_RANGE = (1e-3, 1e6)
"""Allowed ``ρ`` of the spring model: below it the puck is captured, above it the tether's
stiffness (∝ ρ²) makes the contact too short for the integrator."""

MIN_SPRING_RESTITUTION = 1e-6
"""Smallest ``e`` of a spring–dashpot tether (``e = 0`` needs infinite damping)."""

Model = Literal["impulse", "spring"]
MODELS: tuple[Model, ...] = ("impulse", "spring")
"""The bounce models: the instantaneous impulse, and the full spring tether beside it."""
Varied = Literal["offset", "tether-angle", "inertia-ratio"]

_REPORTED = (
    "v_r",
    "v_theta",
    "omega",
    "speed_ratio",
    "deflection_deg",
    "rotational_energy_fraction",
    "kinetic_energy_ratio",
)
"""The post-impact quantities the spring model reports in place of the impulse model's."""

_SPRING_FIELDS = (
    "v_r",
    "v_theta",
    "omega",
    "impulse",
    "speed_ratio",
    "bounce_direction",
    "deflection_deg",
    "exit_angle",
    "rotational_energy_fraction",
    "kinetic_energy_ratio",
    "attachment_velocity_before",
    "attachment_velocity_after",
    "deadspin",
)
"""Every post-impact field of the document; the spring model's come from its simulation."""

_IMPULSE_KEPT = (
    "v_r",
    "v_theta",
    "omega",
    "deflection_deg",
    *(key for key in _SPRING_FIELDS if key not in ("v_r", "v_theta", "omega", "deflection_deg")),
)
"""The impulse model's values the spring model's document keeps under ``impulse_model``."""


def _spring_fields(record: BounceRecord, mass: float) -> dict[str, Any]:
    """The post-impact fields of :data:`_SPRING_FIELDS` from the spring model's own bounce.

    The angles, speed ratio and deadspin flag are :func:`velocity_outcomes` of the simulated
    velocities before and after the stretch (tether-aligned frame at the slack→taut instant);
    the impulse is the net linear impulse ``m |v⁺ − v⁻|`` the tether delivered (the impulse
    model's ``J`` for an instantaneous bounce); the attachment velocities are ``L̇`` at the two
    transitions.
    """
    vr0, vt0 = record.v_r_before, record.v_theta_before
    angles = velocity_outcomes(vr0, vt0, record.v_r, record.v_theta)
    values: dict[str, Any] = {
        "v_r": record.v_r,
        "v_theta": record.v_theta,
        "omega": record.omega,
        "impulse": mass * math.hypot(record.v_r - vr0, record.v_theta - vt0),
        **{key: value for key, value in angles.items() if key != "deadspin"},
        "rotational_energy_fraction": record.rotational_energy_fraction,
        "kinetic_energy_ratio": record.kinetic_energy_ratio,
        "attachment_velocity_before": record.attachment_velocity_before,
        "attachment_velocity_after": record.attachment_velocity_after,
    }
    values = {key: float(value) for key, value in values.items()}
    values["deadspin"] = bool(angles["deadspin"])
    return {key: values[key] for key in _SPRING_FIELDS}


@dataclass(frozen=True)
class TetherBounce:
    """One bounce by the impulse model or the full spring tether (``geomotion bounce``).

    Attributes
    ----------
    model : {"impulse", "spring"}
    impulse : BounceResult
        The impulse-model bounce (eqs. 5.7–5.8, 5.15), always computed.
    ellipse : EllipsePrediction
        The energy-ellipse construction of the same bounce (figs. 5.9, 5.11), for its figure.
    simulation : HybridResult or None
        The spring-tether run (eqs. 5.1–5.6) when ``model == "spring"``.
    stiffness : float or None
        Spring constant ``k`` set from ``stiffness_ratio``, N/m.
    stiffness_ratio : float or None
        ``ρ`` (eq. 5.9).
    """

    model: Model
    impulse: BounceResult
    ellipse: EllipsePrediction
    simulation: HybridResult | None = None
    stiffness: float | None = None
    stiffness_ratio: float | None = None

    @property
    def record(self) -> BounceRecord | None:
        """The spring model's first bounce (``None`` for the impulse model)."""
        return None if self.simulation is None else self.simulation.first_bounce

    @property
    def success(self) -> bool:
        """Whether the bounce was found (the impulse model always; the simulation if it ran)."""
        return True if self.simulation is None else bool(self.simulation.success)

    @property
    def message(self) -> str:
        """How the bounce was obtained."""
        if self.simulation is None:
            return self.impulse.message
        return f"spring-tether simulation: {self.simulation.message}"

    def to_dict(self) -> dict[str, Any]:
        """The command's JSON: the impulse bounce, ``model``, and the spring model's values.

        Returns
        -------
        dict
            :meth:`BounceResult.to_dict`, then ``model``; for the spring model every
            post-impact field (``v_r`` … ``deadspin``, same keys, same places) is the
            simulation's, each angle its definition at the simulated velocities (see
            ``_spring_fields``), followed by ``impulse_model`` (the impulse model's values of
            ``v_r``, ``v_theta``, ``omega``, ``deflection_deg``, then of ``impulse``,
            ``speed_ratio``, ``bounce_direction``, ``exit_angle``,
            ``rotational_energy_fraction``, ``kinetic_energy_ratio``,
            ``attachment_velocity_before``, ``attachment_velocity_after``, ``deadspin``),
            ``stiffness`` (N/m), ``stiffness_ratio``, ``contact_duration`` (s) and
            ``simulated_restitution``.
        """
        data = self.impulse.to_dict()
        data["model"] = self.model
        record = self.record
        if record is None:
            return data
        impulse_values = {k: data[k] for k in _IMPULSE_KEPT}
        data.update(_spring_fields(record, self.impulse.puck.mass))
        data["impulse_model"] = impulse_values
        data["stiffness"] = self.stiffness
        data["stiffness_ratio"] = self.stiffness_ratio
        data["contact_duration"] = float(record.duration)
        data["simulated_restitution"] = float(record.restitution)
        return data

    def summary(self) -> str:
        """The command's text: the geometry, then one line per post-impact quantity.

        Returns
        -------
        str
        """
        res = self.impulse
        data = self.to_dict()
        lines = [
            f"{self.model} bounce: tether {math.degrees(res.tether_angle):g}°, offset "
            f"{math.degrees(res.offset_angle):g}°, I/(mR²) = {res.puck.inertia_ratio:g}, "
            f"e = {res.restitution:g}"
        ]
        lines += [f"  {key:<27} {data[key]:.6g}" for key in _REPORTED]
        return "\n".join(lines)


def tether_bounce(
    puck: Puck,
    tether_angle: float = DEFAULT_TETHER_ANGLE,
    offset_angle: float = DEFAULT_OFFSET_ANGLE,
    *,
    speed: float = DEFAULT_SPEED,
    spin: float = DEFAULT_SPIN,
    restitution_coefficient: float = DEFAULT_RESTITUTION,
    model: Model = "impulse",
    stiffness_ratio: float = DEFAULT_TETHER_STIFFNESS_RATIO,
    length: float = DEFAULT_TETHER_LENGTH,
) -> TetherBounce:
    """A bounce by the impulse model, or by the full spring tether beside it.

    For ``model="spring"`` the tether's stiffness is set from ``ρ`` (eq. 5.9) with
    ``v_θ = speed·|sin ψ|`` (the speed itself for an inline tether), its dashpot realises
    ``restitution_coefficient`` (at least :data:`MIN_SPRING_RESTITUTION`), and the bounce is
    simulated from the slack→taut instant (:func:`geomotion.impact.simulate_bounce`).

    Parameters
    ----------
    puck : Puck
    tether_angle : float
        ``ψ``, rad.
    offset_angle : float
        ``α``, rad.
    speed : float
        Pre-impact speed, m/s (> 0).
    spin : float
        Pre-impact spin, rad/s.
    restitution_coefficient : float
        ``e`` in ``[0, 1]``.
    model : {"impulse", "spring"}
        Instantaneous impulse, or the full spring-tether dynamics as well.
    stiffness_ratio : float
        Spring model: ``ρ = √(k/m)·L/v_θ`` (> 0).
    length : float
        Spring model: tether length ``L``, m (> 0).

    Returns
    -------
    TetherBounce

    Raises
    ------
    InvalidParameterError
        On a bad parameter, or a pre-impact state that slackens the tether.
    """
    if not isinstance(model, str) or model not in MODELS:
        raise InvalidParameterError(f"`model` must be 'impulse' or 'spring' (got {model!r:.40})")
    if not isinstance(puck, Puck):
        raise InvalidParameterError(f"`puck` must be a Puck, got {type(puck).__name__}")
    tether_angle = finite_scalar(tether_angle, "tether_angle")
    offset_angle = finite_scalar(offset_angle, "offset_angle")
    speed, spin = finite_scalar(speed, "speed"), finite_scalar(spin, "spin")
    restitution_coefficient = finite_scalar(restitution_coefficient, "restitution_coefficient")
    result = bounce(
        puck, tether_angle, offset_angle, speed=speed, spin=spin,
        restitution_coefficient=restitution_coefficient,
    )  # fmt: skip
    ellipse = ellipse_of_bounce(result)
    if model == "impulse":
        return _finite(TetherBounce("impulse", result, ellipse))
    rho = finite_scalar(stiffness_ratio, "stiffness_ratio")
    if not (math.isfinite(rho) and rho > 0):
        raise InvalidParameterError(f"--stiffness-ratio must be > 0, got {stiffness_ratio}")
    low, high = TETHER_STIFFNESS_RATIO_RANGE
    if not low <= rho <= high:
        raise InvalidParameterError(
            f"--stiffness-ratio (`stiffness_ratio`) must be between {low:g} and {high:g}, "
            f"got {rho:g}"
        )
    length = bounded_scalar(length, "length", *TETHER_LENGTH_RANGE, "m")
    v_theta = abs(speed * math.sin(tether_angle)) or abs(speed)
    stiffness = float(
        tether_stiffness(stiffness_ratio, mass=puck.mass, length=length, v_theta=v_theta)
    )
    if not stiffness > 0.0:  # k ∝ v_θ² underflows for a tether a hair off inline
        raise InvalidParameterError(
            f"--tether-angle {math.degrees(tether_angle):.3g}° is so close to inline that "
            f"v_θ = {v_theta:.3g} m/s makes the spring tether's stiffness (k ∝ (ρ v_θ)²) zero; "
            "use --tether-angle 0 for the inline tether or a larger angle"
        )
    tether = Tether(
        length=length,
        stiffness=stiffness,
        restitution=max(restitution_coefficient, MIN_SPRING_RESTITUTION),
    )
    run = simulate_bounce(puck, tether, tether_angle, offset_angle, speed=speed, spin=spin)
    return _finite(TetherBounce("spring", result, ellipse, run, stiffness, rho))


def _finite(result: TetherBounce) -> TetherBounce:
    """``result`` unless its document holds a NaN or an infinity (then a SolverError)."""
    bad = non_finite_paths(jsonable(result.to_dict()))
    if bad:
        raise SolverError(
            f"the bounce produced non-finite numbers ({', '.join(bad[:3])}): an input is too "
            "large or too small for the computation"
        )
    return result


@dataclass(frozen=True)
class BounceScan(ClosedForm):
    """Impulse-model bounces over a range of one quantity (``geomotion bounce-sweep``).

    Attributes
    ----------
    vary : {"offset", "tether-angle", "inertia-ratio"}
        The swept quantity.
    values : ndarray, shape=(n,)
        Its values, in degrees for the angles, dimensionless for the inertia ratio.
    sweep : BounceSweep
        The bounces, shape=(n,).
    """

    vary: Varied
    values: FloatArray
    sweep: BounceSweep

    @property
    def message(self) -> str:
        """How the bounces were obtained."""
        return f"closed-form impulse model over {self.values.size} values of {self.vary}"

    @property
    def axis_values(self) -> FloatArray:
        """The swept values broadcast to the sweep's shape, flattened, shape=(n,)."""
        return np.broadcast_to(self.values, self.sweep.shape).ravel()

    def to_dict(self) -> dict[str, Any]:
        """The command's JSON: ``vary``, ``values``, then :meth:`BounceSweep.to_dict`.

        Returns
        -------
        dict
        """
        return {"vary": self.vary, "values": self.values.tolist(), **self.sweep.to_dict()}

    def summary(self) -> str:
        """One line: the span and the ranges of deflection (deg) and speed ratio.

        Returns
        -------
        str
        """
        return (
            f"{self.values.size} bounces over {self.vary} {self.values[0]:g}…{self.values[-1]:g}: "
            f"{self.sweep.ranges()}"
        )


def _check_points(points: Any) -> None:
    if isinstance(points, bool) or not isinstance(points, int | np.integer):
        raise InvalidParameterError(f"--points must be a whole number, got {points!r}")
    if points < 2:
        raise InvalidParameterError(f"--points must be at least 2, got {points}")
    why = f"about {2.7e-3 * points:.0f} MB to compute and {2.8e-4 * points:.0f} MB of JSON"
    check_size(int(points), "--points", "BOUNCE_SWEEP_POINTS", MAX_BOUNCE_SWEEP_POINTS, why)


def _span(vary: str, start: Any, stop: Any) -> tuple[float, float]:
    ends = []
    for name, value, default in (("--start", start, 0), ("--stop", stop, 1)):
        value = SWEEP_SPANS[vary][default] if value is None else value
        if isinstance(value, bool) or not isinstance(value, int | float | np.number):
            raise InvalidParameterError(f"{name} must be a number, got {value!r}")
        if not math.isfinite(value):
            raise InvalidParameterError(f"{name} must be finite, got {value!r}")
        ends.append(float(value))
    if not ends[0] < ends[1]:
        raise InvalidParameterError(
            f"--start must be below --stop (got {ends[0]:g} and {ends[1]:g})"
        )
    if not math.isfinite(ends[1] - ends[0]):
        raise InvalidParameterError("--start and --stop are too far apart to divide the span")
    return ends[0], ends[1]


def bounce_scan(
    vary: Varied,
    puck: Puck,
    *,
    start: float | None = None,
    stop: float | None = None,
    points: int = DEFAULT_SWEEP_POINTS,
    tether_angle: float = DEFAULT_TETHER_ANGLE,
    offset_angle: float = DEFAULT_OFFSET_ANGLE,
    speed: float = DEFAULT_SPEED,
    spin: float = DEFAULT_SPIN,
    restitution_coefficient: float = DEFAULT_RESTITUTION,
) -> BounceScan:
    """Impulse-model bounces over evenly spaced values of one quantity (fig. 5.7 style).

    Parameters
    ----------
    vary : {"offset", "tether-angle", "inertia-ratio"}
        The swept quantity: ``α``, ``ψ`` or ``I/(mR²)``.
    puck : Puck
        Supplies ``R``, ``m``, the attachment and (unless swept) the inertia ratio.
    start, stop : float, optional
        The span, in degrees for the angles; defaults from :data:`SWEEP_SPANS`. ``start < stop``.
    points : int
        Number of values, from 2 to :data:`MAX_BOUNCE_SWEEP_POINTS`.
    tether_angle, offset_angle : float
        ``ψ`` and ``α`` where not swept, rad.
    speed, spin, restitution_coefficient : float
        Pre-impact speed (m/s), spin (rad/s), ``e``.

    Returns
    -------
    BounceScan

    Raises
    ------
    InvalidParameterError
        On a bad span or parameter, or if some value's pre-impact state slackens the tether.
    """
    if vary not in SWEEP_SPANS:
        raise InvalidParameterError(f"`vary` must be one of {sorted(SWEEP_SPANS)} (got {vary!r})")
    _check_points(points)
    lo, hi = _span(vary, start, stop)
    grid = np.linspace(lo, hi, points)
    kwargs: dict[str, Any] = {"offset_angle": offset_angle, "tether_angle": tether_angle}
    if vary == "offset":
        kwargs["offset_angle"] = np.radians(grid)
    elif vary == "tether-angle":
        kwargs["tether_angle"] = np.radians(grid)
    else:
        kwargs["inertia_ratio"] = grid
    sweep = bounce_sweep(
        puck, speed=speed, spin=spin, restitution_coefficient=restitution_coefficient, **kwargs
    )
    return BounceScan(vary, grid, sweep)
