"""Tables of the impulse-bounce study: critical points (§5.9), extrema, worked example (§5.6)."""

from __future__ import annotations

from typing import Any

from geomotion.impact import (
    PRINTED_WORKED_EXAMPLE,
    CriticalPoint,
    ImpliedRadius,
    Puck,
    critical_points,
    extremal_offset,
    implied_puck_radius,
    maximal_deceleration,
    worked_example,
)
from geomotion.studies.impact._common import TETHER_45, deg
from geomotion.studies.section import Table

__all__ = ["critical_point_table", "extrema_table", "worked_example_tables"]


def _critical_row(name: str, key: str, point: CriticalPoint) -> tuple[list[Any], dict[str, Any]]:
    res = point.result
    diff = max(abs(point.predicted_v_r - res.v_r), abs(point.predicted_omega - res.omega))
    condition = {
        "spin_prediction": f"φ̇⁻ = {res.spin:g} rad/s",
        "dissipation_prediction": f"e = {res.restitution:g}",
    }.get(key, "elastic, no spin")
    row = [
        name,
        key.replace("_", " "),
        condition,
        ", ".join(f"{deg(a):.2f}" for a in point.offset_angles),
        res.deflection_deg,
        res.speed_ratio,
        res.v_r,
        res.omega,
        point.predicted_v_r,
        point.predicted_omega,
        diff,
        res.rotational_energy_fraction,
    ]
    entry = {
        "offset_angles_deg": [deg(a) for a in point.offset_angles],
        "deflection_deg": res.deflection_deg,
        "speed_ratio": res.speed_ratio,
        "v_r": res.v_r,
        "omega": res.omega,
        "predicted_v_r": point.predicted_v_r,
        "predicted_omega": point.predicted_omega,
        "prediction_difference": diff,
        "rotational_energy_fraction": res.rotational_energy_fraction,
    }
    return row, entry


def critical_point_table(pucks: dict[str, Puck]) -> tuple[Table, dict[str, Any]]:
    """The five critical points of §5.9 on the 45° tether for each puck.

    Parameters
    ----------
    pucks : dict of str to Puck
        Named pucks (``{"disk": …, "ring": …}``).

    Returns
    -------
    table : Table
    numbers : dict
        Per puck and point: offsets (deg), the bounce, its geometric prediction and their
        largest difference.
    """
    rows: list[list[Any]] = []
    numbers: dict[str, Any] = {}
    for name, p in pucks.items():
        cps = critical_points(p, TETHER_45)
        numbers[name] = {}
        for key in cps.__dataclass_fields__:
            row, entry = _critical_row(name, key, getattr(cps, key))
            rows.append(row)
            numbers[name][key] = entry
    table = Table(
        "The five critical points of §5.9 on the 45° tether (rim attachment, |v⁻| = 1 m/s): the "
        "impulse-model bounce (eqs. 5.7–5.8, 5.15) against the geometric prediction (points 1–4: "
        "energy ellipse and line of action; point 5: normalised Tissot coordinates). Points 4 and "
        "5 are evaluated at α = 90°.",
        [
            "puck",
            "critical point",
            "condition",
            "α (deg)",
            "deflection (deg)",
            "speed ratio |v⁺|/|v⁻|",
            "v_r⁺ (m/s)",
            "φ̇⁺ (rad/s)",
            "geometric v_r⁺ (m/s)",
            "geometric φ̇⁺ (rad/s)",
            "max |difference|",
            "rotational share of KE⁺",
        ],
        rows,
    )
    return table, numbers


