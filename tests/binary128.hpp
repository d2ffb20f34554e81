// The binary128 type (113-bit significand, eps = 1.9e-34) of the independent references: the
// accuracy report's oracle (bench/accuracy/reference.hpp) and the unit tests' long-vector
// lengths. Where long double is binary128 (aarch64 Linux) it is long double with <cmath>;
// elsewhere (x86-64) g++'s __float128 with libquadmath. Either way the code reads the same,
// with libquadmath's names (sqrtq, sinq, strtoflt128, ...), so the references are written once.
// CMake's rotkit_binary128 target (cmake/binary128.cmake) links what this needs.
#pragma once

#include <cfloat>

#if LDBL_MANT_DIG == 113
#include <cmath>
#include <cstdlib>

using binary128 = long double;

inline binary128 sqrtq(binary128 x) { return std::sqrt(x); }
inline binary128 sinq(binary128 x) { return std::sin(x); }
inline binary128 cosq(binary128 x) { return std::cos(x); }
inline binary128 atanq(binary128 x) { return std::atan(x); }
inline binary128 acosq(binary128 x) { return std::acos(x); }
inline binary128 atan2q(binary128 y, binary128 x) { return std::atan2(y, x); }
inline binary128 fabsq(binary128 x) { return std::fabs(x); }
inline binary128 fmaxq(binary128 x, binary128 y) { return std::fmax(x, y); }
inline binary128 fmodq(binary128 x, binary128 y) { return std::fmod(x, y); }
inline binary128 log10q(binary128 x) { return std::log10(x); }
inline binary128 powq(binary128 x, binary128 y) { return std::pow(x, y); }
inline binary128 strtoflt128(const char* s, char** end) { return std::strtold(s, end); }

#else
#if __has_include(<quadmath.h>)
#include <quadmath.h>
#else
// clang finds no quadmath.h (it is in g++'s private include directory) but compiles __float128
// and links libquadmath: the functions used by the references, declared.
extern "C" {
__extension__ __float128 sqrtq(__float128);
__extension__ __float128 sinq(__float128);
__extension__ __float128 cosq(__float128);
__extension__ __float128 atanq(__float128);
__extension__ __float128 acosq(__float128);
__extension__ __float128 atan2q(__float128, __float128);
__extension__ __float128 fabsq(__float128);
__extension__ __float128 fmaxq(__float128, __float128);
__extension__ __float128 fmodq(__float128, __float128);
__extension__ __float128 log10q(__float128);
__extension__ __float128 powq(__float128, __float128);
__extension__ __float128 strtoflt128(const char*, char**);
}
#endif
// __float128 is a GNU extension; __extension__ keeps -Wpedantic quiet about it here only.
__extension__ typedef __float128 binary128;
#endif
