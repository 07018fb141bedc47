"""The locomotion studies' shared work (:mod:`geomotion.studies.locomotion._shared`).

A value made on the pool, or kept from an earlier study, is the value of the direct call; the
studies that share a piece of work spell it the same way.
"""

import dataclasses

import numpy as np
import pytest

from geomotion.blas import small_matrix_kernel
from geomotion.locomotion import (
    MINIMUM_PERTURBATION,
    CircleGait,
    LocomotionModel,
    PacedGait,
    build_connection,
    constraint_curvature,
    displacement,
    shape_field,
    shape_grid,
)
from geomotion.locomotion.gait_optimizer import optimize_gait
from geomotion.studies.locomotion import _shared
from geomotion.studies.locomotion._gait_calls import flow_calls, stokes_calls
from geomotion.studies.locomotion._shared import (
    circle_displacement,
    clear_shared_work,
    optimum_call,
    shared_calls,
    shared_connection,
    shared_work_size,
)
from geomotion.studies.locomotion.fields import _frame_calls, _reference_call
from geomotion.systems.locomotors import get_locomotor


@pytest.fixture(autouse=True)
def _fresh():
    clear_shared_work()
    yield
    clear_shared_work()


def _same_gait_result(a, b):
    """Every field of two gait results equal, but the solver's wall time."""
    for f in dataclasses.fields(a):
        if f.name == "solve_time_s":
            continue
        x, y = getattr(a, f.name), getattr(b, f.name)
        if f.name == "gait":
            np.testing.assert_array_equal(x.waypoints, y.waypoints)
            assert x.period == y.period
        elif f.name == "costs":
            assert x == y
        elif isinstance(x, np.ndarray):
            np.testing.assert_array_equal(x, y)
        else:
            assert x == y, f.name


def test_pool_displacements_are_the_direct_ones():
    calls = [
        (circle_displacement, {"system": "floating-snake", "centre": [1.0, 1.0], "radius": 0.8}),
        (circle_displacement, {"system": "low-re-swimmer", "centre": [0.0, 0.0], "radius": 0.5}),
        (
            circle_displacement,
            {"system": "low-re-swimmer", "centre": [0.0, 0.0], "radius": 0.5, "frame": "middle"},
        ),
    ]
    made = shared_calls(calls)  # side by side on a pool where there are two cores
    for (_, kwargs), result in zip(calls, made, strict=True):
        conn = build_connection(get_locomotor(kwargs["system"], frame=kwargs.get("frame")))
        direct = displacement(conn, CircleGait(kwargs["centre"], kwargs["radius"], clockwise=True))
        np.testing.assert_array_equal(result.exact, direct.exact)
        np.testing.assert_array_equal(result.stokes, direct.stokes)
        assert result.path_length == direct.path_length
    assert shared_calls(calls[:1])[0] is made[0]  # kept: not made again


def test_pool_optima_are_the_direct_ones():
    calls = [
        optimum_call("high-re-swimmer", [0.0, 0.0], 1.0, max_waypoints=16),
        optimum_call("low-re-swimmer", [0.0, 0.0], 1.0, objective="displacement", max_waypoints=16),
    ]
    made = shared_calls(calls)
    for (_, kwargs), value in zip(calls, made, strict=True):
        conn = build_connection(get_locomotor(kwargs["system"]))
        start = PacedGait.from_gait(CircleGait([0.0, 0.0], 1.0, clockwise=True), 16)
        direct = optimize_gait(conn, start, objective=kwargs["objective"], max_waypoints=16)
        _same_gait_result(value["result"], direct)
        assert value["wall_s"] > 0


def test_a_bounded_optimum_is_the_contact_snake_study_s():
    """``shape_range`` is the connection's box and the optimiser's bounds, as the study had it."""
    params = {"contact": "normal", "wavelengths": 4.0, "sharpness": 4.0}
    call = optimum_call(
        "contact-snake", [0.0, 0.0], 6.0, max_waypoints=16, params=params, shape_range=[-16, 16]
    )
    value = shared_calls([call])[0]
    conn = build_connection(get_locomotor("contact-snake", params), shape_range=(-16.0, 16.0))
    start = PacedGait.from_gait(CircleGait([0.0, 0.0], 6.0, clockwise=True), 16)
    direct = optimize_gait(conn, start, shape_range=(-16.0, 16.0), max_waypoints=16)
    _same_gait_result(value["result"], direct)


