// rotkit command-line tool — helpers shared by every subcommand.
//
// - cli_error: an error with its exit code (exit_usage = 2, exit_invalid = 3); run() prints
//   "rotkit: error: <message>" on the error stream and returns the code.
// - Context: the output and error streams of one run() (cli.hpp).
// - parse_number: strict decimal parsing (the whole token, no "1.5x", no hex, finite only).
// - shortest: numbers in shortest round-trip form (std::to_chars), so printing loses nothing;
//   fixed_text: rounded numbers for pictures (the one fixed-point formatter: draw, plot, svg).
// - require_finite_output: every number printed is checked (a result that overflows is
//   invalid input, exit 3, never an "inf" on the output).
// - JsonObject: the one JSON writer (one line, or one member per line), valid JSON only.
// - register_*: one function per subcommand, each defined in its own .cpp file.
//
// Conversion policy, validation and messages are the library's (rotkit/conversion.hpp);
// conventions of the numbers printed: docs/CONVENTIONS.md.
#pragma once

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <fast_float/fast_float.h>
#include <rotkit/conversion.hpp>
#include <rotkit/errors.hpp>
#include <rotkit/text.hpp>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace rotkit::cli {

/// Process exit codes of every subcommand.
enum exit_code : int {
  exit_ok = 0,        ///< success
  exit_internal = 1,  ///< an unexpected internal error (a bug: please report it)
  exit_usage = 2,     ///< bad command line: unknown format or flag, wrong value count, not a number
  exit_invalid = 3,   ///< the values parse but are not acceptable (not a rotation, NaN/Inf, ...)
  exit_io = 4,        ///< reading the input or writing the output failed part-way (batch: disk full, ...)
};

/// An error that ends the run with `code()`; message() is the message without the
/// "rotkit: error: " prefix (run adds it). run() prints message(), a std::string, whole:
/// what() is a C string, which a NUL byte would cut short.
class cli_error : public std::runtime_error {
 public:
  cli_error(int code, const std::string& message) : std::runtime_error(message), message_(message), code_(code) {}
  int code() const { return code_; }
  const std::string& message() const noexcept { return message_; }

 private:
  std::string message_;
  int code_;
};

/// A usage error (exit 2): the command line itself is wrong.
inline cli_error usage_error(const std::string& message) { return cli_error(exit_usage, message); }
/// An invalid-input error (exit 3): the values are well-formed but unacceptable.
inline cli_error invalid_input_error(const std::string& message) { return cli_error(exit_invalid, message); }

/// The streams a subcommand prints to (run's `out` and `err`).
struct Context {
  std::ostream& out;
  std::ostream& err;
};

/// Shortest decimal text that reads back to exactly `x` (std::to_chars), with −0 printed
/// as 0. Non-finite values are printed as nan / inf (only ever used in messages).
inline std::string shortest(double x) { return shortest_text(x); }

/// `v` fixed with `decimals` decimals (0 or more), for picture text and SVG coordinates, where
/// a reader wants a short number and the exact value is not the point (`rotkit convert` prints
/// that): trailing zeros and a trailing point removed unless `keep_zeros`; a value that rounds
/// to zero is written without a sign ("0", or "0.0000" with `keep_zeros`). `v` must be finite.
inline std::string fixed_text(double v, int decimals, bool keep_zeros = false) {
  const int d = std::max(0, decimals);
  std::string s(static_cast<std::size_t>(std::snprintf(nullptr, 0, "%.*f", d, v)), '\0');
  std::snprintf(s.data(), s.size() + 1, "%.*f", d, v);
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);  // -0.0000
  if (!keep_zeros && s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

/// The outcome of reading one decimal number (read_number).
enum class NumberStatus { ok, not_a_number, too_large };

/// Reads one decimal number exactly, the one number reader of every subcommand (command-line
/// values and CSV fields): the whole of `s` must be a decimal floating-point literal (optional
/// sign, digits with optional '.', optional exponent), read correctly rounded by fast_float
/// (the from_chars algorithm, without the locale and with less overhead than the standard
/// library's). "nan", "inf" and "infinity" (any case, signed) read as NaN / Inf: the caller
/// refuses them with its own message. Values below the smallest double round to it or to 0.
/// @return not_a_number for an empty token or anything else ("1.5x", "0x1p3", "1,5", " 1");
///   too_large for a finite literal beyond the largest double (such as 1e999).
inline NumberStatus read_number(std::string_view s, double& v) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  if (s.empty()) return NumberStatus::not_a_number;
  const auto res = fast_float::from_chars(s.data(), s.data() + s.size(), v, fast_float::chars_format::general);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size()) return NumberStatus::not_a_number;
  if (std::isinf(v)) {
    // An overflowing literal reads as Inf: only "inf" / "infinity" are meant as one.
    const char c = s[0] == '-' ? s[1] : s[0];
    if (c != 'i' && c != 'I') return NumberStatus::too_large;
  }
  return NumberStatus::ok;
}

