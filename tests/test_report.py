import json
import re
from pathlib import Path

from geomotion.report import build_report
from geomotion.studies.notes import ERRATA, MODELLING_CHOICES

README = Path(__file__).resolve().parents[1] / "README.md"


def test_quick_report_has_every_section_figure_and_note(tmp_path):
    index, numbers = build_report(tmp_path, quick=True, progress=False)
    page = index.read_text(encoding="utf-8")
    assert page.count("<figure>") >= 8
    assert page.count("data:image/png;base64,") == page.count("<figure>")
    for title in numbers:
        assert title.split(" (")[0] in page
    for name, _text in MODELLING_CHOICES + ERRATA:
        assert name in page
    data = json.loads((tmp_path / "report.json").read_text())
    minitaur = next(v for k, v in data.items() if "Minitaur" in k and "tracking" not in k.lower())
    assert minitaur["seconds"] > 0
    assert len(list((tmp_path / "figures").glob("*.png"))) == page.count("<figure>")


def test_readme_lists_every_erratum_and_has_two_setup_commands():
    text = README.read_text(encoding="utf-8")
    for name, _text in ERRATA:
        label = re.split(r",", name)[0]
        assert label in text, label
    setup = text.split("## Set-up")[1].split("##")[0]
    commands = [line for line in setup.splitlines() if line.startswith("bash ")]
    assert commands == [
        "bash scripts/report.sh        # the main job: runs the studies, writes report/index.html",
        "bash scripts/test.sh          # lint (ruff), type check (mypy), and the "
        "test suite (pytest)",
    ]


def test_report_writes_vector_figures_beside_the_pngs(tmp_path):
    from geomotion.studies.fixed_base import STUDIES

    build_report(tmp_path, quick=True, progress=False, studies=STUDIES[:1], vector=("svg", "pdf"))
    pngs = sorted((tmp_path / "figures").glob("*.png"))
    assert pngs
    for png in pngs:
        assert png.with_suffix(".svg").read_bytes().startswith(b"<?xml")
        assert png.with_suffix(".pdf").read_bytes().startswith(b"%PDF")
