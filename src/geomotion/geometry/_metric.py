"""Metric fields: the mass matrix as a Riemannian metric on a coordinate chart."""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol, runtime_checkable

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, NotPositiveDefiniteError

__all__ = ["MetricField", "FunctionMetric", "as_points", "check_spd"]


@runtime_checkable
class MetricField(Protocol):
    """A smooth field of SPD matrices M(q) over an ``n``-dimensional chart.

    ``metric(q)`` maps ``shape=(..., n)`` to ``shape=(..., n, n)``; ``metric_derivative(q)``
    maps ``shape=(..., n)`` to ``shape=(..., n, n, n)`` with
    ``dmetric[..., i, j, k] = ∂M_ij/∂q_k`` (exact, not finite differences).
    """

    @property
    def dim(self) -> int:
        """Dimension ``n`` of the chart."""
        ...

    def metric(self, q: ArrayLike) -> FloatArray:
        """Metric tensor M(q), ``shape=(..., n, n)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations.

        Returns
        -------
        ndarray, shape=(..., n, n)
            SPD metric tensor.
        """
        ...

    def metric_derivative(self, q: ArrayLike) -> FloatArray:
        """Exact derivative ∂M_ij/∂q_k, ``shape=(..., n, n, n)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations.

        Returns
        -------
        ndarray, shape=(..., n, n, n)
            ``dM[..., i, j, k] = ∂M_ij/∂q_k``.
        """
        ...


class FunctionMetric:
    """A :class:`MetricField` from two vectorised callables.

    Parameters
    ----------
    dim : int
        Chart dimension ``n``.
    metric : callable
        ``q (..., n) -> M (..., n, n)``.
    metric_derivative : callable
        ``q (..., n) -> dM (..., n, n, n)`` with ``dM[..., i, j, k] = ∂M_ij/∂q_k``.
    """

    def __init__(
        self,
        dim: int,
        metric: Callable[[FloatArray], FloatArray],
        metric_derivative: Callable[[FloatArray], FloatArray],
    ) -> None:
        if isinstance(dim, bool) or int(dim) != dim or dim < 1:
            raise InvalidParameterError(f"dim must be an integer ≥ 1, got {dim}")
        self._dim = int(dim)
        self._metric = metric
        self._derivative = metric_derivative

    @property
    def dim(self) -> int:
        """Dimension ``n`` of the chart."""
        return self._dim

    def metric(self, q: ArrayLike) -> FloatArray:
        """Metric tensor M(q), ``shape=(..., n, n)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations.

        Returns
        -------
        ndarray, shape=(..., n, n)
            SPD metric tensor.
        """
        return np.asarray(self._metric(as_points(q, self._dim)), dtype=float)

    def metric_derivative(self, q: ArrayLike) -> FloatArray:
        """Exact derivative ∂M_ij/∂q_k, ``shape=(..., n, n, n)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations.

        Returns
        -------
        ndarray, shape=(..., n, n, n)
            ``dM[..., i, j, k] = ∂M_ij/∂q_k``.
        """
        return np.asarray(self._derivative(as_points(q, self._dim)), dtype=float)


def as_points(q: ArrayLike, dim: int, name: str = "q") -> FloatArray:
    """Return ``q`` as a float array of shape ``(..., dim)``, rejecting bad shapes and NaN.

    Parameters
    ----------
    q : array_like, shape=(..., dim)
        Points.
    dim : int
        Length of the last axis.
    name : str
        Name of ``q`` in error messages.

    Returns
    -------
    ndarray, shape=(..., dim)
        Finite float points.
    """
    arr = np.asarray(q, dtype=float)
    if arr.ndim == 0 or arr.shape[-1] != dim:
        raise InvalidParameterError(
            f"{name} must have shape (..., {dim}), got shape {np.shape(arr)}"
        )
    if not np.all(np.isfinite(arr)):
        raise InvalidParameterError(f"{name} must be finite")
    return arr


def check_spd(matrix: FloatArray, what: str = "mass matrix", rtol: float = 1e-12) -> None:
    """Raise :class:`NotPositiveDefiniteError` unless every matrix in the batch is SPD.

    Parameters
    ----------
    matrix : ndarray, shape=(..., n, n)
        Batch of matrices.
    what : str
        Name used in the message.
    rtol : float
        Smallest eigenvalue allowed, relative to the largest magnitude in each matrix.
    """
    m = np.asarray(matrix, dtype=float)
    if m.ndim < 2 or m.shape[-1] != m.shape[-2] or m.size == 0:
        raise NotPositiveDefiniteError(f"{what} must be a non-empty batch of square matrices")
    if not np.all(np.isfinite(m)):
        raise NotPositiveDefiniteError(f"{what} has non-finite entries")
    if not np.allclose(m, np.swapaxes(m, -1, -2), rtol=1e-9, atol=1e-12 * max(np.abs(m).max(), 1)):
        raise NotPositiveDefiniteError(f"{what} is not symmetric")
    eig = np.linalg.eigvalsh(m)
    scale = np.maximum(np.abs(eig).max(axis=-1), np.finfo(float).tiny)
    bad = eig[..., 0] <= rtol * scale
    if np.any(bad):
        worst = float(np.min(eig[..., 0] / scale))
        raise NotPositiveDefiniteError(
            f"{what} is not positive definite at {int(np.count_nonzero(bad))} point(s) "
            f"(smallest relative eigenvalue {worst:.3g})"
        )
