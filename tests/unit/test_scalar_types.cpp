// float and long double: every member of the main class templates is compiled (explicit
// instantiation, so a member that does not build for a scalar fails here rather than in a
// user's code), and the main conversions are checked with bounds scaled to the scalar's eps.
// For long double the reference is long double too, so its bounds allow for its own rounding.
#include <gtest/gtest.h>

#include <rotkit/rotkit.hpp>

#include "reference.hpp"

// Every non-template member, for each scalar.
template class rotkit::Rotation2<float>;
template class rotkit::Rotation2<long double>;
template class rotkit::RotationMatrix<float>;
template class rotkit::RotationMatrix<double>;
template class rotkit::RotationMatrix<long double>;
template class rotkit::Quaternion<float>;
template class rotkit::Quaternion<double>;
template class rotkit::Quaternion<long double>;
template class rotkit::UnitQuaternion<float>;
template class rotkit::UnitQuaternion<double>;
template class rotkit::UnitQuaternion<long double>;
template class rotkit::AxisAngle<float>;
template class rotkit::AxisAngle<long double>;
template struct rotkit::RotationDefect<float>;
template struct rotkit::RotationDefect<long double>;
template struct rotkit::EulerSolution<float>;
template struct rotkit::EulerSolution<long double>;

namespace {

using ref::ld;
const float ef = std::numeric_limits<float>::epsilon();
const ld el = std::numeric_limits<ld>::epsilon();

template <typename T>
using V3 = Eigen::Matrix<T, 3, 1>;

// The same checks for each scalar, with bound multiples of that scalar's eps.
template <typename T>
void check_scalar(ld e) {
  using RM = rotkit::RotationMatrix<T>;
  using UQ = rotkit::UnitQuaternion<T>;
  using Q = rotkit::Quaternion<T>;
  ref::Rng rng(801);
  for (int n = 0; n < 100; ++n) {
    // Axis rotations and products against the long double reference (inputs are T values).
    const T a = static_cast<T>(rng.angle()), b = static_cast<T>(rng.angle()), c = static_cast<T>(rng.angle());
    const RM R = RM::Rz(a) * RM::Ry(b) * RM::Rx(c);
    const ref::Mat3 E = ref::axis_matrix(2, a) * ref::axis_matrix(1, b) * ref::axis_matrix(0, c);
    EXPECT_LE(ref::rotation_error(E, R.matrix()), 6 * e);
    EXPECT_LE(ref::orthonormality_defect(R.matrix()), 8 * e);
    EXPECT_NO_THROW(RM{R.matrix()});
    // Quaternion of the same rotation, and back.
    const UQ q = UQ::Rz(a) * UQ::Ry(b) * UQ::Rx(c);
    EXPECT_LE(ref::rotation_error(E, q.to_rotation_matrix().matrix()), 8 * e);
    EXPECT_LE(ref::quat_error(q.coeffs_wxyz().template cast<ld>(), UQ::from_rotation_matrix(R).coeffs_wxyz()), 8 * e);
    // Rotating a vector, inverse, rotation vectors.
    const V3<T> v(T(1), T(-2), T(0.5));
    EXPECT_LE(((q * v).template cast<ld>() - E * v.template cast<ld>()).norm(), 8 * e * 3);
    EXPECT_LE((R.inverse() * R).angle(), 4 * e);
    const V3<T> r = R.to_rotation_vector();
    EXPECT_LE(ref::rotation_error(E, RM::from_rotation_vector(r).matrix()), 12 * e);
    EXPECT_LE(ref::rotation_error(E, rotkit::AxisAngle<T>::from_rotation_matrix(R).to_rotation_matrix().matrix()), 12 * e);
    // nearest of a slightly perturbed matrix is a valid rotation near it.
    Eigen::Matrix<T, 3, 3> M = R.matrix();
    M(0, 0) += T(1e-3);
    const RM P = RM::nearest(M);
    EXPECT_TRUE(RM::is_valid(P.matrix()));
    EXPECT_LE(static_cast<double>(P.angle_to(R)), 1e-3);
    // slerp endpoints, pow, angle.
    const UQ p = UQ::Rx(T(0.3));
    EXPECT_LE(UQ::slerp(p, q, T(1)).angle_to(q), 8 * e);
    EXPECT_LE(std::fabs(static_cast<ld>(p.pow(T(2)).angle()) - 2 * static_cast<ld>(T(0.3))), 8 * e);
    // Euler both ways, one sequence.
    const rotkit::EulerSequence zyx("ZYX");
    const auto s = rotkit::euler_from_quaternion(q, zyx);
    const auto t = rotkit::euler_from_rotation_matrix(R, zyx);
    EXPECT_LE(ref::rotation_error(E, rotkit::euler_to_rotation_matrix(zyx, s.angles).matrix()), 12 * e);
    EXPECT_LE(ref::rotation_error(E, rotkit::euler_to_rotation_matrix(zyx, t.angles).matrix()), 12 * e);
  }
  // General quaternion algebra.
  const Q i = Q::from_wxyz(0, 1, 0, 0), j = Q::from_wxyz(0, 0, 1, 0), k = Q::from_wxyz(0, 0, 0, 1);
  EXPECT_EQ(i * j * k, Q::real(-1));
  const Q g = Q::from_wxyz(T(0.5), T(-1), T(2), T(0.25));
  EXPECT_LE(static_cast<ld>(((g * g.inverse()) - Q::real(1)).norm()), 4 * e);
  EXPECT_LE(static_cast<ld>((g.log().exp() - g).norm()), 16 * e * static_cast<ld>(g.norm()));
  EXPECT_LE(static_cast<ld>((g.pow(T(2)) - g * g).norm()), 32 * e * static_cast<ld>(g.squared_norm()));
  // Tiny rotation vectors keep relative precision in every scalar.
  const T tiny = std::numeric_limits<T>::min() * T(1e6);
  const V3<T> rt(tiny, T(0), T(0));
  EXPECT_LE(std::fabs(static_cast<ld>(UQ::from_rotation_vector(rt).to_rotation_vector()[0]) - tiny), 4 * e * tiny);
}

TEST(ScalarTypes, Float) { check_scalar<float>(ef); }
TEST(ScalarTypes, LongDouble) { check_scalar<long double>(el); }

// Casts between scalars keep the rotation and (to a finer scalar) re-establish the finer
// invariant.
TEST(ScalarTypes, Casts) {
  const auto Rd = rotkit::RotationMatrixd::Rz(0.3) * rotkit::RotationMatrixd::Ry(1.2);
  const auto Rf = Rd.cast<float>();
  const auto Rl = Rf.cast<long double>();
  EXPECT_LE(ref::orthonormality_defect(Rl.matrix()), 16 * el);  // re-projected by nearest (U Vᵀ)
  EXPECT_LE(ref::rotation_error(Rd.matrix().cast<ld>(), Rl.matrix()), 2 * ef);
  const auto qd = rotkit::UnitQuaterniond::from_rotation_matrix(Rd);
  const auto ql = qd.cast<float>().cast<long double>();
  EXPECT_LE(std::fabs(ql.coeffs_wxyz().norm() - 1), 2 * el);
  EXPECT_LE(static_cast<double>(ref::quat_error(qd.coeffs_wxyz().cast<ld>(), ql.coeffs_wxyz())), 2 * ef);
  EXPECT_EQ(qd.cast<double>().coeffs_wxyz(), qd.coeffs_wxyz());
}

}  // namespace
