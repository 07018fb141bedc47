"""Costs of a fixed-base trajectory (eqs. 2.18, 3.6, 3.9–3.12, 4.14).

Every integral cost is evaluated on a :class:`~geomotion.trajectory.Trajectory` by
Gauss–Legendre quadrature on each knot interval, from the exact ``q, q̇, q̈`` of the trajectory.

Time-scale-invariant effort costs
---------------------------------
With the actuator effort ``u(t)`` (``Bᵀu = τ = M q̈ + C q̇``; no gravity, so running the motion
``s`` times slower scales ``u`` by ``1/s²``) and ``f = ‖u‖^½``, on ``[0, T]``:

* ``C_i = ∫ f dt`` (the pointwise cost, eq. 4.14 with ``J W Jᵀ``),
* ``C_ii = T^¾ (∫ f⁴ dt)^¼ = T^¾ (∫‖u‖² dt)^¼``: the time to run the motion at unit mean-square
  effort, ``(1/sT)∫‖u_s‖² dt = 1``,
* ``C∞ = T · max f = T √(max‖u‖)``: the time to run it with ``‖u‖ ≤ 1`` at every instant (time
  optimal under an effort limit: the slowest scaling ``s = √max‖u‖`` that respects it).

Units: s·(effort unit)^½; read as seconds at a unit limit of 1 N·m (motors) or 1 N (forces): for
a limit ``u_max`` the time is ``C∞/√u_max``. Hölder's inequality orders them, ``C_i ≤ C_ii ≤
C∞``: ``∫ f·1 ≤ (∫ f⁴)^¼ (∫ 1)^¾`` gives the first, ``∫ f⁴ ≤ T max f⁴`` the second, with
equality exactly when ``‖u‖`` is constant. With positive quadrature weights summing to ``T`` the
same holds for the quadrature sums, and the refined maximum is at least every node value, so the
reported numbers keep the order. ``max‖u‖`` is found on 16 equal steps per knot interval (at
least 256 over the trajectory) and
refined between them by :func:`~geomotion.geometry.peak.refined_maximum` (to rounding; tests
compare it with a two-level brute force of 20 001 + 20 001 samples).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.geometry import decompose_trajectory, metric_speed
from geomotion.geometry.peak import refined_maximum
from geomotion.mechanics import FixedBaseSystem
from geomotion.results import ClosedForm
from geomotion.serialization import dataclass_dict
from geomotion.systems import as_mechanism
from geomotion.trajectory import AnyTrajectory as Trajectory
from geomotion.trajectory import trajectory_from_samples

__all__ = [
    "TrajectoryCosts",
    "SampledCosts",
    "trajectory_costs",
    "sampled_trajectory_costs",
    "read_samples_csv",
    "samples_csv",
    "path_length",
    "joint_spline_energy",
    "inertial_cost",
    "torque_squared",
    "ic_tau",
    "peak_effort",
]


def _nodes(
    traj: Trajectory, points: int
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
    t, w = traj.quadrature(points)
    q, qd, qdd = traj.evaluate(t)
    return t, w, q, qd, qdd


def path_length(system: FixedBaseSystem, traj: Trajectory, points: int = 6) -> float:
    """Metric path length ``∫ √(q̇ᵀ M q̇) dt`` (eq. 3.9).

    Parameters
    ----------
    system : FixedBaseSystem
        The mechanism (metric ``M(q)``).
    traj : Trajectory or PiecewiseTrajectory
        The trajectory, ``q`` of ``shape=(K, n)`` at its knots.
    points : int
        Gauss–Legendre nodes per knot interval.

    Returns
    -------
    float
        √kg·m for a point mass (SI units of √(q̇ᵀMq̇)·s).
    """
    _t, w, q, qd, _qdd = _nodes(traj, points)
    return float(w @ metric_speed(system, q, qd))


def joint_spline_energy(traj: Trajectory, points: int = 6) -> float:
    """Joint-space spline energy ``∫ ‖q̈‖² dt`` (eq. 3.10).

    Parameters
    ----------
    traj : Trajectory or PiecewiseTrajectory
        The trajectory, ``q`` of ``shape=(K, n)`` at its knots.
    points : int
        Gauss–Legendre nodes per knot interval.

    Returns
    -------
    float
        Joint units² / s³ (rad²/s³ for revolute joints).
    """
    _t, w, _q, _qd, qdd = _nodes(traj, points)
    return float(w @ np.sum(qdd**2, axis=-1))


def inertial_cost(system: FixedBaseSystem, traj: Trajectory, points: int = 6) -> float:
    """IC_F ``= ∫ (a_t² + (κ_g v²)²) dt`` (eqs. 2.18, 3.11) through the tangential–normal frame.

    Parameters
    ----------
    system : FixedBaseSystem
        The mechanism (metric ``M(q)``).
    traj : Trajectory or PiecewiseTrajectory
        The trajectory, ``q`` of ``shape=(K, n)`` at its knots.
    points : int
        Gauss–Legendre nodes per knot interval.

    Returns
    -------
    float
        Generalised force² · s in the metric's units (N²·s for a point mass).
    """
    _t, w, q, qd, qdd = _nodes(traj, points)
    return float(w @ decompose_trajectory(system, q, qd, qdd).inertial_cost_rate)


def torque_squared(system: FixedBaseSystem, traj: Trajectory, points: int = 6) -> float:
    """``∫ ‖u‖² dt`` with ``u`` from inverse dynamics ``τ = M q̈ + C q̇ = Bᵀ u`` (eq. 3.12).

    Parameters
    ----------
    system : FixedBaseSystem
        The mechanism (metric ``M(q)``, actuator map ``B(q)``).
    traj : Trajectory or PiecewiseTrajectory
        The trajectory, ``q`` of ``shape=(K, n)`` at its knots.
    points : int
        Gauss–Legendre nodes per knot interval.

    Returns
    -------
    float
        Actuator effort² · s (N²·m²·s for motors).
    """
    _t, w, q, qd, qdd = _nodes(traj, points)
    return float(w @ np.sum(system.actuator_effort(q, qd, qdd) ** 2, axis=-1))


def ic_tau(system: FixedBaseSystem, traj: Trajectory, points: int = 6) -> float:
    """IC_τ ``= ∫ [a_t, κ_g v²] J W Jᵀ [a_t, κ_g v²]ᵀ dt`` through the everted metric (eq. 3.6).

    Parameters
    ----------
    system : FixedBaseSystem
        The mechanism (metric ``M(q)``, effort weight ``W(q)``).
    traj : Trajectory or PiecewiseTrajectory
        The trajectory, ``q`` of ``shape=(K, n)`` at its knots.
    points : int
        Gauss–Legendre nodes per knot interval.

    Returns
    -------
    float
        Actuator effort² · s; equals :func:`torque_squared` (the everted-metric route).
    """
    _t, w, q, qd, qdd = _nodes(traj, points)
    parts = decompose_trajectory(system, q, qd, qdd, system.effort_weight(q))
    return float(w @ parts.torque_cost_rate)


_PEAK_STEPS = 16  # grid steps per knot interval for max‖u‖ …
_PEAK_CELLS = 256  # … and at least this many over the trajectory (a single interval wiggles)


def peak_effort(system: FixedBaseSystem, traj: Trajectory) -> tuple[float, float]:
    """Largest actuator effort ``max‖u(t)‖`` along ``traj`` and when it happens.

    A grid of 16 equal steps per knot interval (at least 256 over the trajectory), every local
    maximum near the largest refined by nested grids
    (:func:`~geomotion.geometry.peak.refined_maximum`).

    Parameters
    ----------
    system : FixedBaseSystem
        The mechanism (metric ``M(q)``, actuator map ``B(q)``).
    traj : Trajectory or PiecewiseTrajectory
        The trajectory, ``q`` of ``shape=(K, n)`` at its knots.

    Returns
    -------
    value : float
        ``max‖u‖``, effort units (N·m for motors).
    time : float
        Where, s.
    """

    def norm(t: FloatArray) -> FloatArray:
        inside = np.clip(t, traj.t[0], traj.t[-1])
        q, qd, qdd = traj.evaluate(inside)
        return np.asarray(np.linalg.norm(system.actuator_effort(q, qd, qdd), axis=-1))

    knots = np.asarray(traj.t, dtype=float)
    per_interval = max(_PEAK_STEPS, -(-_PEAK_CELLS // max(knots.size - 1, 1)))
    steps = np.linspace(0.0, 1.0, per_interval + 1)[None, :]
    grid = np.unique((knots[:-1, None] + np.diff(knots)[:, None] * steps).ravel())
    return refined_maximum(norm, grid)


def _name_value_lines(data: dict[str, Any]) -> str:
    """``name value`` lines, names padded to 20 characters (the ``costs`` command's text)."""
    return "\n".join(f"{k:<20} {v}" for k, v in data.items())


@dataclass(frozen=True)
class TrajectoryCosts(ClosedForm):
    """All costs of one trajectory (SI units).

    Attributes
    ----------
    torque_squared : float
        ``∫‖u‖² dt`` by inverse dynamics (eq. 3.12).
    ic_tau : float
        IC_τ through the everted metric (eq. 3.6).
    inertial_cost : float
        IC_F (eqs. 2.18, 3.11).
    path_length : float
        Metric path length (eq. 3.9).
    joint_spline_energy : float
        ``∫‖q̈‖² dt`` (eq. 3.10).
    cost_pointwise, cost_mean_effort, cost_time_optimal : float
        ``C_i = ∫‖u‖^½ dt``, ``C_ii = T^¾ (∫‖u‖² dt)^¼`` and ``C∞ = T √(max‖u‖)`` (module
        docstring): s at a unit effort limit; ``C_i ≤ C_ii ≤ C∞``.
    peak_torque : float
        ``max‖u‖`` (refined, :func:`peak_effort`), effort units.
    """

    torque_squared: float
    ic_tau: float
    inertial_cost: float
    path_length: float
    joint_spline_energy: float
    cost_pointwise: float
    cost_mean_effort: float
    cost_time_optimal: float
    peak_torque: float

    @property
    def message(self) -> str:
        """How the costs were obtained."""
        return "Gauss–Legendre quadrature on every knot interval"

    def to_dict(self) -> dict[str, Any]:
        """The costs as plain floats, in field order.

        Returns
        -------
        dict
        """
        return {k: float(v) for k, v in dataclass_dict(self).items()}

    def summary(self) -> str:
        """One ``name value`` line per cost.

        Returns
        -------
        str
        """
        return _name_value_lines(self.to_dict())


@dataclass(frozen=True)
class SampledCosts(ClosedForm):
    """The costs of a sampled trajectory (the ``costs`` command).

    Attributes
    ----------
    system : str
        Name of the mechanism.
    duration : float
        Time spanned by the samples, s.
    costs : TrajectoryCosts
        The five costs of the interpolating trajectory.
    """

    system: str
    duration: float
    costs: TrajectoryCosts

    @property
    def message(self) -> str:
        """How the costs were obtained."""
        return "quintic spline through the samples, then Gauss–Legendre quadrature"

    def to_dict(self) -> dict[str, Any]:
        """The JSON document of ``geomotion costs --json``.

        Returns
        -------
        dict
            ``system``, ``duration`` (s), then the five costs.
        """
        return {"system": self.system, "duration": self.duration, **self.costs.to_dict()}

    def summary(self) -> str:
        """One ``name value`` line per entry of :meth:`to_dict`.

        Returns
        -------
        str
        """
        return _name_value_lines(self.to_dict())


def trajectory_costs(system: FixedBaseSystem, traj: Trajectory, points: int = 6) -> TrajectoryCosts:
    """Evaluate every cost of ``traj`` on ``system``.

    Parameters
    ----------
    system : FixedBaseSystem
        The mechanism (metric ``M(q)``).
    traj : Trajectory or PiecewiseTrajectory
        The trajectory, ``q`` of ``shape=(K, n)`` at its knots.
    points : int
        Gauss–Legendre nodes per knot interval.

    Returns
    -------
    TrajectoryCosts
        ∫‖u‖² dt, IC_τ, IC_F, metric path length, ∫‖q̈‖² dt, then ``C_i``, ``C_ii``, ``C∞``
        and ``max‖u‖`` (SI units; module docstring).
    """
    # a singular metric gives infinite costs, refused by the front doors: no warning spray
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        _t, w, q, qd, qdd = _nodes(traj, points)
        effort2 = np.sum(system.actuator_effort(q, qd, qdd) ** 2, axis=-1)
        squared = float(w @ effort2)
        peak = peak_effort(system, traj)[0]
        duration = float(traj.duration)
        return TrajectoryCosts(
            torque_squared=squared,
            ic_tau=ic_tau(system, traj, points),
            inertial_cost=inertial_cost(system, traj, points),
            path_length=path_length(system, traj, points),
            joint_spline_energy=joint_spline_energy(traj, points),
            cost_pointwise=float(w @ np.maximum(effort2, 0.0) ** 0.25),
            cost_mean_effort=float(duration**0.75 * max(squared, 0.0) ** 0.25),
            cost_time_optimal=float(duration * np.sqrt(peak)),
            peak_torque=peak,
        )


def sampled_trajectory_costs(
    system: FixedBaseSystem,
    samples: ArrayLike,
    *,
    at_rest_ends: bool = False,
    source: str = "samples",
) -> SampledCosts:
    """Costs of a trajectory given as samples ``(t, q_1, …, q_n)`` (rows).

    A quintic spline through the samples (:func:`~geomotion.trajectory.trajectory_from_samples`)
    gives exact ``q̇, q̈``; rows that are all NaN (blank lines of a CSV file) are dropped and the
    path is checked against the mechanism's constraints.

    Parameters
    ----------
    system : FixedBaseSystem
        The mechanism.
    samples : array_like, shape=(m, n + 1)
        Time (s) then the ``n`` coordinates, one row per sample.
    at_rest_ends : bool
        Impose zero velocity and acceleration at both ends.
    source : str
        Name of the samples in error messages (e.g. the CSV file).

    Returns
    -------
    SampledCosts

    Raises
    ------
    InvalidParameterError
        Wrong number of columns, too few or unordered samples, or a path outside the
        mechanism's constraints.
    """
    system = as_mechanism(system)
    if not isinstance(source, str):
        raise InvalidParameterError(f"`source` must be a string, got {type(source).__name__}")
    if not isinstance(at_rest_ends, bool | np.bool_):
        raise InvalidParameterError(f"`at_rest_ends` must be True or False, got {at_rest_ends!r}")
    raw = _sample_table(samples)
    if raw.ndim != 2 or raw.shape[1] != system.dim + 1:
        raise InvalidParameterError(
            f"{source} must have {system.dim + 1} columns (t and {system.dim} coordinates)"
        )
    raw = raw[~np.all(np.isnan(raw), axis=1)]
    traj = trajectory_from_samples(raw[:, 0], raw[:, 1:], at_rest_ends=at_rest_ends)
    system.validate(traj.evaluate(traj.sample(401))[0], what="the sampled trajectory", tol=1e-3)
    result = SampledCosts(system.name, traj.duration, trajectory_costs(system, traj))
    from geomotion.planning._arguments import require_finite_result

    return require_finite_result(result, f"the costs of {source}")


def _sample_table(samples: ArrayLike) -> FloatArray:
    """The samples as floats; NaN allowed (blank rows are dropped), strings and infinities not."""
    if isinstance(samples, str | bytes) or samples is None:
        raise InvalidParameterError(
            "`samples` must be an array of numbers (read a CSV file with read_samples_csv)"
        )
    try:
        raw = np.asarray(samples)
        if raw.dtype.kind not in "biuf":
            raise TypeError(raw.dtype)
        table = np.asarray(raw, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InvalidParameterError(
            f"`samples` must be a 2-D array of numbers, got {type(samples).__name__}"
        ) from exc
    if np.any(np.isinf(table)):
        raise InvalidParameterError("all entries of `samples` must be finite")
    return table


def read_samples_csv(path: str | Path) -> FloatArray:
    """Read samples ``t, q1, …, qn`` from a CSV file, strictly, without numpy warnings.

    One optional header line (any non-numeric first row), ``#`` comments and blank lines are
    allowed; every other field must be a finite number and every row the same width.

    Parameters
    ----------
    path : str or Path
        The CSV file (UTF-8).

    Returns
    -------
    ndarray, shape=(m, k)
        One row per sample.

    Raises
    ------
    InvalidParameterError
        An unreadable or non-UTF-8 file, an empty one, or a bad row (the message gives its line).
    """
    name = str(path)
    try:
        text = Path(path).read_bytes().decode("utf-8-sig")
    except OSError as exc:
        raise InvalidParameterError(f"cannot read {name}: {exc.strerror or exc}") from exc
    except UnicodeDecodeError as exc:
        raise InvalidParameterError(
            f"{name} is not a UTF-8 text file (byte {exc.start}): a CSV file is expected"
        ) from exc
    rows: list[list[float]] = []
    header = False
    for number, line in enumerate(text.splitlines(), start=1):
        content = line.split("#", 1)[0].strip()
        if not content:
            continue
        fields = [field.strip() for field in content.split(",")]
        values = _csv_numbers(fields)
        if isinstance(values, str):
            if rows or header:
                raise InvalidParameterError(f"{name}, line {number}: {values}")
            header = True  # a first row of names
            continue
        if rows and len(values) != len(rows[0]):
            raise InvalidParameterError(
                f"{name}, line {number}: {len(values)} fields where the rows above have "
                f"{len(rows[0])}"
            )
        rows.append(values)
    if not rows:
        raise InvalidParameterError(f"{name} holds no samples (columns t, q1, …, qn expected)")
    return np.array(rows, dtype=float)


def _csv_numbers(fields: list[str]) -> list[float] | str:
    """The fields as finite floats, or why not (a message)."""
    out = []
    for column, field in enumerate(fields, start=1):
        if not field:
            return f"field {column} is empty"
        try:
            value = float(field)
        except ValueError:
            return f"field {column} ({field[:20]!r}) is not a number"
        if not np.isfinite(value):
            return f"field {column} ({field[:20]!r}) is not a finite number"
        out.append(value)
    return out


def samples_csv(t: ArrayLike, q: ArrayLike) -> str:
    """Samples ``t, q1, …, qn`` as the CSV text :func:`read_samples_csv` reads.

    Parameters
    ----------
    t : array_like, shape=(m,)
        Times, s.
    q : array_like, shape=(m, n)
        Configurations (rad or m per coordinate).

    Returns
    -------
    str
        A header ``t,q1,…,qn`` and one row per sample, every number written to round-trip.
    """
    times = np.asarray(t, dtype=float).ravel()
    values = np.asarray(q, dtype=float).reshape(times.size, -1)
    header = ",".join(["t"] + [f"q{k + 1}" for k in range(values.shape[1])])
    rows = (
        ",".join(repr(float(v)) for v in (time, *row))
        for time, row in zip(times, values, strict=True)
    )
    return header + "\n" + "\n".join(rows) + "\n"
