"""The tethered puck's equations of motion while slack and taut (eqs. 5.1–5.6), for the simulator.

Private to :mod:`geomotion.impact.hybrid`: the state layout, the attachment geometry, the two
right-hand sides, the taut indicator whose crossings are the transitions, and the dashpot choice.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.impact.damping import damping_coefficient
from geomotion.impact.puck import Tether

__all__: list[str] = []

SLACK = 0
TAUT = 1


@dataclass(frozen=True)
class Model:
    m: float
    inertia: float
    ell: float
    k: float
    length: float


def geometry(y: FloatArray, model: Model) -> tuple[float, float, float, float, float, float]:
    """Attachment offset ``a``, unit tether direction ``û``, length ``L`` and ``L̇``."""
    cphi, sphi = math.cos(y[2]), math.sin(y[2])
    ax, ay = model.ell * cphi, model.ell * sphi
    px, py = y[0] + ax, y[1] + ay
    dist = math.hypot(px, py)
    ux, uy = px / dist, py / dist
    ldot = ux * (y[3] - y[5] * ay) + uy * (y[4] + y[5] * ax)
    return ax, ay, ux, uy, dist, ldot


def free_rhs(t: float, y: FloatArray) -> list[float]:
    return [y[3], y[4], y[5], 0.0, 0.0, 0.0]


def taut_rhs(model: Model, c: float) -> Callable[[float, FloatArray], list[float]]:
    m, inertia, k, length = model.m, model.inertia, model.k, model.length

    def rhs(t: float, y: FloatArray) -> list[float]:
        ax, ay, ux, uy, dist, ldot = geometry(y, model)
        # No clipping at zero: inside a taut phase the tension is positive by construction (the
        # phase ends where it vanishes), and a smooth right-hand side keeps the dense output
        # accurate across the step that contains the taut→slack event.
        tension = k * (dist - length) + c * ldot
        fx, fy = -tension * ux, -tension * uy
        return [y[3], y[4], y[5], fx / m, fy / m, (ax * fy - ay * fx) / inertia]

    return rhs


def taut_indicator(model: Model, c: float) -> Callable[[float, FloatArray], float]:
    ratio = c / model.k

    def h(t: float, y: FloatArray) -> float:
        _, _, _, _, dist, ldot = geometry(y, model)
        stretch = dist - model.length
        return min(stretch, stretch + ratio * ldot)

    return h


def shifted(
    fun: Callable[[float, FloatArray], list[float]], origin: FloatArray
) -> Callable[[float, FloatArray], list[float]]:
    def shifted(t: float, z: FloatArray) -> list[float]:
        return fun(t, origin + z)

    return shifted


def shifted_event(
    event: Callable[[float, FloatArray], float], origin: FloatArray
) -> Callable[[float, FloatArray], float]:
    def shifted(t: float, z: FloatArray) -> float:
        return event(t, origin + z)

    shifted.terminal = True  # type: ignore[attr-defined]
    shifted.direction = event.direction  # type: ignore[attr-defined]
    return shifted


def effective_mass_at(y: FloatArray, model: Model) -> float:
    ax, ay, ux, uy, _, _ = geometry(y, model)
    arm = ax * uy - ay * ux
    return 1.0 / (1.0 / model.m + arm * arm / model.inertia)


def frame_components(y: FloatArray, ux: float, uy: float) -> tuple[float, float, float]:
    return (y[3] * ux + y[4] * uy, -y[3] * uy + y[4] * ux, float(y[5]))


def state_energy(y: FloatArray, model: Model) -> float:
    return 0.5 * model.m * (y[3] ** 2 + y[4] ** 2) + 0.5 * model.inertia * y[5] ** 2


def dashpot(tether: Tether, y: FloatArray, model: Model) -> float:
    """Dashpot coefficient for a taut phase starting at ``y`` (fixed, or tuned to ``m_eff``)."""
    if tether.damping is not None:
        return float(tether.damping)
    if tether.restitution >= 1.0:
        return 0.0
    return damping_coefficient(tether.restitution, tether.stiffness, effective_mass_at(y, model))


def check_reachable(y0: FloatArray, model: Model) -> None:
    """Raise if a slack puck can never stretch the tether (no translation, spin circle inside)."""
    speed = math.hypot(y0[3], y0[4])
    if speed > 0.0:
        return
    centre = math.hypot(y0[0], y0[1])
    reach = centre + model.ell if y0[5] != 0.0 else geometry(y0, model)[4]
    if reach <= model.length:
        raise InvalidParameterError(
            "the puck never reaches the tether: with no translational velocity its attachment "
            f"point stays within {reach:.6g} m of the anchor, inside the tether length "
            f"{model.length:.6g} m; give it a velocity or start it farther out"
        )
