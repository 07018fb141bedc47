"""The discrete gait problem of §4.6 with exact gradients: displacement, costs, constraints.

A :class:`~geomotion.locomotion.paced_gait.PacedGait` of ``N`` waypoints evenly spaced in time
is joined by the trigonometric interpolant. :class:`GaitProblem` evaluates, with exact
gradients with respect to the waypoints,

* the net displacement ``g`` of one cycle by the 4th-order Magnus scheme of
  :func:`~geomotion.locomotion.exact_displacement` at fixed steps (its gradient by the chain rule
  through ``ξ = −A(r)ṙ``, the Magnus terms, the SE(2) exponentials and the ordered product);
* the cost: the metric path length (drag-dominated systems, §4.3.3) or the mean-effort inertial
  cost ``C_ii = (∫₀¹‖τ‖²dt)^¼`` for a unit period, ``τ = M r̈ + C ṙ`` (its node gradients by
  CasADi automatic differentiation of the same reduced metric: the locomotor's
  :meth:`~geomotion.mechanics.locomotor.Locomotor.pfaffian_casadi` where it declares
  ``casadi_form``, or a B-spline of a tabulated metric);
* the simplicity (star-shape) and shape-bound constraints.

:mod:`~geomotion.locomotion.gait_optimizer` (SLSQP) and :mod:`~geomotion.locomotion.soap_bubble`
(the gradient flow of eq. 4.16) both optimise it.
"""

from __future__ import annotations

from typing import Any
from weakref import WeakKeyDictionary

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.locomotion.connection import Connection, LocalConnection, TabulatedConnection
from geomotion.locomotion.curvature import constraint_curvature
from geomotion.locomotion.paced_gait import trig_matrices
from geomotion.locomotion.reconstruction import (
    DISPLACEMENT_RTOL,
    magnus_nodes,
    magnus_twists,
    se2_exp,
)
from geomotion.locomotion.shifted_connection import own_frame_connection
from geomotion.mechanics.potential_flow import crosses_itself

__all__ = ["REPORT_RTOL", "GaitProblem", "self_intersects"]

#: relative tolerance of the reported displacements (that of
#: :func:`~geomotion.locomotion.reconstruction.net_displacement`, which reports them)
REPORT_RTOL = DISPLACEMENT_RTOL
_C = np.sqrt(3.0) / 12.0
#: Gauss–Legendre nodes along the cone's generators of the Stokes objective
_STOKES_RADIAL = 12


def self_intersects(points: ArrayLike) -> bool:
    """Whether a closed planar polyline crosses itself (non-adjacent edges).

    Parameters
    ----------
    points : array_like, shape=(k, 2)
        Vertices, the closing edge implied.

    Returns
    -------
    bool
    """
    return crosses_itself(points)


def _torque_function(connection: Connection) -> ca.Function:
    """CasADi ``(r, ṙ, r̈) ↦ (‖τ‖², ∂/∂r, ∂/∂ṙ, ∂/∂r̈)`` of the reduced metric."""
    n = connection.dim
    connection = own_frame_connection(connection)  # the metric does not depend on the frame
    if isinstance(connection, LocalConnection) and connection.locomotor.casadi_form:
        sym: Any = ca.SX
        r = sym.sym("r", n)
        m_full = connection.locomotor.pfaffian_casadi(r)
        metric = m_full[3:, 3:] - m_full[:3, 3:].T @ ca.solve(m_full[:3, :3], m_full[:3, 3:])
    elif isinstance(connection, TabulatedConnection):
        sym = ca.MX
        r = sym.sym("r", n)
        axes = [list(map(float, x)) for x in connection.axes]
        grid: FloatArray = np.asarray(connection.grid_metric).reshape(
            tuple(connection.grid_metric.shape[:n]) + (n * n,)
        )
        flat = grid.reshape((-1, n * n), order="F")
        spline = ca.interpolant("M", "bspline", axes, flat.T.ravel(order="F"))
        metric = ca.reshape(spline(r), n, n).T
    else:
        raise InvalidParameterError(f"{connection.name} has no CasADi form for the inertial cost")
    metric = 0.5 * (metric + metric.T)
    rd, rdd = sym.sym("rd", n), sym.sym("rdd", n)
    mrd = metric @ rd
    tau = metric @ rdd + ca.jtimes(mrd, r, rd) - 0.5 * ca.gradient(ca.dot(rd, mrd), r)
    tau2 = ca.dot(tau, tau)
    grads = [ca.gradient(tau2, v) for v in (r, rd, rdd)]
    return ca.Function("torque", [r, rd, rdd], [tau2, *grads])


