// rotkit batch engine: the baseline tier (one element per lane, the scalar kernels), built with
// the library's own flags.
#include "run.hpp"

namespace rotkit::batch::engine {

RangeFn range_fn_scalar() { return &run_range<double>; }

}  // namespace rotkit::batch::engine
