"""An independent scorer of joint trajectories of a URDF robot, built on Pinocchio only.

:class:`PinocchioScorer` parses the URDF text with Pinocchio (fixed base), keeps the joints the
caller names — in the caller's order, mapped explicitly onto Pinocchio's tree order — and locks
every other movable joint at its neutral configuration (0). It evaluates the joint-space mass
matrix, the gravity torque, the inverse dynamics (RNEA) and frame positions, so that a trajectory
planned by any solver (geomotion's own or Drake's, :mod:`geomotion.robots.drake_peer`) is scored
by the same independent rigid-body code. :meth:`PinocchioScorer.torque_cost` integrates
``τᵀ W τ`` by composite Simpson; :func:`score_trajectory` samples a trajectory and returns a
:class:`TrajectoryScore`.

Only the rigid-body dynamics are scored: joint damping and friction in the URDF are ignored.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.results import ClosedForm, ResultMixin
from geomotion.validation import bounded_scalar, whole_number

__all__ = ["effort_weight_matrix", "PinocchioScorer", "TrajectoryScore", "score_trajectory"]

#: the extra that installs Pinocchio (the ``pin`` wheel)
PINOCCHIO_EXTRA = "robots"


def _import_pinocchio() -> Any:
    """The ``pinocchio`` module, or one clear error naming the extra that installs it."""
    try:
        import pinocchio
    except ImportError as exc:
        raise InvalidParameterError(
            "PinocchioScorer needs Pinocchio, which is not installed: "
            f"pip install geomotion[{PINOCCHIO_EXTRA}]"
        ) from exc
    return pinocchio


def _joint_indices(pin: Any, model: Any, names: Sequence[str]) -> list[int]:
    """Pinocchio joint ids of ``names``; refuses unknown or repeated names and multi-dof joints."""
    if len(set(names)) != len(names):
        raise InvalidParameterError(f"joint_names: {list(names)} repeats a name")
    movable = [str(model.names[j]) for j in range(1, model.njoints)]
    ids = []
    for name in names:
        if name not in movable:
            raise InvalidParameterError(
                f"joint_names: {name!r} is not a movable joint of the URDF (movable joints: "
                f"{movable})"
            )
        jid = int(model.getJointId(name))
        if model.joints[jid].nv != 1:
            raise InvalidParameterError(
                f"joint_names: {name!r} has {model.joints[jid].nv} degrees of freedom; "
                "only one-degree-of-freedom joints (revolute, continuous, prismatic) are scored"
            )
        ids.append(jid)
    return ids


def _simpson_weights(t: FloatArray) -> FloatArray:
    """Composite-Simpson quadrature weights on samples ``t`` (odd count, increasing).

    Each pair of intervals ``(h0, h1)`` integrates the interpolating parabola exactly, so the
    rule is exact for cubics when the spacing is uniform (and for quadratics otherwise).
    """
    h = np.diff(t)
    h0, h1 = h[0::2], h[1::2]
    w = np.zeros_like(t)
    span = (h0 + h1) / 6.0
    w[0:-1:2] += span * (2.0 - h1 / h0)
    w[1::2] += span * (h0 + h1) ** 2 / (h0 * h1)
    w[2::2] += span * (2.0 - h0 / h1)
    return w


def effort_weight_matrix(weight: ArrayLike | None, n: int, name: str = "weight") -> FloatArray:
    """``W`` of shape ``(n, n)`` from None (identity), a diagonal ``(n,)`` or a matrix.

    Parameters
    ----------
    weight : array_like or None
        The effort weight of ``∫ uᵀ W u dt``.
    n : int
        Number of joints.
    name : str
        The argument's name in the messages.

    Returns
    -------
    ndarray, shape=(n, n)
        Symmetric positive semi-definite (its symmetric part).
    """
    if weight is None:
        return np.eye(n)
    w = np.asarray(weight, dtype=float)
    if w.shape == (n,):
        w = np.diag(w)
    if w.shape != (n, n) or not np.all(np.isfinite(w)):
        raise InvalidParameterError(
            f"{name}: expected a finite shape ({n},) or ({n}, {n}) array, got {w.shape}"
        )
    if not np.allclose(w, w.T) or np.linalg.eigvalsh(0.5 * (w + w.T)).min() < 0.0:
        raise InvalidParameterError(f"{name}: must be symmetric positive semi-definite")
    return 0.5 * (w + w.T)


def _checked_times(t: ArrayLike) -> FloatArray:
    """Sample times as a 1-D increasing array with an odd number (≥ 3) of entries."""
    times = np.asarray(t, dtype=float)
    if times.ndim != 1 or times.size < 3 or times.size % 2 == 0:
        raise InvalidParameterError(
            f"t: composite Simpson needs an odd number (≥ 3) of samples, got shape {times.shape}"
        )
    if not np.all(np.isfinite(times)) or np.any(np.diff(times) <= 0.0):
        raise InvalidParameterError("t: sample times must be finite and strictly increasing")
    return times


class PinocchioScorer:
    """Rigid-body dynamics of a fixed-base URDF robot restricted to the named joints.

    Parameters
    ----------
    urdf_text : str
        The URDF document (XML text, not a path).
    joint_names : sequence of str
        The ``n`` joints kept, in the order of every array's last axis; every other movable
        joint of the URDF is locked at 0.
    gravity : float
        Magnitude of gravity along ``-z``, m/s² (0 for none).

    Raises
    ------
    InvalidParameterError
        Unparsable URDF, a name that is not a one-dof movable joint, a repeated name, or
        Pinocchio missing.
    """

    def __init__(self, urdf_text: str, joint_names: Sequence[str], gravity: float = 9.81) -> None:
        pin = _import_pinocchio()
        if isinstance(joint_names, str) or len(joint_names) == 0:
            raise InvalidParameterError("joint_names: give a non-empty sequence of joint names")
        names = [str(name) for name in joint_names]
        self.gravity = bounded_scalar(gravity, "gravity", 0.0, 1e3)
        try:
            full = pin.buildModelFromXML(str(urdf_text))
        except Exception as exc:  # Pinocchio raises ValueError/RuntimeError on bad XML
            raise InvalidParameterError(f"urdf_text: Pinocchio cannot parse it ({exc})") from exc
        kept = set(_joint_indices(pin, full, names))
        locked = [j for j in range(1, full.njoints) if j not in kept]
        model = pin.buildReducedModel(full, locked, pin.neutral(full)) if locked else full
        model.gravity.linear = np.array([0.0, 0.0, -self.gravity])
        self._pin = pin
        self._model = model
        self._data = model.createData()
        self.joint_names: tuple[str, ...] = tuple(names)
        self.dim = len(names)
        ids = [int(model.getJointId(name)) for name in names]
        # caller's coordinate i lives at Pinocchio's q index _iq[i] (and v index _iv[i]);
        # continuous joints take two q entries (cos θ, sin θ), flagged in _circle
        self._iq = np.array([int(model.joints[j].idx_q) for j in ids])
        self._iv = np.array([int(model.joints[j].idx_v) for j in ids])
        self._circle = np.array([int(model.joints[j].nq) == 2 for j in ids])
        if model.nv != self.dim:
            raise InvalidParameterError(
                f"joint_names: the reduced model has {model.nv} velocities, not {self.dim}"
            )

    # -- coordinate maps ----------------------------------------------------------------------

    def _to_pin_q(self, q: FloatArray) -> FloatArray:
        """Pinocchio configuration (shape ``(nq,)``) of the caller's angles ``q`` (``(n,)``)."""
        out = np.array(self._pin.neutral(self._model), dtype=float)
        plain = ~self._circle
        out[self._iq[plain]] = q[plain]
        out[self._iq[self._circle]] = np.cos(q[self._circle])
        out[self._iq[self._circle] + 1] = np.sin(q[self._circle])
        return out

    def _to_pin_v(self, v: FloatArray) -> FloatArray:
        """Pinocchio velocity ordering of the caller's ``v`` (``(n,)``)."""
        out = np.zeros(self.dim)
        out[self._iv] = v
        return out

    def _samples(self, value: ArrayLike, name: str) -> tuple[FloatArray, tuple[int, ...]]:
        """``value`` as ``(S, n)`` rows and its leading shape; refuses a wrong last axis."""
        arr = np.asarray(value, dtype=float)
        if arr.ndim == 0 or arr.shape[-1] != self.dim:
            raise InvalidParameterError(
                f"{name}: expected shape (..., {self.dim}), got {arr.shape}"
            )
        if not np.all(np.isfinite(arr)):
            raise InvalidParameterError(f"{name}: must be finite")
        return arr.reshape(-1, self.dim), arr.shape[:-1]

    # -- dynamics -----------------------------------------------------------------------------

    def mass_matrix(self, q: ArrayLike) -> FloatArray:
        """Joint-space mass matrix ``M(q)`` (CRBA) in the caller's joint order.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Joint positions, rad (revolute) or m (prismatic).

        Returns
        -------
        ndarray, shape=(..., n, n)
            ``M``, kg·m² (revolute rows/columns) or kg (prismatic).
        """
        rows, lead = self._samples(q, "q")
        out = np.empty((rows.shape[0], self.dim, self.dim))
        order = np.ix_(self._iv, self._iv)
        for k, qk in enumerate(rows):
            m = self._pin.crba(self._model, self._data, self._to_pin_q(qk))
            m = np.triu(m) + np.triu(m, 1).T  # CRBA fills the upper triangle only
            out[k] = m[order]
        return out.reshape(*lead, self.dim, self.dim)

    def gravity_torque(self, q: ArrayLike) -> FloatArray:
        """Generalized gravity force ``g(q)`` (the torque that holds the robot still).

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Joint positions, rad or m.

        Returns
        -------
        ndarray, shape=(..., n)
            Torques, N·m (revolute) or forces, N (prismatic).
        """
        rows, lead = self._samples(q, "q")
        out = np.empty_like(rows)
        for k, qk in enumerate(rows):
            g = self._pin.computeGeneralizedGravity(self._model, self._data, self._to_pin_q(qk))
            out[k] = np.asarray(g)[self._iv]
        return out.reshape(*lead, self.dim)

    def inverse_dynamics(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike) -> FloatArray:
        """Joint torques ``τ = M q̈ + C q̇ + g`` by the recursive Newton–Euler algorithm.

        Parameters
        ----------
        q, qd, qdd : array_like, shape=(..., n)
            Joint positions (rad or m), velocities (rad/s or m/s) and accelerations
            (rad/s² or m/s²), same shape.

        Returns
        -------
        ndarray, shape=(..., n)
            Torques, N·m (revolute) or forces, N (prismatic), gravity included.
        """
        rows, lead = self._samples(q, "q")
        vel, lead_v = self._samples(qd, "qd")
        acc, lead_a = self._samples(qdd, "qdd")
        if not lead == lead_v == lead_a:
            raise InvalidParameterError(
                f"q, qd, qdd: shapes differ ({lead}, {lead_v}, {lead_a} before the last axis)"
            )
        out = np.empty_like(rows)
        for k in range(rows.shape[0]):
            tau = self._pin.rnea(
                self._model,
                self._data,
                self._to_pin_q(rows[k]),
                self._to_pin_v(vel[k]),
                self._to_pin_v(acc[k]),
            )
            out[k] = np.asarray(tau)[self._iv]
        return out.reshape(*lead, self.dim)

    def frame_position(self, q: ArrayLike, frame: str) -> FloatArray:
        """World position of a URDF frame (a link or a joint frame).

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Joint positions, rad or m.
        frame : str
            Name of a link or joint of the URDF.

        Returns
        -------
        ndarray, shape=(..., 3)
            Frame origin in the world (base) frame, m.

        Raises
        ------
        InvalidParameterError
            ``frame`` is not a frame of the model.
        """
        if not isinstance(frame, str) or not self._model.existFrame(frame):
            names = sorted({str(f.name) for f in self._model.frames})
            raise InvalidParameterError(f"frame: {frame!r} is not a frame of the URDF ({names})")
        fid = self._model.getFrameId(frame)
        rows, lead = self._samples(q, "q")
        out = np.empty((rows.shape[0], 3))
        for k, qk in enumerate(rows):
            self._pin.framesForwardKinematics(self._model, self._data, self._to_pin_q(qk))
            out[k] = np.asarray(self._data.oMf[fid].translation)
        return out.reshape(*lead, 3)

    def torque_cost(
        self,
        t: ArrayLike,
        q: ArrayLike,
        qd: ArrayLike,
        qdd: ArrayLike,
        weight: ArrayLike | None = None,
    ) -> float:
        """``∫ τᵀ W τ dt`` of a sampled trajectory, τ by RNEA, integrated by composite Simpson.

        Parameters
        ----------
        t : array_like, shape=(K,)
            Sample times, s, strictly increasing, ``K`` odd (uniform spacing makes the rule
            exact for integrands cubic in t).
        q, qd, qdd : array_like, shape=(K, n)
            Joint positions, velocities and accelerations at ``t`` (rad, rad/s, rad/s²).
        weight : array_like, shape=(n,) or (n, n), optional
            ``W``: a diagonal or a symmetric positive semi-definite matrix; identity by default.

        Returns
        -------
        float
            The cost, N²·m²·s with the identity weight.
        """
        times = _checked_times(t)
        w = effort_weight_matrix(weight, self.dim)
        tau = self.inverse_dynamics(q, qd, qdd)
        if tau.shape != (times.size, self.dim):
            raise InvalidParameterError(
                f"q, qd, qdd: expected shape ({times.size}, {self.dim}), got {tau.shape}"
            )
        integrand = np.einsum("ki,ij,kj->k", tau, w, tau)
        return float(_simpson_weights(times) @ integrand)


