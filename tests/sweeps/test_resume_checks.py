"""What a re-run does with the table it finds: resume, extend, or refuse naming the row.

A damaged table (truncated, extra or missing fields, no header, binary bytes, a value a jump
sweep cannot write) and a table of another grid are refused with one line, before any point is
computed, and left exactly as they were.
"""

from __future__ import annotations

import re

import pytest
from click.testing import CliRunner
from tests.sweeps.helpers import noisy_square

import geomotion.jumping as gj
from geomotion.cli import main
from geomotion.errors import InvalidParameterError
from geomotion.sweeps import grid, read_table, run_sweep

ALPHA, RHO = [40.0, 70.0], [1.0, 10.0]
ARGS = ["jump-sweep", "--front-leg-angle", "40:70:2", "--stiffness", "1:10:2", "--serial"]


@pytest.fixture(scope="module")
def good(tmp_path_factory):
    """A finished 2 × 2 jump sweep's table."""
    table = tmp_path_factory.mktemp("good") / "sweep.csv"
    gj.run_jump_sweep(ALPHA, RHO, executor="serial", progress=False, out=table)
    return table.read_bytes()


def _lines(data):
    return data.split(b"\r\n")


def _join(lines):
    return b"\r\n".join(lines)


def _cell(data, row, column, value):
    lines = _lines(data)
    header = lines[0].split(b",")
    cells = lines[row - 1].split(b",")
    cells[header.index(column)] = value
    lines[row - 1] = b",".join(cells)
    return _join(lines)


def _replace_row(data, row, new):
    lines = _lines(data)
    lines[row - 1] = new(lines[row - 1])
    return _join(lines)


DAMAGE = {
    "truncated last row": (lambda d: d[:-20], r"row 5: truncated"),
    "extra fields": (
        lambda d: _replace_row(d, 3, lambda r: r + b",1"),
        r"row 3: 52 fields, the header has 51 \(extra",
    ),
    "missing fields": (
        lambda d: _replace_row(d, 4, lambda r: r.rsplit(b",", 1)[0]),
        r"row 4: 50 fields.*missing",
    ),
    "missing header": (lambda d: _join(_lines(d)[1:]), r"row 1: no header"),
    "binary bytes": (
        lambda d: _replace_row(d, 4, lambda r: r[:30] + b"\xff\xfe" + r[30:]),
        r"row 4: binary data \(byte 0xff\)",
    ),
    "a NUL byte": (
        lambda d: _replace_row(d, 2, lambda r: r[:9] + b"\x00" + r[9:]),
        r"row 2: binary data \(byte 0x00\)",
    ),
    "an empty line": (
        lambda d: _join([*_lines(d)[:3], b"", *_lines(d)[3:]]),
        r"row 4: an empty line",
    ),
    "malformed CSV": (
        lambda d: _replace_row(d, 3, lambda r: r + b',"open'),
        r"row 3: malformed CSV",
    ),
    "unknown jump type": (
        lambda d: _cell(d, 2, b"jump_type", b"flying"),
        r"row 2: unknown jump type 'flying' in jump_type",
    ),
    "abc for a number": (
        lambda d: _cell(d, 3, b"takeoff_speed", b"abc"),
        r"row 3: takeoff_speed must be a finite number, got 'abc'",
    ),
    "nan for a number": (
        lambda d: _cell(d, 5, b"hypothetical_distance", b"nan"),
        r"row 5: hypothetical_distance must be a finite number",
    ),
    "a flag that is not": (
        lambda d: _cell(d, 4, b"success", b"maybe"),
        r"row 4: success must be True or False",
    ),
    "an unknown phase": (
        lambda d: _cell(d, 2, b"phase_sequence", b"vaulting>hovering"),
        r"row 2: phase_sequence 'vaulting>hovering' is not a sequence",
    ),
    "edited input": (
        lambda d: _cell(d, 3, b"stiffness_ratio", b"3.5"),
        r"row 3: stiffness_ratio = '3.5' is not the value of its key's point",
    ),
    "a bad key": (lambda d: _cell(d, 2, b"key", b"zzz"), r"row 2: key 'zzz' is not a point key"),
    "a bad seed": (lambda d: _cell(d, 2, b"seed", b"-4"), r"row 2: seed '-4' is not an integer"),
    "a repeated row": (
        lambda d: _join([*_lines(d)[:-1], _lines(d)[2], b""]),
        r"row 6: repeats the point of row 3",
    ),
    "another table's columns": (
        lambda d: d.replace(b",apex_height,", b",apex,", 1),
        r"row 2: not a jump sweep table: no column 'apex_height'",
    ),
}


