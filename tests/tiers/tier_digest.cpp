// rotkit_tier_digest: every public batch operation (rotkit/batch.hpp) over the hard inputs of
// the accuracy report's families, on the tier this process runs (ROTKIT_SIMD caps it), reduced
// to three FNV-1a 64 hashes per operation: of the output bytes, of the statuses (and the
// Report), of the gimbal-lock flags. Run once per tier and compared by tests/tiers/compare.cmake.
//
//   rotkit_tier_digest                 the digest on standard output
//   rotkit_tier_digest --dump DIR      ... and every operation's inputs and outputs in DIR
//   rotkit_tier_digest --compare A B   the differences between two dumps: per operation the
//                                      number of differing output fields, statuses and flags,
//                                      and the first differing element (input and both
//                                      outputs in hex); exit 1 if anything differs
//
// Output: the first line is "tier <simd_level()>", every other line is the same on every tier
// that computes the same bits ("<operation> <class> n=<n> out=<hash> status=<hash>
// lock=<hash>"), so two runs are compared by diffing them without their first line (also
// across architectures: the inputs are generated with + − × ÷ and √ only, no libm function,
// so they are the same bits everywhere). <class> is "exact" for operations whose kernels call
// no sin/cos/atan2 (their outputs must be the same on every tier) and "trig" for the others.
// NaN outputs are hashed as one canonical NaN (refused elements are NaN; which NaN a machine
// produces is not part of the contract).
//
// Inputs (fixed seed): uniform rotations; near the gimbal lock of each sequence (middle angle
// 10^-k from it, k = 1 … 16, and at it, in radians and exactly ±90° / 0° / 180° in degrees);
// outer angles at the ±π / ±180° wrap and one ulp inside; angles near π (w = ±10^-k, 0,
// |r| = π ∓ 10^-k); tiny angles down to 1e-300 and subnormal; tied components; slerp pairs
// near, opposite and at the shorter-arc switch (q0·q1 = ±10^-k); non-unit, zero, NaN and Inf
// inputs, reflections and non-rotations (statuses). Each operation runs twice: on n elements,
// n a multiple of 8 (the widest lane), and on an odd count starting at element 1 (tails, and
// other neighbours in each lane group).
#include <algorithm>
#include <array>
#include <cinttypes>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "rotkit/batch.hpp"
#include "rotkit/rotkit.hpp"

namespace {

using rotkit::EulerSequence;
using rotkit::GimbalLockPolicy;
using rotkit::batch::Options;
using rotkit::batch::QuatOrder;
using rotkit::batch::Report;

constexpr double pi_hi = 3.141592653589793115997963468544185161590576171875;  // π rounded down
constexpr double pi_lo = 1.2246467991473532e-16;                              // π − pi_hi
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

// ---- a deterministic generator: splitmix64, + − × ÷ √ only ---------------------------------

/// splitmix64. Every draw is its own statement (or an element of a braced list, which C++
/// sequences): the order in which a function's arguments are evaluated is unspecified, and g++
/// evaluates them right to left on x86-64 and left to right on aarch64, which would give the
/// two machines different inputs.
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double u01() { return static_cast<double>(next() >> 11) * 0x1p-53; }  // [0, 1)
  double sym() { return 2 * u01() - 1; }                                 // [-1, 1)
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
};

double pow10(int k) {  // 10^k by repeated products/quotients (the same bits everywhere)
  double r = 1;
  for (int i = 0; i < (k < 0 ? -k : k); ++i) r = k < 0 ? r / 10 : r * 10;
  return r;
}

/// sin and cos of |x| <= ~50 by reduction to [−π/4, π/4] and Taylor series: not accurate to
/// the last bit, but the same bits on every machine (the inputs need that, not accuracy).
void det_sincos(double x, double& s, double& c) {
  const double k = std::floor(x * 0.63661977236758134 + 0.5);
  const double r = (x - k * (pi_hi / 2)) - k * (pi_lo / 2);
  const double r2 = r * r;
  double ps = 0, pc = 0;
  for (int n = 23; n >= 3; n -= 2) {  // sin: r − r³/3! + ...; cos: 1 − r²/2! + ...
    double f = 1;
    for (int m = 2; m <= n; ++m) f *= m;
    ps = (ps + ((n / 2) % 2 ? -1 : 1) / f) * r2;
  }
  for (int n = 22; n >= 2; n -= 2) {
    double f = 1;
    for (int m = 2; m <= n; ++m) f *= m;
    pc = (pc + ((n / 2) % 2 ? -1 : 1) / f) * r2;
  }
  const double sr = r + r * ps, cr = 1 + pc;
  const int q = static_cast<int>(static_cast<long long>(k) & 3);
  s = q == 0 ? sr : q == 1 ? cr : q == 2 ? -sr : -cr;
  c = q == 0 ? cr : q == 1 ? -sr : q == 2 ? -cr : sr;
}

using Q = std::array<double, 4>;  // w x y z

