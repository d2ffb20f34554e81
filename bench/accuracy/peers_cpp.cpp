// rotkit accuracy report: adapters for the installed C++ peers (Eigen, KDL, Ceres, GLM).
//
// Each adapter maps the report's layouts onto the peer's own conventions (storage order,
// row/column major, angle order) and calls the peer's public function for the operation.
// A peer is only asked what it has: no slerp for KDL, Euler angles only in the conventions
// the peer implements (an extrinsic a-b-c is the peer's intrinsic c-b-a, angles reversed).
// Every peer uses the same active, Hamilton convention as rotkit; the generic families of
// the report double as a check of each mapping (a wrong mapping shows as errors of order 1).
#include <Eigen/Geometry>
#include <cmath>

#include "accuracy.hpp"

#ifdef ROTKIT_ACC_HAVE_KDL
#include <kdl/frames.hpp>
#endif
#ifdef ROTKIT_ACC_HAVE_CERES
#include <ceres/rotation.h>
#endif
#ifdef ROTKIT_ACC_HAVE_GLM
#include <glm/gtc/quaternion.hpp>
#endif

namespace rotkit_accuracy {
namespace {

// ---------------------------------------------------------------------------------- Eigen
using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;
using EQ = Eigen::Quaterniond;

EQ quat_in(const double* in) { return EQ(in[0], in[1], in[2], in[3]); }  // Eigen's ctor is (w, x, y, z)
Eigen::AngleAxisd rotvec_aa(const double* r) {
  const V3 v(r[0], r[1], r[2]);
  const double th = v.stableNorm();  // Eigen's own underflow-safe norm (norm() flushes 1e-300 to 0)
  return th == 0 ? Eigen::AngleAxisd(0, V3::UnitX()) : Eigen::AngleAxisd(th, v / th);
}
void aa_out(const Eigen::AngleAxisd& aa, Output& out) {
  const V3 r = aa.angle() * aa.axis();
  for (int i = 0; i < 3; ++i) out.v[static_cast<size_t>(i)] = r[i];
}
// Eigen 3.4 has M.eulerAngles(a0, a1, a2): M = R_a0(α) R_a1(β) R_a2(γ) (intrinsic), all 12
// axis triples, first angle in [0, π]. Extrinsic a-b-c = intrinsic c-b-a with angles reversed.
void eigen_euler(const M3& M, const Convention& c, Output& out) {
  if (c.intrinsic) {
    const V3 e = M.eulerAngles(c.a[0], c.a[1], c.a[2]);
    for (int i = 0; i < 3; ++i) out.v[static_cast<size_t>(i)] = e[i];
  } else {
    const V3 e = M.eulerAngles(c.a[2], c.a[1], c.a[0]);
    for (int i = 0; i < 3; ++i) out.v[static_cast<size_t>(i)] = e[2 - i];
  }
}
M3 eigen_euler_matrix(const Convention& c, const double* ang) {
  const Eigen::AngleAxisd A(ang[0], V3::Unit(c.a[0])), B(ang[1], V3::Unit(c.a[1])), C(ang[2], V3::Unit(c.a[2]));
  return c.intrinsic ? (A * B * C).toRotationMatrix() : (C * B * A).toRotationMatrix();
}

bool eigen_eval(Op op, const Convention& c, const double* in, Output& out) {
  switch (op) {
    case Op::q2m: mat_out(quat_in(in).toRotationMatrix(), out); return true;
    case Op::m2q: quat_out(EQ(mat_in(in)), out); return true;
    case Op::q2m2q: quat_out(EQ(quat_in(in).toRotationMatrix()), out); return true;
    case Op::rv2q: quat_out(EQ(rotvec_aa(in)), out); return true;
    case Op::rv2m: mat_out(rotvec_aa(in).toRotationMatrix(), out); return true;
    case Op::aa2m: mat_out(Eigen::AngleAxisd(in[3], V3(in[0], in[1], in[2])).toRotationMatrix(), out); return true;
    case Op::q2rv: aa_out(Eigen::AngleAxisd(quat_in(in)), out); return true;
    case Op::m2rv: aa_out(Eigen::AngleAxisd(mat_in(in)), out); return true;
    case Op::e2m2e: eigen_euler(eigen_euler_matrix(c, in), c, out); return true;
    case Op::q2e: eigen_euler(quat_in(in).toRotationMatrix(), c, out); return true;
    case Op::m2e: eigen_euler(mat_in(in), c, out); return true;
    case Op::slerp: quat_out(quat_in(in).slerp(in[8], quat_in(in + 4)), out); return true;
    case Op::nearest: return false;  // no projection onto SO(3) in Eigen's Geometry module
  }
  return false;
}

// ------------------------------------------------------------------------------------ KDL
#ifdef ROTKIT_ACC_HAVE_KDL
KDL::Rotation kdl_mat_in(const double* m) {  // KDL's 9-double constructor is row-major
  return KDL::Rotation(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]);
}
void kdl_mat_out(const KDL::Rotation& R, Output& out) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.v[static_cast<size_t>(3 * i + j)] = R(i, j);
}
KDL::Rotation kdl_quat_in(const double* q) { return KDL::Rotation::Quaternion(q[1], q[2], q[3], q[0]); }  // (x, y, z, w)
void kdl_quat_out(const KDL::Rotation& R, Output& out) {
  R.GetQuaternion(out.v[1], out.v[2], out.v[3], out.v[0]);
}
// KDL: EulerZYX(a, b, g) = Rz(a) Ry(b) Rx(g) (intrinsic ZYX = extrinsic xyz with (g, b, a),
// which is also RPY(roll = g, pitch = b, yaw = a)); EulerZYZ(a, b, g) = Rz(a) Ry(b) Rz(g).
bool kdl_conv(const Convention& c, bool& zyz, bool& reversed) {
  const bool zyx_i = c.intrinsic && c.a[0] == 2 && c.a[1] == 1 && c.a[2] == 0;
  const bool xyz_e = !c.intrinsic && c.a[0] == 0 && c.a[1] == 1 && c.a[2] == 2;
  const bool is_zyz = c.a[0] == 2 && c.a[1] == 1 && c.a[2] == 2;
  if (!(zyx_i || xyz_e || is_zyz)) return false;
  zyz = is_zyz;
  reversed = !c.intrinsic;
  return true;
}
bool kdl_euler_out(const KDL::Rotation& R, const Convention& c, Output& out) {
  bool zyz = false, rev = false;
  if (!kdl_conv(c, zyz, rev)) return false;
  double a = 0, b = 0, g = 0;
  if (zyz) {
    R.GetEulerZYZ(a, b, g);
  } else {
    R.GetEulerZYX(a, b, g);
  }
  out.v[0] = rev ? g : a;
  out.v[1] = b;
  out.v[2] = rev ? a : g;
  return true;
}
bool kdl_eval(Op op, const Convention& c, const double* in, Output& out) {
  switch (op) {
    case Op::q2m: kdl_mat_out(kdl_quat_in(in), out); return true;
    case Op::m2q: kdl_quat_out(kdl_mat_in(in), out); return true;
    case Op::q2m2q: kdl_quat_out(kdl_quat_in(in), out); return true;
    case Op::rv2m: {
      const KDL::Vector r(in[0], in[1], in[2]);
      kdl_mat_out(KDL::Rotation::Rot(r, r.Norm()), out);
      return true;
    }
    case Op::aa2m: kdl_mat_out(KDL::Rotation::Rot2(KDL::Vector(in[0], in[1], in[2]), in[3]), out); return true;
    case Op::m2rv: {
      const KDL::Vector r = kdl_mat_in(in).GetRot();
      for (int i = 0; i < 3; ++i) out.v[static_cast<size_t>(i)] = r(i);
      return true;
    }
    case Op::e2m2e: {
      bool zyz = false, rev = false;
      if (!kdl_conv(c, zyz, rev)) return false;
      const double a = rev ? in[2] : in[0], b = in[1], g = rev ? in[0] : in[2];
      return kdl_euler_out(zyz ? KDL::Rotation::EulerZYZ(a, b, g) : KDL::Rotation::EulerZYX(a, b, g), c, out);
    }
    case Op::q2e: return kdl_euler_out(kdl_quat_in(in), c, out);
    case Op::m2e: return kdl_euler_out(kdl_mat_in(in), c, out);
    default: return false;  // no quaternion <-> rotation vector, slerp or projection in KDL
  }
}
#endif

