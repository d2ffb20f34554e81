// rotkit batch engine: degrees <-> radians by the double factor, numpy's and scipy's rule
// (batch.hpp, "degrees scaled by the double factor"), on the element runner. rotkit's own
// conversions, with a double-length factor, are in angles.hpp.
#include <cstddef>

#include "elements.hpp"
#include "rotkit/angles.hpp"
#include "threads.hpp"

namespace rotkit::batch {
namespace {

// π/180 and 180/π rounded to the nearest double, written out (tests/unit/test_batch_degrees.cpp
// derives them from a binary128 π). numpy computes them as NPY_PI/180.0 and 180.0/NPY_PI: the
// same doubles, which the asserts hold the literals to.
constexpr double rad_per_deg = 0x1.1df46a2529d39p-6;
constexpr double deg_per_rad = 0x1.ca5dc1a63c1f8p+5;
static_assert(rad_per_deg == pi<double>() / 180.0, "numpy's DEG2RAD is fl(fl(pi) / 180)");
static_assert(deg_per_rad == 180.0 / pi<double>(), "numpy's RAD2DEG is fl(180 / fl(pi))");

Report scale(const char* who, const double* in, double* out, double factor, std::size_t n, const Options& o) {
  engine::require_arrays(who, n, {in, out});
  return engine::run_elements(n, o, {engine::ElementOutput{out, 1}}, [&](std::size_t i, bool&) {
    out[i] = in[i] * factor;  // one rounding, as numpy's multiply; NaN and Inf propagate
    return ConversionStatus::ok;
  });
}

}  // namespace

Report deg_to_rad_by_double_factor(const double* deg, double* rad, std::size_t n, const Options& o) {
  return scale("deg_to_rad_by_double_factor", deg, rad, rad_per_deg, n, o);
}

Report rad_to_deg_by_double_factor(const double* rad, double* deg, std::size_t n, const Options& o) {
  return scale("rad_to_deg_by_double_factor", rad, deg, deg_per_rad, n, o);
}

}  // namespace rotkit::batch
