// rotkit — the conversion engine: a rotation read from the values of one representation
// (representation.hpp) and written out in another, with the validation and repair options as
// data. Every front end (the CLI, the coming `rotkit batch` and batch engine, the Python
// module) converts through these functions, so that policy and messages live here once.
//
// Conventions: docs/CONVENTIONS.md §1–§6. The engine computes nothing itself: it calls the
// library's public functions and checks (RotationMatrix::measure / checked constructor /
// try_nearest, UnitQuaternion::measure / normalized / measure_rotation_vector /
// from_rotation_vector / from_axis_angle, AxisAngle::measure_axis, try_rotation_vector_deg_to_rad,
// euler_to_quaternion / euler_to_rotation_matrix, euler_from_quaternion /
// euler_from_rotation_matrix, to_rpy, ...), along these paths:
//
//   - matrix input is validated (or, with `project`, replaced by RotationMatrix::nearest) and
//     every output is computed from the matrix (euler_from_rotation_matrix, to_rpy, the
//     quaternion of from_rotation_matrix, ...);
//   - every other input is turned into a unit quaternion by its own formula
//     (euler_to_quaternion, from_rotation_vector, ...), the outputs other than the matrix come
//     from that quaternion (euler_from_quaternion, ...), and the matrix output is computed
//     directly from the input (euler_to_rotation_matrix, rpy, from_rotation_vector, ...).
//
// Two layers:
//   - try_read_rotation / try_write_rotation never throw for any input values: they return a
//     ConversionStatus per element (for the batch engine and streaming front ends) and, on
//     request, a ConversionDiagnostic from which conversion_message() builds the message;
//   - read_rotation / write_rotation / convert are the scalar convenience API: they throw
//     conversion_error (an invalid_input) with that message and the status.
// Messages never start with a "rotkit::" prefix: they are written to be shown to a user as
// they are, and name the options by the front end's spelling (ConversionOptionNames).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "angles.hpp"
#include "axis_angle.hpp"
#include "detail/numeric.hpp"
#include "errors.hpp"
#include "euler.hpp"
#include "input_modifiers.hpp"
#include "quaternion.hpp"
#include "representation.hpp"
#include "rodrigues.hpp"
#include "rotation_matrix.hpp"
#include "tolerances.hpp"

