"""Planar serial chains of rigid links with revolute joints (two-link arm, user TOML chains)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import sympy as sp

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SpecificationError, UnreachableError
from geomotion.mechanics.mechanism import Body, Mechanism, PathConstraint, mass_matrix_of_bodies

__all__ = ["Link", "check_link_values", "planar_serial_chain", "two_link_inverse_kinematics"]


@dataclass(frozen=True)
class Link:
    """A rigid link of a planar chain.

    Attributes
    ----------
    length : float
        Joint-to-joint length, m, > 0.
    mass : float
        Mass, kg, ≥ 0.
    com : float
        Distance of the centre of mass from the proximal joint along the link, m.
    inertia : float
        Moment of inertia about the centre of mass, kg·m², ≥ 0.
    """

    length: float
    mass: float
    com: float
    inertia: float

    @classmethod
    def uniform(cls, length: float, mass: float) -> Link:
        """A slender uniform rod: ``com = L/2``, ``I = m L²/12``.

        Parameters
        ----------
        length : float
            Rod length ``L``, m.
        mass : float
            Rod mass ``m``, kg.

        Returns
        -------
        Link
        """
        return cls(length, mass, length / 2.0, mass * length**2 / 12.0)

    def check(self, index: int) -> None:
        """Raise :class:`SpecificationError` on non-physical values.

        Parameters
        ----------
        index : int
            Position of the link in its chain (for the message).
        """
        check_link_values(index, self.length, self.mass, self.inertia, (self.com,))


def planar_serial_chain(
    name: str,
    links: Sequence[Link],
    tip_mass: float = 0.0,
    description: str = "",
    lower: Sequence[float] | None = None,
    upper: Sequence[float] | None = None,
) -> Mechanism:
    """Build a planar serial chain: ``M(q) = Σ mᵢ J_vᵢᵀ J_vᵢ + Iᵢ J_ωᵢᵀ J_ωᵢ`` (+ tip mass).

    Joint ``i`` is the angle of link ``i`` relative to link ``i−1`` (link 1 from the x axis),
    positive counter-clockwise; the base joint is at the origin.

    Parameters
    ----------
    name : str
        Name of the mechanism.
    links : sequence of Link
        The links, base first.
    description : str
        One line shown by ``geomotion systems``.
    tip_mass : float
        Point mass at the distal end of the last link, kg.
    lower, upper : sequence of float, optional
        Joint bounds, rad.

    Returns
    -------
    Mechanism
        With the tip as task point and, for two links, analytic inverse kinematics.
    """
    if len(links) < 1:
        raise SpecificationError("a chain needs at least one link")
    for i, link in enumerate(links, start=1):
        link.check(i)
    if tip_mass < 0 or not np.isfinite(tip_mass):
        raise SpecificationError(f"tip_mass must be ≥ 0, got {tip_mass}")
    n = len(links)
    q = sp.symbols(f"q1:{n + 1}", real=True)
    absolute = [sum(q[: i + 1]) for i in range(n)]
    joint = sp.Matrix([0, 0])
    bodies = []
    for i, link in enumerate(links):
        direction = sp.Matrix([sp.cos(absolute[i]), sp.sin(absolute[i])])
        bodies.append(Body(link.mass, joint + link.com * direction, link.inertia, absolute[i]))
        joint = joint + link.length * direction
    if tip_mass > 0:
        bodies.append(Body(tip_mass, joint))
    mass_matrix = mass_matrix_of_bodies(bodies, q)
    if n <= 2:
        mass_matrix = mass_matrix.applyfunc(lambda e: sp.simplify(sp.expand_trig(e)))
    constraints = []
    if lower is not None or upper is not None:
        lo = list(lower) if lower is not None else [-np.inf] * n
        hi = list(upper) if upper is not None else [np.inf] * n
        if len(lo) != n or len(hi) != n:
            raise SpecificationError(f"joint bounds need {n} values each")
        for i in range(n):
            if not lo[i] < hi[i]:
                raise SpecificationError(f"joint {i + 1}: lower bound must be below upper bound")
            constraints.append(PathConstraint(f"joint {i + 1} bounds", q[i], lo[i], hi[i]))
    ik = None
    if n == 2:
        l1, l2 = links[0].length, links[1].length

        def ik(x: FloatArray) -> FloatArray:
            return two_link_inverse_kinematics(x, l1, l2)

    reach = float(sum(link.length for link in links))
    params: dict[str, float] = {}
    for i, link in enumerate(links, start=1):
        params.update(
            {f"L{i}": link.length, f"m{i}": link.mass, f"c{i}": link.com, f"I{i}": link.inertia}
        )
    if tip_mass > 0:
        params["tip_mass"] = tip_mass
    return Mechanism(
        name=name,
        description=description or f"planar serial chain of {n} links",
        coordinates=q,
        coordinate_names=[f"q{i}" for i in range(1, n + 1)],
        coordinate_units=["rad"] * n,
        mass_matrix=mass_matrix,
        bodies=bodies,
        params=params,
        task_map=joint,
        elevation=joint[1],
        constraints=constraints,
        inverse_kinematics=ik,
        task_label="tip",
        chart_range=(-np.pi, np.pi, -np.pi, np.pi),
        task_range=(-reach, reach, -reach, reach),
    )


def two_link_inverse_kinematics(
    x: FloatArray, l1: float, l2: float, elbow: float = 1.0
) -> FloatArray:
    """Joint angles of a two-link arm reaching ``x`` (elbow ``+1``: q2 > 0).

    Parameters
    ----------
    x : ndarray, shape=(2,)
        Target point, m.
    l1, l2 : float
        Link lengths, m.
    elbow : float
        ``+1`` for the elbow-up branch (q2 > 0), ``−1`` for the other.

    Returns
    -------
    ndarray, shape=(2,)
        Joint angles ``(q1, q2)``, rad.

    Raises
    ------
    UnreachableError
        If ``|x|`` is outside the annulus ``|l1 − l2| < |x| < l1 + l2``.
    """
    r2 = float(x[0] ** 2 + x[1] ** 2)
    r = np.sqrt(r2)
    if not abs(l1 - l2) < r < l1 + l2:
        raise UnreachableError(
            f"point ({x[0]:.4g}, {x[1]:.4g}) at distance {r:.4g} m is outside the reachable "
            f"annulus ({abs(l1 - l2):.4g}, {l1 + l2:.4g}) m"
        )
    if elbow not in (1.0, -1.0):
        raise InvalidParameterError("elbow must be +1 or -1")
    c2 = (r2 - l1**2 - l2**2) / (2 * l1 * l2)
    q2 = elbow * np.arccos(np.clip(c2, -1.0, 1.0))
    q1 = np.arctan2(x[1], x[0]) - np.arctan2(l2 * np.sin(q2), l1 + l2 * np.cos(q2))
    return np.array([q1, q2])


def check_link_values(
    index: int, length: float, mass: float, inertia: float, others: Sequence[float] = ()
) -> None:
    """Refuse a link with non-finite values, a length ≤ 0 or a negative mass or inertia.

    Parameters
    ----------
    index : int
        Position of the link in its chain (for the message).
    length : float
        Link length, m.
    mass : float
        Link mass, kg.
    inertia : float
        Moment of inertia about the centre of mass, kg·m².
    others : sequence of float
        Further values that must be finite (centre-of-mass offset, m; …).

    Raises
    ------
    SpecificationError
        Naming the link and the bad value.
    """
    if not all(np.isfinite(v) for v in (length, mass, inertia, *others)):
        raise SpecificationError(f"link {index}: values must be finite")
    if length <= 0:
        raise SpecificationError(f"link {index}: length must be > 0, got {length}")
    if mass < 0 or inertia < 0:
        raise SpecificationError(f"link {index}: mass and inertia must be ≥ 0")
