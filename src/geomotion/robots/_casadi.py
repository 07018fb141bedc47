"""CasADi helpers of the robot model: batched evaluation and loading adam quietly."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator, Sequence
from typing import Any

import casadi as ca
import numpy as np

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError

__all__ = ["Batched", "adam_model"]


class Batched:
    """A CasADi function of column vectors evaluated on NumPy batches ``(..., k)``."""

    def __init__(self, fn: ca.Function, out_shape: tuple[int, ...]) -> None:
        self.fn = fn
        self.out_shape = out_shape
        self._maps: dict[int, ca.Function] = {}

    def __call__(self, *arrays: FloatArray) -> FloatArray:
        batch = arrays[0].shape[:-1]
        count = int(np.prod(batch, dtype=np.int64))
        if count == 0:
            return np.zeros(batch + self.out_shape)
        mapped = self._maps.get(count)
        if mapped is None:
            mapped = self.fn.map(count) if count > 1 else self.fn
            if len(self._maps) > 16:
                self._maps.clear()
            self._maps[count] = mapped
        args = [np.ascontiguousarray(a.reshape(count, a.shape[-1]).T) for a in arrays]
        out = np.asarray(mapped(*args), dtype=float).reshape(-1, count)
        return np.ascontiguousarray(out.T).reshape(batch + self.out_shape)


@contextlib.contextmanager
def _quiet_urdf_parser() -> Iterator[None]:
    """Silence urdf_parser_py's per-attribute complaints (e.g. Franka's ``<dynamics D=…>``)."""
    from urdf_parser_py.xml_reflection import core

    saved = core.on_error
    core.on_error = lambda _message: None
    try:
        yield
    finally:
        core.on_error = saved


def adam_model(text: str, joints: Sequence[str], gravity: float) -> Any:
    """Adam's CasADi model of the reduced URDF ``text`` moving ``joints``."""
    try:
        from adam.casadi import KinDynComputations
    except ImportError:  # pragma: no cover - the robots extra is part of the README's install
        raise InvalidParameterError(
            "URDF robots need adam-robotics: pip install 'geomotion[robots]'"
        ) from None
    with _quiet_urdf_parser():
        return KinDynComputations(
            text, list(joints), gravity=np.array([0.0, 0.0, -gravity, 0.0, 0.0, 0.0])
        )
