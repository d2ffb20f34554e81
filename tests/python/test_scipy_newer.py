"""scipy >= 1.11 additions that rotkit.Rotation also offers (scipy 1.10,
the reference installed here, lacks them, so the expected values are closed forms and
identities: CONVENTIONS §4 for the canonical sign and the scalar-first order, §5 for powers as
multiples of the rotation vector)."""
import warnings

import numpy as np
import pytest

import rotkit
from conftest import random_quats, same_rotation_quat

R = rotkit.Rotation


def test_scalar_first_round_trip():
    q = random_quats(20, seed=21)
    wxyz = np.roll(q, 1, axis=1)
    ours = R.from_quat(wxyz, scalar_first=True)
    np.testing.assert_array_equal(ours.as_quat(), R.from_quat(q).as_quat())
    np.testing.assert_array_equal(ours.as_quat(scalar_first=True), np.roll(R.from_quat(q).as_quat(), 1, axis=1))
    one = R.from_quat([1.0, 0.0, 0.0, 0.0], scalar_first=True)  # w = 1: the identity
    assert one.single
    np.testing.assert_array_equal(one.as_quat(), [0, 0, 0, 1])
    np.testing.assert_array_equal(one.as_quat(scalar_first=True), [1, 0, 0, 0])
    np.testing.assert_array_equal(R([2.0, 0, 0, 0], scalar_first=True).as_quat(), [0, 0, 0, 1])
    # The refusal names the component in the order given: w is value 1 of (w, x, y, z).
    with pytest.raises(rotkit.NonFiniteInput, match=r"value 1 \(qw\)"):
        R.from_quat([np.nan, 0, 0, 1], scalar_first=True)
    with pytest.raises(rotkit.InvalidQuaternion):
        R.from_quat(np.zeros(4), scalar_first=True)


def test_canonical_sign():
    q = np.array([[0.0, 0, 0.6, -0.8], [0.6, 0, 0, 0.8], [0.0, -0.6, 0.8, 0.0], [0.0, 0.0, -1.0, 0.0],
                  [-1.0, 0, 0, 0], [0.0, 0.6, -0.8, 0]])
    expected = np.array([[0.0, 0, -0.6, 0.8], [0.6, 0, 0, 0.8], [0.0, 0.6, -0.8, 0.0], [0.0, 0.0, 1.0, 0.0],
                         [1.0, 0, 0, 0], [0.0, 0.6, -0.8, 0]])
    r = R.from_quat(q)
    np.testing.assert_array_equal(r.as_quat(canonical=True), expected)
    np.testing.assert_array_equal(r.as_quat(True), expected)
    np.testing.assert_array_equal(r.as_quat(), q)  # the stored sign otherwise
    np.testing.assert_array_equal(r[0].as_quat(canonical=True), expected[0])
    np.testing.assert_array_equal(r.as_quat(canonical=True, scalar_first=True), np.roll(expected, 1, axis=1))


def test_power():
    r = R.from_quat(random_quats(30, seed=22))
    assert same_rotation_quat((r ** 2).as_quat(), (r * r).as_quat(), 2e-15)
    assert same_rotation_quat((r ** 3).as_quat(), (r * r * r).as_quat(), 3e-15)
    assert same_rotation_quat((r ** 0.5 * r ** 0.5).as_quat(), r.as_quat(), 2e-15)
    assert same_rotation_quat((r ** -2).as_quat(), (r.inv() * r.inv()).as_quat(), 2e-15)
    np.testing.assert_array_equal((r ** -1).as_quat(), r.inv().as_quat())
    np.testing.assert_array_equal((r ** 1).as_quat(), r.as_quat())
    np.testing.assert_array_equal((r ** 0).as_quat(), np.tile([0.0, 0, 0, 1], (30, 1)))
    # A quarter turn about z to the power 0.5: the eighth turn; 240 degrees -> principal root of -120.
    quarter = R.from_rotvec([0, 0, np.pi / 2])
    np.testing.assert_allclose((quarter ** 0.5).as_rotvec(), [0, 0, np.pi / 4], rtol=0, atol=1e-16)
    big = R.from_rotvec(np.deg2rad([0, 0, 240]))
    np.testing.assert_allclose((big ** 0.5).as_rotvec(degrees=True), [0, 0, -60], rtol=0, atol=1e-13)
    assert (quarter ** 2).single and not (r ** 2).single and (quarter ** 0).single
    with pytest.raises(NotImplementedError):
        pow(quarter, 2, 5)


def test_approx_equal():
    r = R.from_quat(random_quats(10, seed=23))
    near = r * R.from_rotvec([0, 5e-9, 0])
    far = r * R.from_rotvec([0, 5e-8, 0])
    assert r.approx_equal(near).tolist() == [True] * 10
    assert r.approx_equal(far).tolist() == [False] * 10
    assert r.approx_equal(far, atol=1e-7).tolist() == [True] * 10
    assert r.approx_equal(far, atol=1e-5, degrees=True).tolist() == [True] * 10  # 5e-8 rad < 1.7e-7 rad
    assert r.approx_equal(far, atol=1e-6, degrees=True).tolist() == [False] * 10
    assert r[0].approx_equal(near[0]) is True and r[0].approx_equal(far[0]) is False
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        assert r[0].approx_equal(near[0], degrees=True) is True
    assert any("atol must be set" in str(x.message) for x in w)


