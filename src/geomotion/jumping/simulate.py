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
the right-hand sides are the closed-form, vectorised phase equations of
:mod:`geomotion.jumping.dynamics`. A foot that has lifted never touches down again (the legs are
massless and fold away freely).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.integrate import solve_ivp

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SolverError
from geomotion.jumping.dynamics import (
    front_reaction,
    knee_angle_from_length,
    mechanical_energy,
    pivot_position,
    pivot_velocity,
    pivoting_dynamics,
    rear_reaction,
    spring_energy,
    unsupported_acceleration,
    vaulting_dynamics,
)
from geomotion.jumping.model import Jumper
from geomotion.jumping.regimes import (
    DEFAULT_AIMING_TOLERANCE,
    classify_jump,
    initial_front_reaction,
)
from geomotion.validation import finite_scalar, positive_scalar

__all__ = [
    "PHASE_NAMES",
    "JumpResult",
    "JumpTrajectory",
    "Phase",
    "simulate_jump",
]

IntArray = NDArray[np.int64]

PHASE_NAMES = ("vaulting", "unsupported", "pivoting", "flight")
"""Phase names; :attr:`JumpTrajectory.phase` holds their indices."""

VAULTING, UNSUPPORTED, PIVOTING, FLIGHT = range(4)

#: A phase may last at most this many falling time scales ``√((L₁ + L₂)/g)``.
_HORIZON = 200.0

#: The knee counts as folded flat where ``1 + cos α₂`` falls to this (``π − α₂ ≈ 1.4 mrad``);
#: the rear-leg force (J1) diverges there.
_FOLDED = 1e-6


