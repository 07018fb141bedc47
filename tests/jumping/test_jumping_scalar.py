"""The integrator's scalar phase equations are the vectorised ones of ``jumping.dynamics``.

``geomotion.jumping._scalar.PhaseEquations`` evaluates (J1)–(J4) on Python floats for
``solve_ivp``; here it is compared with :mod:`geomotion.jumping.dynamics` at states across every
regime of the rear-leg force (bent, nearly straight, past full extension, nearly folded), and a
jump simulated with it is compared with the same jump simulated with the vectorised equations.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

import geomotion.jumping as gj
from geomotion.jumping import dynamics as dyn
from geomotion.jumping import simulate as sim
from geomotion.jumping._scalar import PhaseEquations

# NumPy may use SIMD sin/cos (AVX-512) where ``math`` uses the C library: a few ulp apart there,
# identical bits elsewhere (then the jumps below agree exactly).
RTOL = 1e-13


def _same_libm() -> bool:
    """Whether NumPy's scalar sin, cos, arctan2 and arctanh are ``math``'s on this machine."""
    x = np.random.default_rng(3).uniform(-4.0, 4.0, 2000)
    pairs = ((np.sin, math.sin), (np.cos, math.cos), (np.arctanh, math.atanh))
    same = all(float(f(v)) == g(v) for f, g in pairs for v in (x / 4.5).tolist())
    return same and all(
        float(np.arctan2(a, b)) == math.atan2(a, b) for a, b in zip(x, x[::-1], strict=True)
    )


JUMPERS = {
    "default": gj.Jumper(),
    "stiff": gj.Jumper.from_stiffness_ratio(1000.0, front_leg_angle=math.radians(30.0)),
    "unequal segments": gj.Jumper.from_stiffness_ratio(
        3.0, rear_lower_length=0.06, rear_upper_length=0.1, front_leg_angle=math.radians(100.0)
    ),
    "long front leg": gj.Jumper.from_stiffness_ratio(
        0.5, front_leg_length=0.3, front_leg_angle=math.radians(45.0)
    ),
}


@pytest.fixture(params=sorted(JUMPERS))
def jumper(request) -> gj.Jumper:
    return JUMPERS[request.param]


def _lengths(jumper: gj.Jumper) -> np.ndarray:
    """Rear-leg lengths over every branch of the force: folded, bent, straight, beyond."""
    l1, l2, _ = jumper.lengths
    lmin, lmax = abs(l1 - l2), l1 + l2
    edges = [lmin * (1 - 1e-9), lmin, lmin * (1 + 1e-12), lmax * (1 - 1e-9), lmax]
    edges += [lmax * (1 + 1e-12), lmax * (1 + 1e-3), 2.0 * lmax, 1e3 * lmax]
    inner = np.linspace(lmin, lmax, 97)[1:-1]
    return np.array([x for x in [*edges, *inner] if x > 0.0])


def test_rear_leg_force_matches_the_vectorised_one(jumper):
    ell = _lengths(jumper)
    scalar = PhaseEquations(jumper)
    assert_allclose([scalar.rear_leg_force(float(x)) for x in ell], dyn.rear_leg_force(ell, jumper),
                    rtol=RTOL, atol=0.0)  # fmt: skip


def test_phase_dynamics_match_the_vectorised_ones(jumper):
    rng = np.random.default_rng(7)
    phi = np.concatenate([rng.uniform(0.0, math.pi, 200), [jumper.initial_pivot_angle]])
    rate = np.concatenate([rng.normal(0.0, 30.0, 200), [0.0]])
    scalar = PhaseEquations(jumper)
    for fast, slow in ((scalar.vaulting, dyn.vaulting_dynamics),
                       (scalar.pivoting, dyn.pivoting_dynamics)):  # fmt: skip
        got = np.array([fast(float(p), float(r)) for p, r in zip(phi, rate, strict=True)])
        accel, compression = slow(phi, rate, jumper)
        scale = np.max(np.abs(accel))
        assert_allclose(got[:, 0], accel, rtol=RTOL, atol=RTOL * scale)
        assert_allclose(got[:, 1], compression, rtol=RTOL, atol=RTOL * np.max(np.abs(compression)))
    xy = rng.uniform(-0.2, 0.2, (300, 2)) + [0.0, 0.2]
    got = np.array([scalar.unsupported(float(x), float(y)) for x, y in xy])
    want = dyn.unsupported_acceleration(xy, jumper)
    assert_allclose(got, want, rtol=RTOL, atol=RTOL * np.max(np.abs(want)))


class _VectorisedEquations(sim._Equations):
    """The integrator's equations as they were: the vectorised dynamics, one state at a time."""

    def vault_rhs(self, t, z):
        accel, _ = dyn.vaulting_dynamics(z[0], z[1], self.jumper)
        return [z[1], float(accel)]

    def free_rhs(self, t, z):
        a = dyn.unsupported_acceleration(z[:2], self.jumper)
        return [z[2], z[3], float(a[0]), float(a[1])]

    def vault_compression(self, t, z):
        return float(dyn.vaulting_dynamics(z[0], z[1], self.jumper)[1])

    def pivot_compression(self, t, z):
        return float(dyn.pivoting_dynamics(z[0], z[1], self.jumper)[1])


def _outcome(result: gj.JumpResult) -> tuple:
    return (result.jump_type, result.phase_sequence, result.success)


@pytest.mark.parametrize("front_leg", [True, False])
def test_a_jump_is_the_one_the_vectorised_equations_give(jumper, front_leg, monkeypatch):
    fast = gj.simulate_jump(jumper, front_leg=front_leg)
    monkeypatch.setattr(sim, "_Equations", _VectorisedEquations)
    slow = gj.simulate_jump(jumper, front_leg=front_leg)
    assert _outcome(fast) == _outcome(slow)
    for name in ("launch_angle", "takeoff_speed", "takeoff_time", "apex_height", "distance"):
        assert getattr(fast, name) == pytest.approx(getattr(slow, name), rel=1e-9, abs=1e-12)
    assert_allclose(fast.trajectory.position, slow.trajectory.position, rtol=1e-9, atol=1e-12)
    assert [p.exit_event for p in fast.phases] == [p.exit_event for p in slow.phases]
    if _same_libm():  # the same operations on the same functions: the same bits
        assert fast.launch_angle == slow.launch_angle
        assert np.array_equal(fast.trajectory.position, slow.trajectory.position)