def axes_of(seq):
    """The coordinate axes of an Euler sequence, one per row, and its order for Davenport."""
    return np.eye(3)[["xyz".index(c) for c in seq.lower()]], ("i" if seq.isupper() else "e")


@pytest.mark.parametrize("seq", ["ZYX", "xyz", "ZXZ", "yxy", "XZY", "zyz"])
def test_davenport_about_coordinate_axes_is_euler(seq):
    """CONVENTIONS §5: Davenport angles about coordinate axes are the Euler angles of §2."""
    axes, order = axes_of(seq)
    angles = np.random.default_rng(24).uniform(-3, 3, size=(50, 3))
    ours = R.from_davenport(axes, order, angles)
    assert same_rotation_quat(ours.as_quat(), R.from_euler(seq, angles).as_quat(), 1e-15)
    r = R.from_quat(random_quats(50, seed=25))
    np.testing.assert_allclose(r.as_davenport(axes, order), r.as_euler(seq), rtol=0, atol=4e-15)
    np.testing.assert_allclose(r[3].as_davenport(axes, order, degrees=True), r[3].as_euler(seq, degrees=True),
                               rtol=0, atol=1e-12)
    assert R.from_davenport(axes, order, angles[0]).single


@pytest.mark.parametrize("order", ["i", "e", "intrinsic", "extrinsic"])
def test_davenport_about_general_axes(order):
    """Axes z, x and (0, sin λ, cos λ) (λ = 0.6: n3 is neither n1 nor perpendicular to it): the
    rotation is the product of the three axis rotations (intrinsic n1, n2, n3 left to right;
    extrinsic in reverse), and as_davenport returns angles that reproduce it."""
    lam = 0.6
    axes = np.array([[0.0, 0, 1], [1.0, 0, 0], [0.0, np.sin(lam), np.cos(lam)]])
    angles = np.random.default_rng(26).uniform(-3, 3, size=(40, 3))
    r = R.from_davenport(axes, order, angles)
    parts = [R.from_rotvec(angles[:, [k]] * axes[k]) for k in range(3)]
    expected = parts[0] * parts[1] * parts[2] if order[0] == "i" else parts[2] * parts[1] * parts[0]
    assert same_rotation_quat(r.as_quat(), expected.as_quat(), 2e-15)
    back = r.as_davenport(axes, order)
    again = R.from_davenport(axes, order, back)
    assert np.all((again * r.inv()).magnitude() < 2e-14)
    # One and two axes: the missing rotations are the identity.
    one = R.from_davenport(axes[0], order, angles[:, 0])
    assert same_rotation_quat(one.as_quat(), parts[0].as_quat(), 3e-16)
    two = R.from_davenport(axes[:2], order, angles[:, :2])
    exp2 = parts[0] * parts[1] if order[0] == "i" else parts[1] * parts[0]
    assert same_rotation_quat(two.as_quat(), exp2.as_quat(), 2e-15)


def test_davenport_gimbal_lock_and_refusals():
    axes, order = axes_of("ZYX")
    locked = R.from_euler("ZYX", [0.4, np.pi / 2, 0.1])
    with pytest.warns(UserWarning, match="Gimbal lock"):
        a = locked.as_davenport(axes, order)
    assert a[2] == 0 and (R.from_davenport(axes, order, a) * locked.inv()).magnitude() < 1e-15
    with pytest.raises(ValueError, match="perpendicular"):
        R.from_davenport([[0, 0, 1], [0, 0.6, 0.8], [1, 0, 0]], "i", [1, 2, 3])
    with pytest.raises(ValueError, match="order"):
        R.from_davenport(axes, "x", [1, 2, 3])
    with pytest.raises(ValueError):
        R.from_davenport([[0, 0, 2], [1, 0, 0], [0, 1, 0]], "i", [1, 2, 3])  # not unit: normalize first
    with pytest.raises(rotkit.NonFiniteInput):
        R.from_davenport(axes, order, [1, np.nan, 3])
    with pytest.raises(ValueError):
        locked.as_davenport(axes[:2], order)


def test_native_davenport():
    """rotkit.native's Davenport functions: scalar-first by default, flags and policies."""
    axes, _ = axes_of("ZYX")
    angles = np.array([[0.1, 0.2, 0.3], [0.4, np.pi / 2, 0.1]])
    q = rotkit.native.davenport_to_quat(axes, angles)
    np.testing.assert_array_equal(q.out[:, [1, 2, 3, 0]], R.from_davenport(axes, "i", angles).as_quat())
    res = rotkit.native.quat_to_davenport(q.out, axes)
    assert res.gimbal_lock.tolist() == [False, True] and res.locked == 1
    assert res.out[1, 0] == 0  # zero_first at the lock
    np.testing.assert_allclose(res.out[0], angles[0], rtol=0, atol=1e-15)
    third = rotkit.native.quat_to_davenport(q.out, axes, policy="zero_third")
    assert third.out[1, 2] == 0
    bad = rotkit.native.davenport_to_quat(axes, [[np.nan, 0, 0]])
    assert bad.invalid == 1 and np.isnan(bad.out).all()
