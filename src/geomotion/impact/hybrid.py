"""Full hybrid dynamics of the tethered puck (eqs. 5.1–5.6) with event-detected transitions.

State ``y = (x, y, φ, ẋ, ẏ, φ̇)`` in the world frame of fig. 5.3, anchor at the origin; ``(x, y)``
is the centre of mass and ``φ`` the direction of the line from the centre of mass to the
attachment point, so the attachment point is ``(x + ℓ cos φ, y + ℓ sin φ)`` and its distance
from the anchor is the tether length ``L`` of eq. (5.5) (with ``ℓ`` for ``R``).

* **Slack** (free flight, eq. 5.1): ``ẍ = ÿ = φ̈ = 0``.
* **Taut** (Euler–Lagrange equations 5.6 of ``KE`` (5.3) and the tension-only ``PE`` (5.4), plus a
  parallel dashpot): tension ``T = k (L − L₀) + c L̇`` acts on the attachment point towards the
  anchor, ``m r̈ = −T û``, ``I φ̈ = (a × (−T û))_z``.
* The tether is taut exactly while ``h = min(L − L₀, L − L₀ + (c/k) L̇) > 0`` (stretched *and*
  pulling). Slack→taut and taut→slack are the up- and down-crossings of ``h``, found by
  :func:`scipy.integrate.solve_ivp` terminal events (DOP853, ``rtol = 1e-10`` by default);
  undamped, ``h = L − L₀``.

With ``Tether.damping = None`` the dashpot is re-tuned at each slack→taut transition to the
effective mass at that contact, ``c = 2 ζ(e) √(k m_eff)`` (eqs. 5.30–5.31 corrected, tension
termination), so that every bounce realises the tether's ``e`` in the stiff limit (exactly, for a
tether through the centre of mass inline with the velocity).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import solve_ivp

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SolverError
from geomotion.impact._validation import require_stretching
from geomotion.impact.damping import damping_coefficient
from geomotion.impact.puck import Puck, Tether
from geomotion.validation import as_float_array, finite_scalar, positive_scalar

__all__ = [
    "BounceRecord",
    "HybridResult",
    "contact_state",
    "simulate_bounce",
    "simulate_hybrid",
]


SLACK = 0
TAUT = 1


@dataclass(frozen=True)
class _Model:
    m: float
    inertia: float
    ell: float
    k: float
    length: float


def _geometry(y: FloatArray, model: _Model) -> tuple[float, float, float, float, float, float]:
    """Attachment offset ``a``, unit tether direction ``û``, length ``L`` and ``L̇``."""
    cphi, sphi = math.cos(y[2]), math.sin(y[2])
    ax, ay = model.ell * cphi, model.ell * sphi
    px, py = y[0] + ax, y[1] + ay
    dist = math.hypot(px, py)
    ux, uy = px / dist, py / dist
    ldot = ux * (y[3] - y[5] * ay) + uy * (y[4] + y[5] * ax)
    return ax, ay, ux, uy, dist, ldot


def _free_rhs(t: float, y: FloatArray) -> list[float]:
    return [y[3], y[4], y[5], 0.0, 0.0, 0.0]


def _taut_rhs(model: _Model, c: float) -> Callable[[float, FloatArray], list[float]]:
    m, inertia, k, length = model.m, model.inertia, model.k, model.length

    def rhs(t: float, y: FloatArray) -> list[float]:
        ax, ay, ux, uy, dist, ldot = _geometry(y, model)
        # No clipping at zero: inside a taut phase the tension is positive by construction (the
        # phase ends where it vanishes), and a smooth right-hand side keeps the dense output
        # accurate across the step that contains the taut→slack event.
        tension = k * (dist - length) + c * ldot
        fx, fy = -tension * ux, -tension * uy
        return [y[3], y[4], y[5], fx / m, fy / m, (ax * fy - ay * fx) / inertia]

    return rhs


def _taut_indicator(model: _Model, c: float) -> Callable[[float, FloatArray], float]:
    ratio = c / model.k

    def h(t: float, y: FloatArray) -> float:
        _, _, _, _, dist, ldot = _geometry(y, model)
        stretch = dist - model.length
        return min(stretch, stretch + ratio * ldot)

    return h


def _shifted(
    fun: Callable[[float, FloatArray], list[float]], origin: FloatArray
) -> Callable[[float, FloatArray], list[float]]:
    def shifted(t: float, z: FloatArray) -> list[float]:
        return fun(t, origin + z)

    return shifted


def _shifted_event(
    event: Callable[[float, FloatArray], float], origin: FloatArray
) -> Callable[[float, FloatArray], float]:
    def shifted(t: float, z: FloatArray) -> float:
        return event(t, origin + z)

    shifted.terminal = True  # type: ignore[attr-defined]
    shifted.direction = event.direction  # type: ignore[attr-defined]
    return shifted


def _effective_mass(y: FloatArray, model: _Model) -> float:
    ax, ay, ux, uy, _, _ = _geometry(y, model)
    arm = ax * uy - ay * ux
    return 1.0 / (1.0 / model.m + arm * arm / model.inertia)


@dataclass(frozen=True)
class BounceRecord:
    """One slack→taut→slack bounce of the full model.

    Velocities are resolved in the tether-aligned frame at the slack→taut instant (fig. 5.4), so
    they compare directly with the impulse model.

    Attributes
    ----------
    t_taut, t_slack, duration : float
        Transition times and the stretch duration, s.
    state_taut, state_slack : ndarray, shape=(6,)
        World state ``(x, y, φ, ẋ, ẏ, φ̇)`` at the transitions.
    tether_direction : float
        World angle of the tether direction ``r̂`` at the slack→taut instant, rad.
    tether_rotation : float
        Angle the tether turned during the stretch, rad.
    offset_angle : float
        ``α`` at the slack→taut instant, rad.
    v_r_before, v_theta_before, omega_before : float
        Pre-bounce state (m/s, m/s, rad/s).
    v_r, v_theta, omega : float
        Post-bounce state (m/s, m/s, rad/s), same frame.
    attachment_velocity_before, attachment_velocity_after : float
        ``L̇`` at the two transitions, m/s.
    restitution : float
        Realised ``−L̇_slack / L̇_taut``.
    damping : float
        Dashpot coefficient used, N·s/m.
    max_stretch, max_tension : float
        Largest ``L − L₀`` (m) and tension (N) seen at the integrator's steps.
    energy_before, energy_after : float
        Kinetic energy at the transitions, J.
    speed_ratio, bounce_direction, deflection_deg : float
        As in :class:`geomotion.impact.BounceResult` (radians except ``deflection_deg``).
    rotational_energy_fraction, kinetic_energy_ratio : float
        As in :class:`geomotion.impact.BounceResult`.
    """

    t_taut: float
    t_slack: float
    duration: float
    state_taut: FloatArray
    state_slack: FloatArray
    tether_direction: float
    tether_rotation: float
    offset_angle: float
    v_r_before: float
    v_theta_before: float
    omega_before: float
    v_r: float
    v_theta: float
    omega: float
    attachment_velocity_before: float
    attachment_velocity_after: float
    restitution: float
    damping: float
    max_stretch: float
    max_tension: float
    energy_before: float
    energy_after: float
    speed_ratio: float
    bounce_direction: float
    deflection_deg: float
    rotational_energy_fraction: float
    kinetic_energy_ratio: float

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe document."""
        return {
            name: (np.asarray(v).tolist() if isinstance(v, np.ndarray) else float(v))
            for name, v in ((n, getattr(self, n)) for n in self.__dataclass_fields__)
        }


