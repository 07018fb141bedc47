"""PD tracking of a planned trajectory by the full forward dynamics (dissertation §3.4.3).

The hardware demonstration of §3.4 discretises each planned trajectory into 384 joint-angle
commands over ``T = 0.42`` s and lets the Minitaur's motors follow them with a joint PD law,
``K_P = 0.9``, ``K_D = 0.025``, without torque feed-forward. This module simulates that
experiment.

Command stream
--------------
``N`` commands are sampled from the plan at ``t_k = t_0 + k h``, ``h = T/(N−1)``,
``k = 0 … N−1`` (both endpoints included), and each is held (zero-order hold) on
``[t_k, t_{k+1})``. The last command (the goal) becomes active at ``T`` and is held for the
optional settle time. A sample-and-hold reference lags the plan by ``h/2`` on average.

Velocity command
----------------
``'difference'`` (default)
    ``q̇_cmd,k = (q_cmd,k − q_cmd,k−1)/h`` and ``q̇_cmd,0 = 0``: the backward difference of
    consecutive commands, the only velocity a controller that receives angle commands alone can
    form (it approximates the plan's velocity at ``t_k − h/2``).
``'planned'``
    the plan's own velocity ``q̇(t_k)``, held like the angle command.
``'zero'``
    ``q̇_cmd = 0``: the derivative term only damps.

During the settle time the command is a fixed set point and ``q̇_cmd = 0`` in every mode.

Plant
-----
``M(q) q̈ = Bᵀu − b q̇ − c tanh(q̇/ε) − C(q, q̇) q̇`` with ``u = K_P (q_cmd − q) + K_D (q̇_cmd − q̇)``
(actuator effort, e.g. motor torque), viscous friction ``b`` and Coulomb friction ``c`` smoothed
by ``tanh`` with width ``ε`` (``c·tanh(1) ≈ 0.76 c`` at ``|q̇| = ε``). The state is integrated
with :func:`scipy.integrate.solve_ivp` (DOP853 or Radau, ``rtol = 1e-9``, ``atol = 1e-11``)
one hold interval at a time, since the command jumps at every ``t_k``; ``∫‖u‖² dt`` is an extra
state of the same integration, so it is exact to the integrator's tolerance despite the jumps.

What separates the achieved effort from the plan's
--------------------------------------------------
Without feed-forward the effort starts at ``u = 0`` where a start–stop plan's jumps to
``M q̈(0)``; the proportional term sees the sawtooth ``q(t) − q(t_k) ≈ q̇ (t − t_k)`` of the
hold, adding about ``K_P² h²/12 ∫‖q̇‖² dt`` to ``∫‖u‖² dt``. So the achieved ``∫‖u‖² dt`` tends to
the plan's only when the loop is fast compared with the motion (``K/M ≫ 1/T``) yet slow compared
with the command rate (``K_P h T ≪ M``); tests/test_tracking.py shows both regimes.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, NotPositiveDefiniteError, SolverError
from geomotion.geometry.christoffel import quadratic_christoffel
from geomotion.mechanics import FixedBaseSystem
from geomotion.planning._arguments import (
    check_tracking_samples,
    count_argument,
    require_finite_result,
    tracking_settings,
)
from geomotion.planning.optimal import PlanResult, plan
from geomotion.planning.tracking_result import TrackedPlan, TrackingResult
from geomotion.systems import as_mechanism
from geomotion.trajectory import AnyTrajectory, PiecewiseTrajectory, Trajectory

__all__ = [
    "DEFAULT_COMMANDS",
    "DEFAULT_KD",
    "DEFAULT_KP",
    "VELOCITY_COMMANDS",
    "COMMANDS_LIMIT",
    "TRACKING_SAMPLES_LIMIT",
    "TrackingResult",
    "TrackedPlan",
    "simulate_tracking",
    "plan_and_track",
]


DEFAULT_COMMANDS = 384
"""Number of joint-angle commands per trajectory in §3.4.3."""
DEFAULT_KP = 0.9
"""Proportional gain of §3.4.3, N·m/rad."""
DEFAULT_KD = 0.025
"""Derivative gain of §3.4.3, N·m·s/rad."""
VELOCITY_COMMANDS = ("difference", "planned", "zero")
"""How the velocity command of the derivative term is formed."""
COMMANDS_LIMIT = 5000
"""Most angle commands (``GEOMOTION_MAX_COMMANDS``): each hold interval is one integration of
the forward dynamics, about 7 ms for the Minitaur, so 5000 commands take about 35 s."""
TRACKING_SAMPLES_LIMIT = 200_000
"""Most output samples of a tracking run, settle time included
(``GEOMOTION_MAX_TRACKING_SAMPLES``): each is a state of ``2n + 1`` numbers and an effort."""

_RTOL = 1e-9
_ATOL = 1e-11
_METHODS = ("DOP853", "Radau")


# --- validation ----------------------------------------------------------------------------


# --- simulation ----------------------------------------------------------------------------


class _Diverged(Exception):
    """The state became non-finite inside the integrator."""


def _plant(
    system: FixedBaseSystem,
    kp: FloatArray,
    kd: FloatArray,
    viscous: FloatArray,
    coulomb: FloatArray,
    smoothing: float,
) -> Callable[[float, FloatArray, FloatArray, FloatArray], FloatArray]:
    """Right-hand side of ``y = (q, q̇, ∫‖u‖²)`` for a held command ``(q_cmd, q̇_cmd)``."""
    n = system.dim
    has_friction = bool(np.any(viscous > 0) or np.any(coulomb > 0))
    has_coulomb = bool(np.any(coulomb > 0))
    joint_torques = system.direct_joint_torques  # B = I: τ = u
    import scipy.linalg  # here, not at import: `geomotion plan` needs no SciPy to start

    # LAPACK's Cholesky factor and solve, called directly: the routines cho_factor / cho_solve
    # call (bit for bit the same), without their per-call argument handling (~13 µs a step).
    potrf, potrs = scipy.linalg.get_lapack_funcs(("potrf", "potrs"), (np.zeros((n, n)),))

    def rhs(_t: float, y: FloatArray, qc: FloatArray, vc: FloatArray) -> FloatArray:
        q = y[:n]
        v = y[n : 2 * n]
        if not np.isfinite(y[: 2 * n]).all():
            raise _Diverged
        u = kp * (qc - q) + kd * (vc - v)
        drive = u if joint_torques else system.actuator(q).T @ u
        force = drive - quadratic_christoffel(system.metric_derivative(q), v)
        if has_friction:
            force = force - viscous * v
            if has_coulomb:
                force = force - coulomb * np.tanh(v / smoothing)
        factor, info = potrf(system.metric(q), lower=True, clean=False)
        if info > 0:
            raise NotPositiveDefiniteError(
                f"the mass matrix of {system.name} is not positive definite at "
                f"q = {np.array2string(q, precision=4)}: the tracked motion left the region "
                "where the model is valid"
            )
        qdd, _ = potrs(factor, force, lower=True)
        out = np.empty(2 * n + 1)
        out[:n] = v
        out[n : 2 * n] = qdd
        out[2 * n] = float(u @ u)
        return out

    return rhs


def _where(system: FixedBaseSystem, t: FloatArray, y: FloatArray) -> str:
    """Where an integration stopped: time, configuration and the smallest eigenvalue of M."""
    if t.size == 0:
        return "its start"
    q = y[: system.dim, -1]
    text = f"t = {float(t[-1]):.6g} s, q = {np.array2string(q, precision=4)}"
    if np.all(np.isfinite(q)):
        smallest = float(np.linalg.eigvalsh(system.metric(q))[0])
        text += f", smallest eigenvalue of M(q) {smallest:.3g}"
    return text


def _integrate(
    system: FixedBaseSystem,
    rhs: Callable[[float, FloatArray, FloatArray, FloatArray], FloatArray],
    y0: FloatArray,
    times: FloatArray,
    qc: FloatArray,
    vc: FloatArray,
    method: str,
    first_step: float,
    what: str,
) -> FloatArray:
    """States at ``times`` (``times[0]`` is the start), ``shape=(len(times), 2n+1)``."""
    span = float(times[-1] - times[0])
    # First try: a first step of ``first_step`` (one command interval: the dynamics are slow
    # on that scale); on a failure (a trial stage far off the solution can leave the valid
    # region) retry with bounded steps before giving up.
    attempts = (
        {"first_step": min(first_step, span)},
        {"first_step": min(first_step, span) / 64, "max_step": span / 64},
    )
    for attempt, options in enumerate(attempts):
        try:
            with np.errstate(over="ignore", invalid="ignore"):
                from scipy.integrate import solve_ivp  # on first use (light import)

                sol = solve_ivp(
                    rhs,
                    (float(times[0]), float(times[-1])),
                    y0,
                    method=method,
                    t_eval=times,
                    args=(qc, vc),
                    rtol=_RTOL,
                    atol=_ATOL,
                    **options,
                )
        except _Diverged:
            if attempt + 1 < len(attempts):
                continue
            raise SolverError(
                f"the tracking simulation diverged (non-finite state) {what}"
            ) from None
        except NotPositiveDefiniteError:
            if attempt + 1 < len(attempts):
                continue
            raise
        if sol.status == 0 and sol.y.shape[1] == times.size:
            break
        if attempt + 1 == len(attempts):
            raise SolverError(
                f"the tracking integration failed {what}: {sol.message} "
                f"(last sample before the failure: {_where(system, sol.t, sol.y)})"
            )
    return np.asarray(sol.y.T, dtype=float)


def _plan_effort(system: FixedBaseSystem, traj: AnyTrajectory, times: FloatArray) -> FloatArray:
    q, qd, qdd = traj.evaluate(times)
    return np.asarray(system.actuator_effort(q, qd, qdd), dtype=float)


def _planned_torque_squared(system: FixedBaseSystem, traj: AnyTrajectory, points: int = 6) -> float:
    nodes, weights = traj.quadrature(points)
    effort = _plan_effort(system, traj, nodes)
    return float(weights @ np.sum(effort**2, axis=-1))


def simulate_tracking(
    system: FixedBaseSystem,
    trajectory: PlanResult | Trajectory | PiecewiseTrajectory,
    *,
    commands: int = DEFAULT_COMMANDS,
    kp: ArrayLike = DEFAULT_KP,
    kd: ArrayLike = DEFAULT_KD,
    viscous_friction: ArrayLike = 0.0,
    coulomb_friction: ArrayLike = 0.0,
    friction_smoothing: float = 1e-3,
    velocity_command: Literal["difference", "planned", "zero"] = "difference",
    settle_time: float = 0.0,
    samples_per_command: int = 4,
    method: Literal["DOP853", "Radau"] = "DOP853",
    label: str | None = None,
) -> TrackingResult:
    """Simulate joint PD tracking of a trajectory's sampled angle commands (§3.4.3).

    Parameters
    ----------
    system : FixedBaseSystem or str
        The plant (its full forward dynamics ``M q̈ + C q̇ = Bᵀu − friction``), or its name.
    trajectory : PlanResult or Trajectory or PiecewiseTrajectory
        What is tracked; a plan's ``.trajectory`` is used and its ``.cost`` is the label.
        The simulation starts at the trajectory's initial ``q, q̇``.
    commands : int
        Number ``N ≥ 2`` of angle commands, sampled at ``t_0 + k T/(N−1)`` and held; at most
        :data:`COMMANDS_LIMIT` (``GEOMOTION_MAX_COMMANDS``).
    kp : float or array_like, shape=(n,)
        Proportional gain(s) ≥ 0, effort per joint unit (N·m/rad for motors on revolute joints).
    kd : float or array_like, shape=(n,)
        Derivative gain(s) ≥ 0, effort·s per joint unit (N·m·s/rad).
    viscous_friction : float or array_like, shape=(n,)
        Joint viscous friction ``b ≥ 0`` (N·m·s/rad), generalised force ``−b q̇``.
    coulomb_friction : float or array_like, shape=(n,)
        Joint Coulomb friction ``c ≥ 0`` (N·m), generalised force ``−c tanh(q̇/ε)``.
    friction_smoothing : float
        ``ε > 0`` of the Coulomb term, joint units per s (rad/s). Below ``|q̇| ≈ ε`` the Coulomb
        term acts as a stiff viscous term ``c/ε``; consider ``method='Radau'`` when ``c/ε`` is
        large compared with the inertia divided by the command interval.
    velocity_command : {'difference', 'planned', 'zero'}
        Velocity reference of the derivative term (see the module notes); default: the backward
        difference of consecutive angle commands.
    settle_time : float
        Extra time ≥ 0 after T with the final command held (``q̇_cmd = 0``), s.
    samples_per_command : int
        Output samples ``≥ 1`` per hold interval (the settle time is sampled at the same rate).
    method : {'DOP853', 'Radau'}
        :func:`scipy.integrate.solve_ivp` method (``rtol = 1e-9``, ``atol = 1e-11``).
    label : str, optional
        Name of the run; default the plan's cost, or ``'trajectory'``.

    Returns
    -------
    TrackingResult

    Raises
    ------
    InvalidParameterError
        A bad argument (the message names it).
    NotPositiveDefiniteError
        The simulated state reached a configuration where ``M(q)`` is not SPD.
    SolverError
        The integration failed or diverged.
    """
    started = time.perf_counter()
    system, traj, name = _tracked(system, trajectory, label)
    n = system.dim
    count, per = (
        count_argument(commands, "commands", 2),
        count_argument(samples_per_command, "samples_per_command", 1),
    )
    gain_p, gain_d, viscous, coulomb, smoothing, settle = tracking_settings(
        n, kp, kd, viscous_friction, coulomb_friction, friction_smoothing, settle_time
    )
    check_tracking_samples(
        float(traj.duration), count, per, settle, (COMMANDS_LIMIT, TRACKING_SAMPLES_LIMIT)
    )
    for word, what, choices in (
        (velocity_command, "velocity_command", VELOCITY_COMMANDS),
        (method, "method", _METHODS),
    ):
        if not isinstance(word, str) or word not in choices:
            raise InvalidParameterError(f"{what} must be one of {', '.join(choices)}; got {word!r}")

    t_cmd, q_cmd, v_cmd = _command_stream(traj, count, velocity_command)
    rhs = _plant(system, gain_p, gain_d, viscous, coulomb, smoothing)
    t, states, qc, vc, energy_at_t = _run(
        system, rhs, traj, t_cmd, q_cmd, v_cmd, per, settle, method
    )
    q = states[:, :n]
    qd = states[:, n : 2 * n]
    u = gain_p * (qc - q) + gain_d * (vc - qd)
    parameters = _parameter_record(
        traj, count, (gain_p, gain_d, viscous, coulomb), smoothing, velocity_command
    )
    parameters.update(settle_time=settle, samples_per_command=per, method=method)
    parameters.update(rtol=_RTOL, atol=_ATOL)
    result = TrackingResult(
        system=system.name,
        label=name,
        duration=float(traj.duration),
        t=t,
        q=q,
        qdot=qd,
        q_command=qc,
        qdot_command=vc,
        u=u,
        torque_squared=energy_at_t,
        torque_squared_total=float(states[-1, 2 * n]),
        final_error=q_cmd[-1] - q[-1],
        parameters=parameters,
        elapsed_s=time.perf_counter() - started,
        coordinate_names=tuple(system.coordinate_names),
        coordinate_units=tuple(system.coordinate_units),
        effort_label=system.effort_label,
        effort_units=tuple(system.effort_units or ()),
        **_errors(system, traj, t, q, u),
    )
    return require_finite_result(result, f"the tracking simulation of {system.name}")


def _parameter_record(
    traj: AnyTrajectory,
    count: int,
    gains: tuple[FloatArray, FloatArray, FloatArray, FloatArray],
    smoothing: float,
    velocity_command: str,
) -> dict[str, Any]:
    """The settings of a run, in the order of :attr:`TrackingResult.parameters`."""
    gain_p, gain_d, viscous, coulomb = gains
    return {
        "commands": count,
        "command_interval": float(traj.duration) / (count - 1),
        "kp": gain_p.tolist(),
        "kd": gain_d.tolist(),
        "viscous_friction": viscous.tolist(),
        "coulomb_friction": coulomb.tolist(),
        "friction_smoothing": smoothing,
        "velocity_command": velocity_command,
    }


def _tracked(
    system: FixedBaseSystem,
    trajectory: PlanResult | Trajectory | PiecewiseTrajectory,
    label: str | None,
) -> tuple[FixedBaseSystem, AnyTrajectory, str]:
    """The system, the trajectory to track and the run's name, checked against ``system``."""
    system = as_mechanism(system)
    if isinstance(trajectory, PlanResult):
        traj: AnyTrajectory = trajectory.trajectory
        name = trajectory.cost if label is None else label
    elif isinstance(trajectory, Trajectory | PiecewiseTrajectory):
        traj = trajectory
        name = "trajectory" if label is None else label
    else:
        raise InvalidParameterError(
            "trajectory must be a PlanResult, Trajectory or PiecewiseTrajectory, got "
            f"{type(trajectory).__name__}"
        )
    if not isinstance(name, str):
        raise InvalidParameterError(f"label must be a string, got {name!r}")
    if traj.dim != system.dim:
        raise InvalidParameterError(
            f"trajectory has {traj.dim} coordinates but system {system.name!r} has {system.dim}"
        )
    return system, traj, name


