"""Costs of a fixed-base trajectory (eqs. 2.18, 3.6, 3.9–3.12).

Every cost is evaluated on a :class:`~geomotion.trajectory.Trajectory` by Gauss–Legendre
quadrature on each knot interval, from the exact ``q, q̇, q̈`` of the trajectory.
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
from geomotion.mechanics import Mechanism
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
    "path_length",
    "joint_spline_energy",
    "inertial_cost",
    "torque_squared",
    "ic_tau",
]


def _nodes(
    traj: Trajectory, points: int
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
    t, w = traj.quadrature(points)
    q, qd, qdd = traj.evaluate(t)
    return t, w, q, qd, qdd


def path_length(system: Mechanism, traj: Trajectory, points: int = 6) -> float:
    """Metric path length ``∫ √(q̇ᵀ M q̇) dt`` (eq. 3.9).

    Parameters
    ----------
    system : Mechanism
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


def inertial_cost(system: Mechanism, traj: Trajectory, points: int = 6) -> float:
    """IC_F ``= ∫ (a_t² + (κ_g v²)²) dt`` (eqs. 2.18, 3.11) through the tangential–normal frame.

    Parameters
    ----------
    system : Mechanism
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


def torque_squared(system: Mechanism, traj: Trajectory, points: int = 6) -> float:
    """``∫ ‖u‖² dt`` with ``u`` from inverse dynamics ``τ = M q̈ + C q̇ = Bᵀ u`` (eq. 3.12).

    Parameters
    ----------
    system : Mechanism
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


def ic_tau(system: Mechanism, traj: Trajectory, points: int = 6) -> float:
    """IC_τ ``= ∫ [a_t, κ_g v²] J W Jᵀ [a_t, κ_g v²]ᵀ dt`` through the everted metric (eq. 3.6).

    Parameters
    ----------
    system : Mechanism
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
    """

    torque_squared: float
    ic_tau: float
    inertial_cost: float
    path_length: float
    joint_spline_energy: float

    @property
    def message(self) -> str:
        """How the costs were obtained."""
        return "Gauss–Legendre quadrature on every knot interval"

    def to_dict(self) -> dict[str, Any]:
        """The five costs as plain floats, in field order.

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


def trajectory_costs(system: Mechanism, traj: Trajectory, points: int = 6) -> TrajectoryCosts:
    """Evaluate every cost of ``traj`` on ``system``.

    Parameters
    ----------
    system : Mechanism
        The mechanism (metric ``M(q)``).
    traj : Trajectory or PiecewiseTrajectory
        The trajectory, ``q`` of ``shape=(K, n)`` at its knots.
    points : int
        Gauss–Legendre nodes per knot interval.

    Returns
    -------
    TrajectoryCosts
        ∫‖u‖² dt, IC_τ, IC_F, metric path length and ∫‖q̈‖² dt (SI units).
    """
    # a singular metric gives infinite costs, refused by the front doors: no warning spray
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        return TrajectoryCosts(
            torque_squared=torque_squared(system, traj, points),
            ic_tau=ic_tau(system, traj, points),
            inertial_cost=inertial_cost(system, traj, points),
            path_length=path_length(system, traj, points),
            joint_spline_energy=joint_spline_energy(traj, points),
        )


def sampled_trajectory_costs(
    system: Mechanism, samples: ArrayLike, *, at_rest_ends: bool = False, source: str = "samples"
) -> SampledCosts:
    """Costs of a trajectory given as samples ``(t, q_1, …, q_n)`` (rows).

    A quintic spline through the samples (:func:`~geomotion.trajectory.trajectory_from_samples`)
    gives exact ``q̇, q̈``; rows that are all NaN (blank lines of a CSV file) are dropped and the
    path is checked against the mechanism's constraints.

    Parameters
    ----------
    system : Mechanism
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
