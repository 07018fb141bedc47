"""Studies of chapters 2–3 (figs. 2.1, 2.2, 3.1–3.5) and their figure helpers."""

from __future__ import annotations

import json
from collections.abc import Iterator

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.figure import Figure

from geomotion.errors import InvalidParameterError
from geomotion.geometry import ellipse_field
from geomotion.planning.ellipses import surface_everted_forms, task_everted_ellipses
from geomotion.plots.fixed_base import draw_minitaur, orthographic
from geomotion.plots.fixed_base.ellipses import ellipse_scale
from geomotion.studies import fixed_base as fb
from geomotion.studies.section import Section
from geomotion.systems import get_system


def _close(section: Section) -> None:
    for item in section.figures:
        item.figure.clf()
        plt.close(item.figure)


@pytest.fixture(scope="module")
def racetrack() -> Iterator[Section]:
    section = fb.racetrack_study(nodes=160)
    yield section
    _close(section)


@pytest.fixture(scope="module")
def sphere() -> Iterator[Section]:
    section = fb.sphere_geodesic_study()
    yield section
    _close(section)


@pytest.fixture(scope="module")
def gimbal() -> Iterator[Section]:
    section = fb.sphere_gimbal_study(knots=30, sweep_latitudes=(0.1,), baseline_knots=30)
    yield section
    _close(section)


@pytest.fixture(scope="module")
def minitaur() -> Iterator[Section]:
    section = fb.minitaur_study(knots=30, convergence_knots=(20, 30), baseline_knots=None)
    yield section
    _close(section)


@pytest.fixture(scope="module")
def prismatic() -> Iterator[Section]:
    section = fb.prismatic_leg_study(knots=31)
    yield section
    _close(section)


SECTIONS = ["racetrack", "sphere", "gimbal", "minitaur", "prismatic"]


@pytest.mark.parametrize("name", SECTIONS)
def test_section_shape(name: str, request: pytest.FixtureRequest) -> None:
    section: Section = request.getfixturevalue(name)
    assert isinstance(section, Section)
    assert section.title and section.paragraphs
    assert section.tables and all(t.rows and t.header for t in section.tables)
    for table in section.tables:
        assert all(len(row) == len(table.header) for row in table.rows)
    assert section.figures
    for item in section.figures:
        assert isinstance(item.figure, Figure)
        assert item.name.startswith("fig_") and item.caption
        assert item.figure.axes
        assert any(ax.get_xlabel() and ax.get_ylabel() for ax in item.figure.axes)
        assert any(ax.get_legend() for ax in item.figure.axes) or item.figure.legends
    json.dumps(section.numbers, allow_nan=False)
    assert section.numbers["runtime_s"] > 0


def test_racetrack_each_profile_minimises_its_cost(racetrack: Section) -> None:
    n = racetrack.numbers
    assert n["linear"]["linear_cost"] <= min(
        n["pathlength"]["linear_cost"], n["squared"]["linear_cost"]
    )
    assert n["squared"]["squared_cost"] <= min(
        n["pathlength"]["squared_cost"], n["linear"]["squared_cost"]
    )
    assert n["pathlength"]["min_speed"] == pytest.approx(n["pathlength"]["max_speed"])
    assert n["linear"]["max_speed"] > n["linear"]["min_speed"]


def test_sphere_geodesic_is_the_great_circle(sphere: Section) -> None:
    n = sphere.numbers
    assert n["geodesic_length"] < n["chart_line_length"]
    assert n["geodesic_length"] == pytest.approx(n["great_circle_angle_rad"], rel=1e-8)
    assert n["geodesic_length"] == pytest.approx(n["great_circle_length"], rel=1e-8)
    assert n["chart_line_length"] == pytest.approx(np.cos(0.5) * 2.4, rel=1e-9)
    assert n["geodesic_max_latitude_rad"] == pytest.approx(n["analytic_max_latitude_rad"], abs=1e-6)


def test_gimbal_is_drawn_toward_the_pole(gimbal: Section) -> None:
    n = gimbal.numbers
    assert n["gimbal_torque"]["max_elevation_m"] > n["sphere_thrust"]["max_elevation_m"] + 0.05
    assert (
        n["gimbal_torque"]["gimbal_torque_squared"] < n["gimbal_geodesic"]["gimbal_torque_squared"]
    )
    # thrusters: the great circle is optimal, so the gimbal geodesic plan is the same path
    assert n["gimbal_geodesic"]["max_elevation_m"] == pytest.approx(
        n["sphere_thrust"]["max_elevation_m"], abs=1e-6
    )
    assert n["sphere_thrust"]["thrust_squared"] < n["gimbal_torque"]["thrust_squared"]
    # the independent full-dynamics baseline agrees with the biased geodesic
    assert abs(n["baseline"]["relative_difference"]) < 1e-3
    sweep = n["latitude_sweep"]
    assert len(sweep) == 2  # one latitude + the fig. 2.2 endpoints
    assert sweep[-1]["gimbal_torque_elevation_m"] < sweep[-1]["great_circle_elevation_m"]


def test_minitaur_arch_saves_forty_percent(minitaur: Section) -> None:
    n = minitaur.numbers
    assert 0.5 < n["torque_ratio"] < 0.7
    assert n["geodesic"]["max_abs_y_deviation_m"] < 1e-6
    assert n["torque"]["arch_height_m"] > 0.03
    assert n["torque"]["ic_tau"] == pytest.approx(n["torque"]["torque_squared"], rel=1e-9)
    assert n["kite_constraint_active"]
    assert n["torque"]["min_toe_distance_m"] == pytest.approx(n["kite_limit_distance_m"], abs=1e-3)
    assert [c["knots"] for c in n["convergence"]] == [20, 30]
    assert "baseline" not in n


