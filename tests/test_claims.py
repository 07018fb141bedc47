import json

import pytest

from geomotion.report import render_html
from geomotion.studies import all_studies
from geomotion.studies.section import (
    CHAPTERS,
    NOT_REPRODUCED,
    REPRODUCED,
    REPRODUCED_WITH_CORRECTION,
    Claim,
    Section,
    Study,
)


def test_numeric_claim_verdicts_follow_the_tolerance():
    ok = Claim.numeric("ratio", "§3.4", dissertation=0.60, ours=0.6012, rtol=5e-3)
    assert ok.verdict == REPRODUCED and "rtol 0.005" in ok.note
    off = Claim.numeric("ratio", "§3.4", dissertation=0.60, ours=0.63, rtol=5e-3)
    assert off.verdict == NOT_REPRODUCED
    fixed = Claim.numeric(
        "c", "eq. 5.12", dissertation=2.0, ours=1.0, rtol=1e-6, corrected=1.0, erratum="E5"
    )
    assert fixed.verdict == REPRODUCED_WITH_CORRECTION and "E5" in fixed.note
    nan = Claim.numeric("x", "§1", dissertation=1.0, ours=float("nan"), atol=1.0)
    assert nan.verdict == NOT_REPRODUCED


def test_qualitative_claims_and_their_record():
    yes = Claim.holds("great circle", "§2.3", condition=True, ours="max dev 1e-9")
    no = Claim.holds("great circle", "§2.3", condition=False, ours="max dev 0.1")
    corrected = Claim.holds("x", "§5", condition=True, ours="ok", corrected=True)
    assert (yes.verdict, no.verdict, corrected.verdict) == (
        REPRODUCED,
        NOT_REPRODUCED,
        REPRODUCED_WITH_CORRECTION,
    )
    record = json.loads(json.dumps(yes.to_dict(), allow_nan=False))
    assert set(record) == {"statement", "source", "dissertation", "ours", "verdict", "note"}


def test_scorecard_lists_every_claim_with_a_link_to_its_section():
    section = Section("Demo section")
    section.claims += [
        Claim.numeric("a ratio", "§3.4", dissertation=0.6, ours=0.6, rtol=1e-3),
        Claim.holds("a shape", "fig. 4.8", condition=False, ours="no"),
    ]
    page = render_html([(CHAPTERS[1], section, 1.0)], {})
    scorecard = page.split("id='scorecard'")[1].split("<h2>")[0]
    assert scorecard.count("<a href='#s0'>") == 2
    assert "class='not-reproduced'" in scorecard and "class='reproduced'" in scorecard
    assert "1 not reproduced, 1 reproduced" in scorecard


def test_study_registry_is_ordered_by_chapter_and_checks_its_chapter():
    studies = all_studies()
    order = [CHAPTERS.index(s.chapter) for s in studies]
    assert order == sorted(order) and len({s.name for s in studies}) == len(studies)
    with pytest.raises(ValueError, match="unknown chapter"):
        Study("Chapter 9 — nothing", lambda quick: Section("x"))
