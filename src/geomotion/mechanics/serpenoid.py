"""Continuous serpenoid backbones (app. A.3.3, §4.7.5) as locomotors.

The backbone has fixed length ``L`` and curvature ``κ(s) = α1 sin(2πns/L) + α2 cos(2πns/L)``
(``n`` wavelengths). Its tangent angle is ``θ(s) = ∫₀ˢ κ`` in closed form and its positions
``p(s) = ∫₀ˢ (cos θ, sin θ)`` (eq. A.9, written here with counter-clockwise-positive
curvature, the convention of the link chains). The body is a continuum: every integral along
``s`` — positions, drag, inertia — is evaluated by Chebyshev spectral integration at ``K``
Chebyshev–Lobatto points with Clenshaw–Curtis weights, which converges exponentially in ``K``
(the integrands are analytic); it is not an N-link approximation.

Each backbone point is an element with a per-unit-length tensor (:func:`strip_tensor`): drag
(``viscous``), drag weighted by a Gaussian contact distribution (``viscous-contact``,
eqs. A.12–A.14), or body inertia plus the cross-flow added mass of a slender body
(``ideal-fluid``). The Pfaffian and its exact derivative are evaluated in vectorised NumPy from
hand-derived first and second derivatives of the backbone kinematics, the nodes taken as the
point elements of :mod:`geomotion.mechanics._planar_pfaffian` (batch axis last, sums over the
nodes as matrix products); the same model written in CasADi (:meth:`Serpenoid.pfaffian_ad`,
automatic differentiation) serves the optimizers and checks the NumPy path to round-off in the
tests.

Body frames: ``com`` (centroid at the mean tangent angle; the default), ``middle`` (the point
``s = L/2``, along the tangent), ``head`` (``s = L``), ``tail`` (``s = 0``).
"""

from __future__ import annotations

from functools import cached_property
from typing import Any

import casadi as ca
import numpy as np
from numpy.polynomial import chebyshev as cheb
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SpecificationError
from geomotion.mechanics._planar_pfaffian import PlanarElements
from geomotion.mechanics.locomotor import (
    MAX_SERPENOID_NODES,
    Locomotor,
    check_model_size,
    check_range,
)
from geomotion.mechanics.media import Medium

__all__ = ["CONTACT_MODES", "SERPENOID_FRAMES", "Serpenoid", "spectral_integration"]


SERPENOID_FRAMES = ("com", "middle", "head", "tail")
CONTACT_MODES = ("normal", "elbow-up", "elbow-down")
#: default ε of the elbow-down weight's |K| ≈ √(K² + ε²) (Modelling choices)
CONTACT_SMOOTHING = 0.05
#: default α₀ of K = κ / √(‖α‖² + α₀²), rad/m (Modelling choices)
CONTACT_SCALE = 0.5


def spectral_integration(count: int, length: float) -> tuple[FloatArray, FloatArray]:
    """Chebyshev–Lobatto points on ``[0, L]`` and the matrix ``Q`` with ``(Qf)_k ≈ ∫₀^{s_k} f``.

    The last row of ``Q`` is the Clenshaw–Curtis rule over the whole interval.

    Parameters
    ----------
    count : int
        Number ``K`` of points.
    length : float
        ``L``, m.

    Returns
    -------
    s : ndarray, shape=(K,)
        Points, m.
    q : ndarray, shape=(K, K)
        Cumulative integration matrix, m.
    """
    x = -np.cos(np.pi * np.arange(count) / (count - 1))
    vander = cheb.chebvander(x, count - 1)
    inverse = np.linalg.inv(vander)
    q = np.empty((count, count))
    for j in range(count):
        coefficients = cheb.chebint(inverse[:, j], lbnd=-1.0)
        q[:, j] = cheb.chebval(x, coefficients) * length / 2.0
    return (x + 1.0) * length / 2.0, q