// ---------------------------------------------------------------------------------- Ceres
#ifdef ROTKIT_ACC_HAVE_CERES
// Ceres: quaternions (w, x, y, z); the pointer overloads of the matrix functions are
// column-major except QuaternionToRotation, which is row-major (see ceres/rotation.h).
void transpose9(const double* a, double* b) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) b[3 * j + i] = a[3 * i + j];
}
bool ceres_eval(Op op, const Convention&, const double* in, Output& out) {
  double* o = out.v.data();
  double tmp[9];
  switch (op) {
    case Op::q2m: ceres::QuaternionToRotation(in, o); return true;
    case Op::m2q: transpose9(in, tmp); ceres::RotationMatrixToQuaternion(tmp, o); return true;
    case Op::q2m2q: {
      double R[9];
      ceres::QuaternionToRotation(in, R);
      transpose9(R, tmp);
      ceres::RotationMatrixToQuaternion(tmp, o);
      return true;
    }
    case Op::rv2q: ceres::AngleAxisToQuaternion(in, o); return true;
    case Op::rv2m: ceres::AngleAxisToRotationMatrix(in, tmp); transpose9(tmp, o); return true;
    case Op::q2rv: ceres::QuaternionToAngleAxis(in, o); return true;
    case Op::m2rv: transpose9(in, tmp); ceres::RotationMatrixToAngleAxis(tmp, o); return true;
    default: return false;  // Ceres 2.1 has Euler -> matrix only (one convention), no slerp
  }
}
#endif

