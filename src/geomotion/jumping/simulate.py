"""Hybrid simulation of a spider jump (fig. 6.4) with event-detected phase transitions.

Phases and transitions
----------------------
* **vaulting** (both feet pinned; state ``(φ, φ̇)`` on the front leg's circle, (J2)): ends when
  the front leg's compression ``C`` (J3) falls to zero (front-foot lift-off → unsupported), when
  the rear leg reaches full extension ``ℓ = L₁ + L₂`` (rear-foot lift-off → pivoting, or flight if
  the front leg could not hold the body), or, without take-off, when the body reaches the ground
  or the knee folds flat (fall) or the vault turns back (``φ̇ = 0`` again: the 1-DOF conservative
  vault then rocks periodically for ever; no take-off).
* **unsupported** (rear foot only; state ``(x, y, ẋ, ẏ)``, (J4)): ends at full extension
  (→ flight), or when the body reaches the ground, which is where the rear foot's normal reaction
  ``P y / ℓ`` vanishes, or the knee folds flat (fall).
* **pivoting** (front foot only, after the rear leg straightened mid-vault): ends where ``C``
  falls to zero (→ flight) or at the ground (fall).
* **flight**: ballistic, in closed form, to the landing where the body reaches ``y = 0``.

The jump starts as a vault exactly when the initial-reaction test (corrected eq. 6.2,
:func:`geomotion.jumping.initial_front_reaction`) is positive. Each stance phase is integrated
with :func:`scipy.integrate.solve_ivp` (DOP853, ``rtol = 1e-10`` by default) and terminal events;
the right-hand sides and events are the closed-form phase equations of
:mod:`geomotion.jumping.dynamics`, evaluated on Python floats (the same operations, about 12×
cheaper per call than on 0-d arrays: :mod:`geomotion.jumping._scalar`). A foot that has lifted
never touches down again (the legs are massless and fold away freely).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.integrate import solve_ivp

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SolverError
from geomotion.jumping import dynamics as dyn
from geomotion.jumping._scalar import PhaseEquations
from geomotion.jumping.model import Jumper
from geomotion.jumping.regimes import (
    DEFAULT_AIMING_TOLERANCE,
    classify_jump,
    initial_front_reaction,
)
from geomotion.jumping.results import (
    PHASE_NAMES,
    IntArray,
    JumpReport,
    JumpResult,
    JumpTrajectory,
    Phase,
)
from geomotion.limits import check_size
from geomotion.validation import bounded_scalar

__all__ = ["jump_report", "simulate_jump"]

VAULTING, UNSUPPORTED, PIVOTING, FLIGHT = range(4)
"""Indices of :data:`~geomotion.jumping.results.PHASE_NAMES`."""

#: A phase may last at most this many falling time scales ``√((L₁ + L₂)/g)``.
_HORIZON = 200.0

#: The knee counts as folded flat where ``1 + cos α₂`` falls to this (``π − α₂ ≈ 1.4 mrad``);
#: the rear-leg force (J1) diverges there.
_FOLDED = 1e-6


# ---------------------------------------------------------------------- phase integration


@dataclass
class _Samples:
    """Trajectory pieces, one per phase, concatenated at the end."""

    t: list[FloatArray] = field(default_factory=list)
    position: list[FloatArray] = field(default_factory=list)
    velocity: list[FloatArray] = field(default_factory=list)
    phase: list[IntArray] = field(default_factory=list)
    front: list[FloatArray] = field(default_factory=list)
    rear: list[FloatArray] = field(default_factory=list)
    knee: list[FloatArray] = field(default_factory=list)
    spring: list[FloatArray] = field(default_factory=list)

    def add(self, phase: int, t: FloatArray, piece: _Piece) -> None:
        self.t.append(t)
        self.position.append(piece.position)
        self.velocity.append(piece.velocity)
        self.phase.append(np.full(t.shape, phase, dtype=np.int64))
        self.front.append(piece.front)
        self.rear.append(piece.rear)
        self.knee.append(piece.knee)
        self.spring.append(piece.spring)

    def trajectory(self, jumper: Jumper) -> JumpTrajectory:
        position = np.concatenate(self.position)
        velocity = np.concatenate(self.velocity)
        phase = np.concatenate(self.phase)
        down = np.isin(phase, (VAULTING, UNSUPPORTED))
        return JumpTrajectory(
            t=np.concatenate(self.t),
            position=position,
            velocity=velocity,
            phase=phase,
            front_reaction=np.concatenate(self.front),
            rear_reaction=np.concatenate(self.rear),
            knee_angle=np.concatenate(self.knee),
            spring_energy=np.concatenate(self.spring),
            energy=dyn.mechanical_energy(position, velocity, jumper, down),
        )


@dataclass(frozen=True)
class _Piece:
    """One phase's samples: body motion, foot reactions, knee angle and spring energy."""

    position: FloatArray
    velocity: FloatArray
    front: FloatArray
    rear: FloatArray
    knee: FloatArray
    spring: FloatArray


