// rotkit — the table of rotation representations shared by every front end (the CLI, the
// coming batch engine and `rotkit batch`, the Python module).
//
// Conventions: docs/CONVENTIONS.md §1–§5 (and §5a for arrays). A representation is named as
// a user types it and has a fixed number of values in a fixed order:
//
//   name         values  value names (CSV headers, help)        angles
//   matrix       9       r11 r12 r13 r21 r22 r23 r31 r32 r33    none   (row-major R_AB)
//   quat-wxyz    4       qw qx qy qz                            none   (scalar first)
//   quat-xyzw    4       qx qy qz qw                            none   (scalar last)
//   quat-wxyz-jpl 4      qw qx qy qz                            none   (JPL, scalar first)
//   quat-xyzw-jpl 4      qx qy qz qw                            none   (JPL, scalar last)
//   rotvec       3       rx ry rz                               all three (its length is the angle)
//   axis-angle   4       ax ay az angle                         angle
//   mrp          3       px py pz                               none   (tan(θ/4) n, |p| <= 1 on output)
//   gibbs        3       gx gy gz                               none   (tan(θ/2) n, refused at θ = π)
//   euler-SEQ    3       SEQ_1 SEQ_2 SEQ_3 (e.g. ZYX_1 ZYX_2 ZYX_3)  all three (in the order SEQ is written)
//   rpy          3       roll pitch yaw                         all three
//
// The JPL formats (CONVENTIONS §5b) are the same four numbers under the JPL product (i j k = +1):
// their rotation matrix is the transpose of the Hamilton one, so a JPL quaternion is the
// Hamilton quaternion of the inverse rotation (quat-xyzw-jpl = quat-xyzw read with
// ConversionOptions::inverse). They are the quaternion kinds with is_jpl() set (kind() is
// quat_wxyz / quat_xyzw: code that reads quaternions by kind must ask is_jpl(), as the
// conversion engine does). They are read and written (written: the canonical Hamilton
// quaternion of R_BA), but not part of Representation::all() (`--to all`), where they would
// only repeat quat-wxyz / quat-xyzw of the inverse.
//
// euler-SEQ exists for each of the 24 sequences (euler-ZYX intrinsic, euler-zxz extrinsic, ...;
// CONVENTIONS §2). Angles are radians, or degrees where a front end asks for them
// (ConversionOptions::degrees, conversion.hpp). How to build a rotation from the values and
// how to write one out is conversion.hpp; this header is the names, counts and texts only,
// so that a representation added here exists in every front end.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "errors.hpp"
#include "euler.hpp"

