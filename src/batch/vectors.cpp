// rotkit batch engine: rotations between directions per element (alignment.hpp's
// shortest_rotation), on the element runner.
#include <cstddef>

#include "elements.hpp"
#include "rotkit/alignment.hpp"
#include "threads.hpp"

namespace rotkit::batch {

Report shortest_rotation(const double* from_B, const double* to_A, double* q, QuatOrder order, std::size_t n,
                         const Options& o) {
  engine::require_arrays("shortest_rotation", n, {from_B, to_A, q});
  return engine::run_elements(n, o, {engine::ElementOutput{q, 4}}, [&](std::size_t i, bool&) {
    const double *f = from_B + 3 * i, *t = to_A + 3 * i;
    if (!engine::finite_values(f, 3) || !engine::finite_values(t, 3)) return ConversionStatus::non_finite;
    try {
      engine::write_quaternion(q + 4 * i, order, rotkit::shortest_rotation(engine::vector_at(f), engine::vector_at(t)));
    } catch (const invalid_input&) {  // the inputs are finite: a zero vector
      return ConversionStatus::zero_axis;
    }
    return ConversionStatus::ok;
  });
}

}  // namespace rotkit::batch
