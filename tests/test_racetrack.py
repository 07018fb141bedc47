"""Racetrack pacing (dissertation §2.2, fig. 2.1)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from geomotion.errors import InvalidParameterError, SolverError
from geomotion.planning import racetrack as rt
from geomotion.planning.racetrack import RACETRACK_COSTS, PacingResult, Racetrack, pace_racetrack

T = 10.0
DEFAULT = Racetrack()  # R = 1 m, L = 2 m
# With the linear cost, the speed jumps only pay off on a track with long straights:
# L / R > 4π / (2π - 4) ≈ 5.5 (see test_linear_is_constant_speed_below_threshold).
LONG = Racetrack(radius=1.0, straight_length=10.0)
THRESHOLD = 4.0 * math.pi / (2.0 * math.pi - 4.0)


def lap_time_of(res: PacingResult) -> float:
    """Lap time recomputed from s and speed with the midpoint rule on each interval."""
    ds = np.diff(np.append(res.s, res.track.length))
    vbar = 0.5 * (res.speed + np.roll(res.speed, -1))
    return float(np.sum(ds / vbar))


def node_index(res: PacingResult, s_value: float) -> int:
    i = int(np.argmin(np.abs(res.s - s_value)))
    assert res.s[i] == pytest.approx(s_value, abs=1e-12)
    return i


@pytest.fixture(scope="module")
def default_results() -> dict[str, PacingResult]:
    return {c: pace_racetrack(DEFAULT, T, c) for c in RACETRACK_COSTS}


@pytest.fixture(scope="module")
def long_results() -> dict[str, PacingResult]:
    return {c: pace_racetrack(LONG, T, c) for c in RACETRACK_COSTS}


@pytest.fixture(scope="module")
def squared_by_n() -> dict[int, PacingResult]:
    return {n: pace_racetrack(LONG, T, "squared", nodes=n) for n in (200, 400, 800)}


@pytest.fixture(scope="module")
def linear_by_n() -> dict[int, PacingResult]:
    return {n: pace_racetrack(LONG, T, "linear", nodes=n) for n in (200, 400, 800)}


# --- the track ---------------------------------------------------------------------------------


def test_track_geometry() -> None:
    tr = Racetrack(radius=1.5, straight_length=3.0)
    assert tr.length == pytest.approx(6.0 + 3.0 * math.pi)
    assert tr.transitions == pytest.approx((0.0, 3.0, 3.0 + 1.5 * math.pi, 6.0 + 1.5 * math.pi))
    s = np.linspace(0.0, tr.length, 20001)
    xy = tr.position(s)
    assert xy.shape == (s.size, 2)
    # Unit-speed parametrisation, continuous everywhere, closed.
    step = np.linalg.norm(np.diff(xy, axis=0), axis=1)
    assert step == pytest.approx(np.diff(s), rel=1e-6)
    assert xy[-1] == pytest.approx(xy[0], abs=1e-12)
    assert tr.position(0.0) == pytest.approx([-1.5, -1.5])
    assert tr.position(3.0 + 0.75 * math.pi) == pytest.approx([1.5 + 1.5, 0.0])
    # Heading agrees with the finite-difference tangent.
    tangent = np.diff(xy, axis=0) / np.diff(s)[:, None]
    mid = 0.5 * (s[1:] + s[:-1])
    th = tr.heading(mid)
    assert np.stack([np.cos(th), np.sin(th)], axis=-1) == pytest.approx(tangent, abs=1e-4)
    # Curvature 1/R on the curves, 0 on the straights; vectorised over any shape.
    k = tr.curvature(np.array([[0.5, 3.0 + 1.0], [6.0 + 2.0 * math.pi, 4.0 + 1.5 * math.pi]]))
    assert k.shape == (2, 2)
    assert k == pytest.approx(np.array([[0.0, 1 / 1.5], [1 / 1.5, 0.0]]))
    assert tr.position(np.zeros((3, 4))).shape == (3, 4, 2)


def test_grid_has_nodes_on_transitions_and_is_nearly_uniform() -> None:
    for nodes in (12, 97, 400, 801):
        s, ds = DEFAULT.grid(nodes)
        assert s.shape == ds.shape == (nodes,)
        assert s[0] == 0.0
        assert np.all(ds > 0.0)
        assert float(np.sum(ds)) == pytest.approx(DEFAULT.length, rel=1e-13)
        assert np.diff(np.append(s, DEFAULT.length)) == pytest.approx(ds, rel=1e-9)
        for s_tr in DEFAULT.transitions:
            assert np.min(np.abs(s - s_tr)) < 1e-12
    _, ds = DEFAULT.grid(400)
    assert ds.max() / ds.min() < 1.02


# --- the three costs ---------------------------------------------------------------------------


def test_pathlength_is_constant_speed(default_results: dict[str, PacingResult]) -> None:
    res = default_results["pathlength"]
    v = DEFAULT.length / T
    assert res.speed == pytest.approx(np.full(400, v), rel=1e-14)
    assert np.abs(res.tangential_acceleration).max() < 1e-12
    assert res.normal_acceleration.max() == pytest.approx(v**2 / DEFAULT.radius)
    assert res.total_cost == pytest.approx(DEFAULT.length)
    assert res.t == pytest.approx(res.s / v)
    assert res.success


def test_pathlength_matches_the_energy_nlp() -> None:
    """The NLP minimising ∫ v² dt from a non-constant start lands on the constant speed."""
    s, ds = DEFAULT.grid(401)
    v_init = 1.0 + 0.3 * np.sin(2 * np.pi * s / DEFAULT.length) + 0.1 * np.cos(5.0 * s)
    v, ok, status, _, _ = rt._solve_speed_nlp(DEFAULT, T, "energy", s, ds, v_init=v_init)
    assert ok, status
    assert v == pytest.approx(np.full(401, DEFAULT.length / T), rel=1e-6)


@pytest.mark.parametrize("cost", RACETRACK_COSTS)
@pytest.mark.parametrize("track", [DEFAULT, LONG], ids=["default", "long"])
def test_lap_time_constraint(cost: str, track: Racetrack) -> None:
    res = pace_racetrack(track, T, cost, nodes=300)
    assert lap_time_of(res) == pytest.approx(T, rel=1e-6)
    dt_last = (track.length - res.s[-1]) / (0.5 * (res.speed[-1] + res.speed[0]))
    assert res.t[-1] + dt_last == pytest.approx(T, rel=1e-6)
    assert res.t[0] == 0.0
    assert np.all(np.diff(res.t) > 0.0)
    assert np.all(res.speed > 0.0)
    for name in ("s", "t", "speed", "tangential_acceleration", "normal_acceleration"):
        assert getattr(res, name).shape == (300,)
    assert res.cost_rate.shape == (300,)
    assert res.total_cost == getattr(res, f"{cost}_cost")


def test_linear_is_constant_speed_below_threshold(default_results: dict[str, PacingResult]) -> None:
    """For L/R < 4π/(2π-4) the speed jumps cost more than they save: constant speed is optimal.

    Piecewise-constant speeds v_s (straights) and v_c (curves) cost 4 (v_s - v_c) + 2π v_c;
    trading time from the curves to the straights lowers the cost only if L/R exceeds the
    threshold.
    """
    assert DEFAULT.straight_length / DEFAULT.radius < THRESHOLD
    res = default_results["linear"]
    v = DEFAULT.length / T
    assert res.speed == pytest.approx(np.full(400, v), rel=1e-6)
    assert res.total_cost == pytest.approx(2.0 * math.pi * DEFAULT.radius * v / DEFAULT.radius)


def test_linear_is_piecewise_constant_on_a_long_track(
    long_results: dict[str, PacingResult],
) -> None:
    assert LONG.straight_length / LONG.radius > THRESHOLD
    res = long_results["linear"]
    s0, s1, s2, s3 = LONG.transitions
    pieces = [(s0, s1), (s1, s2), (s2, s3), (s3, LONG.length)]
    means = []
    for a, b in pieces:
        width = b - a
        inner = (res.s > a + 0.05 * width) & (res.s < b - 0.05 * width)
        v = res.speed[inner]
        assert v.std() < 1e-4 * v.mean()
        means.append(v.mean())
    v_s, v_c = 0.5 * (means[0] + means[2]), 0.5 * (means[1] + means[3])
    assert means[0] == pytest.approx(means[2], rel=1e-6)
    assert means[1] == pytest.approx(means[3], rel=1e-6)
    assert v_s > 1.2 * v_c  # fast on the straights, slow in the curves
    # The closed-form optimum of 4 (v_s - v_c) + 2π v_c subject to 2L/v_s + 2πR/v_c = T.
    big_l, r = LONG.straight_length, LONG.radius
    ratio = math.sqrt((2 * math.pi - 4) * big_l / (4 * math.pi * r))
    vc_exact = (2 * big_l / ratio + 2 * math.pi * r) / T
    # The jump takes one interval, an O(1/N) error: about 1 % at N = 400 (see also
    # test_convergence_with_nodes).
    assert v_s / v_c == pytest.approx(ratio, rel=1.5e-2)
    assert v_c == pytest.approx(vc_exact, rel=1.5e-2)
    exact_cost = 4 * (ratio - 1) * vc_exact + 2 * math.pi * vc_exact
    assert res.total_cost == pytest.approx(exact_cost, rel=3e-3)
    # The cost rate spikes at the four speed jumps.
    median = float(np.median(res.cost_rate))
    for s_tr in LONG.transitions:
        i = node_index(res, s_tr)
        window = res.cost_rate[np.arange(i - 1, i + 2) % res.nodes]
        assert window.max() > 2.5 * median
    jumps = np.abs(np.diff(np.append(res.speed, res.speed[0])))
    assert np.sort(jumps)[-4:].min() > 0.5 * (v_s - v_c)


def test_linear_beats_the_other_profiles_on_its_own_cost(
    long_results: dict[str, PacingResult],
) -> None:
    lin = long_results["linear"].linear_cost
    assert lin < long_results["pathlength"].linear_cost
    assert lin < long_results["squared"].linear_cost


@pytest.mark.parametrize("track", [DEFAULT, LONG], ids=["default", "long"])
def test_squared_is_smooth_and_optimal(track: Racetrack) -> None:
    results = {c: pace_racetrack(track, T, c) for c in RACETRACK_COSTS}
    sq = results["squared"]
    assert sq.squared_cost < results["linear"].squared_cost
    assert sq.squared_cost < results["pathlength"].squared_cost
    # Slower in the curves than on the straights.
    kappa = track.curvature(sq.s)
    assert sq.speed[kappa > 0].mean() < sq.speed[kappa == 0].mean()


def squared_cost_of(track: Racetrack, s: np.ndarray, v: np.ndarray) -> float:
    """Independent evaluation of ∫ (v (dv/ds)² + κ² v³) ds (midpoint rule on each interval)."""
    ds = np.diff(np.append(s, track.length))
    dv = np.roll(v, -1) - v
    vbar = 0.5 * (v + np.roll(v, -1))
    kappa = track.curvature(s + 0.5 * ds)
    return float(np.sum(vbar * dv**2 / ds + kappa**2 * vbar**3 * ds))


@pytest.mark.parametrize("track", [DEFAULT, LONG], ids=["default", "long"])
def test_squared_is_a_local_minimum(track: Racetrack) -> None:
    """Smooth perturbations, rescaled to keep the lap time, all raise the squared cost."""
    res = pace_racetrack(track, T, "squared", nodes=200)
    j0 = squared_cost_of(track, res.s, res.speed)
    assert res.squared_cost == pytest.approx(j0, rel=1e-12)
    rng = np.random.default_rng(3)
    phase = 2.0 * np.pi * res.s / track.length
    for _ in range(6):
        k = rng.integers(1, 6)
        direction = np.cos(k * phase + rng.uniform(0, 2 * np.pi)) * res.speed
        for eps in (1e-2, -1e-2):
            v = res.speed + eps * direction
            ds = np.diff(np.append(res.s, track.length))
            v = v * np.sum(ds / (0.5 * (v + np.roll(v, -1)))) / T  # exact lap time again
            assert squared_cost_of(track, res.s, v) > j0


def test_node_accelerations(long_results: dict[str, PacingResult]) -> None:
    const = long_results["pathlength"]
    v = LONG.length / T
    for s_tr in LONG.transitions:  # half-way between the straight's 0 and the curve's v²/R
        assert const.normal_acceleration[node_index(const, s_tr)] == pytest.approx(0.5 * v**2)
    res = long_results["squared"]
    n = res.nodes
    a = node_index(res, LONG.transitions[1])
    mirror = (a - np.arange(n)) % n
    scale = float(np.abs(res.tangential_acceleration).max())
    # Running the track backwards flips the sign of a_t and keeps a_n.
    assert np.abs(res.tangential_acceleration + res.tangential_acceleration[mirror]).max() < (
        1e-5 * scale
    )
    assert res.normal_acceleration == pytest.approx(res.normal_acceleration[mirror], rel=1e-5)
    # a_t = v dv/ds, up to the discretisation error.
    dvds = np.gradient(np.concatenate([res.speed[-1:], res.speed, res.speed[:1]]))[1:-1]
    dvds /= np.gradient(np.concatenate([[res.s[-1] - LONG.length], res.s, [LONG.length]]))[1:-1]
    assert res.tangential_acceleration == pytest.approx(res.speed * dvds, abs=0.02 * scale)
    rate = res.tangential_acceleration**2 + res.normal_acceleration**2
    inner = np.abs(res.s[:, None] - np.array(LONG.transitions)[None, :]).min(axis=1) > 0.1
    assert res.cost_rate[inner] == pytest.approx(rate[inner], rel=0.02, abs=1e-3 * rate.max())


def test_squared_speed_is_continuous(
    squared_by_n: dict[int, PacingResult], linear_by_n: dict[int, PacingResult]
) -> None:
    def max_jump(res: PacingResult) -> float:
        return float(np.abs(np.diff(np.append(res.speed, res.speed[0]))).max())

    jumps = [max_jump(squared_by_n[n]) for n in (200, 400, 800)]
    v_range = float(np.ptp(squared_by_n[800].speed))
    assert jumps[0] > jumps[1] > jumps[2]
    assert jumps[2] < 0.02 * v_range
    assert jumps[2] == pytest.approx(0.5 * jumps[1], rel=0.1)  # O(1/N): a continuous profile
    # The linear profile's jump does not shrink: it is a true discontinuity.
    lin = [max_jump(linear_by_n[n]) for n in (200, 400, 800)]
    assert lin[2] > 0.9 * lin[0] > 0.5


@pytest.mark.parametrize("cost", ["linear", "squared"])
def test_symmetry(cost: str, long_results: dict[str, PacingResult]) -> None:
    res = long_results[cost]
    n = res.nodes
    v = res.speed
    scale = float(v.max())
    # Half-lap shift: the two halves of the track are congruent.
    assert np.abs(v[: n // 2] - v[n // 2 :]).max() < 1e-5 * scale
    # Reversal about the middle of the first straight: s -> L - s.
    a = node_index(res, LONG.transitions[1])
    mirrored = v[(a - np.arange(n)) % n]
    assert np.abs(v - mirrored).max() < 1e-5 * scale


def test_convergence_with_nodes(
    squared_by_n: dict[int, PacingResult], linear_by_n: dict[int, PacingResult]
) -> None:
    for by_n, order in ((squared_by_n, 0.4), (linear_by_n, 0.75)):
        j = [by_n[n].total_cost for n in (200, 400, 800)]
        d1, d2 = abs(j[0] - j[1]), abs(j[1] - j[2])
        assert d2 < order * d1
        assert d2 < 2e-3 * abs(j[2])
    # The linear total converges to the closed-form optimum from above.
    big_l, r = LONG.straight_length, LONG.radius
    ratio = math.sqrt((2 * math.pi - 4) * big_l / (4 * math.pi * r))
    vc_exact = (2 * big_l / ratio + 2 * math.pi * r) / T
    exact_cost = 4 * (ratio - 1) * vc_exact + 2 * math.pi * vc_exact
    errors = [linear_by_n[n].total_cost - exact_cost for n in (200, 400, 800)]
    assert errors[0] > errors[1] > errors[2] > 0.0


def test_mass_scales_costs_not_the_profile(default_results: dict[str, PacingResult]) -> None:
    res = pace_racetrack(DEFAULT, T, "squared", mass=2.0)
    ref = default_results["squared"]
    assert res.speed == pytest.approx(ref.speed, rel=1e-6)
    assert res.squared_cost == pytest.approx(4.0 * ref.squared_cost, rel=1e-8)
    assert res.linear_cost == pytest.approx(2.0 * ref.linear_cost, rel=1e-6)
    assert res.pathlength_cost == pytest.approx(math.sqrt(2.0) * DEFAULT.length)
    assert res.cost_rate == pytest.approx(4.0 * ref.cost_rate, rel=1e-5, abs=1e-9)


def test_cost_rate_integrates_to_total(long_results: dict[str, PacingResult]) -> None:
    for res in long_results.values():
        t = np.append(res.t, T)
        rate = np.append(res.cost_rate, res.cost_rate[0])
        integral = float(np.sum(0.5 * (rate[1:] + rate[:-1]) * np.diff(t)))
        assert integral == pytest.approx(res.total_cost, rel=0.02)


def test_to_dict_is_json_safe(default_results: dict[str, PacingResult]) -> None:
    d = default_results["squared"].to_dict()
    text = json.dumps(d, allow_nan=False)
    back = json.loads(text)
    assert back["cost"] == "squared"
    assert len(back["speed"]) == 400
    assert all(type(x) is float for x in d["speed"])
    assert type(d["total_cost"]) is float
    assert back["track"] == {"radius": 1.0, "straight_length": 2.0}
    assert back["squared_cost"] == pytest.approx(default_results["squared"].squared_cost)


# --- errors ------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"radius": -1.0}, "radius"),
        ({"radius": 0.0}, "radius"),
        ({"radius": math.nan}, "radius"),
        ({"straight_length": -0.1}, "straight_length"),
        ({"straight_length": math.inf}, "straight_length"),
    ],
)
def test_bad_track(kwargs: dict[str, float], name: str) -> None:
    with pytest.raises(InvalidParameterError, match=name):
        Racetrack(**kwargs)


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"lap_time": 0.0}, "lap_time"),
        ({"lap_time": -5.0}, "lap_time"),
        ({"lap_time": math.inf}, "lap_time"),
        ({"cost": "energy"}, "cost"),
        ({"cost": "Linear"}, "cost"),
        ({"nodes": 5}, "nodes"),
        ({"nodes": rt.MIN_NODES - 1}, "nodes"),
        ({"nodes": 100.0}, "nodes"),
        ({"nodes": True}, "nodes"),
        ({"mass": 0.0}, "mass"),
    ],
)
def test_bad_arguments(kwargs: dict[str, object], name: str) -> None:
    args: dict[str, object] = {"track": DEFAULT, "lap_time": T, "cost": "squared"}
    args.update(kwargs)
    with pytest.raises(InvalidParameterError, match=name) as info:
        pace_racetrack(**args)  # type: ignore[arg-type]
    assert isinstance(info.value, ValueError)


def test_minimum_nodes_and_a_circle_work() -> None:
    res = pace_racetrack(DEFAULT, T, "squared", nodes=np.int64(rt.MIN_NODES))  # type: ignore[arg-type]
    assert res.nodes == rt.MIN_NODES
    circle = Racetrack(radius=1.0, straight_length=0.0)
    res = pace_racetrack(circle, T, "linear", nodes=64)
    assert res.speed == pytest.approx(np.full(64, 2 * math.pi / T), rel=1e-6)


def test_solver_failure_raises(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(rt._IPOPT_OPTIONS, "ipopt.max_iter", 1)
    with pytest.raises(SolverError, match="Maximum_Iterations_Exceeded"):
        pace_racetrack(LONG, T, "squared")


# --- the figure --------------------------------------------------------------------------------


def test_plot_racetrack(tmp_path, long_results: dict[str, PacingResult]) -> None:  # type: ignore[no-untyped-def]
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    from geomotion.plots.fixed_base.racetrack import plot_racetrack

    results = [long_results[c] for c in RACETRACK_COSTS]
    fig = plot_racetrack(results, LONG)
    assert isinstance(fig, Figure)
    titles = [ax.get_title() for ax in fig.axes]
    for letter in "abcd":
        assert any(t.startswith(f"({letter})") for t in titles)
    # Four panels, three twin axes and one colour bar.
    assert len(fig.axes) == 8
    assert any(ax.get_xlabel() == "speed (m/s)" for ax in fig.axes)  # horizontal colour bar
    track_ax = fig.axes[0]
    assert track_ax.get_aspect() == 1.0
    assert track_ax.get_xlabel() == "x (m)"
    out = tmp_path / "racetrack.png"
    fig.savefig(out, dpi=60)
    assert out.stat().st_size > 10_000

    # Into axes the caller provides.
    fig2 = Figure()
    axes = fig2.subplots(2, 2)
    assert plot_racetrack(results, axes=axes) is fig2
    with pytest.raises(InvalidParameterError, match="axes"):
        plot_racetrack(results, axes=axes.ravel()[:3])
    with pytest.raises(InvalidParameterError, match="results"):
        plot_racetrack([])
