// The non-throwing checks next to the throwing functions they decide for (CONVENTIONS §6: the
// predicate and the check agree): RotationMatrix::try_nearest / nearest,
// AxisAngle::measure_axis / the axis-angle constructors, UnitQuaternion::measure_rotation_vector
// / every from_rotation_vector, UnitQuaternion::try_slerp / slerp, and
// try_rotation_vector_deg_to_rad / rotation_vector_deg_to_rad. On each boundary case the check
// gives the throwing function's decision, its result bit for bit, and its message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <rotkit/rotkit.hpp>
#include <string>
#include <vector>

namespace {

using namespace rotkit;
using Matrix3 = Eigen::Matrix3d;
using Vector3 = Eigen::Vector3d;

const double nan = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();
const double dmax = std::numeric_limits<double>::max();

/// The message of what f throws (a rotkit invalid_input), or nullopt when it returns.
template <typename F>
std::optional<std::string> refusal_of(F&& f) {
  try {
    f();
  } catch (const invalid_input& e) {
    return e.message();
  }
  return std::nullopt;
}

template <typename Derived>
bool same_bits(const Eigen::MatrixBase<Derived>& a, const Eigen::MatrixBase<Derived>& b) {
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (std::memcmp(&a(i), &b(i), sizeof(double)) != 0) return false;
  return true;
}

Matrix3 diag(double a, double b, double c) { return Vector3(a, b, c).asDiagonal(); }

// --- RotationMatrix::try_nearest ---------------------------------------------------------------

struct NearestCase {
  const char* what;
  Matrix3 M;
  NearestRefusal refusal;
};

std::vector<NearestCase> nearest_cases() {
  const Matrix3 R = RotationMatrixd::from_rotation_vector(Vector3(0.3, -0.2, 0.9)).matrix();
  const double tol = rank_tolerance<double>();
  Matrix3 noisy = R;
  noisy(0, 1) += 1e-3;
  Matrix3 rank1 = Matrix3::Zero();
  rank1.col(0) = Vector3(1, 2, 3);
  rank1.col(1) = Vector3(2, 4, 6);
  Matrix3 with_nan = R, with_inf = R;
  with_nan(1, 2) = nan;
  with_inf(2, 0) = -inf;
  return {
      {"a rotation", R, NearestRefusal::none},
      {"a noisy rotation", noisy, NearestRefusal::none},
      {"1e300 R (det overflows)", 1e300 * R, NearestRefusal::none},
      {"1e-310 R (subnormal entries)", 1e-310 * R, NearestRefusal::none},
      {"diag(1, 1, 4 tol): just above the rank tolerance", diag(1, 1, 4 * tol), NearestRefusal::none},
      {"diag(1, 1, tol / 4): just below it", diag(1, 1, tol / 4), NearestRefusal::rank_deficient},
      {"diag(1, 1, 0): rank 2", diag(1, 1, 0), NearestRefusal::rank_deficient},
      {"rank 1", rank1, NearestRefusal::rank_deficient},
      {"the zero matrix", Matrix3::Zero(), NearestRefusal::zero},
      {"diag(1, 1, −1): a reflection", diag(1, 1, -1), NearestRefusal::reflection},
      {"−R: a reflection", -R, NearestRefusal::reflection},
      {"−1e300 R: a reflection whose det overflows", -1e300 * R, NearestRefusal::reflection},
      {"a NaN entry", with_nan, NearestRefusal::non_finite},
      {"an Inf entry", with_inf, NearestRefusal::non_finite},
  };
}

TEST(NonThrowingChecks, TryNearestDecidesAsNearest) {
  for (const NearestCase& c : nearest_cases()) {
    SCOPED_TRACE(c.what);
    RotationMatrixd thrown;
    const std::optional<std::string> refused = refusal_of([&] { thrown = RotationMatrixd::nearest(c.M); });
    const RotationMatrixd before = RotationMatrixd::Rx(0.25);
    RotationMatrixd R = before;
    const NearestDefect<double> d = RotationMatrixd::try_nearest(c.M, R);
    EXPECT_EQ(d.refusal, c.refusal);
    EXPECT_EQ(d.ok(), !refused.has_value());
    if (refused) {
      EXPECT_EQ(d.message(), *refused);
      EXPECT_TRUE(same_bits(R.matrix(), before.matrix())) << "R is left as it was";
    } else {
      EXPECT_EQ(d.message(), "");
      EXPECT_TRUE(same_bits(R.matrix(), thrown.matrix()));
    }
  }
}

// The conversion engine's projection reports what nearest refuses, with nearest's message.
TEST(NonThrowingChecks, ProjectionFailedCarriesNearestsMessage) {
  ConversionOptions o;
  o.project = true;
  for (const NearestCase& c : nearest_cases()) {
    if (c.refusal == NearestRefusal::non_finite) continue;  // refused before the projection
    SCOPED_TRACE(c.what);
    const std::optional<std::string> refused = refusal_of([&] { (void)RotationMatrixd::nearest(c.M); });
    std::vector<double> v(9);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) v[static_cast<std::size_t>(3 * i + j)] = c.M(i, j);
    ConvertedRotation<double> rot;
    ConversionReport<double> report;
    ConversionDiagnostic<double> diag;
    const ConversionStatus s =
        try_read_rotation(Representation::from_name("matrix"), v.data(), v.size(), o, rot, report, &diag);
    if (refused) {
      EXPECT_EQ(s, ConversionStatus::projection_failed);
      EXPECT_EQ(diag.library_message, *refused);
    } else {
      EXPECT_NE(s, ConversionStatus::projection_failed);
    }
  }
}