_TORQUE_FUNCTIONS: WeakKeyDictionary[Connection, dict[int, ca.Function]] = WeakKeyDictionary()


def _mapped_torque_function(connection: Connection, count: int) -> ca.Function:
    """:func:`_torque_function` mapped over ``count`` nodes, built once per connection."""
    built = _TORQUE_FUNCTIONS.setdefault(connection, {})
    if count not in built:
        built[count] = _compiled_torque_function(connection).map(count)
    return built[count]


_COMPILED_TORQUE: WeakKeyDictionary[Connection, ca.Function] = WeakKeyDictionary()
#: CasADi instructions above which the torque function is compiled (the three-link swimmers'
#: closed-form metrics have ≈ 10⁴: interpreted 7.7 ms per 128 nodes, compiled 0.44 ms)
_COMPILE_ABOVE = 2000


def _compiled_torque_function(connection: Connection) -> ca.Function:
    """:func:`_torque_function`, compiled to machine code when large (cached on disk).

    Compiling takes ≈ 2 s once per model (the library is kept under
    :func:`~geomotion.planning._jit.jit_folder`, named after the source); a later process loads
    it in ≈ 25 ms. ``GEOMOTION_JIT=0`` keeps CasADi's interpreter, ``=1`` compiles any size.
    """
    if connection not in _COMPILED_TORQUE:
        from geomotion.planning._jit import compiled, jit_wanted

        fn = _torque_function(connection)
        large = (
            isinstance(fn, ca.Function)
            and fn.is_a("SXFunction")
            and (fn.n_instructions() > _COMPILE_ABOVE)
        )
        _COMPILED_TORQUE[connection] = compiled(fn, jit_wanted(large))
    return _COMPILED_TORQUE[connection]


def _exp_jacobian(v: FloatArray) -> FloatArray:
    """``∂ exp(v) / ∂v`` for twists ``(..., 3)``, shape ``(..., 3, 3)`` (pose coordinates)."""
    w = v[..., 2]
    small = np.abs(w) < 1e-4
    safe = np.where(small, 1.0, w)
    s, c = np.sin(safe), np.cos(safe)
    a = np.where(small, 1 - w**2 / 6, s / safe)
    b = np.where(small, w / 2 - w**3 / 24, (1 - c) / safe)
    da = np.where(small, -w / 3 + w**3 / 30, (safe * c - s) / safe**2)
    db = np.where(small, 0.5 - w**2 / 8, (safe * s - (1 - c)) / safe**2)
    out = np.zeros(v.shape + (3,))
    out[..., 0, 0], out[..., 0, 1], out[..., 0, 2] = a, -b, da * v[..., 0] - db * v[..., 1]
    out[..., 1, 0], out[..., 1, 1], out[..., 1, 2] = b, a, db * v[..., 0] + da * v[..., 1]
    out[..., 2, 2] = 1.0
    return out


def _bracket_jacobians(a: FloatArray, b: FloatArray) -> tuple[FloatArray, FloatArray]:
    """``∂[a, b]/∂a`` and ``∂[a, b]/∂b`` (se(2) bracket of eq. 4.5), ``(..., 3, 3)``."""
    za = np.zeros(a.shape + (3,))
    zb = np.zeros(a.shape + (3,))
    za[..., 0, 1], za[..., 0, 2] = b[..., 2], -b[..., 1]
    za[..., 1, 0], za[..., 1, 2] = -b[..., 2], b[..., 0]
    zb[..., 0, 1], zb[..., 0, 2] = -a[..., 2], a[..., 1]
    zb[..., 1, 0], zb[..., 1, 2] = a[..., 2], -a[..., 0]
    return za, zb


def _table_of(connection: Any) -> TabulatedConnection | None:
    """The table under ``connection`` (through derived frames), or None."""
    base = own_frame_connection(connection)
    return base if isinstance(base, TabulatedConnection) else None


