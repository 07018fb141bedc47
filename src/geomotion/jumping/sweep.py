"""Jump sweeps (figs. 6.5–6.8): one sweep point and the ``α₁ × ρ`` sweep with its result.

:func:`jump_sweep_point` is a pure function of (configuration, seed) for
:func:`geomotion.sweeps.run_sweep`; :func:`run_jump_sweep` is the sweep of
``geomotion jump-sweep``.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.jumping.model import (
    DEFAULT_KNEE_ANGLE,
    DEFAULT_MASS,
    DEFAULT_SEGMENT_LENGTH,
    Jumper,
)
from geomotion.jumping.regimes import DEFAULT_AIMING_TOLERANCE, JUMP_TYPES
from geomotion.jumping.results import PHASE_NAMES, JumpResult
from geomotion.jumping.simulate import simulate_jump
from geomotion.limits import check_size
from geomotion.serialization import dataclass_dict
from geomotion.sweeps import DEFAULT_CONNECT_TIMEOUT, grid, run_sweep
from geomotion.validation import finite_scalar

__all__ = [
    "DEFAULT_ANGLE_RANGE",
    "DEFAULT_STIFFNESS_RANGE",
    "MAX_JUMP_SWEEP_POINTS",
    "JumpSweepResult",
    "check_jump_row",
    "jump_sweep_point",
    "run_jump_sweep",
]

DEFAULT_ANGLE_RANGE = "30:120:19"
"""Default ``α₁`` axis of ``geomotion jump-sweep``, ``START:STOP:N`` in deg."""

DEFAULT_STIFFNESS_RANGE = "0.5:50:12"
"""Default ``ρ`` axis of ``geomotion jump-sweep``, ``START:STOP:N`` (log-spaced by default)."""

MAX_JUMP_SWEEP_POINTS = 100_000
"""Ceiling of a jump sweep's grid, ``m n`` points (``GEOMOTION_MAX_JUMP_SWEEP_POINTS``).