Q qmul(const Q& a, const Q& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}
Q qnormalized(const Q& q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  return {q[0] / n, q[1] / n, q[2] / n, q[3] / n};
}
Q axis_quat(int axis, double angle) {
  double s, c;
  det_sincos(angle / 2, s, c);
  Q q{c, 0, 0, 0};
  q[1 + axis] = s;
  return q;
}
/// The quaternion of Euler angles (radians) in `seq` (CONVENTIONS §2), deterministic.
Q euler_quat(const EulerSequence& seq, double a0, double a1, double a2) {
  const Q q0 = axis_quat(seq.axis(0), a0), q1 = axis_quat(seq.axis(1), a1), q2 = axis_quat(seq.axis(2), a2);
  return qnormalized(seq.is_intrinsic() ? qmul(qmul(q0, q1), q2) : qmul(qmul(q2, q1), q0));
}
Q random_quat(Rng& g) {
  while (true) {
    const Q q{g.sym(), g.sym(), g.sym(), g.sym()};
    const double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    if (n2 <= 1 && n2 > 1e-4) return qnormalized(q);
  }
}
std::array<double, 3> random_dir(Rng& g) {
  while (true) {
    const double x = g.sym(), y = g.sym(), z = g.sym(), n2 = x * x + y * y + z * z;
    if (n2 <= 1 && n2 > 1e-4) {
      const double n = std::sqrt(n2);
      return {x / n, y / n, z / n};
    }
  }
}
/// R(q) by the plain formula (a valid rotation to a few ulp; the same bits everywhere).
std::array<double, 9> quat_matrix(const Q& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
          2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
          2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
}

// ---- the input families ----------------------------------------------------------------------

/// Middle-angle values near and at the lock of `seq` (radians), and outer angles at the wrap.
std::vector<double> lock_middles(bool proper) {
  std::vector<double> v;
  for (int k = 1; k <= 16; ++k) {
    const double d = pow10(-k);
    if (proper) {
      for (double b : {d, pi_hi - d}) v.push_back(b);
    } else {
      for (double b : {pi_hi / 2 - d, -(pi_hi / 2 - d)}) v.push_back(b);
    }
  }
  if (proper) {
    for (double b : {0.0, pi_hi, 0x1p-52, pi_hi - 0x1p-51}) v.push_back(b);
  } else {
    for (double b : {pi_hi / 2, -pi_hi / 2, pi_hi / 2 - 0x1p-52, -pi_hi / 2 + 0x1p-52}) v.push_back(b);
  }
  return v;
}
std::vector<double> wrap_outers() {
  return {pi_hi, -pi_hi, std::nextafter(pi_hi, 0.0), std::nextafter(-pi_hi, 0.0), 0.0, -0.0, 1e-17, -1e-17,
          pi_hi / 2, -pi_hi / 2};
}

/// Euler angles (radians) for `seq`: random in the canonical ranges, the middle angle near
/// and at the lock with random and wrap outer angles, out-of-range and refused angles.
std::vector<double> euler_inputs(const EulerSequence& seq, Rng& g) {
  const bool proper = seq.axis(0) == seq.axis(2);
  std::vector<double> a;
  const auto add = [&](double x, double y, double z) { a.insert(a.end(), {x, y, z}); };
  for (int i = 0; i < 1200; ++i) {
    const double x = pi_hi * g.sym(), y = proper ? pi_hi * g.u01() : pi_hi / 2 * g.sym(), z = pi_hi * g.sym();
    add(x, y, z);
  }
  const std::vector<double> mids = lock_middles(proper), outs = wrap_outers();
  for (double b : mids)
    for (int r = 0; r < 8; ++r) {
      const double x = pi_hi * g.sym(), z = pi_hi * g.sym();
      add(x, b, z);
    }
  for (double b : mids)
    for (double o : outs) add(o, b, outs[static_cast<std::size_t>(g.below(static_cast<int>(outs.size())))]);
  for (double o : outs)
    for (int r = 0; r < 6; ++r) add(o, proper ? pi_hi * g.u01() : pi_hi / 2 * g.sym(), -o);
  for (double x : {4.0, -7.0, 100.0, -1e5, 1e8, 2e9, -3e12})
    add(x, x / 3, -x);  // out of range; 2e9 and beyond: the element path
  add(nan, 0, 0), add(0, inf, 0), add(0, 0, -inf);
  return a;
}
/// The same kinds of angles given in degrees, converted by rotkit::deg_to_rad (exact reduction
/// modulo 360°, 90° the correctly rounded π/2), as `rotkit batch --deg` reads them.
std::vector<double> euler_inputs_deg(const EulerSequence& seq, Rng& g) {
  const bool proper = seq.axis(0) == seq.axis(2);
  std::vector<double> d;
  const auto add = [&](double x, double y, double z) { d.insert(d.end(), {x, y, z}); };
  for (int i = 0; i < 1000; ++i) {
    const double x = 180 * g.sym(), y = proper ? 180 * g.u01() : 90 * g.sym(), z = 180 * g.sym();
    add(x, y, z);
  }
  std::vector<double> mids;
  for (int k = 1; k <= 14; ++k) {
    const double e = pow10(-k);
    if (proper) {
      mids.insert(mids.end(), {e, 180 - e});
    } else {
      mids.insert(mids.end(), {90 - e, -90 + e});
    }
  }
  if (proper) {
    mids.insert(mids.end(), {0.0, 180.0, 360.0, -180.0});
  } else {
    mids.insert(mids.end(), {90.0, -90.0, 270.0, -270.0, 450.0});
  }
  const std::vector<double> outs{180.0, -180.0, 540.0, -540.0, 180 - 1e-13, -180 + 1e-13, 0.0, -0.0, 90.0, 360.0};
  for (double b : mids)
    for (int r = 0; r < 6; ++r) {
      const double x = 180 * g.sym(), z = 180 * g.sym();
      add(x, b, z);
    }
  for (double b : mids)
    for (double o : outs) add(o, b, outs[static_cast<std::size_t>(g.below(static_cast<int>(outs.size())))]);
  for (double o : outs)
    for (int r = 0; r < 6; ++r) add(o, proper ? 180 * g.u01() : 90 * g.sym(), -o);
  for (double& x : d) x = rotkit::deg_to_rad(x);
  return d;
}

