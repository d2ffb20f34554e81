// rotkit accuracy report: rotkit's batch engine (rotkit/batch.hpp), judged by the same targets
// as the scalar API. Each sample is one call with n = 1, so it runs the lane kernels of the
// machine's best instruction set with the other lanes padded (ROTKIT_SIMD caps the tier).
#include <rotkit/batch.hpp>

#include <cmath>
#include <cstdint>

#include "accuracy.hpp"

namespace rotkit_accuracy {
namespace {

namespace rb = rotkit::batch;
constexpr auto wxyz = rb::QuatOrder::wxyz;

bool eval(Op op, const Convention& conv, const double* in, Output& out) {
  double* o = out.v.data();
  std::uint8_t lock = 0;
  rb::Options opt;
  opt.gimbal_lock = &lock;
  double tmp[9];
  switch (op) {
    case Op::q2m: rb::quat_to_matrix(in, wxyz, o, 1); break;
    case Op::m2q: rb::matrix_to_quat(in, o, wxyz, 1); break;
    case Op::q2m2q:
      rb::quat_to_matrix(in, wxyz, tmp, 1);
      rb::matrix_to_quat(tmp, o, wxyz, 1);
      break;
    case Op::rv2q: rb::rotvec_to_quat(in, o, wxyz, 1); break;
    case Op::rv2m: rb::rotvec_to_matrix(in, o, 1); break;
    case Op::q2rv: rb::quat_to_rotvec(in, wxyz, o, 1); break;
    case Op::m2rv: rb::matrix_to_rotvec(in, o, 1); break;
    case Op::e2m2e: {
      const rotkit::EulerSequence seq(conv.name);
      rb::euler_to_matrix(seq, in, tmp, 1);
      rb::matrix_to_euler(tmp, seq, o, 1, opt);
      break;
    }
    case Op::q2e: rb::quat_to_euler(in, wxyz, rotkit::EulerSequence(conv.name), o, 1, opt); break;
    case Op::m2e: rb::matrix_to_euler(in, rotkit::EulerSequence(conv.name), o, 1, opt); break;
    case Op::slerp: rb::slerp(in, in + 4, wxyz, in[8], o, 1); break;
    case Op::aa2m:
    case Op::nearest: return false;  // not batch operations
  }
  out.lock = lock != 0;
  return true;
}

}  // namespace

CppLib rotkit_batch_library() { return CppLib{"rotkit batch", &eval}; }

}  // namespace rotkit_accuracy
