"""Figs. 5.15–5.17: the predictions the air-table experiments were compared against."""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.impact import Puck, bounce, bounce_sweep, convergence_study, deadspin_offsets
from geomotion.plots.impact import DeflectionCurve, experiment_comparison_figure
from geomotion.studies.impact._common import (
    INLINE,
    TETHER_45,
    claims_paragraph,
    deg,
    stated,
)
from geomotion.studies.section import Claim, FigureItem, Section, Table

__all__ = ["experiment_comparison_study"]

RESTITUTIONS = (1.0, 0.8, 0.66)
"""Coefficients of restitution of the fig. 5.15 curves."""


def _deflection(puck: Puck, alpha: Any, psi: Any, **kw: float) -> FloatArray:
    sweep = bounce_sweep(puck, offset_angle=alpha, tether_angle=psi, **kw)
    return np.asarray(sweep.deflection_deg, dtype=float)


def _tether_curves(center: Puck, n: int) -> tuple[list[DeflectionCurve], FloatArray, FloatArray]:
    """Fig. 5.15: centred tether, deflection against β = 90° − ψ for each ``e``."""
    beta = np.linspace(0.0, math.pi / 2, n)[1:]  # β = 0: grazing, no bounce
    curves = []
    elastic = np.empty(0)
    for e, colour, ls in zip(RESTITUTIONS, ("C0", "C1", "C3"), ("-", "--", "-."), strict=True):
        d = _deflection(center, 0.0, math.pi / 2 - beta, restitution_coefficient=e)
        elastic = d if e == 1.0 else elastic
        curves.append(DeflectionCurve(f"centred tether, e = {e:g}", beta, d, colour, ls))
    return curves, beta, elastic


def _offset_curves(
    pucks: dict[str, Puck], n: int, spin: float
) -> tuple[list[DeflectionCurve], dict[str, FloatArray]]:
    """Fig. 5.16: 45° tether, deflection against ``α`` (elastic with a spin band, and e = 0.66)."""
    alpha = np.linspace(0.0, math.pi, n)
    curves = []
    data: dict[str, FloatArray] = {}
    for (name, p), colour in zip(pucks.items(), ("C0", "C2"), strict=True):
        d1 = _deflection(p, alpha, TETHER_45)
        d2 = _deflection(p, alpha, TETHER_45, restitution_coefficient=0.66)
        lo_hi = np.stack([_deflection(p, alpha, TETHER_45, spin=s) for s in (-spin, spin)])
        band = (np.min(lo_hi, axis=0), np.max(lo_hi, axis=0))
        data[name], data[f"{name}_e066"] = d1, d2
        label = f"{name}, e = 1 (band: pre-spin ±{spin:g} rad/s)"
        curves.append(DeflectionCurve(label, alpha, d1, colour, "-", band))
        curves.append(DeflectionCurve(f"{name}, e = 0.66", alpha, d2, colour, "--"))
    return curves, data


def _tables(pucks: dict[str, Puck], center: Puck, dead: Any) -> list[Table]:
    t_rows: list[list[Any]] = []
    for b in (15.0, 30.0, 45.0, 60.0, 75.0, 90.0):
        row: list[Any] = [b, 2.0 * b]
        for e in RESTITUTIONS:
            psi = math.radians(90.0 - b)
            row.append(bounce(center, psi, 0.0, restitution_coefficient=e).deflection_deg)
        t_rows.append(row)
    o_rows: list[list[Any]] = []
    for a in (0.0, 30.0, 45.0, 60.0, 90.0, 120.0, 135.0, 150.0, 180.0):
        ar = math.radians(a)
        o_rows.append(
            [a]
            + [
                bounce(p, TETHER_45, ar, restitution_coefficient=e).deflection_deg
                for p in pucks.values()
                for e in (1.0, 0.66)
            ]
        )
    return [
        Table(
            "Fig. 5.15 prediction: deflection of a puck tethered at its centre of mass against "
            "the tether angle β (from the normal to the velocity; ψ = 90° − β).",
            ["β (deg)", "2:1 line (deg)"] + [f"e = {e:g} (deg)" for e in RESTITUTIONS],
            t_rows,
        ),
        Table(
            "Fig. 5.16 prediction: deflection on the 45° tether against the offset angle α (rim "
            "attachment).",
            [
                "α (deg)",
                "disk, e = 1 (deg)",
                "disk, e = 0.66 (deg)",
                "ring, e = 1",
                "ring, e = 0.66",
            ],
            o_rows,
        ),
        Table(
            "Deadspin test (fig. 5.17): the impulse-model prediction for the disk with the "
            "impulse inline with the velocity and the pin at the radius of gyration "
            "(|v⁻| = 1 m/s).",
            ["quantity", "value", "unit"],
            [
                ["offset α = arcsin √(I/(mR²))", deg(dead.offset_angle), "deg"],
                ["post-impact speed ratio", dead.speed_ratio, "–"],
                ["post-impact spin φ̇⁺", dead.omega, "rad/s"],
                ["time per revolution 2π/|φ̇⁺|", 2.0 * math.pi / abs(dead.omega), "s"],
                ["rotational share of KE⁺", dead.rotational_energy_fraction, "–"],
            ],
        ),
    ]