@dataclass(frozen=True)
class Phase:
    """One stance phase of a jump.

    Attributes
    ----------
    name : str
        One of ``"vaulting"``, ``"unsupported"``, ``"pivoting"``.
    start, end, duration : float
        s.
    exit_event : str
        ``"front_liftoff"`` (``C = 0``), ``"rear_extension"`` (``ℓ = L₁ + L₂``),
        ``"ground_contact"`` (body at ``y = 0``), ``"knee_folded"`` (``1 + cos α₂ = 10⁻⁶``) or
        ``"turning_point"`` (``φ̇ = 0``).
    exit_residual : float
        The exit condition evaluated at the recorded transition state: ``C`` in N, ``ℓ − (L₁ +
        L₂)`` in m, ``y`` in m, ``1 + cos α₂ − 10⁻⁶``, or ``φ̇`` in rad/s (zero up to the event
        locator's tolerance).
    """

    name: str
    start: float
    end: float
    duration: float
    exit_event: str
    exit_residual: float

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe document."""
        return {
            "name": self.name,
            "start": float(self.start),
            "end": float(self.end),
            "duration": float(self.duration),
            "exit_event": self.exit_event,
            "exit_residual": float(self.exit_residual),
        }


@dataclass(frozen=True)
class JumpTrajectory:
    """Sampled body motion and ground reactions through every phase, flight included.

    Transition instants appear twice (end of one phase, start of the next).

    Attributes
    ----------
    t : ndarray, shape=(n,)
        Time from release, s.
    position, velocity : ndarray, shape=(n, 2)
        Body position (rear foot's start at the origin) and velocity, m and m/s.
    phase : ndarray of int, shape=(n,)
        Index into :data:`PHASE_NAMES`.
    front_reaction, rear_reaction : ndarray, shape=(n, 2)
        Ground force on each foot, ``(friction, normal)``, N (zero once the foot has lifted).
    knee_angle : ndarray, shape=(n,)
        ``α₂``, rad (0 once the rear leg is straight).
    spring_energy, energy : ndarray, shape=(n,)
        Energy in the spring and the total ``½ m |v|² + m g y + V``, J.
    """

    t: FloatArray
    position: FloatArray
    velocity: FloatArray
    phase: IntArray
    front_reaction: FloatArray
    rear_reaction: FloatArray
    knee_angle: FloatArray
    spring_energy: FloatArray
    energy: FloatArray

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe document (arrays as nested lists, phases by name)."""
        out: dict[str, Any] = {
            name: np.asarray(getattr(self, name), dtype=float).tolist()
            for name in self.__dataclass_fields__
            if name != "phase"
        }
        out["phase"] = [PHASE_NAMES[int(i)] for i in self.phase]
        return out


@dataclass(frozen=True)
class JumpResult:
    """A simulated jump and its outcomes (§6.4–6.5).

    Attributes
    ----------
    jumper : Jumper
        Parameters and starting configuration used.
    front_leg : bool
        ``False`` for the hypothetical unsupported jump (front leg removed).
    success : bool
        ``False`` when the jumper did not take off (``jump_type`` ``"fall"`` or
        ``"no_takeoff"``); the take-off fields then describe the state where the simulation
        stopped (no flight: ``flight_time = 0``, landing there).
    message : str
    jump_type : str
        ``"vaulting"``, ``"unsupported"``, ``"aiming"``, ``"fall"`` or ``"no_takeoff"`` (see
        :mod:`geomotion.jumping.regimes`).
    initial_front_reaction : float
        The initial-reaction test, corrected eq. (6.2), N (> 0 predicts a vault; reported for the
        hypothetical jump too).
    aim_angle : float
        ``β``, direction of the spring's initial line of action (the aiming jump's launch), rad.
    launch_angle : float
        Direction of the take-off velocity above the horizontal, rad.
    takeoff_time : float
        Release to take-off (sum of the phase durations), s.
    takeoff_speed : float
        m/s.
    takeoff_velocity, takeoff_body_position : ndarray, shape=(2,)
        m/s and m.
    initial_body_position, front_foot_position : ndarray, shape=(2,)
        m (the rear foot is the origin).
    apex_height : float
        Highest body height above the ground over the jump, m (the flight's closed-form apex, or
        the highest trajectory sample if the body was higher before take-off).
    apex_position : ndarray, shape=(2,)
        Where it is reached, m.
    distance : float
        Horizontal distance from the body's start to where it lands (reaches ``y = 0``), m.
    landing_position : ndarray, shape=(2,)
        m.
    flight_time : float
        Take-off to landing, s.
    spring_energy : float
        Energy stored in the spring at release, ``½ k α₂₀²``, J.
    takeoff_kinetic_energy : float
        J.
    phases : tuple of Phase
        Stance phases in order (flight excluded); durations sum to ``takeoff_time``.
    trajectory : JumpTrajectory
    """

    jumper: Jumper
    front_leg: bool
    success: bool
    message: str
    jump_type: str
    initial_front_reaction: float
    aim_angle: float
    launch_angle: float
    takeoff_time: float
    takeoff_speed: float
    takeoff_velocity: FloatArray
    takeoff_body_position: FloatArray
    initial_body_position: FloatArray
    front_foot_position: FloatArray
    apex_height: float
    apex_position: FloatArray
    distance: float
    landing_position: FloatArray
    flight_time: float
    spring_energy: float
    takeoff_kinetic_energy: float
    phases: tuple[Phase, ...]
    trajectory: JumpTrajectory

    @property
    def launch_angle_deg(self) -> float:
        """Launch angle in degrees."""
        return math.degrees(self.launch_angle)

    @property
    def aim_angle_deg(self) -> float:
        """Aim angle in degrees."""
        return math.degrees(self.aim_angle)

    @property
    def phase_sequence(self) -> tuple[str, ...]:
        """Names of the stance phases in order."""
        return tuple(p.name for p in self.phases)

    def to_dict(self, *, include_trajectory: bool = True) -> dict[str, Any]:
        """JSON-safe document: scalars as floats, vectors as lists, the jumper nested.

        Parameters
        ----------
        include_trajectory : bool
            Include the sampled :class:`JumpTrajectory` (default) or leave it out.

        Returns
        -------
        dict
        """
        out: dict[str, Any] = {"jumper": self.jumper.to_dict()}
        for name in self.__dataclass_fields__:
            value = getattr(self, name)
            if name in ("jumper", "trajectory", "phases"):
                continue
            if isinstance(value, bool | str):
                out[name] = value
            elif isinstance(value, np.ndarray):
                out[name] = value.astype(float).tolist()
            else:
                out[name] = float(value)
        out["launch_angle_deg"] = self.launch_angle_deg
        out["aim_angle_deg"] = self.aim_angle_deg
        out["phases"] = [p.to_dict() for p in self.phases]
        if include_trajectory:
            out["trajectory"] = self.trajectory.to_dict()
        return out


# ---------------------------------------------------------------------- phase integration


@dataclass
class _Samples:
    t: list[FloatArray]
    position: list[FloatArray]
    velocity: list[FloatArray]
    phase: list[IntArray]
    front: list[FloatArray]
    rear: list[FloatArray]
    knee: list[FloatArray]
    spring: list[FloatArray]

    def add(
        self,
        phase: int,
        t: FloatArray,
        position: FloatArray,
        velocity: FloatArray,
        front: FloatArray,
        rear: FloatArray,
        knee: FloatArray,
        spring: FloatArray,
    ) -> None:
        self.t.append(t)
        self.position.append(position)
        self.velocity.append(velocity)
        self.phase.append(np.full(t.shape, phase, dtype=np.int64))
        self.front.append(front)
        self.rear.append(rear)
        self.knee.append(knee)
        self.spring.append(spring)


def _event(fun: Callable[[float, FloatArray], float], direction: float) -> Any:
    fun.terminal = True  # type: ignore[attr-defined]
    fun.direction = direction  # type: ignore[attr-defined]
    return fun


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

    Raises
    ------
    InvalidParameterError
        On a bad argument.
    SolverError
        If the integrator fails or a phase does not end within ``200 √((L₁ + L₂)/g)``.
    """
    jumper = Jumper() if jumper is None else jumper
    if not isinstance(jumper, Jumper):
        raise InvalidParameterError(f"`jumper` must be a Jumper (got {type(jumper).__name__})")
    rtol_ = positive_scalar(rtol, "rtol")
    if rtol_ > 1e-6:
        raise InvalidParameterError(f"`rtol` must be in (0, 1e-6] (got {rtol_:g})")
    n_stance = _count(samples_per_phase, "samples_per_phase")
    n_flight = _count(flight_samples, "flight_samples")
    tol = finite_scalar(aiming_tolerance, "aiming_tolerance")
    if tol < 0.0:
        raise InvalidParameterError(f"`aiming_tolerance` must be >= 0 rad (got {tol:g})")

    m, g = jumper.mass, jumper.gravity
    l3 = jumper.lengths[2]
    lmax = jumper.max_leg_length
    spacing = jumper.foot_spacing
    t_ref = jumper.time_scale
    v_ref = math.sqrt(2.0 * jumper.spring_energy / m)
    settings = _Settings(_HORIZON * t_ref, 0.25 * t_ref, rtol_, n_stance)
    pivot_atol = rtol_ * 1e-2 * np.array([1.0, v_ref / l3])
    free_atol = rtol_ * 1e-2 * np.array([lmax, lmax, v_ref, v_ref])

    def vault_rhs(t: float, z: FloatArray) -> list[float]:
        accel, _ = vaulting_dynamics(z[0], z[1], jumper)
        return [z[1], float(accel)]

    def pivot_rhs(t: float, z: FloatArray) -> list[float]:
        return [z[1], -g * math.cos(z[0]) / l3]

    def free_rhs(t: float, z: FloatArray) -> list[float]:
        a = unsupported_acceleration(z[:2], jumper)
        return [z[2], z[3], float(a[0]), float(a[1])]

    l1, l2, _ = jumper.lengths
    lmin_sq = (l1 - l2) ** 2

    def vault_compression(t: float, z: FloatArray) -> float:
        return float(vaulting_dynamics(z[0], z[1], jumper)[1])

    def pivot_compression(t: float, z: FloatArray) -> float:
        return float(pivoting_dynamics(z[0], z[1], jumper)[1])

    def vault_leg_sq(z: FloatArray) -> float:
        return (spacing + l3 * math.cos(z[0])) ** 2 + (l3 * math.sin(z[0])) ** 2

    def vault_extension(t: float, z: FloatArray) -> float:
        return math.sqrt(vault_leg_sq(z)) - lmax

    def vault_folded(t: float, z: FloatArray) -> float:
        return (vault_leg_sq(z) - lmin_sq) / (2.0 * l1 * l2) - _FOLDED

    def pivot_ground(t: float, z: FloatArray) -> float:
        return l3 * math.sin(z[0])

    def vault_turning(t: float, z: FloatArray) -> float:
        return float(z[1])

    def free_extension(t: float, z: FloatArray) -> float:
        return math.hypot(z[0], z[1]) - lmax

    def free_folded(t: float, z: FloatArray) -> float:
        return (z[0] * z[0] + z[1] * z[1] - lmin_sq) / (2.0 * l1 * l2) - _FOLDED

    def free_ground(t: float, z: FloatArray) -> float:
        return float(z[1])

    # The vault starts at rest; a turning point (φ̇ back to zero, against the initial
    # acceleration) before any other event means periodic rocking on both feet.
    start_accel = float(vaulting_dynamics(jumper.initial_pivot_angle, 0.0, jumper)[0])
    vault_events = [
        ("front_liftoff", _event(vault_compression, -1.0)),
        ("rear_extension", _event(vault_extension, 1.0)),
        ("ground_contact", _event(pivot_ground, -1.0)),
        ("knee_folded", _event(vault_folded, -1.0)),
        ("turning_point", _event(vault_turning, 1.0 if start_accel < 0.0 else -1.0)),
    ]
    pivot_events = [
        ("front_liftoff", _event(pivot_compression, -1.0)),
        ("ground_contact", _event(pivot_ground, -1.0)),
    ]
    free_events = [
        ("rear_extension", _event(free_extension, 1.0)),
        ("ground_contact", _event(free_ground, -1.0)),
        ("knee_folded", _event(free_folded, -1.0)),
    ]

    reaction0 = initial_front_reaction(jumper)
    samples = _Samples([], [], [], [], [], [], [], [])
    phases: list[Phase] = []
    t = 0.0
    position = jumper.initial_body_position
    velocity = np.zeros(2)
    phase = VAULTING if front_leg and reaction0 > 0.0 else UNSUPPORTED
    pivot = np.array([jumper.initial_pivot_angle, 0.0])
    failure: str | None = None
    if phase == VAULTING and start_accel == 0.0:
        raise SolverError(
            "the jumper starts in equilibrium on both feet (the spring exactly balances the "
            "weight about the front foot): it never moves"
        )
    while phase != FLIGHT:
        if phase in (VAULTING, PIVOTING):
            run = _run_phase(
                vault_rhs if phase == VAULTING else pivot_rhs,
                vault_events if phase == VAULTING else pivot_events,
                t,
                pivot,
                pivot_atol,
                settings,
                PHASE_NAMES[phase],
            )
            phi, rate = run.sample_y[:, 0], run.sample_y[:, 1]
            pos = pivot_position(phi, jumper)
            vel = pivot_velocity(phi, rate, jumper)
            dynamics = vaulting_dynamics if phase == VAULTING else pivoting_dynamics
            compression = dynamics(phi, rate, jumper)[1]
            front = front_reaction(phi, compression)
            if phase == VAULTING:
                rear = rear_reaction(pos, jumper)
                ell = np.hypot(pos[:, 0], pos[:, 1])
                knee, spring = knee_angle_from_length(ell, jumper), spring_energy(ell, jumper)
            else:
                rear, knee, spring = np.zeros_like(pos), np.zeros(len(phi)), np.zeros(len(phi))
        else:
            y0 = np.concatenate([position, velocity])
            run = _run_phase(free_rhs, free_events, t, y0, free_atol, settings, "unsupported")
            pos, vel = run.sample_y[:, :2], run.sample_y[:, 2:]
            ell = np.hypot(pos[:, 0], pos[:, 1])
            front = np.zeros_like(pos)
            rear = rear_reaction(pos, jumper)
            knee, spring = knee_angle_from_length(ell, jumper), spring_energy(ell, jumper)
        samples.add(phase, run.sample_t, pos, vel, front, rear, knee, spring)
        phases.append(
            Phase(
                PHASE_NAMES[phase], t, run.t_end, run.t_end - t, run.exit_event, run.exit_residual
            )
        )
        t, position, velocity = run.t_end, pos[-1].copy(), vel[-1].copy()
        if run.exit_event in ("ground_contact", "knee_folded"):
            failure = "fall"
            break
        if run.exit_event == "turning_point":
            failure = "no_takeoff"
            break
        if phase == VAULTING and run.exit_event == "rear_extension":
            pivot = run.y_end.copy()
            holds = float(pivoting_dynamics(pivot[0], pivot[1], jumper)[1]) > 0.0
            phase = PIVOTING if holds else FLIGHT
        elif phase == VAULTING:
            phase = UNSUPPORTED
        else:
            phase = FLIGHT

    launch = math.atan2(float(velocity[1]), float(velocity[0]))
    speed = math.hypot(float(velocity[0]), float(velocity[1]))
    if failure is not None:
        flight_time = 0.0
        landing = position.copy()
        what = {
            "ground_contact": "the body touched the ground",
            "knee_folded": "the rear knee folded flat",
            "turning_point": "the vault stopped and turned back (the jumper rocks on its feet)",
        }[phases[-1].exit_event]
        message = (
            f"no take-off: {what} {t:.4g} s after release (the spring is too soft for this "
            f"start: ρ = {jumper.stiffness_ratio:.4g})"
        )
    else:
        vy = float(velocity[1])
        flight_time = (vy + math.sqrt(vy * vy + 2.0 * g * float(position[1]))) / g
        tf = np.linspace(0.0, flight_time, n_flight)
        arc = position + np.outer(tf, velocity) - np.outer(0.5 * g * tf * tf, [0.0, 1.0])
        arc[-1, 1] = 0.0
        arc_v = velocity + np.outer(tf, [0.0, -g])
        zeros = np.zeros_like(arc)
        flat = np.zeros(n_flight)
        samples.add(FLIGHT, t + tf, arc, arc_v, zeros, zeros, flat, flat)
        landing = arc[-1].copy()
        message = f"took off after {' → '.join(p.name for p in phases)}"

    traj_pos = np.concatenate(samples.position)
    traj_vel = np.concatenate(samples.velocity)
    traj_phase = np.concatenate(samples.phase)
    down = np.isin(traj_phase, (VAULTING, UNSUPPORTED))
    trajectory = JumpTrajectory(
        t=np.concatenate(samples.t),
        position=traj_pos,
        velocity=traj_vel,
        phase=traj_phase,
        front_reaction=np.concatenate(samples.front),
        rear_reaction=np.concatenate(samples.rear),
        knee_angle=np.concatenate(samples.knee),
        spring_energy=np.concatenate(samples.spring),
        energy=mechanical_energy(traj_pos, traj_vel, jumper, down),
    )
    # highest sample, or the flight's closed-form apex where that is higher
    apex = traj_pos[int(np.argmax(traj_pos[:, 1]))].copy()
    if failure is None and velocity[1] > 0.0:
        rise = float(velocity[1]) / g
        flight_apex = position + velocity * rise - np.array([0.0, 0.5 * g * rise * rise])
        if flight_apex[1] >= apex[1]:
            apex = flight_apex
    start = jumper.initial_body_position
    names = tuple(p.name for p in phases)
    return JumpResult(
        jumper=jumper,
        front_leg=bool(front_leg),
        success=failure is None,
        message=message,
        jump_type=classify_jump(
            names, launch, jumper.aim_angle, failure=failure, aiming_tolerance=tol
        ),
        initial_front_reaction=reaction0,
        aim_angle=jumper.aim_angle,
        launch_angle=launch,
        takeoff_time=t,
        takeoff_speed=speed,
        takeoff_velocity=velocity,
        takeoff_body_position=position,
        initial_body_position=start,
        front_foot_position=jumper.front_foot_position,
        apex_height=float(apex[1]),
        apex_position=apex,
        distance=float(landing[0] - start[0]),
        landing_position=landing,
        flight_time=flight_time,
        spring_energy=jumper.spring_energy,
        takeoff_kinetic_energy=0.5 * m * speed * speed,
        phases=tuple(phases),
        trajectory=trajectory,
    )


def _count(value: Any, name: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < 2:
        raise InvalidParameterError(f"`{name}` must be an integer >= 2 (got {value!r})")
    return int(value)
