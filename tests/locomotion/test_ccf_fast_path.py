"""The fast Pfaffian, connection and CCF path equals the former implementation to round-off.

``tests/locomotion/ccf_reference.py`` keeps the code as it was before issue 16 (stacked small
matmuls over generated link Jacobians, the serpenoid's (N, 2, K, …) arrays, ``np.linalg.inv``);
the library now evaluates point elements with the batch axis last
(:mod:`geomotion.mechanics._planar_pfaffian`) and a closed-form 3×3 inverse. Every system, body
frame, medium and contact mode, and batch shapes (), (5,), (4, 3) and chunked batches.
"""

import copy
import pickle
import threading

import numpy as np
import pytest
from tests.locomotion import ccf_reference as reference

import geomotion.locomotion.connection as connection_module
import geomotion.mechanics._planar_pfaffian as kernel
from geomotion.errors import SingularConfigurationError, SpecificationError
from geomotion.locomotion import build_connection, constraint_curvature
from geomotion.locomotion.connection import LocalConnection, connection_from_pfaffian
from geomotion.mechanics.link_chain import ChainLink, LinkChain, chain_frame_names
from geomotion.mechanics.media import Medium
from geomotion.mechanics.serpenoid import SERPENOID_FRAMES, Serpenoid
from geomotion.systems.locomotors import get_locomotor

BATCHES = [(), (5,), (4, 3)]
SYSTEMS = [
    "floating-snake",
    "high-re-swimmer",
    "low-re-swimmer",
    "serpenoid-low-re",
    "contact-snake",
]


def close(new: np.ndarray, old: np.ndarray, rtol: float = 1e-13) -> None:
    """Equal to round-off: entrywise, relative to the largest entry."""
    assert new.shape == old.shape
    scale = max(float(np.abs(old).max()), 1e-300)
    np.testing.assert_allclose(new, old, rtol=0, atol=rtol * scale)


def shapes(body, batch, seed):  # type: ignore[no-untyped-def]
    lo, hi = body.shape_range
    return np.random.default_rng(seed).uniform(lo, hi, batch + (body.shape_dim,))


@pytest.mark.parametrize("batch", BATCHES)
@pytest.mark.parametrize("frame", SERPENOID_FRAMES)
@pytest.mark.parametrize(
    ("medium", "contact", "smoothing"),
    [
        ("viscous", "normal", 0.05),
        ("viscous-contact", "elbow-up", 0.05),
        ("viscous-contact", "elbow-down", 0.05),
        ("viscous-contact", "elbow-down", 0.0),
        ("ideal-fluid", "normal", 0.05),
        ("vacuum", "normal", 0.05),
    ],
)
def test_serpenoid_pfaffian_equals_the_former_numpy_path(frame, medium, contact, smoothing, batch):
    body = Serpenoid("s", Medium(medium), frame=frame, contact=contact, smoothing=smoothing)
    r = shapes(body, batch, 11)
    m, dm = body.pfaffian(r)
    m_old, dm_old = reference.serpenoid_pfaffian(body, r)
    close(m, m_old)
    close(dm, dm_old, 1e-12)


@pytest.mark.parametrize("batch", BATCHES)
@pytest.mark.parametrize("name", ["floating-snake", "high-re-swimmer", "low-re-swimmer"])
def test_three_link_pfaffian_equals_the_jacobian_products_in_every_frame(name, batch):
    for frame in chain_frame_names(3):
        body = get_locomotor(name, frame=frame)
        r = shapes(body, batch, 12)
        m, dm = body.pfaffian(r)
        m_old, dm_old = reference.chain_pfaffian(body, r)
        close(m, m_old)
        close(dm, dm_old)


@pytest.mark.parametrize(("count", "medium"), [(2, "viscous"), (4, "vacuum"), (5, "ideal-fluid")])
def test_n_link_pfaffians_equal_the_jacobian_products_in_every_frame(count, medium):
    """Unequal links (the centroid of mass, even and odd middles, link ends)."""
    links = [
        ChainLink(length=0.5 + 0.3 * i, mass=1.0 + i, inertia=0.1 * (i + 1), semi_axes=(0.3, 0.05))
        for i in range(count)
    ]
    frames = chain_frame_names(count) if count < 4 else ["com", "middle", "tail", "link:2:end"]
    for frame in frames:
        body = LinkChain("c", links, Medium(medium), frame=frame, shape_range=(-1.5, 1.5))
        r = shapes(body, (4, 3), 13)
        m, dm = body.pfaffian(r)
        m_old, dm_old = reference.chain_pfaffian(body, r)
        close(m, m_old)
        close(dm, dm_old)


