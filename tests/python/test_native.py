"""rotkit.native: rotkit's own API beside scipy's (gimbal-lock policies, flags and alternate
solutions, Euler rates, nearest_rotation, raw batch functions with per-element status)."""
import numpy as np
import pytest

import rotkit
from conftest import SEQUENCES, SRotation, random_quats

N = rotkit.native


def quat_wxyz(xyzw):
    return np.ascontiguousarray(np.roll(xyzw, 1, axis=-1))


def test_zyx_lock_closed_form_both_policies():
    # CONVENTIONS §2: ZYX at θ = +90°: zero_first gives ψ = 0, φ = atan2(r12, r22); zero_third
    # (scipy's) gives φ = 0 and ψ absorbs. R = Rz(0.3) Ry(π/2) Rx(0.2).
    Rm = SRotation.from_euler("ZYX", [0.3, np.pi / 2, 0.2]).as_matrix()
    sf = N.euler_solutions(Rm[None], "ZYX", input="matrix", policy="zero_first")
    st = N.euler_solutions(Rm[None], "ZYX", input="matrix", policy="zero_third")
    assert sf.gimbal_lock[0] and st.gimbal_lock[0]
    np.testing.assert_allclose(sf.angles[0], [0, np.pi / 2, np.arctan2(Rm[0, 1], Rm[1, 1])], atol=1e-15)
    np.testing.assert_allclose(sf.angles[0], [0, np.pi / 2, -0.1], atol=1e-15)
    np.testing.assert_allclose(st.angles[0], [0.1, np.pi / 2, 0], atol=1e-15)
    # at the lock the alternate is the other policy's solution
    np.testing.assert_allclose(sf.alternate[0], st.angles[0], atol=1e-15)
    np.testing.assert_allclose(st.alternate[0], sf.angles[0], atol=1e-15)


@pytest.mark.parametrize("seq", SEQUENCES)
def test_raw_quat_to_euler_policies_and_alternate(seq):
    qx = random_quats(64, seed=5)
    qx /= np.linalg.norm(qx, axis=1)[:, None]
    qw = quat_wxyz(qx)
    res = N.quat_to_euler(qw, seq)
    assert res.invalid == 0 and res.locked == 0 and not res.gimbal_lock.any()
    np.testing.assert_allclose(res.out, rotkit.Rotation.from_quat(qx).as_euler(seq), atol=0)
    sol = N.euler_solutions(qx, seq, input="xyzw")
    np.testing.assert_allclose(sol.angles, res.out, atol=1e-15)
    # both solutions are the same rotation (compare rotations, not angles)
    a = SRotation.from_euler(seq, sol.angles).as_matrix()
    b = SRotation.from_euler(seq, sol.alternate).as_matrix()
    np.testing.assert_allclose(a, b, atol=5e-15)
    # the alternate's middle angle is outside the canonical range
    mid = sol.alternate[:, 1]
    if seq[0].lower() == seq[2].lower():
        assert np.all(mid <= 0)
    else:
        assert np.all(np.abs(mid) >= np.pi / 2)


def test_lock_flags_count_and_status():
    q = SRotation.from_euler("xyz", [[0.1, np.pi / 2, 0.3], [0.1, 0.2, 0.3], [0.4, -np.pi / 2, 0.1]]).as_quat()
    res = N.quat_to_euler(q, "xyz", order="xyzw", policy="zero_third")
    assert res.locked == 2 and list(res.gimbal_lock) == [True, False, True]
    assert list(res.status) == [0, 0, 0] and res.first_invalid == -1
    assert res.out[0, 2] == 0 and res.out[2, 2] == 0


def test_raw_functions_match_the_rotation_layer():
    r = rotkit.Rotation.from_quat(random_quats(30, seed=9))
    qx = r.as_quat()
    qw = quat_wxyz(qx)
    np.testing.assert_array_equal(N.quat_to_matrix(qw).out, r.as_matrix())
    np.testing.assert_array_equal(N.quat_to_matrix(qx, order="xyzw").out, r.as_matrix())
    np.testing.assert_array_equal(N.quat_to_rotvec(qw).out, r.as_rotvec())
    m = N.matrix_to_quat(r.as_matrix())
    assert np.all(m.out[:, 0] >= 0)  # canonical, scalar first
    np.testing.assert_allclose(N.matrix_to_rotvec(r.as_matrix()).out, r.as_rotvec(), atol=2e-15)
    v = np.random.default_rng(1).normal(size=(30, 3))
    np.testing.assert_allclose(N.rotate(qw, v).out, r.apply(v), atol=0)
    np.testing.assert_allclose(N.rotvec_to_matrix(r.as_rotvec()).out, r.as_matrix(), atol=2e-15)
    np.testing.assert_allclose(N.multiply(qw, qw).out, quat_wxyz((r * r).as_quat()), atol=0)
    e = r.as_euler("ZXZ")
    np.testing.assert_allclose(N.euler_to_matrix("ZXZ", e).out, r.as_matrix(), atol=2e-15)
    sl = N.slerp(qw, qw[::-1].copy(), 0.25).out
    sl2 = N.slerp(qw, qw[::-1].copy(), np.full(30, 0.25)).out
    np.testing.assert_allclose(sl, sl2, atol=2e-16)


def test_threads_do_not_change_results():
    q = random_quats(40000, seed=2)
    a = N.quat_to_euler(q, "ZYX", normalize=True).out
    rotkit.set_threads(0)
    try:
        b = N.quat_to_euler(q, "ZYX", normalize=True).out
    finally:
        rotkit.set_threads(1)
    np.testing.assert_array_equal(a, b)
    with pytest.raises(ValueError):
        rotkit.set_threads(-1)


