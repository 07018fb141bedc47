"""``--param`` for a fixed-base TOML chain: an override is exactly an edit of the file."""

import json
import re

import pytest
from click.testing import CliRunner

from geomotion.cli import main
from geomotion.errors import InvalidParameterError, SpecificationError
from geomotion.systems import get_system, load_system_file
from geomotion.systems.overrides import toml_parameters

ARM = """\
name = "my-arm"
tip_mass = 0.5
[[links]]
length = 0.4
mass = 1.2
[[links]]
length = 0.3
mass = 0.8
inertia = 0.01
"""

PLAN = ("--start", "0.5,0.2", "--goal", "0.1,0.4", "--knots", "11", "--json")
TIMES = ("solve_time_s", "build_time_s")


def run(*args):
    return CliRunner().invoke(main, list(args))


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def plan_json(*args):
    result = run("plan", *args, *PLAN)
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    return {k: v for k, v in data.items() if k not in TIMES}


def test_an_override_gives_the_plan_of_the_edited_file(tmp_path):
    original = write(tmp_path, "arm.toml", ARM)
    edited = write(
        tmp_path,
        "edited.toml",
        ARM.replace("tip_mass = 0.5", "tip_mass = 0.7").replace("length = 0.3", "length = 0.35"),
    )
    overridden = plan_json(original, "--param", "tip_mass=0.7", "--param", "links.2.length=0.35")
    assert overridden == plan_json(edited)
    assert overridden != plan_json(original)  # the override does change the problem
    assert overridden["parameters"]["L2"] == 0.35 and overridden["parameters"]["tip_mass"] == 0.7


def test_an_absent_key_can_be_set_and_the_defaults_follow_the_edit(tmp_path):
    original = write(tmp_path, "arm.toml", ARM)
    # link 1 has no com/inertia: they default to L/2 and m L²/12 of the overridden length
    longer = mechanism_parameters(original, {"links.1.length": 0.6})
    assert longer["L1"] == 0.6 and longer["c1"] == pytest.approx(0.3)
    assert longer["I1"] == pytest.approx(1.2 * 0.6**2 / 12)
    edited = write(tmp_path, "com.toml", ARM.replace("mass = 1.2", "mass = 1.2\ncom = 0.1"))
    assert mechanism_parameters(original, {"links.1.com": 0.1}) == mechanism_parameters(edited)


def mechanism_parameters(path, params=None):
    return dict(get_system(path, params).params)


def test_the_ellipse_field_of_an_override_equals_the_edited_file(tmp_path):
    original = write(tmp_path, "arm.toml", ARM)
    edited = write(tmp_path, "heavy.toml", ARM.replace("mass = 0.8", "mass = 2.5"))
    a = run("ellipses", original, "--grid", "3", "--param", "links.2.mass=2.5", "--json")
    b = run("ellipses", edited, "--grid", "3", "--json")
    assert a.exit_code == 0 and b.exit_code == 0, a.output + b.output
    assert json.loads(a.output) == json.loads(b.output)


def test_a_file_without_a_name_keeps_its_stem_as_name(tmp_path):
    path = write(tmp_path, "anon.toml", ARM.replace('name = "my-arm"\n', ""))
    assert get_system(path, {"tip_mass": 1.0}).name == "anon"


@pytest.mark.parametrize(
    ("item", "message"),
    [
        ("tip=1", "arm.toml has no parameter 'tip'; parameters: tip_mass, links.K.length"),
        ("links.3.length=1", "has no parameter 'links.3.length'.*K = 1 to 2"),
        ("links.0.mass=1", "has no parameter 'links.0.mass'"),
        ("name=1", "has no parameter 'name'"),
        ("links.2.length=-1", "arm.toml with links.2.length=-1: link 2: length must be > 0"),
        ("links.1.mass=1e300", "with links.1.mass=1e\\+300: link 1: .*mass"),
        ("links.2.length=nan", "parameter links.2.length must be a finite number"),
        ("links.2.length=abc", "--param links.2.length: 'abc' is not a number"),
        ("tip_mass", "--param needs NAME=VALUE"),
    ],
)
def test_bad_overrides_are_one_line_naming_the_parameter(tmp_path, item, message):
    path = write(tmp_path, "arm.toml", ARM)
    result = run("plan", path, *PLAN, "--param", item)
    assert result.exit_code == 2
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), result.output
    assert re.search(message, lines[0]), lines[0]


