"""``panels`` of a coupled-flow TOML chain: checked, reaching the BEM, converging, cached apart."""

import re

import numpy as np
import pytest
from click.testing import CliRunner

from geomotion.cli import main
from geomotion.errors import InvalidParameterError, SpecificationError
from geomotion.locomotion import connection_from_pfaffian
from geomotion.locomotion.models import locomotion_model
from geomotion.mechanics.potential_flow import ellipse_chain_added_mass
from geomotion.systems.locomotors import get_locomotor

CHAIN = """\
name = "coupled-eel"
[locomotor]
medium = "ideal-fluid-coupled"
density = 1.0
{panels}
[[links]]
length = 1.0
mass = 0.07
semi_axes = [0.45, 0.05]
[[links]]
length = 1.0
mass = 0.07
semi_axes = [0.45, 0.05]
[[links]]
length = 1.0
mass = 0.07
semi_axes = [0.45, 0.05]
"""
SHAPE = np.array([0.7, -0.4])


def write(tmp_path, panels="", name="eel.toml"):
    path = tmp_path / name
    path.write_text(CHAIN.format(panels=panels))
    return str(path)


def connection_at(model, r=SHAPE):
    pfaffian = model.pfaffian_values(r)
    return connection_from_pfaffian(pfaffian, np.zeros(pfaffian.shape + (2,))).connection


def test_the_connection_converges_at_second_order_in_the_panel_length(tmp_path):
    path = write(tmp_path)
    a = {n: connection_at(get_locomotor(path, {"panels": n})) for n in (24, 48, 96, 192)}
    steps = [np.max(np.abs(a[n] - a[2 * n])) for n in (24, 48, 96)]
    ratios = [steps[0] / steps[1], steps[1] / steps[2]]
    # constant-strength panels on a smooth body: error ∝ (panel length)², so each doubling
    # divides the difference between n and 2n panels by about 4
    assert all(3.0 < ratio < 5.5 for ratio in ratios), (steps, ratios)
    assert steps[-1] < 1e-4  # 96 against 192 panels: well below the connection's scale (~0.1)


def test_the_file_key_reaches_the_boundary_element_solution(tmp_path):
    model = get_locomotor(write(tmp_path, "panels = 40"))
    assert model.panels == 40 and model.parameters()["panels_per_link"] == 40
    poses = model.element_poses(SHAPE)
    axes = np.array([link.semi_axes for link in model.links])
    fluid = ellipse_chain_added_mass(poses[:, :2], poses[:, 2], axes, 1.0, panels=40)
    body = np.zeros((9, 9))
    for e, tensor in enumerate(model.body_tensors(include_fluid=False)):
        body[3 * e : 3 * e + 3, 3 * e : 3 * e + 3] = tensor
    jac = model.element_jacobians(SHAPE)
    expected = jac.T @ (body + fluid) @ jac
    np.testing.assert_allclose(model.pfaffian_values(SHAPE), expected, rtol=1e-12, atol=1e-14)


def test_the_file_key_and_the_override_are_the_same_model(tmp_path):
    in_file = get_locomotor(write(tmp_path, "panels = 64", "a.toml"))
    overridden = get_locomotor(write(tmp_path, "", "b.toml"), {"panels": 64.0})
    assert in_file.parameters() == overridden.parameters()
    np.testing.assert_array_equal(in_file.pfaffian_values(SHAPE), overridden.pfaffian_values(SHAPE))


def test_a_file_without_the_key_keeps_96_panels(tmp_path):
    without = get_locomotor(write(tmp_path, "", "a.toml"))
    explicit = get_locomotor(write(tmp_path, "panels = 96", "b.toml"))
    assert without.panels == 96 and without.parameters() == explicit.parameters()
    np.testing.assert_array_equal(without.pfaffian_values(SHAPE), explicit.pfaffian_values(SHAPE))


