// libFuzzer target: Euler angles from arbitrary input, both directions
// (euler_to_quaternion / euler_to_rotation_matrix / euler_from_quaternion /
// euler_from_rotation_matrix, all 24 sequences, both gimbal-lock policies; CONVENTIONS §2).
//
// Input: a mode byte, a sequence byte, a policy byte, then raw doubles.
//  mode 0: a quaternion from four arbitrary bit patterns: from_wxyz (checked) if it accepts,
//          else from_wxyz_normalized (the repair), else the identity.
//  mode 1: three arbitrary angles (NaN, Inf, 1e300, subnormal ...) for the sequence.
//  mode 2: angles at a distance 2^-k (k in 0..1023) from gimbal lock.
//  mode 3: a matrix: nine arbitrary doubles, through the checked constructor or nearest().
// Invariants:
//  - forward (mode 1, 2): non-finite angles throw non_finite_input; finite ones (however
//    large) give a unit quaternion and a rotation matrix equal, within 16 eps, to an
//    independent long double product of axis quaternions (exact argument reduction);
//  - backward: angles finite and in the canonical ranges; euler_to_* of the returned angles
//    and of the alternate solution reproduces the rotation within 16 eps (chordal) or
//    32 eps (Frobenius); at gimbal lock the policy's angle is exactly 0; away from the lock
//    the quaternion and matrix extractions agree within their conditioning.
#include "fuzz_common.hpp"

using fuzz::eps;
using fuzz::ld;

