// rotkit batch engine: the sse2 tier — the kernels on xsimd::batch<double, xsimd::sse2> lanes.
// Compiled with this instruction set's -m flags (CMakeLists.txt); chosen at run time only on
// machines that have it (batch.cpp).
#include "lane_simd.hpp"
#include "run.hpp"

namespace rotkit::batch::engine {

RangeFn range_fn_sse2() { return &run_range<xsimd::batch<double, xsimd::sse2>>; }

}  // namespace rotkit::batch::engine