def test_the_api_refuses_the_same(tmp_path):
    path = write(tmp_path, "arm.toml", ARM)
    with pytest.raises(InvalidParameterError, match="has no parameter 'colour'"):
        get_system(path, {"colour": 1.0})
    with pytest.raises(InvalidParameterError, match="links.1.mass must be a number"):
        get_system(path, {"links.1.mass": "heavy"})
    with pytest.raises(InvalidParameterError, match="links.1.mass must be a number"):
        get_system(path, {"links.1.mass": True})
    with pytest.raises(SpecificationError, match="with links.1.mass=-2: link 1"):
        load_system_file(path, {"links.1.mass": -2.0})
    with pytest.raises(InvalidParameterError, match="`params` must be a mapping"):
        get_system(path, ["tip_mass"])  # type: ignore[arg-type]


def test_a_malformed_file_reports_its_own_error_even_with_overrides(tmp_path):
    path = write(tmp_path, "empty.toml", "name = 'x'\n")
    with pytest.raises(SpecificationError, match="needs at least one \\[\\[links\\]\\]"):
        get_system(path, {"tip_mass": 1.0})


def test_the_file_lists_its_parameters(tmp_path):
    path = write(tmp_path, "arm.toml", ARM)
    names = toml_parameters(path)
    assert names == {
        "tip_mass": 0.5,
        "links.1.length": 0.4,
        "links.1.mass": 1.2,
        "links.1.com": None,
        "links.1.inertia": None,
        "links.2.length": 0.3,
        "links.2.mass": 0.8,
        "links.2.com": None,
        "links.2.inertia": 0.01,
    }
    every = get_system(path, dict.fromkeys(names, 0.05))  # every listed name is accepted
    assert set(every.params.values()) == {0.05}


def test_the_catalogue_parameters_are_unchanged():
    arm = get_system("two-link-arm", {"L1": 2.0})
    assert arm.params["L1"] == 2.0
    with pytest.raises(InvalidParameterError, match="system 'two-link-arm' has no parameter"):
        get_system("two-link-arm", {"links.1.length": 2.0})


@pytest.mark.parametrize(
    ("text", "message"),
    [("x = [", "malformed TOML"), ("name = 'a'\n", "not a well-formed serial chain file")],
)
def test_listing_a_bad_file_is_one_clear_error(tmp_path, text, message):
    with pytest.raises(SpecificationError, match=message):
        toml_parameters(write(tmp_path, "bad.toml", text))
    with pytest.raises(SpecificationError, match="does not exist"):
        toml_parameters(tmp_path / "missing.toml")


def test_systems_lists_the_parameters_of_a_file(tmp_path):
    path = write(tmp_path, "arm.toml", ARM)
    runner = CliRunner()
    data = json.loads(runner.invoke(main, ["systems", str(path), "--json"]).output)
    assert data["file"] == str(path)
    assert data["parameters"]["links.1.length"] == pytest.approx(0.4)
    assert "links.2.mass" in data["parameters"]
    text = runner.invoke(main, ["systems", str(path)]).output
    assert "links.1.length = 0.4" in text
    missing = runner.invoke(main, ["systems", str(tmp_path / "none.toml")])
    assert missing.exit_code == 2 and missing.output.startswith("error: ")


def test_systems_refuses_a_file_its_model_refuses(tmp_path):
    path = write(tmp_path, "nan.toml", ARM.replace("length = 0.4", "length = nan"))
    result = CliRunner().invoke(main, ["systems", str(path)])
    assert result.exit_code == 2
    assert result.output.startswith("error: ") and "finite" in result.output
    assert len(result.output.strip().splitlines()) == 1