def _claims(n: dict[str, Any], dead: Any) -> dict[str, Claim]:
    at45 = n["centered_deflection_at_beta45_deg"]
    return {
        "slope": Claim.numeric(
            "centre-of-mass tether: the deflection is twice the tether angle (the 2:1 line)",
            "§5.8, fig. 5.15",
            dissertation=2.0,
            ours=n["centered_slope_deg_per_deg"],
            atol=0.005,
        ),
        "dissipation": Claim.holds(
            "dissipation in the tether puts the deflection below the 2:1 line",
            "§5.8, fig. 5.15",
            condition=at45["e=0.66"] < at45["e=0.8"] < at45["e=1"] <= 90.0 + 1e-9,
            ours=f"at β = 45°: {at45['e=1']:.1f}°, {at45['e=0.8']:.1f}° and {at45['e=0.66']:.1f}° "
            "for e = 1, 0.8, 0.66",
            dissertation="small negative error of the data, attributed to dissipation",
        ),
        "rho850": Claim.holds(
            "at the experiments' ρ > 850 the impulse model is the right reference",
            "§5.8, fig. 5.5",
            condition=n["impulse_error_deg_at_rho_850"] < 0.25,
            ours=f"full-model direction error {n['impulse_error_deg_at_rho_850']:.3f}° at ρ = 850",
            dissertation="experiment in the converged regime (ρ > 850)",
        ),
        "deadspin": Claim.holds(
            "with the pin at the radius of gyration the puck stops and spins in place",
            "§5.8, fig. 5.17",
            condition=bool(dead.deadspin) and dead.rotational_energy_fraction > 1.0 - 1e-9,
            ours=f"speed ratio {dead.speed_ratio:.1e}, spin {abs(dead.omega):.1f} rad/s "
            f"({n['deadspin']['revolution_s']:.2f} s per revolution)",
            dissertation="deadspin: the puck spins in place for more than a revolution",
        ),
    }


