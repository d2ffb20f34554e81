// identify's tolerance (rotkit/identify.hpp): the evidence of the values' precision (digits
// given in the text, float32-looking data) and the default tolerance derived from it.
// CONVENTIONS §5b.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <system_error>

#include "internal.hpp"
#include "rotkit/angles.hpp"
#include "rotkit/text.hpp"

namespace rotkit {

namespace {

struct TextDigits {
  bool number = false, exact = false;
  int significant = 0, decimals = 0;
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

using namespace identify_internal;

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
  if (known_degrees && (known.has_euler_solution() || known.kind() == RepresentationKind::rotvec)) kq = deg_to_rad_linear(kq);
  const double known_err = sensitivity(known.kind()) * kq;
  const double unknown_err = sensitivity(base_format(unknown).kind()) * ue.quantum;
  const bool angles = unknown != IdentifyFamily::quat && unknown != IdentifyFamily::matrix;
  constexpr double floor = 1e-12, cap = 0.1;
  const auto bounded = [&](double x) { return std::min(cap, std::max(floor, x)); };
  t.radians = bounded(2 * (known_err + unknown_err));
  // axis-angle: only the angle is in degrees; its axis's rounding stays as it is.
  const double unknown_deg_err = unknown == IdentifyFamily::axis_angle ? (unknown_err + deg_to_rad_linear(unknown_err)) / 2
                                                                        : deg_to_rad_linear(unknown_err);
  t.degrees = angles ? bounded(2 * (known_err + unknown_deg_err)) : t.radians;
  t.value = t.radians;
  t.reason = "from " + evidence_words(ue) + " in the unknown values and " + evidence_words(ke) + " in the known ones";
  if (t.radians == floor) t.reason += " (at least 1e-12 rad, for double arithmetic)";
  if (t.radians == cap || t.degrees == cap) t.reason += " (at most 0.1 rad: for coarser data state the tolerance)";
  return t;
}

}  // namespace rotkit
