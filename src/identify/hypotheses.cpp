// identify's hypothesis space (rotkit/identify.hpp): the families, the 24 frame permutations,
// the hypotheses of each family, their texts and the `rotkit convert` arguments that read the
// unknown data under each. CONVENTIONS §5b.
#include <algorithm>
#include <cstdio>

#include "internal.hpp"
#include "rotkit/text.hpp"

namespace rotkit {

namespace identify_internal {

// ---- families --------------------------------------------------------------------------------

Representation base_format(IdentifyFamily f) {
  switch (f) {
    case IdentifyFamily::euler: return Representation::euler(EulerSequence("ZYX"));
    case IdentifyFamily::quat: return Representation::of(RepresentationKind::quat_wxyz);
    case IdentifyFamily::matrix: return Representation::of(RepresentationKind::matrix);
    case IdentifyFamily::rotvec: return Representation::of(RepresentationKind::rotvec);
    case IdentifyFamily::axis_angle: return Representation::of(RepresentationKind::axis_angle);
  }
  return Representation::of(RepresentationKind::matrix);
}

std::string seq_words(const EulerSequence& s) {
  const std::string t = s.to_string();
  return std::string(s.is_intrinsic() ? "intrinsic " : "extrinsic ") + t.substr(0, 1) + "-" + t.substr(1, 1) + "-" +
         t.substr(2, 1);
}

EulerSequence case_flipped(const EulerSequence& s) {
  std::string t = s.to_string();
  for (char& c : t) c = static_cast<char>(c >= 'x' ? c - 'x' + 'X' : c - 'X' + 'x');
  return EulerSequence(t);
}

// ---- frames ----------------------------------------------------------------------------------

const std::array<SignedPermutation, 24>& signed_permutations() {
  static const std::array<SignedPermutation, 24> table = [] {
    std::array<SignedPermutation, 24> t{};
    std::array<int, 3> p{{0, 1, 2}};
    int n = 0;
    do {
      // The permutation's parity times the signs' product must be +1 (det P = +1).
      const int parity = (p[0] == 0 ? (p[1] == 1 ? 1 : -1) : p[0] == 1 ? (p[1] == 2 ? 1 : -1) : (p[1] == 0 ? 1 : -1));
      for (int s = 0; s < 8; ++s) {
        const std::array<int, 3> sg{{(s & 1) ? -1 : 1, (s & 2) ? -1 : 1, (s & 4) ? -1 : 1}};
        if (parity * sg[0] * sg[1] * sg[2] != 1) continue;
        t[static_cast<std::size_t>(n++)] = SignedPermutation{p, sg};
      }
    } while (std::next_permutation(p.begin(), p.end()));
    return t;
  }();
  return table;
}

// P as a row-major 3×3 of ints.
std::array<int, 9> perm_matrix(int index) {
  const SignedPermutation& p = signed_permutations()[static_cast<std::size_t>(index)];
  std::array<int, 9> m{};
  for (int j = 0; j < 3; ++j) m[static_cast<std::size_t>(3 * p.axis[static_cast<std::size_t>(j)] + j)] = p.sign[static_cast<std::size_t>(j)];
  return m;
}

// ---- text helpers ----------------------------------------------------------------------------

std::string num(double x) { return shortest_text(x); }

std::string short_num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += sep;
    out += v[i];
  }
  return out;
}

}  // namespace identify_internal

using namespace identify_internal;

// ---- names -----------------------------------------------------------------------------------

const char* to_string(IdentifyFamily f) {
  switch (f) {
    case IdentifyFamily::euler: return "euler";
    case IdentifyFamily::quat: return "quat";
    case IdentifyFamily::matrix: return "matrix";
    case IdentifyFamily::rotvec: return "rotvec";
    case IdentifyFamily::axis_angle: return "axis-angle";
  }
  return "unknown";
}

std::optional<IdentifyFamily> identify_family_from_name(std::string_view name) {
  for (IdentifyFamily f : {IdentifyFamily::euler, IdentifyFamily::quat, IdentifyFamily::matrix, IdentifyFamily::rotvec,
                           IdentifyFamily::axis_angle})
    if (name == to_string(f)) return f;
  return std::nullopt;
}

std::string identify_family_names() { return "euler, quat, matrix, rotvec, axis-angle"; }

int identify_value_count(IdentifyFamily f) { return base_format(f).value_count(); }

// ---- frames ----------------------------------------------------------------------------------

std::array<int, 9> FramePermutation::matrix() const { return perm_matrix(index); }

