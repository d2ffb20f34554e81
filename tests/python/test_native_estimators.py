"""rotkit.native's Euler rates, alignment and point groups as a hostile caller sees them: the
library's statuses and messages reach Python unchanged (CONVENTIONS §3, §6), the lock tolerance
is validated, align_vectors accepts every well-posed input scipy accepts and names the real cause
when it refuses (with remedies rotkit.native has), and create_group / reduce run in C++ with
memory linear in the output."""
import tracemalloc

import numpy as np
import pytest
from scipy.spatial.transform import Rotation as SRotation

import rotkit
from rotkit import native as N

EPS = np.finfo(float).eps


# ---- Euler rates ---------------------------------------------------------------------------------
@pytest.mark.parametrize("frame", ["body", "fixed"])
@pytest.mark.parametrize("seq", ["ZYX", "xyz", "ZXZ"])
def test_forward_overflow_has_the_librarys_message(seq, frame):
    angles = np.array([[0.1, 0.2, 0.3], [0, -1.5, 0]])
    rates = np.array([[1, 2, 3], [1.7e308, 0, 1.7e308]])
    with pytest.raises(rotkit.InvalidInput, match=r"^element 1: rotkit::angular_velocity_from_euler_rates_"
                                                  rf"{frame}: the angular velocity overflows the range") as e:
        N.angular_velocity_from_euler_rates(seq, angles, rates, frame=frame)
    assert type(e.value) is rotkit.InvalidInput  # not NonFiniteInput: the input is finite
    with pytest.raises(rotkit.NonFiniteInput, match=r"^element 0: .*NaN or Inf"):
        N.angular_velocity_from_euler_rates(seq, [np.nan, 0, 0], [1, 2, 3], frame=frame)
    with pytest.raises(rotkit.NonFiniteInput, match=r"^element 0: .*the Euler rates"):
        N.angular_velocity_from_euler_rates(seq, [0.1, 0.2, 0.3], [1, np.inf, 3], frame=frame)


@pytest.mark.parametrize("frame", ["body", "fixed"])
def test_inverse_overflow_is_status_13_and_the_lock_status_14(frame):
    near = [0, np.pi / 2 - 1e-7, 0]
    at = [0, np.pi / 2, 0]
    res = N.euler_rates_from_angular_velocity("ZYX", [near, at, [0, 0.2, 0]], [[1e308, 0, 1e308], [0, 0, 1],
                                                                               [0, 0, 1]],
                                              frame=frame, return_status=True)
    assert res.status.tolist() == [13, 14, 0]
    assert N.STATUS_NAMES[13] == "overflow" and N.STATUS_NAMES[14] == "singular"
    with pytest.raises(rotkit.SingularConfiguration, match=r"^element 0: .*the Euler rates overflow the scalar type"):
        N.euler_rates_from_angular_velocity("ZYX", near, [1e308, 0, 1e308], frame=frame)
    with pytest.raises(rotkit.SingularConfiguration, match=r"^element 0: .*is at gimbal lock"):
        N.euler_rates_from_angular_velocity("ZYX", at, [0, 0, 1], frame=frame)


@pytest.mark.parametrize("tol", [np.nan, -1e-3, -np.inf, np.inf, -1e-300])
@pytest.mark.parametrize("return_status", [False, True])
def test_lock_tolerance_is_validated(tol, return_status):
    with pytest.raises(rotkit.InvalidInput, match=r"the gimbal-lock tolerance tol = .* rad must be a finite angle >= 0"):
        N.euler_rates_from_angular_velocity("ZYX", [0, np.pi / 2 - 1e-12, 0], [0, 0, 1], tol=tol,
                                            return_status=return_status)


def test_lock_tolerance_zero_and_positive_work():
    r = N.euler_rates_from_angular_velocity("ZYX", [0, np.pi / 2 - 1e-6, 0], [0, 0, 1], tol=0.0)
    assert np.isfinite(r).all()
    with pytest.raises(rotkit.SingularConfiguration):
        N.euler_rates_from_angular_velocity("ZYX", [0, np.pi / 2 - 1e-6, 0], [0, 0, 1], tol=1e-3)


