// rotkit accuracy report: the code under test, through its public API only (checked
// constructors included, so an input that rotkit refuses counts as a failure).
#include <rotkit/rotkit.hpp>

#include "accuracy.hpp"

namespace rotkit_accuracy {
namespace {

using rotkit::RotationMatrixd;
using rotkit::UnitQuaterniond;
using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;

void vec_out(const V3& v, Output& out) {
  for (int i = 0; i < 3; ++i) out.v[static_cast<size_t>(i)] = v[i];
}
UnitQuaterniond quat_in(const double* in) { return UnitQuaterniond::from_wxyz(in[0], in[1], in[2], in[3]); }
void euler_out(const rotkit::EulerSolution<double>& s, Output& out) {
  vec_out(s.angles, out);
  out.lock = s.gimbal_lock;
}

bool eval(Op op, const Convention& conv, const double* in, Output& out) {
  switch (op) {
    case Op::q2m:
      mat_out(quat_in(in).to_rotation_matrix().matrix(), out);
      return true;
    case Op::m2q:
      quat_out(UnitQuaterniond::from_rotation_matrix(RotationMatrixd(mat_in(in))), out);
      return true;
    case Op::q2m2q:
      quat_out(UnitQuaterniond::from_rotation_matrix(quat_in(in).to_rotation_matrix()), out);
      return true;
    case Op::rv2q:
      quat_out(UnitQuaterniond::from_rotation_vector(V3(in[0], in[1], in[2])), out);
      return true;
    case Op::rv2m:
      mat_out(RotationMatrixd::from_rotation_vector(V3(in[0], in[1], in[2])).matrix(), out);
      return true;
    case Op::aa2m:
      mat_out(RotationMatrixd::from_axis_angle(V3(in[0], in[1], in[2]), in[3]).matrix(), out);
      return true;
    case Op::q2rv:
      vec_out(quat_in(in).to_rotation_vector(), out);
      return true;
    case Op::m2rv:
      vec_out(RotationMatrixd(mat_in(in)).to_rotation_vector(), out);
      return true;
    case Op::e2m2e: {
      const rotkit::EulerSequence seq(conv.name);
      const RotationMatrixd R = rotkit::euler_to_rotation_matrix(seq, V3(in[0], in[1], in[2]));
      euler_out(rotkit::euler_from_rotation_matrix(R, seq), out);
      return true;
    }
    case Op::q2e:
      euler_out(rotkit::euler_from_quaternion(quat_in(in), rotkit::EulerSequence(conv.name)), out);
      return true;
    case Op::m2e:
      euler_out(rotkit::euler_from_rotation_matrix(RotationMatrixd(mat_in(in)), rotkit::EulerSequence(conv.name)),
                out);
      return true;
    case Op::slerp:
      quat_out(UnitQuaterniond::slerp(quat_in(in), quat_in(in + 4), in[8]), out);
      return true;
    case Op::nearest:
      mat_out(RotationMatrixd::nearest(mat_in(in)).matrix(), out);
      return true;
  }
  return false;
}

}  // namespace

CppLib rotkit_library() { return CppLib{"rotkit", &eval}; }

}  // namespace rotkit_accuracy
