"""``--param NAME=VALUE`` for user TOML systems: which numbers of a file can be overridden.

A parameter of a TOML file is one of its numbers, named by where it is in the file:

* fixed-base chain: ``tip_mass``; per link ``links.K.length``, ``links.K.mass``,
  ``links.K.com`` and ``links.K.inertia``;
* locomotor chain: the ``[locomotor]`` table's numbers under their own key, as for the
  catalogue locomotors — ``density`` (ideal fluids), ``drag`` and ``drag_ratio`` (viscous),
  ``panels`` (``ideal-fluid-coupled``); per link ``links.K.length``, ``links.K.mass``,
  ``links.K.inertia`` and, where the link has them in the file, the list entries
  ``links.K.semi_axes.I`` (I = 1, 2: ``a``, ``b``) and ``links.K.added_mass.I`` (I = 1 to 3:
  surge, sway, rotation) of the media that use them.

``K`` counts the ``[[links]]`` tables from 1 in file order, as the file's error messages do
("link 2"). An optional key the file leaves out (``com``, ``inertia``, ``mass``, ``panels``,
…) can be set too: overriding a number is exactly writing it into the file, so the defaults
that depend on it (``com = length/2``, ``inertia = m L²/12``) follow as they would there.
Words (``name``, ``medium``, ``frame``) and ranges (``bounds``, ``shape_range``) are not
parameters. A medium's number that the medium does not use (``drag`` of an ideal fluid) is
refused rather than silently ignored.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from geomotion.errors import InvalidParameterError

__all__ = [
    "chain_parameter_paths",
    "locomotor_parameter_paths",
    "override_file_numbers",
    "toml_parameters",
]

KeyPath = tuple[str | int, ...]

_CHAIN_LINK_KEYS = ("length", "mass", "com", "inertia")
_LOCOMOTOR_LINK_KEYS = ("length", "mass", "inertia")
#: the [locomotor] table's numbers each medium uses
_MEDIUM_KEYS = {
    "vacuum": (),
    "ideal-fluid": ("density",),
    "ideal-fluid-coupled": ("density", "panels"),
    "viscous": ("drag", "drag_ratio"),
}
#: the per-link lists each medium uses, with their lengths
_MEDIUM_LISTS = {
    "ideal-fluid": (("semi_axes", 2), ("added_mass", 3)),
    "ideal-fluid-coupled": (("semi_axes", 2),),
}


def _link_tables(spec: Mapping[str, Any]) -> list[dict[str, Any]] | None:
    """The ``[[links]]`` tables, or None when the file's structure is not that of a chain."""
    links = spec.get("links") if isinstance(spec, Mapping) else None
    if not isinstance(links, list) or not links or not all(isinstance(t, dict) for t in links):
        return None
    return links


def _value_at(spec: Mapping[str, Any], path: KeyPath) -> Any:
    node: Any = spec
    for part in path:
        try:
            node = node[part]
        except (KeyError, IndexError, TypeError):
            return None
    return node


def _number_or_none(value: Any) -> float | None:
    if isinstance(value, bool) or not isinstance(value, int | float):
        return None
    return float(value)


def chain_parameter_paths(spec: Mapping[str, Any]) -> dict[str, KeyPath] | None:
    """The parameters of a fixed-base chain file and where each is in the parsed document.

    Parameters
    ----------
    spec : mapping
        The parsed TOML document (format of :func:`~geomotion.systems.chain_from_spec`).

    Returns
    -------
    dict of str to tuple, or None
        ``NAME → key path`` (module docstring), in file order; None when the document has no
        well-formed ``[[links]]`` tables (then building it reports what is wrong).
    """
    links = _link_tables(spec)
    if links is None:
        return None
    out: dict[str, KeyPath] = {"tip_mass": ("tip_mass",)}
    for k in range(len(links)):
        for key in _CHAIN_LINK_KEYS:
            out[f"links.{k + 1}.{key}"] = ("links", k, key)
    return out


def locomotor_parameter_paths(spec: Mapping[str, Any]) -> dict[str, KeyPath] | None:
    """The parameters of a locomotor chain file and where each is in the parsed document.

    Parameters
    ----------
    spec : mapping
        The parsed TOML document (format of
        :func:`~geomotion.systems.locomotors.locomotor_from_spec`).

    Returns
    -------
    dict of str to tuple, or None
        ``NAME → key path`` (module docstring), in file order; None when the document has no
        ``[locomotor]`` table, no known medium or no well-formed ``[[links]]`` tables (then
        building it reports what is wrong).
    """
    links = _link_tables(spec)
    table = spec.get("locomotor") if isinstance(spec, Mapping) else None
    medium = table.get("medium", "vacuum") if isinstance(table, dict) else None
    if links is None or not isinstance(medium, str) or medium not in _MEDIUM_KEYS:
        return None
    out: dict[str, KeyPath] = {key: ("locomotor", key) for key in _MEDIUM_KEYS[medium]}
    for k, link in enumerate(links):
        for key in _LOCOMOTOR_LINK_KEYS:
            out[f"links.{k + 1}.{key}"] = ("links", k, key)
        for key, size in _MEDIUM_LISTS.get(medium, ()):
            value = link.get(key)
            if isinstance(value, list) and len(value) == size:
                for i in range(size):
                    out[f"links.{k + 1}.{key}.{i + 1}"] = ("links", k, key, i)
    return out


