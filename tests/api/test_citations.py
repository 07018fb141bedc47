"""Every test the errata and the README cite exists (a citation cannot outlive its test)."""

import re
from pathlib import Path

import geomotion.studies.notes as notes

ROOT = Path(__file__).resolve().parents[2]
SOURCES = [Path(notes.__file__).read_text(encoding="utf-8"), (ROOT / "README.md").read_text()]
TEST_TEXT = "\n".join(p.read_text(encoding="utf-8") for p in (ROOT / "tests").rglob("*.py"))


def test_cited_test_files_exist():
    cited = {m for text in SOURCES for m in re.findall(r"tests/[\w/]+\.py", text)}
    assert cited, "no citations found: the pattern is wrong"
    assert [c for c in cited if not (ROOT / c).is_file()] == []


def test_cited_test_functions_exist():
    cited = {m for text in SOURCES for m in re.findall(r"\b(test_\w+)\b(?!\.py)", text)}
    files = {p.stem for p in (ROOT / "tests").rglob("test_*.py")}
    names = {c for c in cited if c not in files}
    assert names, "no citations found: the pattern is wrong"
    missing = [c for c in names if not re.search(rf"def {c}\b", TEST_TEXT)]
    assert missing == []
