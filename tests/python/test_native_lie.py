"""rotkit.native's SO(3) Lie tools (so3.hpp on arrays): Exp/Log against scipy, the Jacobians
against their closed forms (CONVENTIONS §5) and central differences through scipy, ⊕/⊖ round
trips, broadcasting, and the bad-input contract (NaN, |τ| >= 2π, non-unit quaternions)."""
import numpy as np
import pytest

import rotkit
from conftest import SRotation, same_rotation_quat

N = rotkit.native


def wxyz(xyzw):
    return np.roll(xyzw, 1, axis=-1)


def hat(v):
    x, y, z = v
    return np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])


def closed_form_right_jacobian(tau):
    # CONVENTIONS §5: J_r(τ) = I − (1 − cos θ)/θ² S + (θ − sin θ)/θ³ S² (θ >= 0.1 here: no cancellation).
    t = np.linalg.norm(tau)
    S = hat(tau)
    return np.eye(3) - (1 - np.cos(t)) / t**2 * S + (t - np.sin(t)) / t**3 * S @ S


@pytest.fixture(scope="module")
def taus():
    rng = np.random.default_rng(51)
    v = rng.normal(size=(200, 3))
    v /= np.linalg.norm(v, axis=1)[:, None]
    return v * rng.uniform(0.1, 3.0, size=(200, 1))


def test_exp_and_log_match_scipy(taus):
    q = N.so3_exp(taus)
    ref = wxyz(SRotation.from_rotvec(taus).as_quat())
    ref *= np.sign(ref[:, :1])  # canonical, w >= 0
    np.testing.assert_allclose(q, ref, rtol=0, atol=4e-16)
    np.testing.assert_allclose(N.so3_log(q), taus, rtol=0, atol=2e-15)
    # single element: single shapes
    assert N.so3_exp(taus[0]).shape == (4,)
    assert N.so3_log(q[0]).shape == (3,)
    np.testing.assert_allclose(N.so3_exp(taus[:3], order="xyzw"), np.roll(q[:3], -1, axis=1), rtol=0, atol=0)


def test_jacobians_closed_forms_and_inverses(taus):
    Jr, Jl = N.right_jacobian(taus), N.left_jacobian(taus)
    Jri, Jli = N.right_jacobian_inverse(taus), N.left_jacobian_inverse(taus)
    assert Jr.shape == (200, 3, 3)
    for i in range(0, 200, 7):
        np.testing.assert_allclose(Jr[i], closed_form_right_jacobian(taus[i]), rtol=0, atol=1e-14)
        np.testing.assert_allclose(Jl[i], closed_form_right_jacobian(-taus[i]), rtol=0, atol=1e-14)  # J_l(τ) = J_r(−τ)
    eye = np.broadcast_to(np.eye(3), Jr.shape)
    np.testing.assert_allclose(Jri @ Jr, eye, rtol=0, atol=2e-14)
    np.testing.assert_allclose(Jli @ Jl, eye, rtol=0, atol=2e-14)
    # J_r(0) = I exactly, from the series branch
    np.testing.assert_array_equal(N.right_jacobian(np.zeros(3)), np.eye(3))


def test_right_jacobian_against_central_differences(taus):
    # Exp(τ + δ) ≈ Exp(τ) Exp(J_r δ): column k of J_r is d/dh Log(Exp(τ)⁻¹ Exp(τ + h e_k)) at 0,
    # evaluated through scipy (independent of rotkit); h = 1e-6: truncation and rounding ~1e-10.
    h = 1e-6
    for tau in taus[:20]:
        base = SRotation.from_rotvec(tau).inv()
        cols = []
        for k in range(3):
            e = np.zeros(3)
            e[k] = h
            plus = (base * SRotation.from_rotvec(tau + e)).as_rotvec()
            minus = (base * SRotation.from_rotvec(tau - e)).as_rotvec()
            cols.append((plus - minus) / (2 * h))
        np.testing.assert_allclose(N.right_jacobian(tau), np.array(cols).T, rtol=0, atol=1e-8)
        _, J = N.so3_exp(tau, return_jacobian=True)
        np.testing.assert_array_equal(J, N.right_jacobian(tau))


