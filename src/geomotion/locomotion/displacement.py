"""Net displacement of a gait: exact SE(2) reconstruction and the Stokes approximation.

*Exact*: integrate the reconstruction equation ``ġ = g ξ̂``, ``ξ = −A(γ(t)) γ'(t)`` (eq. 4.1) on
SE(2) from the identity over one cycle, in coordinates
``ẋ = cos θ ξx − sin θ ξy, ẏ = sin θ ξx + cos θ ξy, θ̇ = ξθ`` (DOP853, tight tolerances,
restarted at the gait's corners).

*Stokes*: the integral of the curvature 2-form D (eqs. 4.4, A.2) over a surface the gait bounds.
We use the cone from the gait's centroid ``c``, ``S(u, t) = c + u (γ(t) − c)``, which is valid in
any shape dimension; in the plane any two such surfaces give the same integral, so for a simple
counter-clockwise gait it is the area integral over the enclosed region (and for a self-crossing
gait it weights each region by its winding number).

*Path length*: ``∫ √(γ'ᵀ M γ') dt`` in the reduced metric (inertia or power).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.integrate import solve_ivp

from geomotion.errors import SolverError
from geomotion.locomotion.connection import Connection
from geomotion.locomotion.curvature import constraint_curvature, shape_pairs
from geomotion.locomotion.gaits import Gait

__all__ = [
    "DisplacementResult",
    "displacement",
    "exact_displacement",
    "gait_path_length",
    "se2_compose",
    "se2_inverse",
    "stokes_displacement",
]

FloatArray = NDArray[np.float64]


def se2_compose(a: FloatArray, b: FloatArray) -> FloatArray:
    """``a · b`` for poses ``(x, y, θ)``."""
    c, s = np.cos(a[..., 2]), np.sin(a[..., 2])
    return np.stack(
        [
            a[..., 0] + c * b[..., 0] - s * b[..., 1],
            a[..., 1] + s * b[..., 0] + c * b[..., 1],
            a[..., 2] + b[..., 2],
        ],
        axis=-1,
    )


def se2_inverse(a: FloatArray) -> FloatArray:
    """``a⁻¹`` for poses ``(x, y, θ)``."""
    c, s = np.cos(a[..., 2]), np.sin(a[..., 2])
    return np.stack(
        [-c * a[..., 0] - s * a[..., 1], s * a[..., 0] - c * a[..., 1], -a[..., 2]], axis=-1
    )


def _body_velocity(connection: Connection, gait: Gait, t: FloatArray) -> FloatArray:
    values = connection.values(gait.point(t))
    return -np.einsum("...ci,...i->...c", values.connection, gait.velocity(t))


def exact_displacement(
    connection: Connection, gait: Gait, *, rtol: float = 1e-10, atol: float = 1e-12
) -> FloatArray:
    """Net ``(x, y, θ)`` after one cycle from the identity, in the connection's body frame."""

    def rhs(t: float, g: FloatArray) -> FloatArray:
        xi = _body_velocity(connection, gait, np.array(t))
        c, s = np.cos(g[2]), np.sin(g[2])
        return np.array([c * xi[0] - s * xi[1], s * xi[0] + c * xi[1], xi[2]])

    g = np.zeros(3)
    breaks = gait.breaks
    for start, stop in zip(breaks[:-1], breaks[1:], strict=True):
        # stay strictly inside each smooth piece so one-sided velocities are used at corners
        span = stop - start
        sol = solve_ivp(
            rhs,
            (start + 1e-13 * span, stop - 1e-13 * span),
            g,
            method="DOP853",
            rtol=rtol,
            atol=atol,
            max_step=span / 8,
        )
        if not sol.success:
            raise SolverError(f"reconstruction did not integrate: {sol.message}")
        g = sol.y[:, -1]
    return g


