"""The jump sweep point: a pure, flat, JSON-safe row of inputs and outputs."""

from __future__ import annotations

import json
import math

import pytest

import geomotion.jumping as gj
from geomotion.errors import InvalidParameterError
from geomotion.sweeps import run_sweep


def test_row_is_flat_json_safe_and_deterministic():
    config = {"front_leg_angle_deg": 45.0, "stiffness_ratio": 20.0}
    row = gj.jump_sweep_point(dict(config), 1)
    assert row == gj.jump_sweep_point(dict(config), 99)
    json.dumps(row, allow_nan=False)
    assert all(isinstance(v, bool | int | float | str) for v in row.values())
    assert row["stiffness_ratio"] == pytest.approx(20.0)
    assert row["front_leg_angle_deg"] == pytest.approx(45.0)
    assert row["jump_type"] == "vaulting" and row["phase_sequence"] == "vaulting>unsupported"
    assert row["hypothetical_phase_sequence"] == "unsupported"
    total = row["vaulting_duration"] + row["unsupported_duration"] + row["pivoting_duration"]
    assert total == pytest.approx(row["takeoff_time"], rel=1e-13)
    for key in ("mass", "gravity", "front_leg_length", "aim_angle_deg", "initial_front_reaction"):
        assert key in row
    jumper = gj.Jumper.from_stiffness_ratio(20.0, front_leg_angle=math.radians(45.0))
    direct = gj.simulate_jump(jumper)
    assert row["launch_angle_deg"] == direct.launch_angle_deg


def test_other_placements_and_options():
    row = gj.jump_sweep_point(
        {"aim_angle_deg": 30.0, "knee_stiffness": 0.5, "hypothetical": False}, 0
    )
    assert row["aim_angle_deg"] == pytest.approx(30.0)
    assert "hypothetical_jump_type" not in row
    alone = gj.jump_sweep_point({"front_leg": False, "front_leg_angle": 1.0}, 0)
    assert alone["phase_sequence"] == "unsupported" and alone["front_leg"] is False


@pytest.mark.parametrize(
    ("config", "needle"),
    [
        ({"alpha": 1.0}, "unknown"),
        ({"front_leg_angle": 1.0, "aim_angle_deg": 20.0}, "at most one"),
        ({"stiffness_ratio": 2.0, "knee_stiffness": 1.0}, "not both"),
        ({"stiffness_ratio": -2.0}, "stiffness_ratio"),
        ({"front_leg_angle_deg": 200.0}, "front_leg_angle"),
        ({"aim_angle_deg": 85.0, "front_leg_length": 0.02}, "cannot reach"),
    ],
)
def test_bad_configs_raise(config, needle):
    with pytest.raises(InvalidParameterError, match=needle):
        gj.jump_sweep_point(config, 0)


def test_runs_under_the_sweep_runner():
    configs = [{"front_leg_angle_deg": a, "stiffness_ratio": 5.0} for a in (40.0, 120.0)]
    rows = run_sweep(gj.jump_sweep_point, configs, executor="serial", progress=False)
    assert [r["phase_sequence"] for r in rows] == ["vaulting>unsupported", "unsupported"]
    assert rows[0]["jump_type"] == "vaulting" and "key" in rows[0]


@pytest.mark.parametrize("alpha", [60.0, 89.0, 91.0, 120.0])
def test_hypothetical_columns_are_the_jump_without_the_front_leg(alpha):
    # An unsupported start reuses the front-leg jump for its hypothetical twin: the columns are
    # still exactly those of a separate simulation without the front leg.
    config = {"stiffness_ratio": 1000.0, "front_leg_angle_deg": alpha}
    row = gj.jump_sweep_point(config, 0)
    alone = gj.jump_sweep_point({**config, "front_leg": False}, 0)
    outputs = [k.removeprefix("hypothetical_") for k in row if k.startswith("hypothetical_")]
    assert outputs and all(row[f"hypothetical_{k}"] == alone[k] for k in outputs)
    assert (row["initial_front_reaction"] > 0.0) == (row["phase_sequence"] != "unsupported")
