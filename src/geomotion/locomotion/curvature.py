"""Constraint curvature functions D(A) (eqs. 4.4–4.5, A.2).

For each pair of shape variables ``i < j`` the curvature 2-form of the connection is

    D_ij = −(∂A_j/∂r_i − ∂A_i/∂r_j) + [A_i, A_j],

with ``A_i`` the i-th column of A (an se(2) element) and the Lie bracket
``[X, Y] = (X_y Y_θ − Y_y X_θ, Y_x X_θ − X_x Y_θ, 0)`` (eq. 4.5). Its sign is fixed by its
meaning: the integral of D over the region a gait encircles counter-clockwise approximates the
gait's net displacement ``(x, y, θ)`` in the body frame (eq. A.2; eq. 4.4 as printed has the
curl with the wrong sign for ``ξ = −A ṙ``, see Errata). For ``n = 2`` there is one pair.
"""

from __future__ import annotations

from itertools import combinations

import numpy as np

from geomotion._typing import FloatArray
from geomotion.locomotion.connection import ConnectionValues

__all__ = ["constraint_curvature", "lie_bracket", "shape_pairs"]


def shape_pairs(n: int) -> list[tuple[int, int]]:
    """The index pairs of D's components, in order.

    Parameters
    ----------
    n : int
        Number of shape variables.

    Returns
    -------
    list of (int, int)
        ``(i, j), i < j``: ``n(n−1)/2`` pairs.
    """
    return list(combinations(range(n), 2))


def lie_bracket(x: FloatArray, y: FloatArray) -> FloatArray:
    """The se(2) Lie bracket (eq. 4.5).

    Parameters
    ----------
    x, y : ndarray, shape=(..., 3)
        Twists ``(v_x, v_y, ω)`` (broadcast together).

    Returns
    -------
    ndarray, shape=(..., 3)
        ``[x, y] = (y_y x_ω − x_y y_ω, x_ω y_x − x_x y_ω, 0)``.
    """
    out = np.zeros(np.broadcast_shapes(x.shape, y.shape))
    out[..., 0] = x[..., 1] * y[..., 2] - y[..., 1] * x[..., 2]
    out[..., 1] = y[..., 0] * x[..., 2] - x[..., 0] * y[..., 2]
    return out


def constraint_curvature(values: ConnectionValues) -> FloatArray:
    """The constraint curvature D = −curl A + [A_i, A_j] (eqs. 4.4–4.5, A.2).

    Parameters
    ----------
    values : ConnectionValues
        ``A (..., 3, n)`` and ``∂A (..., 3, n, n)``.

    Returns
    -------
    ndarray, shape=(..., 3, P)
        Rows x (m), y (m), θ (rad) per unit shape area; ``P = n(n−1)/2`` pairs
        (:func:`shape_pairs`).
    """
    a = values.connection
    da = values.connection_derivative  # [..., c, i, k] = ∂A^c_i/∂r_k
    n = a.shape[-1]
    out = []
    for i, j in shape_pairs(n):
        curl = da[..., :, j, i] - da[..., :, i, j]
        out.append(-curl + lie_bracket(a[..., :, i], a[..., :, j]))
    return np.stack(out, axis=-1)