def _event(fun: Callable[[float, FloatArray], float], direction: float) -> Any:
    """``fun`` as a terminal :func:`~scipy.integrate.solve_ivp` event crossing in ``direction``."""

    def event(t: float, z: FloatArray) -> float:
        return fun(t, z)

    event.terminal = True  # type: ignore[attr-defined]
    event.direction = direction  # type: ignore[attr-defined]
    return event


@dataclass(frozen=True)
class _Settings:
    horizon: float
    max_step: float
    rtol: float
    samples: int


@dataclass(frozen=True)
class _PhaseRun:
    t_end: float
    y_end: FloatArray
    exit_event: str
    exit_residual: float
    sample_t: FloatArray
    sample_y: FloatArray  # shape (n, state)


def _run_phase(
    rhs: Callable[[float, FloatArray], Any],
    events: list[tuple[str, Any]],
    t0: float,
    y0: FloatArray,
    atol: FloatArray,
    settings: _Settings,
    name: str,
) -> _PhaseRun:
    horizon = settings.horizon
    # A trial stage that lands where the knee would fold through flat meets a huge force; the
    # step is rejected and retried, so overflow there is expected and silenced.
    with np.errstate(over="ignore", invalid="ignore"):
        sol = solve_ivp(
            rhs,
            (t0, t0 + horizon),
            y0,
            method="DOP853",
            rtol=settings.rtol,
            atol=atol,
            events=[fun for _, fun in events],
            dense_output=True,
            max_step=settings.max_step,
        )
    if sol.status == -1:
        raise SolverError(f"the {name} phase failed at t = {sol.t[-1]:.6g} s: {sol.message}")
    if sol.status == 0:
        raise SolverError(
            f"the {name} phase did not end within {horizon:.6g} s of t = {t0:.6g} s (no lift-off, "
            "extension or ground contact)"
        )
    fired = [(float(te[0]), i) for i, te in enumerate(sol.t_events) if len(te)]
    t_end, which = min(fired)
    y_end = np.array(sol.y_events[which][0], dtype=float)
    grid = np.linspace(t0, t_end, settings.samples)
    ys = np.asarray(sol.sol(grid), dtype=float).T
    ys[0], ys[-1] = y0, y_end
    if not (np.all(np.isfinite(ys)) and math.isfinite(t_end)):
        raise SolverError(f"the {name} phase produced a non-finite state before t = {t_end:.6g} s")
    name_, fun = events[which]
    return _PhaseRun(t_end, y_end, name_, float(fun(t_end, y_end)), grid, ys)


