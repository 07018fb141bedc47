"""The catalogue of fixed-base systems studied in chapters 2–3 of the dissertation."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import lru_cache, partial
from typing import TYPE_CHECKING

import numpy as np

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, UnknownSystemError, UnreachableError
from geomotion.validation import finite_scalar

if TYPE_CHECKING:  # sympy and the mechanisms load when a system is built, not on import
    from geomotion.mechanics import Mechanism

__all__ = [
    "CatalogueEntry",
    "CATALOGUE",
    "PARAMETER_RANGES",
    "MINITAUR_CONVEX_LIMIT",
    "build_system",
    "minitaur_inverse_kinematics",
    "minitaur_toe_radius",
]


@dataclass(frozen=True)
class CatalogueEntry:
    """A named system: one-line description, default parameters (SI), and its builder."""

    name: str
    description: str
    defaults: Mapping[str, float]
    builder: Callable[[Mapping[str, float]], Mechanism]
    positive: tuple[str, ...]


PARAMETER_RANGES: dict[str, tuple[float, float, str]] = {
    "m": (1e-6, 1e6, "kg"),
    "m1": (1e-6, 1e6, "kg"),
    "m2": (1e-6, 1e6, "kg"),
    "R": (1e-6, 1e6, "m"),
    "rod": (1e-6, 1e6, "m"),
    "r_min": (1e-6, 1e6, "m"),
    "r_max": (1e-6, 1e6, "m"),
    "L1": (1e-6, 1e6, "m"),
    "L2": (1e-6, 1e6, "m"),
    "c1": (-1e6, 1e6, "m"),
    "c2": (-1e6, 1e6, "m"),
    "I1": (-1e18, 1e18, "kg·m²"),
    "I2": (-1e18, 1e18, "kg·m²"),
    "pole_margin": (1e-6, 1.5, "rad"),
    "psi_min": (1e-6, 1.5, "rad"),
    "psi_max": (1e-6, float(np.pi), "rad"),
}
"""Allowed range of each catalogue parameter ``(low, high, unit)``: masses 1e-6–1e6 kg and
lengths 1e-6–1e6 m keep the mass matrix, its derivative and the plan costs (∝ m² L⁴ / T³)
well inside the floating-point range; the angle margins stay inside (0, π/2). The Minitaur's
folding limit ``psi_max`` may reach the fold ψ = π itself (the limit lifted), and must exceed
``psi_min``."""

MINITAUR_CONVEX_LIMIT = float(np.pi / 2)
"""The Minitaur's default folding limit ψ_max, rad: the convex kite (proximal links at most
antiparallel), the toe at least √(L2² − L1²) from the hip."""


def _point_mass_inverse_kinematics(point: FloatArray) -> FloatArray:
    """The point mass's coordinates are its position."""
    return np.array(point, dtype=float)


def _point_mass(p: Mapping[str, float]) -> Mechanism:
    import sympy as sp

    from geomotion.mechanics import Body, Mechanism

    x, y = sp.symbols("x y", real=True)
    m = p["m"]
    return Mechanism(
        name="point-mass",
        description=CATALOGUE["point-mass"].description,
        coordinates=(x, y),
        coordinate_names=("x", "y"),
        coordinate_units=("m", "m"),
        bodies=(Body(m, sp.Matrix([x, y])),),
        params=dict(p),
        task_map=sp.Matrix([x, y]),
        elevation=y,
        inverse_kinematics=_point_mass_inverse_kinematics,
        task_label="mass",
        chart_range=(-1.0, 1.0, -1.0, 1.0),
        task_range=(-1.0, 1.0, -1.0, 1.0),
        effort_label="force",
        effort_units=("N", "N"),
    )


