"""``bounce-sweep`` computes in memory: its size has a ceiling, its span must be finite."""

from __future__ import annotations

import pytest
from click.testing import CliRunner

from geomotion.cli import main
from geomotion.errors import InvalidParameterError
from geomotion.impact import bounce_scan, make_puck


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
        (
            ["--points", "99999999999999999999"],
            "--points = 99999999999999999999 is above the limit of 100000",
        ),
        (["--points", "100001"], "set GEOMOTION_MAX_BOUNCE_SWEEP_POINTS to raise it"),
        (["--points", "1"], "--points must be at least 2"),
        (["--points", "-3"], "--points must be at least 2"),
        (["--start", "10", "--stop", "10"], "--start must be below --stop"),
        (["--start", "nan"], "--start must be finite"),
        (["--start", "-1e308", "--stop", "1e308"], "too far apart"),
    ],
)
def test_bounce_sweep_refuses_sizes_and_spans_in_one_line(extra, needle):
    assert needle in _refused(["bounce-sweep", "--vary", "offset", *extra])


def test_the_ceiling_can_be_raised(monkeypatch):
    monkeypatch.setenv("GEOMOTION_MAX_BOUNCE_SWEEP_POINTS", "200000")
    scan = bounce_scan("offset", make_puck(), points=100_001)
    assert scan.values.size == 100_001


@pytest.mark.parametrize(
    ("points", "needle"),
    [(True, "whole number"), (2.5, "whole number"), (10**20, "above the limit")],
)
def test_bounce_scan_checks_points(points, needle):
    with pytest.raises(InvalidParameterError, match=needle):
        bounce_scan("offset", make_puck(), points=points)
