// identify (rotkit/identify.hpp): the hypothesis space, its reading on the batch engine with
// early rejection, the classes of always-equivalent hypotheses, the separating rotation and
// the words every front end prints. CONVENTIONS §5b.
#include "rotkit/identify.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <numeric>
#include <system_error>
#include <unordered_map>

#include "rotkit/random.hpp"
#include "rotkit/text.hpp"

namespace rotkit {

namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;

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

struct SignedPermutation {
  std::array<int, 3> axis;  // column j of P is sign[j] · e_{axis[j]}
  std::array<int, 3> sign;
};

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

// ---- readings --------------------------------------------------------------------------------

// The base reading of a hypothesis: the values (rewritten for storage) read as a format, to R_read.
struct Base {
  Representation rep = Representation::of(RepresentationKind::matrix);
  bool degrees = false;
  bool by_axis = false;
  bool angle_first = false;
  bool operator==(const Base& o) const {
    return rep == o.rep && degrees == o.degrees && by_axis == o.by_axis && angle_first == o.angle_first;
  }
};

Base base_of(const IdentifyHypothesis& h) {
  Base b;
  b.degrees = h.degrees;
  switch (h.family) {
    case IdentifyFamily::euler:
      b.rep = Representation::euler(h.sequence);
      b.by_axis = h.by_axis;
      break;
    case IdentifyFamily::quat:
      b.rep = Representation::of(h.quat_order == batch::QuatOrder::wxyz ? RepresentationKind::quat_wxyz
                                                                      : RepresentationKind::quat_xyzw);
      b.degrees = false;
      break;
    case IdentifyFamily::matrix:
      b.rep = Representation::of(RepresentationKind::matrix);
      b.degrees = false;
      break;
    case IdentifyFamily::rotvec: b.rep = Representation::of(RepresentationKind::rotvec); break;
    case IdentifyFamily::axis_angle:
      b.rep = Representation::of(RepresentationKind::axis_angle);
      b.angle_first = h.angle_first;
      break;
  }
  return b;
}

// R_hyp = R_readᵀ when the data are of the inverse: passive, JPL (≡ Hamilton of the inverse),
// column-major (≡ the transpose read row-major). CONVENTIONS §5b.
bool transposed(const IdentifyHypothesis& h) { return (h.inverse != h.jpl) != h.column_major; }

ConversionOptions unknown_conversion(const Base& b) {
  ConversionOptions o;
  o.degrees = b.degrees;
  o.normalize = b.rep.is_quaternion() || b.rep.kind() == RepresentationKind::axis_angle;
  o.project = b.rep.kind() == RepresentationKind::matrix;
  return o;
}

// Rewrites n rows of unknown values for the base reading (storage only, no direction).
void rewrite_rows(const Base& b, const double* in, double* out, std::size_t n) {
  const int k = b.rep.value_count();
  InputModifiers m;
  m.angles_by_axis = b.by_axis;
  for (std::size_t i = 0; i < n; ++i) {
    const double* v = in + i * static_cast<std::size_t>(k);
    double* o = out + i * static_cast<std::size_t>(k);
    if (b.angle_first) {
      o[0] = v[1];
      o[1] = v[2];
      o[2] = v[3];
      o[3] = v[0];
    } else if (b.by_axis) {
      apply_input_modifiers(b.rep, m, v, o);
    } else {
      std::memcpy(o, v, sizeof(double) * static_cast<std::size_t>(k));
    }
  }
}

// Index map of a variant: entry m of R_known is compared with sign[m] · R_read[src[m]].
struct VariantMap {
  std::array<int, 9> src;
  std::array<double, 9> sign;
};

VariantMap variant_map(bool t, int world, int body) {
  const SignedPermutation& w = signed_permutations()[static_cast<std::size_t>(world)];
  const SignedPermutation& b = signed_permutations()[static_cast<std::size_t>(body)];
  VariantMap v{};
  // (Pw X Pbᵀ)(w.axis[k], b.axis[l]) = w.sign[k] b.sign[l] X(k, l), X = R_read or its transpose.
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) {
      const int i = w.axis[static_cast<std::size_t>(k)], j = b.axis[static_cast<std::size_t>(l)];
      const std::size_t m = static_cast<std::size_t>(3 * i + j);
      v.src[m] = t ? 3 * l + k : 3 * k + l;
      v.sign[m] = w.sign[static_cast<std::size_t>(k)] * b.sign[static_cast<std::size_t>(l)];
    }
  return v;
}

// ‖ΔR‖_F = 2√2 sin(θ/2): the rotation angle from the Frobenius distance of two rotations,
// accurate for small angles (unlike the trace).
double angle_of_distance2(double d2) {
  if (!(d2 == d2) || d2 == std::numeric_limits<double>::infinity()) return std::numeric_limits<double>::infinity();
  const double s = std::sqrt(d2) / (2 * std::sqrt(2.0));
  return 2 * std::asin(std::min(1.0, s));
}
double distance2_of_angle(double theta) {
  if (theta >= kPi) return std::numeric_limits<double>::infinity();
  const double d = 2 * std::sqrt(2.0) * std::sin(theta / 2);
  return d * d;
}

struct Block {
  std::size_t begin, end;
};
std::vector<Block> blocks_of(std::size_t n) {
  std::vector<Block> out;
  std::size_t b = 0, size = 16;
  while (b < n) {
    const std::size_t e = std::min(n, b + size);
    out.push_back({b, e});
    b = e;
    size = std::min<std::size_t>(size * 16, 4096);
  }
  return out;
}

