"""Planar N-link locomotors (floating snake, three-link swimmers, user chains).

Joint angles follow eqs. 4.38–4.40: ``α_j`` is the orientation of link ``j+1`` minus that of link
``j``, so a positive joint angle turns the next link counter-clockwise; with the middle link of a
three-link chain at orientation θ, link 1 is at ``θ − α1`` and link 3 at ``θ + α2``. Element
poses are written symbolically (sympy) in the frame of link 1, moved into the chosen body frame,
differentiated exactly and compiled to vectorised NumPy (and CasADi) through
:class:`~geomotion.mechanics.symbolic.CompiledArray`; the Pfaffian of a batch comes from the same
kinematics in closed form (:func:`~geomotion.mechanics._planar_pfaffian.chain_elements`).

Body frames: ``link:K`` (centre of link K, along it), ``link:K:start`` / ``link:K:end`` (its
proximal / distal joint, along it), ``tail`` (= ``link:1:start``), ``head`` (= ``link:N:end``),
``middle`` (the middle link; for even N the middle joint, at the mean orientation of the two
links meeting there), ``com`` (centre of mass — of length where the links are massless — at the
length-weighted mean link orientation).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SingularConfigurationError, SpecificationError
from geomotion.mechanics._planar_pfaffian import PlanarElements, chain_elements
from geomotion.mechanics.locomotor import (
    COUPLED_PANELS,
    MAX_CHAIN_LINKS,
    MAX_PANELS,
    MIN_PANELS,
    Locomotor,
    check_link_scale,
    check_model_count,
    check_model_size,
    check_range,
    undefined_shape,
)
from geomotion.mechanics.media import Medium, ellipse_added_mass_diagonal, link_tensor
from geomotion.mechanics.symbolic import CompiledArray

if TYPE_CHECKING:
    import sympy as sp

__all__ = ["ChainLink", "CoupledFluidChain", "LinkChain", "chain_frame_names"]


_FRAME = re.compile(r"^link:(\d+)(?::(start|end))?$")


@dataclass(frozen=True)
class ChainLink:
    """One rigid link of a locomotor chain.

    Attributes
    ----------
    length : float
        Joint-to-joint length, m.
    mass, inertia : float
        Body mass (kg) and moment of inertia about the link centre (kg·m²).
    semi_axes : (float, float) or None
        Ellipse semi-axes ``(a, b)`` (m) of the link's wetted body, ``a`` along the link; gives
        the ideal-fluid added mass (eq. 4.42) and the coupled-flow boundary.
    added_mass : (float, float, float) or None
        Explicit decoupled added mass (surge, sway, rotation); overrides ``semi_axes``.
    """

    length: float
    mass: float = 0.0
    inertia: float = 0.0
    semi_axes: tuple[float, float] | None = None
    added_mass: tuple[float, float, float] | None = None

    def check(self, index: int) -> None:
        """Raise :class:`SpecificationError` on non-physical values.

        Parameters
        ----------
        index : int
            The link's 1-based position, for the message.

        Returns
        -------
        None
        """
        values = [self.length, self.mass, self.inertia]
        values += list(self.semi_axes or ()) + list(self.added_mass or ())
        check_link_scale(
            f"link {index}",
            [self.length, *(self.semi_axes or ())],
            [self.mass, self.inertia, *(self.added_mass or ())],
        )
        if self.length <= 0:
            raise SpecificationError(f"link {index}: length must be > 0, got {self.length}")
        if self.mass < 0 or self.inertia < 0:
            raise SpecificationError(f"link {index}: mass and inertia must be ≥ 0")
        if self.semi_axes is not None and (len(self.semi_axes) != 2 or min(self.semi_axes) <= 0):
            raise SpecificationError(f"link {index}: semi_axes must be two numbers > 0")
        if self.added_mass is not None and (len(self.added_mass) != 3 or min(self.added_mass) < 0):
            raise SpecificationError(f"link {index}: added_mass must be three numbers ≥ 0")

    def decoupled_added_mass(self, density: float) -> tuple[float, float, float] | None:
        """Surge, sway and rotation added mass, explicit or from the ellipse (eq. 4.42).

        Parameters
        ----------
        density : float
            Fluid density, kg/m² (2-D).

        Returns
        -------
        (float, float, float) or None
            kg, kg, kg·m²; None for a link with neither ``added_mass`` nor ``semi_axes``.
        """
        if self.added_mass is not None:
            return self.added_mass
        if self.semi_axes is None:
            return None
        a, b = self.semi_axes
        return tuple(float(v) for v in ellipse_added_mass_diagonal(a, b, density))  # type: ignore[return-value]


def chain_frame_names(count: int) -> list[str]:
    """Every body-frame name a chain of ``count`` links accepts.

    Parameters
    ----------
    count : int
        Number of links.

    Returns
    -------
    list of str
        ``com``, ``middle``, ``head``, ``tail``, ``link:K``, ``link:K:start``, ``link:K:end``.
    """
    names = ["com", "middle", "head", "tail"]
    for k in range(1, count + 1):
        names += [f"link:{k}", f"link:{k}:start", f"link:{k}:end"]
    return names


class LinkChain(Locomotor):
    """A planar chain of ``N ≥ 2`` rigid links in a medium, with ``N − 1`` joint angles.

    Parameters
    ----------
    name : str
    links : sequence of ChainLink
    medium : Medium
        ``vacuum``, ``ideal-fluid`` or ``viscous`` (``ideal-fluid-coupled`` is
        :class:`CoupledFluidChain`).
    frame : str
        Body frame (module docstring).
    shape_range : (float, float)
        Default range of every joint angle, rad.
    """

    casadi_form = True

    def __init__(
        self,
        name: str,
        links: Sequence[ChainLink],
        medium: Medium,
        frame: str = "com",
        shape_range: tuple[float, float] = (-2.0, 2.0),
        description: str = "",
    ) -> None:
        if len(links) < 2:
            raise SpecificationError("a locomotor chain needs at least two links")
        check_model_size(
            len(links),
            "the chain's links",
            "CHAIN_LINKS",
            MAX_CHAIN_LINKS,
            "its symbolic model takes about 30 s to build at 8 links and 80 s at 10",
        )
        for index, link in enumerate(links, start=1):
            link.check(index)
        if medium.name == "ideal-fluid":
            for index, link in enumerate(links, start=1):
                if link.decoupled_added_mass(medium.density) is None:
                    raise SpecificationError(
                        f"link {index}: an ideal-fluid chain needs semi_axes or added_mass"
                    )
        elif medium.name not in ("vacuum", "viscous", "ideal-fluid-coupled"):
            raise SpecificationError(f"a link chain cannot move in medium {medium.name!r}")
        if frame not in chain_frame_names(len(links)):
            choices = ", ".join(chain_frame_names(len(links))[:7])
            raise InvalidParameterError(
                f"unknown body frame {frame!r} for {name}; choose {choices}, … or "
                "minimum-perturbation"
            )
        self.name = name
        self.links = tuple(links)
        self.medium = medium
        self.frame = frame
        self.shape_range = check_range(shape_range)
        self.shape_labels = tuple(f"α{j}" for j in range(1, len(links)))
        self.description = description

    # --- symbolic kinematics -------------------------------------------------------------

    @cached_property
    def _symbols(self) -> tuple[sp.Symbol, ...]:
        import sympy as sp

        return tuple(sp.symbols(f"a1:{len(self.links)}", real=True))

    @cached_property
    def _element_poses(self) -> tuple[list[sp.Matrix], list[sp.Expr]]:
        """Link centres and orientations in the chosen body frame (sympy)."""
        from geomotion.mechanics.chain_kinematics import chain_poses

        match = _FRAME.match(self.frame)
        place = (int(match.group(1)) - 1, match.group(2)) if match else None
        lengths = [link.length for link in self.links]
        masses = [link.mass for link in self.links]
        return chain_poses(lengths, masses, self.frame, place, self._symbols)

    @cached_property
    def _jacobians(self) -> list[sp.Matrix]:
        from geomotion.mechanics.chain_kinematics import element_jacobian

        positions, angles = self._element_poses
        return [
            element_jacobian(p, a, self._symbols) for p, a in zip(positions, angles, strict=True)
        ]

    def body_tensors(self, include_fluid: bool = True) -> list[FloatArray]:
        """Per-link tensors of the medium.

        Parameters
        ----------
        include_fluid : bool
            Include the decoupled added mass (ideal fluid); False gives the bodies alone.

        Returns
        -------
        list of ndarray, each shape=(3, 3)
            ``C_e`` of each link (:func:`~geomotion.mechanics.media.link_tensor`).
        """
        out = []
        for link in self.links:
            added = link.decoupled_added_mass(self.medium.density) if include_fluid else None
            medium = self.medium if include_fluid else Medium("vacuum")
            out.append(link_tensor(medium, link.length, link.mass, link.inertia, added))
        return out

    @cached_property
    def _stacked_jacobian(self) -> CompiledArray:
        import sympy as sp

        return CompiledArray(self._symbols, sp.Matrix.vstack(*self._jacobians), shared=True)

    @cached_property
    def _tensors(self) -> FloatArray:
        return np.stack(self.body_tensors())

    @cached_property
    def _poses(self) -> CompiledArray:
        import sympy as sp

        positions, angles = self._element_poses
        rows = [[p[0], p[1], a] for p, a in zip(positions, angles, strict=True)]
        return CompiledArray(self._symbols, sp.Matrix(rows))

    # --- numeric interface ----------------------------------------------------------------

    @cached_property
    def _block_tensor(self) -> FloatArray:
        """All link tensors as one block-diagonal ``3N × 3N`` matrix."""
        count = len(self.links)
        out = np.zeros((3 * count, 3 * count))
        for e, tensor in enumerate(self._tensors):
            out[3 * e : 3 * e + 3, 3 * e : 3 * e + 3] = tensor
        return out

    @cached_property
    def _elements(self) -> tuple[PlanarElements, FloatArray, FloatArray]:
        """The links as point elements in the body frame, and their along/across weights."""
        match = _FRAME.match(self.frame)
        place = (int(match.group(1)) - 1, match.group(2)) if match else None
        half = np.array([link.length / 2 for link in self.links])
        masses = np.array([link.mass for link in self.links])
        return chain_elements(half, masses, self._tensors, self.frame, place)

    def pfaffian(self, r: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """``(𝓜, ∂𝓜/∂r)``, exact: ``Σ J_eᵀ C_e J_e`` and its derivative (closed-form kinematics).

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes (rad, or rad/m for serpenoid amplitudes).

        Returns
        -------
        m : ndarray, shape=(..., 3+n, 3+n)
            The Pfaffian ``𝓜`` (eqs. 4.2, A.6).
        dm : ndarray, shape=(..., 3+n, 3+n, n)
            ``∂𝓜/∂r_k`` in the last axis.
        """
        pts = self.points(r)
        n = self.shape_dim
        batch = pts.shape[:-1]
        body, along, across = self._elements
        m, dm = body.pfaffian(pts.reshape(-1, n).T, along, across)
        return (
            m.transpose(2, 0, 1).reshape(batch + (3 + n, 3 + n)),
            dm.transpose(3, 0, 1, 2).reshape(batch + (3 + n, 3 + n, n)),
        )

    def pfaffian_casadi(self, r: Any) -> Any:
        """The Pfaffian as a CasADi expression (for the gait optimizers).

        Parameters
        ----------
        r : casadi.SX, shape=(n, 1)
            Symbolic shape.

        Returns
        -------
        casadi.SX, shape=(3+n, 3+n)
            ``𝓜(r)``, the model of :meth:`pfaffian`.
        """
        import casadi as ca

        jac = self._stacked_jacobian.casadi(r)
        total = 0
        for e, tensor in enumerate(self._tensors):
            block = jac[3 * e : 3 * e + 3, :]
            total = total + block.T @ ca.DM(tensor) @ block
        return total

    def element_poses(self, r: ArrayLike) -> FloatArray:
        """Link centres and orientations in the body frame.

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes (rad, or rad/m for serpenoid amplitudes).

        Returns
        -------
        ndarray, shape=(..., N, 3)
            ``(x, y, θ)`` of every link, m, m, rad.
        """
        return self._poses(self.points(r))

    def element_jacobians(self, r: ArrayLike) -> FloatArray:
        """Stacked ``J_e`` of every link.

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes (rad, or rad/m for serpenoid amplitudes).

        Returns
        -------
        ndarray, shape=(..., 3N, 3+n)
        """
        return self._stacked_jacobian(self.points(r))

    def outlines(self, r: ArrayLike) -> list[FloatArray]:
        """Each link as a segment, or its ellipse where it has semi-axes.

        Parameters
        ----------
        r : array_like, shape=(n,)
            One shape (rad, or rad/m for serpenoid amplitudes).

        Returns
        -------
        list of ndarray, each shape=(k, 2)
            Polylines in the body frame, m.
        """
        poses = self.element_poses(np.asarray(r, dtype=float).reshape(self.shape_dim))
        out = []
        for (x, y, th), link in zip(poses, self.links, strict=True):
            u = np.array([np.cos(th), np.sin(th)])
            if link.semi_axes is None:
                out.append(np.array([[x, y] - u * link.length / 2, [x, y] + u * link.length / 2]))
                continue
            a, b = link.semi_axes
            t = np.linspace(0.0, 2.0 * np.pi, 41)
            v = np.array([-u[1], u[0]])
            out.append(np.array([x, y]) + np.outer(a * np.cos(t), u) + np.outer(b * np.sin(t), v))
        return out

    def parameters(self) -> dict[str, Any]:
        """Links and medium, plain numbers.

        Returns
        -------
        dict
            JSON-safe values, SI.
        """
        links = []
        for link in self.links:
            entry: dict[str, Any] = {
                "length": link.length,
                "mass": link.mass,
                "inertia": link.inertia,
            }
            if link.semi_axes is not None:
                entry["semi_axes"] = [float(v) for v in link.semi_axes]
            added = link.decoupled_added_mass(self.medium.density)
            if added is not None and self.medium.name == "ideal-fluid":
                entry["added_mass"] = [float(v) for v in added]
            links.append(entry)
        medium: dict[str, Any] = {"name": self.medium.name}
        if self.medium.kind == "viscous":
            medium.update(drag=self.medium.drag, drag_ratio=self.medium.drag_ratio)
        else:
            medium["density"] = self.medium.density
        return {"links": links, "medium": medium}


class CoupledFluidChain(LinkChain):
    """A chain of elliptic links in an ideal fluid solved as one flow (eqs. 4.43–4.48).

    The fluid's kinetic energy for the whole chain at each shape comes from the boundary-element
    solution of :func:`~geomotion.mechanics.potential_flow.ellipse_chain_added_mass` (Kanso et
    al. 2005), so links shield each other; ``𝓜 = Σ J_eᵀ C_e J_e + Jᵀ 𝓜_f J`` with ``J`` the
    stacked link Jacobians. There is no closed form, so the connection is tabulated on a shape
    grid and interpolated (:mod:`geomotion.locomotion.build`).
    """

    tabulated = True
    casadi_form = False

    def __init__(self, *args: Any, panels: int = COUPLED_PANELS, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        if self.medium.name != "ideal-fluid-coupled":
            raise SpecificationError("CoupledFluidChain needs the ideal-fluid-coupled medium")
        for index, link in enumerate(self.links, start=1):
            if link.semi_axes is None:
                raise SpecificationError(f"link {index}: a coupled-fluid link needs semi_axes")
        self.panels = check_model_count(
            panels,
            "panels",
            MIN_PANELS,
            "PANELS",
            MAX_PANELS,
            "each shape of the coupled flow costs about 0.4 s at 400 panels per link, and a "
            "tabulation has 625 shapes",
        )

    def _fluid(self, shape: FloatArray) -> FloatArray:
        from geomotion.mechanics.potential_flow import ellipse_chain_added_mass

        poses = self.element_poses(shape)
        axes = np.array([link.semi_axes for link in self.links], dtype=float)
        return ellipse_chain_added_mass(
            poses[:, :2], poses[:, 2], axes, self.medium.density, panels=self.panels
        )

    def check_shape(self, r: ArrayLike) -> None:
        """Raise :class:`SingularConfigurationError` where links overlap (or touch).

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes (rad, or rad/m for serpenoid amplitudes).

        Returns
        -------
        None
        """
        from geomotion.mechanics.potential_flow import check_separated, ellipse_polygon

        pts = self.points(r).reshape(-1, self.shape_dim)
        for shape in pts:
            poses = self.element_poses(shape)
            polygons = [
                ellipse_polygon(p[:2], p[2], link.semi_axes[0], link.semi_axes[1], 48)  # type: ignore[index]
                for p, link in zip(poses, self.links, strict=True)
            ]
            clearance = 0.05 * min(link.semi_axes[1] for link in self.links)  # type: ignore[index]
            try:
                check_separated(polygons, clearance)
            except SingularConfigurationError as exc:
                why = "the coupled flow is not defined there"
                raise undefined_shape(self.name, shape, exc, why) from None

    def pfaffian_values(self, r: ArrayLike) -> FloatArray:
        """``𝓜`` (body plus coupled fluid, BEM) at each shape.

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes (rad, or rad/m for serpenoid amplitudes).

        Returns
        -------
        ndarray, shape=(..., 3+n, 3+n)
            ``𝓜`` (no derivative).
        """
        pts = self.points(r)
        flat = pts.reshape(-1, self.shape_dim)
        m = 3 + self.shape_dim
        jac = self._stacked_jacobian(flat)
        body = np.swapaxes(jac, -1, -2) @ (self._block_tensor @ jac)  # as in pfaffian()
        out = np.empty((flat.shape[0], m, m))
        for index, shape in enumerate(flat):
            out[index] = body[index] + jac[index].T @ self._fluid(shape) @ jac[index]
        return out.reshape(pts.shape[:-1] + (m, m))

    def pfaffian(self, r: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """Not available in closed form: use the tabulated connection.

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes (rad, or rad/m for serpenoid amplitudes).

        Returns
        -------
        tuple of ndarray
            Never: raises :class:`InvalidParameterError` (the coupled fluid is tabulated, see
            :func:`geomotion.locomotion.build_connection`).
        """
        raise self._no_closed_form()

    def parameters(self) -> dict[str, Any]:
        """Links, medium and panel count.

        Returns
        -------
        dict
            JSON-safe values, SI.
        """
        out = super().parameters()
        out["panels_per_link"] = self.panels
        return out
