// rotkit batch engine: the element path — one element through its operation's element function
// (descriptors.hpp: the public scalar API itself), see engine.hpp. Compiled for the baseline
// instruction set only.

#include <cstddef>
#include <limits>

#include "descriptors.hpp"
#include "engine.hpp"
#include "ops.hpp"

namespace rotkit::batch::engine {
namespace {

/// Element i of the operation D: its inputs located by D's layouts, its element function called.
template <typename D>
ConversionStatus element_of(const Job& j, std::size_t i, double* out, bool& lock) {
  constexpr std::size_t ka = width_of(D::in0), kb = width_of(D::in1), kc = width_of(D::in2);
  const double* b = kb > 0 ? j.b + i * kb : nullptr;
  const double* c = kc > 0 ? j.c + i * kc : nullptr;
  return D::element(j, j.a + i * ka, b, c, out, lock);
}

constexpr int out_width(Op op) {
  switch (op) {
#define ROTKIT_BATCH_OP_OUT_WIDTH(name) \
  case Op::name: return width_of(ops::name::out);
    ROTKIT_BATCH_OPS(ROTKIT_BATCH_OP_OUT_WIDTH)
#undef ROTKIT_BATCH_OP_OUT_WIDTH
  }
  return 0;
}

}  // namespace

ConversionStatus run_element(const Job& j, std::size_t i, double* out, bool& lock) {
  lock = false;
  // The element functions decide every refusal with the library's non-throwing checks (the
  // readers of elements.hpp, UnitQuaternion::try_slerp), so nothing here throws for any value.
  ConversionStatus s = ConversionStatus::ok;
  switch (j.op) {
#define ROTKIT_BATCH_OP_ELEMENT(name) \
  case Op::name: s = element_of<ops::name>(j, i, out, lock); break;
    ROTKIT_BATCH_OPS(ROTKIT_BATCH_OP_ELEMENT)
#undef ROTKIT_BATCH_OP_ELEMENT
  }
  if (s != ConversionStatus::ok) {
    lock = false;
    for (int k = 0; k < out_width(j.op); ++k) out[k] = std::numeric_limits<double>::quiet_NaN();
  }
  return s;
}

}  // namespace rotkit::batch::engine
