// rotkit — compile-time frame checking: rotations and vectors tagged with their frames.
//
// Conventions: docs/CONVENTIONS.md §1. `Rot<A, B>` is R_AB, the orientation of frame B
// expressed in frame A (member aliases `Of` = B, `Expressed_in` = A); `Vec<A>` is a vector
// expressed in A (`Frame` = A). The monogram rules become type rules:
//
//   Rot<A, B> * Rot<B, C>  ->  Rot<A, C>        (inner frames cancel: R_AC = R_AB R_BC)
//   Rot<A, B> * Vec<B>     ->  Vec<A>           (p_A = R_AB p_B)
//   Rot<A, B>::inverse()   ->  Rot<B, A>
//   Vec<A> + Vec<A>        ->  Vec<A>
//
// and anything else — Rot<A, B> * Rot<C, D> with B ≠ C, Rot<A, B> * Vec<C> with B ≠ C,
// Vec<A> + Vec<B> — does not compile, with a static_assert that says which frames disagree
// (tests/compile_fail/ checks this in CI).
//
// Frames are empty tag types of your choosing:
//
//   struct World {}; struct Body {}; struct Camera {};
//   Rot<World, Body> R_WB{rpy(0.1, 0.2, 0.3)};
//   Rot<Body, Camera> R_BC{RotationMatrixd::Rz(0.5)};
//   Vec<Camera> p_C{Eigen::Vector3d(1, 0, 0)};
//   Vec<World> p_W = R_WB * R_BC * p_C;            // OK
//   // auto bad = R_BC * R_WB;                      // error: frame mismatch
//
// Zero cost: a Rot is exactly a RotationMatrix<T> (sizeof and layout), a Vec exactly an
// Eigen::Matrix<T, 3, 1>, and every operation is an inline forward, so the optimized code is the
// same instruction for instruction as the untyped computation (tests/zero_cost/ compares the
// generated assembly of both in CI).
#pragma once

#include <Eigen/Core>
#include <type_traits>

#include "quaternion.hpp"
#include "rotation_matrix.hpp"

namespace rotkit {

namespace detail {
// Tags of the private in-place constructors (shared by all instantiations).
struct typed_product {};
struct typed_inverse {};
struct typed_apply {};
struct typed_checked {};
struct typed_unchecked {};
}  // namespace detail

template <class F, class T = double>
class Vec;
template <class A, class B, class T = double>
class Rot;
template <class A, class B, class T = double>
class Quat;

/// A 3-vector expressed in frame F (a tag type). Arithmetic only with vectors of the same frame.
template <class F, class T>
class Vec {
 public:
  using Frame = F;
  using Scalar = T;
  using Vector3 = Eigen::Matrix<T, 3, 1>;

  /// The zero vector.
  Vec() : v_(Vector3::Zero()) {}
  /// Tags raw coordinates (any Eigen 3-vector expression) with frame F; the caller asserts
  /// they are expressed in F.
  template <typename Derived>
  explicit Vec(const Eigen::MatrixBase<Derived>& v_F) : v_(v_F) {}
  Vec(const T& x, const T& y, const T& z) : v_(x, y, z) {}

  /// The raw coordinates (in F).
  const Vector3& coords() const { return v_; }
  T operator[](int i) const { return v_[i]; }

  template <class G>
  Vec operator+(const Vec<G, T>& o) const {
    static_assert(std::is_same_v<F, G>,
                  "rotkit::Vec: frame mismatch in Vec<A> + Vec<B>: vectors can only be added when they are "
                  "expressed in the same frame; re-express one first (p_A = R_AB * p_B)");
    return Vec(v_ + o.coords());
  }
  template <class G>
  Vec operator-(const Vec<G, T>& o) const {
    static_assert(std::is_same_v<F, G>,
                  "rotkit::Vec: frame mismatch in Vec<A> - Vec<B>: vectors can only be subtracted when they are "
                  "expressed in the same frame; re-express one first (p_A = R_AB * p_B)");
    return Vec(v_ - o.coords());
  }
  Vec operator-() const { return Vec(-v_); }
  Vec operator*(const T& s) const { return Vec(v_ * s); }
  friend Vec operator*(const T& s, const Vec& v) { return v * s; }

  /// Dot product (a frame-independent scalar; both vectors must be in the same frame).
  template <class G>
  T dot(const Vec<G, T>& o) const {
    static_assert(std::is_same_v<F, G>, "rotkit::Vec: frame mismatch in dot(): express both vectors in the same frame");
    return v_.dot(o.coords());
  }
  /// Cross product in frame F (both vectors must be in F).
  template <class G>
  Vec cross(const Vec<G, T>& o) const {
    static_assert(std::is_same_v<F, G>, "rotkit::Vec: frame mismatch in cross(): express both vectors in the same frame");
    return Vec(v_.cross(o.coords()));
  }
  T norm() const { return v_.norm(); }

 private:
  template <class, class, class>
  friend class Rot;
  template <class, class, class>
  friend class Quat;
  // Constructs the result of a rotation in place (no temporary to copy: see zero cost above).
  template <typename Rotation>
  Vec(detail::typed_apply, const Rotation& R, const Vector3& p) : v_(R * p) {}

  Vector3 v_;
};

/// R_AB with its frames in the type: B seen from A, p_A = R_AB p_B. Wraps a RotationMatrix<T>
/// (same invariant, same checks on construction), adding no data and no work.
template <class A, class B, class T>
class Rot {
 public:
  /// R_AB is the orientation *of* frame B *expressed in* frame A (its columns are B's unit
  /// vectors in A's coordinates), so Rot<A, B>::Of is B and Rot<A, B>::Expressed_in is A.
  using Expressed_in = A;  ///< A: the frame the result of Rot * Vec is expressed in
  using Of = B;            ///< B: the frame whose orientation this is; Rot * Vec takes a Vec<B>
  using Scalar = T;

