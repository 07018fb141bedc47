"""User-written system specifications in TOML (planar serial chains)."""

from __future__ import annotations

import tomllib
from collections.abc import Mapping
from dataclasses import astuple
from functools import partial
from pathlib import Path
from typing import TYPE_CHECKING, Any

from geomotion.errors import InvalidParameterError, SpecificationError

if TYPE_CHECKING:  # sympy loads when a chain is built
    from geomotion.mechanics import Mechanism

__all__ = ["load_system_file", "chain_from_spec", "number_field"]


def number_field(
    table: Mapping[str, Any], key: str, where: str, default: float | None = None
) -> float:
    """``table[key]`` as a float (``default`` if absent); a clear error if not a number.

    Parameters
    ----------
    table : mapping
        A parsed TOML table.
    key : str
        The entry.
    where : str
        Where the table is, for the message.
    default : float, optional
        Value when the entry is absent; required otherwise.

    Returns
    -------
    float
        The entry's value.
    """
    if key not in table:
        if default is None:
            raise SpecificationError(f"{where}: missing '{key}'")
        return default
    value = table[key]
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise SpecificationError(f"{where}: '{key}' must be a number, got {value!r}")
    return float(value)


def chain_from_spec(spec: dict[str, Any], source: str = "spec") -> Mechanism:
    """Build a planar serial chain from a parsed TOML table.

    Format::

        name = "my-arm"            # optional
        description = "..."        # optional
        tip_mass = 0.5             # kg, optional
        [[links]]                  # one table per link, base first
        length = 0.4               # m, > 0
        mass = 1.2                 # kg, ≥ 0
        com = 0.2                  # m from the proximal joint, optional (length/2)
        inertia = 0.016            # kg·m² about the COM, optional (m L²/12)
        [bounds]                   # optional joint bounds, rad
        lower = [-3.0, -2.5]
        upper = [3.0, 2.5]

    Parameters
    ----------
    spec : dict
        The parsed TOML table (format above).
    source : str
        Name of the table in error messages (e.g. the file).

    Returns
    -------
    Mechanism
        A planar serial chain (:func:`~geomotion.mechanics.planar_serial_chain`).
    """
    from geomotion.mechanics import Link, planar_serial_chain
    from geomotion.mechanics.mechanism_snapshot import cached_mechanism

    if not isinstance(spec, Mapping):
        what = type(spec).__name__
        raise SpecificationError(f"{source}: a system spec must be a table, got {what}")
    kind = spec.get("type", "serial-chain")
    if kind != "serial-chain":
        raise SpecificationError(f"{source}: unsupported type {kind!r} (supported: serial-chain)")
    raw_links = spec.get("links")
    if not isinstance(raw_links, list) or not raw_links:
        raise SpecificationError(f"{source}: needs at least one [[links]] table")
    links = []
    for i, table in enumerate(raw_links, start=1):
        if not isinstance(table, dict):
            raise SpecificationError(f"{source}: link {i} must be a table")
        where = f"{source}: link {i}"
        length = number_field(table, "length", where)
        mass = number_field(table, "mass", where)
        com = number_field(table, "com", where, length / 2.0)
        inertia = number_field(table, "inertia", where, mass * length**2 / 12.0)
        try:
            links.append(Link(length, mass, com, inertia))
        except InvalidParameterError as exc:
            raise SpecificationError(f"{where}: {exc}") from exc
    tip = number_field(spec, "tip_mass", source, 0.0)
    bounds = spec.get("bounds", {})
    if not isinstance(bounds, dict):
        raise SpecificationError(f"{source}: [bounds] must be a table")
    if all(link.mass == 0 and link.inertia == 0 for link in links) and tip == 0:
        raise SpecificationError(f"{source}: a chain with no mass has no mass matrix")
    name = str(spec.get("name", Path(source).stem))
    description = str(spec.get("description", ""))
    lower, upper = bounds.get("lower"), bounds.get("upper")
    build = partial(
        planar_serial_chain,
        name,
        links,
        tip_mass=tip,
        description=description,
        lower=lower,
        upper=upper,
    )
    # the snapshot's key holds everything the chain is built from (a valid chain's only)
    label = "chain:" + repr((name, description, [astuple(x) for x in links], tip, lower, upper))
    try:
        return cached_mechanism(label, {}, build)
    except InvalidParameterError as exc:
        raise SpecificationError(f"{source}: {exc}") from exc


def load_system_file(path: str | Path, params: Mapping[str, float] | None = None) -> Mechanism:
    """Read a TOML system file; malformed files raise :class:`SpecificationError`.

    Parameters
    ----------
    path : str or Path
        A ``.toml`` file in the format of :func:`chain_from_spec`.
    params : mapping of str to float, optional
        Numbers of the file to override (``tip_mass``, ``links.K.length``, ``links.K.mass``,
        ``links.K.com``, ``links.K.inertia``; :mod:`geomotion.systems.overrides`): the chain
        is the one the edited file would describe, its name included.

    Returns
    -------
    Mechanism
        The chain it describes.

    Raises
    ------
    SpecificationError
        An unreadable or malformed file, or a value (overridden or not) outside its range; an
        override's message starts ``FILE with NAME=VALUE``.
    InvalidParameterError
        An override's name the file does not have (the message lists those it has) or a value
        that is not a finite number.
    """
    p = Path(path)
    spec = _read_spec(p)
    if not params:
        return chain_from_spec(spec, str(p))
    from geomotion.systems.overrides import chain_parameter_paths, override_file_numbers

    paths = chain_parameter_paths(spec)
    if paths is None:  # not a chain: building it says what is wrong
        return chain_from_spec(spec, str(p))
    edited, where = override_file_numbers(spec, params, paths, str(p))
    return chain_from_spec(edited, where)


def _read_spec(p: Path) -> dict[str, Any]:
    """The parsed document of a system file; every reading failure is one message."""
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as exc:
        raise SpecificationError(f"cannot read system file {p}: {exc.strerror}") from exc
    except UnicodeDecodeError as exc:
        raise SpecificationError(
            f"system file {p} is not UTF-8 text (byte {exc.start}): a TOML file is expected"
        ) from exc
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise SpecificationError(f"malformed TOML in {p}: {exc}") from exc
