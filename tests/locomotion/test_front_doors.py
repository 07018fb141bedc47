"""The locomotion front doors: result protocol, CLI text from summary(), typed interfaces."""

import json

import numpy as np
import pytest
from click.testing import CliRunner
from matplotlib.figure import Figure

from geomotion.cli import main
from geomotion.errors import InvalidParameterError
from geomotion.locomotion import (
    MINIMUM_PERTURBATION,
    CircleGait,
    LocalConnection,
    PacedGait,
    ShiftedConnection,
    build_connection,
    connection_at,
    displacement,
    exact_displacement,
    locomotion_model,
    metric_surface_field,
    pace_gait,
    se2_compose,
    se2_inverse,
    shape_field,
    soap_bubble_flow,
)
from geomotion.mechanics.coupled_serpenoid import CoupledSerpenoid
from geomotion.mechanics.link_chain import CoupledFluidChain, LinkChain
from geomotion.mechanics.locomotor import Locomotor
from geomotion.mechanics.serpenoid import Serpenoid
from geomotion.results import Result
from geomotion.systems.locomotors import get_locomotor


def run(*args):
    return CliRunner().invoke(main, list(args))


def _json_safe(result):
    assert isinstance(result, Result)
    assert isinstance(result.success, bool) and isinstance(result.message, str)
    text = json.dumps(result.to_dict(), allow_nan=False)
    assert isinstance(result.summary(), str) and result.summary()
    return json.loads(text)


@pytest.fixture(scope="module")
def swimmer():
    return locomotion_model("low-re-swimmer")


def test_connection_at_is_the_cli_document_and_text(swimmer):
    result = connection_at(swimmer, [0.3, -0.5])
    _json_safe(result)
    cli = run("connection", "low-re-swimmer", "--shape", "0.3,-0.5", "--json")
    assert cli.output == json.dumps(result.to_dict(), allow_nan=False) + "\n"
    text = run("connection", "low-re-swimmer", "--shape", "0.3,-0.5")
    assert text.exit_code == 0 and text.output == result.summary() + "\n"


def test_connection_at_refuses_a_wrong_shape_size(swimmer):
    with pytest.raises(InvalidParameterError, match="2 shape variables"):
        connection_at(swimmer, [0.1, 0.2, 0.3])


@pytest.mark.parametrize("kind", ["ccf", "connection", "metric"])
def test_shape_field_matches_the_cli(swimmer, kind):
    result = shape_field(swimmer, kind, "y", grid=7)
    data = _json_safe(result)
    cli = run("field", "low-re-swimmer", "--kind", kind, "--component", "y", "--grid", "7")
    assert cli.exit_code == 0 and cli.output == result.summary() + "\n"
    as_json = json.loads(
        run(
            "field", "low-re-swimmer", "--kind", kind, "--component", "y", "--grid", "7", "--json"
        ).output
    )
    assert as_json == data
    assert (data["component"] is None) == (kind == "metric")
    assert (result.lattice is not None) == (kind == "metric")


def test_metric_surface_field_matches_the_cli(swimmer):
    result = metric_surface_field(swimmer, grid=5)
    data = _json_safe(result)
    assert list(data)[:3] == ["system", "kind", "metric_name"] and data["kind"] == "surface"
    cli = run("field", "low-re-swimmer", "--kind", "surface", "--grid", "5")
    assert cli.exit_code == 0 and cli.output == result.summary() + "\n"


def test_displacement_summary_is_the_cli_text(swimmer):
    gait = CircleGait([0.0, 0.0], 1.0, clockwise=True)
    result = displacement(swimmer.connection, gait, waypoints=64)
    _json_safe(result)
    cli = run(
        "displacement", "low-re-swimmer", "--center", "0,0", "--amplitude", "1", "--clockwise"
    )
    assert cli.exit_code == 0 and cli.output == result.summary() + "\n"


def test_pacing_and_flow_results_follow_the_protocol(swimmer):
    gait = CircleGait([0.0, 0.0], 1.0, clockwise=True)
    paced = pace_gait(swimmer.connection, gait, cost="pathlength", name="low-re-swimmer")
    data = _json_safe(paced)
    assert data["success"] is True and "closed form" in paced.message
    assert paced.summary().startswith("low-re-swimmer: circle gait paced for the pathlength")
    start = PacedGait.from_gait(gait, 12)
    flowed = soap_bubble_flow(swimmer.connection, start, max_iterations=3)
    flow = _json_safe(flowed)
    assert flow["success"] is flowed.converged and flow["iterations"] == 3
    assert "did not settle in 3 steps" in flowed.message


