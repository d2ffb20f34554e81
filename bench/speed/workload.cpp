// rotkit speed benchmark: the inputs (random valid rotations from a fixed seed) and the check
// of every variant's output against rotkit's scalar API, so that a benchmark cannot time a
// wrong mapping, a skipped element or a loop the compiler threw away.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <rotkit/rotkit.hpp>

#include "speed.hpp"

namespace rotkit_speed {
namespace {

constexpr std::uint64_t seed = 20261217;
/// Largest accepted distance between a variant's output and the reference: above the peers'
/// own errors (≤ ~1e-15 for most, docs/accuracy.md; up to ~1e-7 for KDL's GetRot near
/// θ = π), far below any mapping error (a wrong order, sign or convention: order 1e-1 to 1).
constexpr double tolerance = 1e-6;

/// Rounds a count of doubles up to a multiple of 8, so each array starts on 64 bytes.
std::size_t aligned(std::size_t doubles) { return (doubles + 7) / 8 * 8; }

/// A normalized 4-D Gaussian is uniformly distributed on SO(3) (and has a random sign, as a
/// user's quaternions may).
rotkit::UnitQuaterniond random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  double c[4];
  for (double& x : c) x = g(rng);
  return rotkit::UnitQuaterniond::from_wxyz_normalized(c[0], c[1], c[2], c[3]);
}

/// n values of kind k: each a random rotation written in that representation (or, for
/// points, a Gaussian vector).
void fill(Kind k, std::mt19937_64& rng, double* p, std::size_t n) {
  const std::size_t w = width(k);
  std::normal_distribution<double> g;
  for (std::size_t i = 0; i < n; ++i) {
    double* e = p + w * i;
    if (k == Kind::point) {
      for (std::size_t j = 0; j < 3; ++j) e[j] = g(rng);
      continue;
    }
    const rotkit::UnitQuaterniond q = random_rotation(rng);
    switch (k) {
      case Kind::quat: store(q.coeffs_wxyz(), e); break;
      case Kind::matrix: store(q.to_rotation_matrix().matrix(), e); break;
      case Kind::euler: store(rotkit::euler_from_quaternion(q, rotkit::sequences::ZYX).angles, e); break;
      case Kind::rotvec: store(q.to_rotation_vector(), e); break;
      case Kind::point:
      case Kind::none: break;
    }
  }
}

/// max_k |a_k − b_k|, NaN if any difference is NaN (so a NaN output never passes).
double max_abs_diff(const double* a, const double* b, std::size_t w) {
  double m = 0;
  for (std::size_t k = 0; k < w; ++k) {
    const double d = std::fabs(a[k] - b[k]);
    if (!(d <= m)) m = d;
  }
  return m;
}

bool all_finite(const double* a, std::size_t w) {
  for (std::size_t k = 0; k < w; ++k)
    if (!std::isfinite(a[k])) return false;
  return true;
}

/// Distance between a quaternion and the reference, q and −q being the same rotation.
double quat_distance(const double* a, const double* b) {
  const double neg[4] = {-a[0], -a[1], -a[2], -a[3]};
  return std::fmin(max_abs_diff(a, b, 4), max_abs_diff(neg, b, 4));
}

/// Distance between two values of kind k, measured on the rotation they stand for: Euler
/// angles through their matrices (Eigen's eulerAngles returns the other solution), rotation
/// vectors through their quaternions (a length past π, as GLM's angle() gives for w < 0, is
/// the same rotation).
double distance(Kind k, const double* a, const double* b) {
  const std::size_t w = width(k);
  if (!all_finite(a, w)) return std::numeric_limits<double>::infinity();
  switch (k) {
    case Kind::quat: return quat_distance(a, b);
    case Kind::matrix: return max_abs_diff(a, b, 9);
    case Kind::euler: {
      double Ra[9], Rb[9];
      store(rotkit::euler_to_rotation_matrix(rotkit::sequences::ZYX, load_vector(a)).matrix(), Ra);
      store(rotkit::euler_to_rotation_matrix(rotkit::sequences::ZYX, load_vector(b)).matrix(), Rb);
      return max_abs_diff(Ra, Rb, 9);
    }
    case Kind::rotvec: {
      double qa[4], qb[4];
      store(rotkit::UnitQuaterniond::from_rotation_vector(load_vector(a)).coeffs_wxyz(), qa);
      store(rotkit::UnitQuaterniond::from_rotation_vector(load_vector(b)).coeffs_wxyz(), qb);
      return quat_distance(qa, qb);
    }
    case Kind::point: return max_abs_diff(a, b, 3) / (1 + load_vector(b).lpNorm<Eigen::Infinity>());
    case Kind::none: break;
  }
  return 0;
}

std::string format(const double* v, std::size_t w, const char* spec = "%.17g") {
  std::string s = w > 1 ? "[" : "";
  char buf[32];
  for (std::size_t k = 0; k < w; ++k) {
    if (k) s += ", ";
    std::snprintf(buf, sizeof buf, spec, v[k]);
    s += buf;
  }
  return w > 1 ? s + "]" : s;
}

}  // namespace

