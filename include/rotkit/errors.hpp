// rotkit — exceptions thrown for bad input.
//
// Conventions: ../../docs/CONVENTIONS.md §6 (bad input). Every error message says what was
// wrong, by how much, and what to call instead.
//
//   std::invalid_argument
//     └─ rotkit::invalid_input              any input rotkit refuses
//          ├─ rotkit::not_a_rotation        matrix not orthonormal, det ≠ +1, rank-deficient
//          ├─ rotkit::invalid_quaternion    zero, non-finite or (where required) non-unit
//          ├─ rotkit::invalid_euler_sequence  malformed sequence string
//          └─ rotkit::non_finite_input      NaN or Inf in angles, axes or vectors
//   std::domain_error
//     └─ rotkit::singular_configuration     a map that is singular at its input (gimbal lock)
#pragma once

#include <stdexcept>
#include <string>

namespace rotkit {

/// Base of every exception rotkit throws because an argument is unacceptable.
class invalid_input : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A 3x3 matrix that is not a rotation: non-finite entries, not orthonormal within
/// tolerance, det < 0 (a reflection), or rank-deficient (for `nearest`).
class not_a_rotation : public invalid_input {
 public:
  using invalid_input::invalid_input;
};

/// A quaternion that is zero, has non-finite entries, or is not of unit norm where a unit
/// quaternion is required.
class invalid_quaternion : public invalid_input {
 public:
  using invalid_input::invalid_input;
};

/// An Euler sequence string that is not one of the 24 valid conventions.
class invalid_euler_sequence : public invalid_input {
 public:
  using invalid_input::invalid_input;
};

/// NaN or Inf where a finite number is required (angles, axes, rotation vectors, times).
class non_finite_input : public invalid_input {
 public:
  using invalid_input::invalid_input;
};

/// The requested map is singular at the given input (e.g. Euler rates at gimbal lock).
class singular_configuration : public std::domain_error {
 public:
  using std::domain_error::domain_error;
};

}  // namespace rotkit
