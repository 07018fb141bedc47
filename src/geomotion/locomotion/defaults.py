"""The locomotion commands' defaults, in one module that imports nothing heavy.

The command line reads these when it builds its options; the modules that own them
(:mod:`~geomotion.locomotion.fields`, :mod:`~geomotion.locomotion.gait_optimizer`,
:mod:`~geomotion.locomotion.pacing`, :mod:`~geomotion.locomotion.reconstruction`) re-export
them, so ``geomotion displacement`` does not load the optimizers to show its ``--help``.
"""

from __future__ import annotations

__all__ = [
    "COST_WAYPOINTS",
    "FIELD_GRID",
    "GAIT_MAX_WAYPOINTS",
    "GAIT_TOL",
    "GAIT_WAYPOINTS",
    "PACING_NODES",
    "PACING_PERIOD",
    "PACING_WAYPOINTS",
]

#: grid points per shape axis of a field (``geomotion field``'s default)
FIELD_GRID = 41
#: waypoints of the optimizer's starting gait (``geomotion gait``'s default)
GAIT_WAYPOINTS = 16
#: relative change of the objective under waypoint doubling at which refinement stops
GAIT_TOL = 1e-4
#: most waypoints the refinement uses unless asked for more (up to the ceiling of 64,
#: ``GEOMOTION_MAX_GAIT_WAYPOINTS``): a 64-waypoint solve of a bound-pressing inertial optimum
#: took minutes on this 2-core machine (dense SLSQP), 32 waypoints seconds
GAIT_MAX_WAYPOINTS = 32
#: cycle duration ``T`` of a pacing, s
PACING_PERIOD = 1.0
#: collocation nodes of the pacing problem
PACING_NODES = 128
#: waypoints, evenly spaced in time, at which the paced gait is reported
PACING_WAYPOINTS = 64
#: waypoints (evenly spaced in time) of the gait costs ``geomotion displacement`` reports
COST_WAYPOINTS = 64
