"""Figure data of the body executing a gait (``geomotion.studio.animation``): only the result's
numbers, reshaped for Bokeh."""

import numpy as np
import pytest

from geomotion.errors import InvalidParameterError
from geomotion.locomotion import CircleGait, locomotion_model
from geomotion.locomotion.motion import body_motion
from geomotion.studio.animation import (
    AXIS_FRACTION,
    EXTENT_MARGIN,
    animation_data,
    frame_axis_length,
    motion_extent,
    motion_frame,
)


@pytest.fixture(scope="module")
def motion():
    model = locomotion_model("low-re-swimmer", frame="minimum-perturbation")
    lo, hi = model.connection.shape_range
    gait = CircleGait([0.5 * (lo + hi) + 0.1 * (hi - lo)] * 2, 0.3 * (hi - lo))
    return body_motion(model, gait, cycles=2, frames_per_cycle=12)


def _lines(columns):
    """The polylines of ``multi_line`` columns ``xs``/``ys`` as ``(k, 2)`` arrays."""
    return [np.column_stack(p) for p in zip(columns["xs"], columns["ys"], strict=True)]


@pytest.mark.parametrize("index", [0, 7, 24])
def test_a_frame_draws_the_results_outline_and_the_trace_so_far(motion, index):
    frame = motion_frame(motion, index)
    assert len(frame["body"]["xs"]) == len(motion.outlines[index]) == 3
    for drawn, line in zip(_lines(frame["body"]), motion.outlines[index], strict=True):
        np.testing.assert_array_equal(drawn, line)
    trace = np.column_stack([frame["trace"]["x"], frame["trace"]["y"]])
    np.testing.assert_array_equal(trace, motion.poses[: index + 1, :2])
    assert frame["t"] == motion.t[index] and "minimum-perturbation" in frame["caption"]


@pytest.mark.parametrize("index", [0, 5, 13, 24])
def test_the_axes_are_the_body_frame_at_its_pose(motion, index):
    frame = motion_frame(motion, index)
    x, y, theta = motion.poses[index]
    segments = np.array(_lines(frame["axes"]))  # (2, 2, 2): axis, end, coordinate
    np.testing.assert_allclose(segments[:, 0], [[x, y], [x, y]])
    ends = segments[:, 1]
    length = frame_axis_length(motion)
    np.testing.assert_allclose(ends[0] - [x, y], length * np.array([np.cos(theta), np.sin(theta)]))
    np.testing.assert_allclose(ends[1] - [x, y], length * np.array([-np.sin(theta), np.cos(theta)]))
    assert frame["axes"]["axis"] == ["x", "y"] and len(frame["axes"]["colour"]) == 2


def test_the_axis_length_is_a_fraction_of_the_body(motion):
    first = np.vstack(motion.outlines[0])
    size = np.hypot(*(first.max(axis=0) - first.min(axis=0)))
    assert frame_axis_length(motion) == pytest.approx(AXIS_FRACTION * size)
    assert motion_frame(motion, 3, axis_length=2.0)["axes"]["xs"][0][1] == pytest.approx(
        motion.poses[3, 0] + 2.0 * np.cos(motion.poses[3, 2])
    )


def test_the_extent_is_square_and_holds_every_frame_with_a_margin(motion):
    extent = motion_extent(motion)
    (x0, x1), (y0, y1) = extent["x_range"], extent["y_range"]
    assert x1 - x0 == pytest.approx(y1 - y0)
    data = animation_data(motion)
    drawn = []
    for frame in data["frames"]:
        for key in ("body", "axes"):
            drawn += _lines(frame[key])
    points = np.vstack(drawn)
    span = max(np.ptp(points[:, 0]), np.ptp(points[:, 1]))
    assert points[:, 0].min() >= x0 and points[:, 0].max() <= x1
    assert points[:, 1].min() >= y0 and points[:, 1].max() <= y1
    gap = min(points[:, 0].min() - x0, x1 - points[:, 0].max())
    assert gap >= EXTENT_MARGIN * span * 0.999  # the larger span has exactly that margin
    assert extent == data["extent"]


def test_the_animation_holds_every_frame_the_path_and_the_cycle_ends(motion):
    data = animation_data(motion)
    assert len(data["frames"]) == len(motion.t) == 25
    np.testing.assert_array_equal(data["path"]["x"], motion.poses[:, 0])
    ends = np.column_stack([data["cycle_ends"]["x"], data["cycle_ends"]["y"]])
    np.testing.assert_array_equal(ends, motion.poses[[0, 12, 24], :2])
    assert data["cycle_ends"]["cycle"] == [0, 1, 2] and data["to_scale"] is True
    assert data["frames"][24] == motion_frame(motion, 24)


def test_the_data_goes_into_bokeh_sources_as_is(motion):
    from bokeh.models import ColumnDataSource
    from bokeh.plotting import figure

    data = animation_data(motion)
    frame = data["frames"][5]
    fig = figure(match_aspect=True, x_range=data["extent"]["x_range"])
    fig.multi_line("xs", "ys", source=ColumnDataSource(frame["body"]))
    fig.multi_line("xs", "ys", color="colour", source=ColumnDataSource(frame["axes"]))
    fig.line("x", "y", source=ColumnDataSource(frame["trace"]))
    fig.scatter("x", "y", source=ColumnDataSource(data["cycle_ends"]))
    source = ColumnDataSource(frame["body"])
    source.data = data["frames"][6]["body"]  # what a Player callback does
    assert source.data["xs"] == data["frames"][6]["body"]["xs"]


@pytest.mark.parametrize("index", [-1, 25, 1.0, True, "3", None])
def test_a_frame_outside_the_motion_is_refused_naming_the_index(motion, index):
    with pytest.raises(InvalidParameterError, match="`index` must be a frame number from 0 to 24"):
        motion_frame(motion, index)
