"""The common shape of a study's output: numbers, tables and figures for the report."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from matplotlib.figure import Figure

__all__ = ["FigureItem", "Table", "Section", "rounded"]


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


@dataclass
class Section:
    """One report section: a title, paragraphs (plain text or simple HTML), tables, figures.

    ``numbers`` holds the section's key results as JSON-safe values (also written to
    ``report.json``).
    """

    title: str
    paragraphs: list[str] = field(default_factory=list)
    tables: list[Table] = field(default_factory=list)
    figures: list[FigureItem] = field(default_factory=list)
    numbers: dict[str, Any] = field(default_factory=dict)


def rounded(x: float, digits: int = 4) -> float:
    """``x`` to ``digits`` significant figures, for tables."""
    return float(f"{x:.{digits}g}")
