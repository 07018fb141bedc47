"""Locomotion geometry on shape space: connections, curvature, body frames, gaits, displacement."""

from geomotion.locomotion.build import MINIMUM_PERTURBATION, build_connection, tabulate
from geomotion.locomotion.connection import (
    Connection,
    ConnectionValues,
    LocalConnection,
    TabulatedConnection,
    connection_from_pfaffian,
    shape_grid,
)
from geomotion.locomotion.curvature import constraint_curvature, lie_bracket, shape_pairs
from geomotion.locomotion.gait_costs import GaitCosts, gait_costs, gait_trajectory_costs
from geomotion.locomotion.gaits import (
    CircleGait,
    EllipseGait,
    FourierGait,
    Gait,
    PolygonGait,
    SplineGait,
    gait_from_csv,
)
from geomotion.locomotion.paced_gait import PacedGait, trig_matrices
from geomotion.locomotion.reconstruction import (
    DisplacementResult,
    displacement,
    exact_displacement,
    gait_path_length,
    se2_compose,
    se2_inverse,
    stokes_displacement,
)

__all__ = [
    "MINIMUM_PERTURBATION",
    "CircleGait",
    "Connection",
    "ConnectionValues",
    "DisplacementResult",
    "EllipseGait",
    "FourierGait",
    "GaitCosts",
    "PacedGait",
    "Gait",
    "LocalConnection",
    "PolygonGait",
    "SplineGait",
    "TabulatedConnection",
    "build_connection",
    "connection_from_pfaffian",
    "constraint_curvature",
    "displacement",
    "exact_displacement",
    "gait_costs",
    "gait_from_csv",
    "gait_path_length",
    "lie_bracket",
    "se2_compose",
    "se2_inverse",
    "shape_grid",
    "shape_pairs",
    "stokes_displacement",
    "tabulate",
    "gait_trajectory_costs",
    "trig_matrices",
]
