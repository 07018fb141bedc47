"""Wrong-typed arguments at every front door of the fixed-base and impact chapters (issue 12).

Hypothesis replaces one or two arguments of a cheap, valid call with hostile values (None,
strings, lists of strings, dicts, sets, complex numbers, bools, NaN, huge numbers, ragged
lists, arrays of the wrong shape …): the call either succeeds or raises a
:class:`~geomotion.errors.GeomotionError` — never an ``AttributeError``, ``TypeError`` or a
bare ``ValueError`` from deep inside numpy.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from geomotion.costs import sampled_trajectory_costs
from geomotion.errors import GeomotionError
from geomotion.impact import Puck, tether_bounce
from geomotion.mechanics import Link, planar_serial_chain
from geomotion.planning import (
    Racetrack,
    ellipse_grid,
    geodesic,
    pace_racetrack,
    plan,
    simulate_tracking,
)
from geomotion.serialization import jsonable, non_finite_paths
from geomotion.systems import get_system
from geomotion.trajectory import Trajectory

HOSTILE: list[Any] = [
    None,
    "",
    "abc",
    "0.5",
    "1,2",
    b"1",
    [],
    {},
    set(),
    [None],
    ["a", "b"],
    [[1.0, 2.0], [3.0]],
    {"x": 1},
    1j,
    [1j, 2.0],
    True,
    float("nan"),
    float("inf"),
    -float("inf"),
    1e308,
    -1e308,
    1e-320,
    -1,
    0,
    10**30,
    2**70,
    object(),
    (1.0, 2.0, 3.0),
    [1.0, 2.0, 3.0, 4.0, 5.0],
    np.array(["a", "b"]),
    np.zeros((2, 2, 2)),
    np.array([np.nan, 1.0]),
    [float("nan"), 0.0],
]

VALUES = st.one_of(
    st.sampled_from(HOSTILE),
    st.text(max_size=4),
    st.lists(st.text(max_size=3), max_size=3),
    st.dictionaries(st.text(max_size=3), st.integers(-3, 3), max_size=2),
    st.lists(st.sampled_from([None, "x", 1.0, float("nan")]), min_size=1, max_size=3),
)


def _samples() -> np.ndarray:
    t = np.linspace(0.0, 1.0, 8)
    return np.column_stack([t, 0.2 + 0.5 * t**2, 0.5 - 0.3 * t**3])


def _trajectory() -> Trajectory:
    t = np.linspace(0.0, 0.42, 6)
    q = np.column_stack([np.linspace(-0.3, 0.3, 6), np.linspace(-1.4, -1.2, 6)])
    return Trajectory(t, q, np.zeros_like(q), np.zeros_like(q))


# each front door: the function and the keywords of a cheap valid call
DOORS: dict[str, tuple[Callable[..., Any], dict[str, Any]]] = {
    "plan": (
        lambda **k: plan(k.pop("system"), **k),
        {
            "system": "point-mass",
            "start_q": [0.0, 0.0],
            "goal_q": [0.5, 0.2],
            "knots": 5,
            "duration": 1.0,
            "cost": "joint-spline",
            "via": (),
            "via_times": None,
            "lower": None,
            "upper": None,
            "tol": 1e-8,
        },
    ),
    "geodesic": (
        lambda **k: geodesic(k.pop("system"), k.pop("start_q"), **k),
        {"system": "sphere", "start_q": [0.1, 0.2], "goal_q": [0.3, 0.2], "duration": 1.0},
    ),
    "sampled_trajectory_costs": (
        lambda **k: sampled_trajectory_costs(k.pop("system"), k.pop("samples"), **k),
        {"system": "two-link-arm", "samples": _samples(), "at_rest_ends": False, "source": "s"},
    ),
    "ellipse_grid": (
        lambda **k: ellipse_grid(**k),
        {"system": "sphere", "kind": "metric", "space": "joint", "grid": 3, "ranges": None},
    ),
    "pace_racetrack": (
        lambda **k: pace_racetrack(**k),
        {
            "track": Racetrack(1.0, 2.0),
            "lap_time": 10.0,
            "cost": "squared",
            "nodes": 12,
            "mass": 1.0,
        },
    ),  # fmt: skip
    "simulate_tracking": (
        lambda **k: simulate_tracking(k.pop("system"), k.pop("trajectory"), **k),
        {
            "system": "minitaur",
            "trajectory": _trajectory(),
            "commands": 3,
            "kp": 0.9,
            "kd": 0.025,
            "viscous_friction": 0.0,
            "samples_per_command": 1,
            "settle_time": 0.0,
            "velocity_command": "difference",
            "label": None,
        },
    ),
    "tether_bounce": (
        lambda **k: tether_bounce(k.pop("puck"), k.pop("tether_angle"), k.pop("offset"), **k),
        {
            "puck": Puck(),
            "tether_angle": 0.0,
            "offset": -math.pi / 2,
            "speed": 1.0,
            "spin": 0.0,
            "restitution_coefficient": 1.0,
            "model": "impulse",
        },
    ),  # fmt: skip
    "get_system": (
        lambda **k: get_system(**k),
        {"name": "sphere", "params": {"m": 2.0}},
    ),
    "Link": (
        lambda **k: Link(**k),
        {"length": 1.0, "mass": 1.0, "com": 0.5, "inertia": 0.1},
    ),
    "planar_serial_chain": (
        lambda **k: planar_serial_chain(**k),
        {
            "name": "arm",
            "links": [Link.uniform(1.0, 1.0)],
            "tip_mass": 0.0,
            "description": "",
            "lower": None,
            "upper": None,
        },
    ),  # fmt: skip
}


@pytest.mark.parametrize("door", sorted(DOORS))
@settings(
    max_examples=25,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=list(HealthCheck),
)
@given(data=st.data())
def test_wrong_typed_arguments_give_a_geomotion_error_or_success(door, data):
    call, base = DOORS[door]
    names = data.draw(
        st.lists(st.sampled_from(sorted(base)), min_size=1, max_size=2, unique=True), "names"
    )
    keywords = dict(base)
    for name in names:
        keywords[name] = data.draw(VALUES, name)
    try:
        result = call(**keywords)
    except GeomotionError:
        return
    _assert_valid(result)


def _assert_valid(result: Any) -> None:
    """What a success promises: a physical link, a document without NaN or infinity."""
    if isinstance(result, Link):
        values = [result.length, result.mass, result.com, result.inertia]
        assert all(isinstance(v, float) and math.isfinite(v) for v in values), values
        assert result.length > 0 and result.mass >= 0 and result.inertia >= 0
    elif hasattr(result, "to_dict"):
        assert not non_finite_paths(jsonable(result.to_dict()))


@pytest.mark.parametrize("door", sorted(DOORS))
def test_the_valid_base_calls_succeed(door):
    call, base = DOORS[door]
    call(**dict(base))