def extrema_table(pucks: dict[str, Puck]) -> tuple[Table, dict[str, Any]]:
    """Extremal offsets on the 45° tether, numerical against closed form.

    Parameters
    ----------
    pucks : dict of str to Puck

    Returns
    -------
    table : Table
    numbers : dict
        Per puck the numerical offsets (deg) of maximal and minimal deflection and of maximal
        deceleration, and the closed-form one of eq. (5.10).
    """
    rows: list[list[Any]] = []
    numbers: dict[str, Any] = {}
    for name, p in pucks.items():
        num_decel = extremal_offset(p, TETHER_45, "max_deceleration")
        num_min = extremal_offset(p, TETHER_45, "min_deflection")
        num_max = extremal_offset(p, TETHER_45, "max_deflection")
        closed = maximal_deceleration(p, TETHER_45).offset_angles[0]
        rows.append([name, deg(num_max), 0.0, deg(num_min), 90.0, deg(num_decel), deg(closed)])
        numbers[name] = {
            "numerical_max_deflection_alpha_deg": deg(num_max),
            "numerical_min_deflection_alpha_deg": deg(num_min),
            "numerical_max_deceleration_alpha_deg": deg(num_decel),
            "closed_form_max_deceleration_alpha_deg": deg(closed),
        }
    table = Table(
        "Extremal offsets on the 45° tether found numerically over α ∈ [0°, 180°] (grid + bounded "
        "minimisation) against the closed forms of §5.5 and eq. (5.10).",
        [
            "puck",
            "max deflection α, numerical (deg)",
            "closed form (deg)",
            "min deflection α, numerical (deg)",
            "closed form (deg)",
            "max deceleration α, numerical (deg)",
            "closed form arcsin√(I/(mR²)) (deg)",
        ],
        rows,
    )
    return table, numbers


def worked_example_tables(disk: Puck) -> tuple[list[Table], dict[str, Any], ImpliedRadius]:
    """The worked example of §5.6.1–5.6.2, printed against computed, and the implied radius.

    Parameters
    ----------
    disk : Puck
        The rim-tethered disk.

    Returns
    -------
    tables : list of Table
        The example and the radius intervals.
    numbers : dict
        Per printed case (``"e=1"``, ``"e=0.66"``): printed and computed ``v_r⁺`` (m/s) and
        ``φ̇⁺`` (rad/s), the energy ratio and the realised restitution at the attachment point.
    implied : ImpliedRadius
    """
    implied = implied_puck_radius()
    rows: list[list[Any]] = []
    numbers: dict[str, Any] = {}
    for e, (vr_printed, w_printed) in PRINTED_WORKED_EXAMPLE.items():
        res = worked_example(e, disk)
        rows.append([e, vr_printed, res.v_r, w_printed, res.omega, res.kinetic_energy_ratio])
        numbers[f"e={e:g}"] = {
            "printed_v_r": vr_printed,
            "v_r": res.v_r,
            "printed_omega": w_printed,
            "omega": res.omega,
            "kinetic_energy_ratio": res.kinetic_energy_ratio,
            "attachment_restitution": -res.attachment_velocity_after
            / res.attachment_velocity_before,
            "v_r_ratio": res.v_r / res.speed,
        }
    example = Table(
        "Worked example of §5.6.1–5.6.2 (inline tether, offset perpendicular to the tether, "
        f"v_r⁻ = 1 m/s, no spin, solid disk of R = {disk.radius:g} m tethered at its rim): printed "
        "against computed.",
        [
            "e",
            "printed v_r⁺ (m/s)",
            "computed v_r⁺ (m/s)",
            "printed φ̇⁺ (rad/s)",
            "computed φ̇⁺ (rad/s)",
            "KE⁺/KE⁻",
        ],
        rows,
    )
    radius = Table(
        "Puck radius implied by the printed spins (each rounded to 2 decimals): "
        "|φ̇⁺| = (1 + e) v_r⁻ / ((1 + I/(mR²)) R).",
        ["case", "R low (m)", "R high (m)"],
        [[f"e = {e:g}", lo, hi] for e, (lo, hi) in implied.intervals.items()]
        + [["both (intersection)", implied.low, implied.high]],
    )
    return [example, radius], numbers, implied
