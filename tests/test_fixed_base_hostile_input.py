"""Hostile input to the fixed-base chapter (issue 12): one clear error, never a wrong success.

Sizes are refused up front with the limit and its ``GEOMOTION_MAX_…`` variable; magnitudes
outside their documented ranges are refused at the boundary; degenerate geometry is answered
exactly or refused by the same chart rules everywhere; input files give one line; the solvers'
own output stays off the terminal; the Python front doors name the bad argument.
"""

from __future__ import annotations

import re
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from click.testing import CliRunner

import geomotion as gm
from geomotion.cli import main
from geomotion.costs import read_samples_csv, sampled_trajectory_costs
from geomotion.errors import (
    InvalidParameterError,
    SingularConfigurationError,
    SolverError,
    SpecificationError,
)
from geomotion.mechanics import Body, Link, Mechanism, planar_serial_chain
from geomotion.planning import (
    Racetrack,
    ellipse_grid,
    geodesic,
    pace_racetrack,
    plan,
    plan_and_track,
    simulate_tracking,
)
from geomotion.systems import get_system, load_system_file
from geomotion.trajectory import Trajectory

LEG = {"start": [0.14, -0.24], "goal": [-0.14, -0.24], "knots": 20}
SRC = str(Path(__file__).resolve().parents[1] / "src")


def _one_error_line(args: list[str]) -> str:
    """Run the CLI in-process; assert exit 2, nothing on stdout, one ``error:`` line."""
    result = CliRunner().invoke(main, args)
    lines = [line for line in result.stderr.splitlines() if line]
    assert result.exit_code == 2, (result.exit_code, result.output)
    assert result.stdout == ""
    assert len(lines) == 1 and lines[0].startswith("error: "), lines
    return lines[0]


def _rest_to_rest(n: int = 2, duration: float = 0.42) -> Trajectory:
    t = np.linspace(0.0, duration, 11)
    s = t / duration
    shape = 10 * s**3 - 15 * s**4 + 6 * s**5
    q0, q1 = np.array([-0.3, -1.4]), np.array([0.3, -1.2])
    q = q0 + shape[:, None] * (q1 - q0)
    qd = ((30 * s**2 - 60 * s**3 + 30 * s**4) / duration)[:, None] * (q1 - q0)
    qdd = ((60 * s - 180 * s**2 + 120 * s**3) / duration**2)[:, None] * (q1 - q0)
    return Trajectory(t, q[:, :n], qd[:, :n], qdd[:, :n])


# --- sizes ---------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("call", "variable"),
    [
        (lambda: plan("minitaur", **{**LEG, "knots": 1_000_000}), "GEOMOTION_MAX_KNOTS"),
        (lambda: ellipse_grid("sphere", grid=5000), "GEOMOTION_MAX_GRID"),
        (lambda: ellipse_grid("minitaur", space="task", grid=1000), "GEOMOTION_MAX_TASK_GRID"),
        (lambda: pace_racetrack(nodes=1_000_000), "GEOMOTION_MAX_NODES"),
        (
            lambda: simulate_tracking("minitaur", _rest_to_rest(), commands=10_000_000),
            "GEOMOTION_MAX_COMMANDS",
        ),
        (
            lambda: simulate_tracking("minitaur", _rest_to_rest(), settle_time=1e308),
            "GEOMOTION_MAX_TRACKING_SAMPLES",
        ),
        (
            lambda: planar_serial_chain("long", [Link.uniform(0.01, 0.1)] * 100),
            "GEOMOTION_MAX_CHAIN_LINKS",
        ),
    ],
)
def test_sizes_are_refused_up_front_with_the_limit_and_how_to_raise_it(call, variable):
    started = time.perf_counter()
    with pytest.raises(InvalidParameterError, match=variable) as info:
        call()
    assert "above the limit" in str(info.value)
    assert time.perf_counter() - started < 5.0  # refused before the work, not after it


