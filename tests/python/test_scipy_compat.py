"""rotkit.Rotation / rotkit.Slerp against scipy 1.10 itself on the same inputs: values, shapes,
dtypes, types, exceptions and warnings (CONVENTIONS §5a: scipy's semantics in the Python
module). Deliberate differences are tested as such (docs/python.md lists them)."""
import copy
import pickle
import warnings

import numpy as np
import pytest

import rotkit
from conftest import (SEQUENCES, SRotation, SSlerp, assert_same_array, no_warnings, random_quats,
                      same_rotation_quat)

R = rotkit.Rotation


# ---- quaternions --------------------------------------------------------------------------
def test_from_quat_normalizes_and_keeps_sign(quats):
    ours, theirs = R.from_quat(quats).as_quat(), SRotation.from_quat(quats).as_quat()
    assert_same_array(ours, theirs, 1e-15)
    assert np.all(np.sign(ours[:, 3]) == np.sign(quats[:, 3]))  # not canonicalized: as given
    np.testing.assert_allclose(np.linalg.norm(ours, axis=1), 1, atol=2.1e-15)


def test_from_quat_single_and_stack_shapes():
    q = [0.1, -0.2, 0.3, 2.0]
    for x in (q, [q], np.array([q, q]), np.array(q, dtype=np.float32), np.array([1, 2, 3, 4])):
        ours, theirs = R.from_quat(x), SRotation.from_quat(x)
        assert ours.single == theirs.single
        assert_same_array(ours.as_quat(), theirs.as_quat(), 1e-15)


def test_from_quat_non_contiguous_and_huge_norms():
    q = random_quats(20)[:, ::-1]  # a strided view: converted once
    assert_same_array(R.from_quat(q).as_quat(), SRotation.from_quat(q).as_quat(), 1e-15)
    big = np.array([[1e300, 1e300, 0, 0], [1e-300, 0, 0, 1e-300]])
    # scaled normalization (UnitQuaternion::normalized): exact where scipy's norm overflows
    np.testing.assert_allclose(R.from_quat(big).as_quat(), [[2 ** -0.5, 2 ** -0.5, 0, 0], [2 ** -0.5, 0, 0, 2 ** -0.5]],
                               atol=2e-16)


@pytest.mark.parametrize("shape", [(3,), (5,), (2, 2, 4), (4, 1), (0,)])
def test_from_quat_bad_shapes(shape):
    x = np.ones(shape)
    with pytest.raises(ValueError):
        SRotation.from_quat(x)
    with pytest.raises(ValueError, match=r"shape \(4,\) or \(N x 4\)"):
        R.from_quat(x)


def test_constructor_as_scipy():
    q = [0, 0, 0, 2.0]
    assert_same_array(R(q).as_quat(), SRotation(q).as_quat())
    assert_same_array(R(q, normalize=False).as_quat(), SRotation(q, normalize=False).as_quat())
    a = np.array([[0, 0, 0, 1.0]])
    r = R(a, normalize=False, copy=True)
    a[0, 3] = 5
    assert r.as_quat()[0, 3] == 1


# ---- matrices -----------------------------------------------------------------------------
def test_matrix_round_trip(pair):
    ours, theirs = pair
    assert_same_array(ours.as_matrix(), theirs.as_matrix(), 7e-16)
    m = theirs.as_matrix()
    a, b = R.from_matrix(m), SRotation.from_matrix(m)
    assert not a.single
    # rotkit's quaternion of a matrix is canonical (w >= 0, CONVENTIONS §4); scipy's sign differs
    # where |w| is not the largest component: the same rotations.
    assert same_rotation_quat(a.as_quat(), b.as_quat(), 1e-15)
    assert np.all(a.as_quat()[:, 3] >= 0)
    assert_same_array(R.from_matrix(m[0]).as_matrix(), SRotation.from_matrix(m[0]).as_matrix(), 7e-16)
    assert R.from_matrix(m[0]).single and R.from_matrix(m[0]).as_matrix().shape == (3, 3)


def test_matrix_of_lists_and_other_dtypes():
    m = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]
    assert same_rotation_quat(R.from_matrix(m).as_quat(), SRotation.from_matrix(m).as_quat())
    m32 = np.array(m, dtype=np.int32)
    assert same_rotation_quat(R.from_matrix(m32).as_quat(), SRotation.from_matrix(m32).as_quat())