def _sphere_like(p: Mapping[str, float], radius_key: str, gimbal: bool) -> Mechanism:
    import sympy as sp

    from geomotion.mechanics import Body, Mechanism, PathConstraint

    lon, lat = sp.symbols("lon lat", real=True)
    m, r = p["m"], p[radius_key]
    margin = p["pole_margin"]
    name = "gimbal" if gimbal else "sphere"
    surface = sp.Matrix([[r * sp.cos(lat), 0], [0, r]])  # q̇ -> (east, north) velocity
    embedding = r * sp.Matrix([sp.cos(lat) * sp.cos(lon), sp.cos(lat) * sp.sin(lon), sp.sin(lat)])
    return Mechanism(
        name=name,
        description=CATALOGUE[name].description,
        coordinates=(lon, lat),
        coordinate_names=("yaw" if gimbal else "longitude", "pitch" if gimbal else "latitude"),
        coordinate_units=("rad", "rad"),
        mass_matrix=m * r**2 * sp.Matrix([[sp.cos(lat) ** 2, 0], [0, 1]]),
        bodies=(Body(m, embedding),),
        params=dict(p),
        elevation=r * sp.sin(lat),
        actuator_matrix=None if gimbal else surface,
        constraints=(
            PathConstraint("stay off the poles", lat, -np.pi / 2 + margin, np.pi / 2 - margin),
        ),
        embedding=embedding,
        chart_range=(-np.pi, np.pi, -1.4, 1.4),
        task_label="mass",
        effort_label="centre torque" if gimbal else "tangential force",
        effort_units=("N·m", "N·m") if gimbal else ("N", "N"),
    )


def _prismatic_leg_inverse_kinematics(point: FloatArray, r_min: float, r_max: float) -> FloatArray:
    """Leg angle and extension reaching ``point`` (extension strictly inside the range)."""
    dist = float(np.hypot(point[0], point[1]))
    if not r_min < dist < r_max:
        raise UnreachableError(
            f"point ({point[0]:.4g}, {point[1]:.4g}) at {dist:.4g} m is outside the leg's "
            f"extension range ({r_min:.4g}, {r_max:.4g}) m"
        )
    return np.array([np.arctan2(point[1], point[0]), dist])


def _prismatic_leg(p: Mapping[str, float]) -> Mechanism:
    import sympy as sp

    from geomotion.mechanics import Body, Mechanism, PathConstraint

    theta, r = sp.symbols("theta r", real=True)
    m = p["m"]
    tip = sp.Matrix([r * sp.cos(theta), r * sp.sin(theta)])
    jac = tip.jacobian([theta, r])
    r_min, r_max = p["r_min"], p["r_max"]
    return Mechanism(
        name="prismatic-leg",
        description=CATALOGUE["prismatic-leg"].description,
        coordinates=(theta, r),
        coordinate_names=("theta", "r"),
        coordinate_units=("rad", "m"),
        mass_matrix=sp.simplify(m * jac.T * jac),
        bodies=(Body(m, tip),),
        params=dict(p),
        task_map=tip,
        elevation=tip[1],
        constraints=(PathConstraint("leg extension range", r, r_min, r_max),),
        inverse_kinematics=partial(_prismatic_leg_inverse_kinematics, r_min=r_min, r_max=r_max),
        task_label="tip",
        chart_range=(0.0, np.pi, 0.3, 1.5),
        task_range=(-1.5, 1.5, -0.2, 1.5),
        linkage=(sp.Matrix([[0, 0], [tip[0], tip[1]]]),),
        effort_label="joint effort",
        effort_units=("N·m", "N"),
    )


def minitaur_toe_radius(psi: float, l1: float, l2: float) -> float:
    """Distance of the Minitaur's toe from the hip at half-spread ψ, m.

    Parameters
    ----------
    psi : float
        Half-spread ``ψ = (θ1−θ2)/2``, rad, in ``[0, π]``.
    l1, l2 : float
        Proximal and distal link lengths, m (``L2 > L1``).

    Returns
    -------
    float
        ``ρ(ψ) = L1 cos ψ + √(L2² − L1² sin² ψ)``: ``L1 + L2`` at the straight leg ψ = 0,
        √(L2² − L1²) at ψ = π/2 and ``L2 − L1`` at the fold ψ = π (decreasing in ψ).
    """
    return float(l1 * np.cos(psi) + np.sqrt(l2**2 - (l1 * np.sin(psi)) ** 2))