/// Quaternions (w x y z): uniform, tiny and subnormal angles, near π, tied components,
/// and for `seq` (if given) rotations near and at its lock and at the outer wraps.
std::vector<double> quat_inputs(Rng& g, const EulerSequence* seq, bool invalid = true) {
  std::vector<double> q;
  const auto add = [&](const Q& x) { q.insert(q.end(), x.begin(), x.end()); };
  for (int i = 0; i < 1500; ++i) add(random_quat(g));
  for (int k = 1; k <= 300; k += 3) {  // tiny angles: (±1, v) with |v| = 10^-k
    const auto n = random_dir(g);
    const double s = pow10(-k), w = g.below(2) ? 1.0 : -1.0;
    add({w, s * n[0], s * n[1], s * n[2]});
  }
  for (double t : {1e-310, 4e-320, 5e-324, 0x1p-1022, 1e-160, 1.5e-154})
    add({1, t, 0, 0}), add({1, 0, -t, t}), add({-1, t, t, t});
  for (int k = 1; k <= 16; ++k)  // near π: w = ±10^-k
    for (int r = 0; r < 3; ++r) {
      const auto n = random_dir(g);
      const double w = (r == 1 ? -1 : 1) * pow10(-k), s = std::sqrt(1 - w * w);
      add({w, s * n[0], s * n[1], s * n[2]});
    }
  for (int r = 0; r < 12; ++r) {  // exactly π, both signs
    const auto n = random_dir(g);
    add({0.0, n[0], n[1], n[2]});
  }
  for (int m = 0; m < 16; ++m)  // ties: all components ±½, pairs ±√½, axis quarter and half turns
    add({m & 1 ? -0.5 : 0.5, m & 2 ? -0.5 : 0.5, m & 4 ? -0.5 : 0.5, m & 8 ? -0.5 : 0.5});
  const double h = std::sqrt(0.5);
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      for (int s = 0; s < 4; ++s) {
        Q x{0, 0, 0, 0};
        x[static_cast<std::size_t>(i)] = s & 1 ? -h : h;
        x[static_cast<std::size_t>(j)] = s & 2 ? -h : h;
        add(x);
      }
  for (int i = 0; i < 4; ++i) {
    Q x{0, 0, 0, 0};
    x[static_cast<std::size_t>(i)] = 1;
    add(x);
    x[static_cast<std::size_t>(i)] = -1;
    add(x);
  }
  if (seq) {  // near and at the lock, outer angles at the wrap
    const bool proper = seq->axis(0) == seq->axis(2);
    const std::vector<double> outs = wrap_outers();
    for (double b : lock_middles(proper)) {
      for (int r = 0; r < 6; ++r) {
        const double x = pi_hi * g.sym(), z = pi_hi * g.sym();
        add(euler_quat(*seq, x, b, z));
      }
      for (double o : outs) add(euler_quat(*seq, o, b, outs[static_cast<std::size_t>(g.below(10))]));
    }
    for (double o : outs)
      for (int r = 0; r < 6; ++r) add(euler_quat(*seq, o, proper ? pi_hi * g.u01() : pi_hi / 2 * g.sym(), -o));
  }
  if (invalid) {
    add({nan, 0, 0, 0}), add({1, inf, 0, 0}), add({0, 0, 0, 0}), add({1.001, 0, 0, 0}), add({0.5, 0.5, 0.5, 0.4});
    add({1 + 1e-14, 0, 0, 0}), add({1 + 3e-14, 0, 0, 0});  // inside / outside unit_norm_tolerance (128 eps)
  }
  return q;
}

/// Quaternions far from unit norm (for the normalizing operations): scales 10^-150 … 10^150.
std::vector<double> nonunit_quat_inputs(Rng& g) {
  std::vector<double> q = quat_inputs(g, nullptr, false);
  for (std::size_t i = 0; i < q.size() / 4; ++i) {
    const int e = g.below(301) - 150;
    const double s = pow10(e) * (1 + g.u01());
    for (int k = 0; k < 4; ++k) q[4 * i + static_cast<std::size_t>(k)] *= s;
  }
  for (double x : {0.0, nan, inf, 1e-300, 1e300})
    q.insert(q.end(), {x, 0, 0, 0});
  return q;
}

