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

from geomotion._deprecation import renamed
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
from geomotion.locomotion.gait_costs import GaitCosts, gait_costs, gait_trajectory_costs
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

__getattr__ = renamed(
    "geomotion.locomotion",
    {"trajectory_costs": ("geomotion.locomotion", "gait_trajectory_costs")},
)