Workload::Workload(Op op, std::size_t n) : op_(op), n_(n) {
  const OpInfo info = op_info(op);
  off1_ = aligned(width(info.in0) * n);
  offo_ = off1_ + aligned(width(info.in1) * n);
  block_.assign(offo_ + width(info.out) * n, 0.0);
  std::mt19937_64 rng(seed);
  fill(info.in0, rng, block_.data(), n);
  fill(info.in1, rng, block_.data() + off1_, n);
  reference_.resize(width(info.out) * n);
  Arrays ref = prepare(false);
  ref.out = reference_.data();
  rotkit_scalar_kernel(op)(ref);
}

Arrays Workload::prepare(bool scratch) {
  const OpInfo info = op_info(op_);
  std::fill(block_.begin() + static_cast<std::ptrdiff_t>(offo_), block_.end(), std::nan(""));
  if (scratch && scratch_.size() != block_.size()) scratch_.assign(block_.size(), 0.0);
  Arrays a;
  a.in0 = block_.data();
  a.in1 = info.in1 == Kind::none ? nullptr : block_.data() + off1_;
  a.out = block_.data() + offo_;
  a.n = n_;
  a.block = block_.data();
  a.scratch = scratch ? scratch_.data() : nullptr;
  return a;
}

std::string Workload::check(const Case& c) const {
  if (c.needs_scratch) {
    const std::size_t bytes = n_ * doubles_per_element(op_) * sizeof(double);
    return std::memcmp(scratch_.data(), block_.data(), bytes) == 0 ? "" : "the copy differs from its source";
  }
  const Kind k = op_info(op_).out;
  const std::size_t w = width(k);
  const double* out = block_.data() + offo_;
  for (std::size_t i = 0; i < n_; ++i) {
    const double d = distance(k, out + w * i, reference_.data() + w * i);
    if (!(d <= tolerance))
      return "element " + std::to_string(i) + " is " + format(out + w * i, w) + ", rotkit's scalar API gives " +
             format(reference_.data() + w * i, w) + " (distance " + format(&d, 1, "%.3g") + ")";
  }
  return "";
}

std::vector<Case> variant_cases(const char* variant, const std::vector<Entry>& entries) {
  std::vector<Case> cases;
  for (const Entry& e : entries) cases.push_back({e.op, variant, e.kernel});
  return cases;
}

Workload& workload(Op op, std::size_t n) {
  static std::unique_ptr<Workload> current;
  if (!current || current->op() != op || current->n() != n) {
    current.reset();  // free the previous operation's arrays before allocating the next
    current = std::make_unique<Workload>(op, n);
  }
  return *current;
}

}  // namespace rotkit_speed