def test_a_massless_chain_uses_the_centroid_of_length():
    links = [ChainLink(length=length) for length in (0.4, 1.0, 0.7)]
    body = LinkChain("c", links, Medium("viscous"), frame="com")
    r = shapes(body, (6,), 14)
    close(body.pfaffian(r)[0], reference.chain_pfaffian(body, r)[0])
    close(body.pfaffian(r)[1], reference.chain_pfaffian(body, r)[1])


@pytest.mark.parametrize("batch", BATCHES)
@pytest.mark.parametrize("name", SYSTEMS)
def test_connection_values_and_ccf_equal_the_former_pipeline(name, batch):
    conn = build_connection(get_locomotor(name))
    r = shapes(conn.locomotor, batch, 15)
    new, old = conn.values(r), reference.reference_values(conn.locomotor, r)
    for field in ("connection", "connection_derivative", "metric", "metric_derivative"):
        close(getattr(new, field), getattr(old, field), 1e-12)
    close(constraint_curvature(new), reference.constraint_curvature(old), 1e-12)


@pytest.mark.parametrize("name", ["low-re-swimmer", "contact-snake"])
def test_chunked_batches_equal_one_pass(name, monkeypatch):
    """Chunk boundaries (LocalConnection's and the kernel's) leave no trace in the numbers."""
    conn = build_connection(get_locomotor(name))
    r = shapes(conn.locomotor, (7, 11), 16)
    whole = conn.values(r)
    monkeypatch.setattr(connection_module, "CHUNK_POINTS", 10)
    monkeypatch.setattr(kernel, "WORK_ENTRIES", 3 * conn.locomotor._elements[0].footprint)
    chunked = conn.values(r)  # chunks of 10 shapes, of 3 in the kernel
    for field in ("connection", "connection_derivative", "metric", "metric_derivative"):
        close(getattr(chunked, field), getattr(whole, field), 1e-14)
    old = reference.reference_values(conn.locomotor, r)
    close(chunked.connection_derivative, old.connection_derivative, 1e-12)


@pytest.mark.parametrize("name", ["floating-snake", "serpenoid-low-re"])
def test_an_empty_batch_gives_empty_values(name):
    conn = build_connection(get_locomotor(name))
    values = conn.values(np.zeros((0, 2)))
    assert values.connection.shape == (0, 3, 2) and values.metric_derivative.shape == (0, 2, 2, 2)
    m, dm = conn.locomotor.pfaffian(np.zeros((0, 2)))
    assert m.shape == (0, 5, 5) and dm.shape == (0, 5, 5, 2)


def test_results_do_not_share_the_reused_work_arrays():
    conn = build_connection(get_locomotor("serpenoid-low-re"))
    first = conn.values(np.array([[1.0, 2.0], [3.0, -1.0]]))
    kept = {f: np.array(getattr(first, f)) for f in ("connection", "metric_derivative")}
    m, dm = conn.locomotor.pfaffian(np.array([[-4.0, 0.5]]))
    m_kept = m.copy()
    conn.values(np.random.default_rng(0).uniform(-8, 8, (300, 2)))
    conn.locomotor.pfaffian(np.array([[2.0, 2.0]]))
    for field, value in kept.items():
        np.testing.assert_array_equal(getattr(first, field), value)
    np.testing.assert_array_equal(m, m_kept)


def test_bodies_share_one_thread_s_work_arrays_without_mixing():
    """Chains (3 elements) and backbones (33 nodes) take turns on the same work store."""
    names = ["contact-snake", "floating-snake", "serpenoid-low-re", "low-re-swimmer"]
    conns = [build_connection(get_locomotor(name)) for name in names]
    batches = [
        shapes(conn.locomotor, (n,), n) for conn, n in zip(conns, (700, 3, 40, 2500), strict=True)
    ]
    first = [conn.values(r).connection_derivative for conn, r in zip(conns, batches, strict=True)]
    for conn, r, value in zip(conns[::-1], batches[::-1], first[::-1], strict=True):
        np.testing.assert_array_equal(conn.values(r).connection_derivative, value)
        old = reference.reference_values(conn.locomotor, r).connection_derivative
        close(value, old, 1e-12)


