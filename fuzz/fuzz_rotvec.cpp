// libFuzzer target: rotation vectors and axis-angle from arbitrary bit patterns
// (from_rotation_vector / to_rotation_vector of UnitQuaternion and RotationMatrix, AxisAngle,
// Rx/Ry/Rz; CONVENTIONS §5, §6).
//
// Input: a mode byte, then raw doubles.
//  mode 0: a rotation vector of three arbitrary doubles (NaN, Inf, 1e300, subnormal ...).
//  mode 1: a quaternion of four arbitrary doubles, repaired with from_wxyz_normalized.
//  mode 2: an axis and an angle (AxisAngle, from_axis_angle, Rx/Ry/Rz with that angle).
//  mode 3: a matrix of nine arbitrary doubles through nearest().
// Invariants:
//  - non-finite input throws non_finite_input (or invalid_quaternion / not_a_rotation for
//    quaternion / matrix input), a non-unit axis throws invalid_input, a rotation vector
//    beyond rotation_vector_length_limit (not along an axis) invalid_input; nothing else throws;
//  - an accepted axis-angle is the rotation by exactly the angle about axis/‖axis‖ (long
//    double cosl/sinl reference, any finite angle); AxisAngle::normalized gives axis/‖axis‖
//    for every non-zero finite axis;
//  - every result is a valid rotation; the quaternion and matrix versions are the same
//    rotation; to_rotation_vector has length <= π, and exp(log(q)) reproduces q within
//    16 eps (chordal); for |r| <= 3 log(exp(r)) reproduces r to 16 eps relative, even for
//    subnormal r; a huge rotation vector is the rotation by |r| mod 2π about r/|r|,
//    compared with a long double reference.
#include "fuzz_common.hpp"

using fuzz::eps;
using fuzz::ld;

