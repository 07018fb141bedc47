"""Fit a local connection and a power metric on a shape grid from test motions (ch. 7, §7.1).

Both fits are *local polynomial regressions* on the shape grid: around each grid node ``g`` the
samples get Gaussian kernel weights ``w = exp(−½ Σ_k ((α_k − g_k)/h_k)²)`` (bandwidth ``h``,
default the grid spacing), so samples need not sit on the nodes, and the unknown field is
expanded to ``degree`` in ``u = (α − g)/h`` (default 1, local-linear, which removes the first-order
bias a plain weighted average has where samples are unevenly spread, e.g. at the grid edge).
The value at the node is the constant term of the expansion.

*Connection* (§7.1 steps 1–4): per node, the weighted least-squares solution of
``ξ_s ≈ −(A + Σ_k u_sk A_k + ...) α̇_s`` over the samples ``s``. A degree-0 fit needs at least
``n`` samples (one per shape direction, for each row of A) with independent ``α̇`` near each
node; degree 1 needs ``n (1 + n)``, degree 2 ``n (1 + n + n(n+1)/2)``.

*Power metric* (eqs. 7.4–7.6): ``P² dt² = dαᵀ M_p dα`` with ``M_p = [[a, c/2], [c/2, b]]``
(eq. 7.2) is linear in ``(a, c, b)`` with regressors ``[dα1², dα1 dα2, dα2²]`` — the column order
of eq. 7.5, solved for the unknowns in that order (eq. 7.5 lists them as ``[a, b, c]``, which
does not match its columns, and eq. 7.4 prints the cross term as ``c (dα1²)(dα2²)``, a misprint
of ``c dα1 dα2``: see the errata in :mod:`geomotion.empirical`). The pseudo-inverse of eq. 7.6
is the unweighted, degree-0 special case of the weighted fit here. In ``n`` dimensions the
regressors are ``dα_i dα_j, i ≤ j`` (row-major upper triangle), with coefficient ``M_ii`` or
``2 M_ij``. A degree-0 fit needs ``n(n+1)/2`` samples with independent directions per node.
Fitted metrics are made symmetric positive definite by clipping eigenvalues below a floor.

The result is an :class:`~geomotion.empirical.model.EmpiricalFit`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from itertools import combinations_with_replacement
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

from geomotion._typing import FloatArray
from geomotion.empirical._fit_checks import (
    check_fit_arguments,
    check_fit_coverage,
    check_fit_size,
    fit_bandwidth_spec,
    fit_grid_spec,
    fit_range_spec,
)
from geomotion.empirical.model import FIT_FORMAT, EmpiricalFit
from geomotion.empirical.synthetic import (
    ConnectionSamples,
    PowerSamples,
    read_connection_csv,
    read_power_csv,
)
from geomotion.errors import InvalidParameterError, SolverError
from geomotion.locomotion._arguments import checked_array, checked_path
from geomotion.locomotion.connection import TabulatedConnection

__all__ = [
    "FIT_FORMAT",
    "EmpiricalFit",
    "fit_connection",
    "fit_from_csv",
    "fit_power_metric",
    "fit_samples",
]


#: a kernel width in shape units: one for all axes or one per axis; None for the grid spacing
Bandwidth = float | Sequence[float] | FloatArray | None
#: nodes × samples × regressors handled at once
_CHUNK = 4_000_000


# --------------------------------------------------------------------------------------------
# the local regression


def _axes(axes: Sequence[ArrayLike], n: int) -> tuple[FloatArray, ...]:
    if isinstance(axes, str | bytes) or not isinstance(axes, Sequence | np.ndarray):
        raise InvalidParameterError(f"`axes` must be one array per shape variable, got {axes!r}")
    out = tuple(checked_array(a, f"axes[{k}]") for k, a in enumerate(axes))
    if len(out) != n:
        raise InvalidParameterError(f"need one grid axis per shape variable ({n}), got {len(out)}")
    for k, a in enumerate(out):
        if a.ndim != 1 or len(a) < 2 or not np.all(np.isfinite(a)) or np.any(np.diff(a) <= 0):
            raise InvalidParameterError(
                f"grid axis {k + 1} must be ≥ 2 finite increasing values, got {a.shape} values"
            )
    return out


def _bandwidth(bandwidth: Bandwidth, axes: Sequence[FloatArray]) -> FloatArray:
    if bandwidth is None:
        return np.array([(a[-1] - a[0]) / (len(a) - 1) for a in axes])
    spec = np.asarray(bandwidth, dtype=float)
    if spec.ndim > 1 or spec.size not in (1, len(axes)):
        raise InvalidParameterError(
            f"bandwidth must be one value or one per axis ({len(axes)}), got {spec.shape}"
        )
    h = np.broadcast_to(spec.ravel() if spec.ndim else spec, (len(axes),)).copy()
    if not np.all(np.isfinite(h)) or np.any(h <= 0):
        raise InvalidParameterError(f"bandwidth must be > 0 (one or one per axis), got {bandwidth}")
    return h


def _monomials(u: FloatArray, degree: int) -> FloatArray:
    """``1, u_k, u_k u_l (k ≤ l), ...`` up to ``degree``, stacked on a new last axis."""
    n = u.shape[-1]
    terms = [np.ones(u.shape[:-1])]
    for d in range(1, degree + 1):
        for combo in combinations_with_replacement(range(n), d):
            term = np.ones(u.shape[:-1])
            for k in combo:
                term = term * u[..., k]
            terms.append(term)
    return np.stack(terms, axis=-1)


def _local_fit(
    points: FloatArray,
    regressors: FloatArray,
    targets: FloatArray,
    axes: Sequence[FloatArray],
    h: FloatArray,
    degree: int,
    what: str,
) -> tuple[FloatArray, FloatArray]:
    """Kernel-weighted local-polynomial least squares at every grid node.

    Solves ``targets_s ≈ Σ_j regressors_sj C_j(α_s)`` with each ``C_j`` a polynomial of
    ``degree`` in ``(α − node)/h``; returns the constant terms ``(grid..., f, t)`` and the
    effective number of samples ``(Σw)²/Σw²`` at every node ``(grid...)``.
    """
    if degree not in (0, 1, 2):
        raise InvalidParameterError(f"fit degree must be 0, 1 or 2, got {degree}")
    n = points.shape[1]
    f = regressors.shape[1]
    n_mono = math.comb(n + degree, degree)
    p = n_mono * f
    if len(points) < p:
        raise InvalidParameterError(
            f"fitting {what} needs at least {p} samples for a degree-{degree} fit "
            f"({f} per node for degree 0, one per unknown), got {len(points)}"
        )
    scale = np.sqrt(np.mean(regressors**2, axis=0))
    scale[scale == 0] = 1.0
    x = regressors / scale
    mesh = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)
    grid = mesh.shape[:-1]
    nodes = mesh.reshape(-1, n)
    coef = np.empty((len(nodes), f, targets.shape[1]))
    effective = np.empty(len(nodes))
    chunk = max(1, _CHUNK // max(1, len(points) * p))
    for start in range(0, len(nodes), chunk):
        g = nodes[start : start + chunk]
        u = (points[None, :, :] - g[:, None, :]) / h
        w = np.exp(-0.5 * np.sum(u**2, axis=-1))
        design = (_monomials(u, degree)[..., :, None] * x[None, :, None, :]).reshape(
            len(g), len(points), p
        )
        normal = np.einsum("gs,gsp,gsq->gpq", w, design, design)
        rhs = np.einsum("gs,gsp,st->gpt", w, design, targets)
        sw = np.sum(w, axis=1)
        effective[start : start + len(g)] = sw**2 / np.maximum(np.sum(w**2, axis=1), 1e-300)
        eigval, eigvec = np.linalg.eigh(normal)
        top = np.maximum(eigval[:, -1:], 1e-300)
        bad = ~(eigval[:, 0] > 1e-10 * top[:, 0])
        if np.any(bad):
            k = int(np.flatnonzero(bad)[0])
            where = ", ".join(f"α{i + 1}={v:.4g}" for i, v in enumerate(g[k]))
            raise InvalidParameterError(
                f"too few samples near the node ({where}) to fit {what} there: "
                f"{effective[start + k]:.1f} effective samples within the bandwidth, a "
                f"degree-{degree} fit needs at least {p} with independent motions; widen the "
                "bandwidth, coarsen the grid, shrink the shape range or lower the degree"
            )
        inverse = np.einsum("gpk,gk,gqk->gpq", eigvec, 1.0 / eigval, eigvec)
        solution = inverse @ rhs
        coef[start : start + len(g)] = solution[:, :f, :] / scale[None, :, None]
    return coef.reshape(grid + (f, targets.shape[1])), effective.reshape(grid)


def _grid_and_bandwidth(
    samples_shape: FloatArray, axes: Sequence[ArrayLike], bandwidth: Bandwidth
) -> tuple[tuple[FloatArray, ...], FloatArray]:
    """Checked grid axes for samples at ``samples_shape (S, n)`` and the kernel widths."""
    grid_axes = _axes(axes, samples_shape.shape[1])
    if samples_shape.shape[1] != len(grid_axes):
        raise InvalidParameterError(
            f"samples have {samples_shape.shape[1]} shape variables but the grid {len(grid_axes)}"
        )
    return grid_axes, _bandwidth(bandwidth, grid_axes)


def fit_connection(
    samples: ConnectionSamples,
    axes: Sequence[ArrayLike],
    bandwidth: Bandwidth = None,
    *,
    degree: int = 1,
) -> FloatArray:
    """The local connection A on the grid ``axes`` from test motions (module docstring).

    Parameters
    ----------
    samples : ConnectionSamples
    axes : sequence of array_like
        One increasing axis per shape variable ('ij' grid).
    bandwidth : float or sequence of float, optional
        Gaussian kernel width in shape units, per axis or for all; default the grid spacing.
    degree : int
        Local polynomial degree (0, 1 or 2).

    Returns
    -------
    ndarray, shape=grid + (3, n)
        Rows x, y, θ; ``ξ = −A α̇``.
    """
    grid_axes, h = _grid_and_bandwidth(samples.shape, axes, bandwidth)
    coef, _ = _local_fit(
        samples.shape,
        samples.velocity,
        samples.body_velocity,
        grid_axes,
        h,
        degree,
        "the connection A",
    )
    return np.asarray(-np.swapaxes(coef, -1, -2))


def _pairs(n: int) -> list[tuple[int, int]]:
    return [(i, j) for i in range(n) for j in range(i, n)]


def fit_power_metric(
    samples: PowerSamples,
    axes: Sequence[ArrayLike],
    bandwidth: Bandwidth = None,
    *,
    degree: int = 1,
    spd_floor: float = 1e-3,
) -> tuple[FloatArray, int]:
    """The power metric M_p on the grid ``axes`` from test motions (eqs. 7.4–7.6, module doc).

    Parameters
    ----------
    samples : PowerSamples
    axes : sequence of array_like
        One increasing axis per shape variable ('ij' grid).
    bandwidth : float or sequence of float, optional
        Gaussian kernel width in shape units, per axis or for all; default the grid spacing.
    degree : int
        Local polynomial degree (0, 1 or 2).
    spd_floor : float
        Eigenvalues below ``spd_floor`` times the median (over nodes) largest eigenvalue are
        raised to it, so that every node's metric is positive definite.

    Returns
    -------
    metric : ndarray, shape=grid + (n, n)
    clipped : int
        Number of nodes whose metric needed the floor.
    """
    if not (math.isfinite(spd_floor) and 0 < spd_floor < 1):
        raise InvalidParameterError(f"spd_floor must be in (0, 1), got {spd_floor}")
    grid_axes, h = _grid_and_bandwidth(samples.shape, axes, bandwidth)
    n = samples.dim
    pairs = _pairs(n)
    d = samples.change
    regressors = np.stack([d[:, i] * d[:, j] for i, j in pairs], axis=-1)
    coef, _ = _local_fit(
        samples.shape,
        regressors,
        samples.energy_squared[:, None],
        grid_axes,
        h,
        degree,
        "the power metric",
    )
    metric = np.zeros(coef.shape[:-2] + (n, n))
    for k, (i, j) in enumerate(pairs):
        if i == j:
            metric[..., i, i] = coef[..., k, 0]
        else:
            metric[..., i, j] = metric[..., j, i] = 0.5 * coef[..., k, 0]
    eigval, eigvec = np.linalg.eigh(metric)
    top = float(np.median(eigval[..., -1]))
    if not top > 0:
        raise InvalidParameterError(
            "the fitted power metric is not positive anywhere: check the power data"
        )
    floor = spd_floor * top
    low = eigval < floor
    clipped = int(np.count_nonzero(np.any(low, axis=-1)))
    if clipped:
        eigval = np.maximum(eigval, floor)
        metric = np.einsum("...ik,...k,...jk->...ij", eigvec, eigval, eigvec)
    return 0.5 * (metric + np.swapaxes(metric, -1, -2)), clipped


def _grid_axes(
    points: FloatArray,
    grid: int | Sequence[int],
    shape_range: tuple[float, float] | Sequence[tuple[float, float]] | FloatArray | None,
) -> tuple[FloatArray, ...]:
    n = points.shape[1]
    counts = [int(grid)] * n if isinstance(grid, int | np.integer) else [int(g) for g in grid]
    if len(counts) != n or any(c < 4 for c in counts):
        raise InvalidParameterError(f"grid must be ≥ 4 points per axis ({n} axes), got {grid}")
    if shape_range is None:
        ranges = [
            (float(lo), float(hi)) for lo, hi in zip(points.min(0), points.max(0), strict=True)
        ]
    else:
        spec = np.asarray(shape_range, dtype=float)
        if spec.shape == (2,):
            spec = np.broadcast_to(spec, (n, 2))
        if spec.shape != (n, 2):
            raise InvalidParameterError(
                f"shape_range must be (lo, hi) or one (lo, hi) per axis, got {shape_range}"
            )
        ranges = [(float(lo), float(hi)) for lo, hi in spec]
    axes = []
    for k, ((lo, hi), c) in enumerate(zip(ranges, counts, strict=True)):
        if not (math.isfinite(lo) and math.isfinite(hi) and hi > lo):
            raise InvalidParameterError(
                f"shape range of α{k + 1} must have lo < hi, got [{lo:g}, {hi:g}]"
            )
        axes.append(np.linspace(lo, hi, c))
    return tuple(axes)


def _inside(points: FloatArray, axes: Sequence[FloatArray]) -> NDArray[np.bool_]:
    ok = np.ones(len(points), dtype=bool)
    for k, a in enumerate(axes):
        ok &= (points[:, k] >= a[0]) & (points[:, k] <= a[-1])
    return ok


def fit_samples(
    connection: ConnectionSamples,
    power: PowerSamples | None = None,
    *,
    grid: int | Sequence[int] = 15,
    shape_range: tuple[float, float] | Sequence[tuple[float, float]] | None = None,
    axes: Sequence[ArrayLike] | None = None,
    bandwidth: Bandwidth = None,
    degree: int = 1,
    spd_floor: float = 1e-3,
) -> EmpiricalFit:
    """Fit the connection (and the power metric, if given) on a grid (§7.1, eqs. 7.4–7.6).

    Parameters
    ----------
    connection : ConnectionSamples
        Test motions: shapes, shape velocities, body velocities.
    power : PowerSamples, optional
        Power samples; without them the metric is the identity (``metric_source="identity"``).
    grid : int or sequence of int
        Points per axis (when ``axes`` is not given).
    shape_range : (float, float) or sequence of them, optional
        One ``(lo, hi)`` for every axis or one per axis; default the bounding box of the
        connection samples' shapes.
    axes : sequence of array_like, optional
        The grid axes themselves.
    bandwidth : float or sequence of float, optional
        Gaussian kernel width in shape units, per axis or for all; default the grid spacing.
    degree : int
        Local polynomial degree (0, 1 or 2).
    spd_floor : float
        Relative eigenvalue floor that keeps every node's metric positive definite.

    Returns
    -------
    EmpiricalFit
    """
    degree, spd_floor = check_fit_arguments(connection, power, degree, spd_floor)
    if axes is None:
        grid_axes = _grid_axes(connection.shape, fit_grid_spec(grid), fit_range_spec(shape_range))
    else:
        grid_axes = _axes(axes, connection.dim)
    if any(len(a) < 4 for a in grid_axes):
        raise InvalidParameterError("a fitted grid needs at least 4 points per axis")
    check_fit_size(grid_axes, len(connection) + (0 if power is None else len(power)))
    h = _bandwidth(fit_bandwidth_spec(bandwidth), grid_axes)
    check_fit_coverage(connection.shape, grid_axes, h, "connection")
    if power is not None:
        check_fit_coverage(power.shape, grid_axes, h, "power")
    a = fit_connection(connection, grid_axes, h, degree=degree)
    n = connection.dim
    comments = list(connection.comments)
    if power is None:
        metric = np.broadcast_to(np.eye(n), a.shape[:-2] + (n, n)).copy()
        clipped = 0
        source = "identity"
    else:
        if power.dim != n:
            raise InvalidParameterError(
                f"power data have {power.dim} shape variables, connection data {n}"
            )
        metric, clipped = fit_power_metric(power, grid_axes, h, degree=degree, spd_floor=spd_floor)
        source = "power"
        comments += [c for c in power.comments if c not in comments]
    field_ = TabulatedConnection(
        grid_axes,
        a,
        metric,
        name="empirical",
        frame="empirical",
        kind="viscous",
        shape_labels=tuple(f"α{k + 1}" for k in range(n)),
    )
    inside = _inside(connection.shape, grid_axes)
    if np.any(inside):
        predicted = -np.einsum(
            "sci,si->sc",
            field_.values(connection.shape[inside]).connection,
            connection.velocity[inside],
        )
        residual = connection.body_velocity[inside] - predicted
        rms = tuple(float(v) for v in np.sqrt(np.mean(residual**2, axis=0)))
    else:  # check_fit_coverage refuses a box without samples
        raise InvalidParameterError("no connection sample lies inside the fit box")
    power_rms: float | None = None
    if power is not None:
        inside = _inside(power.shape, grid_axes)
        if np.any(inside):
            m = field_.metric(power.shape[inside])
            d = power.change[inside]
            energy = np.clip(np.einsum("si,sij,sj->s", d, m, d), 0.0, None)
            predicted_power = np.sqrt(energy) / power.dt[inside]
            power_rms = float(np.sqrt(np.mean((power.power[inside] - predicted_power) ** 2)))
        else:
            raise InvalidParameterError("no power sample lies inside the fit box")
    fit = EmpiricalFit(
        axes=grid_axes,
        connection=a,
        metric=metric,
        connection_samples=len(connection),
        power_samples=0 if power is None else len(power),
        connection_residual_rms=rms,
        power_residual_rms=power_rms,
        metric_clipped_nodes=clipped,
        bandwidth=tuple(float(v) for v in h),
        degree=degree,
        metric_source=source,
        comments=tuple(comments),
    )
    where = fit.non_finite()
    if where:  # never returned as a success
        raise SolverError(f"the fit produced non-finite numbers ({', '.join(where)})")
    return fit


def fit_from_csv(
    connection_csv: str | Path,
    power_csv: str | Path | None = None,
    grid: int | Sequence[int] = 15,
    shape_range: tuple[float, float] | Sequence[tuple[float, float]] | None = None,
    *,
    bandwidth: Bandwidth = None,
    degree: int = 1,
    spd_floor: float = 1e-3,
) -> EmpiricalFit:
    """Read the CSV files (formats in :mod:`geomotion.empirical.synthetic`) and fit them.

    Parameters
    ----------
    connection_csv : str or Path
        Connection samples.
    power_csv : str or Path, optional
        Power samples.
    grid : int or sequence of int
        Points per axis.
    shape_range : (float, float) or sequence of them, optional
        Fit box (default: the samples' extent).
    bandwidth : float or sequence of float, optional
        Gaussian kernel width in shape units, per axis or for all; default the grid spacing.
    degree : int
        Local polynomial degree (0, 1 or 2).
    spd_floor : float
        Relative eigenvalue floor that keeps every node's metric positive definite.

    Returns
    -------
    EmpiricalFit
    """
    connection_file = checked_path(connection_csv, "connection_csv")
    if connection_file is None:
        raise InvalidParameterError("`connection_csv` is required (a CSV file of samples)")
    power_file = checked_path(power_csv, "power_csv")
    samples = read_connection_csv(connection_file)
    power = None if power_file is None else read_power_csv(power_file)
    return fit_samples(
        samples,
        power,
        grid=grid,
        shape_range=shape_range,
        bandwidth=bandwidth,
        degree=degree,
        spd_floor=spd_floor,
    )