std::vector<double> matrix_inputs(Rng& g, const EulerSequence* seq) {
  const std::vector<double> q = quat_inputs(g, seq, false);
  std::vector<double> m;
  for (std::size_t i = 0; i < q.size() / 4; ++i) {
    const auto R = quat_matrix({q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]});
    m.insert(m.end(), R.begin(), R.end());
  }
  for (int r = 0; r < 40; ++r) {  // valid, perturbed by 1e-15 … 1e-14 (the lane check's margin)
    auto R = quat_matrix(random_quat(g));
    for (double& x : R) x += 1e-14 * g.sym();
    m.insert(m.end(), R.begin(), R.end());
  }
  const std::vector<double> bad[] = {{1, 0, 0, 0, 1, 0, 0, 0, -1},
                                     {1, 0, 0, 0, 1, 0, 0, 0, 1.01},
                                     {nan, 0, 0, 0, 1, 0, 0, 0, 1},
                                     {0, 0, 0, 0, 0, 0, 0, 0, 0},
                                     {1, 0, 0, 0, 1, 0, 0, 0, 1 + 1e-13}};
  for (const auto& b : bad) m.insert(m.end(), b.begin(), b.end());
  return m;
}

std::vector<double> rotvec_inputs(Rng& g) {
  std::vector<double> r;
  const auto add = [&](const std::array<double, 3>& n, double len) {
    r.insert(r.end(), {len * n[0], len * n[1], len * n[2]});
  };
  for (int i = 0; i < 1500; ++i) {  // uniform in the ball: |r| ~ π·max of three uniforms (= π·cbrt(u), no libm)
    const std::array<double, 3> n = random_dir(g);
    const double u1 = g.u01(), u2 = g.u01(), u3 = g.u01();
    add(n, pi_hi * std::max(u1, std::max(u2, u3)));
  }
  for (int k = 1; k <= 15; ++k)
    for (int s = 0; s < 4; ++s) add(random_dir(g), s < 2 ? pi_hi - pow10(-k) : pi_hi + pow10(-k));
  for (int s = 0; s < 8; ++s) add(random_dir(g), pi_hi);
  for (int s = 0; s < 4; ++s) add({1, 0, 0}, s % 2 ? pi_hi : -pi_hi), add({0, 0, 1}, s % 2 ? pi_hi : -pi_hi);
  for (int k = 1; k <= 300; k += 2) add(random_dir(g), pow10(-k));
  for (double t : {1e-4, 0.99999999999999e-4, 1.00000000000001e-4, 1e-310, 5e-324, 1e-160})
    add(random_dir(g), t), add({0, 1, 0}, t);
  for (double len : {4.0, 7.5, 100.0, 1000.0, 1023.9, 2000.0, 1e20, 1e300}) add(random_dir(g), len);
  r.insert(r.end(), {0, 0, 0, -0.0, 0, 0, nan, 0, 0, 0, inf, 0});
  return r;
}

std::vector<double> point_inputs(Rng& g, std::size_t n) {
  std::vector<double> v;
  for (std::size_t i = 0; i + 6 < n; ++i) v.insert(v.end(), {10 * g.sym(), 10 * g.sym(), 10 * g.sym()});
  v.insert(v.end(), {1e100, -1e100, 3, 1e200, 0, 0, 0, 0, 0, 1e-310, 1e-300, -1e-320, nan, 0, 0, 0, 0, inf});
  v.resize(3 * n, 1.0);
  return v;
}

std::vector<double> mrp_inputs(Rng& g) {
  std::vector<double> p;
  for (int i = 0; i < 1500; ++i) {
    const auto n = random_dir(g);
    const double len = 2 * g.u01();
    p.insert(p.end(), {len * n[0], len * n[1], len * n[2]});
  }
  for (int k = -300; k <= 300; k += 7) {
    const auto n = random_dir(g);
    const double len = pow10(k);
    p.insert(p.end(), {len * n[0], len * n[1], len * n[2]});
  }
  p.insert(p.end(), {1, 0, 0, 0, -1, 0, 0, 0, 0, 1e308, 1e308, 0, 1e-310, 0, 0, nan, 0, 0, inf, 0, 0});
  return p;
}

/// Slerp pairs: random, q1 = q0 turned by 10^-k, q1 ≈ −q0, q0·q1 = ±10^-k and 0 (the
/// shorter-arc switch), random signs.
void slerp_inputs(Rng& g, std::vector<double>& a, std::vector<double>& b) {
  const auto add = [&](const Q& x, const Q& y) {
    a.insert(a.end(), x.begin(), x.end());
    b.insert(b.end(), y.begin(), y.end());
  };
  for (int i = 0; i < 1200; ++i) {
    const Q x = random_quat(g);
    const Q y = random_quat(g);
    add(x, y);
  }
  for (int k = 1; k <= 16; ++k)
    for (int r = 0; r < 6; ++r) {
      const Q x = random_quat(g);
      const auto n = random_dir(g);
      const double s = pow10(-k);
      Q y = qnormalized(qmul(x, Q{1, s * n[0], s * n[1], s * n[2]}));
      if (r % 2) y = {-y[0], -y[1], -y[2], -y[3]};
      add(x, y);
      const Q p{-x[1], x[0], -x[3], x[2]};  // exactly orthogonal to x
      const double e = (r % 3 == 0 ? -1 : 1) * pow10(-k);
      add(x, qnormalized({p[0] + e * x[0], p[1] + e * x[1], p[2] + e * x[2], p[3] + e * x[3]}));
    }
  for (int r = 0; r < 8; ++r) {
    const Q x = random_quat(g);
    add(x, {-x[0], -x[1], -x[2], -x[3]});
    add(x, x);
    add(x, {-x[1], x[0], -x[3], x[2]});
  }
  add({nan, 0, 0, 0}, {1, 0, 0, 0});
  add({1, 0, 0, 0}, {0, 0, 0, 0});
}