// Reads n rows of `rep` into matrices. With `project` (matrices rounded in text) only the rows that
// need it are projected (the engine projects element by element; most rows are rotations to
// double precision already). Returns the Report of the rows as finally read.
batch::Report convert_to_matrices(const Representation& rep, const double* values, double* R, std::size_t n,
                                  const ConversionOptions& conv, unsigned threads, std::uint8_t* status_out = nullptr) {
  batch::Options o;
  o.threads = threads;
  o.status = status_out;
  const Representation matrix = Representation::of(RepresentationKind::matrix);
  if (!conv.project) return batch::convert(rep, values, matrix, R, n, conv, o);
  std::vector<std::uint8_t> own;
  if (!status_out) {
    own.resize(n);
    o.status = own.data();
  }
  std::uint8_t* status = o.status;
  ConversionOptions plain = conv;
  plain.project = false;
  batch::Report r = batch::convert(rep, values, matrix, R, n, plain, o);
  if (r.invalid == 0) return r;
  batch::Report out;
  const std::size_t k = static_cast<std::size_t>(rep.value_count());
  for (std::size_t i = 0; i < n; ++i) {
    if (status[i] == static_cast<std::uint8_t>(ConversionStatus::ok)) continue;
    std::uint8_t st = 0;
    batch::Options one;
    one.status = &st;
    const batch::Report ri = batch::convert(rep, values + i * k, matrix, R + 9 * i, 1, conv, one);
    status[i] = st;
    if (ri.invalid) {
      ++out.invalid;
      out.first_invalid = std::min(out.first_invalid, i);
    }
  }
  return out;
}

// Reads rows [begin, end) of the unknown under a base into R (row-major, (end-begin) × 9); NaN rows where refused.
void read_base_block(const Base& b, const double* unknown, std::size_t begin, std::size_t end, std::vector<double>& tmp,
                     double* R, unsigned threads) {
  const std::size_t k = static_cast<std::size_t>(b.rep.value_count());
  const std::size_t m = end - begin;
  tmp.resize(m * k);
  rewrite_rows(b, unknown + begin * k, tmp.data(), m);
  convert_to_matrices(b.rep, tmp.data(), R, m, unknown_conversion(b), threads);
}

// max over rows of ‖K − variant(U)‖²_F and its row; NaN rows count as infinitely far.
void block_distance(const double* K, const double* U, std::size_t m, const VariantMap& v, double& max_d2,
                    std::size_t& worst, std::size_t offset) {
  for (std::size_t r = 0; r < m; ++r) {
    const double* k = K + 9 * r;
    const double* u = U + 9 * r;
    double d2 = 0;
    for (int e = 0; e < 9; ++e) {
      const double d = k[e] - v.sign[static_cast<std::size_t>(e)] * u[v.src[static_cast<std::size_t>(e)]];
      d2 += d * d;
    }
    if (!(d2 <= max_d2)) {
      max_d2 = d2 == d2 ? d2 : std::numeric_limits<double>::infinity();
      worst = offset + r;
      if (max_d2 == std::numeric_limits<double>::infinity()) return;
    }
  }
}

// ---- probes (classes) ------------------------------------------------------------------------

// Generic values of each family: two hypotheses that read all three the same read every data the
// same (their readings are analytic maps of the values; equality on generic points is identity).
std::vector<double> probe_values(IdentifyFamily f) {
  switch (f) {
    case IdentifyFamily::euler: return {0.7, -1.1, 0.4, 2.3, 0.3, -2.9, -0.9, 1.3, 1.9};
    case IdentifyFamily::rotvec: return {0.3, -0.8, 1.1, 1.7, 0.4, -0.6, -0.2, 0.9, 0.5};
    case IdentifyFamily::axis_angle: return {0.48, -0.6, 0.64, 1.1, 0, 0.6, 0.8, 2.0, -0.8, 0, 0.6, 0.7};
    case IdentifyFamily::quat: {
      std::vector<double> q = {0.5, 0.3, -0.7, 0.4, -0.2, 0.9, 0.1, 0.35, 0.6, -0.1, -0.45, 0.65};
      for (int i = 0; i < 3; ++i) {
        double s = 0;
        for (int j = 0; j < 4; ++j) s += q[static_cast<std::size_t>(4 * i + j)] * q[static_cast<std::size_t>(4 * i + j)];
        s = std::sqrt(s);
        for (int j = 0; j < 4; ++j) q[static_cast<std::size_t>(4 * i + j)] /= s;
      }
      return q;
    }
    case IdentifyFamily::matrix: {
      std::vector<double> q = {0.5, 0.3, -0.7, 0.4, -0.2, 0.9, 0.1, 0.35, 0.6, -0.1, -0.45, 0.65};
      std::vector<double> wxyz(12), R(27);
      for (int i = 0; i < 3; ++i) {
        double s = 0;
        for (int j = 0; j < 4; ++j) s += q[static_cast<std::size_t>(4 * i + j)] * q[static_cast<std::size_t>(4 * i + j)];
        s = std::sqrt(s);
        for (int j = 0; j < 4; ++j) wxyz[static_cast<std::size_t>(4 * i + j)] = q[static_cast<std::size_t>(4 * i + j)] / s;
      }
      batch::quat_to_matrix(wxyz.data(), batch::QuatOrder::wxyz, R.data(), 3);
      return R;
    }
  }
  return {};
}

// ---- tolerance -------------------------------------------------------------------------------

struct TextDigits {
  bool number = false, exact = false;
  int significant = 0, decimals = 0, exponent = 0;  // exponent: of the leading digit
  double value = 0;
};

