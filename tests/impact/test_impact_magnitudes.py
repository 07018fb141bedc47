"""Magnitudes at the impact boundary (issue 12): refused with their range, never NaN success.

The impulse model is scale-free in principle, but energies ``m v²`` and ``κ m R² ω²`` overflow
and angles beyond a thousand turns lose their sine; every public door of the bounce refuses
those inputs by name, and the CLI prints one line.
"""

from __future__ import annotations

import inspect
import math

import pytest
from click.testing import CliRunner
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from tests.test_fixed_base_front_door_types import VALUES

from geomotion.cli import main
from geomotion.errors import GeomotionError, InvalidParameterError
from geomotion.impact import (
    Puck,
    Tether,
    bounce,
    bounce_sweep,
    critical_points,
    extremal_offset,
    implied_puck_radius,
    make_puck,
    simulate_bounce,
    tether_bounce,
    worked_example,
)
from geomotion.serialization import jsonable, non_finite_paths


@pytest.mark.parametrize(
    ("keywords", "name"),
    [
        ({"spin": 1e308}, "spin"),
        ({"spin": 1e12}, "spin"),  # rim speed 6e10 times the approach: scale-aware bound
        ({"speed": 1e308}, "speed"),
        ({"speed": 1e-320}, "speed"),
        ({"tether_angle": 1e306}, "tether_angle"),
        ({"offset_angle": 1e306}, "offset_angle"),
        ({"model": "spring", "stiffness_ratio": 1e308}, "stiffness_ratio"),
        ({"model": "spring", "stiffness_ratio": 1e-300}, "stiffness_ratio"),
        ({"model": "spring", "length": 1e308}, "length"),
        ({"tether_angle": "0.5"}, "tether_angle"),
        ({"speed": [1.0]}, "speed"),
    ],
)
def test_tether_bounce_refuses_magnitudes_outside_their_ranges(keywords, name):
    with pytest.raises(InvalidParameterError, match=name):
        tether_bounce(Puck(), **keywords)


@pytest.mark.parametrize(
    ("keywords", "name"),
    [
        ({"radius": 1e308}, "radius"),
        ({"radius": 1e-320}, "radius"),
        ({"mass": 1e308}, "mass"),
        ({"mass": 1e-320}, "mass"),
        ({"inertia_ratio": 1e308}, "inertia_ratio"),
        ({"radius": "0.063"}, "radius"),
    ],
)
def test_a_puck_refuses_non_physical_magnitudes_at_construction(keywords, name):
    with pytest.raises(InvalidParameterError, match=name):
        Puck(**keywords)


def test_a_tether_refuses_an_overflowing_length():
    with pytest.raises(InvalidParameterError, match="length"):
        Tether(length=1e308)


def test_the_bounds_leave_the_physical_range_working():
    # extreme but finite inputs inside the ranges give finite, scale-free answers
    slow = bounce(Puck(), 0.0, -math.pi / 2, speed=1e-6).speed_ratio
    fast = bounce(Puck(), 0.0, -math.pi / 2, speed=1e6).speed_ratio
    assert slow == pytest.approx(fast, rel=1e-9)
    heavy = tether_bounce(make_puck(mass=1e6), 0.0, -math.pi / 2).to_dict()
    light = tether_bounce(make_puck(mass=1e-6), 0.0, -math.pi / 2).to_dict()
    assert heavy["v_r"] == pytest.approx(light["v_r"], rel=1e-12)


@pytest.mark.parametrize(
    "args",
    [
        ["--spin", "1e308"],
        ["--speed", "1e-320"],
        ["--mass", "1e308"],
        ["--offset", "1e308"],
        ["--tether-angle", "1e308"],
        ["--model", "spring", "--stiffness-ratio", "1e308"],
    ],
)
def test_the_bounce_command_refuses_them_with_one_line(args):
    result = CliRunner().invoke(main, ["bounce", *args])
    lines = [line for line in result.stderr.splitlines() if line]
    assert result.exit_code == 2 and result.stdout == ""
    assert len(lines) == 1 and lines[0].startswith("error: ")
    assert "non-finite" not in lines[0] and "not positive definite" not in lines[0]


IMPACT_DOORS = {  # each function and the required arguments of a valid call
    "bounce": (bounce, {}),
    "bounce_sweep": (bounce_sweep, {"offset_angle": [0.5, 1.0, 1.5]}),
    "critical_points": (critical_points, {}),
    "extremal_offset": (extremal_offset, {}),
    "make_puck": (make_puck, {}),
    "simulate_bounce": (simulate_bounce, {}),
    "worked_example": (worked_example, {}),
    "implied_puck_radius": (implied_puck_radius, {}),
}


@pytest.mark.parametrize("door", sorted(IMPACT_DOORS))
@settings(max_examples=30, deadline=None, derandomize=True, database=None,
          suppress_health_check=list(HealthCheck))  # fmt: skip
@given(data=st.data())
def test_impact_front_doors_give_a_geomotion_error_or_success(door, data):
    fn, base = IMPACT_DOORS[door]
    names = sorted(inspect.signature(fn).parameters)
    name = data.draw(st.sampled_from(names), "name")
    value = data.draw(VALUES, name)
    try:
        result = fn(**{**base, name: value})
    except GeomotionError:
        return
    if hasattr(result, "to_dict"):
        assert not non_finite_paths(jsonable(result.to_dict()))


def test_a_puck_must_be_a_puck_and_angles_must_be_numbers():
    with pytest.raises(InvalidParameterError, match="`puck` must be a Puck"):
        bounce({"radius": 0.063})
    with pytest.raises(InvalidParameterError, match="tether_angle"):
        simulate_bounce(tether_angle="0.5")
    with pytest.raises(InvalidParameterError, match="offset_angle"):
        bounce(offset_angle="1.57")  # a string is not read as radians
    with pytest.raises(InvalidParameterError, match="shape"):
        make_puck(shape=["disk"])
