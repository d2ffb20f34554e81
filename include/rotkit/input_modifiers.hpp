// rotkit — reading other programs' conventions (CONVENTIONS §5b): the input modifiers
// `--inverse` and `--angles-by-axis` and JPL quaternions, as one rewrite of the values into
// an equivalent input of the table (representation.hpp) that the conversion engine reads as
// it reads everything else.
//
// Each modifier is exact value surgery (a permutation, a sign change, a transposition), so a
// modified read is the ordinary read of the rewritten values and inherits every check, status
// and message of the conversion engine:
//   - inverse (the values describe R_BA = R_ABᵀ; reading returns R_AB): matrix → its
//     transpose; quaternion → its conjugate (w, −x, −y, −z); rotvec, mrp, gibbs → negated;
//     axis-angle → the negated axis with the same angle; euler-SEQ → the negated angles of the
//     case-flipped sequence (CONVENTIONS §5b: the inverse of euler-ZYX(a, b, c) is
//     euler-zyx(−a, −b, −c)); rpy (= euler-ZYX(yaw, pitch, roll)) → euler-zyx(−yaw, −pitch, −roll);
//   - angles by axis (Tait–Bryan euler-SEQ only): the values are the angles about x, y, z;
//     they are permuted into the order SEQ is written;
//   - JPL (quaternions only): C(q) = R_H(q)ᵀ, so a JPL quaternion is the Hamilton quaternion
//     of the inverse rotation: JPL toggles `inverse` (JPL with inverse reads as Hamilton).
// Header-only, no allocation, never throws: the conversion engine and the batch engine can call
// it per element, and identify (identify.hpp) reads its hypotheses through it.
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "euler.hpp"
#include "representation.hpp"

