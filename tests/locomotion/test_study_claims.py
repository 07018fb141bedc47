"""The locomotion studies record their dissertation claims, and each verdict follows the data."""

from types import SimpleNamespace

import numpy as np
import pytest

from geomotion.studies.contact_snake import _contact_claims
from geomotion.studies.locomotion import STUDIES, body_frames_study, pacing_study
from geomotion.studies.locomotion.coupled import _coupled_claims
from geomotion.studies.locomotion.empirical import _metric_claims
from geomotion.studies.locomotion.fields import _frame_claims
from geomotion.studies.locomotion.gaits import SCALING_SYSTEMS, _gait_claims
from geomotion.studies.section import NOT_REPRODUCED, REPRODUCED, Claim


def _verdict(condition):
    return REPRODUCED if condition else NOT_REPRODUCED


def test_every_study_is_registered():
    names = [s.run.__name__ for s in STUDIES]
    assert names == [
        "locomotion_fields_study",
        "body_frames_study",
        "coupled_flow_study",
        "pacing_study",
        "gait_optimizer_study",
        "empirical_study",
    ]


def test_pacing_claims_follow_the_numbers():
    section = pacing_study(quick=True)
    assert len(section.claims) == 2 and all(isinstance(c, Claim) for c in section.claims)
    assert all(c.source.endswith("fig. 4.11") for c in section.claims)
    ratio = section.numbers["torque_squared_ratio_inertial_to_pathlength"]
    assert section.claims[1].verdict == _verdict(ratio < 1.0)
    low, high = section.numbers["inertial"]["metric_speed_range"]
    assert section.claims[0].verdict == _verdict(high - low > 0.01 * (high + low))
    assert section.claims[0].verdict in section.paragraphs[1]


def test_body_frame_claims_follow_the_numbers():
    section = body_frames_study(quick=True)
    link, com = section.claims
    mp = "minimum-perturbation"
    systems = ("low-re-swimmer", "high-re-swimmer", "serpenoid-low-re")
    assert link.verdict == _verdict(
        all(np.all(np.less(section.numbers[n][mp], section.numbers[n]["middle"])) for n in systems)
    )
    assert com.verdict == _verdict(
        all(np.all(np.less(section.numbers[n][mp], section.numbers[n]["com"])) for n in systems)
    )


def test_frame_claims_turn_with_the_errors():
    numbers = {
        n: {"middle": [1.0, 1.0], "com": [0.5, 0.5], "minimum-perturbation": [0.1, 0.2]}
        for n in ("low-re-swimmer", "high-re-swimmer", "serpenoid-low-re")
    }
    claims, ratio, beats = _frame_claims(numbers)
    assert [c.verdict for c in claims] == [REPRODUCED, REPRODUCED]
    assert ratio["low-re-swimmer"] == pytest.approx(5.0) and len(beats) == 3
    numbers["high-re-swimmer"]["com"] = [0.05, 0.5]
    claims, _, beats = _frame_claims(numbers)
    assert claims[1].verdict == NOT_REPRODUCED and "high-re-swimmer" not in beats


def _gait_numbers(drag, inertial, larger):
    numbers = {
        f"scaling/{n}": {"path_length_slope": drag, "mean_effort_slope": inertial}
        for n in SCALING_SYSTEMS
    }
    numbers["a/inertial"] = {"area": 2.0 if larger else 1.0}
    numbers["a/pathlength"] = {"area": 1.5}
    own, derived = (6e-4, 7e-5) if larger else (6e-4, 8e-4)
    numbers["stokes_objective/com"] = {"shortfall": own}
    numbers["stokes_objective/minimum-perturbation"] = {"shortfall": derived}
    return numbers


