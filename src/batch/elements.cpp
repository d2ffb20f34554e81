// rotkit batch engine: the shared pieces of the element operations (elements.hpp).
#include "elements.hpp"

#include <cmath>
#include <exception>

#include "rotkit/rotkit.hpp"

namespace rotkit::batch::engine {

bool finite_values(const double* p, std::size_t k) noexcept {
  for (std::size_t c = 0; c < k; ++c)
    if (!std::isfinite(p[c])) return false;
  return true;
}

ConversionStatus read_quaternion(const double* p, QuatOrder order, bool normalize, UnitQuaternion<double>& q) noexcept {
  const Quaterniond raw = order == QuatOrder::wxyz ? Quaterniond::from_wxyz(p[0], p[1], p[2], p[3])
                                                   : Quaterniond::from_xyzw(p[0], p[1], p[2], p[3]);
  return try_read_quaternion(raw, normalize, q);
}

ConversionStatus read_rotation_matrix(const double* p, RotationMatrix<double>& R) noexcept {
  return try_read_rotation_matrix(matrix_at(p), R);
}

ConversionStatus read_vector(const double* p, Eigen::Vector3d& v) noexcept {
  if (!finite_values(p, 3)) return ConversionStatus::non_finite;
  v = vector_at(p);
  return ConversionStatus::ok;
}

ConversionStatus read_rotation_vector(const double* p, Eigen::Vector3d& r) noexcept {
  const Eigen::Vector3d v = vector_at(p);
  const RotationVectorDefect<double> d = UnitQuaternion<double>::measure_rotation_vector(v);
  if (!d.finite) return ConversionStatus::non_finite;
  if (!d.is_valid()) return ConversionStatus::overflow;
  r = v;
  return ConversionStatus::ok;
}

Eigen::Vector3d vector_at(const double* p) noexcept { return Eigen::Vector3d(p[0], p[1], p[2]); }

Eigen::Matrix3d matrix_at(const double* p) noexcept {
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) = p[3 * r + c];
  return M;
}

void write_quaternion(double* p, QuatOrder order, const UnitQuaternion<double>& q) noexcept {
  const Eigen::Vector4d c = order == QuatOrder::wxyz ? q.coeffs_wxyz() : q.coeffs_xyzw();
  for (int k = 0; k < 4; ++k) p[k] = c[k];
}

void write_vector(double* p, const Eigen::Vector3d& v) noexcept {
  for (int k = 0; k < 3; ++k) p[k] = v[k];
}

void write_matrix(double* p, const Eigen::Matrix3d& M) noexcept {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) p[3 * r + c] = M(r, c);
}

ConversionStatus status_of_current_exception() {
  try {
    throw;
  } catch (const non_finite_input&) {
    return ConversionStatus::non_finite;
  } catch (const singular_configuration&) {
    return ConversionStatus::singular;
  } catch (const invalid_input&) {
    return ConversionStatus::overflow;
  }
}

[[noreturn]] void refuse_arguments(const char* who, const std::string& what) {
  throw invalid_input(std::string("batch::") + who, what);
}

void require_arrays(const char* who, std::size_t n, std::initializer_list<const void*> ptrs) {
  if (n == 0) return;
  for (const void* p : ptrs)
    if (!p)
      refuse_arguments(who, "an input or output array is null while n = " + std::to_string(n) +
                                "; pass arrays of n elements");
}

}  // namespace rotkit::batch::engine