std::string FramePermutation::axes_text() const {
  const SignedPermutation& p = signed_permutations()[static_cast<std::size_t>(index)];
  std::string out;
  for (int j = 0; j < 3; ++j) {
    if (j) out += ' ';
    if (p.sign[static_cast<std::size_t>(j)] < 0) out += '-';
    out += static_cast<char>('x' + p.axis[static_cast<std::size_t>(j)]);
  }
  return out;
}

std::string FramePermutation::known_name(bool world) const {
  const std::string a = axes_text();
  if (a == "y x -z") return world ? "NED where the known side is ENU, or ENU where it is NED"
                                  : "the unknown's x and y swapped and z flipped (NED ↔ ENU style)";
  if (a == "x -y -z")
    return "x forward, y right, z down (FRD) where the known side is x forward, y left, z up (FLU), or the reverse";
  if (a == "-y -z x")
    return "camera optical (x right, y down, z forward) where the known side is x forward, y left, z up";
  if (a == "z -x -y")
    return "x forward, y left, z up where the known side is camera optical (x right, y down, z forward)";
  return "";
}

const std::array<FramePermutation, 24>& FramePermutation::all() {
  static const std::array<FramePermutation, 24> t = [] {
    std::array<FramePermutation, 24> a{};
    for (int i = 0; i < 24; ++i) a[static_cast<std::size_t>(i)].index = i;
    return a;
  }();
  return t;
}

// ---- hypothesis texts ------------------------------------------------------------------------

std::string IdentifyHypothesis::format() const {
  switch (family) {
    case IdentifyFamily::euler: return "euler-" + sequence.to_string();
    case IdentifyFamily::quat: return quat_order == batch::QuatOrder::wxyz ? "quat-wxyz" : "quat-xyzw";
    case IdentifyFamily::matrix: return "matrix";
    case IdentifyFamily::rotvec: return "rotvec";
    case IdentifyFamily::axis_angle: return "axis-angle";
  }
  return "";
}

std::string IdentifyHypothesis::unit() const {
  if (family == IdentifyFamily::quat || family == IdentifyFamily::matrix) return "";
  return degrees ? "deg" : "rad";
}

std::string IdentifyHypothesis::angle_storage() const {
  if (family != IdentifyFamily::euler) return "";
  return by_axis ? "by_axis" : "written";
}

std::string IdentifyHypothesis::direction() const { return inverse ? "inverse" : "forward"; }

std::string IdentifyHypothesis::quat_order_name() const {
  if (family != IdentifyFamily::quat) return "";
  return quat_order == batch::QuatOrder::wxyz ? "wxyz" : "xyzw";
}

std::string IdentifyHypothesis::product() const {
  if (family != IdentifyFamily::quat) return "";
  return jpl ? "jpl" : "hamilton";
}

std::string IdentifyHypothesis::layout() const {
  if (family == IdentifyFamily::matrix) return column_major ? "column_major" : "row_major";
  if (family == IdentifyFamily::axis_angle) return angle_first ? "angle_first" : "angle_last";
  return "";
}

std::string IdentifyHypothesis::frames_text() const {
  std::vector<std::string> parts;
  if (!world.is_identity()) {
    const std::string name = world.known_name(true);
    parts.push_back("the unknown's world axes are the known world's " + world.axes_text() +
                    (name.empty() ? "" : " (" + name + ")"));
  }
  if (!body.is_identity()) {
    const std::string name = body.known_name(false);
    parts.push_back("the unknown's body axes are the known body's " + body.axes_text() +
                    (name.empty() ? "" : " (" + name + ")"));
  }
  return join(parts, "; ");
}

std::string IdentifyHypothesis::words() const {
  const std::string unit_words = degrees ? "in degrees" : "in radians";
  std::string w;
  switch (family) {
    case IdentifyFamily::euler:
      w = seq_words(sequence) + " " + unit_words + ", stored " +
          (by_axis ? "by axis (the angles about x, y, z)" : "in the order written");
      break;
    case IdentifyFamily::quat:
      w = std::string(jpl ? "JPL" : "Hamilton") + " quaternion, " +
          (quat_order == batch::QuatOrder::wxyz ? "scalar first (w x y z)" : "scalar last (x y z w)");
      break;
    case IdentifyFamily::matrix: w = column_major ? "column-major matrix" : "row-major matrix"; break;
    case IdentifyFamily::rotvec: w = "rotation vector " + unit_words; break;
    case IdentifyFamily::axis_angle:
      w = std::string("axis-angle with the angle ") + (angle_first ? "first (angle x y z)" : "last (x y z angle)") + ", " +
          unit_words;
      break;
  }
  if (inverse) w += ", describing the inverse rotation (R_BA: passive)";
  const std::string f = frames_text();
  if (!f.empty()) w += "; " + f;
  return w;
}