class _Equations:
    """Right-hand sides and terminal events of the three stance phases of one jumper."""

    def __init__(self, jumper: Jumper) -> None:
        self.jumper = jumper
        self.scalar = PhaseEquations(jumper)
        l1, l2, l3 = jumper.lengths
        self.l1l2, self.l3 = 2.0 * l1 * l2, l3
        self.lmax, self.lmin_sq = jumper.max_leg_length, (l1 - l2) ** 2
        self.spacing = jumper.foot_spacing
        # The vault starts at rest; a turning point (φ̇ back to zero, against the initial
        # acceleration) before any other event means periodic rocking on both feet.
        self.start_accel = float(dyn.vaulting_dynamics(jumper.initial_pivot_angle, 0.0, jumper)[0])
        turn = 1.0 if self.start_accel < 0.0 else -1.0
        self.events: dict[int, list[tuple[str, Any]]] = {
            VAULTING: [
                ("front_liftoff", _event(self.vault_compression, -1.0)),
                ("rear_extension", _event(self.vault_extension, 1.0)),
                ("ground_contact", _event(self.pivot_ground, -1.0)),
                ("knee_folded", _event(self.vault_folded, -1.0)),
                ("turning_point", _event(self.vault_turning, turn)),
            ],
            PIVOTING: [
                ("front_liftoff", _event(self.pivot_compression, -1.0)),
                ("ground_contact", _event(self.pivot_ground, -1.0)),
            ],
            UNSUPPORTED: [
                ("rear_extension", _event(self.free_extension, 1.0)),
                ("ground_contact", _event(self.free_ground, -1.0)),
                ("knee_folded", _event(self.free_folded, -1.0)),
            ],
        }
        self.rhs = {VAULTING: self.vault_rhs, PIVOTING: self.pivot_rhs, UNSUPPORTED: self.free_rhs}

    # right-hand sides: (φ, φ̇) on the front leg's circle, (x, y, ẋ, ẏ) on the rear foot
    def vault_rhs(self, t: float, z: FloatArray) -> list[float]:
        phi, rate = z.tolist()
        return [rate, self.scalar.vaulting(phi, rate)[0]]

    def pivot_rhs(self, t: float, z: FloatArray) -> list[float]:
        return [z[1], -self.jumper.gravity * math.cos(z[0]) / self.l3]

    def free_rhs(self, t: float, z: FloatArray) -> list[float]:
        x, y, vx, vy = z.tolist()
        ax, ay = self.scalar.unsupported(x, y)
        return [vx, vy, ax, ay]

    # events: C (J3), ℓ − (L₁ + L₂), y, 1 + cos α₂ − 10⁻⁶ and φ̇
    def vault_compression(self, t: float, z: FloatArray) -> float:
        phi, rate = z.tolist()
        return self.scalar.vaulting(phi, rate)[1]

    def pivot_compression(self, t: float, z: FloatArray) -> float:
        phi, rate = z.tolist()
        return self.scalar.pivoting(phi, rate)[1]

    def _vault_leg_sq(self, z: FloatArray) -> float:
        return (self.spacing + self.l3 * math.cos(z[0])) ** 2 + (self.l3 * math.sin(z[0])) ** 2

    def _folding(self, leg_sq: float) -> float:
        return (leg_sq - self.lmin_sq) / self.l1l2 - _FOLDED

    def vault_extension(self, t: float, z: FloatArray) -> float:
        return math.sqrt(self._vault_leg_sq(z)) - self.lmax

    def vault_folded(self, t: float, z: FloatArray) -> float:
        return self._folding(self._vault_leg_sq(z))

    def pivot_ground(self, t: float, z: FloatArray) -> float:
        return self.l3 * math.sin(z[0])

    def vault_turning(self, t: float, z: FloatArray) -> float:
        return float(z[1])

    def free_extension(self, t: float, z: FloatArray) -> float:
        return math.hypot(z[0], z[1]) - self.lmax

    def free_folded(self, t: float, z: FloatArray) -> float:
        return self._folding(z[0] * z[0] + z[1] * z[1])

    def free_ground(self, t: float, z: FloatArray) -> float:
        return float(z[1])


def _pivot_piece(phase: int, y: FloatArray, jumper: Jumper) -> _Piece:
    """Samples of a vaulting or pivoting phase from its ``(φ, φ̇)`` states, shape=(n, 2)."""
    phi, rate = y[:, 0], y[:, 1]
    pos = dyn.pivot_position(phi, jumper)
    vel = dyn.pivot_velocity(phi, rate, jumper)
    equations = dyn.vaulting_dynamics if phase == VAULTING else dyn.pivoting_dynamics
    front = dyn.front_reaction(phi, equations(phi, rate, jumper)[1])
    if phase == PIVOTING:
        return _Piece(pos, vel, front, np.zeros_like(pos), np.zeros(len(phi)), np.zeros(len(phi)))
    return _rear_foot_piece(pos, vel, front, jumper)


