"""Figure data of the body executing a gait in the world, frame by frame (no physics here).

The studio's animation draws a :class:`~geomotion.locomotion.motion.BodyMotion` (from
:func:`~geomotion.locomotion.motion.body_motion`): at frame ``i`` the body's polylines in the
world, the trace of the body frame's origin up to that frame, and the frame's axes as two short
segments at its pose. Everything here is read from the result's ``poses`` and ``outlines``; the
functions only reshape them into the column dictionaries Bokeh's ``ColumnDataSource`` takes
(``multi_line`` for the body and the axes, ``line`` for the trace, ``scatter`` for the cycle
ends) and compute an equal-aspect extent that holds every frame.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError

__all__ = [
    "AXIS_COLOURS",
    "AXIS_FRACTION",
    "EXTENT_MARGIN",
    "animation_data",
    "frame_axis_length",
    "motion_extent",
    "motion_frame",
]

#: length of the drawn frame axes as a fraction of the body's size at the first frame
AXIS_FRACTION = 0.3
#: margin around everything drawn, as a fraction of the larger span
EXTENT_MARGIN = 0.08
#: colours of the body frame's x and y axes
AXIS_COLOURS = ("#d62728", "#2ca02c")


def _points(motion: Any) -> FloatArray:
    """Every outline point of every frame and every frame origin, ``(N, 2)``."""
    lines = [np.asarray(p, dtype=float) for frame in motion.outlines for p in frame]
    return np.vstack([*lines, np.asarray(motion.poses, dtype=float)[:, :2]])


def frame_axis_length(motion: Any) -> float:
    """The length of the drawn frame axes: :data:`AXIS_FRACTION` of the body's size.

    Parameters
    ----------
    motion : BodyMotion
        The motion drawn.

    Returns
    -------
    float
        m (plot units for a body not to scale); the body's size is the diagonal of its first
        frame's bounding box (the whole extent's if the body is a point).
    """
    first = [np.asarray(p, dtype=float) for p in motion.outlines[0]]
    points = np.vstack(first) if first else np.zeros((1, 2))
    size = float(np.hypot(*np.ptp(points, axis=0)))
    if size <= 0.0:
        size = float(np.hypot(*np.ptp(_points(motion), axis=0))) or 1.0
    return AXIS_FRACTION * size


def motion_extent(motion: Any, margin: float = EXTENT_MARGIN) -> dict[str, tuple[float, float]]:
    """Equal-aspect plot ranges that hold every frame, the trace and the axes, with a margin.

    Parameters
    ----------
    motion : BodyMotion
        The motion drawn.
    margin : float
        Margin on each side as a fraction of the larger span.

    Returns
    -------
    dict
        ``x_range`` and ``y_range``, each ``(start, end)`` in m, of the same length and centred on
        everything drawn.
    """
    poses = np.asarray(motion.poses, dtype=float)
    reach = frame_axis_length(motion)
    c, s = np.cos(poses[:, 2]), np.sin(poses[:, 2])
    x_tips = poses[:, :2] + reach * np.column_stack([c, s])
    y_tips = poses[:, :2] + reach * np.column_stack([-s, c])
    points = np.vstack([_points(motion), x_tips, y_tips])
    lo, hi = points.min(axis=0), points.max(axis=0)
    half = 0.5 * float(np.max(hi - lo)) * (1.0 + 2.0 * margin)
    half = half if half > 0.0 else 1.0
    centre = 0.5 * (lo + hi)
    return {
        "x_range": (float(centre[0] - half), float(centre[0] + half)),
        "y_range": (float(centre[1] - half), float(centre[1] + half)),
    }


def _checked_index(motion: Any, index: Any) -> int:
    count = len(motion.t)
    ok = isinstance(index, int | np.integer) and not isinstance(index, bool | np.bool_)
    if not ok or not 0 <= int(index) < count:
        raise InvalidParameterError(
            f"`index` must be a frame number from 0 to {count - 1}, got {index!r:.40}"
        )
    return int(index)


def motion_frame(motion: Any, index: int, axis_length: float | None = None) -> dict[str, Any]:
    """The data of frame ``index``: body, trace so far, the frame's axes and a caption.

    Parameters
    ----------
    motion : BodyMotion
        The motion drawn.
    index : int
        Frame number, ``0 … len(motion.t) − 1``.
    axis_length : float, optional
        Length of the drawn axes (default :func:`frame_axis_length`).

    Returns
    -------
    dict
        ``body``: ``{"xs", "ys"}``, one list of coordinates per polyline (``multi_line``);
        ``trace``: ``{"x", "y"}``, the body frame's origin at frames ``0 … index``
        (``line``); ``axes``: ``{"xs", "ys", "axis", "colour"}``, the frame's x and y axes
        as two segments from its origin (``multi_line``); ``t`` (cycles) and ``caption``.
    """
    i = _checked_index(motion, index)
    length = frame_axis_length(motion) if axis_length is None else float(axis_length)
    lines = [np.asarray(p, dtype=float) for p in motion.outlines[i]]
    poses = np.asarray(motion.poses, dtype=float)
    x, y, theta = poses[i]
    c, s = np.cos(theta), np.sin(theta)
    tips = [(x + length * c, y + length * s), (x - length * s, y + length * c)]
    t = float(motion.t[i])
    return {
        "body": {"xs": [p[:, 0].tolist() for p in lines], "ys": [p[:, 1].tolist() for p in lines]},
        "trace": {"x": poses[: i + 1, 0].tolist(), "y": poses[: i + 1, 1].tolist()},
        "axes": {
            "xs": [[float(x), float(tx)] for tx, _ in tips],
            "ys": [[float(y), float(ty)] for _, ty in tips],
            "axis": ["x", "y"],
            "colour": list(AXIS_COLOURS),
        },
        "t": t,
        "caption": f"t = {t:.3f} cycles, frame {motion.frame}",
    }


def animation_data(motion: Any) -> dict[str, Any]:
    """Everything a player needs: every frame's data, the extent, the whole path, cycle ends.

    Parameters
    ----------
    motion : BodyMotion
        The motion drawn.

    Returns
    -------
    dict
        ``frames``: :func:`motion_frame` of every frame (in order); ``extent``:
        :func:`motion_extent`; ``path``: ``{"x", "y"}`` of the origin at every frame (a faint
        guide); ``cycle_ends``: ``{"x", "y", "cycle"}`` of the origin after ``0 … cycles``
        cycles; ``to_scale``: whether the body is drawn to scale (False for a fitted model).
    """
    length = frame_axis_length(motion)
    poses = np.asarray(motion.poses, dtype=float)
    ends = poses[:: motion.frames_per_cycle]
    return {
        "frames": [motion_frame(motion, i, length) for i in range(len(motion.t))],
        "extent": motion_extent(motion),
        "path": {"x": poses[:, 0].tolist(), "y": poses[:, 1].tolist()},
        "cycle_ends": {
            "x": ends[:, 0].tolist(),
            "y": ends[:, 1].tolist(),
            "cycle": list(range(len(ends))),
        },
        "to_scale": bool(motion.to_scale),
    }
