// rotkit batch engine: matrices onto rotations per element (RotationMatrix::nearest and
// from_drifted), on the element runner.
#include <cstddef>

#include "elements.hpp"
#include "threads.hpp"

namespace rotkit::batch {

using engine::ElementOutput;

Report nearest_rotation(const double* M, double* R, std::size_t n, const Options& o) {
  engine::require_arrays("nearest_rotation", n, {M, R});
  return engine::run_elements(n, o, {ElementOutput{R, 9}}, [&](std::size_t i, bool&) {
    if (!engine::finite_values(M + 9 * i, 9)) return ConversionStatus::non_finite;
    RotationMatrix<double> X;  // nearest's decision: rank-deficient, or the polar factor is a reflection
    if (!RotationMatrix<double>::try_nearest(engine::matrix_at(M + 9 * i), X).ok())
      return ConversionStatus::projection_failed;
    engine::write_matrix(R + 9 * i, X.matrix());
    return ConversionStatus::ok;
  });
}

Report rotation_from_drifted(const double* M, double tol, double* R, std::size_t n, const Options& o) {
  engine::require_arrays("rotation_from_drifted", n, {M, R});
  // from_drifted's own check of tol (invalid_input with its message), before any work.
  (void)RotationMatrix<double>::from_drifted(Eigen::Matrix3d::Identity(), tol);
  return engine::run_elements(n, o, {ElementOutput{R, 9}}, [&](std::size_t i, bool&) {
    if (!engine::finite_values(M + 9 * i, 9)) return ConversionStatus::non_finite;
    const Eigen::Matrix3d X = engine::matrix_at(M + 9 * i);
    try {
      engine::write_matrix(R + 9 * i, RotationMatrix<double>::from_drifted(X, tol).matrix());
    } catch (const invalid_input&) {  // not_a_rotation
      return RotationMatrix<double>::measure(X).determinant_sign < 0 ? ConversionStatus::reflection
                                                                      : ConversionStatus::not_a_rotation;
    }
    return ConversionStatus::ok;
  });
}

}  // namespace rotkit::batch
