// rotkit batch engine: Davenport angles both ways and Euler angles with both solutions, per
// element (davenport.hpp, euler.hpp), on the element runner.
#include <cstddef>

#include "elements.hpp"
#include "threads.hpp"

namespace rotkit::batch {
namespace {

using engine::ElementOutput;

void write_solution(const EulerSolution<double>& s, double* angles, double* alternate, std::size_t i, bool& lock) {
  engine::write_vector(angles + 3 * i, s.angles);
  if (alternate) engine::write_vector(alternate + 3 * i, s.alternate);
  lock = s.gimbal_lock;
}

}  // namespace

Report davenport_to_quat(const DavenportAxes<double>& axes, const double* angles, double* q, QuatOrder order,
                         std::size_t n, const Options& o) {
  engine::require_arrays("davenport_to_quat", n, {angles, q});
  return engine::run_elements(n, o, {ElementOutput{q, 4}}, [&](std::size_t i, bool&) {
    const double* a = angles + 3 * i;
    if (!engine::finite_values(a, 3)) return ConversionStatus::non_finite;
    return engine::guarded([&] {
      engine::write_quaternion(q + 4 * i, order, davenport_to_quaternion(axes, engine::vector_at(a)));
      return ConversionStatus::ok;
    });
  });
}

Report quat_to_davenport(const double* q, QuatOrder order, const DavenportAxes<double>& axes, double* angles,
                         std::size_t n, const Options& o) {
  engine::require_arrays("quat_to_davenport", n, {q, angles});
  return engine::run_elements(n, o, {ElementOutput{angles, 3}}, [&](std::size_t i, bool& lock) {
    UnitQuaternion<double> u;
    const ConversionStatus s = engine::read_quaternion(q + 4 * i, order, o.normalize, u);
    if (s != ConversionStatus::ok) return s;
    return engine::guarded([&] {
      const EulerSolution<double> sol = davenport_from_quaternion(u, axes, o.policy);
      engine::write_vector(angles + 3 * i, sol.angles);
      lock = sol.gimbal_lock;
      return ConversionStatus::ok;
    });
  });
}

Report quat_to_euler_solutions(const double* q, QuatOrder order, const EulerSequence& seq, double* angles,
                               double* alternate, std::size_t n, const Options& o) {
  engine::require_arrays("quat_to_euler_solutions", n, {q, angles});
  return engine::run_elements(n, o, {ElementOutput{angles, 3}, ElementOutput{alternate, 3}},
                              [&](std::size_t i, bool& lock) {
                                UnitQuaternion<double> u;
                                const ConversionStatus s = engine::read_quaternion(q + 4 * i, order, o.normalize, u);
                                if (s != ConversionStatus::ok) return s;
                                return engine::guarded([&] {
                                  write_solution(euler_from_quaternion(u, seq, o.policy), angles, alternate, i, lock);
                                  return ConversionStatus::ok;
                                });
                              });
}

Report matrix_to_euler_solutions(const double* R, const EulerSequence& seq, double* angles, double* alternate,
                                 std::size_t n, const Options& o) {
  engine::require_arrays("matrix_to_euler_solutions", n, {R, angles});
  return engine::run_elements(n, o, {ElementOutput{angles, 3}, ElementOutput{alternate, 3}},
                              [&](std::size_t i, bool& lock) {
                                RotationMatrix<double> M;
                                const ConversionStatus s = engine::read_rotation_matrix(R + 9 * i, M);
                                if (s != ConversionStatus::ok) return s;
                                return engine::guarded([&] {
                                  write_solution(euler_from_rotation_matrix(M, seq, o.policy), angles, alternate, i,
                                                 lock);
                                  return ConversionStatus::ok;
                                });
                              });
}

}  // namespace rotkit::batch