namespace {

ld wrapped_diff(double a, double b) {
  const ld two_pi = 2 * 3.141592653589793238462643383279502884L;
  ld d = std::fmod(static_cast<ld>(a) - b, two_pi);
  if (d > two_pi / 2) d -= two_pi;
  if (d < -two_pi / 2) d += two_pi;
  return std::fabs(d);
}

void check_solution(const rotkit::EulerSolution<double>& s, const rotkit::EulerSequence& seq,
                    rotkit::GimbalLockPolicy policy, const char* who) {
  for (const auto* v : {&s.angles, &s.alternate})
    for (int n = 0; n < 3; ++n) fuzz::require(std::isfinite((*v)[n]), who, "non-finite Euler angle");
  fuzz::require(fuzz::in_outer_range(s.angles[0]) && fuzz::in_outer_range(s.angles[2]), who,
                "outer angle outside (−π, π]: " + fuzz::num(s.angles[0]) + ", " + fuzz::num(s.angles[2]));
  fuzz::require(fuzz::in_middle_range(seq, s.angles[1]), who, "middle angle outside its range: " + fuzz::num(s.angles[1]));
  fuzz::require(fuzz::in_outer_range(s.alternate[0]) && fuzz::in_outer_range(s.alternate[2]), who,
                "alternate outer angle outside (−π, π]");
  if (s.gimbal_lock) {
    const int zeroed = policy == rotkit::GimbalLockPolicy::zero_first ? 0 : 2;
    fuzz::require(s.angles[zeroed] == 0, who, "gimbal lock: the policy's angle is not 0");
  }
}

void check_backward(const rotkit::UnitQuaterniond& q, const rotkit::RotationMatrixd& R,
                    const rotkit::EulerSequence& seq, rotkit::GimbalLockPolicy policy) {
  const std::string ctx = seq.to_string() + " q = " + fuzz::show(q);
  const auto sq = rotkit::euler_from_quaternion(q, seq, policy);
  check_solution(sq, seq, policy, "euler_from_quaternion");
  fuzz::require(fuzz::qdist(rotkit::euler_to_quaternion(seq, sq.angles), q) <= 16 * eps,
                "euler_from_quaternion: angles do not reproduce q", ctx);
  fuzz::require(fuzz::qdist(rotkit::euler_to_quaternion(seq, sq.alternate), q) <= 16 * eps,
                "euler_from_quaternion: the alternate does not reproduce q", ctx);

  const auto sm = rotkit::euler_from_rotation_matrix(R, seq, policy);
  check_solution(sm, seq, policy, "euler_from_rotation_matrix");
  const ld tolR = 32 * eps + 2 * fuzz::orthonormality_defect(R.matrix());  // R itself may be off by its defect
  fuzz::require(fuzz::mdist(rotkit::euler_to_rotation_matrix(seq, sm.angles).matrix(), R.matrix()) <= tolR,
                "euler_from_rotation_matrix: angles do not reproduce R", ctx + " R = " + fuzz::show(R.matrix()));
  fuzz::require(fuzz::mdist(rotkit::euler_to_rotation_matrix(seq, sm.alternate).matrix(), R.matrix()) <= tolR,
                "euler_from_rotation_matrix: the alternate does not reproduce R", ctx);

  // Away from the lock the two extractions must agree (angle error ~ eps / sin d).
  const double d = rotkit::euler_lock_distance(seq, sq.angles);
  if (!sq.gimbal_lock && !sm.gimbal_lock && d > 1e-6) {
    const ld tol = 64 * eps / std::sin(d);
    for (int n = 0; n < 3; ++n)
      fuzz::require(wrapped_diff(sq.angles[n], sm.angles[n]) <= tol,
                    "quaternion and matrix extractions disagree", ctx + " angle " + std::to_string(n));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::Reader in(data, size);
  const int mode = in.byte() % 4;
  const rotkit::EulerSequence seq = fuzz::sequence_of(in.byte());
  const auto policy = in.byte() % 2 ? rotkit::GimbalLockPolicy::zero_third : rotkit::GimbalLockPolicy::zero_first;

  rotkit::UnitQuaterniond q;
  rotkit::RotationMatrixd R;
  if (mode == 0) {
    const double w = in.raw_double(), x = in.raw_double(), y = in.raw_double(), z = in.raw_double();
    if (!fuzz::attempt([&] { q = rotkit::UnitQuaterniond::from_wxyz(w, x, y, z); }))
      fuzz::attempt([&] { q = rotkit::UnitQuaterniond::from_wxyz_normalized(w, x, y, z); });
    fuzz::check_unit(q, "accepted or repaired quaternion");
    R = q.to_rotation_matrix();
    fuzz::check_rotation(R, "UnitQuaternion::to_rotation_matrix", 128 * eps);
  } else if (mode == 1 || mode == 2) {
    Eigen::Vector3d a;
    if (mode == 1) {
      a = in.raw_vec3();
    } else {
      const double p = rotkit::pi<double>();
      const double lock = seq.is_proper_euler() ? (in.byte() % 2 ? p : 0.0) : (in.byte() % 2 ? p / 2 : -p / 2);
      const uint8_t lo = in.byte(), hi = in.byte();  // in this order (operands are unsequenced)
      const int k = (lo | (hi << 8)) % 1024;
      const double n0 = in.unit_noise(), n1 = in.unit_noise(), n2 = in.unit_noise();
      a = Eigen::Vector3d(p * n0, lock + std::ldexp(n1, -k), p * n2);
    }
    const bool fin = std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]);
    try {
      q = rotkit::euler_to_quaternion(seq, a);
      R = rotkit::euler_to_rotation_matrix(seq, a);
      fuzz::require(fin, "euler_to_* accepted a non-finite angle");
    } catch (const rotkit::non_finite_input&) {
      fuzz::require(!fin, "euler_to_* refused finite angles");
      return 0;
    } catch (...) {
      fuzz::check_documented_exception();
      fuzz::fail("euler_to_* threw something other than non_finite_input");
    }
    const auto ref = fuzz::euler_reference(seq, a);
    const std::string ctx = seq.to_string() + " angles " + fuzz::num(a[0]) + ", " + fuzz::num(a[1]) + ", " + fuzz::num(a[2]);
    fuzz::check_unit(q, "euler_to_quaternion");
    fuzz::check_rotation(R, "euler_to_rotation_matrix");
    fuzz::require(fuzz::qdist(q, ref) <= 16 * eps, "euler_to_quaternion differs from the reference", ctx);
    fuzz::require(fuzz::mdist(R.matrix(), fuzz::matrix_of(ref)) <= 32 * eps,
                  "euler_to_rotation_matrix differs from the reference", ctx);
  } else {
    const Eigen::Matrix3d M = in.raw_mat3();
    if (!fuzz::attempt([&] { R = rotkit::RotationMatrixd(M); })) fuzz::attempt([&] { R = rotkit::RotationMatrixd::nearest(M); });
    fuzz::check_rotation(R, "checked or projected matrix");
    q = rotkit::UnitQuaterniond::from_rotation_matrix(R);
    fuzz::check_unit(q, "from_rotation_matrix", 8 * eps);
    fuzz::require(fuzz::mdist(q.to_rotation_matrix().matrix(), R.matrix()) <= 32 * eps + 2 * fuzz::orthonormality_defect(R.matrix()),
                  "from_rotation_matrix: q does not reproduce R", fuzz::show(R.matrix()));
  }
  check_backward(q, R, seq, policy);
  return 0;
}
