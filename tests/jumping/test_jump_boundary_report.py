"""``geomotion jump`` reports the vault/aim boundary α1* of its geometry (issue 13).

α1* is checked against an independent closed form (the radial force balance of the front leg at
release, solved here by bisection) and against simulated jumps either side of it.
"""

from __future__ import annotations

import json
import math

import pytest
from click.testing import CliRunner

import geomotion.jumping as gj
from geomotion.cli import main
from geomotion.errors import InvalidParameterError


def _closed_form_boundary(jumper: gj.Jumper) -> float:
    """Root in α of ``P₀ cos α + m g ℓ₀ sin α / L(α)`` on ``(π/2, π)``, by bisection.

    At release (at rest, both feet down) the front leg's compression is ``C₀ = m g sin φ₀ −
    P₀ û·ê_r``; ``û·ê_r = −cos α₁`` (α₁ is the angle between the rear leg's line of action and
    the front leg) and ``sin φ₀ = y₀/L₃ = ℓ₀ sin α₁ / L`` (law of sines in the triangle of the
    feet and the hip, ``L² = ℓ₀² + L₃² + 2 ℓ₀ L₃ cos α₁``). The rear leg's push is
    ``P₀ = k ℓ₀ α₂ / (L₁ L₂ sin α₂)`` (virtual work).
    """
    l1, l2, l3 = jumper.lengths
    a2, k = jumper.knee_angle, jumper.knee_stiffness
    l0 = math.sqrt(l1 * l1 + l2 * l2 + 2 * l1 * l2 * math.cos(a2))
    p0 = k * l0 * a2 / (l1 * l2 * math.sin(a2))
    mg = jumper.mass * jumper.gravity

    def c0(a: float) -> float:
        # L² = (ℓ₀ − L₃)² + 4 ℓ₀ L₃ cos²(α/2): no cancellation for ℓ₀ ≈ L₃, α ≈ π
        spacing = math.sqrt((l0 - l3) ** 2 + 4 * l0 * l3 * math.cos(a / 2) ** 2)
        return p0 * math.cos(a) + mg * l0 * math.sin(a) / spacing

    lo, hi = math.pi / 2, math.pi - 1e-9
    assert c0(lo) > 0 > c0(hi)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if c0(mid) > 0 else (lo, mid)
    return 0.5 * (lo + hi)


GEOMETRIES = [
    {"stiffness_ratio": 10.0},
    {"stiffness_ratio": 1.0},
    {"stiffness_ratio": 0.3, "knee_angle": 1.2},
    {"stiffness_ratio": 2.0, "front_leg_length": 0.1},
    {"stiffness_ratio": 5.0, "front_leg_length": 0.3, "segment_length": 0.05, "mass": 2.0},
]


def _report_json(options: dict) -> dict:
    flags = {
        "stiffness_ratio": "--stiffness",
        "knee_angle": "--knee-angle",
        "front_leg_length": "--front-leg-length",
        "segment_length": "--segment",
        "mass": "--mass",
    }
    args = ["jump", "--front-leg-angle", "60", "--json"]
    for key, value in options.items():
        args += [flags[key], repr(value)]
    out = CliRunner().invoke(main, args)
    assert out.exit_code == 0, out.output
    return json.loads(out.output)


@pytest.mark.parametrize("options", GEOMETRIES)
def test_jump_json_boundary_is_the_closed_form_root(options: dict) -> None:
    data = _report_json(options)
    jumper = gj.Jumper.from_options(front_leg_angle_deg=60.0, **options)
    expected = _closed_form_boundary(jumper)
    assert data["vaulting_boundary"] == pytest.approx(expected, abs=1e-9)
    assert data["vaulting_boundary_deg"] == math.degrees(data["vaulting_boundary"])
    # the Python API gives the same number, and the report's own attribute is it
    report = gj.jump_report(jumper)
    assert report.vaulting_boundary == data["vaulting_boundary"]
    assert gj.vaulting_boundary(jumper) == data["vaulting_boundary"]


@pytest.mark.parametrize("options", GEOMETRIES[:3])
def test_simulated_jumps_change_type_across_the_boundary(options: dict) -> None:
    jumper = gj.Jumper.from_options(front_leg_angle_deg=60.0, **options)
    boundary = gj.jump_report(jumper).vaulting_boundary
    assert boundary is not None
    for delta, vaults in ((-0.2, True), (0.2, False)):
        side = jumper.with_front_leg_angle(boundary + math.radians(delta))
        result = gj.simulate_jump(side, samples_per_phase=200)
        assert (result.phase_sequence[0] == "vaulting") is vaults, (delta, result.phase_sequence)
        # the boundary is the same from either side: it does not depend on the start's α1
        assert gj.jump_report(side).vaulting_boundary == pytest.approx(boundary, abs=1e-12)