def test_a_derived_frame_is_a_typed_frame_change():
    locomotor = get_locomotor("low-re-swimmer")
    own = build_connection(locomotor)
    assert isinstance(own, LocalConnection) and own.frame_change is None
    derived = build_connection(locomotor, frame=MINIMUM_PERTURBATION, grid=21)
    assert isinstance(derived, ShiftedConnection)
    change = derived.frame_change
    assert change is not None and change.base.locomotor is locomotor
    assert change.base_frame == own.frame
    assert change.shift.pose.shape == (21, 21, 3)
    gait = CircleGait([0.1, -0.2], 0.5, clockwise=True)
    start = change.pose_at(gait.point(np.array([0.0])))[0]
    moved = exact_displacement(own, gait)
    expected = se2_compose(se2_inverse(start), se2_compose(moved, start))
    np.testing.assert_allclose(displacement(derived, gait).exact, expected, rtol=0, atol=0)


def test_the_locomotor_declares_the_optimizer_capabilities():
    assert LinkChain.casadi_form and Serpenoid.casadi_form
    assert not CoupledFluidChain.casadi_form and not CoupledSerpenoid.casadi_form
    assert CoupledFluidChain.tabulated and CoupledSerpenoid.tabulated
    assert not Locomotor.casadi_form

    class Bare(Locomotor):
        name, frame, shape_range, shape_labels = "bare", "com", (-1.0, 1.0), ("a", "b")

        def pfaffian(self, r):
            raise NotImplementedError

        def outlines(self, r):
            return []

    with pytest.raises(InvalidParameterError, match="no CasADi form"):
        Bare().pfaffian_casadi(None)


def test_a_saved_fit_loads_as_a_model(tmp_path):
    saved = tmp_path / "fit.npz"
    assert run("fit", "--grid", "9", "--out", str(saved)).exit_code == 0
    model = locomotion_model(str(saved))
    assert model.connection.name == "fit" and model.connection.frame == "empirical"
    assert model.body.metric_name == "power" and model.body.parameters() == {"medium": "empirical"}
    with pytest.raises(InvalidParameterError, match="no parameters"):
        locomotion_model(str(saved), params={"L": 1.0})
    with pytest.raises(InvalidParameterError, match="measured frame"):
        locomotion_model(str(saved), frame="com")


def test_field_figure_draws_a_given_result_and_solves_nothing(swimmer, monkeypatch):
    from geomotion.plots.locomotion import shape_field_figure

    result = shape_field(swimmer, "connection", "x", grid=9)

    def refuse(*args, **kwargs):
        raise AssertionError("the figure evaluated the connection")

    monkeypatch.setattr(LocalConnection, "values", refuse)
    fig = Figure()
    ax = fig.add_subplot()
    assert shape_field_figure(swimmer.body, result, ax=ax) is fig
    assert ax.get_xlabel() == "α1 (rad)" and ax.get_title(loc="left").startswith("connection")


def test_frames_surfaces_costs_and_charts_follow_the_protocol(swimmer):
    from geomotion.locomotion import (
        cartographic_chart,
        gait_costs,
        minimum_perturbation_frame,
        shape_grid,
    )

    axes, mesh = shape_grid([swimmer.connection.shape_range] * 2, 9)
    frame = minimum_perturbation_frame(axes, swimmer.connection.values(mesh).connection)
    data = _json_safe(frame)
    assert list(data) == ["axes", "pose", "pose_jacobian", "connection"]
    assert np.shape(data["pose"]) == (9, 9, 3) and "9×9" in frame.summary()
    surface = metric_surface_field(swimmer, grid=5).surface
    data = _json_safe(surface)
    assert list(data)[-3:] == ["success", "message", "iterations"]
    costs = gait_costs(swimmer.connection, PacedGait.from_gait(CircleGait([0.0, 0.0], 0.5), 16))
    data = _json_safe(costs)
    assert list(data) == [
        "period",
        "path_length",
        "torque_squared",
        "covariant_acceleration",
        "cost_pointwise",
        "cost_mean_effort",
        "cost_time_optimal",
        "peak_torque",
    ]
    chart = cartographic_chart(shape_field(swimmer, "metric", "x", grid=7))
    data = _json_safe(chart)
    assert "metric" not in data and data["success"] == chart.success
