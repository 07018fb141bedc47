"""Hostile input to the empirical fit (issue 12): coverage, non-finite models, files, sizes, types.

A fit box the data do not cover is refused (it used to give NaN residuals and a NaN model that
then loaded as a system); a model with a non-finite number is never written nor loaded; a
damaged fit or sample file is one error line; ``--out`` is written atomically, and a fit that
cannot be written is still printed.
"""

import dataclasses
import json
import math
import warnings

import numpy as np
import pytest
from click.testing import CliRunner

from geomotion.cli import main
from geomotion.empirical import (
    EmpiricalFit,
    fit_dataset,
    fit_from_csv,
    fit_samples,
    read_connection_csv,
    shipped_dataset,
)
from geomotion.errors import InvalidParameterError, SpecificationError


def _run(*args):
    result = CliRunner().invoke(main, list(args))
    return result.exit_code, result.stdout, result.stderr


def _one_error_line(code, out, err):
    lines = err.strip().splitlines()
    return code == 2 and out == "" and len(lines) == 1 and lines[0].startswith("error: ")


@pytest.fixture(scope="module")
def samples():
    return read_connection_csv(shipped_dataset("connection"))


@pytest.fixture(scope="module")
def small_fit(samples):
    return fit_samples(samples, grid=5)


# --- coverage -------------------------------------------------------------------------------


def test_a_range_outside_the_data_is_refused_and_nothing_is_written(tmp_path):
    out = tmp_path / "nan.npz"
    code, stdout, stderr = _run("fit", "--range", "100,200", "--out", str(out), "--json")
    assert _one_error_line(code, stdout, stderr), stderr
    assert "inside the fit box" in stderr and "[-6, 6]" in stderr
    assert not out.exists()


@pytest.mark.parametrize("span", [(-6.0, 30.0), (-40.0, 6.0), (5.9, 60.0)])
def test_a_box_reaching_far_beyond_the_data_is_refused(samples, span):
    with pytest.raises(InvalidParameterError, match="do not cover the fit box"):
        fit_samples(samples, grid=7, shape_range=span)


def test_a_box_slightly_beyond_the_data_still_fits_finitely(samples):
    fit = fit_samples(samples, grid=5, shape_range=(-7.0, 7.0))
    assert fit.non_finite() == []
    assert all(math.isfinite(v) for v in fit.connection_residual_rms)


# --- non-finite models are neither written nor loaded ----------------------------------------


def test_a_model_with_a_nan_is_not_saved(small_fit, tmp_path):
    broken = dataclasses.replace(small_fit, connection_residual_rms=(math.nan, 0.0, 0.0))
    for name in ("nan.npz", "nan.json"):
        with pytest.raises(InvalidParameterError, match="connection_residual_rms"):
            broken.save(tmp_path / name)
    assert list(tmp_path.iterdir()) == []


def test_a_saved_model_with_a_nan_is_not_loaded(small_fit, tmp_path):
    doc = small_fit.to_dict()
    doc["connection"][0][0][0][0] = math.nan
    path = tmp_path / "nan.json"
    path.write_text(json.dumps(doc))  # what an old version (or a hand edit) could leave
    with pytest.raises(SpecificationError, match="non-finite"):
        EmpiricalFit.load(path)
    code, stdout, stderr = _run("connection", str(path), "--shape", "0,0")
    assert _one_error_line(code, stdout, stderr), stderr


# --- damaged fit files -------------------------------------------------------------------------