def stokes_displacement(
    connection: Connection, gait: Gait, *, radial: int = 24, count: int = 256
) -> FloatArray:
    """``∬ D`` over the cone on the gait (module docstring), ``(x, y, θ)``."""
    gait.require_area()
    t, wt = gait.quadrature(count)
    u, wu = np.polynomial.legendre.leggauss(radial)
    u, wu = 0.5 * (u + 1.0), 0.5 * wu
    points = gait.point(t)
    centre = np.sum(wt[:, None] * points, axis=0)
    radius = points - centre  # ∂S/∂u
    surface = centre + u[:, None, None] * radius  # (U, T, n)
    d_t = u[:, None, None] * gait.velocity(t)  # ∂S/∂t
    curvature = constraint_curvature(connection.values(surface))  # (U, T, 3, P)
    flux = np.zeros(3)
    for p, (i, j) in enumerate(shape_pairs(gait.dim)):
        area = radius[None, :, i] * d_t[..., j] - radius[None, :, j] * d_t[..., i]  # (U, T)
        flux += np.einsum("u,t,utc,ut->c", wu, wt, curvature[..., p], area)
    return flux


def gait_path_length(connection: Connection, gait: Gait, count: int = 256) -> float:
    """Length of the gait in the reduced metric, ``∫ √(γ'ᵀ M γ') dt``."""
    t, w = gait.quadrature(count)
    v = gait.velocity(t)
    m = connection.metric(gait.point(t))
    speed2 = np.einsum("ti,tij,tj->t", v, m, v)
    return float(np.sum(w * np.sqrt(np.maximum(speed2, 0.0))))


@dataclass(frozen=True)
class DisplacementResult:
    """Exact and Stokes displacement of one gait cycle.

    Attributes
    ----------
    exact, stokes : ndarray, shape=(3,)
        Net ``(x, y, θ)`` (m, m, rad) in the body frame at the start of the cycle.
    path_length : float
        Gait length in the reduced metric (√J for inertia, √(J·s) for power, per unit time
        parametrisation of the cycle).
    area : float
        Signed area enclosed in the (first, second) shape plane, rad².
    """

    system: str
    frame: str
    metric_name: str
    gait: dict[str, Any]
    exact: FloatArray
    stokes: FloatArray
    path_length: float
    area: float

    @property
    def stokes_error(self) -> FloatArray:
        """``stokes − exact``."""
        return self.stokes - self.exact

    def to_dict(self) -> dict[str, Any]:
        """Plain numbers for ``--json``."""
        return {
            "system": self.system,
            "frame": self.frame,
            "gait": self.gait,
            "exact": [float(v) for v in self.exact],
            "stokes": [float(v) for v in self.stokes],
            "stokes_error": [float(v) for v in self.stokes_error],
            "path_length": self.path_length,
            "metric": self.metric_name,
            "area": self.area,
        }


def displacement(connection: Connection, gait: Gait) -> DisplacementResult:
    """Exact and Stokes displacement and the metric length of ``gait``."""
    if gait.dim != connection.dim:
        from geomotion.errors import InvalidParameterError

        raise InvalidParameterError(
            f"gait has {gait.dim} shape variables but {connection.name} has {connection.dim}"
        )
    stokes = stokes_displacement(connection, gait)
    extra = getattr(connection, "extra", {})
    if "base" in extra and "pose" in extra:
        # a derived frame: integrate in the model's own frame, then conjugate by the frame's
        # pose at the start shape (exact for closed gaits: g' = h(r₀)⁻¹ g h(r₀))
        start = extra["pose"](gait.point(np.array([0.0])))[0]
        moved = exact_displacement(extra["base"], gait)
        exact = se2_compose(se2_inverse(start), se2_compose(moved, start))
    else:
        exact = exact_displacement(connection, gait)
    return DisplacementResult(
        system=connection.name,
        frame=connection.frame,
        metric_name="inertia" if connection.kind == "inertial" else "power",
        gait=gait.to_dict(),
        exact=exact,
        stokes=stokes,
        path_length=gait_path_length(connection, gait),
        area=gait.signed_area(),
    )