def test_the_tabulation_cache_tells_resolutions_apart(tmp_path, monkeypatch):
    cache = tmp_path / "cache"
    monkeypatch.setenv("GEOMOTION_CACHE", str(cache))
    box = {"shape_range": (-0.3, 0.3), "grid": 4}
    plain = write(tmp_path, "", "plain.toml")
    coarse = locomotion_model(plain, params={"panels": 24}, **box).connection
    assert len(list(cache.glob("*.npz"))) == 1
    edited = locomotion_model(write(tmp_path, "panels = 24", "plain2.toml"), **box).connection
    # same model (an override is an edit; the name is the file's): the same cache entry
    assert len(list(cache.glob("*.npz"))) == 1
    fine = locomotion_model(plain, params={"panels": 48}, **box).connection
    assert len(list(cache.glob("*.npz"))) == 2
    r = np.array([0.1, -0.2])
    np.testing.assert_array_equal(coarse.values(r).connection, edited.values(r).connection)
    assert not np.allclose(coarse.values(r).connection, fine.values(r).connection, rtol=1e-6)


@pytest.mark.parametrize(
    ("line", "message"),
    [
        ("panels = 8", "panels \\(boundary panels per link\\) must be ≥ 16, got 8"),
        ("panels = 96.5", "must be an integer ≥ 16, got 96.5"),
        ("panels = inf", "must be an integer ≥ 16, got inf"),
        ("panels = nan", "must be an integer ≥ 16, got nan"),
        ("panels = true", "must be an integer ≥ 16, got True"),
        ("panels = 'many'", "must be an integer ≥ 16, got 'many'"),
        ("panels = 100000", "panels = 100000 is above the limit of 400 .*GEOMOTION_MAX_PANELS"),
        ("panels = 1e308", "panels = 1e\\+308 is above the limit of 400 .*GEOMOTION_MAX_PANELS"),
        ("panels = -inf", "must be an integer ≥ 16, got -inf"),
    ],
)
def test_bad_panels_in_the_file_are_refused(tmp_path, line, message):
    path = write(tmp_path, line)
    with pytest.raises((SpecificationError, InvalidParameterError), match=message):
        get_locomotor(path)
    result = CliRunner().invoke(main, ["connection", path, "--shape", "0,0"])
    assert result.exit_code == 2
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and re.search(message, lines[0]), result.output


@pytest.mark.parametrize(
    ("value", "message"),
    [
        ("12", "eel.toml with panels=12: panels .* must be ≥ 16, got 12"),
        ("40.5", "with panels=40.5: panels .* must be an integer"),
        ("401", "with panels=401: panels = 401 is above the limit of 400"),
        ("1e308", "with panels=1e\\+308: panels = 1e\\+308 is above the limit of 400 .*MAX_PANELS"),
        ("lots", "parameter panels must be a number, got 'lots'"),
    ],
)
def test_bad_panels_overrides_are_refused(tmp_path, value, message):
    path = write(tmp_path)
    result = CliRunner().invoke(
        main, ["connection", path, "--shape", "0,0", "--param", f"panels={value}"]
    )
    assert result.exit_code == 2
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and re.search(message, lines[0]), result.output


def test_the_limit_can_be_raised(tmp_path, monkeypatch):
    path = write(tmp_path)
    with pytest.raises(InvalidParameterError, match="above the limit of 400"):
        get_locomotor(path, {"panels": 500})
    monkeypatch.setenv("GEOMOTION_MAX_PANELS", "600")
    assert get_locomotor(path, {"panels": 500}).panels == 500


def test_panels_outside_the_coupled_flow_are_refused(tmp_path):
    path = tmp_path / "viscous.toml"
    path.write_text(
        "[locomotor]\nmedium = 'viscous'\npanels = 96\n"
        "[[links]]\nlength = 1\n[[links]]\nlength = 1\n"
    )
    with pytest.raises(SpecificationError, match="panels sets the boundary-element resolution"):
        get_locomotor(str(path))


def test_the_catalogue_swimmer_takes_panels_too():
    assert get_locomotor("high-re-swimmer-coupled", {"panels": 48}).panels == 48
    with pytest.raises(InvalidParameterError, match="panels must be an integer ≥ 16, got 8"):
        get_locomotor("high-re-swimmer-coupled", {"panels": 8})
    with pytest.raises(InvalidParameterError, match="panels = 1e\\+308 is beyond"):
        get_locomotor("high-re-swimmer-coupled", {"panels": 1e308})
