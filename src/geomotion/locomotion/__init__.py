"""Locomotion geometry on shape space (ch. 4, app. A): connections, curvature, frames, gaits.

Front doors (each returns a result with ``success``, ``message``, ``to_dict()``, ``summary()``):

* :func:`locomotion_model` — a named locomotor, ``.toml`` chain or saved fit → body and
  :class:`Connection` (:func:`build_connection` for a locomotor object);
* :func:`connection_at`, :func:`shape_field`, :func:`metric_surface_field` — A, ∂A, the metric
  and the constraint curvature at a shape or on a grid, the metric as a surface in ℝ³;
* :func:`displacement` — exact (SE(2) reconstruction) and Stokes displacement of a gait;
* :func:`body_motion` — the body executing a gait in the world: poses and outlines per frame;
* :func:`optimize_gait`, :func:`soap_bubble_flow` — maximum-displacement/efficiency gaits;
* :func:`pace_gait` — the optimal timing along a fixed gait curve;
* :func:`minimum_perturbation_frame` — the minimum-perturbation body frame on a grid.

A new locomotor subclasses :class:`~geomotion.mechanics.locomotor.Locomotor` (see its docstring
for what it must declare); everything here works from its Pfaffian.
"""

from typing import TYPE_CHECKING

from geomotion._deprecation import renamed
from geomotion._lazy import lazy_exports

# eager: `gait_costs` is both this function and its module's name; importing the module
# would otherwise leave the package attribute pointing at the module
from geomotion.locomotion.gait_costs import GaitCosts, gait_costs, gait_trajectory_costs

#: public name → defining module; each loads on first use (geomotion._lazy)
_EXPORTS = {
    "MINIMUM_PERTURBATION": "geomotion.locomotion.build",
    "build_connection": "geomotion.locomotion.build",
    "tabulate": "geomotion.locomotion.build",
    "Connection": "geomotion.locomotion.connection",
    "ConnectionValues": "geomotion.locomotion.connection",
    "FrameChange": "geomotion.locomotion.connection",
    "LocalConnection": "geomotion.locomotion.connection",
    "TabulatedConnection": "geomotion.locomotion.connection",
    "connection_from_pfaffian": "geomotion.locomotion.connection",
    "shape_grid": "geomotion.locomotion.connection",
    "constraint_curvature": "geomotion.locomotion.curvature",
    "lie_bracket": "geomotion.locomotion.curvature",
    "shape_pairs": "geomotion.locomotion.curvature",
    "FIELD_GRID": "geomotion.locomotion.fields",
    "ConnectionAtShape": "geomotion.locomotion.fields",
    "MetricSurfaceField": "geomotion.locomotion.fields",
    "ShapeField": "geomotion.locomotion.fields",
    "cartographic_chart": "geomotion.locomotion.fields",
    "connection_at": "geomotion.locomotion.fields",
    "metric_surface_field": "geomotion.locomotion.fields",
    "shape_field": "geomotion.locomotion.fields",
    "gait_from_csv": "geomotion.locomotion.gait_files",
    "GAIT_COSTS": "geomotion.locomotion.gait_optimizer",
    "GAIT_DIRECTIONS": "geomotion.locomotion.gait_optimizer",
    "GAIT_FRAME": "geomotion.locomotion.gait_optimizer",
    "GAIT_METHODS": "geomotion.locomotion.gait_optimizer",
    "GAIT_OBJECTIVES": "geomotion.locomotion.gait_optimizer",
    "GAIT_WAYPOINTS": "geomotion.locomotion.gait_optimizer",
    "optimize_gait": "geomotion.locomotion.gait_optimizer",
    "GaitProblem": "geomotion.locomotion.gait_problem",
    "GaitProgress": "geomotion.locomotion.gait_result",
    "GaitResult": "geomotion.locomotion.gait_result",
    "CircleGait": "geomotion.locomotion.gaits",
    "EllipseGait": "geomotion.locomotion.gaits",
    "FourierGait": "geomotion.locomotion.gaits",
    "Gait": "geomotion.locomotion.gaits",
    "PolygonGait": "geomotion.locomotion.gaits",
    "SplineGait": "geomotion.locomotion.gaits",
    "FrameShift": "geomotion.locomotion.min_perturbation",
    "minimum_perturbation_frame": "geomotion.locomotion.min_perturbation",
    "LocomotionModel": "geomotion.locomotion.models",
    "LocomotorBody": "geomotion.locomotion.models",
    "locomotion_model": "geomotion.locomotion.models",
    "BodyMotion": "geomotion.locomotion.motion",
    "body_motion": "geomotion.locomotion.motion",
    "PacedGait": "geomotion.locomotion.paced_gait",
    "circle_start": "geomotion.locomotion.paced_gait",
    "trig_matrices": "geomotion.locomotion.paced_gait",
    "PACING_NODES": "geomotion.locomotion.pacing",
    "PACING_PERIOD": "geomotion.locomotion.pacing",
    "PACING_WAYPOINTS": "geomotion.locomotion.pacing",
    "GaitPacing": "geomotion.locomotion.pacing",
    "pace_gait": "geomotion.locomotion.pacing",
    "COST_WAYPOINTS": "geomotion.locomotion.reconstruction",
    "DisplacementResult": "geomotion.locomotion.reconstruction",
    "displacement": "geomotion.locomotion.reconstruction",
    "exact_displacement": "geomotion.locomotion.reconstruction",
    "gait_path_length": "geomotion.locomotion.reconstruction",
    "se2_compose": "geomotion.locomotion.reconstruction",
    "se2_inverse": "geomotion.locomotion.reconstruction",
    "stokes_displacement": "geomotion.locomotion.reconstruction",
    "ShiftedConnection": "geomotion.locomotion.shifted_connection",
    "FlowResult": "geomotion.locomotion.soap_bubble",
    "SoapBubbleTerms": "geomotion.locomotion.soap_bubble",
    "soap_bubble_flow": "geomotion.locomotion.soap_bubble",
}
__getattr__, __dir__ = lazy_exports(
    __name__,
    _EXPORTS,
    renamed(
        "geomotion.locomotion",
        {"trajectory_costs": ("geomotion.locomotion", "gait_trajectory_costs")},
    ),
)

