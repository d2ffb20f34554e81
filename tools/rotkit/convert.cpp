// rotkit convert: one rotation, given in one representation, printed in others.
//
//   rotkit convert --from FORMAT --to FORMAT[,FORMAT...] [--deg] [--json] VALUES...
//
// Every conversion goes through rotkit's most direct path (CONVENTIONS §1–§5): a matrix input
// is validated (or, with --project, replaced by its nearest rotation) and every output is
// computed from the matrix (euler_from_rotation_matrix, to_rpy, Shepperd's quaternion, ...);
// every other input is turned into a unit quaternion by its own formula (euler_to_quaternion,
// from_rotation_vector, ...) and the outputs other than the matrix come from that quaternion
// (euler_from_quaternion, ...), while the matrix output is computed directly from the input
// (euler_to_rotation_matrix, rpy, from_rotation_vector, ...).
#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <rotkit/rotkit.hpp>

#include "common.hpp"

namespace rotkit::cli {
namespace {

enum class Kind { matrix, quat_wxyz, quat_xyzw, rotvec, axis_angle, euler, rpy };

struct Format {
  Kind kind;
  std::string name;               // as typed by the user (or as expanded from "all")
  EulerSequence seq{"ZYX"};        // Kind::euler only
};

struct ConvertOptions {
  std::string from;
  std::string to;
  bool deg = false;
  bool json = false;
  bool project = false;
  bool normalize = false;
  std::string gimbal_policy = "zero-first";
  std::vector<std::string> values;
};

const char* const format_list =
    "matrix, quat-wxyz, quat-xyzw, rotvec, axis-angle, euler-SEQ (SEQ one of the 24 sequences, "
    "e.g. euler-ZYX, euler-zxz), rpy";

// "rotkit::EulerSequence: \"ZYZX\" is not ..." -> "\"ZYZX\" is not ..."
std::string without_library_prefix(const std::string& msg) {
  if (msg.rfind("rotkit::", 0) != 0) return msg;
  const auto colon = msg.find(": ");
  return colon == std::string::npos ? msg : msg.substr(colon + 2);
}

Format parse_format(const std::string& name, const char* flag) {
  static const std::pair<const char*, Kind> simple[] = {
      {"matrix", Kind::matrix},   {"quat-wxyz", Kind::quat_wxyz},   {"quat-xyzw", Kind::quat_xyzw},
      {"rotvec", Kind::rotvec},   {"axis-angle", Kind::axis_angle}, {"rpy", Kind::rpy}};
  for (const auto& [n, k] : simple)
    if (name == n) return Format{k, name};
  if (name.rfind("euler-", 0) == 0) {
    try {
      return Format{Kind::euler, name, EulerSequence(name.substr(6))};
    } catch (const invalid_euler_sequence& e) {
      throw usage_error(std::string(flag) + ": '" + name + "' is not a valid format: " +
                        without_library_prefix(e.what()));
    }
  }
  if (name.empty())
    throw usage_error(std::string(flag) + ": empty format name; expected one of " + format_list +
                      (std::string(flag) == "--to" ? ", all" : ""));
  throw usage_error(std::string(flag) + ": unknown format '" + name + "'; expected one of " + format_list +
                    (std::string(flag) == "--to" ? ", or all" : ""));
}

// The formats of "--to all", in this order.
std::vector<Format> all_formats() {
  std::vector<Format> out;
  for (const char* n : {"matrix", "quat-wxyz", "quat-xyzw", "rotvec", "axis-angle", "rpy"})
    out.push_back(parse_format(n, "--to"));
  for (const EulerSequence& s : EulerSequence::all())
    out.push_back(Format{Kind::euler, "euler-" + s.to_string(), s});
  return out;
}

std::vector<Format> parse_outputs(const std::string& to) {
  std::vector<Format> out;
  const auto add = [&out](Format f) {
    for (const Format& g : out)
      if (g.name == f.name) return;  // a repeated name is printed once
    out.push_back(std::move(f));
  };
  for (const std::string& item : split_commas(to)) {
    if (item.empty()) throw usage_error("--to: empty format name in '" + to + "' (formats are separated by single commas)");
    if (item == "all") {
      for (Format& f : all_formats()) add(std::move(f));
    } else {
      add(parse_format(item, "--to"));
    }
  }
  return out;
}

int value_count(Kind k) {
  switch (k) {
    case Kind::matrix: return 9;
    case Kind::quat_wxyz:
    case Kind::quat_xyzw:
    case Kind::axis_angle: return 4;
    default: return 3;
  }
}

std::string value_layout(const Format& f) {
  switch (f.kind) {
    case Kind::matrix: return "r11 r12 r13 r21 r22 r23 r31 r32 r33, row-major";
    case Kind::quat_wxyz: return "w x y z";
    case Kind::quat_xyzw: return "x y z w";
    case Kind::rotvec: return "x y z";
    case Kind::axis_angle: return "axis x y z, then the angle";
    case Kind::rpy: return "roll pitch yaw";
    case Kind::euler: return "three angles, in the order the sequence " + f.seq.to_string() + " is written";
  }
  return "";
}

// ---- input -----------------------------------------------------------------------------

struct Rotation {
  RotationMatrixd R;      // R_AB
  UnitQuaterniond q;      // the same rotation
  bool from_matrix = false;
};

struct Report {
  std::optional<double> frobenius_distance, max_entry_change;  // --project
  std::optional<double> input_norm;                            // --normalize
  std::string normalized_what;                                 // "quaternion" or "axis"
};

Rotation make_rotation(const Format& f, const std::vector<double>& v, const ConvertOptions& o, Report& report) {
  const auto ang = [&o](double x) { return o.deg ? deg_to_rad(x) : x; };
  Rotation rot;
  switch (f.kind) {
    case Kind::matrix: {
      Eigen::Matrix3d M;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) M(i, j) = v[static_cast<size_t>(3 * i + j)];
      if (o.project) {
        try {
          rot.R = RotationMatrixd::nearest(M);
        } catch (const not_a_rotation& e) {
          throw invalid_input_error("--project cannot repair this matrix: " + without_library_prefix(e.what()));
        }
        const Eigen::Matrix3d D = M - rot.R.matrix();
        // Eigen 3.4.0's stableNorm asserts on fixed-size matrices (Debug builds): use the 9 entries as a vector.
        report.frobenius_distance = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(D.data()).stableNorm();
        report.max_entry_change = D.cwiseAbs().maxCoeff();
        if (!std::isfinite(*report.frobenius_distance))
          throw invalid_input_error("--project: the distance from the matrix to its nearest rotation exceeds the "
                                    "largest double (the entries are near 1.8e308); scale the matrix down first "
                                    "(its nearest rotation does not depend on the scale)");
      } else {
        const RotationDefect<double> d = RotationMatrixd::measure(M);
        const double tol = orthonormality_tolerance<double>();
        if (!d.is_rotation(tol)) {
          const std::string measured = "max|MᵀM − I| = " + shortest(d.orthonormality) + " (tolerance " +
                                       shortest(tol) + "), det M = " + shortest(d.determinant);
          if (!(d.determinant > 0))
            throw invalid_input_error(
                "the matrix is not a rotation: " + measured +
                "; det <= 0 means it is (close to) a reflection or singular, which --project cannot "
                "turn into a rotation. Check the handedness of its axes (e.g. a flipped sign) and the row-major order");
          throw invalid_input_error("the matrix is not a rotation: it is not orthonormal, " + measured +
                                    ". Pass --project to use the nearest rotation (the distance moved is "
                                    "reported), or give the entries to full double precision");
        }
        rot.R = RotationMatrixd(M);
      }
      rot.q = UnitQuaterniond::from_rotation_matrix(rot.R);
      rot.from_matrix = true;
      return rot;
    }
    case Kind::quat_wxyz:
    case Kind::quat_xyzw: {
      const Quaterniond raw = f.kind == Kind::quat_wxyz ? Quaterniond::from_wxyz(v[0], v[1], v[2], v[3])
                                                        : Quaterniond::from_xyzw(v[0], v[1], v[2], v[3]);
      const double n = raw.norm();
      if (n == 0)
        throw invalid_input_error("the quaternion is zero; it represents no rotation (the identity is "
                                  "w x y z = 1 0 0 0), and --normalize cannot fix it");
      if (o.normalize) {
        if (!std::isfinite(n))
          throw invalid_input_error("--normalize: the norm of the quaternion exceeds the largest double (" +
                                    shortest(1.7976931348623157e308) + "); scale its components down first");
        rot.q = UnitQuaterniond::normalized(raw);
        report.input_norm = n;
        report.normalized_what = "quaternion";
      } else {
        const double defect = std::fabs(n - 1);
        if (!(defect <= unit_norm_tolerance<double>()))
          throw invalid_input_error("the quaternion is not of unit norm: ‖q‖ = " + shortest(n) + ", |‖q‖ − 1| = " +
                                    shortest(defect) + " exceeds the tolerance " +
                                    shortest(unit_norm_tolerance<double>()) +
                                    ". Pass --normalize to divide it by its norm");
        rot.q = UnitQuaterniond::from_quaternion(raw);
      }
      rot.R = rot.q.to_rotation_matrix();
      return rot;
    }
    case Kind::rotvec: {
      const Eigen::Vector3d r_in(v[0], v[1], v[2]);
      const Eigen::Vector3d r = o.deg ? rotation_vector_deg_to_rad(r_in) : r_in;
      rot.q = UnitQuaterniond::from_rotation_vector(r);
      rot.R = RotationMatrixd::from_rotation_vector(r);
      return rot;
    }
    case Kind::axis_angle: {
      Eigen::Vector3d axis(v[0], v[1], v[2]);
      const double angle = ang(v[3]);
      const double n = axis.stableNorm();
      if (n == 0)
        throw invalid_input_error("the axis is zero; an axis-angle rotation needs a unit axis (for no "
                                  "rotation use e.g. 1 0 0 0), and --normalize cannot fix it");
      if (o.normalize) {
        if (!std::isfinite(n))
          throw invalid_input_error("--normalize: the norm of the axis exceeds the largest double (" +
                                    shortest(1.7976931348623157e308) + "); scale its components down first");
        axis /= n;
        report.input_norm = n;
        report.normalized_what = "axis";
      } else if (!(std::fabs(n - 1) <= unit_norm_tolerance<double>())) {
        throw invalid_input_error("the axis is not a unit vector: ‖axis‖ = " + shortest(n) + ", |‖axis‖ − 1| = " +
                                  shortest(std::fabs(n - 1)) + " exceeds the tolerance " +
                                  shortest(unit_norm_tolerance<double>()) +
                                  ". Pass --normalize to divide it by its norm, or give angle × axis with --from rotvec");
      }
      rot.q = UnitQuaterniond::from_axis_angle(axis, angle);
      rot.R = RotationMatrixd::from_axis_angle(axis, angle);
      return rot;
    }
    case Kind::euler: {
      const Eigen::Vector3d a(ang(v[0]), ang(v[1]), ang(v[2]));
      rot.q = euler_to_quaternion(f.seq, a);
      rot.R = euler_to_rotation_matrix(f.seq, a);
      return rot;
    }
    case Kind::rpy: {
      const double roll = ang(v[0]), pitch = ang(v[1]), yaw = ang(v[2]);
      rot.q = euler_to_quaternion(EulerSequence("ZYX"), Eigen::Vector3d(yaw, pitch, roll));
      rot.R = rpy(roll, pitch, yaw);
      return rot;
    }
  }
  throw cli_error(exit_internal, "internal error: unhandled input format");
}

// ---- output ----------------------------------------------------------------------------

struct Output {
  const Format* format;
  std::vector<double> values;           // the flat array (Euler: the angles)
  std::vector<double> alternate;        // Euler and rpy
  bool gimbal_lock = false;             // Euler and rpy
};


Output compute(const Format& f, const Rotation& rot, const ConvertOptions& o) {
  const auto out_ang = [&o](double x) { return o.deg ? rad_to_deg(x) : x; };
  const auto out_angs = [&](const Eigen::Vector3d& a) { return std::vector<double>{out_ang(a[0]), out_ang(a[1]), out_ang(a[2])}; };
  const GimbalLockPolicy policy =
      o.gimbal_policy == "zero-third" ? GimbalLockPolicy::zero_third : GimbalLockPolicy::zero_first;
  Output out{&f, {}, {}, false};
  switch (f.kind) {
    case Kind::matrix:
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) out.values.push_back(rot.R(i, j));
      break;
    case Kind::quat_wxyz:
    case Kind::quat_xyzw: {
      const UnitQuaterniond q = rot.q.canonical();
      const Eigen::Vector4d c = f.kind == Kind::quat_wxyz ? q.coeffs_wxyz() : q.coeffs_xyzw();
      out.values = {c[0], c[1], c[2], c[3]};
      break;
    }
    case Kind::rotvec: {
      const Eigen::Vector3d r = rot.from_matrix ? rot.R.to_rotation_vector() : rot.q.to_rotation_vector();
      const Eigen::Vector3d d = o.deg ? rotation_vector_rad_to_deg(r) : r;  // |r| <= 180° exactly
      out.values = {d[0], d[1], d[2]};
      break;
    }
    case Kind::axis_angle: {
      const AxisAngled aa = rot.from_matrix ? AxisAngled::from_rotation_matrix(rot.R) : AxisAngled::from_quaternion(rot.q);
      out.values = {aa.axis()[0], aa.axis()[1], aa.axis()[2], out_ang(aa.angle())};
      break;
    }
    case Kind::euler: {
      const EulerSolution<double> s = rot.from_matrix ? euler_from_rotation_matrix(rot.R, f.seq, policy)
                                                      : euler_from_quaternion(rot.q, f.seq, policy);
      out.values = out_angs(s.angles);
      out.alternate = out_angs(s.alternate);
      out.gimbal_lock = s.gimbal_lock;
      break;
    }
    case Kind::rpy: {
      const RollPitchYaw<double> s = rot.from_matrix ? to_rpy(rot.R, policy) : to_rpy(rot.q, policy);
      out.values = out_angs(s.vector());
      out.alternate = out_angs(s.alternate.vector());
      out.gimbal_lock = s.gimbal_lock;
      break;
    }
  }
  return out;
}

