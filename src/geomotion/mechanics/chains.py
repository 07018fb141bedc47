"""Planar serial chains of rigid links with revolute joints (two-link arm, user TOML chains)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import partial
from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SpecificationError, UnreachableError
from geomotion.limits import check_size
from geomotion.mechanics.mechanism import Body, Mechanism, PathConstraint, mass_matrix_of_bodies
from geomotion.validation import bounded_scalar, finite_scalar

__all__ = [
    "CHAIN_LINKS_LIMIT",
    "LINK_LENGTH_RANGE",
    "LINK_MASS_LIMIT",
    "Link",
    "check_link_values",
    "planar_serial_chain",
    "two_link_inverse_kinematics",
]

CHAIN_LINKS_LIMIT = 8
"""Most links of a planar chain (``GEOMOTION_MAX_CHAIN_LINKS`` raises it): the symbolic mass
matrix, its derivative and their compiled evaluators take about 30 s to build at 8 links on one
core and the time grows like n⁴ (1 link 0.3 s, 5 links 5 s, 12 links 170 s)."""

LINK_LENGTH_RANGE = (1e-6, 1e6)
"""Allowed link lengths, m: beyond them the costs (∝ m² L⁴ / T³) leave the float range or the
mass matrix loses its precision."""

LINK_MASS_LIMIT = 1e6
"""Largest link (or tip) mass, kg; a link's inertia may be at most this times the largest
length squared (kg·m²)."""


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

    def __post_init__(self) -> None:
        low, high = LINK_LENGTH_RANGE
        if finite_scalar(self.length, "length") <= 0:
            raise InvalidParameterError(f"length must be > 0, got {float(self.length)}")
        values = {
            "length": bounded_scalar(self.length, "length", low, high, "m"),
            "mass": bounded_scalar(self.mass, "mass", 0.0, LINK_MASS_LIMIT, "kg"),
            "com": bounded_scalar(self.com, "com", -high, high, "m"),
            "inertia": bounded_scalar(
                self.inertia, "inertia", 0.0, LINK_MASS_LIMIT * high**2, "kg·m²"
            ),
        }
        for key, value in values.items():
            object.__setattr__(self, key, value)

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
        length = bounded_scalar(length, "length", *LINK_LENGTH_RANGE, "m")
        mass = bounded_scalar(mass, "mass", 0.0, LINK_MASS_LIMIT, "kg")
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
    import sympy as sp

    links, tip_mass, n = _checked_chain(name, links, tip_mass, description)
    q = sp.symbols(f"q1:{n + 1}", real=True)
    absolute = [sum(q[: i + 1]) for i in range(n)]
    joint = sp.Matrix([0, 0])
    bodies = []
    joints = [joint.T]
    for i, link in enumerate(links):
        direction = sp.Matrix([sp.cos(absolute[i]), sp.sin(absolute[i])])
        bodies.append(Body(link.mass, joint + link.com * direction, link.inertia, absolute[i]))
        joint = joint + link.length * direction
        joints.append(joint.T)
    if tip_mass > 0:
        bodies.append(Body(tip_mass, joint))
    mass_matrix = mass_matrix_of_bodies(bodies, q)
    if n <= 2:
        mass_matrix = mass_matrix.applyfunc(lambda e: sp.simplify(sp.expand_trig(e)))
    constraints = []
    if lower is not None or upper is not None:
        lo = _joint_bounds(lower, "lower", n, -np.inf)
        hi = _joint_bounds(upper, "upper", n, np.inf)
        for i in range(n):
            if not lo[i] < hi[i]:
                raise SpecificationError(f"joint {i + 1}: lower bound must be below upper bound")
            constraints.append(PathConstraint(f"joint {i + 1} bounds", q[i], lo[i], hi[i]))
    ik = None
    if n == 2:  # a partial, not a closure: a snapshot of the mechanism pickles it
        ik = partial(two_link_inverse_kinematics, l1=links[0].length, l2=links[1].length)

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
        linkage=(sp.Matrix.vstack(*joints),),
    )


def _checked_chain(
    name: Any, links: Any, tip_mass: Any, description: Any
) -> tuple[list[Link], float, int]:
    """The chain's links (checked, within the size limit), its tip mass and link count."""
    for value, what in ((name, "name"), (description, "description")):
        if not isinstance(value, str):
            raise InvalidParameterError(f"`{what}` must be a string, got {type(value).__name__}")
    if isinstance(links, str | bytes) or not isinstance(links, Sequence):
        raise InvalidParameterError(
            f"`links` must be a sequence of Link, got {type(links).__name__}"
        )
    if len(links) < 1:
        raise SpecificationError("a chain needs at least one link")
    check_size(
        len(links),
        "links",
        "CHAIN_LINKS",
        CHAIN_LINKS_LIMIT,
        "the symbolic build takes about 30 s at 8 links and grows like n⁴",
    )
    for i, link in enumerate(links, start=1):
        if not isinstance(link, Link):
            raise InvalidParameterError(
                f"`links[{i - 1}]` must be a Link, got {type(link).__name__}"
            )
        link.check(i)
    tip = bounded_scalar(tip_mass, "tip_mass", 0.0, LINK_MASS_LIMIT, "kg")
    if all(link.mass == 0 and link.inertia == 0 for link in links) and tip == 0:
        raise SpecificationError(f"{name}: a chain with no mass has no mass matrix")
    return list(links), tip, len(links)


def _joint_bounds(value: Any, name: str, n: int, default: float) -> list[float]:
    """Joint bounds ``shape=(n,)`` (±inf allowed, NaN and strings not); default when None."""
    if value is None:
        return [default] * n
    if isinstance(value, str | bytes) or not isinstance(value, Sequence | np.ndarray):
        raise SpecificationError(f"joint bounds `{name}` must be {n} numbers, got {value!r:.40}")
    words = [v for v in value if isinstance(v, str | bytes | bool) or v is None]
    try:
        if words:
            raise TypeError(f"got {words[0]!r:.20}")
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise SpecificationError(f"joint bounds `{name}` must be {n} numbers ({exc})") from exc
    if arr.shape != (n,) or np.any(np.isnan(arr)):
        raise SpecificationError(f"joint bounds need {n} values each (`{name}`: {value!r:.40})")
    return [float(v) for v in arr]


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
