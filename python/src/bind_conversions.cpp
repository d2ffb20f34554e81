// rotkit._rotkit: the conversions of the batch engine (rotkit/batch.hpp) on numpy arrays, and
// slerp (two quaternions, or between keys).
#include <string>

#include "marshal.hpp"

namespace rotkit_python {
namespace {

/// A batch function from quaternions in either order to `wout` values per element, and one to
/// quaternions from `win` values per element (batch.hpp's two argument orders).
using FromQuatFn = Report (*)(const double*, QuatOrder, double*, std::size_t, const Options&);
using ToQuatFn = Report (*)(const double*, double*, QuatOrder, std::size_t, const Options&);

/// Binds f as name(q, order, normalize, threads, want_status) -> the result tuple.
void def_from_quat(py::module_& m, const char* name, py::ssize_t wout, FromQuatFn f, const char* doc) {
  m.def(
      name,
      [f, wout](const Arr& q, const std::string& order, bool normalize, Threads threads, bool want_status) {
        const QuatOrder ord = parse_order(order);
        return unary(q, 4, wout, "q", threads, normalize, want_status, false,
                     [f, ord](const double* a, double* b, std::size_t n, const Options& o) { return f(a, ord, b, n, o); });
      },
      py::arg("q"), py::arg("order"), py::arg("normalize"), py::arg("threads"), py::arg("want_status"), doc);
}

/// Binds f as name(<in_name>, order, threads, want_status) -> the result tuple.
void def_to_quat(py::module_& m, const char* name, py::ssize_t win, const char* in_name, ToQuatFn f, const char* doc) {
  m.def(
      name,
      [f, win, in_name](const Arr& x, const std::string& order, Threads threads, bool want_status) {
        const QuatOrder ord = parse_order(order);
        return unary(x, win, 4, in_name, threads, false, want_status, false,
                     [f, ord](const double* a, double* b, std::size_t n, const Options& o) { return f(a, b, ord, n, o); });
      },
      py::arg(in_name), py::arg("order"), py::arg("threads"), py::arg("want_status"), doc);
}

}  // namespace

void def_conversions(py::module_& m) {
  // ---- the batch engine -------------------------------------------------------------------
  def_from_quat(m, "quat_to_matrix", 9, &rotkit::batch::quat_to_matrix, "batch::quat_to_matrix.");
  def_to_quat(m, "matrix_to_quat", 9, "R", &rotkit::batch::matrix_to_quat, "batch::matrix_to_quat.");
  m.def(
      "euler_to_matrix",
      [](const std::string& seq, const Arr& angles, Threads threads, bool want_status) {
        const rotkit::EulerSequence s(seq);
        return unary(angles, 3, 9, "angles", threads, false, want_status, false,
                     [s](const double* a, double* b, std::size_t n, const Options& o) {
                       return rotkit::batch::euler_to_matrix(s, a, b, n, o);
                     });
      },
      py::arg("seq"), py::arg("angles"), py::arg("threads"), py::arg("want_status"));
  m.def(
      "euler_to_quat",
      [](const std::string& seq, const Arr& angles, const std::string& order, Threads threads, bool want_status) {
        const rotkit::EulerSequence s(seq);
        const QuatOrder ord = parse_order(order);
        return unary(angles, 3, 4, "angles", threads, false, want_status, false,
                     [s, ord](const double* a, double* b, std::size_t n, const Options& o) {
                       return rotkit::batch::euler_to_quat(s, a, b, ord, n, o);
                     });
      },
      py::arg("seq"), py::arg("angles"), py::arg("order"), py::arg("threads"), py::arg("want_status"));
  m.def(
      "matrix_to_euler",
      [](const Arr& R, const std::string& seq, const std::string& policy, Threads threads, bool want_status,
         bool want_lock) {
        const rotkit::EulerSequence s(seq);
        const auto pol = parse_policy(policy);
        return unary(R, 9, 3, "R", threads, false, want_status, want_lock,
                     [s, pol](const double* a, double* b, std::size_t n, Options o) {
                       o.policy = pol;
                       return rotkit::batch::matrix_to_euler(a, s, b, n, o);
                     });
      },
      py::arg("R"), py::arg("seq"), py::arg("policy"), py::arg("threads"), py::arg("want_status"),
      py::arg("want_lock"));
  m.def(
      "quat_to_euler",
      [](const Arr& q, const std::string& order, const std::string& seq, const std::string& policy, bool normalize,
         Threads threads, bool want_status, bool want_lock) {
        const rotkit::EulerSequence s(seq);
        const QuatOrder ord = parse_order(order);
        const auto pol = parse_policy(policy);
        return unary(q, 4, 3, "q", threads, normalize, want_status, want_lock,
                     [s, ord, pol](const double* a, double* b, std::size_t n, Options o) {
                       o.policy = pol;
                       return rotkit::batch::quat_to_euler(a, ord, s, b, n, o);
                     });
      },
      py::arg("q"), py::arg("order"), py::arg("seq"), py::arg("policy"), py::arg("normalize"), py::arg("threads"),
      py::arg("want_status"), py::arg("want_lock"));
  def_to_quat(m, "rotvec_to_quat", 3, "r", &rotkit::batch::rotvec_to_quat, "batch::rotvec_to_quat.");
  def_from_quat(m, "quat_to_rotvec", 3, &rotkit::batch::quat_to_rotvec, "batch::quat_to_rotvec.");
  m.def(
      "rotvec_to_matrix",
      [](const Arr& r, Threads threads, bool want_status) {
        return unary(r, 3, 9, "r", threads, false, want_status, false,
                     [](const double* a, double* b, std::size_t n, const Options& o) {
                       return rotkit::batch::rotvec_to_matrix(a, b, n, o);
                     });
      },
      py::arg("r"), py::arg("threads"), py::arg("want_status"));
  m.def(
      "matrix_to_rotvec",
      [](const Arr& R, Threads threads, bool want_status) {
        return unary(R, 9, 3, "R", threads, false, want_status, false,
                     [](const double* a, double* b, std::size_t n, const Options& o) {
                       return rotkit::batch::matrix_to_rotvec(a, b, n, o);
                     });
      },
      py::arg("R"), py::arg("threads"), py::arg("want_status"));
  m.def(
      "multiply",
      [](const Arr& a, const Arr& b, const std::string& order, bool normalize, Threads threads, bool want_status) {
        const QuatOrder ord = parse_order(order);
        const std::size_t n = count(a, 4, "a");
        if (count(b, 4, "b") != n)
          throw rotkit::invalid_input("multiply needs as many quaternions in b as in a, got " +
                                      std::to_string(count(b, 4, "b")) + " and " + std::to_string(n));
        auto out = empty_out(n, 4);
        Call c(n, threads, normalize, want_status, false);
        const double *pa = a.data(), *pb = b.data();
        double* po = out.mutable_data();
        Report r;
        {
          const ReleaseGil nogil(n);
          r = rotkit::batch::multiply(pa, pb, ord, po, n, c.o);
        }
        return c.result(out, r);
      },
      py::arg("a"), py::arg("b"), py::arg("order"), py::arg("normalize"), py::arg("threads"), py::arg("want_status"));
  m.def(
      "rotate",
      [](const Arr& q, const std::string& order, const Arr& v, bool normalize, Threads threads, bool want_status) {
        const QuatOrder ord = parse_order(order);
        const std::size_t n = count(q, 4, "q");
        if (count(v, 3, "v") != n)
          throw rotkit::invalid_input("rotate needs as many vectors as quaternions, got " +
                                      std::to_string(count(v, 3, "v")) + " and " + std::to_string(n));
        auto out = empty_out(n, 3);
        Call c(n, threads, normalize, want_status, false);
        const double *pq = q.data(), *pv = v.data();
        double* po = out.mutable_data();
        Report r;
        {
          const ReleaseGil nogil(n);
          r = rotkit::batch::rotate(pq, ord, pv, po, n, c.o);
        }
        return c.result(out, r);
      },
      py::arg("q"), py::arg("order"), py::arg("v"), py::arg("normalize"), py::arg("threads"), py::arg("want_status"));
  m.def(
      "require_finite_vector",
      [](const Arr& v, Index index, const std::string& what) {
        if (v.size() != 3)
          throw rotkit::invalid_input("require_finite_vector takes one vector (3 values), got " +
                                      std::to_string(v.size()));
        rotkit::batch::require_finite_vector(v.data(), index, what.c_str());
      },
      py::arg("v"), py::arg("index"), py::arg("what"),
      "batch::require_finite_vector: raises NonFiniteInput, the library's message naming what[index] and its "
      "components, if the vector v (3 values) has a NaN or Inf component; else returns None.");
  m.def(
      "slerp",
      [](const Arr& q0, const Arr& q1, const std::string& order, double t, bool normalize, Threads threads,
         bool want_status) {
        const QuatOrder ord = parse_order(order);
        const std::size_t n = count(q0, 4, "q0");
        if (count(q1, 4, "q1") != n)
          throw rotkit::invalid_input("slerp needs as many quaternions in q1 as in q0, got " +
                                      std::to_string(count(q1, 4, "q1")) + " and " + std::to_string(n));
        auto out = empty_out(n, 4);
        Call c(n, threads, normalize, want_status, false);
        const double *pa = q0.data(), *pb = q1.data();
        double* po = out.mutable_data();
        Report r;
        {
          const ReleaseGil nogil(n);
          r = rotkit::batch::slerp(pa, pb, ord, t, po, n, c.o);
        }
        return c.result(out, r);
      },
      py::arg("q0"), py::arg("q1"), py::arg("order"), py::arg("t"), py::arg("normalize"), py::arg("threads"),
      py::arg("want_status"));

  // ---- normalization and slerp -------------------------------------------------------------
  m.def(
      "normalize_quat",
      [](const Arr& q, Threads threads, bool want_status) {
        // xyzw in and out (the Python layer's order).
        return unary(q, 4, 4, "q", threads, true, want_status, false,
                     [](const double* a, double* b, std::size_t n, const Options& o) {
                       return rotkit::batch::normalize_quat(a, QuatOrder::xyzw, b, n, o);
                     });
      },
      py::arg("q"), py::arg("threads"), py::arg("want_status"),
      "batch::normalize_quat for xyzw quaternions: q / ‖q‖ as UnitQuaternion::normalized (scaled, so huge "
      "and tiny norms are exact); zero and non-finite quaternions are refused.");
  m.def(
      "slerp_at",
      [](const Arr& q0, const Arr& q1, const Arr& t, const std::string& order, bool normalize, bool want_status) {
        const QuatOrder ord = parse_order(order);
        const std::size_t n = count(q0, 4, "q0");
        if (count(q1, 4, "q1") != n || count(t, 1, "t") != n)
          throw rotkit::invalid_input("slerp_at needs as many quaternions in q0 and q1 as times");
        auto out = empty_out(n, 4);
        Call c(n, 1, normalize, want_status, false);
        Report r;
        {
          const ReleaseGil nogil(n);
          r = rotkit::batch::slerp(q0.data(), q1.data(), ord, t.data(), out.mutable_data(), n, c.o);
        }
        return c.result(out, r);
      },
      py::arg("q0"), py::arg("q1"), py::arg("t"), py::arg("order"), py::arg("normalize"), py::arg("want_status"),
      "batch::slerp at per-element times: UnitQuaternion::slerp(q0_i, q1_i, t_i) (the shorter arc).");
  m.def(
      "slerp_keys",
      [](const Arr& key_times, const Arr& key_q, const Arr& key_r, const Arr& t, Threads threads) {
        // scipy's Slerp between the keys (batch::slerp_keys); key_r holds the keys' log(q_k⁻¹ q_{k+1}).
        const std::size_t m = count(key_times, 1, "key_times");
        if (count(key_q, 4, "key_q") != m || count(key_r, 3, "key_r") + 1 != m)
          throw rotkit::invalid_input("slerp_keys needs m >= 2 key times, m quaternions and m - 1 rotation vectors");
        const std::size_t n = count(t, 1, "t");
        auto out = empty_out(n, 4);
        const double *pt = t.data(), *kt = key_times.data(), *kq = key_q.data(), *kr = key_r.data();
        double* po = out.mutable_data();
        Options o;
        o.threads = threads;
        Report r;
        {
          const ReleaseGil nogil(n);
          r = rotkit::batch::slerp_keys(kt, kq, kr, m, QuatOrder::xyzw, pt, po, n, o);
        }
        return py::make_tuple(out, py::none(), py::none(), r.invalid, 0, first_index(r));
      },
      py::arg("key_times"), py::arg("key_q"), py::arg("key_r"), py::arg("t"), py::arg("threads"),
      "batch::slerp_keys (scipy's Slerp between keys) for xyzw keys; t within [times[0], times[m-1]].");
  m.def(
      "random_quats",
      [](Count n, Seed seed, Threads threads) {
        auto out = empty_out(n, 4);  // written in place: the stream of UniformRotationSampler(seed)
        double* p = out.mutable_data();
        {
          py::gil_scoped_release nogil;
          rotkit::UniformRotationSampler sampler(seed);
          Options o;
          o.threads = threads;
          rotkit::batch::random_quaternions(sampler, p, QuatOrder::xyzw, n, o);
        }
        return out;
      },
      py::arg("n"), py::arg("seed"), py::arg("threads"),
      "n Haar-uniform rotations of UniformRotationSampler(seed) (batch::random_quaternions), xyzw, canonical.");
  def_from_quat(m, "magnitude", 1, &rotkit::batch::quat_to_angle,
                "The rotation angle in [0, π] of each quaternion (batch::quat_to_angle): the length of its "
                "rotation vector.");
  def_from_quat(m, "quat_to_mrp", 3, &rotkit::batch::quat_to_mrp, "batch::quat_to_mrp: the MRP of the canonical quaternion, ‖p‖ <= 1.");
  def_to_quat(m, "mrp_to_quat", 3, "p", &rotkit::batch::mrp_to_quat, "batch::mrp_to_quat: the canonical quaternion of any finite MRP (‖p‖ > 1 through its shadow).");
}

}  // namespace rotkit_python
