"""From a locomotor and a body-frame choice to a :class:`~geomotion.locomotion.Connection`.

Closed-form models give a :class:`LocalConnection` (exact derivatives). The coupled fluid is
tabulated on a shape grid (cached on disk: ``$GEOMOTION_CACHE`` or ``~/.cache/geomotion``) and
interpolated. The minimum-perturbation frame is found on a grid over the shape range by
:func:`~geomotion.locomotion.min_perturbation.minimum_perturbation_frame`, its pose interpolated
by a quintic spline, and the connection in that frame evaluated exactly from the model's and the
spline's derivatives (:class:`~geomotion.locomotion.shifted_connection.ShiftedConnection`); the
metric does not depend on the body frame.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path
from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.blas import small_matrix_kernel
from geomotion.errors import InvalidParameterError
from geomotion.locomotion._arguments import checked_flag, checked_span
from geomotion.locomotion._limits import check_grid_nodes
from geomotion.locomotion.connection import (
    Connection,
    FrameChange,
    LocalConnection,
    TabulatedConnection,
    _tensor_spline,
    shape_grid,
)
from geomotion.locomotion.shifted_connection import ShiftedConnection
from geomotion.mechanics.locomotor import Locomotor, check_range
from geomotion.validation import whole_number

__all__ = [
    "MINIMUM_PERTURBATION",
    "MIN_FRAME_GRID",
    "ProgressReport",
    "build_connection",
    "cache_folder",
    "interpolation_error",
    "minimum_perturbation_connection",
    "tabulate",
]


MINIMUM_PERTURBATION = "minimum-perturbation"

#: grid points per axis for tabulating the coupled fluid, and for minimum-perturbation frames
TABULATION_GRID = 25
FRAME_GRID = 41
#: degree of the spline of a derived frame's pose: quintic, so that the connection in that frame
#: (which holds the pose's first derivatives) stays smooth enough for 4th-order integration
POSE_SPLINE_DEGREE = 5
#: fewest grid points per axis of that frame: its half-resolution check needs degree + 1 nodes
MIN_FRAME_GRID = 2 * POSE_SPLINE_DEGREE + 1

#: ``progress(what, done, total)``: a long computation's report to a page or a GUI
ProgressReport = Callable[[str, int, int], object]


def cache_folder() -> Path:
    """Where tabulated connections are cached.

    Returns
    -------
    Path
        ``$GEOMOTION_CACHE``, else ``$XDG_CACHE_HOME/geomotion/connections`` (default
        ``~/.cache/geomotion/connections``).
    """
    base = os.environ.get("GEOMOTION_CACHE")
    if base:
        return Path(base)
    home = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(home) / "geomotion" / "connections"


def _key(locomotor: Locomotor, axes: tuple[FloatArray, ...]) -> str:
    blob = json.dumps(
        {
            "model": type(locomotor).__name__,
            "name": locomotor.name,
            "frame": locomotor.frame,
            "parameters": locomotor.parameters(),
            "axes": [[float(a[0]), float(a[-1]), len(a)] for a in axes],
            "version": 1,
        },
        sort_keys=True,
    )
    return hashlib.sha256(blob.encode()).hexdigest()[:20]


@small_matrix_kernel
def tabulate(
    locomotor: Locomotor,
    axes: tuple[FloatArray, ...],
    *,
    cache: bool = True,
    progress: bool | ProgressReport = False,
) -> TabulatedConnection:
    """Tabulate a locomotor without closed-form derivatives on a grid (cached on disk).

    Parameters
    ----------
    locomotor : Locomotor
        One with ``tabulated = True`` and :meth:`~Locomotor.pfaffian_values`.
    axes : tuple of ndarray, each shape=(k,)
        Grid axes (rad).
    cache : bool
        Read and write the cache (:func:`cache_folder`).
    progress : bool or callable
        Show a progress bar, or call ``progress(what, done, total)`` after every shape.

    Returns
    -------
    TabulatedConnection
        With ``provenance["tabulated"]``: ``grid``, ``range`` and ``interpolation_error``
        (:func:`interpolation_error`, kept in the cache with the table).
    """
    check_grid_nodes([len(a) for a in axes], len(axes), "the tabulation grid", "TABULATION_SHAPES")
    file = cache_folder() / f"{_key(locomotor, axes)}.npz"
    cached = _read_cache(file, axes, locomotor.shape_dim) if cache else None
    error = None
    if cached is not None:
        a, m, error = cached
    else:
        mesh = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)
        locomotor.check_shape(mesh)
        flat = mesh.reshape(-1, len(axes))
        rows: Iterable[FloatArray] = flat
        if callable(progress):
            rows = _reported(flat, progress, f"tabulating {locomotor.name}")
        elif progress:
            from tqdm import tqdm

            rows = tqdm(flat, desc=f"tabulating {locomotor.name}", leave=False, unit="shape")
        values = _values_at(locomotor, rows)
        a = values.connection.reshape(mesh.shape[:-1] + values.connection.shape[-2:])
        m = values.metric.reshape(mesh.shape[:-1] + values.metric.shape[-2:])
    table = TabulatedConnection(
        axes,
        a,
        m,
        name=locomotor.name,
        frame=locomotor.frame,
        kind=locomotor.kind,
        shape_labels=locomotor.shape_labels,
    )
    if error is None:
        error = interpolation_error(locomotor, table)
        if cache:
            _write_cache(file, a, m, error)
    table.provenance["tabulated"] = {
        "grid": [len(x) for x in axes],
        "range": [float(axes[0][0]), float(axes[0][-1])],
        "interpolation_error": error,
    }
    return table


def _reported(rows: FloatArray, progress: ProgressReport, what: str) -> Iterator[FloatArray]:
    """The rows of ``rows``, calling ``progress(what, done, total)`` after each."""
    total = len(rows)
    progress(what, 0, total)
    for done, row in enumerate(rows, start=1):
        yield row
        progress(what, done, total)


#: cell centres at which a tabulation's interpolant is checked against the model (per axis)
_CHECK_CELLS = 4


def interpolation_error(locomotor: Locomotor, table: TabulatedConnection) -> float:
    """How far a tabulated connection's spline is from the model between the grid nodes.

    The model is evaluated at the centres of ``4ⁿ`` cells spread over the table (where a cubic
    interpolant is least accurate) and compared with the spline there.

    Parameters
    ----------
    locomotor : Locomotor
        The tabulated model (:meth:`~Locomotor.pfaffian_values`).
    table : TabulatedConnection
        Its table.

    Returns
    -------
    float
        ``max |A_spline − A| / max |A|`` over the check points (relative, dimensionless).
    """
    picks = []
    for ax in table.axes:
        cells = np.linspace(0, ax.size - 2, _CHECK_CELLS).round().astype(int)
        picks.append(0.5 * (ax[cells] + ax[cells + 1]))
    points = np.stack(np.meshgrid(*picks, indexing="ij"), axis=-1).reshape(-1, table.dim)
    exact = _values_at(locomotor, points).connection
    gap = np.max(np.abs(table.values(points).connection - exact))
    return float(gap / max(float(np.max(np.abs(table.grid_connection))), 1e-300))


def _values_at(locomotor: Locomotor, shapes: Iterable[FloatArray]) -> Any:
    """Connection and metric of a model without closed-form derivatives, shape by shape.

    Its :meth:`~Locomotor.pfaffian_values` have no derivative: ``∂A``/``∂M`` come out zero
    (a table's derivatives are those of its spline).
    """
    from geomotion.locomotion.connection import connection_from_pfaffian

    pfaffian = np.stack([locomotor.pfaffian_values(r) for r in shapes])
    return connection_from_pfaffian(pfaffian, np.zeros(pfaffian.shape + (locomotor.shape_dim,)))


def _read_cache(
    file: Path, axes: tuple[FloatArray, ...], n: int
) -> tuple[FloatArray, FloatArray, float | None] | None:
    """A cached table, its interpolation error (None: not recorded), or None (recompute)."""
    import zipfile
    import zlib

    if not file.is_file():
        return None
    grid = tuple(len(x) for x in axes)
    try:
        with np.load(file, allow_pickle=False) as data:
            a, m = np.asarray(data["connection"]), np.asarray(data["metric"])
            error = float(data["interpolation_error"]) if "interpolation_error" in data else None
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile, zlib.error):
        return None
    shapes_ok = a.shape == grid + (3, n) and m.shape == grid + (n, n)
    if not shapes_ok or not (np.all(np.isfinite(a)) and np.all(np.isfinite(m))):
        return None
    if error is not None and not np.isfinite(error):
        error = None
    return a, m, error


def _write_cache(file: Path, a: FloatArray, m: FloatArray, error: float) -> None:
    """Keep a tabulation for next time; a cache that cannot be written is skipped."""
    from geomotion.outputs import atomic_write

    try:
        with atomic_write(file, "wb") as handle:
            np.savez(handle, connection=a, metric=m, interpolation_error=error)
    except OSError:
        pass  # the cache is an optimisation: a read-only or full disk only costs time later


def build_connection(
    locomotor: Locomotor,
    *,
    frame: str | None = None,
    shape_range: tuple[float, float] | None = None,
    grid: int | None = None,
    cache: bool = True,
    progress: bool | ProgressReport = False,
) -> Connection:
    """The connection of ``locomotor`` in its own frame, or in minimum-perturbation coordinates.

    Parameters
    ----------
    locomotor : Locomotor
        The model (closed form, or ``tabulated``).
    frame : str, optional
        ``None`` (the locomotor's frame) or ``"minimum-perturbation"``.
    shape_range : (float, float), optional
        Box used for tabulation and for the minimum-perturbation frame (default: the model's).
    grid : int, optional
        Points per axis of that box (defaults: 25 for tabulation, 41 for the frame).
    cache : bool
        Use the on-disk cache of tabulations.
    progress : bool or callable
        Show a progress bar while tabulating, or call ``progress(what, done, total)`` as
        the tabulation and the frame's solve advance (for a page or a GUI).

    Returns
    -------
    Connection
        A :class:`LocalConnection` (closed form), a :class:`TabulatedConnection` (tabulated)
        or, in a derived frame, a :class:`ShiftedConnection` of either (with its
        ``frame_change``).
    """
    locomotor = _checked_locomotor(locomotor)
    if frame is not None and not isinstance(frame, str):
        raise InvalidParameterError(f"`frame` must be a frame name, got {type(frame).__name__}")
    if shape_range is not None:
        shape_range = checked_span(shape_range, "shape_range")
    if grid is not None and (grid := whole_number(grid, "grid", minimum=None)) < 4:
        raise InvalidParameterError(f"`grid` must be at least 4 points per axis, got {grid}")
    cache = checked_flag(cache, "cache")
    progress = progress if callable(progress) else checked_flag(progress, "progress")
    span = check_range(shape_range or locomotor.shape_range)
    n = locomotor.shape_dim
    if frame not in (None, locomotor.frame, MINIMUM_PERTURBATION):
        raise InvalidParameterError(
            f"frame {frame!r} must be set when the locomotor is built; here only "
            f"{MINIMUM_PERTURBATION!r} can be derived"
        )
    base: Connection
    if locomotor.tabulated:
        count = grid or TABULATION_GRID
        axes, _ = shape_grid([span] * n, count)
        base = tabulate(locomotor, axes, cache=cache, progress=progress)
    else:
        base = LocalConnection(locomotor)
    if frame != MINIMUM_PERTURBATION:
        return base
    what = f"solving the minimum-perturbation frame of {locomotor.name}"
    if callable(progress):
        progress(what, 0, 1)
    shifted = minimum_perturbation_connection(base, span, grid or FRAME_GRID)
    if callable(progress):
        progress(what, 1, 1)
    return shifted


def _checked_locomotor(value: object) -> Locomotor:
    """A :class:`Locomotor`; a catalogue name or ``.toml`` file is built with its defaults."""
    import os

    if isinstance(value, str | os.PathLike):
        from geomotion.systems.locomotors import get_locomotor

        return get_locomotor(os.fspath(value))
    if not isinstance(value, Locomotor):
        raise InvalidParameterError(
            f"`locomotor` must be a Locomotor (get_locomotor(name)) or a system name, got "
            f"{type(value).__name__}"
        )
    return value


@small_matrix_kernel
def minimum_perturbation_connection(
    base: Connection, span: tuple[float, float], grid: int = FRAME_GRID
) -> ShiftedConnection:
    """``base`` seen from minimum-perturbation coordinates built on a grid.

    The frame's pose is solved on a ``grid × grid`` box and interpolated by a quintic spline
    ``h(r)``; the connection in that frame is evaluated exactly from ``base`` and ``h``
    (:class:`~geomotion.locomotion.shifted_connection.ShiftedConnection`), so every displacement
    is the exact one of the returned frame. How far ``h`` is from the continuum minimiser is
    estimated by solving again on a grid of half the resolution (second order: the error of the
    fine solution is about a third of the difference) and recorded in ``provenance``.

    Parameters
    ----------
    base : Connection
        The connection in the model's own frame.
    span : (float, float)
        Box of every shape variable.
    grid : int
        Points per axis.

    Returns
    -------
    ShiftedConnection
        In frame ``"minimum-perturbation"``, with ``frame_change`` recording ``base`` and the
        frame's pose, and ``provenance["frame"]`` its grid and estimated error.
    """
    check_grid_nodes(grid, base.dim, "the minimum-perturbation frame's grid", "FRAME_NODES")
    if grid < MIN_FRAME_GRID:
        raise InvalidParameterError(
            f"the minimum-perturbation frame's grid needs at least {MIN_FRAME_GRID} points per "
            f"axis (a degree-{POSE_SPLINE_DEGREE} pose spline on it and on the half-resolution "
            f"grid that estimates its error), got {grid}"
        )
    axes, shift, pose = _frame_on_grid(base, span, grid)
    coarse_axes, _, coarse_pose = _frame_on_grid(base, span, (grid + 1) // 2)
    _, mesh = shape_grid([span] * base.dim, grid)
    gap = np.asarray(coarse_pose(mesh.reshape(-1, base.dim))) - shift.pose.reshape(-1, 3)
    provenance = {
        "frame": {
            "grid": [len(a) for a in axes],
            "range": [float(span[0]), float(span[1])],
            "pose_error_translation": float(np.max(np.hypot(gap[:, 0], gap[:, 1]))) / 3.0,
            "pose_error_rotation": float(np.max(np.abs(gap[:, 2]))) / 3.0,
        }
    }
    return ShiftedConnection(
        base,
        FrameChange(base, shift, pose),
        frame=MINIMUM_PERTURBATION,
        provenance=provenance,
    )


def _frame_on_grid(
    base: Connection, span: tuple[float, float], grid: int
) -> tuple[tuple[FloatArray, ...], Any, Any]:
    """Axes, :class:`FrameShift` and pose spline of the minimum-perturbation frame on a grid."""
    from geomotion.locomotion.min_perturbation import minimum_perturbation_frame

    axes, mesh = shape_grid([span] * base.dim, max(grid, 4))
    shift = minimum_perturbation_frame(axes, base.values(mesh).connection)
    return axes, shift, _tensor_spline(axes, shift.pose, POSE_SPLINE_DEGREE)
