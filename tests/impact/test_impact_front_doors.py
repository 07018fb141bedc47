"""The impact chapter's front doors: CLI = library call, result protocol, figures that only draw."""

from __future__ import annotations

import json
import math

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from click.testing import CliRunner
from matplotlib.figure import Figure

import geomotion.impact as gi
from geomotion.cli import impact as cli_impact
from geomotion.cli import main
from geomotion.errors import InvalidParameterError
from geomotion.impact import commands as lib
from geomotion.plots import impact as plots
from geomotion.results import Result


def _cli(*args: str) -> str:
    out = CliRunner().invoke(main, list(args))
    assert out.exit_code == 0, out.output
    return out.output


# --- the CLI prints the library's result ----------------------------------------------------------


@pytest.mark.parametrize(
    ("args", "kwargs"),
    [
        ((), {}),
        (("--tether-angle", "0", "--offset", "-90", "--restitution", "0.66"), {}),
        (("--shape", "ring", "--spin", "5"), {}),
        (("--model", "spring", "--stiffness-ratio", "300"), {"model": "spring"}),
    ],
)
def test_bounce_command_prints_tether_bounce(args: tuple[str, ...], kwargs: dict) -> None:
    opts = dict(zip(args[::2], args[1::2], strict=True))
    puck = gi.make_puck("ring" if opts.get("--shape") == "ring" else None)
    result = gi.tether_bounce(
        puck,
        math.radians(float(opts.get("--tether-angle", 45))),
        math.radians(float(opts.get("--offset", 90))),
        spin=float(opts.get("--spin", 0)),
        restitution_coefficient=float(opts.get("--restitution", 1)),
        stiffness_ratio=float(opts.get("--stiffness-ratio", 1000)),
        **kwargs,
    )
    assert _cli("bounce", *args) == result.summary() + "\n"
    assert _cli("bounce", *args, "--json") == json.dumps(result.to_dict(), allow_nan=False) + "\n"


def test_bounce_sweep_command_prints_bounce_scan() -> None:
    scan = gi.bounce_scan("offset", gi.make_puck(), points=13)
    assert _cli("bounce-sweep", "--vary", "offset", "--points", "13") == scan.summary() + "\n"
    text = _cli("bounce-sweep", "--vary", "offset", "--points", "13", "--json")
    assert text == json.dumps(scan.to_dict(), allow_nan=False) + "\n"


def test_command_defaults_are_the_library_defaults() -> None:
    expected = {
        "radius": gi.DEFAULT_PUCK_RADIUS,
        "mass": gi.DEFAULT_PUCK_MASS,
        "speed": lib.DEFAULT_SPEED,
        "spin": lib.DEFAULT_SPIN,
        "restitution": lib.DEFAULT_RESTITUTION,
        "tether_angle": math.degrees(lib.DEFAULT_TETHER_ANGLE),
        "offset": math.degrees(lib.DEFAULT_OFFSET_ANGLE),
        "stiffness_ratio": lib.DEFAULT_TETHER_STIFFNESS_RATIO,
        "length": gi.DEFAULT_TETHER_LENGTH,
    }
    defaults = {p.name: p.default for p in cli_impact.bounce.params}
    for name, value in expected.items():
        assert defaults[name] == value, name
    sweep_defaults = {p.name: p.default for p in cli_impact.bounce_sweep.params}
    assert sweep_defaults["points"] == lib.DEFAULT_SWEEP_POINTS
    spans = [p.default for p in cli_impact.bounce_sweep.params if p.name in ("lo", "hi")]
    assert len(spans) == 2 and not any(isinstance(v, float) for v in spans)  # SWEEP_SPANS apply


def test_spring_model_keeps_the_impulse_values_and_sets_rho() -> None:
    puck = gi.Puck()
    res = gi.tether_bounce(puck, math.pi / 4, math.pi / 2, model="spring", stiffness_ratio=400.0)
    data = res.to_dict()
    impulse = res.impulse.to_dict()
    assert list(data)[: len(impulse) + 1] == [*impulse, "model"]
    assert data["impulse_model"] == {k: impulse[k] for k in lib._IMPULSE_KEPT}
    assert res.record is not None
    assert data["v_r"] == res.record.v_r != impulse["v_r"]
    v_theta = math.sin(math.pi / 4)
    rho = gi.characteristic_ratio(data["stiffness"], puck.mass, 1.0, v_theta)
    assert float(rho) == pytest.approx(400.0, rel=1e-12)
    assert res.success and "spring-tether" in res.message


def test_tether_stiffness_inverts_the_characteristic_ratio() -> None:
    rho = np.array([3.0, 100.0, 2500.0])
    k = gi.tether_stiffness(rho, mass=0.2, length=0.7, v_theta=-0.4)
    np.testing.assert_allclose(gi.characteristic_ratio(k, 0.2, 0.7, -0.4), rho, rtol=1e-14)