namespace rotkit {

/// How values are read and written: units, which repairs are allowed (never implicit,
/// CONVENTIONS §6), and how to read other programs' conventions (CONVENTIONS §5b).
struct ConversionOptions {
  bool degrees = false;    ///< every angle in and out in degrees (Euler, rpy, the axis-angle angle, |rotvec|)
  bool normalize = false;  ///< quaternion / axis-angle input: divide by the norm instead of refusing
  bool project = false;    ///< matrix input: use the nearest rotation instead of refusing
  GimbalLockPolicy policy = GimbalLockPolicy::zero_first;  ///< Euler and rpy output at gimbal lock
  /// Input only: the values describe R_BA = R_ABᵀ (a passive rotation, a "world in body" or a
  /// transposed / column-major matrix, a JPL quaternion given as Hamilton); reading returns
  /// R_AB. Any format; with a JPL format the two inversions cancel (quat-xyzw-jpl with
  /// `inverse` reads the numbers as Hamilton quat-xyzw).
  bool inverse = false;
  /// Input only, Tait-Bryan euler-SEQ: the three values are the angles about x, y and z, in
  /// that order, whatever the sequence (three.js, Blender, Unity); the angle of the sequence's
  /// n-th rotation is value sequence().axis(n). Refused (angles_by_axis_not_applicable) for
  /// proper Euler sequences, which repeat an axis, and for the other formats (rpy included:
  /// roll, pitch, yaw are by axis already).
  bool angles_by_axis = false;
};

/// The outcome of reading or writing one rotation.
enum class ConversionStatus : int {
  ok,
  // the request itself (a front end's usage error):
  wrong_value_count,         ///< not value_count() values
  project_not_applicable,    ///< `project` for an input other than a matrix
  normalize_not_applicable,  ///< `normalize` for an input other than a quaternion or axis-angle
  // the values:
  non_finite,           ///< a value is NaN or Inf
  not_a_rotation,       ///< matrix not orthonormal within orthonormality_tolerance (`project` repairs it)
  reflection,           ///< matrix with det < 0: a reflection (nothing repairs it)
  projection_failed,    ///< `project`: RotationMatrix::nearest refused (zero, rank-deficient, reflection)
  zero_quaternion,      ///< the quaternion is zero (`normalize` cannot fix it)
  non_unit_quaternion,  ///< |‖q‖ − 1| > unit_norm_tolerance (`normalize` repairs it)
  zero_axis,            ///< the axis is zero (`normalize` cannot fix it)
  non_unit_axis,        ///< |‖axis‖ − 1| > unit_norm_tolerance (`normalize` repairs it)
  norm_overflow,        ///< `normalize` / `project`: the norm or distance to report exceeds the largest double
  overflow,             ///< finite values the library refuses to convert: the result overflows (e.g. a
                        ///< rotation vector near 1.8e308 long), or its angle cannot be determined
                        ///< (a rotation vector in degrees beyond ~1e23° long)
  singular,             ///< output only: the rotation has no finite value in the representation
                        ///< (the Gibbs vector of a rotation by 180°)
  angles_by_axis_not_applicable,  ///< `angles_by_axis` for an input other than a Tait-Bryan euler-SEQ
};

/// The status as an identifier ("ok", "not_a_rotation", ...), for logs and bindings.
inline const char* to_string(ConversionStatus s) {
  switch (s) {
    case ConversionStatus::ok: return "ok";
    case ConversionStatus::wrong_value_count: return "wrong_value_count";
    case ConversionStatus::project_not_applicable: return "project_not_applicable";
    case ConversionStatus::normalize_not_applicable: return "normalize_not_applicable";
    case ConversionStatus::non_finite: return "non_finite";
    case ConversionStatus::not_a_rotation: return "not_a_rotation";
    case ConversionStatus::reflection: return "reflection";
    case ConversionStatus::projection_failed: return "projection_failed";
    case ConversionStatus::zero_quaternion: return "zero_quaternion";
    case ConversionStatus::non_unit_quaternion: return "non_unit_quaternion";
    case ConversionStatus::zero_axis: return "zero_axis";
    case ConversionStatus::non_unit_axis: return "non_unit_axis";
    case ConversionStatus::norm_overflow: return "norm_overflow";
    case ConversionStatus::overflow: return "overflow";
    case ConversionStatus::singular: return "singular";
    case ConversionStatus::angles_by_axis_not_applicable: return "angles_by_axis_not_applicable";
  }
  return "unknown";
}

/// True for the statuses that describe the request (value count, options) rather than the
/// values: a front end reports them as usage errors.
inline bool is_request_error(ConversionStatus s) {
  return s == ConversionStatus::wrong_value_count || s == ConversionStatus::project_not_applicable ||
         s == ConversionStatus::normalize_not_applicable || s == ConversionStatus::angles_by_axis_not_applicable;
}

/// What was measured when a conversion failed, for conversion_message().
template <typename T>
struct ConversionDiagnostic {
  ConversionStatus status = ConversionStatus::ok;
  RotationDefect<T> defect;      ///< not_a_rotation, reflection: RotationMatrix::measure of the input
  T norm{0};                     ///< non_unit_*, norm_overflow of a quaternion or axis: its norm
  std::size_t value_count = 0;   ///< wrong_value_count: the number given
  int value_index = -1;          ///< non_finite: the first non-finite value (0-based)
  std::string library_message;   ///< projection_failed, overflow, singular: the library's message() (no prefix)
};

/// How a front end spells the options in messages (the CLI's flags by default; a binding
/// passes e.g. {"project=True", "normalize=True", "from_"}).
struct ConversionOptionNames {
  std::string_view project = "--project";
  std::string_view normalize = "--normalize";
  std::string_view from = "--from";
  std::string_view angles_by_axis = "--angles-by-axis";
};

/// The rotation read from the values of `source`, holding the two forms the outputs are
/// computed from (see the file comment for which output comes from which).
template <typename T>
struct ConvertedRotation {
  RotationMatrix<T> R_AB;  ///< the matrix (from the input directly)
  UnitQuaternion<T> q_AB;  ///< the same rotation as a unit quaternion
  RepresentationKind source = RepresentationKind::matrix;
  /// True when q_AB is the caller's quaternion accepted within tolerance (not normalized):
  /// it is written out normalized (as given if it is unit to rounding already).
  bool given_quaternion = false;
  /// Matrix input: every output comes from R_AB.
  bool from_matrix() const { return source == RepresentationKind::matrix; }
};

/// What a repair did (reported by front ends: "--project moved the matrix by ...").
template <typename T>
struct ConversionReport {
  bool projected = false;   ///< `project` replaced the matrix M by its nearest rotation R
  T frobenius_distance{0};  ///< ‖M − R‖_F
  T max_entry_change{0};    ///< max |M − R| over the entries
  bool normalized = false;  ///< `normalize` divided the quaternion or the axis by its norm
  T input_norm{0};          ///< that norm
};

/// The values of one representation written out (count = value_count(); Euler and rpy also
/// carry the lock flag and the alternate solution, in the same unit).
template <typename T>
struct RepresentationValues {
  std::array<T, 9> values{};
  int count = 0;
  bool gimbal_lock = false;
  std::array<T, 3> alternate{};
};

namespace detail {

/// Shortest round-trip text of x, with −0 written as 0 (for messages and front ends).
template <typename T>
std::string number_text(const T& x) {
  auto v = value_of(x);
  if (v == 0) v = 0;
  return shortest(v);
}

template <typename T>
ConversionStatus fail(ConversionDiagnostic<T>* diag, ConversionStatus s) {
  if (diag) diag->status = s;
  return s;
}

}  // namespace detail

/// The modifiers of CONVENTIONS §5b with which `in`'s values are read under `o`
/// (input_modifiers.hpp: one rewrite of the values, shared with identify): o.inverse,
/// o.angles_by_axis, and the JPL convention of a JPL format (for in.hamilton()).
inline InputModifiers input_modifiers(const Representation& in, const ConversionOptions& o) {
  InputModifiers m;
  m.inverse = o.inverse;
  m.angles_by_axis = o.angles_by_axis;
  m.jpl = in.is_jpl();
  return m;
}

/// Checks the request before any value is looked at: `count` values for `in`, and options
/// that apply to it. Front ends call it before parsing the value texts, so that a wrong count
/// is reported as such; try_read_rotation calls it too.
inline ConversionStatus check_request(const Representation& in, std::size_t count, const ConversionOptions& o) {
  if (o.project && in.kind() != RepresentationKind::matrix) return ConversionStatus::project_not_applicable;
  if (o.normalize && !in.is_quaternion() && in.kind() != RepresentationKind::axis_angle)
    return ConversionStatus::normalize_not_applicable;
  if (check_input_modifiers(in.hamilton(), input_modifiers(in, o)) != InputModifierStatus::ok)
    return ConversionStatus::angles_by_axis_not_applicable;
  if (count != static_cast<std::size_t>(in.value_count())) return ConversionStatus::wrong_value_count;
  return ConversionStatus::ok;
}

/// The message for a failed conversion of values given as `in`: what was wrong, by how much,
/// and what to do — without any "rotkit::" prefix.
template <typename T>
std::string conversion_message(const Representation& in, const ConversionDiagnostic<T>& d,
                               const ConversionOptionNames& names = {}) {
  using detail::number_text;
  const std::string project(names.project), normalize(names.normalize), from(names.from),
      by_axis(names.angles_by_axis);
  const std::string largest = number_text(std::numeric_limits<detail::real_t<T>>::max());
  const auto tolerance_part = [&](const char* what, const char* norm_name) {
    const auto defect = std::fabs(detail::value_of(d.norm) - 1);
    return std::string("the ") + what + ": " + norm_name + " = " + number_text(d.norm) + ", |" + norm_name +
           " − 1| = " + number_text(defect) + " exceeds the tolerance " + number_text(unit_norm_tolerance<T>());
  };
  switch (d.status) {
    case ConversionStatus::ok: return "ok";
    case ConversionStatus::wrong_value_count:
      return from + " " + in.name() + " needs " + std::to_string(in.value_count()) + " values, got " +
             std::to_string(d.value_count) + " (expected " + in.layout() + ")";
    case ConversionStatus::project_not_applicable:
      return project + " applies to matrix input only (" + from + " matrix), not to " + from + " " + in.name();
    case ConversionStatus::normalize_not_applicable:
      return normalize + " applies to quaternion and axis-angle input only, not to " + from + " " + in.name() +
             (in.kind() == RepresentationKind::matrix ? " (for a matrix use " + project + ")" : "");
    case ConversionStatus::angles_by_axis_not_applicable: {
      InputModifiers m;
      m.angles_by_axis = true;
      return input_modifier_message(in, check_input_modifiers(in.hamilton(), m), by_axis);
    }
    case ConversionStatus::non_finite:
      return "value " + std::to_string(d.value_index + 1) + " (" + in.value_name(d.value_index) +
             ") is NaN or Inf; finite values are required";
    case ConversionStatus::not_a_rotation:
    case ConversionStatus::reflection: {
      const std::string measured = "max|MᵀM − I| = " + number_text(d.defect.orthonormality) + " (tolerance " +
                                   number_text(orthonormality_tolerance<T>()) + "), det M = " +
                                   number_text(d.defect.determinant);
      if (d.status == ConversionStatus::reflection)
        return "the matrix is not a rotation: " + measured + "; det < 0 means it is (close to) a reflection, "
               "which " + project + " cannot turn into a rotation. Check the handedness of its axes "
               "(e.g. a flipped sign) and the row-major order";
      return "the matrix is not a rotation: it is not orthonormal, " + measured + ". Pass " + project +
             " to use the nearest rotation (the distance moved is reported), or give the entries to full double "
             "precision";
    }
    case ConversionStatus::projection_failed: return project + " cannot repair this matrix: " + d.library_message;
    case ConversionStatus::zero_quaternion:
      return "the quaternion is zero; it represents no rotation (the identity is w x y z = 1 0 0 0), and " +
             normalize + " cannot fix it";
    case ConversionStatus::non_unit_quaternion:
      return tolerance_part("quaternion is not of unit norm", "‖q‖") + ". Pass " + normalize +
             " to divide it by its norm";
    case ConversionStatus::zero_axis:
      return "the axis is zero; an axis-angle rotation needs a unit axis (for no rotation use e.g. 1 0 0 0), and " +
             normalize + " cannot fix it";
    case ConversionStatus::non_unit_axis:
      return tolerance_part("axis is not a unit vector", "‖axis‖") + ". Pass " + normalize +
             " to divide it by its norm, or give angle × axis with " + from + " rotvec";
    case ConversionStatus::norm_overflow:
      if (in.kind() == RepresentationKind::matrix)
        return project + ": the distance from the matrix to its nearest rotation exceeds the largest double (the "
               "entries are near 1.8e308); scale the matrix down first (its nearest rotation does not depend on "
               "the scale)";
      return normalize + ": the norm of the " + (in.is_quaternion() ? "quaternion" : "axis") +
             " exceeds the largest double (" + largest + "); scale its components down first";
    case ConversionStatus::singular:
      return d.library_message.empty() ? "the rotation has no finite value as " + in.name() : d.library_message;
    case ConversionStatus::overflow:
      return d.library_message.empty() ? "the result overflows the largest double (" + largest + ")"
                                       : d.library_message;
  }
  return "unknown conversion status";
}

/// The status of a quaternion input from its measurement (UnitQuaternion::measure), the one
/// mapping the conversion engine and the batch engine share: non_finite, zero_quaternion
/// (refused even when normalizing), non_unit_quaternion (|‖q‖ − 1| > unit_norm_tolerance and
/// not normalizing), else ok. Never throws.
template <typename T>
ConversionStatus status_of(const QuaternionDefect<T>& d, bool normalize) {
  if (!d.finite) return ConversionStatus::non_finite;
  if (d.is_zero()) return ConversionStatus::zero_quaternion;
  if (normalize || d.is_unit(unit_norm_tolerance<T>())) return ConversionStatus::ok;
  return ConversionStatus::non_unit_quaternion;
}

/// The status of a matrix input from its measurement (RotationMatrix::measure): non_finite,
/// reflection (det < 0, by measure's reliable sign), not_a_rotation (max|MᵀM − I| >
/// orthonormality_tolerance, or det <= 0 otherwise), else ok. Never throws.
template <typename T>
ConversionStatus status_of(const RotationDefect<T>& d) {
  if (!d.finite) return ConversionStatus::non_finite;
  if (d.is_rotation(orthonormality_tolerance<T>())) return ConversionStatus::ok;
  return d.determinant_sign < 0 ? ConversionStatus::reflection : ConversionStatus::not_a_rotation;
}

/// Reads one quaternion input: checked (status_of its measurement) and, on ok, `q` is `raw`
/// itself or, with `normalize`, UnitQuaternion::normalized(raw). `measured` (when given)
/// receives the measurement. Never throws. try_read_rotation and the batch engine read every
/// quaternion through it.
template <typename T>
ConversionStatus try_read_quaternion(const Quaternion<T>& raw, bool normalize, UnitQuaternion<T>& q,
                                     QuaternionDefect<T>* measured = nullptr) {
  const QuaternionDefect<T> d = UnitQuaternion<T>::measure(raw);
  if (measured) *measured = d;
  const ConversionStatus s = status_of(d, normalize);
  if (s != ConversionStatus::ok) return s;
  q = normalize ? UnitQuaternion<T>::normalized(raw) : UnitQuaternion<T>::make_unchecked(raw);
  return ConversionStatus::ok;
}

/// Reads one matrix input (RotationMatrix's check, reflections told apart): on ok, `R` is M.
/// `measured` (when given) receives the measurement. Never throws. try_read_rotation and the
/// batch engine read every matrix through it.
template <typename T>
ConversionStatus try_read_rotation_matrix(const Eigen::Matrix<T, 3, 3>& M, RotationMatrix<T>& R,
                                          RotationDefect<T>* measured = nullptr) {
  const RotationDefect<T> d = RotationMatrix<T>::measure(M);
  if (measured) *measured = d;
  const ConversionStatus s = status_of(d);
  if (s == ConversionStatus::ok) R = RotationMatrix<T>::make_unchecked(M);
  return s;
}

namespace detail {
/// try_read_rotation's reading of the values as `in` writes them (Hamilton quaternions, angles
/// in sequence order), without the modifiers: try_read_rotation rewrites the values for those
/// first (apply_input_modifiers).
template <typename T>
ConversionStatus try_read_as_written(const Representation& in, const T* values, std::size_t count,
                                     const ConversionOptions& o, ConvertedRotation<T>& rot,
                                     ConversionReport<T>& report, ConversionDiagnostic<T>* diag) {
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  using Matrix3 = Eigen::Matrix<T, 3, 3>;
  const ConversionStatus request = check_request(in, count, o);
  if (request != ConversionStatus::ok) {
    if (diag) diag->value_count = count;
    return detail::fail(diag, request);
  }
  for (std::size_t n = 0; n < count; ++n)
    if (!detail::is_finite(values[n])) {
      if (diag) diag->value_index = static_cast<int>(n);
      return detail::fail(diag, ConversionStatus::non_finite);
    }
  const auto ang = [&o](const T& x) { return o.degrees ? deg_to_rad(x) : x; };
  report = ConversionReport<T>();
  rot.source = in.kind();
  rot.given_quaternion = false;
  // Every refusal below is decided by the library's non-throwing checks (try_nearest,
  // measure_axis, try_rotation_vector_deg_to_rad, measure_rotation_vector), so the throwing
  // functions called after them accept their arguments.
  switch (in.kind()) {
    case RepresentationKind::matrix: {
      Matrix3 M;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) M(i, j) = values[3 * i + j];
      if (o.project) {
        const NearestDefect<T> p = RotationMatrix<T>::try_nearest(M, rot.R_AB);
        if (!p.ok()) {
          if (diag) diag->library_message = p.message();
          return detail::fail(diag, ConversionStatus::projection_failed);
        }
        const Matrix3 D = M - rot.R_AB.matrix();
        // Eigen 3.4.0's stableNorm asserts on fixed-size matrices (Debug builds): the 9 entries as a vector.
        report.frobenius_distance = Eigen::Map<const Eigen::Matrix<T, 9, 1>>(D.data()).stableNorm();
        report.max_entry_change = D.cwiseAbs().maxCoeff();
        report.projected = true;
        if (!detail::is_finite(report.frobenius_distance)) return detail::fail(diag, ConversionStatus::norm_overflow);
      } else {
        // Only a negative determinant (measure's reliable sign) is a reflection; a positive or
        // zero one leaves the repair to nearest(), which refuses what it cannot repair.
        RotationDefect<T> d;
        const ConversionStatus s = try_read_rotation_matrix(M, rot.R_AB, &d);
        if (s != ConversionStatus::ok) {
          if (diag) diag->defect = d;
          return detail::fail(diag, s);
        }
      }
      rot.q_AB = UnitQuaternion<T>::from_rotation_matrix(rot.R_AB);
      return ConversionStatus::ok;
    }
    case RepresentationKind::quat_wxyz:
    case RepresentationKind::quat_xyzw: {
      const Quaternion<T> raw = in.is_scalar_first()
                                    ? Quaternion<T>::from_wxyz(values[0], values[1], values[2], values[3])
                                    : Quaternion<T>::from_xyzw(values[0], values[1], values[2], values[3]);
      QuaternionDefect<T> d;
      const ConversionStatus s = try_read_quaternion(raw, o.normalize, rot.q_AB, &d);
      const T n = d.norm;
      if (diag) diag->norm = n;
      if (s != ConversionStatus::ok) return detail::fail(diag, s);
      if (o.normalize) {
        if (!detail::is_finite(n)) return detail::fail(diag, ConversionStatus::norm_overflow);
        report.normalized = true;
        report.input_norm = n;
      }
      rot.given_quaternion = !o.normalize;
      rot.R_AB = rot.q_AB.to_rotation_matrix();
      return ConversionStatus::ok;
    }
    case RepresentationKind::rotvec: {
      const Vector3 v(values[0], values[1], values[2]);
      Vector3 r = v;
      // Finite values the library refuses: a vector in degrees too long to reduce, or one whose
      // length overflows or is too long to reduce modulo 2π.
      if (o.degrees && !try_rotation_vector_deg_to_rad(v, r, diag ? &diag->library_message : nullptr))
        return detail::fail(diag, ConversionStatus::overflow);
      const RotationVectorDefect<T> d = UnitQuaternion<T>::measure_rotation_vector(r);
      if (!d.is_valid()) {
        if (diag) diag->library_message = detail::rotation_vector_message(r, d, "the rotation vector");
        return detail::fail(diag, ConversionStatus::overflow);
      }
      rot.q_AB = UnitQuaternion<T>::from_rotation_vector(r);
      rot.R_AB = RotationMatrix<T>::from_rotation_vector(r);
      return ConversionStatus::ok;
    }
    case RepresentationKind::axis_angle: {
      const Vector3 axis(values[0], values[1], values[2]);
      const T angle = ang(values[3]);
      const AxisDefect<T> d = AxisAngle<T>::measure_axis(axis);
      const T n = d.norm;
      if (diag) diag->norm = n;
      if (d.is_zero()) return detail::fail(diag, ConversionStatus::zero_axis);
      if (!o.normalize && !d.is_unit(unit_norm_tolerance<T>()))
        return detail::fail(diag, ConversionStatus::non_unit_axis);
      const AxisAngle<T> aa = o.normalize ? AxisAngle<T>::normalized(axis, angle) : AxisAngle<T>(axis, angle);
      if (o.normalize) {
        if (!detail::is_finite(n)) return detail::fail(diag, ConversionStatus::norm_overflow);
        report.normalized = true;
        report.input_norm = n;
      }
      rot.q_AB = UnitQuaternion<T>::from_axis_angle(aa.axis(), aa.angle());
      rot.R_AB = RotationMatrix<T>::from_axis_angle(aa.axis(), aa.angle());
      return ConversionStatus::ok;
    }
    case RepresentationKind::euler: {
      const Vector3 a(ang(values[0]), ang(values[1]), ang(values[2]));
      rot.q_AB = euler_to_quaternion(in.sequence(), a);
      rot.R_AB = euler_to_rotation_matrix(in.sequence(), a);
      return ConversionStatus::ok;
    }
    case RepresentationKind::mrp:
    case RepresentationKind::gibbs: {
      const Vector3 p(values[0], values[1], values[2]);
      rot.q_AB = in.kind() == RepresentationKind::mrp ? mrp_to_quaternion(p) : gibbs_to_quaternion(p);
      rot.R_AB = rot.q_AB.to_rotation_matrix();
      return ConversionStatus::ok;
    }
    case RepresentationKind::rpy: {
      const T roll = ang(values[0]), pitch = ang(values[1]), yaw = ang(values[2]);
      rot.q_AB = euler_to_quaternion(sequences::ZYX, Vector3(yaw, pitch, roll));  // rpy is ZYX reversed
      rot.R_AB = rpy(roll, pitch, yaw);
      return ConversionStatus::ok;
    }
  }
  return detail::fail(diag, ConversionStatus::overflow);  // unreachable: every kind is handled
}
}  // namespace detail

