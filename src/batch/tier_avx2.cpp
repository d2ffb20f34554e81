// rotkit batch engine: the avx2 tier — the kernels on xsimd::batch<double, xsimd::fma3<xsimd::avx2>> lanes.
// Compiled with this instruction set's -m flags (CMakeLists.txt); chosen at run time only on
// machines that have it (batch.cpp).
#include "lane_simd.hpp"
#include "run.hpp"

namespace rotkit::batch::engine {

RangeFn range_fn_avx2() { return &run_range<xsimd::batch<double, xsimd::fma3<xsimd::avx2>>>; }

}  // namespace rotkit::batch::engine
