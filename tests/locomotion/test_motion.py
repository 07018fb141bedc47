"""The body executing a gait in the world (:func:`geomotion.locomotion.motion.body_motion`)."""

import json

import numpy as np
import pytest
from click.testing import CliRunner

from geomotion.cli import main
from geomotion.errors import InvalidParameterError
from geomotion.locomotion import (
    CircleGait,
    ConnectionValues,
    LocomotionModel,
    PolygonGait,
    exact_displacement,
    locomotion_model,
    se2_compose,
    se2_inverse,
)
from geomotion.locomotion.motion import MAX_MOTION_FRAMES, body_motion


def _circle(connection, offset=0.1):
    lo, hi = connection.shape_range
    return CircleGait([0.5 * (lo + hi) + offset * (hi - lo)] * 2, 0.25 * (hi - lo))


@pytest.fixture(scope="module")
def swimmer():
    return locomotion_model("low-re-swimmer")


@pytest.fixture(scope="module")
def swimmer_mp():
    return locomotion_model("low-re-swimmer", frame="minimum-perturbation")


def _power(g, k):
    out = np.zeros(3)
    for _ in range(k):
        out = se2_compose(out, g)
    return out


@pytest.mark.parametrize(
    ("system", "frame"),
    [
        ("low-re-swimmer", None),
        ("low-re-swimmer", "minimum-perturbation"),
        ("high-re-swimmer", "link:1"),
        ("serpenoid-low-re", None),
    ],
)
def test_the_pose_after_k_cycles_is_the_net_displacement_to_the_k(system, frame):
    model = locomotion_model(system, frame=frame)
    gait = _circle(model.connection)
    motion = body_motion(model, gait, cycles=3, frames_per_cycle=20)
    g = exact_displacement(model.connection, gait)
    assert abs(g[2]) > 1e-3  # the cycles do not commute trivially
    np.testing.assert_allclose(motion.poses[0], 0.0, atol=1e-15)
    for k in range(4):
        np.testing.assert_allclose(motion.poses[20 * k], _power(g, k), rtol=0, atol=1e-9)
    np.testing.assert_allclose(motion.net, g, rtol=0, atol=1e-10)
    np.testing.assert_allclose(motion.t[[0, 20, -1]], [0.0, 1.0, 3.0])
    assert motion.frame == model.connection.frame


class _Turner:
    """``ξ = (ṙ₂, 0, ṙ₁)``: the heading is ``r₁``, the body moves along its heading by ``ṙ₂``."""

    name, frame, kind, shape_labels, shape_range, frame_change, dim = (
        "turner",
        "own",
        "viscous",
        ("a", "b"),
        (-2.0, 2.0),
        None,
        2,
    )

    def values(self, r):
        r = np.asarray(r, dtype=float)
        a = np.zeros(r.shape[:-1] + (3, 2))
        a[..., 0, 1], a[..., 2, 0] = -1.0, -1.0
        zero_m = np.zeros(r.shape[:-1] + (2, 2))
        eye = np.broadcast_to(np.eye(2), zero_m.shape)
        return ConnectionValues(
            a, np.zeros(a.shape + (2,)), eye.copy(), np.zeros(zero_m.shape + (2,))
        )

    def metric(self, q):
        return self.values(q).metric

    def metric_derivative(self, q):
        return self.values(q).metric_derivative


class _Stick:
    """A unit stick along the body frame's x axis."""

    name, metric_name = "stick", "power"

    def outlines(self, r):
        return [np.array([[0.0, 0.0], [1.0, 0.0]])]

    def parameters(self):
        return {}


def _turner_closed_form(r, edge, a, b):
    """The rectangle 0→(a,0)→(a,b)→(0,b) under :class:`_Turner`, from the identity."""
    if edge == 0:
        return np.array([0.0, 0.0, r[0]])
    if edge == 1:
        return np.array([np.cos(a) * r[1], np.sin(a) * r[1], a])
    if edge == 2:
        return np.array([b * np.cos(a), b * np.sin(a), r[0]])
    return np.array([b * np.cos(a) + r[1] - b, b * np.sin(a), 0.0])


