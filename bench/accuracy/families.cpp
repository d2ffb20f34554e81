// rotkit_accuracy: the families (families.hpp): inputs, exact references, metrics, errors.
#include "families.hpp"

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace rotkit_accuracy {
namespace {

constexpr double kEps = 2.220446049250313e-16;

// ------------------------------------------------------------------------ random numbers
// splitmix64: fixed, portable, and independent of the standard library's distributions.
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uni() { return static_cast<double>(next() >> 11) * 0x1p-53; }  // [0, 1)
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
  double sign() { return (next() & 1) ? 1.0 : -1.0; }
  double gauss() {
    const double u = 1 - uni(), v = uni();
    return std::sqrt(-2 * std::log(u)) * std::cos(2 * M_PI * v);
  }
};

Q4 rand_quat(Rng& g) {  // uniform over SO(3) (Shoemake)
  const quad u1 = g.uni(), u2 = g.uni(), u3 = g.uni();
  const quad a = sqrtq(1 - u1), b = sqrtq(u1), t2 = 2 * qpi() * u2, t3 = 2 * qpi() * u3;
  return Q4{a * sinq(t2), a * cosq(t2), b * sinq(t3), b * cosq(t3)};
}
Q3 rand_dir(Rng& g) {
  const quad z = 2 * quad(g.uni()) - 1, p = 2 * qpi() * g.uni(), s = sqrtq(1 - z * z);
  return Q3{s * cosq(p), s * sinq(p), z};
}
Q4 quat_axis_angle(const Q3& n, quad th) {
  const quad s = sinq(th / 2);
  return Q4{cosq(th / 2), s * n[0], s * n[1], s * n[2]};
}
Q3 scale(const Q3& v, quad k) { return Q3{v[0] * k, v[1] * k, v[2] * k}; }
quad pow10q(int k) { return powq(10, k); }
double ulps(double x, int j) {  // x moved by j units in the last place
  for (; j > 0; --j) x = std::nextafter(x, HUGE_VAL);
  for (; j < 0; ++j) x = std::nextafter(x, -HUGE_VAL);
  return x;
}

// ------------------------------------------------------------------------------ families
constexpr double kNoTarget = -1;

void push(Family& f, const double* v, int conv = 0) {
  Sample s{};
  for (int i = 0; i < in_size(f.op); ++i) s[static_cast<size_t>(i)] = v[i];
  f.in.push_back(s);
  f.conv.push_back(conv);
}
void push_q(Family& f, const Q4& q, int conv = 0) {
  const double v[4] = {double(q[0]), double(q[1]), double(q[2]), double(q[3])};
  push(f, v, conv);
}
void push_m(Family& f, const QM& R, int conv = 0) {
  double v[9];
  for (int i = 0; i < 9; ++i) v[i] = double(R[static_cast<size_t>(i)]);
  push(f, v, conv);
}
void push_v(Family& f, const Q3& r) {
  const double v[3] = {double(r[0]), double(r[1]), double(r[2])};
  push(f, v);
}

// Quaternions near 0 and π: θ = 10^-k (k = 1…16), θ = π − 10^-k (k = 4…15), exactly π (w = 0).
Q4 quat_near_0_pi(Rng& g, size_t s) {
  const Q3 n = rand_dir(g);
  Q4 q;
  switch (s % 3) {
    case 0: q = quat_axis_angle(n, pow10q(-1 - static_cast<int>((s / 3) % 16))); break;
    case 1: q = quat_axis_angle(n, qpi() - pow10q(-4 - static_cast<int>((s / 3) % 12))); break;
    default: q = Q4{0, n[0], n[1], n[2]}; break;
  }
  if (g.next() & 1)
    for (auto& c : q) c = -c;
  return q;
}

// Quaternions with tied components (exact in double): the ties of Shepperd's branch choice
// (|w| = |x| makes tr R = r00, |x| = |y| makes r00 = r11, ...), triple ties, and the exact
// special rotations (quarter and half turns, the 120° turns about the cube diagonals).
Q4 quat_tied(Rng& g, size_t s) {
  Q4 q{0, 0, 0, 0};
  const int kind = static_cast<int>(s % 8);
  if (kind < 6) {
    static const int pairs[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    const int a = pairs[kind][0], b = pairs[kind][1];
    const double v = 0.05 + 0.65 * g.uni();
    q[static_cast<size_t>(a)] = g.sign() * v;
    q[static_cast<size_t>(b)] = g.sign() * v;
    const quad rest = sqrtq(1 - 2 * quad(v) * quad(v)), p = 2 * qpi() * g.uni();
    int o[2], n = 0;
    for (int i = 0; i < 4; ++i)
      if (i != a && i != b) o[n++] = i;
    q[static_cast<size_t>(o[0])] = double(rest * cosq(p));
    q[static_cast<size_t>(o[1])] = double(rest * sinq(p));
  } else if (kind == 6) {
    const int skip = g.below(4);
    const double v = 0.05 + 0.52 * g.uni();
    for (int i = 0; i < 4; ++i) q[static_cast<size_t>(i)] = g.sign() * v;
    q[static_cast<size_t>(skip)] = g.sign() * double(sqrtq(1 - 3 * quad(v) * quad(v)));
  } else {
    const int pick = g.below(3);
    if (pick == 0) {
      for (auto& c : q) c = g.sign() * 0.5;
    } else if (pick == 1) {
      const double h = 0.70710678118654752440;  // not exactly unit: the reference normalizes
      const int a = g.below(4);
      int b = g.below(3);
      if (b >= a) ++b;
      q[static_cast<size_t>(a)] = g.sign() * h;
      q[static_cast<size_t>(b)] = g.sign() * h;
    } else {
      q[static_cast<size_t>(g.below(4))] = g.sign();
    }
  }
  return q;
}

// Euler angles, exact in quad: uniform in the canonical ranges, near the lock (d = 10^-k,
// k = 1…16, and d = 0), or at a branch threshold of rotkit's extraction (± a few ulp).
Q3 euler_uniform(Rng& g, const Convention& c) {
  const quad al = qpi() * (2 * quad(g.uni()) - 1), ga = qpi() * (2 * quad(g.uni()) - 1);
  const quad be = c.a[0] == c.a[2] ? qpi() * g.uni() : qpi() * (quad(g.uni()) - quad(0.5));
  return Q3{al, be, ga};
}
Q3 euler_at_distance(Rng& g, const Convention& c, quad d) {
  Q3 a = euler_uniform(g, c);
  const bool side = g.next() & 1;
  if (c.a[0] == c.a[2]) {
    a[1] = side ? d : qpi() - d;
  } else {
    a[1] = (side ? 1 : -1) * (qpi() / 2 - d);
  }
  return a;
}
Q3 euler_near_lock(Rng& g, const Convention& c, size_t s) {
  const int k = static_cast<int>((s / 24) % 17);
  return euler_at_distance(g, c, k == 16 ? quad(0) : pow10q(-1 - k));
}
// Thresholds: the lock tolerance (sin d = eps), the switch between the two middle-angle
// formulas of euler_from_quaternion (β' = π/2: proper β = π/2, Tait–Bryan β = 0) and its
// Tait–Bryan 2|num| = den switch (β = ±2 atan(1/2)), each ± a few ulp.
Q3 euler_threshold(Rng& g, const Convention& c, size_t s) {
  const int j = static_cast<int>((s / 24) % 9) - 4;
  const bool proper = c.a[0] == c.a[2];
  switch ((s / 216) % 4) {
    case 0: return euler_at_distance(g, c, quad(kEps) * (1 + quad(j) * quad(0x1p-52)));
    case 1: return euler_at_distance(g, c, quad(kEps) * (1 + quad(j) / 16));
    case 2: {
      Q3 a = euler_uniform(g, c);
      a[1] = proper ? quad(ulps(M_PI / 2, j)) : quad(j) * quad(0x1p-60);
      return a;
    }
    default: {
      Q3 a = euler_uniform(g, c);
      const double b = 2 * std::atan(0.5);
      a[1] = proper ? quad(ulps(M_PI / 2, j)) : (g.next() & 1 ? 1 : -1) * quad(ulps(b, j));
      return a;
    }
  }
}

// ---------------------------------------------------------------------- building families
struct Plan {
  size_t n;
  std::uint64_t seed;
};

Family make(const std::string& name, Op op, const Plan& p, const std::function<void(Rng&, Family&, size_t)>& gen,
            bool relative = false) {
  Family f;
  f.name = name;
  f.op = op;
  f.relative = relative;
  Rng g{p.seed ^ std::hash<std::string>{}(name)};
  for (size_t s = 0; s < p.n; ++s) gen(g, f, s);
  return f;
}

}  // namespace

std::vector<Family> build_families(size_t n) {
  std::vector<Family> fs;
  Plan p{n, 20261212};
  const auto conv_of = [](size_t s) { return static_cast<int>(s % 24); };

  // Quaternion -> matrix.
  fs.push_back(make("q→R: uniform", Op::q2m, p, [](Rng& g, Family& f, size_t) { push_q(f, rand_quat(g)); }));
  fs.push_back(make("q→R: θ = 10^-k, π − 10^-k, w = 0", Op::q2m, p,
                    [](Rng& g, Family& f, size_t s) { push_q(f, quat_near_0_pi(g, s)); }));
  fs.push_back(make("q→R: tied components", Op::q2m, p, [](Rng& g, Family& f, size_t s) { push_q(f, quat_tied(g, s)); }));
  // Matrix (correctly rounded) -> quaternion.
  fs.push_back(make("R→q: uniform", Op::m2q, p, [](Rng& g, Family& f, size_t) { push_m(f, quat_matrix(rand_quat(g))); }));
  fs.push_back(make("R→q: θ = 10^-k, π − 10^-k, π", Op::m2q, p,
                    [](Rng& g, Family& f, size_t s) { push_m(f, quat_matrix(quat_near_0_pi(g, s))); }));
  fs.push_back(make("R→q: tied diagonals (branch ties ± ulp)", Op::m2q, p,
                    [](Rng& g, Family& f, size_t s) { push_m(f, quat_matrix(quat_tied(g, s))); }));
  // Round trip.
  fs.push_back(make("q→R→q: uniform", Op::q2m2q, p, [](Rng& g, Family& f, size_t) { push_q(f, rand_quat(g)); }));
  fs.push_back(make("q→R→q: π − 10^-k (k = 4…15), π, w = 0, θ = 10^-k", Op::q2m2q, p,
                    [](Rng& g, Family& f, size_t s) { push_q(f, quat_near_0_pi(g, s)); }));
  fs.push_back(make("q→R→q: tied diagonals", Op::q2m2q, p, [](Rng& g, Family& f, size_t s) { push_q(f, quat_tied(g, s)); }));

  // Euler angles, all 24 conventions.
  const auto e_in = [](Family& f, const Q3& a, int c) {
    const double v[3] = {double(a[0]), double(a[1]), double(a[2])};
    push(f, v, c);
  };
  fs.push_back(make("E→R→E: uniform", Op::e2m2e, p, [&](Rng& g, Family& f, size_t s) {
    e_in(f, euler_uniform(g, k_conventions[conv_of(s)]), conv_of(s));
  }));
  fs.push_back(make("E→R→E: d = 10^-1…10^-16 and 0", Op::e2m2e, p, [&](Rng& g, Family& f, size_t s) {
    e_in(f, euler_near_lock(g, k_conventions[conv_of(s)], s), conv_of(s));
  }));
  fs.push_back(make("E→R→E: thresholds ± ulp", Op::e2m2e, p, [&](Rng& g, Family& f, size_t s) {
    e_in(f, euler_threshold(g, k_conventions[conv_of(s)], s), conv_of(s));
  }));
  fs.push_back(make("q→E: uniform", Op::q2e, p, [&](Rng& g, Family& f, size_t s) {
    const Convention& c = k_conventions[conv_of(s)];
    push_q(f, euler_quat(c, euler_uniform(g, c)), conv_of(s));
  }));
  fs.push_back(make("q→E: d = 10^-1…10^-16 and 0", Op::q2e, p, [&](Rng& g, Family& f, size_t s) {
    const Convention& c = k_conventions[conv_of(s)];
    push_q(f, euler_quat(c, euler_near_lock(g, c, s)), conv_of(s));
  }));
  fs.push_back(make("q→E: thresholds ± ulp", Op::q2e, p, [&](Rng& g, Family& f, size_t s) {
    const Convention& c = k_conventions[conv_of(s)];
    push_q(f, euler_quat(c, euler_threshold(g, c, s)), conv_of(s));
  }));
  fs.push_back(make("R→E: d = 10^-1…10^-16 and 0", Op::m2e, p, [&](Rng& g, Family& f, size_t s) {
    const Convention& c = k_conventions[conv_of(s)];
    push_m(f, euler_matrix(c, euler_near_lock(g, c, s)), conv_of(s));
  }));
  fs.push_back(make("R→E: thresholds ± ulp", Op::m2e, p, [&](Rng& g, Family& f, size_t s) {
    const Convention& c = k_conventions[conv_of(s)];
    push_m(f, euler_matrix(c, euler_threshold(g, c, s)), conv_of(s));
  }));

  // Rotation vectors and axis-angle, generic and near π.
  const auto rv_near_pi = [](Rng& g, size_t s) {
    const Q3 n = rand_dir(g);
    const int k = static_cast<int>((s / 3) % 15) + 1;
    switch (s % 3) {
      case 0: return scale(n, qpi() - pow10q(-k));
      case 1: return scale(n, qpi() + pow10q(-k));
      default: return scale(n, qpi());
    }
  };
  fs.push_back(make("r→q: uniform |r| ≤ π", Op::rv2q, p,
                    [](Rng& g, Family& f, size_t) { push_v(f, scale(rand_dir(g), qpi() * g.uni())); }));
  fs.push_back(make("r→q: |r| = π ∓ 10^-k, π", Op::rv2q, p, [&](Rng& g, Family& f, size_t s) { push_v(f, rv_near_pi(g, s)); }));
  fs.push_back(make("r→R: uniform |r| ≤ π", Op::rv2m, p,
                    [](Rng& g, Family& f, size_t) { push_v(f, scale(rand_dir(g), qpi() * g.uni())); }));
  fs.push_back(make("r→R: |r| = π ∓ 10^-k, π", Op::rv2m, p, [&](Rng& g, Family& f, size_t s) { push_v(f, rv_near_pi(g, s)); }));
  fs.push_back(make("axis-angle→R: θ = π − 10^-k, π, uniform", Op::aa2m, p, [](Rng& g, Family& f, size_t s) {
    const Q3 n = rand_dir(g);
    const int k = static_cast<int>((s / 3) % 15) + 1;
    const double th = s % 3 == 0 ? double(qpi() - pow10q(-k)) : s % 3 == 1 ? M_PI : M_PI * g.uni();
    const double v[4] = {double(n[0]), double(n[1]), double(n[2]), th};
    push(f, v);
  }));
  // Quaternions near π for the log map: w = ±10^-k, w = 0, and w = 1e-6 ± ulp (the clamp).
  const auto q_near_pi = [](Rng& g, size_t s) {
    const Q3 n = rand_dir(g);
    double w;
    switch (s % 3) {
      case 0: w = double(pow10q(-1 - static_cast<int>((s / 3) % 16))); break;
      case 1: w = 0; break;
      default: w = ulps(1e-6, static_cast<int>((s / 3) % 9) - 4); break;
    }
    w *= g.sign();
    const quad k = sqrtq(1 - quad(w) * quad(w));
    return Q4{w, k * n[0], k * n[1], k * n[2]};
  };
  fs.push_back(make("q→r: uniform", Op::q2rv, p, [](Rng& g, Family& f, size_t) { push_q(f, rand_quat(g)); }));
  fs.push_back(make("q→r: w = ±10^-k, 0, 1e-6 ± ulp", Op::q2rv, p, [&](Rng& g, Family& f, size_t s) { push_q(f, q_near_pi(g, s)); }));
  fs.push_back(make("R→r: uniform", Op::m2rv, p, [](Rng& g, Family& f, size_t) { push_m(f, quat_matrix(rand_quat(g))); }));
  fs.push_back(make("R→r: π − 10^-k, π, w = 1e-6 ± ulp", Op::m2rv, p,
                    [&](Rng& g, Family& f, size_t s) { push_m(f, quat_matrix(q_near_pi(g, s))); }));

  // Tiny angles, 1e-4 … 1e-300 (relative error), with the series switches ± ulp.
  const auto tiny_theta = [](Rng& g, size_t s, double switch_at) -> quad {
    const int j = static_cast<int>((s / 4) % 9) - 4;
    switch (s % 4) {
      case 0:
      case 1: return powq(10, -4 - 296 * quad(g.uni()));
      case 2: return quad(switch_at) * (1 + quad(j) * quad(0x1p-52));
      default: {  // where norm3 switches to its rescaled path: θ² = DBL_MIN / eps
        const quad t = sqrtq(quad(2.2250738585072014e-308) / quad(kEps));
        return t * (1 + quad(j) * quad(0x1p-52));
      }
    }
  };
  fs.push_back(make("tiny r→q: 1e-4…1e-300, θ = 1e-4 ± ulp", Op::rv2q, p,
                    [&](Rng& g, Family& f, size_t s) { push_v(f, scale(rand_dir(g), tiny_theta(g, s, 1e-4))); }, true));
  fs.push_back(make("tiny r→R: 1e-4…1e-300", Op::rv2m, p,
                    [&](Rng& g, Family& f, size_t s) { push_v(f, scale(rand_dir(g), tiny_theta(g, s, 1e-4))); }, true));
  fs.push_back(make("tiny q→r: 1e-4…1e-300, s/w = 1e-4 ± ulp", Op::q2rv, p, [&](Rng& g, Family& f, size_t s) {
    const Q3 n = rand_dir(g);
    if (s % 4 == 2) {  // |v| = 1e-4 w (1 + j 2^-52): the series switch of quat_to_rotvec
      const double w = double(cosq(quad(1e-4)));
      const quad sv = quad(1e-4) * quad(w) * (1 + quad(static_cast<int>((s / 4) % 9) - 4) * quad(0x1p-52));
      push_q(f, Q4{w, sv * n[0], sv * n[1], sv * n[2]});
    } else {
      push_q(f, quat_axis_angle(n, tiny_theta(g, s, 1e-4)));
    }
  }, true));
  fs.push_back(make("tiny R→r: 1e-4…1e-300, s/w = 1e-4 ± ulp", Op::m2rv, p, [&](Rng& g, Family& f, size_t s) {
    push_m(f, rotvec_matrix(scale(rand_dir(g), tiny_theta(g, s, double(2 * atanq(quad(1e-4)))))));
  }, true));

  // Slerp.
  fs.push_back(make("slerp: d = 1e-14 … π − 1e-12, t ∈ [0, 1]", Op::slerp, p, [](Rng& g, Family& f, size_t s) {
    const Q4 q0 = rand_quat(g);
    quad d;
    switch (s % 4) {
      case 0: d = powq(10, -14 + quad(g.uni()) * log10q(qpi())); break;
      case 1: d = quad(1e-14) * (1 + 9 * quad(g.uni())); break;
      case 2: d = qpi() - quad(1e-12) * powq(10, 3 * quad(g.uni())); break;
      default: d = qpi() * g.uni(); break;
    }
    Q4 q1 = qmul(q0, quat_axis_angle(rand_dir(g), d));
    if (g.next() & 1)
      for (auto& c : q1) c = -c;
    const int tk = g.below(20);
    const double t = tk == 0 ? 0.0 : tk == 1 ? 1.0 : std::ldexp(std::floor(g.uni() * 0x1p20), -20);
    const double v[9] = {double(q0[0]), double(q0[1]), double(q0[2]), double(q0[3]), double(q1[0]),
                         double(q1[1]), double(q1[2]), double(q1[3]), t};
    push(f, v);
  }));
  fs.push_back(make("slerp: q1 ≈ −q0 (d = 0, 1e-14 … 1e-1)", Op::slerp, p, [](Rng& g, Family& f, size_t s) {
    const Q4 q0 = rand_quat(g);
    const quad d = s % 5 == 0 ? quad(0) : powq(10, -14 + 13 * quad(g.uni()));
    Q4 q1 = qmul(q0, quat_axis_angle(rand_dir(g), d));
    for (auto& c : q1) c = -c;
    const double t = std::ldexp(std::floor(g.uni() * 0x1p20), -20);
    const double v[9] = {double(q0[0]), double(q0[1]), double(q0[2]), double(q0[3]), double(q1[0]),
                         double(q1[1]), double(q1[2]), double(q1[3]), t};
    push(f, v);
  }));

  // Nearest rotation.
  fs.push_back(make("nearest(R + 1e-3 noise)", Op::nearest, p, [](Rng& g, Family& f, size_t) {
    const QM R = quat_matrix(rand_quat(g));
    double v[9];
    for (int i = 0; i < 9; ++i) v[i] = double(R[static_cast<size_t>(i)]) + 1e-3 * g.gauss();
    push(f, v);
  }));
  fs.push_back(make("nearest(2R)", Op::nearest, p, [](Rng& g, Family& f, size_t) {
    const QM R = quat_matrix(rand_quat(g));
    double v[9];
    for (int i = 0; i < 9; ++i) v[i] = 2 * double(R[static_cast<size_t>(i)]);
    push(f, v);
  }));
  return fs;
}

// The accuracy targets (double, worst case; the target column of docs/accuracy.md).
void assign_metrics(Family& f) {
  const bool rel = f.relative;
  const std::string rot = rel ? "rotation error / θ" : "rotation error (rad)";
  const bool euler = f.op == Op::e2m2e || f.op == Op::q2e || f.op == Op::m2e;
  double t;
  switch (f.op) {
    case Op::q2m: t = 2.0e-16; break;
    case Op::m2q: t = 4.0e-16; break;
    case Op::q2m2q: t = 5.0e-16; break;
    case Op::slerp: t = 5.0e-16; break;
    case Op::nearest: t = 2.0e-15; break;
    default: t = 7.0e-16; break;  // Euler, axis-angle / rotation vectors
  }
  if (rel) t = 2.5e-16;
  f.metrics.push_back({f.op == Op::nearest ? "max |R − polar(M)|" : rot, t, false});
  if (f.op == Op::q2m) f.metrics.push_back({"max |RᵀR − I|", 1e-15, false});
  if (f.op == Op::m2q || f.op == Op::slerp) f.metrics.push_back({"|‖q‖ − 1|", 2.3e-16, false});
  if (f.op == Op::rv2q && rel) f.metrics.push_back({"output rounded to identity", 0, false});
  if (f.op == Op::q2rv || f.op == Op::m2rv) f.metrics.push_back({"|r| − π (> 0: too long)", 0, false});
  if (euler) {
    f.metrics.push_back({"middle angle error (rad)", 2.5e-16, true});
    f.metrics.push_back({"outer angle error × d / eps", 4, true});
  }
}

// Exact reference of each sample, from its double input only.
void compute_refs(Family& f) {
  f.ref.resize(f.in.size());
  for (size_t s = 0; s < f.in.size(); ++s) {
    const double* in = f.in[s].data();
    const Convention& c = k_conventions[f.conv[s]];
    Ref& r = f.ref[s];
    r.d = 1;
    switch (f.op) {
      case Op::q2m: case Op::q2m2q: case Op::q2rv: case Op::q2e: r.R = quat_matrix(to_q4(in)); break;
      case Op::m2q: case Op::m2rv: case Op::m2e: case Op::nearest: r.R = polar_factor(to_qm(in)); break;
      case Op::rv2q: case Op::rv2m: r.R = rotvec_matrix(to_q3(in)); break;
      case Op::aa2m: {
        const Q3 n = to_q3(in);
        r.R = rotvec_matrix(scale(n, quad(in[3]) / norm3(n)));
        break;
      }
      case Op::e2m2e: r.R = euler_matrix(c, to_q3(in)); break;
      case Op::slerp:
        r.q = slerp(to_q4(in), to_q4(in + 4), quad(in[8]));
        r.R = quat_matrix(r.q);
        break;
    }
    if (f.op == Op::e2m2e) r.ang = to_q3(in);
    if (f.op == Op::q2e || f.op == Op::m2e) r.ang = euler_angles(c, r.R);
    if (f.op == Op::e2m2e || f.op == Op::q2e || f.op == Op::m2e) r.d = lock_distance(c, r.ang[1]);
    r.theta = rotation_angle_between(identity(), r.R);
  }
}

// The errors of one output; `err` has one slot per metric, NaN = not measured.
void errors_of(const Family& f, size_t s, const Output& o, bool is_rotkit, std::vector<double>& err) {
  const Ref& r = f.ref[s];
  const Convention& c = k_conventions[f.conv[s]];
  const double* v = o.v.data();
  err.assign(f.metrics.size(), NAN);
  bool finite = true;
  for (int i = 0; i < out_size(f.op); ++i) finite = finite && std::isfinite(v[i]);
  if (!finite) {
    for (size_t m = 0; m < f.metrics.size(); ++m)
      if (is_rotkit || !f.metrics[m].rotkit_only) err[m] = HUGE_VAL;
    return;
  }
  QM Ro;
  switch (f.op) {
    case Op::q2m: case Op::rv2m: case Op::aa2m: case Op::nearest: Ro = to_qm(v); break;
    case Op::m2q: case Op::q2m2q: case Op::rv2q: case Op::slerp: Ro = quat_matrix(to_q4(v)); break;
    case Op::q2rv: case Op::m2rv: Ro = rotvec_matrix(to_q3(v)); break;
    case Op::e2m2e: case Op::q2e: case Op::m2e: Ro = euler_matrix(c, to_q3(v)); break;
  }
  size_t m = 0;
  if (f.op == Op::nearest) {
    quad e = 0;
    for (int i = 0; i < 9; ++i) e = fmaxq(e, qabs(Ro[static_cast<size_t>(i)] - r.R[static_cast<size_t>(i)]));
    err[m++] = double(e);
  } else {
    quad e = rotation_angle_between(r.R, Ro);
    if (f.relative) e /= r.theta;
    err[m++] = double(e);
  }
  if (f.op == Op::q2m) err[m++] = double(orthonormality_defect(Ro));
  if (f.op == Op::m2q || f.op == Op::slerp) err[m++] = double(qabs(norm4(to_q4(v)) - 1));
  if (f.op == Op::rv2q && f.relative) err[m++] = (v[1] == 0 && v[2] == 0 && v[3] == 0) ? 1 : 0;
  if (f.op == Op::q2rv || f.op == Op::m2rv) err[m++] = double(fmaxq(norm3(to_q3(v)) - qpi(), 0));
  if (f.op == Op::e2m2e || f.op == Op::q2e || f.op == Op::m2e) {
    if (is_rotkit) {
      err[m] = double(qabs(quad(v[1]) - r.ang[1]));
      // Outer angles: only meaningful off the lock (at the lock the policy fixes one).
      if (!o.lock) {
        const quad e = fmaxq(qabs(angle_diff(v[0], r.ang[0])), qabs(angle_diff(v[2], r.ang[2])));
        err[m + 1] = double(e * r.d / quad(kEps));
      }
    }
    m += 2;
  }
}

}  // namespace rotkit_accuracy
