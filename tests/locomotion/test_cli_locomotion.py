"""The locomotion commands: connection, displacement, field; TOML locomotors; bad input."""

import json

import numpy as np
import pytest
from click.testing import CliRunner

from geomotion.cli import main
from geomotion.errors import SpecificationError
from geomotion.systems.locomotors import get_locomotor


def run(*args):
    return CliRunner().invoke(main, list(args))


def test_connection_json_contract():
    result = run("connection", "low-re-swimmer", "--shape", "0.3,-0.5", "--json")
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert np.array(data["A"]).shape == (3, 2)
    assert np.array(data["metric"]).shape == (2, 2)
    assert set(data["ccf"]) == {"x", "y", "theta"}
    assert data["frame"] == "com"
    metric = np.array(data["metric"])
    assert np.all(np.linalg.eigvalsh(metric) > 0)


def test_connection_frames_change_A_not_metric():
    a = json.loads(run("connection", "high-re-swimmer", "--shape", "0.4,0.9", "--json").output)
    b = json.loads(
        run(
            "connection", "high-re-swimmer", "--shape", "0.4,0.9", "--frame", "link:1", "--json"
        ).output
    )
    assert b["frame"] == "link:1"
    np.testing.assert_allclose(a["metric"], b["metric"], rtol=1e-10)
    assert not np.allclose(a["A"], b["A"])


def test_displacement_json_contract():
    result = run(
        "displacement",
        "high-re-swimmer",
        "--gait",
        "circle",
        "--center",
        "0,0",
        "--amplitude",
        "1",
        "--clockwise",
        "--json",
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert len(data["exact"]) == 3 and len(data["stokes"]) == 3
    assert data["exact"][0] > 0.5  # clockwise about the centre swims forward (fig. 4.9)
    assert data["path_length"] > 0
    assert data["gait"]["clockwise"] is True
    costs = data["costs"]
    for key in ("cost_pointwise", "cost_mean_effort", "torque_squared", "path_length"):
        assert costs[key] > 0
    assert costs["path_length"] == pytest.approx(data["path_length"], rel=1e-6)


@pytest.mark.parametrize(
    "gait",
    [
        ["--gait", "ellipse", "--center", "0.2,0", "--semi-axes", "1,0.5", "--angle-deg", "30"],
        ["--gait", "polygon", "--points", "0,0;1,0;1,1;0,1"],
        ["--gait", "fourier", "--mean", "0,0", "--cos", "1,0", "--sin", "0,1"],
    ],
)
def test_displacement_gait_kinds(gait):
    result = run("displacement", "floating-snake", *gait, "--json")
    assert result.exit_code == 0, result.output
    assert abs(json.loads(result.output)["exact"][2]) > 0


def test_displacement_csv_gait(tmp_path):
    t = np.linspace(0, 1, 33)
    path = tmp_path / "gait.csv"
    np.savetxt(path, np.column_stack([np.cos(2 * np.pi * t), np.sin(2 * np.pi * t)]), delimiter=",")
    result = run("displacement", "low-re-swimmer", "--gait", "csv", "--csv", str(path), "--json")
    assert result.exit_code == 0, result.output
    circle = run("displacement", "low-re-swimmer", "--center", "0,0", "--amplitude", "1", "--json")
    np.testing.assert_allclose(
        json.loads(result.output)["exact"], json.loads(circle.output)["exact"], atol=2e-4
    )


def test_minimum_perturbation_frame_from_the_cli():
    base = ["displacement", "low-re-swimmer", "--center", "0,0", "--amplitude", "1", "--json"]
    com = json.loads(run(*base).output)
    mp = json.loads(run(*base, "--frame", "minimum-perturbation").output)
    assert mp["frame"] == "minimum-perturbation"
    err_com = np.linalg.norm(np.array(com["stokes"]) - com["exact"])
    err_mp = np.linalg.norm(np.array(mp["stokes"]) - mp["exact"])
    assert err_mp < err_com


def test_field_json_and_plot(tmp_path):
    png = tmp_path / "ccf.png"
    result = run(
        "field",
        "low-re-swimmer",
        "--kind",
        "ccf",
        "--component",
        "theta",
        "--grid",
        "9",
        "--plot",
        str(png),
        "--json",
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert np.array(data["values"]).shape == (9, 9)
    assert len(data["axes"]) == 2
    assert png.stat().st_size > 1000
    metric = json.loads(
        run("field", "floating-snake", "--kind", "metric", "--grid", "5", "--json").output
    )
    assert np.array(metric["values"]).shape == (5, 5, 2, 2)
    conn = json.loads(
        run(
            "field",
            "serpenoid-low-re",
            "--kind",
            "connection",
            "--grid",
            "5",
            "--range",
            "-3,3",
            "--json",
        ).output
    )
    assert np.array(conn["values"]).shape == (5, 5, 2)
    assert conn["axes"][0][0] == -3.0


@pytest.mark.parametrize(
    "args",
    [
        ["connection", "low-re-swimmer", "--shape", "0.3"],
        ["connection", "low-re-swimmer", "--shape", "0.3,x"],
        ["connection", "nothing", "--shape", "0,0"],
        ["connection", "floating-snake", "--shape", "0,0", "--frame", "tip"],
        ["connection", "floating-snake", "--shape", "0,0", "--param", "m=-1"],
        ["displacement", "low-re-swimmer", "--center", "0,0"],
        ["displacement", "low-re-swimmer", "--center", "0,0", "--amplitude", "0"],
        ["displacement", "low-re-swimmer", "--gait", "polygon", "--points", "0,0;1,0;2,0"],
        ["displacement", "low-re-swimmer", "--gait", "csv", "--csv", "/nonexistent.csv"],
        ["field", "low-re-swimmer", "--grid", "1"],
        ["field", "low-re-swimmer", "--range", "1,-1"],
        ["field", "high-re-swimmer-coupled", "--range", "-3,3", "--grid", "5"],
        ["connection", "contact-snake", "--shape", "0,0", "--param", "contact=sideways"],
    ],
)
def test_bad_input_exits_2_with_one_line(args):
    result = run(*args)
    assert result.exit_code == 2, result.output
    lines = [line for line in result.output.strip().splitlines() if line]
    assert len(lines) == 1 and ("error" in lines[0].lower()), result.output


def test_systems_lists_locomotors():
    data = json.loads(run("systems", "--json").output)
    names = {row["name"] for row in data["systems"]}
    for name in (
        "floating-snake",
        "high-re-swimmer",
        "high-re-swimmer-coupled",
        "low-re-swimmer",
        "serpenoid-low-re",
        "serpenoid-high-re",
        "contact-snake",
    ):
        assert name in names


TOML = """
name = "eel"
[locomotor]
medium = "ideal-fluid"
frame = "com"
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
semi_axes = [0.45, 0.05]
"""


def test_toml_locomotor(tmp_path):
    path = tmp_path / "eel.toml"
    path.write_text(TOML)
    result = run("connection", str(path), "--shape", "0.2,0.3", "--json")
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert data["system"] == "eel"
    swimmer = json.loads(
        run("connection", "high-re-swimmer", "--shape", "0.2,0.3", "--json").output
    )
    # same geometry, slightly different inertia: close to the catalogue swimmer
    np.testing.assert_allclose(data["A"], swimmer["A"], rtol=0.1, atol=1e-3)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("[locomotor]\nmedium = 'honey'\n", "medium must be"),
        ("[[links]]\nlength = 1\n", "missing \\[locomotor\\]"),
        ("[locomotor]\nmedium = 'vacuum'\n[[links]]\nlength = 'x'\n", "must be a number"),
        (
            "[locomotor]\nmedium = 'vacuum'\n[[links]]\nlength = 1\n[[links]]\nlength = 1\n"
            "colour = 1\n",
            "unknown keys",
        ),
        ("[locomotor\n", "malformed TOML"),
    ],
)
def test_bad_toml(tmp_path, text, message):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(SpecificationError, match=message):
        get_locomotor(str(path))
    result = run("connection", str(path), "--shape", "0,0")
    assert result.exit_code == 2


