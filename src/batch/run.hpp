// rotkit batch engine: the range loop on a lane type L — transpose W elements to lanes, clear
// them with a conservative lane check, run the kernel, transpose back, and send every element
// the check did not clear down the element path (element.cpp). Included by one translation
// unit per instruction set (tier_*.cpp), each compiled with its own -m flags.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "engine.hpp"
#include "ops.hpp"
#include "transpose.hpp"

namespace rotkit::batch::engine {

using detail::lane_ops;
using detail::Mat3;
using detail::Vec3;
using detail::Vec4;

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
ROTKIT_KERNEL_INLINE void mask_bools(const typename lane_ops<L>::mask& m, bool (&b)[lane_ops<L>::width]) {
  if constexpr (lane_ops<L>::width == 1) {
    b[0] = m;
  } else {
    alignas(64) bool tmp[lane_ops<L>::width];
    m.store_aligned(tmp);
    for (int e = 0; e < lane_ops<L>::width; ++e) b[e] = tmp[e];
  }
}

template <typename L>
ROTKIT_KERNEL_INLINE typename lane_ops<L>::mask is_finite(const L& x) {
  return (x - x) == L(0);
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
ROTKIT_KERNEL_INLINE typename lane_ops<L>::mask not_tiny(const L& x) {
  return lane_ops<L>::lor(x == L(0), lane_ops<L>::abs(x) >= L(0x1p-480));
}

// ---- lane checks: true where an element is clearly valid and inside the kernels' range ------
// Conservative on purpose: everything else takes the element path, which decides exactly.

/// A quaternion in the job's order, returned as (w, x, y, z): finite, no tiny component
/// (not_tiny, after normalizing, on lanes that need it) and, unless normalizing,
/// of squared norm within unit_norm_tolerance of 1 (|‖q‖ − 1| <= half the tolerance);
/// normalizing, of squared norm well inside the normal range (then normalized by the kernel of
/// UnitQuaternion::normalized).
template <typename L>
ROTKIT_KERNEL_INLINE typename lane_ops<L>::mask read_quat_lanes(const Job& j, const L (&raw)[4], Vec4<L>& q) {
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
  return ok;
}

/// A row-major matrix: finite, no tiny entry (not_tiny, on lanes that need it), max|MᵀM − I| <= half
/// orthonormality_tolerance, det > 0.
template <typename L>
ROTKIT_KERNEL_INLINE typename lane_ops<L>::mask read_matrix_lanes(const L (&m)[9], Mat3<L>& M) {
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
  return ok;
}

/// Euler angles: finite and |angle| <= 1e9 (beyond, the C library's exact argument reduction
/// of the element path is used).
template <typename L>
ROTKIT_KERNEL_INLINE typename lane_ops<L>::mask read_angles_lanes(const L (&a)[3], Vec3<L>& v) {
  using O = lane_ops<L>;
  v = Vec3<L>(a[0], a[1], a[2]);
  auto ok = O::land(O::abs(a[0]) <= L(1e9), O::abs(a[1]) <= L(1e9));
  return O::land(ok, O::abs(a[2]) <= L(1e9));  // false for NaN and Inf too
}

/// A rotation vector: finite, length <= 1024 (the kernels' single-length range) and squared
/// length normal (or exactly zero), so no rescaling is needed.
template <typename L>
ROTKIT_KERNEL_INLINE typename lane_ops<L>::mask read_rotvec_lanes(const L (&a)[3], Vec3<L>& r) {
  using O = lane_ops<L>;
  r = Vec3<L>(a[0], a[1], a[2]);
  const L n2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
  const auto zero = O::land(O::land(a[0] == L(0), a[1] == L(0)), a[2] == L(0));
  return O::land(n2 <= L(1024.0 * 1024.0), O::lor(n2 > L(1e-280), zero));  // NaN fails n2 <= ...
}

/// A point to rotate: finite and below 1e150 in magnitude (no overflow in the products).
template <typename L>
ROTKIT_KERNEL_INLINE typename lane_ops<L>::mask read_point_lanes(const L (&a)[3], Vec3<L>& v) {
  using O = lane_ops<L>;
  v = Vec3<L>(a[0], a[1], a[2]);
  return O::land(O::land(O::abs(a[0]) <= L(1e150), O::abs(a[1]) <= L(1e150)), O::abs(a[2]) <= L(1e150));
}

template <typename L>
ROTKIT_KERNEL_INLINE void write_quat_lanes(const Job& j, const Vec4<L>& q, L (&out)[4]) {
  if (j.order == QuatOrder::wxyz) {
    for (int k = 0; k < 4; ++k) out[k] = q[k];
  } else {
    out[0] = q[1], out[1] = q[2], out[2] = q[3], out[3] = q[0];
  }
}

/// The lane path of the m <= W elements starting at i. Elements the checks did not clear go
/// down the element path.
template <typename L, Op op>
void run_lanes(const Job& j, std::size_t i, int m, Counts& counts) {
  using O = lane_ops<L>;
  using mask = typename O::mask;
  constexpr int W = O::width;
  constexpr int KA = in_width(op, 0), KB = in_width(op, 1), KO = out_width(op);
  constexpr Kind ka = in_kind(op, 0), kb = in_kind(op, 1);
  L a[KA], b[KB > 0 ? KB : 1], out[KO];
  static constexpr auto pad_a = pad_of<KA>(ka);
  load_lanes<L, KA>(j.a + i * KA, m, pad_a, a);
  if constexpr (KB > 0) {
    static constexpr auto pad_b = pad_of<KB>(kb);
    load_lanes<L, KB>(j.b + i * KB, m, pad_b, b);
  }
  mask ok, lock(false);
  const detail::IntrinsicAxes& ax = j.axes;
  const bool zero_first = j.policy == GimbalLockPolicy::zero_first;
  const double lock_tol = gimbal_lock_tolerance<double>();

  if constexpr (op == Op::quat_to_matrix || op == Op::quat_to_euler || op == Op::quat_to_rotvec ||
                op == Op::quat_to_mrp || op == Op::quat_to_angle || op == Op::normalize_quat ||
                op == Op::canonical_quat) {
    Vec4<L> q;
    ok = read_quat_lanes<L>(j, a, q);
    q = Vec4<L>(O::select(ok, q[0], L(1)), O::select(ok, q[1], L(0)), O::select(ok, q[2], L(0)),
                O::select(ok, q[3], L(0)));
    if constexpr (op == Op::quat_to_matrix) {
      const Mat3<L> R = detail::quat_to_matrix<L>(q);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out[3 * r + c] = R(r, c);
    } else if constexpr (op == Op::quat_to_euler) {
      const auto e = detail::euler_from_quat<L>(q, ax, zero_first, lock_tol);
      for (int k = 0; k < 3; ++k) out[k] = e.angles[k];
      lock = e.gimbal_lock;
    } else if constexpr (op == Op::quat_to_rotvec) {
      const Vec3<L> r = detail::quat_to_rotvec<L>(q).r;
      for (int k = 0; k < 3; ++k) out[k] = r[k];
    } else if constexpr (op == Op::normalize_quat) {
      write_quat_lanes<L>(j, q, out);  // normalized by read_quat_lanes (the job normalizes)
    } else if constexpr (op == Op::canonical_quat) {
      write_quat_lanes<L>(j, detail::quat_canonical<L>(q), out);  // UnitQuaternion::canonical's kernel
    } else if constexpr (op == Op::quat_to_mrp) {
      const Vec3<L> p = detail::quat_to_mrp<L>(q);
      for (int k = 0; k < 3; ++k) out[k] = p[k];
    } else {
      out[0] = detail::quat_to_angle<L>(q);
    }
  } else if constexpr (op == Op::matrix_to_quat || op == Op::matrix_to_euler || op == Op::matrix_to_rotvec) {
    Mat3<L> M;
    ok = read_matrix_lanes<L>(a, M);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) M(r, c) = O::select(ok, M(r, c), L(r == c ? 1.0 : 0.0));
    if constexpr (op == Op::matrix_to_quat) {
      write_quat_lanes<L>(j, detail::matrix_to_quat<L>(M).q, out);
    } else if constexpr (op == Op::matrix_to_euler) {
      const auto e = detail::euler_from_matrix<L>(M, ax, zero_first, lock_tol);
      for (int k = 0; k < 3; ++k) out[k] = e.angles[k];
      lock = e.gimbal_lock;
    } else {
      const Vec3<L> r = detail::matrix_to_rotvec<L>(M).r;
      for (int k = 0; k < 3; ++k) out[k] = r[k];
    }
  } else if constexpr (op == Op::euler_to_matrix || op == Op::euler_to_quat) {
    Vec3<L> v;
    ok = read_angles_lanes<L>(a, v);
    for (int k = 0; k < 3; ++k) v[k] = O::select(ok, v[k], L(0));
    if constexpr (op == Op::euler_to_matrix) {
      const Mat3<L> R = detail::euler_to_matrix<L>(ax, v);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out[3 * r + c] = R(r, c);
    } else {
      write_quat_lanes<L>(j, detail::euler_to_quat<L>(ax, v), out);
    }
  } else if constexpr (op == Op::rotvec_to_quat || op == Op::rotvec_to_matrix) {
    Vec3<L> r;
    ok = read_rotvec_lanes<L>(a, r);
    for (int k = 0; k < 3; ++k) r[k] = O::select(ok, r[k], L(0));
    if constexpr (op == Op::rotvec_to_quat) {
      write_quat_lanes<L>(j, detail::rotvec_to_quat<L>(r), out);
    } else {
      const Mat3<L> R = detail::rotvec_to_matrix<L>(r);
      for (int rr = 0; rr < 3; ++rr)
        for (int c = 0; c < 3; ++c) out[3 * rr + c] = R(rr, c);
    }
  } else if constexpr (op == Op::mrp_to_quat) {
    // Any finite MRP is in the kernel's range (it scales and takes the shadow itself).
    Vec3<L> p(a[0], a[1], a[2]);
    ok = O::land(O::land(is_finite(a[0]), is_finite(a[1])), is_finite(a[2]));
    for (int k = 0; k < 3; ++k) p[k] = O::select(ok, p[k], L(0));
    write_quat_lanes<L>(j, detail::mrp_to_quat<L>(p).q, out);
  } else if constexpr (op == Op::uniform_to_quat) {
    ok = O::lnot(detail::no_lane<L>());  // three numbers in [0, 1): always in range
    write_quat_lanes<L>(j, detail::shoemake_quat<L>(Vec3<L>(a[0], a[1], a[2])), out);
  } else if constexpr (op == Op::multiply || op == Op::slerp) {
    Vec4<L> p, q;
    ok = O::land(read_quat_lanes<L>(j, a, p), read_quat_lanes<L>(j, b, q));
    for (int k = 0; k < 4; ++k) {
      p[k] = O::select(ok, p[k], L(k == 0 ? 1.0 : 0.0));
      q[k] = O::select(ok, q[k], L(k == 0 ? 1.0 : 0.0));
    }
    if constexpr (op == Op::multiply) {
      write_quat_lanes<L>(j, detail::unit_quat_mul<L>(p, q), out);
    } else {
      const auto flip = (p[0] * q[0] + p[1] * q[1]) + (p[2] * q[2] + p[3] * q[3]) < L(0);
      const auto s = detail::slerp<L>(p, q, L(j.t), flip);
      // t times the angle must stay in the kernels' range (the element path checks the rest).
      const L len2 = s.tangent[0] * s.tangent[0] + s.tangent[1] * s.tangent[1] + s.tangent[2] * s.tangent[2];
      ok = O::land(ok, len2 <= L(1024.0 * 1024.0));
      // ... and a result not unit to rounding takes the scalar API's safety net (quaternion.hpp).
      const L n2 = (s.q[0] * s.q[0] + s.q[1] * s.q[1]) + (s.q[2] * s.q[2] + s.q[3] * s.q[3]);
      ok = O::land(ok, O::abs(n2 - L(1)) <= L(4 * std::numeric_limits<double>::epsilon()));
      write_quat_lanes<L>(j, s.q, out);
    }
  } else if constexpr (op == Op::rotate) {
    Vec4<L> q;
    Vec3<L> v;
    ok = O::land(read_quat_lanes<L>(j, a, q), read_point_lanes<L>(b, v));
    for (int k = 0; k < 4; ++k) q[k] = O::select(ok, q[k], L(k == 0 ? 1.0 : 0.0));
    const Vec3<L> r = detail::quat_rotate<L>(q, v);
    for (int k = 0; k < 3; ++k) out[k] = r[k];
  }

  bool locked[W] = {};
  if constexpr (out_kind(op) == Kind::angles) mask_bools<L>(lock, locked);
  if (O::all(ok)) {  // the common case: every element cleared
    store_lanes<L, KO>(j.out + i * KO, m, out);
    if (j.status)
      for (int e = 0; e < m; ++e) j.status[i + e] = 0;
    if constexpr (out_kind(op) == Kind::angles)
      for (int e = 0; e < m; ++e) counts.gimbal_lock += locked[e];
    if (j.gimbal_lock)  // 0 for the operations without Euler outputs
      for (int e = 0; e < m; ++e) j.gimbal_lock[i + e] = locked[e];
    return;
  }
  // Elements the lane check did not clear: the element path, into a buffer first (it reads its
  // input again, which an in-place job's store below overwrites).
  bool cleared[W];
  mask_bools<L>(ok, cleared);
  std::uint8_t st[W] = {};
  double elem_out[W][KO];
  for (int e = 0; e < m; ++e)
    if (!cleared[e]) st[e] = static_cast<std::uint8_t>(run_element(j, i + e, elem_out[e], locked[e]));
  store_lanes<L, KO>(j.out + i * KO, m, out);
  for (int e = 0; e < m; ++e) {
    if (!cleared[e])
      for (int k = 0; k < KO; ++k) j.out[(i + e) * KO + k] = elem_out[e][k];
    if (j.status) j.status[i + e] = st[e];
    if (j.gimbal_lock) j.gimbal_lock[i + e] = locked[e];
    if (st[e] != 0) {
      ++counts.invalid;
      if (i + e < counts.first_invalid) counts.first_invalid = i + e;
    }
    counts.gimbal_lock += locked[e];
  }
}

/// The range's totals are kept in a local and written to `counts` once at the end: `counts` is
/// one thread's slot in an array shared by all of them (batch.cpp), and the lane loop's stores
/// to the status bytes may alias it, so counting into it directly would write that cache line
/// once per lane group (every Euler output counts its gimbal locks) and the threads would
/// contend for it.
template <typename L, Op op>
void run_op(const Job& j, std::size_t begin, std::size_t end, Counts& counts) {
  constexpr std::size_t W = static_cast<std::size_t>(lane_ops<L>::width);
  Counts local;
  for (std::size_t i = begin; i < end; i += W) run_lanes<L, op>(j, i, static_cast<int>(std::min(W, end - i)), local);
  counts.add(local);
}

/// Elements [begin, end) of `j` on lane type L.
template <typename L>
void run_range(const Job& j, std::size_t begin, std::size_t end, Counts& counts) {
  switch (j.op) {
    case Op::quat_to_matrix: return run_op<L, Op::quat_to_matrix>(j, begin, end, counts);
    case Op::matrix_to_quat: return run_op<L, Op::matrix_to_quat>(j, begin, end, counts);
    case Op::euler_to_matrix: return run_op<L, Op::euler_to_matrix>(j, begin, end, counts);
    case Op::euler_to_quat: return run_op<L, Op::euler_to_quat>(j, begin, end, counts);
    case Op::matrix_to_euler: return run_op<L, Op::matrix_to_euler>(j, begin, end, counts);
    case Op::quat_to_euler: return run_op<L, Op::quat_to_euler>(j, begin, end, counts);
    case Op::rotvec_to_quat: return run_op<L, Op::rotvec_to_quat>(j, begin, end, counts);
    case Op::quat_to_rotvec: return run_op<L, Op::quat_to_rotvec>(j, begin, end, counts);
    case Op::rotvec_to_matrix: return run_op<L, Op::rotvec_to_matrix>(j, begin, end, counts);
    case Op::matrix_to_rotvec: return run_op<L, Op::matrix_to_rotvec>(j, begin, end, counts);
    case Op::multiply: return run_op<L, Op::multiply>(j, begin, end, counts);
    case Op::rotate: return run_op<L, Op::rotate>(j, begin, end, counts);
    case Op::slerp: return run_op<L, Op::slerp>(j, begin, end, counts);
    case Op::quat_to_mrp: return run_op<L, Op::quat_to_mrp>(j, begin, end, counts);
    case Op::mrp_to_quat: return run_op<L, Op::mrp_to_quat>(j, begin, end, counts);
    case Op::quat_to_angle: return run_op<L, Op::quat_to_angle>(j, begin, end, counts);
    case Op::uniform_to_quat: return run_op<L, Op::uniform_to_quat>(j, begin, end, counts);
    case Op::normalize_quat: return run_op<L, Op::normalize_quat>(j, begin, end, counts);
    case Op::canonical_quat: return run_op<L, Op::canonical_quat>(j, begin, end, counts);
  }
}

}  // namespace rotkit::batch::engine
