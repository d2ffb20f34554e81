// rotkit._rotkit — the compiled half of the Python module (python/rotkit/ is the other half).
//
// Conventions: docs/CONVENTIONS.md §5a (arrays) and §6 (bad input).
//
// Every array function takes its inputs as C-contiguous float64 numpy arrays of any shape
// whose size is a multiple of the element width (4 for quaternions, 9 for matrices, 3 for
// angles and vectors): such arrays are used in place, anything else (other dtypes, strides,
// lists) is converted once by pybind11's forcecast. The work runs with the GIL released, on
// the batch engine (rotkit/batch.hpp) where it has the operation, otherwise on the scalar
// API in one C++ loop (normalization, slerp at per-element times, nearest rotation, Euler
// rates, magnitudes). Nothing here loops in Python.
//
// Every array function returns a tuple (out, status, lock, invalid, locked, first_invalid):
//   out            float64, flat n × width (the Python layer reshapes it, which costs nothing)
//   status         uint8 n (a batch::Status code per element) or None when not asked for
//   lock           uint8 n (1 = Euler output at gimbal lock) or None when not asked for
//   invalid        number of refused elements (their outputs are NaN)
//   locked         number of Euler outputs at gimbal lock
//   first_invalid  index of the first refused element, -1 if none
// so the Python layer can raise for the first refused element with element_message(), which
// builds the conversion engine's message for it (conversion.hpp: the same text as the CLI).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "rotation_base.hpp"
#include "rules.hpp"
#include "rotkit/batch.hpp"
#include "rotkit/groups.hpp"
#include "rotkit/rotkit.hpp"

namespace py = pybind11;

// ---- integer arguments ------------------------------------------------------------------------
// Every integer that reaches C++ is one of these types, so each binding refuses a bad value at
// once, naming the argument and its accepted range, instead of pybind11's "incompatible function
// arguments" for a value beyond the C++ type (or a silent truncation of 2.5 to 2). Accepted: a
// Python int or anything with __index__ (numpy integers) within [0, max]; bool and non-integral
// values (floats, strings) are a TypeError, as for range() and numpy's shapes.
namespace rotkit_python_args {
template <typename U>
struct Bounded {
  U value = 0;
  operator U() const { return value; }  // NOLINT(google-explicit-constructor): used as the plain integer
};
/// Threads of the batch engine (batch::Options::threads): 0 = every hardware thread.
struct Threads : Bounded<unsigned> {
  static constexpr const char* name = "threads";
  static constexpr const char* meaning = " (0 = every hardware thread)";
  static constexpr unsigned long long max = std::numeric_limits<unsigned>::max();
};
/// A number of rotations to make: at most what an array of n quaternions (32 n bytes) can hold.
struct Count : Bounded<std::size_t> {
  static constexpr const char* name = "n";
  static constexpr const char* meaning = "";
  static constexpr unsigned long long max = static_cast<unsigned long long>(PTRDIFF_MAX) / 32;
};
/// A seed of UniformRotationSampler: any 64-bit unsigned value.
struct Seed : Bounded<std::uint64_t> {
  static constexpr const char* name = "seed";
  static constexpr const char* meaning = "";
  static constexpr unsigned long long max = std::numeric_limits<std::uint64_t>::max();
};

/// A coordinate axis: 0 (x), 1 (y) or 2 (z).
struct Axis : Bounded<int> {
  static constexpr const char* name = "axis";
  static constexpr const char* meaning = " (0 = x, 1 = y, 2 = z)";
  static constexpr unsigned long long max = 2;
};
/// The derivative order of a spline evaluation: 0, 1 or 2. A float with an integral value
/// (1.0) is accepted as that integer, as scipy's RotationSpline accepts it.
struct DerivativeOrder : Bounded<int> {
  static constexpr const char* name = "order";
  static constexpr const char* meaning = " (0 = rotations, 1 = angular velocity, 2 = angular acceleration)";
  static constexpr unsigned long long max = 2;
  static constexpr bool integral_floats = true;
};

template <typename A, typename = void>
struct accepts_integral_floats : std::false_type {};
template <typename A>
struct accepts_integral_floats<A, std::void_t<decltype(A::integral_floats)>> : std::bool_constant<A::integral_floats> {};

/// The value of `src` as an integer in [0, A::max]. @throws py::type_error for a bool or a
/// non-integer; rotkit::invalid_input (InvalidInput, a ValueError) outside the range.
template <typename A>
unsigned long long integer_argument(py::handle src) {
  const auto range = [] {
    return std::string(A::name) + " must be an integer from 0 to " + std::to_string(A::max) + A::meaning;
  };
  if (accepts_integral_floats<A>::value && PyFloat_Check(src.ptr())) {
    const double d = PyFloat_AsDouble(src.ptr());
    if (d == std::floor(d) && d >= 0 && d <= static_cast<double>(A::max)) return static_cast<unsigned long long>(d);
    throw rotkit::invalid_input(range() + ", got " + std::string(py::repr(src)));
  }
  if (PyBool_Check(src.ptr()) || !PyIndex_Check(src.ptr()))
    throw py::type_error(range() + ", got " + std::string(py::str(py::type::handle_of(src).attr("__name__"))) + " " +
                         std::string(py::repr(src)));
  const py::int_ v = py::reinterpret_steal<py::int_>(PyNumber_Index(src.ptr()));
  if (!v) throw py::error_already_set();
  int overflow = 0;
  const long long s = PyLong_AsLongLongAndOverflow(v.ptr(), &overflow);
  if (overflow < 0 || (overflow == 0 && s < 0)) throw rotkit::invalid_input(range() + ", got " + std::string(py::str(py::handle(v))));
  const unsigned long long u = PyLong_AsUnsignedLongLong(v.ptr());
  if (u == static_cast<unsigned long long>(-1) && PyErr_Occurred()) {
    PyErr_Clear();
    throw rotkit::invalid_input(range() + ", got " + std::string(py::str(py::handle(v))));
  }
  if (u > A::max) throw rotkit::invalid_input(range() + ", got " + std::string(py::str(py::handle(v))));
  return u;
}
}  // namespace rotkit_python_args

namespace pybind11::detail {
template <typename A>
struct bounded_caster {
  PYBIND11_TYPE_CASTER(A, const_name("int"));
  bool load(handle src, bool) {
    value.value = static_cast<decltype(value.value)>(rotkit_python_args::integer_argument<A>(src));
    return true;
  }
  static handle cast(const A& a, return_value_policy, handle) { return PyLong_FromUnsignedLongLong(a.value); }
};
template <>
struct type_caster<rotkit_python_args::Threads> : bounded_caster<rotkit_python_args::Threads> {};
template <>
struct type_caster<rotkit_python_args::Count> : bounded_caster<rotkit_python_args::Count> {};
template <>
struct type_caster<rotkit_python_args::Seed> : bounded_caster<rotkit_python_args::Seed> {};
template <>
struct type_caster<rotkit_python_args::Axis> : bounded_caster<rotkit_python_args::Axis> {};
template <>
struct type_caster<rotkit_python_args::DerivativeOrder> : bounded_caster<rotkit_python_args::DerivativeOrder> {};
}  // namespace pybind11::detail

