// rotkit batch engine: the range loop on a lane type L — the generic part of every operation
// with a lane kernel, written once: transpose W elements to lanes, run the operation's lane
// function (descriptors.hpp: its lane check and its kernel), transpose back, and send every
// element the lanes did not clear down the element path (element.cpp). Included by one
// translation unit per instruction set (tier_*.cpp), each compiled with its own -m flags.
#pragma once

#include <cstddef>
#include <cstdint>

#include "descriptors.hpp"
#include "engine.hpp"
#include "lanes.hpp"
#include "ops.hpp"
#include "rotkit/detail/kernels/inline.hpp"
#include "transpose.hpp"

namespace rotkit::batch::engine {

/// A group of m elements at i that the lane function did not all clear (`ok` false in some
/// lane; the lanes' results in `out`): the element path for those, into a buffer first (it
/// reads its input again, which an in-place job's store below overwrites), then the group's
/// outputs, statuses and counts. (Inlined: out of line, it takes the lanes' results by address,
/// and the product then ran up to a fifth slower on AVX-512.)
template <typename L, typename D>
ROTKIT_KERNEL_INLINE void run_uncleared(const Job& j, std::size_t i, int m, const Mask<L>& ok,
                                        bool (&locked)[lane_ops<L>::width], const L (&out)[width_of(D::out)],
                                        Counts& counts) {
  constexpr int W = lane_ops<L>::width, KO = width_of(D::out);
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

/// The lane path of the m <= W elements starting at i, for the operation D: a whole group
/// (Full: m == W, the `m` argument unused) or a range's tail (m < W). Elements its lane
/// function did not clear go down the element path (run_uncleared).
///
/// A whole group is its own instantiation so that its loads are the register transposes alone:
/// with the tail's buffered loads in the same function, the compiler merges the two into the
/// lane arrays in memory, and every lane check then waits for a store and its reload of the
/// inputs before it can start.
template <typename L, typename D, bool Full>
void run_lanes(const Job& j, std::size_t i, int m_tail, Counts& counts) {
  using O = lane_ops<L>;
  using mask = typename O::mask;
  constexpr int W = O::width;
  const int m = Full ? W : m_tail;
  constexpr int KA = width_of(D::in0), KB = width_of(D::in1), KC = width_of(D::in2), KO = width_of(D::out);
  L a[KA], b[KB > 0 ? KB : 1], c[KC > 0 ? KC : 1], out[KO];
  static constexpr auto pad_a = pad_of<KA>(D::in0);
  load_lanes<L, KA>(j.a + i * KA, m, pad_a, a);
  if constexpr (KB > 0) {
    static constexpr auto pad_b = pad_of<KB>(D::in1);
    load_lanes<L, KB>(j.b + i * KB, m, pad_b, b);
  }
  if constexpr (KC > 0) {
    static constexpr auto pad_c = pad_of<KC>(D::in2);
    load_lanes<L, KC>(j.c + i * KC, m, pad_c, c);
  }
  mask lock(false);
  const mask ok = D::template lanes<L>(j, a, b, c, out, lock);

  constexpr bool euler_out = D::out == Kind::angles;  // the outputs that count gimbal locks
  bool locked[W] = {};
  if constexpr (euler_out) mask_bools<L>(lock, locked);
  if (O::all(ok)) {  // the common case: every element cleared
    store_lanes<L, KO>(j.out + i * KO, m, out);
    if (j.status)
      for (int e = 0; e < m; ++e) j.status[i + e] = 0;
    if constexpr (euler_out)
      for (int e = 0; e < m; ++e) counts.gimbal_lock += locked[e];
    if (j.gimbal_lock)  // 0 for the operations without Euler outputs
      for (int e = 0; e < m; ++e) j.gimbal_lock[i + e] = locked[e];
    return;
  }
  run_uncleared<L, D>(j, i, m, ok, locked, out, counts);
}

/// The range's totals are kept in a local and written to `counts` once at the end: `counts` is
/// one thread's slot in an array shared by all of them (batch.cpp), and the lane loop's stores
/// to the status bytes may alias it, so counting into it directly would write that cache line
/// once per lane group (every Euler output counts its gimbal locks) and the threads would
/// contend for it.
template <typename L, typename D>
void run_op(const Job& j, std::size_t begin, std::size_t end, Counts& counts) {
  constexpr std::size_t W = static_cast<std::size_t>(lane_ops<L>::width);
  Counts local;
  std::size_t i = begin;
  for (; i < end && end - i >= W; i += W) run_lanes<L, D, true>(j, i, 0, local);
  if constexpr (W > 1) {
    if (i < end) run_lanes<L, D, false>(j, i, static_cast<int>(end - i), local);
  }
  counts.add(local);
}

/// Elements [begin, end) of `j` on lane type L: the operation's run_op, one case per entry of
/// the list (ops.hpp).
template <typename L>
void run_range(const Job& j, std::size_t begin, std::size_t end, Counts& counts) {
  switch (j.op) {
#define ROTKIT_BATCH_OP_RUN(name) \
  case Op::name: return run_op<L, ops::name>(j, begin, end, counts);
    ROTKIT_BATCH_OPS(ROTKIT_BATCH_OP_RUN)
#undef ROTKIT_BATCH_OP_RUN
  }
}

}  // namespace rotkit::batch::engine
