"""Damping of the spring tether set from a coefficient of restitution (eqs. 5.30–5.31, corrected).

For a mass ``m`` on a linear spring ``k`` and dashpot ``c`` with damping ratio
``ζ = c / (2 √(k m))`` (the standard relation; eq. 5.31 as printed, ``c = ζ √(k m)``, is half of
it), an impact that starts at zero stretch with speed ``v₀`` rebounds with speed ``e v₀`` where
``e`` depends on when contact is taken to end:

* ``termination="length"`` — when the stretch returns to zero, i.e. after the half period of the
  damped oscillation: ``e = exp(−π ζ / √(1 − ζ²))`` for ``ζ < 1`` (eq. 5.30 inverted). The force
  ``k x + c ẋ`` is compressive at the end of such a contact, which a tether cannot supply.
* ``termination="tension"`` (default, the tension-only tether of this package) — when the tension
  ``k x + c ẋ`` falls to zero, which happens first. Solving ``ẍ + 2ζω ẋ + ω² x = 0`` from
  ``x = 0, ẋ = v₀`` gives ``tan(ω_d t*) = −2ζ√(1 − ζ²)/(1 − 2ζ²)`` and ``ẋ(t*) = −v₀ e`` with

      e = exp(−ζ/√(1 − ζ²) · atan2(2ζ√(1 − ζ²), 2ζ² − 1))   (ζ < 1),
      e = exp(−2)                                            (ζ = 1),
      e = (ζ + √(ζ² − 1))^(−2ζ/√(ζ² − 1))                     (ζ > 1),

  a monotone map of ``ζ ∈ [0, ∞)`` onto ``e ∈ (0, 1]``.
"""

from __future__ import annotations

import math
from typing import Literal

from scipy.optimize import brentq

from geomotion.errors import InvalidParameterError
from geomotion.validation import finite_scalar, positive_scalar

__all__ = [
    "Termination",
    "damping_coefficient",
    "damping_coefficient_as_printed",
    "damping_ratio_from_restitution",
    "restitution_from_damping_ratio",
]

Termination = Literal["tension", "length"]


def _check_termination(termination: str) -> None:
    if termination not in ("tension", "length"):
        raise InvalidParameterError(
            f"`termination` must be 'tension' or 'length' (got {termination!r})"
        )


def restitution_from_damping_ratio(zeta: float, termination: Termination = "tension") -> float:
    """Coefficient of restitution of a linear spring–dashpot contact.

    Parameters
    ----------
    zeta : float
        Damping ratio ``ζ = c / (2√(k m))`` (>= 0).
    termination : {"tension", "length"}
        Contact ends when the tension vanishes (tension-only tether) or when the stretch returns
        to zero (eq. 5.30's assumption).

    Returns
    -------
    float
        ``e`` in ``[0, 1]`` (``"length"`` gives 0 for ``ζ >= 1``: no return).
    """
    _check_termination(termination)
    z = finite_scalar(zeta, "zeta")
    if z < 0.0:
        raise InvalidParameterError(f"`zeta` must be >= 0 (got {z:g})")
    if termination == "length":
        return math.exp(-math.pi * z / math.sqrt(1.0 - z * z)) if z < 1.0 else 0.0
    if z < 1.0:
        s = math.sqrt(1.0 - z * z)
        return math.exp(-z / s * math.atan2(2.0 * z * s, 2.0 * z * z - 1.0))
    if z == 1.0:
        return math.exp(-2.0)
    q = math.sqrt(z * z - 1.0)
    return float((z + q) ** (-2.0 * z / q))


def damping_ratio_from_restitution(e: float, termination: Termination = "tension") -> float:
    """Damping ratio that realises a coefficient of restitution ``e``.

    Parameters
    ----------
    e : float
        Coefficient of restitution in ``(0, 1]``.
    termination : {"tension", "length"}
        ``"length"`` is eq. (5.30), ``ζ = −ln e / √(π² + ln² e)``; ``"tension"`` (default) inverts
        the tension-only relation in the module notes numerically (Brent's method, to machine
        precision).

    Returns
    -------
    float
        ``ζ >= 0``.
    """
    _check_termination(termination)
    ev = finite_scalar(e, "restitution")
    if not 0.0 < ev <= 1.0:
        raise InvalidParameterError(
            f"`restitution` must be in (0, 1] to set a damping ratio (got {ev:g})"
        )
    if ev == 1.0:
        return 0.0
    log_e = math.log(ev)
    if termination == "length":
        return -log_e / math.sqrt(math.pi**2 + log_e**2)
    upper = 1.0
    while restitution_from_damping_ratio(upper) > ev:
        upper *= 2.0
    return float(
        brentq(
            lambda z: math.log(restitution_from_damping_ratio(z)) - log_e,
            0.0,
            upper,
            xtol=1e-15,
            rtol=4.0 * 2.0**-52,
        )
    )


def damping_coefficient(
    e: float, stiffness: float, effective_mass: float, termination: Termination = "tension"
) -> float:
    """Dashpot coefficient ``c = 2 ζ(e) √(k m_eff)`` (eq. 5.31 corrected), N·s/m.

    Parameters
    ----------
    e : float
        Coefficient of restitution in ``(0, 1]``.
    stiffness : float
        ``k``, N/m (> 0).
    effective_mass : float
        Effective mass at the attachment point along the tether, kg (> 0).
    termination : {"tension", "length"}
        See :func:`damping_ratio_from_restitution`.

    Returns
    -------
    float
    """
    k = positive_scalar(stiffness, "stiffness")
    m = positive_scalar(effective_mass, "effective_mass")
    return 2.0 * damping_ratio_from_restitution(e, termination) * math.sqrt(k * m)


def damping_coefficient_as_printed(e: float, stiffness: float, mass: float) -> float:
    """Eqs. (5.30)–(5.31) exactly as printed, ``c = ζ √(k m)``: half the standard damping.

    Kept so that the erratum can be demonstrated; do not use it to set a tether.

    Parameters
    ----------
    e : float
        Coefficient of restitution in ``(0, 1]``.
    stiffness, mass : float
        ``k`` (N/m) and ``m`` (kg), both > 0.

    Returns
    -------
    float
        N·s/m.
    """
    k = positive_scalar(stiffness, "stiffness")
    m = positive_scalar(mass, "mass")
    return damping_ratio_from_restitution(e, "length") * math.sqrt(k * m)
