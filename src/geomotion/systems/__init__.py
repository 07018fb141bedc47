"""Named systems of the dissertation and user-written TOML specifications."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

from geomotion.errors import InvalidParameterError, UnknownSystemError
from geomotion.mechanics import Mechanism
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
    "get_system",
    "list_systems",
    "load_system_file",
]


def get_system(name: str, params: Mapping[str, float] | None = None) -> Mechanism:
    """A catalogue system by name, or a user system from a ``.toml`` file path."""
    if name in CATALOGUE:
        return build_system(name, params)
    if name.endswith(".toml") or Path(name).is_file():
        if params:
            raise InvalidParameterError("parameters of a TOML system are set in its file")
        return load_system_file(name)
    known = ", ".join(sorted(CATALOGUE))
    raise UnknownSystemError(f"unknown system {name!r}; known systems: {known} (or a .toml file)")
