"""Ellipse (Tissot) fields of quadratic forms over a chart (figs. 2.2a, 3.1d, 3.4b)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.geometry._metric import check_spd

__all__ = ["EllipseField", "ellipse_field"]


@dataclass(frozen=True)
class EllipseField:
    """Unit ellipses ``{x : xᵀ G x = 1}`` of a field of SPD 2×2 forms ``G``.

    Attributes
    ----------
    centers : ndarray, shape=(..., 2)
    semi_major, semi_minor : ndarray, shape=(...)
        Semi-axis lengths ``1/√λ_min`` and ``1/√λ_max``.
    angle : ndarray, shape=(...)
        Direction of the major axis from the first coordinate axis, rad, in (−π/2, π/2].
    """

    centers: FloatArray
    semi_major: FloatArray
    semi_minor: FloatArray
    angle: FloatArray

    def outline(self, points: int = 60, scale: float = 1.0) -> FloatArray:
        """Closed outlines of the ellipses, ``shape=(..., points, 2)``.

        Parameters
        ----------
        points : int
            Vertices per outline.
        scale : float
            Factor applied to both semi-axes (plot units per unit of the field).

        Returns
        -------
        ndarray, shape=(..., points, 2)
            Closed outlines around the centres, in the chart's units.
        """
        phi = np.linspace(0.0, 2.0 * np.pi, points)
        c, s = np.cos(self.angle)[..., None], np.sin(self.angle)[..., None]
        a = scale * self.semi_major[..., None] * np.cos(phi)
        b = scale * self.semi_minor[..., None] * np.sin(phi)
        x = self.centers[..., 0, None] + c * a - s * b
        y = self.centers[..., 1, None] + s * a + c * b
        return np.stack([x, y], axis=-1)


def ellipse_field(centers: ArrayLike, forms: ArrayLike) -> EllipseField:
    """Ellipse field of SPD forms ``G`` at ``centers``.

    Parameters
    ----------
    centers : array_like, shape=(..., 2)
    forms : array_like, shape=(..., 2, 2)
        For a metric ``M`` the ellipse is the set of unit-cost velocities (Tissot indicatrix);
        for the torque form ``M W M`` (or the everted metric in orthonormal coordinates) it is the
        set of accelerations reachable with unit effort.

    Returns
    -------
    EllipseField
    """
    c = np.asarray(centers, dtype=float)
    g = np.asarray(forms, dtype=float)
    if g.shape[-2:] != (2, 2) or c.shape[-1] != 2:
        raise InvalidParameterError("ellipse fields need 2×2 forms and 2-D centres")
    if not np.all(np.isfinite(c)):
        raise InvalidParameterError("ellipse centres must be finite")
    check_spd(g, "ellipse form")
    eigval, eigvec = np.linalg.eigh(g)
    major = eigvec[..., :, 0]
    angle = np.arctan2(major[..., 1], major[..., 0])
    angle = np.where(angle > np.pi / 2, angle - np.pi, angle)
    angle = np.where(angle <= -np.pi / 2, angle + np.pi, angle)
    return EllipseField(
        centers=np.broadcast_to(c, g.shape[:-2] + (2,)).copy(),
        semi_major=1.0 / np.sqrt(eigval[..., 0]),
        semi_minor=1.0 / np.sqrt(eigval[..., 1]),
        angle=angle,
    )