@pytest.mark.parametrize("damage", list(DAMAGE), ids=list(DAMAGE))
def test_a_damaged_table_is_refused_naming_the_row_and_left_as_it_was(tmp_path, good, damage):
    mutate, message = DAMAGE[damage]
    table = tmp_path / "sweep.csv"
    table.write_bytes(mutate(good))
    before = table.read_bytes()
    with pytest.raises(InvalidParameterError, match=message) as caught:
        gj.run_jump_sweep(ALPHA, RHO, executor="serial", progress=False, out=table)
    assert str(caught.value).startswith(f"{table}, row ")
    assert "a damaged table is not reused" in str(caught.value)
    assert table.read_bytes() == before
    assert not (tmp_path / "sweep.csv.lock").exists()
    result = CliRunner().invoke(main, [*ARGS, "--out", str(table)])
    assert result.exit_code == 2 and result.stdout == ""
    [line] = result.stderr.splitlines()
    assert re.match(rf"error: {re.escape(str(table))}, row \d+: ", line)
    assert table.read_bytes() == before


def test_the_jump_row_check_knows_every_column_the_point_writes():
    row = gj.jump_sweep_point({"front_leg_angle_deg": 60.0, "stiffness_ratio": 5.0}, 0)
    gj.check_jump_row({"key": "0" * 16, "seed": 1, **row})
    with pytest.raises(InvalidParameterError, match="unknown column 'extra'"):
        gj.check_jump_row({**row, "extra": 1.0})


def test_an_empty_table_is_a_sweep_with_nothing_done(tmp_path, good):
    table = tmp_path / "sweep.csv"
    table.write_bytes(b"")
    gj.run_jump_sweep(ALPHA, RHO, executor="serial", progress=False, out=table)
    assert table.read_bytes() == good


def test_another_grid_is_refused_in_one_line_and_a_wider_grid_resumes(tmp_path, good):
    table = tmp_path / "sweep.csv"
    table.write_bytes(good)
    other = ["jump-sweep", "--front-leg-angle", "40:100:2", "--stiffness", "1:10:2", "--serial"]
    result = CliRunner().invoke(main, [*other, "--out", str(table)])
    assert result.exit_code == 2
    assert result.stderr.splitlines() == [
        f"error: {table} holds 2 point(s) that are not in this sweep (the first at row 3): it "
        "was written for another grid or other parameters; refusing rather than dropping its "
        "rows (write to another file, or sweep a grid that contains them)"
    ]
    assert table.read_bytes() == good
    other_mass = CliRunner().invoke(main, [*ARGS, "--mass", "0.2", "--out", str(table)])
    assert (
        other_mass.exit_code == 2 and "4 point(s) that are not in this sweep" in other_mass.stderr
    )
    wider = ["jump-sweep", "--front-leg-angle", "10:70:3", "--stiffness", "1:10:2", "--serial"]
    result = CliRunner().invoke(main, [*wider, "--out", str(table), "--json"])
    assert result.exit_code == 0
    assert result.stderr == f"resuming: 4 of 6 done in {table}\n"
    fresh = gj.run_jump_sweep([10.0, 40.0, 70.0], RHO, executor="serial", progress=False)
    assert [r["jump_type"] for r in read_table(table)] == [r["jump_type"] for r in fresh.rows]


def test_an_output_that_cannot_be_written_is_refused_before_any_point(tmp_path):
    calls = []

    def counting(config, seed):
        calls.append(config)
        return noisy_square(config, seed)

    a_file = tmp_path / "a_file"
    a_file.write_text("")
    for out, reason in [(a_file / "x.csv", "is a file, not a folder"), (tmp_path, "is a folder")]:
        with pytest.raises(InvalidParameterError, match=reason):
            run_sweep(counting, grid(a=[1, 2]), executor="serial", progress=False, out=out)
        with pytest.raises(InvalidParameterError, match=reason):
            gj.run_jump_sweep(ALPHA, RHO, executor="serial", progress=False, out=out)
    with pytest.raises(InvalidParameterError, match="`out` must be a file path"):
        run_sweep(counting, grid(a=[1]), executor="serial", progress=False, out=3)
    assert calls == []


def test_a_table_needs_distinct_points(tmp_path):
    with pytest.raises(InvalidParameterError, match="configurations 1 and 3 are the same point"):
        run_sweep(noisy_square, [{"a": 1}, {"a": 2}, {"a": 1}], executor="serial",
                  progress=False, out=tmp_path / "t.csv")  # fmt: skip
    rows = run_sweep(noisy_square, [{"a": 1}, {"a": 1}], executor="serial", progress=False)
    assert len(rows) == 2  # without a table, repeated points are simply repeated