@dataclass(frozen=True)
class HybridResult:
    """A hybrid simulation of the tethered puck.

    Attributes
    ----------
    puck : Puck
    tether : Tether
    t : ndarray, shape=(n,)
        Integrator step times, s (each transition appears twice, once per phase).
    states : ndarray, shape=(n, 6)
        ``(x, y, φ, ẋ, ẏ, φ̇)`` at ``t``.
    phase : ndarray of int, shape=(n,)
        0 slack, 1 taut.
    bounces : tuple of BounceRecord
        Completed bounces, in order.
    success : bool
        Whether the run reached its stopping condition (``max_bounces`` bounces, or ``t_max``
        after at least one bounce).
    message : str
    """

    puck: Puck
    tether: Tether
    t: FloatArray
    states: FloatArray
    phase: NDArray[np.int_]
    bounces: tuple[BounceRecord, ...]
    success: bool
    message: str

    @property
    def first_bounce(self) -> BounceRecord:
        """The first completed bounce."""
        return self.bounces[0]

    def summary(self) -> dict[str, Any]:
        """JSON-safe summary without the sampled trajectory."""
        return {
            "puck": self.puck.to_dict(),
            "tether": self.tether.to_dict(),
            "success": bool(self.success),
            "message": self.message,
            "t_end": float(self.t[-1]),
            "bounces": [b.to_dict() for b in self.bounces],
        }

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe document: :meth:`summary` plus the sampled trajectory."""
        out = self.summary()
        out["t"] = self.t.tolist()
        out["states"] = self.states.tolist()
        out["phase"] = self.phase.tolist()
        return out


def contact_state(
    puck: Puck,
    tether: Tether,
    tether_angle: float,
    offset_angle: float,
    *,
    speed: float = 1.0,
    spin: float = 0.0,
) -> FloatArray:
    """World state at the slack→taut instant of a bounce with the given geometry.

    The pre-impact velocity is along ``+y`` (fig. 5.3); the tether direction is at the world
    angle ``β = π/2 − ψ``; the attachment point sits at ``L₀ r̂`` and the centre of mass at
    ``L₀ r̂ + ℓ (cos α r̂ + sin α θ̂)``.

    Parameters
    ----------
    puck : Puck
    tether : Tether
    tether_angle : float
        ``ψ``, rad.
    offset_angle : float
        ``α``, rad.
    speed : float
        Pre-impact speed, m/s (> 0).
    spin : float
        Pre-impact spin, rad/s.

    Returns
    -------
    ndarray, shape=(6,)
        ``(x, y, φ, ẋ, ẏ, φ̇)``.
    """
    psi = finite_scalar(tether_angle, "tether_angle")
    alpha = finite_scalar(offset_angle, "offset_angle")
    s = positive_scalar(speed, "speed")
    w = finite_scalar(spin, "spin")
    beta = 0.5 * math.pi - psi
    rx, ry = math.cos(beta), math.sin(beta)
    tx, ty = -ry, rx
    ell = puck.attachment_radius
    gx = math.cos(alpha) * rx + math.sin(alpha) * tx
    gy = math.cos(alpha) * ry + math.sin(alpha) * ty
    cx = tether.length * rx + ell * gx
    cy = tether.length * ry + ell * gy
    phi = math.atan2(-gy, -gx)
    return np.array([cx, cy, phi, 0.0, s, w])


def _frame_components(y: FloatArray, ux: float, uy: float) -> tuple[float, float, float]:
    return (y[3] * ux + y[4] * uy, -y[3] * uy + y[4] * ux, float(y[5]))


def _energy(y: FloatArray, model: _Model) -> float:
    return 0.5 * model.m * (y[3] ** 2 + y[4] ** 2) + 0.5 * model.inertia * y[5] ** 2


def _record(
    y_taut: FloatArray,
    y_slack: FloatArray,
    t_taut: float,
    t_slack: float,
    model: _Model,
    c: float,
    max_stretch: float,
    max_tension: float,
) -> BounceRecord:
    ax, ay, ux, uy, _, ldot0 = _geometry(y_taut, model)
    _, _, ux1, uy1, _, ldot1 = _geometry(y_slack, model)
    vr0, vt0, w0 = _frame_components(y_taut, ux, uy)
    vr1, vt1, w1 = _frame_components(y_slack, ux, uy)
    # offset angle: direction of attachment→centre (= −a) from r̂
    alpha = math.atan2(-(-ax * uy + ay * ux), -(ax * ux + ay * uy)) if model.ell > 0 else 0.0
    cross = vr0 * vt1 - vt0 * vr1
    dot = vr0 * vr1 + vt0 * vt1
    direction = math.atan2(cross, dot)
    direction = direction + 2.0 * math.pi if direction <= -math.pi else direction
    e0, e1 = _energy(y_taut, model), _energy(y_slack, model)
    rot = 0.5 * model.inertia * w1**2
    return BounceRecord(
        t_taut=float(t_taut),
        t_slack=float(t_slack),
        duration=float(t_slack - t_taut),
        state_taut=np.array(y_taut, dtype=float),
        state_slack=np.array(y_slack, dtype=float),
        tether_direction=math.atan2(uy, ux),
        tether_rotation=math.atan2(ux * uy1 - uy * ux1, ux * ux1 + uy * uy1),
        offset_angle=float(alpha),
        v_r_before=vr0,
        v_theta_before=vt0,
        omega_before=w0,
        v_r=vr1,
        v_theta=vt1,
        omega=w1,
        attachment_velocity_before=ldot0,
        attachment_velocity_after=ldot1,
        restitution=-ldot1 / ldot0 if ldot0 > 0 else 0.0,
        damping=float(c),
        max_stretch=float(max_stretch),
        max_tension=float(max_tension),
        energy_before=e0,
        energy_after=e1,
        speed_ratio=math.hypot(vr1, vt1) / math.hypot(vr0, vt0) if (vr0 or vt0) else 0.0,
        bounce_direction=direction,
        deflection_deg=math.degrees(abs(direction)),
        rotational_energy_fraction=rot / e1 if e1 > 0 else 0.0,
        kinetic_energy_ratio=e1 / e0 if e0 > 0 else 0.0,
    )


def _damping(tether: Tether, y: FloatArray, model: _Model) -> float:
    """Dashpot coefficient for a taut phase starting at ``y`` (fixed, or tuned to ``m_eff``)."""
    if tether.damping is not None:
        return float(tether.damping)
    if tether.restitution >= 1.0:
        return 0.0
    return damping_coefficient(tether.restitution, tether.stiffness, _effective_mass(y, model))


def _check_reachable(y0: FloatArray, model: _Model) -> None:
    """Raise if a slack puck can never stretch the tether (no translation, spin circle inside)."""
    speed = math.hypot(y0[3], y0[4])
    if speed > 0.0:
        return
    centre = math.hypot(y0[0], y0[1])
    reach = centre + model.ell if y0[5] != 0.0 else _geometry(y0, model)[4]
    if reach <= model.length:
        raise InvalidParameterError(
            "the puck never reaches the tether: with no translational velocity its attachment "
            f"point stays within {reach:.6g} m of the anchor, inside the tether length "
            f"{model.length:.6g} m; give it a velocity or start it farther out"
        )


def simulate_hybrid(
    puck: Puck,
    tether: Tether,
    initial_state: ArrayLike,
    *,
    t_max: float = 10.0,
    max_bounces: int = 1,
    rtol: float = 1e-10,
    atol: float | None = None,
) -> HybridResult:
    """Simulate the tethered puck through free flight and tether bounces.

    Parameters
    ----------
    puck : Puck
    tether : Tether
    initial_state : array_like, shape=(6,)
        ``(x, y, φ, ẋ, ẏ, φ̇)`` in m, rad, m/s, rad/s; anchor at the origin. A state with
        ``L < L₀`` (or ``L = L₀`` and not stretching) starts slack; otherwise taut.
    t_max : float
        End of the simulated interval, s (> 0).
    max_bounces : int
        Stop when the tether goes slack for the ``max_bounces``-th time (>= 1); a second bounce
        happens e.g. after a deadspin, when the spinning attachment point swings back out.
    rtol : float
        Relative tolerance of the integrator (``0 < rtol <= 1e-6``).
    atol : float, optional
        Absolute tolerance; defaults to ``rtol`` times 1e-3 of the natural scales.

    Returns
    -------
    HybridResult

    Raises
    ------
    InvalidParameterError
        On a bad parameter, or a slack start that can never reach the tether.
    SolverError
        If the integration fails, the tether is not reached before ``t_max``, or the tether is
        still taut at ``t_max`` (the puck was captured).
    """
    y0 = as_float_array(initial_state, "initial_state")
    if y0.shape != (6,):
        raise InvalidParameterError(f"`initial_state` must have shape (6,), got {y0.shape}")
    t_end = positive_scalar(t_max, "t_max")
    if not isinstance(max_bounces, int | np.integer) or max_bounces < 1:
        raise InvalidParameterError(f"`max_bounces` must be an integer >= 1 (got {max_bounces!r})")
    rtol_ = positive_scalar(rtol, "rtol")
    if rtol_ > 1e-6:
        raise InvalidParameterError(f"`rtol` must be in (0, 1e-6] (got {rtol_:g})")
    model = _Model(puck.mass, puck.inertia, puck.attachment_radius, tether.stiffness, tether.length)
    if _geometry(y0, model)[4] == 0.0:
        raise InvalidParameterError("`initial_state` puts the attachment point on the anchor")
    vscale = max(math.hypot(y0[3], y0[4]), abs(y0[5]) * max(puck.radius, model.ell), 1e-12)
    if atol is None:
        scales = np.array(
            [tether.length, tether.length, 2 * math.pi, vscale, vscale, vscale / puck.radius]
        )
        atol_arr = rtol_ * 1e-3 * scales
    else:
        atol_arr = np.full(6, positive_scalar(atol, "atol"))

    c = _damping(tether, y0, model)
    _, _, _, _, dist0, ldot0 = _geometry(y0, model)
    stretch0 = dist0 - model.length
    pulling = _taut_indicator(model, c)(0.0, y0) > 0.0
    phase = TAUT if pulling or (stretch0 == 0.0 and ldot0 > 0.0) else SLACK
    if phase == SLACK:
        _check_reachable(y0, model)

    times: list[FloatArray] = []
    states: list[FloatArray] = []
    phases: list[FloatArray] = []
    bounces: list[BounceRecord] = []
    t0, y = 0.0, y0.copy()
    taut_start: tuple[float, FloatArray] | None = None
    message = ""
    while True:
        if phase == TAUT:
            c = _damping(tether, y, model)
        event = _taut_indicator(model, c)
        event.terminal = True  # type: ignore[attr-defined]
        if phase == SLACK:
            event.direction = 1.0  # type: ignore[attr-defined]
            rhs: Callable[[float, FloatArray], list[float]] = _free_rhs
            spin = abs(y[5])
            max_step = 2.0 * math.pi / spin / 32.0 if spin > 0 else math.inf
        else:
            event.direction = -1.0  # type: ignore[attr-defined]
            rhs = _taut_rhs(model, c)
            m_eff = min(_effective_mass(y, model), model.m)
            max_step = 2.0 * math.pi * math.sqrt(m_eff / model.k) / 40.0
            if taut_start is None:
                taut_start = (t0, y.copy())
        # Integrate the displacement from the phase's start, so that the tolerances act on the
        # small motion during a stretch rather than on the ~L₀ world coordinates.
        origin = y.copy()
        sol = solve_ivp(
            _shifted(rhs, origin),
            (t0, t_end),
            np.zeros(6),
            method="DOP853",
            rtol=rtol_,
            atol=atol_arr,
            events=_shifted_event(event, origin),
            max_step=max_step,
        )
        if sol.status == -1:
            raise SolverError(f"hybrid integration failed at t = {sol.t[-1]:.6g} s: {sol.message}")
        times.append(sol.t)
        states.append(origin + sol.y.T)
        phases.append(np.full(sol.t.shape, phase))
        if sol.status == 0:
            if phase == SLACK and not bounces:
                raise SolverError(
                    f"the tether never became taut before t_max = {t_end:g} s (the attachment "
                    "point did not reach the tether length); increase `t_max` or aim the puck "
                    "outward"
                )
            if phase == TAUT:
                raise SolverError(
                    f"the tether was still taut at t_max = {t_end:g} s (the puck was captured on "
                    "the tether or t_max is too short)"
                )
            message = f"reached t_max = {t_end:g} s after {len(bounces)} bounce(s)"
            break
        t_event = float(sol.t_events[0][0])
        y_event = origin + np.array(sol.y_events[0][0], dtype=float)
        if phase == TAUT:
            assert taut_start is not None
            taut_states = origin + sol.y.T
            stretches = []
            tensions = []
            for row in taut_states:
                _, _, _, _, d, ld = _geometry(row, model)
                stretches.append(d - model.length)
                tensions.append(max(model.k * (d - model.length) + c * ld, 0.0))
            bounces.append(
                _record(
                    taut_start[1],
                    y_event,
                    taut_start[0],
                    t_event,
                    model,
                    c,
                    max(stretches),
                    max(tensions),
                )
            )
            taut_start = None
            if len(bounces) >= max_bounces:
                message = f"completed {len(bounces)} bounce(s)"
                break
            phase = SLACK
        else:
            phase = TAUT
            taut_start = (t_event, y_event.copy())
        t0, y = t_event, y_event
    return HybridResult(
        puck=puck,
        tether=tether,
        t=np.concatenate(times),
        states=np.concatenate(states),
        phase=np.concatenate(phases).astype(int),
        bounces=tuple(bounces),
        success=True,
        message=message,
    )


def simulate_bounce(
    puck: Puck | None = None,
    tether: Tether | None = None,
    tether_angle: float = 0.0,
    offset_angle: float = math.pi / 2,
    *,
    speed: float = 1.0,
    spin: float = 0.0,
    max_bounces: int = 1,
    t_max: float | None = None,
    rtol: float = 1e-10,
) -> HybridResult:
    """Full-model bounce started at the slack→taut instant of :func:`contact_state`.

    Parameters
    ----------
    puck : Puck, optional
        Defaults to the catalogue puck.
    tether : Tether, optional
        Defaults to ``Tether()`` (``L₀ = 1 m``, ``k = 5·10⁴ N/m``, elastic).
    tether_angle, offset_angle : float
        ``ψ`` and ``α``, rad.
    speed : float
        Pre-impact speed, m/s (> 0).
    spin : float
        Pre-impact spin, rad/s.
    max_bounces : int
        See :func:`simulate_hybrid`.
    t_max : float, optional
        Defaults to ``10 L₀ / speed`` (one bounce needs far less).
    rtol : float
        Integrator relative tolerance.

    Returns
    -------
    HybridResult

    Raises
    ------
    InvalidParameterError
        If the pre-impact state slackens the tether (``v_r + ω ℓ sin α <= 0``).
    """
    puck = Puck() if puck is None else puck
    tether = Tether() if tether is None else tether
    state = contact_state(puck, tether, tether_angle, offset_angle, speed=speed, spin=spin)
    u = speed * math.cos(tether_angle) + spin * puck.attachment_radius * math.sin(offset_angle)
    require_stretching(np.asarray(u), speed + abs(spin * puck.attachment_radius))
    horizon = 10.0 * tether.length / speed if t_max is None else t_max
    return simulate_hybrid(puck, tether, state, t_max=horizon, max_bounces=max_bounces, rtol=rtol)
