"""The dissertation's moving-base systems (ch. 4, app. A) and user TOML locomotor chains.

Defaults (Modelling choices in the README): links of length 1 m; the floating snake's links have
m = 1 kg and I = mL²/12; the swimmers' links are ellipses with semi-axes ``a = 0.45 L`` and
``b = a/9`` (leaving a gap of 0.1 L at each joint, so the coupled flow is defined), neutrally
buoyant in a fluid of density 1 kg/m²; the low-Reynolds swimmers have drag 1 N·s/m² per unit
length with lateral/longitudinal ratio 2.
"""

from __future__ import annotations

import math
import os
import tomllib
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from geomotion.errors import InvalidParameterError, SpecificationError, UnknownSystemError
from geomotion.limits import check_file_size
from geomotion.mechanics.coupled_serpenoid import CoupledSerpenoid
from geomotion.mechanics.link_chain import ChainLink, CoupledFluidChain, LinkChain
from geomotion.mechanics.locomotor import COUPLED_PANELS, LINK_SCALE_RANGE, MIN_PANELS, Locomotor
from geomotion.mechanics.media import MEDIA, Medium
from geomotion.mechanics.serpenoid import (
    CONTACT_MODES,
    CONTACT_SCALE,
    CONTACT_SMOOTHING,
    Serpenoid,
)
from geomotion.systems.spec import number_field as _number

__all__ = [
    "LOCOMOTORS",
    "MAX_TOML_BYTES",
    "PARAMETER_MAGNITUDE",
    "LocomotorEntry",
    "build_locomotor",
    "get_locomotor",
    "locomotor_from_spec",
    "read_locomotor_file",
]

Param = float | str

#: largest locomotor file read (``GEOMOTION_MAX_TOML_BYTES``): 1 MiB holds thousands of links
MAX_TOML_BYTES = 2**20
#: a catalogue parameter's magnitude at most (SI); the models check tighter ranges of their own
PARAMETER_MAGNITUDE = 1e12


@dataclass(frozen=True)
class LocomotorEntry:
    """A catalogue locomotor: defaults, its builder and the default body frame."""

    name: str
    description: str
    defaults: dict[str, Param]
    builder: Callable[[str, Mapping[str, Param], str], Locomotor]
    frame: str
    positive: tuple[str, ...] = field(default_factory=tuple)


def _three(link: ChainLink) -> list[ChainLink]:
    return [link, link, link]


def _floating_snake(name: str, p: Mapping[str, Param], frame: str) -> Locomotor:
    length, mass = float(p["L"]), float(p["m"])
    link = ChainLink(length, mass, mass * length**2 / 12.0)
    return LinkChain(
        name,
        _three(link),
        Medium("vacuum"),
        frame,
        shape_range=(-2.0, 2.0),
        description=LOCOMOTORS[name].description,
    )


def _ellipse_link(p: Mapping[str, Param]) -> ChainLink:
    length = float(p["L"])
    a = float(p["semi_major"]) * length
    b = a / float(p["aspect"])
    mass = float(p["body_density"]) * np.pi * a * b
    return ChainLink(length, mass, mass * (a**2 + b**2) / 4.0, (a, b))


def _swimmer(name: str, p: Mapping[str, Param], frame: str) -> Locomotor:
    return _three_link_swimmer(name, p, frame, coupled=False)


def _coupled_swimmer(name: str, p: Mapping[str, Param], frame: str) -> Locomotor:
    return _three_link_swimmer(name, p, frame, coupled=True)


def _three_link_swimmer(
    name: str, p: Mapping[str, Param], frame: str, *, coupled: bool
) -> Locomotor:
    """Three elliptic links in an ideal fluid: decoupled added mass, or the coupled BEM flow."""
    medium = Medium(
        "ideal-fluid-coupled" if coupled else "ideal-fluid", density=float(p["density"])
    )
    options: dict[str, Any] = {}
    if coupled:
        panels = float(p["panels"])
        if panels != int(panels):
            raise InvalidParameterError(f"panels must be an integer, got {panels}")
        options["panels"] = int(panels)
    cls = CoupledFluidChain if coupled else LinkChain
    return cls(
        name,
        _three(_ellipse_link(p)),
        medium,
        frame,
        shape_range=(-2.0, 2.0),
        description=LOCOMOTORS[name].description,
        **options,
    )


