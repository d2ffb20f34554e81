// rotkit batch engine: the split of n elements over threads, and the element runner — the one
// loop behind every batch operation that has no lane kernel (status per element, NaN outputs
// when refused, the Report's counts, threads). Operations with a lane kernel run through
// run.hpp; both split their work here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <type_traits>

#include "engine.hpp"

namespace rotkit::batch::engine {

/// A callable's address and its caller, not owned: no allocation, unlike std::function (small
/// batch calls are mostly their fixed cost, and tests/alloc holds them to no allocation).
class RangeRef {
 public:
  template <typename F, typename = std::enable_if_t<!std::is_same_v<std::decay_t<F>, RangeRef>>>
  RangeRef(const F& f) : obj_(&f), call_([](const void* o, std::size_t b, std::size_t e, Counts& c) {  // NOLINT
                           (*static_cast<const F*>(o))(b, e, c);
                         }) {}
  void operator()(std::size_t b, std::size_t e, Counts& c) const { call_(obj_, b, e, c); }

 private:
  const void* obj_;
  void (*call_)(const void*, std::size_t, std::size_t, Counts&);
};

/// Runs range(begin, end, counts) over [0, n): on the calling thread alone when `threads` (as
/// Options::threads: 0 = every hardware thread) or the size asks for one, else in contiguous
/// chunks of at least 16384 elements whose boundaries are multiples of 64 (whole lane groups,
/// whole cache lines of the status arrays), the last chunk on the calling thread. Each chunk's
/// totals go into a slot of its own. An exception thrown by `range` is rethrown here after
/// every thread has joined. Results do not depend on the number of threads.
Report split_over_threads(std::size_t n, unsigned threads, RangeRef range);

/// One output array of an element operation: `width` doubles per element.
struct ElementOutput {
  double* values;
  std::size_t width;
};

/// The element runner: body(i, lock) computes element i into its outputs and returns its
/// status (ConversionStatus::ok or the reason it is refused); `lock` (false on entry) is set for
/// an Euler output at gimbal lock. The runner writes Options::status[i] and
/// Options::gimbal_lock[i] when asked for, fills the element's outputs (every array in `outs`,
/// null arrays skipped) with NaN when it is refused, and counts. `body` must not throw for any
/// input values: an exception escaping it is a defect of the operation and is rethrown.
template <typename Body>
Report run_elements(std::size_t n, const Options& o, std::initializer_list<ElementOutput> outs, Body body) {
  const ElementOutput* first = outs.begin();
  const std::size_t nouts = outs.size();
  const auto range = [&](std::size_t begin, std::size_t end, Counts& counts) {
    Counts local;  // added into the thread's slot once (see run.hpp, run_op)
    for (std::size_t i = begin; i < end; ++i) {
      bool lock = false;
      const ConversionStatus s = body(i, lock);
      if (o.status) o.status[i] = static_cast<std::uint8_t>(s);
      if (o.gimbal_lock) o.gimbal_lock[i] = lock ? 1 : 0;
      local.gimbal_lock += lock ? 1 : 0;
      if (s != ConversionStatus::ok) {
        for (std::size_t k = 0; k < nouts; ++k)
          if (first[k].values)
            for (std::size_t c = 0; c < first[k].width; ++c)
              first[k].values[i * first[k].width + c] = std::numeric_limits<double>::quiet_NaN();
        ++local.invalid;
        if (i < local.first_invalid) local.first_invalid = i;
      }
    }
    counts.add(local);
  };
  return split_over_threads(n, o.threads, range);
}

}  // namespace rotkit::batch::engine