def test_make_puck_and_scan_refuse_bad_options() -> None:
    assert gi.make_puck("ring").inertia_ratio == gi.RING_INERTIA_RATIO
    assert gi.make_puck(inertia_ratio=0.3, at_center=True).attachment_ratio == 0.0
    with pytest.raises(InvalidParameterError, match="not both"):
        gi.make_puck("ring", 0.3)
    with pytest.raises(InvalidParameterError, match="shape"):
        gi.make_puck("square")
    with pytest.raises(InvalidParameterError, match="points"):
        gi.bounce_scan("offset", gi.Puck(), points=1)
    with pytest.raises(InvalidParameterError, match="below"):
        gi.bounce_scan("offset", gi.Puck(), start=10.0, stop=0.0)
    with pytest.raises(InvalidParameterError, match="model"):
        gi.tether_bounce(gi.Puck(), model="rigid")  # type: ignore[arg-type]


# --- the result protocol ------------------------------------------------------------------------


def _results() -> dict[str, object]:
    puck = gi.Puck()
    run = gi.simulate_bounce(puck, gi.Tether(restitution=0.66), math.pi / 4, math.pi / 3)
    kw = {"mass": puck.mass, "inertia": puck.inertia, "attachment_radius": puck.attachment_radius}
    return {
        "bounce": gi.bounce(puck, 0.3, 1.0, spin=2.0),
        "sweep": gi.bounce_sweep(puck, offset_angle=np.linspace(-1, 1, 5)),
        "tether_bounce": gi.tether_bounce(puck),
        "scan": gi.bounce_scan("inertia-ratio", puck, points=4),
        "hybrid": run,
        "trajectory": gi.trajectory_view(run, 0.1),
        "ellipse": gi.ellipse_prediction(1.0, 2.0, 0.7, **kw),
        "construction": gi.ellipse_construction(-math.pi / 2, **kw),
        "frame": gi.restitution_frame(0.7, **kw),
        "critical": gi.critical_points(puck),
        "locus": gi.deadspin_offsets([0.3, 1.5]),
        "convergence": gi.convergence_study([50.0, 200.0]),
        "tether_error": gi.tether_error_study([0.2], [0.005]),
        "restitution": gi.restitution_study([0.66], puck=puck, fine=5),
        "implied_radius": gi.implied_puck_radius(),
        "impulse": gi.tether_impulse(
            1.0, 0.0, 0.0, 1.0, mass=1.0, inertia=1.0, attachment_radius=1
        ),
    }


@pytest.fixture(scope="module")
def results() -> dict[str, object]:
    return _results()


RESULT_NAMES = (
    "bounce",
    "sweep",
    "tether_bounce",
    "scan",
    "hybrid",
    "trajectory",
    "ellipse",
    "construction",
    "frame",
    "critical",
    "locus",
    "convergence",
    "tether_error",
    "restitution",
    "implied_radius",
    "impulse",
)


def test_every_result_is_listed(results: dict[str, object]) -> None:
    assert set(results) == set(RESULT_NAMES)


@pytest.mark.parametrize("name", RESULT_NAMES)
def test_results_satisfy_the_protocol(name: str, results: dict[str, object]) -> None:
    result = results[name]
    assert isinstance(result, Result)
    assert result.success is True
    assert isinstance(result.message, str) and result.message
    data = result.to_dict()
    json.dumps(data, allow_nan=False)
    text = result.summary()
    assert isinstance(text, str) and text and not text.endswith("\n")


def test_bounce_result_document_is_unchanged_by_the_mixin(results: dict[str, object]) -> None:
    res = results["bounce"]
    assert isinstance(res, gi.BounceResult)
    data = res.to_dict()
    assert data["puck"] == res.puck.to_dict()
    assert list(data) == list(res.__dataclass_fields__)
    assert all(type(v) is float for k, v in data.items() if k not in ("puck", "deadspin"))
    assert data["deadspin"] is False


def test_hybrid_summary_is_text_and_header_is_the_document_head(
    results: dict[str, object],
) -> None:
    run = results["hybrid"]
    assert isinstance(run, gi.HybridResult)
    head = run.header()
    assert list(run.to_dict())[: len(head)] == list(head)
    assert "bounce 1" in run.summary() and run.message in run.summary()


def test_trajectory_view_matches_the_run(results: dict[str, object]) -> None:
    view = results["trajectory"]
    assert isinstance(view, gi.TrajectoryView)
    rec = view.run.first_bounce
    assert float(np.max(view.profile.stretch)) == pytest.approx(rec.max_stretch, rel=1e-12)
    assert float(np.max(view.profile.tension)) == pytest.approx(rec.max_tension, rel=1e-12)
    assert view.profile.v_r[0] == pytest.approx(rec.v_r_before, rel=1e-12)
    assert view.profile.v_r[-1] == pytest.approx(rec.v_r, rel=1e-12)
    np.testing.assert_allclose(view.after.states[0], rec.state_slack)
    if view.after.next_contact is not None:
        reach = np.linalg.norm(view.attachment_after[-1])
        assert reach > view.run.tether.length