class GaitProblem:
    """The discrete gait problem: displacement, costs and constraints with exact gradients.

    Parameters
    ----------
    connection : Connection
        Two shape variables; the inertial cost needs a CasADi form of the metric (a locomotor
        with ``casadi_form``, or a tabulated connection).
    count : int
        Waypoints ``N``.
    steps_per_waypoint : int
        Fixed Magnus steps per waypoint interval.
    quadrature_per_waypoint : int
        Cost quadrature nodes per waypoint interval.
    shape_range : (float, float), optional
        Bounds of every shape variable (default: the connection's; never shrunk).
    """

    def __init__(
        self,
        connection: Connection,
        count: int,
        *,
        steps_per_waypoint: int = 4,
        quadrature_per_waypoint: int = 4,
        shape_range: tuple[float, float] | None = None,
    ) -> None:
        if connection.dim != 2:
            raise InvalidParameterError("gait optimisation is implemented for two shape variables")
        self.connection = connection
        self.count = int(count)
        self.n = connection.dim
        self._table = _table_of(connection)
        self.bounds = shape_range or connection.shape_range
        steps = steps_per_waypoint * self.count
        self.steps = steps
        self.h = 1.0 / steps
        left, right = magnus_nodes(0.0, 1.0, steps)
        gl, gr = trig_matrices(self.count, left), trig_matrices(self.count, right)
        self._g0 = np.vstack([gl[0], gr[0]])  # (2S, N)
        self._g1 = np.vstack([gl[1], gr[1]])
        quad = quadrature_per_waypoint * self.count
        self.quad = quad
        self._q0, self._q1, self._q2 = trig_matrices(self.count, np.arange(quad) / quad)
        self._torque: ca.Function | None = None
        self._last_displacement: tuple[bytes, tuple[FloatArray, FloatArray]] | None = None

    def _values(self, r: FloatArray) -> Any:
        """Connection values; a table is extended smoothly (its splines' polynomial pieces).

        Only infeasible iterates of the solver ever reach outside it: the bounds keep the
        returned gait inside the user's box (at every phase), and a table covers its box.
        """
        if self._table is None:
            return self.connection.values(r)
        with self._table.extrapolating():
            return self.connection.values(r)

    # --- displacement -------------------------------------------------------------------

    def displacement(self, w: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Net displacement of the fixed-step Magnus scheme and its gradient.

        The last result is kept: the solver asks for it from the objective, the zero-rotation
        constraint and that constraint's Jacobian at the same point.

        Parameters
        ----------
        w : ndarray, shape=(N, n)
            Waypoints (rad), evenly spaced in time over a unit period.

        Returns
        -------
        g : ndarray, shape=(3,)
            ``(x, y, θ)``, m, m, rad.
        dg : ndarray, shape=(3, N, n)
            ``∂g/∂W``.
        """
        key = np.asarray(w, dtype=float).tobytes()
        if self._last_displacement is not None and self._last_displacement[0] == key:
            return self._last_displacement[1]
        result = self._displacement(w)
        self._last_displacement = (key, result)
        return result

    def _displacement(self, w: FloatArray) -> tuple[FloatArray, FloatArray]:
        r, rd = self._g0 @ w, self._g1 @ w
        values = self._values(r)
        a, da = values.connection, values.connection_derivative  # (2S,3,n), (2S,3,n,n)
        xi = -np.einsum("qci,qi->qc", a, rd)
        jr = -np.einsum("qcik,qi->qck", da, rd)  # ∂ξ/∂r
        jd = -a  # ∂ξ/∂ṙ
        s, h = self.steps, self.h
        xl, xr = xi[:s], xi[s:]
        bl, br = _bracket_jacobians(xl, xr)
        omega = magnus_twists(xl, xr, h)
        eye = np.eye(3)
        d_left = 0.5 * h * eye + _C * h**2 * bl
        d_right = 0.5 * h * eye + _C * h**2 * br
        poses = se2_exp(omega)
        dexp = _exp_jacobian(omega)
        prefix, suffix = _products(poses)
        g = prefix[s]
        # ∂g/∂P_k for g = L_k · P_k · R_k (pose coordinates)
        lt = prefix[:s, 2]
        rot_l = np.zeros((s, 3, 3))
        rot_l[:, 0, 0], rot_l[:, 0, 1] = np.cos(lt), -np.sin(lt)
        rot_l[:, 1, 0], rot_l[:, 1, 1] = np.sin(lt), np.cos(lt)
        rot_l[:, 2, 2] = 1.0
        pt = poses[:, 2]
        rx, ry = suffix[1:, 0], suffix[1:, 1]
        inner = np.tile(eye, (s, 1, 1))
        inner[:, 0, 2] = -np.sin(pt) * rx - np.cos(pt) * ry
        inner[:, 1, 2] = np.cos(pt) * rx - np.sin(pt) * ry
        dg_domega = rot_l @ inner @ dexp  # (S, 3, 3)
        dg_dxi = np.concatenate([dg_domega @ d_left, dg_domega @ d_right])  # (2S, 3, 3)
        dg_dr = dg_dxi @ jr  # (2S, 3, n)
        dg_drd = dg_dxi @ jd
        grad = np.einsum("qck,qm->cmk", dg_dr, self._g0) + np.einsum(
            "qck,qm->cmk", dg_drd, self._g1
        )
        return g, grad

    def moved(self, w: FloatArray, direction: str) -> tuple[float, FloatArray]:
        """How far the gait moves in ``direction`` and the gradient of that.

        Parameters
        ----------
        w : ndarray, shape=(N, n)
            Waypoints.
        direction : {'x', 'y', 'theta'}
            ``x``/``y``: the norm of the net translation (m); ``theta``: the net rotation
            (rad, signed).

        Returns
        -------
        value : float
        gradient : ndarray, shape=(N, n)
        """
        g, dg = self.displacement(w)
        if direction == "theta":
            return float(g[2]), dg[2]
        norm = float(np.hypot(g[0], g[1]))
        return norm, (g[0] * dg[0] + g[1] * dg[1]) / max(norm, 1e-300)

    def stokes(self, w: FloatArray) -> tuple[FloatArray, FloatArray]:
        """The Stokes approximation ``∬ D`` over the gait (eq. 4.18) and its gradient (eq. 4.19).

        The area integral is a cone quadrature from the centroid of the quadrature nodes
        (Gauss–Legendre along the generators, the periodic trapezoid rule along the gait); its
        gradient is the boundary integral ``∮ D(φ) (∂φ/∂p × φ') dt`` of eq. 4.19, the
        variation of an area integral with its boundary (exact for the continuous functional;
        the quadrature of the value differs from it by the quadrature error).

        Parameters
        ----------
        w : ndarray, shape=(N, 2)
            Waypoints (rad), evenly spaced in time over a unit period.

        Returns
        -------
        value : ndarray, shape=(3,)
            ``(x, y, θ)`` of ``∬ D``: m, m, rad.
        gradient : ndarray, shape=(3, N, 2)
        """
        r, rd = self._q0 @ w, self._q1 @ w
        weight = 1.0 / self.quad
        u, wu = np.polynomial.legendre.leggauss(_STOKES_RADIAL)
        u, wu = 0.5 * (u + 1.0), 0.5 * wu
        centre = r.mean(axis=0)
        radius = r - centre
        surface = centre + u[:, None, None] * radius[None]  # (U, Q, 2)
        inner = constraint_curvature(self._values(surface))[..., 0]  # (U, Q, 3)
        area = u[:, None] * (radius[:, 0] * rd[:, 1] - radius[:, 1] * rd[:, 0])[None]
        value = np.einsum("u,uqc,uq->c", wu, inner, area) * weight
        edge = constraint_curvature(self._values(r))[..., 0]  # (Q, 3): D on the gait
        normal = np.stack([rd[:, 1], -rd[:, 0]], axis=-1)  # δφ × φ' = δφ · (φ'_y, −φ'_x)
        grad = np.einsum("qc,qk,qm->cmk", edge, normal, self._q0) * weight
        return value, grad

    # --- costs --------------------------------------------------------------------------

    def path_length(self, w: FloatArray) -> tuple[float, FloatArray]:
        """The metric path length ``∫√(ṙᵀMṙ)dt`` and its gradient.

        Parameters
        ----------
        w : ndarray, shape=(N, n)
            Waypoints (rad), evenly spaced in time over a unit period.

        Returns
        -------
        value : float
        gradient : ndarray, shape=(N, n)
        """
        r, rd = self._q0 @ w, self._q1 @ w
        values = self._values(r)
        m, dm = values.metric, values.metric_derivative
        mrd = np.einsum("qij,qj->qi", m, rd)
        speed = np.sqrt(np.maximum(np.einsum("qi,qi->q", rd, mrd), 1e-24))
        d_rd = mrd / speed[:, None]
        d_r = 0.5 * np.einsum("qi,qijk,qj->qk", rd, dm, rd) / speed[:, None]
        weight = 1.0 / self.quad
        grad = (self._q1.T @ d_rd + self._q0.T @ d_r) * weight
        return float(np.sum(speed) * weight), grad

    def cost(self, name: str, w: FloatArray) -> tuple[float, FloatArray]:
        """The cost ``name`` and its gradient.

        Parameters
        ----------
        name : {'pathlength', 'inertial'}
            Path length, or the mean-effort cost ``C_ii``.
        w : ndarray, shape=(N, n)
            Waypoints (rad), evenly spaced in time over a unit period.

        Returns
        -------
        value : float
        gradient : ndarray, shape=(N, n)
        """
        return self.path_length(w) if name == "pathlength" else self.mean_effort(w)

    def mean_effort(self, w: FloatArray) -> tuple[float, FloatArray]:
        """The mean-effort cost ``C_ii = (∫₀¹‖τ‖²dt)^¼`` (unit period) and its gradient.

        Parameters
        ----------
        w : ndarray, shape=(N, n)
            Waypoints (rad), evenly spaced in time over a unit period.

        Returns
        -------
        value : float
        gradient : ndarray, shape=(N, n)
        """
        if self._torque is None:
            self._torque = _mapped_torque_function(self.connection, self.quad)
        r, rd, rdd = self._q0 @ w, self._q1 @ w, self._q2 @ w
        tau2, gr, grd, grdd = (np.asarray(v) for v in self._torque(r.T, rd.T, rdd.T))
        weight = 1.0 / self.quad
        energy = float(np.sum(tau2) * weight)
        d_energy = (self._q0.T @ gr.T + self._q1.T @ grd.T + self._q2.T @ grdd.T) * weight
        value = max(energy, 1e-300) ** 0.25
        return value, 0.25 * value / max(energy, 1e-300) * d_energy

    # --- simplicity and bounds ------------------------------------------------------------

    def star_constraints(self, w: FloatArray, orientation: float) -> tuple[FloatArray, FloatArray]:
        """Signed cross products about the centroid (≥ 0 keeps the gait star-shaped).

        Parameters
        ----------
        w : ndarray, shape=(N, n)
            Waypoints (rad), evenly spaced in time over a unit period.
        orientation : float
            ``+1`` for a counter-clockwise gait, ``−1`` for clockwise.

        Returns
        -------
        values : ndarray, shape=(Q,)
            One per quadrature node.
        jacobian : ndarray, shape=(Q, N, n)
        """
        r = self._q0 @ w
        q = self.quad
        centre = r.mean(axis=0)
        rel = r - centre
        nxt = np.roll(rel, -1, axis=0)
        cross = orientation * (rel[:, 0] * nxt[:, 1] - rel[:, 1] * nxt[:, 0])
        # ∂cross/∂r at node j and j+1; the centroid's share is −1/q per node on both
        d_rel = orientation * np.stack([nxt[:, 1], -nxt[:, 0]], axis=1)
        d_nxt = orientation * np.stack([-rel[:, 1], rel[:, 0]], axis=1)
        # the Jacobian through r = Q0 w, without forming the (Q, Q, 2) one in r: O(Q N n)
        q0 = self._q0
        jac = (
            d_rel[:, None, :] * q0[:, :, None]
            + d_nxt[:, None, :] * np.roll(q0, -1, axis=0)[:, :, None]
        )
        jac -= ((d_rel + d_nxt) / q)[:, None, :] * q0.sum(axis=0)[None, :, None]
        return cross, jac

    def curve(self, w: FloatArray) -> FloatArray:
        """The gait at the quadrature nodes.

        Parameters
        ----------
        w : ndarray, shape=(N, n)
            Waypoints (rad), evenly spaced in time over a unit period.

        Returns
        -------
        ndarray, shape=(Q, n)
        """
        return self._q0 @ w

    # --- bounds of the continuous curve --------------------------------------------------

    def bound_times(self, extra: FloatArray | None = None) -> FloatArray:
        """Phases at which the shape bounds are imposed: the quadrature nodes and ``extra``.

        Parameters
        ----------
        extra : ndarray, optional
            Further phases in ``[0, 1)`` (where the curve bulged out between nodes).

        Returns
        -------
        ndarray, shape=(K,)
        """
        nodes = np.arange(self.quad) / self.quad
        return nodes if extra is None or extra.size == 0 else np.concatenate([nodes, extra])

    def bound_matrix(self, times: FloatArray) -> FloatArray:
        """``∂(curve at times, flattened)/∂(waypoints, flattened)`` (constant: the curve is linear).

        Parameters
        ----------
        times : ndarray, shape=(K,)
            Phases in ``[0, 1)``.

        Returns
        -------
        ndarray, shape=(K n, N n)
        """
        return np.asarray(np.kron(trig_matrices(self.count, times)[0], np.eye(self.n)), dtype=float)

    def bound_excess(
        self, w: FloatArray, samples_per_waypoint: int = 64
    ) -> tuple[float, FloatArray]:
        """How far the continuous curve leaves the bounds, and where.

        The curve is sampled densely and each sample beyond a bound refined by Newton steps on
        the coordinate's trigonometric polynomial (its local extremum).

        Parameters
        ----------
        w : ndarray, shape=(N, n)
            Waypoints.
        samples_per_waypoint : int
            Dense samples per waypoint interval.

        Returns
        -------
        excess : float
            ``max(curve − hi, lo − curve)`` over the cycle (≤ 0 when inside), rad.
        times : ndarray
            Phases of the local extrema that lie beyond a bound.
        """
        lo, hi = self.bounds
        t = np.arange(samples_per_waypoint * self.count) / (samples_per_waypoint * self.count)
        c0 = trig_matrices(self.count, t)[0] @ w
        over = np.maximum(c0 - hi, lo - c0)  # (T, n)
        peaks = []
        for k in range(self.n):
            col = over[:, k]
            local = (col >= np.roll(col, 1)) & (col >= np.roll(col, -1)) & (col > 0)
            for t0 in t[local]:
                peaks.append(self._extremum(w, k, float(t0)))
        if not peaks:
            return float(np.max(over)), np.zeros(0)
        times = np.array([p[0] for p in peaks])
        return max(float(np.max(over)), max(p[1] for p in peaks)), times % 1.0

    def _extremum(self, w: FloatArray, k: int, t0: float) -> tuple[float, float]:
        """Newton steps to the extremum of coordinate ``k`` near ``t0``: (phase, excess)."""
        lo, hi = self.bounds
        t = t0
        for _ in range(8):
            m0, m1, m2 = trig_matrices(self.count, np.array([t]))
            d1, d2 = float((m1 @ w)[0, k]), float((m2 @ w)[0, k])
            if d2 == 0.0:
                break
            t = t - d1 / d2
        value = float((trig_matrices(self.count, np.array([t]))[0] @ w)[0, k])
        return t, max(value - hi, lo - value)


def _products(poses: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Every prefix ``P_0 ⋯ P_{k−1}`` and suffix ``P_k ⋯ P_{S−1}`` of a product of SE(2) poses.

    Vectorised: the prefix angles are a cumulative sum Θ_k and its translations the cumulative
    sum of ``R(Θ_j) p_j``; the suffix is ``prefix_k⁻¹ · g`` with ``g`` the whole product, i.e.
    ``(R(−Θ_k)(t_g − t_k), θ_g − Θ_k)``.

    Parameters
    ----------
    poses : ndarray, shape=(S, 3)
        ``(x, y, θ)`` of each factor (m, m, rad).

    Returns
    -------
    prefix, suffix : ndarray, shape=(S + 1, 3)
        ``prefix[0]`` and ``suffix[S]`` are the identity; ``prefix[S] = suffix[0]`` is the product.
    """
    s = poses.shape[0]
    theta = np.concatenate([[0.0], np.cumsum(poses[:, 2])])
    c, n = np.cos(theta[:-1]), np.sin(theta[:-1])
    moved = np.stack([c * poses[:, 0] - n * poses[:, 1], n * poses[:, 0] + c * poses[:, 1]], 1)
    prefix = np.zeros((s + 1, 3))
    prefix[1:, :2] = np.cumsum(moved, axis=0)
    prefix[:, 2] = theta
    rest = prefix[s, :2] - prefix[:, :2]
    ct, st = np.cos(theta), np.sin(theta)
    suffix = np.stack(
        [ct * rest[:, 0] + st * rest[:, 1], -st * rest[:, 0] + ct * rest[:, 1], theta[s] - theta], 1
    )
    suffix[s] = 0.0
    return prefix, suffix