namespace {

using rotkit::batch::Options;
using rotkit::batch::QuatOrder;
using rotkit::batch::Report;
using Arr = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Status = rotkit::ConversionStatus;
using rotkit_python_args::Axis;
using rotkit_python_args::Count;
using rotkit_python_args::DerivativeOrder;
using rotkit_python_args::Seed;
using rotkit_python_args::Threads;

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

QuatOrder parse_order(const std::string& s) {
  if (s == "xyzw") return QuatOrder::xyzw;
  if (s == "wxyz") return QuatOrder::wxyz;
  throw rotkit::invalid_input("quaternion order must be \"xyzw\" (scalar last) or \"wxyz\" (scalar first), got \"" +
                              s + "\"");
}

rotkit::GimbalLockPolicy parse_policy(const std::string& s) {
  if (s == "zero_third") return rotkit::GimbalLockPolicy::zero_third;
  if (s == "zero_first") return rotkit::GimbalLockPolicy::zero_first;
  throw rotkit::invalid_input("gimbal-lock policy must be \"zero_third\" (scipy's) or \"zero_first\" (the lecture's), "
                              "got \"" + s + "\"");
}

/// The number of elements of width `w` in `a`. @throws invalid_input if the size is not a multiple of w.
std::size_t count(const Arr& a, py::ssize_t w, const char* what) {
  const py::ssize_t size = a.size();
  if (size % w != 0)
    throw rotkit::invalid_input(std::string(what) + " must hold a multiple of " + std::to_string(w) +
                                " values (elements of " + std::to_string(w) + "), got " + std::to_string(size));
  return static_cast<std::size_t>(size / w);
}

py::array_t<double> empty_out(std::size_t n, py::ssize_t w) {
  return py::array_t<double>({static_cast<py::ssize_t>(n), w});
}

/// Options plus the status and lock arrays the caller asked for.
struct Call {
  Options o;
  py::object status = py::none(), lock = py::none();
  Call(std::size_t n, unsigned threads, bool normalize, bool want_status, bool want_lock) {
    o.threads = threads;
    o.normalize = normalize;
    if (want_status) {
      py::array_t<std::uint8_t> s(static_cast<py::ssize_t>(n));
      o.status = s.mutable_data();
      status = s;
    }
    if (want_lock) {
      py::array_t<std::uint8_t> l(static_cast<py::ssize_t>(n));
      o.gimbal_lock = l.mutable_data();
      lock = l;
    }
  }
  py::tuple result(const py::object& out, const Report& r) const {
    const long long first = r.first_invalid == SIZE_MAX ? -1LL : static_cast<long long>(r.first_invalid);
    return py::make_tuple(out, status, lock, r.invalid, r.gimbal_lock, first);
  }
};

/// Releases the GIL for its scope when the call has at least 64 elements of work: for a few
/// elements, dropping and re-taking the GIL costs more than the work itself (single rotations
/// are the common call from Python), and no other thread could make use of it meanwhile.
class ReleaseGil {
 public:
  explicit ReleaseGil(std::size_t n) {
    if (n >= 64) release_.emplace();
  }

 private:
  std::optional<py::gil_scoped_release> release_;
};

/// A unary batch operation: `in` of width win -> out of width wout.
template <typename F>
py::tuple unary(const Arr& in, py::ssize_t win, py::ssize_t wout, const char* what, unsigned threads, bool normalize,
                bool want_status, bool want_lock, F f) {
  const std::size_t n = count(in, win, what);
  auto out = empty_out(n, wout);
  Call c(n, threads, normalize, want_status, want_lock);
  const double* pin = in.data();
  double* pout = out.mutable_data();
  Report r;
  {
    const ReleaseGil nogil(n);
    r = f(pin, pout, n, c.o);
  }
  return c.result(out, r);
}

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

/// A per-element loop over the scalar API, for operations the batch engine does not have:
/// body(i) returns the element's status; refused elements are counted like the engine does.
template <typename F>
Report element_loop(std::size_t n, const Options& o, F body) {
  Report r;
  for (std::size_t i = 0; i < n; ++i) {
    const Status s = body(i);
    if (o.status) o.status[i] = static_cast<std::uint8_t>(s);
    if (s != Status::ok) {
      if (r.invalid == 0) r.first_invalid = i;
      ++r.invalid;
    }
  }
  return r;
}

bool finite(const double* p, int k) {
  for (int c = 0; c < k; ++c)
    if (!std::isfinite(p[c])) return false;
  return true;
}

void fill_nan(double* p, int k) {
  for (int c = 0; c < k; ++c) p[c] = nan_value;
}

/// One quaternion read as the batch engine reads it (finite; non-zero; unit within tolerance
/// unless `normalize`).
__attribute__((noinline)) Status read_quat(const double* p, QuatOrder order, bool normalize,
                                          rotkit::UnitQuaternion<double>& q) {
  if (!finite(p, 4)) return Status::non_finite;
  const rotkit::Quaterniond raw = order == QuatOrder::wxyz ? rotkit::Quaterniond::from_wxyz(p[0], p[1], p[2], p[3])
                                                           : rotkit::Quaterniond::from_xyzw(p[0], p[1], p[2], p[3]);
  try {
    q = normalize ? rotkit::UnitQuaternion<double>::normalized(raw) : rotkit::UnitQuaternion<double>::from_quaternion(raw);
  } catch (const rotkit::invalid_quaternion&) {
    return raw.norm() == 0 ? Status::zero_quaternion : Status::non_unit_quaternion;
  }
  return Status::ok;
}

/// The batch engine's conservative clear of an xyzw quaternion: |‖q‖² − 1| <=
/// unit_norm_tolerance, so |‖q‖ − 1| is within the checked constructor's tolerance (false for
/// NaN/Inf). What it does not clear is decided exactly by read_quat.
inline bool clears_unit_xyzw(const double* p) {
  const double s2 = (p[3] * p[3] + p[0] * p[0]) + (p[1] * p[1] + p[2] * p[2]);
  return std::fabs(s2 - 1) <= rotkit::unit_norm_tolerance<double>();
}

/// read_quat(xyzw, normalize = false) without its objects and exceptions on the valid path:
/// a quaternion clears_unit_xyzw clears is taken as given; anything else goes through
/// read_quat, which gives the status.
inline Status read_unit_xyzw(const double* p, rotkit::UnitQuaternion<double>& q) {
  if (clears_unit_xyzw(p)) {
    q = rotkit::UnitQuaternion<double>::make_unchecked(rotkit::Quaterniond::from_xyzw(p[0], p[1], p[2], p[3]));
    return Status::ok;
  }
  return read_quat(p, QuatOrder::xyzw, false, q);
}

void write_quat(double* p, QuatOrder order, const rotkit::UnitQuaternion<double>& q) {
  const Eigen::Vector4d c = order == QuatOrder::wxyz ? q.coeffs_wxyz() : q.coeffs_xyzw();
  for (int k = 0; k < 4; ++k) p[k] = c[k];
}


/// The exception for row i refused with status s (out of line: the messages are built only here).
[[noreturn]] __attribute__((noinline)) void refuse_row(Status s, std::size_t i, const char* what) {
  if (s == Status::non_finite)
    throw rotkit::non_finite_input(std::string(what) + "[" + std::to_string(i) + "] has a NaN or Inf component");
  throw rotkit::invalid_quaternion(std::string(what) + "[" + std::to_string(i) + "] is not a unit quaternion (" +
                                   rotkit::to_string(s) + ")");
}

/// Refuses row i (xyzw) of `what` with the conversion engine's status and message (the text the
/// CLI and rotkit.Rotation give for it: the measured norm and the remedy), as its exception type.
[[noreturn]] __attribute__((noinline)) void refuse_quaternion_row(const double* p, std::size_t i, const char* what) {
  rotkit::ConversionOptions o;
  rotkit::ConvertedRotation<double> rot;
  rotkit::ConversionReport<double> rep;
  rotkit::ConversionDiagnostic<double> diag;
  const rotkit::Representation in = rotkit::Representation::from_name("quat-xyzw");
  const Status s = rotkit::try_read_rotation(in, p, 4, o, rot, rep, &diag);
  rotkit::ConversionOptionNames names;
  names.normalize = "normalize=True";
  const std::string message = std::string(what) + "[" + std::to_string(i) + "]: " +
                              (s == Status::ok ? std::string("refused") : rotkit::conversion_message(in, diag, names));
  if (s == Status::non_finite) throw rotkit::non_finite_input(message);
  throw rotkit::invalid_quaternion(message);
}

/// Row i (xyzw) as a unit quaternion, checked as the batch engine checks it.
/// @throws invalid_quaternion / non_finite_input naming the element.
inline void check_unit_row(const double* p, std::size_t i, const char* what, rotkit::UnitQuaternion<double>& q) {
  const Status s = read_unit_xyzw(p, q);
  if (s != Status::ok) refuse_row(s, i, what);
}

/// (n, 4) xyzw quaternions as the library's type, each through check_unit_row.
std::vector<rotkit::UnitQuaternion<double>> quats_of(const Arr& q, const char* what) {
  const std::size_t n = count(q, 4, what);
  std::vector<rotkit::UnitQuaternion<double>> out(n);
  for (std::size_t i = 0; i < n; ++i) check_unit_row(q.data() + 4 * i, i, what, out[i]);
  return out;
}

std::vector<double> doubles_of(const Arr& a) { return std::vector<double>(a.data(), a.data() + a.size()); }

py::array_t<double> quats_out(const std::vector<rotkit::UnitQuaternion<double>>& q) {
  auto out = empty_out(q.size(), 4);
  double* p = out.mutable_data();
  for (std::size_t i = 0; i < q.size(); ++i) write_quat(p + 4 * i, QuatOrder::xyzw, q[i]);
  return out;
}

py::array_t<double> vectors_out(const std::vector<Eigen::Vector3d>& v) {
  auto out = empty_out(v.size(), 3);
  double* p = out.mutable_data();
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 3; ++k) p[3 * i + k] = v[i][k];
  return out;
}

