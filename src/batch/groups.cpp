// rotkit batch engine: quaternion rows read into the library's type, and the reduction by two
// rotation groups per element (groups.hpp), on the element runner.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "elements.hpp"
#include "rotkit/groups.hpp"
#include "threads.hpp"

namespace rotkit::batch {
namespace {

/// The rows of a group operand, each read as the conversions read it.
/// @throws invalid_input naming the operand, the row and its status.
std::vector<UnitQuaternion<double>> group_rows(const char* who, const char* what, const double* q, std::size_t n,
                                               QuatOrder order, bool normalize) {
  std::vector<UnitQuaternion<double>> rows(n);
  for (std::size_t i = 0; i < n; ++i) {
    const ConversionStatus s = engine::read_quaternion(q + 4 * i, order, normalize, rows[i]);
    if (s != ConversionStatus::ok)
      engine::refuse_arguments(who, std::string(what) + "[" + std::to_string(i) + "] is refused (" + to_string(s) +
                                        "): the group operands must be unit quaternions");
  }
  return rows;
}

}  // namespace

Report read_quaternions(const double* q, QuatOrder order, UnitQuaternion<double>* out, std::size_t n,
                        const Options& o) {
  engine::require_arrays("read_quaternions", n, {q, out});
  return engine::run_elements(n, o, {}, [&](std::size_t i, bool&) {
    const ConversionStatus s = engine::read_quaternion(q + 4 * i, order, o.normalize, out[i]);
    if (s != ConversionStatus::ok) out[i] = UnitQuaternion<double>();
    return s;
  });
}

Report reduce_by_groups(const double* left, std::size_t n_left, const double* p, const double* right,
                        std::size_t n_right, QuatOrder order, double* out, std::int64_t* left_index,
                        std::int64_t* right_index, std::size_t n, const Options& o) {
  const char* who = "reduce_by_groups";
  engine::require_arrays(who, n_left, {left});
  engine::require_arrays(who, n_right, {right});
  engine::require_arrays(who, n, {p, out});
  const std::vector<UnitQuaternion<double>> L = group_rows(who, "left", left, n_left, order, o.normalize);
  const std::vector<UnitQuaternion<double>> R = group_rows(who, "right", right, n_right, order, o.normalize);
  return engine::run_elements(n, o, {engine::ElementOutput{out, 4}}, [&](std::size_t i, bool&) {
    UnitQuaternion<double> q;
    const ConversionStatus s = engine::read_quaternion(p + 4 * i, order, o.normalize, q);
    if (s != ConversionStatus::ok) {
      if (left_index) left_index[i] = -1;
      if (right_index) right_index[i] = -1;
      return s;
    }
    const GroupReduction<double> r = rotkit::reduce_by_groups(L, q, R);
    engine::write_quaternion(out + 4 * i, order, r.q);
    if (left_index) left_index[i] = static_cast<std::int64_t>(r.left);
    if (right_index) right_index[i] = static_cast<std::int64_t>(r.right);
    return ConversionStatus::ok;
  });
}

}  // namespace rotkit::batch
