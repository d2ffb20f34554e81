// rotkit accuracy report: the extended-precision reference (binary128: tests/binary128.hpp).
//
// Everything here is written from the textbook formulas of docs/CONVENTIONS.md and shares no
// code with rotkit: the reference must not reuse the code under test. binary128 carries a
// 113-bit significand (eps = 1.9e-34), so its own rounding is ~10^18 times below the double
// errors being measured; near the gimbal lock the outer angles lose 1/d of that, still far
// below the targets for every d >= 1e-16 used here.
#pragma once

#include "binary128.hpp"

#include <array>
#include <cstdint>

namespace rotkit_accuracy {

using quad = binary128;

using Q3 = std::array<quad, 3>;
using Q4 = std::array<quad, 4>;       // (w, x, y, z)
using QM = std::array<quad, 9>;       // row-major 3x3

inline quad qabs(quad x) { return x < 0 ? -x : x; }
inline quad qpi() {
  static const quad p = strtoflt128("3.14159265358979323846264338327950288419716939937510", nullptr);
  return p;
}

/// a − b wrapped to (−π, π] (angles compared modulo 2π).
inline quad angle_diff(quad a, quad b) {
  quad d = fmodq(a - b, 2 * qpi());
  if (d > qpi()) d -= 2 * qpi();
  if (d <= -qpi()) d += 2 * qpi();
  return d;
}

inline QM mat_mul(const QM& A, const QM& B) {
  QM C{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      quad s = 0;
      for (int k = 0; k < 3; ++k) s += A[3 * i + k] * B[3 * k + j];
      C[3 * i + j] = s;
    }
  return C;
}
inline QM mat_tmul(const QM& A, const QM& B) {  // Aᵀ B
  QM C{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      quad s = 0;
      for (int k = 0; k < 3; ++k) s += A[3 * k + i] * B[3 * k + j];
      C[3 * i + j] = s;
    }
  return C;
}
inline QM identity() { return QM{1, 0, 0, 0, 1, 0, 0, 0, 1}; }

/// Angle (rad, [0, π]) of the rotation part of M = Aᵀ B: atan2(|vee(M − Mᵀ)|/2, (tr M − 1)/2).
/// For a B that is not exactly orthogonal this measures its rotational deviation from A
/// (first order: the skew part), while orthonormality is reported separately.
inline quad rotation_angle_between(const QM& A, const QM& B) {
  const QM M = mat_tmul(A, B);
  const quad sx = M[7] - M[5], sy = M[2] - M[6], sz = M[3] - M[1];
  const quad s = sqrtq(sx * sx + sy * sy + sz * sz) / 2;
  const quad c = (M[0] + M[4] + M[8] - 1) / 2;
  return atan2q(s, c);
}

/// max |MᵀM − I| over the nine entries.
inline quad orthonormality_defect(const QM& M) {
  const QM P = mat_tmul(M, M);
  quad m = 0;
  for (int i = 0; i < 9; ++i) {
    const quad d = qabs(P[i] - ((i % 4 == 0) ? 1 : 0));
    if (d > m) m = d;
  }
  return m;
}

inline quad norm4(const Q4& q) { return sqrtq(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]); }
inline quad norm3(const Q3& v) { return sqrtq(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

/// Hamilton product (CONVENTIONS §4).
inline Q4 qmul(const Q4& a, const Q4& b) {
  return Q4{a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
            a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
            a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
            a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}
inline Q4 qconj(const Q4& q) { return Q4{q[0], -q[1], -q[2], -q[3]}; }

/// R(q/|q|) for any non-zero q: the rotation the quaternion's bits represent.
inline QM quat_matrix(Q4 q) {
  const quad n = norm4(q);
  for (auto& c : q) c /= n;
  const quad w = q[0], x = q[1], y = q[2], z = q[3];
  return QM{w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y),
            2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x),
            2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z};
}

/// Rodrigues: exp(S(r)) = I + (sin θ/θ) S(r) + ((1 − cos θ)/θ²) S(r)², θ = |r| (any length).
inline QM rotvec_matrix(const Q3& r) {
  const quad th = norm3(r);
  if (th == 0) return identity();
  const quad a = sinq(th) / th;
  const quad sh = sinq(th / 2) / th;
  const quad b = 2 * sh * sh;  // (1 − cos θ)/θ², free of cancellation
  const QM S{0, -r[2], r[1], r[2], 0, -r[0], -r[1], r[0], 0};
  const QM S2 = mat_mul(S, S);
  QM R = identity();
  for (int i = 0; i < 9; ++i) R[i] += a * S[i] + b * S2[i];
  return R;
}

/// exp of a rotation vector as a unit quaternion (cos(θ/2), sin(θ/2) r/θ).
inline Q4 rotvec_quat(const Q3& r) {
  const quad th = norm3(r);
  if (th == 0) return Q4{1, 0, 0, 0};
  const quad k = sinq(th / 2) / th;
  return Q4{cosq(th / 2), k * r[0], k * r[1], k * r[2]};
}

/// log of a unit quaternion (shorter of q, −q): rotation vector of length in [0, π].
inline Q3 quat_rotvec(Q4 q) {
  const quad n = norm4(q);
  for (auto& c : q) c /= n;
  if (q[0] < 0)
    for (auto& c : q) c = -c;
  const quad s = sqrtq(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (s == 0) return Q3{0, 0, 0};
  const quad k = 2 * atan2q(s, q[0]) / s;
  return Q3{k * q[1], k * q[2], k * q[3]};
}

/// Rotation about one coordinate axis (0 = x, 1 = y, 2 = z), CONVENTIONS §1.
inline QM axis_matrix(int axis, quad t) {
  const quad c = cosq(t), s = sinq(t);
  QM R = identity();
  const int j = (axis + 1) % 3, k = (axis + 2) % 3;
  R[3 * j + j] = c;
  R[3 * k + k] = c;
  R[3 * j + k] = -s;
  R[3 * k + j] = s;
  return R;
}
inline Q4 axis_quat(int axis, quad t) {
  Q4 q{cosq(t / 2), 0, 0, 0};
  q[1 + axis] = sinq(t / 2);
  return q;
}

/// An Euler convention: axes as written (0..2) and intrinsic (upper case) or extrinsic.
struct Convention {
  int a[3];
  bool intrinsic;
  const char* name;
};
extern const Convention k_conventions[24];

/// R of Euler angles, straight from CONVENTIONS §2: intrinsic R_a(α)R_b(β)R_c(γ), extrinsic
/// R_c(γ)R_b(β)R_a(α) (three explicit products, no closed form).
inline QM euler_matrix(const Convention& c, const Q3& ang) {
  const QM A = axis_matrix(c.a[0], ang[0]), B = axis_matrix(c.a[1], ang[1]),
           C = axis_matrix(c.a[2], ang[2]);
  return c.intrinsic ? mat_mul(mat_mul(A, B), C) : mat_mul(mat_mul(C, B), A);
}
inline Q4 euler_quat(const Convention& c, const Q3& ang) {
  const Q4 A = axis_quat(c.a[0], ang[0]), B = axis_quat(c.a[1], ang[1]), C = axis_quat(c.a[2], ang[2]);
  return c.intrinsic ? qmul(qmul(A, B), C) : qmul(qmul(C, B), A);
}

/// Distance of the middle angle from the lock: π/2 − |β| (Tait–Bryan), min(β, π − β) (proper).
inline quad lock_distance(const Convention& c, quad beta) {
  if (c.a[0] == c.a[2]) return beta < qpi() / 2 ? qabs(beta) : qpi() - beta;
  return qpi() / 2 - qabs(beta);
}

/// Canonical Euler angles of a rotation matrix (textbook atan2 formulas on the intrinsic
/// form; an extrinsic a-b-c is intrinsic c-b-a with the angles reversed). Far from the lock
/// only: used as the reference for inputs that had to be rounded.
Q3 euler_angles(const Convention& c, const QM& R);

/// Orthogonal polar factor of a non-singular M (Newton's iteration X ← (X + X⁻ᵀ)/2 with the
/// optimal scaling, run to quad precision): the rotation that a near-rotation matrix
/// represents, and the exact answer of `nearest`.
QM polar_factor(const QM& M);

/// Slerp along the shorter arc, exactly: q0 ⊗ exp(t log(q0* ⊗ ±q1)), all in quad.
Q4 slerp(const Q4& q0, const Q4& q1, quad t);

/// Widening conversions from the double inputs.
template <typename D>
inline QM to_qm(const D* m) {
  QM r;
  for (int i = 0; i < 9; ++i) r[i] = m[i];
  return r;
}
template <typename D>
inline Q4 to_q4(const D* q) {
  return Q4{q[0], q[1], q[2], q[3]};
}
template <typename D>
inline Q3 to_q3(const D* v) {
  return Q3{v[0], v[1], v[2]};
}

/// Self-test of the reference (euler_angles ∘ euler_matrix = id, quaternion and matrix paths
/// agree, polar factor of a rotation is itself): returns the worst discrepancy.
double self_test();

}  // namespace rotkit_accuracy