def test_threads_get_their_own_work_arrays():
    conn = build_connection(get_locomotor("contact-snake"))
    batches = [np.random.default_rng(seed).uniform(-8, 8, (400, 2)) for seed in range(4)]
    expected = [conn.values(r).connection_derivative for r in batches]
    results: dict[int, np.ndarray] = {}

    def work(index: int) -> None:
        for _ in range(3):
            results[index] = conn.values(batches[index]).connection_derivative

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    for index, value in enumerate(expected):
        np.testing.assert_array_equal(results[index], value)


@pytest.mark.parametrize(
    "body",
    [
        LinkChain("c", [ChainLink(length=1.0)] * 3, Medium("viscous")),
        Serpenoid("s", Medium("viscous-contact"), contact="elbow-up"),
    ],
    ids=["chain", "serpenoid"],
)
def test_locomotors_pickle_and_copy_after_use(body):
    """The per-thread work arrays are not part of a body."""
    r = shapes(body, (3,), 17)
    m, dm = body.pfaffian(r)
    for other in (pickle.loads(pickle.dumps(body)), copy.deepcopy(body)):
        m2, dm2 = other.pfaffian(r)
        np.testing.assert_array_equal(m2, m)
        np.testing.assert_array_equal(dm2, dm)


@pytest.mark.parametrize("batch", BATCHES)
def test_connection_from_pfaffian_equals_the_linalg_version_on_general_matrices(batch):
    """Also for Pfaffians that no body gives (non-symmetric, any scale)."""
    rng = np.random.default_rng(18)
    m = rng.normal(size=batch + (5, 5)) + 4.0 * np.eye(5)
    dm = rng.normal(size=batch + (5, 5, 2))
    new, old = connection_from_pfaffian(m, dm), reference.connection_from_pfaffian(m, dm)
    for field in ("connection", "connection_derivative", "metric", "metric_derivative"):
        close(getattr(new, field), getattr(old, field), 1e-12)


def test_singular_and_undefined_pfaffians_keep_their_messages():
    m = np.tile(np.eye(5), (3, 1, 1))
    dm = np.zeros((3, 5, 5, 2))
    m[1, 2, 2] = 0.0  # no rotational inertia or drag: 𝓜_gg singular at the second shape
    with pytest.raises(SingularConfigurationError, match="locked inertia .* is singular"):
        connection_from_pfaffian(m, dm)
    m[1, 2, 2] = np.nan
    with pytest.raises(SingularConfigurationError, match="not defined at this shape"):
        connection_from_pfaffian(m, dm)
    with pytest.raises(SingularConfigurationError, match="locked inertia .* is singular"):
        reference.connection_from_pfaffian(np.where(np.isnan(m), 0.0, m), dm)


def test_a_body_without_drag_is_singular_and_its_connection_says_so():
    """A chain whose 𝓜_gg vanishes: the library's message through LocalConnection.values."""

    class Frozen(LinkChain):
        def body_tensors(self, include_fluid: bool = True):  # type: ignore[no-untyped-def]
            return [np.zeros((3, 3)) for _ in self.links]

    body = Frozen("frozen", [ChainLink(length=1.0)] * 3, Medium("viscous"))
    with pytest.raises(SingularConfigurationError, match="locked inertia .* is singular"):
        LocalConnection(body).values(np.zeros(2))


def test_link_tensors_must_be_diagonal_in_the_link_frame():
    class Coupled(LinkChain):
        def body_tensors(self, include_fluid: bool = True):  # type: ignore[no-untyped-def]
            return [np.array([[1.0, 0.1, 0.0], [0.1, 2.0, 0.0], [0.0, 0.0, 0.3]])] * 3

    body = Coupled("coupled", [ChainLink(length=1.0)] * 3, Medium("viscous"))
    with pytest.raises(SpecificationError, match="diagonal in its link's frame"):
        body.pfaffian(np.zeros(2))