namespace rotkit {

/// The families of representations (euler stands for all 24 sequences).
enum class RepresentationKind { matrix, quat_wxyz, quat_xyzw, rotvec, axis_angle, euler, rpy, mrp, gibbs };

/// One family of the table: everything that does not depend on an Euler sequence.
struct RepresentationFamily {
  RepresentationKind kind;
  std::string_view name;         ///< as typed; "euler-SEQ" for the Euler family
  int value_count;               ///< 3, 4 or 9
  /// The help text of the family (values, then what they mean). A '\n' marks where a front
  /// end that wraps at ~90 columns starts a continuation line.
  std::string_view help;
};

/// The families, in the order help lists them.
inline const std::array<RepresentationFamily, 9>& representation_families() {
  static const std::array<RepresentationFamily, 9> table = {{
      {RepresentationKind::matrix, "matrix", 9,
       "9 numbers r11 r12 r13 r21 r22 r23 r31 r32 r33 (row-major) of R_AB, whose\n"
       "columns are frame B's axes in frame A (CONVENTIONS §1)"},
      {RepresentationKind::quat_wxyz, "quat-wxyz", 4,
       "w x y z  Hamilton unit quaternion, scalar first (Eigen/Drake order)"},
      {RepresentationKind::quat_xyzw, "quat-xyzw", 4, "x y z w  scalar last (ROS / scipy order)"},
      {RepresentationKind::rotvec, "rotvec", 3, "x y z    rotation vector = angle × unit axis (exp/log map)"},
      {RepresentationKind::axis_angle, "axis-angle", 4, "x y z a  unit axis, then the angle"},
      {RepresentationKind::mrp, "mrp", 3,
       "x y z    modified Rodrigues parameters tan(angle/4) × unit axis; output has\n"
       "|p| <= 1 (the shadow -p/|p|² is the same rotation); any p is accepted"},
      {RepresentationKind::gibbs, "gibbs", 3,
       "x y z    Gibbs (Rodrigues) vector tan(angle/2) × unit axis; infinite at 180°,\n"
       "where it is refused (in --to all: null in JSON, 'undefined' in the table)"},
      {RepresentationKind::euler, "euler-SEQ", 3,
       "a b c    Euler angles in the order SEQ is written; SEQ is one of the 24\n"
       "sequences: upper case = intrinsic (about the moving axes), lower case =\n"
       "extrinsic (fixed axes), e.g. euler-ZYX = Rz(a) Ry(b) Rx(c) = euler-xyz (c b a);\n"
       "Tait-Bryan XYZ YZX ZXY XZY ZYX YXZ, proper Euler ZXZ XYX YZY ZYZ XZX YXY"},
      {RepresentationKind::rpy, "rpy", 3,
       "roll pitch yaw = Rz(yaw) Ry(pitch) Rx(roll), i.e. euler-ZYX (yaw, pitch, roll)"},
  }};
  return table;
}

/// The JPL quaternion formats (CONVENTIONS §5b): the quaternion kinds read as JPL, named
/// "quat-wxyz-jpl" / "quat-xyzw-jpl"; help and messages list them after quat-xyzw.
inline const std::array<RepresentationFamily, 2>& jpl_representations() {
  static const std::array<RepresentationFamily, 2> table = {{
      {RepresentationKind::quat_wxyz, "quat-wxyz-jpl", 4,
       "w x y z  JPL quaternion (product i j k = +1), scalar first: its matrix is the\n"
       "transpose of the Hamilton one, so it equals quat-wxyz with --inverse (CONVENTIONS §5b)"},
      {RepresentationKind::quat_xyzw, "quat-xyzw-jpl", 4,
       "x y z w  JPL quaternion, scalar last (Trawny-Roumeliotis q1 q2 q3 q4); equals\n"
       "quat-xyzw with --inverse"},
  }};
  return table;
}

/// The names of every representation for messages: "matrix, quat-wxyz, quat-xyzw,
/// quat-wxyz-jpl, quat-xyzw-jpl, rotvec, axis-angle, euler-SEQ (SEQ one of the 24 sequences,
/// e.g. euler-ZYX, euler-zxz), rpy".
inline std::string representation_names() {
  std::string out;
  for (const RepresentationFamily& f : representation_families()) {
    if (!out.empty()) out += ", ";
    out += f.name;
    if (f.kind == RepresentationKind::euler) out += " (SEQ one of the 24 sequences, e.g. euler-ZYX, euler-zxz)";
    if (f.kind == RepresentationKind::quat_xyzw)
      for (const RepresentationFamily& j : jpl_representations()) out += ", " + std::string(j.name);
  }
  return out;
}

/// One representation of the table: a family, and for euler-SEQ its sequence.
class Representation {
 public:
  /// The outcome of looking a name up (Representation::lookup).
  enum class Lookup {
    found,             ///< `representation` is the one named
    unknown_name,      ///< not a name of the table
    invalid_sequence,  ///< "euler-" followed by a string that is not one of the 24 sequences
  };
  struct LookupResult;

  /// Looks a name up as typed ("matrix", "quat-xyzw", "euler-ZYX", "rpy", ...). Does not
  /// throw for any name; for invalid_sequence `message` is the EulerSequence message (what is
  /// wrong with the sequence and how to write one).
  static LookupResult lookup(std::string_view name);