// ------------------------------------------------------------------------------------ GLM
#ifdef ROTKIT_ACC_HAVE_GLM
// GLM: glm::dquat(w, x, y, z) constructor order; matrices column-major, m[col][row].
glm::dquat glm_quat_in(const double* q) { return glm::dquat(q[0], q[1], q[2], q[3]); }
void glm_quat_out(const glm::dquat& q, Output& out) {
  out.v[0] = q.w;
  out.v[1] = q.x;
  out.v[2] = q.y;
  out.v[3] = q.z;
}
void glm_mat_out(const glm::dmat3& m, Output& out) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.v[static_cast<size_t>(3 * i + j)] = m[j][i];
}
glm::dmat3 glm_mat_in(const double* in) {
  glm::dmat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[j][i] = in[3 * i + j];
  return m;
}
bool glm_eval(Op op, const Convention& c, const double* in, Output& out) {
  switch (op) {
    case Op::q2m: glm_mat_out(glm::mat3_cast(glm_quat_in(in)), out); return true;
    case Op::m2q: glm_quat_out(glm::quat_cast(glm_mat_in(in)), out); return true;
    case Op::q2m2q: glm_quat_out(glm::quat_cast(glm::mat3_cast(glm_quat_in(in))), out); return true;
    case Op::rv2q: {
      const glm::dvec3 r(in[0], in[1], in[2]);
      const double th = glm::length(r);
      glm_quat_out(th == 0 ? glm::dquat(1, 0, 0, 0) : glm::angleAxis(th, r / th), out);
      return true;
    }
    case Op::q2rv: {
      const glm::dquat q = glm_quat_in(in);
      const glm::dvec3 r = glm::angle(q) * glm::axis(q);
      out.v[0] = r.x;
      out.v[1] = r.y;
      out.v[2] = r.z;
      return true;
    }
    case Op::q2e: {
      // glm::eulerAngles(q) = (pitch, yaw, roll) about (x, y, z) with R = Rz(roll) Ry(yaw)
      // Rx(pitch): extrinsic xyz, i.e. intrinsic ZYX with the angles reversed.
      const bool xyz_e = !c.intrinsic && c.a[0] == 0 && c.a[1] == 1 && c.a[2] == 2;
      const bool zyx_i = c.intrinsic && c.a[0] == 2 && c.a[1] == 1 && c.a[2] == 0;
      if (!xyz_e && !zyx_i) return false;
      const glm::dvec3 e = glm::eulerAngles(glm_quat_in(in));
      out.v[0] = xyz_e ? e.x : e.z;
      out.v[1] = e.y;
      out.v[2] = xyz_e ? e.z : e.x;
      return true;
    }
    case Op::slerp: glm_quat_out(glm::slerp(glm_quat_in(in), glm_quat_in(in + 4), in[8]), out); return true;
    default: return false;
  }
}
#endif

}  // namespace

std::vector<CppLib> cpp_peers() {
  std::vector<CppLib> libs{{"Eigen", &eigen_eval}};
#ifdef ROTKIT_ACC_HAVE_KDL
  libs.push_back({"KDL", &kdl_eval});
#endif
#ifdef ROTKIT_ACC_HAVE_CERES
  libs.push_back({"Ceres", &ceres_eval});
#endif
#ifdef ROTKIT_ACC_HAVE_GLM
  libs.push_back({"GLM", &glm_eval});
#endif
  return libs;
}

}  // namespace rotkit_accuracy
