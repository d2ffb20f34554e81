"""The single-rotation fast paths of rotkit.Rotation (RotationBase, python/src/rotation_base.cpp)
against the general paths (the underscored methods of python/rotkit/_rotation.py) and against
the element of a stack: the same bits, the same types and shapes, the same exceptions with the
same messages, and the general path for every form the fast path does not take.

Both paths run the same batch function (CONVENTIONS §5a: scalar-last quaternions in Python), so
nothing here is a tolerance: results are compared bit for bit (0.0 and -0.0 differ)."""
import gc
import sys
import warnings

import numpy as np
import pytest

import rotkit
from conftest import random_quats

R = rotkit.Rotation


def same_bits(a, b):
    """Equal type, shape, dtype and bits."""
    assert type(a) is type(b), (type(a), type(b))
    if isinstance(a, float):
        assert np.float64(a).view(np.uint64) == np.float64(b).view(np.uint64), (a, b)
        return
    assert a.shape == b.shape and a.dtype == b.dtype, (a.shape, b.shape, a.dtype, b.dtype)
    assert np.array_equal(a.view(np.uint64), b.view(np.uint64)), (a, b)


def hard_quats():
    """Unit quaternions at the kernels' regime boundaries: the identity, tiny and near-π angles,
    w = 0, w < 0, tied components, and random ones."""
    tiny = [1e-300, 1e-160, 1e-20, 1e-8, 1e-4]
    q = [[0, 0, 0, 1], [0, 0, 0, -1], [1, 0, 0, 0], [0, 0, 1, 0], [0.5, 0.5, 0.5, 0.5], [-0.5, 0.5, -0.5, -0.5]]
    q += [[t, 0, 0, 1] for t in tiny] + [[1, t, 0, t] for t in tiny] + [[0.6, 0, 0.8, -t] for t in tiny]
    q = np.array(q, dtype=np.float64)
    q /= np.linalg.norm(q, axis=1)[:, None]
    return np.concatenate([q, random_quats(40, seed=3) / np.linalg.norm(random_quats(40, seed=3), axis=1)[:, None]])


QUATS = hard_quats()
VECTORS = np.concatenate([np.array([[0, 0, 0], [1e-300, 0, 0], [np.pi, 0, 0], [0, -np.pi, 0], [3, 4, 12],
                                    [1e8, 0, 0], [2 * np.pi, 0, 0], [1e-9, 2e-9, -3e-9]], dtype=np.float64),
                          np.random.default_rng(5).normal(scale=2.0, size=(30, 3))])


def singles(rows):
    return [np.ascontiguousarray(x) for x in rows]


@pytest.mark.parametrize("name", ["as_quat", "as_matrix", "as_rotvec", "as_mrp", "magnitude", "inv"])
def test_outputs_of_one_rotation_are_the_stacks_bits(name):
    stack = R.from_quat(QUATS)
    whole = getattr(stack, name)()
    for i, q in enumerate(singles(QUATS)):
        r = R.from_quat(q)
        fast, general = getattr(r, name)(), getattr(r, "_" + name)()
        if name == "inv":
            assert type(fast) is R and fast.single and general.single
            fast, general, element = fast.as_quat(), general.as_quat(), whole.as_quat()[i]
        else:
            element = whole[i]
            element = element.item() if name == "magnitude" else element
        same_bits(fast, general)
        same_bits(fast, element)


@pytest.mark.parametrize("degrees", [False, True])
def test_as_rotvec_in_degrees(degrees):
    for q in singles(QUATS):
        r = R.from_quat(q)
        same_bits(r.as_rotvec(degrees), r._as_rotvec(degrees))
        same_bits(r.as_rotvec(degrees=degrees), r._as_rotvec(degrees=degrees))