def test_prismatic_interpolations(prismatic: Section) -> None:
    n = prismatic.numbers
    costs = ("pathlength", "joint-spline", "geodesic", "torque")
    js = n["joint-spline"]
    assert js["min_radius_m"] == pytest.approx(1.0, abs=1e-6)
    assert js["max_radius_m"] == pytest.approx(1.0, abs=1e-6)
    assert n["pathlength_max_deviation_from_chords_m"] < 1e-6
    assert n["pathlength_via_speed"] < 1e-9
    assert n["pathlength"]["via_curvature_per_m"] is None
    assert n["pathlength"]["tip_path_length_m"] == pytest.approx(2 * np.sqrt(2), rel=1e-6)
    assert min(costs, key=lambda c: n[c]["torque_squared"]) == "torque"
    assert min(costs, key=lambda c: n[c]["inertial_cost"]) == "geodesic"
    assert n["least_torque_squared"] == "torque"
    assert n["least_inertial_cost"] == "geodesic"
    # pulled in from the semicircle; the biased spline further, and bent more at the top
    assert n["torque"]["min_radius_m"] < n["geodesic"]["min_radius_m"] < 1.0
    assert n["torque"]["via_curvature_per_m"] > n["geodesic"]["via_curvature_per_m"]
    assert n["geodesic"]["via_passage_time_s"] == pytest.approx(0.5, abs=1e-6)


def test_quick_mode_runs_fast_settings() -> None:
    section = fb.sphere_geodesic_study(quick=True)
    assert section.numbers["geodesic_length"] > 0
    _close(section)


# --- plot helpers --------------------------------------------------------------------------------


def test_surface_everted_forms() -> None:
    q = np.array([[0.3, 0.0], [-1.0, 0.7], [2.0, -1.1]])
    sphere = get_system("sphere", {"m": 2.0, "R": 1.5})
    # tangential thrust: accelerations are equally cheap in every direction, circles of radius 1/m
    assert surface_everted_forms(sphere, q) == pytest.approx(
        np.broadcast_to(4.0 * np.eye(2), (3, 2, 2))
    )
    gim = get_system("gimbal", {"m": 2.0, "rod": 1.5})
    forms = surface_everted_forms(gim, q)
    expected = np.zeros((3, 2, 2))
    expected[:, 0, 0] = (2.0 * 1.5 * np.cos(q[:, 1])) ** 2
    expected[:, 1, 1] = (2.0 * 1.5) ** 2
    assert forms == pytest.approx(expected)
    fld = ellipse_field(np.zeros((3, 2)), forms)
    # long east–west away from the equator
    assert fld.semi_major[1] > fld.semi_minor[1]
    assert abs(np.cos(fld.angle[1])) == pytest.approx(1.0)


def test_task_everted_ellipses_prismatic_leg() -> None:
    leg = get_system("prismatic-leg")
    q = np.array([[0.4, 0.5], [1.2, 2.0]])
    fld = task_everted_ellipses(leg, q)
    # tangential semi-axis 1/(m r), radial 1/m: tangential is the major axis for r < 1 m
    assert fld.semi_major == pytest.approx([2.0, 1.0])
    assert fld.semi_minor == pytest.approx([1.0, 0.5])
    radial = leg.forward_kinematics(q) / q[:, 1:]
    major = np.stack([np.cos(fld.angle), np.sin(fld.angle)], axis=-1)
    assert abs(radial[0] @ major[0]) == pytest.approx(0.0, abs=1e-9)
    assert abs(radial[1] @ major[1]) == pytest.approx(1.0)
    assert fld.centers == pytest.approx(leg.forward_kinematics(q))
    assert ellipse_scale(fld, 0.2, 0.5) == pytest.approx(0.1 / 2.0)
    with pytest.raises(InvalidParameterError):
        ellipse_scale(
            type(fld)(fld.centers, fld.semi_major * np.inf, fld.semi_minor, fld.angle), 0.2
        )


def test_minitaur_reduction_factor_matches_the_60_percent_statement(minitaur: Section) -> None:
    """Erratum '§3.4, torque reduction factor': ours is 1/0.60, not the printed 1.6."""
    factor = minitaur.numbers["cost_reduction_factor"]
    assert factor == pytest.approx(1.0 / minitaur.numbers["torque_ratio"], rel=1e-12)
    assert abs(factor - 1.0 / 0.60) < 0.05 < abs(factor - 1.6)
    (claim,) = [c for c in minitaur.claims if "factor" in c.statement]
    assert claim.verdict == "reproduced with correction" and "1.66667" in claim.note


def test_orthographic_and_draw_minitaur() -> None:
    xy, depth = orthographic(
        np.array([[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]), 0.0, 0.0
    )
    assert depth == pytest.approx([1.0, -1.0, 0.0])
    assert xy[2] == pytest.approx([0.0, 1.0])
    leg = get_system("minitaur")
    fig = Figure()
    ax = fig.subplots()
    q = leg.solve_inverse_kinematics([0.05, -0.22])
    draw_minitaur(ax, leg, q)
    toe = leg.forward_kinematics(q)
    # each distal link has length L2
    lines = ax.get_lines()
    distal = [ln for ln in lines if ln.get_linewidth() == pytest.approx(1.6)]
    for ln in distal:
        (x0, x1), (y0, y1) = np.asarray(ln.get_xdata()), np.asarray(ln.get_ydata())
        assert np.hypot(x1 - x0, y1 - y0) == pytest.approx(0.2)
        assert (x1, y1) == pytest.approx(tuple(toe))
    with pytest.raises(InvalidParameterError):
        draw_minitaur(ax, get_system("gimbal"), [0.0, 0.0])
    fig.clf()
