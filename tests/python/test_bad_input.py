"""The bad-input contract through Python (CONVENTIONS §6): NaN/Inf, zero quaternions,
non-rotation matrices and malformed sequences raise rotkit's exceptions (ValueError
subclasses, the type scipy raises, where scipy raises at all) with the C++ library's messages,
naming the element; nothing returns a silently wrong rotation."""
import numpy as np
import pytest

import rotkit
from conftest import SRotation

R = rotkit.Rotation
NAN, INF = np.nan, np.inf


def test_hierarchy():
    for e in (rotkit.NotARotation, rotkit.InvalidQuaternion, rotkit.InvalidEulerSequence, rotkit.NonFiniteInput):
        assert issubclass(e, rotkit.InvalidInput) and issubclass(e, ValueError)
    assert issubclass(rotkit.SingularConfiguration, ValueError)


def test_zero_quaternion():
    with pytest.raises(ValueError, match="zero norm"):
        SRotation.from_quat([0, 0, 0, 0])
    q = np.array([[0, 0, 0, 1.0], [0.1, 0.2, 0.3, 0.4], [0, 0, 0, 0], [0, 0, 0, 0]])
    with pytest.raises(rotkit.InvalidQuaternion) as e:
        R.from_quat(q)
    msg = str(e.value)
    assert msg.startswith("quat[2]: the quaternion is zero; it represents no rotation")
    assert "(2 of the elements are refused)" in msg


@pytest.mark.parametrize("bad", [NAN, INF, -INF])
@pytest.mark.parametrize("pos", [0, 3])
def test_non_finite_quaternion(bad, pos):
    q = np.array([0.1, 0.2, 0.3, 0.9])
    q[pos] = bad
    # scipy 1.10 accepts NaN silently (a NaN rotation) or reports it as a zero norm; rotkit
    # refuses it with the value's name.
    with pytest.raises(rotkit.NonFiniteInput, match=r"quat\[0\]: value %d \(q%s\) is NaN or Inf; finite values are "
                       r"required" % (pos + 1, "xyzw"[pos])):
        R.from_quat(q)


def test_not_a_rotation_matrix():
    M = np.array([np.eye(3), np.diag([1.0, 1.0, 1.0 + 1e-5])])
    with pytest.raises(rotkit.NotARotation) as e:
        R.from_matrix(M)
    msg = str(e.value)
    assert msg.startswith("matrix[1]: the matrix is no rotation, nor a rotation drifted by rounding: "
                          "max|RᵀR − I| = 2.0")
    assert "rotkit.native.nearest_rotation" in msg
    # a defect of 1e-9 is drift (docs/python.md): its nearest rotation, where the strict raw
    # function refuses it
    drifted = np.diag([1.0, 1.0, 1.0 + 1e-9])
    np.testing.assert_array_equal(R.from_matrix(drifted).as_matrix(), np.eye(3))
    assert rotkit.native.matrix_to_quat(drifted).invalid == 1
    # scipy silently returns some rotation for the same matrix
    assert SRotation.from_matrix(M).as_matrix().shape == (2, 3, 3)
    # the explicit repair
    Rn = rotkit.native.nearest_rotation(M[1])
    np.testing.assert_allclose(Rn, np.eye(3), atol=1e-15)
    assert R.from_matrix(Rn).single


def test_reflection_matrix():
    with pytest.raises(rotkit.NotARotation, match=r"det < 0 means it is \(close to\) a reflection"):
        R.from_matrix(np.diag([1.0, 1.0, -1.0]))


@pytest.mark.parametrize("bad", [NAN, INF])
def test_non_finite_matrix_rotvec_euler(bad):
    M = np.eye(3)
    M[1, 2] = bad
    with pytest.raises(rotkit.NonFiniteInput, match=r"matrix\[0\]: value 6 \(r23\) is NaN or Inf"):
        R.from_matrix(M)
    with pytest.raises(rotkit.NonFiniteInput, match=r"rotvec\[1\]: value 3 .* is NaN or Inf"):
        R.from_rotvec([[0, 0, 0], [0, 0, bad]])
    with pytest.raises(rotkit.NonFiniteInput, match=r"angles\[0\]: value 2 .* is NaN or Inf"):
        R.from_euler("ZYX", [0, bad, 0])
    with pytest.raises(rotkit.NonFiniteInput, match=r"angles\[0\]: value 1 .* is NaN or Inf"):
        R.from_euler("y", bad)


