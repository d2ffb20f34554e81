// rotkit — numbers as text, in the form every rotkit message writes them.
//
// Front ends (the CLI, bindings) that print rotkit's numbers or quote them beside a library
// message use this, so that a number reads the same in both and round-trips exactly.
#pragma once

#include <string>
#include <type_traits>

#include "detail/numeric.hpp"

namespace rotkit {

/// The shortest decimal text that reads back to exactly `x` (std::to_chars: round-trip, no
/// locale), with −0 written as 0: 0.1 → "0.1", 1e300 → "1e+300", 2^-1074 → "5e-324". NaN and
/// Inf are written "nan", "inf", "-inf" (for messages; a value meant to be read back should
/// be checked finite first). Allocates the string; no other side effects.
template <typename R, std::enable_if_t<std::is_floating_point_v<R>, int> = 0>
std::string shortest_text(R x) {
  if (x == 0) x = 0;  // −0 → +0
  return detail::shortest(x);
}

}  // namespace rotkit