// ---- the SO(3) Lie tools (so3.hpp) on arrays ------------------------------------------------
// One element per row; quaternions in the caller's order (read as the batch engine reads them),
// tangent vectors τ (radians) in frame-explicit form as so3.hpp documents; Jacobians 3×3
// row-major. A bad element gets the status of its exception and NaN outputs.
enum class LieOp { exp, log, right_jacobian, left_jacobian, right_jacobian_inverse, left_jacobian_inverse, adjoint,
                   plus_right, plus_left, minus_right, minus_left };

struct LieSpec {
  const char* name;
  LieOp op;
  int width_a, width_b, width_out, jacobians;  // width_b = 0: unary
};

constexpr LieSpec lie_specs[] = {
    {"exp", LieOp::exp, 3, 0, 4, 1},
    {"log", LieOp::log, 4, 0, 3, 1},
    {"right_jacobian", LieOp::right_jacobian, 3, 0, 9, 0},
    {"left_jacobian", LieOp::left_jacobian, 3, 0, 9, 0},
    {"right_jacobian_inverse", LieOp::right_jacobian_inverse, 3, 0, 9, 0},
    {"left_jacobian_inverse", LieOp::left_jacobian_inverse, 3, 0, 9, 0},
    {"adjoint", LieOp::adjoint, 4, 0, 9, 0},
    {"plus_right", LieOp::plus_right, 4, 3, 4, 2},
    {"plus_left", LieOp::plus_left, 4, 3, 4, 2},
    {"minus_right", LieOp::minus_right, 4, 4, 3, 2},
    {"minus_left", LieOp::minus_left, 4, 4, 3, 2},
};

const LieSpec& lie_spec(const std::string& name) {
  for (const LieSpec& s : lie_specs)
    if (name == s.name) return s;
  throw rotkit::invalid_input("unknown SO(3) operation \"" + name + "\"");
}

void write_matrix(double* p, const Eigen::Matrix3d& M) {
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) p[3 * row + col] = M(row, col);
}

/// One element of a Lie operation; throws the library's exceptions (lie_status maps them).
/// The quaternion inputs come read into qa, qb by the caller.
void lie_element(const LieSpec& spec, const double* a, const double* b, const rotkit::UnitQuaternion<double>& qa,
                 const rotkit::UnitQuaternion<double>& qb, QuatOrder ord, bool want_jacobians, double* out,
                 double* J1, double* J2) {
  namespace so3 = rotkit::so3;
  using J = so3::Jacobian<double>;
  const Eigen::Vector3d ta(a[0], a[1], a[2]);
  J j1, j2;
  J* p1 = want_jacobians && spec.jacobians >= 1 ? &j1 : nullptr;
  J* p2 = want_jacobians && spec.jacobians >= 2 ? &j2 : nullptr;
  const auto vec_out = [&](const Eigen::Vector3d& v) {
    for (int k = 0; k < 3; ++k) out[k] = v[k];
  };
  switch (spec.op) {
    case LieOp::exp: write_quat(out, ord, so3::exp_quaternion(ta, p1)); break;
    case LieOp::log: vec_out(so3::log(qa, p1)); break;
    case LieOp::right_jacobian: write_matrix(out, so3::right_jacobian(ta)); break;
    case LieOp::left_jacobian: write_matrix(out, so3::left_jacobian(ta)); break;
    case LieOp::right_jacobian_inverse: write_matrix(out, so3::right_jacobian_inverse(ta)); break;
    case LieOp::left_jacobian_inverse: write_matrix(out, so3::left_jacobian_inverse(ta)); break;
    case LieOp::adjoint: write_matrix(out, so3::adjoint(qa)); break;
    case LieOp::plus_right:
      write_quat(out, ord, so3::plus_right(qa, Eigen::Vector3d(b[0], b[1], b[2]), p1, p2));
      break;
    case LieOp::plus_left:
      write_quat(out, ord, so3::plus_left(qa, Eigen::Vector3d(b[0], b[1], b[2]), p1, p2));
      break;
    case LieOp::minus_right: vec_out(so3::minus_right(qa, qb, p1, p2)); break;
    case LieOp::minus_left: vec_out(so3::minus_left(qa, qb, p1, p2)); break;
  }
  if (p1) write_matrix(J1, j1);
  if (p2) write_matrix(J2, j2);
}

/// The status of an element whose operation threw.
Status lie_status(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const rotkit::non_finite_input&) {
    return Status::non_finite;
  } catch (const rotkit::singular_configuration&) {
    return Status::singular;
  } catch (const rotkit::invalid_input&) {
    return Status::overflow;  // a rotation vector beyond the length limit: its angle is undetermined
  }
}