def test_non_finite_vectors_and_times():
    r = R.from_euler("z", [0.1, 0.2])
    with pytest.raises(rotkit.NonFiniteInput, match=r"vectors\[1\]"):
        r.apply([[1, 0, 0], [NAN, 0, 0]])
    s = rotkit.Slerp([0, 1], r)
    with pytest.raises(rotkit.NonFiniteInput):
        s([0.5, NAN])
    with pytest.raises(rotkit.NonFiniteInput):
        rotkit.Slerp([0, NAN], r)


def test_non_finite_vector_message_is_the_library_one():
    # batch::require_finite_vector's message, at every position and component, and for one
    # vector rotated by many rotations (it is vectors[0] there).
    r = R.from_euler("z", [0.1, 0.2, 0.3])
    for i in range(3):
        for c in range(3):
            for bad, text in ((NAN, "nan"), (INF, "inf"), (-INF, "-inf")):
                v = np.ones((3, 3))
                v[i, c] = bad
                parts = ["1", "1", "1"]
                parts[c] = text
                with pytest.raises(rotkit.NonFiniteInput, match=rf"^vectors\[{i}\]: vector \({', '.join(parts)}\) "
                                                              "has a NaN or Inf component; finite values are required$"):
                    r.apply(v)
    with pytest.raises(rotkit.NonFiniteInput, match=r"^vectors\[0\]: vector \(1, nan, 0\)"):
        r.apply([1, NAN, 0])


@pytest.mark.parametrize("cls", [rotkit.Slerp, rotkit.RotationSpline])
def test_key_time_messages_are_the_library_ones(cls):
    # check_key_times (spline.hpp) for both interpolators: the first bad time named, at every
    # position; a NaN is named as such even after an order error.
    keys = R.from_euler("z", [0.1, 0.2, 0.3, 0.4])
    name = cls.__name__
    for k in range(4):
        for bad, text in ((NAN, "nan"), (INF, "inf"), (-INF, "-inf")):
            t = [0.0, 1.0, 2.0, 3.0]
            t[k] = bad
            with pytest.raises(rotkit.NonFiniteInput, match=rf"^rotkit::{name}: times\[{k}\] is NaN or Inf \({text}\); key "
                                                          "times must be finite$"):
                cls(t, keys)
    for k in range(1, 4):
        t = [0.0, 1.0, 2.0, 3.0]
        t[k] = t[k - 1]
        with pytest.raises(rotkit.InvalidInput, match=rf"^rotkit::{name}: times are not strictly increasing: "
                                                      rf"times\[{k}\] = {k - 1} <= times\[{k - 1}\] = {k - 1}; "):
            cls(t, keys)
    with pytest.raises(rotkit.NonFiniteInput, match=r"times\[2\] is NaN"):
        cls([1.0, 0.0, NAN, 3.0], keys)


def test_huge_rotation_vector():
    # finite, but its length overflows: refused, not a meaningless rotation
    with pytest.raises(rotkit.InvalidInput, match=r"rotvec\[0\]"):
        R.from_rotvec([1.5e308, 1.5e308, 0])


def test_non_unit_quaternion_with_normalize_false():
    # Rotation(q, normalize=False) trusts the caller, as scipy; rotkit's kernels still refuse a
    # quaternion off unit norm by more than 128 eps when it is used.
    r = R([0, 0, 0, 2.0], normalize=False)
    with pytest.raises(rotkit.InvalidQuaternion, match=r"‖q‖ = 2.*Pass normalize=True"):
        r.as_matrix()


def test_refusals_are_complete_in_native():
    q = np.array([[1.0, 0, 0, 0], [0, 0, 0, 0], [NAN, 0, 0, 1], [2.0, 0, 0, 0]])
    res = rotkit.native.quat_to_matrix(q)
    assert res.invalid == 3 and res.first_invalid == 1
    assert list(res.status) == [0, 8, 4, 9]
    assert [rotkit.native.STATUS_NAMES[s] for s in res.status] == ["ok", "zero_quaternion", "non_finite",
                                                                   "non_unit_quaternion"]
    np.testing.assert_array_equal(res.out[0], np.eye(3))
    assert np.isnan(res.out[1:]).all()
    assert rotkit.native.quat_to_matrix(q, normalize=True).invalid == 2
