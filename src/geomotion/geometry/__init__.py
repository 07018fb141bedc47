"""Riemannian geometry of configuration spaces with the mass matrix as metric (ch. 2).

Nothing here knows about physics: a :class:`MetricField` is any smooth SPD matrix field with an
exact first derivative.

Glossary of the short names used inside functions: ``q`` configuration, ``qdot``/``qddot`` its
time derivatives, ``M`` metric (mass matrix), ``dM[..., i, j, k] = ∂M_ij/∂q_k``,
``Γ[..., i, j, k] = Γⁱ_jk`` (contravariant index first), ``A`` covariant acceleration
``q̈ + Γ(q̇, q̇)``, ``v`` metric speed, ``a_t`` tangential acceleration, ``κ_g`` geodesic curvature,
``J`` Jacobian into tangential–normal coordinates (``JᵀJ = M``), ``W`` actuator-effort form
(``‖u‖² = τᵀ W τ``), ``J W Jᵀ`` the everted metric.
"""

from typing import TYPE_CHECKING

from geomotion._lazy import lazy_exports

# eager, because the function shares its module's name: importing the submodule would otherwise
# bind ``geomotion.geometry.christoffel`` to the module (NumPy only, light)
from geomotion.geometry.christoffel import christoffel

#: public name → defining module; each loads on first use (geomotion._lazy)
_EXPORTS = {
    "MetricField": "geomotion.geometry._metric",
    "FunctionMetric": "geomotion.geometry._metric",
    "as_points": "geomotion.geometry._metric",
    "check_spd": "geomotion.geometry._metric",
    "christoffel_first_kind": "geomotion.geometry.christoffel",
    "christoffel_from_field": "geomotion.geometry.christoffel",
    "covariant_acceleration": "geomotion.geometry.christoffel",
    "inverse_dynamics": "geomotion.geometry.christoffel",
    "quadratic_christoffel": "geomotion.geometry.christoffel",
    "EllipseField": "geomotion.geometry.ellipses",
    "ellipse_field": "geomotion.geometry.ellipses",
    "CurveDecomposition": "geomotion.geometry.frame",
    "decompose_trajectory": "geomotion.geometry.frame",
    "everted_metric": "geomotion.geometry.frame",
    "tangent_normal_frame": "geomotion.geometry.frame",
    "GeodesicPath": "geomotion.geometry.geodesic",
    "geodesic_bvp": "geomotion.geometry.geodesic",
    "geodesic_ivp": "geomotion.geometry.geodesic",
    "kinetic_energy": "geomotion.geometry.geodesic",
    "metric_speed": "geomotion.geometry.geodesic",
}
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

if TYPE_CHECKING:  # the static view of the lazy names, for mypy and editors
    from geomotion.geometry._metric import FunctionMetric, MetricField, as_points, check_spd
    from geomotion.geometry.christoffel import (
        christoffel,
        christoffel_first_kind,
        christoffel_from_field,
        covariant_acceleration,
        inverse_dynamics,
        quadratic_christoffel,
    )
    from geomotion.geometry.ellipses import EllipseField, ellipse_field
    from geomotion.geometry.frame import (
        CurveDecomposition,
        decompose_trajectory,
        everted_metric,
        tangent_normal_frame,
    )
    from geomotion.geometry.geodesic import (
        GeodesicPath,
        geodesic_bvp,
        geodesic_ivp,
        kinetic_energy,
        metric_speed,
    )

__all__ = [
    "MetricField",
    "FunctionMetric",
    "as_points",
    "check_spd",
    "christoffel",
    "christoffel_first_kind",
    "christoffel_from_field",
    "covariant_acceleration",
    "inverse_dynamics",
    "quadratic_christoffel",
    "EllipseField",
    "ellipse_field",
    "CurveDecomposition",
    "decompose_trajectory",
    "everted_metric",
    "tangent_normal_frame",
    "GeodesicPath",
    "geodesic_bvp",
    "geodesic_ivp",
    "kinetic_energy",
    "metric_speed",
]
