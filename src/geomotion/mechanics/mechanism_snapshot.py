"""A built mechanism kept on disk, so that a later process restores it without sympy.

A catalogue mechanism is written as sympy expressions; building it means importing sympy
(≈ 0.3 s) and forming, keying and compiling the expressions (≈ 0.2 s for the Minitaur) — most
of a short command's start. Its numbers need none of that once they exist: the NumPy evaluators
are in the evaluator cache (:mod:`~geomotion.mechanics.evaluator_cache`) and each CasADi
function serialises (:meth:`casadi.Function.serialize`). A *snapshot* keeps, per model and
parameters, what the built mechanism holds besides its expressions: the plain fields (names,
units, ranges, parameters, the inverse kinematics when it pickles), the bodies' masses and
inertias, the constraints' names and bounds, and each compiled array's state
(:meth:`~geomotion.mechanics.symbolic.CompiledArray.state`).

:func:`cached_mechanism` returns the :class:`RestoredMechanism` of a snapshot, else builds the
mechanism and stores its snapshot. A restored mechanism evaluates to the same bits as the built
one (its arrays run the same generated code and the same CasADi functions: tested); its sympy
fields (``mass_matrix``, ``bodies``, ``constraints``, …) build the mechanism from its
expressions on first access, so everything a built one offers is still there.
``path_constraints`` gives :class:`ConstraintBounds` (name, lower, upper) until then.

A snapshot's key is the SHA-256 of the model's label and parameters, this module's format
version, the versions of CasADi, NumPy and sympy, and the source of every module of
:mod:`geomotion.mechanics` and :mod:`geomotion.systems` (so a change of the model code makes it
stale). Files live beside the evaluators (``$GEOMOTION_CACHE/models``, else
``$XDG_CACHE_HOME/geomotion/models``), are written atomically and, when unreadable or stale,
ignored and written again. ``GEOMOTION_EVALUATOR_CACHE=0`` turns snapshots off as well.
"""

from __future__ import annotations

import contextlib
import hashlib
import importlib.util
import os
import pickle
import tempfile
from collections.abc import Callable, Mapping
from dataclasses import dataclass, fields
from functools import cache
from pathlib import Path
from typing import Any

from geomotion.mechanics.evaluator_cache import enabled, evaluator_cache_folder
from geomotion.mechanics.mechanism import Mechanism
from geomotion.mechanics.symbolic import CompiledArray

__all__ = [
    "ConstraintBounds",
    "RestoredMechanism",
    "cached_mechanism",
    "model_snapshot_folder",
    "snapshot_key",
]

#: bump when what a snapshot holds changes
_SNAPSHOT_VERSION = 1
#: fields that hold sympy expressions: a restored mechanism builds them on first access
_SYMBOLIC_FIELDS = (
    "coordinates",
    "mass_matrix",
    "bodies",
    "task_map",
    "elevation",
    "actuator_matrix",
    "constraints",
    "embedding",
    "linkage",
)
#: fields kept in the snapshot as they are: all the others
_PLAIN_FIELDS = tuple(f.name for f in fields(Mechanism) if f.name not in _SYMBOLIC_FIELDS)
#: single compiled arrays of a mechanism (attribute names); None where the model has none
_ARRAYS = ("_metric", "_task", "_elev", "_embed", "_actuator")


@dataclass(frozen=True)
class ConstraintBounds:
    """A path constraint's name and bounds, without its expression (a restored mechanism).

    Attributes
    ----------
    name : str
        What the constraint keeps.
    lower, upper : float
        Bounds of ``g(q)`` (``±inf`` for none), in the constraint's units.
    """

    name: str
    lower: float
    upper: float


def _symbolic_field(name: str) -> property:
    """A field that a restored mechanism takes from its built twin, unless it was set."""

    def get(self: RestoredMechanism) -> Any:
        given = self.__dict__.get("_given", {})
        return given[name] if name in given else getattr(self.symbolic(), name)

    def put(self: RestoredMechanism, value: Any) -> None:
        self.__dict__.setdefault("_given", {})[name] = value

    return property(get, put, doc=f"``{name}`` of the mechanism built from its expressions.")


class RestoredMechanism(Mechanism):
    """A :class:`~geomotion.mechanics.Mechanism` restored from a snapshot, without sympy.

    It evaluates (NumPy and CasADi) to the same bits as the mechanism it was taken from; the
    fields holding sympy expressions build that mechanism on first access (:meth:`symbolic`).
    Made by :func:`cached_mechanism`; ``dataclasses.replace`` gives an ordinary mechanism of
    the replaced fields.
    """

    _build: Callable[[], Mechanism]

    def symbolic(self) -> Mechanism:
        """The mechanism built from its sympy expressions (once; imports sympy).

        Returns
        -------
        Mechanism
        """
        built = self.__dict__.get("_symbolic")
        if built is None:
            built = self.__dict__["_symbolic"] = self._build()
        return built


for _name in _SYMBOLIC_FIELDS:
    setattr(RestoredMechanism, _name, _symbolic_field(_name))


def model_snapshot_folder() -> Path:
    """Where mechanism snapshots are kept.

    Returns
    -------
    Path
        ``models`` beside the evaluator cache (``$GEOMOTION_CACHE/models``, else
        ``$XDG_CACHE_HOME/geomotion/models``).
    """
    return evaluator_cache_folder().parent / "models"