namespace rotkit {

/// How the values of a representation are to be taken (CONVENTIONS §5b). All false: as the
/// table says (representation.hpp).
struct InputModifiers {
  bool inverse = false;         ///< the values describe the inverse rotation R_BA (passive, transposed)
  bool angles_by_axis = false;  ///< Tait–Bryan euler-SEQ: the values are the angles about x, y, z
  bool jpl = false;             ///< quaternions: JPL product convention (≡ Hamilton of the inverse)
  bool any() const { return inverse || angles_by_axis || jpl; }
};

/// Whether modifiers apply to a representation.
enum class InputModifierStatus {
  ok,
  by_axis_not_tait_bryan,  ///< angles_by_axis for a proper-Euler sequence (it repeats an axis)
  by_axis_not_euler,       ///< angles_by_axis for a representation other than euler-SEQ (rpy is by axis already)
  jpl_not_quaternion,      ///< jpl for a representation other than a quaternion
};

/// The modifiers' check for `in` (never throws).
inline InputModifierStatus check_input_modifiers(const Representation& in, const InputModifiers& m) {
  if (m.jpl && !in.is_quaternion()) return InputModifierStatus::jpl_not_quaternion;
  if (m.angles_by_axis) {
    if (in.kind() != RepresentationKind::euler) return InputModifierStatus::by_axis_not_euler;
    if (in.sequence().is_proper_euler()) return InputModifierStatus::by_axis_not_tait_bryan;
  }
  return InputModifierStatus::ok;
}

/// The message for a failed check, naming the options by `by_axis_flag` / `jpl_name` (the CLI's
/// spelling by default). "ok" for ok.
inline std::string input_modifier_message(const Representation& in, InputModifierStatus s,
                                          const std::string& by_axis_flag = "--angles-by-axis") {
  switch (s) {
    case InputModifierStatus::ok: return "ok";
    case InputModifierStatus::by_axis_not_tait_bryan:
      return by_axis_flag + " applies to Tait–Bryan sequences only; " + in.name() +
             " is a proper-Euler sequence (it repeats an axis), whose angles have no per-axis order";
    case InputModifierStatus::by_axis_not_euler:
      return by_axis_flag + " applies to euler-SEQ input only (Tait–Bryan sequences), not to " + in.name() +
             (in.kind() == RepresentationKind::rpy ? " (rpy is stored by axis already: roll, pitch, yaw)" : "");
    case InputModifierStatus::jpl_not_quaternion:
      return "the JPL product convention applies to quaternions only, not to " + in.name();
  }
  return "unknown";
}

/// The values rewritten for the conversion engine: read `values_out` (count() values) as
/// `representation` with the caller's ConversionOptions (units unchanged) and the result is
/// the rotation the modified values describe, R_AB.
struct ModifiedInput {
  Representation representation = Representation::of(RepresentationKind::matrix);
  /// source_index[k] = the index of the given value that rewritten value k comes from (to name
  /// the value the user typed in a message about value k, e.g. non_finite).
  std::array<int, 9> source_index{{0, 1, 2, 3, 4, 5, 6, 7, 8}};
  InputModifierStatus status = InputModifierStatus::ok;
};

/// Rewrites `values` (in.value_count() of them, as given) into `values_out` (may be `values`,
/// in place) so that reading `values_out` as the returned representation gives the rotation
/// the values describe under `m` (file comment). Exact: only permutations, sign changes and
/// transpositions. On a failed check (status != ok) `values_out` is a copy of `values` and the
/// representation is `in`. Never throws; NaN and Inf are carried through for the engine to
/// refuse.
template <typename T>
ModifiedInput apply_input_modifiers(const Representation& in, const InputModifiers& m, const T* values,
                                    T* values_out) {
  ModifiedInput r;
  r.representation = in;
  const int n = in.value_count();
  std::array<T, 9> v{};
  for (int k = 0; k < n; ++k) v[static_cast<std::size_t>(k)] = values[k];
  r.status = check_input_modifiers(in, m);
  if (r.status != InputModifierStatus::ok) {
    for (int k = 0; k < n; ++k) values_out[k] = v[static_cast<std::size_t>(k)];
    return r;
  }
  std::array<T, 9> o = v;
  std::array<int, 9> src{{0, 1, 2, 3, 4, 5, 6, 7, 8}};
  Representation rep = in;
  const bool inverse = m.inverse != m.jpl;  // JPL = Hamilton of the inverse (CONVENTIONS §5b)
  if (rep.kind() == RepresentationKind::euler && m.angles_by_axis) {
    for (int k = 0; k < 3; ++k) {
      const int a = rep.sequence().axis(k);
      o[static_cast<std::size_t>(k)] = v[static_cast<std::size_t>(a)];
      src[static_cast<std::size_t>(k)] = a;
    }
  }
  if (inverse) {
    switch (rep.kind()) {
      case RepresentationKind::matrix: {
        const std::array<T, 9> w = o;
        const std::array<int, 9> s = src;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) {
            o[static_cast<std::size_t>(3 * i + j)] = w[static_cast<std::size_t>(3 * j + i)];
            src[static_cast<std::size_t>(3 * i + j)] = s[static_cast<std::size_t>(3 * j + i)];
          }
        break;
      }
      case RepresentationKind::quat_wxyz:
        for (int k = 1; k < 4; ++k) o[static_cast<std::size_t>(k)] = -o[static_cast<std::size_t>(k)];
        break;
      case RepresentationKind::quat_xyzw:
      case RepresentationKind::axis_angle:
        for (int k = 0; k < 3; ++k) o[static_cast<std::size_t>(k)] = -o[static_cast<std::size_t>(k)];
        break;
      case RepresentationKind::rotvec:
      case RepresentationKind::mrp:
      case RepresentationKind::gibbs:
        for (int k = 0; k < 3; ++k) o[static_cast<std::size_t>(k)] = -o[static_cast<std::size_t>(k)];
        break;
      case RepresentationKind::euler: {
        std::string s = rep.sequence().to_string();
        for (char& c : s) c = static_cast<char>(c >= 'x' ? c - 'x' + 'X' : c - 'X' + 'x');
        rep = Representation::euler(EulerSequence(s));
        for (int k = 0; k < 3; ++k) o[static_cast<std::size_t>(k)] = -o[static_cast<std::size_t>(k)];
        break;
      }
      case RepresentationKind::rpy: {
        // rpy(roll, pitch, yaw) = euler-ZYX(yaw, pitch, roll); its inverse is euler-zyx(−yaw, −pitch, −roll).
        rep = Representation::euler(EulerSequence("zyx"));
        const std::array<T, 9> w = o;
        for (int k = 0; k < 3; ++k) {
          o[static_cast<std::size_t>(k)] = -w[static_cast<std::size_t>(2 - k)];
          src[static_cast<std::size_t>(k)] = 2 - k;
        }
        break;
      }
    }
  }
  for (int k = 0; k < n; ++k) values_out[k] = o[static_cast<std::size_t>(k)];
  r.representation = rep;
  r.source_index = src;
  return r;
}

}  // namespace rotkit
