"""The common shape of a study's output: numbers, tables and figures for the report."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any, Literal

from matplotlib.figure import Figure

__all__ = [
    "Claim",
    "FigureItem",
    "NOT_REPRODUCED",
    "REPRODUCED",
    "REPRODUCED_WITH_CORRECTION",
    "Section",
    "Study",
    "Table",
    "CHAPTERS",
    "Verdict",
    "rounded",
]

Verdict = Literal["reproduced", "reproduced with correction", "not reproduced"]
REPRODUCED: Verdict = "reproduced"
REPRODUCED_WITH_CORRECTION: Verdict = "reproduced with correction"
NOT_REPRODUCED: Verdict = "not reproduced"


@dataclass(frozen=True)
class FigureItem:
    """A figure with a file stem (``fig_3_2_minitaur``) and a caption."""

    name: str
    figure: Figure
    caption: str


@dataclass(frozen=True)
class Table:
    """A small table: header row, rows of cells (numbers are formatted by the report)."""

    title: str
    header: Sequence[str]
    rows: Sequence[Sequence[Any]]


@dataclass(frozen=True)
class Claim:
    """One checked statement of the dissertation: its value, ours, and the verdict.

    Build claims with :meth:`numeric` (a number compared within a tolerance) or :meth:`holds`
    (a qualitative statement tested by a computed condition), so that every verdict is
    computed from the study's own results, never written by hand.

    Attributes
    ----------
    statement : str
        The claim in a few words ("IC_τ of the biased geodesic is below the baseline's").
    source : str
        Where the dissertation makes it ("§3.4, fig. 3.7", "eq. (5.12)").
    dissertation : float or str
        The dissertation's value (a printed number) or its wording of a qualitative claim.
    ours : float or str
        geomotion's value (same units as ``dissertation``) or what was found.
    verdict : {"reproduced", "reproduced with correction", "not reproduced"}
        "reproduced with correction" means ours agrees once a recorded erratum is applied.
    note : str
        The tolerance used, the erratum applied, or why it differs.
    """

    statement: str
    source: str
    dissertation: float | str
    ours: float | str
    verdict: Verdict
    note: str = ""

    @classmethod
    def numeric(
        cls,
        statement: str,
        source: str,
        *,
        dissertation: float,
        ours: float,
        rtol: float = 0.0,
        atol: float = 0.0,
        corrected: float | None = None,
        erratum: str = "",
        note: str = "",
    ) -> Claim:
        """Compare a computed number with the dissertation's printed one.

        Parameters
        ----------
        statement, source : str
            As the attributes.
        dissertation : float
            The printed value.
        ours : float
            The computed value, same units.
        rtol, atol : float
            The comparison ``|ours − ref| <= atol + rtol·|ref|``; choose them from the
            precision the dissertation prints (3 significant figures → ``rtol=5e-3``).
        corrected : float, optional
            The value the dissertation's own method gives once ``erratum`` is applied; when the
            printed value does not match but this does, the verdict is "reproduced with
            correction".
        erratum : str
            The erratum's name (as in ``notes.ERRATA``), required with ``corrected``.
        note : str
            Free text appended to the tolerance.

        Returns
        -------
        Claim
        """
        ours_f, ref = float(ours), float(dissertation)
        tolerance = _tolerance_text(rtol, atol)
        if _close(ours_f, ref, rtol, atol):
            verdict: Verdict = REPRODUCED
        elif corrected is not None and _close(ours_f, float(corrected), rtol, atol):
            verdict = REPRODUCED_WITH_CORRECTION
            tolerance += f"; corrected value {float(corrected):.6g} ({erratum or 'see errata'})"
        else:
            verdict = NOT_REPRODUCED
        return cls(
            statement, source, ref, ours_f, verdict, "; ".join(filter(None, [tolerance, note]))
        )

    @classmethod
    def holds(
        cls,
        statement: str,
        source: str,
        *,
        condition: bool,
        ours: str,
        dissertation: str = "holds",
        corrected: bool = False,
        note: str = "",
    ) -> Claim:
        """A qualitative claim, decided by a computed ``condition``.

        Parameters
        ----------
        statement, source : str
            As the attributes.
        condition : bool
            Whether the study's results bear the claim out.
        ours : str
            What was found, with the deciding numbers ("max |Δ| = 3e-9 over 400 states").
        dissertation : str
            The dissertation's wording of what it found.
        corrected : bool
            True where the claim holds only after an erratum (named in ``note``).
        note : str
            Free text.

        Returns
        -------
        Claim
        """
        if not condition:
            verdict: Verdict = NOT_REPRODUCED
        else:
            verdict = REPRODUCED_WITH_CORRECTION if corrected else REPRODUCED
        return cls(statement, source, dissertation, ours, verdict, note)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe record (the report's scorecard row).

        Returns
        -------
        dict
        """
        return {
            "statement": self.statement,
            "source": self.source,
            "dissertation": self.dissertation,
            "ours": self.ours,
            "verdict": self.verdict,
            "note": self.note,
        }


def _close(a: float, b: float, rtol: float, atol: float) -> bool:
    return math.isfinite(a) and abs(a - b) <= atol + rtol * abs(b)


def _tolerance_text(rtol: float, atol: float) -> str:
    parts = [f"rtol {rtol:g}" if rtol else "", f"atol {atol:g}" if atol else ""]
    return "tolerance " + ", ".join(p for p in parts if p) if rtol or atol else "exact"


@dataclass
class Section:
    """One report section: a title, paragraphs (plain text or simple HTML), tables, figures.

    ``numbers`` holds the section's key results as JSON-safe values (also written to
    ``report.json``); ``claims`` the dissertation's statements the section checks, each with its
    computed verdict (the report's scorecard).
    """

    title: str
    paragraphs: list[str] = field(default_factory=list)
    tables: list[Table] = field(default_factory=list)
    figures: list[FigureItem] = field(default_factory=list)
    numbers: dict[str, Any] = field(default_factory=dict)
    claims: list[Claim] = field(default_factory=list)


def rounded(x: float, digits: int = 4) -> float:
    """``x`` to ``digits`` significant figures, for tables.

    Parameters
    ----------
    x : float
        The number.
    digits : int, optional
        Significant figures.

    Returns
    -------
    float
    """
    return float(f"{x:.{digits}g}")


CHAPTERS: tuple[str, ...] = (
    "Chapter 2 — geometry of inertia",
    "Chapter 3 — fixed-base planning",
    "Chapter 4 — moving-base locomotion",
    "Chapter 5 — impact",
    "Chapter 6 — fast energy release",
    "Chapter 7 — empirical models",
)
"""The report's chapter headings, in report order."""


@dataclass(frozen=True)
class Study:
    """A report study: the chapter heading it belongs to (one of :data:`CHAPTERS`) and its run.

    ``run(quick=...)`` returns the :class:`Section`; ``quick`` lowers resolutions (a smoke
    test of the pipeline). An ``alongside`` study runs in a worker process from the report's
    start, beside the others (:mod:`geomotion.report_alongside`): one that is long and keeps a
    single core busy outside Python (compilers, a peer's solver); its section must pickle.
    """

    chapter: str
    run: Callable[..., Section]
    alongside: bool = False

    def __post_init__(self) -> None:
        if self.chapter not in CHAPTERS:
            raise ValueError(f"unknown chapter {self.chapter!r}; known: {CHAPTERS}")

    @property
    def name(self) -> str:
        """The study function's name (shown on the progress bar)."""
        return self.run.__name__
