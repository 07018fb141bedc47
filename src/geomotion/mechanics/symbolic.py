"""One symbolic model, two generated evaluators: vectorised NumPy and CasADi.

A model's physics is written once as sympy expressions of its coordinates. From them we generate
NumPy functions (one ``lambdify`` per entry with ``cse=True``; whole-matrix lambdify does not
broadcast over grids) for grids, simulation and plots, including the exact derivative
``∂M_ij/∂q_k``, and CasADi expressions for the optimizers (exact gradients and Hessians by
automatic differentiation of the same expressions).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from functools import cached_property
from typing import TYPE_CHECKING, Any

import casadi as ca
import numpy as np

from geomotion._typing import FloatArray

if TYPE_CHECKING:
    import sympy as sp

__all__ = ["CompiledArray"]


_CASADI_MODULE: dict[str, Any] = {
    "sin": ca.sin,
    "cos": ca.cos,
    "tan": ca.tan,
    "asin": ca.asin,
    "acos": ca.acos,
    "atan": ca.atan,
    "atan2": ca.atan2,
    "sqrt": ca.sqrt,
    "exp": ca.exp,
    "log": ca.log,
    "Abs": ca.fabs,
    "sinh": ca.sinh,
    "cosh": ca.cosh,
    "tanh": ca.tanh,
}


class CompiledArray:
    """A sympy array expression of the coordinates, compiled to NumPy and CasADi.

    The NumPy evaluators are generated source (``lambdify``), kept in an on-disk cache keyed by
    the expression (:mod:`geomotion.mechanics.evaluator_cache`), so that a second process
    loads them instead of generating them again; a derivative's entries are only derived when
    a cache misses or CasADi needs them.

    Parameters
    ----------
    symbols : sequence of sympy.Symbol
        The coordinates ``q_1 … q_n``.
    expression : sympy.Matrix or sympy.Array
        Any shape; entries are functions of ``symbols`` only (parameters substituted).
    shared : bool
        Compile all entries into one NumPy function with common subexpressions shared across
        entries (faster for large related entries, e.g. link Jacobians); each result is still
        broadcast to the batch shape separately (by the assignment into the output).
    """

    def __init__(self, symbols: Sequence[sp.Symbol], expression: Any, shared: bool = False) -> None:
        import sympy as sp

        self._symbols: tuple[sp.Symbol, ...] | None = tuple(symbols)
        self.count = len(self._symbols)
        self.shared = shared
        arr = sp.Array(expression)
        self.shape: tuple[int, ...] = tuple(int(s) for s in arr.shape)
        self._entries: list[sp.Expr] | None = (
            [sp.sympify(e) for e in arr.reshape(len(arr)).tolist()] if len(arr) else []
        )
        self._parent: CompiledArray | None = None
        self._origin: Callable[[], CompiledArray] | None = None
        self._numpy = self._load_numpy()

    @classmethod
    def _derivative_of(cls, parent: CompiledArray) -> CompiledArray:
        """``∂parent/∂q`` whose entries are derived only when needed."""
        out = cls.__new__(cls)
        out._symbols, out.count, out.shared = None, parent.count, parent.shared
        out.shape = parent.shape + (parent.count,)
        out._entries, out._parent, out._origin = None, parent, None
        out._numpy = out._load_numpy()
        return out

    @classmethod
    def restored(
        cls, state: Mapping[str, Any], origin: Callable[[], CompiledArray]
    ) -> CompiledArray:
        """An array from :meth:`state`, without sympy: the symbolic one only if asked for.

        Parameters
        ----------
        state : mapping
            What :meth:`state` returned (in an earlier process).
        origin : callable
            ``() -> CompiledArray``: the same array built from its sympy expressions, called
            only when the entries are needed (an evaluator missing from the cache, ``entries``,
            ``symbols``).

        Returns
        -------
        CompiledArray
            Evaluates to the same bits as the array ``state`` came from.
        """
        out = cls.__new__(cls)
        out._symbols, out.count, out.shared = None, int(state["count"]), bool(state["shared"])
        out.shape = tuple(int(s) for s in state["shape"])
        out._entries, out._parent, out._origin = None, None, origin
        out.__dict__["key"] = str(state["key"])
        out.__dict__["_casadi"] = ca.Function.deserialize(state["casadi"])
        out._numpy = out._load_numpy()
        return out

    def state(self) -> dict[str, Any]:
        """What :meth:`restored` needs, free of sympy (plain values and a serialised function).

        Returns
        -------
        dict
            ``count``, ``shape``, ``shared``, the evaluator cache ``key`` and the CasADi
            function serialised (:meth:`casadi.Function.serialize`).
        """
        return {
            "count": self.count,
            "shape": list(self.shape),
            "shared": self.shared,
            "key": self.key,
            "casadi": self._casadi.serialize(),
        }

    @property
    def symbols(self) -> tuple[sp.Symbol, ...]:
        """The coordinates ``q_1 … q_n`` (sympy symbols; a restored array builds them)."""
        if self._symbols is None:
            source = self._parent if self._parent is not None else self._source()
            self._symbols = source.symbols
        return self._symbols

    def _source(self) -> CompiledArray:
        """The array built from sympy expressions that a restored array stands for."""
        assert self._origin is not None
        return self._origin()

    @cached_property
    def key(self) -> str:
        """The evaluator cache key (computed only when the cache is used).

        Returns
        -------
        str
            :func:`~geomotion.mechanics.evaluator_cache.expression_key`; a derivative's is its
            parent's with ``.d`` appended.
        """
        from geomotion.mechanics.evaluator_cache import expression_key

        if self._parent is not None:
            return self._parent.key + ".d"
        return expression_key(self.symbols, self._flat, self.shared)

    @property
    def _flat(self) -> list[sp.Expr]:
        """The flattened sympy entries (row-major), derived on first use for a derivative."""
        if self._entries is None and self._parent is None:
            self._entries = list(self._source()._flat)  # a restored array
        if self._entries is None:
            import sympy as sp

            parent = self._parent
            assert parent is not None
            derived = sp.derive_by_array(sp.Array(parent._flat), self.symbols)  # (n, size)
            n = self.count
            self._entries = [derived[k, i] for i in range(len(parent._flat)) for k in range(n)]
        return self._entries

    @property
    def size(self) -> int:
        """Number of entries."""
        return int(np.prod(self.shape, dtype=int)) if self.shape else 1

    def _load_numpy(self) -> list[Callable[..., Any]]:
        """The NumPy evaluators: from the cache, else generated (and cached)."""
        from geomotion.mechanics.evaluator_cache import enabled, load_functions, store_functions

        if self.size == 0:
            return []
        cached = load_functions(self.key) if enabled() else None
        if cached is not None and len(cached) == (1 if self.shared else self.size):
            return cached  # (a file with another count of functions is not this array's)
        import sympy as sp

        flat = self._flat
        functions = (
            [sp.lambdify(self.symbols, flat, modules="numpy", cse=True)]
            if self.shared
            else [sp.lambdify(self.symbols, e, modules="numpy", cse=True) for e in flat]
        )
        if enabled():
            store_functions(self.key, functions)
        return functions

    @property
    def entries(self) -> list[sp.Expr]:
        """The flattened sympy entries (row-major)."""
        return list(self._flat)

    def __call__(self, q: FloatArray) -> FloatArray:
        """Evaluate on ``q`` of ``shape=(..., n)``; returns ``shape=(...) + self.shape``."""
        arr = np.asarray(q, dtype=float)
        batch = arr.shape[:-1]
        parts = [arr[..., i] for i in range(arr.shape[-1])]
        out = np.empty(batch + (self.size,))
        if self.shared and self._numpy:
            for index, value in enumerate(self._numpy[0](*parts)):
                out[..., index] = value  # a constant entry broadcasts in the assignment
        else:
            for index, fn in enumerate(self._numpy):
                out[..., index] = fn(*parts)
        return out.reshape(batch + self.shape)

    @cached_property
    def _casadi(self) -> Any:
        """All entries as one CasADi SX function ``q (n, 1) -> entries (size, 1)``.

        Built on first use from the entries (``lambdify`` with shared subexpressions; only the
        optimizers need it), or restored from its serialised form (:meth:`restored`).
        """
        import sympy as sp

        q = ca.SX.sym("q", self.count)
        parts = [q[i] for i in range(self.count)]
        generated = sp.lambdify(
            self.symbols, self._flat, modules=[_CASADI_MODULE, "math"], cse=True
        )
        values = [ca.SX(value) for value in generated(*parts)] if self.size else []
        return ca.Function("entries", [q], [ca.vertcat(*values) if values else ca.SX(0, 1)])

    def casadi(self, q: Any) -> Any:
        """CasADi expression for a symbolic ``q``.

        Parameters
        ----------
        q : casadi.SX or casadi.MX, shape=(n, 1)
            Symbolic coordinates.

        Returns
        -------
        casadi.SX or casadi.MX
            A ``(rows, cols)`` matrix for 1-D and 2-D shapes (SX arguments give the entries
            themselves, MX arguments a call of the function).
        """
        flat = self._casadi(q)
        if len(self.shape) == 1:
            return flat
        rows, cols = self.shape
        return ca.reshape(flat, cols, rows).T  # entries are row-major

    def jacobian(self) -> CompiledArray:
        """The exact derivative with respect to the coordinates.

        Returns
        -------
        CompiledArray
            Shape ``self.shape + (n,)``.
        """
        return CompiledArray._derivative_of(self)
