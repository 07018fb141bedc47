"""``geomotion connection --added-mass``: the fluid's mass matrix at one shape (issue 13).

Checked against the Python API (two independent paths: the chain's own Pfaffian minus its bodies,
and :func:`locomotor_added_mass`), closed forms (decoupled ellipses, the straight serpenoid as
one ellipse), physical brackets (shielding) and invariants (symmetry, positive semi-definite,
frame-independent translational eigenvalues).
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import scipy.linalg as sla
from click.testing import CliRunner

from geomotion.cli import main
from geomotion.errors import InvalidParameterError
from geomotion.mechanics.locomotor_fluid import locomotor_added_mass
from geomotion.mechanics.potential_flow import ellipse_added_mass
from geomotion.systems.locomotors import get_locomotor


def _run(*args: str) -> tuple[int, str]:
    out = CliRunner().invoke(main, list(args))
    return out.exit_code, out.output


def _psd(matrix: np.ndarray) -> None:
    assert np.array_equal(matrix, matrix.T)
    assert np.linalg.eigvalsh(matrix).min() >= -1e-12 * np.abs(matrix).max()


def test_decoupled_swimmer_straight_is_the_sum_of_its_ellipses() -> None:
    """At r = 0 every link lies along x at (x_i, 0): the link sees (vx, vy + ω x_i, ω)."""
    code, output = _run("connection", "high-re-swimmer", "--shape", "0,0", "--added-mass", "--json")
    assert code == 0, output
    data = json.loads(output)
    fluid = data["added_mass"]
    matrix = np.array(fluid["matrix"])
    body = get_locomotor("high-re-swimmer")
    xs = body.element_poses(np.zeros(2))[:, 0]
    rho = fluid["density"]
    surge = sway = turn = lever = 0.0
    for link, x in zip(body.links, xs, strict=True):
        a, b = link.semi_axes
        surge += math.pi * rho * b * b
        sway += math.pi * rho * a * a
        lever += math.pi * rho * a * a * x
        turn += math.pi * rho * a * a * x * x + math.pi * rho * (a * a - b * b) ** 2 / 8
    assert matrix[0, 0] == pytest.approx(surge, rel=1e-12)
    assert matrix[1, 1] == pytest.approx(sway, rel=1e-12)
    assert matrix[1, 2] == pytest.approx(lever, abs=1e-12)
    assert matrix[2, 2] == pytest.approx(turn, rel=1e-12)
    assert matrix[0, 1] == matrix[0, 2] == 0.0
    _psd(matrix)
    assert fluid["labels"] == ["x", "y", "theta", "α1", "α2"]
    assert fluid["frame"] == data["frame"] == "com" and "origin of the com" in fluid["point"]
    assert "kg·m²" in fluid["units"] and fluid["model"].startswith("decoupled")
    # the rest of the document is the plain command's, with added_mass appended last
    code, plain = _run("connection", "high-re-swimmer", "--shape", "0,0", "--json")
    assert {k: v for k, v in data.items() if k != "added_mass"} == json.loads(plain)
    assert list(data)[-1] == "added_mass" and "added_mass" not in json.loads(plain)


def test_coupled_swimmer_is_the_pfaffian_minus_its_bodies() -> None:
    body = get_locomotor("high-re-swimmer-coupled")
    for r in (np.zeros(2), np.array([0.3, -0.5]), np.array([-1.0, 0.8])):
        fluid = locomotor_added_mass(body, r).matrix
        jac = body.element_jacobians(r)
        bodies = jac.T @ sla.block_diag(*body.body_tensors(include_fluid=False)) @ jac
        total = body.pfaffian_values(r)
        np.testing.assert_allclose(fluid, total - bodies, atol=1e-12 * np.abs(total).max())
        _psd(fluid)


def test_coupled_straight_swimmer_shields_surge_and_joins_in_sway() -> None:
    """Straight, the three links in line: surge below the isolated ellipses' sum (shielding),
    sway above it but below one plate spanning the chain; reflection y → −y zeroes M_xy, M_xθ."""
    body = get_locomotor("high-re-swimmer-coupled")
    m = locomotor_added_mass(body, np.zeros(2)).matrix
    rho = body.medium.density
    a, b = body.links[0].semi_axes
    span = body.element_poses(np.zeros(2))[-1, 0] + a
    assert 0.5 * 3 * math.pi * rho * b * b < m[0, 0] < 3 * math.pi * rho * b * b
    assert 3 * math.pi * rho * a * a < m[1, 1] < math.pi * rho * span * span
    assert abs(m[0, 1]) < 1e-9 and abs(m[0, 2]) < 1e-9 and np.all(np.abs(m[0, 3:]) < 1e-9)


def test_translational_eigenvalues_do_not_depend_on_the_frame() -> None:
    r = np.array([0.3, -0.5])
    eigen = [
        np.linalg.eigvalsh(
            locomotor_added_mass(get_locomotor("high-re-swimmer-coupled", {}, f), r).matrix[:2, :2]
        )
        for f in ("com", "link:1", "middle")
    ]
    np.testing.assert_allclose(eigen[1], eigen[0], rtol=1e-9)
    np.testing.assert_allclose(eigen[2], eigen[0], rtol=1e-9)


def test_straight_coupled_serpenoid_is_one_ellipse() -> None:
    from geomotion.mechanics.coupled_serpenoid import CoupledSerpenoid
    from geomotion.mechanics.media import Medium

    body = CoupledSerpenoid("s", Medium("ideal-fluid-coupled"), nodes=65, half_width=0.08)
    result = locomotor_added_mass(body, np.zeros(2))
    expected = ellipse_added_mass(0.5, 0.08, 1.0)
    np.testing.assert_allclose(
        result.matrix[:3, :3], expected, rtol=5e-3, atol=1e-3 * expected.max()
    )
    _psd(result.matrix)
    assert result.model.startswith("coupled")


def test_cli_coupled_json_and_text_are_the_api_value() -> None:
    args = ["connection", "high-re-swimmer-coupled", "--param", "panels=16", "--shape", "0.3,-0.5"]
    code, output = _run(*args, "--added-mass", "--json")
    assert code == 0, output
    fluid = json.loads(output)["added_mass"]
    api = locomotor_added_mass(
        get_locomotor("high-re-swimmer-coupled", {"panels": 16.0}), np.array([0.3, -0.5])
    )
    assert fluid["matrix"] == api.matrix.tolist()
    assert "16 panels per link" in fluid["model"]
    code, text = _run(*args, "--added-mass")
    assert code == 0, text
    row = next(ln for ln in text.splitlines() if ln.strip().startswith("theta "))
    assert [float(v) for v in row.split()[1:]] == pytest.approx(api.matrix[2].tolist(), rel=1e-5)
    assert "in the com frame about its origin" in text


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["low-re-swimmer"], "no potential-flow added mass (medium viscous)"),
        (["floating-snake"], "no potential-flow added mass (medium vacuum)"),
        (["high-re-swimmer", "--frame", "minimum-perturbation"], "minimum-perturbation"),
    ],
)
def test_systems_without_a_fluid_are_refused_in_one_line(args: list[str], needle: str) -> None:
    code, output = _run("connection", *args, "--shape", "0.3,-0.5", "--added-mass")
    assert code == 2, output
    lines = output.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: --added-mass") and needle in lines[0]


def test_api_refuses_a_body_without_fluid_by_name() -> None:
    with pytest.raises(InvalidParameterError, match="floating-snake has no potential-flow"):
        locomotor_added_mass(get_locomotor("floating-snake"), np.zeros(2))