def test_a_connection_with_a_closed_form_motion_matches_it_at_every_frame():
    a, b = 0.7, 1.3
    gait = PolygonGait([[0.0, 0.0], [a, 0.0], [a, b], [0.0, b]])
    model = LocomotionModel(_Stick(), _Turner())
    motion = body_motion(model, gait, cycles=2, frames_per_cycle=7)  # frames miss the corners
    net = np.array([b * (np.cos(a) - 1.0), b * np.sin(a), 0.0])
    for t, r, pose in zip(motion.t, motion.shapes, motion.poses, strict=True):
        cycle, phase = int(t + 1e-12), t - int(t + 1e-12)
        edge = int(np.clip(np.searchsorted(gait.breaks, phase, side="right") - 1, 0, 3))
        expected = se2_compose(_power(net, cycle), _turner_closed_form(r, edge, a, b))
        np.testing.assert_allclose(pose, expected, rtol=0, atol=1e-12)
    for pose, (stick,) in zip(motion.poses, motion.outlines, strict=True):
        heading = np.array([np.cos(pose[2]), np.sin(pose[2])])
        np.testing.assert_allclose(stick, [pose[:2], pose[:2] + heading], atol=1e-12)


def _rigid_fit(a, b):
    """The rigid motion ``p ↦ R p + c`` taking points ``a`` onto ``b`` (least squares)."""
    ca, cb = a.mean(axis=0), b.mean(axis=0)
    u, _, vt = np.linalg.svd((a - ca).T @ (b - cb))
    rotation = vt.T @ np.diag([1.0, np.linalg.det(vt.T @ u.T)]) @ u.T
    return lambda p: (p - ca) @ rotation.T + cb


@pytest.mark.parametrize("other", ["minimum-perturbation", "link:1", "middle"])
def test_the_body_does_the_same_in_the_world_whichever_frame_reconstructs_it(swimmer, other):
    model = locomotion_model("low-re-swimmer", frame=other)
    gait = _circle(swimmer.connection)
    own, moved = (body_motion(m, gait, cycles=2, frames_per_cycle=16) for m in (swimmer, model))
    first = _rigid_fit(np.vstack(own.outlines[0]), np.vstack(moved.outlines[0]))
    for a, b in zip(own.outlines, moved.outlines, strict=True):
        np.testing.assert_allclose(first(np.vstack(a)), np.vstack(b), rtol=0, atol=1e-9)
    assert np.max(np.abs(own.poses - moved.poses)) > 1e-2  # the frames themselves differ


def test_the_first_frame_is_the_body_at_the_gait_start(swimmer, swimmer_mp):
    gait = _circle(swimmer.connection)
    start = gait.point(np.array([0.0]))[0]
    own = body_motion(swimmer, gait, cycles=1, frames_per_cycle=4)
    np.testing.assert_allclose(own.shapes[0], start)
    for line, drawn in zip(own.outlines[0], swimmer.body.outlines(start), strict=True):
        np.testing.assert_allclose(line, drawn, atol=1e-15)
    derived = body_motion(swimmer_mp, gait, cycles=1, frames_per_cycle=4)
    h = swimmer_mp.connection.frame_change.pose_at(start)
    for line, drawn in zip(derived.outlines[0], swimmer.body.outlines(start), strict=True):
        moved = se2_compose(se2_inverse(h), np.column_stack([drawn, np.zeros(len(drawn))]))
        np.testing.assert_allclose(line, moved[:, :2], atol=1e-14)


def test_a_link_frame_sits_on_its_link_at_every_frame():
    model = locomotion_model("low-re-swimmer", frame="link:2")
    motion = body_motion(model, _circle(model.connection), cycles=2, frames_per_cycle=12)
    for pose, lines in zip(motion.poses, motion.outlines, strict=True):
        link = lines[1]  # the middle link, a segment
        np.testing.assert_allclose(link.mean(axis=0), pose[:2], atol=1e-12)
        direction = link[-1] - link[0]
        angle = np.arctan2(direction[1], direction[0])
        assert abs(np.angle(np.exp(1j * (angle - pose[2])))) < 1e-12


def test_the_poses_are_continuous_across_cycle_ends(swimmer):
    motion = body_motion(swimmer, _circle(swimmer.connection), cycles=3, frames_per_cycle=48)
    steps = np.linalg.norm(np.diff(motion.poses, axis=0), axis=1)
    assert steps.max() < 3.0 * np.median(steps)


def test_the_result_is_plain_json_and_says_what_it_did(swimmer):
    motion = body_motion(swimmer, _circle(swimmer.connection), cycles=2, frames_per_cycle=5)
    doc = json.loads(json.dumps(motion.to_dict()))
    assert len(doc["t"]) == len(doc["poses"]) == len(doc["shapes"]) == len(doc["outlines"]) == 11
    assert doc["to_scale"] is True and doc["cycles"] == 2 and len(doc["net"]) == 3
    assert motion.success and "Magnus" in motion.message
    assert "per cycle" in motion.summary() and "11 frames" in motion.summary()


