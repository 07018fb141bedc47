"""Net displacement of a gait: exact SE(2) reconstruction and the Stokes approximation.

*Exact*: integrate the reconstruction equation ``ġ = g ξ̂``, ``ξ = −A(γ(t)) γ'(t)`` (eq. 4.1) on
SE(2) from the identity over one cycle, in coordinates
by a 4th-order Magnus method with exact SE(2) exponentials (step doubling to a relative
tolerance of 1e-10, piece by piece between the gait's corners).

*Stokes*: the integral of the curvature 2-form D (eqs. 4.4, A.2) over a surface the gait bounds.
We use the cone from the gait's centroid ``c``, ``S(u, t) = c + u (γ(t) − c)``, which is valid in
any shape dimension; in the plane any two such surfaces give the same integral, so for a simple
counter-clockwise gait it is the area integral over the enclosed region (and for a self-crossing
gait it weights each region by its winding number).

*Path length*: ``∫ √(γ'ᵀ M γ') dt`` in the reduced metric (inertia or power).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from geomotion._typing import FloatArray
from geomotion.blas import small_matrix_kernel
from geomotion.errors import SolverError
from geomotion.locomotion.connection import Connection, approximation_errors
from geomotion.locomotion.curvature import constraint_curvature, lie_bracket, shape_pairs
from geomotion.locomotion.defaults import COST_WAYPOINTS  # re-exported
from geomotion.locomotion.gaits import Gait
from geomotion.results import ClosedForm, require_finite
from geomotion.serialization import jsonable

__all__ = [
    "COST_WAYPOINTS",
    "DISPLACEMENT_RTOL",
    "DisplacementResult",
    "displacement",
    "exact_displacement",
    "gait_path_length",
    "net_displacement",
    "se2_compose",
    "se2_inverse",
    "stokes_displacement",
]


def se2_compose(a: FloatArray, b: FloatArray) -> FloatArray:
    """The SE(2) product ``a · b``.

    Parameters
    ----------
    a, b : ndarray, shape=(..., 3)
        Poses ``(x, y, θ)`` (m, m, rad).

    Returns
    -------
    ndarray, shape=(..., 3)
    """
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
    """The SE(2) inverse ``a⁻¹``.

    Parameters
    ----------
    a : ndarray, shape=(..., 3)
        Poses ``(x, y, θ)`` (m, m, rad).

    Returns
    -------
    ndarray, shape=(..., 3)
    """
    c, s = np.cos(a[..., 2]), np.sin(a[..., 2])
    return np.stack(
        [-c * a[..., 0] - s * a[..., 1], s * a[..., 0] - c * a[..., 1], -a[..., 2]], axis=-1
    )


def _body_velocity(connection: Connection, gait: Gait, t: FloatArray) -> FloatArray:
    values = connection.values(gait.point(t))
    return -np.einsum("...ci,...i->...c", values.connection, gait.velocity(t))


def se2_exp(v: FloatArray) -> FloatArray:
    """Group exponential of SE(2) twists as poses.

    Parameters
    ----------
    v : ndarray, shape=(..., 3)
        Twists ``(v_x, v_y, ω)`` (body-frame velocity times time: m, m, rad).

    Returns
    -------
    ndarray, shape=(..., 3)
        Poses ``(x, y, θ)``, m and rad (series expansions for ``|ω| < 1e-6``).
    """
    w = v[..., 2]
    small = np.abs(w) < 1e-6
    safe = np.where(small, 1.0, w)
    a = np.where(small, 1.0 - w**2 / 6.0, np.sin(safe) / safe)  # sin ω / ω
    b = np.where(small, w / 2.0 - w**3 / 24.0, (1.0 - np.cos(safe)) / safe)  # (1 − cos ω) / ω
    return np.stack([a * v[..., 0] - b * v[..., 1], b * v[..., 0] + a * v[..., 1], w], axis=-1)


def _product(poses: FloatArray) -> FloatArray:
    """Ordered product ``p_0 · p_1 ⋯ p_{N−1}`` by pairwise (tree) reduction, vectorised."""
    while poses.shape[0] > 1:
        if poses.shape[0] % 2:
            poses = np.vstack([poses, np.zeros((1, 3))])
        poses = se2_compose(poses[0::2], poses[1::2])
    return poses[0]


def magnus_nodes(start: float, stop: float, steps: int) -> tuple[FloatArray, FloatArray]:
    """The two Gauss nodes ``t∓`` of each of ``steps`` equal Magnus steps on ``[start, stop]``.

    Parameters
    ----------
    start, stop : float
        The phase interval.
    steps : int
        Number of equal steps.

    Returns
    -------
    (ndarray, ndarray), each shape=(steps,)
        The left and right nodes ``c ∓ h √3/6`` of each step (centre ``c``, width ``h``).
    """
    h = (stop - start) / steps
    centres = start + h * (np.arange(steps) + 0.5)
    return centres - h * np.sqrt(3.0) / 6.0, centres + h * np.sqrt(3.0) / 6.0


def magnus_twists(left: FloatArray, right: FloatArray, h: float) -> FloatArray:
    """4th-order Magnus step ``Ω = h/2 (ξ₋ + ξ₊) + (√3/12) h² [ξ₋, ξ₊]``.

    Parameters
    ----------
    left, right : ndarray, shape=(S, 3)
        Body velocities ``ξ₋, ξ₊`` at the two Gauss nodes of each step.
    h : float
        Step width in phase.

    Returns
    -------
    ndarray, shape=(S, 3)
        The step twists ``Ω`` (for :func:`se2_exp`).
    """
    return 0.5 * h * (left + right) + (np.sqrt(3.0) / 12.0) * h**2 * lie_bracket(left, right)


def _magnus_piece(
    connection: Connection, gait: Gait, start: float, stop: float, steps: int
) -> FloatArray:
    """4th-order Magnus integrator on one smooth piece, from the identity.

    With Gauss nodes ``t±`` in each step, ``Ω = h/2 (ξ₋ + ξ₊) + (√3/12) h² [ξ₋, ξ₊]`` and
    ``g ← g · exp(Ω)`` (right-invariant form ``ġ = g ξ̂``). The body velocity depends on the
    phase only, so every node is evaluated in one vectorised call and the product of the step
    exponentials is a tree reduction: no Python loop over steps.
    """
    left, right = magnus_nodes(start, stop, steps)
    xi = _body_velocity(connection, gait, np.concatenate([left, right]))
    return _product(se2_exp(magnus_twists(xi[:steps], xi[steps:], (stop - start) / steps)))


#: relative tolerance of every reported net displacement (:func:`net_displacement`)
DISPLACEMENT_RTOL = 1e-10


@small_matrix_kernel
def exact_displacement(
    connection: Connection, gait: Gait, *, rtol: float = DISPLACEMENT_RTOL, atol: float = 1e-12
) -> FloatArray:
    """Net ``(x, y, θ)`` after one cycle from the identity, by SE(2) reconstruction (eq. 4.1).

    Each smooth piece of the gait is integrated by a 4th-order Magnus method (exact SE(2)
    exponentials) with step doubling until two successive results agree to
    ``atol + rtol·|g|`` after Richardson extrapolation; the pieces are composed on SE(2).

    Parameters
    ----------
    connection : Connection
        A(r) in the body frame the result is expressed in.
    gait : Gait
        The closed shape curve, one cycle over ``t ∈ [0, 1)``.
    rtol, atol : float
        Relative and absolute tolerance of the step doubling.

    Returns
    -------
    ndarray, shape=(3,)
        ``(x, y, θ)`` in m, m, rad, in the connection's body frame.
    """
    g = np.zeros(3)
    breaks = gait.breaks
    for start, stop in zip(breaks[:-1], breaks[1:], strict=True):
        steps = 64
        coarse = _magnus_piece(connection, gait, start, stop, steps)
        while True:
            steps *= 2
            fine = _magnus_piece(connection, gait, start, stop, steps)
            estimate = np.abs(fine - coarse) / 15.0  # error of the extrapolated value is smaller
            if np.all(estimate <= atol + rtol * np.abs(fine)):
                piece = fine + (fine - coarse) / 15.0
                break
            if steps >= 2**18:
                raise SolverError(
                    "reconstruction did not converge; the gait or connection is not smooth enough"
                )
            coarse = fine
        g = se2_compose(g, piece)
    return g


def net_displacement(
    connection: Connection, gait: Gait, *, rtol: float = DISPLACEMENT_RTOL
) -> FloatArray:
    """The net displacement of one cycle in ``connection``'s frame: what every command reports.

    The one function behind ``displacement``, the gait optimizer's reported numbers and the
    studio: :func:`exact_displacement`, except that a connection in a derived frame (its
    ``frame_change``) is integrated in the model's own frame and conjugated by the frame's pose
    at the start shape, ``g' = h(r₀)⁻¹ g h(r₀)`` — exact for closed gaits and any frame.

    Parameters
    ----------
    connection : Connection
        A(r) in the body frame the result is expressed in.
    gait : Gait
        The closed shape curve, one cycle over ``t ∈ [0, 1)``.
    rtol : float, optional
        Relative tolerance of the adaptive Magnus integration (default 1e-10).

    Returns
    -------
    ndarray, shape=(3,)
        ``(x, y, θ)``, m, m, rad.
    """
    change = connection.frame_change
    if change is None:
        return exact_displacement(connection, gait, rtol=rtol)
    start = change.pose_at(gait.point(np.array([0.0])))[0]
    moved = exact_displacement(change.base, gait, rtol=rtol)
    return se2_compose(se2_inverse(start), se2_compose(moved, start))


def stokes_displacement(
    connection: Connection, gait: Gait, *, radial: int = 24, count: int = 256
) -> FloatArray:
    """The Stokes approximation ``∬ D`` over the cone on the gait (module docstring; eq. A.2).

    Parameters
    ----------
    connection : Connection
        A(r) in the body frame the result is expressed in.
    gait : Gait
        The closed shape curve, one cycle over ``t ∈ [0, 1)``.
    radial : int
        Gauss–Legendre nodes along the cone's generators.
    count : int
        Quadrature nodes along the gait.

    Returns
    -------
    ndarray, shape=(3,)
        ``(x, y, θ)`` in m, m, rad.
    """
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
    """Length of the gait in the reduced metric, ``∫ √(γ'ᵀ M γ') dt``.

    Parameters
    ----------
    connection : Connection
        A(r) in the body frame the result is expressed in.
    gait : Gait
        The closed shape curve, one cycle over ``t ∈ [0, 1)``.
    count : int
        Quadrature nodes.

    Returns
    -------
    float
        √J per unit phase (inertia) or √(J·s) (power).
    """
    t, w = gait.quadrature(count)
    v = gait.velocity(t)
    m = connection.metric(gait.point(t))
    speed2 = np.einsum("ti,tij,tj->t", v, m, v)
    return float(np.sum(w * np.sqrt(np.maximum(speed2, 0.0))))


@dataclass(frozen=True)
class DisplacementResult(ClosedForm):
    """Exact and Stokes displacement of one gait cycle.

    Attributes
    ----------
    system, frame, metric_name : str
        Model name, body frame, ``inertia`` or ``power``.
    gait : dict
        The gait's definition (:meth:`Gait.to_dict`).
    exact, stokes : ndarray, shape=(3,)
        Net ``(x, y, θ)`` (m, m, rad) in the body frame at the start of the cycle: SE(2)
        reconstruction (eq. 4.1) and the curvature integral ``∬ D`` (eqs. 4.4, A.2).
    path_length : float
        Gait length in the reduced metric (√J for inertia, √(J·s) for power, per unit time
        parametrisation of the cycle).
    area : float
        Signed area enclosed in the (first, second) shape plane, rad².
    costs : dict or None
        Gait costs at constant phase rate over a unit period (:class:`GaitCosts` entries).
    accuracy : dict
        The stated errors of the model's approximations (a derived frame's pose error, a
        table's interpolation error; :func:`~geomotion.locomotion.connection.approximation_errors`).
    """

    system: str
    frame: str
    metric_name: str
    gait: dict[str, Any]
    exact: FloatArray
    stokes: FloatArray
    path_length: float
    area: float
    costs: dict[str, float] | None = None
    accuracy: dict[str, float] = field(default_factory=dict)

    _how: ClassVar[str] = "4th-order Magnus reconstruction (rtol 1e-10) and Stokes cone quadrature"

    @property
    def stokes_error(self) -> FloatArray:
        """The Stokes approximation's error.

        Returns
        -------
        ndarray, shape=(3,)
            ``stokes − exact`` (m, m, rad).
        """
        return self.stokes - self.exact

    def to_dict(self) -> dict[str, Any]:
        """Plain numbers for ``--json``.

        Returns
        -------
        dict
            ``system``, ``frame``, ``gait``, ``exact``, ``stokes``, ``stokes_error``,
            ``path_length``, ``metric``, ``area``, when computed ``costs``, then the
            :attr:`accuracy` entries (e.g. ``frame_pose_error_rotation``).
        """
        return {
            "system": self.system,
            "frame": self.frame,
            "gait": self.gait,
            "exact": jsonable(self.exact),
            "stokes": jsonable(self.stokes),
            "stokes_error": jsonable(self.stokes_error),
            "path_length": self.path_length,
            "metric": self.metric_name,
            "area": self.area,
            **({"costs": self.costs} if self.costs is not None else {}),
            **self.accuracy,
        }

    def summary(self) -> str:
        """The text ``geomotion displacement`` prints.

        Returns
        -------
        str
        """

        def row(v: FloatArray) -> str:
            return "  ".join(f"{x: .6g}" for x in v)

        lines = [
            f"{self.system}, {self.gait.get('kind')} gait, frame {self.frame}",
            "  exact  (x, y, θ) = " + row(self.exact),
            "  stokes (x, y, θ) = " + row(self.stokes),
            f"  {self.metric_name} path length = {self.path_length:.6g}",
        ]
        if self.costs is not None:
            c = self.costs
            lines.append(
                f"  inertial costs (unit period): C_i = {c['cost_pointwise']:.6g}, "
                f"C_ii = {c['cost_mean_effort']:.6g}, C∞ = {c['cost_time_optimal']:.6g}, "
                f"∫‖τ‖² = {c['torque_squared']:.6g}"
            )
        return "\n".join(lines)


@small_matrix_kernel
def displacement(
    connection: Connection, gait: Gait, *, waypoints: int | None = None
) -> DisplacementResult:
    """Exact and Stokes displacement and the metric length of ``gait`` (the front door).

    A connection in a derived frame (its ``frame_change``) is integrated in the model's own
    frame and conjugated into the derived one.

    Parameters
    ----------
    connection : Connection
        A(r) in the body frame the result is expressed in.
    gait : Gait
        The closed shape curve, one cycle over ``t ∈ [0, 1)``.
    waypoints : int, optional
        With it, the gait is also paced at constant phase rate over a unit period and its
        gait costs (:func:`~geomotion.locomotion.gait_costs.gait_costs`) are added.

    Returns
    -------
    DisplacementResult
    """
    from geomotion.errors import InvalidParameterError
    from geomotion.locomotion._arguments import checked_connection, checked_gait
    from geomotion.locomotion._limits import check_waypoints
    from geomotion.validation import whole_number

    connection, gait = checked_connection(connection), checked_gait(gait)
    if waypoints is not None:
        check_waypoints(whole_number(waypoints, "waypoints", minimum=3))
    if gait.dim != connection.dim:
        raise InvalidParameterError(
            f"gait has {gait.dim} shape variables but {connection.name} has {connection.dim}"
        )
    stokes = stokes_displacement(connection, gait)
    exact = net_displacement(connection, gait)
    costs = None
    if waypoints is not None:
        from geomotion.locomotion.gait_costs import gait_costs
        from geomotion.locomotion.paced_gait import PacedGait

        costs = gait_costs(connection, PacedGait.from_gait(gait, waypoints)).to_dict()
    result = DisplacementResult(
        costs=costs,
        system=connection.name,
        frame=connection.frame,
        metric_name="inertia" if connection.kind == "inertial" else "power",
        gait=gait.to_dict(),
        exact=exact,
        stokes=stokes,
        path_length=gait_path_length(connection, gait),
        area=gait.signed_area(),
        accuracy=approximation_errors(connection),
    )
    return require_finite(result, "the displacement")