/// Reads a rotation from `count` values of `in` (radians unless o.degrees). Does not throw for
/// any values: returns the status, and fills `*diag` (when given) for conversion_message().
/// On ok, `rot` holds the rotation R_AB and `report` what a repair did. The values are read
/// as CONVENTIONS §5b says, through apply_input_modifiers (input_modifiers.hpp, the rewrite
/// identify reads its hypotheses with): with o.angles_by_axis (Tait-Bryan euler-SEQ) as the
/// angles about x, y, z; with o.inverse, or for a JPL format, as R_BA (both: they cancel).
/// The checks, statuses and repairs are those of the values as given (a rewrite only permutes,
/// negates or transposes them; a non-finite value is named where it was given).
template <typename T>
ConversionStatus try_read_rotation(const Representation& in, const T* values, std::size_t count,
                                   const ConversionOptions& o, ConvertedRotation<T>& rot, ConversionReport<T>& report,
                                   ConversionDiagnostic<T>* diag = nullptr) {
  const InputModifiers m = input_modifiers(in, o);
  if (!m.any() || check_request(in, count, o) != ConversionStatus::ok)
    return detail::try_read_as_written(in.hamilton(), values, count, o, rot, report, diag);
  std::array<T, 9> rewritten{};
  const ModifiedInput mod = apply_input_modifiers(in.hamilton(), m, values, rewritten.data());
  const ConversionStatus s = detail::try_read_as_written(mod.representation, rewritten.data(), count, o, rot, report, diag);
  if (diag && s == ConversionStatus::non_finite && diag->value_index >= 0)
    diag->value_index = mod.source_index[static_cast<std::size_t>(diag->value_index)];
  return s;
}