def test_a_fitted_model_is_drawn_as_its_bar_and_said_not_to_scale(tmp_path):
    from geomotion.empirical import fit_samples, read_connection_csv, shipped_dataset

    fit = fit_samples(read_connection_csv(shipped_dataset("connection")), grid=5)
    model = locomotion_model(str(fit.save(tmp_path / "fit.npz")))
    gait = _circle(model.connection)
    motion = body_motion(model, gait, cycles=1, frames_per_cycle=6)
    assert motion.to_scale is False
    np.testing.assert_allclose(motion.net, exact_displacement(model.connection, gait), atol=1e-10)
    bar = model.body.outlines(gait.point(np.array([0.0]))[0])[0]
    np.testing.assert_allclose(motion.outlines[0][0], bar, atol=1e-15)


@pytest.mark.parametrize(
    ("kwargs", "needle"),
    [
        ({"cycles": 0}, "`cycles` must be an integer >= 1"),
        ({"cycles": -2}, "`cycles`"),
        ({"cycles": 1.5}, "`cycles` must be an integer"),
        ({"cycles": "3"}, "`cycles`"),
        ({"cycles": True}, "`cycles`"),
        ({"frames_per_cycle": 0}, "`frames_per_cycle` must be an integer >= 1"),
        ({"frames_per_cycle": float("nan")}, "`frames_per_cycle`"),
        ({"cycles": 1000, "frames_per_cycle": 1000}, "GEOMOTION_MAX_MOTION_FRAMES"),
    ],
)
def test_hostile_counts_are_refused_naming_the_argument(swimmer, kwargs, needle):
    with pytest.raises(InvalidParameterError, match=needle.replace("(", r"\(")):
        body_motion(swimmer, _circle(swimmer.connection), **kwargs)


def test_the_frame_ceiling_names_both_arguments_and_can_be_raised(swimmer, monkeypatch):
    gait = _circle(swimmer.connection)
    with pytest.raises(InvalidParameterError, match="`cycles` × `frames_per_cycle`"):
        body_motion(swimmer, gait, cycles=MAX_MOTION_FRAMES + 1, frames_per_cycle=1)
    monkeypatch.setenv("GEOMOTION_MAX_MOTION_FRAMES", "4")
    with pytest.raises(InvalidParameterError, match="above the limit of 4"):
        body_motion(swimmer, gait, cycles=5, frames_per_cycle=1)
    assert len(body_motion(swimmer, gait, cycles=4, frames_per_cycle=1).t) == 5


def test_a_wrong_model_or_gait_is_refused_naming_it(swimmer):
    with pytest.raises(InvalidParameterError, match="`model`"):
        body_motion(None, _circle(swimmer.connection))
    with pytest.raises(InvalidParameterError, match="`gait`"):
        body_motion(swimmer, "circle")
    with pytest.raises(InvalidParameterError, match="`gait` has 3 shape variables"):
        body_motion(swimmer, CircleGait([0.0, 0.0, 0.0], 0.5))


SWIM = ["displacement", "low-re-swimmer", "--center", "0.3,0.3", "--amplitude", "0.8", "--json"]


def _cli(*args):
    result = CliRunner().invoke(main, [*SWIM, *args])
    return result.exit_code, result.stdout, result.stderr


def test_displacement_adds_the_world_poses_only_when_asked():
    code, plain, _ = _cli()
    assert code == 0
    code, out, err = _cli("--motion-cycles", "3")
    assert code == 0, err
    doc, before = json.loads(out), json.loads(plain)
    assert "motion" not in before
    assert {k: v for k, v in doc.items() if k != "motion"} == before
    motion = doc["motion"]
    assert motion["cycles"] == 3 and motion["frames_per_cycle"] == 48 and motion["frame"] == "com"
    assert len(motion["poses"]) == len(motion["t"]) == 3 * 48 + 1
    np.testing.assert_allclose(motion["cycle_poses"][1], doc["exact"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(
        motion["cycle_poses"][3], _power(np.array(doc["exact"]), 3), atol=1e-9
    )
    np.testing.assert_array_equal(motion["poses"][48], motion["cycle_poses"][1])


def test_displacement_motion_in_a_derived_frame_ends_each_cycle_at_its_exact_pose():
    code, out, err = _cli("--frame", "minimum-perturbation", "--motion-cycles", "1")
    assert code == 0, err
    doc = json.loads(out)
    assert doc["motion"]["frame"] == "minimum-perturbation"
    np.testing.assert_allclose(doc["motion"]["cycle_poses"][1], doc["exact"], rtol=0, atol=1e-9)


@pytest.mark.parametrize(
    ("value", "needle"),
    [("0", "--motion-cycles must be an integer >= 1"), ("100000", "--motion-cycles × ")],
)
def test_displacement_refuses_a_bad_motion_cycles_in_one_line_naming_it(value, needle):
    code, out, err = _cli("--motion-cycles", value)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith("error: ") and needle in err