def _rear_foot_piece(pos: FloatArray, vel: FloatArray, front: FloatArray, jumper: Jumper) -> _Piece:
    """Samples of a phase with the rear foot down: its reaction, the knee and the spring."""
    ell = np.hypot(pos[:, 0], pos[:, 1])
    rear = dyn.rear_reaction(pos, jumper)
    knee, spring = dyn.knee_angle_from_length(ell, jumper), dyn.spring_energy(ell, jumper)
    return _Piece(pos, vel, front, rear, knee, spring)


@dataclass
class _Stance:
    """The stance phases of one jump, from release to take-off or failure."""

    samples: _Samples
    phases: list[Phase]
    t: float
    position: FloatArray
    velocity: FloatArray
    failure: str | None


def _stance(
    jumper: Jumper, phase: int, settings: _Settings, atol: dict[int, FloatArray]
) -> _Stance:
    """Integrate the stance phases from release until take-off, a fall or a turning point."""
    eqs = _Equations(jumper)
    if phase == VAULTING and eqs.start_accel == 0.0:
        raise SolverError(
            "the jumper starts in equilibrium on both feet (the spring exactly balances the "
            "weight about the front foot): it never moves"
        )
    out = _Stance(_Samples(), [], 0.0, jumper.initial_body_position, np.zeros(2), None)
    pivot = np.array([jumper.initial_pivot_angle, 0.0])
    while phase != FLIGHT:
        y0 = pivot if phase != UNSUPPORTED else np.concatenate([out.position, out.velocity])
        run = _run_phase(
            eqs.rhs[phase], eqs.events[phase], out.t, y0, atol[phase], settings, PHASE_NAMES[phase]
        )
        if phase == UNSUPPORTED:
            pos, vel = run.sample_y[:, :2], run.sample_y[:, 2:]
            piece = _rear_foot_piece(pos, vel, np.zeros_like(pos), jumper)
        else:
            piece = _pivot_piece(phase, run.sample_y, jumper)
        out.samples.add(phase, run.sample_t, piece)
        name = PHASE_NAMES[phase]
        out.phases.append(
            Phase(name, out.t, run.t_end, run.t_end - out.t, run.exit_event, run.exit_residual)
        )
        out.t, out.position = run.t_end, piece.position[-1].copy()
        out.velocity = piece.velocity[-1].copy()
        out.failure = _FAILURES.get(run.exit_event)
        if out.failure is not None:
            return out
        if phase == VAULTING and run.exit_event == "rear_extension":
            pivot = run.y_end.copy()
            holds = float(dyn.pivoting_dynamics(pivot[0], pivot[1], jumper)[1]) > 0.0
            phase = PIVOTING if holds else FLIGHT
        else:
            phase = UNSUPPORTED if phase == VAULTING else FLIGHT
    return out


#: How a stance phase's exit event ends the jump without take-off.
_FAILURES = {"ground_contact": "fall", "knee_folded": "fall", "turning_point": "no_takeoff"}

_FAILURE_WORDS = {
    "ground_contact": "the body touched the ground",
    "knee_folded": "the rear knee folded flat",
    "turning_point": "the vault stopped and turned back (the jumper rocks on its feet)",
}