def _low_re(name: str, p: Mapping[str, Param], frame: str) -> Locomotor:
    length = float(p["L"])
    medium = Medium("viscous", drag=float(p["drag"]), drag_ratio=float(p["drag_ratio"]))
    link = ChainLink(length, length, length**3 / 12.0)  # uniform density: com is the centroid
    return LinkChain(
        name,
        _three(link),
        medium,
        frame,
        shape_range=(-2.0, 2.0),
        description=LOCOMOTORS[name].description,
    )


def _nodes(p: Mapping[str, Param]) -> int:
    nodes = float(p["nodes"])
    if nodes != int(nodes):
        raise InvalidParameterError(f"nodes must be an integer, got {nodes}")
    return int(nodes)


def _serpenoid_low_re(name: str, p: Mapping[str, Param], frame: str) -> Locomotor:
    medium = Medium("viscous", drag=float(p["drag"]), drag_ratio=float(p["drag_ratio"]))
    return Serpenoid(
        name,
        medium,
        length=float(p["L"]),
        wavelengths=float(p["wavelengths"]),
        frame=frame,
        nodes=_nodes(p),
        description=LOCOMOTORS[name].description,
    )


def _serpenoid_high_re(name: str, p: Mapping[str, Param], frame: str) -> Locomotor:
    fluid = str(p["fluid"])
    common: dict[str, Any] = {
        "length": float(p["L"]),
        "wavelengths": float(p["wavelengths"]),
        "frame": frame,
        "nodes": _nodes(p),
        "description": LOCOMOTORS[name].description,
    }
    width, rho_b = float(p["half_width"]), float(p["body_density"])
    if fluid == "coupled":
        medium = Medium("ideal-fluid-coupled", density=float(p["density"]))
        return CoupledSerpenoid(name, medium, half_width=width, body_density=rho_b, **common)
    if fluid == "strip":
        # slender-body (cross-flow) added mass of a round section of radius half_width
        medium = Medium("ideal-fluid", density=float(p["density"]))
        return Serpenoid(
            name, medium, line_density=rho_b * np.pi * width**2, half_depth=width, **common
        )
    raise InvalidParameterError(f"fluid must be coupled or strip, got {fluid!r}")


def _contact_snake(name: str, p: Mapping[str, Param], frame: str) -> Locomotor:
    contact = str(p["contact"])
    if contact not in CONTACT_MODES:
        raise InvalidParameterError(
            f"contact must be one of {', '.join(CONTACT_MODES)}, got {contact!r}"
        )
    medium = Medium("viscous-contact", drag=float(p["drag"]), drag_ratio=float(p["drag_ratio"]))
    return Serpenoid(
        name,
        medium,
        length=float(p["L"]),
        wavelengths=float(p["wavelengths"]),
        contact=contact,
        sharpness=float(p["sharpness"]),
        smoothing=float(p["smoothing"]),
        contact_scale=float(p["contact_scale"]),
        frame=frame,
        nodes=_nodes(p),
        description=LOCOMOTORS[name].description,
    )


_SWIM = {"L": 1.0, "semi_major": 0.45, "aspect": 9.0, "density": 1.0, "body_density": 1.0}
_VISCOUS = {"L": 1.0, "drag": 1.0, "drag_ratio": 2.0}
_SERPENOID = {"L": 1.0, "wavelengths": 1.0, "nodes": 33.0}