// `value`: the text's value when the caller has it (a double's own shortest text), else parsed.
TextDigits analyse(std::string_view t, const double* value = nullptr) {
  TextDigits d;
  while (!t.empty() && (t.front() == ' ' || t.front() == '\t')) t.remove_prefix(1);
  while (!t.empty() && (t.back() == ' ' || t.back() == '\t' || t.back() == '\r')) t.remove_suffix(1);
  if (t.empty()) return d;
  std::string s(t);
  if (value) {
    d.value = *value;
  } else {
    char* end = nullptr;
    d.value = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end != '\0') return d;
  }
  if (!std::isfinite(d.value)) return d;
  d.number = true;
  std::size_t i = 0;
  if (s[i] == '+' || s[i] == '-') ++i;
  std::string mant;
  int point = -1;
  for (; i < s.size() && s[i] != 'e' && s[i] != 'E'; ++i) {
    if (s[i] == '.') {
      point = static_cast<int>(mant.size());
    } else if (s[i] >= '0' && s[i] <= '9') {
      mant += s[i];
    } else {
      d.number = false;  // hex floats, inf, nan: not decimal text
      return d;
    }
  }
  int exp10 = 0;
  const bool has_exp = i < s.size();
  if (has_exp) exp10 = std::atoi(s.c_str() + i + 1);
  if (point < 0) point = static_cast<int>(mant.size());
  if (d.value == 0 || (!has_exp && point == static_cast<int>(mant.size()))) {
    d.exact = true;  // zeros and integers are taken as exact
    return d;
  }
  const std::size_t first = mant.find_first_not_of('0');
  d.significant = static_cast<int>(mant.size() - first);
  d.decimals = static_cast<int>(mant.size()) - point - exp10;
  d.exponent = point - static_cast<int>(first) - 1 + exp10;
  return d;
}

ToleranceEvidence evidence_of(const std::vector<TextDigits>& ds, const std::vector<double>& values) {
  ToleranceEvidence e;
  int dmax = 0, decmax = std::numeric_limits<int>::min(), emax = std::numeric_limits<int>::min();
  bool any = false, all_float = true;
  for (std::size_t i = 0; i < ds.size(); ++i) {
    const TextDigits& d = ds[i];
    if (!d.number) continue;
    ++e.values;
    e.largest = std::max(e.largest, std::fabs(d.value));
    // The largest magnitude sets the rounding step, integers included: data rounded to 3
    // digits write 168 as an integer, and its step is 0.5.
    if (d.value != 0) emax = std::max(emax, static_cast<int>(std::floor(std::log10(std::fabs(d.value)))));
    if (d.exact) continue;
    any = true;
    dmax = std::max(dmax, d.significant);
    decmax = std::max(decmax, d.decimals);
    const double v = values[i];
    const float f = static_cast<float>(v);
    bool is_float = static_cast<double>(f) == v;
    if (!is_float) {
      // float32 data written as the float's shortest text (to_chars of the float)
      char buf[32];
      const auto r = std::to_chars(buf, buf + sizeof buf, f);
      if (r.ec == std::errc()) {
        *r.ptr = '\0';
        is_float = std::strtod(buf, nullptr) == v;
      }
    }
    all_float = all_float && is_float;
  }
  // Values of at most two significant digits (0.5, 1.2, 30.5) are taken as typed by hand, i.e.
  // exact: rounded logs carry more digits than that, and a tolerance of a tenth of the values
  // would make every hypothesis fit. Such coarse data need a stated tolerance.
  if (!any || dmax <= 2) return e;
  e.significant_digits = dmax;
  e.float32 = all_float && dmax > 7;
  const double by_digits = 0.5 * std::pow(10.0, emax - dmax + 1);
  const double by_decimals = 0.5 * std::pow(10.0, -decmax);
  e.quantum = std::max(by_digits, by_decimals);
  if (e.float32) e.quantum = std::max(e.quantum, 8 * e.largest * 0x1.0p-24);
  return e;
}

double sensitivity(RepresentationKind k) {
  switch (k) {
    case RepresentationKind::matrix: return 3;
    case RepresentationKind::quat_wxyz:
    case RepresentationKind::quat_xyzw: return 4;
    case RepresentationKind::euler:
    case RepresentationKind::rpy: return 3;
    case RepresentationKind::rotvec: return 3.5;
    case RepresentationKind::axis_angle: return 6.5;
    case RepresentationKind::mrp:
    case RepresentationKind::gibbs: return 8;
  }
  return 8;
}

std::string evidence_words(const ToleranceEvidence& e) {
  if (e.values == 0 || e.quantum == 0) return "full precision (or exact short values)";
  if (e.float32) return "float32 values";
  return std::to_string(e.significant_digits) + " significant digits";
}

}  // namespace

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

// ---- tolerance -------------------------------------------------------------------------------

ToleranceEvidence tolerance_evidence(const std::vector<std::string_view>& texts) {
  std::vector<TextDigits> ds;
  std::vector<double> vs;
  ds.reserve(texts.size());
  vs.reserve(texts.size());
  for (std::string_view t : texts) {
    ds.push_back(analyse(t));
    vs.push_back(ds.back().value);
  }
  return evidence_of(ds, vs);
}

ToleranceEvidence tolerance_evidence(const double* values, std::size_t count) {
  // At most 16384 values, in 64 runs spread over the array (a run keeps whole rows together):
  // the digits of a data set are uniform, and writing every value of a large batch would cost
  // more than identifying it. The largest magnitude is taken over all values.
  constexpr std::size_t sample = 16384, runs = 64;
  std::vector<std::size_t> picked;
  if (count <= sample) {
    picked.resize(count);
    std::iota(picked.begin(), picked.end(), std::size_t(0));
  } else {
    const std::size_t run = sample / runs;
    for (std::size_t r = 0; r < runs; ++r) {
      const std::size_t start = (count - run) / (runs - 1) * r;
      for (std::size_t i = 0; i < run; ++i) picked.push_back(start + i);
    }
  }
  std::vector<TextDigits> ds;
  std::vector<double> vs;
  ds.reserve(picked.size());
  vs.reserve(picked.size());
  for (std::size_t i : picked) {
    vs.push_back(values[i]);
    if (!std::isfinite(values[i])) {
      ds.push_back(TextDigits{});
      continue;
    }
    ds.push_back(analyse(shortest_text(values[i]), &values[i]));
  }
  ToleranceEvidence e = evidence_of(ds, vs);
  if (count > sample) {
    double largest = 0;
    for (std::size_t i = 0; i < count; ++i)
      if (std::isfinite(values[i])) largest = std::max(largest, std::fabs(values[i]));
    if (e.quantum > 0 && largest > e.largest) {
      // The largest value's last digit at the sample's significant digits.
      const int emax = static_cast<int>(std::floor(std::log10(largest)));
      e.quantum = std::max(e.quantum, 0.5 * std::pow(10.0, emax - e.significant_digits + 1));
      if (e.float32) e.quantum = std::max(e.quantum, 8 * largest * 0x1.0p-24);
    }
    e.largest = std::max(e.largest, largest);
    e.values = count;
  }
  return e;
}