def test_from_quat_every_input_form():
    raw = random_quats(30, seed=11)
    stack = R.from_quat(raw).as_quat()
    for i, q in enumerate(raw):
        forms = [q.copy(), list(q), tuple(q), [float(x) for x in q], np.asfortranarray(q)]
        for x in forms:
            r = R.from_quat(x)
            assert type(r) is R and r.single
            same_bits(r.as_quat(), R._from_quat(x).as_quat())
            same_bits(r.as_quat(), stack[i])
    # Strided views, ints, bools and numpy scalars: read as np.asarray(..., float64) reads them.
    wide = np.zeros(8)
    wide[::2] = [1, 2, 3, 4]
    for x in (wide[::2], [1, 2, 3, 4], [True, 0, 0, 1], [np.float64(1), 2, 3, 4], (1, 2.5, 3, 4)):
        same_bits(R.from_quat(x).as_quat(), R._from_quat(np.asarray(x, dtype=np.float64)).as_quat())
    # Forms the fast path leaves to the general path give the general path's result.
    for x in (np.float32([1, 2, 3, 4]), np.int64([1, 2, 3, 4]), [np.float32(1), 2, 3, 4], [[1, 2, 3, 4]],
              np.array([[1.0, 2, 3, 4]])):
        r, g = R.from_quat(x), R._from_quat(x)
        assert r.single == g.single
        same_bits(r.as_quat(), g.as_quat())


def test_constructors_of_one_rotation_are_the_stacks_bits():
    mats = R.from_quat(QUATS).as_matrix()
    stack = R.from_matrix(mats).as_quat()
    for i, m in enumerate(mats):
        for x in (m.copy(), m.tolist(), np.asfortranarray(m)):
            same_bits(R.from_matrix(x).as_quat(), stack[i])
            same_bits(R.from_matrix(x).as_quat(), R._from_matrix(x).as_quat())
    for name in ("from_rotvec", "from_mrp"):
        stack = getattr(R, name)(VECTORS).as_quat()
        for i, v in enumerate(VECTORS):
            for x in (v.copy(), list(v)):
                same_bits(getattr(R, name)(x).as_quat(), stack[i])
                same_bits(getattr(R, name)(x).as_quat(), getattr(R, "_" + name)(x).as_quat())
    stack = R.from_rotvec(VECTORS * 50, degrees=True).as_quat()
    for i, v in enumerate(VECTORS * 50):
        same_bits(R.from_rotvec(v, degrees=True).as_quat(), stack[i])
        same_bits(R.from_rotvec(rotvec=v, degrees=True).as_quat(), stack[i])


@pytest.mark.parametrize("seq", ["ZYX", "xyz", "ZXZ", "yxy"])
@pytest.mark.parametrize("degrees", [False, True])
def test_from_euler_of_one_rotation_is_the_stacks_bits(seq, degrees):
    angles = np.concatenate([VECTORS, [[0.1, np.pi / 2, 0.3], [1, -np.pi / 2, -2], [0, np.pi, 0]]])
    if degrees:
        angles = angles * 57
    stack = R.from_euler(seq, angles, degrees=degrees).as_quat()
    for i, a in enumerate(angles):
        for x in (a.copy(), list(a), tuple(a)):
            same_bits(R.from_euler(seq, x, degrees).as_quat(), stack[i])
            same_bits(R.from_euler(seq=seq, angles=x, degrees=degrees).as_quat(), stack[i])
            same_bits(R.from_euler(seq, x, degrees=degrees).as_quat(), R._from_euler(seq, x, degrees).as_quat())


def test_apply_and_product_of_one_rotation_are_the_stacks_bits():
    stack = R.from_quat(QUATS)
    v = np.random.default_rng(8).normal(size=(len(QUATS), 3)) * 10
    for inverse in (False, True):
        whole = stack.apply(v, inverse=inverse)
        for i, q in enumerate(singles(QUATS)):
            r = R.from_quat(q)
            same_bits(r.apply(v[i], inverse), whole[i])
            same_bits(r.apply(vectors=list(v[i]), inverse=inverse), whole[i])
            same_bits(r.apply(v[i], inverse=inverse), r._apply(v[i], inverse=inverse))
    other = R.from_quat(QUATS[::-1].copy())
    whole = (stack * other).as_quat()
    for i, (a, b) in enumerate(zip(singles(QUATS), singles(QUATS[::-1]))):
        p = R.from_quat(a) * R.from_quat(b)
        assert type(p) is R and p.single
        same_bits(p.as_quat(), whole[i])
        same_bits(p.as_quat(), R.from_quat(a)._mul(R.from_quat(b)).as_quat())
    # Mixed single and stack go to the general path.
    r = R.from_quat(QUATS[3])
    same_bits((r * stack).as_quat(), r._mul(stack).as_quat())
    same_bits(r.apply(v), r._apply(v))


