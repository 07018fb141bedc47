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
from geomotion.impact._hybrid_model import (
    SLACK,
    TAUT,
    Model,
    check_reachable,
    dashpot,
    effective_mass_at,
    frame_components,
    free_rhs,
    geometry,
    shifted,
    shifted_event,
    state_energy,
    taut_indicator,
    taut_rhs,
)
from geomotion.impact._validation import check_magnitudes, numbers_only, require_stretching
from geomotion.impact.outcomes import turn_angle
from geomotion.impact.puck import Puck, Tether, as_puck, as_tether
from geomotion.results import ResultMixin
from geomotion.validation import as_float_array, finite_scalar, positive_scalar

__all__ = [
    "BounceRecord",
    "HybridResult",
    "contact_state",
    "simulate_bounce",
    "simulate_hybrid",
]


@dataclass(frozen=True)
class BounceRecord(ResultMixin):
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

    def header(self) -> dict[str, Any]:
        """JSON-safe document without the sampled trajectory.

        Returns
        -------
        dict
            ``puck``, ``tether``, ``success``, ``message``, ``t_end`` (s) and ``bounces``.
        """
        return {
            "puck": self.puck.to_dict(),
            "tether": self.tether.to_dict(),
            "success": bool(self.success),
            "message": self.message,
            "t_end": float(self.t[-1]),
            "bounces": [b.to_dict() for b in self.bounces],
        }

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe document: :meth:`header` plus the sampled ``t``, ``states``, ``phase``.

        Returns
        -------
        dict
        """
        return {
            **self.header(),
            "t": self.t.tolist(),
            "states": self.states.tolist(),
            "phase": self.phase.tolist(),
        }

    def summary(self) -> str:
        """The message, then one line per bounce (duration, direction, realised ``e``).

        Returns
        -------
        str
        """
        lines = [f"hybrid run to t = {float(self.t[-1]):.6g} s: {self.message}"]
        lines += [
            f"  bounce {i + 1}: contact {b.duration:.6g} s, direction "
            f"{math.degrees(b.bounce_direction):.6g}°, speed ratio {b.speed_ratio:.6g}, "
            f"e = {b.restitution:.6g}"
            for i, b in enumerate(self.bounces)
        ]
        return "\n".join(lines)


@numbers_only(
    "tether_angle",
    "offset_angle",
    "speed",
    "spin",
    "restitution_coefficient",
    "t_max",
    "rtol",
    integers=("max_bounces",),
)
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
    puck, tether = as_puck(puck), as_tether(tether)
    psi = finite_scalar(tether_angle, "tether_angle")
    alpha = finite_scalar(offset_angle, "offset_angle")
    s = positive_scalar(speed, "speed")
    w = finite_scalar(spin, "spin")
    check_magnitudes(
        np.asarray(alpha), np.asarray(psi), np.asarray(puck.inertia_ratio), np.asarray(s),
        np.asarray(w), puck.radius,
    )  # fmt: skip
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


def _record(
    y_taut: FloatArray,
    y_slack: FloatArray,
    t_taut: float,
    t_slack: float,
    model: Model,
    c: float,
    max_stretch: float,
    max_tension: float,
) -> BounceRecord:
    ax, ay, ux, uy, _, ldot0 = geometry(y_taut, model)
    _, _, ux1, uy1, _, ldot1 = geometry(y_slack, model)
    vr0, vt0, w0 = frame_components(y_taut, ux, uy)
    vr1, vt1, w1 = frame_components(y_slack, ux, uy)
    # offset angle: direction of attachment→centre (= −a) from r̂
    alpha = math.atan2(-(-ax * uy + ay * ux), -(ax * ux + ay * uy)) if model.ell > 0 else 0.0
    direction = float(turn_angle(vr0, vt0, vr1, vt1))
    e0, e1 = state_energy(y_taut, model), state_energy(y_slack, model)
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
    y0, t_end, rtol_, atol_arr, model = _settings(
        puck, tether, initial_state, t_max, max_bounces, rtol, atol
    )
    c = dashpot(tether, y0, model)
    _, _, _, _, dist0, ldot0 = geometry(y0, model)
    stretch0 = dist0 - model.length
    pulling = taut_indicator(model, c)(0.0, y0) > 0.0
    phase = TAUT if pulling or (stretch0 == 0.0 and ldot0 > 0.0) else SLACK
    if phase == SLACK:
        check_reachable(y0, model)

    times: list[FloatArray] = []
    states: list[FloatArray] = []
    phases: list[FloatArray] = []
    bounces: list[BounceRecord] = []
    t0, y = 0.0, y0.copy()
    taut_start = (t0, y.copy()) if phase == TAUT else None
    while True:
        if phase == TAUT:
            c = dashpot(tether, y, model)
        sol, origin = _solve_phase(phase, y, (t0, t_end), model, c, rtol_, atol_arr)
        times.append(sol.t)
        states.append(origin + sol.y.T)
        phases.append(np.full(sol.t.shape, phase))
        if sol.status == 0:
            message = _t_max_message(phase, len(bounces), t_end)
            break
        t_event = float(sol.t_events[0][0])
        y_event = origin + np.array(sol.y_events[0][0], dtype=float)
        if phase == SLACK:
            phase, taut_start = TAUT, (t_event, y_event.copy())
            t0, y = t_event, y_event
            continue
        assert taut_start is not None
        stretch, tension = _extremes(states[-1], model, c)
        bounces.append(
            _record(taut_start[1], y_event, taut_start[0], t_event, model, c, stretch, tension)
        )
        taut_start = None
        if len(bounces) >= max_bounces:
            message = f"completed {len(bounces)} bounce(s)"
            break
        phase = SLACK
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


def _settings(
    puck: Puck,
    tether: Tether,
    initial_state: ArrayLike,
    t_max: float,
    max_bounces: int,
    rtol: float,
    atol: float | None,
) -> tuple[FloatArray, float, float, FloatArray, Model]:
    """Checked arguments of :func:`simulate_hybrid`: state, end time, tolerances, model."""
    y0 = as_float_array(initial_state, "initial_state")
    if y0.shape != (6,):
        raise InvalidParameterError(f"`initial_state` must have shape (6,), got {y0.shape}")
    t_end = positive_scalar(t_max, "t_max")
    if not isinstance(max_bounces, int | np.integer) or max_bounces < 1:
        raise InvalidParameterError(f"`max_bounces` must be an integer >= 1 (got {max_bounces!r})")
    rtol_ = positive_scalar(rtol, "rtol")
    if rtol_ > 1e-6:
        raise InvalidParameterError(f"`rtol` must be in (0, 1e-6] (got {rtol_:g})")
    model = Model(puck.mass, puck.inertia, puck.attachment_radius, tether.stiffness, tether.length)
    if geometry(y0, model)[4] == 0.0:
        raise InvalidParameterError("`initial_state` puts the attachment point on the anchor")
    vscale = max(math.hypot(y0[3], y0[4]), abs(y0[5]) * max(puck.radius, model.ell), 1e-12)
    if atol is None:
        scales = np.array(
            [tether.length, tether.length, 2 * math.pi, vscale, vscale, vscale / puck.radius]
        )
        atol_arr = rtol_ * 1e-3 * scales
    else:
        atol_arr = np.full(6, positive_scalar(atol, "atol"))
    return y0, t_end, rtol_, atol_arr, model


def _solve_phase(
    phase: int,
    y: FloatArray,
    span: tuple[float, float],
    model: Model,
    c: float,
    rtol: float,
    atol: FloatArray,
) -> tuple[Any, FloatArray]:
    """Integrate one slack or taut phase from ``y`` until its transition (or ``span[1]``)."""
    event = taut_indicator(model, c)
    event.terminal = True  # type: ignore[attr-defined]
    if phase == SLACK:
        event.direction = 1.0  # type: ignore[attr-defined]
        rhs: Callable[[float, FloatArray], list[float]] = free_rhs
        spin = abs(y[5])
        # a spin this small allows any step (and 2π/spin would overflow)
        max_step = 2.0 * math.pi / spin / 32.0 if spin > 1e-300 else math.inf
    else:
        event.direction = -1.0  # type: ignore[attr-defined]
        rhs = taut_rhs(model, c)
        m_eff = min(effective_mass_at(y, model), model.m)
        max_step = 2.0 * math.pi * math.sqrt(m_eff / model.k) / 40.0
    # Integrate the displacement from the phase's start, so that the tolerances act on the
    # small motion during a stretch rather than on the ~L₀ world coordinates.
    origin = y.copy()
    sol = solve_ivp(
        shifted(rhs, origin),
        span,
        np.zeros(6),
        method="DOP853",
        rtol=rtol,
        atol=atol,
        events=shifted_event(event, origin),
        max_step=max_step,
    )
    if sol.status == -1:
        raise SolverError(f"hybrid integration failed at t = {sol.t[-1]:.6g} s: {sol.message}")
    return sol, origin


def _t_max_message(phase: int, bounces: int, t_end: float) -> str:
    """The message of a run that reached ``t_max``; raises where that is a failure."""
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
    return f"reached t_max = {t_end:g} s after {bounces} bounce(s)"


def _extremes(taut_states: FloatArray, model: Model, c: float) -> tuple[float, float]:
    """Largest stretch ``L − L₀`` (m) and tension (N) over the steps of a taut phase."""
    stretches = []
    tensions = []
    for row in taut_states:
        _, _, _, _, d, ld = geometry(row, model)
        stretches.append(d - model.length)
        tensions.append(max(model.k * (d - model.length) + c * ld, 0.0))
    return max(stretches), max(tensions)


@numbers_only(
    "tether_angle",
    "offset_angle",
    "speed",
    "spin",
    "restitution_coefficient",
    "t_max",
    "rtol",
    integers=("max_bounces",),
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
    puck = as_puck(puck)
    tether = as_tether(tether)
    state = contact_state(puck, tether, tether_angle, offset_angle, speed=speed, spin=spin)
    u = speed * math.cos(tether_angle) + spin * puck.attachment_radius * math.sin(offset_angle)
    require_stretching(np.asarray(u), speed + abs(spin * puck.attachment_radius))
    horizon = 10.0 * tether.length / speed if t_max is None else t_max
    return simulate_hybrid(puck, tether, state, t_max=horizon, max_bounces=max_bounces, rtol=rtol)
