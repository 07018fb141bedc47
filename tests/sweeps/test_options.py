"""Hostile options of ``jump-sweep``: one ``error:`` line, never a traceback or noise.

The same checks hold in the library (``run_sweep``, ``run_jump_sweep``, ``parse_range``), so
the Python API gets the same errors.
"""

from __future__ import annotations

import math

import pytest
from click.testing import CliRunner
from tests.sweeps.helpers import noisy_square

import geomotion.jumping as gj
from geomotion.cli import main
from geomotion.errors import InvalidParameterError
from geomotion.sweeps import grid, parse_range, run_sweep

SMALL = ["jump-sweep", "--front-leg-angle", "40:100:2", "--stiffness", "1:10:2"]


def _refused(args):
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 2, (result.exit_code, result.stderr)
    assert result.stdout == ""
    [line] = result.stderr.splitlines()
    assert line.startswith("error: ")
    return line


@pytest.mark.parametrize(
    ("extra", "needle"),
    [
        (["--workers", "0"], "--workers must be a positive integer, got 0"),
        (["--workers", "-1"], "--workers must be a positive integer, got -1"),
        (["--workers", "10000000"], "workers = 10000000 is above the limit"),
        (["--serial", "--connect-timeout", "-1"], "--connect-timeout must be a number of seconds"),
        (["--serial", "--connect-timeout", "nan"], "--connect-timeout must be"),
        (["--serial", "--connect-timeout", "inf"], "--connect-timeout must be"),
        (["--serial", "--connect-timeout", "0"], "--connect-timeout must be"),
        (["--serial", "--scheduler", "10,10"], "give --serial or --scheduler, not both"),
        (["--scheduler", "10,10"], "'10,10' is not a Dask scheduler address"),
        (["--scheduler", "30:120:0"], "is not a Dask scheduler address"),
        (["--scheduler", "foo://host:1"], "unknown protocol 'foo'"),
        (["--scheduler", "tcp://host:99999"], "a port from 1 to 65535"),
        (["--scheduler", "localhost:0"], "a port from 1 to 65535"),
        (["--scheduler", ""], "`executor` (a Dask scheduler address) is empty"),
        (["--serial", "--workers", "2"], "--workers sizes the local pool"),
        (["--serial", "--front-leg-length", "nan"], "--front-leg-length"),
        (["--serial", "--mass", "nan"], "mass"),
        (["--serial", "--segment", "inf"], "rear_lower_length"),
        (["--serial", "--front-leg-angle", "30:120:0"], "--front-leg-angle: N must be at least 1"),
        (["--serial", "--front-leg-angle", "30:120:-4"], "N must be at least 1"),
        (
            ["--serial", "--front-leg-angle", "30:120:99999999999999999999"],
            "--front-leg-angle N = ",
        ),
        (
            ["--serial", "--front-leg-angle", "30:120:1000", "--stiffness", "1:10:1000"],
            "jump sweep points (angles × stiffnesses) = 1000000 is above the limit of 100000",
        ),
        (["--serial", "--front-leg-angle", "nan"], "START and STOP must be finite"),
        (["--serial", "--front-leg-angle", "1e400:2:3"], "START and STOP must be finite"),
        (["--serial", "--front-leg-angle", "-1e308:1e308:3"], "too large to divide"),
        (["--serial", "--front-leg-angle", "40:40:3"], "START equals STOP"),
        (["--serial", "--front-leg-angle", "1,,2"], "must be START:STOP:N or one number"),
        (["--serial", "--front-leg-angle", ""], "must be START:STOP:N or one number"),
        (["--serial", "--front-leg-angle", "1:2"], "must be START:STOP:N or one number"),
        (
            ["--serial", "--stiffness", "1:-10:3"],
            "a log-spaced --stiffness needs START > 0 and STOP > 0",
        ),
        (["--serial", "--front-leg-angle", "0:200:3"], "front_leg_angle"),
    ],
)
def test_jump_sweep_refuses_each_hostile_option_in_one_line(tmp_path, extra, needle):
    line = _refused([*SMALL, *extra, "--out", str(tmp_path / "t.csv")])
    assert needle in line
    assert not (tmp_path / "t.csv").exists()  # refused before the sweep started


def test_a_sweep_prints_no_progress_bar_when_stderr_is_not_a_terminal():
    result = CliRunner().invoke(main, [*SMALL, "--serial"])
    assert result.exit_code == 0 and result.stderr == ""


@pytest.mark.parametrize(
    ("kwargs", "needle"),
    [
        ({"workers": 0}, "`workers` must be a positive integer"),
        ({"workers": True}, "`workers` must be a positive integer"),
        ({"workers": 2.5}, "`workers` must be a positive integer"),
        ({"connect_timeout": math.nan}, "`connect_timeout` must be"),
        ({"connect_timeout": -1.0}, "`connect_timeout` must be"),
        ({"connect_timeout": "10"}, "`connect_timeout` must be"),
        ({"executor": 3}, "`executor` must be 'serial', 'process'"),
        ({"configs": [{"a": 1}, 5]}, "`configs` must be a sequence of mappings"),
        ({"configs": "abc"}, "`configs` must be a sequence of mappings"),
        ({"configs": []}, "at least one configuration"),
        ({"point": None}, "`point` must be a function"),
    ],
)
def test_run_sweep_checks_its_options_before_any_point(kwargs, needle):
    with pytest.raises(InvalidParameterError, match=needle):
        arguments = {"point": noisy_square, "configs": grid(a=[1]), "executor": "serial"}
        run_sweep(progress=False, **{**arguments, **kwargs})


@pytest.mark.parametrize(
    ("alpha", "rho", "needle"),
    [
        ([], [1.0], "`front_leg_angles_deg` must be a non-empty 1-D array"),
        ([40.0, math.nan], [1.0], "`front_leg_angles_deg` must be"),
        ([40.0], [[1.0]], "`stiffness_ratios` must be"),
        ([40.0], ["abc"], "`stiffness_ratios` must be numbers"),
        ([40.0, 200.0], [1.0], "front_leg_angle"),
        ([40.0], [1.0, -2.0], "stiffness_ratio"),
    ],
)
def test_run_jump_sweep_checks_every_value_before_any_point(alpha, rho, needle):
    with pytest.raises(InvalidParameterError, match=needle):
        gj.run_jump_sweep(alpha, rho, executor="serial", progress=False)


def test_the_jump_sweep_ceiling_can_be_raised_and_lowered(monkeypatch):
    monkeypatch.setenv("GEOMOTION_MAX_JUMP_SWEEP_POINTS", "3")
    with pytest.raises(InvalidParameterError, match="= 4 is above the limit of 3"):
        gj.run_jump_sweep([40.0, 50.0], [1.0, 2.0], executor="serial", progress=False)
    monkeypatch.setenv("GEOMOTION_MAX_JUMP_SWEEP_POINTS", "4")
    assert gj.run_jump_sweep([40.0, 50.0], [1.0, 2.0], executor="serial", progress=False).success


def test_parse_range_and_grid_sizes():
    assert parse_range("7", "x").tolist() == [7.0]
    assert parse_range("0:90:4", "x").tolist() == [0.0, 30.0, 60.0, 90.0]
    with pytest.raises(InvalidParameterError, match="x N = 1000001 is above the limit"):
        parse_range("0:1:1000001", "x")
    with pytest.raises(InvalidParameterError, match="sweep grid points = 1000000000000"):
        grid(a=range(10**6), b=range(10**6))