// ---- running and hashing -----------------------------------------------------------------------

struct Fnv {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 0x100000001b3ull;
  }
  void value(double x) {
    if (std::isnan(x)) x = nan;  // one canonical NaN
    bytes(&x, sizeof x);
  }
};

using RunFn = std::function<Report(const double* a, const double* b, double* out, std::size_t n, const Options& o)>;

struct Variant {
  std::string name;
  bool exact;  // no sin/cos/atan2 in the kernels: the same bits on every tier
  int wa, wb, wo;
  std::vector<double> a, b;
  RunFn run;
  bool deg_out = false;  // outputs converted by rad_to_deg (as `rotkit batch --deg` prints them)
};

struct Outcome {
  std::vector<double> out;
  std::vector<std::uint8_t> status, lock;
  Report rep;
};

Outcome run_variant(const Variant& v, std::size_t first, std::size_t n) {
  Outcome r;
  r.out.assign(n * static_cast<std::size_t>(v.wo), -1.0);
  r.status.assign(n, 0xff);
  r.lock.assign(n, 0xff);
  Options o;
  o.status = r.status.data();
  o.gimbal_lock = r.lock.data();
  r.rep = v.run(v.a.data() + first * static_cast<std::size_t>(v.wa),
                v.wb ? v.b.data() + first * static_cast<std::size_t>(v.wb) : nullptr, r.out.data(), n, o);
  if (v.deg_out)
    for (double& x : r.out) x = rotkit::rad_to_deg(x);
  return r;
}

bool write_dump(const std::string& path, const Variant& v, std::size_t first, std::size_t n, const Outcome& r) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  const std::uint64_t hdr[5] = {0x3144544b524f52ull /* "ROTKTD1" */, n, static_cast<std::uint64_t>(v.wa),
                                static_cast<std::uint64_t>(v.wb), static_cast<std::uint64_t>(v.wo)};
  bool ok = std::fwrite(hdr, sizeof hdr, 1, f) == 1;
  ok = ok && std::fwrite(v.a.data() + first * static_cast<std::size_t>(v.wa), sizeof(double),
                         n * static_cast<std::size_t>(v.wa), f) == n * static_cast<std::size_t>(v.wa);
  if (v.wb)
    ok = ok && std::fwrite(v.b.data() + first * static_cast<std::size_t>(v.wb), sizeof(double),
                           n * static_cast<std::size_t>(v.wb), f) == n * static_cast<std::size_t>(v.wb);
  ok = ok && std::fwrite(r.out.data(), sizeof(double), r.out.size(), f) == r.out.size();
  ok = ok && std::fwrite(r.status.data(), 1, n, f) == n && std::fwrite(r.lock.data(), 1, n, f) == n;
  return std::fclose(f) == 0 && ok;
}

const char* policy_name(GimbalLockPolicy p) { return p == GimbalLockPolicy::zero_first ? "zero_first" : "zero_third"; }

