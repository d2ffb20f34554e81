// rotkit batch engine: the public functions of rotkit/batch.hpp — argument checks, the choice of
// instruction set (once per process), and the split of a job over threads.
#include "rotkit/batch.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "elements.hpp"
#include "engine.hpp"
#include "threads.hpp"
#include "tier_isa.hpp"

namespace rotkit::batch {
namespace {

using engine::Counts;
using engine::Job;
using engine::Op;
using engine::RangeFn;
using engine::RangeRef;

struct Tier {
  const char* name;
  RangeFn fn;
};

/// The cap's rank: scalar 0, sse2 1, avx2 and neon 2, avx512 (or no cap) 3. Any other value is
/// reported once on stderr, naming the accepted ones, and ignored (no cap): a misspelt cap must
/// not pass for a cap silently.
int cap_rank(const char* cap) {
  if (!cap) return 3;
  const std::string c = cap;
  if (c == "scalar") return 0;
  if (c == "sse2") return 1;
  if (c == "avx2" || c == "neon") return 2;
  if (c == "avx512") return 3;
  std::fprintf(stderr,
               "rotkit: ROTKIT_SIMD='%s' is not a tier (avx512, avx2, sse2, neon or scalar); "
               "ignored: the batch engine runs its best tier\n",
               cap);
  return 3;
}

/// The best tier this machine and build have, capped by ROTKIT_SIMD (x86-64:
/// avx512|avx2|sse2|scalar; aarch64: neon|scalar; a cap of the other architecture counts by its
/// width: sse2/avx2/avx512 mean neon on aarch64, neon means avx2 on x86-64). Each tier is taken
/// only when the CPU has every extension its translation unit is compiled with: the checks
/// ROTKIT_TIER_CPU_HAS_*() are generated from the list that gives the tier its -m flags
/// (CMakeLists.txt, tier_isa.hpp).
Tier choose_tier() {
  const int rank = cap_rank(std::getenv("ROTKIT_SIMD"));
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();
  if (rank >= 3 && ROTKIT_TIER_CPU_HAS_AVX512())
    if (RangeFn f = engine::range_fn_avx512()) return {"avx512", f};
  if (rank >= 2 && ROTKIT_TIER_CPU_HAS_AVX2())
    if (RangeFn f = engine::range_fn_avx2()) return {"avx2", f};
  if (rank >= 1 && ROTKIT_TIER_CPU_HAS_SSE2())
    if (RangeFn f = engine::range_fn_sse2()) return {"sse2", f};
#elif defined(__aarch64__)
  if (rank >= 1 && ROTKIT_TIER_CPU_HAS_NEON())  // AdvSIMD is part of every aarch64 CPU
    if (RangeFn f = engine::range_fn_neon()) return {"neon", f};
#else
  (void)rank;
#endif
  return {"scalar", engine::range_fn_scalar()};
}

const Tier& tier() {
  static const Tier t = choose_tier();
  return t;
}

/// Elements per thread below which another thread costs more than it saves (starting one is
/// ~20–50 µs; the cheapest operations run ~1e8 elements/s).
constexpr std::size_t min_per_thread = 16384;

unsigned thread_count(unsigned requested, std::size_t n) {
  unsigned t = requested == 0 ? std::max(1u, std::thread::hardware_concurrency()) : requested;
  const std::size_t useful = std::max<std::size_t>(1, n / min_per_thread);
  return static_cast<unsigned>(std::min<std::size_t>(t, useful));
}

// The argument checks of every batch function (elements.hpp): refused before any work.
using engine::refuse_arguments;
using engine::require_arrays;

Report run(const char* who, Job j, const Options& o, std::initializer_list<const void*> ptrs) {
  require_arrays(who, j.n, ptrs);
  j.normalize = o.normalize;
  j.policy = o.policy;
  j.status = o.status;
  j.gimbal_lock = o.gimbal_lock;
  const RangeFn fn = tier().fn;
  const auto range = [&](std::size_t b, std::size_t e, Counts& c) { fn(j, b, e, c); };
  return engine::split_over_threads(j.n, o.threads, range);
}

Job job(Op op, const double* a, const double* b, double* out, std::size_t n, QuatOrder order = QuatOrder::wxyz) {
  Job j;
  j.op = op;
  j.order = order;
  j.a = a;
  j.b = b;
  j.out = out;
  j.n = n;
  return j;
}

}  // namespace

Report engine::split_over_threads(std::size_t n, unsigned threads, RangeRef range) {
  const unsigned nt = thread_count(threads, n);
  if (nt <= 1) {  // no allocation: small calls are mostly this path's cost
    Counts c;
    range(0, n, c);
    return {c.invalid, c.gimbal_lock, c.first_invalid};
  }
  // One cache line (or more) per thread's totals: adjacent slots on one line would make the
  // threads' writes contend for it (a range writes its slot once, but nothing else may share it).
  struct alignas(64) Slot {
    Counts c;
  };
  std::vector<Slot> counts(nt);
  const std::size_t chunk = (n / nt + 63) / 64 * 64;
  std::vector<std::thread> pool;
  std::vector<std::exception_ptr> errors(nt);
  for (unsigned t = 0; t < nt; ++t) {
    const std::size_t b = std::min(n, t * chunk), e = t + 1 == nt ? n : std::min(n, (t + 1) * chunk);
    auto work = [&, t, b, e] {
      try {
        range(b, e, counts[t].c);
      } catch (...) {
        errors[t] = std::current_exception();
      }
    };
    if (t + 1 == nt) {
      work();
    } else {
      pool.emplace_back(work);
    }
  }
  for (auto& th : pool) th.join();
  for (auto& err : errors)
    if (err) std::rethrow_exception(err);
  Counts total;
  for (const Slot& s : counts) total.add(s.c);
  return {total.invalid, total.gimbal_lock, total.first_invalid};
}

const char* simd_level() { return tier().name; }

Report quat_to_matrix(const double* q, QuatOrder order, double* R, std::size_t n, const Options& o) {
  return run("quat_to_matrix", job(Op::quat_to_matrix, q, nullptr, R, n, order), o, {q, R});
}
Report matrix_to_quat(const double* R, double* q, QuatOrder order, std::size_t n, const Options& o) {
  return run("matrix_to_quat", job(Op::matrix_to_quat, R, nullptr, q, n, order), o, {R, q});
}
Report euler_to_matrix(const EulerSequence& seq, const double* angles, double* R, std::size_t n, const Options& o) {
  Job j = job(Op::euler_to_matrix, angles, nullptr, R, n);
  engine::set_sequence(j, seq);
  return run("euler_to_matrix", j, o, {angles, R});
}
Report euler_to_quat(const EulerSequence& seq, const double* angles, double* q, QuatOrder order, std::size_t n,
                     const Options& o) {
  Job j = job(Op::euler_to_quat, angles, nullptr, q, n, order);
  engine::set_sequence(j, seq);
  return run("euler_to_quat", j, o, {angles, q});
}
Report matrix_to_euler(const double* R, const EulerSequence& seq, double* angles, std::size_t n, const Options& o) {
  Job j = job(Op::matrix_to_euler, R, nullptr, angles, n);
  engine::set_sequence(j, seq);
  return run("matrix_to_euler", j, o, {R, angles});
}
Report quat_to_euler(const double* q, QuatOrder order, const EulerSequence& seq, double* angles, std::size_t n,
                     const Options& o) {
  Job j = job(Op::quat_to_euler, q, nullptr, angles, n, order);
  engine::set_sequence(j, seq);
  return run("quat_to_euler", j, o, {q, angles});
}
Report rotvec_to_quat(const double* r, double* q, QuatOrder order, std::size_t n, const Options& o) {
  return run("rotvec_to_quat", job(Op::rotvec_to_quat, r, nullptr, q, n, order), o, {r, q});
}
Report quat_to_rotvec(const double* q, QuatOrder order, double* r, std::size_t n, const Options& o) {
  return run("quat_to_rotvec", job(Op::quat_to_rotvec, q, nullptr, r, n, order), o, {q, r});
}
Report rotvec_to_matrix(const double* r, double* R, std::size_t n, const Options& o) {
  return run("rotvec_to_matrix", job(Op::rotvec_to_matrix, r, nullptr, R, n), o, {r, R});
}
Report matrix_to_rotvec(const double* R, double* r, std::size_t n, const Options& o) {
  return run("matrix_to_rotvec", job(Op::matrix_to_rotvec, R, nullptr, r, n), o, {R, r});
}
Report multiply(const double* a, const double* b, QuatOrder order, double* out, std::size_t n, const Options& o) {
  return run("multiply", job(Op::multiply, a, b, out, n, order), o, {a, b, out});
}
Report rotate(const double* q, QuatOrder order, const double* v, double* out, std::size_t n, const Options& o) {
  return run("rotate", job(Op::rotate, q, v, out, n, order), o, {q, v, out});
}
Report slerp(const double* q0, const double* q1, QuatOrder order, double t, double* out, std::size_t n,
             const Options& o) {
  if (!std::isfinite(t))
    refuse_arguments("slerp", "t = " + detail::shortest(t) + " is not finite; a finite t is required");
  Job j = job(Op::slerp, q0, q1, out, n, order);
  j.t = t;
  return run("slerp", j, o, {q0, q1, out});
}
Report slerp(const double* q0, const double* q1, QuatOrder order, const double* t, double* out, std::size_t n,
             const Options& o) {
  Job j = job(Op::slerp_at, q0, q1, out, n, order);
  j.c = t;
  return run("slerp", j, o, {q0, q1, t, out});
}

Report quat_to_mrp(const double* q, QuatOrder order, double* p, std::size_t n, const Options& o) {
  return run("quat_to_mrp", job(Op::quat_to_mrp, q, nullptr, p, n, order), o, {q, p});
}
Report mrp_to_quat(const double* p, double* q, QuatOrder order, std::size_t n, const Options& o) {
  return run("mrp_to_quat", job(Op::mrp_to_quat, p, nullptr, q, n, order), o, {p, q});
}
Report quat_to_angle(const double* q, QuatOrder order, double* angle, std::size_t n, const Options& o) {
  return run("quat_to_angle", job(Op::quat_to_angle, q, nullptr, angle, n, order), o, {q, angle});
}
Report normalize_quat(const double* q, QuatOrder order, double* out, std::size_t n, const Options& o) {
  Options on = o;
  on.normalize = true;
  return run("normalize_quat", job(Op::normalize_quat, q, nullptr, out, n, order), on, {q, out});
}
Report canonical_quat(const double* q, QuatOrder order, double* out, std::size_t n, const Options& o) {
  return run("canonical_quat", job(Op::canonical_quat, q, nullptr, out, n, order), o, {q, out});
}
void random_quaternions(UniformRotationSampler& sampler, double* q, QuatOrder order, std::size_t n,
                        const Options& o) {
  require_arrays("random_quaternions", n, {q});
  // The uniforms in blocks (the stream is sequential), each block's quaternions on the lanes.
  constexpr std::size_t block = 4096;
  std::vector<double> u(3 * std::min(n, block));
  Options ob = o;
  ob.status = nullptr, ob.gimbal_lock = nullptr, ob.normalize = false;
  for (std::size_t start = 0; start < n; start += block) {
    const std::size_t m = std::min(block, n - start);
    for (std::size_t k = 0; k < 3 * m; ++k) u[k] = sampler.uniform();
    run("random_quaternions", job(Op::uniform_to_quat, u.data(), nullptr, q + 4 * start, m, order), ob, {u.data(), q});
  }
}

// ---- containers ----------------------------------------------------------------------------
// Each overload flattens its inputs, runs the array function and wraps the outputs; a refused
// element (possible only for inputs that are plain vectors) becomes the identity.

namespace {

using Quat = UnitQuaternion<double>;
using Mat = RotationMatrix<double>;
using Vec = Eigen::Vector3d;
using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

template <typename T>
constexpr int flat_width() {
  return std::is_same_v<T, Quat> ? 4 : std::is_same_v<T, Mat> ? 9 : 3;
}

template <typename T>
std::vector<double> flat(const std::vector<T>& xs) {
  std::vector<double> f(static_cast<std::size_t>(flat_width<T>()) * xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    double* p = &f[static_cast<std::size_t>(flat_width<T>()) * i];
    if constexpr (std::is_same_v<T, Quat>) {
      Eigen::Map<Eigen::Vector4d>{p} = xs[i].coeffs_wxyz();
    } else if constexpr (std::is_same_v<T, Mat>) {
      Eigen::Map<RowMajor3>{p} = xs[i].matrix();
    } else {
      Eigen::Map<Vec>{p} = xs[i];
    }
  }
  return f;
}

template <typename T>
void unflat(const std::vector<double>& f, std::vector<T>& xs) {
  xs.resize(f.size() / static_cast<std::size_t>(flat_width<T>()));
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double* p = &f[static_cast<std::size_t>(flat_width<T>()) * i];
    if constexpr (std::is_same_v<T, Quat>) {
      xs[i] = std::isnan(p[0]) ? Quat() : Quat::make_unchecked(Quaterniond::from_wxyz(p[0], p[1], p[2], p[3]));
    } else if constexpr (std::is_same_v<T, Mat>) {
      xs[i] = std::isnan(p[0]) ? Mat() : Mat::make_unchecked(Eigen::Map<const RowMajor3>{p});
    } else {
      xs[i] = Eigen::Map<const Vec>{p};
    }
  }
}

/// out = f(flat inputs) for a unary operation: f(in, out, n).
template <typename Out, typename In, typename F>
Report unary(const std::vector<In>& in, std::vector<Out>& out, F f) {
  const std::vector<double> a = flat(in);
  std::vector<double> r(static_cast<std::size_t>(flat_width<Out>()) * in.size());
  const Report rep = f(a.data(), r.data(), in.size());
  unflat(r, out);
  return rep;
}

/// The same for a binary operation f(a, b, out, n), one b per a.
template <typename Out, typename A, typename B, typename F>
Report binary(const char* who, const std::vector<A>& a, const std::vector<B>& b, std::vector<Out>& out, F f) {
  if (a.size() != b.size())
    refuse_arguments(who, "the inputs have " + std::to_string(a.size()) + " and " + std::to_string(b.size()) +
                              " elements; they must have the same number");
  const std::vector<double> fa = flat(a), fb = flat(b);
  std::vector<double> r(static_cast<std::size_t>(flat_width<Out>()) * a.size());
  const Report rep = f(fa.data(), fb.data(), r.data(), a.size());
  unflat(r, out);
  return rep;
}

constexpr QuatOrder wxyz = QuatOrder::wxyz;

}  // namespace