  /// The identity (only meaningful when A and B coincide at this instant).
  Rot() = default;
  /// Tags a rotation with its frames (the caller asserts that R is R_AB).
  explicit Rot(const RotationMatrix<T>& R_AB) : R_(R_AB) {}

  /// Checked construction of R_AB from a matrix (RotationMatrix's checks and messages).
  /// @throws not_a_rotation as RotationMatrix(M).
  static Rot from_matrix(const Eigen::Matrix<T, 3, 3>& M) { return Rot(detail::typed_checked{}, M); }
  /// (Advanced) As RotationMatrix::make_unchecked, with the frames attached.
  static Rot make_unchecked(const Eigen::Matrix<T, 3, 3>& M) { return Rot(detail::typed_unchecked{}, M); }

  /// The untyped rotation.
  const RotationMatrix<T>& untyped() const { return R_; }
  const Eigen::Matrix<T, 3, 3>& matrix() const { return R_.matrix(); }

  /// R_BA = R_ABᵀ: the tags swap.
  Rot<B, A, T> inverse() const { return Rot<B, A, T>(detail::typed_inverse{}, R_); }

  /// R_AD = R_AB * R_CD, which compiles only when C is B.
  template <class C, class D>
  Rot<A, D, T> operator*(const Rot<C, D, T>& R_CD) const {
    static_assert(std::is_same_v<B, C>,
                  "rotkit::Rot: frame mismatch in Rot<A, B> * Rot<C, D>: the inner frames must be the same "
                  "(B == C), as in R_AC = R_AB * R_BC; check the order of the product or use inverse()");
    return Rot<A, D, T>(detail::typed_product{}, R_, R_CD.untyped());
  }

  /// p_A = R_AB * p_C, which compiles only when C is B.
  template <class C>
  Vec<A, T> operator*(const Vec<C, T>& p_C) const {
    static_assert(std::is_same_v<B, C>,
                  "rotkit::Rot: frame mismatch in Rot<A, B> * Vec<C>: the vector must be expressed in frame B "
                  "(p_A = R_AB * p_B); re-express it first or use inverse()");
    return Vec<A, T>(detail::typed_apply{}, R_, p_C.coords());
  }

  /// Angular distance to another R_AB (radians, [0, π]).
  T angle_to(const Rot& other) const { return R_.angle_to(other.R_); }

 private:
  template <class, class, class>
  friend class Rot;
  // The results of * and inverse() are constructed in place from the operands, so that no
  // RotationMatrix temporary is copied into the member (guaranteed elision of the prvalue).
  Rot(detail::typed_product, const RotationMatrix<T>& a, const RotationMatrix<T>& b) : R_(a * b) {}
  Rot(detail::typed_inverse, const RotationMatrix<T>& a) : R_(a.inverse()) {}
  Rot(detail::typed_checked, const Eigen::Matrix<T, 3, 3>& M) : R_(RotationMatrix<T>::checked(M, "Rot::from_matrix")) {}
  Rot(detail::typed_unchecked, const Eigen::Matrix<T, 3, 3>& M) : R_(RotationMatrix<T>::make_unchecked(M)) {}

  RotationMatrix<T> R_;
};

/// q_AB with its frames in the type (a UnitQuaternion<T>): the same rules as Rot.
template <class A, class B, class T>
class Quat {
 public:
  using Expressed_in = A;  ///< A, as Rot<A, B>::Expressed_in
  using Of = B;            ///< B, as Rot<A, B>::Of
  using Scalar = T;
  Quat() = default;
  explicit Quat(const UnitQuaternion<T>& q_AB) : q_(q_AB) {}
  explicit Quat(const Rot<A, B, T>& R_AB) : q_(UnitQuaternion<T>::from_rotation_matrix(R_AB.untyped())) {}

  const UnitQuaternion<T>& untyped() const { return q_; }
  Quat<B, A, T> inverse() const { return Quat<B, A, T>(q_.inverse()); }
  Rot<A, B, T> to_rot() const { return Rot<A, B, T>(q_.to_rotation_matrix()); }

  template <class C, class D>
  Quat<A, D, T> operator*(const Quat<C, D, T>& q_CD) const {
    static_assert(std::is_same_v<B, C>,
                  "rotkit::Quat: frame mismatch in Quat<A, B> * Quat<C, D>: the inner frames must be the same "
                  "(B == C), as in q_AC = q_AB * q_BC; check the order of the product or use inverse()");
    return Quat<A, D, T>(q_ * q_CD.untyped());
  }
  template <class C>
  Vec<A, T> operator*(const Vec<C, T>& p_C) const {
    static_assert(std::is_same_v<B, C>,
                  "rotkit::Quat: frame mismatch in Quat<A, B> * Vec<C>: the vector must be expressed in frame B "
                  "(p_A = q_AB p_B q_AB*); re-express it first or use inverse()");
    return Vec<A, T>(detail::typed_apply{}, q_, p_C.coords());
  }

 private:
  UnitQuaternion<T> q_;
};

namespace detail {
struct typed_tag_a {};
struct typed_tag_b {};
}  // namespace detail
static_assert(sizeof(Rot<detail::typed_tag_a, detail::typed_tag_b>) == sizeof(RotationMatrix<double>),
              "rotkit::Rot must add no storage to RotationMatrix");
static_assert(sizeof(Vec<detail::typed_tag_a>) == sizeof(Eigen::Matrix<double, 3, 1>),
              "rotkit::Vec must add no storage to Eigen::Vector3");

}  // namespace rotkit