std::vector<Variant> variants() {
  std::vector<Variant> vs;
  const auto add = [&](std::string name, bool exact, int wa, int wb, int wo, std::vector<double> a,
                       std::vector<double> b, RunFn f, bool deg_out = false) {
    vs.push_back({std::move(name), exact, wa, wb, wo, std::move(a), std::move(b), std::move(f), deg_out});
  };
  Rng g{20270101};
  const std::vector<double> q = quat_inputs(g, nullptr), qn = nonunit_quat_inputs(g), m = matrix_inputs(g, nullptr),
                            rv = rotvec_inputs(g), mrp = mrp_inputs(g);
  for (QuatOrder order : {QuatOrder::wxyz, QuatOrder::xyzw}) {
    const std::string o = order == QuatOrder::wxyz ? "wxyz" : "xyzw";
    add("quat_to_matrix/" + o, true, 4, 0, 9, q, {},
        [order](const double* a, const double*, double* out, std::size_t n, const Options& op) {
          return rotkit::batch::quat_to_matrix(a, order, out, n, op);
        });
    add("matrix_to_quat/" + o, true, 9, 0, 4, m, {},
        [order](const double* a, const double*, double* out, std::size_t n, const Options& op) {
          return rotkit::batch::matrix_to_quat(a, out, order, n, op);
        });
  }
  add("quat_to_matrix/wxyz/normalize", true, 4, 0, 9, qn, {},
      [](const double* a, const double*, double* out, std::size_t n, const Options& op) {
        Options o = op;
        o.normalize = true;
        return rotkit::batch::quat_to_matrix(a, QuatOrder::wxyz, out, n, o);
      });
  add("normalize_quat/wxyz", true, 4, 0, 4, qn, {},
      [](const double* a, const double*, double* out, std::size_t n, const Options& op) {
        return rotkit::batch::normalize_quat(a, QuatOrder::wxyz, out, n, op);
      });
  // canonical_quat: the quaternion inputs (their ties at w = 0 included) and signed zeros in
  // every position of a w = 0 tie.
  std::vector<double> qc = q;
  for (int m = 0; m < 16; ++m) {
    const double z0 = m & 1 ? -0.0 : 0.0, z1 = m & 2 ? -0.0 : 0.0, s = m & 4 ? -1.0 : 1.0;
    qc.insert(qc.end(), {z0, z1, s * 0.6, m & 8 ? -0.8 : 0.8});
    qc.insert(qc.end(), {z0, z1, z0, s});
  }
  for (QuatOrder order : {QuatOrder::wxyz, QuatOrder::xyzw})
    add(std::string("canonical_quat/") + (order == QuatOrder::wxyz ? "wxyz" : "xyzw"), true, 4, 0, 4, qc, {},
        [order](const double* a, const double*, double* out, std::size_t n, const Options& op) {
          return rotkit::batch::canonical_quat(a, order, out, n, op);
        });
  add("canonical_quat/wxyz/normalize", true, 4, 0, 4, qn, {},
      [](const double* a, const double*, double* out, std::size_t n, const Options& op) {
        Options o = op;
        o.normalize = true;
        return rotkit::batch::canonical_quat(a, QuatOrder::wxyz, out, n, o);
      });

  for (const EulerSequence& seq : EulerSequence::all()) {
    const std::string s = seq.to_string();
    const std::vector<double> er = euler_inputs(seq, g), ed = euler_inputs_deg(seq, g);
    for (int deg = 0; deg < 2; ++deg) {
      const std::string u = deg ? "/deg" : "/rad";
      add("euler_to_matrix/" + s + u, false, 3, 0, 9, deg ? ed : er, {},
          [seq](const double* a, const double*, double* out, std::size_t n, const Options& op) {
            return rotkit::batch::euler_to_matrix(seq, a, out, n, op);
          });
      add("euler_to_quat/" + s + u, false, 3, 0, 4, deg ? ed : er, {},
          [seq](const double* a, const double*, double* out, std::size_t n, const Options& op) {
            return rotkit::batch::euler_to_quat(seq, a, out, QuatOrder::wxyz, n, op);
          });
    }
    const std::vector<double> qs = quat_inputs(g, &seq), ms = matrix_inputs(g, &seq);
    for (GimbalLockPolicy p : {GimbalLockPolicy::zero_first, GimbalLockPolicy::zero_third}) {
      for (int deg = 0; deg < 2; ++deg) {
        const std::string tail = std::string("/") + policy_name(p) + (deg ? "/deg" : "/rad");
        add("quat_to_euler/" + s + tail, true, 4, 0, 3, qs, {},
            [seq, p](const double* a, const double*, double* out, std::size_t n, const Options& op) {
              Options o = op;
              o.policy = p;
              return rotkit::batch::quat_to_euler(a, QuatOrder::wxyz, seq, out, n, o);
            },
            deg == 1);
        add("matrix_to_euler/" + s + tail, true, 9, 0, 3, ms, {},
            [seq, p](const double* a, const double*, double* out, std::size_t n, const Options& op) {
              Options o = op;
              o.policy = p;
              return rotkit::batch::matrix_to_euler(a, seq, out, n, o);
            },
            deg == 1);
      }
    }
  }

  add("rotvec_to_quat/wxyz", false, 3, 0, 4, rv, {},
      [](const double* a, const double*, double* out, std::size_t n, const Options& op) {
        return rotkit::batch::rotvec_to_quat(a, out, QuatOrder::wxyz, n, op);
      });
  add("rotvec_to_matrix", false, 3, 0, 9, rv, {},
      [](const double* a, const double*, double* out, std::size_t n, const Options& op) {
        return rotkit::batch::rotvec_to_matrix(a, out, n, op);
      });
  add("quat_to_rotvec/wxyz", false, 4, 0, 3, q, {},
      [](const double* a, const double*, double* out, std::size_t n, const Options& op) {
        return rotkit::batch::quat_to_rotvec(a, QuatOrder::wxyz, out, n, op);
      });
  add("quat_to_rotvec/wxyz/normalize", false, 4, 0, 3, qn, {},
      [](const double* a, const double*, double* out, std::size_t n, const Options& op) {
        Options o = op;
        o.normalize = true;
        return rotkit::batch::quat_to_rotvec(a, QuatOrder::wxyz, out, n, o);
      });
  add("matrix_to_rotvec", false, 9, 0, 3, m, {},
      [](const double* a, const double*, double* out, std::size_t n, const Options& op) {
        return rotkit::batch::matrix_to_rotvec(a, out, n, op);
      });
  add("quat_to_angle/wxyz", false, 4, 0, 1, q, {},
      [](const double* a, const double*, double* out, std::size_t n, const Options& op) {
        return rotkit::batch::quat_to_angle(a, QuatOrder::wxyz, out, n, op);
      });
  add("quat_to_mrp/wxyz", true, 4, 0, 3, q, {},
      [](const double* a, const double*, double* out, std::size_t n, const Options& op) {
        return rotkit::batch::quat_to_mrp(a, QuatOrder::wxyz, out, n, op);
      });
  add("mrp_to_quat/wxyz", true, 3, 0, 4, mrp, {},
      [](const double* a, const double*, double* out, std::size_t n, const Options& op) {
        return rotkit::batch::mrp_to_quat(a, out, QuatOrder::wxyz, n, op);
      });
  {
    Rng h{20270102};
    const std::vector<double> q2 = quat_inputs(h, nullptr);
    add("multiply/wxyz", true, 4, 4, 4, q, std::vector<double>(q2.begin(), q2.begin() + static_cast<std::ptrdiff_t>(q.size())),
        [](const double* a, const double* b, double* out, std::size_t n, const Options& op) {
          return rotkit::batch::multiply(a, b, QuatOrder::wxyz, out, n, op);
        });
    add("rotate/wxyz", true, 4, 3, 3, q, point_inputs(h, q.size() / 4),
        [](const double* a, const double* b, double* out, std::size_t n, const Options& op) {
          return rotkit::batch::rotate(a, QuatOrder::wxyz, b, out, n, op);
        });
    std::vector<double> s0, s1;
    slerp_inputs(h, s0, s1);
    for (double t : {0.0, 0.3, 0.5, 1.0, -0.75, 3e6}) {
      char name[64];
      std::snprintf(name, sizeof name, "slerp/wxyz/t=%g", t);
      add(name, false, 4, 4, 4, s0, s1,
          [t](const double* a, const double* b, double* out, std::size_t n, const Options& op) {
            return rotkit::batch::slerp(a, b, QuatOrder::wxyz, t, out, n, op);
          });
    }
    // slerp at per-element times: q1 and t_i side by side in the second input (5 values), the
    // times cycling through the constant-t cases and NaN, Inf, 1e300.
    std::vector<double> s1t;
    const double ts[] = {0.0, 0.3, 0.5, 1.0, -0.75, 3e6, nan, inf, 1e300};
    for (std::size_t i = 0; i < s0.size() / 4; ++i) {
      s1t.insert(s1t.end(), s1.begin() + static_cast<std::ptrdiff_t>(4 * i), s1.begin() + static_cast<std::ptrdiff_t>(4 * i + 4));
      s1t.push_back(ts[i % (sizeof ts / sizeof ts[0])]);
    }
    add("slerp/wxyz/per-element-t", false, 4, 5, 4, s0, s1t,
        [](const double* a, const double* b, double* out, std::size_t n, const Options& op) {
          std::vector<double> q1(4 * n), t(n);
          for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t k = 0; k < 4; ++k) q1[4 * i + k] = b[5 * i + k];
            t[i] = b[5 * i + 4];
          }
          return rotkit::batch::slerp(a, q1.data(), QuatOrder::wxyz, t.data(), out, n, op);
        });
  }
  add("random_quaternions/wxyz", false, 0, 0, 4, {}, {},
      [](const double*, const double*, double* out, std::size_t n, const Options& op) {
        rotkit::UniformRotationSampler sampler(20270103);
        for (std::size_t i = 0; i < n; ++i) op.status[i] = 0, op.gimbal_lock[i] = 0;
        rotkit::batch::random_quaternions(sampler, out, QuatOrder::wxyz, n, op);
        return Report{};
      });
  return vs;
}

