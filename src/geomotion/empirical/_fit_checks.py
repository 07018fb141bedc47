"""What :func:`~geomotion.empirical.fit.fit_samples` checks before it fits (issue 12).

* the arguments' types (samples objects, integer grids, numeric ranges and bandwidths);
* the size of the work, against two ceilings with ``GEOMOTION_MAX_<NAME>`` overrides:
  :data:`MAX_FIT_NODES` grid nodes (memory) and :data:`MAX_FIT_WORK` nodes × samples (time:
  the kernel regression visits every sample at every node, measured at about 0.6 µs per
  node-sample for both fits, so the ceiling is about 30 s);
* the data's *coverage* of the grid: every node must have a sample within
  :data:`FIT_COVERAGE_BANDWIDTHS` kernel widths, and the box must hold samples. Further away the
  local regression extrapolates from the kernel's far tail (``--range 100,200`` on data spanning
  ±6 gave NaN residuals and a model clipped at every node).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.empirical.synthetic import ConnectionSamples, PowerSamples
from geomotion.errors import InvalidParameterError
from geomotion.limits import check_size
from geomotion.locomotion._arguments import checked_array, checked_instance
from geomotion.validation import bounded_scalar, whole_number

__all__ = [
    "FIT_COVERAGE_BANDWIDTHS",
    "MAX_FIT_NODES",
    "MAX_FIT_WORK",
    "check_fit_arguments",
    "check_fit_coverage",
    "check_fit_size",
    "fit_bandwidth_spec",
    "fit_grid_spec",
    "fit_range_spec",
]

#: most grid nodes of a fit (``GEOMOTION_MAX_FIT_NODES``): 1000 × 1000 in two shape variables,
#: whose fitted arrays and splines take a few hundred MB
MAX_FIT_NODES = 1_000_000
#: most grid nodes × samples (``GEOMOTION_MAX_FIT_WORK``): about 30 s of fitting on one core
MAX_FIT_WORK = 50_000_000
#: a grid node must have a sample within this many kernel widths (weight e^(−4.5) ≈ 1 %)
FIT_COVERAGE_BANDWIDTHS = 3.0


def check_fit_arguments(
    connection: Any, power: Any, degree: Any, spd_floor: Any
) -> tuple[int, float]:
    """Refuse samples that are not sample objects and a degree or floor that is not a number.

    Parameters
    ----------
    connection, power : Any
        What the caller passed as the connection samples and the power samples (or None).
    degree, spd_floor : Any
        The local polynomial degree and the eigenvalue floor.

    Returns
    -------
    degree : int
    spd_floor : float
    """
    hint = "read a CSV with read_connection_csv or fit it with fit_from_csv"
    checked_instance(connection, "connection", ConnectionSamples, hint)
    if power is not None:
        checked_instance(power, "power", PowerSamples, "read a CSV with read_power_csv")
    return whole_number(degree, "degree", minimum=None), bounded_scalar(spd_floor, "spd_floor")


def fit_grid_spec(grid: Any) -> int | list[int]:
    """``grid`` as an integer or a list of integers (one per axis).

    Parameters
    ----------
    grid : Any
        Points per axis as the caller gave them.

    Returns
    -------
    int or list of int
    """
    if isinstance(grid, Sequence | np.ndarray) and not isinstance(grid, str | bytes):
        return [whole_number(g, "grid", minimum=None) for g in grid]
    return whole_number(grid, "grid", minimum=None)


def fit_range_spec(shape_range: Any) -> FloatArray | None:
    """``shape_range`` as a float array (``(2,)`` or ``(n, 2)``; shapes checked by the caller).

    Parameters
    ----------
    shape_range : Any
        ``None``, ``(lo, hi)`` or one ``(lo, hi)`` per axis.

    Returns
    -------
    ndarray or None
    """
    return None if shape_range is None else checked_array(shape_range, "shape_range")


def fit_bandwidth_spec(bandwidth: Any) -> FloatArray | None:
    """``bandwidth`` as a float array (one value or one per axis), or None.

    Parameters
    ----------
    bandwidth : Any
        Kernel width(s) as the caller gave them.

    Returns
    -------
    ndarray or None
    """
    return None if bandwidth is None else checked_array(bandwidth, "bandwidth")


def check_fit_size(axes: Sequence[FloatArray], samples: int) -> None:
    """Refuse a grid with too many nodes, or too many nodes × samples (module docstring).

    Parameters
    ----------
    axes : sequence of ndarray
        The fit grid's axes.
    samples : int
        Connection plus power samples.
    """
    nodes = math.prod(len(a) for a in axes)
    grid = "×".join(str(len(a)) for a in axes)
    check_size(
        nodes,
        f"the fit grid's nodes ({grid})",
        "FIT_NODES",
        MAX_FIT_NODES,
        "each node holds a fitted connection, metric and their splines",
    )
    check_size(
        nodes * samples,
        f"fit grid nodes × samples ({grid} × {samples})",
        "FIT_WORK",
        MAX_FIT_WORK,
        f"the fit visits every sample at every node: about {nodes * samples * 6e-7:.3g} s",
    )


def check_fit_coverage(
    points: FloatArray, axes: Sequence[FloatArray], bandwidth: FloatArray, kind: str
) -> None:
    """Refuse a fit box the samples do not cover (module docstring).

    Parameters
    ----------
    points : ndarray, shape=(S, n)
        The samples' shapes, rad.
    axes : sequence of ndarray
        The fit grid's axes.
    bandwidth : ndarray, shape=(n,)
        The kernel widths, rad.
    kind : str
        ``"connection"`` or ``"power"``, for the message.
    """
    from scipy.spatial import cKDTree

    lows, highs = points.min(axis=0), points.max(axis=0)
    extent = ", ".join(
        f"α{k + 1} ∈ [{lo:.4g}, {hi:.4g}]"
        for k, (lo, hi) in enumerate(zip(lows, highs, strict=True))
    )
    box = ", ".join(f"α{k + 1} ∈ [{a[0]:.4g}, {a[-1]:.4g}]" for k, a in enumerate(axes))
    inside = np.ones(len(points), dtype=bool)
    for k, a in enumerate(axes):
        inside &= (points[:, k] >= a[0]) & (points[:, k] <= a[-1])
    if not np.any(inside):
        raise InvalidParameterError(
            f"no {kind} sample lies inside the fit box ({box}); the samples span {extent}: "
            "choose a shape range inside the data"
        )
    mesh = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, len(axes))
    distance, _ = cKDTree(points / bandwidth).query(mesh / bandwidth)
    worst = int(np.argmax(distance))
    if distance[worst] > FIT_COVERAGE_BANDWIDTHS:
        node = ", ".join(f"α{k + 1}={v:.4g}" for k, v in enumerate(mesh[worst]))
        raise InvalidParameterError(
            f"the {kind} samples do not cover the fit box ({box}): the node ({node}) is "
            f"{distance[worst]:.3g} kernel widths from the nearest sample (at most "
            f"{FIT_COVERAGE_BANDWIDTHS:g}); the samples span {extent}: choose a shape range "
            "inside the data or a coarser grid"
        )