/// Davenport axes from a (3, 3) array (row k is axis k), checked by the library (unit, finite,
/// the second perpendicular to the others). @throws its invalid_input / non_finite_input.
rotkit::DavenportAxes<double> davenport_axes(const Arr& axes, bool intrinsic) {
  if (axes.size() != 9)
    throw rotkit::invalid_input("Davenport angles need 3 axes of 3 components each (shape (3, 3)), got " +
                                std::to_string(axes.size()) + " values");
  const double* p = axes.data();
  return rotkit::DavenportAxes<double>(Eigen::Vector3d(p[0], p[1], p[2]), Eigen::Vector3d(p[3], p[4], p[5]),
                                       Eigen::Vector3d(p[6], p[7], p[8]), intrinsic);
}

/// RotationSpline<double> on xyzw arrays, for the Python RotationSpline.
class Spline {
 public:
  Spline(const Arr& times, const Arr& q) : spline_(doubles_of(times), quats_of(q, "rotations")) {}
  py::array_t<double> evaluate(const Arr& ts, DerivativeOrder order) const {
    const std::vector<double> t = doubles_of(ts);
    if (order == 0) {
      std::vector<rotkit::UnitQuaternion<double>> q;
      {
        py::gil_scoped_release nogil;
        q = spline_.rotations(t);
      }
      return quats_out(q);
    }
    std::vector<Eigen::Vector3d> v;
    {
      py::gil_scoped_release nogil;
      v = order == 1 ? spline_.angular_velocities(t) : spline_.angular_accelerations(t);
    }
    return vectors_out(v);
  }

 private:
  rotkit::RotationSpline<double> spline_;
};
}  // namespace