std::size_t count_of(const Variant& v) {
  return v.wa ? v.a.size() / static_cast<std::size_t>(v.wa) : 4096;
}

int digest(const char* dump_dir) {
  std::printf("tier %s\n", rotkit::batch::simd_level());
  for (const Variant& v : variants()) {
    const std::size_t total = count_of(v);
    const std::size_t n8 = total / 8 * 8, odd = (total - 1) % 2 ? total - 1 : total - 2;
    for (int run = 0; run < 2; ++run) {
      const std::size_t first = run == 0 ? 0 : 1, n = run == 0 ? n8 : odd;
      const Outcome r = run_variant(v, first, n);
      Fnv ho, hs, hl;
      for (double x : r.out) ho.value(x);
      hs.bytes(r.status.data(), n);
      const std::uint64_t rep[3] = {r.rep.invalid, r.rep.gimbal_lock, r.rep.first_invalid};
      hs.bytes(rep, sizeof rep);
      hl.bytes(r.lock.data(), n);
      const std::string name = v.name + (run ? "/tail" : "");
      std::printf("%s %s n=%zu out=%016" PRIx64 " status=%016" PRIx64 " lock=%016" PRIx64 "\n", name.c_str(),
                  v.exact ? "exact" : "trig", n, ho.h, hs.h, hl.h);
      if (dump_dir) {
        std::string file = name;
        for (char& c : file)
          if (c == '/') c = '.';
        if (!write_dump(std::string(dump_dir) + "/" + file + ".bin", v, first, n, r)) {
          std::fprintf(stderr, "rotkit_tier_digest: cannot write %s/%s.bin\n", dump_dir, file.c_str());
          return 2;
        }
      }
    }
  }
  return 0;
}

