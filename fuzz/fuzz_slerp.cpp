// libFuzzer target: spherical linear interpolation and powers of unit quaternions
// (UnitQuaternion::slerp, UnitQuaternion::pow; CONVENTIONS §4).
//
// Input: a mode byte, two quaternions of four arbitrary doubles each (repaired with
// from_wxyz_normalized, or made nearly equal / nearly antipodal on purpose), then t: an
// arbitrary double (mode 0) or k/65535 in [0, 1] (mode 1).
// Invariants:
//  - non-finite t throws non_finite_input, nothing else throws; every result is a unit
//    quaternion (any finite t, however large);
//  - slerp(q0, q1, 0) = q0 and slerp(q0, q1, 1) = q1 as rotations, within 16 eps;
//  - for t in [0, 1] the result lies on the shorter arc: the rotation angles satisfy
//    ∠(q0, s) = t·θ and ∠(s, q1) = (1 − t)·θ, θ = ∠(q0, q1), within 64 eps (angles computed
//    here in long double from chordal distances);
//  - slerp(q, q, t) = q; q.pow(1) = q; q.pow(0) = identity.
#include "fuzz_common.hpp"

using fuzz::eps;
using fuzz::ld;

namespace {

rotkit::UnitQuaterniond some_quaternion(fuzz::Reader& in) {
  const double w = in.raw_double(), x = in.raw_double(), y = in.raw_double(), z = in.raw_double();
  rotkit::UnitQuaterniond q;
  fuzz::attempt([&] { q = rotkit::UnitQuaterniond::from_wxyz_normalized(w, x, y, z); });
  return q;
}

/// Rotation angle between two unit quaternions (q ≡ −q), long double: 4 asin(d/2) for the
/// chordal distance d of the closer representatives.
ld rot_angle(const rotkit::UnitQuaterniond& a, const rotkit::UnitQuaterniond& b) {
  return 4 * std::asin(std::fmin(fuzz::qdist(a, b) / 2, 1.0L));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::Reader in(data, size);
  const int mode = in.byte() % 4;
  const rotkit::UnitQuaterniond q0 = some_quaternion(in);
  rotkit::UnitQuaterniond q1 = some_quaternion(in);
  if (mode >= 2) {
    // Nearly equal (mode 2) or nearly antipodal (mode 3): q1 = ±q0 ⊗ tiny rotation.
    const int k = in.byte() % 128;
    const Eigen::Vector3d r = in.raw_vec3().cwiseMax(-1).cwiseMin(1) * std::ldexp(1.0, -k);
    rotkit::UnitQuaterniond d;
    if (r.allFinite()) d = rotkit::UnitQuaterniond::from_rotation_vector(r);
    q1 = q0 * d;
    if (mode == 3) q1 = rotkit::UnitQuaterniond::make_unchecked(-q1.quaternion());
  }
  double t;
  if (mode == 1) {
    const uint8_t lo = in.byte(), hi = in.byte();  // in this order (operands are unsequenced)
    t = static_cast<double>(static_cast<uint16_t>(lo | (hi << 8))) / 65535.0;
  } else {
    t = in.raw_double();
  }
  const std::string ctx = "q0 " + fuzz::show(q0) + " q1 " + fuzz::show(q1) + " t " + fuzz::num(t);

  rotkit::UnitQuaterniond s, p;
  try {
    s = rotkit::UnitQuaterniond::slerp(q0, q1, t);
    p = q0.pow(t);
    fuzz::require(std::isfinite(t), "slerp/pow accepted a non-finite t", ctx);
  } catch (const rotkit::non_finite_input& e) {
    // Documented: t non-finite, or t times the angle overflows (only possible for |t| > 5e307).
    fuzz::require(!std::isfinite(t) || std::fabs(t) > 5e307, "slerp/pow refused a finite t", ctx + "\n" + e.what());
    if (std::isfinite(t))
      fuzz::require(std::string(e.what()).find("times the rotation vector") != std::string::npos,
                    "overflow message does not explain", e.what());
    return 0;
  } catch (const rotkit::invalid_input& e) {
    // Documented (docs/bad-input.md, slerp / pow): t·θ beyond rotation_vector_length_limit (9.4e21 rad), where its
    // residue modulo 2π cannot be determined; θ <= π, so only for |t| > limit / π.
    fuzz::require(std::fabs(t) > rotkit::detail::rotation_vector_length_limit<double>() / 3.2,
                  "slerp/pow refused a t below the length limit", ctx + "\n" + e.what());
    fuzz::require(std::string(e.what()).find("cannot be determined") != std::string::npos, "too-long message",
                  e.what());
    return 0;
  } catch (...) {
    fuzz::check_documented_exception();
    fuzz::fail("slerp/pow threw something other than non_finite_input or invalid_input", ctx);
  }
  fuzz::check_unit(s, "slerp result", 8 * eps);
  fuzz::check_unit(p, "pow result", 8 * eps);

  fuzz::require(fuzz::qdist(rotkit::UnitQuaterniond::slerp(q0, q1, 0.0), q0) <= 16 * eps, "slerp(t = 0) != q0", ctx);
  fuzz::require(fuzz::qdist(rotkit::UnitQuaterniond::slerp(q0, q1, 1.0), q1) <= 16 * eps, "slerp(t = 1) != q1", ctx);
  // slerp(q, q, t) = q exactly in exact arithmetic; in floating point the residual angle of
  // q* ⊗ q (a few eps) is multiplied by t, so the check is bounded by |t|.
  if (std::fabs(t) <= 1e12)
    fuzz::require(fuzz::qdist(rotkit::UnitQuaterniond::slerp(q0, q0, t), q0) <= 16 * eps * std::fmax(1.0, std::fabs(t)),
                  "slerp(q, q, t) != q", ctx);
  fuzz::require(fuzz::qdist(q0.pow(1.0), q0) <= 16 * eps, "q.pow(1) != q", ctx);
  fuzz::require(fuzz::qdist(q0.pow(0.0), rotkit::UnitQuaterniond()) == 0, "q.pow(0) != identity", ctx);
  if (t >= 0 && t <= 1) {
    const ld theta = rot_angle(q0, q1);
    const ld a0 = rot_angle(q0, s), a1 = rot_angle(s, q1);
    fuzz::require(std::fabs(a0 - t * theta) <= 64 * eps, "slerp: angle from q0 is not t·θ",
                  ctx + " got " + fuzz::num(double(a0)) + " want " + fuzz::num(double(t * theta)));
    fuzz::require(std::fabs(a1 - (1 - t) * theta) <= 64 * eps, "slerp: angle to q1 is not (1 − t)·θ", ctx);
  }
  return 0;
}