def test_plan_and_track_checks_the_tracking_settings_before_planning():
    # a 2000-knot plan takes about 10 s: a refusal in well under that comes before the plan
    slow_plan = {**LEG, "knots": 2000}
    for keywords, match in (({"commands": 10_000_000}, "GEOMOTION_MAX_COMMANDS"),
                            ({"kp": -1.0}, "kp")):  # fmt: skip
        started = time.perf_counter()
        with pytest.raises(InvalidParameterError, match=match):
            plan_and_track("minitaur", **keywords, **slow_plan)
        assert time.perf_counter() - started < 2.0


def test_a_size_limit_follows_its_environment_variable(monkeypatch):
    monkeypatch.setenv("GEOMOTION_MAX_KNOTS", "10")
    with pytest.raises(InvalidParameterError, match="limit of 10"):
        plan("minitaur", **LEG)
    monkeypatch.setenv("GEOMOTION_MAX_CHAIN_LINKS", "2")
    with pytest.raises(InvalidParameterError, match="limit of 2"):
        planar_serial_chain("three", [Link.uniform(0.3, 1.0)] * 3)


def test_a_hundred_link_toml_chain_is_refused_before_its_symbolic_build(tmp_path):
    path = tmp_path / "long.toml"
    path.write_text("[[links]]\nlength = 0.01\nmass = 0.1\n" * 100)
    started = time.perf_counter()
    with pytest.raises(SpecificationError, match="GEOMOTION_MAX_CHAIN_LINKS"):
        load_system_file(path)
    assert time.perf_counter() - started < 5.0
    line = _one_error_line(["geodesic", str(path), "--start-q", "0", "--goal-q", "1"])
    assert "links = 100" in line


def test_the_geodesic_integration_has_a_budget(monkeypatch):
    monkeypatch.setenv("GEOMOTION_MAX_GEODESIC_EVALUATIONS", "3000")
    started = time.perf_counter()
    with pytest.raises(InvalidParameterError, match="GEOMOTION_MAX_GEODESIC_EVALUATIONS"):
        geodesic("two-link-arm", [0.0, 0.0], velocity=[1.0, 1.0], duration=1e6)
    assert time.perf_counter() - started < 5.0


# --- magnitudes ----------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: plan("minitaur", **{**LEG, "duration": 1e308}), "duration"),
        (lambda: plan("point-mass", start_q=[0, 0], goal_q=[1e300, 1], knots=20), "goal_q"),
        (lambda: get_system("point-mass", {"m": 1e308}), "parameter m"),
        (lambda: get_system("sphere", {"R": 1e-300}), "parameter R"),
        (lambda: pace_racetrack(Racetrack(1.0, 10.0), lap_time=1e308), "lap_time"),
        (lambda: pace_racetrack(Racetrack(1.0, 10.0), lap_time=1e-320), "lap_time"),
        (lambda: Racetrack(1.0, 1e308), "straight_length"),
        (lambda: Racetrack(1e308, 1.0), "radius"),
        (lambda: Link(1e300, 1.0, 0.5, 0.1), "length"),
        (lambda: Link(1.0, 1e300, 0.5, 0.1), "mass"),
        (lambda: ellipse_grid("point-mass", ranges=[-1e308, 1e308, 0, 1]), "range"),
    ],
)
def test_magnitudes_outside_their_ranges_are_refused_at_the_boundary(call, name):
    with pytest.raises(InvalidParameterError, match=name):
        call()


@pytest.mark.parametrize(
    "args",
    [
        ["racetrack", "--lap-time", "1e308"],
        ["racetrack", "--lap-time", "1e-320"],
        ["racetrack", "--straight", "1e308"],
        ["racetrack", "--radius", "1e308"],
        ["plan", "point-mass", "--start-q", "0,0", "--goal-q", "1e300,1", "--knots", "20"],
        ["plan", "point-mass", "--start", "0,0", "--goal", "1,1", "--param", "m=1e308"],
    ],
)
def test_the_cli_refuses_overflowing_magnitudes_with_one_line(args):
    _one_error_line(args)


# --- degenerate geometry -------------------------------------------------------------------