IdentifyTolerance default_identify_tolerance(const Representation& known, bool known_degrees,
                                             const ToleranceEvidence& ke, IdentifyFamily unknown,
                                             const ToleranceEvidence& ue, double stated) {
  IdentifyTolerance t;
  if (stated != -1) {
    if (!std::isfinite(stated) || stated < 0)
      throw invalid_input("default_identify_tolerance",
                          "the tolerance must be a finite angle >= 0 in radians, got " + num(stated));
    t.value = t.radians = t.degrees = stated;
    t.reason = "stated: " + num(stated) + " rad";
    return t;
  }
  double kq = ke.quantum;
  if (known_degrees && (known.has_euler_solution() || known.kind() == RepresentationKind::rotvec)) kq *= kPi / 180;
  const double known_err = sensitivity(known.kind()) * kq;
  const double unknown_err = sensitivity(base_format(unknown).kind()) * ue.quantum;
  const bool angles = unknown != IdentifyFamily::quat && unknown != IdentifyFamily::matrix;
  constexpr double floor = 1e-12, cap = 0.1;
  const auto bounded = [&](double x) { return std::min(cap, std::max(floor, x)); };
  t.radians = bounded(2 * (known_err + unknown_err));
  // axis-angle: only the angle is in degrees; its axis's rounding stays as it is.
  const double unknown_deg_err = unknown == IdentifyFamily::axis_angle ? unknown_err * (1 + kPi / 180) / 2
                                                                        : unknown_err * kPi / 180;
  t.degrees = angles ? bounded(2 * (known_err + unknown_deg_err)) : t.radians;
  t.value = t.radians;
  t.reason = "from " + evidence_words(ue) + " in the unknown values and " + evidence_words(ke) + " in the known ones";
  if (t.radians == floor) t.reason += " (at least 1e-12 rad, for double arithmetic)";
  if (t.radians == cap || t.degrees == cap) t.reason += " (at most 0.1 rad: for coarser data state the tolerance)";
  return t;
}

// ---- reading and writing one hypothesis ------------------------------------------------------

batch::Report read_under_hypothesis(const IdentifyHypothesis& h, const double* unknown, double* R, std::size_t n,
                                    const batch::Options& options) {
  if (n > 0 && (unknown == nullptr || R == nullptr))
    throw invalid_input("read_under_hypothesis", "null array for n = " + std::to_string(n) + " rows");
  Base b = base_of(h);
  const std::size_t k = static_cast<std::size_t>(b.rep.value_count());
  // The front ends' path: the values rewritten by apply_input_modifiers (direction, storage, JPL)
  // and read by the conversion engine (batch::convert), then the frame change composed.
  std::vector<double> order(n * k), rewritten(n * k);
  Base storage = b;
  storage.by_axis = false;
  rewrite_rows(storage, unknown, order.data(), n);  // angle-first → angle-last only
  const InputModifiers m = h.modifiers();
  Representation rep = b.rep;
  for (std::size_t i = 0; i < n; ++i) rep = apply_input_modifiers(b.rep, m, order.data() + i * k, rewritten.data() + i * k).representation;
  Base read = b;
  read.rep = rep;
  const batch::Report report =
      convert_to_matrices(rep, rewritten.data(), R, n, unknown_conversion(read), options.threads, options.status);
  if (!h.world.is_identity() || !h.body.is_identity()) {
    const VariantMap v = variant_map(false, h.world.index, h.body.index);
    for (std::size_t i = 0; i < n; ++i) {
      double x[9];
      std::memcpy(x, R + 9 * i, sizeof x);
      for (int e = 0; e < 9; ++e) R[9 * i + static_cast<std::size_t>(e)] = v.sign[static_cast<std::size_t>(e)] * x[v.src[static_cast<std::size_t>(e)]];
    }
  }
  return report;
}

batch::Report write_under_hypothesis(const IdentifyHypothesis& h, const double* R, double* unknown, std::size_t n,
                                     const batch::Options& options) {
  if (n > 0 && (unknown == nullptr || R == nullptr))
    throw invalid_input("write_under_hypothesis", "null array for n = " + std::to_string(n) + " rows");
  const Base b = base_of(h);
  const std::size_t k = static_cast<std::size_t>(b.rep.value_count());
  // R_read from R: undo the frames (R_hyp = P_worldᵀ R P_body) and the direction.
  const VariantMap v = variant_map(false, h.world.index, h.body.index);
  const bool t = transposed(h);
  std::vector<double> Rread(9 * n), vals(k * n);
  for (std::size_t i = 0; i < n; ++i) {
    double hyp[9];
    for (int e = 0; e < 9; ++e) hyp[v.src[static_cast<std::size_t>(e)]] = v.sign[static_cast<std::size_t>(e)] * R[9 * i + static_cast<std::size_t>(e)];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) Rread[9 * i + static_cast<std::size_t>(3 * r + c)] = t ? hyp[3 * c + r] : hyp[3 * r + c];
  }
  ConversionOptions conv;
  conv.degrees = b.degrees;
  const batch::Report report =
      batch::convert(Representation::of(RepresentationKind::matrix), Rread.data(), b.rep, vals.data(), n, conv, options);
  for (std::size_t i = 0; i < n; ++i) {
    const double* s = vals.data() + i * k;
    double* o = unknown + i * k;
    if (b.angle_first) {
      o[0] = s[3];
      o[1] = s[0];
      o[2] = s[1];
      o[3] = s[2];
    } else if (b.by_axis) {
      for (int j = 0; j < 3; ++j) o[b.rep.sequence().axis(j)] = s[j];
    } else {
      std::memcpy(o, s, sizeof(double) * k);
    }
  }
  return report;
}

