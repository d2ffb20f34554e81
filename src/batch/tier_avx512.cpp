// rotkit batch engine: the avx512 tier — the kernels on xsimd::batch<double, xsimd::avx512f> lanes.
// Compiled with this instruction set's -m flags (CMakeLists.txt); chosen at run time only on
// machines that have it (batch.cpp).
#include "lane_simd.hpp"
#include "run.hpp"

namespace rotkit::batch::engine {

RangeFn range_fn_avx512() { return &run_range<xsimd::batch<double, xsimd::avx512f>>; }

}  // namespace rotkit::batch::engine