// --- AxisAngle::measure_axis --------------------------------------------------------------------

TEST(NonThrowingChecks, MeasureAxisDecidesAsTheAxisAngleConstructors) {
  const double tol = unit_norm_tolerance<double>();
  const struct {
    const char* what;
    Vector3 axis;
    bool unit, normalizable;
  } cases[] = {
      {"x", Vector3::UnitX(), true, true},
      {"a unit diagonal", Vector3(1, 1, 1).normalized(), true, true},
      {"‖axis‖ = 1 + tol / 2", Vector3(1 + tol / 2, 0, 0), true, true},
      {"‖axis‖ = 1 − tol / 2", Vector3(1 - tol / 2, 0, 0), true, true},
      {"‖axis‖ = 1 + 2 tol", Vector3(1 + 2 * tol, 0, 0), false, true},
      {"‖axis‖ = 1 − 2 tol", Vector3(0, 1 - 2 * tol, 0), false, true},
      {"(2, 0, 0)", Vector3(2, 0, 0), false, true},
      {"(1, 1, 0)", Vector3(1, 1, 0), false, true},
      {"zero", Vector3::Zero(), false, false},
      {"−0", Vector3(-0.0, 0.0, -0.0), false, false},
      {"subnormal", Vector3(1e-310, 0, 4e-320), false, true},
      {"huge: the norm overflows", Vector3(dmax, dmax, 0), false, true},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    const AxisDefect<double> d = AxisAngled::measure_axis(c.axis);
    EXPECT_TRUE(d.finite);
    const bool unit = d.is_unit(tol);
    EXPECT_EQ(unit, c.unit);
    EXPECT_EQ(d.is_normalizable(), c.normalizable);
    EXPECT_EQ(unit, !refusal_of([&] { (void)AxisAngled(c.axis, 0.5); }));
    EXPECT_EQ(unit, !refusal_of([&] { (void)UnitQuaterniond::from_axis_angle(c.axis, 0.5); }));
    EXPECT_EQ(unit, !refusal_of([&] { (void)RotationMatrixd::from_axis_angle(c.axis, 0.5); }));
    EXPECT_EQ(d.is_normalizable(), !refusal_of([&] { (void)AxisAngled::normalized(c.axis, 0.5); }));
    EXPECT_EQ(d.is_zero(), !c.normalizable);
  }
  EXPECT_FALSE(AxisAngled::measure_axis(Vector3(nan, 0, 1)).finite);
  EXPECT_FALSE(AxisAngled::measure_axis(Vector3(0, inf, 0)).is_unit(tol));
  EXPECT_FALSE(AxisAngled::measure_axis(Vector3(0, inf, 0)).is_normalizable());
}

