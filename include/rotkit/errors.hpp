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
//          ├─ rotkit::non_finite_input      NaN or Inf in angles, axes or vectors
//          ├─ rotkit::unknown_frame         FrameGraph: no frame of that name
//          ├─ rotkit::duplicate_frame       FrameGraph: the name is already taken
//          ├─ rotkit::frame_cycle           FrameGraph: re-parenting would close a loop
//          ├─ rotkit::disconnected_frames   FrameGraph: the two frames share no ancestor
//          ├─ rotkit::not_a_joint           FrameGraph: the frame has no joint variable
//          └─ rotkit::conversion_error      the conversion engine's scalar API (with its status)
//   std::domain_error
//     └─ rotkit::singular_configuration     a map that is singular at its input (gimbal lock)
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

/// Marks the out-of-line helpers that build a message and throw: never inlined into the
/// checked function and laid out with the cold code, so the valid-input path stays small.
#if defined(__GNUC__) || defined(__clang__)
#define ROTKIT_COLD __attribute__((noinline, cold))
#elif defined(_MSC_VER)
#define ROTKIT_COLD __declspec(noinline)
#else
#define ROTKIT_COLD
#endif

namespace rotkit {

/// The two parts of every rotkit message, carried by every rotkit exception (invalid_input,
/// singular_configuration and their subclasses): the public function that refused its input
/// ("UnitQuaternion::from_axis_angle") and what was wrong, by how much and what to do.
/// what() is "rotkit::<function>: <message>"; front ends (the CLI, bindings) show message()
/// alone, so no caller ever cuts a prefix out of a string. Catch `const message_parts&` to
/// handle both branches of the exception tree in one place.
class message_parts {
 public:
  message_parts(std::string function, std::string message)
      : function_(std::move(function)), message_(std::move(message)) {}
  /// The throwing public function, without the "rotkit::" namespace ("" if unknown).
  const std::string& function() const noexcept { return function_; }
  /// The message without the function name: what was wrong, by how much, what to do.
  const std::string& message() const noexcept { return message_; }
  /// "rotkit::<function>: <message>", or `message` alone when `function` is empty (what()).
  static std::string joined(const std::string& function, const std::string& message) {
    return function.empty() ? message : "rotkit::" + function + ": " + message;
  }

 private:
  std::string function_, message_;
};

namespace detail {
/// The former internal name of message_parts (code written against it keeps compiling).
using message_parts = rotkit::message_parts;
}  // namespace detail

/// Base of every exception rotkit throws because an argument is unacceptable.
class invalid_input : public std::invalid_argument, public message_parts {
 public:
  /// @param function the public function that refused the input, e.g. "RotationMatrix::nearest".
  /// @param message what was wrong, by how much, and what to call instead.
  invalid_input(std::string function, std::string message)
      : std::invalid_argument(joined(function, message)), message_parts(std::move(function), std::move(message)) {}
  /// A message not tied to one function.
  explicit invalid_input(const std::string& message) : invalid_input(std::string(), message) {}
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

/// A frame name that a FrameGraph does not contain.
class unknown_frame : public invalid_input {
 public:
  using invalid_input::invalid_input;
};
/// FrameGraph: adding a frame under a name that is already taken.
class duplicate_frame : public invalid_input {
 public:
  using invalid_input::invalid_input;
};
/// FrameGraph: re-parenting a frame under itself or one of its descendants (would close a loop).
class frame_cycle : public invalid_input {
 public:
  using invalid_input::invalid_input;
};
/// FrameGraph: asking for the rotation between frames of two different trees (no common ancestor).
class disconnected_frames : public invalid_input {
 public:
  using invalid_input::invalid_input;
};
/// FrameGraph: setting or reading the joint variable of a frame that is fixed to its parent (or a root).
class not_a_joint : public invalid_input {
 public:
  using invalid_input::invalid_input;
};

/// Per-element outcome of the conversion engine (defined in conversion.hpp).
enum class ConversionStatus : int;

/// A conversion that failed in the engine's scalar API (read_rotation, write_rotation,
/// convert in conversion.hpp): the message of conversion_message() and the status the
/// per-element API (try_read_rotation, try_write_rotation) returns for the same input.
class conversion_error : public invalid_input {
 public:
  conversion_error(std::string function, std::string message, ConversionStatus status)
      : invalid_input(std::move(function), std::move(message)), status_(status) {}
  ConversionStatus status() const noexcept { return status_; }

 private:
  ConversionStatus status_;
};

/// The requested map is singular at the given input (e.g. Euler rates at gimbal lock).
class singular_configuration : public std::domain_error, public message_parts {
 public:
  /// @param function and @param message as for invalid_input.
  singular_configuration(std::string function, std::string message)
      : std::domain_error(joined(function, message)), message_parts(std::move(function), std::move(message)) {}
  explicit singular_configuration(const std::string& message) : singular_configuration(std::string(), message) {}
};

}  // namespace rotkit
