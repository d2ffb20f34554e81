// rotkit._rotkit: what every binding file shares — the integer argument types and their
// casters, and the marshalling of numpy arrays to the batch engine (rotkit/batch.hpp) and back.
// Nothing here loops over elements, checks a rotation or does math: the library does.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "rotkit/batch.hpp"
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

/// The index of an element in an array (as the library's messages name it).
struct Index : Bounded<std::size_t> {
  static constexpr const char* name = "index";
  static constexpr const char* meaning = "";
  static constexpr unsigned long long max = static_cast<unsigned long long>(PTRDIFF_MAX);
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
struct type_caster<rotkit_python_args::Index> : bounded_caster<rotkit_python_args::Index> {};
template <>
struct type_caster<rotkit_python_args::DerivativeOrder> : bounded_caster<rotkit_python_args::DerivativeOrder> {};
}  // namespace pybind11::detail

namespace rotkit_python {

using rotkit::batch::Options;
using rotkit::batch::QuatOrder;
using rotkit::batch::Report;
using Arr = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Status = rotkit::ConversionStatus;
using rotkit_python_args::Axis;
using rotkit_python_args::Count;
using rotkit_python_args::DerivativeOrder;
using rotkit_python_args::Index;
using rotkit_python_args::Seed;
using rotkit_python_args::Threads;

/// The bindings of each area, called from PYBIND11_MODULE (module.cpp).
void def_conversions(py::module_& m);
void def_angles(py::module_& m);
void def_lie(py::module_& m);
void def_estimation(py::module_& m);
void def_identify(py::module_& m);  // bind_identify.cpp

QuatOrder parse_order(const std::string& s);
rotkit::GimbalLockPolicy parse_policy(const std::string& s);

/// The number of elements of width `w` in `a`. @throws invalid_input if the size is not a multiple of w.
std::size_t count(const Arr& a, py::ssize_t w, const char* what);

inline py::array_t<double> empty_out(std::size_t n, py::ssize_t w) {
  return py::array_t<double>({static_cast<py::ssize_t>(n), w});
}

/// Options plus the status and lock arrays the caller asked for.
struct Call {
  Options o;
  py::object status = py::none(), lock = py::none();
  Call(std::size_t n, unsigned threads, bool normalize, bool want_status, bool want_lock);
  /// (out, status, lock, invalid, locked, first_invalid) (module.cpp's file comment).
  py::tuple result(const py::object& out, const Report& r) const;
};

/// first_invalid as Python gets it: -1 if none.
inline long long first_index(const Report& r) {
  return r.first_invalid == SIZE_MAX ? -1LL : static_cast<long long>(r.first_invalid);
}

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

/// Two inputs of n elements each (widths wa, wb) -> out of width wout, by f(a, b, out, n, options).
/// @throws invalid_input naming `who` when the counts differ.
template <typename F>
py::tuple binary(const Arr& a, py::ssize_t wa, const char* a_name, const Arr& b, py::ssize_t wb, const char* b_name,
                 py::ssize_t wout, const char* who, unsigned threads, bool normalize, bool want_status, F f) {
  const std::size_t n = count(a, wa, a_name);
  const std::size_t nb = count(b, wb, b_name);
  if (nb != n)
    throw rotkit::invalid_input(std::string(who) + " needs as many elements in " + b_name + " as in " + a_name +
                                ", got " + std::to_string(nb) + " and " + std::to_string(n));
  auto out = empty_out(n, wout);
  Call c(n, threads, normalize, want_status, false);
  const double *pa = a.data(), *pb = b.data();
  double* po = out.mutable_data();
  Report r;
  {
    const ReleaseGil nogil(n);
    r = f(pa, pb, po, n, c.o);
  }
  return c.result(out, r);
}

/// Refuses row i (xyzw) of `what` with the conversion engine's status and message (the text the
/// CLI and rotkit.Rotation give for it: the measured norm and the remedy), as its exception type.
[[noreturn]] void refuse_quaternion_row(const double* p, std::size_t i, const char* what);

/// (n, 4) xyzw quaternions as the library's type, read by batch::read_quaternions.
/// @throws (refuse_quaternion_row) for the first refused row.
std::vector<rotkit::UnitQuaternion<double>> quats_of(const Arr& q, const char* what);

/// The rows of an (n, 3) array as vectors (a copy).
std::vector<Eigen::Vector3d> vectors_of(const Arr& v, const char* what);

inline std::vector<double> doubles_of(const Arr& a) { return std::vector<double>(a.data(), a.data() + a.size()); }

py::array_t<double> quats_out(const std::vector<rotkit::UnitQuaternion<double>>& q);
py::array_t<double> vectors_out(const std::vector<Eigen::Vector3d>& v);

}  // namespace rotkit_python
