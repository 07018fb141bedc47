"""Studies of chapter 5: bouncing a tethered puck (figs. 5.5, 5.7, 5.9–5.12, 5.14–5.17).

Each study reproduces one analysis of the dissertation with :mod:`geomotion.impact` and returns a
:class:`~geomotion.studies.section.Section` (paragraphs, tables, figures, JSON-safe numbers and
the dissertation's claims with computed verdicts) for the report. ``quick=True`` lowers the
resolutions (a smoke test of the pipeline).

Conventions are those of :mod:`geomotion.impact.puck`: the tether angle ``ψ`` is the pre-impact
velocity's direction from the tether (the dissertation's "45° tether" is ``ψ = 45°`` and its
inline "90° tether" is ``ψ = 0``); the offset ``α`` is the attachment→centre direction from the
tether, counter-clockwise. Angles in tables are in degrees where the header says so.
"""

from geomotion.studies.impact.energy_ellipse import energy_ellipse_study
from geomotion.studies.impact.experiment import experiment_comparison_study
from geomotion.studies.impact.impulse_bounce import impulse_bounce_study
from geomotion.studies.impact.spring_tether import spring_tether_study
from geomotion.studies.section import CHAPTERS, Study

__all__ = [
    "STUDIES",
    "energy_ellipse_study",
    "experiment_comparison_study",
    "impulse_bounce_study",
    "spring_tether_study",
]

STUDIES: list[Study] = [
    Study(CHAPTERS[3], impulse_bounce_study),  # chapter 5
    Study(CHAPTERS[3], energy_ellipse_study),  # chapter 5
    Study(CHAPTERS[3], spring_tether_study),  # chapter 5
    Study(CHAPTERS[3], experiment_comparison_study),  # chapter 5
]
"""The chapter's report studies, in report order."""
