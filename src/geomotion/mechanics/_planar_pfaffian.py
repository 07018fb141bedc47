"""The Pfaffian of a planar body of point elements, fast: link chains and serpenoid backbones.

Both bodies are ``E`` elements (link centres, or Chebyshev nodes of a backbone) whose
orientations are linear in the shape, ``θ = S r``, and whose positions in a reference frame
(link 1, or the tail) are a fixed linear map of their unit tangents, ``p = Q (cos θ, sin θ)``
(the chain's link-length sums, the backbone's spectral integration). Each element has an
along/across weight ``a, b`` (drag or mass, times the quadrature weight) and a rotational weight
``h``, so that with the element's velocity ``v = u_c ξ_c`` in the reference frame

    𝓜_cd = Σ_e u_cᵀ S_e u_d + h_e ω_c ω_d,   S_e = a t tᵀ + b n nᵀ,

where ``u_0, u_1`` are the unit axes, ``u_2 = J p`` (the element's velocity for a unit turn),
``u_{3+j} = ∂p/∂r_j`` and ``ω = (0, 0, 1, ∂θ/∂r)``. Its derivative uses
``∂S/∂r_k = S_k [J, S]`` (the rotation of the tangent) plus, for contact weights
``a, b ∝ G(r)``, ``ℓ_k S`` with ``ℓ = ∂ log G``. Everything is evaluated with the batch axis last
and contiguous: sums over the elements are matrix products with weight rows, and positions and
their first and second derivatives come from two matrix products with ``Q`` scaled by the modes.

The body frame sits at ``c = f·p + g·t`` at the angle ``φ = ν·θ`` (a centroid, a node, a link
end). As ``φ`` is linear in the shape and the same for every element, the elements' angles and
positions in the body frame are of the same form with constant tables,
``θ' = (S − 1 νᵀS) r`` and ``q = R(−φ)(p − c) = (Q − 1 fᵀQ − 1 gᵀ)(cos θ', sin θ')``, so the
Pfaffian is evaluated in the body frame directly (no per-shape change of frame).
"""

from __future__ import annotations

import math
import threading

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import SpecificationError

__all__ = ["WORK_ENTRIES", "PlanarElements", "chain_elements"]

#: numbers in the work arrays of one chunk of shapes (4 MiB): they stay in cache, and they are
#: kept from call to call (one set per thread, shared by all bodies: chunks never nest), so that
#: a large batch costs no fresh memory (fresh pages cost more than the arithmetic)
WORK_ENTRIES = 2**19
_THREAD = threading.local()