// ---- identify --------------------------------------------------------------------------------

const IdentifyCandidate& IdentifyResult::best() const {
  if (candidates.empty()) throw invalid_input("IdentifyResult::best", "the result lists no candidate");
  return candidates.front();
}

namespace {

struct Reading {
  int base;
  bool t;
  int world, body;
  double d2 = 0;  // max ‖ΔR‖²_F so far (a lower bound once rejected)
  std::size_t worst = 0;
  bool alive = true;
  bool complete = false;  // d2 is over all pairs
};

// Simplicity of a hypothesis' convert arguments: fewer modifiers first (the class's name).
int complexity(const IdentifyHypothesis& h) {
  int c = 0;
  if (h.family == IdentifyFamily::euler && h.by_axis) c += 2;
  if (h.inverse) c += 2;
  if (h.jpl) c += 1;
  if (h.column_major) c += 1;
  if (h.angle_first) c += 1;
  if (!h.world.is_identity()) c += 4;
  if (!h.body.is_identity()) c += 4;
  if (h.family == IdentifyFamily::euler && h.sequence.is_extrinsic()) c += 0;
  return c;
}

std::string class_words(const std::vector<const IdentifyHypothesis*>& members) {
  const IdentifyHypothesis& p = *members.front();
  std::vector<std::string> parts{p.words()};
  if (p.family == IdentifyFamily::euler && p.world.is_identity() && p.body.is_identity()) {
    const EulerSequence rev = p.sequence.reversed();
    if (!p.by_axis) parts.push_back("same as " + seq_words(rev) + " with the angles reversed");
    if (p.inverse && !p.by_axis)
      parts.push_back("i.e. " + seq_words(case_flipped(p.sequence)) +
                      " with the angles negated (clockwise-positive angles, as a left-handed engine reports them)");
  }
  std::size_t listed = 0;
  for (std::size_t i = 1; i < members.size(); ++i) {
    if (listed == 3) {
      parts.push_back("and " + std::to_string(members.size() - 1 - listed) + " more names of the same convention");
      break;
    }
    parts.push_back("same as " + members[i]->words());
    ++listed;
  }
  return join(parts, "; ");
}

void fill_texts(IdentifyCandidate& c) {
  const IdentifyHypothesis& h = c.hypothesis;
  c.family = to_string(h.family);
  c.format = h.format();
  c.unit = h.unit();
  c.angle_storage = h.angle_storage();
  c.direction = h.direction();
  c.quat_order = h.quat_order_name();
  c.product = h.product();
  c.layout = h.layout();
  c.frames = h.frames_text();
  c.convert_args = h.convert_args();
  c.convert_note = h.convert_note();
  c.words = h.words();
}

std::string rad_text(double r) {
  if (r == std::numeric_limits<double>::infinity()) return "unreadable (the values are not a rotation under it)";
  return short_num(r) + " rad (" + short_num(r * 180 / kPi) + "°)";
}

}  // namespace

