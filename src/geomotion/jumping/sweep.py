"""A sweep point for jump studies (figs. 6.5–6.8): a pure function of (configuration, seed)."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from geomotion.errors import InvalidParameterError
from geomotion.jumping.model import Jumper
from geomotion.jumping.regimes import DEFAULT_AIMING_TOLERANCE
from geomotion.jumping.simulate import PHASE_NAMES, JumpResult, simulate_jump
from geomotion.validation import finite_scalar

__all__ = ["jump_sweep_point"]

_FIELDS = (
    "mass",
    "gravity",
    "rear_lower_length",
    "rear_upper_length",
    "front_leg_length",
    "knee_stiffness",
    "knee_angle",
    "front_leg_angle",
)
_PLACEMENTS = ("front_leg_angle", "front_leg_angle_deg", "aim_angle", "aim_angle_deg")
_OPTIONS = (
    "stiffness_ratio",
    "front_leg_angle_deg",
    "aim_angle",
    "aim_angle_deg",
    "front_leg",
    "hypothetical",
    "rtol",
    "aiming_tolerance_deg",
)


def _jumper(config: Mapping[str, Any]) -> Jumper:
    unknown = sorted(set(config) - set(_FIELDS) - set(_OPTIONS))
    if unknown:
        allowed = ", ".join(sorted(set(_FIELDS) | set(_OPTIONS)))
        raise InvalidParameterError(
            f"unknown jump sweep key(s) {', '.join(unknown)}; allowed: {allowed}"
        )
    placements = [k for k in _PLACEMENTS if config.get(k) is not None]
    if len(placements) > 1:
        raise InvalidParameterError(
            f"give at most one of {', '.join(_PLACEMENTS)} (got {', '.join(placements)})"
        )
    if config.get("stiffness_ratio") is not None and config.get("knee_stiffness") is not None:
        raise InvalidParameterError("give either `stiffness_ratio` or `knee_stiffness`, not both")
    fields: dict[str, Any] = {
        k: config[k] for k in _FIELDS if k != "front_leg_angle" and config.get(k) is not None
    }
    if config.get("front_leg_angle") is not None:
        fields["front_leg_angle"] = config["front_leg_angle"]
    elif config.get("front_leg_angle_deg") is not None:
        deg = finite_scalar(config["front_leg_angle_deg"], "front_leg_angle_deg")
        fields["front_leg_angle"] = math.radians(deg)
    if config.get("aim_angle") is not None or config.get("aim_angle_deg") is not None:
        if config.get("aim_angle") is not None:
            aim = finite_scalar(config["aim_angle"], "aim_angle")
        else:
            aim = math.radians(finite_scalar(config["aim_angle_deg"], "aim_angle_deg"))
        jumper = Jumper.from_aim_angle(aim, **fields)
    else:
        jumper = Jumper(**fields)
    if config.get("stiffness_ratio") is not None:
        jumper = jumper.with_stiffness_ratio(config["stiffness_ratio"])
    return jumper


def _outputs(result: JumpResult, prefix: str = "") -> dict[str, Any]:
    durations = {name: 0.0 for name in PHASE_NAMES[:-1]}
    for phase in result.phases:
        durations[phase.name] += phase.duration
    row: dict[str, Any] = {
        "jump_type": result.jump_type,
        "success": result.success,
        "launch_angle_deg": result.launch_angle_deg,
        "takeoff_speed": result.takeoff_speed,
        "takeoff_vx": float(result.takeoff_velocity[0]),
        "takeoff_vy": float(result.takeoff_velocity[1]),
        "apex_height": result.apex_height,
        "distance": result.distance,
        "takeoff_time": result.takeoff_time,
        "flight_time": result.flight_time,
        "phase_sequence": ">".join(result.phase_sequence),
    }
    row.update({f"{name}_duration": d for name, d in durations.items()})
    return {f"{prefix}{k}": v for k, v in row.items()}


def jump_sweep_point(config: dict[str, Any], seed: int) -> dict[str, Any]:
    """One row of a jump parameter sweep (figs. 6.5–6.8), for :func:`geomotion.sweeps.run_sweep`.

    A pure, deterministic function of ``config`` (the model has no randomness; ``seed`` is
    accepted for the sweep protocol and does not change the result).

    Parameters
    ----------
    config : dict
        Any :class:`~geomotion.jumping.Jumper` field (``mass``, ``gravity``,
        ``rear_lower_length``, ``rear_upper_length``, ``front_leg_length``, ``knee_stiffness``,
        ``knee_angle``, ``front_leg_angle``), plus: ``stiffness_ratio`` (``ρ``, instead of
        ``knee_stiffness``), ``front_leg_angle_deg`` or ``aim_angle`` / ``aim_angle_deg``
        (instead of ``front_leg_angle``), ``front_leg`` (bool, default True; False simulates
        only the hypothetical unsupported jump), ``hypothetical`` (bool, default True: also
        simulate the hypothetical unsupported jump from the same start, columns prefixed
        ``hypothetical_``), ``rtol`` and ``aiming_tolerance_deg`` (default 1).
    seed : int
        Sweep seed (unused by the deterministic model).

    Returns
    -------
    dict
        Flat JSON-safe row: every resolved input (SI, angles in rad and degrees, ``ρ``), the
        initial-reaction test, the aim angle, and the outcomes (jump type, launch angle, take-off
        speed and velocity, apex height, distance, take-off and flight times, phase sequence and
        the time spent in each phase).

    Raises
    ------
    InvalidParameterError
        On an unknown key or a bad parameter.
    """
    if not isinstance(config, Mapping):
        raise InvalidParameterError(f"`config` must be a mapping (got {type(config).__name__})")
    jumper = _jumper(config)
    front_leg = bool(config.get("front_leg", True))
    hypothetical = bool(config.get("hypothetical", True))
    rtol = config.get("rtol", 1e-10)
    tol_deg = config.get("aiming_tolerance_deg")
    tol = (
        DEFAULT_AIMING_TOLERANCE
        if tol_deg is None
        else math.radians(finite_scalar(tol_deg, "aiming_tolerance_deg"))
    )
    described = jumper.to_dict()
    row: dict[str, Any] = {k: v for k, v in described.items() if not isinstance(v, list)}
    row["front_foot_x"] = described["front_foot_position"][0]
    row["initial_body_x"], row["initial_body_y"] = described["initial_body_position"]
    row["front_leg"] = front_leg
    result = simulate_jump(jumper, front_leg=front_leg, rtol=rtol, aiming_tolerance=tol)
    row["initial_front_reaction"] = result.initial_front_reaction
    row.update(_outputs(result))
    if hypothetical and front_leg:
        alone = simulate_jump(jumper, front_leg=False, rtol=rtol, aiming_tolerance=tol)
        row.update(_outputs(alone, "hypothetical_"))
    return row