def test_tether_error_derived_terms() -> None:
    study = gi.tether_error_study([0.2, 0.5], [0.004])
    v_theta = study.speed * np.sin(study.tether_angle)
    np.testing.assert_allclose(
        study.curvature_term[:, 0], -((v_theta * study.duration[:, 0]) ** 2) / 2.0
    )
    err, est = study.error[..., 1], study.estimate[..., 1]
    np.testing.assert_allclose(study.tangential_relative_error, np.abs(err - est) / np.abs(err))


def test_ellipse_of_bounce_is_the_impulse_bounce() -> None:
    res = gi.bounce(gi.Puck(), 0.4, 2.0, spin=-3.0, restitution_coefficient=0.5)
    pred = gi.ellipse_of_bounce(res)
    assert float(pred.v_r) == pytest.approx(res.v_r, abs=1e-12)
    assert float(pred.omega) == pytest.approx(res.omega, abs=1e-10)


# --- figures draw results and solve nothing -------------------------------------------------------


def _forbid_physics(monkeypatch: pytest.MonkeyPatch) -> None:
    def boom(*args: object, **kwargs: object) -> None:
        raise AssertionError("a figure computed physics")

    import geomotion.impact.critical as critical
    import geomotion.impact.ellipse as ellipse
    import geomotion.impact.hybrid as hybrid
    import geomotion.impact.outcomes as outcomes
    import geomotion.impact.trajectory as trajectory

    monkeypatch.setattr(hybrid, "solve_ivp", boom)
    monkeypatch.setattr(outcomes, "tether_impulse", boom)
    monkeypatch.setattr(ellipse, "ellipse_prediction", boom)
    monkeypatch.setattr(ellipse, "to_normalized", boom)
    monkeypatch.setattr(ellipse, "attachment_velocity", boom)
    monkeypatch.setattr(critical, "ellipse_of_bounce", boom)
    monkeypatch.setattr(trajectory, "free_flight", boom)
    monkeypatch.setattr(trajectory, "contact_profile", boom)


def test_figures_draw_on_the_given_figure_and_compute_nothing(
    results: dict[str, object], monkeypatch: pytest.MonkeyPatch
) -> None:
    puck = gi.Puck()
    sweep = gi.bounce_sweep(puck, offset_angle=np.linspace(-np.pi, np.pi, 37), tether_angle=0.0)
    half = gi.bounce_sweep(puck, offset_angle=np.linspace(0, np.pi / 2, 10), tether_angle=0.5)
    grid = gi.bounce_sweep(
        puck, offset_angle=np.linspace(0, np.pi, 7)[:, None], inertia_ratio=np.array([[0.5, 1.0]])
    )
    locus = gi.deadspin_offsets([0.5, 1.0])
    curve = plots.DeflectionCurve("x", np.linspace(0.1, 1.0, 5), np.linspace(10.0, 100.0, 5))
    printed = gi.tether_error_study([0.2], [0.005], tangential_field="constant")
    _forbid_physics(monkeypatch)
    calls = [
        lambda f: plots.bounce_figure(results["tether_bounce"], fig=f),
        lambda f: plots.sweep_figure(results["scan"], fig=f),
        lambda f: plots.energy_ellipse_figure(results["construction"], geometry="g", fig=f),
        lambda f: plots.hybrid_trajectory_figure(results["trajectory"], title="t", fig=f),
        lambda f: plots.restitution_figure(results["restitution"], fig=f),
        lambda f: plots.convergence_figure([("c", results["convergence"])], fig=f),
        lambda f: plots.tether_error_figure(results["tether_error"], printed, fig=f),
        lambda f: plots.offset_sweep_figure([plots.SweepPanel("p", sweep)], fig=f),
        lambda f: plots.offset_locus_figure(
            [
                plots.LocusPanel(
                    "l",
                    np.array([0.5, 1.0]),
                    np.linspace(0, np.pi, 7),
                    grid.speed_ratio,
                    locus,
                    "a",
                    "b",
                )
            ],
            fig=f,
        ),  # fmt: skip
        lambda f: plots.bounce_hodograph_figure([("h", half, half)], title="h", fig=f),
        lambda f: plots.experiment_comparison_figure([curve], [curve], fig=f),
    ]
    for draw in calls:
        fig = Figure()
        try:
            assert draw(fig) is fig
            assert fig.axes
        finally:
            plt.close(fig)