  /// The representation `name`. @throws invalid_input for an unknown name,
  ///   invalid_euler_sequence for "euler-" and a malformed sequence.
  static Representation from_name(std::string_view name);

  /// The representations of a family other than euler, and euler-SEQ for `seq`.
  static Representation of(RepresentationKind kind) { return Representation(kind, EulerSequence("ZYX")); }
  static Representation euler(const EulerSequence& seq) { return Representation(RepresentationKind::euler, seq); }
  /// quat-wxyz-jpl (kind quat_wxyz) or quat-xyzw-jpl (quat_xyzw). @throws invalid_input for
  /// another kind (JPL is a quaternion product convention).
  static Representation jpl(RepresentationKind quaternion_kind) {
    if (quaternion_kind != RepresentationKind::quat_wxyz && quaternion_kind != RepresentationKind::quat_xyzw)
      throw invalid_input("Representation::jpl", "the JPL convention applies to quaternions (quat_wxyz, quat_xyzw) only");
    Representation r = of(quaternion_kind);
    r.jpl_ = true;
    return r;
  }

  /// Every representation, in the order of `rotkit convert --to all`: matrix, quat-wxyz,
  /// quat-xyzw, rotvec, axis-angle, mrp, gibbs, rpy, then euler-SEQ for EulerSequence::all() (the 12
  /// intrinsic sequences, then the 12 extrinsic ones). Not the JPL formats (see the file comment).
  static std::vector<Representation> all() {
    std::vector<Representation> out;
    for (RepresentationKind k : {RepresentationKind::matrix, RepresentationKind::quat_wxyz, RepresentationKind::quat_xyzw,
                                 RepresentationKind::rotvec, RepresentationKind::axis_angle, RepresentationKind::mrp,
                                 RepresentationKind::gibbs, RepresentationKind::rpy})
      out.push_back(of(k));
    for (const EulerSequence& s : EulerSequence::all()) out.push_back(euler(s));
    return out;
  }

  RepresentationKind kind() const { return kind_; }
  /// The Euler sequence (euler-SEQ; "ZYX" for rpy, whose angles are ZYX's reversed).
  const EulerSequence& sequence() const { return seq_; }
  const RepresentationFamily& family() const {
    if (jpl_)
      for (const RepresentationFamily& f : jpl_representations())
        if (f.kind == kind_) return f;
    for (const RepresentationFamily& f : representation_families())
      if (f.kind == kind_) return f;
    return representation_families()[0];  // unreachable: every kind has a family
  }
  /// Any of the four quaternion formats (Hamilton or JPL, either order).
  bool is_quaternion() const { return kind_ == RepresentationKind::quat_wxyz || kind_ == RepresentationKind::quat_xyzw; }
  /// A JPL quaternion format (CONVENTIONS §5b): read and written as the Hamilton quaternion of R_BA.
  bool is_jpl() const { return jpl_; }
  /// A quaternion format with the scalar first (quat-wxyz, quat-wxyz-jpl).
  bool is_scalar_first() const { return kind_ == RepresentationKind::quat_wxyz; }
  /// The same format with the Hamilton product (itself for every other format).
  Representation hamilton() const {
    Representation r = *this;
    r.jpl_ = false;
    return r;
  }
  /// Euler and rpy results carry a gimbal-lock flag and an alternate solution.
  bool has_euler_solution() const { return kind_ == RepresentationKind::euler || kind_ == RepresentationKind::rpy; }

