// rotkit batch engine: Euler rates <-> angular velocity per element (euler_rates.hpp), on the
// element runner.
#include <cstddef>

#include "elements.hpp"
#include "rotkit/euler_rates.hpp"
#include "threads.hpp"

namespace rotkit::batch {
namespace {

using engine::ElementOutput;

enum class Map { velocity_body, velocity_fixed, rates_body, rates_fixed };

Report run_rates(const char* who, Map map, const EulerSequence& seq, const double* angles, const double* x, double tol,
                 double* out, std::size_t n, const Options& o) {
  engine::require_arrays(who, n, {angles, x, out});
  const bool inverse = map == Map::rates_body || map == Map::rates_fixed;
  if (inverse) detail::require_rate_tolerance(tol, (std::string("batch::") + who).c_str());
  return engine::run_elements(n, o, {ElementOutput{out, 3}}, [&](std::size_t i, bool&) {
    const double* a = angles + 3 * i;
    const double* v = x + 3 * i;
    if (!engine::finite_values(a, 3) || !engine::finite_values(v, 3)) return ConversionStatus::non_finite;
    return engine::guarded([&] {
      const Eigen::Vector3d th = engine::vector_at(a), w = engine::vector_at(v);
      Eigen::Vector3d y;
      switch (map) {
        case Map::velocity_body: y = angular_velocity_from_euler_rates_body(seq, th, w); break;
        case Map::velocity_fixed: y = angular_velocity_from_euler_rates_fixed(seq, th, w); break;
        case Map::rates_body:
        case Map::rates_fixed: {
          const EulerRateResult<double> r = map == Map::rates_body
                                                ? euler_rates_from_angular_velocity_body_status(seq, th, w, tol)
                                                : euler_rates_from_angular_velocity_fixed_status(seq, th, w, tol);
          if (!r.ok) return r.overflow ? ConversionStatus::overflow : ConversionStatus::singular;
          y = r.value;
          break;
        }
      }
      engine::write_vector(out + 3 * i, y);
      return ConversionStatus::ok;
    });
  });
}

}  // namespace

Report angular_velocity_from_euler_rates_body(const EulerSequence& seq, const double* angles, const double* rates,
                                              double* w, std::size_t n, const Options& o) {
  return run_rates("angular_velocity_from_euler_rates_body", Map::velocity_body, seq, angles, rates, 0, w, n, o);
}
Report angular_velocity_from_euler_rates_fixed(const EulerSequence& seq, const double* angles, const double* rates,
                                               double* w, std::size_t n, const Options& o) {
  return run_rates("angular_velocity_from_euler_rates_fixed", Map::velocity_fixed, seq, angles, rates, 0, w, n, o);
}
Report euler_rates_from_angular_velocity_body(const EulerSequence& seq, const double* angles, const double* w,
                                              double tol, double* rates, std::size_t n, const Options& o) {
  return run_rates("euler_rates_from_angular_velocity_body", Map::rates_body, seq, angles, w, tol, rates, n, o);
}
Report euler_rates_from_angular_velocity_fixed(const EulerSequence& seq, const double* angles, const double* w,
                                               double tol, double* rates, std::size_t n, const Options& o) {
  return run_rates("euler_rates_from_angular_velocity_fixed", Map::rates_fixed, seq, angles, w, tol, rates, n, o);
}

}  // namespace rotkit::batch
