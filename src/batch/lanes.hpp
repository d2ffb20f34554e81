// rotkit batch engine: what the operations' lane functions (ops.hpp) are made of — reading a
// kind of input into lanes with its lane check (clearly valid: the element path decides the
// rest exactly), blending the uncleared lanes to a valid value, and writing a kind of output.
#pragma once

#include <cstddef>
#include <cstdint>

#include "engine.hpp"
#include "rotkit/detail/kernels/kernels.hpp"
#include "rotkit/detail/kernels/lane.hpp"
#include "rotkit/tolerances.hpp"
#include "transpose.hpp"

namespace rotkit::batch::engine {

using detail::lane_ops;
using detail::Mat3;
using detail::Vec3;
using detail::Vec4;

template <typename L>
using Mask = typename lane_ops<L>::mask;

/// A valid input of each kind, for the lanes beyond a range's end.
template <int K>
constexpr Pad<K> pad_of(Kind k) {
  Pad<K> p{};
  if (k == Kind::quat) p.v[0] = 1;
  if constexpr (K == 9) {
    if (k == Kind::matrix) p.v[0] = p.v[4] = p.v[8] = 1;
  }
  return p;
}

/// A mask as one bool per lane (one store, then plain reads).
template <typename L>
ROTKIT_KERNEL_INLINE void mask_bools(const Mask<L>& m, bool (&b)[lane_ops<L>::width]) {
  if constexpr (lane_ops<L>::width == 1) {
    b[0] = m;
  } else {
    alignas(64) bool tmp[lane_ops<L>::width];
    m.store_aligned(tmp);
    for (int e = 0; e < lane_ops<L>::width; ++e) b[e] = tmp[e];
  }
}

template <typename L>
ROTKIT_KERNEL_INLINE Mask<L> is_finite(const L& x) {
  return (x - x) == L(0);
}

/// ok and not `needs` (a kernel's *_needs_scalar predicate); a kernel without out-of-range
/// inputs answers detail::NoLane, and the test is dropped at compile time.
template <typename L>
ROTKIT_KERNEL_INLINE Mask<L> and_not(const Mask<L>& ok, const Mask<L>& needs) {
  return lane_ops<L>::land(ok, lane_ops<L>::lnot(needs));
}
template <typename L>
ROTKIT_KERNEL_INLINE Mask<L> and_not(const Mask<L>& ok, detail::NoLane) {
  return ok;
}

/// Every lane cleared.
template <typename L>
ROTKIT_KERNEL_INLINE Mask<L> all_lanes() {
  return Mask<L>(true);
}

/// Zero, or at least 2^-480 in magnitude. The lanes' two_prod is one FMA on the FMA tiers, and
/// the scalar one (lane_ops<double>) returns the FMA's bits in every range; Dekker's split on
/// SSE2 lanes has them only while the product's error is representable — which needs factors
/// whose last bits lie above 2^-537 (a product of two such has its error on the 2^-1074
/// grid). So on lanes whose two_prod is not the FMA's (two_prod_is_fma false), quaternions and
/// matrices with a smaller non-zero value (1e-300, subnormals) take the element path, whose
/// answers are the FMA tiers'. Everywhere else the test is skipped: it costs the memory-bound
/// operations up to a fifth of their time.
template <typename L>
ROTKIT_KERNEL_INLINE Mask<L> not_tiny(const L& x) {
  return lane_ops<L>::lor(x == L(0), lane_ops<L>::abs(x) >= L(0x1p-480));
}

// ---- inputs: each reader returns true where an element is clearly valid and inside the
// kernels' range, and leaves a valid value (the kind's padding) in the other lanes, so the
// kernel never sees NaN or an out-of-range value there. Conservative on purpose: everything
// else takes the element path, which decides exactly.

/// A quaternion in the job's order, returned as (w, x, y, z): finite, no tiny component
/// (not_tiny, after normalizing, on lanes that need it) and, unless normalizing,
/// of squared norm within unit_norm_tolerance of 1 (|‖q‖ − 1| <= half the tolerance);
/// normalizing, of squared norm well inside the normal range (then normalized by the kernel of
/// UnitQuaternion::normalized). Uncleared lanes hold the identity.
template <typename L>
ROTKIT_KERNEL_INLINE Mask<L> read_quat_lanes(const Job& j, const L* raw, Vec4<L>& q) {
  using O = lane_ops<L>;
  const bool wf = j.order == QuatOrder::wxyz;
  q = wf ? Vec4<L>(raw[0], raw[1], raw[2], raw[3]) : Vec4<L>(raw[3], raw[0], raw[1], raw[2]);
  auto ok = O::land(O::land(is_finite(q[0]), is_finite(q[1])), O::land(is_finite(q[2]), is_finite(q[3])));
  const L n2 = (q[0] * q[0] + q[1] * q[1]) + (q[2] * q[2] + q[3] * q[3]);
  if (j.normalize) {
    ok = O::land(ok, O::land(n2 > L(1e-280), n2 < L(1e280)));
    // UnitQuaternion::normalized's kernel (its in-range branch, here), so that the quaternion is
    // the scalar API's bit for bit: a division by a norm summed in another order is not.
    q = detail::quat_normalized<L>(Vec4<L>(O::select(ok, q[0], L(1)), O::select(ok, q[1], L(0)),
                                           O::select(ok, q[2], L(0)), O::select(ok, q[3], L(0))));
  } else {
    ok = O::land(ok, O::abs(n2 - L(1)) <= L(unit_norm_tolerance<double>()));
  }
  if constexpr (!O::two_prod_is_fma) {
    ok = O::land(ok, O::land(O::land(not_tiny(q[0]), not_tiny(q[1])), O::land(not_tiny(q[2]), not_tiny(q[3]))));
  }
  q = Vec4<L>(O::select(ok, q[0], L(1)), O::select(ok, q[1], L(0)), O::select(ok, q[2], L(0)),
              O::select(ok, q[3], L(0)));
  return ok;
}

/// A row-major matrix: finite, no tiny entry (not_tiny, on lanes that need it), max|MᵀM − I| <= half
/// orthonormality_tolerance, det > 0. Uncleared lanes hold the identity.
template <typename L>
ROTKIT_KERNEL_INLINE Mask<L> read_matrix_lanes(const L* m, Mat3<L>& M) {
  using O = lane_ops<L>;
  auto ok = is_finite(m[0]);
  for (int k = 1; k < 9; ++k) ok = O::land(ok, is_finite(m[k]));
  if constexpr (!O::two_prod_is_fma) {
    for (int k = 0; k < 9; ++k) ok = O::land(ok, not_tiny(m[k]));
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) = m[3 * r + c];
  L defect(0);
  for (int a = 0; a < 3; ++a)
    for (int b = a; b < 3; ++b) {
      const L g = M(0, a) * M(0, b) + M(1, a) * M(1, b) + M(2, a) * M(2, b);
      defect = O::fmax(defect, O::abs(g - L(a == b ? 1.0 : 0.0)));
    }
  const L det = M(0, 0) * (M(1, 1) * M(2, 2) - M(1, 2) * M(2, 1)) - M(0, 1) * (M(1, 0) * M(2, 2) - M(1, 2) * M(2, 0)) +
                M(0, 2) * (M(1, 0) * M(2, 1) - M(1, 1) * M(2, 0));
  ok = O::land(ok, O::land(defect <= L(orthonormality_tolerance<double>() / 2), det > L(0.5)));
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) = O::select(ok, M(r, c), L(r == c ? 1.0 : 0.0));
  return ok;
}