IdentifyResult identify(const Representation& known, const double* known_values, const double* unknown,
                        std::size_t n, IdentifyFamily family, const IdentifyOptions& opt) {
  static const char* fn = "identify";
  if (n == 0) throw invalid_input(fn, "no pairs: identify needs at least one pair of known and unknown values");
  if (known_values == nullptr || unknown == nullptr)
    throw invalid_input(fn, "null array for n = " + std::to_string(n) + " pairs");
  const std::size_t kk = static_cast<std::size_t>(known.value_count());
  const std::size_t uk = static_cast<std::size_t>(identify_value_count(family));
  for (std::size_t i = 0; i < n * uk; ++i)
    if (!std::isfinite(unknown[i]))
      throw invalid_input(fn, "pair " + std::to_string(i / uk + 1) + ": unknown value " + std::to_string(i % uk + 1) +
                                  " is NaN or Inf; every value must be finite");

  IdentifyResult res;
  res.family = family;
  res.pairs = n;

  // The known rotations, as matrices (quaternions and axes normalized, matrices projected: the
  // text's rounding is the tolerance's business).
  std::vector<double> K(9 * n);
  {
    ConversionOptions kc;
    kc.degrees = opt.known_degrees;
    kc.normalize = known.is_quaternion() || known.kind() == RepresentationKind::axis_angle;
    kc.project = known.kind() == RepresentationKind::matrix;
    const batch::Report r = convert_to_matrices(known, known_values, K.data(), n, kc, opt.threads);
    if (r.invalid > 0) {
      const std::size_t i = r.first_invalid;
      ConvertedRotation<double> rot;
      ConversionReport<double> rep;
      ConversionDiagnostic<double> diag;
      try_read_rotation(known, known_values + i * kk, kk, kc, rot, rep, &diag);
      throw invalid_input(fn, "pair " + std::to_string(i + 1) + ": the known values (" + known.name() +
                                  ") are not a rotation: " + conversion_message(known, diag));
    }
  }

  // Tolerance.
  const ToleranceEvidence ke = opt.known_evidence ? *opt.known_evidence : tolerance_evidence(known_values, n * kk);
  const ToleranceEvidence ue = opt.unknown_evidence ? *opt.unknown_evidence : tolerance_evidence(unknown, n * uk);
  res.tolerance = default_identify_tolerance(known, opt.known_degrees, ke, family, ue, opt.tolerance < 0 ? -1 : opt.tolerance);
  const double d2_tol_rad = distance2_of_angle(res.tolerance.radians);
  const double d2_tol_deg = distance2_of_angle(res.tolerance.degrees);

  // The space: hypotheses → readings (base, transposition, frames) → bases.
  const std::vector<IdentifyHypothesis> hyps = identify_hypotheses(family, opt.frames);
  res.hypotheses = hyps.size();
  std::vector<Base> bases;
  std::vector<Reading> readings;
  std::map<std::tuple<int, bool, int, int>, int> reading_index;
  std::vector<int> hyp_reading(hyps.size());
  for (std::size_t i = 0; i < hyps.size(); ++i) {
    const Base b = base_of(hyps[i]);
    int bi = -1;
    for (std::size_t j = 0; j < bases.size(); ++j)
      if (bases[j] == b) bi = static_cast<int>(j);
    if (bi < 0) {
      bases.push_back(b);
      bi = static_cast<int>(bases.size() - 1);
    }
    const auto key = std::make_tuple(bi, transposed(hyps[i]), hyps[i].world.index, hyps[i].body.index);
    auto it = reading_index.find(key);
    if (it == reading_index.end()) {
      Reading r{bi, transposed(hyps[i]), hyps[i].world.index, hyps[i].body.index};
      readings.push_back(r);
      it = reading_index.emplace(key, static_cast<int>(readings.size() - 1)).first;
    }
    hyp_reading[i] = it->second;
  }
  std::vector<VariantMap> maps(readings.size());
  for (std::size_t r = 0; r < readings.size(); ++r)
    maps[r] = variant_map(readings[r].t, readings[r].world, readings[r].body);
  std::vector<std::vector<int>> base_readings(bases.size());
  for (std::size_t r = 0; r < readings.size(); ++r) base_readings[static_cast<std::size_t>(readings[r].base)].push_back(static_cast<int>(r));

  // Blocks: every reading of a base that still has one alive; rejection at the first block
  // with a pair beyond the tolerance.
  const std::vector<Block> blocks = blocks_of(n);
  std::vector<double> U, tmp;
  for (std::size_t bi = 0; bi < bases.size(); ++bi) {
    std::vector<int>& rs = base_readings[bi];
    for (const Block& blk : blocks) {
      bool any = false;
      for (int r : rs) any = any || readings[static_cast<std::size_t>(r)].alive;
      if (!any) break;
      const std::size_t m = blk.end - blk.begin;
      U.resize(9 * m);
      read_base_block(bases[bi], unknown, blk.begin, blk.end, tmp, U.data(), opt.threads);
      for (int ri : rs) {
        Reading& r = readings[static_cast<std::size_t>(ri)];
        if (!r.alive) continue;
        block_distance(K.data() + 9 * blk.begin, U.data(), m, maps[static_cast<std::size_t>(ri)], r.d2, r.worst, blk.begin);
        if (!(r.d2 <= (bases[bi].degrees ? d2_tol_deg : d2_tol_rad))) r.alive = false;
      }
    }
    for (int ri : rs) {
      Reading& r = readings[static_cast<std::size_t>(ri)];
      if (r.alive) r.complete = true;
    }
  }

  // The closest misses: complete the residuals of the rejected readings in the order of their
  // lower bounds until the next bound exceeds the near_misses-th complete residual.
  const auto complete_reading = [&](int ri) {
    Reading& r = readings[static_cast<std::size_t>(ri)];
    if (r.complete) return;
    r.d2 = 0;
    for (const Block& blk : blocks) {
      const std::size_t m = blk.end - blk.begin;
      U.resize(9 * m);
      read_base_block(bases[static_cast<std::size_t>(r.base)], unknown, blk.begin, blk.end, tmp, U.data(), opt.threads);
      block_distance(K.data() + 9 * blk.begin, U.data(), m, maps[static_cast<std::size_t>(ri)], r.d2, r.worst, blk.begin);
      if (r.d2 == std::numeric_limits<double>::infinity()) break;
    }
    r.complete = true;
  };
  {
    std::vector<int> rejected;
    for (std::size_t r = 0; r < readings.size(); ++r)
      if (!readings[r].alive) rejected.push_back(static_cast<int>(r));
    std::sort(rejected.begin(), rejected.end(), [&](int a, int b) {
      return readings[static_cast<std::size_t>(a)].d2 < readings[static_cast<std::size_t>(b)].d2;
    });
    // The near misses are counted in hypotheses; readings shared by several hypotheses count as one here, which only
    // completes more than needed.
    const std::size_t want = std::max<std::size_t>(opt.near_misses, 1);
    std::vector<double> done;
    for (int ri : rejected) {
      if (done.size() >= want) {
        std::nth_element(done.begin(), done.begin() + static_cast<long>(want - 1), done.end());
        if (readings[static_cast<std::size_t>(ri)].d2 > done[want - 1]) break;
      }
      complete_reading(ri);
      done.push_back(readings[static_cast<std::size_t>(ri)].d2);
    }
  }

  // Candidates: consistent hypotheses, then the closest complete misses.
  struct Entry {
    std::size_t hyp;
    double residual;
  };
  std::vector<Entry> consistent, misses;
  for (std::size_t i = 0; i < hyps.size(); ++i) {
    const Reading& r = readings[static_cast<std::size_t>(hyp_reading[i])];
    if (r.alive)
      consistent.push_back({i, angle_of_distance2(r.d2)});
    else if (r.complete)
      misses.push_back({i, angle_of_distance2(r.d2)});
  }
  res.consistent_count = consistent.size();
  res.all_consistent = consistent.size() == hyps.size();
  const auto by_residual = [&](const Entry& a, const Entry& b) {
    if (a.residual != b.residual) return a.residual < b.residual;
    const int ca = complexity(hyps[a.hyp]), cb = complexity(hyps[b.hyp]);
    if (ca != cb) return ca < cb;
    return a.hyp < b.hyp;
  };
  std::sort(consistent.begin(), consistent.end(), by_residual);
  std::sort(misses.begin(), misses.end(), by_residual);
  if (consistent.size() > opt.max_candidates) {
    consistent.resize(opt.max_candidates);
    res.truncated = true;
  }
  if (misses.size() > opt.near_misses) misses.resize(opt.near_misses);

  // Classes: the probe readings of each listed hypothesis, compared exactly (to 1e-7).
  std::vector<Entry> listed = consistent;
  listed.insert(listed.end(), misses.begin(), misses.end());
  const std::vector<double> probes = probe_values(family);
  const std::size_t np = probes.size() / uk;
  std::map<std::vector<long long>, int> class_of_key;
  std::vector<int> class_of(listed.size());
  int classes = 0;
  for (std::size_t i = 0; i < listed.size(); ++i) {
    std::vector<double> R(9 * np);
    read_under_hypothesis(hyps[listed[i].hyp], probes.data(), R.data(), np);
    std::vector<long long> key(R.size() + 1);
    key[0] = i < consistent.size() ? 1 : 0;  // a class is consistent or not as a whole; keep listed halves apart
    for (std::size_t e = 0; e < R.size(); ++e) key[e + 1] = std::llround(R[e] * 1e7);
    auto it = class_of_key.find(key);
    if (it == class_of_key.end()) it = class_of_key.emplace(key, classes++).first;
    class_of[i] = it->second;
  }
  // Order the classes by their best member (the listed order), members by simplicity.
  std::vector<int> first_of(static_cast<std::size_t>(classes), -1);
  for (std::size_t i = 0; i < listed.size(); ++i)
    if (first_of[static_cast<std::size_t>(class_of[i])] < 0) first_of[static_cast<std::size_t>(class_of[i])] = static_cast<int>(i);
  std::vector<int> order(static_cast<std::size_t>(classes));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return first_of[static_cast<std::size_t>(a)] < first_of[static_cast<std::size_t>(b)]; });
  std::vector<int> rank(static_cast<std::size_t>(classes));
  for (int i = 0; i < classes; ++i) rank[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])] = i;
  std::vector<std::size_t> pos(listed.size());
  std::iota(pos.begin(), pos.end(), 0);
  std::stable_sort(pos.begin(), pos.end(), [&](std::size_t a, std::size_t b) {
    const int ra = rank[static_cast<std::size_t>(class_of[a])], rb = rank[static_cast<std::size_t>(class_of[b])];
    if (ra != rb) return ra < rb;
    const int ca = complexity(hyps[listed[a].hyp]), cb = complexity(hyps[listed[b].hyp]);
    if (ca != cb) return ca < cb;
    return a < b;
  });
  res.classes.resize(static_cast<std::size_t>(classes));
  for (std::size_t j = 0; j < pos.size(); ++j) {
    const std::size_t i = pos[j];
    IdentifyCandidate c;
    c.hypothesis = hyps[listed[i].hyp];
    c.residual = listed[i].residual;
    c.consistent = i < consistent.size();
    c.tolerance = c.hypothesis.degrees ? res.tolerance.degrees : res.tolerance.radians;
    c.class_id = rank[static_cast<std::size_t>(class_of[i])];
    c.worst_pair = readings[static_cast<std::size_t>(hyp_reading[listed[i].hyp])].worst;
    fill_texts(c);
    IdentifyClass& cl = res.classes[static_cast<std::size_t>(c.class_id)];
    if (cl.members.empty()) {
      cl.id = c.class_id;
      cl.consistent = c.consistent;
      cl.residual = c.residual;
    }
    cl.residual = std::min(cl.residual, c.residual);
    cl.members.push_back(res.candidates.size());
    res.candidates.push_back(std::move(c));
  }
  for (IdentifyClass& cl : res.classes) {
    std::vector<const IdentifyHypothesis*> ms;
    for (std::size_t m : cl.members) ms.push_back(&res.candidates[m].hypothesis);
    cl.words = class_words(ms);
    if (cl.consistent) ++res.consistent_classes;
  }
  res.ambiguous = res.consistent_classes > 1;
  if (!res.candidates.empty() && res.candidates.front().hypothesis.degrees)
    res.tolerance.value = res.tolerance.degrees;
  const double tol = res.tolerance.value;

  // A rotation that separates the consistent classes: for each of a fixed set of generic
  // rotations, the values each class's program would write for it, read under every other class.
  if (res.ambiguous && res.consistent_classes <= 200) {
    std::vector<const IdentifyHypothesis*> reps;
    for (const IdentifyClass& cl : res.classes)
      if (cl.consistent) reps.push_back(&res.candidates[cl.members.front()].hypothesis);
    const std::size_t C = reps.size();
    UniformRotationSampler sampler(0x1d3a7f00u);
    const double thr = std::max(10 * std::max(res.tolerance.radians, res.tolerance.degrees), 1e-6);
    std::optional<IdentifySeparating> best;
    for (int s = 0; s < 8; ++s) {
      const UnitQuaternion<double> q = sampler.quaternion();
      double qa[4] = {q.w(), q.x(), q.y(), q.z()}, S[9];
      batch::quat_to_matrix(qa, batch::QuatOrder::wxyz, S, 1);
      // written[c]: the values of class c's program; read[c][d]: them read under class d.
      std::vector<std::vector<double>> written(C, std::vector<double>(uk));
      for (std::size_t c = 0; c < C; ++c) write_under_hypothesis(*reps[c], S, written[c].data(), 1);
      std::vector<std::vector<bool>> split(C, std::vector<bool>(C, true));
      for (std::size_t c = 0; c < C; ++c)
        for (std::size_t d = 0; d < C; ++d) {
          if (c == d) continue;
          double R[9];
          read_under_hypothesis(*reps[d], written[c].data(), R, 1);
          double d2 = 0;
          for (int e = 0; e < 9; ++e) d2 += (R[e] - S[e]) * (R[e] - S[e]);
          const double ang = angle_of_distance2(d2);
          if (!(ang > thr)) {
            split[c][d] = false;
            split[d][c] = false;
          }
        }
      std::size_t alone = 0;
      for (std::size_t c = 0; c < C; ++c) {
        bool all = true;
        for (std::size_t d = 0; d < C; ++d) all = all && (c == d || split[c][d]);
        alone += all ? 1 : 0;
      }
      if (!best || alone > best->classes_split) {
        IdentifySeparating sep{q, std::vector<double>(kk), alone == C, alone, ""};
        ConversionOptions kc;
        kc.degrees = opt.known_degrees;
        batch::convert(Representation::of(RepresentationKind::matrix), S, known, sep.known_values.data(), 1, kc);
        best = sep;
        if (alone == C) break;
      }
    }
    if (best && best->classes_split > 0) {
      std::vector<std::string> vs;
      for (double v : best->known_values) vs.push_back(num(v));
      best->words = "a pair with the known rotation " + known.name() + " " + join(vs, " ") +
                    (opt.known_degrees ? " (deg)" : "") +
                    (best->splits_all ? " would separate the " + std::to_string(C) + " classes that fit"
                                      : " would set " + std::to_string(best->classes_split) + " of the " +
                                            std::to_string(C) + " classes that fit apart from the others");
      res.separating = best;
    }
  }

  // The answer in words. Identity rotations are named as the reason when every known one is one.
  bool known_identity = true;
  {
    const double d2_id = distance2_of_angle(res.tolerance.radians);
    for (std::size_t i = 0; i < n && known_identity; ++i) {
      double d2 = 0;
      for (int e = 0; e < 9; ++e) {
        const double d = K[9 * i + static_cast<std::size_t>(e)] - (e % 4 == 0 ? 1.0 : 0.0);
        d2 += d * d;
      }
      known_identity = d2 <= d2_id;
    }
  }
  res.known_identity = known_identity;
  const std::string fam = to_string(family);
  const std::string tol_words = "tolerance " + short_num(tol) + " rad, " + res.tolerance.reason;
  if (!res.fits()) {
    if (res.candidates.empty()) {
      res.summary = "no convention of " + fam + " fits (" + tol_words + ")";
    } else {
      const IdentifyCandidate& c = res.candidates.front();
      res.summary = "no convention of " + fam + " fits; the closest is " + res.classes[0].words + " with residual " +
                    rad_text(c.residual) + " at pair " + std::to_string(c.worst_pair + 1) + " (" + tol_words +
                    "). Check that the two columns hold the same rotations, the family (" + identify_family_names() +
                    "), and the known format";
    }
  } else if (res.all_consistent || known_identity) {
    res.summary = (res.all_consistent ? "every convention of " + fam + " fits"
                                      : std::to_string(res.consistent_count) + " conventions of " + fam + " fit") +
                  (known_identity ? ": the known rotations are all (close to) the identity, which reads the same in "
                                    "every convention"
                                  : ": these rotations read the same in every convention") +
                  (opt.frames && !res.all_consistent ? " and under every frame change that maps the world frame like "
                                                       "the body frame"
                                                     : "") +
                  ", so nothing can be identified from them (" + tol_words + ")" +
                  (res.separating ? "; " + res.separating->words : "");
  } else if (res.ambiguous) {
    res.summary = (res.truncated ? std::to_string(res.consistent_count) + " conventions of " + fam + " (at least " +
                                       std::to_string(res.consistent_classes) + " classes; the first " +
                                       std::to_string(opt.max_candidates) + " are listed)"
                                 : std::to_string(res.consistent_classes) + " conventions of " + fam) +
                  " fit these pairs and cannot be told apart by them; the best is " + res.classes[0].words +
                  " (residual " + rad_text(res.candidates.front().residual) + "; " + tol_words + ")" +
                  (res.separating ? "; " + res.separating->words : "");
  } else {
    res.summary = fam + ": " + res.classes[0].words + " (residual " + rad_text(res.candidates.front().residual) +
                  " over " + std::to_string(n) + (n == 1 ? " pair; " : " pairs; ") + tol_words + ")";
  }
  return res;
}

