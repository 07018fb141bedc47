"""What a hybrid run looks like: attachment path, the flight after the bounce, the contact profile.

:func:`trajectory_view` derives from a :class:`~geomotion.impact.HybridResult` everything the
trajectory figure draws, so that the figure computes no physics: the attachment point's path, the
free flight after the bounce up to where the tether would go taut again (eq. 5.1), and the
stretch, tension (eqs. 5.4–5.5 plus the dashpot) and tether-frame velocities through the contact.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.impact._results import Evaluated
from geomotion.impact.hybrid import TAUT, BounceRecord, HybridResult
from geomotion.results import ResultMixin
from geomotion.validation import as_float_array, positive_scalar

__all__ = [
    "ContactProfile",
    "FreeFlight",
    "TrajectoryView",
    "attachment_points",
    "contact_profile",
    "free_flight",
    "trajectory_view",
]


def attachment_points(states: ArrayLike, attachment_radius: float) -> FloatArray:
    """World position of the attachment point, ``(x + ℓ cos φ, y + ℓ sin φ)``.

    Parameters
    ----------
    states : array_like, shape=(n, 6)
        ``(x, y, φ, ẋ, ẏ, φ̇)`` as in :func:`geomotion.impact.simulate_hybrid`.
    attachment_radius : float
        ``ℓ``, m.

    Returns
    -------
    ndarray, shape=(n, 2)
        m.
    """
    st = np.atleast_2d(as_float_array(states, "states"))
    return np.column_stack(
        [
            st[:, 0] + attachment_radius * np.cos(st[:, 2]),
            st[:, 1] + attachment_radius * np.sin(st[:, 2]),
        ]
    )


@dataclass(frozen=True)
class FreeFlight(Evaluated):
    """Free flight (eq. 5.1) from a state, cut where the tether would go taut again.

    Attributes
    ----------
    t : ndarray, shape=(n,)
        Time since the start, s.
    states : ndarray, shape=(n, 6)
        ``(x, y, φ, ẋ, ẏ, φ̇)``.
    next_contact : float or None
        Time at which the attachment point first reaches the tether length again (the sample
        where the flight is cut), s; ``None`` if it does not within the duration.
    """

    t: FloatArray
    states: FloatArray
    next_contact: float | None

    @property
    def message(self) -> str:
        """How the flight ended."""
        if self.next_contact is None:
            return "free flight to the end of the duration"
        return f"free flight until the tether is reached again at t = {self.next_contact:.6g} s"


def free_flight(
    state: ArrayLike,
    *,
    attachment_radius: float,
    length: float,
    duration: float,
    samples: int = 400,
) -> FreeFlight:
    """Sample free flight from ``state``; stop where the attachment point reaches ``length``.

    Parameters
    ----------
    state : array_like, shape=(6,)
        ``(x, y, φ, ẋ, ẏ, φ̇)`` at the start (e.g. the taut→slack state of a bounce).
    attachment_radius : float
        ``ℓ``, m.
    length : float
        Tether length ``L₀``, m.
    duration : float
        Longest flight drawn, s (> 0).
    samples : int
        Samples over ``duration`` (>= 4).

    Returns
    -------
    FreeFlight
        The first three samples are never taken as a new contact (the tether is still at its
        length there, to rounding).
    """
    y0 = as_float_array(state, "state")
    if y0.shape != (6,):
        raise InvalidParameterError(f"`state` must have shape (6,), got {y0.shape}")
    if samples < 4:
        raise InvalidParameterError(f"`samples` must be >= 4 (got {samples})")
    t = np.linspace(0.0, positive_scalar(duration, "duration"), samples)
    st = np.tile(y0, (samples, 1))
    st[:, :3] += y0[3:][None, :] * t[:, None]
    dist = np.linalg.norm(attachment_points(st, attachment_radius), axis=1)
    over = np.nonzero((dist > length) & (t > 1e-9))[0]
    over = over[over > 2]
    if over.size:
        stop = int(over[0])
        return FreeFlight(t[: stop + 1], st[: stop + 1], float(t[stop]))
    return FreeFlight(t, st, None)


@dataclass(frozen=True)
class ContactProfile(Evaluated):
    """Stretch, tension and tether-frame velocities through one bounce.

    Attributes
    ----------
    t : ndarray, shape=(n,)
        Time since the slack→taut instant at the integrator's taut steps, s.
    stretch : ndarray, shape=(n,)
        ``L − L₀``, m.
    tension : ndarray, shape=(n,)
        ``max(k (L − L₀) + c L̇, 0)``, N.
    t_velocity : ndarray, shape=(n + 2,)
        Times of the velocity samples, s: the taut steps padded by 15 % of the contact on each
        side (the states there are the transition states: free flight keeps them).
    v_r, v_theta : ndarray, shape=(n + 2,)
        Centre velocity along / across the tether direction at contact, m/s.
    omega : ndarray, shape=(n + 2,)
        Spin, rad/s.
    """

    t: FloatArray
    stretch: FloatArray
    tension: FloatArray
    t_velocity: FloatArray
    v_r: FloatArray
    v_theta: FloatArray
    omega: FloatArray

    @property
    def message(self) -> str:
        """What the profile holds."""
        return f"contact profile at {self.t.size} integrator steps"


def contact_profile(run: HybridResult, index: int = 0) -> ContactProfile:
    """The taut phase of bounce ``index`` of ``run``, resolved for plotting.

    Parameters
    ----------
    run : HybridResult
        A run whose only taut phase that overlaps bounce ``index`` is that bounce.
    index : int
        Which bounce.

    Returns
    -------
    ContactProfile
    """
    if not 0 <= index < len(run.bounces):
        raise InvalidParameterError(f"`index` must be in [0, {len(run.bounces)}) (got {index})")
    rec: BounceRecord = run.bounces[index]
    t_all = np.asarray(run.t, dtype=float)
    taut = (np.asarray(run.phase) == TAUT) & (t_all >= rec.t_taut) & (t_all <= rec.t_slack)
    st = np.asarray(run.states, dtype=float)[taut]
    ts = t_all[taut]
    ell = run.puck.attachment_radius
    a = attachment_points(st, ell)
    vel = np.column_stack(
        [st[:, 3] - st[:, 5] * ell * np.sin(st[:, 2]), st[:, 4] + st[:, 5] * ell * np.cos(st[:, 2])]
    )
    dist = np.linalg.norm(a, axis=1)
    ldot = np.sum(a * vel, axis=1) / dist
    stretch = dist - run.tether.length
    tension = np.maximum(run.tether.stiffness * stretch + rec.damping * ldot, 0.0)
    ux, uy = np.cos(rec.tether_direction), np.sin(rec.tether_direction)
    pad = 0.15 * rec.duration
    t_full = np.concatenate([[ts[0] - pad], ts, [ts[-1] + pad]])
    st_full = np.vstack([rec.state_taut, st, rec.state_slack])
    return ContactProfile(
        t=ts - rec.t_taut,
        stretch=stretch,
        tension=tension,
        t_velocity=t_full - rec.t_taut,
        v_r=st_full[:, 3] * ux + st_full[:, 4] * uy,
        v_theta=-st_full[:, 3] * uy + st_full[:, 4] * ux,
        omega=st_full[:, 5],
    )


@dataclass(frozen=True)
class TrajectoryView(ResultMixin):
    """A hybrid run with what its figure draws (:func:`trajectory_view`).

    Attributes
    ----------
    run : HybridResult
    attachment : ndarray, shape=(n, 2)
        Attachment-point path at the run's steps, m.
    after : FreeFlight
        Free flight from the first bounce's taut→slack state.
    attachment_after : ndarray, shape=(k, 2)
        Attachment-point path during ``after``, m.
    profile : ContactProfile
        The first bounce's contact.
    """

    run: HybridResult
    attachment: FloatArray
    after: FreeFlight
    attachment_after: FloatArray
    profile: ContactProfile

    _dict_exclude = ("run",)

    @property
    def success(self) -> bool:
        """The run's success."""
        return bool(self.run.success)

    @property
    def message(self) -> str:
        """The run's message."""
        return self.run.message


def trajectory_view(run: HybridResult, post_time: float) -> TrajectoryView:
    """Everything :func:`geomotion.plots.impact.hybrid_trajectory_figure` draws from ``run``.

    Parameters
    ----------
    run : HybridResult
        A run with at least one bounce.
    post_time : float
        Longest free flight after the first bounce, s (> 0).

    Returns
    -------
    TrajectoryView
    """
    if not run.bounces:
        raise InvalidParameterError("a trajectory view needs a run with a bounce")
    ell = run.puck.attachment_radius
    after = free_flight(
        run.first_bounce.state_slack,
        attachment_radius=ell,
        length=run.tether.length,
        duration=post_time,
    )
    return TrajectoryView(
        run=run,
        attachment=attachment_points(run.states, ell),
        after=after,
        attachment_after=attachment_points(after.states, ell),
        profile=contact_profile(run),
    )