def minitaur_inverse_kinematics(
    point: FloatArray,
    l1: float,
    l2: float,
    psi_min: float,
    psi_max: float = MINITAUR_CONVEX_LIMIT,
) -> FloatArray:
    """Motor angles of the Minitaur kite reaching the toe position ``point``.

    The toe lies on the bisector ``φ = (θ1+θ2)/2`` at distance
    ``ρ = L1 cos ψ + √(L2² − L1² sin² ψ)``, ``ψ = (θ1−θ2)/2``; the leg needs
    ``ψ ∈ [ψ_min, ψ_max]`` (by default ``ψ_max = π/2``, the convex kite).

    Parameters
    ----------
    point : ndarray, shape=(2,)
        Toe position, m.
    l1, l2 : float
        Proximal and distal link lengths, m.
    psi_min : float
        Smallest half-spread ψ (the extension limit), rad.
    psi_max : float
        Largest half-spread ψ (the folding limit), rad, at most π.

    Returns
    -------
    ndarray, shape=(2,)
        Motor angles ``(θ1, θ2)``, rad.

    Raises
    ------
    UnreachableError
        Outside the annulus ``|L2 − L1| … L1 + L2`` or outside ``ψ ∈ [ψ_min, ψ_max]``.
    """
    rho = float(np.hypot(point[0], point[1]))
    if not abs(l2 - l1) < rho < l1 + l2:
        raise UnreachableError(
            f"toe point ({point[0]:.4g}, {point[1]:.4g}) at {rho:.4g} m is outside the "
            f"reachable annulus ({abs(l2 - l1):.4g}, {l1 + l2:.4g}) m"
        )
    cos_psi = (l1**2 + rho**2 - l2**2) / (2 * l1 * rho)
    psi = float(np.arccos(np.clip(cos_psi, -1.0, 1.0)))
    if not (psi_min <= psi <= psi_max):
        convex = psi_max == MINITAUR_CONVEX_LIMIT
        upper = "π/2" if convex else f"{psi_max:.3g}"
        raise UnreachableError(
            f"toe point ({point[0]:.4g}, {point[1]:.4g}) at {rho:.4g} m is outside the "
            f"{'convex-kite' if convex else 'leg'} workspace "
            f"[{minitaur_toe_radius(psi_max, l1, l2):.4g}, "
            f"{minitaur_toe_radius(psi_min, l1, l2):.4g}] m "
            f"(half-spread {psi:.3g} rad not in [{psi_min:.3g}, {upper}])"
        )
    phi = float(np.arctan2(point[1], point[0]))
    if phi > np.pi / 2:
        phi -= 2 * np.pi
    return np.array([phi + psi, phi - psi])


def _kite_constraint_name(psi_max: float) -> str:
    """The name of the Minitaur's half-spread constraint (error messages)."""
    if psi_max == MINITAUR_CONVEX_LIMIT:
        return "convex kite (half-spread ψ)"
    return "kite half-spread ψ (extension and folding limits)"


