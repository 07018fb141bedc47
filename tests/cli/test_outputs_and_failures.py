"""Output paths are checked before the work and written atomically; every failure is one line."""

import os
import warnings

import click
import pytest
from click.testing import CliRunner
from matplotlib.figure import Figure

from geomotion.cli import main
from geomotion.cli.errors import CommandGroup
from geomotion.errors import InvalidParameterError, SolverError
from geomotion.outputs import atomic_write, check_output_path, figure_formats, write_figure

PLAN = ["plan", "minitaur", "--start", "0.14,-0.24", "--goal", "-0.14,-0.24"]


def _run(args):
    result = CliRunner().invoke(main, args)
    return result.exit_code, result.stdout, result.stderr


# --- the path checks --------------------------------------------------------------------------


def test_check_output_path_refuses_each_unwritable_kind(tmp_path):
    a_file = tmp_path / "table.csv"
    a_file.write_text("x\n")
    cases = {
        "": "empty",
        str(tmp_path): "is a folder",
        str(a_file / "x.png"): "is a file, not a folder",
        str(tmp_path / "fig.xyz"): "unknown format",
        str(tmp_path / "fig"): "no suffix",
    }
    for path, reason in cases.items():
        with pytest.raises(InvalidParameterError, match=reason):
            check_output_path(path, "--plot", suffixes=figure_formats())
    deep = tmp_path / "new" / "deeper" / "fig.svg"
    assert check_output_path(deep, "--plot", suffixes=figure_formats()) == deep
    assert not (tmp_path / "new").exists()  # checking creates nothing


def test_check_output_path_refuses_read_only_places(tmp_path, monkeypatch):
    existing = tmp_path / "old.png"
    existing.write_bytes(b"")
    real_access = os.access

    def read_only(path, mode):  # what access(2) answers on a read-only file system
        return False if mode & os.W_OK else real_access(path, mode)

    monkeypatch.setattr(os, "access", read_only)
    with pytest.raises(InvalidParameterError, match="cannot write in folder"):
        check_output_path(tmp_path / "new.png", "--plot")
    with pytest.raises(InvalidParameterError, match="cannot write in folder"):
        check_output_path(existing, "--plot")


def test_atomic_write_leaves_the_old_file_on_failure_and_no_temporary(tmp_path):
    target = tmp_path / "sub" / "fit.json"
    with atomic_write(target) as handle:
        handle.write("first")
    assert target.read_text() == "first"
    with pytest.raises(KeyboardInterrupt), atomic_write(target) as handle:
        handle.write("half of the second")
        raise KeyboardInterrupt
    assert target.read_text() == "first"
    assert sorted(p.name for p in target.parent.iterdir()) == ["fit.json"]


@pytest.mark.parametrize(
    ("suffix", "magic"), [(".png", b"\x89PNG"), (".pdf", b"%PDF"), (".svg", b"<?xml")]
)
def test_write_figure_uses_the_format_its_suffix_names(tmp_path, suffix, magic):
    fig = Figure(figsize=(2, 2))
    fig.add_subplot().plot([0, 1], [0, 1])
    path = write_figure(fig, tmp_path / "a" / f"fig{suffix}")
    assert path.read_bytes().startswith(magic)


# --- the command line -------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("extra", "reason"),
    [
        (["--plot", "out.xyz"], "unknown format"),
        (["--plot", "README.md/x.png"], "is a file, not a folder"),
        (["--plot", "src"], "is a folder"),
    ],
)
def test_a_bad_output_path_is_refused_before_any_work(monkeypatch, extra, reason):
    import geomotion.planning as planning

    def must_not_run(*args, **kwargs):
        raise AssertionError("the plan ran although its output path was bad")

    monkeypatch.setattr(planning, "plan", must_not_run)
    code, out, err = _run(PLAN + extra)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith("error: --plot") and reason in err


def test_fit_out_and_report_out_are_checked_too(tmp_path):
    code, _, err = _run(["fit", "--out", str(tmp_path / "fit.txt")])
    assert code == 2 and "unknown format" in err and err.count("\n") == 1
    (tmp_path / "report").write_text("")
    code, _, err = _run(["report", "--out", str(tmp_path / "report")])
    assert code == 2 and "is a file, not a folder" in err