def test_pacing_json_and_plot(tmp_path):
    png = tmp_path / "pacing.png"
    result = run(
        "pacing",
        "serpenoid-low-re",
        "--center",
        "0,0",
        "--amplitude",
        "4",
        "--clockwise",
        "--cost",
        "inertial",
        "--waypoints",
        "32",
        "--plot",
        str(png),
        "--json",
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert len(data["waypoints"]) == 32 and len(data["times"]) == 32
    assert data["costs"]["torque_squared"] <= data["uniform_costs"]["torque_squared"]
    assert data["success"] is True
    assert png.stat().st_size > 1000
    bad = run("pacing", "low-re-swimmer", "--gait", "polygon", "--points", "0,0;1,0;1,1")
    assert bad.exit_code == 2 and "corners" in bad.output


def test_field_surface_json_plot_and_errors(tmp_path):
    """geomotion field --kind surface: the metric relaxed into ℝ³ (fig. 4.12b)."""
    png = tmp_path / "surface.png"
    out = CliRunner().invoke(
        main,
        [
            "field",
            "low-re-swimmer",
            "--kind",
            "surface",
            "--grid",
            "9",
            "--plot",
            str(png),
            "--json",
        ],
    )
    assert out.exit_code == 0, out.output
    data = json.loads(out.output)
    assert data["kind"] == "surface" and data["metric_name"] == "power"
    positions = np.array(data["positions"])
    assert positions.shape == (9, 9, 3) and data["success"] is True
    assert data["distortion"] < 0.2 * data["flat_distortion"]
    assert png.stat().st_size > 10_000
    bad = CliRunner().invoke(main, ["field", "floating-snake", "--kind", "surface", "--grid", "2"])
    assert bad.exit_code == 2 and bad.output.startswith("error:")