def test_a_geodesic_from_a_point_to_itself_has_length_zero_exactly():
    result = geodesic("sphere", [0.1, 0.2], goal_q=[0.1, 0.2])
    assert result.path.length == 0.0
    assert result.energy_drift == 0.0
    assert np.all(result.path.qdot == 0.0) and np.all(result.path.q == [0.1, 0.2])
    args = ["geodesic", "sphere", "--start-q", "0.1,0.2", "--goal-q", "0.1,0.2"]
    out = CliRunner().invoke(main, args)
    assert out.exit_code == 0
    assert out.stdout.strip() == "sphere: geodesic length 0, relative energy drift 0.00e+00"


def test_a_nearly_zero_geodesic_agrees_with_the_metric_at_the_point():
    q, dq = np.array([0.1, 0.2]), np.array([3e-7, -4e-7])
    sphere = get_system("sphere")
    expected = float(np.sqrt(dq @ sphere.metric(q) @ dq))
    length = geodesic(sphere, q, goal_q=q + dq).path.length
    assert length == pytest.approx(expected, rel=1e-6)


def test_geodesic_and_plan_refuse_the_same_singular_chart():
    start_beyond_the_pole = [0.1, 2.0]
    with pytest.raises(SingularConfigurationError, match="stay off the poles"):
        plan("sphere", start_q=start_beyond_the_pole, goal_q=[0.1, 0.2], knots=20)
    with pytest.raises(SingularConfigurationError, match="stay off the poles"):
        geodesic("sphere", start_beyond_the_pole, goal_q=[0.1, 0.2])
    # an initial-value geodesic heading north reaches the pole margin and stops there
    with pytest.raises(SingularConfigurationError, match="stay off the poles") as info:
        geodesic("sphere", [0.1, 0.2], velocity=[0.0, 3.0], duration=1.0)
    hit = (np.pi / 2 - 0.05 - 0.2) / 3.0  # latitude grows linearly on a meridian
    assert f"t = {hit:.6g} s" in str(info.value)


def test_an_initial_value_geodesic_inside_the_chart_still_succeeds():
    result = geodesic("sphere", [0.0, 0.2], velocity=[1.0, 0.5], duration=2.0)
    assert result.success and result.energy_drift < 1e-8


# --- input files ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("content", "match"),
    [
        (b"[[links]]\nlength = 1.0\nmass = 1.0\nname = '\xff\xfe'\n", "not UTF-8"),
        (b"this is = not [ toml\n", "malformed TOML"),
        (b"[[links]]\nlength = -1.0\nmass = 1.0\n", "link 1: length must be > 0"),
        (b"[[links]]\nlength = nan\nmass = 1.0\n", "link 1: all entries of `length`"),
        (b"[[links]]\nlength = 1.0\nmass = inf\n", "link 1: all entries of `mass`"),
        (b"[[links]]\nlength = 1.0\nmass = 1.0\n[bounds]\nlower = ['a']\n", "lower"),
    ],
)
def test_bad_toml_files_are_one_specification_error(tmp_path, content, match):
    path = tmp_path / "arm.toml"
    path.write_bytes(content)
    with pytest.raises(SpecificationError, match=match):
        get_system(str(path))
    _one_error_line(["plan", str(path), "--start-q", "0", "--goal-q", "1"])


def test_a_file_that_is_not_toml_is_refused_as_a_system(tmp_path):
    path = tmp_path / "arrays.npz"
    path.write_bytes(b"PK\x03\x04\x93NUMPY\xe3\x00binary")
    line = _one_error_line(["geodesic", str(path), "--start-q", "0,0", "--goal-q", "1,1"])
    assert "UTF-8" in line


CSV_CASES = [
    ("empty.csv", b"", "no samples"),
    ("blanks.csv", b"t,q1,q2\n0,,\n1,2\n", "line 2: field 2 is empty"),
    ("words.csv", b"t,q1,q2\nzero,one,two\n", "line 2: field 1 ('zero') is not a number"),
    ("binary.csv", bytes(range(256)) * 4, "not a UTF-8 text file"),
    ("ragged.csv", b"t,q1,q2\n0,0,0\n1,2\n", "line 3: 2 fields where the rows above have 3"),
    ("nan.csv", b"0,0,0\nnan,1,1\n", "line 2: field 1 ('nan') is not a finite number"),
]