LOCOMOTORS: dict[str, LocomotorEntry] = {
    e.name: e
    for e in (
        LocomotorEntry(
            "floating-snake",
            "three equal links in vacuum; momentum conserved (§4.7.2)",
            {"L": 1.0, "m": 1.0},
            _floating_snake,
            "middle",
            ("L", "m"),
        ),
        LocomotorEntry(
            "high-re-swimmer",
            "three elliptic links in an ideal fluid, decoupled added mass (§4.7.3)",
            dict(_SWIM),
            _swimmer,
            "com",
            tuple(_SWIM),
        ),
        LocomotorEntry(
            "high-re-swimmer-coupled",
            "three elliptic links in an ideal fluid, coupled potential flow (§4.7.4)",
            {**_SWIM, "panels": 96.0},
            _coupled_swimmer,
            "com",
            (*_SWIM, "panels"),
        ),
        LocomotorEntry(
            "low-re-swimmer",
            "three links in a viscous fluid, resistive-force drag (app. A)",
            dict(_VISCOUS),
            _low_re,
            "com",
            tuple(_VISCOUS),
        ),
        LocomotorEntry(
            "serpenoid-low-re",
            "serpenoid continuum in a viscous fluid (app. A.3.3, fig. 4.11)",
            {**_VISCOUS, **_SERPENOID},
            _serpenoid_low_re,
            "com",
            (*_VISCOUS, *_SERPENOID),
        ),
        LocomotorEntry(
            "serpenoid-high-re",
            "serpenoid continuum in an ideal fluid, coupled potential flow (§4.7.5)",
            {
                "L": 1.0,
                "wavelengths": 1.0,
                "nodes": 33.0,
                "density": 1.0,
                "half_width": 0.05,
                "body_density": 1.0,
                "fluid": "coupled",
            },
            _serpenoid_high_re,
            "com",
            ("L", "wavelengths", "nodes", "density", "half_width", "body_density"),
        ),
        LocomotorEntry(
            "contact-snake",
            "serpenoid snake with Gaussian contact-weighted drag (app. A.3.4)",
            {
                **_VISCOUS,
                **_SERPENOID,
                "contact": "elbow-up",
                "sharpness": 4.0,
                "smoothing": CONTACT_SMOOTHING,
                "contact_scale": CONTACT_SCALE,
            },
            _contact_snake,
            "com",
            (*_VISCOUS, *_SERPENOID, "sharpness", "contact_scale"),
        ),
    )
}


@lru_cache(maxsize=64)
def _build_cached(name: str, items: tuple[tuple[str, Param], ...], frame: str) -> Locomotor:
    return LOCOMOTORS[name].builder(name, dict(items), frame)


def build_locomotor(
    name: str, params: Mapping[str, Param] | None = None, frame: str | None = None
) -> Locomotor:
    """A catalogue locomotor with some parameters changed, in body frame ``frame``.

    Parameters
    ----------
    name : str
        Catalogue name (:data:`LOCOMOTORS`).
    params : mapping, optional
        Parameters ``NAME → value`` (SI; ``contact`` is a word) replacing the catalogue's.
    frame : str, optional
        Body frame (``com``, ``middle``, ``head``, ``tail``, ``link:K``, …); default the
        system's own.

    Returns
    -------
    Locomotor
    """
    _check_request(name, params, frame)
    if name not in LOCOMOTORS:
        known = ", ".join(LOCOMOTORS)
        raise UnknownSystemError(f"unknown locomotor {name!r}; known locomotors: {known}")
    entry = LOCOMOTORS[name]
    merged: dict[str, Param] = dict(entry.defaults)
    for key, value in (params or {}).items():
        if key not in merged:
            raise InvalidParameterError(
                f"system {name!r} has no parameter {key!r}; parameters: {', '.join(merged)}"
            )
        if isinstance(merged[key], str):
            merged[key] = str(value)
            continue
        if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
            raise InvalidParameterError(f"parameter {key} must be a number, got {value!r}")
        number = float(value)
        if not np.isfinite(number):
            raise InvalidParameterError(f"parameter {key} must be finite")
        if abs(number) > PARAMETER_MAGNITUDE:
            raise InvalidParameterError(
                f"parameter {key} = {number:g} is beyond ±{PARAMETER_MAGNITUDE:g} (SI)"
            )
        merged[key] = number
    for key in entry.positive:
        if not float(merged[key]) > 0:
            raise InvalidParameterError(f"parameter {key} must be > 0, got {merged[key]}")
    return _build_cached(name, tuple(sorted(merged.items())), frame or entry.frame)


def _check_request(name: Any, params: Any, frame: Any) -> None:
    """Refuse a name, parameters or frame of the wrong type (one message naming the argument)."""
    if not isinstance(name, str):
        raise InvalidParameterError(
            f"`name` must be a locomotor name or a .toml file, got {type(name).__name__}"
        )
    if params is not None and not isinstance(params, Mapping):
        raise InvalidParameterError(
            f"`params` must be a mapping NAME → value, got {type(params).__name__}"
        )
    if frame is not None and not isinstance(frame, str):
        raise InvalidParameterError(f"`frame` must be a frame name, got {type(frame).__name__}")


# --- user chains in TOML ----------------------------------------------------------------------


