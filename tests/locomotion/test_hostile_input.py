"""Hostile input to the locomotion commands and library (issue 12), class by class.

Sizes are refused up front with the ceiling, why, and its ``GEOMOTION_MAX_…`` variable; huge
magnitudes and bad option values are one line naming the option; locomotor files that are not
UTF-8 or not TOML are one line; the solvers' native output never reaches the terminal.
"""

import json
import os
import re
import time

import numpy as np
import pytest
from click.testing import CliRunner

from geomotion.cli import main
from geomotion.errors import InvalidParameterError, SpecificationError
from geomotion.locomotion import (
    CircleGait,
    build_connection,
    circle_start,
    locomotion_model,
    optimize_gait,
    pace_gait,
)
from geomotion.systems.locomotors import get_locomotor, locomotor_from_spec


def _run(*args, env=None):
    result = CliRunner(env=env).invoke(main, list(args))
    return result.exit_code, result.stdout, result.stderr


def _refused(args, needle, env=None):
    start = time.perf_counter()
    code, out, err = _run(*args, env=env)
    lines = err.strip().splitlines()
    assert code == 2 and out == "", (code, out[:200], err)
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    assert needle in lines[0], lines[0]
    assert time.perf_counter() - start < 30.0
    return lines[0]


SWIM = ["low-re-swimmer"]
CIRCLE = ["--center", "0,0", "--amplitude", "1"]

# --- sizes ------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("args", "variable"),
    [
        (["field", *SWIM, "--grid", "5000"], "GEOMOTION_MAX_FIELD_NODES"),
        (["field", *SWIM, "--grid", "100", "--kind", "surface"], "GEOMOTION_MAX_SURFACE_NODES"),
        (["pacing", *SWIM, *CIRCLE, "--nodes", "1000000"], "GEOMOTION_MAX_PACING_NODES"),
        (["pacing", *SWIM, *CIRCLE, "--waypoints", "1000000"], "GEOMOTION_MAX_WAYPOINTS"),
        (["displacement", *SWIM, *CIRCLE, "--waypoints", "1000000"], "GEOMOTION_MAX_WAYPOINTS"),
        (["gait", *SWIM, "--waypoints", "1000000"], "GEOMOTION_MAX_GAIT_WAYPOINTS"),
        (["gait", *SWIM, "--waypoints", "200"], "GEOMOTION_MAX_GAIT_WAYPOINTS"),
        (
            ["gait", *SWIM, "--waypoints", "8", "--max-iterations", "99999999999999999999"],
            "GEOMOTION_MAX_GAIT_ITERATIONS",
        ),
        (
            ["field", "serpenoid-low-re", "--param", "nodes=1000001"],
            "GEOMOTION_MAX_SERPENOID_NODES",
        ),
        (
            ["connection", "high-re-swimmer-coupled", "--param", "panels=100000", "--shape", "0,0"],
            "GEOMOTION_MAX_PANELS",
        ),
    ],
)
def test_sizes_are_refused_up_front_naming_their_variable(args, variable):
    line = _refused(args, variable)
    assert "above the limit of" in line


def _chain_file(tmp_path, links, medium="vacuum"):
    body = "".join(
        "[[links]]\nlength = 1.0\nmass = 1.0\nsemi_axes = [0.45, 0.05]\n" for _ in range(links)
    )
    path = tmp_path / f"chain{links}.toml"
    path.write_text(f'[locomotor]\nmedium = "{medium}"\n{body}')
    return path


def test_a_long_toml_chain_is_refused_before_its_symbolic_build(tmp_path):
    path = _chain_file(tmp_path, 100)
    _refused(["connection", str(path), "--shape", "0.1"], "GEOMOTION_MAX_CHAIN_LINKS")
    with pytest.raises(InvalidParameterError, match="the chain's links = 100"):
        get_locomotor(str(path))


def test_the_chain_ceiling_can_be_lowered_and_raised(tmp_path, monkeypatch):
    path = _chain_file(tmp_path, 3)
    monkeypatch.setenv("GEOMOTION_MAX_CHAIN_LINKS", "2")
    with pytest.raises(InvalidParameterError, match="above the limit of 2"):
        get_locomotor(str(path))
    monkeypatch.setenv("GEOMOTION_MAX_CHAIN_LINKS", "3")
    assert get_locomotor(str(path)).shape_dim == 2


