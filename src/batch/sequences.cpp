// rotkit batch engine: slerp between keys at many times (scipy's Slerp), the key search and
// gather here, Exp and the product on the lane kernels (rotvec_to_quat, multiply).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "elements.hpp"
#include "rotkit/spline.hpp"
#include "threads.hpp"

namespace rotkit::batch {

Report slerp_keys(const double* key_times, const double* key_q, const double* key_r, std::size_t m, QuatOrder order,
                  const double* t, double* out, std::size_t n, const Options& o) {
  const char* who = "slerp_keys";
  if (m < 2)
    engine::refuse_arguments(who, "slerp between keys needs at least 2 keys, got " + std::to_string(m));
  engine::require_arrays(who, m, {key_times, key_q, key_r});
  engine::require_arrays(who, n, {t, out});
  check_key_times(key_times, m, who);  // the splines' rule and messages
  // Each thread's range in blocks that stay in cache: the keys' quaternions are gathered into the
  // output, which the product then overwrites in place (multiply allows out == a); the lane
  // calls run on the range's thread.
  const auto range = [&](std::size_t begin, std::size_t end, engine::Counts& counts) {
    constexpr std::size_t block = 4096;
    const std::size_t nbuf = std::min(block, end - begin);
    std::vector<double> r(3 * nbuf), e(4 * nbuf);
    std::vector<std::uint8_t> exp_status(o.status ? nbuf : 0);
    Options lane;
    lane.threads = 1;
    lane.normalize = o.normalize;
    for (std::size_t b0 = begin; b0 < end; b0 += block) {
      const std::size_t nb = std::min(block, end - b0);
      for (std::size_t j = 0; j < nb; ++j) {
        const std::size_t i = b0 + j;
        const std::size_t idx = static_cast<std::size_t>(std::lower_bound(key_times, key_times + m, t[i]) - key_times);
        std::size_t k = idx == 0 ? 0 : idx - 1;
        if (k > m - 2) k = m - 2;
        const double alpha = (t[i] - key_times[k]) / (key_times[k + 1] - key_times[k]);
        for (int c = 0; c < 3; ++c) r[3 * j + c] = key_r[3 * k + c] * alpha;
        for (int c = 0; c < 4; ++c) out[4 * i + c] = key_q[4 * k + c];
      }
      // A refused Exp (NaN) makes its product refused too: the product's report counts each
      // element once; the status is Exp's reason where Exp refused.
      Options ex = lane;
      ex.normalize = false;
      ex.status = o.status ? exp_status.data() : nullptr;
      (void)rotvec_to_quat(r.data(), e.data(), order, nb, ex);
      Options mul = lane;
      mul.status = o.status ? o.status + b0 : nullptr;
      // The gathered keys may need normalizing (Options::normalize); Exp's output is unit.
      const Report p = multiply(out + 4 * b0, e.data(), order, out + 4 * b0, nb, mul);
      if (o.status)
        for (std::size_t j = 0; j < nb; ++j)
          if (exp_status[j] != 0) o.status[b0 + j] = exp_status[j];
      engine::Counts c;
      c.invalid = p.invalid;
      c.first_invalid = p.invalid ? b0 + p.first_invalid : SIZE_MAX;
      counts.add(c);
    }
  };
  return engine::split_over_threads(n, o.threads, range);
}

}  // namespace rotkit::batch
