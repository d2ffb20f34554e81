// rotkit batch engine: the messages of refused operands that are not rotations (batch.hpp,
// "the messages of refused operands"), so that front ends report them in the library's words.
#include <cmath>
#include <cstddef>
#include <string>

#include "rotkit/batch.hpp"
#include "rotkit/detail/numeric.hpp"
#include "rotkit/errors.hpp"

namespace rotkit::batch {

void require_finite_vector(const double* v, std::size_t index, const char* what) {
  if (std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])) return;
  throw non_finite_input(std::string(what) + "[" + std::to_string(index) + "]: vector (" + detail::fmt(v[0]) + ", " +
                         detail::fmt(v[1]) + ", " + detail::fmt(v[2]) +
                         ") has a NaN or Inf component; finite values are required");
}

}  // namespace rotkit::batch