// ---- human-readable table --------------------------------------------------------------

struct Row {
  std::string label;
  std::vector<double> numbers;
  std::string text;  // shown after the numbers (or alone)
};
struct Block {
  std::string title;
  std::vector<Row> rows;
};

// Numbers are aligned on their decimal point (or exponent) column by column.
std::string render(const Block& b) {
  size_t label_w = 0, ncols = 0;
  for (const Row& r : b.rows) {
    label_w = std::max(label_w, r.label.size());
    ncols = std::max(ncols, r.numbers.size());
  }
  std::vector<size_t> int_w(ncols, 0), frac_w(ncols, 0);
  const auto split = [](const std::string& s) {
    const auto p = s.find_first_of(".e");
    return p == std::string::npos ? std::make_pair(s, std::string()) : std::make_pair(s.substr(0, p), s.substr(p));
  };
  for (const Row& r : b.rows)
    for (size_t j = 0; j < r.numbers.size(); ++j) {
      const auto [ip, fp] = split(shortest(r.numbers[j]));
      int_w[j] = std::max(int_w[j], ip.size());
      frac_w[j] = std::max(frac_w[j], fp.size());
    }
  std::string out = b.title + "\n";
  for (const Row& r : b.rows) {
    std::string line = "  ";
    if (label_w) line += r.label + std::string(label_w - r.label.size(), ' ') + "  ";
    for (size_t j = 0; j < r.numbers.size(); ++j) {
      const auto [ip, fp] = split(shortest(r.numbers[j]));
      line += std::string(int_w[j] - ip.size(), ' ') + ip + fp + std::string(frac_w[j] - fp.size(), ' ');
      if (j + 1 < r.numbers.size()) line += "  ";
    }
    line += r.text;
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

Block block_of(const Output& out, const ConvertOptions& o) {
  const std::string unit = o.deg ? "deg" : "rad";
  const Format& f = *out.format;
  const std::vector<double>& v = out.values;
  switch (f.kind) {
    case Kind::matrix:
      return {"matrix (R_AB, row-major)",
              {{"", {v[0], v[1], v[2]}, ""}, {"", {v[3], v[4], v[5]}, ""}, {"", {v[6], v[7], v[8]}, ""}}};
    case Kind::quat_wxyz:
      return {"quat-wxyz (w, x, y, z; canonical, w >= 0)", {{"", v, ""}}};
    case Kind::quat_xyzw:
      return {"quat-xyzw (x, y, z, w; canonical, w >= 0)", {{"", v, ""}}};
    case Kind::rotvec:
      return {"rotvec (x, y, z; length = angle in " + unit + ")", {{"", v, ""}}};
    case Kind::axis_angle:
      return {"axis-angle", {{"axis", {v[0], v[1], v[2]}, ""}, {"angle (" + unit + ")", {v[3]}, ""}}};
    case Kind::euler:
    case Kind::rpy: {
      std::string title;
      if (f.kind == Kind::rpy) {
        title = "rpy (roll, pitch, yaw in " + unit + "; = euler-ZYX (yaw, pitch, roll))";
      } else {
        const std::string s = f.seq.to_string();
        title = f.name + " (" + (f.seq.is_intrinsic() ? "intrinsic" : "extrinsic") + " " + s.substr(0, 1) + "-" +
                s.substr(1, 1) + "-" + s.substr(2, 1) + ", " + unit + ")";
      }
      const std::string lock = out.gimbal_lock
                                   ? std::string("yes (only the ") +
                                         (f.kind == Kind::rpy ? "roll/yaw" : "first/third") +
                                         " sum or difference is defined; " +
                                         (f.kind == Kind::rpy ? (o.gimbal_policy == "zero-third" ? "roll" : "yaw")
                                                                : (o.gimbal_policy == "zero-third" ? "third angle" : "first angle")) +
                                         " set to 0)"
                                   : "no";
      return {title, {{"angles", out.values, ""}, {"alternate", out.alternate, ""}, {"gimbal lock", {}, lock}}};
    }
  }
  return {};
}

// ---- the subcommand --------------------------------------------------------------------

void run_convert(const ConvertOptions& o) {
  if (o.from == "all") throw usage_error("--from: 'all' is an output format only; give one input format");
  const Format in = parse_format(o.from, "--from");
  const std::vector<Format> outs = parse_outputs(o.to);
  if (o.project && in.kind != Kind::matrix)
    throw usage_error("--project applies to matrix input only (--from matrix), not to --from " + o.from);
  if (o.normalize && in.kind != Kind::quat_wxyz && in.kind != Kind::quat_xyzw && in.kind != Kind::axis_angle)
    throw usage_error("--normalize applies to quaternion and axis-angle input only, not to --from " + o.from +
                      (in.kind == Kind::matrix ? " (for a matrix use --project)" : ""));

  const int need = value_count(in.kind);
  if (static_cast<int>(o.values.size()) != need)
    throw usage_error("--from " + o.from + " needs " + std::to_string(need) + " values, got " +
                      std::to_string(o.values.size()) + " (expected " + value_layout(in) + ")");
  std::vector<double> v;
  for (size_t n = 0; n < o.values.size(); ++n)
    v.push_back(parse_number(o.values[n], "value " + std::to_string(n + 1)));

  Report report;
  const Rotation rot = make_rotation(in, v, o, report);
  std::vector<Output> results;
  for (const Format& f : outs) results.push_back(compute(f, rot, o));

  if (o.json) {
    std::string body;
    const auto member = [&body](const std::string& key, const std::string& value) {
      body += (body.empty() ? "{\n  " : ",\n  ") + json_string(key) + ": " + value;
    };
    for (const Output& r : results) {
      if (r.format->kind == Kind::euler) {
        member(r.format->name, JsonObject()
                                   .add("angles", json_array(r.values))
                                   .add("gimbal_lock", r.gimbal_lock ? "true" : "false")
                                   .add("alternate", json_array(r.alternate))
                                   .str());
      } else {
        member(r.format->name, json_array(r.values));
      }
    }
    if (report.frobenius_distance)
      member("projection", JsonObject()
                               .add("frobenius_distance", json_number(*report.frobenius_distance))
                               .add("max_entry_change", json_number(*report.max_entry_change))
                               .str());
    if (report.input_norm)
      member("normalization", JsonObject().add(report.normalized_what + "_norm", json_number(*report.input_norm)).str());
    std::cout << body << "\n}\n";
  } else {
    if (report.frobenius_distance)
      std::cerr << "rotkit: note: --project replaced the matrix by its nearest rotation R, moving it by "
                << "‖M − R‖_F = " << shortest(*report.frobenius_distance)
                << " (largest entry change " << shortest(*report.max_entry_change) << ")\n";
    if (report.input_norm)
      std::cerr << "rotkit: note: --normalize divided the " << report.normalized_what << " by its norm "
                << shortest(*report.input_norm) << "\n";
    std::string text;
    for (const Output& r : results) text += (text.empty() ? "" : "\n") + render(block_of(r, o));
    std::cout << text;
  }
}

const char* const convert_footer = R"(Formats (--from takes one; --to takes a comma-separated list):
  matrix      9 numbers r11 r12 r13 r21 r22 r23 r31 r32 r33 (row-major) of R_AB, whose
              columns are frame B's axes in frame A (CONVENTIONS §1)
  quat-wxyz   w x y z  Hamilton unit quaternion, scalar first (Eigen/Drake order)
  quat-xyzw   x y z w  scalar last (ROS / scipy order)
  rotvec      x y z    rotation vector = angle × unit axis (exp/log map)
  axis-angle  x y z a  unit axis, then the angle
  euler-SEQ   a b c    Euler angles in the order SEQ is written; SEQ is one of the 24
              sequences: upper case = intrinsic (about the moving axes), lower case =
              extrinsic (fixed axes), e.g. euler-ZYX = Rz(a) Ry(b) Rx(c) = euler-xyz (c b a);
              Tait-Bryan XYZ YZX ZXY XZY ZYX YXZ, proper Euler ZXZ XYX YZY ZYZ XZX YXY
  rpy         roll pitch yaw = Rz(yaw) Ry(pitch) Rx(roll), i.e. euler-ZYX (yaw, pitch, roll)
  all         (--to only) matrix, quat-wxyz, quat-xyzw, rotvec, axis-angle, rpy, then
              euler-SEQ for all 24 sequences in the order XYZ YZX ZXY XZY ZYX YXZ ZXZ XYX
              YZY ZYZ XZX YXY xyz yzx zxy xzy zyx yxz zxz xyx yzy zyz xzx yxy

Units: radians, or degrees with --deg for every angle in and out: Euler and rpy angles, the
  axis-angle angle and the length of a rotation vector (as scipy's degrees=True).

Outputs:
  quaternions are canonical: w >= 0 (at w = 0 the first non-zero of x, y, z is > 0).
  rotvec has length (= angle) in [0, 180°]; axis-angle has angle in [0, 180°] and axis x
  for the identity.
  Euler angles: first and third in (-180°, 180°]; middle in [-90°, 90°] (Tait-Bryan) or
  [0, 180°] (proper Euler). 'alternate' is the other solution for the same rotation. At
  gimbal lock (middle angle ±90° Tait-Bryan, 0 or 180° proper) only the sum or difference
  of the outer angles is defined: by default the first angle is set to 0 (the lecture's
  and Craig's choice); --gimbal-policy zero-third sets the third to 0 (scipy's choice).
  Either way the angles reproduce the rotation exactly. rpy at pitch ±90° sets yaw to 0.
  Numbers are printed in shortest round-trip form: reading them back gives the same doubles.
  --json prints one object: each requested format name (as typed) maps to an array of
  numbers (matrix: 9, row-major), except euler-SEQ, which maps to
  {"angles": [a, b, c], "gimbal_lock": true|false, "alternate": [a, b, c]}; with
  --project it adds "projection": {"frobenius_distance": d, "max_entry_change": e}, with
  --normalize "normalization": {"quaternion_norm"|"axis_norm": n}.

Input checks (never repaired silently):
  matrix: max|MᵀM - I| <= 2.8e-14 and det > 0, else refused with the measured defect;
    --project uses the nearest rotation (orthogonal polar factor) and reports how far it
    moved (on stderr, or in the JSON). A reflection (det < 0) is refused even then.
  quaternion: | |q| - 1 | <= 2.8e-14, else refused; --normalize divides by |q|.
  axis-angle: the axis must have unit length (same tolerance), or pass --normalize.
  A zero quaternion or axis, NaN, Inf and non-numbers are always refused.
  Negative values work with or without '--' before them.

Exit codes: 0 ok, 2 usage error (unknown format or option, wrong number of values, not a
  number), 3 invalid input (not a rotation, non-unit quaternion or axis, NaN/Inf).

Examples:
  rotkit convert --from euler-ZYX --to matrix,quat-wxyz --deg 30 45 60
  rotkit convert --from euler-ZYX --to all --deg -- 30 45 60
  rotkit convert --from quat-wxyz --to rpy,rotvec --deg 0.9238795325112867 0 0 0.3826834323650898
  rotkit convert --from quat-xyzw --to euler-zyz --json -0.5 0.5 -0.5 0.5
  rotkit convert --from matrix --to quat-xyzw 0 -1 0 1 0 0 0 0 1
  rotkit convert --from matrix --to euler-ZYX --deg --project 0.866 -0.5 0 0.5 0.866 0 0 0 1
  rotkit convert --from axis-angle --to matrix --deg --normalize 1 1 0 90
  rotkit convert --from rpy --to euler-ZYX --deg --gimbal-policy zero-third 10 90 20)";

}  // namespace

void register_convert(CLI::App& app) {
  auto opts = std::make_shared<ConvertOptions>();
  CLI::App* sub = app.add_subcommand("convert", "Convert one rotation between representations");
  sub->add_option("--from", opts->from, "Input format (see Formats below; not 'all')")->required();
  sub->add_option("--to", opts->to, "Output formats, comma-separated (e.g. matrix,euler-ZYX), or 'all'")
      ->required();
  sub->add_flag("--deg", opts->deg, "Angles in degrees, in and out (Euler, rpy, axis-angle angle, rotvec length)");
  sub->add_flag("--json", opts->json, "Print one JSON object instead of the table");
  sub->add_flag("--project", opts->project,
                "Matrix input: use the nearest rotation instead of refusing a non-orthonormal matrix, and report how far it moved");
  sub->add_flag("--normalize", opts->normalize,
                "Quaternion or axis-angle input: divide the quaternion or the axis by its norm instead of refusing it");
  sub->add_option("--gimbal-policy", opts->gimbal_policy,
                  "At gimbal lock set the first (default) or the third Euler angle to 0")
      ->check(CLI::IsMember({"zero-first", "zero-third"}))
      ->capture_default_str();
  sub->add_option("values", opts->values, "The input numbers (negative numbers work with or without '--')");
  sub->footer(convert_footer);
  sub->callback([opts] { run_convert(*opts); });
}

}  // namespace rotkit::cli
