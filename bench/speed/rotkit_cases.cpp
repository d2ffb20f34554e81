// rotkit speed benchmark: the copy baseline and rotkit's variants — the scalar API in a plain
// loop, and the batch engine on one and on two threads.
#include <cstring>
#include <rotkit/batch.hpp>
#include <rotkit/rotkit.hpp>
#include <stdexcept>
#include <utility>

#include "speed.hpp"

namespace rotkit_speed {
namespace {

using rotkit::RotationMatrixd;
using rotkit::UnitQuaterniond;
namespace batch = rotkit::batch;
constexpr const rotkit::EulerSequence& ZYX = rotkit::sequences::ZYX;

// ---------------------------------------------------------------------------------- copy
/// The memory floor: std::memcpy of exactly as many bytes as the operation reads and writes,
/// n × (inputs + output) doubles, from the start of the workload's block (in0, in1, out, in
/// that order, each starting on 64 bytes: for n a multiple of 8, as 10⁶, with no gap, so the
/// bytes copied are exactly the input arrays and the output array) into a second buffer of
/// the same size. Any implementation of the operation must at least stream its inputs in and
/// its output out; a memory-bound kernel is judged by how close it comes to this.
template <Op op>
void copy(const Arrays& a) {
  std::memcpy(a.scratch, a.block, a.n * doubles_per_element(op) * sizeof(double));
}
template <std::size_t... I>
std::vector<Case> copy_cases(std::index_sequence<I...>) {
  return {Case{static_cast<Op>(I), "copy", &copy<static_cast<Op>(I)>, true}...};
}

// ------------------------------------------------------------------------- rotkit_scalar
// The public scalar API as a user writes it over raw arrays: the checked types are built
// from the array values inside the loop (so each element pays its validation), and the
// result is written back in the array layout.
UnitQuaterniond quat(const double* q) { return UnitQuaterniond::from_wxyz(q[0], q[1], q[2], q[3]); }
RotationMatrixd matrix(const double* R) { return RotationMatrixd(load_matrix(R)); }

void q2m(const double* q, const double*, double* R) { store(quat(q).to_rotation_matrix().matrix(), R); }
void m2q(const double* R, const double*, double* q) {
  store(UnitQuaterniond::from_rotation_matrix(matrix(R)).coeffs_wxyz(), q);
}
void e2m(const double* e, const double*, double* R) {
  store(rotkit::euler_to_rotation_matrix(ZYX, load_vector(e)).matrix(), R);
}
void m2e(const double* R, const double*, double* e) {
  store(rotkit::euler_from_rotation_matrix(matrix(R), ZYX).angles, e);
}
void q2e(const double* q, const double*, double* e) { store(rotkit::euler_from_quaternion(quat(q), ZYX).angles, e); }
void e2q(const double* e, const double*, double* q) {
  store(rotkit::euler_to_quaternion(ZYX, load_vector(e)).coeffs_wxyz(), q);
}
void rot(const double* q, const double* v, double* out) { store(quat(q).rotate(load_vector(v)), out); }
void mul(const double* a, const double* b, double* out) { store((quat(a) * quat(b)).coeffs_wxyz(), out); }
void slerp(const double* a, const double* b, double* out) {
  store(UnitQuaterniond::slerp(quat(a), quat(b), slerp_t).coeffs_wxyz(), out);
}
void rv2q(const double* r, const double*, double* q) {
  store(UnitQuaterniond::from_rotation_vector(load_vector(r)).coeffs_wxyz(), q);
}
void q2rv(const double* q, const double*, double* r) { store(quat(q).to_rotation_vector(), r); }
void rv2m(const double* r, const double*, double* R) {
  store(RotationMatrixd::from_rotation_vector(load_vector(r)).matrix(), R);
}
void m2rv(const double* R, const double*, double* r) { store(matrix(R).to_rotation_vector(), r); }

const std::vector<Entry>& scalar_entries() {
  static const std::vector<Entry> entries = {
      per_element<Op::quat_to_matrix, q2m>(),   per_element<Op::matrix_to_quat, m2q>(),
      per_element<Op::euler_to_matrix, e2m>(),  per_element<Op::matrix_to_euler, m2e>(),
      per_element<Op::quat_to_euler, q2e>(),    per_element<Op::euler_to_quat, e2q>(),
      per_element<Op::rotate, rot>(),           per_element<Op::multiply, mul>(),
      per_element<Op::slerp, slerp>(),          per_element<Op::rotvec_to_quat, rv2q>(),
      per_element<Op::quat_to_rotvec, q2rv>(),  per_element<Op::rotvec_to_matrix, rv2m>(),
      per_element<Op::matrix_to_rotvec, m2rv>(),
  };
  return entries;
}

// -------------------------------------------------------------------------- rotkit_batch
constexpr batch::QuatOrder wxyz = batch::QuatOrder::wxyz;

/// The inputs are valid rotations, so a refused element is a bug: fail the benchmark rather
/// than time a call that skipped work.
void require_all_converted(const batch::Report& r, Op op) {
  if (r.invalid != 0)
    throw std::runtime_error(std::string("rotkit::batch::") + op_info(op).name + " refused " +
                             std::to_string(r.invalid) + " of the valid inputs (first: element " +
                             std::to_string(r.first_invalid) + ")");
}

/// One batch call over the whole array, with Options::threads = `threads`.
template <Op op, unsigned threads>
void batch_kernel(const Arrays& a) {
  batch::Options o;
  o.threads = threads;
  batch::Report r;
  switch (op) {
    case Op::quat_to_matrix: r = batch::quat_to_matrix(a.in0, wxyz, a.out, a.n, o); break;
    case Op::matrix_to_quat: r = batch::matrix_to_quat(a.in0, a.out, wxyz, a.n, o); break;
    case Op::euler_to_matrix: r = batch::euler_to_matrix(ZYX, a.in0, a.out, a.n, o); break;
    case Op::matrix_to_euler: r = batch::matrix_to_euler(a.in0, ZYX, a.out, a.n, o); break;
    case Op::quat_to_euler: r = batch::quat_to_euler(a.in0, wxyz, ZYX, a.out, a.n, o); break;
    case Op::euler_to_quat: r = batch::euler_to_quat(ZYX, a.in0, a.out, wxyz, a.n, o); break;
    case Op::rotate: r = batch::rotate(a.in0, wxyz, a.in1, a.out, a.n, o); break;
    case Op::multiply: r = batch::multiply(a.in0, a.in1, wxyz, a.out, a.n, o); break;
    case Op::slerp: r = batch::slerp(a.in0, a.in1, wxyz, slerp_t, a.out, a.n, o); break;
    case Op::rotvec_to_quat: r = batch::rotvec_to_quat(a.in0, a.out, wxyz, a.n, o); break;
    case Op::quat_to_rotvec: r = batch::quat_to_rotvec(a.in0, wxyz, a.out, a.n, o); break;
    case Op::rotvec_to_matrix: r = batch::rotvec_to_matrix(a.in0, a.out, a.n, o); break;
    case Op::matrix_to_rotvec: r = batch::matrix_to_rotvec(a.in0, a.out, a.n, o); break;
  }
  require_all_converted(r, op);
}
template <unsigned threads, std::size_t... I>
std::vector<Case> batch_cases(const char* variant, std::index_sequence<I...>) {
  return {Case{static_cast<Op>(I), variant, &batch_kernel<static_cast<Op>(I), threads>}...};
}

}  // namespace

Kernel rotkit_scalar_kernel(Op op) {
  for (const Entry& e : scalar_entries())
    if (e.op == op) return e.kernel;
  throw std::logic_error(std::string("no rotkit_scalar kernel for ") + op_info(op).name);
}

std::vector<Case> rotkit_cases() {
  constexpr auto all_ops = std::make_index_sequence<op_count>{};
  std::vector<Case> cases = copy_cases(all_ops);
  for (auto list : {variant_cases("rotkit_scalar", scalar_entries()), batch_cases<1>("rotkit_batch", all_ops),
                    batch_cases<2>("rotkit_batch_threads", all_ops)})
    cases.insert(cases.end(), list.begin(), list.end());
  return cases;
}

}  // namespace rotkit_speed