def _minitaur(p: Mapping[str, float]) -> Mechanism:
    import sympy as sp

    from geomotion.mechanics import Body, Mechanism, PathConstraint

    t1, t2 = sp.symbols("theta1 theta2", real=True)
    l1, l2, m, psi_min = p["L1"], p["L2"], p["m"], p["psi_min"]
    psi_max = p["psi_max"]
    if not l2 > l1:
        raise InvalidParameterError(f"minitaur needs L2 > L1 (got L1={l1}, L2={l2})")
    if not psi_max > psi_min:
        raise InvalidParameterError(
            f"parameter psi_max of minitaur must exceed psi_min = {psi_min:g} rad "
            f"(got {psi_max:g}): the leg needs a range of half-spreads ψ"
        )
    phi = (t1 + t2) / 2
    psi = (t1 - t2) / 2
    rho = l1 * sp.cos(psi) + sp.sqrt(l2**2 - l1**2 * sp.sin(psi) ** 2)
    toe = sp.Matrix([rho * sp.cos(phi), rho * sp.sin(phi)])
    jac = toe.jacobian([t1, t2])
    knees = [l1 * sp.Matrix([[sp.cos(t), sp.sin(t)]]) for t in (t1, t2)]
    return Mechanism(
        name="minitaur",
        description=CATALOGUE["minitaur"].description,
        coordinates=(t1, t2),
        coordinate_names=("theta1", "theta2"),
        coordinate_units=("rad", "rad"),
        mass_matrix=m * jac.T * jac,
        bodies=(Body(m, toe),),
        params=dict(p),
        task_map=toe,
        elevation=toe[1],
        constraints=(PathConstraint(_kite_constraint_name(psi_max), psi, psi_min, psi_max),),
        inverse_kinematics=partial(
            minitaur_inverse_kinematics, l1=l1, l2=l2, psi_min=psi_min, psi_max=psi_max
        ),
        task_label="toe",
        chart_range=(-1.6, 0.6, -2.7, -0.5),
        task_range=(-0.25, 0.25, -0.32, -0.12),
        linkage=tuple(sp.Matrix.vstack(sp.zeros(1, 2), knee, toe.T) for knee in knees),
        effort_label="motor torque",
        effort_units=("N·m", "N·m"),
    )


def _two_link(p: Mapping[str, float]) -> Mechanism:
    from geomotion.mechanics import Link, planar_serial_chain

    links = [
        Link(
            p["L1"],
            p["m1"],
            p["c1"] if p["c1"] >= 0 else p["L1"] / 2,
            p["I1"] if p["I1"] >= 0 else p["m1"] * p["L1"] ** 2 / 12,
        ),
        Link(
            p["L2"],
            p["m2"],
            p["c2"] if p["c2"] >= 0 else p["L2"] / 2,
            p["I2"] if p["I2"] >= 0 else p["m2"] * p["L2"] ** 2 / 12,
        ),
    ]
    mech = planar_serial_chain(
        "two-link-arm", links, description=CATALOGUE["two-link-arm"].description
    )
    mech.params = dict(p)
    return mech


def _sphere_entry(name: str, description: str, radius_key: str) -> CatalogueEntry:
    """The sphere (``radius_key="R"``) or the gimbal (``"rod"``): unit mass, unit radius."""
    return CatalogueEntry(
        name,
        description,
        {"m": 1.0, radius_key: 1.0, "pole_margin": 0.05},
        lambda p: _sphere_like(p, radius_key, gimbal=radius_key == "rod"),
        ("m", radius_key, "pole_margin"),
    )


CATALOGUE: dict[str, CatalogueEntry] = {
    "point-mass": CatalogueEntry(
        "point-mass",
        "a point mass in the plane: the flat metric of §2.2",
        {"m": 1.0},
        _point_mass,
        ("m",),
    ),
    "sphere": _sphere_entry(
        "sphere", "a point mass on a sphere driven by tangential forces (eq. 2.11)", "R"
    ),
    "gimbal": _sphere_entry(
        "gimbal",
        "a point mass on a massless rod driven by yaw and pitch torques (fig. 3.1c)",
        "rod",
    ),
    "prismatic-leg": CatalogueEntry(
        "prismatic-leg",
        "rotation + extension joint with the mass at the tip (fig. 3.3)",
        {"m": 1.0, "r_min": 0.05, "r_max": 10.0},
        _prismatic_leg,
        ("m", "r_min", "r_max"),
    ),
    "minitaur": CatalogueEntry(
        "minitaur",
        "Minitaur kite five-bar: coaxial hip motors, massless links, point mass at the toe (§3.4)",
        {"L1": 0.1, "L2": 0.2, "m": 0.73, "psi_min": 0.05, "psi_max": MINITAUR_CONVEX_LIMIT},
        _minitaur,
        ("L1", "L2", "m", "psi_min", "psi_max"),
    ),
    "two-link-arm": CatalogueEntry(
        "two-link-arm",
        "serial planar arm with distributed link mass and inertia",
        {
            "L1": 1.0,
            "L2": 1.0,
            "m1": 1.0,
            "m2": 1.0,
            "c1": -1.0,
            "c2": -1.0,
            "I1": -1.0,
            "I2": -1.0,
        },
        _two_link,
        ("L1", "L2", "m1", "m2"),
    ),
}


