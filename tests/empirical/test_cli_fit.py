"""geomotion fit, and a saved fit used as a system by the locomotion commands."""

import json

import numpy as np
from click.testing import CliRunner

from geomotion.cli import main


def run(*args):
    return CliRunner().invoke(main, list(args))


def test_fit_the_shipped_synthetic_data_and_use_it_as_a_system(tmp_path):
    saved = tmp_path / "snake.npz"
    png = tmp_path / "fit.png"
    result = run("fit", "--grid", "11", "--out", str(saved), "--plot", str(png), "--json")
    assert result.exit_code == 0, result.output
    summary = json.loads(result.output)
    assert summary["synthetic"] is True and summary["grid"] == [11, 11]
    assert saved.is_file() and png.stat().st_size > 1000
    fitted = json.loads(run("connection", str(saved), "--shape", "1,2", "--json").output)
    truth = json.loads(run("connection", "serpenoid-low-re", "--shape", "1,2", "--json").output)
    np.testing.assert_allclose(fitted["A"], truth["A"], atol=0.1 * np.max(np.abs(truth["A"])))
    moved = run(
        "displacement",
        str(saved),
        "--center",
        "0,0",
        "--amplitude",
        "3",
        "--clockwise",
        "--frame",
        "minimum-perturbation",
        "--json",
    )
    assert moved.exit_code == 0, moved.output
    field = run(
        "field", str(saved), "--kind", "metric", "--grid", "7", "--plot", str(tmp_path / "m.png")
    )
    assert field.exit_code == 0, field.output


def test_bad_fit_input(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("alpha1,alpha2\n0,0\n")
    result = run("fit", "--connection-data", str(bad))
    assert result.exit_code == 2 and result.output.startswith("error:")
    result = run("connection", str(tmp_path / "missing.npz"), "--shape", "0,0")
    assert result.exit_code == 2
