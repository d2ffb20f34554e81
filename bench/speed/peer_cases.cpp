// rotkit speed benchmark: the peers, each through its own public functions as a user holding
// the benchmark's arrays would call them. The mappings (storage orders, row/column major,
// angle order) are the accuracy report's (bench/accuracy/peers_cpp.cpp), and a peer is only
// asked what it has there: no Euler angles in Ceres 2.1 (one legacy convention, degrees), no
// quaternion type in KDL (so no rotate, product, slerp or rotation-vector <-> quaternion),
// Euler angles in GLM only from and to quaternions. Every output is checked against rotkit's
// scalar API (workload.cpp), so a wrong mapping fails the benchmark instead of timing it.
#include <Eigen/Geometry>
#include <string>

#include "speed.hpp"

#ifdef ROTKIT_SPEED_HAVE_KDL
#include <kdl/config.h>
#include <kdl/frames.hpp>
#endif
#ifdef ROTKIT_SPEED_HAVE_CERES
#include <ceres/rotation.h>
#include <ceres/version.h>
#endif
#ifdef ROTKIT_SPEED_HAVE_GLM
#include <glm/gtc/quaternion.hpp>
#endif

namespace rotkit_speed {
namespace {

// ---------------------------------------------------------------------------------- Eigen
namespace via_eigen {
using EQ = Eigen::Quaterniond;
using AA = Eigen::AngleAxisd;
using V3 = Eigen::Vector3d;

EQ quat(const double* q) { return EQ(q[0], q[1], q[2], q[3]); }  // Eigen's constructor is (w, x, y, z)
void put(const EQ& q, double* out) { store(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()), out); }
AA angle_axis(const double* r) {
  const V3 v = load_vector(r);
  const double th = v.stableNorm();  // as the accuracy report: norm() flushes tiny vectors to 0
  return th == 0 ? AA(0, V3::UnitX()) : AA(th, v / th);
}
V3 rotation_vector(const AA& aa) { return aa.angle() * aa.axis(); }
/// Intrinsic ZYX (ψ, θ, φ) = Rz(ψ) Ry(θ) Rx(φ), the Eigen documentation's idiom.
EQ zyx(const double* e) { return AA(e[0], V3::UnitZ()) * AA(e[1], V3::UnitY()) * AA(e[2], V3::UnitX()); }

void q2m(const double* q, const double*, double* R) { store(quat(q).toRotationMatrix(), R); }
void m2q(const double* R, const double*, double* q) { put(EQ(load_matrix(R)), q); }
void e2m(const double* e, const double*, double* R) { store(zyx(e).toRotationMatrix(), R); }
// eulerAngles(2, 1, 0): R = Rz(a0) Ry(a1) Rx(a2), first angle in [0, π] (the other solution
// of the same rotation half of the time; the check compares rotations).
void m2e(const double* R, const double*, double* e) { store(V3(load_matrix(R).eulerAngles(2, 1, 0)), e); }
void q2e(const double* q, const double*, double* e) { store(V3(quat(q).toRotationMatrix().eulerAngles(2, 1, 0)), e); }
void e2q(const double* e, const double*, double* q) { put(zyx(e), q); }
void rot(const double* q, const double* v, double* out) { store(V3(quat(q) * load_vector(v)), out); }
void mul(const double* a, const double* b, double* out) { put(quat(a) * quat(b), out); }
void slerp(const double* a, const double* b, double* out) { put(quat(a).slerp(slerp_t, quat(b)), out); }
void rv2q(const double* r, const double*, double* q) { put(EQ(angle_axis(r)), q); }
void q2rv(const double* q, const double*, double* r) { store(rotation_vector(AA(quat(q))), r); }
void rv2m(const double* r, const double*, double* R) { store(angle_axis(r).toRotationMatrix(), R); }
void m2rv(const double* R, const double*, double* r) { store(rotation_vector(AA(load_matrix(R))), r); }

std::vector<Case> cases() {
  return variant_cases(
      "eigen", {per_element<Op::quat_to_matrix, q2m>(), per_element<Op::matrix_to_quat, m2q>(),
                per_element<Op::euler_to_matrix, e2m>(), per_element<Op::matrix_to_euler, m2e>(),
                per_element<Op::quat_to_euler, q2e>(), per_element<Op::euler_to_quat, e2q>(),
                per_element<Op::rotate, rot>(), per_element<Op::multiply, mul>(), per_element<Op::slerp, slerp>(),
                per_element<Op::rotvec_to_quat, rv2q>(), per_element<Op::quat_to_rotvec, q2rv>(),
                per_element<Op::rotvec_to_matrix, rv2m>(), per_element<Op::matrix_to_rotvec, m2rv>()});
}
}  // namespace via_eigen

// ------------------------------------------------------------------------------------ GLM
#ifdef ROTKIT_SPEED_HAVE_GLM
namespace via_glm {
// glm::dquat(w, x, y, z) constructor order; matrices column-major, m[col][row].
glm::dquat quat(const double* q) { return glm::dquat(q[0], q[1], q[2], q[3]); }
glm::dvec3 vec(const double* v) { return glm::dvec3(v[0], v[1], v[2]); }
void put(const glm::dquat& q, double* out) { store(Eigen::Vector4d(q.w, q.x, q.y, q.z), out); }
void put(const glm::dvec3& v, double* out) { store(Eigen::Vector3d(v.x, v.y, v.z), out); }
void put(const glm::dmat3& m, double* out) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[3 * r + c] = m[c][r];
}
glm::dmat3 mat(const double* R) {
  glm::dmat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[c][r] = R[3 * r + c];
  return m;
}

void q2m(const double* q, const double*, double* R) { put(glm::mat3_cast(quat(q)), R); }
void m2q(const double* R, const double*, double* q) { put(glm::quat_cast(mat(R)), q); }
// glm::eulerAngles(q) = (pitch, yaw, roll) about (x, y, z) with R = Rz(roll) Ry(yaw) Rx(pitch):
// intrinsic ZYX with the angles reversed; the dquat(dvec3) constructor is its inverse.
void q2e(const double* q, const double*, double* e) {
  const glm::dvec3 a = glm::eulerAngles(quat(q));
  put(glm::dvec3(a.z, a.y, a.x), e);
}
void e2q(const double* e, const double*, double* q) { put(glm::dquat(glm::dvec3(e[2], e[1], e[0])), q); }
void rot(const double* q, const double* v, double* out) { put(quat(q) * vec(v), out); }
void mul(const double* a, const double* b, double* out) { put(quat(a) * quat(b), out); }
void slerp(const double* a, const double* b, double* out) { put(glm::slerp(quat(a), quat(b), slerp_t), out); }
void rv2q(const double* r, const double*, double* q) {
  const glm::dvec3 v = vec(r);
  const double th = glm::length(v);
  put(th == 0 ? glm::dquat(1, 0, 0, 0) : glm::angleAxis(th, v / th), q);
}
// GLM 0.9.9.8's angle(q) returns 2·asin(‖v‖) without the 2π − … correction when
// w < −cos(½) (its other branch, 2·acos(w), is right), so with axis(q) it gives the inverse
// rotation there; the sign flip to w >= 0 that a user must add is part of the timed loop.
void q2rv(const double* q, const double*, double* r) {
  const glm::dquat u = q[0] < 0 ? -quat(q) : quat(q);
  put(glm::angle(u) * glm::axis(u), r);
}

std::vector<Case> cases() {
  return variant_cases("glm", {per_element<Op::quat_to_matrix, q2m>(), per_element<Op::matrix_to_quat, m2q>(),
                               per_element<Op::quat_to_euler, q2e>(), per_element<Op::euler_to_quat, e2q>(),
                               per_element<Op::rotate, rot>(), per_element<Op::multiply, mul>(),
                               per_element<Op::slerp, slerp>(), per_element<Op::rotvec_to_quat, rv2q>(),
                               per_element<Op::quat_to_rotvec, q2rv>()});
}
}  // namespace via_glm
#endif