def test_scaling_claims_compare_slopes_with_the_printed_laws():
    claims = _gait_claims(_gait_numbers(1.01, 0.49, True), ["a"])
    assert len(claims) == 2 * len(SCALING_SYSTEMS) + 2
    assert all(c.verdict == REPRODUCED for c in claims)
    assert {c.dissertation for c in claims[:-2]} == {1.0, 0.5}
    assert "7.00e-05 (minimum perturbation)" in claims[-1].ours
    claims = _gait_claims(_gait_numbers(0.8, 0.7, False), ["a"])
    assert all(c.verdict == NOT_REPRODUCED for c in claims)


def test_coupled_claims_follow_the_motion():
    dd = np.ones((5, 5, 3))
    numbers = {
        "gaits": {
            "clockwise circle r = 1": {"decoupled": [1.0, 0, 0], "coupled": [0.9, 0, 0]},
            "clockwise circle r = 0.5": {"decoupled": [0.5, 0, 0], "coupled": [0.45, 0, 0]},
        }
    }
    (same, further), less = _coupled_claims(numbers, dd, dd)
    assert same.verdict == REPRODUCED and further.verdict == NOT_REPRODUCED
    assert less == pytest.approx([10.0, 10.0])
    (same, _), _ = _coupled_claims(numbers, dd, -dd)
    assert same.verdict == NOT_REPRODUCED


def test_empirical_claims_follow_the_metric_and_the_chart():
    from geomotion.empirical import fit_from_csv, shipped_dataset

    fit = fit_from_csv(shipped_dataset("connection"), shipped_dataset("power"), grid=9)
    good = SimpleNamespace(distortion_before=0.2, distortion_after=0.05)
    bad = SimpleNamespace(distortion_before=0.2, distortion_after=0.19)
    claims = _metric_claims(fit, good)
    assert len(claims) == 3 and all(c.source.startswith("§7.1") for c in claims)
    assert claims[2].verdict == REPRODUCED
    assert _metric_claims(fit, bad)[2].verdict == NOT_REPRODUCED


def _case(contact, n, moved, eta, a=4.0):
    return {
        "contact": contact,
        "wavelengths": n,
        "sharpness": a,
        "bound": 8.0,
        "displacement": {"moved": moved, "bounds": False, "success": True, "iterations": 1},
        "efficiency": {"efficiency": eta, "moved": moved, "success": True, "iterations": 1},
    }


def test_contact_claims_follow_the_optima():
    contacts = ("normal", "elbow-up", "elbow-down")
    moved = {"normal": [0.3, 0.2, 0.15, 0.1], "elbow-up": [0.5, 0.4, 0.3, 0.2]}
    moved["elbow-down"] = [0.4, 0.1, 0.08, 0.01]
    eta = {"normal": [0.2, 0.3, 0.25, 0.2], "elbow-up": [0.6, 0.7, 0.65, 0.5]}
    eta["elbow-down"] = [0.5, 0.4, 0.3, 0.2]
    fixed = [
        _case(c, n, moved[c][k], eta[c][k]) for c in contacts for k, n in enumerate((1, 2, 3, 4))
    ]
    sharp = [_case(c, 1.0, 0.1 * a, 0.1 * a, a) for c in ("elbow-up", "elbow-down") for a in (1, 2)]
    claims, facts = _contact_claims(fixed, [], sharp, contacts)
    verdicts = {c.statement: c.verdict for c in claims}
    assert all(v == REPRODUCED for v in verdicts.values()), verdicts
    assert facts["best"] == "elbow-up" and len(claims) == 7
    eta["elbow-up"] = [0.1, 0.2, 0.3, 0.4]
    fixed = [
        _case(c, n, moved[c][k], eta[c][k]) for c in contacts for k, n in enumerate((1, 2, 3, 4))
    ]
    claims, facts = _contact_claims(fixed, [], [], contacts)
    verdicts = {c.statement: c.verdict for c in claims}
    assert facts["best"] == "elbow-down"
    assert verdicts[
        "elbow-up contact is the most efficient and moves furthest at one wavelength"
    ] == (NOT_REPRODUCED)
    assert (
        verdicts["elbow-up: the efficiency rises with the number of wavelengths, then falls"]
        == NOT_REPRODUCED
    )
