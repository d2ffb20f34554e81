// libFuzzer target: the Euler sequence parser (rotkit::EulerSequence, CONVENTIONS §2).
//
// Input: the whole fuzz input is the sequence string (any bytes, any length).
// Invariants:
//  - the parser accepts exactly the 24 valid strings (three letters from {x,y,z} or from
//    {X,Y,Z}, consecutive letters different), decided here by an independent oracle;
//  - every other string throws rotkit::invalid_euler_sequence (nothing else) whose message
//    quotes the input and explains the rule;
//  - an accepted sequence prints back as the input, its axes, intrinsic/extrinsic and
//    proper/Tait–Bryan flags match the letters, reversed() is an involution, and its
//    rotation matrix equals the product of the three axis rotations composed here in the
//    order the convention prescribes (intrinsic: post-multiply; extrinsic: pre-multiply).
#include "fuzz_common.hpp"

namespace {

bool oracle_valid(const std::string& s) {
  if (s.size() != 3) return false;
  const auto lower = [](char c) { return c >= 'x' && c <= 'z'; };
  const auto upper = [](char c) { return c >= 'X' && c <= 'Z'; };
  const bool all_lower = lower(s[0]) && lower(s[1]) && lower(s[2]);
  const bool all_upper = upper(s[0]) && upper(s[1]) && upper(s[2]);
  return (all_lower || all_upper) && s[0] != s[1] && s[1] != s[2];
}

/// The documented rendering of the input in messages (euler.hpp): double-quoted, with
/// '"' and '\\' backslash-escaped, bytes < 0x20 and 0x7f as \xNN, at most 32 bytes shown.
std::string expected_quote(const std::string& s) {
  std::string out = "\"";
  char buf[8];
  for (size_t n = 0; n < s.size() && n < 32; ++n) {
    const unsigned char c = static_cast<unsigned char>(s[n]);
    if (c == '"' || c == '\\') {
      out.push_back('\\');
      out.push_back(static_cast<char>(c));
    } else if (c < 0x20 || c == 0x7f) {
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out.push_back(static_cast<char>(c));
    }
  }
  out += "\"";
  if (s.size() > 32) out += "... (" + std::to_string(s.size()) + " bytes)";
  return out;
}

Eigen::Matrix3d axis_matrix(int axis, double a) {
  // CONVENTIONS §1, written out independently of rotkit.
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d M;
  if (axis == 0) M << 1, 0, 0, 0, c, -s, 0, s, c;
  if (axis == 1) M << c, 0, s, 0, 1, 0, -s, 0, c;
  if (axis == 2) M << c, -s, 0, s, c, 0, 0, 0, 1;
  return M;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::Reader in(data, size);
  const std::string s = in.rest();
  const bool valid = oracle_valid(s);
  try {
    const rotkit::EulerSequence seq(s);
    fuzz::require(valid, "parser accepted an invalid sequence", s);
    fuzz::require(seq.to_string() == s, "to_string() differs from the parsed string", s);
    const bool intrinsic = s[0] >= 'X' && s[0] <= 'Z';
    fuzz::require(seq.is_intrinsic() == intrinsic && seq.is_extrinsic() == !intrinsic, "case -> intrinsic flag", s);
    fuzz::require(seq.is_proper_euler() == (s[0] == s[2]) && seq.is_tait_bryan() == (s[0] != s[2]),
                  "proper/Tait-Bryan flag", s);
    int axes[3];
    for (int n = 0; n < 3; ++n) {
      axes[n] = (s[n] | 0x20) - 'x';
      fuzz::require(seq.axis(n) == axes[n], "axis(n) does not match the letter", s);
    }
    fuzz::require(seq.reversed().reversed() == seq, "reversed() is not an involution", s);
    fuzz::require(seq.reversed() != seq, "reversed() equals the sequence", s);
    fuzz::require(rotkit::EulerSequence(seq.to_string()) == seq, "parse(to_string) round trip", s);

    // The meaning of the letters: compare with an independent composition.
    const Eigen::Vector3d a(0.3, -0.7, 1.2);
    Eigen::Matrix3d expect = Eigen::Matrix3d::Identity();
    for (int n = 0; n < 3; ++n)
      expect = intrinsic ? Eigen::Matrix3d(expect * axis_matrix(axes[n], a[n]))
                         : Eigen::Matrix3d(axis_matrix(axes[n], a[n]) * expect);
    const auto R = rotkit::euler_to_rotation_matrix(seq, a);
    fuzz::require(fuzz::mdist(R.matrix(), expect) <= 16 * fuzz::eps, "euler_to_rotation_matrix meaning", s);
    const auto q = rotkit::euler_to_quaternion(seq, a);
    fuzz::require(fuzz::mdist(q.to_rotation_matrix().matrix(), expect) <= 16 * fuzz::eps,
                  "euler_to_quaternion meaning", s);
  } catch (const rotkit::invalid_euler_sequence& e) {
    fuzz::require(!valid, "parser rejected a valid sequence", s);
    const std::string m = e.what();
    fuzz::require(m.rfind("rotkit::EulerSequence: \"", 0) == 0, "message does not quote the input", m);
    fuzz::require(m.find(expected_quote(s)) != std::string::npos, "message does not show the input", m);
    fuzz::require(m.find('\0') == std::string::npos && m.find('\n') == std::string::npos,
                  "message contains a raw control character", m);
    fuzz::require(std::strlen(e.what()) == m.size(), "message is cut by a NUL byte", m);
    fuzz::require(m.find("upper case for intrinsic") != std::string::npos, "message does not explain the rule", m);
  } catch (...) {
    fuzz::fail("EulerSequence threw something other than invalid_euler_sequence");
  }
  return 0;
}