@dataclass(frozen=True)
class TrajectoryScore(ClosedForm, ResultMixin):
    """A trajectory scored by Pinocchio's inverse dynamics.

    Attributes
    ----------
    torque_squared : float
        ``∫‖τ‖² dt`` by composite Simpson, N²·m²·s.
    peak_velocity : ndarray, shape=(n,)
        ``max_t |q̇_i|`` per joint on the samples, rad/s (or m/s).
    peak_torque : ndarray, shape=(n,)
        ``max_t |τ_i|`` per joint on the samples, N·m (or N).
    samples : int
        Number of samples used.
    """

    torque_squared: float
    peak_velocity: FloatArray
    peak_torque: FloatArray
    samples: int
    _how = "scored by Pinocchio's RNEA on samples, integrated by composite Simpson"


def score_trajectory(
    scorer: PinocchioScorer,
    qfun: Callable[[FloatArray], tuple[ArrayLike, ArrayLike, ArrayLike]],
    duration: float,
    samples: int = 2001,
) -> TrajectoryScore:
    """Sample a trajectory uniformly on ``[0, duration]`` and score it.

    Parameters
    ----------
    scorer : PinocchioScorer
        The robot.
    qfun : callable
        ``qfun(t)`` with ``t`` of shape ``(K,)`` (s) returns ``(q, qd, qdd)``, each of shape
        ``(K, n)`` (rad, rad/s, rad/s²).
    duration : float
        Length of the trajectory, s.
    samples : int
        Odd number of uniform samples, ≥ 3.

    Returns
    -------
    TrajectoryScore
        ``∫‖τ‖² dt`` and the per-joint peak ``|q̇|`` and ``|τ|``.

    Raises
    ------
    InvalidParameterError
        A bad ``duration`` or ``samples``, or arrays of the wrong shape from ``qfun``.
    """
    duration = bounded_scalar(duration, "duration", 1e-9, 1e9)
    t = _checked_times(np.linspace(0.0, duration, whole_number(samples, "samples", 3)))
    q, qd, qdd = (np.asarray(a, dtype=float) for a in qfun(t))
    tau = scorer.inverse_dynamics(q, qd, qdd)
    if tau.shape != (t.size, scorer.dim):
        raise InvalidParameterError(
            f"qfun: expected arrays of shape ({t.size}, {scorer.dim}), got {tau.shape}"
        )
    return TrajectoryScore(
        torque_squared=float(_simpson_weights(t) @ np.einsum("ki,ki->k", tau, tau)),
        peak_velocity=np.max(np.abs(qd), axis=0),
        peak_torque=np.max(np.abs(tau), axis=0),
        samples=int(t.size),
    )