def read_locomotor_file(name: str) -> dict[str, Any]:
    """The parsed TOML document of a locomotor file; every reading failure is one message.

    Parameters
    ----------
    name : str
        The file's path.

    Returns
    -------
    dict
        The document.
    """
    path = Path(name)
    if not path.is_file():
        raise SpecificationError(f"system file {name!r} does not exist")
    check_file_size(
        path,
        "TOML_BYTES",
        MAX_TOML_BYTES,
        "a locomotor file is a few tables; it is read into memory whole",
    )
    try:
        text = path.read_bytes().decode("utf-8")
        return tomllib.loads(text)
    except UnicodeDecodeError as exc:
        raise SpecificationError(
            f"{path.name}: not UTF-8 text (byte {exc.start}); save it as UTF-8"
        ) from None
    except tomllib.TOMLDecodeError as exc:
        raise SpecificationError(f"{path.name}: malformed TOML ({exc})") from None
    except OSError as exc:
        raise SpecificationError(f"{path.name}: cannot read ({exc.strerror or exc})") from None


def _pair(table: Mapping[str, Any], key: str, where: str, size: int) -> tuple[float, ...] | None:
    if key not in table:
        return None
    value = table[key]
    if not isinstance(value, list) or len(value) != size:
        raise SpecificationError(f"{where}: '{key}' must be a list of {size} numbers")
    if any(isinstance(v, bool) or not isinstance(v, int | float) for v in value):
        raise SpecificationError(f"{where}: '{key}' must hold numbers only")
    return tuple(float(v) for v in value)


def locomotor_from_spec(
    spec: Mapping[str, Any], source: str = "spec", frame: str | None = None
) -> Locomotor:
    """A user locomotor chain from a parsed TOML table.

    Format::

        name = "eel"                 # optional
        [locomotor]
        medium = "ideal-fluid"       # vacuum | ideal-fluid | ideal-fluid-coupled | viscous
        frame = "com"                # optional body frame (default com)
        density = 1.0                # fluid density (ideal fluids)
        drag = 1.0                   # drag per unit length (viscous)
        drag_ratio = 2.0             # lateral / longitudinal (viscous)
        panels = 96                  # boundary panels per link (ideal-fluid-coupled), 16 to 400
        shape_range = [-2.0, 2.0]    # optional default range of the joint angles, rad
        [[links]]                    # one table per link, tail first
        length = 1.0
        mass = 1.0                   # optional (0)
        inertia = 0.083              # optional (m L²/12)
        semi_axes = [0.45, 0.05]     # ellipse (ideal fluids); or
        added_mass = [0.1, 0.6, 0.02]  # explicit decoupled added mass (surge, sway, rotation)

    Parameters
    ----------
    spec : mapping
        The parsed TOML document.
    source : str
        Where it came from (for messages and the default name).
    frame : str, optional
        Body frame, overriding the file's.

    Returns
    -------
    Locomotor
        A :class:`LinkChain`, or a :class:`CoupledFluidChain` for ``ideal-fluid-coupled``.
    """
    table = spec.get("locomotor")
    if not isinstance(table, dict):
        raise SpecificationError(f"{source}: missing [locomotor] table")
    medium_name = table.get("medium", "vacuum")
    if (
        not isinstance(medium_name, str)
        or medium_name not in MEDIA
        or medium_name
        in (
            "viscous-contact",
            "empirical",
        )
    ):
        raise SpecificationError(
            f"{source}: medium must be vacuum, ideal-fluid, ideal-fluid-coupled or viscous"
        )
    medium = Medium(
        medium_name,
        density=_number(table, "density", source, 1.0),
        drag=_number(table, "drag", source, 1.0),
        drag_ratio=_number(table, "drag_ratio", source, 2.0),
    )
    raw_links = spec.get("links")
    if not isinstance(raw_links, list) or not raw_links:
        raise SpecificationError(f"{source}: needs at least two [[links]] tables")
    links = []
    for index, raw in enumerate(raw_links, start=1):
        where = f"{source}: link {index}"
        if not isinstance(raw, dict):
            raise SpecificationError(f"{where} must be a table")
        unknown = set(raw) - {"length", "mass", "inertia", "semi_axes", "added_mass"}
        if unknown:
            raise SpecificationError(f"{where}: unknown keys {sorted(unknown)}")
        length = _number(raw, "length", where)
        mass = _number(raw, "mass", where, 0.0)
        lo, hi = LINK_SCALE_RANGE
        if not (lo <= abs(length) <= hi and abs(mass) <= hi**3):  # before m L² can overflow
            raise SpecificationError(
                f"{where}: length must be within [{lo:g}, {hi:g}] m and mass at most "
                f"{hi**3:g} kg, got {length:g} and {mass:g}"
            )
        inertia = _number(raw, "inertia", where, mass * length**2 / 12.0)
        links.append(
            ChainLink(
                length,
                mass,
                inertia,
                _pair(raw, "semi_axes", where, 2),  # type: ignore[arg-type]
                _pair(raw, "added_mass", where, 3),  # type: ignore[arg-type]
            )
        )
    span = _pair(table, "shape_range", source, 2) or (-2.0, 2.0)
    name = str(spec.get("name", Path(source).stem))
    chosen = frame or str(table.get("frame", "com"))
    coupled = medium.name == "ideal-fluid-coupled"
    options = {"panels": _panels(table, source)} if coupled else {}
    if not coupled and "panels" in table:
        raise SpecificationError(
            f"{source}: panels sets the boundary-element resolution of the ideal-fluid-coupled "
            f"medium; medium {medium.name} has none"
        )
    cls = CoupledFluidChain if coupled else LinkChain
    return cls(
        name,
        links,
        medium,
        chosen,
        shape_range=(span[0], span[1]),
        description=str(spec.get("description", "user locomotor chain")),
        **options,
    )