Report quat_to_mrp(const std::vector<Quat>& q, std::vector<Vec>& p, const Options& o) {
  return unary(q, p, [&](const double* a, double* r, std::size_t n) { return quat_to_mrp(a, wxyz, r, n, o); });
}
Report mrp_to_quat(const std::vector<Vec>& p, std::vector<Quat>& q, const Options& o) {
  return unary(p, q, [&](const double* a, double* r, std::size_t n) { return mrp_to_quat(a, r, wxyz, n, o); });
}
Report quat_to_matrix(const std::vector<Quat>& q, std::vector<Mat>& R, const Options& o) {
  return unary(q, R, [&](const double* a, double* r, std::size_t n) { return quat_to_matrix(a, wxyz, r, n, o); });
}
Report matrix_to_quat(const std::vector<Mat>& R, std::vector<Quat>& q, const Options& o) {
  return unary(R, q, [&](const double* a, double* r, std::size_t n) { return matrix_to_quat(a, r, wxyz, n, o); });
}
Report quat_to_euler(const std::vector<Quat>& q, const EulerSequence& seq, std::vector<Vec>& angles, const Options& o) {
  return unary(q, angles,
               [&](const double* a, double* r, std::size_t n) { return quat_to_euler(a, wxyz, seq, r, n, o); });
}
Report matrix_to_euler(const std::vector<Mat>& R, const EulerSequence& seq, std::vector<Vec>& angles,
                       const Options& o) {
  return unary(R, angles, [&](const double* a, double* r, std::size_t n) { return matrix_to_euler(a, seq, r, n, o); });
}
Report euler_to_matrix(const EulerSequence& seq, const std::vector<Vec>& angles, std::vector<Mat>& R, const Options& o) {
  return unary(angles, R, [&](const double* a, double* r, std::size_t n) { return euler_to_matrix(seq, a, r, n, o); });
}
Report euler_to_quat(const EulerSequence& seq, const std::vector<Vec>& angles, std::vector<Quat>& q, const Options& o) {
  return unary(angles, q,
               [&](const double* a, double* r, std::size_t n) { return euler_to_quat(seq, a, r, wxyz, n, o); });
}
Report rotvec_to_quat(const std::vector<Vec>& r, std::vector<Quat>& q, const Options& o) {
  return unary(r, q, [&](const double* a, double* out, std::size_t n) { return rotvec_to_quat(a, out, wxyz, n, o); });
}
Report quat_to_rotvec(const std::vector<Quat>& q, std::vector<Vec>& r, const Options& o) {
  return unary(q, r, [&](const double* a, double* out, std::size_t n) { return quat_to_rotvec(a, wxyz, out, n, o); });
}
Report rotvec_to_matrix(const std::vector<Vec>& r, std::vector<Mat>& R, const Options& o) {
  return unary(r, R, [&](const double* a, double* out, std::size_t n) { return rotvec_to_matrix(a, out, n, o); });
}
Report matrix_to_rotvec(const std::vector<Mat>& R, std::vector<Vec>& r, const Options& o) {
  return unary(R, r, [&](const double* a, double* out, std::size_t n) { return matrix_to_rotvec(a, out, n, o); });
}
Report multiply(const std::vector<Quat>& a, const std::vector<Quat>& b, std::vector<Quat>& out, const Options& o) {
  return binary("multiply", a, b, out, [&](const double* x, const double* y, double* r, std::size_t n) {
    return multiply(x, y, wxyz, r, n, o);
  });
}
Report rotate(const std::vector<Quat>& q, const std::vector<Vec>& v, std::vector<Vec>& out, const Options& o) {
  return binary("rotate", q, v, out, [&](const double* x, const double* y, double* r, std::size_t n) {
    return rotate(x, wxyz, y, r, n, o);
  });
}
Report slerp(const std::vector<Quat>& q0, const std::vector<Quat>& q1, double t, std::vector<Quat>& out,
             const Options& o) {
  return binary("slerp", q0, q1, out, [&](const double* x, const double* y, double* r, std::size_t n) {
    return slerp(x, y, wxyz, t, r, n, o);
  });
}

}  // namespace rotkit::batch
