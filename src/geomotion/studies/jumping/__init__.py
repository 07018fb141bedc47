"""Studies of chapter 6: the jumping-spider mechanism (figs. 6.4–6.8, §6.5 and §6.7).

Each study reproduces one analysis of the dissertation with :mod:`geomotion.jumping` and
returns a :class:`~geomotion.studies.section.Section` (paragraphs, tables, figures, JSON-safe
numbers and the dissertation's claims with computed verdicts) for the report. ``quick=True``
lowers the resolutions (a smoke test of the pipeline).

* :func:`jump_regimes_study` (:mod:`~geomotion.studies.jumping.regimes`): figs. 6.4–6.7;
* :func:`vaulting_region_study` (:mod:`~geomotion.studies.jumping.region`): fig. 6.8;
* :func:`flatness_claim_study` (:mod:`~geomotion.studies.jumping.flatness`): §6.1 / §6.7.

Conventions are those of :mod:`geomotion.jumping.model`: ``α₁`` is the front-leg angle at the
hip measured from the spring's line of action (0: the front leg along it, 90°: perpendicular),
``β`` the aim angle (the line of action's initial elevation, the launch of an ideal aiming jump),
``ρ = k / (m g (L₁ + L₂))`` (eq. 6.1 for the torsional knee spring). The dissertation's fixed
parameters are used: ``L₁ = L₂ = L₃ / 2`` (82.5 mm) and ``α₂₀ = 2.2 rad``. Angles in tables are
in degrees. The "hypothetical unsupported jump" is the same start with the front leg removed.
"""

from geomotion.studies.jumping.flatness import flatness_claim_study
from geomotion.studies.jumping.regimes import jump_regimes_study
from geomotion.studies.jumping.region import vaulting_region_study
from geomotion.studies.section import CHAPTERS, Study

__all__ = [
    "STUDIES",
    "flatness_claim_study",
    "jump_regimes_study",
    "vaulting_region_study",
]

STUDIES: list[Study] = [
    Study(CHAPTERS[4], jump_regimes_study),  # chapter 6
    Study(CHAPTERS[4], vaulting_region_study),  # chapter 6
    Study(CHAPTERS[4], flatness_claim_study),  # chapter 6
]
"""This module's report studies, in report order."""