  /// The name as typed: "matrix", "euler-ZYX", ...
  std::string name() const {
    return kind_ == RepresentationKind::euler ? "euler-" + seq_.to_string() : std::string(family().name);
  }
  /// Number of values: 9 (matrix), 4 (quaternions, axis-angle) or 3.
  int value_count() const { return family().value_count; }
  /// The name of value n (0-based; see the file comment): r11..r33, qw qx qy qz, qx qy qz qw,
  /// rx ry rz, ax ay az angle, SEQ_1 SEQ_2 SEQ_3, roll pitch yaw, px py pz (mrp), gx gy gz (gibbs).
  std::string value_name(int n) const {
    static const char* const matrix[9] = {"r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33"};
    static const char* const wxyz[4] = {"qw", "qx", "qy", "qz"};
    static const char* const xyzw[4] = {"qx", "qy", "qz", "qw"};
    static const char* const rotvec[3] = {"rx", "ry", "rz"};
    static const char* const axis_angle[4] = {"ax", "ay", "az", "angle"};
    static const char* const rpy[3] = {"roll", "pitch", "yaw"};
    static const char* const mrp[3] = {"px", "py", "pz"};
    static const char* const gibbs[3] = {"gx", "gy", "gz"};
    if (n < 0 || n >= value_count()) return std::string();
    switch (kind_) {
      case RepresentationKind::matrix: return matrix[n];
      case RepresentationKind::quat_wxyz: return wxyz[n];
      case RepresentationKind::quat_xyzw: return xyzw[n];
      case RepresentationKind::rotvec: return rotvec[n];
      case RepresentationKind::axis_angle: return axis_angle[n];
      case RepresentationKind::euler: return seq_.to_string() + "_" + std::to_string(n + 1);
      case RepresentationKind::rpy: return rpy[n];
      case RepresentationKind::mrp: return mrp[n];
      case RepresentationKind::gibbs: return gibbs[n];
    }
    return std::string();
  }
  /// All value names, in order.
  std::vector<std::string> value_names() const {
    std::vector<std::string> out;
    for (int n = 0; n < value_count(); ++n) out.push_back(value_name(n));
    return out;
  }
  /// Is value n an angle (radians, or degrees where asked for)? For rotvec all three
  /// components are, since its length is the angle.
  bool is_angle(int n) const {
    if (n < 0 || n >= value_count()) return false;
    switch (kind_) {
      case RepresentationKind::matrix:
      case RepresentationKind::quat_wxyz:
      case RepresentationKind::quat_xyzw:
      case RepresentationKind::mrp:
      case RepresentationKind::gibbs: return false;
      case RepresentationKind::axis_angle: return n == 3;
      default: return true;
    }
  }
  /// The values in words, for "needs N values (expected ...)": "w x y z", "axis x y z, then
  /// the angle", "three angles, in the order the sequence ZYX is written", ...
  std::string layout() const {
    switch (kind_) {
      case RepresentationKind::matrix: return "r11 r12 r13 r21 r22 r23 r31 r32 r33, row-major";
      case RepresentationKind::quat_wxyz: return jpl_ ? "w x y z (JPL)" : "w x y z";
      case RepresentationKind::quat_xyzw: return jpl_ ? "x y z w (JPL)" : "x y z w";
      case RepresentationKind::rotvec: return "x y z";
      case RepresentationKind::axis_angle: return "axis x y z, then the angle";
      case RepresentationKind::rpy: return "roll pitch yaw";
      case RepresentationKind::mrp:
      case RepresentationKind::gibbs: return "x y z";
      case RepresentationKind::euler:
        return "three angles, in the order the sequence " + seq_.to_string() + " is written";
    }
    return std::string();
  }
  /// A one-line heading for printed values, with the unit of the angles ("rad" or "deg"):
  /// "matrix (R_AB, row-major)", "euler-ZYX (intrinsic Z-Y-X, deg)", ...
  std::string heading(bool degrees) const {
    const std::string unit = degrees ? "deg" : "rad";
    switch (kind_) {
      case RepresentationKind::matrix: return "matrix (R_AB, row-major)";
      case RepresentationKind::quat_wxyz:
        return jpl_ ? "quat-wxyz-jpl (w, x, y, z; JPL = Hamilton of R_BA; w >= 0)"
                    : "quat-wxyz (w, x, y, z; canonical, w >= 0)";
      case RepresentationKind::quat_xyzw:
        return jpl_ ? "quat-xyzw-jpl (x, y, z, w; JPL = Hamilton of R_BA; w >= 0)"
                    : "quat-xyzw (x, y, z, w; canonical, w >= 0)";
      case RepresentationKind::rotvec: return "rotvec (x, y, z; length = angle in " + unit + ")";
      case RepresentationKind::axis_angle: return "axis-angle";
      case RepresentationKind::rpy: return "rpy (roll, pitch, yaw in " + unit + "; = euler-ZYX (yaw, pitch, roll))";
      case RepresentationKind::mrp: return "mrp (x, y, z = tan(angle/4) × axis; |p| <= 1)";
      case RepresentationKind::gibbs: return "gibbs (x, y, z = tan(angle/2) × axis)";
      case RepresentationKind::euler: {
        const std::string s = seq_.to_string();
        return name() + " (" + (seq_.is_intrinsic() ? "intrinsic" : "extrinsic") + " " + s.substr(0, 1) + "-" +
               s.substr(1, 1) + "-" + s.substr(2, 1) + ", " + unit + ")";
      }
    }
    return std::string();
  }
  /// At gimbal lock: which outer angles only have a defined sum or difference ("first/third",
  /// for rpy "roll/yaw"), and which one `policy` sets to 0 ("first angle", "third angle";
  /// for rpy "yaw" or "roll", since rpy is ZYX reversed).
  std::string lock_pair() const { return kind_ == RepresentationKind::rpy ? "roll/yaw" : "first/third"; }
  std::string zeroed_at_lock(GimbalLockPolicy policy) const {
    const bool third = policy == GimbalLockPolicy::zero_third;
    if (kind_ == RepresentationKind::rpy) return third ? "roll" : "yaw";
    return third ? "third angle" : "first angle";
  }

