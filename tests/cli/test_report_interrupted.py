"""An interrupted report keeps the studies it finished (index.html, report.json, figures)."""

import json

import pytest
from matplotlib.figure import Figure

from geomotion.report import build_report
from geomotion.studies.section import CHAPTERS, FigureItem, Section, Study


def first_study(quick: bool = False) -> Section:
    fig = Figure(figsize=(2, 2))
    fig.add_subplot().plot([0, 1], [1, 0])
    return Section(
        "A finished study",
        ["done"],
        figures=[FigureItem("fig_a", fig, "a line")],
        numbers={"x": 1.0},
    )


def interrupted_study(quick: bool = False) -> Section:
    raise KeyboardInterrupt


def never_run(quick: bool = False) -> Section:
    raise AssertionError("the report went on after Ctrl-C")


def test_ctrl_c_writes_the_finished_studies_and_says_it_is_incomplete(tmp_path):
    studies = [
        Study(CHAPTERS[0], first_study),
        Study(CHAPTERS[0], interrupted_study),
        Study(CHAPTERS[0], never_run),
    ]
    with pytest.raises(KeyboardInterrupt, match="interrupted after 1 of 3 studies"):
        build_report(tmp_path / "r", progress=False, studies=studies)
    page = (tmp_path / "r" / "index.html").read_text()
    assert "A finished study" in page and "Incomplete:" in page and "1 of 3" in page
    assert list(json.loads((tmp_path / "r" / "report.json").read_text())) == ["A finished study"]
    assert (tmp_path / "r" / "figures" / "fig_a.png").read_bytes().startswith(b"\x89PNG")
    assert not [p for p in (tmp_path / "r").rglob("*.part")]


def test_a_complete_report_has_no_incomplete_banner(tmp_path):
    index, numbers = build_report(
        tmp_path / "r", progress=False, studies=[Study(CHAPTERS[0], first_study)]
    )
    assert "Incomplete:" not in index.read_text() and list(numbers) == ["A finished study"]
