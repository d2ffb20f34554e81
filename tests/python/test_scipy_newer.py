"""scipy >= 1.11 additions that rotkit.Rotation also offers (the issue welcomes them; scipy 1.10,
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