def test_damaged_fit_files_are_one_line(small_fit, tmp_path):
    good = small_fit.save(tmp_path / "good.npz")
    cases = {
        "empty.npz": b"",
        "notzip.npz": b"PK\x03\x04 not really a zip archive",
        "truncated.npz": good.read_bytes()[: good.stat().st_size // 2],
        "latin1.json": '{"format": "é"}'.encode("latin-1"),
        "list.json": b"[1, 2, 3]",
    }
    for name, content in cases.items():
        path = tmp_path / name
        path.write_bytes(content)
        with pytest.raises(SpecificationError, match=name):
            EmpiricalFit.load(path)
        code, stdout, stderr = _run("field", str(path), "--grid", "5")
        assert _one_error_line(code, stdout, stderr), (name, stderr)


def test_a_fit_whose_arrays_do_not_match_its_grid_is_refused(small_fit, tmp_path):
    doc = small_fit.to_dict()
    doc["metric"] = doc["metric"][:-1]
    path = tmp_path / "short.json"
    path.write_text(json.dumps(doc))
    with pytest.raises(SpecificationError, match="malformed"):
        EmpiricalFit.load(path)


# --- sizes -------------------------------------------------------------------------------------


def test_a_huge_grid_is_refused_before_any_work():
    code, stdout, stderr = _run("fit", "--grid", "5000")
    assert _one_error_line(code, stdout, stderr), stderr
    assert "GEOMOTION_MAX_FIT_NODES" in stderr


def test_the_work_ceiling_names_its_variable_and_can_be_changed(samples, monkeypatch):
    monkeypatch.setenv("GEOMOTION_MAX_FIT_WORK", "1000")
    with pytest.raises(InvalidParameterError, match="GEOMOTION_MAX_FIT_WORK"):
        fit_samples(samples, grid=5)
    monkeypatch.setenv("GEOMOTION_MAX_FIT_WORK", str(25 * len(samples)))
    assert fit_samples(samples, grid=5).non_finite() == []


# --- sample files ------------------------------------------------------------------------------

HEADER = "alpha1,alpha2,dalpha1,dalpha2,xi_x,xi_y,xi_theta\n"


@pytest.mark.parametrize(
    ("content", "needle"),
    [
        (HEADER + "0,0,1,0,0,0,\x00\n", "line 2"),
        (HEADER + '"' + "9" * 200_000 + '",0,1,0,0,0,0\n', "line 2"),
        ("alpha1,alpha99999999,dalpha1\n1,2,3\n", "GEOMOTION_MAX_FIT_DIM"),
        (HEADER + "0,0,1,0,0,0,one\n", "not a number"),
        (HEADER + "0,0,1,0,0,0,nan\n", "not finite"),
        (HEADER + "\n\n", "no samples"),
    ],
)
def test_bad_sample_files_are_one_line_without_warnings(tmp_path, content, needle):
    path = tmp_path / "samples.csv"
    path.write_text(content)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(InvalidParameterError, match=needle):
            fit_from_csv(path)
    code, stdout, stderr = _run("fit", "--connection-data", str(path))
    assert _one_error_line(code, stdout, stderr), stderr


# --- writing ------------------------------------------------------------------------------------


def test_fit_out_is_atomic_and_a_failed_write_still_prints_the_fit(tmp_path, monkeypatch):
    target = tmp_path / "fit.npz"
    target.write_bytes(b"the previous fit")

    def disk_full(*args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(np, "savez_compressed", disk_full)
    code, stdout, stderr = _run("fit", "--grid", "5", "--out", str(target), "--json")
    assert code == 2
    doc = json.loads(stdout)
    assert doc["saved"] is None and "No space left" in doc["save_error"]
    assert doc["grid"] == [5, 5]
    assert stderr.strip().startswith("error: the fit was computed but not written")
    assert target.read_bytes() == b"the previous fit"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fit.npz"]


def test_fit_out_creates_missing_folders(tmp_path):
    target = tmp_path / "new" / "deeper" / "fit.json"
    code, stdout, stderr = _run("fit", "--grid", "5", "--out", str(target))
    assert code == 0, stderr
    assert EmpiricalFit.load(target).non_finite() == []


# --- the Python API ----------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("call", "needle"),
    [
        (lambda s: fit_samples("conn.csv"), "`connection` must be a ConnectionSamples"),
        (lambda s: fit_samples(s, power=s), "`power` must be a PowerSamples"),
        (lambda s: fit_samples(s, grid="15"), "`grid` must be an integer"),
        (lambda s: fit_samples(s, grid=None), "`grid` must be an integer"),
        (lambda s: fit_samples(s, grid=7.5), "`grid` must be an integer"),
        (lambda s: fit_samples(s, shape_range="-1,1"), "`shape_range` must be numbers"),
        (lambda s: fit_samples(s, shape_range=("a", "b")), "`shape_range` must be real"),
        (lambda s: fit_samples(s, bandwidth="wide"), "`bandwidth` must be numbers"),
        (lambda s: fit_samples(s, degree=True), "`degree` must be an integer"),
        (lambda s: fit_samples(s, spd_floor=None), "`spd_floor` must be a number"),
        (lambda s: fit_from_csv(123), "`connection_csv` must be a file name"),
        (lambda s: fit_from_csv(None), "`connection_csv` is required"),
        (lambda s: fit_dataset(grid="15"), "`grid` must be an integer"),
        (lambda s: fit_dataset(out=3), "`out` must be a file name"),
        (lambda s: fit_dataset(out="fit.txt"), "unknown format"),
    ],
)
def test_wrong_types_are_refused_by_name(samples, call, needle):
    with pytest.raises(InvalidParameterError, match=needle):
        call(samples)


@pytest.mark.parametrize("span", ["2,1", "1,1", "1", "1,2,3", "a,b", "1,,2"])
def test_a_bad_range_names_the_option(span):
    code, stdout, stderr = _run("fit", "--grid", "5", "--range", span)
    assert _one_error_line(code, stdout, stderr), stderr
    assert "--range" in stderr
