"""Every --help ends with examples that parse; plan and track write the CSV that costs reads."""

from __future__ import annotations

import json
import shlex

import click
import pytest
from click.testing import CliRunner

from geomotion.cli import main
from geomotion.cli.examples import EXAMPLES

_INPUTS = (".csv", ".toml", ".npz")


def _commands() -> list[str]:
    return main.list_commands(click.Context(main))


def test_every_command_has_examples_at_the_end_of_its_help() -> None:
    assert set(EXAMPLES) == set(_commands())
    for name in _commands():
        text = CliRunner().invoke(main, [name, "--help"]).output
        assert text.rstrip().endswith(EXAMPLES[name][-1]), name
        assert text.index("Options:") < text.index("Examples:"), name


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_every_example_parses_against_its_command(name, tmp_path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.chdir(tmp_path)
    for example in EXAMPLES[name]:
        words = shlex.split(example, comments=True)
        assert words[0] == "geomotion"
        command = main.get_command(click.Context(main), words[1])
        assert command is not None, example
        for word in words[2:]:
            if word.endswith(_INPUTS):
                (tmp_path / word).write_text("")  # an input the example's user would have
        with command.make_context(words[1], words[2:]) as ctx:  # raises on a bad option
            assert ctx.params is not None


def test_plan_and_track_write_the_samples_costs_reads(tmp_path) -> None:  # type: ignore[no-untyped-def]
    run = CliRunner().invoke
    points = ["--start", "0.1,-0.2", "--goal", "-0.1,-0.22"]
    planned = run(main, ["plan", "minitaur", *points, "--out", str(tmp_path / "p.csv"), "--json"])
    assert planned.exit_code == 0, planned.output
    plan = json.loads(planned.output)
    csv = str(tmp_path / "p.csv")
    scored = run(main, ["costs", "minitaur", "--csv", csv, "--at-rest", "--json"])
    costs = json.loads(scored.output)
    assert costs["path_length"] == pytest.approx(plan["path_length"], rel=1e-8)
    assert costs["torque_squared"] == pytest.approx(plan["torque_squared"], rel=1e-2)
    rows = (tmp_path / "p.csv").read_text().splitlines()
    assert rows[0] == "t,q1,q2" and len(rows) == 1 + 401
    tracked = run(main, ["track", "minitaur", *points, "--out", str(tmp_path / "t.csv")])
    assert tracked.exit_code == 0, tracked.output
    assert (tmp_path / "t.csv").read_text().startswith("t,q1,q2\n0.0,")
    refused = run(main, ["plan", "minitaur", *points, "--out", str(tmp_path / "p.txt")])
    assert refused.exit_code == 2 and "--out" in refused.output
