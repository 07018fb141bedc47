"""The tracking plant's right-hand side is, bit for bit, the one it replaced.

``planning.tracking._plant`` calls LAPACK's Cholesky factor and solve directly (the routines
``scipy.linalg.cho_factor`` / ``cho_solve`` call) and checks the state's finiteness once; the
reference below is the right-hand side as it was written with SciPy's wrappers.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg
import sympy as sp

import geomotion as gm
from geomotion.errors import NotPositiveDefiniteError
from geomotion.geometry.christoffel import quadratic_christoffel
from geomotion.planning import tracking


def _reference_plant(system, kp, kd, viscous, coulomb, smoothing):
    n = system.dim

    def rhs(_t, y, qc, vc):
        q, v = y[:n], y[n : 2 * n]
        u = kp * (qc - q) + kd * (vc - v)
        drive = u if system.direct_joint_torques else system.actuator(q).T @ u
        force = drive - quadratic_christoffel(system.metric_derivative(q), v)
        force = force - viscous * v
        force = force - coulomb * np.tanh(v / smoothing)
        factor = scipy.linalg.cho_factor(system.metric(q), lower=True, check_finite=False)
        qdd = scipy.linalg.cho_solve(factor, force, check_finite=False)
        return np.concatenate([v, qdd, [float(u @ u)]])

    return rhs


@pytest.mark.parametrize("name", ["minitaur", "sphere", "two-link-arm", "ur5"])
@pytest.mark.parametrize("friction", [False, True])
def test_right_hand_side_is_the_reference_one(name, friction):
    system = gm.get_system(name)
    n = system.dim
    rng = np.random.default_rng(11)
    kp, kd = rng.uniform(0.5, 30.0, n), rng.uniform(0.01, 1.0, n)
    viscous = rng.uniform(0.0, 0.1, n) if friction else np.zeros(n)
    coulomb = rng.uniform(0.0, 0.1, n) if friction else np.zeros(n)
    fast = tracking._plant(system, kp, kd, viscous, coulomb, 1e-3)
    slow = _reference_plant(system, kp, kd, viscous, coulomb, 1e-3)
    checked = 0
    for _ in range(40):
        q = rng.uniform(-0.6, 0.6, n) + 0.3
        if np.min(np.linalg.eigvalsh(system.metric(q))) <= 0.0:
            continue
        y = np.concatenate([q, rng.normal(0.0, 2.0, n), [rng.uniform(0.0, 1.0)]])
        qc, vc = q + rng.normal(0.0, 0.1, n), rng.normal(0.0, 1.0, n)
        assert np.array_equal(fast(0.0, y, qc, vc), slow(0.0, y, qc, vc))
        checked += 1
    assert checked >= 20


def test_a_mass_matrix_that_is_not_positive_definite_is_reported():
    x = sp.symbols("x", real=True)
    shrinking = gm.Mechanism(
        name="shrinking",
        description="mass that vanishes at x = 1",
        coordinates=(x,),
        coordinate_names=("x",),
        coordinate_units=("m",),
        mass_matrix=sp.Matrix([[1 - x]]),
    )
    one = np.ones(1)
    rhs = tracking._plant(shrinking, one, one, 0.0 * one, 0.0 * one, 1e-3)
    assert rhs(0.0, np.array([0.5, 0.0, 0.0]), one, one)[1] == pytest.approx(
        1.5 / 0.5
    )  # u = 0.5 + 1
    with pytest.raises(NotPositiveDefiniteError, match="shrinking.*not positive definite"):
        rhs(0.0, np.array([1.5, 0.0, 0.0]), one, one)


def test_a_non_finite_state_is_divergence():
    system = gm.get_system("minitaur")
    rhs = tracking._plant(system, np.ones(2), np.ones(2), np.zeros(2), np.zeros(2), 1e-3)
    with pytest.raises(tracking._Diverged):
        rhs(0.0, np.array([0.3, np.nan, 0.0, 0.0, 0.0]), np.zeros(2), np.zeros(2))
    with pytest.raises(tracking._Diverged):
        rhs(0.0, np.array([0.3, 0.2, 0.0, np.inf, 0.0]), np.zeros(2), np.zeros(2))
