"""The Minitaur's folding limit ψ_max is a system parameter; lifted onto the fold, plans say
that the infimum of the cost is not attained."""

import json

import numpy as np
import pytest
from click.testing import CliRunner

import geomotion as gm
from geomotion.cli import main
from geomotion.errors import InvalidParameterError, UnreachableError
from geomotion.planning import plan
from geomotion.systems.catalogue import minitaur_inverse_kinematics, minitaur_toe_radius

ENDS = {"start": [0.14, -0.24], "goal": [-0.14, -0.24], "duration": 0.42}
CLI_PLAN = ["plan", "minitaur", "--start", "0.14,-0.24", "--goal", "-0.14,-0.24"]
CLI_PLAN += ["--duration", "0.42", "--json"]


def _half_spread(q):
    return (q[..., 0] - q[..., 1]) / 2


def _largest_half_spread(result):
    t = np.linspace(0.0, result.duration, 4001)
    return _half_spread(result.trajectory.evaluate(t)[0]).max()


def test_toe_radius_runs_from_the_straight_leg_to_the_fold():
    l1, l2 = 0.1, 0.2
    assert minitaur_toe_radius(0.0, l1, l2) == pytest.approx(l1 + l2, abs=1e-15)
    assert minitaur_toe_radius(np.pi / 2, l1, l2) == pytest.approx(np.sqrt(l2**2 - l1**2))
    assert minitaur_toe_radius(np.pi, l1, l2) == pytest.approx(l2 - l1, abs=1e-15)
    psi = np.linspace(0.0, np.pi, 50)
    assert np.all(np.diff([minitaur_toe_radius(p, l1, l2) for p in psi]) < 0)


def test_psi_max_is_the_upper_bound_of_the_half_spread_constraint():
    default = gm.get_system("minitaur")
    assert default.params["psi_max"] == np.pi / 2
    (constraint,) = default.constraints
    assert (constraint.lower, constraint.upper) == (0.05, np.pi / 2)
    folded = gm.get_system("minitaur", {"psi_max": 2.5})
    assert folded.constraints[0].upper == 2.5
    # a toe 0.15 m from the hip needs ψ ≈ 2.0 rad > π/2: refused by the convex kite only
    point = np.array([0.0, -0.15])
    with pytest.raises(UnreachableError, match=r"convex-kite workspace .*π/2"):
        default.solve_inverse_kinematics(point)
    q = folded.solve_inverse_kinematics(point)
    assert np.allclose(folded.forward_kinematics(q[None])[0], point, atol=1e-12)
    assert np.pi / 2 < _half_spread(q) < 2.5
    inner = minitaur_toe_radius(2.5, 0.1, 0.2)  # 0.1107 m
    with pytest.raises(UnreachableError, match=rf"leg workspace \[{inner:.4g}, 0.2998\] m"):
        minitaur_inverse_kinematics(np.array([0.0, -0.105]), 0.1, 0.2, 0.05, 2.5)


@pytest.mark.parametrize(
    ("value", "match"),
    [
        (0.04, r"psi_max of minitaur must exceed psi_min = 0.05 rad \(got 0.04\)"),
        (4.0, r"psi_max must be between 1e-06 and 3.14159 rad \(got 4\): ψ = π is the fold"),
        (-1.0, r"parameter psi_max of minitaur must be > 0"),
        (float("nan"), "psi_max"),
        ("wide", "psi_max"),
    ],
)
def test_bad_psi_max_is_refused_naming_it(value, match):
    with pytest.raises(InvalidParameterError, match=match):
        gm.get_system("minitaur", {"psi_max": value})


def test_bad_psi_max_on_the_command_line_is_one_error_line():
    result = CliRunner().invoke(main, [*CLI_PLAN, "--param", "psi_max=4"])
    assert result.exit_code == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and "psi_max" in lines[0]


def test_the_default_limit_plans_exactly_as_the_convex_kite():
    default = plan("minitaur", **ENDS)
    explicit = plan(gm.get_system("minitaur", {"psi_max": np.pi / 2}), **ENDS)
    assert default.success and default.attained
    a, b = default.to_dict(), explicit.to_dict()
    for key in ("solve_time_s", "build_time_s"):
        a.pop(key), b.pop(key)
    assert a == b
    # the README's arch presses on ψ = π/2 (toe √(L2² − L1²) from the hip), an attained optimum
    assert _largest_half_spread(default) == pytest.approx(np.pi / 2, abs=1e-4)
    assert a["attained"] is True and a["message"] == "Solved_To_Acceptable_Level"
    assert a["parameters"] == {"L1": 0.1, "L2": 0.2, "m": 0.73, "psi_min": 0.05,
                               "psi_max": np.pi / 2}  # fmt: skip


def test_a_limit_short_of_the_fold_is_a_real_optimum_below_the_convex_one():
    convex = plan("minitaur", **ENDS)
    wider = plan(gm.get_system("minitaur", {"psi_max": 2.5}), **ENDS)
    assert wider.success and wider.attained
    assert wider.costs.torque_squared < convex.costs.torque_squared
    assert _largest_half_spread(wider) == pytest.approx(2.5, abs=1e-3)


def test_lifting_the_limit_reports_that_the_infimum_at_the_fold_is_not_attained():
    lifted = gm.get_system("minitaur", {"psi_max": np.pi})
    coarse = plan(lifted, **ENDS, knots=100)
    fine = plan(lifted, **ENDS, knots=200)
    near = plan(gm.get_system("minitaur", {"psi_max": 2.9}), **ENDS, knots=100)
    for result in (coarse, fine):
        assert not result.success and not result.attained
        assert result.message.startswith("not attained: the plan presses on")
        assert "singular" in result.message and "3.14159" in result.message
        data = result.to_dict()
        assert data["attained"] is False and data["success"] is False
    assert near.attained
    # a minimising sequence: the finer grid sharpens the cusp at the fold and costs less
    assert fine.costs.torque_squared < coarse.costs.torque_squared < near.costs.torque_squared
    assert _largest_half_spread(fine) == pytest.approx(np.pi, abs=0.05)


def test_the_command_line_says_not_attained_in_one_line():
    args = ["plan", "minitaur", "--start", "0.14,-0.24", "--goal", "-0.14,-0.24"]
    args += ["--duration", "0.42", "--param", f"psi_max={np.pi!r}"]
    text = CliRunner().invoke(main, args)
    assert text.exit_code == 0
    flagged = [line for line in text.stdout.splitlines() if "not attained" in line]
    assert len(flagged) == 1 and "infimum of the cost lies at that singularity" in flagged[0]
    data = json.loads(CliRunner().invoke(main, [*CLI_PLAN, "--param", f"psi_max={np.pi!r}"]).stdout)
    assert data["attained"] is False and data["success"] is False
    assert data["parameters"]["psi_max"] == np.pi