@pytest.mark.parametrize(("name", "content", "match"), CSV_CASES)
def test_bad_csv_files_give_one_line_and_no_numpy_warnings(tmp_path, name, content, match):
    path = tmp_path / name
    path.write_bytes(content)
    with pytest.raises(InvalidParameterError, match=re.escape(match)):
        read_samples_csv(path)
    # a real process with every warning turned into an error: the refusal must still be clean
    proc = subprocess.run(
        [sys.executable, "-W", "error", "-m", "geomotion", "costs", "two-link-arm", "--csv", name],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        env={"PYTHONPATH": SRC, "PATH": "/usr/bin:/bin"},
        timeout=120,
    )
    assert proc.returncode == 2, proc.stderr
    assert proc.stdout == ""
    assert proc.stderr.count("\n") == 1 and proc.stderr.startswith("error: "), proc.stderr
    assert match.split(": ")[-1] in proc.stderr


def test_a_valid_csv_reads_as_before(tmp_path):
    path = tmp_path / "motion.csv"
    rows = "\n".join(f"{t / 10},{0.2 + t / 20},{0.5 - t / 30}  # sample" for t in range(11))
    path.write_text("t,q1,q2\n\n" + rows + "\n")
    table = read_samples_csv(path)
    assert table.shape == (11, 3)
    np.testing.assert_allclose(table[3], [0.3, 0.35, 0.4])
    result = sampled_trajectory_costs("two-link-arm", table)
    assert np.isfinite(result.costs.torque_squared)


# --- solver output and non-finite results ---------------------------------------------------

HALF_PLANE = textwrap.dedent(
    """
    import sympy as sp
    import geomotion as gm
    from geomotion.mechanics import Mechanism

    x, y = sp.symbols("x y", real=True)
    mech = Mechanism(
        name="half-plane", description="metric with an infinite derivative at x = 0",
        coordinates=(x, y), coordinate_names=("x", "y"), coordinate_units=("m", "m"),
        mass_matrix=sp.Matrix([[1, 0], [0, sp.Rational(1, 1000) + 10 * sp.sqrt(x)]]),
    )
    try:
        gm.plan(mech, start_q=[0.0, 0.0], goal_q=[0.0, 1.0], knots=20, cost="torque")
    except gm.SolverError as exc:
        print("refused:", exc)
    """
)


@pytest.mark.parametrize("log", ["", "1"])
def test_casadi_warnings_never_reach_the_terminal_unless_asked(log):
    proc = subprocess.run(
        [sys.executable, "-c", HALF_PLANE],
        capture_output=True,
        text=True,
        env={"PYTHONPATH": SRC, "PATH": "/usr/bin:/bin", "GEOMOTION_SOLVER_LOG": log},
        timeout=300,
    )
    assert proc.stdout.startswith("refused: IPOPT did not solve"), proc.stdout
    if log:
        assert "NaN detected" in proc.stderr  # the solver log, when asked for
    else:
        assert proc.stderr == ""


def _half_plane() -> Mechanism:
    x, y = sp.symbols("x y", real=True)
    return Mechanism(
        name="half-plane",
        description="metric with an infinite derivative at x = 0",
        coordinates=(x, y),
        coordinate_names=("x", "y"),
        coordinate_units=("m", "m"),
        mass_matrix=sp.Matrix([[1, 0], [0, sp.Rational(1, 1000) + 10 * sp.sqrt(x)]]),
    )


def test_a_plan_whose_costs_are_not_finite_is_not_a_success():
    # the joint-spline optimum exists, but its torque costs are infinite on x = 0
    with pytest.raises(SolverError, match="non-finite numbers"):
        plan(_half_plane(), start_q=[0.0, 0.0], goal_q=[0.0, 1.0], knots=20, cost="joint-spline")


