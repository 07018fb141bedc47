"""Library messages name the option the user typed, not the Python argument (issue 12)."""

from __future__ import annotations

import click
from click.testing import CliRunner

from geomotion.cli import main
from geomotion.cli.errors import in_option_names


def test_a_python_argument_name_becomes_the_option_of_the_running_command() -> None:
    command = click.Command("c", params=[click.Option(["--upper"]), click.Option(["--via-time"])])
    message = "`upper` needs 2 joint bounds; `via_time` too; `unknown` stays"
    assert in_option_names(message, command) == (
        "--upper needs 2 joint bounds; --via-time too; `unknown` stays"
    )
    assert in_option_names(message, None) == message


def test_plan_names_the_option_in_its_error_line() -> None:
    args = ["plan", "minitaur", "--start", "0.1,0.15", "--goal", "-0.1,0.2", "--upper", "10"]
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 2
    assert result.output.strip().splitlines() == [
        "error: --upper needs 2 joint bounds (one per coordinate), got 1"
    ]
