"""Every field of ``geomotion bounce`` comes from the model it names (issue 13).

Each angle (and every other post-impact quantity) the result reports must equal its definition
evaluated from the velocities the *same* result reports: the pre-impact velocity
``speed·(cos ψ, sin ψ)`` and spin, and the post-impact ``(v_r, v_theta, omega)``. The definitions
are written here independently of the library, with complex numbers.
"""

from __future__ import annotations

import cmath
import json
import math

import pytest
from click.testing import CliRunner
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import geomotion.impact as gi
from geomotion.cli import main
from geomotion.errors import SolverError

from ._strategies import stretches

GRID = [
    (psi, alpha)
    for psi in (-60.0, -20.0, 0.0, 30.0, 45.0, 80.0)
    for alpha in (-135.0, -90.0, 0.0, 45.0, 90.0, 180.0)
]


def _check_definitions(data: dict, atol: float) -> None:
    """The reported angles, speeds, energies and impulse from the reported velocities."""
    puck = data["puck"]
    mass, inertia = puck["mass"], puck["inertia"]
    ell = puck["radius"] * puck["attachment_ratio"]
    s, psi, alpha, spin = data["speed"], data["tether_angle"], data["offset_angle"], data["spin"]
    before = cmath.rect(s, psi)  # v_r + i v_θ
    after = complex(data["v_r"], data["v_theta"])
    omega = data["omega"]
    deadspin = abs(after) <= 1e-9 * s
    assert data["deadspin"] is deadspin
    direction = 0.0 if deadspin else cmath.phase(after / before)
    # angles compared on the circle (±π are the same direction)
    assert abs(cmath.exp(1j * data["bounce_direction"]) - cmath.exp(1j * direction)) <= atol
    assert -math.pi < data["bounce_direction"] <= math.pi
    assert data["deflection_deg"] == pytest.approx(
        math.degrees(abs(data["bounce_direction"])), abs=1e-12
    )
    if not deadspin:
        assert abs(cmath.exp(1j * data["exit_angle"]) - after / abs(after)) <= atol
    assert -math.pi < data["exit_angle"] <= math.pi
    assert data["speed_ratio"] == pytest.approx(abs(after) / s, abs=atol)
    assert data["impulse"] == pytest.approx(mass * abs(after - before), abs=atol * mass * s)
    e0 = 0.5 * mass * s**2 + 0.5 * inertia * spin**2
    e1 = 0.5 * mass * abs(after) ** 2 + 0.5 * inertia * omega**2
    assert data["kinetic_energy_ratio"] == pytest.approx(e1 / e0, abs=atol)
    assert data["rotational_energy_fraction"] == pytest.approx(
        0.5 * inertia * omega**2 / e1, abs=atol
    )
    # the attachment point's velocity along the tether just before contact (both models)
    assert data["attachment_velocity_before"] == pytest.approx(
        s * math.cos(psi) + spin * ell * math.sin(alpha), abs=atol
    )


@pytest.mark.parametrize("model", ["impulse", "spring"])
@pytest.mark.parametrize(("psi_deg", "alpha_deg"), GRID)
def test_every_field_is_its_definition_from_the_reported_velocities(
    model: str, psi_deg: float, alpha_deg: float
) -> None:
    res = gi.tether_bounce(gi.Puck(), math.radians(psi_deg), math.radians(alpha_deg), model=model)
    _check_definitions(res.to_dict(), atol=1e-12)


@settings(max_examples=40, deadline=None, derandomize=True)
@given(
    model=st.sampled_from(["impulse", "spring"]),
    psi=st.one_of(st.just(0.0), st.floats(0.05, 1.3), st.floats(-1.3, -0.05)),
    alpha=st.floats(-math.pi, math.pi),
    spin=st.floats(-10.0, 10.0),
    e=st.floats(0.2, 1.0),
    kappa=st.floats(0.2, 2.0),
)
def test_definitions_hold_with_spin_restitution_and_inertia(
    model: str, psi: float, alpha: float, spin: float, e: float, kappa: float
) -> None:
    puck = gi.Puck(inertia_ratio=kappa)
    if not stretches(puck, psi, alpha, spin):
        return
    try:
        res = gi.tether_bounce(
            puck, psi, alpha, spin=spin, restitution_coefficient=e, model=model,
            stiffness_ratio=300.0,
        )  # fmt: skip
    except SolverError as error:  # a capture on the tether is refused, not a bounce to check
        assert "captured" in str(error)
        assume(False)
    _check_definitions(res.to_dict(), atol=1e-10)


def test_spring_fields_are_the_simulation_not_the_impulse_model() -> None:
    """The defaults: the spring's exit angle and direction differ from the impulse model's."""
    res = gi.tether_bounce(gi.Puck(), model="spring", stiffness_ratio=30.0)
    data, record = res.to_dict(), res.record
    assert record is not None
    assert data["bounce_direction"] == record.bounce_direction
    assert data["exit_angle"] == math.atan2(record.v_theta, record.v_r)
    assert data["attachment_velocity_after"] == record.attachment_velocity_after
    assert data["attachment_velocity_after"] == pytest.approx(
        -data["simulated_restitution"] * data["attachment_velocity_before"], rel=1e-12
    )
    impulse = res.impulse
    assert abs(data["exit_angle"] - impulse.exit_angle) > 1e-3
    assert abs(data["bounce_direction"] - impulse.bounce_direction) > 1e-3
    # the impulse model's own values are kept beside, under their usual names
    kept = data["impulse_model"]
    for key in ("bounce_direction", "exit_angle", "impulse", "speed_ratio"):
        assert kept[key] == getattr(impulse, key), key


def test_cli_spring_json_and_text_report_the_simulation() -> None:
    args = ["bounce", "--model", "spring", "--stiffness-ratio", "30"]
    out = CliRunner().invoke(main, [*args, "--json"])
    assert out.exit_code == 0, out.output
    data = json.loads(out.output)
    _check_definitions(data, atol=1e-12)
    res = gi.tether_bounce(gi.Puck(), model="spring", stiffness_ratio=30.0)
    assert data == json.loads(json.dumps(res.to_dict()))


def test_a_tether_a_hair_off_inline_is_refused_in_one_line() -> None:
    """ρ fixes k ∝ (ρ v_θ)², which underflows to 0 for ψ ≈ 1e-308 rad."""
    from geomotion.errors import InvalidParameterError

    with pytest.raises(InvalidParameterError, match="--tether-angle .* close to inline"):
        gi.tether_bounce(gi.Puck(), 3e-308, math.pi / 2, model="spring")
    out = CliRunner().invoke(main, ["bounce", "--model", "spring", "--tether-angle", "1e-306"])
    assert out.exit_code == 2
    assert out.output.startswith("error: --tether-angle") and out.output.count("\n") == 1