def test_grids_of_frames_and_tabulations_are_refused_before_any_work():
    swimmer = get_locomotor("low-re-swimmer")
    with pytest.raises(InvalidParameterError, match="GEOMOTION_MAX_FRAME_NODES"):
        build_connection(swimmer, frame="minimum-perturbation", grid=400)
    coupled = get_locomotor("high-re-swimmer-coupled")
    start = time.perf_counter()
    with pytest.raises(InvalidParameterError, match="GEOMOTION_MAX_TABULATION_SHAPES"):
        build_connection(coupled, grid=60, cache=False)
    assert time.perf_counter() - start < 5.0  # refused before a single boundary-element solve


# --- magnitudes -------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["connection", *SWIM, "--shape", "1e308,0"], "shape values of low-re-swimmer"),
        (
            ["displacement", *SWIM, "--center", "0,0", "--amplitude", "1e308"],
            "--center/--amplitude",
        ),
        (["pacing", *SWIM, *CIRCLE, "--period", "1e308"], "period must be in"),
        (["pacing", *SWIM, *CIRCLE, "--period", "1e-300"], "period must be in"),
        (["pacing", *SWIM, "--center", "0,0", "--amplitude", "1e308", "--json"], "amplitude"),
        (
            [
                "displacement",
                *SWIM,
                "--gait",
                "ellipse",
                "--center",
                "0,0",
                "--semi-axes",
                "1,1",
                "--angle-deg",
                "nan",
            ],
            "--angle-deg",
        ),
        (["connection", *SWIM, "--param", "L=1e308", "--shape", "0,0"], "parameter L"),
    ],
)
def test_huge_magnitudes_are_one_line(args, needle):
    _refused(args, needle)


def test_a_toml_link_of_huge_size_is_a_specification_error_not_an_overflow(tmp_path):
    path = tmp_path / "huge.toml"
    path.write_text(
        '[locomotor]\nmedium = "vacuum"\n' + "[[links]]\nlength = 1e308\nmass = 1e308\n" * 3
    )
    with pytest.raises(SpecificationError, match="length must be within"):
        get_locomotor(str(path))


# --- locomotor files --------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("content", "needle"),
    [
        (b"[[links]]\nlength = 1.0\nname = '\xff\xfe'\n", "not UTF-8"),
        (b"this is = not [ toml\n", "malformed TOML"),
        (b'[locomotor]\nmedium = ["vacuum"]\n', "medium must be"),
        (b"locomotor = 3\n", "missing [locomotor"),
    ],
)
def test_bad_locomotor_files_are_one_line(tmp_path, content, needle):
    path = tmp_path / "bad.toml"
    path.write_bytes(content)
    with pytest.raises(SpecificationError, match=re.escape(needle)):
        get_locomotor(str(path))
    for command in (["pacing", str(path), *CIRCLE], ["connection", str(path), "--shape", "0,0"]):
        _refused(command, needle)


# --- option values ----------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["gait", *SWIM, "--initial", "circle:0"], "--initial"),
        (["gait", *SWIM, "--initial", "circle:nan"], "--initial"),
        (["gait", *SWIM, "--initial", "circle:-3@1e308,0"], "--initial"),
        (["gait", *SWIM, "--initial", "circle:1,2"], "--initial"),
        (["gait", *SWIM, "--initial", "circle:-0.5@1"], "--initial"),
        (["gait", *SWIM, "--initial", "circle:-0.5@"], "--initial"),
        (["displacement", *SWIM, "--gait", "polygon", "--points", "1;2;3"], "--points"),
        (["displacement", *SWIM, "--gait", "polygon", "--points", "0,0;1,0"], "--points"),
        (["connection", *SWIM, "--shape", "0.3,-0.5,1"], "--shape"),
        (["connection", *SWIM, "--shape", "0.3,-0.5", "--range", "1,1"], "--range"),
        (["field", *SWIM, "--range", "2,-2"], "--range"),
        (["connection", *SWIM, "--shape", "0,0", "--param", "L=abc"], "parameter L"),
        (["connection", "contact-snake", "--shape", "0,0", "--param", "contact=3"], "contact"),
    ],
)
def test_bad_option_values_are_one_line_naming_the_option(args, needle):
    _refused(args, needle)


def test_a_solver_that_does_not_converge_is_one_line():
    _refused(["gait", *SWIM, "--waypoints", "8", "--max-iterations", "1"], "did not converge")


