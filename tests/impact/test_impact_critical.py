"""The five critical points of §5.9 and the loci of fig. 5.7 c, f."""

from __future__ import annotations

import json
import math

import numpy as np
from hypothesis import example, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

import geomotion.impact as gi


@settings(max_examples=15, deadline=None)
@given(st.floats(0.1, 2.0), st.floats(0.1, 1.3), st.floats(0.3, 1.0))
@example(1.0, 0.5, 1.0)  # a minimum flat to fourth order (below)
def test_closed_forms_equal_numerical_extrema(kappa, psi, e):
    p = gi.Puck(inertia_ratio=kappa)
    assert_allclose(
        gi.extremal_offset(p, psi, "max_deflection", restitution_coefficient=e), 0.0, atol=1e-6
    )
    assert_allclose(
        gi.extremal_offset(p, psi, "min_deflection", restitution_coefficient=e),
        math.pi / 2,
        atol=1e-6,
    )
    closed = gi.maximal_deceleration(p, psi, restitution_coefficient=e)
    numeric = gi.extremal_offset(p, psi, "max_deceleration", restitution_coefficient=e)
    # the closed form attains the numerical minimum of the speed ratio; where that minimum is
    # flat to fourth order (κ = 1, ψ = 0.5, e = 1: a 1e-3 rad step changes the ratio by 2e-13)
    # its location is not resolvable to 1e-5 rad in floating point, its value is
    found = gi.bounce(p, psi, numeric, restitution_coefficient=e).speed_ratio
    assert closed.result.speed_ratio <= found * (1 + 1e-13)
    near = min(abs(numeric - a) for a in closed.offset_angles)
    assert near < 1e-5 or abs(closed.result.speed_ratio - found) <= 1e-13 * found


def test_five_points_disk_forty_five_degrees():
    cps = gi.critical_points()
    one, two, three = cps.maximal_deflection, cps.minimal_deflection, cps.maximal_deceleration
    assert_allclose(one.result.deflection_deg, 90.0)
    assert_allclose(one.result.speed_ratio, 1.0)
    assert_allclose(two.result.deflection_deg, math.degrees(math.atan(3.0) - math.pi / 4))
    assert_allclose(three.offset_angles, [math.pi / 4, 3 * math.pi / 4])
    assert_allclose(three.result.speed_ratio, math.sqrt(0.5))
    for cp in (one, two, three, cps.spin_prediction, cps.dissipation_prediction):
        assert_allclose(cp.predicted_v_r, cp.result.v_r, atol=1e-12)
        assert_allclose(cp.predicted_omega, cp.result.omega, atol=1e-9)
    json.dumps(cps.to_dict(), allow_nan=False)


def test_dissipation_prediction_reproduces_worked_example():
    cp = gi.dissipation_prediction()
    assert round(cp.predicted_omega, 2) == 17.57
    assert_allclose(cp.predicted_v_r, (2 - 0.66) / 3)


def test_deadspin_locus_equals_maximal_deceleration_locus_fig_5_7f():
    kappa = np.linspace(0.05, 2.0, 40)
    dead = gi.deadspin_offsets(kappa)
    decel = gi.maximal_deceleration_locus(kappa)
    below = kappa <= 1.0
    assert_allclose(dead.lower[below], decel.lower[below])
    assert_allclose(np.sin(dead.lower[below]) ** 2, kappa[below])
    assert np.all(dead.exists == below) and decel.exists.all()
    assert_allclose(decel.lower[~below], math.pi / 2)
    assert_allclose(dead.lower + dead.upper, math.pi)
    json.dumps(dead.to_dict(), allow_nan=False)


def test_deadspin_with_dissipation_and_centre_attachment():
    lossy = gi.deadspin_offsets([0.5], restitution_coefficient=0.5)
    assert_allclose(np.sin(lossy.lower) ** 2, 0.25)
    r = gi.bounce(gi.Puck(), 0.0, float(lossy.lower[0]), restitution_coefficient=0.5)
    assert r.speed_ratio < 1e-12
    centre = gi.deadspin_offsets([0.5], attachment_ratio=0.0)
    assert not centre.exists.any()