def test_boundary_changes_with_every_geometry_option() -> None:
    base = _report_json({"stiffness_ratio": 10.0})["vaulting_boundary"]
    for options in (
        {"stiffness_ratio": 3.0},
        {"stiffness_ratio": 10.0, "knee_angle": 1.5},
        {"stiffness_ratio": 10.0, "front_leg_length": 0.12},
    ):
        assert abs(_report_json(options)["vaulting_boundary"] - base) > 1e-4, options
    # the mass and the scale leave it (ρ, α₂, L₃/(L₁+L₂) fixed): it is dimensionless geometry
    scaled = _report_json({"stiffness_ratio": 10.0, "mass": 3.0, "segment_length": 0.2})
    assert scaled["vaulting_boundary"] == pytest.approx(base, abs=1e-9)


def test_text_prints_the_boundary_and_the_new_keys_come_last() -> None:
    out = CliRunner().invoke(main, ["jump", "--front-leg-angle", "60", "--stiffness", "10"])
    assert out.exit_code == 0, out.output
    data = _report_json({"stiffness_ratio": 10.0})
    line = next(ln for ln in out.output.splitlines() if "α1*" in ln)
    assert f"{data['vaulting_boundary_deg']:.2f}°" in line
    assert list(data)[-2:] == ["vaulting_boundary", "vaulting_boundary_deg"]
    hypothetical = CliRunner().invoke(
        main, ["jump", "--front-leg-angle", "60", "--stiffness", "10", "--no-front-leg", "--json"]
    )
    assert json.loads(hypothetical.output)["vaulting_boundary"] == data["vaulting_boundary"]


def test_no_boundary_inside_the_admissible_angles_is_said_not_invented() -> None:
    """A front leg as long as the bent rear leg and a soft spring: every admissible α1 vaults."""
    jumper = gj.Jumper.from_options(
        front_leg_angle_deg=60.0, stiffness_ratio=1e-6, knee_angle=2.2, front_leg_length=0.0748
    )
    report = gj.jump_report(jumper)
    assert report.vaulting_boundary is None
    data = report.to_dict()
    assert data["vaulting_boundary"] is None and data["vaulting_boundary_deg"] is None
    assert "every admissible" in report.summary()
    with pytest.raises(InvalidParameterError, match="every admissible front-leg angle"):
        gj.vaulting_boundary(jumper)


def test_boundary_near_coincident_feet_is_found_without_an_error() -> None:
    """ℓ₀ = L₃ (a nearly straight rear leg as long as the front one): α1 → π is inadmissible."""
    jumper = gj.Jumper.from_options(front_leg_angle_deg=60.0, stiffness_ratio=1.0, knee_angle=1e-6)
    boundary = gj.jump_report(jumper).vaulting_boundary
    assert boundary == pytest.approx(_closed_form_boundary(jumper), abs=1e-9)


def test_a_boundary_within_rounding_of_ninety_degrees_is_ninety() -> None:
    """ρ = 1e12 and a long front leg: F_R(90°) is the rounding of P₀ cos 90° (was a ValueError)."""
    jumper = gj.Jumper.from_options(
        front_leg_angle_deg=60.0, stiffness_ratio=1e12, knee_angle=2.2, front_leg_length=1e5
    )
    assert gj.vaulting_boundary(jumper) == gj.STIFF_LIMIT_BOUNDARY
    assert gj.jump_report(jumper).vaulting_boundary == math.pi / 2


def test_the_largest_legs_can_change_their_front_leg_angle() -> None:
    """L₃ defaults to L₁ + L₂ = 2e12 m, above the range: re-passing it was refused (a crash of
    the boundary search at the corner of the admissible box)."""
    jumper = gj.Jumper.from_options(segment_length=1e12, stiffness_ratio=1e12)
    moved = jumper.with_front_leg_angle(1.0)
    assert moved.lengths == jumper.lengths
    assert gj.jump_report(jumper).vaulting_boundary == pytest.approx(math.pi / 2, abs=1e-6)
    with pytest.raises(InvalidParameterError, match="front_leg_length"):
        gj.Jumper(front_leg_length=True)
    with pytest.raises(InvalidParameterError, match="front_leg_length"):
        gj.Jumper(rear_lower_length=1e12, rear_upper_length=1e12, front_leg_length=3e12)