  bool operator==(const Representation& o) const {
    return kind_ == o.kind_ && jpl_ == o.jpl_ && (kind_ != RepresentationKind::euler || seq_ == o.seq_);
  }
  bool operator!=(const Representation& o) const { return !(*this == o); }

 private:
  Representation(RepresentationKind kind, const EulerSequence& seq) : kind_(kind), seq_(seq) {}

  RepresentationKind kind_;
  EulerSequence seq_;
  bool jpl_ = false;  // quaternion kinds: the JPL product convention (jpl_representations())
};

struct Representation::LookupResult {
  Lookup status = Lookup::unknown_name;
  Representation representation = Representation::of(RepresentationKind::matrix);  ///< valid when found
  std::string message;  ///< invalid_sequence: what is wrong with the sequence
};

inline Representation::LookupResult Representation::lookup(std::string_view name) {
  LookupResult r;
  for (const RepresentationFamily& f : representation_families())
    if (f.kind != RepresentationKind::euler && name == f.name) {
      r.status = Lookup::found;
      r.representation = of(f.kind);
      return r;
    }
  for (const RepresentationFamily& f : jpl_representations())
    if (name == f.name) {
      r.status = Lookup::found;
      r.representation = jpl(f.kind);
      return r;
    }
  constexpr std::string_view euler_prefix = "euler-";
  if (name.substr(0, euler_prefix.size()) == euler_prefix) {
    try {
      r.representation = euler(EulerSequence(name.substr(euler_prefix.size())));
      r.status = Lookup::found;
    } catch (const invalid_euler_sequence& e) {
      r.status = Lookup::invalid_sequence;
      r.message = e.message();
    }
  }
  return r;
}

inline Representation Representation::from_name(std::string_view name) {
  LookupResult r = lookup(name);
  if (r.status == Lookup::invalid_sequence) throw invalid_euler_sequence("Representation::from_name", r.message);
  if (r.status == Lookup::unknown_name)
    throw invalid_input("Representation::from_name",
                        "unknown representation '" + std::string(name) + "'; expected one of " + representation_names());
  return r.representation;
}

}  // namespace rotkit
