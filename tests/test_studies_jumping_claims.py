"""The chapter-6 studies record the dissertation's claims, and each verdict follows from the
study's own numbers."""

from __future__ import annotations

from collections.abc import Iterator

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import pytest

from geomotion.studies import jumping as studies
from geomotion.studies.section import (
    NOT_REPRODUCED,
    REPRODUCED,
    REPRODUCED_WITH_CORRECTION,
    Claim,
    Section,
)

NAMES = ("jump_regimes_study", "vaulting_region_study", "flatness_claim_study")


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


def _holds(claim: Claim, condition: bool) -> None:
    assert claim.verdict == (REPRODUCED if condition else NOT_REPRODUCED), claim


@pytest.mark.parametrize("name", NAMES)
def test_every_study_has_claims_written_into_its_prose(name, sections) -> None:
    section = sections[name]
    assert len(section.claims) >= 3
    prose = " ".join(section.paragraphs)
    for claim in section.claims:
        assert isinstance(claim, Claim) and claim.source
        assert claim.verdict in (REPRODUCED, REPRODUCED_WITH_CORRECTION, NOT_REPRODUCED)
        assert claim.statement in prose and claim.verdict in prose
        claim.to_dict()
    assert len({c.statement for c in section.claims}) == len(section.claims)


def test_regime_verdicts_follow_from_the_sweeps(sections) -> None:
    section = sections["jump_regimes_study"]
    n = section.numbers
    alpha = n["fig_6_5_alpha_sweep"]
    lo, hi = alpha["rho=0.5"], alpha["rho=100"]
    _holds(
        _claim(section, "As the stiffness grows the unsupported jump approaches"),
        hi["max_abs_hypothetical_minus_aim_deg"]
        < min(lo["max_abs_hypothetical_minus_aim_deg"], 1.0),
    )
    _holds(
        _claim(section, "At high stiffness the vault keeps a significantly lower angle"),
        hi["median_vault_minus_hypothetical_deg"] < 0.0,
    )
    _holds(
        _claim(section, "At low stiffness the hypothetical unsupported jump is very close"),
        abs(lo["median_vault_minus_hypothetical_deg"]) <= 5.0,
    )
    _holds(
        _claim(section, "Increasing the front-leg angle increases the launch angle"),
        all(
            e["forward_launch_first_last_deg"][1] > e["forward_launch_first_last_deg"][0]
            for e in alpha.values()
        ),
    )
    rho = n["fig_6_6_rho_sweep"]
    _holds(
        _claim(section, "Stiffer springs jump further and higher"),
        all(e["distance_m_range"][1] > e["distance_m_range"][0] for e in rho.values())
        and all(e["apex_height_m_range"][1] > e["apex_height_m_range"][0] for e in rho.values()),
    )
    _holds(
        _claim(section, "Stiffer springs jump faster"),
        all(e["takeoff_speed_range"][1] > e["takeoff_speed_range"][0] for e in rho.values()),
    )
    length = n["fig_6_7_length_sweep"]
    _holds(
        _claim(section, "A longer front leg increases the launch angle"),
        all(e["launch_at_longest_deg"] > e["launch_at_shortest_deg"] for e in length.values()),
    )
    _holds(
        _claim(section, "The front-leg length can change the type of jump"),
        any(len(e["types"]) > 1 for e in length.values()),
    )
    phases = [p["name"] for p in n["sample_vault"]["phases"]]
    _holds(
        _claim(section, "A vault pivots about the front foot"),
        phases == ["vaulting", "unsupported"],
    )


def test_region_verdicts_follow_from_the_boundary(sections) -> None:
    section = sections["vaulting_region_study"]
    n = section.numbers
    limit = _claim(section, "The vaulting/unsupported division converges to α₁ = 90°")
    last = list(n["boundary_deg"])[-1]
    assert limit.dissertation == 90.0 and limit.ours == n["boundary_deg"][last]
    _holds(limit, abs(limit.ours - 90.0) <= 0.5)
    _holds(
        _claim(section, "Even a high-stiffness"),
        n["stiffest_max_vault_alpha1_deg"] is not None,
    )
    _holds(
        _claim(section, "α₁ ≤ 90° vaults"),
        n["all_starts_below_90_load_front_foot"] and n["stiffest_starts_above_90_lift_off"],
    )
    sign = _claim(section, "The sign of the front foot's reaction")
    expected = (
        REPRODUCED_WITH_CORRECTION
        if n["start_matches_boundary_fraction"] == 1.0
        else NOT_REPRODUCED
    )
    assert sign.verdict == expected and "erratum" in sign.note


def test_flatness_verdicts_follow_from_the_vault_curves(sections) -> None:
    section = sections["flatness_claim_study"]
    n = section.numbers
    _holds(
        _claim(section, "The vaulting leg lets the jumper launch flatter"),
        n["overall_flatter_fraction"] >= 0.5,
    )
    hi = n["per_rho"]["1000"]
    _holds(
        _claim(section, "The flatter launch persists"),
        hi["flatter_fraction"] is not None and hi["flatter_fraction"] >= 0.5,
    )
    _holds(
        _claim(section, "The vault's launch direction is a geometric effect"),
        abs(hi["max_launch_minus_aim_deg"]) > 1.0,
    )
    supported = all(c.verdict != NOT_REPRODUCED for c in section.claims[:2])
    assert n["claim_supported"] is supported
    assert n["verdict"].startswith("supported" if supported else "not supported")
