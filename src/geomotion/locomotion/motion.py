"""The body executing a gait in the world: the body frame's pose and the body's outline per frame.

:func:`body_motion` runs a gait for a few cycles from the identity and returns, at evenly spaced
phases, the shape, the world pose ``g(t) = (x, y, θ)`` of the *chosen* body frame (the
connection's: ``com``, ``middle``, ``link:K``, minimum perturbation, …) and the body's outline
in the world.

*Poses.* The reconstruction equation ``ġ = g ξ̂``, ``ξ = −A(γ(t)) γ'(t)`` (eq. 4.1) is
integrated in the connection's own coordinates over one cycle, piece by piece between the
frames and the gait's corners, by the 4th-order Magnus method of
:mod:`~geomotion.locomotion.reconstruction` (exact SE(2) exponentials) with step doubling on
every piece until two successive results agree to ``1e-12 + 1e-10·|piece|`` after Richardson
extrapolation. The body velocity depends on the phase only, so the poses of later cycles are
``G^c · g(t)`` with ``G`` the integrated cycle: the pose after ``k`` cycles is ``Gᵏ``.

*Outlines.* ``body.outlines(r)`` draws the body in the frame it was built in. A derived frame
(a connection with a ``frame_change``, such as minimum perturbation) sits at the pose ``h(r)``
in that frame, so the outline in the derived frame is ``h(r)⁻¹ · outline`` and in the world
``g(t) · h(r)⁻¹ · outline``. Whichever frame reconstructs the motion, the body does the same
thing in the world: the outlines of two frames differ by one fixed rigid motion (the frames'
offset at the start shape). A fitted model has no geometry: its outline is a short bar in plot
units (:class:`~geomotion.empirical.fitted.FittedBody`), and :attr:`BodyMotion.to_scale` is
False.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from geomotion._typing import FloatArray
from geomotion.blas import small_matrix_kernel
from geomotion.errors import InvalidParameterError, SolverError
from geomotion.limits import check_size
from geomotion.locomotion.connection import approximation_errors
from geomotion.locomotion.gaits import Gait
from geomotion.locomotion.reconstruction import (
    DISPLACEMENT_RTOL,
    magnus_nodes,
    magnus_twists,
    se2_compose,
    se2_exp,
    se2_inverse,
)
from geomotion.results import ClosedForm, ResultMixin, require_finite
from geomotion.serialization import jsonable

__all__ = ["MAX_MOTION_FRAMES", "MOTION_FRAMES_PER_CYCLE", "BodyMotion", "body_motion"]

#: default frames per gait cycle of :func:`body_motion`
MOTION_FRAMES_PER_CYCLE = 48
#: ceiling of ``cycles × frames_per_cycle`` (``GEOMOTION_MAX_MOTION_FRAMES``); 20 000 frames of the
#: three-link swimmer take 2.6 s and about 70 MB (every frame keeps its outline)
MAX_MOTION_FRAMES = 20_000
#: absolute tolerance of each piece between frames (its relative one is DISPLACEMENT_RTOL)
_PIECE_ATOL = 1e-12
#: Magnus steps of a piece's first (coarse) evaluation, and the most before giving up
_FIRST_STEPS = 4
_MAX_STEPS = 2**16


@dataclass(frozen=True)
class BodyMotion(ResultMixin, ClosedForm):
    """The body executing a gait in the world, frame by frame, from the identity.

    Attributes
    ----------
    system, frame : str
        Model name and the body frame the poses are of.
    gait : dict
        The gait's definition (:meth:`Gait.to_dict`).
    cycles, frames_per_cycle : int
        Cycles run and frames per cycle (``F = cycles · frames_per_cycle + 1`` frames).
    t : ndarray, shape=(F,)
        Time of each frame in cycles (``0, 1/frames_per_cycle, …, cycles``).
    shapes : ndarray, shape=(F, n)
        The shape at each frame (rad, or rad/m for serpenoid amplitudes).
    poses : ndarray, shape=(F, 3)
        World pose ``(x, y, θ)`` (m, m, rad) of the body frame; ``poses[0]`` is the identity and
        ``poses[k · frames_per_cycle]`` is ``netᵏ``.
    outlines : tuple of tuple of ndarray, each shape=(k, 2)
        Per frame, the body's polylines in the world (m; plot units if not :attr:`to_scale`).
    net : ndarray, shape=(3,)
        The pose after one cycle (m, m, rad).
    to_scale : bool
        Whether the outlines are the body's geometry (False for a fitted model's bar).
    accuracy : dict
        The stated errors of the model's approximations
        (:func:`~geomotion.locomotion.connection.approximation_errors`).
    """

    system: str
    frame: str
    gait: dict[str, Any]
    cycles: int
    frames_per_cycle: int
    t: FloatArray
    shapes: FloatArray
    poses: FloatArray
    outlines: tuple[tuple[FloatArray, ...], ...]
    net: FloatArray
    to_scale: bool = True
    accuracy: dict[str, float] = field(default_factory=dict)

    _how: ClassVar[str] = (
        "4th-order Magnus reconstruction between frames, step doubling to rtol 1e-10 per piece"
    )

    @property
    def cycle_poses(self) -> FloatArray:
        """The body frame's pose after ``0, 1, …, cycles`` cycles.

        Returns
        -------
        ndarray, shape=(cycles + 1, 3)
            ``(x, y, θ)`` (m, m, rad); row ``k`` is ``netᵏ``.
        """
        return self.poses[:: self.frames_per_cycle]

    def pose_dict(self) -> dict[str, Any]:
        """The poses alone, without shapes and outlines (``displacement --motion-cycles``).

        Returns
        -------
        dict
            ``frame``, ``cycles``, ``frames_per_cycle``, ``t`` (cycles), ``poses`` (one
            ``[x, y, θ]`` per frame) and ``cycle_poses`` (after ``0 … cycles`` cycles).
        """
        return {
            "frame": self.frame,
            "cycles": self.cycles,
            "frames_per_cycle": self.frames_per_cycle,
            "t": jsonable(self.t),
            "poses": jsonable(self.poses),
            "cycle_poses": jsonable(self.cycle_poses),
        }

    def summary(self) -> str:
        """A few lines: the model, the frames, the pose per cycle and at the end.

        Returns
        -------
        str
        """

        def row(v: FloatArray) -> str:
            return "  ".join(f"{x: .6g}" for x in v)

        return "\n".join(
            [
                f"{self.system}, {self.gait.get('kind')} gait, frame {self.frame}: "
                f"{self.cycles} cycles, {len(self.t)} frames",
                "  per cycle (x, y, θ) = " + row(self.net),
                "  at the end (x, y, θ) = " + row(self.poses[-1]),
            ]
        )


def _body_velocities(connection: Any, gait: Gait, t: FloatArray) -> FloatArray:
    """``ξ = −A(γ(t)) γ'(t)`` at phases ``t`` of any shape: ``(..., 3)``."""
    values = connection.values(gait.point(t))
    return -np.einsum("...ci,...i->...c", values.connection, gait.velocity(t))