def _flight(stance: _Stance, jumper: Jumper, samples: int) -> tuple[float, FloatArray, str]:
    """Add the ballistic arc to ``stance``'s samples; flight time (s), landing (m), message."""
    if stance.failure is not None:
        what = _FAILURE_WORDS[stance.phases[-1].exit_event]
        message = (
            f"no take-off: {what} {stance.t:.4g} s after release (the spring is too soft for "
            f"this start: ρ = {jumper.stiffness_ratio:.4g})"
        )
        return 0.0, stance.position.copy(), message
    g, position, velocity = jumper.gravity, stance.position, stance.velocity
    vy = float(velocity[1])
    flight_time = (vy + math.sqrt(vy * vy + 2.0 * g * float(position[1]))) / g
    tf = np.linspace(0.0, flight_time, samples)
    arc = position + np.outer(tf, velocity) - np.outer(0.5 * g * tf * tf, [0.0, 1.0])
    arc[-1, 1] = 0.0
    arc_v = velocity + np.outer(tf, [0.0, -g])
    zeros, flat = np.zeros_like(arc), np.zeros(samples)
    stance.samples.add(FLIGHT, stance.t + tf, _Piece(arc, arc_v, zeros, zeros, flat, flat))
    return (
        flight_time,
        arc[-1].copy(),
        f"took off after {' → '.join(p.name for p in stance.phases)}",
    )


def _apex(stance: _Stance, positions: FloatArray, g: float) -> FloatArray:
    """The highest sample, or the flight's closed-form apex where that is higher, m."""
    apex = positions[int(np.argmax(positions[:, 1]))].copy()
    position, velocity = stance.position, stance.velocity
    if stance.failure is None and velocity[1] > 0.0:
        rise = float(velocity[1]) / g
        flight_apex = position + velocity * rise - np.array([0.0, 0.5 * g * rise * rise])
        if flight_apex[1] >= apex[1]:
            apex = flight_apex
    return apex


# ---------------------------------------------------------------------- the jump


def simulate_jump(
    jumper: Jumper | None = None,
    *,
    front_leg: bool = True,
    rtol: float = 1e-10,
    samples_per_phase: int = 64,
    flight_samples: int = 64,
    aiming_tolerance: float = DEFAULT_AIMING_TOLERANCE,
) -> JumpResult:
    """Simulate one jump from release to landing (figs. 6.4–6.7).

    Each stance phase integrates (J2)–(J4) of :mod:`geomotion.jumping.dynamics`; the start is a
    vault exactly when the initial-reaction test (corrected eq. 6.2) is positive.

    Parameters
    ----------
    jumper : Jumper, optional
        Parameters and start; defaults to ``Jumper()`` (``α₁ = 60°``, ``ρ ≈ 6.2``).
    front_leg : bool
        ``False`` removes the front leg: the *hypothetical unsupported jump* of §6.5.1 from the
        same start, for comparison with a vault.
    rtol : float
        Relative tolerance of the integrator, in ``(0, 1e-6]``.
    samples_per_phase : int
        Trajectory samples per stance phase (>= 2), from the integrator's dense output.
    flight_samples : int
        Trajectory samples of the flight arc (>= 2).
    aiming_tolerance : float
        An unsupported jump within this of the aim angle is reported as ``"aiming"``, rad (>= 0).

    Returns
    -------
    JumpResult
        Outcomes (angles in rad, SI units), the stance phases and the sampled trajectory.

    Raises
    ------
    InvalidParameterError
        On a bad argument.
    SolverError
        If the integrator fails or a phase does not end within ``200 √((L₁ + L₂)/g)``.
    """
    jumper = _jumper(jumper)
    front_leg = _flag(front_leg, "front_leg")
    rtol_ = bounded_scalar(rtol, "rtol", 0.0, 1e-6, open_low=True)
    n_stance = _count(samples_per_phase, "samples_per_phase")
    n_flight = _count(flight_samples, "flight_samples")
    tol = bounded_scalar(aiming_tolerance, "aiming_tolerance", 0.0, math.pi, "rad")

    t_ref, lmax = jumper.time_scale, jumper.max_leg_length
    v_ref = math.sqrt(2.0 * jumper.spring_energy / jumper.mass)
    settings = _Settings(_HORIZON * t_ref, 0.25 * t_ref, rtol_, n_stance)
    pivot_atol = rtol_ * 1e-2 * np.array([1.0, v_ref / jumper.lengths[2]])
    free_atol = rtol_ * 1e-2 * np.array([lmax, lmax, v_ref, v_ref])
    atol = {VAULTING: pivot_atol, PIVOTING: pivot_atol, UNSUPPORTED: free_atol}

    reaction0 = initial_front_reaction(jumper)
    first = VAULTING if front_leg and reaction0 > 0.0 else UNSUPPORTED
    stance = _stance(jumper, first, settings, atol)
    flight_time, landing, message = _flight(stance, jumper, n_flight)
    trajectory = stance.samples.trajectory(jumper)
    apex = _apex(stance, trajectory.position, jumper.gravity)
    velocity = stance.velocity
    _check_finite(stance, flight_time, landing, apex)
    launch = math.atan2(float(velocity[1]), float(velocity[0]))
    speed = math.hypot(float(velocity[0]), float(velocity[1]))
    start = jumper.initial_body_position
    names = tuple(p.name for p in stance.phases)
    return JumpResult(
        jumper=jumper,
        front_leg=bool(front_leg),
        success=stance.failure is None,
        message=message,
        jump_type=classify_jump(
            names, launch, jumper.aim_angle, failure=stance.failure, aiming_tolerance=tol
        ),
        initial_front_reaction=reaction0,
        aim_angle=jumper.aim_angle,
        launch_angle=launch,
        takeoff_time=stance.t,
        takeoff_speed=speed,
        takeoff_velocity=velocity,
        takeoff_body_position=stance.position,
        initial_body_position=start,
        front_foot_position=jumper.front_foot_position,
        apex_height=float(apex[1]),
        apex_position=apex,
        distance=float(landing[0] - start[0]),
        landing_position=landing,
        flight_time=flight_time,
        spring_energy=jumper.spring_energy,
        takeoff_kinetic_energy=0.5 * jumper.mass * speed * speed,
        phases=tuple(stance.phases),
        trajectory=trajectory,
    )