# ---- alignment -----------------------------------------------------------------------------------
@pytest.mark.parametrize("delta", [1e-2, 1e-3, 2e-4, 1e-4, 1e-5, 1e-6, 1e-7])
def test_nearly_parallel_pairs_are_aligned_as_accurately_as_they_allow(delta):
    rng = np.random.default_rng(int(1 / delta))
    worst = 0.0
    for k in range(30):
        R = SRotation.random(random_state=rng.integers(1 << 30))
        b0 = rng.normal(size=3)
        b0 /= np.linalg.norm(b0)
        p = np.cross(b0, rng.normal(size=3))
        p /= np.linalg.norm(p)
        b = np.array([b0, np.cos(delta) * b0 + np.sin(delta) * p])
        a = R.apply(b)
        ours = rotkit.Rotation.align_vectors(a, b)[0]
        worst = max(worst, (SRotation.from_quat(ours.as_quat()) * R.inv()).magnitude())
        res = N.align_vectors(a, b, order="xyzw")
        assert (SRotation.from_quat(res.q) * R.inv()).magnitude() <= 16 * EPS / delta
        assert res.sensitivity.shape == (3, 3)
    assert worst <= 16 * EPS / delta


def test_a_basis_against_its_negation_is_not_called_collinear():
    for seed in range(5):
        Q = SRotation.random(random_state=seed).as_matrix()
        with pytest.raises(rotkit.InvalidInput, match=r"the optimal rotation is not unique: .*det B < 0") as e:
            rotkit.Rotation.align_vectors(Q.T, -Q.T)
        assert "collinear" not in str(e.value)
        with pytest.raises(rotkit.InvalidInput, match=r"not unique"):
            N.align_vectors(Q.T, -Q.T)


def test_refusal_messages_name_only_what_rotkit_native_offers():
    messages = []
    for a, b, kw in [([[1, 0, 0], [2, 0, 0]], [[0, 1, 0], [0, 3, 0]], {}),
                     ([[1, 0, 0], [1, 1e-9, 0]], [[0, 1, 0], [-1e-9, 1, 0]], {}),
                     ([[1, 0, 0]], [[0, 1, 0]], {}),
                     ([[1, 0, 0], [3, 0, 0]], [[0, 1, 0], [0, 1, 0]], {"exact_primary": True}),
                     (np.eye(3), -np.eye(3), {})]:
        with pytest.raises(rotkit.InvalidInput) as e:
            N.align_vectors(a, b, **kw)
        messages.append(str(e.value))
    names = {"triad", "shortest_rotation", "exact_primary", "align_vectors"}
    for m in messages:
        for word in ("triad", "shortest_rotation", "exact_primary"):
            if word in m:
                assert hasattr(N, word) or word == "exact_primary"
    assert any("shortest_rotation" in m for m in messages) and names
    assert "uncertain by about" in messages[1]
    # exact_primary is a keyword of rotkit.native.align_vectors
    r = N.align_vectors([[1, 0, 0], [0, 1, 0]], [[0, 1, 0], [-1, 0, 0]], exact_primary=True)
    assert r.sensitivity is None
    np.testing.assert_allclose(N.quat_to_matrix(r.q).out[0] @ [0, 1, 0], [1, 0, 0], atol=4 * EPS)


def test_triad_and_shortest_rotation_in_native():
    rng = np.random.default_rng(3)
    for k in range(20):
        R = SRotation.random(random_state=k)
        b = rng.normal(size=(2, 3))
        a = R.apply(b)
        q = N.triad(a, b, order="xyzw")
        assert (SRotation.from_quat(q) * R.inv()).magnitude() <= 1e-13
        f, t = rng.normal(size=3), rng.normal(size=3)
        s = N.shortest_rotation(f, t, order="xyzw")
        np.testing.assert_allclose(SRotation.from_quat(s).apply(f / np.linalg.norm(f)), t / np.linalg.norm(t),
                                   atol=8 * EPS)
    assert N.shortest_rotation([[1, 0, 0], [0, 1, 0]], [[-1, 0, 0], [0, 1, 0]]).shape == (2, 4)
    np.testing.assert_array_equal(N.shortest_rotation([1, 0, 0], [-1, 0, 0]), [0, 0, 0, 1])
    with pytest.raises(rotkit.InvalidInput, match=r"collinear"):
        N.triad([[1, 0, 0], [2, 0, 0]], [[1, 0, 0], [0, 1, 0]])
    with pytest.raises(rotkit.InvalidInput, match=r"^element 1: .*to_A is the zero vector"):
        N.shortest_rotation([[1, 0, 0], [1, 0, 0]], [[1, 0, 0], [0, 0, 0]])


