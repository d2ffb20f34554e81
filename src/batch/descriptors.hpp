// rotkit batch engine: one descriptor per operation (the list is ops.hpp). A descriptor holds
//   in0, in1, in2, out   the kinds it reads and writes per element (Kind, ops.hpp; none: unused)
//   lanes<L>(job, a, b, c, out, lock) -> mask
//                        the lane path: the lane check of its inputs (lanes.hpp) and the
//                        kernel's own *_needs_scalar predicate, then the kernel — the same
//                        kernel, with the same arguments, as the public scalar function it
//                        mirrors; true where the lane's result stands
//   element(job, a, b, c, out, lock) -> status
//                        the element path, for every element the lanes did not clear: the
//                        public scalar API itself, its checks giving the element's status
//                        (elements.hpp); called only from element.cpp
// Everything else — loading and transposing, padding the tail, the all-cleared fast path, the
// element-path fallback, statuses, counting and storing — is written once, in run.hpp.
#pragma once

#include <cmath>

#include "elements.hpp"
#include "engine.hpp"
#include "lanes.hpp"

namespace rotkit::batch::engine::ops {

/// What most operations have: one input.
struct Unary {
  static constexpr Kind in1 = Kind::none, in2 = Kind::none;
};

using Quat = UnitQuaternion<double>;
using Matrix = RotationMatrix<double>;
using V3 = Eigen::Vector3d;

struct quat_to_matrix : Unary {
  static constexpr Kind in0 = Kind::quat, out = Kind::matrix;
  template <typename L>
  static ROTKIT_KERNEL_INLINE Mask<L> lanes(const Job& j, const L* a, const L*, const L*, L* o, Mask<L>&) {
    Vec4<L> q;
    const Mask<L> ok = and_not<L>(read_quat_lanes<L>(j, a, q), detail::quat_to_matrix_needs_scalar<L>(q));
    write_matrix_lanes<L>(detail::quat_to_matrix<L>(q), o);
    return ok;
  }
  static ConversionStatus element(const Job& j, const double* a, const double*, const double*, double* o, bool&) {
    Quat q;
    const ConversionStatus s = read_quaternion(a, j.order, j.normalize, q);
    if (s == ConversionStatus::ok) write_matrix(o, q.to_rotation_matrix().matrix());
    return s;
  }
};

struct matrix_to_quat : Unary {
  static constexpr Kind in0 = Kind::matrix, out = Kind::quat;
  template <typename L>
  static ROTKIT_KERNEL_INLINE Mask<L> lanes(const Job& j, const L* a, const L*, const L*, L* o, Mask<L>&) {
    Mat3<L> M;
    const Mask<L> ok = and_not<L>(read_matrix_lanes<L>(a, M), detail::matrix_to_quat_needs_scalar<L>(M));
    write_quat_lanes<L>(j, detail::matrix_to_quat<L>(M).q, o);
    return ok;
  }
  static ConversionStatus element(const Job& j, const double* a, const double*, const double*, double* o, bool&) {
    Matrix R;
    const ConversionStatus s = read_rotation_matrix(a, R);
    if (s == ConversionStatus::ok) write_quaternion(o, j.order, Quat::from_rotation_matrix(R));
    return s;
  }
};

/// Euler angles in: |angle| <= 1e9 on the lanes (euler_angles_need_scalar).
template <typename L>
ROTKIT_KERNEL_INLINE Mask<L> read_angles_lanes(const L* a, Vec3<L>& v) {
  v = vec_lanes<L>(a);
  const Mask<L> ok = lane_ops<L>::lnot(detail::euler_angles_need_scalar<L>(v));  // false for NaN and Inf too
  v = zero_where_not<L>(ok, v);
  return ok;
}

struct euler_to_matrix : Unary {
  static constexpr Kind in0 = Kind::angles, out = Kind::matrix;
  template <typename L>
  static ROTKIT_KERNEL_INLINE Mask<L> lanes(const Job& j, const L* a, const L*, const L*, L* o, Mask<L>&) {
    Vec3<L> v;
    const Mask<L> ok = read_angles_lanes<L>(a, v);
    write_matrix_lanes<L>(detail::euler_to_matrix<L>(j.axes, v), o);
    return ok;
  }
  static ConversionStatus element(const Job& j, const double* a, const double*, const double*, double* o, bool&) {
    V3 v;
    const ConversionStatus s = read_vector(a, v);
    if (s == ConversionStatus::ok) write_matrix(o, euler_to_rotation_matrix(*j.seq, v).matrix());
    return s;
  }
};

struct euler_to_quat : Unary {
  static constexpr Kind in0 = Kind::angles, out = Kind::quat;
  template <typename L>
  static ROTKIT_KERNEL_INLINE Mask<L> lanes(const Job& j, const L* a, const L*, const L*, L* o, Mask<L>&) {
    Vec3<L> v;
    const Mask<L> ok = read_angles_lanes<L>(a, v);
    write_quat_lanes<L>(j, detail::euler_to_quat<L>(j.axes, v), o);
    return ok;
  }
  static ConversionStatus element(const Job& j, const double* a, const double*, const double*, double* o, bool&) {
    V3 v;
    const ConversionStatus s = read_vector(a, v);
    if (s == ConversionStatus::ok) write_quaternion(o, j.order, euler_to_quaternion(*j.seq, v));
    return s;
  }
};

struct matrix_to_euler : Unary {
  static constexpr Kind in0 = Kind::matrix, out = Kind::angles;
  template <typename L>
  static ROTKIT_KERNEL_INLINE Mask<L> lanes(const Job& j, const L* a, const L*, const L*, L* o, Mask<L>& lock) {
    Mat3<L> M;
    const Mask<L> ok = read_matrix_lanes<L>(a, M);
    const auto e = detail::euler_from_matrix<L>(M, j.axes, j.policy == GimbalLockPolicy::zero_first,
                                                gimbal_lock_tolerance<double>());
    write_vec_lanes<L>(e.angles, o);
    lock = e.gimbal_lock;
    return ok;
  }
  static ConversionStatus element(const Job& j, const double* a, const double*, const double*, double* o,
                                  bool& lock) {
    Matrix R;
    const ConversionStatus s = read_rotation_matrix(a, R);
    if (s == ConversionStatus::ok) {
      const EulerSolution<double> e = euler_from_rotation_matrix(R, *j.seq, j.policy);
      write_vector(o, e.angles);
      lock = e.gimbal_lock;
    }
    return s;
  }
};

struct quat_to_euler : Unary {
  static constexpr Kind in0 = Kind::quat, out = Kind::angles;
  template <typename L>
  static ROTKIT_KERNEL_INLINE Mask<L> lanes(const Job& j, const L* a, const L*, const L*, L* o, Mask<L>& lock) {
    Vec4<L> q;
    const Mask<L> ok = read_quat_lanes<L>(j, a, q);
    const auto e = detail::euler_from_quat<L>(q, j.axes, j.policy == GimbalLockPolicy::zero_first,
                                              gimbal_lock_tolerance<double>());
    write_vec_lanes<L>(e.angles, o);
    lock = e.gimbal_lock;
    return ok;
  }
  static ConversionStatus element(const Job& j, const double* a, const double*, const double*, double* o,
                                  bool& lock) {
    Quat q;
    const ConversionStatus s = read_quaternion(a, j.order, j.normalize, q);
    if (s == ConversionStatus::ok) {
      const EulerSolution<double> e = euler_from_quaternion(q, *j.seq, j.policy);
      write_vector(o, e.angles);
      lock = e.gimbal_lock;
    }
    return s;
  }
};

/// A rotation vector in: what rotvec_needs_scalar leaves to the lanes.
template <typename L>
ROTKIT_KERNEL_INLINE Mask<L> read_rotvec_lanes(const L* a, Vec3<L>& r) {
  r = vec_lanes<L>(a);
  const Mask<L> ok = lane_ops<L>::lnot(detail::rotvec_needs_scalar<L>(r));
  r = zero_where_not<L>(ok, r);
  return ok;
}

struct rotvec_to_quat : Unary {
  static constexpr Kind in0 = Kind::rotvec, out = Kind::quat;
  template <typename L>
  static ROTKIT_KERNEL_INLINE Mask<L> lanes(const Job& j, const L* a, const L*, const L*, L* o, Mask<L>&) {
    Vec3<L> r;
    const Mask<L> ok = read_rotvec_lanes<L>(a, r);
    write_quat_lanes<L>(j, detail::rotvec_to_quat<L>(r), o);
    return ok;
  }
  static ConversionStatus element(const Job& j, const double* a, const double*, const double*, double* o, bool&) {
    V3 v;
    const ConversionStatus s = read_rotation_vector(a, v);
    if (s == ConversionStatus::ok) write_quaternion(o, j.order, Quat::from_rotation_vector(v));
    return s;
  }
};

struct quat_to_rotvec : Unary {
  static constexpr Kind in0 = Kind::quat, out = Kind::rotvec;
  template <typename L>
  static ROTKIT_KERNEL_INLINE Mask<L> lanes(const Job& j, const L* a, const L*, const L*, L* o, Mask<L>&) {
    Vec4<L> q;
    const Mask<L> ok = and_not<L>(read_quat_lanes<L>(j, a, q), detail::quat_to_rotvec_needs_scalar<L>(q));
    write_vec_lanes<L>(detail::quat_to_rotvec<L>(q).r, o);
    return ok;
  }
  static ConversionStatus element(const Job& j, const double* a, const double*, const double*, double* o, bool&) {
    Quat q;
    const ConversionStatus s = read_quaternion(a, j.order, j.normalize, q);
    if (s == ConversionStatus::ok) write_vector(o, q.to_rotation_vector());
    return s;
  }
};

struct rotvec_to_matrix : Unary {
  static constexpr Kind in0 = Kind::rotvec, out = Kind::matrix;
  template <typename L>
  static ROTKIT_KERNEL_INLINE Mask<L> lanes(const Job&, const L* a, const L*, const L*, L* o, Mask<L>&) {
    Vec3<L> r;
    const Mask<L> ok = read_rotvec_lanes<L>(a, r);
    write_matrix_lanes<L>(detail::rotvec_to_matrix<L>(r), o);
    return ok;
  }
  static ConversionStatus element(const Job&, const double* a, const double*, const double*, double* o, bool&) {
    V3 v;
    const ConversionStatus s = read_rotation_vector(a, v);
    if (s == ConversionStatus::ok) write_matrix(o, Matrix::from_rotation_vector(v).matrix());
    return s;
  }
};

struct matrix_to_rotvec : Unary {
  static constexpr Kind in0 = Kind::matrix, out = Kind::rotvec;
  template <typename L>
  static ROTKIT_KERNEL_INLINE Mask<L> lanes(const Job&, const L* a, const L*, const L*, L* o, Mask<L>&) {
    Mat3<L> M;
    const Mask<L> ok = and_not<L>(read_matrix_lanes<L>(a, M), detail::matrix_to_rotvec_needs_scalar<L>(M));
    write_vec_lanes<L>(detail::matrix_to_rotvec<L>(M).r, o);
    return ok;
  }
  static ConversionStatus element(const Job&, const double* a, const double*, const double*, double* o, bool&) {
    Matrix R;
    const ConversionStatus s = read_rotation_matrix(a, R);
    if (s == ConversionStatus::ok) write_vector(o, R.to_rotation_vector());
    return s;
  }
};

struct multiply {
  static constexpr Kind in0 = Kind::quat, in1 = Kind::quat, in2 = Kind::none, out = Kind::quat;
  template <typename L>
  static ROTKIT_KERNEL_INLINE Mask<L> lanes(const Job& j, const L* a, const L* b, const L*, L* o, Mask<L>&) {
    Vec4<L> p, q;
    const Mask<L> ok = and_not<L>(lane_ops<L>::land(read_quat_lanes<L>(j, a, p), read_quat_lanes<L>(j, b, q)),
                               detail::quat_mul_needs_scalar<L>(p));
    write_quat_lanes<L>(j, detail::unit_quat_mul<L>(p, q), o);
    return ok;
  }
  static ConversionStatus element(const Job& j, const double* a, const double* b, const double*, double* o, bool&) {
    Quat p, q;
    ConversionStatus s = read_quaternion(a, j.order, j.normalize, p);
    if (s == ConversionStatus::ok) s = read_quaternion(b, j.order, j.normalize, q);
    if (s == ConversionStatus::ok) write_quaternion(o, j.order, p * q);
    return s;
  }
};

struct rotate {
  static constexpr Kind in0 = Kind::quat, in1 = Kind::point, in2 = Kind::none, out = Kind::point;
  template <typename L>
  static ROTKIT_KERNEL_INLINE Mask<L> lanes(const Job& j, const L* a, const L* b, const L*, L* o, Mask<L>&) {
    Vec4<L> q;
    const Vec3<L> v = vec_lanes<L>(b);
    const Mask<L> ok = and_not<L>(read_quat_lanes<L>(j, a, q), detail::quat_rotate_needs_scalar<L>(v));
    write_vec_lanes<L>(detail::quat_rotate<L>(q, v), o);
    return ok;
  }
  static ConversionStatus element(const Job& j, const double* a, const double* b, const double*, double* o, bool&) {
    Quat q;
    V3 v;
    ConversionStatus s = read_quaternion(a, j.order, j.normalize, q);
    if (s == ConversionStatus::ok) s = read_vector(b, v);
    if (s == ConversionStatus::ok) write_vector(o, q.rotate(v));
    return s;
  }
};

/// slerp on the lanes at times t (one per lane): the inputs' checks, the shorter arc as
/// UnitQuaternion::slerp chooses it, and slerp_needs_scalar of the result.
template <typename L>
ROTKIT_KERNEL_INLINE Mask<L> slerp_lanes(const Job& j, const L* a, const L* b, const L& t, L* o) {
  Vec4<L> p, q;
  const Mask<L> ok = lane_ops<L>::land(read_quat_lanes<L>(j, a, p), read_quat_lanes<L>(j, b, q));
  const auto s = detail::slerp<L>(p, q, t, detail::slerp_flips<L>(p, q));
  write_quat_lanes<L>(j, s.q, o);
  return and_not<L>(ok, detail::slerp_needs_scalar<L>(s));
}

/// batch::slerp: one t for every element (checked finite by the public function).
struct slerp {
  static constexpr Kind in0 = Kind::quat, in1 = Kind::quat, in2 = Kind::none, out = Kind::quat;
  template <typename L>
  static ROTKIT_KERNEL_INLINE Mask<L> lanes(const Job& j, const L* a, const L* b, const L*, L* o, Mask<L>&) {
    return slerp_lanes<L>(j, a, b, L(j.t), o);
  }
  static ConversionStatus element(const Job& j, const double* a, const double* b, const double*, double* o, bool&) {
    Quat p, q;
    ConversionStatus s = read_quaternion(a, j.order, j.normalize, p);
    if (s == ConversionStatus::ok) s = read_quaternion(b, j.order, j.normalize, q);
    Quat r;
    if (s == ConversionStatus::ok && !Quat::try_slerp(p, q, j.t, r)) s = ConversionStatus::overflow;  // t·angle
    if (s == ConversionStatus::ok) write_quaternion(o, j.order, r);
    return s;
  }
};

/// batch::slerp at per-element times: t_i is the third input; a NaN or Inf t_i is the element's
/// non_finite (after its quaternions' own statuses), t_i times the angle overflowing its overflow.
struct slerp_at {
  static constexpr Kind in0 = Kind::quat, in1 = Kind::quat, in2 = Kind::time, out = Kind::quat;
  template <typename L>
  static ROTKIT_KERNEL_INLINE Mask<L> lanes(const Job& j, const L* a, const L* b, const L* c, L* o, Mask<L>&) {
    const Mask<L> t_ok = is_finite(c[0]);
    const Mask<L> ok = slerp_lanes<L>(j, a, b, lane_ops<L>::select(t_ok, c[0], L(0)), o);
    return lane_ops<L>::land(ok, t_ok);
  }
  static ConversionStatus element(const Job& j, const double* a, const double* b, const double* c, double* o, bool&) {
    Quat p, q;
    ConversionStatus s = read_quaternion(a, j.order, j.normalize, p);
    if (s == ConversionStatus::ok) s = read_quaternion(b, j.order, j.normalize, q);
    if (s == ConversionStatus::ok && !std::isfinite(c[0])) s = ConversionStatus::non_finite;
    Quat r;
    if (s == ConversionStatus::ok && !Quat::try_slerp(p, q, c[0], r)) s = ConversionStatus::overflow;  // t·angle
    if (s == ConversionStatus::ok) write_quaternion(o, j.order, r);
    return s;
  }
};

struct quat_to_mrp : Unary {
  static constexpr Kind in0 = Kind::quat, out = Kind::mrp;
  template <typename L>
  static ROTKIT_KERNEL_INLINE Mask<L> lanes(const Job& j, const L* a, const L*, const L*, L* o, Mask<L>&) {
    Vec4<L> q;
    const Mask<L> ok = read_quat_lanes<L>(j, a, q);
    write_vec_lanes<L>(detail::quat_to_mrp<L>(q), o);
    return ok;
  }
  static ConversionStatus element(const Job& j, const double* a, const double*, const double*, double* o, bool&) {
    Quat q;
    const ConversionStatus s = read_quaternion(a, j.order, j.normalize, q);
    if (s == ConversionStatus::ok) write_vector(o, mrp_from_quaternion(q));
    return s;
  }
};

struct mrp_to_quat : Unary {
  static constexpr Kind in0 = Kind::mrp, out = Kind::quat;
  template <typename L>
  static ROTKIT_KERNEL_INLINE Mask<L> lanes(const Job& j, const L* a, const L*, const L*, L* o, Mask<L>&) {
    // Any finite MRP is in the kernel's range (it scales and takes the shadow itself).
    const Mask<L> ok = finite3<L>(a);
    write_quat_lanes<L>(j, detail::mrp_to_quat<L>(zero_where_not<L>(ok, vec_lanes<L>(a))).q, o);
    return ok;
  }
  static ConversionStatus element(const Job& j, const double* a, const double*, const double*, double* o, bool&) {
    V3 v;
    const ConversionStatus s = read_vector(a, v);
    if (s == ConversionStatus::ok) write_quaternion(o, j.order, mrp_to_quaternion(v));
    return s;
  }
};

struct quat_to_angle : Unary {
  static constexpr Kind in0 = Kind::quat, out = Kind::angle;
  template <typename L>
  static ROTKIT_KERNEL_INLINE Mask<L> lanes(const Job& j, const L* a, const L*, const L*, L* o, Mask<L>&) {
    Vec4<L> q;
    const Mask<L> ok = read_quat_lanes<L>(j, a, q);
    o[0] = detail::quat_to_angle<L>(q);
    return ok;
  }
  static ConversionStatus element(const Job& j, const double* a, const double*, const double*, double* o, bool&) {
    Quat q;
    const ConversionStatus s = read_quaternion(a, j.order, j.normalize, q);
    if (s == ConversionStatus::ok) o[0] = q.angle();
    return s;
  }
};

struct uniform_to_quat : Unary {
  static constexpr Kind in0 = Kind::uniform, out = Kind::quat;
  template <typename L>
  static ROTKIT_KERNEL_INLINE Mask<L> lanes(const Job& j, const L* a, const L*, const L*, L* o, Mask<L>&) {
    write_quat_lanes<L>(j, detail::shoemake_quat<L>(vec_lanes<L>(a)), o);
    return all_lanes<L>();  // three numbers in [0, 1): always in range
  }
  static ConversionStatus element(const Job& j, const double* a, const double*, const double*, double* o, bool&) {
    // Not reached: the lanes clear every element.
    const Eigen::Vector4d c = detail::shoemake_quat<double>(V3(a[0], a[1], a[2]));
    write_quaternion(o, j.order, Quat::make_unchecked(Quaterniond::from_wxyz(c[0], c[1], c[2], c[3])));
    return ConversionStatus::ok;
  }
};

/// batch::normalize_quat: the job normalizes (read_quat_lanes and read_quaternion do).
struct normalize_quat : Unary {
  static constexpr Kind in0 = Kind::quat, out = Kind::quat;
  template <typename L>
  static ROTKIT_KERNEL_INLINE Mask<L> lanes(const Job& j, const L* a, const L*, const L*, L* o, Mask<L>&) {
    Vec4<L> q;
    const Mask<L> ok = read_quat_lanes<L>(j, a, q);
    write_quat_lanes<L>(j, q, o);
    return ok;
  }
  static ConversionStatus element(const Job& j, const double* a, const double*, const double*, double* o, bool&) {
    Quat q;
    const ConversionStatus s = read_quaternion(a, j.order, j.normalize, q);
    if (s == ConversionStatus::ok) write_quaternion(o, j.order, q);
    return s;
  }
};

struct canonical_quat : Unary {
  static constexpr Kind in0 = Kind::quat, out = Kind::quat;
  template <typename L>
  static ROTKIT_KERNEL_INLINE Mask<L> lanes(const Job& j, const L* a, const L*, const L*, L* o, Mask<L>&) {
    Vec4<L> q;
    const Mask<L> ok = read_quat_lanes<L>(j, a, q);
    write_quat_lanes<L>(j, detail::quat_canonical<L>(q), o);  // UnitQuaternion::canonical's kernel
    return ok;
  }
  static ConversionStatus element(const Job& j, const double* a, const double*, const double*, double* o, bool&) {
    Quat q;
    const ConversionStatus s = read_quaternion(a, j.order, j.normalize, q);
    if (s == ConversionStatus::ok) write_quaternion(o, j.order, q.canonical());
    return s;
  }
};

}  // namespace rotkit::batch::engine::ops