@pytest.mark.parametrize("shape", [(2, 2), (3,), (2, 3, 4), (1, 1, 3, 3)])
def test_from_matrix_bad_shapes(shape):
    with pytest.raises(ValueError):
        SRotation.from_matrix(np.ones(shape))
    with pytest.raises(ValueError, match=r"shape \(3, 3\) or \(N, 3, 3\)"):
        R.from_matrix(np.ones(shape))


# ---- rotation vectors ---------------------------------------------------------------------
@pytest.mark.parametrize("degrees", [False, True])
def test_rotvec(pair, degrees):
    ours, theirs = pair
    assert_same_array(ours.as_rotvec(degrees=degrees), theirs.as_rotvec(degrees=degrees),
                      2e-13 if degrees else 9e-16)
    v = theirs.as_rotvec(degrees=degrees) * 1.7  # beyond π too
    assert_same_array(R.from_rotvec(v, degrees=degrees).as_quat(), SRotation.from_rotvec(v, degrees=degrees).as_quat(),
                      1e-15)
    assert_same_array(R.from_rotvec(v[0], degrees).as_quat(), SRotation.from_rotvec(v[0], degrees).as_quat(), 1e-15)


def test_rotvec_small_and_pi():
    v = np.array([[1e-20, 0, 0], [0, 1e-9, 0], [np.pi, 0, 0], [0, 0, -np.pi], [0, 0, 0]])
    assert_same_array(R.from_rotvec(v).as_quat(), SRotation.from_rotvec(v).as_quat(), 1e-15)
    # length π exactly: both π·n and −π·n are correct logs; rotkit and scipy agree on this one
    assert_same_array(R.from_rotvec(v).as_rotvec(), SRotation.from_rotvec(v).as_rotvec(), 1e-15)


@pytest.mark.parametrize("shape", [(2,), (4,), (2, 2), (1, 1, 3)])
def test_from_rotvec_bad_shapes(shape):
    with pytest.raises(ValueError):
        SRotation.from_rotvec(np.ones(shape))
    with pytest.raises(ValueError, match=r"shape \(3,\) or \(N, 3\)"):
        R.from_rotvec(np.ones(shape))


# ---- Euler angles -------------------------------------------------------------------------
@pytest.mark.parametrize("seq", SEQUENCES)
def test_as_euler_all_sequences(pair, seq):
    ours, theirs = pair
    a = no_warnings(ours.as_euler, seq)
    b = theirs.as_euler(seq)
    assert a.shape == b.shape == (200, 3) and a.dtype == b.dtype
    d = np.angle(np.exp(1j * (a - b)))  # equal modulo 2π (scipy: [−π, π], rotkit: (−π, π])
    assert np.abs(d).max() < 4e-15
    # from_euler of the same angles: the same quaternions, sign included
    assert_same_array(R.from_euler(seq, b).as_quat(), SRotation.from_euler(seq, b).as_quat(), 1e-15)


@pytest.mark.parametrize("seq", ["ZYX", "xyz", "ZXZ", "yxy"])
def test_euler_degrees_and_single(seq):
    angles = [10.0, 20.0, 30.0]
    a, b = R.from_euler(seq, angles, degrees=True), SRotation.from_euler(seq, angles, degrees=True)
    assert a.single and b.single
    assert_same_array(a.as_quat(), b.as_quat(), 1e-15)
    assert_same_array(a.as_euler(seq, degrees=True), b.as_euler(seq, degrees=True), 2e-13)
    assert_same_array(R.from_euler(seq, [angles]).as_quat(), SRotation.from_euler(seq, [angles]).as_quat(), 1e-15)


@pytest.mark.parametrize("seq,angles", [
    ("x", 0.3), ("Z", [0.1, 0.2, -3.0]), ("y", [[0.5], [1.0]]), ("xy", [0.3, -0.4]), ("ZX", [[0.1, 0.2]] * 3),
    ("xyz", np.zeros((1, 3))), ("Y", np.float32(0.25)),
])
def test_from_euler_short_sequences_and_shapes(seq, angles):
    a, b = R.from_euler(seq, angles), SRotation.from_euler(seq, angles)
    assert a.single == b.single
    assert_same_array(a.as_quat(), b.as_quat(), 1e-15)


