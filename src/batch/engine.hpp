// rotkit batch engine: one job (an operation over a range of elements), run on a lane type L.
//
// Every element goes one of two ways:
// - the lane path (W = lane width elements at a time): inputs transposed to lanes, a cheap
//   conservative check ("clearly valid and inside the range the lane kernels cover"), the
//   kernel (include/rotkit/detail/kernels, the same code the scalar API runs), outputs
//   transposed back;
// - the element path, for every element the lane check did not clear: the public scalar API
//   itself (checked constructors, the same functions), its non-throwing checks giving the
//   element's status. So an element is refused exactly when the scalar API refuses it, for the
//   same reason, and unusual inputs (huge, tiny, subnormal, near a tolerance) get exactly the
//   scalar API's answer.
// The range's tail (fewer than W elements) runs the same lane code, its missing lanes padded
// with a valid input (transpose.hpp, load_lanes).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "ops.hpp"
#include "rotkit/batch.hpp"

namespace rotkit::batch::engine {

/// What a job's elements have in common (the public function's arguments).
struct Job {
  Op op;
  const double* a = nullptr;  // first input
  const double* b = nullptr;  // second input (multiply, rotate, slerp)
  const double* c = nullptr;  // third input (an operation whose descriptor has an in2)
  double* out = nullptr;
  std::size_t n = 0;
  QuatOrder order = QuatOrder::wxyz;
  const EulerSequence* seq = nullptr;
  detail::IntrinsicAxes axes{};  // seq in the kernels' form, set with it (set_sequence)
  double t = 0;  // slerp
  bool normalize = false;
  GimbalLockPolicy policy = GimbalLockPolicy::zero_first;
  std::uint8_t* status = nullptr;
  std::uint8_t* gimbal_lock = nullptr;
};

/// Sets the job's sequence and the kernels' form of it (computed once per call, not per lane group).
inline void set_sequence(Job& j, const EulerSequence& seq) {
  j.seq = &seq;
  j.axes = detail::intrinsic_axes(detail::EulerAxes{{seq.axis(0), seq.axis(1), seq.axis(2)}, seq.is_intrinsic()});
}

/// Per-range totals, added up over threads.
struct Counts {
  std::size_t invalid = 0, gimbal_lock = 0, first_invalid = SIZE_MAX;
  void add(const Counts& o) {
    invalid += o.invalid;
    gimbal_lock += o.gimbal_lock;
    if (o.first_invalid < first_invalid) first_invalid = o.first_invalid;
  }
};

/// Element i of `job` through the public scalar API (element.cpp, compiled for the baseline
/// instruction set): writes its outputs to `out` (NaN when refused; the caller copies them into
/// place, after its own stores, so that in-place jobs never read an overwritten input) and
/// returns its status; `lock` receives the gimbal-lock flag of an Euler output.
ConversionStatus run_element(const Job& job, std::size_t i, double* out, bool& lock);

/// Runs elements [begin, end) of `job` on one lane type (run.hpp, instantiated once per
/// instruction set in tier_*.cpp; null where the build or the machine lacks that set).
using RangeFn = void (*)(const Job& job, std::size_t begin, std::size_t end, Counts& counts);

RangeFn range_fn_scalar();
RangeFn range_fn_sse2();
RangeFn range_fn_avx2();
RangeFn range_fn_avx512();
RangeFn range_fn_neon();

}  // namespace rotkit::batch::engine
