"""Studies of chapters 2–3: pacing, sphere geodesics, gimbal, Minitaur leg, prismatic leg.

Each function reproduces one analysis of the dissertation and returns a
:class:`~geomotion.studies.section.Section` (paragraphs, tables, figures, JSON-safe numbers and
the dissertation's claims with computed verdicts) for the report. ``quick=True`` lowers the
resolutions (a smoke test of the pipeline).
"""

from geomotion.studies.fixed_base.minitaur import minitaur_claims, minitaur_study
from geomotion.studies.fixed_base.prismatic_leg import prismatic_leg_claims, prismatic_leg_study
from geomotion.studies.fixed_base.racetrack import racetrack_claims, racetrack_study
from geomotion.studies.fixed_base.sphere import sphere_geodesic_study, sphere_gimbal_study
from geomotion.studies.section import CHAPTERS, Study

__all__ = [
    "racetrack_study",
    "sphere_geodesic_study",
    "sphere_gimbal_study",
    "minitaur_study",
    "prismatic_leg_study",
    "racetrack_claims",
    "minitaur_claims",
    "prismatic_leg_claims",
    "STUDIES",
]

STUDIES: list[Study] = [
    Study(CHAPTERS[0], racetrack_study),  # chapter 2
    Study(CHAPTERS[0], sphere_geodesic_study),  # chapter 2
    Study(CHAPTERS[1], sphere_gimbal_study),  # chapter 3
    Study(CHAPTERS[1], minitaur_study),  # chapter 3
    Study(CHAPTERS[1], prismatic_leg_study),  # chapter 3
]
"""This package's report studies, in report order."""