def test_simd_level():
    assert N.simd_level() in ("avx512", "avx2", "sse2", "scalar")


def test_nearest_rotation_is_the_polar_factor():
    rng = np.random.default_rng(4)
    M = rng.normal(size=(20, 3, 3))
    M[np.linalg.det(M) < 0] *= -1
    Rn = N.nearest_rotation(M)
    U, _, Vt = np.linalg.svd(M)
    np.testing.assert_allclose(Rn, U @ Vt, atol=5e-15)
    res = N.nearest_rotation(np.array([np.eye(3), np.zeros((3, 3))]), return_status=True)
    assert list(res.status) == [0, 7] and np.isnan(res.out[1]).all()
    with pytest.raises(rotkit.NotARotation, match=r"M\[1\]"):
        N.nearest_rotation(np.array([np.eye(3), np.zeros((3, 3))]))


def test_euler_rates_zyx_closed_form():
    # CONVENTIONS §3, intrinsic ZYX (ψ, θ, φ): ωx = φ̇ − ψ̇ sin θ, ωy = ψ̇ cos θ sin φ + θ̇ cos φ,
    # ωz = ψ̇ cos θ cos φ − θ̇ sin φ (body frame).
    psi, th, ph = 0.3, -0.7, 1.1
    dpsi, dth, dph = 0.5, -0.2, 0.9
    w = N.angular_velocity_from_euler_rates("ZYX", [psi, th, ph], [dpsi, dth, dph], frame="body")
    expect = [dph - dpsi * np.sin(th), dpsi * np.cos(th) * np.sin(ph) + dth * np.cos(ph),
              dpsi * np.cos(th) * np.cos(ph) - dth * np.sin(ph)]
    np.testing.assert_allclose(w, expect, atol=1e-15)
    back = N.euler_rates_from_angular_velocity("ZYX", [psi, th, ph], w)
    np.testing.assert_allclose(back, [dpsi, dth, dph], atol=1e-14)


@pytest.mark.parametrize("seq", ["xyz", "ZXZ", "yxy", "XZY"])
@pytest.mark.parametrize("frame", ["body", "fixed"])
def test_euler_rates_finite_differences(seq, frame):
    # w from the rotation itself: Ṙ = R S(w_B) = S(w_A) R, by central differences (CONVENTIONS §3).
    rng = np.random.default_rng(6)
    a = rng.uniform(0.3, 1.2, size=(5, 3))
    rates = rng.normal(size=(5, 3))
    h = 1e-6
    Rp = SRotation.from_euler(seq, a + h * rates).as_matrix()
    Rm = SRotation.from_euler(seq, a - h * rates).as_matrix()
    R0 = SRotation.from_euler(seq, a).as_matrix()
    Rdot = (Rp - Rm) / (2 * h)
    S = np.transpose(R0, (0, 2, 1)) @ Rdot if frame == "body" else Rdot @ np.transpose(R0, (0, 2, 1))
    w_fd = np.stack([S[:, 2, 1], S[:, 0, 2], S[:, 1, 0]], axis=1)
    w = N.angular_velocity_from_euler_rates(seq, a, rates, frame=frame)
    np.testing.assert_allclose(w, w_fd, atol=1e-8)


def test_euler_rates_singular_at_lock():
    a = np.array([[0.1, np.pi / 2, 0.2], [0.1, 0.2, 0.3]])
    w = np.ones((2, 3))
    with pytest.raises(rotkit.SingularConfiguration, match="gimbal lock|singular"):
        N.euler_rates_from_angular_velocity("ZYX", a, w)
    res = N.euler_rates_from_angular_velocity("ZYX", a, w, return_status=True)
    assert res.invalid == 1 and res.first_invalid == 0 and np.isnan(res.out[0]).all()
    assert N.STATUS_NAMES[res.status[0]] == "singular" and res.status[1] == 0
    assert np.isfinite(res.out[1]).all()


def test_normalize_is_the_scalar_apis():
    # The fast path (no scaling in range) and the scaled kernel give UnitQuaternion::normalized's
    # result; compare against the batch engine's normalize option, which runs the same kernel.
    q = np.concatenate([random_quats(500, seed=8), [[1e-200, 3e-200, 0, 1e-200], [1e200, 0, -2e200, 1e199],
                                                   [5e-324, 0, 0, 0]]])
    u = N.normalize_quat(q)
    assert u.invalid == 0
    ref = N.quat_to_matrix(q, order="xyzw", normalize=True).out
    np.testing.assert_array_equal(N.quat_to_matrix(u.out, order="xyzw").out, ref)
    np.testing.assert_array_equal(u.out[-1], [1, 0, 0, 0])


def test_mean_report_and_random_stream():
    q = N.random_quaternions(50, 7)
    assert q.shape == (50, 4) and np.all(q[:, 0] >= 0)
    np.testing.assert_array_equal(N.random_quaternions(50, 7, order="xyzw"), np.roll(q, -1, axis=1))
    m = N.mean(q)
    ref = rotkit.Rotation.from_quat(np.roll(q, -1, axis=1)).mean().as_quat()
    np.testing.assert_array_equal(np.roll(m.q_mean, -1), ref)
    assert m.unique and 0 < m.relative_gap <= 1
    # two rotations π apart with equal weights: every unit vector of a plane is a mean
    two = np.array([[1.0, 0, 0, 0], [0, 1.0, 0, 0]])
    assert not N.mean(two).unique
