// rotkit kernels: ROTKIT_KERNEL_INLINE, the inlining every kernel and its internal steps ask for.
//
// The kernels are small functions on lanes (kernels/lane.hpp). Each is instantiated for a scalar
// and for the SIMD lanes of the batch engine's tiers; there, an out-of-line call would pass the
// lanes through memory, and g++ -O2 declines to inline several of the kernels on size grounds.
// So they are inlined always. One definition here, included by every header that uses it.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define ROTKIT_KERNEL_INLINE inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define ROTKIT_KERNEL_INLINE __forceinline
#else
#define ROTKIT_KERNEL_INLINE inline
#endif
