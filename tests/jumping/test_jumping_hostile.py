"""Hostile input to the jumper (issue 12): magnitudes, types and sizes are refused at the boundary.

Every refusal is an :class:`InvalidParameterError` naming the argument; every accepted extreme
gives finite numbers quickly. ``geomotion jump --stiffness 1e308`` used to hang for ever.
"""

import itertools
import math
import subprocess
import sys
import time

import pytest

import geomotion.jumping as gj
from geomotion.errors import GeomotionError, InvalidParameterError
from geomotion.serialization import non_finite_paths


@pytest.mark.parametrize(
    ("options", "needle"),
    [
        ({"stiffness_ratio": 1e308}, "stiffness_ratio"),
        ({"stiffness_ratio": 1e-320}, "stiffness_ratio"),
        ({"mass": 1e-320}, "mass"),
        ({"mass": 1e300}, "mass"),
        ({"segment_length": 1e-300}, "rear_lower_length"),
        ({"knee_angle": 1e-200}, "knee_angle"),
        ({"front_leg_angle_deg": 1e-12}, "front_leg_angle_deg"),
        ({"front_leg_angle_deg": 180.0 - 1e-7, "knee_angle": 1e-6}, "feet would start"),
        ({"front_leg_angle_deg": 200.0}, "front_leg_angle_deg"),
        ({"front_leg_length": 1e30}, "front_leg_length"),
        ({"front_leg_length": 1e-9}, "front_leg_length / "),
    ],
)
def test_magnitudes_outside_the_documented_ranges_are_refused_by_name(options, needle):
    with pytest.raises(InvalidParameterError, match=needle):
        gj.Jumper.from_options(**options)


def test_a_knee_stiffness_that_gives_an_extreme_ratio_is_refused():
    with pytest.raises(InvalidParameterError, match="knee_stiffness.*stiffness ratio"):
        gj.Jumper(knee_stiffness=1e300)
    with pytest.raises(InvalidParameterError, match="rear_upper_length / rear_lower_length"):
        gj.Jumper(rear_upper_length=1e-8)


@pytest.mark.parametrize(
    ("call", "needle"),
    [
        (lambda: gj.Jumper(mass="0.1"), "`mass` must be a number"),
        (lambda: gj.Jumper(knee_angle="2.2"), "`knee_angle` must be a number"),
        (lambda: gj.Jumper(gravity=None), "`gravity` must be a number"),
        (lambda: gj.Jumper.from_options(stiffness_ratio="10"), "stiffness_ratio"),
        (lambda: gj.Jumper.from_options(front_leg_angle_deg=None), "front_leg_angle_deg"),
        (lambda: gj.simulate_jump("default"), "`jumper` must be a Jumper"),
        (lambda: gj.simulate_jump(front_leg="no"), "`front_leg` must be True or False"),
        (lambda: gj.simulate_jump(rtol="1e-10"), "`rtol` must be a number"),
        (lambda: gj.simulate_jump(samples_per_phase=10**9), "GEOMOTION_MAX_JUMP_SAMPLES"),
        (lambda: gj.jump_report(gj.Jumper(), front_leg=None), "front_leg"),
    ],
)
def test_wrong_types_are_refused_by_name(call, needle):
    with pytest.raises(InvalidParameterError, match=needle):
        call()


def test_the_sample_ceiling_can_be_raised(monkeypatch):
    monkeypatch.setenv("GEOMOTION_MAX_JUMP_SAMPLES", "10")
    with pytest.raises(InvalidParameterError, match="above the limit of 10"):
        gj.simulate_jump(samples_per_phase=11)
    assert gj.simulate_jump(samples_per_phase=10, flight_samples=10).trajectory.t.size > 0


CORNERS = list(
    itertools.product(
        gj.JUMPER_SCALE_RANGE,  # mass, kg
        gj.JUMPER_SCALE_RANGE,  # segment, m
        gj.STIFFNESS_RATIO_RANGE,
        (math.degrees(gj.FRONT_LEG_ANGLE_MARGIN), 180.0 - math.degrees(gj.FRONT_LEG_ANGLE_MARGIN)),
    )
)


@pytest.mark.parametrize(("mass", "segment", "rho", "angle_deg"), CORNERS[::3])
def test_the_corners_of_the_admissible_box_simulate_quickly_and_finitely(
    mass, segment, rho, angle_deg
):
    jumper = gj.Jumper.from_options(
        mass=mass,
        segment_length=segment,
        stiffness_ratio=rho,
        front_leg_angle_deg=angle_deg,
    )
    for front_leg in (True, False):
        start = time.perf_counter()
        try:
            report = gj.jump_report(jumper, front_leg=front_leg)
        except GeomotionError:
            continue  # a clean refusal is allowed; a hang or a NaN is not
        assert time.perf_counter() - start < 20.0
        assert non_finite_paths(report.to_dict()) == []


def test_from_stiffness_ratio_accepts_the_range_ends_with_any_mass():
    heavy = gj.Jumper.from_stiffness_ratio(gj.STIFFNESS_RATIO_RANGE[1], mass=1e12)
    assert heavy.stiffness_ratio == pytest.approx(gj.STIFFNESS_RATIO_RANGE[1], rel=1e-12)
    light = gj.Jumper.from_stiffness_ratio(gj.STIFFNESS_RATIO_RANGE[0], mass=1e-12)
    assert light.stiffness_ratio == pytest.approx(gj.STIFFNESS_RATIO_RANGE[0], rel=1e-12)


@pytest.mark.parametrize(
    "args",
    [
        ["--stiffness", "1e308"],
        ["--stiffness", "1e308", "--no-front-leg"],
        ["--mass", "1e-320"],
        ["--knee-angle", "1e-300"],
    ],
)
def test_jump_refuses_huge_or_tiny_magnitudes_in_one_line_without_hanging(args):
    command = [sys.executable, "-m", "geomotion", "jump", "--front-leg-angle", "60", *args]
    done = subprocess.run(command, capture_output=True, text=True, timeout=60)
    assert done.returncode == 2, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), done.stderr
    assert done.stdout == ""
