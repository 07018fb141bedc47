"""Reproductions of the dissertation's analyses, each returning numbers, claims and figures.

Each chapter module lists its report studies in ``STUDIES`` (:class:`~.section.Study`);
:func:`all_studies` gathers them in report order.
"""

from __future__ import annotations

from geomotion.studies.section import CHAPTERS, Study

__all__ = ["all_studies"]


def all_studies() -> list[Study]:
    """Every report study, ordered by chapter (modules' own order within a chapter).

    Returns
    -------
    list of Study
    """
    from geomotion.studies import (
        contact_snake,
        fixed_base,
        impact,
        jumping,
        locomotion,
        robots,
        tracking,
    )

    studies = [
        *fixed_base.STUDIES,
        *tracking.STUDIES,
        *robots.STUDIES,
        *locomotion.STUDIES,
        *contact_snake.STUDIES,
        *impact.STUDIES,
        *jumping.STUDIES,
    ]
    return sorted(studies, key=lambda s: CHAPTERS.index(s.chapter))