/// Writes `rot` as the values of `out` (radians unless o.degrees; Euler and rpy with
/// o.policy at gimbal lock; quaternions canonical, w >= 0, a JPL format's the canonical
/// Hamilton quaternion of R_BA; mrp with |p| <= 1). o.inverse and o.angles_by_axis are input
/// modifiers: they do not change what is written (Euler angles in sequence order). Does not throw:
/// the status is ok, overflow if a value would not be finite, or singular for a representation
/// that is infinite at the rotation (gibbs at 180°).
template <typename T>
ConversionStatus try_write_rotation(const Representation& out, const ConvertedRotation<T>& rot,
                                    const ConversionOptions& o, RepresentationValues<T>& result,
                                    ConversionDiagnostic<T>* diag = nullptr) {
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  const auto out_ang = [&o](const T& x) { return o.degrees ? rad_to_deg(x) : x; };
  result = RepresentationValues<T>();
  result.count = out.value_count();
  const auto put3 = [&result, &out_ang](const Vector3& a) {
    for (int n = 0; n < 3; ++n) result.values[static_cast<std::size_t>(n)] = out_ang(a[n]);
  };
  const auto put_plain = [&result](const Vector3& a) {
    for (int n = 0; n < 3; ++n) result.values[static_cast<std::size_t>(n)] = a[n];
  };
  const auto put_solution = [&](const EulerSolution<T>& s) {
    put3(s.angles);
    for (int n = 0; n < 3; ++n) result.alternate[static_cast<std::size_t>(n)] = out_ang(s.alternate[n]);
    result.gimbal_lock = s.gimbal_lock;
  };
  try {
    switch (out.kind()) {
      case RepresentationKind::matrix:
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) result.values[static_cast<std::size_t>(3 * i + j)] = rot.R_AB(i, j);
        break;
      case RepresentationKind::quat_wxyz:
      case RepresentationKind::quat_xyzw: {
        // A quaternion given within tolerance is written normalized, unless it is unit to rounding
        // already (|‖q‖ − 1| <= 4 eps, the drift UnitQuaternion's product tolerates: 8 eps in ‖q‖²),
        // which is written as given.
        const bool renormalize =
            rot.given_quaternion &&
            std::fabs(detail::value_of(rot.q_AB.quaternion().norm()) - 1) > 4 * detail::eps<T>();
        const UnitQuaternion<T> q_AB = renormalize ? UnitQuaternion<T>::normalized(rot.q_AB.quaternion()) : rot.q_AB;
        // A JPL quaternion of R_AB is the Hamilton quaternion of R_BA (CONVENTIONS §5b).
        const UnitQuaternion<T> q = (out.is_jpl() ? q_AB.inverse() : q_AB).canonical();
        const Eigen::Matrix<T, 4, 1> c = out.is_scalar_first() ? q.coeffs_wxyz() : q.coeffs_xyzw();
        for (int n = 0; n < 4; ++n) result.values[static_cast<std::size_t>(n)] = c[n];
        break;
      }
      case RepresentationKind::rotvec: {
        const Vector3 r = rot.from_matrix() ? rot.R_AB.to_rotation_vector() : rot.q_AB.to_rotation_vector();
        const Vector3 v = o.degrees ? rotation_vector_rad_to_deg(r) : r;
        for (int n = 0; n < 3; ++n) result.values[static_cast<std::size_t>(n)] = v[n];
        break;
      }
      case RepresentationKind::axis_angle: {
        const AxisAngle<T> aa =
            rot.from_matrix() ? AxisAngle<T>::from_rotation_matrix(rot.R_AB) : AxisAngle<T>::from_quaternion(rot.q_AB);
        for (int n = 0; n < 3; ++n) result.values[static_cast<std::size_t>(n)] = aa.axis()[n];
        result.values[3] = out_ang(aa.angle());
        break;
      }
      case RepresentationKind::euler:
        put_solution(rot.from_matrix() ? euler_from_rotation_matrix(rot.R_AB, out.sequence(), o.policy)
                                       : euler_from_quaternion(rot.q_AB, out.sequence(), o.policy));
        break;
      case RepresentationKind::mrp:
        put_plain(rot.from_matrix() ? mrp_from_rotation_matrix(rot.R_AB) : mrp_from_quaternion(rot.q_AB));
        break;
      case RepresentationKind::gibbs:
        put_plain(rot.from_matrix() ? gibbs_from_rotation_matrix(rot.R_AB) : gibbs_from_quaternion(rot.q_AB));
        break;
      case RepresentationKind::rpy: {
        const RollPitchYaw<T> s = rot.from_matrix() ? to_rpy(rot.R_AB, o.policy) : to_rpy(rot.q_AB, o.policy);
        put3(s.vector());
        const Vector3 alt = s.alternate.vector();
        for (int n = 0; n < 3; ++n) result.alternate[static_cast<std::size_t>(n)] = out_ang(alt[n]);
        result.gimbal_lock = s.gimbal_lock;
        break;
      }
    }
  } catch (const invalid_input& e) {
    if (diag) diag->library_message = e.message();
    return detail::fail(diag, ConversionStatus::overflow);
  } catch (const singular_configuration& e) {  // gibbs at 180°
    if (diag) diag->library_message = e.message();
    return detail::fail(diag, ConversionStatus::singular);
  }
  for (int n = 0; n < result.count; ++n)
    if (!detail::is_finite(result.values[static_cast<std::size_t>(n)])) return detail::fail(diag, ConversionStatus::overflow);
  for (const T& a : result.alternate)
    if (!detail::is_finite(a)) return detail::fail(diag, ConversionStatus::overflow);
  return ConversionStatus::ok;
}