_RANGE_REASONS = {
    "psi_max": "ψ = π is the fold, where the knees coincide; beyond it the kite turns inside out",
}


def _parameter_value(key: str, value: object) -> float:
    """A parameter's value: a finite real number inside :data:`PARAMETER_RANGES`."""
    number = finite_scalar(value, f"parameter {key}")
    low, high, unit = PARAMETER_RANGES.get(key, (-np.inf, np.inf, ""))
    if not (number <= 0 and low > 0) and not low <= number <= high:
        reason = _RANGE_REASONS.get(
            key, "beyond that the mass matrix or the costs leave the floating-point range"
        )
        raise InvalidParameterError(
            f"parameter {key} must be between {low:g} and {high:g} {unit} (got {number:g}): "
            f"{reason}"
        )
    return number


@lru_cache(maxsize=64)
def _build_cached(name: str, items: tuple[tuple[str, float], ...]) -> Mechanism:
    """Built once per process; restored from its snapshot in a later one (no sympy)."""
    from geomotion.mechanics.mechanism_snapshot import cached_mechanism

    return cached_mechanism(
        f"catalogue:{name}", items, partial(CATALOGUE[name].builder, dict(items))
    )


def build_system(name: str, params: Mapping[str, float] | None = None) -> Mechanism:
    """Build a catalogue system with some parameters changed.

    Parameters
    ----------
    name : str
        A key of :data:`CATALOGUE`.
    params : mapping, optional
        Parameter overrides (SI units); unknown names and non-positive sizes are rejected.
        For ``two-link-arm`` a negative ``c``/``I`` means "uniform rod" (L/2, mL²/12).
        For ``minitaur``, ``psi_min`` and ``psi_max`` (rad) bound the half-spread
        ``ψ = (θ1−θ2)/2``: ``psi_min`` (default 0.05, in [1e-6, 1.5]) is the extension limit,
        off the straight-leg singularity ψ = 0 (toe at most ``ρ(ψ_min)`` from the hip, see
        :func:`minitaur_toe_radius`); ``psi_max`` (default π/2, the convex kite; in
        ``(psi_min, π]``) is the folding limit (toe at least ``ρ(ψ_max)`` from the hip).
        ``psi_max = π`` lifts it: only the fold ψ = π itself is left, where the knees coincide,
        the toe is ``L2 − L1`` from the hip and the mass matrix is singular.

    Returns
    -------
    Mechanism
    """
    if name not in CATALOGUE:
        known = ", ".join(sorted(CATALOGUE))
        raise UnknownSystemError(f"unknown system {name!r}; known systems: {known}")
    entry = CATALOGUE[name]
    merged = dict(entry.defaults)
    if params is not None and not isinstance(params, Mapping):
        raise InvalidParameterError(
            f"`params` must be a mapping of parameter names to numbers, got {type(params).__name__}"
        )
    for key, value in (params or {}).items():
        if key not in merged:
            allowed = ", ".join(merged)
            raise InvalidParameterError(
                f"system {name!r} has no parameter {key!r}; parameters: {allowed}"
            )
        merged[key] = _parameter_value(key, value)
    for key in entry.positive:
        if not merged[key] > 0:
            raise InvalidParameterError(f"parameter {key} of {name} must be > 0, got {merged[key]}")
    if name == "prismatic-leg" and not merged["r_max"] > merged["r_min"]:
        raise InvalidParameterError("prismatic-leg needs r_max > r_min")
    return _build_cached(name, tuple(sorted(merged.items())))