# ---- point groups and reduce ---------------------------------------------------------------------
@pytest.mark.parametrize("group", ["C1", "C2", "C3", "C4", "C5", "C12", "C1000", "D1", "D2", "D5", "D12", "D1000"])
@pytest.mark.parametrize("axis", ["x", "Y", "z"])
def test_groups_are_scipys_sets_exact_where_exact(group, axis):
    a, b = rotkit.Rotation.create_group(group, axis).as_quat(), SRotation.create_group(group, axis).as_quat()
    assert a.shape == b.shape
    dots = np.abs(a @ b.T)
    assert np.all((dots > 1 - 1e-12).sum(axis=1) == 1) and np.all((dots > 1 - 1e-12).sum(axis=0) == 1)
    assert np.allclose(dots.max(axis=1), 1, atol=4 * EPS)
    assert np.all(np.abs(np.linalg.norm(a, axis=1) - 1) <= 2 * EPS)
    # canonical: w >= 0, and where w = 0 the first non-zero of x, y, z positive; exact zeros
    assert np.all(a[:, 3] >= 0)
    for q in a[a[:, 3] == 0]:
        assert q[np.flatnonzero(q[:3])[0]] > 0
    off_axis = [i for i in range(3) if i != "xyz".index(axis.lower())]
    if group[0] == "C":
        assert np.all(a[:, off_axis] == 0)


def test_cyclic_group_of_a_million_is_generated_in_cpp():
    g = rotkit.Rotation.create_group("C1000000")
    q = g.as_quat()
    assert q.shape == (1000000, 4)
    k = np.arange(1000000)
    half = np.pi * np.where(2 * k > 1000000, k - 1000000, k) / 1000000
    np.testing.assert_allclose(q[:, 3], np.cos(half), rtol=0, atol=2 * EPS)
    np.testing.assert_allclose(q[:, 2], np.sin(half), rtol=0, atol=2 * EPS)
    assert q[500000].tolist() == [0, 0, 1, 0]  # the half turn, exact


@pytest.mark.parametrize("L,R", [("O", "O"), ("O", None), (None, "I"), ("D7", "C3"), ("T", "T")])
def test_reduce_matches_scipy_and_stays_linear_in_memory(L, R):
    rng_q = np.random.default_rng(11).normal(size=(3000, 4))
    ours, theirs = rotkit.Rotation.from_quat(rng_q), SRotation.from_quat(rng_q)
    gl = None if L is None else rotkit.Rotation.create_group(L)
    gr = None if R is None else rotkit.Rotation.create_group(R)
    sl = None if L is None else SRotation.create_group(L)
    sr = None if R is None else SRotation.create_group(R)
    tracemalloc.start()
    red, il, ir = ours.reduce(gl, gr, return_indices=True)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    # the output is 3000 × 4 doubles and two index arrays (~0.14 MB); the old code built
    # arrays of L·P·R·4 doubles (0.55 GB for O, O here)
    assert peak < 4 * 3000 * 8 * 8, peak
    ref = theirs.reduce(sl, sr)
    np.testing.assert_allclose(red.magnitude(), ref.magnitude(), rtol=0, atol=1e-14)
    identity = rotkit.Rotation.from_quat([[0, 0, 0, 1.0]])
    left = gl if gl is not None else identity
    right = gr if gr is not None else identity
    want = (left[il] * ours * right[ir]).as_quat()
    d = np.minimum(np.abs(want - red.as_quat()).max(axis=1), np.abs(want + red.as_quat()).max(axis=1))
    assert d.max() <= 4 * EPS
    if L is None:
        assert np.all(il == 0)
    if R is None:
        assert np.all(ir == 0)


def test_reduce_refuses_a_non_unit_operand_by_name():
    good = rotkit.Rotation.from_quat([0, 0, 0, 1])
    bad = rotkit.Rotation([[0, 0, 0, 1], [0, 0, 0, 2]], normalize=False)
    with pytest.raises(rotkit.InvalidQuaternion, match=r"^rotations\[1\]: the quaternion is not of unit norm: ‖q‖ = 2"):
        bad.reduce(left=rotkit.Rotation.create_group("O"))
    with pytest.raises(rotkit.InvalidQuaternion, match=r"^left\[1\]: the quaternion is not of unit norm: ‖q‖ = 2"):
        good.reduce(left=bad)
    with pytest.raises(rotkit.InvalidQuaternion, match=r"^right\[1\]: the quaternion is not of unit norm: ‖q‖ = 2"):
        good.reduce(right=bad)