// --- UnitQuaternion::measure_rotation_vector ----------------------------------------------------

struct RotvecCase {
  const char* what;
  Vector3 r;
  bool valid;
};

std::vector<RotvecCase> rotvec_cases() {
  const double limit = detail::rotation_vector_length_limit<double>();
  const double s = 1 / std::sqrt(2.0);
  return {
      {"zero", Vector3::Zero(), true},
      {"(0.1, −2, 3)", Vector3(0.1, -2, 3), true},
      {"subnormal", Vector3(1e-310, -4e-320, 0), true},
      {"just below the length limit, diagonal", Vector3(limit * s, limit * s, 0) * (1 - 1e-9), true},
      {"just above the length limit, diagonal", Vector3(limit * s, limit * s, 0) * (1 + 1e-9), false},
      {"1e23 off the axes", Vector3(1e23, 1e23, 0), false},
      {"1e300 along x (exact length: no limit)", Vector3(1e300, 0, 0), true},
      {"DBL_MAX along z", Vector3(0, 0, -dmax), true},
      {"(1e308, 1e308, 0): the length overflows", Vector3(1e308, 1e308, 0), false},
      {"(DBL_MAX, DBL_MAX, DBL_MAX)", Vector3(dmax, dmax, dmax), false},
      {"a NaN component", Vector3(0, nan, 0), false},
      {"an Inf component", Vector3(inf, 0, 0), false},
  };
}

TEST(NonThrowingChecks, MeasureRotationVectorDecidesAsEveryFromRotationVector) {
  for (const RotvecCase& c : rotvec_cases()) {
    SCOPED_TRACE(c.what);
    const RotationVectorDefect<double> d = UnitQuaterniond::measure_rotation_vector(c.r);
    EXPECT_EQ(d.is_valid(), c.valid);
    const std::optional<std::string> q = refusal_of([&] { (void)UnitQuaterniond::from_rotation_vector(c.r); });
    const std::optional<std::string> m = refusal_of([&] { (void)RotationMatrixd::from_rotation_vector(c.r); });
    const std::optional<std::string> a = refusal_of([&] { (void)AxisAngled::from_rotation_vector(c.r); });
    EXPECT_EQ(d.is_valid(), !q.has_value());
    EXPECT_EQ(d.is_valid(), !m.has_value());
    EXPECT_EQ(d.is_valid(), !a.has_value());
    EXPECT_EQ(detail::rotation_vector_message(c.r, d, "the rotation vector"), q.value_or(""));
  }
}

// The conversion engine's overflow of a rotation vector carries from_rotation_vector's message.
TEST(NonThrowingChecks, RotvecOverflowCarriesTheLibrarysMessage) {
  for (const RotvecCase& c : rotvec_cases()) {
    if (!std::isfinite(c.r[0]) || !std::isfinite(c.r[1]) || !std::isfinite(c.r[2])) continue;
    SCOPED_TRACE(c.what);
    const std::optional<std::string> refused =
        refusal_of([&] { (void)UnitQuaterniond::from_rotation_vector(c.r); });
    ConvertedRotation<double> rot;
    ConversionReport<double> report;
    ConversionDiagnostic<double> diag;
    const ConversionStatus s = try_read_rotation(Representation::from_name("rotvec"), c.r.data(), 3, {}, rot,
                                                 report, &diag);
    EXPECT_EQ(s, refused ? ConversionStatus::overflow : ConversionStatus::ok);
    EXPECT_EQ(diag.library_message, refused.value_or(""));
  }
}

// --- UnitQuaternion::try_slerp ------------------------------------------------------------------