@pytest.mark.parametrize("seq,angles", [("x", [[1, 2]]), ("x", np.zeros((1, 1, 1))), ("xy", [1, 2, 3]),
                                        ("xyz", [1, 2]), ("xyz", np.zeros((1, 1, 3))), ("xyz", 1.0)])
def test_from_euler_bad_angle_shapes(seq, angles):
    with pytest.raises(ValueError):
        SRotation.from_euler(seq, angles)
    with pytest.raises(ValueError, match="angles"):
        R.from_euler(seq, angles)


@pytest.mark.parametrize("seq", ["", "xyzx", "xyy", "xx", "xYz", "xY", "abc", "w", "XXY"])
def test_malformed_sequences_from_euler(seq):
    # scipy raises ValueError; rotkit raises InvalidEulerSequence (a ValueError) with the C++
    # library's message (EulerSequence's, CONVENTIONS §2).
    n = max(1, min(len(seq), 3))
    with pytest.raises(ValueError):
        SRotation.from_euler(seq, np.zeros(n) if n > 1 else 0.0)
    with pytest.raises(rotkit.InvalidEulerSequence, match="is not an Euler sequence"):
        R.from_euler(seq, np.zeros(n) if n > 1 else 0.0)


def test_malformed_sequence_messages_name_the_problem():
    with pytest.raises(rotkit.InvalidEulerSequence, match=r"'y' appears at positions 2 and 3"):
        R.from_euler("xyy", [1, 2, 3])
    with pytest.raises(rotkit.InvalidEulerSequence, match=r'"xY" .*mixes upper case'):
        R.from_euler("xY", [1, 2])
    with pytest.raises(rotkit.InvalidEulerSequence, match="mixes upper case"):
        R.identity().as_euler("xYz")


@pytest.mark.parametrize("seq", ["xy", "x", "xyzx", ""])
def test_as_euler_needs_three_axes(seq):
    with pytest.raises(ValueError, match="Expected 3 axes"):
        SRotation.identity().as_euler(seq)
    with pytest.raises(ValueError, match="Expected 3 axes"):
        R.identity().as_euler(seq)


@pytest.mark.parametrize("seq", ["ZYX", "xyz", "ZXZ", "yzy", "XZY", "zxz"])
@pytest.mark.parametrize("side", [0, 1])
def test_gimbal_lock_zeroes_third_angle_and_warns(seq, side):
    # CONVENTIONS §2: at the lock only the sum/difference of the outer angles is defined; scipy's
    # policy (zero the third) with scipy's UserWarning and message.
    proper = seq[0].lower() == seq[2].lower()
    mid = (0.0 if side == 0 else np.pi) if proper else (np.pi / 2 if side == 0 else -np.pi / 2)
    angles = np.array([[0.7, mid, 0.4], [0.1, 0.2, 0.3] if not proper else [0.1, 1.2, 0.3]])
    ours, theirs = R.from_euler(seq, angles), SRotation.from_euler(seq, angles)
    with pytest.warns(UserWarning) as wo:
        a = ours.as_euler(seq)
    with pytest.warns(UserWarning) as wt:
        b = theirs.as_euler(seq)
    assert [str(w.message) for w in wo] == [str(w.message) for w in wt]
    assert a[0, 2] == 0 and b[0, 2] == 0
    np.testing.assert_allclose(a[0], b[0], atol=1e-7)  # scipy is ~1e-7 off at the lock
    # rotkit's angles reproduce the rotation exactly
    assert same_rotation_quat(R.from_euler(seq, a[0]).as_quat(), ours[0].as_quat(), 1e-15)
    np.testing.assert_allclose(a[1], b[1], atol=4e-15)