def test_studies_that_share_a_call_spell_it_the_same():
    # the optimal-gaits study's NLP is its com-frame exact optimum (full report only)
    nlp = flow_calls()[1]
    com_exact = stokes_calls(None)[0]
    assert _shared._config(*nlp) == _shared._config(*com_exact)
    assert _shared._config(*nlp) != _shared._config(*stokes_calls(16)[0])
    # the fields study's reference circles are the body-frames study's com-frame circles
    keys = {_shared._key(_shared._config(*c)) for c in _frame_calls("low-re-swimmer", [1.0], 41)}
    assert _shared._key(_shared._config(*_reference_call("low-re-swimmer"))) in keys
    keys = {_shared._key(_shared._config(*c)) for c in _frame_calls("serpenoid-low-re", [4.0], 41)}
    assert _shared._key(_shared._config(*_reference_call("serpenoid-low-re"))) in keys


def test_connections_are_kept_by_their_named_frame():
    own = shared_connection("low-re-swimmer")
    assert shared_connection("low-re-swimmer", frame="com") is own
    assert shared_connection("low-re-swimmer", frame="middle") is not own
    derived = shared_connection("low-re-swimmer", frame=MINIMUM_PERTURBATION, grid=21)
    direct = build_connection(get_locomotor("low-re-swimmer"), frame=MINIMUM_PERTURBATION, grid=21)
    shapes = np.array([[0.3, -0.2], [1.0, 0.5]])
    np.testing.assert_array_equal(
        derived.values(shapes).connection, direct.values(shapes).connection
    )
    assert shared_work_size() == 3
    clear_shared_work()
    assert shared_work_size() == 0


def test_serial_calls_are_the_pool_calls(monkeypatch):
    call = (circle_displacement, {"system": "high-re-swimmer", "centre": [0.0, 0.0], "radius": 1.0})
    other = (
        circle_displacement,
        {"system": "high-re-swimmer", "centre": [0.0, 0.0], "radius": 0.5},
    )
    pooled = shared_calls([call, other])
    clear_shared_work()
    monkeypatch.setattr(_shared, "_workers", lambda: 1)
    serial = shared_calls([call, other])
    for a, b in zip(pooled, serial, strict=True):
        np.testing.assert_array_equal(a.exact, b.exact)
        np.testing.assert_array_equal(a.stokes, b.stokes)


def test_the_fields_study_reads_its_peaks_from_the_figure_s_field():
    """The curvature of the metric field's grid is that of the connection on the same grid."""
    locomotor = get_locomotor("serpenoid-low-re")
    conn = build_connection(locomotor)
    field = shape_field(LocomotionModel(locomotor, conn), "metric", "x", grid=13, lattice=5)
    _, mesh = shape_grid([conn.shape_range] * 2, 13)
    # the same BLAS threads as shape_field's (one): the batch-last products round alike
    direct = small_matrix_kernel(lambda: constraint_curvature(conn.values(mesh)))()
    np.testing.assert_array_equal(field.curvature, direct)


def test_pool_recovery_fits_are_the_direct_ones():
    from geomotion.studies.locomotion.empirical import _recovery_calls, _recovery_point

    made = shared_calls(_recovery_calls(True))  # the quick table's two fits, side by side
    assert [p["row"][0] for p in made] == [2, 4]
    for point in made:  # the direct call with geomotion's one BLAS thread, as the pool's
        assert point == small_matrix_kernel(_recovery_point)(point["row"][0])


def _without_timings(numbers):
    return {k: v for k, v in numbers.items() if k != "runtime_s"}


def test_a_study_on_the_pool_reports_what_it_reports_serially(monkeypatch):
    from geomotion.studies.locomotion import body_frames_study

    pooled = body_frames_study(quick=True)
    clear_shared_work()
    monkeypatch.setattr(_shared, "_workers", lambda: 1)
    serial = body_frames_study(quick=True)
    assert _without_timings(pooled.numbers) == _without_timings(serial.numbers)
    assert pooled.tables == serial.tables
    assert [c.ours for c in pooled.claims] == [c.ours for c in serial.claims]
