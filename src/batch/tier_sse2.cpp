// rotkit batch engine: the sse2 tier — the kernels on xsimd::batch<double, xsimd::sse2> lanes.
// Compiled with this instruction set's flags (CMakeLists.txt) where the target architecture
// has it, and chosen at run time only on machines that have it (batch.cpp); on any other
// target this file compiles to a function returning null.
#if defined(__SSE2__)
#include "lane_simd.hpp"
#include "run.hpp"
#else
#include "engine.hpp"
#endif

namespace rotkit::batch::engine {

#if defined(__SSE2__)
RangeFn range_fn_sse2() { return &run_range<xsimd::batch<double, xsimd::sse2>>; }
#else
RangeFn range_fn_sse2() { return nullptr; }
#endif

}  // namespace rotkit::batch::engine
