// libFuzzer target: the rotkit command-line tool's number and argument parsing
// (tools/rotkit: parse_number in common.hpp, the CLI11 application of run.cpp with its
// subcommands). The target links the tool's library part (rotkit_cli_lib, fuzz/CMakeLists.txt)
// and calls rotkit::cli::run(args, out, err) with string streams.
//
// Input: a mode byte, then
//  mode 0: one token for parse_number;
//  mode 1: a whole command line, tokens separated by '\n';
//  mode 2: `convert --from <format> --to matrix,quat-wxyz --json [--deg] [--project]
//          [--normalize] -- <values>`, the format chosen by a byte and the values printed
//          from arbitrary doubles (NaN, Inf, huge, subnormal included).
// Invariants (the CLI's documented contract, tools/rotkit/common.hpp and `convert --help`):
//  - parse_number accepts exactly the decimal literals [+|-] (d+[.d*] | .d+) [(e|E)[+|-]d+]
//    whose value is finite, returning strtod's value; a non-finite or out-of-range literal
//    (nan, inf, 1e999) is exit code 3; anything else is exit code 2 — decided here by an
//    independent grammar;
//  - the tool exits with 0, 2 or 3, never 1 (internal error) or a crash; a failure prints
//    "rotkit: error: " on stderr and nothing on stdout; a success prints no NaN/Inf;
//  - mode 2 success: the printed matrix is a rotation, the printed quaternion is unit, and
//    they are the same rotation (parsed back from the JSON, checked in long double).
#include <cctype>
#include <iostream>
#include <sstream>
#include <vector>

#include "cli.hpp"
#include "common.hpp"
#include "fuzz_common.hpp"

using fuzz::eps;
using fuzz::ld;

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

/// 0: a finite decimal literal per the documented grammar; 3: a literal of a non-finite
/// value (nan, inf, infinity, nan(...)); 2: anything else. (Range is checked by the caller.)
int classify_token(const std::string& t) {
  size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  std::string rest = t.substr(i);
  std::string low;
  for (char c : rest) low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (low == "inf" || low == "infinity" || low == "nan") return 3;
  if (low.rfind("nan(", 0) == 0 && low.back() == ')') {
    bool ok = true;
    for (size_t k = 4; k + 1 < low.size(); ++k) ok = ok && (std::isalnum(static_cast<unsigned char>(low[k])) || low[k] == '_');
    if (ok) return 3;
  }
  size_t digits = 0;
  while (i < t.size() && is_digit(t[i])) ++i, ++digits;
  if (i < t.size() && t[i] == '.') {
    ++i;
    while (i < t.size() && is_digit(t[i])) ++i, ++digits;
  }
  if (digits == 0) return 2;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    size_t ed = 0;
    while (i < t.size() && is_digit(t[i])) ++i, ++ed;
    if (ed == 0) return 2;
  }
  return i == t.size() ? 0 : 2;
}

void check_parse_number(const std::string& tok) {
  const int cls = classify_token(tok);
  try {
    const double v = rotkit::cli::parse_number(tok, "value 1");
    fuzz::require(cls == 0, "parse_number accepted a token outside the grammar", tok);
    fuzz::require(std::isfinite(v), "parse_number returned a non-finite value", tok);
    const double ref = std::strtod(tok.c_str(), nullptr);
    fuzz::require(v == ref || (v == 0 && ref == 0), "parse_number differs from strtod", tok + " -> " + fuzz::num(v));
  } catch (const rotkit::cli::cli_error& e) {
    const std::string m = e.what();
    if (cls == 0) {
      fuzz::require(e.code() == rotkit::cli::exit_invalid && std::isinf(std::strtod(tok.c_str(), nullptr)),
                    "parse_number refused a finite decimal literal", tok + ": " + m);
    } else {
      fuzz::require(e.code() == (cls == 3 ? rotkit::cli::exit_invalid : rotkit::cli::exit_usage),
                    "parse_number: wrong exit code", tok + ": " + m + " code " + std::to_string(e.code()));
    }
    fuzz::require(m.rfind("value 1", 0) == 0, "parse_number message does not name the value", m);
  } catch (...) {
    fuzz::fail("parse_number threw something other than cli_error", tok);
  }
}

struct Run {
  int rc;
  std::string out, err;
};

Run run_cli(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  int rc = -1;
  try {
    rc = rotkit::cli::run(args, out, err);
  } catch (...) {
    fuzz::fail("an exception escaped rotkit::cli::run");
  }
  return {rc, out.str(), err.str()};
}

std::string joined(const std::vector<std::string>& a) {
  std::string s = "rotkit";
  for (const auto& x : a) s += " '" + x + "'";
  return s;
}