class PlanarElements:
    """Constant tables of a planar body of point elements (module docstring).

    Parameters
    ----------
    integration : array_like, shape=(E, E)
        ``Q``: element positions ``p = Q (cos θ, sin θ)`` in the reference frame, m.
    slopes : array_like, shape=(E, n)
        ``S = ∂θ/∂r`` in the reference frame (constant).
    frame_points, frame_tangents, frame_angle : array_like, shape=(E,)
        The body frame's origin ``c = f·p + g·t`` (m) and angle ``φ = ν·θ``.
    spin : array_like, shape=(E,), optional
        Rotational weights ``h`` (kg·m² or N·m·s); zero for a backbone.
    """

    def __init__(
        self,
        integration: ArrayLike,
        slopes: ArrayLike,
        frame_points: ArrayLike,
        frame_tangents: ArrayLike,
        frame_angle: ArrayLike,
        spin: ArrayLike | None = None,
    ) -> None:
        q = np.asarray(integration, dtype=float)
        s = np.asarray(slopes, dtype=float)
        count, n = s.shape
        ones = np.ones(count)
        s = s - np.outer(ones, np.asarray(frame_angle, dtype=float) @ s)
        q = q - np.outer(ones, np.asarray(frame_points, dtype=float) @ q)
        q = q - np.outer(ones, np.asarray(frame_tangents, dtype=float))
        self.count, self.dim = count, n
        self.slopes = s
        self.pairs = {(j, k): index for index, (j, k) in enumerate(_pairs(n))}
        modes = [ones] + [s[:, j] for j in range(n)] + [s[:, j] * s[:, k] for j, k in _pairs(n)]
        # rows of the two integration products ("levels"): q, then ∂q/∂r_j, then ∂²q/∂r_j∂r_k;
        # x comes from the cos rows and y from the sin rows, except for ∂q/∂r_j = Q S_j J t
        sign_c = [1.0] + [1.0] * n + [-1.0] * len(self.pairs)
        sign_s = [1.0] + [-1.0] * n + [-1.0] * len(self.pairs)
        self.cos_rows = np.vstack([q * (f * m) for f, m in zip(sign_c, modes, strict=True)])
        self.sin_rows = np.vstack([q * (f * m) for f, m in zip(sign_s, modes, strict=True)])
        self.levels = len(modes)
        self.sums = np.vstack([ones, s.T])  # weight rows: Σ x and Σ S_k x
        h = np.zeros(count) if spin is None else np.asarray(spin, dtype=float)
        omega = np.vstack([ones, s.T])  # (1+n, E): ω_2, ω_{3+j} of each element
        self.spin = (omega * h) @ omega.T  # Σ h ω ωᵀ, (1+n, 1+n)
        self.lower = np.tril_indices(3 + n, -1)
        # level of ∂²q/∂r_j∂r_k for every (j, k), and the slopes broadcast over (j, k, x/y, E, N)
        self.hessian_levels = np.array(
            [[1 + n + self.pairs[(min(j, k), max(j, k))] for k in range(n)] for j in range(n)]
        )
        self.slope_columns = s.T[:, None, :, None]  # (n, 1, E, 1)
        size, rows = 3 + n, (n + 1) * (2 * n + 1)
        # work numbers per shape: θ, cos, sin, levels, left vectors (and ℓ u), σ, scratch, sums,
        # half of ∂𝓜
        self.footprint = count * (3 + 2 * self.levels + 2 * rows + 2 * size + n + 1)
        self.footprint += 2 * size * (n + 1) + size * size * n

    def pfaffian(
        self,
        r: FloatArray,
        along: FloatArray,
        across: FloatArray,
        log_gradient: FloatArray | None = None,
    ) -> tuple[FloatArray, FloatArray]:
        """``(𝓜, ∂𝓜/∂r)`` in the body frame, batch axis last.

        Parameters
        ----------
        r : ndarray, shape=(n, N)
            Shapes, one column per point.
        along, across : ndarray, shape=(E,) or (E, N)
            Weights ``a, b`` of the velocity along and across each element (quadrature weight
            included).
        log_gradient : ndarray, shape=(n, E, N), optional
            ``ℓ_k = ∂ log a / ∂r_k = ∂ log b / ∂r_k`` where the weights depend on the shape.

        Returns
        -------
        m : ndarray, shape=(3+n, 3+n, N)
        dm : ndarray, shape=(3+n, 3+n, n, N)
            ``[c, d, k, :] = ∂𝓜_cd/∂r_k``.
        """
        n, points = self.dim, r.shape[1]
        m = np.empty((3 + n, 3 + n, points))
        dm = np.empty((3 + n, 3 + n, n, points))
        chunks = max(1, -(-points * self.footprint // WORK_ENTRIES))
        step = max(1, -(-points // chunks))
        work = _THREAD.__dict__.setdefault("work", _Work())
        for lo in range(0, points, step):
            part = slice(lo, lo + step)
            gradient = None if log_gradient is None else log_gradient[..., part]
            weights = _part(along, part), _part(across, part)
            self._chunk(r[:, part], *weights, gradient, m[..., part], dm[..., part], work)
        return m, dm

    def _chunk(
        self,
        r: FloatArray,
        along: FloatArray,
        across: FloatArray,
        log_gradient: FloatArray | None,
        m: FloatArray,
        dm: FloatArray,
        work: _Work,
    ) -> None:
        """One chunk of :meth:`pfaffian`, written into ``m (s, s, N)`` and ``dm (s, s, n, N)``."""
        n, size, count, points = self.dim, 3 + self.dim, self.count, r.shape[1]
        theta = np.matmul(self.slopes, r, out=work.take("theta", (count, points)))
        cos = np.cos(theta, out=work.take("cos", theta.shape))
        sin = np.sin(theta, out=work.take("sin", theta.shape))
        levels = work.take("levels", (2, self.levels, count, points))
        np.matmul(self.cos_rows, cos, out=levels[0].reshape(-1, points))
        np.matmul(self.sin_rows, sin, out=levels[1].reshape(-1, points))
        half_gradient = None if log_gradient is None else 0.5 * log_gradient
        left = _left_vectors(self, levels, half_gradient, work)
        sigma = _tensor_columns(left[: n + 1], cos, sin, along, across, work)
        sums = np.matmul(self.sums, sigma, out=work.take("sums", (size, 2, 1 + n, points)))
        m[0], m[1] = sums[:, 0, 0], sums[:, 1, 0]  # Σ σ_d
        for c in range(n + 1):  # Σ u_c · σ_d, d ≥ c
            np.einsum("xen,dxen->dn", left[c], sigma[2 + c :], out=m[2 + c, 2 + c :])
        half = work.take("half", (size, size, n, points))
        np.negative(sums[:, 1, 1:], out=half[0])
        half[1] = sums[:, 0, 1:]
        if half_gradient is not None:  # ½ Σ ℓ_k σ_d (the weights' gradient, rows 0 and 1)
            half[:2] += np.einsum("ken,dxen->xdkn", half_gradient, sigma)
        rows = left[n + 1 :].reshape((n + 1, n) + left.shape[1:])  # L_{c,k}
        np.einsum("ckxen,dxen->cdkn", rows, sigma, out=half[2:])  # Σ L_{c,k} · σ_d
        np.add(half, half.swapaxes(0, 1), out=dm)
        m[self.lower] = m[self.lower[::-1]]  # (the lower triangle was not written)
        m[2:, 2:] += self.spin[..., None]


class _Work:
    """Work arrays reused from chunk to chunk (contents undefined; never handed out)."""

    def __init__(self) -> None:
        self.store: dict[str, FloatArray] = {}

    def take(self, name: str, shape: tuple[int, ...]) -> FloatArray:
        size = math.prod(shape)
        flat = self.store.get(name)
        if flat is None or flat.size < size:
            flat = self.store[name] = np.empty(size)
        return flat[:size].reshape(shape)


def chain_elements(
    half: FloatArray,
    masses: FloatArray,
    tensors: FloatArray,
    frame: str,
    place: tuple[int, str | None] | None,
) -> tuple[PlanarElements, FloatArray, FloatArray]:
    """A planar link chain as point elements (the link centres), in its body frame.

    In the frame of link 1 the link angles are ``ψ_e = Σ_{j<e} α_j`` and the centres sums of
    half-lengths along the links; the body frame is a link centre or end, the middle or the
    centroid, as :func:`geomotion.mechanics.chain_kinematics.chain_poses` builds it.

    Parameters
    ----------
    half : ndarray, shape=(E,)
        Half-lengths of the links, m.
    masses : ndarray, shape=(E,)
        Link masses, kg (all zero: the centroid of length).
    tensors : ndarray, shape=(E, 3, 3)
        Diagonal link tensors ``C_e`` in the link frames.
    frame : str
        ``com``, ``middle``, ``tail``, ``head`` or ``link:K[:start|end]``.
    place : (int, str or None) or None
        For ``link:K[:start|end]``: the 0-based link and ``start``/``end``/None.

    Returns
    -------
    body : PlanarElements
    along, across : ndarray, shape=(E,)
        ``C_e[0, 0]`` and ``C_e[1, 1]``; ``C_e[2, 2]`` is the body's spin weight.
    """
    count = len(half)
    integration = np.zeros((count, count))
    for e in range(1, count):
        integration[e] = integration[e - 1]
        integration[e, e - 1] += half[e - 1]
        integration[e, e] += half[e]
    diagonal = np.einsum("eii->ei", tensors)
    if np.any(tensors != diagonal[:, :, None] * np.eye(3)):
        raise SpecificationError("a link tensor must be diagonal in its link's frame")
    eye, zero = np.eye(count), np.zeros(count)
    if frame == "com":
        lengths = 2.0 * half
        weights = masses if masses.sum() > 0 else lengths
        points, tangents, angle = weights / weights.sum(), zero, lengths / lengths.sum()
    elif frame == "middle" and count % 2 == 0:
        left = count // 2 - 1
        points, tangents, angle = eye[left], half[left] * eye[left], (eye[left] + eye[left + 1]) / 2
    elif frame == "middle":
        points, tangents, angle = eye[count // 2], zero, eye[count // 2]
    else:
        index, which = place or {"tail": (0, "start"), "head": (count - 1, "end")}[frame]
        offset = {None: 0.0, "start": -half[index], "end": half[index]}[which]
        points, tangents, angle = eye[index], offset * eye[index], eye[index]
    slopes = np.tril(np.ones((count, count - 1)), -1)
    body = PlanarElements(integration, slopes, points, tangents, angle, diagonal[:, 2])
    return body, diagonal[:, 0].copy(), diagonal[:, 1].copy()


def _pairs(n: int) -> list[tuple[int, int]]:
    return [(j, k) for j in range(n) for k in range(j, n)]


def _part(weight: FloatArray, part: slice) -> FloatArray:
    arr = np.asarray(weight, dtype=float)
    return arr[:, None] if arr.ndim == 1 else arr[:, part]


def _tensor_columns(
    columns: FloatArray,
    cos: FloatArray,
    sin: FloatArray,
    along: FloatArray,
    across: FloatArray,
    work: _Work,
) -> FloatArray:
    """``σ_d = S u_d`` for every column ``d`` of the Pfaffian, shape (3+n, 2, E, N).

    ``columns`` are ``u_2, u_3, …`` (``u_0, u_1`` are the unit axes: ``σ`` is a column of S).
    """
    sigma = work.take("sigma", (2 + len(columns),) + columns.shape[1:])
    sxx, sxy, syx, syy = sigma[0, 0], sigma[0, 1], sigma[1, 0], sigma[1, 1]
    diff = along - across
    np.multiply(cos, cos, out=sxx)
    sxx *= diff  # (a − b) cos²
    np.subtract(along, sxx, out=syy)
    sxx += across
    np.multiply(cos, sin, out=sxy)
    sxy *= diff
    syx[...] = sxy
    ux, uy = columns[:, 0], columns[:, 1]
    scratch = work.take("scratch", ux.shape)
    np.multiply(sxx, ux, out=sigma[2:, 0])
    sigma[2:, 0] += np.multiply(sxy, uy, out=scratch)
    np.multiply(sxy, ux, out=sigma[2:, 1])
    sigma[2:, 1] += np.multiply(syy, uy, out=scratch)
    return sigma


def _left_vectors(
    body: PlanarElements, levels: FloatArray, half_gradient: FloatArray | None, work: _Work
) -> FloatArray:
    """The vectors dotted with the ``σ_d``: ``u_c`` (c ≥ 2), then ``L_{c,k}``.

    ``L_{2,k} = J ∂_k q + S_k q`` and ``L_{3+j,k} = ∂_j∂_k q − S_k J ∂_j q`` collect the
    derivatives of the velocity columns and of the tangent's rotation (module docstring), plus
    ``½ ℓ_k u_c`` for shape-dependent weights; the rows are ``c``-major, ``k``-minor.
    """
    n = body.dim
    left = work.take("left", ((n + 1) * (n + 1), 2) + levels.shape[2:])
    np.negative(levels[1, 0], out=left[0, 0])  # u_2 = J q
    left[0, 1] = levels[0, 0]
    left[1 : n + 1, 0] = levels[1, 1 : n + 1]  # u_{3+j} = ∂_j q, (x, y) = (sin, cos) levels
    left[1 : n + 1, 1] = levels[0, 1 : n + 1]
    slopes = body.slope_columns  # (k, 1, E, 1)
    jac = left[1 : n + 1]  # ∂_j q as (j, 2, E, N)
    turn = left[n + 1 : 2 * n + 1]  # L_{2,k} = J ∂_k q + S_k q
    np.multiply(slopes, levels[None, :, 0], out=turn)
    turn[:, 0] -= jac[:, 1]
    turn[:, 1] += jac[:, 0]
    shape = left[2 * n + 1 : (n + 1) * (n + 1)].reshape((n, n) + left.shape[1:])  # [j, k]
    np.multiply(slopes[None, :, 0], jac[:, None, 1], out=shape[:, :, 0])
    np.multiply(slopes[None, :, 0], jac[:, None, 0], out=shape[:, :, 1])
    np.negative(shape[:, :, 1], out=shape[:, :, 1])
    for j in range(n):
        for k in range(n):
            shape[j, k] += levels[:, body.hessian_levels[j, k]]  # + ∂_j∂_k q
    if half_gradient is not None:
        scaled = work.take("scaled", (n + 1, n) + left.shape[1:])
        np.multiply(left[: n + 1, None], half_gradient[None, :, None], out=scaled)
        left[n + 1 :] += scaled.reshape(left[n + 1 :].shape)
    return left
