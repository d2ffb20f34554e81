// rotkit batch engine: what the element path shares — the element functions of the lane
// operations (descriptors.hpp, called from element.cpp) and the element operations (the batch
// functions without a lane kernel, run by engine::run_elements): reading one element the way
// the conversion engine reads it and writing it through the public scalar types, the status of
// a scalar function's exception, and the argument checks done before any work. Compiled for the
// baseline instruction set only (elements.cpp): a tier's translation unit that includes this
// header (through descriptors.hpp) calls none of it.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <string>

#include "rotkit/batch.hpp"

namespace rotkit::batch::engine {

/// True when the k values at p are all finite.
bool finite_values(const double* p, std::size_t k) noexcept;

/// One quaternion in `order`, read by the conversion engine's try_read_quaternion (the same
/// checks and statuses as every quaternion input: non_finite, zero_quaternion,
/// non_unit_quaternion; normalized when `normalize`). Never throws.
ConversionStatus read_quaternion(const double* p, QuatOrder order, bool normalize, UnitQuaternion<double>& q) noexcept;

/// One row-major 3×3 matrix, read by the conversion engine's try_read_rotation_matrix
/// (non_finite; reflection for det < 0, else not_a_rotation beyond orthonormality_tolerance).
/// Never throws.
ConversionStatus read_rotation_matrix(const double* p, RotationMatrix<double>& R) noexcept;

/// Three finite values (angles, vectors, points): non_finite for a NaN or Inf. Never throws.
ConversionStatus read_vector(const double* p, Eigen::Vector3d& v) noexcept;

/// A rotation vector as every from_rotation_vector reads it (UnitQuaternion::
/// measure_rotation_vector): non_finite for a NaN or Inf component, overflow for a length that
/// overflows or is beyond rotation_vector_length_limit. Never throws.
ConversionStatus read_rotation_vector(const double* p, Eigen::Vector3d& r) noexcept;

/// Three values as a vector (no check) and a row-major 3×3 matrix (no check).
Eigen::Vector3d vector_at(const double* p) noexcept;
Eigen::Matrix3d matrix_at(const double* p) noexcept;

void write_quaternion(double* p, QuatOrder order, const UnitQuaternion<double>& q) noexcept;
void write_vector(double* p, const Eigen::Vector3d& v) noexcept;
void write_matrix(double* p, const Eigen::Matrix3d& M) noexcept;

/// The status of the rotkit exception being handled (call it only inside a catch block): the
/// one mapping of the scalar API's refusals of a checked element to statuses —
/// non_finite_input -> non_finite, singular_configuration -> singular, any other invalid_input
/// -> overflow (what remains once the inputs were read: a rotation vector whose length
/// overflows or is beyond rotation_vector_length_limit, a result beyond the double range).
/// Anything else is rethrown.
ConversionStatus status_of_current_exception();

/// Runs f() (returning ConversionStatus) and turns the scalar API's exceptions into the
/// element's status (status_of_current_exception).
template <typename F>
ConversionStatus guarded(F&& f) {
  try {
    return f();
  } catch (const invalid_input&) {
    return status_of_current_exception();
  } catch (const singular_configuration&) {
    return status_of_current_exception();
  }
}

/// invalid_input naming the public function as "batch::<who>" (what() reads
/// "rotkit::batch::<who>: ..."), as batch.cpp's argument checks.
[[noreturn]] void refuse_arguments(const char* who, const std::string& what);

/// Refuses a null array among `ptrs` when n > 0 (before any work).
void require_arrays(const char* who, std::size_t n, std::initializer_list<const void*> ptrs);

}  // namespace rotkit::batch::engine