# --- native output of the solvers -------------------------------------------------------------


class _NoisyMetric:
    """A real metric field (the swimmer's) that also writes to file descriptor 2, as C code does."""

    def __init__(self, connection):
        self.connection = connection
        self.dim = connection.dim

    def metric(self, q):
        os.write(2, b"NATIVE SOLVER NOISE\n")
        return self.connection.metric(q)

    def metric_derivative(self, q):
        return self.connection.metric_derivative(q)


@pytest.fixture(scope="module")
def swimmer():
    return locomotion_model("low-re-swimmer").connection


def test_pacing_keeps_native_output_off_the_terminal_unless_asked(swimmer, capfd, monkeypatch):
    gait = CircleGait([0.0, 0.0], 1.0)
    monkeypatch.delenv("GEOMOTION_SOLVER_LOG", raising=False)
    pace_gait(_NoisyMetric(swimmer), gait, nodes=16, waypoints=8)
    assert "NATIVE SOLVER NOISE" not in capfd.readouterr().err
    monkeypatch.setenv("GEOMOTION_SOLVER_LOG", "1")
    pace_gait(_NoisyMetric(swimmer), gait, nodes=16, waypoints=8)
    assert "NATIVE SOLVER NOISE" in capfd.readouterr().err


class _NoisyConnection:
    """The swimmer's connection, writing to file descriptor 2 whenever it is evaluated."""

    def __init__(self, connection):
        self._c = connection
        for name in ("name", "frame", "kind", "shape_labels", "shape_range", "frame_change", "dim"):
            setattr(self, name, getattr(connection, name))

    def values(self, r):
        os.write(2, b"NATIVE SOLVER NOISE\n")
        return self._c.values(r)

    def metric(self, q):
        return self.values(q).metric

    def metric_derivative(self, q):
        return self.values(q).metric_derivative


def test_the_gait_optimiser_keeps_native_output_off_the_terminal(swimmer, capfd, monkeypatch):
    monkeypatch.delenv("GEOMOTION_SOLVER_LOG", raising=False)
    start = circle_start(-1.0, 8, shape_range=swimmer.shape_range)
    optimize_gait(_NoisyConnection(swimmer), start, max_iterations=2)
    assert "NATIVE SOLVER NOISE" not in capfd.readouterr().err


def test_valid_commands_still_print_the_same_json():
    code, out, err = _run("pacing", *SWIM, *CIRCLE, "--nodes", "24", "--json")
    assert code == 0, err
    doc = json.loads(out)
    assert doc["success"] is True and len(doc["rate"]) == 24
    assert np.all(np.asarray(doc["rate"]) > 0)


def test_a_long_chain_builds_from_a_spec_below_the_ceiling():
    spec = {"locomotor": {"medium": "vacuum"}, "links": [{"length": 1.0, "mass": 1.0}] * 3}
    assert locomotor_from_spec(spec).shape_dim == 2


def test_a_gait_of_a_thousand_radians_is_refused_before_the_reconstruction():
    start = time.perf_counter()
    _refused(["displacement", *SWIM, "--center", "0,0", "--amplitude", "1000"], "within ±20")
    assert time.perf_counter() - start < 10.0  # it took 14 s and 1.4 GB before


def _small_coupled():
    from geomotion.systems.locomotors import build_locomotor

    return build_locomotor("high-re-swimmer-coupled", {"panels": 16.0})


def test_a_damaged_or_unwritable_tabulation_cache_only_costs_time(tmp_path, monkeypatch):
    monkeypatch.setenv("GEOMOTION_CACHE", str(tmp_path / "cache"))
    first = build_connection(_small_coupled(), grid=4)
    (cached,) = (tmp_path / "cache").iterdir()
    cached.write_bytes(cached.read_bytes()[:100])  # truncated, as an interrupted copy leaves it
    again = build_connection(_small_coupled(), grid=4)
    np.testing.assert_array_equal(again.grid_connection, first.grid_connection)
    blocked = tmp_path / "a_file"
    blocked.write_text("")
    monkeypatch.setenv("GEOMOTION_CACHE", str(blocked / "cache"))  # its parent is a file
    third = build_connection(_small_coupled(), grid=4)
    np.testing.assert_array_equal(third.grid_connection, first.grid_connection)