// ------------------------------------------------------------------------------------ KDL
#ifdef ROTKIT_SPEED_HAVE_KDL
namespace via_kdl {
KDL::Rotation mat(const double* R) {  // KDL's 9-double constructor is row-major
  return KDL::Rotation(R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8]);
}
KDL::Rotation quat(const double* q) { return KDL::Rotation::Quaternion(q[1], q[2], q[3], q[0]); }  // (x, y, z, w)
void put(const KDL::Rotation& R, double* out) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[3 * r + c] = R(r, c);
}
void put(const KDL::Vector& v, double* out) { store(Eigen::Vector3d(v.x(), v.y(), v.z()), out); }

void q2m(const double* q, const double*, double* R) { put(quat(q), R); }
void m2q(const double* R, const double*, double* q) { mat(R).GetQuaternion(q[1], q[2], q[3], q[0]); }
// KDL: EulerZYX(a, b, g) = Rz(a) Ry(b) Rx(g), intrinsic ZYX in the written order.
void e2m(const double* e, const double*, double* R) { put(KDL::Rotation::EulerZYX(e[0], e[1], e[2]), R); }
void m2e(const double* R, const double*, double* e) { mat(R).GetEulerZYX(e[0], e[1], e[2]); }
void q2e(const double* q, const double*, double* e) { quat(q).GetEulerZYX(e[0], e[1], e[2]); }
void rv2m(const double* r, const double*, double* R) {
  const KDL::Vector v(r[0], r[1], r[2]);
  put(KDL::Rotation::Rot(v, v.Norm()), R);
}
void m2rv(const double* R, const double*, double* r) { put(mat(R).GetRot(), r); }