def test_refusals_are_the_general_paths():
    """Refused elements and malformed arguments raise what the general path raises."""
    cases = [
        (R.from_quat, ([0, 0, 0, 0],)), (R.from_quat, ([0, 0, np.nan, 1],)), (R.from_quat, ([1, 2, 3],)),
        (R.from_quat, ("abcd",)), (R.from_matrix, ([[1, 0, 0], [0, 1, 0], [0, 0, 2]],)),
        (R.from_matrix, (np.full((3, 3), np.inf),)), (R.from_rotvec, ([np.nan, 0, 0],)),
        (R.from_rotvec, ([1e300, 1e300, 0],)), (R.from_mrp, ([np.inf, 0, 0],)),
        (R.from_euler, ("ZZX", [1, 2, 3])), (R.from_euler, ("ZYX", [1, np.nan, 3])),
        (R.from_euler, ("ZYX", 1.0)), (R.from_euler, ("ZYXZ", [1, 2, 3])),
    ]
    for f, args in cases:
        general = getattr(R, "_" + f.__name__)
        with pytest.raises(Exception) as fast_error:
            f(*args)
        with pytest.raises(Exception) as general_error:
            general(*args)
        assert type(fast_error.value) is type(general_error.value), (f.__name__, args)
        assert str(fast_error.value) == str(general_error.value), (f.__name__, args)
    r = R.from_quat([0, 0, 0, 1])
    for call in (lambda: r.apply([np.nan, 0, 0]), lambda: r.apply([1, 2]), lambda: r.apply([1, 2, 3], 1, 2),
                 lambda: r.apply([1, 2, 3], inverse=np.ones(2)), lambda: R.from_rotvec([1, 2, 3], degree=True),
                 lambda: r.as_rotvec(radians=True), lambda: R.from_euler("ZYX", [1, 2, 3], degrees=True, seq="X")):
        with pytest.raises((TypeError, ValueError)):
            call()
    with pytest.raises(TypeError):
        r * 2
    with pytest.raises(TypeError):
        2 * r
    # normalize=False keeps a non-unit quaternion, refused by the first method that uses it.
    bad = R([0, 0, 0, 2.0], normalize=False)
    for name in ("as_matrix", "as_rotvec", "as_mrp", "magnitude"):
        with pytest.raises(rotkit.InvalidQuaternion) as fast_error:
            getattr(bad, name)()
        with pytest.raises(rotkit.InvalidQuaternion) as general_error:
            getattr(bad, "_" + name)()
        assert str(fast_error.value) == str(general_error.value)


def test_subclasses_and_odd_storage():
    class Attitude(R):
        __slots__ = ()

    class Tagged(R):  # with an instance __dict__ (and so garbage collection)
        pass

    for cls in (Attitude, Tagged):
        a = cls.from_quat([0, 0, 1, 1])
        assert type(a) is cls and type(a.inv()) is cls and type(a * a) is cls
        assert type(cls.from_euler("ZYX", [1, 2, 3])) is cls
    t = Tagged.from_quat([0, 0, 1, 1])
    t.label = "mount"
    t.me = t  # a cycle through the instance dict, collected by the GC
    del t
    gc.collect()
    # Storage the fast path does not recognize goes to the general path (no crash).
    r = R.from_quat([0, 0, 1, 1])
    r._quat = np.zeros((1, 4), dtype=np.float32) + np.float32([0, 0, 0, 1])
    assert r.as_quat().dtype == np.float32
    r._quat = "not an array"
    with pytest.raises(AttributeError):
        r.as_quat()
    del r._quat
    with pytest.raises(AttributeError):
        r.as_matrix()


