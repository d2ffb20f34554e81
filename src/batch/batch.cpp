// rotkit batch engine: the public functions of rotkit/batch.hpp — argument checks, the choice of
// instruction set (once per process), and the split of a job over threads.
#include "rotkit/batch.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "engine.hpp"

namespace rotkit::batch {
namespace {

using engine::Counts;
using engine::Job;
using engine::Op;
using engine::RangeFn;

struct Tier {
  const char* name;
  RangeFn fn;
};

/// The best tier this machine and build have, capped by ROTKIT_SIMD (avx512|avx2|sse2|scalar).
Tier choose_tier() {
  const char* cap = std::getenv("ROTKIT_SIMD");
  const std::string c = cap ? cap : "avx512";
  const int rank = c == "scalar" ? 0 : c == "sse2" ? 1 : c == "avx2" ? 2 : 3;
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();
  if (rank >= 3 && __builtin_cpu_supports("avx512f"))
    if (RangeFn f = engine::range_fn_avx512()) return {"avx512", f};
  if (rank >= 2 && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    if (RangeFn f = engine::range_fn_avx2()) return {"avx2", f};
  if (rank >= 1)
    if (RangeFn f = engine::range_fn_sse2()) return {"sse2", f};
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

[[noreturn]] void refuse(const char* who, const std::string& what) {
  throw invalid_input(std::string("rotkit::batch::") + who, what);
}

void require_arrays(const char* who, std::size_t n, std::initializer_list<const void*> ptrs) {
  if (n == 0) return;
  for (const void* p : ptrs)
    if (!p) refuse(who, "an input or output array is null while n = " + std::to_string(n) + "; pass arrays of n elements");
}

Report run(const char* who, Job j, const Options& o, std::initializer_list<const void*> ptrs) {
  require_arrays(who, j.n, ptrs);
  j.normalize = o.normalize;
  j.policy = o.policy;
  j.status = o.status;
  j.gimbal_lock = o.gimbal_lock;
  const RangeFn fn = tier().fn;
  const unsigned nt = thread_count(o.threads, j.n);
  std::vector<Counts> counts(nt);
  if (nt <= 1) {
    fn(j, 0, j.n, counts[0]);
  } else {
    // Contiguous chunks, boundaries on multiples of 64 elements (whole lanes, whole cache lines
    // of the status arrays), the last one on the calling thread.
    const std::size_t chunk = (j.n / nt + 63) / 64 * 64;
    std::vector<std::thread> pool;
    std::vector<std::exception_ptr> errors(nt);
    for (unsigned t = 0; t < nt; ++t) {
      const std::size_t b = std::min(j.n, t * chunk), e = t + 1 == nt ? j.n : std::min(j.n, (t + 1) * chunk);
      auto work = [&, t, b, e] {
        try {
          fn(j, b, e, counts[t]);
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
  }
  Counts total;
  for (const Counts& c : counts) total.add(c);
  return {total.invalid, total.gimbal_lock, total.first_invalid};
}

Job job(Op op, const double* a, const double* b, double* out, std::size_t n) {
  Job j;
  j.op = op;
  j.a = a;
  j.b = b;
  j.out = out;
  j.n = n;
  return j;
}

}  // namespace

const char* simd_level() { return tier().name; }

Report quat_to_matrix(const double* q, QuatOrder order, double* R, std::size_t n, const Options& o) {
  Job j = job(Op::quat_to_matrix, q, nullptr, R, n);
  j.order = order;
  return run("quat_to_matrix", j, o, {q, R});
}
Report matrix_to_quat(const double* R, double* q, QuatOrder order, std::size_t n, const Options& o) {
  Job j = job(Op::matrix_to_quat, R, nullptr, q, n);
  j.order = order;
  return run("matrix_to_quat", j, o, {R, q});
}
Report euler_to_matrix(const EulerSequence& seq, const double* angles, double* R, std::size_t n, const Options& o) {
  Job j = job(Op::euler_to_matrix, angles, nullptr, R, n);
  j.seq = &seq;
  return run("euler_to_matrix", j, o, {angles, R});
}
Report euler_to_quat(const EulerSequence& seq, const double* angles, double* q, QuatOrder order, std::size_t n,
                     const Options& o) {
  Job j = job(Op::euler_to_quat, angles, nullptr, q, n);
  j.seq = &seq;
  j.order = order;
  return run("euler_to_quat", j, o, {angles, q});
}
Report matrix_to_euler(const double* R, const EulerSequence& seq, double* angles, std::size_t n, const Options& o) {
  Job j = job(Op::matrix_to_euler, R, nullptr, angles, n);
  j.seq = &seq;
  return run("matrix_to_euler", j, o, {R, angles});
}
Report quat_to_euler(const double* q, QuatOrder order, const EulerSequence& seq, double* angles, std::size_t n,
                     const Options& o) {
  Job j = job(Op::quat_to_euler, q, nullptr, angles, n);
  j.seq = &seq;
  j.order = order;
  return run("quat_to_euler", j, o, {q, angles});
}
Report rotvec_to_quat(const double* r, double* q, QuatOrder order, std::size_t n, const Options& o) {
  Job j = job(Op::rotvec_to_quat, r, nullptr, q, n);
  j.order = order;
  return run("rotvec_to_quat", j, o, {r, q});
}
Report quat_to_rotvec(const double* q, QuatOrder order, double* r, std::size_t n, const Options& o) {
  Job j = job(Op::quat_to_rotvec, q, nullptr, r, n);
  j.order = order;
  return run("quat_to_rotvec", j, o, {q, r});
}
Report rotvec_to_matrix(const double* r, double* R, std::size_t n, const Options& o) {
  return run("rotvec_to_matrix", job(Op::rotvec_to_matrix, r, nullptr, R, n), o, {r, R});
}
Report matrix_to_rotvec(const double* R, double* r, std::size_t n, const Options& o) {
  return run("matrix_to_rotvec", job(Op::matrix_to_rotvec, R, nullptr, r, n), o, {R, r});
}
Report multiply(const double* a, const double* b, QuatOrder order, double* out, std::size_t n, const Options& o) {
  Job j = job(Op::multiply, a, b, out, n);
  j.order = order;
  return run("multiply", j, o, {a, b, out});
}
Report rotate(const double* q, QuatOrder order, const double* v, double* out, std::size_t n, const Options& o) {
  Job j = job(Op::rotate, q, v, out, n);
  j.order = order;
  return run("rotate", j, o, {q, v, out});
}
Report slerp(const double* q0, const double* q1, QuatOrder order, double t, double* out, std::size_t n,
             const Options& o) {
  if (!std::isfinite(t)) refuse("slerp", "t = " + detail::shortest(t) + " is not finite; a finite t is required");
  Job j = job(Op::slerp, q0, q1, out, n);
  j.order = order;
  j.t = t;
  return run("slerp", j, o, {q0, q1, out});
}

// ---- containers ----------------------------------------------------------------------------

namespace {

std::vector<double> flat(const std::vector<UnitQuaternion<double>>& q) {
  std::vector<double> f(4 * q.size());
  for (std::size_t i = 0; i < q.size(); ++i) Eigen::Map<Eigen::Vector4d>{&f[4 * i]} = q[i].coeffs_wxyz();
  return f;
}
std::vector<double> flat(const std::vector<RotationMatrix<double>>& R) {
  std::vector<double> f(9 * R.size());
  for (std::size_t i = 0; i < R.size(); ++i)
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>{&f[9 * i]} = R[i].matrix();
  return f;
}
std::vector<double> flat(const std::vector<Eigen::Vector3d>& v) {
  std::vector<double> f(3 * v.size());
  for (std::size_t i = 0; i < v.size(); ++i) Eigen::Map<Eigen::Vector3d>{&f[3 * i]} = v[i];
  return f;
}
void unflat(const std::vector<double>& f, std::vector<Eigen::Vector3d>& v) {
  v.resize(f.size() / 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = Eigen::Map<const Eigen::Vector3d>(&f[3 * i]);
}

}  // namespace

Report quat_to_matrix(const std::vector<UnitQuaternion<double>>& q, std::vector<RotationMatrix<double>>& R,
                      const Options& o) {
  const std::vector<double> in = flat(q);
  std::vector<double> out(9 * q.size());
  const Report rep = quat_to_matrix(in.data(), QuatOrder::wxyz, out.data(), q.size(), o);
  R.resize(q.size());
  for (std::size_t i = 0; i < q.size(); ++i)
    R[i] = RotationMatrix<double>::make_unchecked(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(&out[9 * i]));
  return rep;
}
Report matrix_to_quat(const std::vector<RotationMatrix<double>>& R, std::vector<UnitQuaternion<double>>& q,
                      const Options& o) {
  const std::vector<double> in = flat(R);
  std::vector<double> out(4 * R.size());
  const Report rep = matrix_to_quat(in.data(), out.data(), QuatOrder::wxyz, R.size(), o);
  q.resize(R.size());
  for (std::size_t i = 0; i < R.size(); ++i)
    q[i] = UnitQuaternion<double>::make_unchecked(
        Quaterniond::from_wxyz(out[4 * i], out[4 * i + 1], out[4 * i + 2], out[4 * i + 3]));
  return rep;
}
Report quat_to_euler(const std::vector<UnitQuaternion<double>>& q, const EulerSequence& seq,
                     std::vector<Eigen::Vector3d>& angles, const Options& o) {
  const std::vector<double> in = flat(q);
  std::vector<double> out(3 * q.size());
  const Report rep = quat_to_euler(in.data(), QuatOrder::wxyz, seq, out.data(), q.size(), o);
  unflat(out, angles);
  return rep;
}
Report matrix_to_euler(const std::vector<RotationMatrix<double>>& R, const EulerSequence& seq,
                       std::vector<Eigen::Vector3d>& angles, const Options& o) {
  const std::vector<double> in = flat(R);
  std::vector<double> out(3 * R.size());
  const Report rep = matrix_to_euler(in.data(), seq, out.data(), R.size(), o);
  unflat(out, angles);
  return rep;
}
Report euler_to_matrix(const EulerSequence& seq, const std::vector<Eigen::Vector3d>& angles,
                       std::vector<RotationMatrix<double>>& R, const Options& o) {
  const std::vector<double> in = flat(angles);
  std::vector<double> out(9 * angles.size());
  const Report rep = euler_to_matrix(seq, in.data(), out.data(), angles.size(), o);
  R.resize(angles.size());
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> M(&out[9 * i]);
    R[i] = std::isnan(M(0, 0)) ? RotationMatrix<double>() : RotationMatrix<double>::make_unchecked(M);
  }
  return rep;
}
Report rotate(const std::vector<UnitQuaternion<double>>& q, const std::vector<Eigen::Vector3d>& v,
              std::vector<Eigen::Vector3d>& out, const Options& o) {
  if (q.size() != v.size())
    refuse("rotate", std::to_string(q.size()) + " quaternions but " + std::to_string(v.size()) +
                         " vectors; one vector per quaternion is required");
  const std::vector<double> qa = flat(q), va = flat(v);
  std::vector<double> r(3 * q.size());
  const Report rep = rotate(qa.data(), QuatOrder::wxyz, va.data(), r.data(), q.size(), o);
  unflat(r, out);
  return rep;
}

}  // namespace rotkit::batch