/// Three values (Euler angles, rotation vectors, MRPs, points): `ok` decides, from them as they
/// are; uncleared lanes hold zero.
template <typename L>
ROTKIT_KERNEL_INLINE Vec3<L> vec_lanes(const L* a) {
  return Vec3<L>(a[0], a[1], a[2]);
}
template <typename L>
ROTKIT_KERNEL_INLINE Vec3<L> zero_where_not(const Mask<L>& ok, const Vec3<L>& v) {
  using O = lane_ops<L>;
  return Vec3<L>(O::select(ok, v[0], L(0)), O::select(ok, v[1], L(0)), O::select(ok, v[2], L(0)));
}
template <typename L>
ROTKIT_KERNEL_INLINE Mask<L> finite3(const L* a) {
  using O = lane_ops<L>;
  return O::land(O::land(is_finite(a[0]), is_finite(a[1])), is_finite(a[2]));
}

// ---- outputs ----------------------------------------------------------------------------------

template <typename L>
ROTKIT_KERNEL_INLINE void write_quat_lanes(const Job& j, const Vec4<L>& q, L* out) {
  // (w, x, y, z) or (x, y, z, w) by a blend, not a branch: with a branch, the compiler merges
  // the two orders' stores in memory and run_lanes reads every output lane back from the stack.
  using O = lane_ops<L>;
  const Mask<L> wxyz(j.order == QuatOrder::wxyz);
  out[0] = O::select(wxyz, q[0], q[1]), out[1] = O::select(wxyz, q[1], q[2]);
  out[2] = O::select(wxyz, q[2], q[3]), out[3] = O::select(wxyz, q[3], q[0]);
}
template <typename L>
ROTKIT_KERNEL_INLINE void write_matrix_lanes(const Mat3<L>& R, L* out) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[3 * r + c] = R(r, c);
}
template <typename L>
ROTKIT_KERNEL_INLINE void write_vec_lanes(const Vec3<L>& v, L* out) {
  for (int k = 0; k < 3; ++k) out[k] = v[k];
}

}  // namespace rotkit::batch::engine
