"""The fixed-base studies record the dissertation's claims, with verdicts computed from data."""

from __future__ import annotations

import copy
import dataclasses
from collections.abc import Iterator
from types import SimpleNamespace
from typing import Any

import matplotlib.pyplot as plt
import pytest

from geomotion.planning import compare_racetrack_costs
from geomotion.planning.track import Racetrack
from geomotion.studies import fixed_base as fb
from geomotion.studies.fixed_base.minitaur import (
    DISSERTATION_REDUCTION_FACTOR,
    DISSERTATION_TORQUE_RATIO,
)
from geomotion.studies.section import (
    NOT_REPRODUCED,
    REPRODUCED,
    REPRODUCED_WITH_CORRECTION,
    Section,
)
from geomotion.studies.tracking import tracking_claims


def _verdict(condition: bool) -> str:
    return REPRODUCED if condition else NOT_REPRODUCED


def _close(section: Section) -> None:
    for item in section.figures:
        plt.close(item.figure)


@pytest.fixture(scope="module")
def minitaur() -> Iterator[Section]:
    section = fb.minitaur_study(knots=30, convergence_knots=(30,), baseline_knots=30)
    yield section
    _close(section)


@pytest.fixture(scope="module")
def gimbal() -> Iterator[Section]:
    section = fb.sphere_gimbal_study(knots=30, sweep_latitudes=(0.1, 0.5), baseline_knots=None)
    yield section
    _close(section)


@pytest.fixture(scope="module")
def prismatic() -> Iterator[Section]:
    section = fb.prismatic_leg_study(knots=31)
    yield section
    _close(section)


def test_racetrack_claims_follow_the_profiles() -> None:
    comparison = compare_racetrack_costs(Racetrack(1.0, 10.0), 10.0, nodes=120)
    claims = fb.racetrack_claims(comparison)
    assert len(claims) == 4 and all(c.verdict == REPRODUCED for c in claims)
    # relabel the profiles: the linear optimum is then no longer its own cost's minimum
    swapped = dataclasses.replace(
        comparison,
        results=(
            comparison.results[0],
            dataclasses.replace(comparison.results[2], cost="linear"),
            dataclasses.replace(comparison.results[1], cost="squared"),
        ),
    )
    verdicts = {c.statement: c.verdict for c in fb.racetrack_claims(swapped)}
    assert verdicts["each profile minimises its own cost"] == NOT_REPRODUCED


def test_sphere_claims_compare_with_the_great_circle() -> None:
    section = fb.sphere_geodesic_study()
    n = section.numbers
    claims = {c.statement: c for c in section.claims}
    length = claims["the geodesic between two points of a sphere is the great circle (length)"]
    assert length.ours == n["geodesic_length"]
    assert length.dissertation == n["great_circle_length"]
    rel = abs(n["geodesic_length"] - n["great_circle_length"]) / n["great_circle_length"]
    assert length.verdict == _verdict(rel <= 1e-8)
    poleward = claims["the geodesic bows toward the pole in the longitude–latitude chart"]
    assert poleward.verdict == _verdict(n["geodesic_max_latitude_rad"] > n["start"][1])
    assert f"({length.verdict})" in section.paragraphs[1] or length.verdict in section.paragraphs[1]
    _close(section)


def test_gimbal_claims_follow_the_sweep(gimbal: Section) -> None:
    n = gimbal.numbers
    claims = {c.statement: c for c in gimbal.claims}
    sweep = n["latitude_sweep"][:2]
    everywhere = all(s["gimbal_torque_elevation_m"] > s["great_circle_elevation_m"] for s in sweep)
    assert claims["the poleward bias holds for every endpoint latitude"].verdict == _verdict(
        everywhere
    )
    drawn = claims[
        "the gimbal's torque-optimal path is drawn away from the great circle toward the pole"
    ]
    assert drawn.verdict == _verdict(
        n["elevation_gain_m"] > 0 and n["torque_ratio_gimbal_torque_over_geodesic"] < 1
    )
    assert "baseline" not in n
    assert not any("full-dynamics" in c.statement for c in gimbal.claims)


def test_minitaur_claims_use_the_printed_numbers(minitaur: Section) -> None:
    n = minitaur.numbers
    claims = {c.source + " " + c.statement: c for c in minitaur.claims}
    ratio = next(c for c in minitaur.claims if "60 %" in c.statement)
    factor = next(c for c in minitaur.claims if "factor 1.6" in c.statement)
    assert ratio.dissertation == DISSERTATION_TORQUE_RATIO
    assert ratio.ours == n["torque_ratio"]
    assert ratio.verdict == _verdict(abs(n["torque_ratio"] - 0.60) <= 0.005)
    assert factor.dissertation == DISSERTATION_REDUCTION_FACTOR
    printed = abs(n["cost_reduction_factor"] - 1.6) <= 0.05
    corrected = abs(n["cost_reduction_factor"] - 1.0 / 0.60) <= 0.05  # '§3.4, torque reduction'
    expected = NOT_REPRODUCED
    if printed or corrected:
        expected = REPRODUCED if printed else REPRODUCED_WITH_CORRECTION
    assert factor.verdict == expected
    assert any("full-dynamics" in k for k in claims)
    assert ratio.verdict in minitaur.paragraphs[1]
    # a different ratio flips the verdict: the comparison is computed, not written
    worse = copy.deepcopy(n)
    worse["torque_ratio"], worse["cost_reduction_factor"] = 0.7, 1 / 0.7
    flipped = fb.minitaur_claims(worse)
    assert flipped[0].verdict == NOT_REPRODUCED and flipped[1].verdict == NOT_REPRODUCED


def test_prismatic_claims_follow_the_winners(prismatic: Section) -> None:
    n = prismatic.numbers
    verdicts = [c.verdict for c in prismatic.claims]
    assert len(verdicts) == 5
    assert verdicts[-1] == _verdict(
        n["least_torque_squared"] == "torque" and n["least_inertial_cost"] == "geodesic"
    )
    other: dict[str, Any] = copy.deepcopy(n)
    other["least_torque_squared"] = "geodesic"
    other["joint_spline_radius_spread_m"] = 0.1
    flipped = fb.prismatic_leg_claims(other)
    assert flipped[-1].verdict == NOT_REPRODUCED
    assert flipped[1].verdict == NOT_REPRODUCED


def test_tracking_claims_compare_achieved_torques() -> None:
    def run(torque: float, error: float) -> Any:
        return SimpleNamespace(torque_squared=torque, joint_error_max=error)

    lagging = {"geodesic": run(0.2, 0.8), "biased geodesic": run(0.25, 0.7)}
    close = {"geodesic": run(0.2, 0.01), "biased geodesic": run(0.12, 0.01)}
    claims = tracking_claims(lagging, close, "Kp = 27, Kd = 0.41")
    assert [c.verdict for c in claims] == [NOT_REPRODUCED, REPRODUCED, NOT_REPRODUCED]
    claims = tracking_claims(close, close, "Kp = 27, Kd = 0.41")
    assert [c.verdict for c in claims] == [REPRODUCED, REPRODUCED, REPRODUCED]