@cache  # the code this process runs: read once
def _code_fingerprint() -> str:
    """SHA-256 of the model code and sympy's version.

    Every module of ``geomotion.mechanics`` and ``geomotion.systems``, and sympy's release
    file, found without importing sympy.
    """
    here = Path(__file__).resolve().parent  # geomotion/mechanics
    digest = hashlib.sha256()
    for folder in (here, here.parent / "systems"):
        for path in sorted(folder.glob("*.py")):
            digest.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
    spec = importlib.util.find_spec("sympy")
    for location in (spec.submodule_search_locations or []) if spec else []:
        release = Path(location) / "release.py"
        if release.is_file():
            digest.update(release.read_bytes())
    return digest.hexdigest()


def snapshot_key(label: str, params: Mapping[str, float] | tuple[tuple[str, float], ...]) -> str:
    """The snapshot key of a model (module docstring).

    Parameters
    ----------
    label : str
        Names the builder, e.g. ``"catalogue:minitaur"``.
    params : mapping or tuple of (name, value) pairs
        The parameters it is built with (SI).

    Returns
    -------
    str
        Hex digest (32 characters).
    """
    import casadi
    import numpy

    items = sorted(dict(params).items())
    text = "|".join(
        [
            f"v{_SNAPSHOT_VERSION}",
            label,
            repr([(str(k), float(v)) for k, v in items]),
            str(getattr(casadi, "__version__", "")),
            numpy.__version__,
            _code_fingerprint(),
        ]
    )
    return hashlib.sha256(text.encode()).hexdigest()[:32]


def _state_of(array: CompiledArray | None) -> dict[str, Any] | None:
    return None if array is None else array.state()


def _snapshot_of(mechanism: Mechanism) -> dict[str, Any]:
    """What a restored mechanism needs, free of sympy (pickled by :func:`_store`)."""
    state = {
        "version": _SNAPSHOT_VERSION,
        "fields": {name: getattr(mechanism, name) for name in _PLAIN_FIELDS},
        "arrays": {name: _state_of(getattr(mechanism, name)) for name in _ARRAYS},
        "bodies": [
            (mass, inertia, position.state(), _state_of(angle))
            for mass, inertia, position, angle in mechanism._bodies
        ],
        "linkage": [line.state() for line in mechanism._linkage],
        "constraints": [
            (c.name, float(c.lower), float(c.upper), compiled.state())
            for c, compiled in mechanism._constraints
        ],
    }
    return state


def _restore(state: Mapping[str, Any], build: Callable[[], Mechanism]) -> RestoredMechanism:
    """The mechanism of a snapshot; ``build`` makes its symbolic twin when one is needed."""
    out = RestoredMechanism.__new__(RestoredMechanism)
    out.__dict__.update(state["fields"])
    out._build = build

    def part(item: Any, *path: Any) -> Any:
        """The restored array whose built twin is at ``path`` (an attribute, then indices)."""
        if item is None:
            return None

        def origin() -> CompiledArray:
            value: Any = getattr(out.symbolic(), path[0])
            for index in path[1:]:
                value = value[index]
            return value

        return CompiledArray.restored(item, origin)

    for name in _ARRAYS:
        setattr(out, name, part(state["arrays"][name], name))
    out._dmetric = out._metric.jacobian()
    out._dtask = None if out._task is None else out._task.jacobian()
    out._bodies = [
        (mass, inertia, part(position, "_bodies", i, 2), part(angle, "_bodies", i, 3))
        for i, (mass, inertia, position, angle) in enumerate(state["bodies"])
    ]
    out._linkage = [part(line, "_linkage", i) for i, line in enumerate(state["linkage"])]
    out._constraints = [
        (ConstraintBounds(name, lower, upper), part(item, "_constraints", i, 1))
        for i, (name, lower, upper, item) in enumerate(state["constraints"])
    ]
    return out


def _load(key: str, build: Callable[[], Mechanism]) -> RestoredMechanism | None:
    try:
        with open(model_snapshot_folder() / f"{key}.pickle", "rb") as handle:
            state = pickle.load(handle)  # noqa: S301 (geomotion's own file in the user's cache)
        if state.get("key") != key or state.get("version") != _SNAPSHOT_VERSION:
            return None
        return _restore(state, build)
    except Exception:  # noqa: BLE001 (any unreadable or stale file: build again)
        return None


def _store(key: str, mechanism: Mechanism) -> None:
    """Write the snapshot of ``mechanism`` (best effort, atomic)."""
    temporary = None
    try:
        data = pickle.dumps({**_snapshot_of(mechanism), "key": key}, pickle.HIGHEST_PROTOCOL)
        folder = model_snapshot_folder()
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile("wb", dir=folder, suffix=".tmp", delete=False) as handle:
            temporary = handle.name
            handle.write(data)
        os.replace(temporary, folder / f"{key}.pickle")
    except (OSError, pickle.PicklingError, TypeError, AttributeError):
        # a read-only or full cache, or an unpicklable part, costs only the build next time
        if temporary is not None:
            with contextlib.suppress(OSError):
                os.unlink(temporary)


def cached_mechanism(
    label: str,
    params: Mapping[str, float] | tuple[tuple[str, float], ...],
    build: Callable[[], Mechanism],
) -> Mechanism:
    """The mechanism ``build()`` makes, restored from its snapshot when there is one.

    Parameters
    ----------
    label : str
        Names the builder (part of the key), e.g. ``"catalogue:minitaur"``.
    params : mapping or tuple of (name, value) pairs
        Everything ``build`` depends on besides the model code (part of the key).
    build : callable
        ``() -> Mechanism`` from sympy expressions; called on a miss (then the snapshot is
        stored) and by a restored mechanism asked for its expressions.

    Returns
    -------
    Mechanism
        A :class:`RestoredMechanism` from the snapshot, else the built mechanism.
    """
    if not enabled():
        return build()
    key = snapshot_key(label, params)
    restored = _load(key, build)
    if restored is not None:
        return restored
    mechanism = build()
    _store(key, mechanism)
    return mechanism
