"""Studies of chapter 4, appendix A and chapter 7: locomotion geometry of moving-base systems.

* :mod:`.fields` — :func:`locomotion_fields_study` (curvature and metric fields of every
  locomotor, figs. 4.4, 4.8–4.10, A.4) and :func:`body_frames_study` (the Stokes
  approximation's error by body frame, app. A.3);
* :mod:`.coupled` — :func:`coupled_flow_study` (the boundary-element ideal fluid, §4.7.4);
* :mod:`.gaits` — :func:`pacing_study` (fig. 4.11) and :func:`gait_optimizer_study`
  (figs. 4.8–4.10, 4.12, §4.5.1);
* :mod:`.empirical` — :func:`empirical_study` (ch. 7, SYNTHETIC data).

Each records the dissertation's statements it checks as :class:`~geomotion.studies.section.Claim`
s in ``section.claims``; ``quick=True`` lowers the resolutions (a smoke test of the pipeline).
Their displacements, optimal gaits and connections are kept per process and shared between them
(and the contact-snake study), the independent ones made side by side on the local cores
(:mod:`._shared`).
"""

from geomotion.studies.locomotion.coupled import coupled_flow_study
from geomotion.studies.locomotion.empirical import empirical_study
from geomotion.studies.locomotion.fields import body_frames_study, locomotion_fields_study
from geomotion.studies.locomotion.gaits import gait_optimizer_study, pacing_study
from geomotion.studies.section import CHAPTERS, Study

__all__ = [
    "STUDIES",
    "body_frames_study",
    "coupled_flow_study",
    "empirical_study",
    "gait_optimizer_study",
    "locomotion_fields_study",
    "pacing_study",
]

STUDIES: list[Study] = [
    Study(CHAPTERS[2], locomotion_fields_study),  # chapter 4
    Study(CHAPTERS[2], body_frames_study),  # chapter 4
    Study(CHAPTERS[2], coupled_flow_study),  # chapter 4
    Study(CHAPTERS[2], pacing_study),  # chapter 4
    Study(CHAPTERS[2], gait_optimizer_study),  # chapter 4
    Study(CHAPTERS[5], empirical_study),  # chapter 7
]
"""This package's report studies, in report order."""