def _ordered_products(poses: FloatArray) -> FloatArray:
    """``p_0 · p_1 ⋯`` along axis 1 of ``(P, S, 3)`` by pairwise reduction: ``(P, 3)``."""
    while poses.shape[1] > 1:
        if poses.shape[1] % 2:
            poses = np.concatenate([poses, np.zeros((poses.shape[0], 1, 3))], axis=1)
        poses = se2_compose(poses[:, 0::2], poses[:, 1::2])
    return poses[:, 0]


def _piece_poses(
    connection: Any, gait: Gait, starts: FloatArray, stops: FloatArray, steps: int
) -> FloatArray:
    """Each piece ``[start, stop]`` by ``steps`` Magnus steps, from the identity: ``(P, 3)``."""
    nodes = [magnus_nodes(a, b, steps) for a, b in zip(starts, stops, strict=True)]
    left = np.array([n[0] for n in nodes])
    right = np.array([n[1] for n in nodes])
    xi = _body_velocities(connection, gait, np.stack([left, right]))  # (2, P, S, 3)
    twists = np.stack(
        [
            magnus_twists(xi[0, p], xi[1, p], float(b - a) / steps)
            for p, (a, b) in enumerate(zip(starts, stops, strict=True))
        ]
    )
    return _ordered_products(se2_exp(twists))


def _pieces(connection: Any, gait: Gait, knots: FloatArray) -> FloatArray:
    """The motion over each interval of ``knots``, to tolerance (module docstring): ``(P, 3)``."""
    starts, stops = knots[:-1], knots[1:]
    out = np.empty((starts.size, 3))
    todo = np.arange(starts.size)
    steps = _FIRST_STEPS
    coarse = _piece_poses(connection, gait, starts, stops, steps)
    while todo.size:
        steps *= 2
        fine = _piece_poses(connection, gait, starts[todo], stops[todo], steps)
        estimate = np.abs(fine - coarse) / 15.0
        done = np.all(estimate <= _PIECE_ATOL + DISPLACEMENT_RTOL * np.abs(fine), axis=1)
        out[todo[done]] = fine[done] + (fine[done] - coarse[done]) / 15.0
        todo, coarse = todo[~done], fine[~done]
        if todo.size and steps >= _MAX_STEPS:
            raise SolverError(
                "the motion did not converge between frames; the gait or connection is not "
                "smooth enough"
            )
    return out