Measured: a point (the jump and its hypothetical twin) takes 6 ms on average over the README's
grid (11 ms at most) and 6 ms over the studies' wider one (22 ms at most), and its row holds
about 4 kB in memory and 1.8 kB of JSON. At the ceiling a sweep is about 10 CPU-minutes, 0.4 GB
of rows and 180 MB of ``--json``: a mistyped ``N`` (``30:120:99999``) is refused instead of
running for hours.
"""

_POINT_SECONDS = 0.006
_ROW_BYTES = 4000

_FIELDS = (
    "mass",
    "gravity",
    "rear_lower_length",
    "rear_upper_length",
    "front_leg_length",
    "knee_stiffness",
    "knee_angle",
    "front_leg_angle",
)
_PLACEMENTS = ("front_leg_angle", "front_leg_angle_deg", "aim_angle", "aim_angle_deg")
_OPTIONS = (
    "stiffness_ratio",
    "front_leg_angle_deg",
    "aim_angle",
    "aim_angle_deg",
    "front_leg",
    "hypothetical",
    "rtol",
    "aiming_tolerance_deg",
)


def _jumper(config: Mapping[str, Any]) -> Jumper:
    unknown = sorted(set(config) - set(_FIELDS) - set(_OPTIONS))
    if unknown:
        allowed = ", ".join(sorted(set(_FIELDS) | set(_OPTIONS)))
        raise InvalidParameterError(
            f"unknown jump sweep key(s) {', '.join(unknown)}; allowed: {allowed}"
        )
    placements = [k for k in _PLACEMENTS if config.get(k) is not None]
    if len(placements) > 1:
        raise InvalidParameterError(
            f"give at most one of {', '.join(_PLACEMENTS)} (got {', '.join(placements)})"
        )
    if config.get("stiffness_ratio") is not None and config.get("knee_stiffness") is not None:
        raise InvalidParameterError("give either `stiffness_ratio` or `knee_stiffness`, not both")
    fields: dict[str, Any] = {
        k: config[k] for k in _FIELDS if k != "front_leg_angle" and config.get(k) is not None
    }
    if config.get("front_leg_angle") is not None:
        fields["front_leg_angle"] = config["front_leg_angle"]
    elif config.get("front_leg_angle_deg") is not None:
        deg = finite_scalar(config["front_leg_angle_deg"], "front_leg_angle_deg")
        fields["front_leg_angle"] = math.radians(deg)
    if config.get("aim_angle") is not None or config.get("aim_angle_deg") is not None:
        if config.get("aim_angle") is not None:
            aim = finite_scalar(config["aim_angle"], "aim_angle")
        else:
            aim = math.radians(finite_scalar(config["aim_angle_deg"], "aim_angle_deg"))
        jumper = Jumper.from_aim_angle(aim, **fields)
    else:
        jumper = Jumper(**fields)
    if config.get("stiffness_ratio") is not None:
        jumper = jumper.with_stiffness_ratio(config["stiffness_ratio"])
    return jumper


def _outputs(result: JumpResult, prefix: str = "") -> dict[str, Any]:
    durations = {name: 0.0 for name in PHASE_NAMES[:-1]}
    for phase in result.phases:
        durations[phase.name] += phase.duration
    row: dict[str, Any] = {
        "jump_type": result.jump_type,
        "success": result.success,
        "launch_angle_deg": result.launch_angle_deg,
        "takeoff_speed": result.takeoff_speed,
        "takeoff_vx": float(result.takeoff_velocity[0]),
        "takeoff_vy": float(result.takeoff_velocity[1]),
        "apex_height": result.apex_height,
        "distance": result.distance,
        "takeoff_time": result.takeoff_time,
        "flight_time": result.flight_time,
        "phase_sequence": ">".join(result.phase_sequence),
    }
    row.update({f"{name}_duration": d for name, d in durations.items()})
    return {f"{prefix}{k}": v for k, v in row.items()}


_TEXT_COLUMNS = ("jump_type", "phase_sequence")
_BOOL_COLUMNS = ("front_leg", "success")


def _output_names() -> list[str]:
    names = ["jump_type", "success", "launch_angle_deg", "takeoff_speed", "takeoff_vx"]
    names += ["takeoff_vy", "apex_height", "distance", "takeoff_time", "flight_time"]
    return [*names, "phase_sequence", *(f"{name}_duration" for name in PHASE_NAMES[:-1])]


@functools.cache
def _row_columns() -> list[str]:
    """The columns of a :func:`jump_sweep_point` row (front leg, and the hypothetical jump)."""
    described = [k for k, v in Jumper().to_dict().items() if not isinstance(v, list)]
    start = ["front_foot_x", "initial_body_x", "initial_body_y", "front_leg"]
    outputs = _output_names()
    return [*described, *start, "initial_front_reaction", *outputs,
            *(f"hypothetical_{name}" for name in outputs)]  # fmt: skip


def _value_problem(name: str, value: Any) -> str | None:
    base = name.removeprefix("hypothetical_")
    if base == "jump_type":
        return None if value in JUMP_TYPES else f"unknown jump type {value!r} in {name}"
    if base == "phase_sequence":
        phases = str(value).split(">") if isinstance(value, str) else [None]
        if all(p in PHASE_NAMES for p in phases):
            return None
        return f"{name} {value!r} is not a sequence of the phases {', '.join(PHASE_NAMES)}"
    if base in _BOOL_COLUMNS:
        return None if isinstance(value, bool) else f"{name} must be True or False, got {value!r}"
    number = isinstance(value, int | float) and not isinstance(value, bool)
    if not number or not math.isfinite(value):
        return f"{name} must be a finite number, got {value!r}"
    return None


def check_jump_row(row: Mapping[str, Any]) -> None:
    """Refuse a row read back from a jump sweep's table that :func:`jump_sweep_point` cannot give.

    Parameters
    ----------
    row : mapping
        A table row, values parsed (:func:`geomotion.sweep_table.parse_cell`), with the sweep's
        ``key`` and ``seed``.

    Raises
    ------
    InvalidParameterError
        On a missing or unknown column, an unknown jump type or phase, a flag that is not a
        boolean, or a number that is not a finite number (``abc``, ``nan``).
    """
    columns = _row_columns()
    names = [name for name in row if name not in ("key", "seed")]
    missing = [name for name in columns if name not in row]
    extra = [name for name in names if name not in columns]
    if missing or extra:
        what = f"no column {missing[0]!r}" if missing else f"an unknown column {extra[0]!r}"
        raise InvalidParameterError(f"not a jump sweep table: {what}")
    for name in columns:
        problem = _value_problem(name, row[name])
        if problem is not None:
            raise InvalidParameterError(problem)


def jump_sweep_point(config: dict[str, Any], seed: int) -> dict[str, Any]:
    """One row of a jump parameter sweep (figs. 6.5–6.8), for :func:`geomotion.sweeps.run_sweep`.

    A pure, deterministic function of ``config`` (the model has no randomness; ``seed`` is
    accepted for the sweep protocol and does not change the result).

    Parameters
    ----------
    config : dict
        Any :class:`~geomotion.jumping.Jumper` field (``mass``, ``gravity``,
        ``rear_lower_length``, ``rear_upper_length``, ``front_leg_length``, ``knee_stiffness``,
        ``knee_angle``, ``front_leg_angle``), plus: ``stiffness_ratio`` (``ρ``, instead of
        ``knee_stiffness``), ``front_leg_angle_deg`` or ``aim_angle`` / ``aim_angle_deg``
        (instead of ``front_leg_angle``), ``front_leg`` (bool, default True; False simulates
        only the hypothetical unsupported jump), ``hypothetical`` (bool, default True: also
        simulate the hypothetical unsupported jump from the same start, columns prefixed
        ``hypothetical_``), ``rtol`` and ``aiming_tolerance_deg`` (default 1).
    seed : int
        Sweep seed (unused by the deterministic model).

    Returns
    -------
    dict
        Flat JSON-safe row: every resolved input (SI, angles in rad and degrees, ``ρ``), the
        initial-reaction test, the aim angle, and the outcomes (jump type, launch angle, take-off
        speed and velocity, apex height, distance, take-off and flight times, phase sequence and
        the time spent in each phase).

    Raises
    ------
    InvalidParameterError
        On an unknown key or a bad parameter.
    """
    if not isinstance(config, Mapping):
        raise InvalidParameterError(f"`config` must be a mapping (got {type(config).__name__})")
    jumper = _jumper(config)
    front_leg = bool(config.get("front_leg", True))
    hypothetical = bool(config.get("hypothetical", True))
    rtol = config.get("rtol", 1e-10)
    tol_deg = config.get("aiming_tolerance_deg")
    tol = (
        DEFAULT_AIMING_TOLERANCE
        if tol_deg is None
        else math.radians(finite_scalar(tol_deg, "aiming_tolerance_deg"))
    )
    described = jumper.to_dict()
    row: dict[str, Any] = {k: v for k, v in described.items() if not isinstance(v, list)}
    row["front_foot_x"] = described["front_foot_position"][0]
    row["initial_body_x"], row["initial_body_y"] = described["initial_body_position"]
    row["front_leg"] = front_leg
    result = simulate_jump(jumper, front_leg=front_leg, rtol=rtol, aiming_tolerance=tol)
    row["initial_front_reaction"] = result.initial_front_reaction
    row.update(_outputs(result))
    if hypothetical and front_leg:
        # A start that lifts the front foot at once (no vault) is the unsupported jump itself:
        # simulate_jump takes the same path with or without the leg, so it is not run twice.
        if result.initial_front_reaction > 0.0:
            alone = simulate_jump(jumper, front_leg=False, rtol=rtol, aiming_tolerance=tol)
        else:
            alone = result
        row.update(_outputs(alone, "hypothetical_"))
    return row


@dataclass(frozen=True)
class JumpSweepResult:
    """An ``α₁ × ρ`` jump sweep (fig. 6.8-like): the axes and one row per grid point.

    Attributes
    ----------
    front_leg_angle_deg : ndarray, shape=(n,)
        ``α₁`` axis, deg (the fast axis of ``rows``).
    stiffness_ratio : ndarray, shape=(m,)
        ``ρ`` axis (the slow axis of ``rows``).
    rows : list of dict, length m n
        :func:`jump_sweep_point` rows with the sweep's ``key`` and ``seed``, ``ρ``-major.
    out : str or None
        The CSV table written, if any.
    """

    front_leg_angle_deg: FloatArray
    stiffness_ratio: FloatArray
    rows: list[dict[str, Any]]
    out: str | None = None

    @property
    def success(self) -> bool:
        """Whether every grid point was simulated (a fall is a result, not a failure)."""
        return len(self.rows) == self.front_leg_angle_deg.size * self.stiffness_ratio.size

    @property
    def message(self) -> str:
        """How many jumps of each type, in words."""
        counts = self.type_counts()
        return f"{len(self.rows)} jumps: " + ", ".join(f"{k} {v}" for k, v in counts.items())

    def type_counts(self) -> dict[str, int]:
        """How many jumps of each type, by type name in alphabetical order.

        Returns
        -------
        dict of str to int
        """
        types: dict[str, int] = {}
        for row in self.rows:
            types[str(row["jump_type"])] = types.get(str(row["jump_type"]), 0) + 1
        return dict(sorted(types.items()))

    def _grid(self, values: list[Any]) -> list[list[Any]]:
        n = self.front_leg_angle_deg.size
        return [values[i : i + n] for i in range(0, len(values), n)]

    def jump_types(self) -> list[list[str]]:
        """The jump type of every grid point.

        Returns
        -------
        list of lists of str, shape=(m, n)
            Row ``i`` is ``ρ_i``, column ``j`` is ``α₁_j``.
        """
        return self._grid([str(row["jump_type"]) for row in self.rows])

    def launch_minus_aim_deg(self) -> FloatArray:
        """Launch angle minus aim angle of the jumps with the front leg.

        Returns
        -------
        ndarray, shape=(m, n)
            deg; NaN where the jumper did not take off.
        """
        gap = [
            float(r["launch_angle_deg"]) - float(r["aim_angle_deg"]) if r["success"] else np.nan
            for r in self.rows
        ]
        return np.array(self._grid(gap), dtype=float)

    def to_dict(self) -> dict[str, Any]:
        """The ``jump-sweep --json`` document.

        Returns
        -------
        dict
            ``front_leg_angle_deg`` (deg), ``stiffness_ratio`` and ``rows``.
        """
        return dataclass_dict(self, exclude=("out",))

    def summary(self) -> str:
        """The ``geomotion jump-sweep`` text: the type counts and where the table went.

        Returns
        -------
        str
        """
        lines = [self.message]
        if self.out:
            lines.append(f"table written to {self.out}")
        return "\n".join(lines)


def _axis(values: ArrayLike, name: str) -> FloatArray:
    try:
        axis = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise InvalidParameterError(f"`{name}` must be numbers, got {values!r}") from None
    if axis.ndim != 1 or axis.size == 0 or not np.all(np.isfinite(axis)):
        raise InvalidParameterError(f"`{name}` must be a non-empty 1-D array of finite numbers")
    return axis


def _check_grid(base: Mapping[str, Any], alpha: FloatArray, rho: FloatArray) -> None:
    """Refuse a grid that is too large, or one of whose values no jumper can have, up front."""
    points = alpha.size * rho.size
    why = (
        f"about {points * _POINT_SECONDS / 60:.0f} CPU-minutes at ~6 ms a point, and "
        f"{points * _ROW_BYTES / 1e9:.1f} GB of rows"
    )
    check_size(points, "jump sweep points (angles × stiffnesses)", "JUMP_SWEEP_POINTS",
               MAX_JUMP_SWEEP_POINTS, why)  # fmt: skip
    for a in alpha.tolist():  # the placement does not depend on ρ, nor the spring on α₁
        _jumper({**base, "stiffness_ratio": float(rho[0]), "front_leg_angle_deg": a})
    for r in rho.tolist():
        _jumper({**base, "stiffness_ratio": r, "front_leg_angle_deg": float(alpha[0])})


def run_jump_sweep(
    front_leg_angles_deg: ArrayLike,
    stiffness_ratios: ArrayLike,
    *,
    front_leg_length: float | None = None,
    knee_angle: float = DEFAULT_KNEE_ANGLE,
    mass: float = DEFAULT_MASS,
    segment_length: float = DEFAULT_SEGMENT_LENGTH,
    executor: Any = "process",
    workers: int | None = None,
    out: str | Path | None = None,
    progress: bool = True,
    connect_timeout: float = DEFAULT_CONNECT_TIMEOUT,
    on_resume: Callable[[int, int], None] | None = None,
) -> JumpSweepResult:
    """Simulate every ``(ρ, α₁)`` of a grid, with and without the front leg (figs. 6.5–6.8).

    Every value is checked and the grid's size refused above :data:`MAX_JUMP_SWEEP_POINTS`
    before any point is simulated. With ``out`` the sweep loses no finished point (see
    :mod:`geomotion.sweeps`): re-running it resumes, and a table that is damaged, holds other
    points, or rows no jump sweep writes (:func:`check_jump_row`) is refused naming the row.

    Parameters
    ----------
    front_leg_angles_deg : array_like, shape=(n,)
        ``α₁`` axis, deg.
    stiffness_ratios : array_like, shape=(m,)
        ``ρ`` axis (eq. 6.1).
    front_leg_length : float or None
        ``L₃``, m; ``None`` means ``L₁ + L₂``.
    knee_angle : float
        Initial knee bend ``α₂₀``, rad.
    mass : float
        ``m``, kg.
    segment_length : float
        Rear-leg segments ``L₁ = L₂``, m.
    executor, workers, out, progress, connect_timeout, on_resume
        As in :func:`geomotion.sweeps.run_sweep`.

    Returns
    -------
    JumpSweepResult
        ``m n`` rows, ``ρ``-major (``α₁`` fastest).

    Raises
    ------
    InvalidParameterError
        On a bad value or option, a grid above the ceiling, or an unusable ``out`` table.
    geomotion.sweeps.SweepError
        When a point fails or a worker or the scheduler dies (the finished rows are kept).
    """
    alpha = _axis(front_leg_angles_deg, "front_leg_angles_deg")
    rho = _axis(stiffness_ratios, "stiffness_ratios")
    base: dict[str, Any] = {
        "knee_angle": knee_angle,
        "mass": mass,
        "rear_lower_length": segment_length,
        "rear_upper_length": segment_length,
    }
    if front_leg_length is not None:
        base["front_leg_length"] = front_leg_length
    _check_grid(base, alpha, rho)
    configs = [
        {**base, **c}
        for c in grid(stiffness_ratio=rho.tolist(), front_leg_angle_deg=alpha.tolist())
    ]
    rows = run_sweep(
        jump_sweep_point,
        configs,
        executor=executor,
        workers=workers,
        out=out,
        progress=progress,
        desc="jump sweep",
        connect_timeout=connect_timeout,
        check_row=check_jump_row,
        on_resume=on_resume,
    )
    return JumpSweepResult(alpha, rho, rows, None if out is None else str(out))
