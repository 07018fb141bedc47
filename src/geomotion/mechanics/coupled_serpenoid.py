"""A serpenoid body in an ideal fluid solved as one potential flow (§4.7.5).

The fluid's kinetic energy has no closed form: each shape's Pfaffian comes from a
boundary-element solution (:func:`~geomotion.mechanics.potential_flow.fluid_mass_matrix`), and
the connection is tabulated on a shape grid (``tabulated = True``).
"""

from __future__ import annotations

from functools import cached_property
from typing import Any

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SingularConfigurationError, SpecificationError
from geomotion.mechanics.locomotor import undefined_shape
from geomotion.mechanics.media import Medium
from geomotion.mechanics.serpenoid import Serpenoid, spectral_integration

__all__ = ["CoupledSerpenoid"]


class CoupledSerpenoid(Serpenoid):
    """A serpenoid body in a 2-D ideal fluid solved as one potential flow (§4.7.5).

    The body is a slender planform of half-width ``w(s) = w₀ √(1 − (2s/L − 1)²)`` around the
    backbone (rounded ends), of areal density ``ρ_b`` (mass ``2ρ_b w(s)`` per unit length). The
    fluid's kinetic energy at each shape comes from the boundary-element solution of
    :func:`~geomotion.mechanics.potential_flow.fluid_mass_matrix` with the outline's vertex
    velocities for every generalised velocity ``(ξ, ṙ)`` — a deforming body, coupled along its
    whole length. Like the coupled three-link swimmer it is tabulated on a shape grid.
    """

    tabulated = True
    casadi_form = False

    def __init__(
        self,
        name: str,
        medium: Medium,
        *,
        half_width: float = 0.05,
        body_density: float = 1.0,
        **kwargs: Any,
    ) -> None:
        if medium.name != "ideal-fluid-coupled":
            raise SpecificationError("CoupledSerpenoid needs the ideal-fluid-coupled medium")
        super().__init__(name, Medium("vacuum"), **kwargs)
        for key, value in (("half_width", half_width), ("body_density", body_density)):
            if isinstance(value, bool) or not isinstance(value, int | float | np.number):
                raise InvalidParameterError(f"serpenoid {key} must be a number, got {value!r}")
            if not np.isfinite(value) or not 1e-12 <= value <= 1e12:
                raise InvalidParameterError(
                    f"serpenoid {key} must be > 0, within [1e-12, 1e12] (SI), got {value}"
                )
        self.medium = medium
        self.half_width = float(half_width)
        self.body_density = float(body_density)
        s, _ = spectral_integration(self.nodes, self.length)
        self._width = self.half_width * np.sqrt(
            np.clip(1.0 - (2.0 * s / self.length - 1.0) ** 2, 0, 1)
        )
        # body mass per unit length of the planform replaces the uniform line density
        self.line_density = 1.0

    @cached_property
    def _kinematics_function(self) -> ca.Function:
        r = ca.SX.sym("r", 2)
        qx, qy, th, _ = self._kinematics(r)
        return ca.Function(
            "serpenoid_kinematics",
            [r],
            [ca.horzcat(qx, qy, th), ca.jacobian(qx, r), ca.jacobian(qy, r), ca.jacobian(th, r)],
        )

    @cached_property
    def _body_function(self) -> ca.Function:
        r = ca.SX.sym("r", 2)
        qx, qy, th, weights = self._kinematics(r)
        dqx, dqy = ca.jacobian(qx, r), ca.jacobian(qy, r)
        c, s = ca.cos(th), ca.sin(th)
        row1 = ca.horzcat(
            c, s, c * (-qy) + s * qx, ca.repmat(c, 1, 2) * dqx + ca.repmat(s, 1, 2) * dqy
        )
        row2 = ca.horzcat(
            -s, c, s * qy + c * qx, -ca.repmat(s, 1, 2) * dqx + ca.repmat(c, 1, 2) * dqy
        )
        mass = ca.DM(weights * 2.0 * self.body_density * self._width)
        body = ca.mtimes(row1.T, ca.repmat(mass, 1, 5) * row1)
        body += ca.mtimes(row2.T, ca.repmat(mass, 1, 5) * row2)
        return ca.Function("serpenoid_body", [r], [body])

    def _outline(self, shape: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Counter-clockwise outline ``(V, 2)`` and its vertex velocities ``(V, 2, 5)``."""
        poses, dqx, dqy, dth = (np.asarray(v) for v in self._kinematics_function(shape))
        q, th, w = poses[:, :2], poses[:, 2], self._width
        tangent = np.column_stack([np.cos(th), np.sin(th)])
        normal = np.column_stack([-np.sin(th), np.cos(th)])
        dq = np.stack([dqx, dqy], axis=1)  # (K, 2, n)
        sides = []
        for sign, order in ((-1.0, slice(None)), (1.0, slice(None, None, -1))):
            points = q + sign * w[:, None] * normal
            dn = -tangent[:, :, None] * dth[:, None, :]
            shape_velocity = dq + sign * w[:, None, None] * dn
            velocity = np.zeros(points.shape + (5,))
            velocity[:, 0, 0] = 1.0
            velocity[:, 1, 1] = 1.0
            velocity[:, 0, 2] = -points[:, 1]
            velocity[:, 1, 2] = points[:, 0]
            velocity[:, :, 3:] = shape_velocity
            sides.append((points[order], velocity[order]))
        (low, vlow), (high, vhigh) = sides
        # the two sides meet at the tips (w = 0): keep each tip once
        polygon = np.vstack([low, high[1:-1]])
        velocity = np.concatenate([vlow, vhigh[1:-1]])
        # The true planform area is invariant (the offsets ±w(s)n(s) integrate to 2∫w ds);
        # the polygon's chords are not, to O(h²). Cancel that discretisation flux with a
        # uniform dilation about the centroid so the fluid sees no net source.
        x, y = polygon[:, 0], polygon[:, 1]
        xn, yn = np.roll(x, -1), np.roll(y, -1)
        area = 0.5 * np.sum(x * yn - xn * y)
        vx, vy = velocity[:, 0, :], velocity[:, 1, :]
        vxn, vyn = np.roll(vx, -1, axis=0), np.roll(vy, -1, axis=0)
        rate = 0.5 * np.sum(
            x[:, None] * vyn + vx * yn[:, None] - xn[:, None] * vy - vxn * y[:, None], axis=0
        )
        centred = polygon - polygon.mean(axis=0)
        velocity = velocity - (rate / (2.0 * area))[None, None, :] * centred[:, :, None]
        return polygon, velocity

    def check_shape(self, r: ArrayLike) -> None:
        """Raise :class:`SingularConfigurationError` where the outline folds onto itself.

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes (rad, or rad/m for serpenoid amplitudes).

        Returns
        -------
        None
        """
        from geomotion.mechanics.potential_flow import check_separated

        for shape in self.points(r).reshape(-1, 2):
            polygon, _ = self._outline(shape)
            try:
                check_separated([polygon])
            except SingularConfigurationError as exc:
                raise undefined_shape(self.name, shape, exc, "the body folds onto itself") from None

    def pfaffian_values(self, r: ArrayLike) -> FloatArray:
        """``𝓜`` (body plus coupled fluid, BEM) at each shape.

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes (rad, or rad/m for serpenoid amplitudes).

        Returns
        -------
        ndarray, shape=(..., 5, 5)
            ``𝓜`` (no derivative).
        """
        from geomotion.mechanics.potential_flow import fluid_mass_matrix

        pts = self.points(r)
        flat = pts.reshape(-1, 2)
        out = np.empty((flat.shape[0], 5, 5))
        for index, shape in enumerate(flat):
            polygon, velocity = self._outline(shape)
            fluid = fluid_mass_matrix([polygon], [velocity], self.medium.density)
            out[index] = np.asarray(self._body_function(shape)) + fluid
        return out.reshape(pts.shape[:-1] + (5, 5))

    def pfaffian(self, r: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """Not available in closed form: use the tabulated connection.

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes (rad, or rad/m for serpenoid amplitudes).

        Returns
        -------
        tuple of ndarray
            Never: raises :class:`InvalidParameterError` (the coupled serpenoid is tabulated, see
            :func:`geomotion.locomotion.build_connection`).
        """
        raise self._no_closed_form()

    def outlines(self, r: ArrayLike) -> list[FloatArray]:
        """The body outline (closed).

        Parameters
        ----------
        r : array_like, shape=(n,)
            One shape (rad, or rad/m for serpenoid amplitudes).

        Returns
        -------
        list of ndarray, each shape=(k, 2)
            Polylines in the body frame, m.
        """
        polygon, _ = self._outline(np.asarray(r, dtype=float).reshape(2))
        return [np.vstack([polygon, polygon[:1]])]

    def parameters(self) -> dict[str, Any]:
        """Model parameters, plain values.

        Returns
        -------
        dict
            JSON-safe values, SI.
        """
        return {
            "length": self.length,
            "wavelengths": self.wavelengths,
            "nodes": self.nodes,
            "half_width": self.half_width,
            "body_density": self.body_density,
            "medium": {"name": self.medium.name, "density": self.medium.density},
        }
