"""The Python front doors of chs. 4, 6 and 7 under wrong-typed arguments (issue 12, class 9).

Hypothesis replaces one or two arguments of a cheap, valid call with a hostile value (``None``,
text where a number belongs, a system name where an object belongs, containers, bools, NaN,
huge numbers, objects of the wrong class …). Each call must either succeed or raise a
:class:`~geomotion.errors.GeomotionError`: never ``AttributeError``, ``TypeError``,
``ValueError`` from NumPy, ``OverflowError`` or a hang.
"""

import math
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from geomotion.empirical import fit_dataset, fit_samples, read_connection_csv, shipped_dataset
from geomotion.errors import GeomotionError
from geomotion.jumping import Jumper, simulate_jump
from geomotion.locomotion import (
    CircleGait,
    build_connection,
    circle_start,
    connection_at,
    displacement,
    locomotion_model,
    optimize_gait,
    pace_gait,
    shape_field,
)
from geomotion.systems.locomotors import get_locomotor

HOSTILE = [
    None,
    "low-re-swimmer",
    "1.0",
    "",
    b"\xff",
    0,
    -1,
    3,
    1.5,
    1e308,
    -1e308,
    math.nan,
    math.inf,
    True,
    [],
    [1.0, 2.0],
    ["a", "b"],
    (1, 2, 3),
    {},
    {"L": "x"},
    object(),
    np.array([[1.0]]),
    1 + 2j,
    np.float64(2.0),
    CircleGait([0.0, 0.0], 1.0),
]


@pytest.fixture(scope="module")
def model():
    return locomotion_model("low-re-swimmer")


@pytest.fixture(scope="module")
def samples():
    return read_connection_csv(shipped_dataset("connection"))


def _calls(model, samples):
    conn = model.connection
    circle = CircleGait([0.0, 0.0], 1.0)
    return {
        "get_locomotor": (get_locomotor, {"name": "low-re-swimmer", "params": None, "frame": None}),
        "build_connection": (
            build_connection,
            {
                "locomotor": model.body,
                "frame": None,
                "shape_range": None,
                "grid": None,
                "cache": True,
                "progress": False,
            },
        ),
        "displacement": (displacement, {"connection": conn, "gait": circle, "waypoints": None}),
        "optimize_gait": (
            optimize_gait,
            {
                "connection": conn,
                "initial": circle_start(-1.0, 8, shape_range=conn.shape_range),
                "objective": "efficiency",
                "direction": "x",
                "cost": "pathlength",
                "shape_range": None,
                "max_iterations": 3,
                "method": "nlp",
            },
        ),
        "pace_gait": (
            pace_gait,
            {
                "metric": conn,
                "gait": circle,
                "cost": "pathlength",
                "period": 1.0,
                "nodes": 16,
                "waypoints": 8,
                "name": "",
            },
        ),
        "shape_field": (
            shape_field,
            {
                "model": model,
                "kind": "ccf",
                "component": "x",
                "grid": 5,
                "shape_range": None,
                "lattice": None,
            },
        ),
        "connection_at": (connection_at, {"model": model, "shape": [0.3, -0.5]}),
        "fit_dataset": (
            fit_dataset,
            {
                "connection_data": None,
                "metric_data": None,
                "grid": 5,
                "shape_range": None,
                "out": None,
            },
        ),
        "fit_samples": (
            fit_samples,
            {
                "connection": samples,
                "power": None,
                "grid": 5,
                "shape_range": None,
                "axes": None,
                "bandwidth": None,
                "degree": 1,
                "spd_floor": 1e-3,
            },
        ),
        "simulate_jump": (
            simulate_jump,
            {
                "jumper": None,
                "front_leg": True,
                "rtol": 1e-10,
                "samples_per_phase": 16,
                "flight_samples": 16,
                "aiming_tolerance": 0.01,
            },
        ),
        "Jumper": (
            Jumper,
            {
                "mass": 0.1,
                "gravity": 9.81,
                "rear_lower_length": 0.0825,
                "rear_upper_length": 0.0825,
                "front_leg_length": None,
                "knee_stiffness": 1.0,
                "knee_angle": 2.2,
                "front_leg_angle": 1.0,
            },
        ),
    }


#: examples per function (``GEOMOTION_API_FUZZ_EXAMPLES`` for a larger budget)
EXAMPLES = int(os.environ.get("GEOMOTION_API_FUZZ_EXAMPLES", "25"))

FUNCTIONS = [
    "get_locomotor",
    "build_connection",
    "displacement",
    "optimize_gait",
    "pace_gait",
    "shape_field",
    "connection_at",
    "fit_dataset",
    "fit_samples",
    "simulate_jump",
    "Jumper",
]


@pytest.mark.parametrize("function", FUNCTIONS)
def test_wrong_types_give_a_geomotion_error_or_a_result(function, model, samples, tmp_path):
    call, valid = _calls(model, samples)[function]
    call(**valid)  # the base call is valid
    names = sorted(valid)

    @settings(
        max_examples=EXAMPLES,
        derandomize=True,
        database=None,
        deadline=None,
        suppress_health_check=list(HealthCheck),
    )
    @given(
        st.lists(
            st.tuples(st.sampled_from(names), st.sampled_from(range(len(HOSTILE)))),
            min_size=1,
            max_size=2,
            unique_by=lambda pair: pair[0],
        )
    )
    def check(changes):
        kwargs = dict(valid)
        for name, index in changes:
            kwargs[name] = HOSTILE[index]
        try:
            call(**kwargs)
        except GeomotionError:
            pass

    check()


@pytest.mark.parametrize(
    ("call", "needle"),
    [
        (lambda m: get_locomotor(3), "`name`"),
        (lambda m: get_locomotor("low-re-swimmer", params=[("L", 1.0)]), "`params`"),
        (lambda m: get_locomotor("low-re-swimmer", {"L": "2"}), "parameter L"),
        (lambda m: build_connection(None), "`locomotor`"),
        (lambda m: displacement("low-re-swimmer", CircleGait([0, 0], 1)), "`connection`"),
        (lambda m: displacement(m.connection, "circle"), "`gait`"),
        (lambda m: optimize_gait(m.connection, None), "`initial`"),
        (lambda m: pace_gait(m.connection, CircleGait([0, 0], 1), period="1"), "`period`"),
        (lambda m: pace_gait(m.connection, CircleGait([0, 0], 1), nodes=None), "`nodes`"),
        (lambda m: shape_field(m, "ccf", "x", grid="41"), "`grid`"),
        (lambda m: connection_at(m, "0.3,-0.5"), "`shape`"),
        (lambda m: connection_at(None, [0.3, -0.5]), "`model`"),
    ],
)
def test_the_error_names_the_argument(model, call, needle):
    with pytest.raises(GeomotionError, match=needle):
        call(model)


def test_a_system_name_where_a_model_or_locomotor_is_expected_is_resolved(model):
    by_name = connection_at("low-re-swimmer", [0.3, -0.5])
    assert by_name.to_dict() == connection_at(model, [0.3, -0.5]).to_dict()
    assert build_connection("low-re-swimmer").name == "low-re-swimmer"
