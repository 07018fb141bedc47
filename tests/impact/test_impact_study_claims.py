"""The chapter-5 studies decide each dissertation claim from their own numbers."""

from __future__ import annotations

import json
import re
from collections.abc import Iterator

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from geomotion.studies import impact as studies
from geomotion.studies.impact import _impulse_tables
from geomotion.studies.section import (
    NOT_REPRODUCED,
    REPRODUCED,
    REPRODUCED_WITH_CORRECTION,
    Claim,
    Section,
)

NAMES = (
    "impulse_bounce_study",
    "energy_ellipse_study",
    "spring_tether_study",
    "experiment_comparison_study",
)


@pytest.fixture(scope="module")
def sections() -> Iterator[dict[str, Section]]:
    out = {name: getattr(studies, name)(quick=True) for name in NAMES}
    yield out
    for section in out.values():
        for item in section.figures:
            plt.close(item.figure)


def _claim(section: Section, start: str) -> Claim:
    found = [c for c in section.claims if c.statement.startswith(start)]
    assert len(found) == 1, [c.statement for c in section.claims]
    return found[0]


def test_studies_are_registered() -> None:
    assert [s.name for s in studies.STUDIES] == list(NAMES)


@pytest.mark.parametrize("name", NAMES)
def test_each_study_records_its_claims(name: str, sections: dict[str, Section]) -> None:
    section = sections[name]
    assert len(section.claims) >= 4
    assert section.numbers["claims"] == [c.to_dict() for c in section.claims]
    json.dumps(section.numbers["claims"], allow_nan=False)
    for claim in section.claims:
        assert claim.source and claim.statement
        assert claim.verdict in (REPRODUCED, REPRODUCED_WITH_CORRECTION, NOT_REPRODUCED)
        assert claim.verdict != NOT_REPRODUCED, claim
    assert f"checked in this section: {len(section.claims)} " in section.paragraphs[-1]


@pytest.mark.parametrize("name", NAMES)
def test_numeric_verdicts_follow_from_the_numbers(name: str, sections: dict[str, Section]) -> None:
    for claim in sections[name].claims:
        if not isinstance(claim.ours, float):
            continue
        atol = float(re.match(r"tolerance atol ([0-9.e+-]+)", claim.note).group(1))  # type: ignore[union-attr]
        close = abs(claim.ours - float(claim.dissertation)) <= atol
        assert (claim.verdict == REPRODUCED) == close, claim
        if claim.verdict == REPRODUCED_WITH_CORRECTION:
            corrected = float(re.search(r"corrected value ([0-9.e+-]+)", claim.note).group(1))  # type: ignore[union-attr]
            assert abs(claim.ours - corrected) <= atol


def test_worked_example_claims(sections: dict[str, Section]) -> None:
    section = sections["impulse_bounce_study"]
    we = section.numbers["worked_example"]
    lossy = _claim(section, "worked example, e = 0.66: v_r⁺")
    assert lossy.ours == we["e=0.66"]["v_r"] == pytest.approx((2 - 0.66) / 3)
    assert lossy.dissertation == 0.44
    assert lossy.verdict == REPRODUCED_WITH_CORRECTION and "§5.6 worked example" in lossy.note
    elastic = _claim(section, "worked example, elastic: φ̇⁺")
    assert elastic.ours == we["e=1"]["omega"] and elastic.verdict == REPRODUCED
    restitution = _claim(section, "worked example: the bounce realises")
    assert restitution.ours == pytest.approx(0.66, abs=1e-12)
    assert we["e=0.66"]["v_r_ratio"] == pytest.approx(0.4467, abs=1e-4)  # not 0.66: eq. 5.15
    decel = _claim(section, "45° tether, disk: maximal deceleration")
    assert (
        decel.ours
        == section.numbers["numerical_extrema"]["disk"]["numerical_max_deceleration_alpha_deg"]
    )


def test_prose_follows_the_printed_values(monkeypatch: pytest.MonkeyPatch) -> None:
    """A different printed value changes both the verdict and the text."""
    altered = {1.0: (0.5, 21.16), 0.66: (0.44, 17.57)}
    monkeypatch.setattr(_impulse_tables, "PRINTED_WORKED_EXAMPLE", altered)
    section = studies.impulse_bounce_study(quick=True)
    try:
        claim = _claim(section, "worked example, elastic: v_r⁺")
        assert claim.dissertation == 0.5 and claim.verdict == NOT_REPRODUCED
        assert "printed 0.5; not reproduced" in " ".join(section.paragraphs)
        assert "not reproduced" in section.paragraphs[-1]
    finally:
        for item in section.figures:
            plt.close(item.figure)


def test_ellipse_claims(sections: dict[str, Section]) -> None:
    section = sections["energy_ellipse_study"]
    eq526 = _claim(section, "the coordinate change of eq. (5.26)")
    assert eq526.verdict == REPRODUCED_WITH_CORRECTION and "Eq. (5.26)" in eq526.note
    lossy = section.numbers["restitution_cases"]["e=0.66"]
    assert _claim(section, "normalised coordinates, e = 0.66").ours == lossy["normalized_omega"]
    assert _claim(section, "the metric ℳ").verdict == REPRODUCED


def test_spring_tether_claims(sections: dict[str, Section]) -> None:
    section = sections["spring_tether_study"]
    rest = section.numbers["restitution"]
    requested = np.asarray(rest["requested"])
    printed = np.asarray(rest["printed_center"])
    damping = _claim(section, "the dashpot of eqs. (5.30)–(5.31)")
    assert damping.verdict == REPRODUCED_WITH_CORRECTION
    assert np.all(np.abs(printed[requested < 1] - requested[requested < 1]) > 0.05)
    assert f"{printed[requested == 0.66][0]:.3f}" in str(damping.ours)
    converged = _claim(section, "the full spring-tether model agrees")
    assert f"{section.numbers['convergence_error_deg_at_rho_100']:.2f}°" in str(converged.ours)
    assert _claim(section, "the Lie bracket").verdict == REPRODUCED_WITH_CORRECTION


def test_experiment_claims(sections: dict[str, Section]) -> None:
    section = sections["experiment_comparison_study"]
    slope = _claim(section, "centre-of-mass tether")
    assert slope.ours == section.numbers["centered_slope_deg_per_deg"]
    assert slope.dissertation == 2.0 and slope.verdict == REPRODUCED
    rho = _claim(section, "at the experiments' ρ > 850")
    assert f"{section.numbers['impulse_error_deg_at_rho_850']:.3f}°" in str(rho.ours)


@pytest.mark.parametrize("name", NAMES)
def test_report_resolution_reproduces_every_claim(name: str) -> None:
    section = getattr(studies, name)(quick=False)
    try:
        assert [c for c in section.claims if c.verdict == NOT_REPRODUCED] == []
    finally:
        for item in section.figures:
            plt.close(item.figure)
