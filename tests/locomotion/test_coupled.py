"""The hydrodynamically coupled three-link swimmer (§4.7.4): BEM fluid, tabulation, agreement."""

import numpy as np
import pytest

from geomotion.errors import InvalidParameterError, SingularConfigurationError
from geomotion.locomotion import (
    CircleGait,
    build_connection,
    connection_from_pfaffian,
    constraint_curvature,
    exact_displacement,
)
from geomotion.mechanics.media import ellipse_added_mass_diagonal
from geomotion.mechanics.potential_flow import ellipse_chain_added_mass
from geomotion.systems.locomotors import get_locomotor

SPAN = (-1.2, 1.2)


@pytest.fixture(autouse=True)
def _cache(tmp_path, monkeypatch):
    monkeypatch.setenv("GEOMOTION_CACHE", str(tmp_path / "cache"))  # a fresh cache per test


def coupled():
    return build_connection(get_locomotor("high-re-swimmer-coupled"), shape_range=SPAN, grid=9)


def test_single_link_reproduces_the_analytic_added_mass():
    a, b = 0.45, 0.05
    fluid = ellipse_chain_added_mass(np.zeros((1, 2)), np.zeros(1), np.array([[a, b]]), 1.0)
    np.testing.assert_allclose(np.diag(fluid), ellipse_added_mass_diagonal(a, b, 1.0), rtol=2e-3)


def test_coupled_pfaffian_converges_with_panels():
    swimmer = get_locomotor("high-re-swimmer-coupled")
    r = np.array([0.7, -0.4])
    values = []
    for panels in (48, 96, 192):
        model = get_locomotor("high-re-swimmer-coupled", {"panels": float(panels)})
        values.append(model.pfaffian_values(r))  # type: ignore[attr-defined]
    first = np.max(np.abs(values[0] - values[2]))
    second = np.max(np.abs(values[1] - values[2]))
    assert second < 0.4 * first
    assert second < 2e-3 * np.max(np.abs(values[2]))
    assert swimmer.tabulated


def test_coupled_and_decoupled_agree_qualitatively():
    """§4.7.4: the decoupled model is not precise but gives the same qualitative behaviour."""
    conn = coupled()
    decoupled = build_connection(get_locomotor("high-re-swimmer"))
    r = np.array([[0.0, 0.0], [0.5, -0.5], [0.8, 0.3]])
    dc, dd = constraint_curvature(conn.values(r)), constraint_curvature(decoupled.values(r))
    assert np.all(np.sign(dc[:, 0]) == np.sign(dd[:, 0]))
    assert dc[0, 0] == pytest.approx(dd[0, 0], rel=0.2)  # at the straight shape
    assert np.sign(dc[2, 2, 0]) == np.sign(dd[2, 2, 0]) != 0
    gait = CircleGait([0.0, 0.0], 1.0, clockwise=True)
    gc, gd = exact_displacement(conn, gait), exact_displacement(decoupled, gait)
    assert gc[0] > 0 and gd[0] > 0
    assert gc[0] == pytest.approx(gd[0], rel=0.15)
    assert not np.allclose(gc, gd, rtol=1e-3)  # the coupling does change the answer


def test_tabulation_interpolates_and_is_cached(tmp_path):
    conn = coupled()
    swimmer = get_locomotor("high-re-swimmer-coupled")
    r = np.array([0.37, -0.52])
    direct = connection_from_pfaffian(
        swimmer.pfaffian_values(r),
        np.zeros((5, 5, 2)),  # type: ignore[attr-defined]
    )
    np.testing.assert_allclose(conn.values(r).connection, direct.connection, rtol=2e-3, atol=2e-4)
    files = list((tmp_path / "cache").glob("*.npz"))
    assert len(files) == 1
    again = coupled()
    np.testing.assert_array_equal(again.values(r).connection, conn.values(r).connection)
    with pytest.raises(InvalidParameterError, match="outside the tabulated range"):
        conn.values(np.array([1.5, 0.0]))


def test_overlapping_links_are_refused():
    swimmer = get_locomotor("high-re-swimmer-coupled")
    with pytest.raises(SingularConfigurationError, match="overlap"):
        swimmer.check_shape(np.array([2.9, 0.0]))
    with pytest.raises(SingularConfigurationError, match="overlap"):
        build_connection(swimmer, shape_range=(-2.9, 2.9), grid=5)


def test_coupled_serpenoid_straight_body_is_an_ellipse():
    """At r = 0 the planform w₀√(1 − (2s/L − 1)²) is an ellipse: analytic added mass."""
    from geomotion.mechanics.coupled_serpenoid import CoupledSerpenoid
    from geomotion.mechanics.media import Medium

    body = CoupledSerpenoid("s", Medium("ideal-fluid-coupled"), nodes=65, half_width=0.08)
    pfaffian = body.pfaffian_values(np.zeros(2))
    vacuum = np.asarray(body._body_function(np.zeros(2)))
    fluid = (pfaffian - vacuum)[:3, :3]
    expected = ellipse_added_mass_diagonal(0.5, 0.08, 1.0)
    np.testing.assert_allclose(np.diag(fluid), expected, rtol=5e-3)
    np.testing.assert_allclose(fluid - np.diag(np.diag(fluid)), 0.0, atol=1e-3 * expected.max())
    assert vacuum[0, 0] == pytest.approx(np.pi * 0.5 * 0.08, rel=1e-5)  # planform area × ρ_b


def test_coupled_serpenoid_converges_and_refuses_folds():
    from geomotion.mechanics.coupled_serpenoid import CoupledSerpenoid
    from geomotion.mechanics.media import Medium

    r = np.array([3.0, -2.0])
    values = [
        connection_from_pfaffian(
            CoupledSerpenoid("s", Medium("ideal-fluid-coupled"), nodes=k).pfaffian_values(r),
            np.zeros((5, 5, 2)),
        ).connection
        for k in (17, 33, 65)
    ]
    assert np.max(np.abs(values[1] - values[2])) < 0.5 * np.max(np.abs(values[0] - values[2]))
    assert np.max(np.abs(values[1] - values[2])) < 0.03 * np.max(np.abs(values[2]))
    swimmer = get_locomotor("serpenoid-high-re")
    with pytest.raises(SingularConfigurationError, match="folds"):
        swimmer.check_shape(np.array([40.0, 0.0]))