/// Parses one command-line number strictly (read_number). `what` names the value in messages
/// (e.g. "value 3").
/// @throws cli_error exit_usage for an empty token or anything that is not a number
///   ("1.5x", "0x1p3", "1,5", " 1"); exit_invalid for NaN, Inf or a value beyond the range
///   of a double (such as 1e999). Values below the smallest double round to it or to 0.
inline double parse_number(const std::string& text, const std::string& what) {
  if (text.empty()) throw usage_error(what + " is empty; a number is required");
  double v = 0;
  const NumberStatus s = read_number(text, v);
  if (s == NumberStatus::not_a_number)
    throw usage_error(what + " '" + text + "' is not a number (expected a decimal such as 0.5, -2 or 1e-3)");
  if (s == NumberStatus::too_large)
    throw invalid_input_error(what + " '" + text + "' is too large: it exceeds the largest double (" +
                              shortest(1.7976931348623157e308) + ")");
  if (!std::isfinite(v))
    throw invalid_input_error(what + " '" + text + "' is not finite; NaN and Inf are not valid values");
  return v;
}

/// Splits "a,b,c" at commas (empty items are kept, so callers can reject them).
/// A check for options that take a list of columns or a sequence (`->check(refuse_empty_value)`):
/// an empty value (`--keep ""`, from an unset shell variable) is refused, where it would
/// otherwise read as the option not given. Returns CLI11's error text, empty when `s` is fine.
inline std::string refuse_empty_value(const std::string& s) {
  return s.empty() ? "the value is empty; give it, or leave the option out" : "";
}