def _command_stream(
    traj: AnyTrajectory, count: int, velocity_command: str
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Command times ``shape=(N,)``, held angle and velocity commands ``shape=(N, n)``."""
    t0 = float(traj.t[0])
    duration = float(traj.duration)
    h = duration / (count - 1)
    t_cmd: FloatArray = np.asarray(t0 + h * np.arange(count), dtype=np.float64)
    t_cmd[-1] = t0 + duration
    q_cmd, qd_plan, _ = traj.evaluate(t_cmd)
    if velocity_command == "difference":
        v_cmd = np.zeros_like(q_cmd)
        v_cmd[1:] = np.diff(q_cmd, axis=0) / h
    elif velocity_command == "planned":
        v_cmd = np.array(qd_plan, dtype=float)
    else:
        v_cmd = np.zeros_like(q_cmd)
    return t_cmd, q_cmd, v_cmd


def _run(
    system: FixedBaseSystem,
    rhs: Callable[[float, FloatArray, FloatArray, FloatArray], FloatArray],
    traj: AnyTrajectory,
    t_cmd: FloatArray,
    q_cmd: FloatArray,
    v_cmd: FloatArray,
    per: int,
    settle: float,
    method: str,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, float]:
    """Integrate every hold interval and the settle time.

    Returns the sample times, states ``(q, q̇, ∫‖u‖²)``, held commands and ``∫‖u‖² dt`` at T.
    """
    n = system.dim
    count = t_cmd.size
    h = float(traj.duration) / (count - 1)
    q_start, qd_start, _ = traj.evaluate(np.array([float(traj.t[0])]))
    system.validate(q_start[0], what="the start of the tracked trajectory")
    y: FloatArray = np.concatenate([q_start[0], qd_start[0], [0.0]]).astype(float)
    frac = np.arange(per + 1) / per
    t_parts: list[FloatArray] = []
    y_parts: list[FloatArray] = []
    qc_parts: list[FloatArray] = []
    vc_parts: list[FloatArray] = []
    for k in range(count - 1):
        times = t_cmd[k] + (t_cmd[k + 1] - t_cmd[k]) * frac
        where = f"on command interval {k} (t = {times[0]:.6g} … {times[-1]:.6g} s)"
        states = _integrate(system, rhs, y, times, q_cmd[k], v_cmd[k], method, h, where)
        t_parts.append(times[:-1])
        y_parts.append(states[:-1])
        qc_parts.append(np.broadcast_to(q_cmd[k], (per, n)))
        vc_parts.append(np.broadcast_to(v_cmd[k], (per, n)))
        y = states[-1]
    energy_at_t = float(y[2 * n])
    if settle > 0:
        steps = max(1, math.ceil(settle / h - 1e-9)) * per
        times = t_cmd[-1] + settle * np.arange(steps + 1) / steps
        where = f"in the settle time (t = {times[0]:.6g} … {times[-1]:.6g} s)"
        states = _integrate(system, rhs, y, times, q_cmd[-1], np.zeros(n), method, h, where)
        t_parts.append(times)
        y_parts.append(states)
        qc_parts.append(np.broadcast_to(q_cmd[-1], (times.size, n)))
        vc_parts.append(np.zeros((times.size, n)))
    else:
        t_parts.append(t_cmd[-1:])
        y_parts.append(np.asarray(y[None, :], dtype=float))
        qc_parts.append(q_cmd[-1:])
        # The final command is a set point; a repeated command has zero difference.
        vc_parts.append(np.zeros((1, n)))
    return (
        np.concatenate(t_parts),
        np.concatenate(y_parts),
        np.concatenate(qc_parts),
        np.concatenate(vc_parts),
        energy_at_t,
    )


def _errors(
    system: FixedBaseSystem, traj: AnyTrajectory, t: FloatArray, q: FloatArray, u: FloatArray
) -> dict[str, Any]:
    """The plan at the samples and the tracking errors (fields of :class:`TrackingResult`)."""
    t0, duration = float(traj.t[0]), float(traj.duration)
    tracking = t <= t0 + duration + 1e-12 * max(1.0, abs(t0 + duration))
    q_plan, _, _ = traj.evaluate(t)
    u_plan = np.zeros_like(u)
    u_plan[tracking] = _plan_effort(system, traj, t[tracking])
    error = q_plan[tracking] - q[tracking]
    mean_square = np.trapezoid(error**2, t[tracking], axis=0) / duration
    per_joint_max = np.max(np.abs(error), axis=0)
    task_error: float | None = None
    if system.has_task_space:
        dx = system.forward_kinematics(q[tracking]) - system.forward_kinematics(q_plan[tracking])
        task_error = float(np.max(np.linalg.norm(dx, axis=-1)))
    violation = 0.0
    for constraint, value in system.constraint_values(q):
        excess = np.maximum(constraint.lower - value, value - constraint.upper)
        violation = max(violation, float(np.max(excess, initial=0.0)))
    return {
        "q_planned": q_plan,
        "u_planned": u_plan,
        "planned_torque_squared": _planned_torque_squared(system, traj),
        "joint_error_rms": float(np.sqrt(np.sum(mean_square))),
        "joint_error_max": float(np.max(per_joint_max)),
        "joint_error_rms_per_joint": np.sqrt(mean_square),
        "joint_error_max_per_joint": per_joint_max,
        "task_error_max": task_error,
        "constraint_violation": violation,
    }


def plan_and_track(
    system: FixedBaseSystem,
    *,
    commands: int = DEFAULT_COMMANDS,
    kp: ArrayLike = DEFAULT_KP,
    kd: ArrayLike = DEFAULT_KD,
    viscous_friction: ArrayLike = 0.0,
    coulomb_friction: ArrayLike = 0.0,
    **plan_options: Any,
) -> TrackedPlan:
    """Plan a trajectory, then simulate PD tracking of it without feed-forward (§3.4.3).

    Parameters
    ----------
    system : FixedBaseSystem or str
        The mechanism (planned and simulated), or its name.
    commands : int
        Joint-angle commands over the duration (zero-order hold).
    kp : float or array_like, shape=(n,)
        P gain(s), N·m/rad.
    kd : float or array_like, shape=(n,)
        D gain(s), N·m·s/rad.
    viscous_friction : float or array_like, shape=(n,)
        Viscous joint friction, N·m·s/rad.
    coulomb_friction : float or array_like, shape=(n,)
        Coulomb joint friction, N·m.
    **plan_options
        Keywords of :func:`geomotion.planning.plan`.

    Returns
    -------
    TrackedPlan
    """
    system = as_mechanism(system)
    # the tracking settings are checked before the plan is solved
    count = count_argument(commands, "commands", 2)
    check_tracking_samples(1.0, count, 1, 0.0, (COMMANDS_LIMIT, TRACKING_SAMPLES_LIMIT))
    tracking_settings(system.dim, kp, kd, viscous_friction, coulomb_friction, 1e-3, 0.0)
    result = plan(system, **plan_options)
    run = simulate_tracking(
        result.system,
        result,
        commands=commands,
        kp=kp,
        kd=kd,
        viscous_friction=viscous_friction,
        coulomb_friction=coulomb_friction,
    )
    return TrackedPlan(result, run)
