"""The options every fixed-base command takes for a URDF robot, and the loader using them."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import click

from geomotion.cli.common import F, apply_options, parse_params
from geomotion.errors import InvalidParameterError

__all__ = ["ROBOT_OPTION_NAMES", "robot_options", "load_fixed_base"]

ROBOT_OPTION_NAMES = ("tip", "root", "joints", "lock", "no_gravity", "gravity", "effort_weighted")


def robot_options(func: F) -> F:
    """Add the URDF-robot options to a command.

    ``--tip``, ``--root``, ``--joints``, ``--lock``, ``--gravity``/``--no-gravity`` and
    ``--effort-weighted``.
    """
    options = [
        click.option("--tip", help="robot: end-effector link (default: the catalogue's)"),
        click.option("--root", help="robot: link held fixed as the base"),
        click.option("--joints", help="robot: joints to plan for, J1,J2,… (coordinate order)"),
        click.option(
            "--lock", multiple=True, help="robot: hold joint NAME=VALUE fixed (rad or m; repeat)"
        ),
        click.option("--gravity", type=float, help="robot: gravity, m/s² [default: 9.81]"),
        click.option(
            "--no-gravity",
            is_flag=True,
            help="robot: inertial geometry only (∫‖τ‖² = IC_τ, the dissertation's setting)",
        ),
        click.option(
            "--effort-weighted",
            is_flag=True,
            help="robot: weight torques by the URDF effort limits, W = diag(1/τ_max²)",
        ),
    ]
    return apply_options(options, func)


def _robot_keywords(options: dict[str, Any]) -> dict[str, Any]:
    """:func:`~geomotion.robots.load_robot` keywords from the parsed options (popped)."""
    values = {name: options.pop(name, None) for name in ROBOT_OPTION_NAMES}
    keywords: dict[str, Any] = {}
    for name in ("tip", "root"):
        if values[name] is not None:
            keywords[name] = values[name]
    if values["joints"]:
        keywords["joints"] = [j.strip() for j in values["joints"].split(",") if j.strip()]
    if values["lock"]:
        keywords["lock"] = parse_params(values["lock"])
    if values["no_gravity"] and values["gravity"] is not None:
        raise InvalidParameterError("give --gravity or --no-gravity, not both")
    if values["no_gravity"]:
        keywords["gravity"] = 0.0
    elif values["gravity"] is not None:
        keywords["gravity"] = values["gravity"]
    if values["effort_weighted"]:
        keywords["effort_weighted"] = True
    return keywords


def load_fixed_base(system: str, params: Sequence[str], options: dict[str, Any]) -> Any:
    """The system of a fixed-base command, with ``--param`` and the robot options.

    Parameters
    ----------
    system : str
        Catalogue name, TOML file, robot name or URDF file.
    params : sequence of str
        ``--param NAME=VALUE`` items (mechanisms and TOML chains).
    options : dict
        The command's parsed options; the robot options are removed from it.

    Returns
    -------
    FixedBaseSystem
    """
    from geomotion.systems import get_system, is_robot_name

    keywords = _robot_keywords(options)
    if not is_robot_name(system):
        if keywords:
            given = ", ".join(f"--{k.replace('_', '-')}" for k in keywords)
            raise InvalidParameterError(f"{given}: only for URDF robots, not {system!r}")
        return get_system(system, parse_params(params))
    if params:
        raise InvalidParameterError(
            "--param does not apply to robots: use --gravity, --lock, --tip, --root, --joints"
        )
    from geomotion.robots import load_robot

    return load_robot(system, **keywords)
