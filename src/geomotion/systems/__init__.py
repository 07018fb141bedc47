"""Named systems of the dissertation and user-written TOML specifications."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from geomotion.errors import InvalidParameterError, UnknownSystemError
from geomotion.mechanics import FixedBaseSystem
from geomotion.systems.catalogue import CATALOGUE, CatalogueEntry, build_system
from geomotion.systems.listing import SystemInfo, SystemListing, list_systems
from geomotion.systems.spec import chain_from_spec, load_system_file

__all__ = [
    "CATALOGUE",
    "CatalogueEntry",
    "build_system",
    "chain_from_spec",
    "SystemInfo",
    "SystemListing",
    "as_mechanism",
    "get_system",
    "is_robot_name",
    "list_systems",
    "load_system_file",
]


def get_system(name: str, params: Mapping[str, float] | None = None) -> FixedBaseSystem:
    """A fixed-base system by name: a mechanism, a ``.toml`` chain, or a robot (URDF).

    Robots are the :data:`~geomotion.robots.ROBOTS` names and ``.urdf`` paths.

    Parameters
    ----------
    name : str
        A name of :data:`CATALOGUE` (``geomotion systems`` lists them) or the path of a TOML
        file describing a planar serial chain.
    params : mapping of str to float, optional
        Overrides of the catalogue defaults (SI units); for a TOML file, of the file's numbers
        (``tip_mass``, ``links.K.length``, ``links.K.mass``, ``links.K.com``,
        ``links.K.inertia`` with ``K`` counted from 1; :mod:`geomotion.systems.overrides`),
        exactly as if the file were edited.

    Returns
    -------
    FixedBaseSystem
        A :class:`~geomotion.mechanics.Mechanism`, or a :class:`~geomotion.robots.Robot`
        (with its catalogue frames; ``params`` may set ``gravity``, m/s²).

    Raises
    ------
    UnknownSystemError
        ``name`` is neither a catalogue mechanism, a robot nor a readable file; a locomotor's
        name is refused with a pointer to :func:`~geomotion.systems.locomotors.get_locomotor`.
    InvalidParameterError
        An unknown or out-of-range parameter (for a TOML file the message lists the names it
        accepts); a file's value out of range is a
        :class:`~geomotion.errors.SpecificationError` naming ``FILE with NAME=VALUE``.
    """
    if not isinstance(name, str):
        raise UnknownSystemError(
            f"`name` must be a system name or a .toml path (str), got {type(name).__name__}"
        )
    if name in CATALOGUE:
        return build_system(name, params)
    if is_robot_name(name):
        return _robot(name, params)
    from geomotion.systems.locomotors import LOCOMOTORS

    if name in LOCOMOTORS:
        raise UnknownSystemError(
            f"{name!r} is a locomotor, not a fixed-base mechanism: load it with "
            f"get_locomotor({name!r}) (CLI: connection, displacement, field, gait, pacing)"
        )
    if name.endswith(".toml") or Path(name).is_file():
        if params is not None and not isinstance(params, Mapping):
            raise InvalidParameterError(
                f"`params` must be a mapping of parameter names to numbers, got "
                f"{type(params).__name__}"
            )
        return load_system_file(name, params)
    from geomotion.robots.catalogue import ROBOTS

    known = ", ".join(sorted(CATALOGUE))
    raise UnknownSystemError(
        f"unknown system {name!r}; known mechanisms: {known} (or a .toml file); robots: "
        f"{', '.join(ROBOTS)} (or a .urdf file); the "
        f"locomotors ({', '.join(sorted(LOCOMOTORS))}) are loaded with get_locomotor"
    )


def is_robot_name(name: str) -> bool:
    """Whether ``name`` names a catalogue robot or a ``.urdf`` file.

    Parameters
    ----------
    name : str

    Returns
    -------
    bool
    """
    from geomotion.robots.catalogue import ROBOTS

    return name in ROBOTS or name.lower().endswith(".urdf")


def _robot(name: str, params: Mapping[str, float] | None) -> FixedBaseSystem:
    """A robot with its catalogue frames; ``params`` may only set ``gravity``."""
    from geomotion.robots import load_robot

    if params is not None and not isinstance(params, Mapping):
        raise InvalidParameterError(
            f"`params` must be a mapping of parameter names to numbers, got {type(params).__name__}"
        )
    extra = set(params or {}) - {"gravity"}
    if extra:
        raise InvalidParameterError(
            f"unknown parameter(s) {', '.join(sorted(extra))} for robot {name!r}; a robot "
            "takes gravity (m/s²); frames and locks are load_robot's arguments"
        )
    if params and "gravity" in params:
        return load_robot(name, gravity=params["gravity"])
    return load_robot(name)


def as_mechanism(system: Any, name: str = "system") -> FixedBaseSystem:
    """``system`` itself if it is a :class:`Mechanism`; a catalogue name or TOML path resolved.

    Every fixed-base front door accepts either, so ``plan("minitaur", …)`` works like
    ``plan(get_system("minitaur"), …)``.

    Parameters
    ----------
    system : FixedBaseSystem or str
        A mechanism or robot, or a name of :func:`geomotion.systems.get_system`.
    name : str
        The argument's name, for the message.

    Returns
    -------
    FixedBaseSystem

    Raises
    ------
    InvalidParameterError
        Anything else (the message names ``name``); an unknown name raises
        :class:`~geomotion.errors.UnknownSystemError`.
    """
    if isinstance(system, FixedBaseSystem):
        return system
    if isinstance(system, str):
        return get_system(system)
    raise InvalidParameterError(
        f"`{name}` must be a Mechanism or a system name (str), got {type(system).__name__}"
    )
