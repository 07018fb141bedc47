"""The chapter-6 front doors satisfy the result protocol, and the CLI prints their documents."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from click.testing import CliRunner

import geomotion.jumping as gj
from geomotion.cli import main
from geomotion.errors import InvalidParameterError
from geomotion.results import Result
from geomotion.sweeps import parse_range

#: Keys of ``geomotion jump --json``, in order (the JSON contract).
JUMP_KEYS = [
    "jumper",
    "front_leg",
    "success",
    "message",
    "jump_type",
    "initial_front_reaction",
    "aim_angle",
    "launch_angle",
    "takeoff_time",
    "takeoff_speed",
    "takeoff_velocity",
    "takeoff_body_position",
    "initial_body_position",
    "front_foot_position",
    "apex_height",
    "apex_position",
    "distance",
    "landing_position",
    "flight_time",
    "spring_energy",
    "takeoff_kinetic_energy",
    "launch_angle_deg",
    "aim_angle_deg",
    "phases",
    "mass",
    "g",
    "lengths",
]


def _run(*args: str) -> str:
    result = CliRunner().invoke(main, list(args))
    assert result.exit_code == 0, result.output
    return result.output


@pytest.fixture(scope="module")
def report() -> gj.JumpReport:
    jumper = gj.Jumper.from_options(front_leg_angle_deg=60.0, stiffness_ratio=10.0)
    return gj.jump_report(jumper)


@pytest.fixture(scope="module")
def sweep() -> gj.JumpSweepResult:
    return gj.run_jump_sweep(
        parse_range("40:110:3", "a"),
        parse_range("1:100:2", "r", log=True),
        executor="serial",
        progress=False,
    )


def test_every_front_door_satisfies_the_protocol(report, sweep) -> None:
    result = report.result
    for obj in (report, result, result.phases[0], result.trajectory, sweep):
        assert isinstance(obj, Result), type(obj).__name__
        assert isinstance(obj.success, bool) and isinstance(obj.message, str) and obj.message
        json.dumps(obj.to_dict(), allow_nan=False)
        assert obj.summary() and not obj.summary().endswith("\n")
    assert result.phases[0].success and result.phases[0].exit_event == "front_liftoff"
    assert report.success and sweep.success


def test_jump_report_is_the_cli_document(report) -> None:
    doc = report.to_dict()
    assert list(doc) == [*JUMP_KEYS, "vaulting_boundary", "vaulting_boundary_deg"]
    assert [list(p) for p in doc["phases"]] == [["name", "duration"]] * len(report.result.phases)
    assert doc["lengths"] == {"L1": 0.0825, "L2": 0.0825, "L3": 0.165}
    out = _run("jump", "--front-leg-angle", "60", "--stiffness", "10", "--json")
    assert out == json.dumps(doc, allow_nan=False) + "\n"
    assert _run("jump", "--front-leg-angle", "60", "--stiffness", "10") == report.summary() + "\n"


def test_result_document_keeps_its_own_order(report) -> None:
    result = report.result
    doc = result.to_dict()
    assert list(doc)[: len(JUMP_KEYS) - 3] == JUMP_KEYS[:-3]
    assert list(doc)[-1] == "trajectory" and list(doc["trajectory"])[-1] == "phase"
    assert doc["phases"][0] == {
        "name": "vaulting",
        "start": 0.0,
        "end": result.phases[0].end,
        "duration": result.phases[0].duration,
        "exit_event": "front_liftoff",
        "exit_residual": result.phases[0].exit_residual,
    }
    head, phases = result.summary().splitlines()
    assert head.startswith("vaulting jump: launch 57.20° (aim 42.24°)")
    assert phases.startswith("  phases: vaulting ")


def test_from_options_is_the_cli_jumper() -> None:
    jumper = gj.Jumper.from_options(
        front_leg_angle_deg=75.0,
        stiffness_ratio=3.0,
        front_leg_length=0.2,
        knee_angle=2.0,
        mass=0.2,
        segment_length=0.09,
    )
    assert jumper == gj.Jumper.from_stiffness_ratio(
        3.0,
        front_leg_angle=math.radians(75.0),
        front_leg_length=0.2,
        knee_angle=2.0,
        mass=0.2,
        rear_lower_length=0.09,
        rear_upper_length=0.09,
    )
    assert gj.Jumper.from_options().stiffness_ratio == pytest.approx(gj.DEFAULT_STIFFNESS_RATIO)
    with pytest.raises(InvalidParameterError, match="stiffness_ratio"):
        gj.Jumper.from_options(stiffness_ratio=-1.0)


def test_sweep_result_is_the_cli_document(sweep, tmp_path) -> None:
    doc = sweep.to_dict()
    assert list(doc) == ["front_leg_angle_deg", "stiffness_ratio", "rows"]
    assert doc["stiffness_ratio"] == pytest.approx([1.0, 100.0])
    args = ("jump-sweep", "--front-leg-angle", "40:110:3", "--stiffness", "1:100:2")
    out = _run(*args, "--serial", "--no-progress", "--json")
    assert json.loads(out) == doc
    assert _run(*args, "--serial", "--no-progress") == sweep.summary() + "\n"
    types = sweep.jump_types()
    assert len(types) == 2 and all(len(row) == 3 for row in types)
    gap = sweep.launch_minus_aim_deg()
    assert gap.shape == (2, 3)
    row = sweep.rows[4]
    assert gap[1, 1] == pytest.approx(row["launch_angle_deg"] - row["aim_angle_deg"])
    table = tmp_path / "t.csv"
    written = gj.run_jump_sweep([60.0], [5.0], executor="serial", progress=False, out=table)
    assert written.summary().splitlines()[-1] == f"table written to {table}"


def test_log_spaced_ranges() -> None:
    assert parse_range("1:100:3", "x", log=True) == pytest.approx([1.0, 10.0, 100.0])
    assert np.array_equal(parse_range("1:100:3", "x"), [1.0, 50.5, 100.0])
    assert parse_range("0:1:1", "x", log=True).tolist() == [0.0]
    with pytest.raises(InvalidParameterError, match="a log-spaced --stiffness needs START > 0"):
        parse_range("0:1:3", "--stiffness", log=True)


@pytest.mark.parametrize(("alpha1_deg", "vaults"), [(60.0, True), (120.0, False)])
def test_start_regime_bundles_the_initial_reaction_test(alpha1_deg, vaults) -> None:
    jumper = gj.Jumper.from_stiffness_ratio(10.0, front_leg_angle=math.radians(alpha1_deg))
    regime = gj.start_regime(jumper)
    assert isinstance(regime, Result) and regime.success
    assert regime.starts_with_vault is vaults is gj.starts_with_vault(jumper)
    assert regime.initial_front_reaction == gj.initial_front_reaction(jumper)
    assert regime.vaulting_boundary == gj.vaulting_boundary(jumper)
    doc = regime.to_dict()
    json.dumps(doc, allow_nan=False)
    assert doc["front_leg_angle_deg"] == pytest.approx(alpha1_deg)
    assert regime.summary().startswith("vaulting start" if vaults else "unsupported start")