def _panels(table: Mapping[str, Any], source: str) -> int:
    """``panels`` of the coupled flow: boundary panels per link, an integer ≥ 16 (default 96)."""
    value = table.get("panels", COUPLED_PANELS)
    if (
        isinstance(value, bool)
        or not isinstance(value, int | float)
        or not math.isfinite(value)
        or value != int(value)
    ):
        raise SpecificationError(
            f"{source}: panels (boundary panels per link) must be an integer ≥ "
            f"{MIN_PANELS}, got {value!r}"
        )
    if value < MIN_PANELS:
        raise SpecificationError(
            f"{source}: panels (boundary panels per link) must be ≥ {MIN_PANELS}, got "
            f"{int(value)}: fewer do not resolve a slender ellipse"
        )
    return int(value)


def get_locomotor(
    name: str, params: Mapping[str, Param] | None = None, frame: str | None = None
) -> Locomotor:
    """A catalogue locomotor by name, or a user chain from a ``.toml`` file.

    Parameters
    ----------
    name : str
        Catalogue name or ``.toml`` path.
    params : mapping, optional
        Parameters ``NAME → value`` (SI; ``contact`` is a word) replacing the catalogue's; for
        a ``.toml`` file, numbers of the file (``density``, ``drag``, ``drag_ratio``,
        ``panels``, ``links.K.length``, ``links.K.semi_axes.1``, …;
        :mod:`geomotion.systems.overrides`), exactly as if the file were edited.
    frame : str, optional
        Body frame (``com``, ``middle``, ``head``, ``tail``, ``link:K``, …); default the
        system's own.

    Returns
    -------
    Locomotor
        Raises :class:`UnknownSystemError` for an unknown name, and
        :class:`InvalidParameterError` for a parameter the system (or file) does not have, or
        a bad value (for a file, the message starts ``FILE with NAME=VALUE``).
    """
    if isinstance(name, os.PathLike):
        name = os.fspath(name)
    _check_request(name, params, frame)
    if name in LOCOMOTORS:
        return build_locomotor(name, params, frame)
    if name.endswith(".toml") or Path(name).is_file():
        return _file_locomotor(str(Path(name)), params or {}, frame)
    known = ", ".join(LOCOMOTORS)
    raise UnknownSystemError(
        f"unknown locomotor {name!r}; known locomotors: {known} (or a .toml file)"
    )


def _file_locomotor(source: str, params: Mapping[str, Param], frame: str | None) -> Locomotor:
    """A TOML locomotor, with ``params`` written over the file's numbers (as if edited)."""
    from geomotion.systems.overrides import locomotor_parameter_paths, override_file_numbers

    spec = read_locomotor_file(source)
    paths = locomotor_parameter_paths(spec) if params else None
    if paths is None:  # no overrides, or not a chain (then building it says what is wrong)
        return locomotor_from_spec(spec, source, frame)
    edited, where = override_file_numbers(spec, params, paths, source)
    try:
        return locomotor_from_spec(edited, where, frame)
    except (InvalidParameterError, SpecificationError) as exc:
        if str(exc).startswith(where):
            raise
        raise type(exc)(f"{where}: {exc}") from None