namespace detail {
// The scalar API's bodies; `who` is the public function the caller called (convert names
// itself, not the read_rotation / write_rotation it is made of).
template <typename T>
ConvertedRotation<T> read_rotation(const Representation& in, const std::vector<T>& values, const ConversionOptions& o,
                                   ConversionReport<T>* report, const char* who) {
  ConvertedRotation<T> rot;
  ConversionReport<T> rep;
  ConversionDiagnostic<T> diag;
  const ConversionStatus s = try_read_rotation(in, values.data(), values.size(), o, rot, rep, &diag);
  if (s != ConversionStatus::ok) throw conversion_error(who, conversion_message(in, diag), s);
  if (report) *report = rep;
  return rot;
}

template <typename T>
RepresentationValues<T> write_rotation(const Representation& out, const ConvertedRotation<T>& rot,
                                       const ConversionOptions& o, const char* who) {
  RepresentationValues<T> v;
  ConversionDiagnostic<T> diag;
  const ConversionStatus s = try_write_rotation(out, rot, o, v, &diag);
  if (s != ConversionStatus::ok) throw conversion_error(who, conversion_message(out, diag), s);
  return v;
}
}  // namespace detail

/// try_read_rotation as the scalar API: the rotation, or conversion_error with the message
/// (ConversionOptionNames' default spelling) and the status.
template <typename T>
ConvertedRotation<T> read_rotation(const Representation& in, const std::vector<T>& values, const ConversionOptions& o,
                                   ConversionReport<T>* report = nullptr) {
  return detail::read_rotation<T>(in, values, o, report, "read_rotation");
}

/// try_write_rotation as the scalar API. @throws conversion_error (overflow).
template <typename T>
RepresentationValues<T> write_rotation(const Representation& out, const ConvertedRotation<T>& rot,
                                       const ConversionOptions& o) {
  return detail::write_rotation<T>(out, rot, o, "write_rotation");
}

/// The values of `in` converted to `out` (e.g. convert(Representation::from_name("euler-ZYX"),
/// {0.1, 0.2, 0.3}, Representation::from_name("quat-wxyz"))). @throws conversion_error.
template <typename T>
RepresentationValues<T> convert(const Representation& in, const std::vector<T>& values, const Representation& out,
                                const ConversionOptions& o = {}) {
  return detail::write_rotation<T>(out, detail::read_rotation<T>(in, values, o, nullptr, "convert"), o, "convert");
}

}  // namespace rotkit
