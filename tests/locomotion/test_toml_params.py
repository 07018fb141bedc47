"""``--param`` for TOML locomotors: an override is exactly an edit of the file."""

import json
import re

import numpy as np
import pytest
from click.testing import CliRunner
from hypothesis import given, settings
from hypothesis import strategies as st

from geomotion.cli import main
from geomotion.errors import GeomotionError, InvalidParameterError, SpecificationError
from geomotion.locomotion.models import locomotion_model
from geomotion.systems.locomotors import get_locomotor
from geomotion.systems.overrides import toml_parameters

EEL = """\
name = "eel"
[locomotor]
medium = "ideal-fluid"
density = 1.0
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
added_mass = [0.01, 0.6, 0.02]
"""

WORM = """\
name = "worm"
[locomotor]
medium = "viscous"
drag = 1.0
[[links]]
length = 1.0
[[links]]
length = 1.0
[[links]]
length = 1.0
"""

CIRCLE = ("--center", "0,0", "--amplitude", "1", "--json")


def run(*args):
    return CliRunner().invoke(main, list(args))


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def output(*args):
    result = run(*args)
    assert result.exit_code == 0, result.output
    return json.loads(result.output)


def test_connection_of_an_override_equals_the_edited_file(tmp_path):
    original = write(tmp_path, "eel.toml", EEL)
    text = EEL.replace("density = 1.0", "density = 2.5").replace("0.45, 0.05]", "0.45, 0.08]", 1)
    edited = write(tmp_path, "edited.toml", text)
    shape = ("--shape", "0.2,0.3", "--json")
    overrides = ("--param", "density=2.5", "--param", "links.1.semi_axes.2=0.08")
    overridden = output("connection", original, *shape, *overrides)
    assert overridden == output("connection", edited, *shape)
    assert overridden != output("connection", original, *shape)
    # and in another body frame
    head = ("--frame", "head")
    assert output("connection", original, *shape, *head, *overrides) == output(
        "connection", edited, *shape, *head
    )


def test_displacement_of_an_override_equals_the_edited_file(tmp_path):
    original = write(tmp_path, "worm.toml", WORM)
    # drag_ratio is absent from the file (default 2): setting it is writing it
    tables = WORM.replace("drag = 1.0", "drag = 1.0\ndrag_ratio = 3.0").split("[[links]]")
    tables[2] = tables[2].replace("length = 1.0", "length = 1.5")  # the second link
    edited = write(tmp_path, "edited.toml", "[[links]]".join(tables))
    overrides = ("--param", "drag_ratio=3", "--param", "links.2.length=1.5")
    overridden = output("displacement", original, *CIRCLE, *overrides)
    assert overridden == output("displacement", edited, *CIRCLE)
    changed = get_locomotor(original, {"drag_ratio": 3.0, "links.2.length": 1.5}).parameters()
    assert changed != get_locomotor(original).parameters()  # the override changes the problem


def test_the_api_override_equals_the_edited_file(tmp_path):
    original = write(tmp_path, "worm.toml", WORM)
    edited = write(tmp_path, "edited.toml", WORM.replace("drag = 1.0", "drag = 4.0"))
    model = locomotion_model(original, params={"drag": 4.0})
    assert model.body.parameters() == get_locomotor(edited).parameters()
    r = np.array([0.3, -0.2])
    np.testing.assert_array_equal(
        model.connection.values(r).metric, locomotion_model(edited).connection.values(r).metric
    )
    assert model.body.name == "worm"


@pytest.mark.parametrize(
    ("item", "message"),
    [
        ("colour=1", "eel.toml has no parameter 'colour'; parameters: density, links.K.length"),
        ("drag=2", "no parameter 'drag' \\(its medium is ideal-fluid; drag applies to viscous\\)"),
        ("panels=128", "panels applies to ideal-fluid-coupled"),
        ("links.4.mass=1", "no parameter 'links.4.mass'.*for links K = 1 to 3"),
        ("links.3.semi_axes.1=1", "no parameter 'links.3.semi_axes.1'"),
        ("links.1.added_mass.1=1", "no parameter 'links.1.added_mass.1'"),
        ("links.1.semi_axes.3=1", "no parameter 'links.1.semi_axes.3'"),
        ("medium=viscous", "no parameter 'medium'"),
        ("density=thick", "parameter density must be a number, got 'thick'"),
        ("density=nan", "parameter density must be a finite number"),
        ("density=-1", "eel.toml with density=-1: medium density must be > 0"),
        ("density=-0.123456789", "eel.toml with density=-0.123456789: medium density"),
        ("density=1e-320", "eel.toml with density=1e-320: medium density must be within"),
        ("links.2.length=0", "eel.toml with links.2.length=0: link 2: length must be"),
        ("links.1.semi_axes.1=-0.1", "with links.1.semi_axes.1=-0.1: link 1: semi_axes"),
    ],
)
def test_bad_overrides_are_one_line_naming_the_parameter(tmp_path, item, message):
    path = write(tmp_path, "eel.toml", EEL)
    result = run("connection", path, "--shape", "0.2,0.3", "--param", item)
    assert result.exit_code == 2
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), result.output
    assert re.search(message, lines[0]), lines[0]