TEST(NonThrowingChecks, TrySlerpDecidesAsSlerp) {
  const UnitQuaterniond id;
  const UnitQuaterniond about_x = UnitQuaterniond::from_axis_angle(Vector3::UnitX(), 1.0);
  const UnitQuaterniond about_diag = UnitQuaterniond::from_axis_angle(Vector3(1, 1, 0).normalized(), 1.0);
  const UnitQuaterniond near_pi = UnitQuaterniond::from_axis_angle(Vector3(1, 2, 2).normalized(), 3.0);
  const double limit = detail::rotation_vector_length_limit<double>();
  const struct {
    const char* what;
    UnitQuaterniond q0, q1;
    double t;
    bool valid;
  } cases[] = {
      {"t = 0.5", id, about_diag, 0.5, true},
      {"t = −3 (extrapolates)", about_x, near_pi, -3, true},
      {"equal inputs, t = 1e300", about_diag, about_diag, 1e300, true},
      {"t angle = 1e300 along x (exact length)", id, about_x, 1e300, true},
      {"t angle just below the length limit", id, about_diag, limit * (1 - 1e-9), true},
      {"t angle just above the length limit", id, about_diag, limit * (1 + 1e-9), false},
      {"t = 1e308, angle 3: t angle overflows", id, near_pi, 1e308, false},
      {"t = −DBL_MAX", id, about_diag, -dmax, false},
      {"t = NaN", id, about_diag, nan, false},
      {"t = Inf", id, about_diag, inf, false},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    UnitQuaterniond thrown;
    const bool refused = refusal_of([&] { thrown = UnitQuaterniond::slerp(c.q0, c.q1, c.t); }).has_value();
    const UnitQuaterniond before = UnitQuaterniond::from_axis_angle(Vector3::UnitZ(), 0.25);
    UnitQuaterniond q = before;
    const bool ok = UnitQuaterniond::try_slerp(c.q0, c.q1, c.t, q);
    EXPECT_EQ(ok, c.valid);
    EXPECT_EQ(ok, !refused);
    EXPECT_TRUE(same_bits(q.coeffs_wxyz(), (ok ? thrown : before).coeffs_wxyz()));
  }
}

// --- try_rotation_vector_deg_to_rad -------------------------------------------------------------

TEST(NonThrowingChecks, TryRotationVectorDegToRadDecidesAsTheThrowingOne) {
  const struct {
    const char* what;
    Vector3 r_deg;
    bool valid;
  } cases[] = {
      {"(10, −20, 30)°", Vector3(10, -20, 30), true},
      {"(1e20, 0, 0)°: reduced by its length", Vector3(1e20, 0, 0), true},
      {"(1e20, 1e20, 1e20)°", Vector3(1e20, 1e20, 1e20), true},
      {"(1e25, 1e25, 0)°: too long to reduce", Vector3(1e25, 1e25, 0), false},
      {"(1e300, 0, 0)°: along an axis, any length", Vector3(1e300, 0, 0), true},
      {"(1e300, 1e300, 0)°", Vector3(1e300, 1e300, 0), false},
      {"(DBL_MAX, DBL_MAX, 0)°: the length overflows (left to the caller)", Vector3(dmax, dmax, 0), true},
      {"a NaN (left to the caller)", Vector3(nan, 1, 0), true},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    Vector3 thrown = Vector3::Zero();
    const std::optional<std::string> refused = refusal_of([&] { thrown = rotation_vector_deg_to_rad(c.r_deg); });
    const Vector3 before(7, 8, 9);
    Vector3 r = before;
    std::string message;
    const bool ok = try_rotation_vector_deg_to_rad(c.r_deg, r, &message);
    EXPECT_EQ(ok, c.valid);
    EXPECT_EQ(ok, !refused.has_value());
    EXPECT_EQ(message, refused.value_or(""));
    EXPECT_TRUE(same_bits(r, ok ? thrown : before));
  }
}

}  // namespace