PYBIND11_MODULE(_rotkit, m) {
  m.doc() = "rotkit's compiled kernels for numpy arrays (use the rotkit package, not this module)";

  // ---- exceptions: rotkit's hierarchy (errors.hpp), rooted in ValueError as scipy's are ----
  static py::exception<rotkit::invalid_input> invalid_input(m, "InvalidInput", PyExc_ValueError);
  static py::exception<rotkit::not_a_rotation> not_a_rotation(m, "NotARotation", invalid_input.ptr());
  static py::exception<rotkit::invalid_quaternion> invalid_quaternion(m, "InvalidQuaternion", invalid_input.ptr());
  static py::exception<rotkit::invalid_euler_sequence> invalid_sequence(m, "InvalidEulerSequence", invalid_input.ptr());
  static py::exception<rotkit::non_finite_input> non_finite(m, "NonFiniteInput", invalid_input.ptr());
  static py::exception<rotkit::singular_configuration> singular(m, "SingularConfiguration", PyExc_ValueError);
  // Python shows the message without the "rotkit::function: " prefix only where the library
  // offers it (message()); what() keeps the function name, which helps in a traceback.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const rotkit::not_a_rotation& e) {
      PyErr_SetString(not_a_rotation.ptr(), e.what());
    } catch (const rotkit::invalid_quaternion& e) {
      PyErr_SetString(invalid_quaternion.ptr(), e.what());
    } catch (const rotkit::invalid_euler_sequence& e) {
      PyErr_SetString(invalid_sequence.ptr(), e.what());
    } catch (const rotkit::non_finite_input& e) {
      PyErr_SetString(non_finite.ptr(), e.what());
    } catch (const rotkit::invalid_input& e) {
      PyErr_SetString(invalid_input.ptr(), e.what());
    } catch (const rotkit::singular_configuration& e) {
      PyErr_SetString(singular.ptr(), e.what());
    }
  });

  m.def("simd_level", [] { return std::string(rotkit::batch::simd_level()); },
        "The instruction set the batch engine runs on (avx512, avx2, sse2 or scalar).");
  m.def("hardware_threads", [] { return std::thread::hardware_concurrency(); });
  m.def(
      "check_threads", [](Threads threads) { return threads; }, py::arg("threads"),
      "threads checked as every binding checks it: an integer from 0 (every hardware thread) to 2^32 − 1; "
      "raises TypeError or InvalidInput (a ValueError) naming the range.");

  m.def(
      "check_sequence",
      [](const std::string& seq) {
        const rotkit::EulerSequence s(seq);
        return py::make_tuple(s.to_string(), s.is_intrinsic(), s.is_proper_euler());
      },
      "Parses an Euler sequence (rotkit's rules, CONVENTIONS §2); raises InvalidEulerSequence with the "
      "library's message.");

  m.def(
      "element_message",
      [](const std::string& representation, const Arr& values, bool normalize) {
        const rotkit::Representation in = rotkit::Representation::from_name(representation);
        rotkit::ConversionOptions o;
        o.normalize = normalize;
        rotkit::ConvertedRotation<double> rot;
        rotkit::ConversionReport<double> rep;
        rotkit::ConversionDiagnostic<double> diag;
        const std::vector<double> v(values.data(), values.data() + values.size());
        const Status s = rotkit::try_read_rotation(in, v.data(), v.size(), o, rot, rep, &diag);
        rotkit::ConversionOptionNames names;
        names.project = "rotkit.native.nearest_rotation";
        names.normalize = "normalize=True";
        names.from = "from";
        return py::make_tuple(static_cast<int>(s), std::string(rotkit::to_string(s)),
                              s == Status::ok ? std::string() : rotkit::conversion_message(in, diag, names));
      },
      "The conversion engine's status and message for one element given as `representation` "
      "(\"quat-xyzw\", \"matrix\", \"rotvec\", \"euler-ZYX\", ...).");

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

  // ---- loops over the scalar API (operations the batch engine does not have) ---------------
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
        const double *pa = q0.data(), *pb = q1.data(), *pt = t.data();
        double* po = out.mutable_data();
        Report r;
        {
          const ReleaseGil nogil(n);
          r = element_loop(n, c.o, [&](std::size_t i) {
            rotkit::UnitQuaternion<double> a, b;
            Status s = read_quat(pa + 4 * i, ord, normalize, a);
            if (s == Status::ok) s = read_quat(pb + 4 * i, ord, normalize, b);
            if (s == Status::ok && !std::isfinite(pt[i])) s = Status::non_finite;
            if (s == Status::ok) {
              try {
                write_quat(po + 4 * i, ord, rotkit::UnitQuaternion<double>::slerp(a, b, pt[i]));
              } catch (const rotkit::invalid_input&) {
                s = Status::overflow;
              }
            }
            if (s != Status::ok) fill_nan(po + 4 * i, 4);
            return s;
          });
        }
        return c.result(out, r);
      },
      py::arg("q0"), py::arg("q1"), py::arg("t"), py::arg("order"), py::arg("normalize"), py::arg("want_status"),
      "UnitQuaternion::slerp(q0_i, q1_i, t_i) per element (the shorter arc).");
  m.def(
      "slerp_keys",
      [](const Arr& key_times, const Arr& key_q, const Arr& key_r, const Arr& t, Threads threads) {
        // scipy's Slerp: key k with times[k] < t <= times[k+1] (the first key for t = times[0]),
        // α = (t − times[k]) / (times[k+1] − times[k]), q = q_k ⊗ exp(α r_k) with r_k =
        // log(q_k⁻¹ q_{k+1}) precomputed. The gather and scaling in one pass here, exp and the
        // product on the batch engine.
        const std::size_t m = count(key_times, 1, "key_times");
        if (m < 2 || count(key_q, 4, "key_q") != m || count(key_r, 3, "key_r") != m - 1)
          throw rotkit::invalid_input("slerp_keys needs m >= 2 key times, m quaternions and m - 1 rotation vectors");
        const std::size_t n = count(t, 1, "t");
        auto out = empty_out(n, 4);
        const double *pt = t.data(), *kt = key_times.data(), *kq = key_q.data(), *kr = key_r.data();
        double* po = out.mutable_data();
        Options o;
        o.threads = threads;
        Report r1;
        {
          const ReleaseGil nogil(n);
          // In blocks that stay in cache: the keys' quaternions are gathered into the output,
          // which the product then overwrites in place (multiply allows out == a).
          constexpr std::size_t block = 4096;
          const std::size_t nbuf = std::min(block, n);  // one time: no 160 kB buffers (mmap'd per call)
          std::vector<double> r(3 * nbuf), e(4 * nbuf);
          for (std::size_t b0 = 0; b0 < n; b0 += block) {
            const std::size_t nb = std::min(block, n - b0);
            for (std::size_t j = 0; j < nb; ++j) {
              const std::size_t i = b0 + j;
              const std::size_t idx = static_cast<std::size_t>(std::lower_bound(kt, kt + m, pt[i]) - kt);
              std::size_t k = idx == 0 ? 0 : idx - 1;
              if (k > m - 2) k = m - 2;
              const double alpha = (pt[i] - kt[k]) / (kt[k + 1] - kt[k]);
              for (int c = 0; c < 3; ++c) r[3 * j + c] = kr[3 * k + c] * alpha;
              for (int c = 0; c < 4; ++c) po[4 * i + c] = kq[4 * k + c];
            }
            // A refused exp (NaN) makes its product refused too: the product's report counts each once.
            (void)rotkit::batch::rotvec_to_quat(r.data(), e.data(), QuatOrder::xyzw, nb, o);
            const Report p = rotkit::batch::multiply(po + 4 * b0, e.data(), QuatOrder::xyzw, po + 4 * b0, nb, o);
            if (p.invalid && r1.invalid == 0) r1.first_invalid = b0 + p.first_invalid;
            r1.invalid += p.invalid;
          }
        }
        const Report& r = r1;
        const long long first = r.first_invalid == SIZE_MAX ? -1LL : static_cast<long long>(r.first_invalid);
        return py::make_tuple(out, py::none(), py::none(), r.invalid, 0, first);
      },
      py::arg("key_times"), py::arg("key_q"), py::arg("key_r"), py::arg("t"), py::arg("threads"),
      "Slerp between keys at many times (see the comment); t within [times[0], times[m-1]].");
  m.def(
      "davenport_to_quat",
      [](const Arr& axes, bool intrinsic, const Arr& angles, const std::string& order, bool want_status) {
        const rotkit::DavenportAxes<double> ax = davenport_axes(axes, intrinsic);
        const QuatOrder ord = parse_order(order);
        return unary(angles, 3, 4, "angles", 1, false, want_status, false,
                     [&](const double* a, double* b, std::size_t n, const Options& o) {
                       return element_loop(n, o, [&](std::size_t i) {
                         const double* e = a + 3 * i;
                         if (!finite(e, 3)) {
                           fill_nan(b + 4 * i, 4);
                           return Status::non_finite;
                         }
                         write_quat(b + 4 * i, ord, rotkit::davenport_to_quaternion(ax, Eigen::Vector3d(e[0], e[1], e[2])));
                         return Status::ok;
                       });
                     });
      },
      py::arg("axes"), py::arg("intrinsic"), py::arg("angles"), py::arg("order"), py::arg("want_status"),
      "davenport_to_quaternion per element (davenport.hpp): axes (3, 3), one per row; angles (n, 3) radians.");
  m.def(
      "quat_to_davenport",
      [](const Arr& q, const std::string& order, const Arr& axes, bool intrinsic, const std::string& policy,
         bool normalize, bool want_status, bool want_lock) {
        const rotkit::DavenportAxes<double> ax = davenport_axes(axes, intrinsic);
        const QuatOrder ord = parse_order(order);
        const auto pol = parse_policy(policy);
        std::size_t locked = 0;
        py::tuple res = unary(q, 4, 3, "q", 1, normalize, want_status, want_lock,
                              [&](const double* a, double* b, std::size_t n, const Options& o) {
                                return element_loop(n, o, [&](std::size_t i) {
                                  rotkit::UnitQuaternion<double> uq;
                                  const Status s = read_quat(a + 4 * i, ord, o.normalize, uq);
                                  bool lock = false;
                                  if (s == Status::ok) {
                                    const auto sol = rotkit::davenport_from_quaternion(uq, ax, pol);
                                    for (int k = 0; k < 3; ++k) b[3 * i + k] = sol.angles[k];
                                    lock = sol.gimbal_lock;
                                    locked += lock ? 1 : 0;
                                  } else {
                                    fill_nan(b + 3 * i, 3);
                                  }
                                  if (o.gimbal_lock) o.gimbal_lock[i] = lock ? 1 : 0;
                                  return s;
                                });
                              });
        return py::make_tuple(res[0], res[1], res[2], res[3], locked, res[5]);  // with the lock count
      },
      py::arg("q"), py::arg("order"), py::arg("axes"), py::arg("intrinsic"), py::arg("policy"), py::arg("normalize"),
      py::arg("want_status"), py::arg("want_lock"),
      "davenport_from_quaternion per element (davenport.hpp): angles (n, 3) radians in its canonical ranges; at "
      "gimbal lock the policy's solution, flagged.");
  m.def(
      "nearest_rotation",
      [](const Arr& M, bool want_status) {
        return unary(M, 9, 9, "M", 1, false, want_status, false,
                     [](const double* a, double* b, std::size_t n, const Options& o) {
                       return element_loop(n, o, [&](std::size_t i) {
                         const double* p = a + 9 * i;
                         double* r = b + 9 * i;
                         Status s = Status::ok;
                         if (!finite(p, 9)) {
                           s = Status::non_finite;
                         } else {
                           Eigen::Matrix3d X;
                           for (int row = 0; row < 3; ++row)
                             for (int col = 0; col < 3; ++col) X(row, col) = p[3 * row + col];
                           try {
                             const auto R = rotkit::RotationMatrix<double>::nearest(X);
                             for (int row = 0; row < 3; ++row)
                               for (int col = 0; col < 3; ++col) r[3 * row + col] = R(row, col);
                           } catch (const rotkit::invalid_input&) {
                             s = Status::projection_failed;
                           }
                         }
                         if (s != Status::ok) fill_nan(r, 9);
                         return s;
                       });
                     });
      },
      py::arg("M"), py::arg("want_status"),
      "RotationMatrix::nearest (the orthogonal polar factor) of each row-major 3×3 matrix.");
  m.def(
      "nearest_rotation_message",
      [](const Arr& M) {
        if (M.size() != 9) throw rotkit::invalid_input("nearest_rotation_message takes one 3×3 matrix");
        Eigen::Matrix3d X;
        for (int row = 0; row < 3; ++row)
          for (int col = 0; col < 3; ++col) X(row, col) = M.data()[3 * row + col];
        (void)rotkit::RotationMatrix<double>::nearest(X);  // throws not_a_rotation with the library's message
        return std::string();
      },
      py::arg("M"));

  // Euler angles with the lock flag and the alternate solution (EulerSolution, euler.hpp).
  m.def(
      "euler_solutions",
      [](const Arr& x, const std::string& input, const std::string& seq, const std::string& policy, bool normalize) {
        const rotkit::EulerSequence s(seq);
        const auto pol = parse_policy(policy);
        const bool matrix = input == "matrix";
        const QuatOrder ord = matrix ? QuatOrder::xyzw : parse_order(input);
        const std::size_t n = count(x, matrix ? 9 : 4, "input");
        auto angles = empty_out(n, 3), alternate = empty_out(n, 3);
        Call c(n, 1, normalize, true, true);
        const double* px = x.data();
        double *pa = angles.mutable_data(), *pb = alternate.mutable_data();
        Report r;
        {
          const ReleaseGil nogil(n);
          r = element_loop(n, c.o, [&](std::size_t i) {
            Status st = Status::ok;
            rotkit::EulerSolution<double> sol;
            c.o.gimbal_lock[i] = 0;
            if (matrix) {
              const double* p = px + 9 * i;
              if (!finite(p, 9)) {
                st = Status::non_finite;
              } else {
                Eigen::Matrix3d M;
                for (int row = 0; row < 3; ++row)
                  for (int col = 0; col < 3; ++col) M(row, col) = p[3 * row + col];
                const auto d = rotkit::RotationMatrix<double>::measure(M);
                if (!d.is_rotation(rotkit::orthonormality_tolerance<double>())) {
                  st = d.determinant_sign < 0 ? Status::reflection : Status::not_a_rotation;
                } else {
                  sol = rotkit::euler_from_rotation_matrix(rotkit::RotationMatrix<double>(M), s, pol);
                }
              }
            } else {
              rotkit::UnitQuaternion<double> q;
              st = read_quat(px + 4 * i, ord, normalize, q);
              if (st == Status::ok) sol = rotkit::euler_from_quaternion(q, s, pol);
            }
            if (st != Status::ok) {
              fill_nan(pa + 3 * i, 3);
              fill_nan(pb + 3 * i, 3);
              return st;
            }
            for (int k = 0; k < 3; ++k) {
              pa[3 * i + k] = sol.angles[k];
              pb[3 * i + k] = sol.alternate[k];
            }
            c.o.gimbal_lock[i] = sol.gimbal_lock ? 1 : 0;
            return st;
          });
        }
        return py::make_tuple(angles, alternate, c.status, c.lock, r.invalid);
      },
      py::arg("x"), py::arg("input"), py::arg("seq"), py::arg("policy"), py::arg("normalize"),
      "Euler angles (euler_from_quaternion / euler_from_rotation_matrix per element) with the lock "
      "flag and the alternate solution; input is \"matrix\" or a quaternion order.");

  // Euler rates <-> angular velocity for every sequence, both frames (euler_rates.hpp).
  m.def(
      "euler_rates",
      [](const std::string& seq, const Arr& angles, const Arr& v, const std::string& frame, bool inverse,
         double tol, bool want_status) {
        const rotkit::EulerSequence s(seq);
        const bool body = frame == "body";
        if (!body && frame != "fixed")
          throw rotkit::invalid_input("frame must be \"body\" (w_B, the moving frame) or \"fixed\" (w_A), got \"" +
                                      frame + "\"");
        if (inverse)
          rotkit::detail::require_rate_tolerance(tol, frame == "fixed" ? "euler_rates_from_angular_velocity_fixed"
                                                                       : "euler_rates_from_angular_velocity_body");
        const std::size_t n = count(angles, 3, "angles");
        if (count(v, 3, "v") != n)
          throw rotkit::invalid_input("euler_rates needs as many vectors as angle triples, got " +
                                      std::to_string(count(v, 3, "v")) + " and " + std::to_string(n));
        auto out = empty_out(n, 3);
        Call c(n, 1, false, want_status, false);
        const double *pa = angles.data(), *pv = v.data();
        double* po = out.mutable_data();
        Report r;
        {
          const ReleaseGil nogil(n);
          r = element_loop(n, c.o, [&](std::size_t i) {
            double* o = po + 3 * i;
            if (!finite(pa + 3 * i, 3) || !finite(pv + 3 * i, 3)) {
              fill_nan(o, 3);
              return Status::non_finite;
            }
            const Eigen::Vector3d a(pa[3 * i], pa[3 * i + 1], pa[3 * i + 2]);
            const Eigen::Vector3d x(pv[3 * i], pv[3 * i + 1], pv[3 * i + 2]);
            Eigen::Vector3d y;
            try {
              if (!inverse) {
                y = body ? rotkit::angular_velocity_from_euler_rates_body(s, a, x)
                         : rotkit::angular_velocity_from_euler_rates_fixed(s, a, x);
              } else {
                const auto res = body ? rotkit::euler_rates_from_angular_velocity_body_status(s, a, x, tol)
                                      : rotkit::euler_rates_from_angular_velocity_fixed_status(s, a, x, tol);
                if (!res.ok) {
                  fill_nan(o, 3);
                  return res.overflow ? Status::overflow : Status::singular;
                }
                y = res.value;
              }
            } catch (const rotkit::invalid_input&) {
              fill_nan(o, 3);
              return Status::overflow;
            }
            for (int k = 0; k < 3; ++k) o[k] = y[k];
            return Status::ok;
          });
        }
        return c.result(out, r);
      },
      py::arg("seq"), py::arg("angles"), py::arg("v"), py::arg("frame"), py::arg("inverse"), py::arg("tol"),
      py::arg("want_status"));
  m.def(
      "euler_rates_message",
      [](const std::string& seq, const Arr& angles, const Arr& v, const std::string& frame, bool inverse, double tol) {
        const rotkit::EulerSequence s(seq);
        if (angles.size() != 3 || v.size() != 3)
          throw rotkit::invalid_input("euler_rates_message takes one angle triple and one vector");
        const Eigen::Vector3d a(angles.data()[0], angles.data()[1], angles.data()[2]);
        const Eigen::Vector3d x(v.data()[0], v.data()[1], v.data()[2]);
        const bool body = frame == "body";
        if (!inverse) {
          (void)(body ? rotkit::angular_velocity_from_euler_rates_body(s, a, x)
                      : rotkit::angular_velocity_from_euler_rates_fixed(s, a, x));
        } else {
          (void)(body ? rotkit::euler_rates_from_angular_velocity_body(s, a, x, tol)
                      : rotkit::euler_rates_from_angular_velocity_fixed(s, a, x, tol));
        }
        return std::string();
      },
      py::arg("seq"), py::arg("angles"), py::arg("v"), py::arg("frame"), py::arg("inverse"), py::arg("tol"),
      "Raises the scalar API's exception for one element of euler_rates (its status and message).");
  // ---- issue 11's functions: mean, spline, alignment, random rotations, MRP -------------------
  m.def(
      "chordal_mean",
      [](const Arr& q, const Arr& weights) {
        // The numpy rows and weights in place (each row checked as quats_of does).
        const std::size_t n = count(q, 4, "rotations");
        const std::size_t nw = static_cast<std::size_t>(weights.size());
        if (nw != n && nw != 0)
          throw rotkit::invalid_input("chordal_mean: got " + std::to_string(n) + " rotations and " +
                                      std::to_string(nw) + " weights; give one weight per rotation");
        const double* rows = q.data();
        const auto coeffs = [rows](std::size_t i) {
          const double* p = rows + 4 * i;
          if (clears_unit_xyzw(p)) return Eigen::Vector4d(p[3], p[0], p[1], p[2]);  // no object on the hot path
          rotkit::UnitQuaternion<double> u;
          check_unit_row(p, i, "rotations", u);
          return u.coeffs_wxyz();
        };
        rotkit::ChordalMean<double> r;
        {
          py::gil_scoped_release nogil;
          r = rotkit::detail::chordal_mean_of(n, coeffs, nw ? weights.data() : nullptr,
                                              rotkit::mean_uniqueness_tolerance<double>());
        }
        return py::make_tuple(quats_out({r.q_mean}), r.unique, r.relative_gap);
      },
      py::arg("q"), py::arg("weights"), "chordal_mean (mean.hpp): (q_mean (1, 4) xyzw, unique, relative_gap).");
  py::class_<Spline>(m, "Spline")
      .def(py::init<const Arr&, const Arr&>(), py::arg("times"), py::arg("q"))
      .def("evaluate", &Spline::evaluate, py::arg("ts"), py::arg("order"));
  m.def(
      "align_vectors",
      [](const Arr& a, const Arr& b, const Arr& weights, bool exact_primary) {
        // align_vectors itself, on the numpy rows in place (alignment.hpp's Observations view:
        // no copy of the vectors); the Python layer has checked the shapes as scipy does.
        const std::size_t n = count(a, 3, "a");
        if (count(b, 3, "b") != n || static_cast<std::size_t>(weights.size()) != n)
          throw rotkit::invalid_input("align_vectors: a, b and weights must have the same number of rows");
        const rotkit::detail::Observations<double> obs{n, a.data(), b.data(), weights.data()};
        rotkit::AlignmentOptions<double> options;
        options.exact_primary = exact_primary;
        rotkit::Alignment<double> r;
        {
          py::gil_scoped_release nogil;
          r = rotkit::detail::align_observations(obs, options);
        }
        auto S = empty_out(3, 3);
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) S.mutable_data()[3 * i + j] = r.sensitivity(i, j);
        return py::make_tuple(quats_out({rotkit::UnitQuaternion<double>::from_rotation_matrix(r.R_AB)}), r.rssd,
                              r.has_sensitivity ? py::object(S) : py::none());
      },
      py::arg("a"), py::arg("b"), py::arg("weights"), py::arg("exact_primary") = false,
      "align_vectors (alignment.hpp): (q_AB (1, 4) xyzw, rssd, sensitivity (3, 3) or None in exact_primary mode).");
  m.def(
      "triad",
      [](const Arr& a, const Arr& b) {
        if (a.size() != 6 || b.size() != 6)
          throw rotkit::invalid_input("triad takes two vectors in each frame (shape (2, 3) each), got " +
                                      std::to_string(a.size()) + " and " + std::to_string(b.size()) + " values");
        const double *pa = a.data(), *pb = b.data();
        const std::array<Eigen::Vector3d, 2> va{Eigen::Vector3d(pa[0], pa[1], pa[2]), Eigen::Vector3d(pa[3], pa[4], pa[5])};
        const std::array<Eigen::Vector3d, 2> vb{Eigen::Vector3d(pb[0], pb[1], pb[2]), Eigen::Vector3d(pb[3], pb[4], pb[5])};
        return quats_out({rotkit::UnitQuaternion<double>::from_rotation_matrix(rotkit::triad<double>(va, vb))});
      },
      py::arg("a"), py::arg("b"), "triad (alignment.hpp): q_AB (1, 4) xyzw with R_AB b_B[0] ∥ a_A[0].");
  m.def(
      "shortest_rotation",
      [](const Arr& from, const Arr& to) {
        const std::size_t n = count(from, 3, "from_B");
        if (count(to, 3, "to_A") != n)
          throw rotkit::invalid_input("shortest_rotation needs as many to_A vectors as from_B vectors, got " +
                                      std::to_string(count(to, 3, "to_A")) + " and " + std::to_string(n));
        std::vector<rotkit::UnitQuaternion<double>> q(n);
        const double *pf = from.data(), *pt = to.data();
        for (std::size_t i = 0; i < n; ++i) {
          try {
            q[i] = rotkit::shortest_rotation(Eigen::Vector3d(pf[3 * i], pf[3 * i + 1], pf[3 * i + 2]),
                                             Eigen::Vector3d(pt[3 * i], pt[3 * i + 1], pt[3 * i + 2]));
          } catch (const rotkit::non_finite_input& e) {
            throw rotkit::non_finite_input("element " + std::to_string(i) + ": " + e.what());
          } catch (const rotkit::invalid_input& e) {
            throw rotkit::invalid_input("element " + std::to_string(i) + ": " + e.what());
          }
        }
        return quats_out(q);
      },
      py::arg("from_B"), py::arg("to_A"),
      "shortest_rotation (alignment.hpp) per row: q_AB (n, 4) xyzw, canonical, taking from_B's direction onto to_A's.");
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
  m.def(
      "so3",
      [](const std::string& name, const Arr& a, const Arr& b, const std::string& order, bool normalize,
         bool want_jacobians, bool raise_errors, const std::string& a_name, const std::string& b_name) {
        const LieSpec& spec = lie_spec(name);
        const QuatOrder ord = parse_order(order);
        const std::size_t n = count(a, spec.width_a, a_name.c_str());
        const std::size_t nb = spec.width_b ? count(b, spec.width_b, b_name.c_str()) : n;
        // numpy's broadcasting of the element axis: equal counts, or one of them 1 (then the
        // result has the other count, 0 included: one element with none gives none).
        if (nb != n && nb != 1 && n != 1)
          throw rotkit::invalid_input(std::string(spec.name) + ": " + a_name + " has " + std::to_string(n) +
                                      " elements and " + b_name + " " + std::to_string(nb) +
                                      "; they broadcast only when the counts are equal or one of them is 1");
        const std::size_t m = n == 1 ? nb : n;
        const bool jac = want_jacobians && spec.jacobians > 0;
        auto out = empty_out(m, spec.width_out);
        py::array_t<double> J1 = empty_out(jac ? m : 0, 9), J2 = empty_out(jac && spec.jacobians > 1 ? m : 0, 9);
        py::array_t<std::uint8_t> status(static_cast<py::ssize_t>(m));
        const double *pa = a.data(), *pb = spec.width_b ? b.data() : nullptr;
        double *po = out.mutable_data(), *p1 = J1.mutable_data(), *p2 = J2.mutable_data();
        Options o;
        o.status = status.mutable_data();
        Report r;
        {
          std::optional<py::gil_scoped_release> nogil;
          if (!raise_errors) nogil.emplace();  // raising builds Python exceptions: keep the GIL
          r = element_loop(m, o, [&](std::size_t i) {
            const double* ea = pa + (n == 1 ? 0 : i) * spec.width_a;
            const double* eb = pb ? pb + (nb == 1 ? 0 : i) * spec.width_b : nullptr;
            double* eo = po + spec.width_out * i;
            double* e1 = jac ? p1 + 9 * i : nullptr;
            double* e2 = jac && spec.jacobians > 1 ? p2 + 9 * i : nullptr;
            const auto fail = [&](Status st) {
              fill_nan(eo, spec.width_out);
              if (e1) fill_nan(e1, 9);
              if (e2) fill_nan(e2, 9);
              return st;
            };
            rotkit::UnitQuaternion<double> qa, qb;
            if (raise_errors) {  // one element, for its message: the library's checks throw
              // An operand the library refuses is named in the message (the library's own text
              // follows: the measured norm and the remedy), with the exception's type kept.
              const auto quat = [&](const double* p, const std::string& operand) {
                const auto raw = ord == QuatOrder::wxyz ? rotkit::Quaterniond::from_wxyz(p[0], p[1], p[2], p[3])
                                                        : rotkit::Quaterniond::from_xyzw(p[0], p[1], p[2], p[3]);
                try {
                  return normalize ? rotkit::UnitQuaternion<double>::normalized(raw)
                                   : rotkit::UnitQuaternion<double>::from_quaternion(raw);
                } catch (const rotkit::non_finite_input& e) {
                  throw rotkit::non_finite_input(operand + ": " + e.what());
                } catch (const rotkit::invalid_quaternion& e) {
                  throw rotkit::invalid_quaternion(operand + ": " + e.what());
                }
              };
              if (spec.width_a == 4) qa = quat(ea, a_name);
              if (spec.width_b == 4) qb = quat(eb, b_name);
              lie_element(spec, ea, eb, qa, qb, ord, jac, eo, e1, e2);
              return Status::ok;
            }
            if (!finite(ea, spec.width_a) || (eb && !finite(eb, spec.width_b))) return fail(Status::non_finite);
            Status st = spec.width_a == 4 ? read_quat(ea, ord, normalize, qa) : Status::ok;
            if (st == Status::ok && spec.width_b == 4) st = read_quat(eb, ord, normalize, qb);
            if (st != Status::ok) return fail(st);
            try {
              lie_element(spec, ea, eb, qa, qb, ord, jac, eo, e1, e2);
            } catch (...) {
              return fail(lie_status(std::current_exception()));
            }
            return Status::ok;
          });
        }
        const long long first = r.first_invalid == SIZE_MAX ? -1LL : static_cast<long long>(r.first_invalid);
        return py::make_tuple(out, jac ? py::object(J1) : py::none(),
                              jac && spec.jacobians > 1 ? py::object(J2) : py::none(), status, r.invalid, first);
      },
      py::arg("name"), py::arg("a"), py::arg("b"), py::arg("order"), py::arg("normalize"), py::arg("want_jacobians"),
      py::arg("raise_errors"), py::arg("a_name") = "a", py::arg("b_name") = "b",
      "The SO(3) tools of so3.hpp per element: (out, J1 or None, J2 or None, status, invalid, first_invalid). "
      "The operands broadcast as numpy's element axis does (counts equal, or one of them 1); a_name and b_name "
      "name them in messages.");

  // ---- rotation point groups and the reduction by them (groups.hpp) -------------------------
  m.def(
      "point_group",
      [](const std::string& kind, Count n, Axis axis) {
        rotkit::PointGroup g;
        if (kind == "C") g = rotkit::PointGroup::cyclic;
        else if (kind == "D") g = rotkit::PointGroup::dihedral;
        else if (kind == "T") g = rotkit::PointGroup::tetrahedral;
        else if (kind == "O") g = rotkit::PointGroup::octahedral;
        else if (kind == "I") g = rotkit::PointGroup::icosahedral;
        else throw rotkit::invalid_input("point group kind must be \"C\", \"D\", \"T\", \"O\" or \"I\", got \"" + kind + "\"");
        std::vector<rotkit::UnitQuaternion<double>> q;
        {
          const ReleaseGil nogil(n);
          q = rotkit::point_group(g, n, axis);
        }
        return quats_out(q);
      },
      py::arg("kind"), py::arg("n"), py::arg("axis"),
      "point_group (groups.hpp): the elements of C_n, D_n (n-fold axis along axis 0, 1 or 2), T, O or I as "
      "canonical xyzw quaternions, (m, 4).");
  m.def(
      "reduce_by_groups",
      [](const Arr& left, const Arr& p, const Arr& right) {
        // Each input row checked as the batch engine checks it (a non-unit row is refused with
        // the conversion engine's message naming the operand and its index).
        const auto rows = [](const Arr& a, const char* what) {
          const std::size_t n = count(a, 4, what);
          std::vector<rotkit::UnitQuaternion<double>> out(n);
          for (std::size_t i = 0; i < n; ++i)
            if (read_unit_xyzw(a.data() + 4 * i, out[i]) != Status::ok) refuse_quaternion_row(a.data() + 4 * i, i, what);
          return out;
        };
        const auto L = rows(left, "left"), R = rows(right, "right");
        const std::size_t n = count(p, 4, "rotations");
        const double* pp = p.data();
        for (std::size_t i = 0; i < n; ++i) {  // checked before the work (and without the GIL released)
          rotkit::UnitQuaternion<double> q;
          if (read_unit_xyzw(pp + 4 * i, q) != Status::ok) refuse_quaternion_row(pp + 4 * i, i, "rotations");
        }
        auto out = empty_out(n, 4);
        py::array_t<std::int64_t> il(static_cast<py::ssize_t>(n)), ir(static_cast<py::ssize_t>(n));
        double* po = out.mutable_data();
        std::int64_t *pl = il.mutable_data(), *pr = ir.mutable_data();
        {
          const ReleaseGil nogil(n * std::max<std::size_t>(1, L.size()) * std::max<std::size_t>(1, R.size()));
          for (std::size_t i = 0; i < n; ++i) {
            rotkit::UnitQuaternion<double> q;
            (void)read_unit_xyzw(pp + 4 * i, q);
            const auto r = rotkit::reduce_by_groups(L, q, R);
            write_quat(po + 4 * i, QuatOrder::xyzw, r.q);
            pl[i] = static_cast<std::int64_t>(r.left);
            pr[i] = static_cast<std::int64_t>(r.right);
          }
        }
        return py::make_tuple(out, il, ir);
      },
      py::arg("left"), py::arg("p"), py::arg("right"),
      "reduce_by_groups (groups.hpp) per row of p: (q (n, 4) xyzw, left indices (n,), right indices (n,)); an "
      "empty left or right stands for the identity.");

  {
    // The status codes and their names, from the library (conversion.hpp), not copied.
    py::dict names;
    for (int code = 0; code < 256; ++code) {
      const std::string name = rotkit::to_string(static_cast<Status>(code));
      if (name == "unknown") break;
      names[py::int_(code)] = name;
    }
    m.attr("status_names") = names;
  }
  m.attr("euler_rate_lock_tolerance") = rotkit::euler_rate_lock_tolerance<double>();
  m.attr("gimbal_lock_tolerance") = rotkit::gimbal_lock_tolerance<double>();
  m.attr("orthonormality_tolerance") = rotkit::orthonormality_tolerance<double>();
  m.attr("unit_norm_tolerance") = rotkit::unit_norm_tolerance<double>();

  // rotkit.Rotation's C base (its storage and single-rotation fast paths): raw C API, see there.
  if (rotkit_python::add_rotation_base(m.ptr()) != 0) throw py::error_already_set();
  rotkit_python::def_rules(m);  // the library's rules for the Python package (rules.cpp)
}