IdentifyResult identify(const std::vector<UnitQuaternion<double>>& known, const double* unknown, std::size_t n,
                        IdentifyFamily family, const IdentifyOptions& options) {
  if (known.size() != n)
    throw invalid_input("identify", std::to_string(known.size()) + " known rotations for " + std::to_string(n) +
                                        " rows of unknown values; the counts must be equal");
  std::vector<double> v(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    v[4 * i] = known[i].w();
    v[4 * i + 1] = known[i].x();
    v[4 * i + 2] = known[i].y();
    v[4 * i + 3] = known[i].z();
  }
  IdentifyOptions o = options;
  o.known_degrees = false;
  if (!o.known_evidence) o.known_evidence = ToleranceEvidence{};  // the library's own values: full precision
  return identify(Representation::of(RepresentationKind::quat_wxyz), v.data(), unknown, n, family, o);
}

IdentifyResult identify(const std::vector<RotationMatrix<double>>& known, const double* unknown, std::size_t n,
                        IdentifyFamily family, const IdentifyOptions& options) {
  if (known.size() != n)
    throw invalid_input("identify", std::to_string(known.size()) + " known rotations for " + std::to_string(n) +
                                        " rows of unknown values; the counts must be equal");
  std::vector<double> v(9 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) v[9 * i + static_cast<std::size_t>(3 * r + c)] = known[i](r, c);
  IdentifyOptions o = options;
  o.known_degrees = false;
  if (!o.known_evidence) o.known_evidence = ToleranceEvidence{};
  return identify(Representation::of(RepresentationKind::matrix), v.data(), unknown, n, family, o);
}

}  // namespace rotkit