bool asks_for_help(const std::vector<std::string>& a) {
  for (const auto& x : a)
    if (x == "-h" || x == "--help" || x == "--version" || x == "--help-all") return true;
  return false;
}

void check_run(const std::vector<std::string>& args, const Run& r) {
  const std::string ctx = joined(args) + "\nstdout: " + r.out + "\nstderr: " + r.err;
  fuzz::require(r.rc == 0 || r.rc == 2 || r.rc == 3, "CLI exit code is not 0, 2 or 3", ctx + "\nrc " + std::to_string(r.rc));
  if (r.rc != 0) {
    fuzz::require(r.err.rfind("rotkit: error: ", 0) == 0, "failure without 'rotkit: error: ' on stderr", ctx);
    fuzz::require(r.out.empty(), "failure printed on stdout", ctx);
  } else if (!asks_for_help(args) && r.out.find("Usage:") == std::string::npos) {  // help text names NaN/Inf
    std::string low;
    for (char c : r.out) low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    fuzz::require(low.find("nan") == std::string::npos && low.find("inf") == std::string::npos,
                  "success printed NaN or Inf", ctx);
  }
}

/// The numbers of the JSON array following "key": [ in s.
std::vector<double> json_numbers(const std::string& s, const std::string& key) {
  std::vector<double> v;
  auto p = s.find("\"" + key + "\": [");
  if (p == std::string::npos) return v;
  const char* c = s.c_str() + p + key.size() + 5;
  while (*c && *c != ']') {
    char* end = nullptr;
    v.push_back(std::strtod(c, &end));
    if (end == c) break;
    c = end;
    while (*c == ',' || *c == ' ') ++c;
  }
  return v;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::Reader in(data, size);
  const int mode = in.byte() % 3;
  if (mode == 0) {
    check_parse_number(in.rest());
    return 0;
  }
  std::vector<std::string> args;
  if (mode == 1) {
    std::string s = in.rest();
    if (s.size() > 4096) return 0;
    std::string cur;
    for (char c : s) {
      if (c == '\n') {
        args.push_back(cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
    if (!cur.empty()) args.push_back(cur);
    if (args.size() > 64) return 0;
    check_run(args, run_cli(args));
    return 0;
  }
  static const char* formats[] = {"matrix", "quat-wxyz", "quat-xyzw", "rotvec", "axis-angle", "euler-ZYX",
                                  "euler-zxz", "rpy", "mrp", "gibbs"};
  static const int counts[] = {9, 4, 4, 3, 4, 3, 3, 3, 3, 3};
  const int f = in.byte() % 10;
  const uint8_t flags = in.byte();
  args = {"convert", "--from", formats[f], "--to", "matrix,quat-wxyz", "--json"};
  if (flags & 1) args.push_back("--deg");
  if (flags & 2) args.push_back("--project");
  if (flags & 4) args.push_back("--normalize");
  args.push_back("--");
  for (int n = 0; n < counts[f]; ++n) args.push_back(rotkit::detail::shortest(in.raw_double()));
  const Run r = run_cli(args);
  check_run(args, r);
  if (r.rc != 0) return 0;
  const std::string ctx = joined(args) + "\n" + r.out;
  const std::vector<double> m = json_numbers(r.out, "matrix"), q = json_numbers(r.out, "quat-wxyz");
  fuzz::require(m.size() == 9 && q.size() == 4, "JSON lacks the matrix or the quaternion", ctx);
  Eigen::Matrix3d R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = m[static_cast<size_t>(3 * i + j)];  // row-major
  fuzz::check_rotation(R, "CLI printed matrix");
  const ld qn = fuzz::qnorm(Eigen::Vector4d(q[0], q[1], q[2], q[3]));
  fuzz::require(std::fabs(qn - 1) <= 128 * eps, "CLI printed a non-unit quaternion", ctx);
  fuzz::require(q[0] >= 0, "CLI printed a non-canonical quaternion (w < 0)", ctx);
  const Eigen::Matrix<ld, 4, 1> ql(q[0], q[1], q[2], q[3]);
  // `--to matrix` prints the accepted input itself, which may be off orthonormal by up to the
  // tolerance; the quaternion is that of a nearby rotation. For R = Q(I + E), E symmetric,
  // max|RᵀR − I| = d gives ‖E‖_F <= 1.5 d, and the quaternion's own error adds about as much
  // again, so the two may differ by a few d on top of their rounding (found by this harness:
  // a diagonal 1 + 64 eps with d = 128 eps, 1.5e-14 apart).
  const ld tol = 64 * eps + 4 * fuzz::orthonormality_defect(R);
  fuzz::require(fuzz::mdist(fuzz::matrix_of(ql), R) <= tol, "CLI matrix and quaternion disagree", ctx);
  return 0;
}
