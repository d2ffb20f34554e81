// rotkit batch engine: the neon tier — the kernels on xsimd::batch<double, xsimd::neon64> lanes.
// Compiled with this instruction set's flags (CMakeLists.txt) where the target architecture
// has it, and chosen at run time only on machines that have it (batch.cpp); on any other
// target this file compiles to a function returning null.
#if defined(__aarch64__)
#include "lane_simd.hpp"
#include "run.hpp"
#else
#include "engine.hpp"
#endif

namespace rotkit::batch::engine {

#if defined(__aarch64__)
RangeFn range_fn_neon() { return &run_range<xsimd::batch<double, xsimd::neon64>>; }
#else
RangeFn range_fn_neon() { return nullptr; }
#endif

}  // namespace rotkit::batch::engine