std::vector<Case> cases() {
  return variant_cases("kdl", {per_element<Op::quat_to_matrix, q2m>(), per_element<Op::matrix_to_quat, m2q>(),
                               per_element<Op::euler_to_matrix, e2m>(), per_element<Op::matrix_to_euler, m2e>(),
                               per_element<Op::quat_to_euler, q2e>(), per_element<Op::rotvec_to_matrix, rv2m>(),
                               per_element<Op::matrix_to_rotvec, m2rv>()});
}
}  // namespace via_kdl
#endif

// ---------------------------------------------------------------------------------- Ceres
#ifdef ROTKIT_SPEED_HAVE_CERES
namespace via_ceres {
// Ceres: quaternions (w, x, y, z) like the arrays; its matrix pointers are column-major
// except QuaternionToRotation's, so row-major arrays go through ceres::RowMajorAdapter3x3
// (Ceres's own way to read them, no transposed copy).
void q2m(const double* q, const double*, double* R) { ceres::QuaternionToRotation(q, R); }
void m2q(const double* R, const double*, double* q) { ceres::RotationMatrixToQuaternion(ceres::RowMajorAdapter3x3(R), q); }
void rot(const double* q, const double* v, double* out) { ceres::UnitQuaternionRotatePoint(q, v, out); }
void mul(const double* a, const double* b, double* out) { ceres::QuaternionProduct(a, b, out); }
void rv2q(const double* r, const double*, double* q) { ceres::AngleAxisToQuaternion(r, q); }
void q2rv(const double* q, const double*, double* r) { ceres::QuaternionToAngleAxis(q, r); }
void rv2m(const double* r, const double*, double* R) { ceres::AngleAxisToRotationMatrix(r, ceres::RowMajorAdapter3x3(R)); }
void m2rv(const double* R, const double*, double* r) { ceres::RotationMatrixToAngleAxis(ceres::RowMajorAdapter3x3(R), r); }

std::vector<Case> cases() {
  return variant_cases("ceres", {per_element<Op::quat_to_matrix, q2m>(), per_element<Op::matrix_to_quat, m2q>(),
                                 per_element<Op::rotate, rot>(), per_element<Op::multiply, mul>(),
                                 per_element<Op::rotvec_to_quat, rv2q>(), per_element<Op::quat_to_rotvec, q2rv>(),
                                 per_element<Op::rotvec_to_matrix, rv2m>(), per_element<Op::matrix_to_rotvec, m2rv>()});
}
}  // namespace via_ceres
#endif

}  // namespace

std::vector<Case> peer_cases() {
  std::vector<Case> cases = via_eigen::cases();
  auto append = [&cases](const std::vector<Case>& more) { cases.insert(cases.end(), more.begin(), more.end()); };
#ifdef ROTKIT_SPEED_HAVE_GLM
  append(via_glm::cases());
#endif
#ifdef ROTKIT_SPEED_HAVE_KDL
  append(via_kdl::cases());
#endif
#ifdef ROTKIT_SPEED_HAVE_CERES
  append(via_ceres::cases());
#endif
  (void)append;
  return cases;
}

std::string peer_versions() {
  std::string s = "Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                  std::to_string(EIGEN_MINOR_VERSION);
#ifdef ROTKIT_SPEED_HAVE_GLM
  s += ", GLM " + std::to_string(GLM_VERSION_MAJOR) + "." + std::to_string(GLM_VERSION_MINOR) + "." +
       std::to_string(GLM_VERSION_PATCH) + "." + std::to_string(GLM_VERSION_REVISION);
#endif
#ifdef ROTKIT_SPEED_HAVE_KDL
  s += ", KDL " KDL_VERSION_STRING;
#endif
#ifdef ROTKIT_SPEED_HAVE_CERES
  s += ", Ceres " CERES_VERSION_STRING;
#endif
  return s;
}

}  // namespace rotkit_speed