def experiment_comparison_study(
    quick: bool = False, puck: Puck | None = None, spin_disturbance: float = 2.0
) -> Section:
    """Figs. 5.15–5.16: the predictions the air-table experiments were compared against.

    Parameters
    ----------
    quick : bool
        Coarser angle grids.
    puck : Puck, optional
        Defaults to the catalogue disk (rim attachment); the ring has ``I = m R²``.
    spin_disturbance : float
        Half-width (rad/s) of the pre-impact spin band of fig. 5.16, standing in for the
        "small rotational disturbance" the dissertation blames for part of its error.

    Returns
    -------
    Section
    """
    t0 = time.perf_counter()
    disk = Puck() if puck is None else puck
    pucks = {"disk": disk, "ring": disk.with_inertia_ratio(1.0)}
    center = disk.at_center()
    n_grid = 91 if quick else 361
    tether_curves, beta, elastic = _tether_curves(center, n_grid)
    offset_curves, offset_data = _offset_curves(pucks, n_grid, spin_disturbance)
    fig = experiment_comparison_figure(tether_curves, offset_curves)
    dead_alpha = float(
        deadspin_offsets([disk.inertia_ratio], attachment_ratio=disk.attachment_ratio).lower[0]
    )
    dead = bounce(disk, INLINE, dead_alpha)
    conv850 = convergence_study(np.array([850.0]), puck=center)
    numbers: dict[str, Any] = {
        "data": "none: the dissertation's measurements are not available; predictions only",
        "centered_slope_deg_per_deg": float(np.polyfit(np.degrees(beta), elastic, 1)[0]),
        "centered_deflection_at_beta45_deg": {
            f"e={e:g}": bounce(center, TETHER_45, 0.0, restitution_coefficient=e).deflection_deg
            for e in RESTITUTIONS
        },
        "disk_45deg_min_deflection_deg": float(np.min(offset_data["disk"])),
        "ring_45deg_min_deflection_deg": float(np.min(offset_data["ring"])),
        "disk_45deg_e066_min_deflection_deg": float(np.min(offset_data["disk_e066"])),
        "impulse_error_deg_at_rho_850": deg(float(conv850.error[0])),
        "deadspin": {
            "alpha_deg": deg(dead.offset_angle),
            "speed_ratio": dead.speed_ratio,
            "omega": dead.omega,
            "revolution_s": 2.0 * math.pi / abs(dead.omega),
        },
        "spin_disturbance_rad_s": float(spin_disturbance),
    }
    claims = _claims(numbers, dead)
    numbers["claims"] = [c.to_dict() for c in claims.values()]
    numbers["runtime_s"] = time.perf_counter() - t0
    return Section(
        title="Predictions for the air-table experiments (figs. 5.15–5.16)",
        paragraphs=_paragraphs(numbers, claims),
        tables=_tables(pucks, center, dead),
        figures=[
            FigureItem(
                "fig_5_15_5_16_experiment_predictions",
                fig,
                "Predictions behind dissertation figs. 5.15–5.16 (no experimental data are "
                "available; curves only). (a) Centre-of-mass tether, tether angle varied: the "
                "elastic prediction is the 2:1 line (deflection = 2β); dissipation "
                "(e = 0.8, 0.66) bends it below, as the dissertation's data did (inset: "
                "deflection − 2β). (b) 45° tether, offset angle varied, disk and ring, elastic "
                "(solid, with the band of a ±"
                f"{spin_disturbance:g} rad/s pre-impact spin) and e = 0.66 (dashed).",
            )
        ],
        numbers=numbers,
        claims=list(claims.values()),
    )


def _paragraphs(n: dict[str, Any], claims: dict[str, Claim]) -> list[str]:
    at45 = n["centered_deflection_at_beta45_deg"]
    spin = n["spin_disturbance_rad_s"]
    return [
        "The dissertation's air-table experiments (§5.8: a puck launched by a pendulum hammer, "
        "filmed at 60 fps) are not available to us, so this section shows only the predictions "
        "they were compared against; nothing here is a measurement.",
        "Fig. 5.15: with the tether at the centre of mass the impulse model is a mirror "
        "reflection of the velocity in the virtual wall, so the deflection is twice the tether "
        "angle β measured from the normal to the velocity — the 2:1 line (fitted slope "
        f"{stated(claims['slope'], '.6f')}). The dissertation attributes the small negative "
        "error of its data to dissipation in the tether; with restitution the prediction indeed "
        f"falls below the line (at β = 45°: {at45['e=0.8']:.1f}° for e = 0.8 and "
        f"{at45['e=0.66']:.1f}° for e = 0.66, against {at45['e=1']:.0f}°).",
        "Fig. 5.16: on the 45° tether with a rim attachment the deflection falls from 90° at "
        f"α = 0° to {n['disk_45deg_min_deflection_deg']:.1f}° (disk) or "
        f"{n['ring_45deg_min_deflection_deg']:.1f}° (ring) at α = 90° and rises back "
        "symmetrically. Dissipation lowers it further (dashed), and a pre-impact spin of "
        f"±{spin:g} rad/s — a stand-in for the rotational disturbance from the hammer and the "
        "slack tether the dissertation mentions — shifts it by the shaded band, most near "
        "α = 90° where the moment arm is largest.",
        "The experiments ran at ρ > 850, where the full spring-tether model's bounce direction "
        f"differs from the impulse model by only {n['impulse_error_deg_at_rho_850']:.2f}°, so "
        "the impulse predictions are the right reference. For the deadspin test (fig. 5.17) "
        "the model predicts zero translational speed and a spin of "
        f"{abs(n['deadspin']['omega']):.1f} rad/s (one revolution in "
        f"{n['deadspin']['revolution_s']:.2f} s) for a 1 m/s approach "
        "with the pin at the radius of gyration, consistent with the reported puck that spins "
        "in place for more than a revolution.",
        claims_paragraph(list(claims.values())),
    ]
