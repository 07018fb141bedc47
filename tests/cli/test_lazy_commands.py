"""Commands load on demand: the group's table matches each command, and help stays light."""

from __future__ import annotations

import subprocess
import sys

import click
from click.testing import CliRunner

from geomotion.cli import COMMANDS, main
from geomotion.cli.errors import command_summary


def test_the_table_names_every_command_with_its_own_summary() -> None:
    ctx = click.Context(main)
    for name, (module, attribute, summary) in COMMANDS.items():
        command = main.get_command(ctx, name)
        assert command is not None and summary == command_summary(command), name
        assert command is getattr(__import__(module, fromlist=[attribute]), attribute)
    assert set(main.list_commands(ctx)) == set(COMMANDS) | {"systems", "report"}


def test_the_command_list_shows_whole_summaries() -> None:
    out = CliRunner().invoke(main, ["--help"]).output
    assert "Post-bounce state of a tethered puck (ch. 5). Angles are typed in degrees." in " ".join(
        out.split()
    )
    for name in COMMANDS:
        assert f"  {name} " in out


def test_geomotion_help_loads_no_chapter_and_no_heavy_library() -> None:
    probe = (
        "import sys\n"
        "from click.testing import CliRunner\n"
        "from geomotion.cli import main\n"
        "CliRunner().invoke(main, ['--help'])\n"
        "heavy = [m for m in ('sympy', 'scipy', 'casadi', 'matplotlib', 'geomotion.locomotion',\n"
        "         'geomotion.planning', 'geomotion.cli.fixed_base') if m in sys.modules]\n"
        "print(heavy)\n"
    )
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_a_planning_submodule_loads_without_the_planners_integrators() -> None:
    probe = (
        "import sys\n"
        "import geomotion.planning.result, geomotion.planning\n"
        "heavy = ('scipy.integrate', 'geomotion.planning.tracking')\n"
        "print([m for m in heavy if m in sys.modules])\n"
        "geomotion.planning.simulate_tracking\n"
        "print('geomotion.planning.tracking' in sys.modules)\n"
    )
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    assert out.stdout.split("\n")[:2] == ["[]", "True"]


def test_the_locomotion_commands_load_no_optimizer_to_start() -> None:
    probe = (
        "import sys\n"
        "import geomotion.cli.locomotion\n"
        "heavy = ('geomotion.locomotion.gait_optimizer', 'geomotion.locomotion.pacing', 'casadi')\n"
        "print([m for m in heavy if m in sys.modules])\n"
    )
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