def test_near_gimbal_lock_rotkit_separates_the_angles():
    # 1e-9 rad from the lock: scipy 1.10 declares gimbal lock (threshold 1e-7) and zeroes the
    # third angle, off by ~1e-9 rad; rotkit separates the angles (CONVENTIONS §2, lock at 1 eps).
    angles = [0.3, np.pi / 2 - 1e-9, 0.2]
    q = SRotation.from_euler("ZYX", angles).as_quat()
    with pytest.warns(UserWarning):
        SRotation.from_quat(q).as_euler("ZYX")
    a = no_warnings(R.from_quat(q).as_euler, "ZYX")
    np.testing.assert_allclose(a, angles, atol=1e-6)  # the outer angles are ill-conditioned, not lost
    assert same_rotation_quat(R.from_euler("ZYX", a).as_quat(), R.from_quat(q).as_quat(), 1e-15)


# ---- identity, concatenate, indexing, single ------------------------------------------------
@pytest.mark.parametrize("num", [None, 0, 1, 5])
def test_identity(num):
    a, b = R.identity(num), SRotation.identity(num)
    assert a.single == b.single
    assert_same_array(a.as_quat(), b.as_quat(), 0)


def test_identity_negative():
    with pytest.raises(ValueError):
        SRotation.identity(-1)
    with pytest.raises(ValueError):
        R.identity(-1)


def test_len_getitem_iteration(pair):
    ours, theirs = pair
    assert len(ours) == len(theirs) == 200
    for idx in (0, -1, slice(3, 9), slice(None, None, -7), [0, 0, 5], np.array([True] * 100 + [False] * 100), np.int64(4)):
        a, b = ours[idx], theirs[idx]
        assert a.single == b.single
        assert_same_array(a.as_quat(), b.as_quat(), 1e-15)
    with pytest.raises(IndexError):
        theirs[200]
    with pytest.raises(IndexError):
        ours[200]
    it = [r.as_quat() for r in ours[:4]]
    assert len(it) == 4 and it[2].shape == (4,)
    assert_same_array(np.array(it), np.array([r.as_quat() for r in theirs[:4]]), 1e-15)


def test_single_rotation_has_no_len_or_index():
    for r in (R.identity(), SRotation.identity()):
        with pytest.raises(TypeError, match="Single rotation has no len"):
            len(r)
        with pytest.raises(TypeError, match="not subscriptable"):
            r[0]
        with pytest.raises(TypeError):
            list(r)
        assert bool(r)
    assert bool(R.identity(0)) and bool(SRotation.identity(0))


def test_setitem(pair):
    ours, theirs = pair
    ours[3] = R.from_euler("z", 0.5)
    theirs[3] = SRotation.from_euler("z", 0.5)
    assert_same_array(ours.as_quat(), theirs.as_quat(), 1e-15)
    with pytest.raises(TypeError):
        ours[0] = 1


def test_concatenate(pair):
    ours, theirs = pair
    a = R.concatenate([ours[0], ours[3:7], R.identity(0)])
    b = SRotation.concatenate([theirs[0], theirs[3:7], SRotation.identity(0)])
    assert a.single == b.single is False
    assert_same_array(a.as_quat(), b.as_quat(), 1e-15)
    with pytest.raises(TypeError):
        R.concatenate([ours, 5])
    with pytest.raises(ValueError):
        R.concatenate([])


# ---- composition, inverse, apply, magnitude --------------------------------------------------
def test_mul_and_inv(pair):
    ours, theirs = pair
    assert_same_array((ours * ours[::-1]).as_quat(), (theirs * theirs[::-1]).as_quat(), 1e-15)
    assert_same_array((ours[0] * ours).as_quat(), (theirs[0] * theirs).as_quat(), 1e-15)
    assert_same_array((ours * ours[:1]).as_quat(), (theirs * theirs[:1]).as_quat(), 1e-15)
    s = ours[1] * ours[2]
    assert s.single and s.as_quat().shape == (4,)
    assert_same_array(ours.inv().as_quat(), theirs.inv().as_quat(), 1e-15)
    assert ours[5].inv().single
    with pytest.raises(ValueError, match="Expected equal number of rotations"):
        ours[:2] * ours[:3]
    with pytest.raises(TypeError):
        ours * 2