class Serpenoid(Locomotor):
    """A serpenoid continuum in a medium.

    Parameters
    ----------
    medium : Medium
        ``viscous``, ``viscous-contact``, ``ideal-fluid`` or ``vacuum``.
    length : float
        Backbone length L, m.
    wavelengths : float
        Number ``n`` of curvature wavelengths along the body.
    line_density : float
        Body mass per unit length μ, kg/m (inertial media).
    half_depth : float
        Half-depth ``h`` of the body's cross-section, m: cross-flow added mass ``πρh²`` per unit
        length (``ideal-fluid``).
    contact : str
        ``normal``, ``elbow-up`` or ``elbow-down`` (``viscous-contact``).
    sharpness : float
        The participation coefficient ``a`` of the Gaussian contact distribution.
    smoothing : float
        Elbow-down only: ``|K|`` is taken as ``√(K² + ε²)`` with this ``ε`` (see Modelling
        choices). Eq. A.13's weight has a corner where the curvature changes sign; left sharp,
        the discretised connection has derivative jumps along radial lines of shape space (one
        per Chebyshev node) and integrators and optimisers converge slowly. ``0`` keeps it.
    nodes : int
        Chebyshev points ``K`` (odd, so that ``s = L/2`` is one of them).
    """

    casadi_form = True

    def __init__(
        self,
        name: str,
        medium: Medium,
        *,
        length: float = 1.0,
        wavelengths: float = 1.0,
        line_density: float = 1.0,
        half_depth: float = 0.05,
        contact: str = "normal",
        sharpness: float = 4.0,
        smoothing: float = CONTACT_SMOOTHING,
        contact_scale: float = CONTACT_SCALE,
        frame: str = "com",
        nodes: int = 33,
        shape_range: tuple[float, float] = (-8.0, 8.0),
        description: str = "",
    ) -> None:
        if medium.name not in ("viscous", "viscous-contact", "ideal-fluid", "vacuum"):
            raise SpecificationError(f"a serpenoid cannot move in medium {medium.name!r}")
        for key, value in (
            ("length", length),
            ("wavelengths", wavelengths),
            ("line_density", line_density),
            ("half_depth", half_depth),
            ("sharpness", sharpness),
            ("contact_scale", contact_scale),
        ):
            if isinstance(value, bool) or not isinstance(value, int | float | np.number):
                raise InvalidParameterError(f"serpenoid {key} must be a number, got {value!r}")
            if not np.isfinite(value) or not 1e-12 <= value <= 1e12:
                raise InvalidParameterError(
                    f"serpenoid {key} must be > 0, within [1e-12, 1e12] (SI), got {value}"
                )
        if contact not in CONTACT_MODES:
            raise InvalidParameterError(f"contact must be one of {', '.join(CONTACT_MODES)}")
        if not (np.isfinite(smoothing) and 0.0 <= smoothing < 1.0):
            raise InvalidParameterError(f"contact smoothing must be in [0, 1), got {smoothing}")
        if frame not in SERPENOID_FRAMES:
            raise InvalidParameterError(
                f"unknown body frame {frame!r} for {name}; choose "
                f"{', '.join(SERPENOID_FRAMES)} or minimum-perturbation"
            )
        if isinstance(nodes, bool) or not isinstance(nodes, int | float | np.integer):
            raise InvalidParameterError(f"nodes must be an odd integer ≥ 5, got {nodes!r}")
        if not np.isfinite(nodes) or int(nodes) != nodes or nodes < 5 or nodes % 2 == 0:
            raise InvalidParameterError(f"nodes must be an odd integer ≥ 5, got {nodes}")
        check_model_size(
            int(nodes),
            "nodes",
            "SERPENOID_NODES",
            MAX_SERPENOID_NODES,
            "a displacement takes about 17 s at 513 nodes and one connection 144 s at 4097",
        )
        self.name = name
        self.medium = medium
        self.length = float(length)
        self.wavelengths = float(wavelengths)
        self.line_density = float(line_density)
        self.half_depth = float(half_depth)
        self.contact = contact if medium.name == "viscous-contact" else "normal"
        self.sharpness = float(sharpness)
        self.smoothing = float(smoothing)
        self.contact_scale = float(contact_scale)
        self.frame = frame
        self.nodes = int(nodes)
        self.shape_range = check_range(shape_range)
        self.shape_labels = ("α1", "α2")
        self.description = description

    # --- symbolic model (CasADi) ---------------------------------------------------------

    def _kinematics(self, r: Any) -> tuple[Any, Any, Any, FloatArray]:
        """Element positions ``(qx, qy)`` and angles in the body frame, and the weights."""
        s, q = spectral_integration(self.nodes, self.length)
        k = 2.0 * np.pi * self.wavelengths / self.length
        theta = r[0] * (1.0 - np.cos(k * s)) / k + r[1] * np.sin(k * s) / k
        px = ca.mtimes(ca.DM(q), ca.cos(theta))
        py = ca.mtimes(ca.DM(q), ca.sin(theta))
        weights = q[-1]
        if self.frame == "com":
            cx = ca.dot(ca.DM(weights), px) / self.length
            cy = ca.dot(ca.DM(weights), py) / self.length
            phi = ca.dot(ca.DM(weights), theta) / self.length
        else:
            index = {"tail": 0, "head": self.nodes - 1, "middle": self.nodes // 2}[self.frame]
            cx, cy, phi = px[index], py[index], theta[index]
        c, sn = ca.cos(phi), ca.sin(phi)
        qx = c * (px - cx) + sn * (py - cy)
        qy = -sn * (px - cx) + c * (py - cy)
        return qx, qy, theta - phi, weights

    def _contact(self, r: Any) -> Any:
        """Gaussian contact weight along the body (eqs. A.12–A.14, see Modelling choices)."""
        s, _ = spectral_integration(self.nodes, self.length)
        k = 2.0 * np.pi * self.wavelengths / self.length
        kappa = r[0] * np.sin(k * s) + r[1] * np.cos(k * s)
        norm = ca.sqrt(r[0] ** 2 + r[1] ** 2 + self.contact_scale**2)
        big_k = kappa / norm  # normalised curvature in [−1, 1]
        if self.contact == "elbow-up":
            return ca.exp(-self.sharpness * big_k**2)
        if self.contact == "elbow-down":
            size = ca.sqrt(big_k**2 + self.smoothing**2) if self.smoothing else ca.fabs(big_k)
            return ca.exp(-self.sharpness * (size - 1.0) ** 2)
        return ca.DM.ones(self.nodes)

    def _element_tensors(self, r: Any) -> tuple[Any, Any, Any, Any, Any, FloatArray]:
        """Tangential and normal rows of every element Jacobian, their tensors, θ, weights.

        ``row1``, ``row2`` are ``(K, 3+n)``: the backbone point's velocity along and across the
        body for ``(ξ, ṙ)``. A thin backbone has no rotational tensor, so the angular row is not
        needed. ``c1``, ``c2`` are the tangential and normal drag (or mass) per unit length.
        """
        qx, qy, th, weights = self._kinematics(r)
        dqx, dqy = ca.jacobian(qx, r), ca.jacobian(qy, r)
        c, s = ca.cos(th), ca.sin(th)
        ones = ca.DM.ones(self.nodes)
        row1 = ca.horzcat(
            c, s, c * (-qy) + s * qx, ca.repmat(c, 1, 2) * dqx + ca.repmat(s, 1, 2) * dqy
        )
        row2 = ca.horzcat(
            -s, c, s * qy + c * qx, -ca.repmat(s, 1, 2) * dqx + ca.repmat(c, 1, 2) * dqy
        )
        medium = self.medium
        if medium.kind == "viscous":
            contact = self._contact(r)
            c1 = medium.drag * contact
            c2 = medium.drag * medium.drag_ratio * contact
        else:
            added = (
                np.pi * medium.density * self.half_depth**2 if medium.name == "ideal-fluid" else 0.0
            )
            c1 = self.line_density * ones
            c2 = (self.line_density + added) * ones
        return row1, row2, c1, c2, th, weights

    @cached_property
    def _functions(self) -> tuple[ca.Function, ca.Function]:
        r = ca.SX.sym("r", 2)
        qx, qy, th, _ = self._kinematics(r)
        row1, row2, c1, c2, _, weights = self._element_tensors(r)
        w1 = ca.DM(weights) * c1
        w2 = ca.DM(weights) * c2
        pfaffian = ca.mtimes(row1.T, ca.repmat(w1, 1, 5) * row1)
        pfaffian += ca.mtimes(row2.T, ca.repmat(w2, 1, 5) * row2)
        flat = ca.reshape(pfaffian.T, 25, 1)
        derivative = ca.reshape(ca.jacobian(flat, r).T, 50, 1)
        model = ca.Function("serpenoid_pfaffian", [r], [flat, derivative])
        poses = ca.Function("serpenoid_poses", [r], [ca.horzcat(qx, qy, th)])
        return model, poses

    # --- numeric interface ----------------------------------------------------------------

    def _batched(self, fn: ca.Function, pts: FloatArray) -> list[FloatArray]:
        flat = pts.reshape(-1, 2)
        mapped = fn.map(flat.shape[0])
        return [np.asarray(out) for out in mapped(flat.T)]

    def pfaffian_ad(self, r: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """``(𝓜, ∂𝓜/∂r)`` from the CasADi model by automatic differentiation (the reference).

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes (rad, or rad/m for serpenoid amplitudes).

        Returns
        -------
        m : ndarray, shape=(..., 5, 5)
            The Pfaffian ``𝓜`` (eqs. 4.2, A.6).
        dm : ndarray, shape=(..., 5, 5, n)
            ``∂𝓜/∂r_k`` in the last axis.
        """
        pts = self.points(r)
        model, _ = self._functions
        flat, derivative = self._batched(model, pts)
        batch = pts.shape[:-1]
        m = flat.T.reshape(batch + (5, 5))
        dm = derivative.T.reshape(batch + (5, 5, 2))
        return m, dm

    @cached_property
    def _elements(self) -> tuple[PlanarElements, FloatArray, FloatArray]:
        """The backbone as point elements, their quadrature weights and ∂κ/∂α (K, 2)."""
        s, q = spectral_integration(self.nodes, self.length)
        k = 2.0 * np.pi * self.wavelengths / self.length
        modes = np.column_stack([(1.0 - np.cos(k * s)) / k, np.sin(k * s) / k])  # ∂θ/∂α
        curvature = np.column_stack([np.sin(k * s), np.cos(k * s)])  # ∂κ/∂α
        weights = q[-1]
        if self.frame == "com":
            frame = weights / self.length
        else:
            frame = np.zeros(self.nodes)
            frame[{"tail": 0, "head": self.nodes - 1, "middle": self.nodes // 2}[self.frame]] = 1.0
        body = PlanarElements(q, modes, frame, np.zeros(self.nodes), frame)
        return body, weights, curvature

    def _contact_weights(self, r: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Contact weight G (K, N) and ∂ log G/∂α (2, K, N) at ``r (2, N)`` (eqs. A.12–A.14).

        ``K = κ/ν`` with ``ν = √(‖α‖² + α₀²)``: ``∂K/∂α_k = (∂κ/∂α_k − K α_k/ν)/ν``.
        """
        modes = self._elements[2]
        inverse = 1.0 / np.sqrt(r[0] ** 2 + r[1] ** 2 + self.contact_scale**2)
        big = (modes @ r) * inverse
        if self.contact == "elbow-up":
            weight = np.exp(-self.sharpness * big**2)
            slope = (-2.0 * self.sharpness * inverse) * big  # ∂ log G/∂K / ν
        else:
            if self.smoothing:
                size = np.sqrt(big**2 + self.smoothing**2)
                dsize = big / size
            else:
                size, dsize = np.abs(big), np.sign(big)
            weight = np.exp(-self.sharpness * (size - 1.0) ** 2)
            slope = (-2.0 * self.sharpness * inverse) * (size - 1.0) * dsize
        gradient = np.empty((2,) + big.shape)
        for k in range(2):
            np.multiply(big, r[k] * inverse, out=gradient[k])
            np.subtract(modes[:, k, None], gradient[k], out=gradient[k])
            gradient[k] *= slope
        return weight, gradient

    def pfaffian(self, r: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """``(𝓜, ∂𝓜/∂r)``, exact, vectorised NumPy; equals :meth:`pfaffian_ad` to round-off.

        The backbone nodes are point elements of :mod:`geomotion.mechanics._planar_pfaffian`
        (their weights along and across the body include the Clenshaw–Curtis weights).

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes (rad, or rad/m for serpenoid amplitudes).

        Returns
        -------
        m : ndarray, shape=(..., 5, 5)
            The Pfaffian ``𝓜`` (eqs. 4.2, A.6).
        dm : ndarray, shape=(..., 5, 5, n)
            ``∂𝓜/∂r_k`` in the last axis.
        """
        pts = self.points(r)
        batch = pts.shape[:-1]
        shapes = pts.reshape(-1, 2).T
        body, weights, _ = self._elements
        medium = self.medium
        gradient = None
        if medium.kind == "viscous":
            along = medium.drag * weights
            across = along * medium.drag_ratio
            if self.contact != "normal":
                contact, gradient = self._contact_weights(shapes)
                along, across = along[:, None] * contact, across[:, None] * contact
        else:
            added = (
                np.pi * medium.density * self.half_depth**2 if medium.name == "ideal-fluid" else 0.0
            )
            along = self.line_density * weights
            across = (self.line_density + added) * weights
        m, dm = body.pfaffian(shapes, along, across, gradient)
        return (
            m.transpose(2, 0, 1).reshape(batch + (5, 5)),
            dm.transpose(3, 0, 1, 2).reshape(batch + (5, 5, 2)),
        )

    def pfaffian_casadi(self, r: Any) -> Any:
        """The Pfaffian as a CasADi expression (for the gait optimizers).

        Parameters
        ----------
        r : casadi.SX, shape=(n, 1)
            Symbolic shape.

        Returns
        -------
        casadi.SX, shape=(5, 5)
            ``𝓜(r)``, the model of :meth:`pfaffian`.
        """
        model, _ = self._functions
        return ca.reshape(model(r)[0], 5, 5).T

    @cached_property
    def _force_function(self) -> ca.Function:
        r, v = ca.SX.sym("r", 2), ca.SX.sym("v", 5)
        row1, row2, c1, c2, th, _ = self._element_tensors(r)
        along, across = -c1 * (row1 @ v), -c2 * (row2 @ v)
        fx = ca.cos(th) * along - ca.sin(th) * across
        fy = ca.sin(th) * along + ca.cos(th) * across
        contact = c1 / self.medium.drag
        return ca.Function("serpenoid_forces", [r, v], [ca.horzcat(fx, fy), contact])

    def drag_forces(self, r: ArrayLike, velocity: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """Drag force per unit length on each backbone point, body frame, and its contact weight.

        With ``ξ = −A ṙ`` their integral and moment vanish (eq. A.7; fig. A.6).

        Parameters
        ----------
        r : array_like, shape=(n,)
            One shape (rad, or rad/m for serpenoid amplitudes).
        velocity : array_like, shape=(5,)
            ``(ξ_x, ξ_y, ξ_θ, ṙ1, ṙ2)`` (m/s, m/s, rad/s, rad/(m·s)).

        Returns
        -------
        forces : ndarray, shape=(K, 2)
            N/m at the points of :meth:`element_poses` (eqs. A.3–A.4, A.12–A.13).
        contact : ndarray, shape=(K,)
            Contact weights.
        """
        if self.medium.kind != "viscous":
            raise InvalidParameterError(f"{self.name} is not in a viscous medium; no drag forces")
        shape = np.asarray(r, dtype=float).reshape(2)
        v = np.asarray(velocity, dtype=float).reshape(5)
        forces, contact = self._force_function(shape, v)
        return np.asarray(forces), np.asarray(contact).ravel()

    def element_poses(self, r: ArrayLike) -> FloatArray:
        """Backbone points and tangent angles in the body frame.

        Parameters
        ----------
        r : array_like, shape=(n,)
            One shape (rad, or rad/m for serpenoid amplitudes).

        Returns
        -------
        ndarray, shape=(K, 3)
            ``(x, y, θ)``, m, m, rad.
        """
        _, poses = self._functions
        return np.asarray(poses(np.asarray(r, dtype=float).reshape(2)))

    def outlines(self, r: ArrayLike) -> list[FloatArray]:
        """The backbone as one polyline (Chebyshev points).

        Parameters
        ----------
        r : array_like, shape=(n,)
            One shape (rad, or rad/m for serpenoid amplitudes).

        Returns
        -------
        list of ndarray, each shape=(k, 2)
            Polylines in the body frame, m.
        """
        return [self.element_poses(r)[:, :2]]

    def parameters(self) -> dict[str, Any]:
        """Model parameters, plain values.

        Returns
        -------
        dict
            JSON-safe values, SI.
        """
        out: dict[str, Any] = {
            "length": self.length,
            "wavelengths": self.wavelengths,
            "nodes": self.nodes,
            "medium": {"name": self.medium.name},
        }
        if self.medium.kind == "viscous":
            out["medium"].update(drag=self.medium.drag, drag_ratio=self.medium.drag_ratio)
            if self.medium.name == "viscous-contact":
                out.update(
                    contact=self.contact,
                    sharpness=self.sharpness,
                    smoothing=self.smoothing,
                    contact_scale=self.contact_scale,
                )
        else:
            out["line_density"] = self.line_density
            if self.medium.name == "ideal-fluid":
                out["medium"]["density"] = self.medium.density
                out["half_depth"] = self.half_depth
        return out