InputModifiers IdentifyHypothesis::modifiers() const {
  InputModifiers m;
  m.inverse = inverse != column_major;
  m.angles_by_axis = family == IdentifyFamily::euler && by_axis;
  m.jpl = family == IdentifyFamily::quat && jpl;
  return m;
}

std::vector<std::string> IdentifyHypothesis::convert_args() const {
  std::vector<std::string> a{"--from", format() + (family == IdentifyFamily::quat && jpl ? "-jpl" : "")};
  if (unit() == "deg") a.push_back("--deg");
  if (family == IdentifyFamily::euler && by_axis) a.push_back("--angles-by-axis");
  if (inverse != column_major) a.push_back("--inverse");
  if (family == IdentifyFamily::axis_angle && angle_first) {
    a.push_back("--columns");
    a.push_back("2,3,4,1");
  }
  return a;
}

std::string IdentifyHypothesis::convert_note() const {
  std::vector<std::string> notes;
  if (family == IdentifyFamily::axis_angle && angle_first)
    notes.push_back("the angle comes first: `rotkit batch` takes the columns in the order 2,3,4,1 (--columns, "
                    "with the file's column numbers or names); `rotkit convert` needs the values as x y z angle");
  if (family == IdentifyFamily::matrix && column_major)
    notes.push_back("a column-major matrix read row-major is the transpose, hence --inverse");
  if (!world.is_identity() || !body.is_identity()) {
    const auto text = [](const std::array<int, 9>& m, bool transpose) {
      std::string s = "[";
      for (int i = 0; i < 3; ++i) {
        if (i) s += "; ";
        for (int j = 0; j < 3; ++j) {
          if (j) s += ' ';
          s += std::to_string(transpose ? m[static_cast<std::size_t>(3 * j + i)] : m[static_cast<std::size_t>(3 * i + j)]);
        }
      }
      return s + "]";
    };
    notes.push_back("no flag changes frames: compose R_known = P_world · R · P_bodyᵀ with P_world = " +
                    text(world.matrix(), false) + " and P_body = " + text(body.matrix(), false) +
                    " (rows), R the rotation these arguments read");
  }
  return join(notes, "; ");
}

bool IdentifyHypothesis::operator==(const IdentifyHypothesis& o) const {
  return family == o.family && sequence == o.sequence && by_axis == o.by_axis && degrees == o.degrees &&
         inverse == o.inverse && quat_order == o.quat_order && jpl == o.jpl && column_major == o.column_major &&
         angle_first == o.angle_first && world.index == o.world.index && body.index == o.body.index;
}

std::vector<IdentifyHypothesis> identify_hypotheses(IdentifyFamily f, bool frames) {
  std::vector<IdentifyHypothesis> base;
  IdentifyHypothesis h;
  h.family = f;
  const auto directions = [&](IdentifyHypothesis x) {
    for (bool inv : {false, true}) {
      x.inverse = inv;
      base.push_back(x);
    }
  };
  switch (f) {
    case IdentifyFamily::euler:
      for (const EulerSequence& s : EulerSequence::all())
        for (bool by_axis : {false, true}) {
          if (by_axis && s.is_proper_euler()) continue;
          for (bool deg : {false, true}) {
            h.sequence = s;
            h.by_axis = by_axis;
            h.degrees = deg;
            directions(h);
          }
        }
      break;
    case IdentifyFamily::quat:
      for (batch::QuatOrder o : {batch::QuatOrder::wxyz, batch::QuatOrder::xyzw})
        for (bool jpl : {false, true}) {
          h.quat_order = o;
          h.jpl = jpl;
          directions(h);
        }
      break;
    case IdentifyFamily::matrix:
      for (bool col : {false, true}) {
        h.column_major = col;
        directions(h);
      }
      break;
    case IdentifyFamily::rotvec:
      for (bool deg : {false, true}) {
        h.degrees = deg;
        directions(h);
      }
      break;
    case IdentifyFamily::axis_angle:
      for (bool first : {false, true})
        for (bool deg : {false, true}) {
          h.angle_first = first;
          h.degrees = deg;
          directions(h);
        }
      break;
  }
  if (!frames) return base;
  std::vector<IdentifyHypothesis> out;
  out.reserve(base.size() * 576);
  for (int w = 0; w < 24; ++w)
    for (int b = 0; b < 24; ++b)
      for (IdentifyHypothesis x : base) {
        x.world.index = w;
        x.body.index = b;
        out.push_back(x);
      }
  return out;
}

}  // namespace rotkit