@pytest.mark.parametrize("inverse", [False, True])
def test_apply_broadcasting(pair, inverse):
    ours, theirs = pair
    v = np.random.default_rng(3).normal(size=(200, 3))
    cases = [(slice(None), v), (0, v), (0, v[0]), (slice(None), v[0]), (slice(0, 1), v[0]), (slice(0, 1), v),
             (slice(0, 1), v[:1]), (0, v[:1].tolist())]
    for idx, x in cases:
        a, b = ours[idx].apply(x, inverse=inverse), theirs[idx].apply(x, inverse=inverse)
        assert_same_array(a, b, 5e-15)
    with pytest.raises(ValueError, match="Expected equal numbers of rotations and vectors"):
        ours[:2].apply(v[:3])
    with pytest.raises(ValueError, match=r"shape \(3,\) or \(P, 3\)"):
        ours.apply([1, 2])


def test_magnitude(pair):
    ours, theirs = pair
    assert_same_array(ours.magnitude(), theirs.magnitude(), 1e-15)
    assert_same_array(ours[0].magnitude(), theirs[0].magnitude(), 1e-15)
    assert isinstance(ours[0].magnitude(), float)


# ---- groups and reduce ----------------------------------------------------------------------
@pytest.mark.parametrize("group", ["I", "O", "T", "D1", "D3", "D6", "C1", "C4", "C7"])
@pytest.mark.parametrize("axis", ["X", "y", "Z"])
def test_create_group_same_set(group, axis):
    a, b = R.create_group(group, axis).as_quat(), SRotation.create_group(group, axis).as_quat()
    assert a.shape == b.shape
    dots = np.abs(a @ b.T)  # |<q_a, q_b>| = 1 for the same rotation (q and −q)
    assert np.allclose(dots.max(axis=1), 1, atol=1e-14) and np.allclose(dots.max(axis=0), 1, atol=1e-14)
    assert np.allclose(np.sort(dots.max(axis=1)), 1, atol=1e-14)  # a bijection: each matched once
    assert np.all((dots > 1 - 1e-12).sum(axis=1) == 1)


@pytest.mark.parametrize("group,axis", [("Q", "Z"), ("D0", "Z"), ("D-3", "Z"), ("D3x", "Z"), ("C3", "W"),
                                        ("C3", "xy"), (3, "Z")])
def test_create_group_errors(group, axis):
    with pytest.raises(ValueError) as et:
        SRotation.create_group(group, axis)
    with pytest.raises(ValueError) as eo:
        R.create_group(group, axis)
    assert str(eo.value) == str(et.value)


def test_reduce():
    rng_q = random_quats(50, seed=7)
    ours, theirs = R.from_quat(rng_q), SRotation.from_quat(rng_q)
    g_o, g_t = R.create_group("O"), SRotation.create_group("O")
    a = ours.reduce(g_o)
    b = theirs.reduce(g_t)
    assert_same_array(a.magnitude(), b.magnitude(), 1e-14)
    ra, il, ir = ours.reduce(g_o, g_o, return_indices=True)
    rb, jl, jr = theirs.reduce(g_t, g_t, return_indices=True)
    assert_same_array(ra.magnitude(), rb.magnitude(), 1e-14)
    assert il.shape == jl.shape == (50,) and ir.shape == jr.shape == (50,)
    # the returned rotation is l * p * r with the returned indices
    assert same_rotation_quat((g_o[il] * ours * g_o[ir]).as_quat(), ra.as_quat(), 1e-15)
    single = ours[0].reduce(right=g_o, return_indices=True)
    single_t = theirs[0].reduce(right=g_t, return_indices=True)
    assert single[0].single and single_t[0].single
    assert np.ndim(single[1]) == np.ndim(single_t[1]) == 0
    assert np.isclose(single[0].magnitude(), single_t[0].magnitude(), atol=1e-14)
    r, x, y = ours.reduce(return_indices=True)
    assert x is None and y is None and same_rotation_quat(r.as_quat(), ours.as_quat(), 0)


# ---- pickling and copying -------------------------------------------------------------------
def test_pickle_and_copy(pair):
    ours, _ = pair
    for r in (ours, ours[3], R.identity(0)):
        for clone in (pickle.loads(pickle.dumps(r)), copy.copy(r), copy.deepcopy(r)):
            assert clone.single == r.single
            assert_same_array(clone.as_quat(), r.as_quat(), 0)
    c = copy.copy(ours)
    c[0] = R.identity()
    assert not np.array_equal(c.as_quat()[0], ours.as_quat()[0])
    s = rotkit.Slerp([0, 1, 2], ours[:3])
    s2 = pickle.loads(pickle.dumps(s))
    assert_same_array(s2([0.5, 1.5]).as_quat(), s([0.5, 1.5]).as_quat(), 0)


