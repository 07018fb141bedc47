"""The drawn links of a mechanism (``linkage_points``): link lengths and the task point."""

from __future__ import annotations

import numpy as np
import pytest

from geomotion.mechanics.linkage import has_linkage, linkage_points
from geomotion.systems import chain_from_spec, get_system

RNG = np.random.default_rng(7)


def _lengths(line: np.ndarray) -> np.ndarray:
    return np.linalg.norm(np.diff(line, axis=-2), axis=-1)


def test_the_minitaur_kite_has_links_l1_and_l2_meeting_at_the_toe() -> None:
    system = get_system("minitaur")
    q = np.array([system.solve_inverse_kinematics(p) for p in [(0.1, -0.2), (-0.05, -0.26)]])
    lines = linkage_points(system, q)
    assert len(lines) == 2 and all(line.shape == (2, 3, 2) for line in lines)
    for line in lines:
        np.testing.assert_allclose(line[:, 0], 0.0)  # the hip
        np.testing.assert_allclose(_lengths(line), [[0.1, 0.2]] * 2, rtol=1e-12)
        np.testing.assert_allclose(line[:, -1], system.forward_kinematics(q), rtol=1e-12)
    # the two knees sit at the motor angles θ1, θ2
    knees = np.stack([lines[0][:, 1], lines[1][:, 1]], axis=1)
    np.testing.assert_allclose(np.arctan2(knees[..., 1], knees[..., 0]), np.angle(np.exp(1j * q)))


@pytest.mark.parametrize(
    ("system", "lengths"),
    [
        (get_system("two-link-arm", {"L1": 0.7, "L2": 1.3}), [0.7, 1.3]),
        (
            chain_from_spec(
                {"links": [{"length": 0.4, "mass": 1}] * 2 + [{"length": 0.2, "mass": 1}]}
            ),
            [0.4, 0.4, 0.2],
        ),
    ],
)
def test_a_serial_chain_is_drawn_base_joints_tip(system, lengths) -> None:  # type: ignore[no-untyped-def]
    q = RNG.uniform(-3, 3, size=(5, system.dim))
    (line,) = linkage_points(system, q)
    assert line.shape == (5, system.dim + 1, 2)
    np.testing.assert_allclose(_lengths(line), [lengths] * 5, rtol=1e-12)
    np.testing.assert_allclose(line[:, -1], system.forward_kinematics(q), rtol=1e-12)
    # link 1 leaves the base at angle q1
    np.testing.assert_allclose(
        np.arctan2(line[:, 1, 1], line[:, 1, 0]), np.angle(np.exp(1j * q[:, 0]))
    )


def test_the_prismatic_leg_is_one_segment_of_its_extension() -> None:
    system = get_system("prismatic-leg")
    q = np.array([0.4, 1.7])
    (line,) = linkage_points(system, q)
    np.testing.assert_allclose(line, [[0, 0], 1.7 * np.array([np.cos(0.4), np.sin(0.4)])])


def test_systems_without_planar_links_have_none() -> None:
    for name in ("gimbal", "sphere", "point-mass"):
        system = get_system(name)
        assert not has_linkage(system) and linkage_points(system, np.zeros(2)) == []