if TYPE_CHECKING:  # the static view of the lazy names, for mypy and editors
    from geomotion.locomotion.build import MINIMUM_PERTURBATION, build_connection, tabulate
    from geomotion.locomotion.connection import (
        Connection,
        ConnectionValues,
        FrameChange,
        LocalConnection,
        TabulatedConnection,
        connection_from_pfaffian,
        shape_grid,
    )
    from geomotion.locomotion.curvature import constraint_curvature, lie_bracket, shape_pairs
    from geomotion.locomotion.fields import (
        FIELD_GRID,
        ConnectionAtShape,
        MetricSurfaceField,
        ShapeField,
        cartographic_chart,
        connection_at,
        metric_surface_field,
        shape_field,
    )
    from geomotion.locomotion.gait_files import gait_from_csv
    from geomotion.locomotion.gait_optimizer import (
        GAIT_COSTS,
        GAIT_DIRECTIONS,
        GAIT_FRAME,
        GAIT_METHODS,
        GAIT_OBJECTIVES,
        GAIT_WAYPOINTS,
        optimize_gait,
    )
    from geomotion.locomotion.gait_problem import GaitProblem
    from geomotion.locomotion.gait_result import GaitProgress, GaitResult
    from geomotion.locomotion.gaits import (
        CircleGait,
        EllipseGait,
        FourierGait,
        Gait,
        PolygonGait,
        SplineGait,
    )
    from geomotion.locomotion.min_perturbation import FrameShift, minimum_perturbation_frame
    from geomotion.locomotion.models import LocomotionModel, LocomotorBody, locomotion_model
    from geomotion.locomotion.motion import BodyMotion, body_motion
    from geomotion.locomotion.paced_gait import PacedGait, circle_start, trig_matrices
    from geomotion.locomotion.pacing import (
        PACING_NODES,
        PACING_PERIOD,
        PACING_WAYPOINTS,
        GaitPacing,
        pace_gait,
    )
    from geomotion.locomotion.reconstruction import (
        COST_WAYPOINTS,
        DisplacementResult,
        displacement,
        exact_displacement,
        gait_path_length,
        se2_compose,
        se2_inverse,
        stokes_displacement,
    )
    from geomotion.locomotion.shifted_connection import ShiftedConnection
    from geomotion.locomotion.soap_bubble import FlowResult, SoapBubbleTerms, soap_bubble_flow


__all__ = [
    "GAIT_COSTS",
    "GAIT_DIRECTIONS",
    "GAIT_FRAME",
    "GAIT_WAYPOINTS",
    "PACING_NODES",
    "PACING_PERIOD",
    "PACING_WAYPOINTS",
    "COST_WAYPOINTS",
    "FIELD_GRID",
    "GAIT_METHODS",
    "GAIT_OBJECTIVES",
    "MINIMUM_PERTURBATION",
    "LocomotorBody",
    "BodyMotion",
    "CircleGait",
    "Connection",
    "ConnectionAtShape",
    "ConnectionValues",
    "DisplacementResult",
    "EllipseGait",
    "FlowResult",
    "FourierGait",
    "FrameChange",
    "FrameShift",
    "Gait",
    "GaitCosts",
    "GaitPacing",
    "GaitProblem",
    "GaitProgress",
    "GaitResult",
    "LocalConnection",
    "LocomotionModel",
    "MetricSurfaceField",
    "PacedGait",
    "PolygonGait",
    "ShapeField",
    "SoapBubbleTerms",
    "SplineGait",
    "ShiftedConnection",
    "TabulatedConnection",
    "body_motion",
    "build_connection",
    "circle_start",
    "cartographic_chart",
    "connection_at",
    "connection_from_pfaffian",
    "constraint_curvature",
    "displacement",
    "exact_displacement",
    "gait_costs",
    "gait_from_csv",
    "gait_path_length",
    "gait_trajectory_costs",
    "lie_bracket",
    "locomotion_model",
    "metric_surface_field",
    "minimum_perturbation_frame",
    "optimize_gait",
    "pace_gait",
    "se2_compose",
    "se2_inverse",
    "shape_field",
    "shape_grid",
    "shape_pairs",
    "soap_bubble_flow",
    "stokes_displacement",
    "tabulate",
    "trig_matrices",
]