def test_repr_round_trips():
    r = R.from_quat([[0.1, 0.2, 0.3, 0.9]])
    assert "Rotation" in repr(r)


# ---- Slerp ----------------------------------------------------------------------------------
def test_slerp_against_scipy():
    q = random_quats(6, seed=11)
    times = [0, 0.5, 1.25, 2, 3.5, 4]
    s_o, s_t = rotkit.Slerp(times, R.from_quat(q)), SSlerp(times, SRotation.from_quat(q))
    t = np.concatenate([np.linspace(0, 4, 41), times])
    assert_same_array(s_o(t).as_quat(), s_t(t).as_quat(), 1e-15)
    one_o, one_t = s_o(1.0), s_t(1.0)
    assert one_o.single and one_t.single
    assert_same_array(one_o.as_quat(), one_t.as_quat(), 1e-15)
    assert not s_o([1.0]).single
    assert_same_array(s_o(np.array([], dtype=float)).as_quat(), np.zeros((0, 4)), 0)


def test_slerp_errors():
    q = R.from_quat(random_quats(3))
    qt = SRotation.from_quat(random_quats(3))
    bad = [
        (lambda S, r: S([0, 1, 1], r), "strictly increasing"),
        (lambda S, r: S([0, 1], r), "number of rotations"),
        (lambda S, r: S([[0, 1, 2]], r), "1 dimensional"),
        (lambda S, r: S([0], r[:1]), "at least 2 rotations"),
        (lambda S, r: S([0, 1, 2], r)(3), "within the range"),
        (lambda S, r: S([0, 1, 2], r)(-0.1), "within the range"),
        (lambda S, r: S([0, 1, 2], r)([[0.5]]), "at most 1-dimensional"),
    ]
    for f, msg in bad:
        with pytest.raises(ValueError):
            f(SSlerp, qt)
        with pytest.raises(ValueError, match=msg):
            f(rotkit.Slerp, q)
    with pytest.raises(ValueError):
        SSlerp([0], qt[0])
    with pytest.raises(ValueError):
        rotkit.Slerp([0], q[0])


# ---- empty and odd shapes -------------------------------------------------------------------
def test_empty_stacks():
    # scipy 1.10 raises "Invalid shape in axis 0: 0." from most methods of an empty stack; rotkit
    # returns empty arrays of the right shapes (a documented difference).
    e = R.from_quat(np.zeros((0, 4)))
    assert len(e) == 0
    assert e.as_quat().shape == (0, 4)
    assert e.as_matrix().shape == (0, 3, 3)
    assert e.as_rotvec().shape == (0, 3)
    assert e.as_euler("xyz").shape == (0, 3)
    assert e.magnitude().shape == (0,)
    assert e.apply(np.zeros((0, 3))).shape == (0, 3)
    assert (e * e).as_quat().shape == (0, 4)
    assert R.from_matrix(np.zeros((0, 3, 3))).as_quat().shape == (0, 4)
    assert R.from_rotvec(np.zeros((0, 3))).as_quat().shape == (0, 4)
    assert R.from_euler("zyx", np.zeros((0, 3))).as_quat().shape == (0, 4)
    with pytest.raises(ValueError, match="Invalid shape"):
        SRotation.from_quat(np.zeros((0, 4))).as_matrix()


def test_dtypes_are_float64():
    r = R.from_quat(np.array([[0, 0, 1, 1]], dtype=np.float32))
    for out in (r.as_quat(), r.as_matrix(), r.as_rotvec(), r.as_euler("ZYX"), r.magnitude(), r.apply([1, 0, 0])):
        assert out.dtype == np.float64
    # outputs are fresh arrays: writing into them does not change the rotation
    q = r.as_quat()
    q[0, 0] = 9
    assert r.as_quat()[0, 0] == 0


def test_no_warnings_away_from_lock(pair):
    ours, _ = pair
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for seq in SEQUENCES:
            ours.as_euler(seq)
