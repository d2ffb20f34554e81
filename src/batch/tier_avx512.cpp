// rotkit batch engine: the avx512 tier — the kernels on xsimd::batch<double, xsimd::avx512f> lanes.
// Compiled with this instruction set's flags (CMakeLists.txt) where the target architecture
// has it, and chosen at run time only on machines that have it (batch.cpp); on any other
// target this file compiles to a function returning null.
#if defined(__AVX512F__) && defined(__AVX512DQ__) && defined(__FMA__)
#include "lane_simd.hpp"
#include "run.hpp"
#else
#include "engine.hpp"
#endif

namespace rotkit::batch::engine {

#if defined(__AVX512F__) && defined(__AVX512DQ__) && defined(__FMA__)
RangeFn range_fn_avx512() { return &run_range<xsimd::batch<double, xsimd::avx512f>>; }
#else
RangeFn range_fn_avx512() { return nullptr; }
#endif

}  // namespace rotkit::batch::engine