def test_no_reference_leaks():
    """The fast paths own what they create and borrow what they are given."""
    v = np.array([0.1, 0.2, 0.3])
    q = np.array([0.1, 0.2, 0.3, 0.9])
    r = R.from_quat(q)
    calls = [lambda: R.from_quat(q), lambda: R.from_rotvec(v, degrees=True), lambda: R.from_mrp(v),
             lambda: R.from_euler("ZYX", v), lambda: r.apply(v, inverse=True), lambda: r * r, lambda: r.inv(),
             lambda: r.as_quat(), lambda: r.as_matrix(), lambda: r.as_rotvec(), lambda: r.as_mrp(),
             lambda: r.magnitude(), lambda: R.from_quat([0, 0, 0, 0])]
    for call in calls:
        before = (sys.getrefcount(v), sys.getrefcount(q), sys.getrefcount(r))
        for _ in range(1000):
            try:
                call()
            except ValueError:
                pass
        gc.collect()
        assert (sys.getrefcount(v), sys.getrefcount(q), sys.getrefcount(r)) == before


def test_slerp_at_one_time_is_the_stacks_bits():
    """Slerp.__call__ checks a single time with Python's float tests instead of numpy's
    reductions: the same rotations, bit for bit, and the same refusals."""
    times = [0, 0.5, 1.25, 2, 3.5, 4]
    s = rotkit.Slerp(times, R.from_quat(random_quats(6, seed=12)))
    t = np.concatenate([np.linspace(0, 4, 33), times])
    stack = s(t).as_quat()
    for i, x in enumerate(t):
        for form in (x, float(x), np.array(x)):
            one = s(form)
            assert one.single
            same_bits(one.as_quat(), stack[i])
    same_bits(s(2).as_quat(), stack[list(t).index(2.0)])
    for bad in (np.nan, np.inf, -np.inf, np.array(np.nan)):
        with pytest.raises(rotkit.NonFiniteInput, match="interpolation time is NaN or Inf"):
            s(bad)
    for outside in (-1e-300, 4 + 1e-15, 1e300):
        with pytest.raises(ValueError, match=r"within the range \[0.0, 4.0\]"):
            s(outside)


@pytest.mark.parametrize("degrees", [False, True])
def test_as_euler_of_one_rotation_is_the_stacks_bits(degrees):
    from conftest import SEQUENCES
    stack = R.from_quat(QUATS)
    for seq in SEQUENCES:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # the hard quaternions include locked ones
            whole = stack.as_euler(seq, degrees)
            for i, q in enumerate(singles(QUATS)):
                r = R.from_quat(q)
                same_bits(r.as_euler(seq, degrees), whole[i])
                same_bits(r.as_euler(seq=seq, degrees=degrees), whole[i])


def test_as_euler_lock_warning_and_refusals_of_one_rotation():
    locked = R.from_euler("ZYX", [0.4, np.pi / 2, 0.1])
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        a = locked.as_euler("ZYX")
    assert a[2] == 0 and len(w) == 1 and issubclass(w[0].category, UserWarning)
    assert w[0].filename == __file__  # attributed to the caller, as scipy's is
    stack = R.from_quat(np.stack([locked.as_quat()] * 2))
    for call in (lambda: stack.as_euler("ZYX"), lambda: locked.as_davenport(np.eye(3)[[2, 1, 0]], "i")):
        with warnings.catch_warnings(record=True) as w:
            warnings.simplefilter("always")
            call()
        assert len(w) == 1 and w[0].filename == __file__
    r = R.from_quat([0.1, 0.2, 0.3, 0.9])
    for seq, exc in (("ZZX", ValueError), ("xyzx", ValueError), ("XY", ValueError), ("xYz", ValueError),
                     (3, TypeError), (b"xyz", TypeError)):  # (scipy's types)
        with pytest.raises(exc) as fast_error:
            r.as_euler(seq)
        with pytest.raises(exc) as general_error:
            r._as_euler(seq)
        assert type(fast_error.value) is type(general_error.value)
        assert str(fast_error.value) == str(general_error.value)