def test_the_api_refuses_the_same(tmp_path):
    path = write(tmp_path, "eel.toml", EEL)
    with pytest.raises(InvalidParameterError, match="has no parameter 'links.0.length'"):
        get_locomotor(path, {"links.0.length": 1.0})
    with pytest.raises(InvalidParameterError, match="density must be a number, got True"):
        get_locomotor(path, {"density": True})
    with pytest.raises(InvalidParameterError, match="with density=-1: medium density"):
        locomotion_model(path, params={"density": -1.0})
    with pytest.raises(SpecificationError, match="with links.1.length=-1: link 1"):
        get_locomotor(path, {"links.1.length": -1.0})


def test_a_malformed_file_reports_its_own_error_even_with_overrides(tmp_path):
    path = write(tmp_path, "bad.toml", "[locomotor]\nmedium = 'honey'\n[[links]]\nlength = 1\n")
    with pytest.raises(SpecificationError, match="medium must be"):
        get_locomotor(path, {"density": 2.0})


def test_the_file_lists_its_parameters(tmp_path):
    path = write(tmp_path, "eel.toml", EEL)
    names = toml_parameters(path)
    assert list(names)[:4] == ["density", "links.1.length", "links.1.mass", "links.1.inertia"]
    assert names["links.1.semi_axes.2"] == 0.05 and names["links.1.inertia"] is None
    assert names["links.3.added_mass.2"] == 0.6 and "links.3.semi_axes.1" not in names
    worm = toml_parameters(write(tmp_path, "worm.toml", WORM))
    assert [k for k in worm if not k.startswith("links.")] == ["drag", "drag_ratio"]
    assert worm["drag_ratio"] is None
    for name in names:  # every listed name is accepted
        assert get_locomotor(path, {name: 0.04}).name == "eel"


def test_the_catalogue_parameters_are_unchanged():
    swimmer = get_locomotor("low-re-swimmer", {"drag": 2.0})
    assert swimmer.parameters()["medium"]["drag"] == 2.0
    with pytest.raises(InvalidParameterError, match="system 'low-re-swimmer' has no parameter"):
        get_locomotor("low-re-swimmer", {"links.1.length": 2.0})


NAMES = [
    "density",
    "links.1.length",
    "links.2.mass",
    "links.3.inertia",
    "links.1.semi_axes.1",
    "links.2.semi_axes.2",
    "links.3.added_mass.3",
    "links.0.length",
    "links.1.",
    "links..length",
    "links.x.length",
    "links.1.semi_axes",
    "",
    "locomotor.density",
]
VALUES = [0, -0.0, 1e-320, 1e-13, 0.3, 7, 1e12, 1e13, -1e308, 1e308, 2**70, float("nan")]
VALUES += [float("inf"), "x", True, None, [1.0], np.float32(0.2), np.int64(3)]


@settings(max_examples=150, derandomize=True, database=None, deadline=None)
@given(st.dictionaries(st.sampled_from(NAMES), st.sampled_from(VALUES), max_size=3))
def test_hostile_overrides_build_a_finite_model_or_are_refused(tmp_path_factory, params):
    path = tmp_path_factory.getbasetemp() / "fuzz-eel.toml"
    if not path.exists():
        path.write_text(EEL)
    try:
        model = get_locomotor(str(path), params)
    except GeomotionError as exc:
        assert "\n" not in str(exc) and str(exc)
        return
    parameters = model.parameters()
    json.dumps(parameters, allow_nan=False)  # finite, JSON-safe
    for name, value in params.items():  # the model is the one asked for
        assert parameter_at(parameters, name) == float(value), name


def parameter_at(parameters, name):
    """The value of a file parameter in a LinkChain's ``parameters()``."""
    if name == "density":
        return parameters["medium"]["density"]
    _, k, key, *index = name.split(".")
    value = parameters["links"][int(k) - 1][key]
    return value[int(index[0]) - 1] if index else value
