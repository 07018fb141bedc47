"""Added mass of 2-D bodies in an ideal fluid by a boundary-element (panel) method.

The fluid is planar, inviscid and irrotational, at rest at infinity, with zero circulation about
every body (Kanso, Marsden, Rowley & Melli-Huber 2005, *Locomotion of articulated bodies in a
perfect fluid*). The body boundaries move with velocities linear in ``m`` generalised velocities
``u``; the potential ``φ = Σ_k φ_k u_k`` is harmonic outside all bodies with
``∂φ_k/∂n = n·V_k`` (``n`` the outward body normal, pointing into the fluid) and the fluid
kinetic energy is ``T = ½ uᵀ M_f u`` with ``M_f[k, l] = −ρ ∮ φ_k (n·V_l) ds`` (all boundaries).

Method
------
Direct (Green's identity) formulation with constant-strength straight panels on the given
polygons, collocated at panel midpoints. With ``G = log|x − y| / 2π`` and ``φ = O(1/r)`` at
infinity (which holds when the net source strength of all bodies together vanishes; the free
constant at infinity is set to zero, it does not change the energy), a boundary point obeys

    ½ φ(x) + ∮ φ(y) ∂G/∂n_y ds_y = ∮ G(x, y) ∂φ/∂n_y ds_y.

The operator ``½ I + K`` is invertible for any number of bodies: if ``½ μ + K μ = 0`` the
double-layer potential of ``μ`` vanishes inside every body (interior Dirichlet problems), so its
normal derivative vanishes on the boundaries, hence it vanishes outside too (exterior Neumann
problem, decaying) and ``μ`` (its jump) is zero. The constants, which span the null space of
``½ I − K`` (one per body), are no issue here. Panel integrals of ``G`` and ``∂G/∂n_y`` are exact
(closed form: log terms and the subtended angle), the self terms included; one dense LU is shared
by all ``m`` right-hand sides and every step is vectorised over panel pairs.

A panel's normal velocity is ``n·(V_a + V_b)/2`` (mean of its end-vertex velocities). This is the
exact flux of the linearly interpolated velocity, so the net flux of a body equals the rate of
change of its polygon area: zero for rigid motion. The 2-D energy of a net source is infinite,
so a velocity field whose total flux exceeds ``1e-3`` of its total absolute flux raises
:class:`~geomotion.errors.InvalidParameterError`; a smaller residual (the discretisation of an
area-conserving deformation) is removed by a uniform normal velocity on all panels.

Accuracy is second order in the panel length on smooth bodies: a single ellipse matches the
analytic added mass to ~4e-4 (a/b = 10, 96 panels, relative to the largest entry); the discrete
matrix is symmetric only up to the discretisation error (about 4e-5 for close ellipses at 96
panels), and it is symmetrised. Cost: O(N²) memory and time to assemble and O(N³) for the LU,
with N the total number of panels (a few ms for N ≈ 300). Bodies much closer than a panel length
are resolved poorly.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import scipy.linalg as sla
from numpy.typing import ArrayLike, NDArray

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SingularConfigurationError, SolverError
from geomotion.validation import finite_scalar, positive_scalar

__all__ = [
    "crosses_itself",
    "check_separated",
    "ellipse_added_mass",
    "ellipse_chain_added_mass",
    "ellipse_polygon",
    "fluid_mass_matrix",
    "rigid_vertex_velocity",
]


_MIN_COUNT = 8
_FLUX_TOLERANCE = 1e-3
_DEFAULT_CLEARANCE_FRACTION = 0.05
_TWO_PI = 2.0 * np.pi


# --------------------------------------------------------------------------- validation helpers


def _count(value: int, name: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise InvalidParameterError(f"{name} must be an integer ≥ {_MIN_COUNT}, got {value!r}")
    if value < _MIN_COUNT:
        raise InvalidParameterError(f"{name} must be ≥ {_MIN_COUNT}, got {value}")
    return int(value)


def _array(value: ArrayLike, name: str) -> FloatArray:
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InvalidParameterError(f"{name} must be a numeric array") from exc
    if not np.all(np.isfinite(arr)):
        raise InvalidParameterError(f"{name} contains non-finite values")
    return arr


def _point(value: ArrayLike, name: str) -> FloatArray:
    arr = _array(value, name)
    if arr.shape != (2,):
        raise InvalidParameterError(f"{name} must have shape (2,), got {arr.shape}")
    return arr


def _polygon(value: ArrayLike, name: str) -> FloatArray:
    arr = _array(value, name)
    if arr.ndim != 2 or arr.shape[1] != 2 or arr.shape[0] < 3:
        raise InvalidParameterError(f"{name} must have shape (K, 2) with K ≥ 3, got {arr.shape}")
    edges = np.roll(arr, -1, axis=0) - arr
    if np.any(np.hypot(edges[:, 0], edges[:, 1]) == 0.0):
        raise InvalidParameterError(f"{name} has repeated consecutive vertices (zero-length edge)")
    return arr


def _signed_area(polygon: FloatArray) -> float:
    x, y = polygon[:, 0], polygon[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def _rotation(angle: float) -> FloatArray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s], [s, c]])


def _polygons(polygons: Sequence[ArrayLike]) -> list[FloatArray]:
    if isinstance(polygons, np.ndarray) and polygons.ndim == 2:
        raise InvalidParameterError("polygons must be a sequence of (K, 2) arrays, one per body")
    polys = [_polygon(p, f"polygon of body {i + 1}") for i, p in enumerate(polygons)]
    if not polys:
        raise InvalidParameterError("polygons must contain at least one body")
    return polys


# --------------------------------------------------------------------------- geometry


def ellipse_polygon(center: ArrayLike, angle: float, a: float, b: float, count: int) -> FloatArray:
    """Counter-clockwise polygon inscribed in an ellipse.

    Parameters
    ----------
    center : array_like, shape (2,)
        Centre of the ellipse.
    angle : float
        Angle of the body's x axis (the ``a`` axis) from the world x axis, rad.
    a, b : float
        Semi-axes along the body's x and y axes, > 0.
    count : int
        Number of vertices, ≥ 8, at uniform parameter angle (clustered at the tips of slender
        ellipses).

    Returns
    -------
    ndarray, shape (count, 2)
        The vertices, counter-clockwise, the first on the positive ``a`` axis.
    """
    c = _point(center, "center")
    ang = finite_scalar(angle, "angle")
    a = positive_scalar(a, "semi-axis a", "m")
    b = positive_scalar(b, "semi-axis b", "m")
    n = _count(count, "count")
    t = _TWO_PI * np.arange(n) / n
    local = np.column_stack([a * np.cos(t), b * np.sin(t)])
    return c + local @ _rotation(ang).T


def _segment_distances(points: FloatArray, start: FloatArray, end: FloatArray) -> FloatArray:
    """Distances (P, S) from each point to each segment."""
    e = end - start
    ee = np.einsum("ij,ij->i", e, e)
    dx = points[:, None, 0] - start[None, :, 0]
    dy = points[:, None, 1] - start[None, :, 1]
    t = np.clip((dx * e[None, :, 0] + dy * e[None, :, 1]) / ee[None, :], 0.0, 1.0)
    return np.hypot(dx - t * e[None, :, 0], dy - t * e[None, :, 1])


def _crossings(a0: FloatArray, a1: FloatArray, b0: FloatArray, b1: FloatArray) -> NDArray[np.bool_]:
    """Proper crossings (strict orientation changes) of segments ``a0a1`` with ``b0b1``, (A, B)."""
    ex, ey = (a1 - a0).T
    fx, fy = (b1 - b0).T
    # Sides of b's end points w.r.t. the lines of a, and of a's end points w.r.t. the lines of b.
    s0 = ex[:, None] * (b0[None, :, 1] - a0[:, None, 1]) - ey[:, None] * (
        b0[None, :, 0] - a0[:, None, 0]
    )
    s1 = ex[:, None] * (b1[None, :, 1] - a0[:, None, 1]) - ey[:, None] * (
        b1[None, :, 0] - a0[:, None, 0]
    )
    t0 = fx[None, :] * (a0[:, None, 1] - b0[None, :, 1]) - fy[None, :] * (
        a0[:, None, 0] - b0[None, :, 0]
    )
    t1 = fx[None, :] * (a1[:, None, 1] - b0[None, :, 1]) - fy[None, :] * (
        a1[:, None, 0] - b0[None, :, 0]
    )
    return (s0 * s1 < 0.0) & (t0 * t1 < 0.0)


def _inside(point: FloatArray, polygon: FloatArray) -> bool:
    """Whether ``point`` is strictly inside ``polygon`` (crossing number)."""
    a, b = polygon, np.roll(polygon, -1, axis=0)
    straddle = (a[:, 1] > point[1]) != (b[:, 1] > point[1])
    with np.errstate(divide="ignore", invalid="ignore"):
        x_cross = a[:, 0] + (point[1] - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
    return bool(np.count_nonzero(straddle & (point[0] < x_cross)) % 2)


def _non_adjacent(k: int) -> NDArray[np.bool_]:
    """``(k, k)`` mask of edge pairs of a closed ``k``-gon that share no vertex."""
    i = np.arange(k)
    lag = (i[None, :] - i[:, None]) % k
    return (lag > 1) & (lag < k - 1)


def crosses_itself(polygon: ArrayLike) -> bool:
    """Whether two non-adjacent edges of a closed polygon cross properly.

    Parameters
    ----------
    polygon : array_like, shape=(k, 2)
        Vertices (the closing edge implied).

    Returns
    -------
    bool
    """
    p = np.asarray(polygon, dtype=float)
    nxt = np.roll(p, -1, axis=0)
    return bool(np.any(_crossings(p, nxt, p, nxt) & _non_adjacent(len(p))))


def _self_intersecting(polygon: FloatArray) -> bool:
    if crosses_itself(polygon):
        return True
    # A vertex lying on an edge not incident to it.
    nxt = np.roll(polygon, -1, axis=0)
    touch = _segment_distances(polygon, polygon, nxt) == 0.0
    return bool(np.any(touch & _non_adjacent(len(polygon))))


def check_separated(polygons: Sequence[ArrayLike], clearance: float = 0.0) -> None:
    """Check that closed polygons are simple, disjoint and at least ``clearance`` apart.

    Parameters
    ----------
    polygons : sequence of array_like, each shape (K_b, 2)
        Closed polygons (last vertex not repeated), either orientation.
    clearance : float
        Smallest allowed gap (vertex-to-segment distance) between two polygons, ≥ 0.

    Raises
    ------
    SingularConfigurationError
        If two polygons cross, touch, nest or come closer than ``clearance`` (the message names
        the bodies, 1-based), or a polygon is self-intersecting.
    InvalidParameterError
        On malformed input.
    """
    polys = _polygons(polygons)
    clear = finite_scalar(clearance, "clearance")
    if clear < 0.0:
        raise InvalidParameterError(f"clearance must be ≥ 0, got {clearance!r}")
    for i, p in enumerate(polys):
        if _self_intersecting(p):
            raise SingularConfigurationError(f"body {i + 1} is self-intersecting")
    lo = np.array([p.min(axis=0) for p in polys])
    hi = np.array([p.max(axis=0) for p in polys])
    ends = [np.roll(p, -1, axis=0) for p in polys]
    for i in range(len(polys)):
        for j in range(i + 1, len(polys)):
            box_gap = np.maximum(0.0, np.maximum(lo[j] - hi[i], lo[i] - hi[j]))
            if np.hypot(*box_gap) > clear:
                continue  # the bounding boxes are already far enough apart
            pi, pj = polys[i], polys[j]
            if np.any(_crossings(pi, ends[i], pj, ends[j])):
                raise SingularConfigurationError(
                    f"bodies {i + 1} and {j + 1} overlap (their outlines cross)"
                )
            for inner, outer in ((i, j), (j, i)):
                if _inside(polys[inner][0], polys[outer]):
                    raise SingularConfigurationError(
                        f"bodies {i + 1} and {j + 1} overlap "
                        f"(body {inner + 1} lies inside body {outer + 1})"
                    )
            gap = min(
                float(_segment_distances(pi, pj, ends[j]).min()),
                float(_segment_distances(pj, pi, ends[i]).min()),
            )
            if gap <= clear:
                raise SingularConfigurationError(
                    f"bodies {i + 1} and {j + 1} overlap or touch: their gap {gap:.3g} "
                    f"is not above the clearance {clear:.3g}"
                )


# --------------------------------------------------------------------------- boundary elements


def _raw_fluid_mass_matrix(
    polygons: Sequence[ArrayLike],
    vertex_velocity: Sequence[ArrayLike],
    density: float,
    check: bool = True,
) -> FloatArray:
    """The unsymmetrised panel-method matrix ``−ρ ∮ φ_k (n·V_l) ds`` (see fluid_mass_matrix)."""
    rho = positive_scalar(density, "density", "kg/m²")
    polys = _polygons(polygons)
    for i, p in enumerate(polys):
        if _signed_area(p) <= 0.0:
            raise InvalidParameterError(
                f"polygon of body {i + 1} must be counter-clockwise (positive signed area)"
            )
    if isinstance(vertex_velocity, np.ndarray) or len(vertex_velocity) != len(polys):
        raise InvalidParameterError(
            f"vertex_velocity must be a sequence of {len(polys)} arrays, one per body"
        )
    vels = [_array(v, f"vertex_velocity of body {i + 1}") for i, v in enumerate(vertex_velocity)]
    m = vels[0].shape[-1] if vels[0].ndim == 3 else -1
    for i, (p, v) in enumerate(zip(polys, vels, strict=True)):
        if v.shape != (len(p), 2, m) or m < 1:
            raise InvalidParameterError(
                f"vertex_velocity of body {i + 1} must have shape ({len(p)}, 2, m) with the same "
                f"m ≥ 1 for all bodies, got {v.shape}"
            )
    if check:
        check_separated(polys)

    sizes = [len(p) for p in polys]
    starts = np.concatenate([[0], np.cumsum(sizes)[:-1]])
    nxt = np.concatenate(
        [s + np.roll(np.arange(k), -1) for s, k in zip(starts, sizes, strict=True)]
    )
    verts = np.concatenate(polys)
    vel = np.concatenate(vels)
    edge = verts[nxt] - verts
    length = np.hypot(edge[:, 0], edge[:, 1])
    tx, ty = edge[:, 0] / length, edge[:, 1] / length  # tangent; outward normal is (ty, −tx)
    mid = 0.5 * (verts + verts[nxt])
    n = len(length)

    # Row i: collocation point (panel midpoint) i; column j: vertex j (start of panel j).
    dx = verts[None, :, 0] - mid[:, None, 0]
    dy = verts[None, :, 1] - mid[:, None, 1]
    beta = np.arctan2(dy, dx)
    log_r = 0.5 * np.log(dx * dx + dy * dy)
    # Angle subtended by panel j at point i, signed: ∫ ∂/∂n_y log|x − y| ds_y.
    dbeta = beta[:, nxt] - beta
    dbeta -= _TWO_PI * np.round(dbeta / _TWO_PI)
    np.fill_diagonal(dbeta, 0.0)  # principal value on the panel itself
    u0 = dx * tx[None, :] + dy * ty[None, :]  # tangential coordinate of the panel's start
    h = dx * ty[None, :] - dy * tx[None, :]  # (a − x)·n
    # ∫ log|x − y| ds_y over panel j, exact.
    single = (u0 + length[None, :]) * log_r[:, nxt] - u0 * log_r - length[None, :] + h * dbeta
    single *= 1.0 / _TWO_PI
    double = dbeta
    double *= 1.0 / _TWO_PI
    double.flat[:: n + 1] = 0.5

    mean_v = 0.5 * (vel + vel[nxt])
    q = ty[:, None] * mean_v[:, 0, :] - tx[:, None] * mean_v[:, 1, :]  # (n, m)
    flux = length @ q
    # Relative to the total absolute flux, with a round-off floor (e.g. a rotating circle).
    speed = np.max(np.abs(vel), axis=(0, 1))
    scale = _FLUX_TOLERANCE * (np.abs(q).T @ length) + 1e-12 * length.sum() * speed
    bad = np.abs(flux) > scale
    if np.any(bad):
        k = int(np.flatnonzero(bad)[0])
        raise InvalidParameterError(
            f"vertex_velocity column {k} changes the total body area (net flux {flux[k]:.3g}); "
            "the 2-D fluid energy of a net source is infinite"
        )
    q = q - (flux / length.sum())[None, :]

    with np.errstate(all="ignore"):
        lu = sla.lu_factor(double, overwrite_a=True, check_finite=False)
        phi = sla.lu_solve(lu, single @ q, check_finite=False)
        mass = -rho * (phi.T @ (length[:, None] * q))
    if not np.all(np.isfinite(mass)):
        raise SolverError("the boundary-element system is singular (non-finite fluid mass)")
    return np.asarray(mass, dtype=np.float64)


def fluid_mass_matrix(
    polygons: Sequence[ArrayLike], vertex_velocity: Sequence[ArrayLike], density: float
) -> FloatArray:
    """Fluid (added) mass matrix of moving, possibly deforming, polygonal bodies.

    Parameters
    ----------
    polygons : sequence of array_like, each shape (K_b, 2)
        Counter-clockwise closed polygon of each body (last vertex not repeated).
    vertex_velocity : sequence of array_like, each shape (K_b, 2, m)
        World-frame velocity of each vertex per unit generalised velocity ``u_k``. The net area
        rate of all bodies together must vanish (see the module notes).
    density : float
        Fluid density ρ, > 0.

    Returns
    -------
    ndarray, shape (m, m)
        Symmetric ``M_f`` with fluid kinetic energy ``½ uᵀ M_f u``.

    Raises
    ------
    InvalidParameterError
        On malformed input, clockwise polygons or a net source.
    SingularConfigurationError
        If polygons overlap, touch or self-intersect.
    """
    mass = _raw_fluid_mass_matrix(polygons, vertex_velocity, density)
    return 0.5 * (mass + mass.T)


def rigid_vertex_velocity(polygon: ArrayLike, center: ArrayLike, angle: float) -> FloatArray:
    """Vertex velocities of a rigid body per unit body velocity ``(vx, vy, ω)``.

    Parameters
    ----------
    polygon : array_like, shape (K, 2)
        Vertices in world coordinates.
    center : array_like, shape (2,)
        Origin of the body frame.
    angle : float
        Angle of the body frame, rad; ``(vx, vy)`` are in body axes.

    Returns
    -------
    ndarray, shape (K, 2, 3)
        ``[:, :, k]`` is the world velocity ``R (v + ω ẑ × Rᵀ (p − c))`` of each vertex for the
        unit body velocity ``k``.
    """
    p = _polygon(polygon, "polygon")
    c = _point(center, "center")
    rot = _rotation(finite_scalar(angle, "angle"))
    out = np.empty((len(p), 2, 3))
    out[:, :, 0] = rot[:, 0]
    out[:, :, 1] = rot[:, 1]
    d = p - c
    out[:, 0, 2] = -d[:, 1]
    out[:, 1, 2] = d[:, 0]
    return out


def ellipse_added_mass(a: float, b: float, density: float) -> FloatArray:
    """Analytic added mass of an ellipse in its own frame.

    Parameters
    ----------
    a, b : float
        Semi-axes along the body x and y axes, > 0.
    density : float
        Fluid density, > 0.

    Returns
    -------
    ndarray, shape (3, 3)
        ``diag(πρb², πρa², πρ(a² − b²)²/8)`` for body velocity (surge along ``a``, sway, ω).
    """
    a = positive_scalar(a, "semi-axis a", "m")
    b = positive_scalar(b, "semi-axis b", "m")
    rho = positive_scalar(density, "density", "kg/m²")
    return np.diag(
        [np.pi * rho * b * b, np.pi * rho * a * a, np.pi * rho * (a * a - b * b) ** 2 / 8]
    )


def ellipse_chain_added_mass(
    centers: ArrayLike,
    angles: ArrayLike,
    semi_axes: ArrayLike,
    density: float,
    panels: int = 96,
    clearance: float | None = None,
) -> FloatArray:
    """Coupled fluid mass matrix of several rigid ellipses.

    Parameters
    ----------
    centers : array_like, shape (B, 2)
        Ellipse centres.
    angles : array_like, shape (B,)
        Orientation of each ellipse's ``a`` axis, rad.
    semi_axes : array_like, shape (B, 2)
        ``(a, b)`` of each ellipse, > 0.
    density : float
        Fluid density, > 0.
    panels : int
        Panels per ellipse, ≥ 8.
    clearance : float, optional
        Smallest allowed gap between two ellipse polygons; default ``0.05 · min b``.

    Returns
    -------
    ndarray, shape (3B, 3B)
        Symmetric ``M_f`` for the stacked body velocities ``(vx, vy, ω)`` of each ellipse in its
        own frame (x along its ``a`` axis).

    Raises
    ------
    SingularConfigurationError
        If two ellipses overlap or come closer than ``clearance``.
    InvalidParameterError
        On malformed input.
    """
    c = _array(centers, "centers")
    ang = _array(angles, "angles")
    ab = _array(semi_axes, "semi_axes")
    if c.ndim != 2 or c.shape[1] != 2 or c.shape[0] < 1:
        raise InvalidParameterError(f"centers must have shape (B, 2), got {c.shape}")
    count = c.shape[0]
    if ang.shape != (count,):
        raise InvalidParameterError(f"angles must have shape ({count},), got {ang.shape}")
    if ab.shape != (count, 2):
        raise InvalidParameterError(f"semi_axes must have shape ({count}, 2), got {ab.shape}")
    if np.any(ab <= 0.0):
        raise InvalidParameterError("semi_axes must be positive")
    positive_scalar(density, "density", "kg/m²")
    k = _count(panels, "panels")
    clear = (
        _DEFAULT_CLEARANCE_FRACTION * float(ab[:, 1].min())
        if clearance is None
        else finite_scalar(clearance, "clearance")
    )
    polys = [ellipse_polygon(c[i], ang[i], ab[i, 0], ab[i, 1], k) for i in range(count)]
    check_separated(polys, clear)
    vels = []
    for i, p in enumerate(polys):
        v = np.zeros((k, 2, 3 * count))
        v[:, :, 3 * i : 3 * i + 3] = rigid_vertex_velocity(p, c[i], ang[i])
        vels.append(v)
    mass = _raw_fluid_mass_matrix(polys, vels, density, check=False)
    return 0.5 * (mass + mass.T)