inline std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::string::size_type start = 0;
  while (true) {
    const auto comma = s.find(',', start);
    out.push_back(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

// ---- command-line tokens: negative non-finite values ------------------------------------
//
// CLI11 takes "-inf" or "-nan" for a short option, so that "--angles 1 -inf 2" would end the
// option after one value. run() rewrites such tokens (before "--") into a protected form
// that CLI11 takes as a value, and every value is restored before it is parsed, so that it is
// refused as a non-finite value, named, like any other (exit 3). The marker starts with
// "-0" (a negative number to CLI11) and contains a NUL byte, which no argv token can.

/// "-inf", "-infinity", "-nan", "-nan(...)" in any case: a value a user meant, not an option.
inline bool is_negative_non_finite(const std::string& token) {
  std::string a;
  for (const char c : token) a += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return a == "-inf" || a == "-infinity" || a.rfind("-nan", 0) == 0;
}
inline const std::string& value_marker() {
  static const std::string m("-0\0", 3);
  return m;
}
/// The token as CLI11 is to see it.
inline std::string protect_value(const std::string& token) { return value_marker() + token; }
/// The token as typed: every marker removed (values and CLI11's messages).
inline std::string restore_value(std::string s) {
  for (auto p = s.find(value_marker()); p != std::string::npos; p = s.find(value_marker(), p)) s.erase(p, 3);
  return s;
}
/// Makes an option restore its values before they are stored (see above).
void restores_values(CLI::Option* option);

// ---- output ------------------------------------------------------------------------------

/// @throws cli_error exit_invalid if a number to be printed is NaN or Inf: the result
///   overflows (e.g. huge rates, or rad/s that exceed the largest double in deg/s).
inline void require_finite_output(const std::vector<double>& xs, const std::string& what, const std::string& unit) {
  for (size_t n = 0; n < xs.size(); ++n)
    if (!std::isfinite(xs[n]))
      throw invalid_input_error("the result overflows: " + what + " value " + std::to_string(n + 1) + " is " +
                                shortest(xs[n]) + " (" + unit + "), beyond the largest double (" +
                                shortest(1.7976931348623157e308) + "); the input is too large for it");
}

/// A JSON string literal for `s` (quotes, backslashes and control characters escaped).
inline std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          const char* hex = "0123456789abcdef";
          out += "\\u00";
          out += hex[(c >> 4) & 0xf];
          out += hex[c & 0xf];
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

/// A JSON number in shortest round-trip form. @throws cli_error exit_internal for NaN/Inf
/// (JSON has no such numbers; every printed number is checked before: require_finite_output).
inline std::string json_number(double x) {
  if (!std::isfinite(x)) throw cli_error(exit_internal, "internal error: a non-finite number reached the JSON output");
  return shortest(x);
}

/// A JSON array of numbers: [1, 0.5, -2].
inline std::string json_array(const std::vector<double>& xs) {
  std::string out = "[";
  for (size_t n = 0; n < xs.size(); ++n) out += (n ? ", " : "") + json_number(xs[n]);
  return out + "]";
}

/// The JSON writer: an object built member by member; values are JSON text (json_array,
/// json_number, another JsonObject's str(), "true"/"false"). One line ({"a": 1, "b": 2}), or
/// with `one_member_per_line` each member on its own line, indented by two spaces.
class JsonObject {
 public:
  explicit JsonObject(bool one_member_per_line = false) : multiline_(one_member_per_line) {}
  JsonObject& add(std::string_view key, const std::string& json_value) {
    body_ += (body_.empty() ? "" : multiline_ ? ",\n  " : ", ") + json_string(key) + ": " + json_value;
    return *this;
  }
  std::string str() const { return multiline_ ? "{\n  " + body_ + "\n}" : "{" + body_ + "}"; }

 private:
  bool multiline_;
  std::string body_;
};

/// A library exception's message for the user (no "rotkit::" prefix).
inline std::string library_message(const rotkit::message_parts& e) {
  return e.message();
}

// ---- subcommands (each defined in its own .cpp) ----------------------------------------

/// `rotkit convert`: between rotation representations (convert.cpp).
void register_convert(CLI::App& app, const Context& ctx);
/// `rotkit rates`: Euler rates <-> angular velocity (rates.cpp).
void register_rates(CLI::App& app, const Context& ctx);
/// `rotkit batch`: CSV/TSV files of rotations, streamed (batch.cpp).
void register_batch(CLI::App& app, const Context& ctx);
/// `rotkit draw`: a picture of one rotation, or of its Euler decomposition (draw.cpp).
void register_draw(CLI::App& app, const Context& ctx);
/// `rotkit plot`: converted values of a CSV file against row or time, as a picture (plot.cpp).
void register_plot(CLI::App& app, const Context& ctx);
/// `rotkit identify`: which convention produced a set of rotations (identify.cpp).
void register_identify(CLI::App& app, const Context& ctx);

// ---- format names on the command line (convert.cpp; shared by every subcommand) ----------

/// The --from / --to format `name` (`flag` names the option in messages).
/// @throws cli_error exit_usage for an unknown name or a malformed Euler sequence.
Representation parse_format(const std::string& name, const std::string& flag);
/// The --to list "a,b,..." ('all' = Representation::all()); repeated names once.
/// @throws cli_error exit_usage.
std::vector<Representation> parse_outputs(const std::string& to);
/// Is `f` named in the --to list `to` by itself, not only through 'all'? A format that has no
/// value at a rotation (gibbs at 180°) is an error when named, and undefined within 'all'.
bool named_explicitly(const std::string& to, const Representation& f);
/// The --gimbal-policy text ("zero-first" or "zero-third", checked by CLI11) as the library's policy.
GimbalLockPolicy gimbal_policy(const std::string& text);
/// The help section on --inverse, --angles-by-axis and the JPL formats (convert and batch).
extern const char* const reading_help;

}  // namespace rotkit::cli
