// rotkit command-line tool — helpers shared by every subcommand.
//
// - cli_error: an error with its exit code (exit_usage = 2, exit_invalid = 3); main() prints
//   "rotkit: error: <message>" on stderr and exits with the code.
// - parse_number: strict decimal parsing (the whole token, no "1.5x", no hex, finite only).
// - shortest: numbers in shortest round-trip form (std::to_chars), so printing loses nothing.
// - JSON writing: a minimal object/array builder producing valid JSON (no NaN/Inf ever).
// - register_*: one function per subcommand, each defined in its own .cpp file.
//
// Conventions of the numbers printed: docs/CONVENTIONS.md.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace CLI {
class App;
}

namespace rotkit::cli {

/// Process exit codes of every subcommand.
enum exit_code : int {
  exit_ok = 0,        ///< success
  exit_internal = 1,  ///< an unexpected internal error (a bug: please report it)
  exit_usage = 2,     ///< bad command line: unknown format or flag, wrong value count, not a number
  exit_invalid = 3,   ///< the values parse but are not acceptable (not a rotation, NaN/Inf, ...)
};

/// An error that ends the program with `code()`; what() is the message without the
/// "rotkit: error: " prefix (main adds it).
class cli_error : public std::runtime_error {
 public:
  cli_error(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

/// A usage error (exit 2): the command line itself is wrong.
inline cli_error usage_error(const std::string& message) { return cli_error(exit_usage, message); }
/// An invalid-input error (exit 3): the values are well-formed but unacceptable.
inline cli_error invalid_input_error(const std::string& message) { return cli_error(exit_invalid, message); }

/// Shortest decimal text that reads back to exactly `x` (std::to_chars), with −0 printed
/// as 0. Non-finite values are printed as nan / inf (only ever used in messages).
inline std::string shortest(double x) {
  if (x == 0) x = 0.0;  // −0 → 0
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

/// Parses one command-line number strictly: the whole token must be a decimal floating-point
/// literal (optional sign, digits with optional '.', optional exponent), as read by
/// std::from_chars. `what` names the value in messages (e.g. "value 3").
/// @throws cli_error exit_usage for an empty token or anything that is not a number
///   ("1.5x", "0x1p3", "1,5", " 1"); exit_invalid for NaN, Inf or a value beyond the range
///   of a double (such as 1e999). Values below the smallest double round to it or to 0.
inline double parse_number(const std::string& text, const std::string& what) {
  if (text.empty()) throw usage_error(what + " is empty; a number is required");
  std::string_view s = text;
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  double v = 0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  if (res.ec == std::errc::invalid_argument || res.ptr != s.data() + s.size())
    throw usage_error(what + " '" + text + "' is not a number (expected a decimal such as 0.5, -2 or 1e-3)");
  if (res.ec == std::errc::result_out_of_range) {
    // from_chars reports under- and overflow alike; strtod gives the rounded value.
    v = std::strtod(std::string(s).c_str(), nullptr);
    if (std::isinf(v))
      throw invalid_input_error(what + " '" + text + "' is too large: it exceeds the largest double (" +
                                shortest(1.7976931348623157e308) + ")");
  }
  if (!std::isfinite(v))
    throw invalid_input_error(what + " '" + text + "' is not finite; NaN and Inf are not valid values");
  return v;
}

/// Splits "a,b,c" at commas (empty items are kept, so callers can reject them).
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
/// (JSON has no such numbers; rotkit never produces them from valid input).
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

/// A JSON object built member by member; values are JSON text (json_array, json_number,
/// another JsonObject's str(), "true"/"false").
class JsonObject {
 public:
  JsonObject& add(std::string_view key, const std::string& json_value) {
    body_ += (body_.empty() ? "" : ", ") + json_string(key) + ": " + json_value;
    return *this;
  }
  std::string str() const { return "{" + body_ + "}"; }

 private:
  std::string body_;
};

// ---- subcommands (each defined in its own .cpp) ----------------------------------------

/// `rotkit convert`: between rotation representations (convert.cpp).
void register_convert(CLI::App& app);
/// `rotkit rates`: Euler rates <-> angular velocity (rates.cpp).
void register_rates(CLI::App& app);

}  // namespace rotkit::cli