def _described(names: list[str], count: int) -> str:
    """The names with the per-link ones folded into ``links.K.…`` (``K = 1 to N``)."""
    plain: list[str] = []
    patterns: dict[str, list[int]] = {}
    for name in names:
        parts = name.split(".")
        if parts[0] == "links" and len(parts) > 2:
            patterns.setdefault(".".join(["links", "K", *parts[2:]]), []).append(int(parts[1]))
        else:
            plain.append(name)
    every = list(range(1, count + 1))
    for pattern, ks in patterns.items():
        plain.append(pattern if ks == every else f"{pattern} (K = {', '.join(map(str, ks))})")
    return ", ".join(plain) + f" for links K = 1 to {count}"


def _unused(spec: Mapping[str, Any], name: str) -> str:
    """Why a medium's number is not a parameter of this file ("" for other names)."""
    table = spec.get("locomotor")
    if not isinstance(table, dict) or not any(name in keys for keys in _MEDIUM_KEYS.values()):
        return ""
    users = [medium for medium, keys in _MEDIUM_KEYS.items() if name in keys]
    medium = table.get("medium", "vacuum")
    return f" (its medium is {medium}; {name} applies to {' and '.join(users)})"


def _exact(number: float) -> str:
    """``number`` as typed where it is a whole number (``-1``), else its shortest exact form."""
    return str(int(number)) if number.is_integer() and abs(number) < 1e16 else repr(number)


def _checked_number(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise InvalidParameterError(f"parameter {name} must be a number, got {value!r}")
    number = float(value)
    if not math.isfinite(number):
        raise InvalidParameterError(f"parameter {name} must be a finite number, got {number}")
    return number


def override_file_numbers(
    spec: Mapping[str, Any],
    params: Mapping[str, Any],
    paths: Mapping[str, KeyPath],
    source: str,
) -> tuple[dict[str, Any], str]:
    """A copy of ``spec`` with the numbers ``params`` names written in, as if edited.

    Parameters
    ----------
    spec : mapping
        The parsed TOML document.
    params : mapping of str to float
        ``NAME → value`` (module docstring for the names).
    paths : mapping of str to tuple
        The names the file accepts (:func:`chain_parameter_paths` or
        :func:`locomotor_parameter_paths`).
    source : str
        The file's path, for the messages and the default name (its stem).

    Returns
    -------
    spec : dict
        The edited copy; its ``name`` is the file's own (or its stem), so the result carries
        the same name as the edited file would.
    where : str
        ``"FILE with NAME=VALUE, …"``, naming the overrides in the builder's messages.

    Raises
    ------
    InvalidParameterError
        An unknown name (the message lists the file's parameters) or a value that is not a
        finite number.
    """
    out = copy.deepcopy(dict(spec))
    out.setdefault("name", Path(source).stem)
    notes = []
    for name, value in params.items():
        if name not in paths:
            links = _link_tables(spec) or []
            raise InvalidParameterError(
                f"{Path(source).name} has no parameter {name!r}{_unused(spec, name)}; "
                f"parameters: {_described(list(paths), len(links))}"
            )
        number = _checked_number(name, value)
        *head, last = paths[name]
        node: Any = out
        for part in head:
            node = node.setdefault(part, {}) if isinstance(part, str) else node[part]
        node[last] = number
        notes.append(f"{name}={_exact(number)}")
    return out, f"{source} with {', '.join(notes)}"


def toml_parameters(path: str | Path) -> dict[str, float | None]:
    """Every parameter a TOML system file accepts, with its value in the file.

    Parameters
    ----------
    path : str or Path
        A fixed-base chain or a locomotor chain file (one with a ``[locomotor]`` table).

    Returns
    -------
    dict of str to float or None
        ``NAME → value`` in file order; None where the file leaves the key out (the format's
        default applies) or holds something other than a number there (building it refuses).

    Raises
    ------
    GeomotionError
        :class:`SpecificationError` when the file cannot be read or is not a chain; the
        model's own error when it refuses a value of the file (the file is built first).
    """
    from geomotion.errors import SpecificationError
    from geomotion.systems.locomotors import read_locomotor_file

    spec = read_locomotor_file(str(path))
    is_locomotor = "locomotor" in spec
    paths = locomotor_parameter_paths(spec) if is_locomotor else chain_parameter_paths(spec)
    if paths is None:
        kind = "locomotor chain" if is_locomotor else "serial chain"
        raise SpecificationError(f"{Path(path).name} is not a well-formed {kind} file")
    # build it: a file whose numbers the model refuses (a NaN length) is refused here too
    if is_locomotor:
        from geomotion.systems.locomotors import get_locomotor

        get_locomotor(str(path))
    else:
        from geomotion.systems import get_system

        get_system(str(path))
    return {name: _number_or_none(_value_at(spec, where)) for name, where in paths.items()}