namespace {

bool finite3(const Eigen::Vector3d& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

ld norm_ld(const Eigen::Vector3d& v) {
  // Scaled so that neither huge nor subnormal vectors lose anything.
  const ld m = v.cwiseAbs().maxCoeff();
  if (m == 0) return 0;
  const ld a = v[0] / m, b = v[1] / m, c = v[2] / m;
  return m * std::sqrt(a * a + b * b + c * c);
}

/// exp(r) as a long double quaternion (cos(θ/2), sin(θ/2) r/θ) with θ = |r| in long double.
Eigen::Matrix<ld, 4, 1> exp_reference(const Eigen::Vector3d& r) {
  const ld t = norm_ld(r);
  if (t == 0) return {1, 0, 0, 0};
  const ld m = r.cwiseAbs().maxCoeff();
  const ld k = std::sin(t / 2) / (t / m);  // sin(θ/2)/θ · m, then times r/m
  return {std::cos(t / 2), k * (r[0] / m), k * (r[1] / m), k * (r[2] / m)};
}

/// exp(log q) == q and |log q| <= π, for quaternion and matrix versions of one rotation.
void check_log(const rotkit::UnitQuaterniond& q, const rotkit::RotationMatrixd& R, const std::string& ctx) {
  const Eigen::Vector3d rq = q.to_rotation_vector(), rm = R.to_rotation_vector();
  fuzz::require(finite3(rq) && finite3(rm), "to_rotation_vector is not finite", ctx);
  // |r| <= π as computed in double (what a caller sees); the exact length of the double
  // vector may exceed the true π by a fraction of an ulp (measured: 5.6e-18), hence 1 eps.
  const ld pi_ld = 3.141592653589793238462643383279502884L * (1 + eps);
  fuzz::require(norm_ld(rq) <= pi_ld && norm_ld(rm) <= pi_ld,
                "to_rotation_vector longer than π", ctx);
  fuzz::require(fuzz::qdist(rotkit::UnitQuaterniond::from_rotation_vector(rq), q) <= 16 * eps,
                "exp(log q) != q", ctx);
  const ld tolR = 32 * eps + 2 * fuzz::orthonormality_defect(R.matrix());
  fuzz::require(fuzz::mdist(rotkit::RotationMatrixd::from_rotation_vector(rm).matrix(), R.matrix()) <= tolR,
                "exp(log R) != R", ctx + " R = " + fuzz::show(R.matrix()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::Reader in(data, size);
  const int mode = in.byte() % 4;
  if (mode == 0) {
    const Eigen::Vector3d r = in.raw_vec3();
    const std::string ctx = "r = " + fuzz::num(r[0]) + ", " + fuzz::num(r[1]) + ", " + fuzz::num(r[2]);
    rotkit::UnitQuaterniond q;
    rotkit::RotationMatrixd R;
    try {
      q = rotkit::UnitQuaterniond::from_rotation_vector(r);
      R = rotkit::RotationMatrixd::from_rotation_vector(r);
    } catch (const rotkit::non_finite_input& e) {
      // Documented: a NaN/Inf component, or a length that overflows.
      fuzz::require(!finite3(r) || !std::isfinite(static_cast<double>(norm_ld(r))),
                    "from_rotation_vector refused a finite vector", ctx + "\n" + e.what());
      return 0;
    } catch (const rotkit::invalid_input& e) {
      // Documented: too long for its residue modulo 2π to be computed, and not along an axis.
      const int nonzero = (r[0] != 0) + (r[1] != 0) + (r[2] != 0);
      fuzz::require(nonzero >= 2 && norm_ld(r) > rotkit::detail::rotation_vector_length_limit<double>() * (1 - 4 * eps),
                    "from_rotation_vector refused a vector below the length limit", ctx + "\n" + e.what());
      return 0;
    } catch (...) {
      fuzz::check_documented_exception();
      fuzz::fail("from_rotation_vector threw something other than non_finite_input", ctx);
    }
    fuzz::require(finite3(r), "from_rotation_vector accepted a non-finite vector", ctx);
    fuzz::check_unit(q, "UnitQuaternion::from_rotation_vector");
    fuzz::check_rotation(R, "RotationMatrix::from_rotation_vector");
    fuzz::require(fuzz::mdist(q.to_rotation_matrix().matrix(), R.matrix()) <= 32 * eps,
                  "quaternion and matrix exp disagree", ctx);
    const ld t = norm_ld(r);
    // The reference uses θ in long double; rotkit rounds θ = |r| to double first, which
    // moves the rotation by up to ulp(θ)/2 — visible only for large θ.
    const ld theta_rounding = t * eps;
    fuzz::require(fuzz::qdist(q, exp_reference(r)) <= 16 * eps + theta_rounding, "exp(r) differs from the reference", ctx);
    if (t <= 3) {
      const Eigen::Vector3d back = q.to_rotation_vector();
      for (int i = 0; i < 3; ++i)
        fuzz::require(std::fabs(static_cast<ld>(back[i]) - r[i]) <= 16 * eps * t + 1e-323L,
                      "log(exp(r)) != r (relative)", ctx + " back " + fuzz::num(back[i]));
    }
    check_log(q, R, ctx);
  } else if (mode == 1) {
    const double w = in.raw_double(), x = in.raw_double(), y = in.raw_double(), z = in.raw_double();
    rotkit::UnitQuaterniond q;
    if (!fuzz::attempt([&] { q = rotkit::UnitQuaterniond::from_wxyz_normalized(w, x, y, z); })) return 0;
    fuzz::check_unit(q, "from_wxyz_normalized", 4 * eps);
    check_log(q, q.to_rotation_matrix(), "q = " + fuzz::show(q));
  } else if (mode == 2) {
    const Eigen::Vector3d axis = in.raw_vec3();
    const double angle = in.raw_double();
    const bool fin = finite3(axis) && std::isfinite(angle);
    // The library compares its double ‖axis‖ (rounded, within 2 eps of the exact norm) with
    // 128 eps; within 4 eps of that boundary either verdict is right.
    const ld unit_defect = fin ? std::fabs(norm_ld(axis) - 1) : ld(INFINITY);
    const bool unit = unit_defect <= 124 * eps, non_unit = unit_defect > 132 * eps;
    const std::string ctx = "axis " + fuzz::num(axis[0]) + ", " + fuzz::num(axis[1]) + ", " + fuzz::num(axis[2]) +
                            " angle " + fuzz::num(angle);
    try {
      const rotkit::AxisAngled aa(axis, angle);
      const auto q = rotkit::UnitQuaterniond::from_axis_angle(axis, angle);
      const auto R = rotkit::RotationMatrixd::from_axis_angle(axis, angle);
      fuzz::require(fin && !non_unit, "axis-angle accepted a non-unit or non-finite axis", ctx);
      fuzz::check_unit(q, "UnitQuaternion::from_axis_angle");
      fuzz::check_rotation(R, "RotationMatrix::from_axis_angle");
      // An accepted axis is divided by its norm and no product angle·axis is formed, so every
      // path is the rotation by exactly `angle` (any finite value, reduced exactly by cosl/sinl)
      // about axis/‖axis‖ (docs/bad-input.md, "Magnitudes").
      const ld n = norm_ld(axis), h = static_cast<ld>(angle) / 2, sh = std::sin(h);
      const Eigen::Matrix<ld, 4, 1> ref(std::cos(h), sh * (axis[0] / n), sh * (axis[1] / n), sh * (axis[2] / n));
      fuzz::require(fuzz::qdist(q, ref) <= 4 * eps, "from_axis_angle is not the rotation about axis/|axis| by angle", ctx);
      fuzz::require(fuzz::mdist(R.matrix(), fuzz::matrix_of(ref)) <= 8 * eps, "RotationMatrix::from_axis_angle differs", ctx);
      fuzz::require(fuzz::qdist(aa.to_quaternion(), ref) <= 4 * eps, "AxisAngle::to_quaternion differs", ctx);
    } catch (const rotkit::non_finite_input&) {
      fuzz::require(!fin, "axis-angle refused finite input as non-finite", ctx);
    } catch (const rotkit::invalid_input& e) {
      fuzz::require(fin && !unit, "axis-angle refused a unit axis", ctx + "\n" + e.what());
      fuzz::require(std::string(e.what()).find("not a unit vector") != std::string::npos, "axis message", e.what());
    } catch (...) {
      fuzz::check_documented_exception();
      fuzz::fail("axis-angle threw an unexpected exception", ctx);
    }
    // The explicit repair normalizes any non-zero finite axis exactly (subnormal and huge too).
    try {
      const rotkit::AxisAngled aa = rotkit::AxisAngled::normalized(axis, angle);
      fuzz::require(fin && norm_ld(axis) > 0, "AxisAngle::normalized accepted a zero or non-finite axis", ctx);
      const Eigen::Vector3d u = aa.axis();
      const ld n = norm_ld(axis);
      for (int i = 0; i < 3; ++i)
        fuzz::require(std::fabs(u[i] - axis[i] / n) <= 2 * eps, "AxisAngle::normalized is not axis/|axis|", ctx);
    } catch (const rotkit::non_finite_input&) {
      fuzz::require(!fin, "AxisAngle::normalized refused finite input as non-finite", ctx);
    } catch (const rotkit::invalid_input&) {
      fuzz::require(fin && norm_ld(axis) == 0, "AxisAngle::normalized refused a non-zero axis", ctx);
    } catch (...) {
      fuzz::check_documented_exception();
      fuzz::fail("AxisAngle::normalized threw an unexpected exception", ctx);
    }
    // Rx/Ry/Rz accept any finite angle; compare with cosl/sinl (exact argument reduction).
    try {
      for (int ax = 0; ax < 3; ++ax) {
        const auto Rm = ax == 0 ? rotkit::RotationMatrixd::Rx(angle)
                                : ax == 1 ? rotkit::RotationMatrixd::Ry(angle) : rotkit::RotationMatrixd::Rz(angle);
        const auto Rq = ax == 0 ? rotkit::UnitQuaterniond::Rx(angle)
                                : ax == 1 ? rotkit::UnitQuaterniond::Ry(angle) : rotkit::UnitQuaterniond::Rz(angle);
        fuzz::require(std::isfinite(angle), "Rx/Ry/Rz accepted a non-finite angle", ctx);
        Eigen::Matrix<ld, 4, 1> ref(std::cos(static_cast<ld>(angle) / 2), 0, 0, 0);
        ref[1 + ax] = std::sin(static_cast<ld>(angle) / 2);
        fuzz::check_rotation(Rm, "Rx/Ry/Rz matrix");
        fuzz::check_unit(Rq, "Rx/Ry/Rz quaternion");
        fuzz::require(fuzz::qdist(Rq, ref) <= 4 * eps, "Rx/Ry/Rz quaternion differs from cosl/sinl", ctx);
        fuzz::require(fuzz::mdist(Rm.matrix(), fuzz::matrix_of(ref)) <= 8 * eps, "Rx/Ry/Rz matrix differs from cosl/sinl",
                      ctx);
      }
    } catch (const rotkit::non_finite_input&) {
      fuzz::require(!std::isfinite(angle), "Rx/Ry/Rz refused a finite angle", ctx);
    } catch (...) {
      fuzz::check_documented_exception();
      fuzz::fail("Rx/Ry/Rz threw an unexpected exception", ctx);
    }
  } else {
    const Eigen::Matrix3d M = in.raw_mat3();
    rotkit::RotationMatrixd R;
    if (!fuzz::attempt([&] { R = rotkit::RotationMatrixd::nearest(M); })) return 0;
    check_log(rotkit::UnitQuaterniond::from_rotation_matrix(R), R, "R = " + fuzz::show(R.matrix()));
  }
  return 0;
}