def test_usage_errors_are_one_line():
    code, out, err = _run(["plan", "minitaur", "--knots", "abc"])
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith("error: ") and "--knots" in err
    code, _, err = _run(["plan"])
    assert code == 2 and err.count("\n") == 1 and "SYSTEM" in err
    code, _, err = _run(["no-such-command"])
    assert code == 2 and err.count("\n") == 1


def _group_with(behaviour):
    @click.group(cls=CommandGroup)
    def cli():
        pass

    @cli.command()
    def run():
        behaviour()

    return cli


@pytest.mark.parametrize(
    ("exc", "code", "text"),
    [
        (SolverError("IPOPT: Maximum_Iterations_Exceeded"), 2, "Maximum_Iterations"),
        (MemoryError(), 2, "out of memory"),
        (OverflowError("math range error"), 2, "numerical overflow"),
        (KeyboardInterrupt(), 130, "interrupted"),
        (PermissionError(13, "Permission denied", "/x/out.csv"), 2, "Permission denied: /x/out"),
        (RuntimeError("a bug"), 1, "internal error, please report it: RuntimeError: a bug"),
    ],
)
def test_every_failure_is_one_line_with_its_status(monkeypatch, exc, code, text):
    monkeypatch.delenv("GEOMOTION_DEBUG", raising=False)

    def fail():
        warnings.warn("noise before the failure", UserWarning, stacklevel=1)
        raise exc

    result = CliRunner().invoke(_group_with(fail), ["run"])
    assert result.exit_code == code
    # (Ctrl-C: click first closes the terminal's ^C echo with a newline)
    lines = result.stderr.strip("\n").split("\n")
    assert len(lines) == 1 and lines[0].startswith("error: ")
    assert text in result.stderr and "noise" not in result.stderr


def test_debug_variable_shows_the_traceback_of_a_bug(monkeypatch):
    monkeypatch.setenv("GEOMOTION_DEBUG", "1")

    def fail():
        raise RuntimeError("a bug")

    result = CliRunner().invoke(_group_with(fail), ["run"])
    assert isinstance(result.exception, RuntimeError)


def test_warnings_of_a_successful_run_are_one_line_each():
    def succeed():
        for _ in range(3):
            warnings.warn("the same\nwarning", UserWarning, stacklevel=1)
        click.echo("done")

    result = CliRunner().invoke(_group_with(succeed), ["run"])
    assert result.exit_code == 0 and result.stdout == "done\n"
    assert result.stderr == "warning: UserWarning: the same warning\n"


def test_a_figure_that_cannot_be_written_still_lets_the_result_through(monkeypatch, tmp_path):
    import geomotion.outputs as outputs

    def disk_full(*args, **kwargs):
        raise OSError(28, "No space left on device", str(tmp_path / "fig.png"))

    monkeypatch.setattr(outputs, "write_figure", disk_full)
    code, out, err = _run(
        [
            "bounce",
            "--tether-angle",
            "0",
            "--offset",
            "-90",
            "--json",
            "--plot",
            str(tmp_path / "fig.png"),
        ]
    )
    assert code == 2 and '"v_r"' in out  # the result was printed first
    assert err.strip().startswith("error: No space left on device")
    assert err.count("\n") == 1


def test_atomic_write_gives_new_files_the_usual_permissions_and_keeps_existing_ones(tmp_path):
    umask = os.umask(0o022)
    try:
        with atomic_write(tmp_path / "new.csv") as handle:
            handle.write("x\n")
        assert (tmp_path / "new.csv").stat().st_mode & 0o777 == 0o644
        (tmp_path / "new.csv").chmod(0o640)
        with atomic_write(tmp_path / "new.csv") as handle:
            handle.write("y\n")
        assert (tmp_path / "new.csv").stat().st_mode & 0o777 == 0o640
    finally:
        os.umask(umask)


def test_a_folder_that_only_claims_to_be_writable_is_refused():
    # root's os.access says /proc is writable; creating a file there fails
    if not os.access("/proc", os.W_OK):
        pytest.skip("needs a folder that os.access calls writable but is not")
    with pytest.raises(InvalidParameterError, match="cannot write in folder /proc"):
        check_output_path("/proc/geomotion-x.png", "--plot", suffixes=figure_formats())