def test_plus_minus_round_trip_and_jacobians(taus):
    rng = np.random.default_rng(52)
    q = wxyz(SRotation.random(200, random_state=rng).as_quat())
    small = taus * 0.5  # |τ| < π: ⊖ inverts ⊕
    for plus, minus in ((N.plus_right, N.minus_right), (N.plus_left, N.minus_left)):
        y = plus(q, small)
        np.testing.assert_allclose(minus(y, q), small, rtol=0, atol=4e-15)
    # q ⊕ τ = q Exp(τ) (right), Exp(τ) q (left), against scipy's composition
    sq = SRotation.from_quat(np.roll(q, -1, axis=1))
    right = wxyz((sq * SRotation.from_rotvec(small)).as_quat())
    left = wxyz((SRotation.from_rotvec(small) * sq).as_quat())
    for ours, ref in ((N.plus_right(q, small), right), (N.plus_left(q, small), left)):
        assert same_rotation_quat(ours, ref, tol=1e-15)  # a product: either sign
    # Jacobians: J_out_tau of right plus is J_r(τ); of minus_right, J_tau_Y = J_r(τ)⁻¹
    y, J_q, J_tau = N.plus_right(q, small, return_jacobians=True)
    np.testing.assert_array_equal(J_tau, N.right_jacobian(small))
    np.testing.assert_allclose(J_q, np.swapaxes(N.adjoint(N.so3_exp(small)), 1, 2), rtol=0, atol=1e-15)
    tau, J_Y, J_X = N.minus_right(y, q, return_jacobians=True)
    np.testing.assert_allclose(J_Y, N.right_jacobian_inverse(tau), rtol=0, atol=1e-15)
    np.testing.assert_allclose(J_X, -N.left_jacobian_inverse(tau), rtol=0, atol=1e-15)
    # broadcasting: one q with many τ
    one = N.plus_right(q[0], small)
    np.testing.assert_allclose(one, N.plus_right(np.repeat(q[:1], 200, axis=0), small), rtol=0, atol=0)


def test_bad_input():
    tau = np.array([[0.1, 0.2, 0.3], [np.nan, 0, 0], [7.0, 0, 0]])
    with pytest.raises(rotkit.NonFiniteInput, match=r"^element 1: .*NaN"):
        N.so3_exp(tau)
    res = N.right_jacobian_inverse(tau, return_status=True)
    assert [N.STATUS_NAMES[s] for s in res.status] == ["ok", "non_finite", "singular"]
    assert res.invalid == 2 and res.first_invalid == 1
    assert np.isnan(res.out[1]).all() and np.isnan(res.out[2]).all() and np.isfinite(res.out[0]).all()
    with pytest.raises(rotkit.SingularConfiguration, match=r"^element 0: .*2π"):
        N.right_jacobian_inverse(tau[2])
    # |τ| = 7 is fine for J_r itself
    assert np.isfinite(N.right_jacobian(tau[2])).all()
    # quaternions are checked as everywhere else: a non-unit one is refused unless normalize
    q = np.array([[1.0, 0, 0, 0], [2.0, 0, 0, 0]])
    with pytest.raises(rotkit.InvalidQuaternion, match=r"^q\[1\]: the quaternion is not of unit norm: ‖q‖ = 2,"):
        N.so3_log(q)
    np.testing.assert_array_equal(N.so3_log(q, normalize=True), np.zeros((2, 3)))
    with pytest.raises(rotkit.InvalidInput, match="elements"):
        N.plus_right(np.tile([1.0, 0, 0, 0], (3, 1)), np.zeros((2, 3)))