// ---- --compare -------------------------------------------------------------------------------

struct Dump {
  std::uint64_t n = 0, wa = 0, wb = 0, wo = 0;
  std::vector<double> a, b, out;
  std::vector<std::uint8_t> status, lock;
};

bool read_dump(const std::string& path, Dump& d) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  std::uint64_t hdr[5];
  bool ok = std::fread(hdr, sizeof hdr, 1, f) == 1 && hdr[0] == 0x3144544b524f52ull;
  if (ok) {
    d.n = hdr[1], d.wa = hdr[2], d.wb = hdr[3], d.wo = hdr[4];
    d.a.resize(d.n * d.wa), d.b.resize(d.n * d.wb), d.out.resize(d.n * d.wo), d.status.resize(d.n), d.lock.resize(d.n);
    ok = std::fread(d.a.data(), sizeof(double), d.a.size(), f) == d.a.size() &&
         std::fread(d.b.data(), sizeof(double), d.b.size(), f) == d.b.size() &&
         std::fread(d.out.data(), sizeof(double), d.out.size(), f) == d.out.size() &&
         std::fread(d.status.data(), 1, d.n, f) == d.n && std::fread(d.lock.data(), 1, d.n, f) == d.n;
  }
  std::fclose(f);
  return ok;
}

bool same_bits(double x, double y) {
  if (std::isnan(x) && std::isnan(y)) return true;
  return std::memcmp(&x, &y, sizeof x) == 0;
}

void print_values(const char* label, const double* p, std::uint64_t k) {
  std::printf("    %s", label);
  for (std::uint64_t j = 0; j < k; ++j) std::printf(" %a", p[j]);
  std::printf("\n");
}

int compare(const char* dir_a, const char* dir_b) {
  int differing_ops = 0;
  std::size_t total_fields = 0, total_status = 0, total_lock = 0;
  for (const Variant& v : variants()) {
    for (int run = 0; run < 2; ++run) {
      std::string file = v.name + (run ? "/tail" : "");
      for (char& c : file)
        if (c == '/') c = '.';
      Dump A, B;
      if (!read_dump(std::string(dir_a) + "/" + file + ".bin", A) ||
          !read_dump(std::string(dir_b) + "/" + file + ".bin", B)) {
        std::printf("%s: missing or unreadable in one of the dumps\n", file.c_str());
        ++differing_ops;
        continue;
      }
      const auto same = [](const std::vector<double>& x, const std::vector<double>& y) {
        return x.size() == y.size() && (x.empty() || std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0);
      };
      if (A.n != B.n || A.wo != B.wo || !same(A.a, B.a) || !same(A.b, B.b)) {
        std::printf("%s: the inputs differ (not the same generator)\n", file.c_str());
        ++differing_ops;
        continue;
      }
      std::size_t fields = 0, status = 0, lock = 0, first = SIZE_MAX, flips = 0;
      for (std::uint64_t i = 0; i < A.n; ++i) {
        bool d = false;
        for (std::uint64_t k = 0; k < A.wo; ++k)
          if (!same_bits(A.out[i * A.wo + k], B.out[i * A.wo + k])) {
            ++fields, d = true;
            // A sign flip of an angle at the ±π / ±180° wrap (a value beyond 3 rad / 179°).
            const double x = A.out[i * A.wo + k], y = B.out[i * A.wo + k];
            if (x * y < 0 && std::fabs(x) > 3 && std::fabs(y) > 3) ++flips;
          }
        if (A.status[i] != B.status[i]) ++status, d = true;
        if (A.lock[i] != B.lock[i]) ++lock, d = true;
        if (d && first == SIZE_MAX) first = i;
      }
      if (first == SIZE_MAX) continue;
      ++differing_ops;
      total_fields += fields, total_status += status, total_lock += lock;
      std::printf("%s: %zu of %" PRIu64 " output fields differ (%zu sign flips at the wrap), %zu statuses, %zu lock flags\n",
                  file.c_str(), fields, A.n * A.wo, flips, status, lock);
      std::printf("  first at element %zu:\n", first);
      print_values("input a:", &A.a[first * A.wa], A.wa);
      if (A.wb) print_values("input b:", &A.b[first * A.wb], A.wb);
      print_values("out A:  ", &A.out[first * A.wo], A.wo);
      print_values("out B:  ", &B.out[first * A.wo], A.wo);
      std::printf("    status A %d B %d, lock A %d B %d\n", A.status[first], B.status[first], A.lock[first], B.lock[first]);
    }
  }
  std::printf("%d operations differ: %zu output fields, %zu statuses, %zu lock flags\n", differing_ops, total_fields,
              total_status, total_lock);
  return differing_ops ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--compare") == 0) return compare(argv[2], argv[3]);
  if (argc == 3 && std::strcmp(argv[1], "--dump") == 0) return digest(argv[2]);
  if (argc == 1) return digest(nullptr);
  std::fprintf(stderr, "usage: rotkit_tier_digest [--dump DIR | --compare DIR_A DIR_B]\n");
  return 2;
}