def _cycle(connection: Any, gait: Gait, frames_per_cycle: int) -> FloatArray:
    """Poses at phases ``j / frames_per_cycle``, ``j = 0 … frames_per_cycle``: ``(F+1, 3)``."""
    frames = np.arange(frames_per_cycle + 1) / frames_per_cycle
    corners = np.clip(np.asarray(gait.breaks, dtype=float), 0.0, 1.0)
    knots = np.union1d(frames, corners)
    knots = knots[np.concatenate([[True], np.diff(knots) > 1e-12])]
    pieces = _pieces(connection, gait, knots)
    running = np.zeros((knots.size, 3))
    for k, piece in enumerate(pieces):
        running[k + 1] = se2_compose(running[k], piece)
    return running[np.abs(knots[None, :] - frames[:, None]).argmin(axis=1)]


def _placed(pose: FloatArray, polylines: list[FloatArray]) -> tuple[FloatArray, ...]:
    """Polylines ``(k, 2)`` moved by the pose ``(x, y, θ)``."""
    out = []
    for line in polylines:
        points = np.column_stack([line, np.zeros(len(line))])
        out.append(se2_compose(pose, points)[:, :2])
    return tuple(out)


def _outlines_in_frame(body: Any, connection: Any, shapes: FloatArray) -> list[list[FloatArray]]:
    """The body's polylines at each shape in the connection's frame (``h(r)⁻¹ · outline``)."""
    drawn = [[np.asarray(p, dtype=float) for p in body.outlines(r)] for r in shapes]
    change = getattr(connection, "frame_change", None)
    if change is None:
        return drawn
    offsets = se2_inverse(change.pose_at(shapes))
    return [list(_placed(h, lines)) for h, lines in zip(offsets, drawn, strict=True)]


def _checked_counts(cycles: Any, frames_per_cycle: Any) -> tuple[int, int]:
    from geomotion.validation import whole_number

    cycles = whole_number(cycles, "cycles", minimum=1)
    frames_per_cycle = whole_number(frames_per_cycle, "frames_per_cycle", minimum=1)
    check_size(
        cycles * frames_per_cycle,
        f"`cycles` × `frames_per_cycle` ({cycles} × {frames_per_cycle})",
        "MOTION_FRAMES",
        MAX_MOTION_FRAMES,
        "every frame keeps the body's outline in the world",
    )
    return cycles, frames_per_cycle


@small_matrix_kernel
def body_motion(
    model: Any,
    gait: Gait,
    *,
    cycles: int = 3,
    frames_per_cycle: int = MOTION_FRAMES_PER_CYCLE,
) -> BodyMotion:
    """The body executing ``gait`` in the world for ``cycles`` cycles (the front door).

    Parameters
    ----------
    model : LocomotionModel
        Body and connection (:func:`~geomotion.locomotion.models.locomotion_model`), in the body
        frame whose poses are wanted; a system name means that system in its own frame.
    gait : Gait
        The closed shape curve, one cycle over ``t ∈ [0, 1)``.
    cycles : int, optional
        Cycles to run, at least 1.
    frames_per_cycle : int, optional
        Frames per cycle, at least 1; ``cycles × frames_per_cycle`` is at most
        :data:`MAX_MOTION_FRAMES` (``GEOMOTION_MAX_MOTION_FRAMES``).

    Returns
    -------
    BodyMotion
        ``cycles · frames_per_cycle + 1`` frames, the first at the identity and the gait's start.
    """
    from geomotion.empirical.fitted import FittedBody
    from geomotion.locomotion._arguments import checked_gait, checked_model

    model, gait = checked_model(model), checked_gait(gait)
    cycles, frames_per_cycle = _checked_counts(cycles, frames_per_cycle)
    connection = model.connection
    if gait.dim != connection.dim:
        raise InvalidParameterError(
            f"`gait` has {gait.dim} shape variables but {connection.name} has {connection.dim}"
        )
    within = _cycle(connection, gait, frames_per_cycle)  # (frames_per_cycle + 1, 3)
    net = within[-1]
    shapes = gait.point(np.arange(frames_per_cycle) / frames_per_cycle)
    local = _outlines_in_frame(model.body, connection, shapes)
    poses: list[FloatArray] = []
    outlines: list[tuple[FloatArray, ...]] = []
    start = np.zeros(3)
    for _ in range(cycles):
        block = se2_compose(start, within[:-1])
        poses.append(block)
        outlines.extend(_placed(p, lines) for p, lines in zip(block, local, strict=True))
        start = se2_compose(start, net)
    poses.append(start[None, :])
    outlines.append(_placed(start, local[0]))
    result = BodyMotion(
        system=connection.name,
        frame=connection.frame,
        gait=gait.to_dict(),
        cycles=cycles,
        frames_per_cycle=frames_per_cycle,
        t=np.arange(cycles * frames_per_cycle + 1) / frames_per_cycle,
        shapes=np.vstack([np.tile(shapes, (cycles, 1)), shapes[:1]]),
        poses=np.vstack(poses),
        outlines=tuple(outlines),
        net=net,
        to_scale=not isinstance(model.body, FittedBody),
        accuracy=approximation_errors(connection),
    )
    return require_finite(result, "the body's motion")