def jump_report(jumper: Jumper | None = None, *, front_leg: bool = True) -> JumpReport:
    """One jump as ``geomotion jump`` reports it: :func:`simulate_jump` with default settings.

    Parameters
    ----------
    jumper : Jumper, optional
        Parameters and start (e.g. from :meth:`Jumper.from_options`); defaults to ``Jumper()``.
    front_leg : bool
        ``False`` for the hypothetical unsupported jump (front leg removed).

    Returns
    -------
    JumpReport
        The result with the jumper's mass, ``g`` and leg lengths (its ``to_dict()`` is the
        ``jump --json`` document, its ``summary()`` the command's text).
    """
    return JumpReport(simulate_jump(jumper, front_leg=front_leg))


#: trajectory samples per phase at most (``GEOMOTION_MAX_JUMP_SAMPLES`` raises it)
MAX_JUMP_SAMPLES = 1_000_000


def _count(value: Any, name: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < 2:
        raise InvalidParameterError(f"`{name}` must be an integer >= 2 (got {value!r})")
    return check_size(
        int(value),
        f"`{name}`",
        "JUMP_SAMPLES",
        MAX_JUMP_SAMPLES,
        "each sample holds about 200 bytes per phase of trajectory",
    )


def _jumper(value: Any) -> Jumper:
    """``value`` as a :class:`Jumper` (``None``: the default one)."""
    if value is None:
        return Jumper()
    if not isinstance(value, Jumper):
        raise InvalidParameterError(
            f"`jumper` must be a Jumper, e.g. Jumper.from_options(...) (got {type(value).__name__})"
        )
    return value


def _flag(value: Any, name: str) -> bool:
    if not isinstance(value, bool | np.bool_):
        raise InvalidParameterError(f"`{name}` must be True or False (got {value!r})")
    return bool(value)


def _check_finite(
    stance: _Stance, flight_time: float, landing: FloatArray, apex: FloatArray
) -> None:
    """A take-off state, flight or apex that is not finite is a failure, never a result."""
    values = np.concatenate(
        [stance.position, stance.velocity, landing, apex, [stance.t, flight_time]]
    )
    if not np.all(np.isfinite(values)):
        raise SolverError(
            "the jump produced non-finite numbers (the parameters are beyond what double "
            "precision can simulate)"
        )
