import json

import numpy as np
import pytest
from click.testing import CliRunner

from geomotion.cli import main


def run(*args):
    return CliRunner().invoke(main, list(args))


def test_systems_json_lists_the_catalogue():
    result = run("systems", "--json")
    assert result.exit_code == 0
    names = {s["name"] for s in json.loads(result.output)["systems"]}
    assert {"point-mass", "sphere", "gimbal", "prismatic-leg", "minitaur", "two-link-arm"} <= names


def test_plan_json_has_the_contract_fields(tmp_path):
    figure = tmp_path / "plan.png"
    result = run(
        "plan",
        "point-mass",
        "--start",
        "0,0",
        "--goal",
        "1,0.5",
        "--duration",
        "1",
        "--knots",
        "11",
        "--cost",
        "geodesic",
        "--plot",
        str(figure),
        "--json",
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    for key in (
        "system",
        "cost",
        "duration",
        "knots",
        "torque_squared",
        "ic_tau",
        "inertial_cost",
        "path_length",
        "max_elevation",
        "t",
        "q",
        "task",
        "tau",
        "solve_time_s",
        "success",
    ):
        assert key in data
    assert data["inertial_cost"] == pytest.approx(12 * 1.25, rel=1e-8)
    assert figure.stat().st_size > 10_000


def test_plan_with_joint_space_vias_params_and_baseline():
    result = run(
        "plan",
        "gimbal",
        "--start-q",
        "-1,0.3",
        "--goal-q",
        "1,0.3",
        "--knots",
        "21",
        "--param",
        "m=2",
        "--baseline",
        "--json",
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert data["parameters"]["m"] == 2.0
    assert data["baseline"]["ratio"] == pytest.approx(1.0, abs=1e-4)
    via = run(
        "plan",
        "prismatic-leg",
        "--start",
        "1,0",
        "--goal",
        "-1,0",
        "--via",
        "0,1",
        "--via-time",
        "0.4",
        "--knots",
        "21",
        "--json",
    )
    assert via.exit_code == 0, via.output
    assert json.loads(via.output)["passage_times"][1] == pytest.approx(0.4)


@pytest.mark.parametrize(
    "args",
    [
        ("plan", "minitaur", "--start", "0.34,-0.24", "--goal", "-0.14,-0.24"),
        ("plan", "point-mass", "--start", "0,0", "--goal", "0,0"),
        ("plan", "point-mass", "--start", "0,0", "--goal", "1,0", "--duration", "-1"),
        ("plan", "point-mass", "--start", "0,0", "--goal", "1,0", "--knots", "2"),
        ("plan", "point-mass", "--start", "0,0", "--goal", "1,x"),
        ("plan", "no-such-robot", "--start", "0,0", "--goal", "1,0"),
        ("plan", "point-mass", "--start", "0,0", "--goal", "1,0", "--param", "m=-1"),
        ("plan", "point-mass", "--start", "0,0", "--goal", "1,0", "--param", "mass=1"),
        (
            "plan",
            "point-mass",
            "--start",
            "0,0",
            "--goal",
            "1,0",
            "--via",
            "0.5,0",
            "--via",
            "0.7,0",
            "--via-time",
            "0.6",
            "--via-time",
            "0.3",
        ),
        ("geodesic", "sphere", "--start-q", "0,1.6", "--goal-q", "1,0"),
    ],
)
def test_bad_input_exits_2_with_one_line(args):
    result = run(*args)
    assert result.exit_code == 2
    lines = [line for line in result.output.strip().splitlines() if line]
    assert len(lines) == 1 and lines[0].startswith("error:")
    assert "Traceback" not in result.output


def test_malformed_toml_is_a_clean_error(tmp_path):
    spec = tmp_path / "bad.toml"
    spec.write_text("[[links]\nlength = 1\n")
    result = run("plan", str(spec), "--start-q", "0,0", "--goal-q", "1,1")
    assert result.exit_code == 2
    assert "malformed TOML" in result.output
    negative = tmp_path / "neg.toml"
    negative.write_text("[[links]]\nlength = -1\nmass = 1\n")
    result = run("plan", str(negative), "--start-q", "0", "--goal-q", "1")
    assert result.exit_code == 2 and "length must be > 0" in result.output


def test_user_chain_from_toml_plans(tmp_path):
    spec = tmp_path / "arm.toml"
    spec.write_text(
        'name = "my-arm"\ntip_mass = 0.5\n'
        "[[links]]\nlength = 0.4\nmass = 1.2\n"
        "[[links]]\nlength = 0.3\nmass = 0.8\ninertia = 0.01\n"
    )
    result = run(
        "plan", str(spec), "--start", "0.5,0.2", "--goal", "0.1,0.5", "--knots", "21", "--json"
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert data["system"] == "my-arm"
    assert np.allclose(data["task"][0], [0.5, 0.2]) and np.allclose(data["task"][-1], [0.1, 0.5])


def test_geodesic_command_conserves_energy():
    result = run("geodesic", "sphere", "--start-q", "0,0.2", "--velocity", "1,0.5", "--json")
    assert result.exit_code == 0, result.output
    assert json.loads(result.output)["energy_drift"] < 1e-8


def test_costs_of_a_csv_trajectory(tmp_path):
    t = np.linspace(0, 1, 41)
    s = 3 * t**2 - 2 * t**3
    rows = np.column_stack([t, s, 0.5 * s])
    csv = tmp_path / "traj.csv"
    np.savetxt(csv, rows, delimiter=",", header="t,x,y")
    result = run("costs", "point-mass", "--csv", str(csv), "--json")
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert data["inertial_cost"] == pytest.approx(12 * 1.25, rel=1e-6)
    assert data["torque_squared"] == pytest.approx(data["ic_tau"], rel=1e-12)


def test_ellipses_and_racetrack_json(tmp_path):
    result = run(
        "ellipses",
        "minitaur",
        "--space",
        "task",
        "--kind",
        "everted",
        "--grid",
        "5",
        "--plot",
        str(tmp_path / "e.png"),
        "--json",
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert len(data["semi_major"]) == len(data["centers"]) > 0
    race = run("racetrack", "--cost", "squared", "--nodes", "120", "--json")
    assert race.exit_code == 0, race.output
    assert json.loads(race.output)["results"][0]["cost"] == "squared"


def test_bounce_json_contract_and_worked_example():
    result = run("bounce", "--tether-angle", "0", "--offset", "-90", "--json")
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    for key in (
        "v_r",
        "v_theta",
        "omega",
        "speed_ratio",
        "deflection_deg",
        "rotational_energy_fraction",
        "kinetic_energy_ratio",
    ):
        assert isinstance(data[key], float)
    assert data["v_r"] == pytest.approx(1 / 3, abs=5e-3)
    assert data["omega"] == pytest.approx(21.16, abs=5e-3)
    damped = json.loads(
        run(
            "bounce", "--tether-angle", "0", "--offset", "-90", "--restitution", "0.66", "--json"
        ).output
    )
    assert damped["omega"] == pytest.approx(17.57, abs=5e-3)


def test_spring_bounce_approaches_the_impulse_model():
    result = run(
        "bounce",
        "--tether-angle",
        "45",
        "--offset",
        "90",
        "--model",
        "spring",
        "--stiffness-ratio",
        "2000",
        "--json",
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert data["deflection_deg"] == pytest.approx(data["impulse_model"]["deflection_deg"], abs=0.2)


def test_bounce_sweep_json():
    result = run("bounce-sweep", "--vary", "inertia-ratio", "--points", "7", "--json")
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert len(data["values"]) == len(data["deflection_deg"]) == 7


@pytest.mark.parametrize(
    "args",
    [
        ("bounce", "--restitution", "1.5"),
        ("bounce", "--mass", "-1"),
        ("bounce", "--radius", "0"),
        ("bounce", "--inertia-ratio", "0"),
        ("bounce", "--shape", "ring", "--inertia-ratio", "0.3"),
        ("bounce", "--tether-angle", "180"),
        ("bounce", "--model", "spring", "--stiffness-ratio", "-3"),
        ("bounce-sweep", "--vary", "offset", "--start", "10", "--stop", "0"),
    ],
)
def test_bad_bounce_input_exits_2(args):
    result = run(*args)
    assert result.exit_code == 2, result.output
    lines = [line for line in result.output.strip().splitlines() if line]
    assert len(lines) == 1 and lines[0].startswith("error:")


def test_bounce_and_sweep_plots(tmp_path):
    one = tmp_path / "bounce.png"
    many = tmp_path / "sweep.png"
    assert run("bounce", "--offset", "60", "--spin", "3", "--plot", str(one)).exit_code == 0
    assert (
        run(
            "bounce-sweep", "--vary", "tether-angle", "--points", "9", "--plot", str(many)
        ).exit_code
        == 0
    )
    assert one.stat().st_size > 10_000 and many.stat().st_size > 10_000


def test_jump_json_contract(tmp_path):
    figure = tmp_path / "jump.png"
    result = run(
        "jump", "--front-leg-angle", "60", "--stiffness", "10", "--plot", str(figure), "--json"
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    for key in (
        "launch_angle_deg",
        "aim_angle_deg",
        "jump_type",
        "takeoff_speed",
        "takeoff_velocity",
        "apex_height",
        "distance",
        "phases",
        "initial_front_reaction",
        "spring_energy",
        "initial_body_position",
        "takeoff_body_position",
        "mass",
        "g",
        "lengths",
    ):
        assert key in data, key
    assert data["jump_type"] == "vaulting"
    assert sum(p["duration"] for p in data["phases"]) == pytest.approx(data["takeoff_time"])
    assert figure.stat().st_size > 10_000


def test_jump_sweep_serial_csv_and_resume(tmp_path):
    out = tmp_path / "sweep.csv"
    args = (
        "jump-sweep",
        "--front-leg-angle",
        "40:110:3",
        "--stiffness",
        "1:100:2",
        "--serial",
        "--no-progress",
        "--out",
        str(out),
        "--json",
    )
    first = run(*args)
    assert first.exit_code == 0, first.output
    rows = json.loads(first.output)["rows"]
    assert len(rows) == 6 and out.exists()
    resumed = run(*args)
    assert resumed.stderr.startswith("resuming: 6 of 6 done")
    again = json.loads(resumed.stdout)["rows"]
    assert [r["launch_angle_deg"] for r in again] == pytest.approx(
        [r["launch_angle_deg"] for r in rows]
    )


@pytest.mark.parametrize(
    "args",
    [
        ("jump", "--stiffness", "-1"),
        ("jump", "--knee-angle", "4"),
        ("jump", "--front-leg-length", "0"),
        ("jump", "--mass", "0"),
        ("jump-sweep", "--front-leg-angle", "1:2", "--serial"),
        (
            "jump-sweep",
            "--front-leg-angle",
            "60:60:1",
            "--stiffness",
            "1:2:1",
            "--scheduler",
            "tcp://127.0.0.1:9",
            "--connect-timeout",
            "2",
        ),
    ],
)
def test_bad_jump_input_exits_2(args):
    result = run(*args)
    assert result.exit_code == 2, result.output
    assert result.output.strip().splitlines()[-1].startswith("error:")