# --- option parsing ------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("args", "option"),
    [
        (["plan", "minitaur", "--start", "0.14,-0.24", "--goal", "-0.14,-0.24", "--upper", "10"],
         "upper"),
        (["plan", "minitaur", "--start", "0.14,-0.24", "--goal", "-0.14,-0.24", "--upper",
          "10,10,10"], "upper"),
        (["track", "minitaur", "--start", "0.14,-0.24", "--goal", "-0.14,-0.24", "--knots", "20",
          "--lower", "1"], "lower"),
        (["plan", "minitaur", "--start", "0.14,-0.24", "--goal", "-0.14,-0.24", "--via",
          "0,-0.2", "--via-time", "0.5", "--via-time", "0.6"], "via_times"),
        (["plan", "minitaur", "--start", "0.14,-0.24", "--goal", "-0.14,-0.24", "--via-time",
          "0.5"], "via_times"),
        (["plan", "minitaur", "--start", "0.14,-0.24,1", "--goal", "-0.14,-0.24"], "start"),
        (["geodesic", "two-link-arm", "--start-q", "0,0", "--velocity", "1,1,1"], "velocity"),
    ],
)  # fmt: skip
def test_mismatched_options_are_one_line_naming_the_option(args, option):
    assert option in _one_error_line(args)


# --- the Python API ------------------------------------------------------------------------


def test_a_system_name_is_resolved_where_a_system_is_expected():
    by_name = plan("minitaur", **LEG)
    by_object = plan(get_system("minitaur"), **LEG)
    np.testing.assert_array_equal(by_name.q, by_object.q)
    assert gm.plan("minitaur", **LEG).system.name == "minitaur"
    with pytest.raises(InvalidParameterError, match="`system`"):
        plan(3, **LEG)


@pytest.mark.parametrize(
    ("keywords", "name"),
    [
        ({"knots": None}, "knots"),
        ({"knots": 2.5}, "knots"),
        ({"knots": 2}, "knots"),
        ({"knots": 10**20}, "GEOMOTION_MAX_KNOTS"),
        ({"knots": float("nan")}, "knots"),
        ({"start": ["a", "b"]}, "start"),
        ({"start": {"x": 1}}, "start"),
        ({"duration": "1"}, "duration"),
        ({"via": "0,-0.2"}, "via"),
        ({"lower": "1,2"}, "lower"),
        ({"tol": "tight"}, "tol"),
        ({"jit": "yes"}, "jit"),
    ],
)
def test_wrong_types_name_the_argument(keywords, name):
    with pytest.raises(InvalidParameterError, match=name):
        plan("minitaur", **{**LEG, **keywords})


def test_angles_passed_as_strings_are_refused():
    with pytest.raises(InvalidParameterError, match="start_q.*string"):
        plan("minitaur", start_q="-0.3,-1.4", goal=[-0.14, -0.24], knots=20)
    with pytest.raises(InvalidParameterError, match="start_q"):
        geodesic("sphere", ["0.1", "0.2"], goal_q=[0.3, 0.2])


@pytest.mark.parametrize(
    ("args", "name"),
    [
        ((-1.0, 1.0, 0.5, 0.1), "length"),
        ((float("nan"), 1.0, 0.5, 0.1), "length"),
        (("1", 1.0, 0.5, 0.1), "length"),
        ((1.0, -1.0, 0.5, 0.1), "mass"),
        ((1.0, 1.0, 0.5, -0.1), "inertia"),
        ((1.0, 1.0, float("inf"), 0.1), "com"),
    ],
)
def test_links_with_non_physical_values_are_refused_at_construction(args, name):
    with pytest.raises(InvalidParameterError, match=name):
        Link(*args)


def test_bodies_with_non_physical_values_are_refused_at_construction():
    x = sp.Symbol("x", real=True)
    with pytest.raises(InvalidParameterError, match="mass"):
        Body(-1.0, sp.Matrix([x]))
    with pytest.raises(InvalidParameterError, match="mass"):
        Body(float("nan"), sp.Matrix([x]))
    with pytest.raises(InvalidParameterError, match="position"):
        Body(1.0, "x")
    with pytest.raises(InvalidParameterError, match="angle"):
        Body(1.0, sp.Matrix([x]), inertia=0.1)


@pytest.mark.parametrize(
    ("params", "match"),
    [
        (["m", 2.0], "params"),
        ({"m": "2"}, "parameter m"),
        ({"m": float("nan")}, "parameter m"),
    ],
)
def test_system_parameters_of_the_wrong_type_are_refused(params, match):
    with pytest.raises(InvalidParameterError, match=match):
        get_system("sphere", params)
