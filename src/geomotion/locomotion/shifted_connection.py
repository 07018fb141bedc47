"""A connection seen from a derived body frame, exactly: ``A_new(r)`` from ``A(r)`` and a pose.

A derived body frame (minimum perturbation) sits at the pose ``h(r) = (p_x, p_y, φ)`` in the
model's own frame. Given any smooth ``h`` the new connection is

    A_new^θ  = A^θ − ∂φ/∂r,
    A_new^xy = R(−φ) (A^xy + perp(p) A^θ − ∂p/∂r),    perp(p) = (−p_y, p_x)ᵀ,

(:func:`~geomotion.locomotion.min_perturbation.transform_connection`), and for a closed gait the
displacement in the new frame is the conjugate ``h(r₀)⁻¹ g h(r₀)`` of the old one — *exactly*,
for every ``h``. :class:`ShiftedConnection` evaluates ``A_new`` and its derivative from the base
connection (exact, or the interpolant of a table) and the quintic spline ``h`` of the frame's pose
with the spline's own first and second derivatives. The optimizer's integral of ``−A_new ṙ``
and the conjugated displacement are then two evaluations of one function of the gait: they
agree to the integrators' tolerance. (Before, the new connection was itself tabulated with a
finite-difference Jacobian of the pose and splined again; the two disagreed by ``O(h²)``.)

How far the spline frame is from the continuum minimiser is a separate, stated error:
:func:`frame_error` compares the grid solution with one on every other node.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.locomotion.connection import Connection, ConnectionValues, FrameChange
from geomotion.locomotion.min_perturbation import transform_connection

__all__ = ["ShiftedConnection", "own_frame_connection", "transform_connection_derivative"]


def transform_connection_derivative(
    values: ConnectionValues, pose: FloatArray, jacobian: FloatArray, hessian: FloatArray
) -> FloatArray:
    """``∂A_new/∂r`` of :func:`~geomotion.locomotion.min_perturbation.transform_connection`.

    Parameters
    ----------
    values : ConnectionValues
        The base connection ``A (..., 3, n)`` and ``∂A (..., 3, n, n)``.
    pose : ndarray, shape=(..., 3)
        ``h = (p_x, p_y, φ)`` (m, m, rad).
    jacobian : ndarray, shape=(..., 3, n)
        ``∂h/∂r``.
    hessian : ndarray, shape=(..., 3, n, n)
        ``∂²h/∂r_i∂r_k``.

    Returns
    -------
    ndarray, shape=(..., 3, n, n)
        ``[..., c, i, k] = ∂A_new^c_i/∂r_k``.
    """
    a, da = values.connection, values.connection_derivative
    a_th, da_th = a[..., 2, :], da[..., 2, :, :]
    p, dp, hp = pose[..., :2], jacobian[..., :2, :], hessian[..., :2, :, :]
    perp = np.stack([-p[..., 1], p[..., 0]], axis=-1)  # (..., 2)
    d_perp = np.stack([-dp[..., 1, :], dp[..., 0, :]], axis=-2)  # (..., 2, n)
    m = a[..., :2, :] + perp[..., :, None] * a_th[..., None, :] - dp
    dm = (
        da[..., :2, :, :]
        + perp[..., :, None, None] * da_th[..., None, :, :]
        + d_perp[..., :, None, :] * a_th[..., None, :, None]
        - hp
    )
    c = np.cos(pose[..., 2])[..., None, None]
    s = np.sin(pose[..., 2])[..., None, None]
    dphi = jacobian[..., 2, None, :]  # (..., 1, n): ∂φ/∂r_k
    new_x = (c[..., 0] * m[..., 0, :] + s[..., 0] * m[..., 1, :])[..., :, None]
    new_y = (c[..., 0] * m[..., 1, :] - s[..., 0] * m[..., 0, :])[..., :, None]
    d_x = dphi * new_y + c * dm[..., 0, :, :] + s * dm[..., 1, :, :]
    d_y = -dphi * new_x + c * dm[..., 1, :, :] - s * dm[..., 0, :, :]
    d_th = da_th - hessian[..., 2, :, :]
    return np.stack([d_x, d_y, d_th], axis=-3)


class ShiftedConnection:
    """``base`` seen from the body frame at the pose ``change.pose(r)``: exact for that frame.

    Parameters
    ----------
    base : Connection
        The connection in the model's own frame.
    change : FrameChange
        The derived frame: its pose spline ``h(r)`` relative to ``base``'s frame.
    frame : str
        Name of the derived frame (``"minimum-perturbation"``).
    provenance : dict, optional
        How the frame was made (grid, estimated frame error); read by people and reports.

    Notes
    -----
    The metric is the base's (it does not depend on the body frame, eq. 4.7).
    """

    def __init__(
        self,
        base: Connection,
        change: FrameChange,
        *,
        frame: str,
        provenance: dict[str, Any] | None = None,
    ) -> None:
        self.base: Any = base
        self._change = change
        self.frame_change: FrameChange | None = change
        #: the grid the frame's pose was solved on (uniform axes, one per shape variable)
        self.axes: tuple[FloatArray, ...] = tuple(change.shift.axes)
        self.name = base.name
        self.frame = frame
        self.kind = base.kind
        self.shape_labels = tuple(base.shape_labels)
        self.shape_range = self.base.shape_range
        self.provenance = dict(provenance or {})

    @property
    def dim(self) -> int:
        """Number of shape variables."""
        return int(self.base.dim)

    def values(self, r: ArrayLike) -> ConnectionValues:
        """``A_new``, ``∂A_new`` (from the pose spline's own derivatives), ``M`` and ``∂M``.

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes (rad, or rad/m for serpenoid amplitudes).

        Returns
        -------
        ConnectionValues
            ``A (..., 3, n)``, ``∂A (..., 3, n, n)``, ``M (..., n, n)``, ``∂M (..., n, n, n)``.
        """
        base = self.base.values(r)
        pose, jac, hess = self._change.pose_derivatives(r)
        return ConnectionValues(
            transform_connection(base.connection, pose, jac),
            transform_connection_derivative(base, pose, jac, hess),
            base.metric,
            base.metric_derivative,
        )

    def metric(self, q: ArrayLike) -> FloatArray:
        """The reduced metric (the base's).

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Shapes.

        Returns
        -------
        ndarray, shape=(..., n, n)
            ``M(r)`` (eq. 4.7): kg·m² per rad² (inertia) or W·s per rad² (power).
        """
        return np.asarray(self.base.metric(q))

    def metric_derivative(self, q: ArrayLike) -> FloatArray:
        """The reduced metric's derivative (the base's).

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Shapes.

        Returns
        -------
        ndarray, shape=(..., n, n, n)
            ``[..., i, j, k] = ∂M_ij/∂r_k``.
        """
        return np.asarray(self.base.metric_derivative(q))


def own_frame_connection(connection: Any) -> Any:
    """The connection in the model's own frame under any derived frames of ``connection``.

    Parameters
    ----------
    connection : Connection
        Any connection.

    Returns
    -------
    Connection
        ``connection`` itself unless it is a :class:`ShiftedConnection`, else its base (the
        metric, frame-independent, is that base's).
    """
    while isinstance(connection, ShiftedConnection):
        connection = connection.base
    return connection
