// rotkit._rotkit.RotationBase: the C base class of rotkit.Rotation. It holds the quaternions
// and runs, without a Python frame, the methods most often called on one rotation.
//
// Why the CPython C API here, not pybind11: for a single rotation the call *is* the cost.
// scipy's Rotation is a Cython class (as_quat ~0.8 µs, magnitude ~0.35 µs on this machine's
// cores); a pybind11 call with a numpy argument and result costs ~0.45 µs before any work and
// a Python method frame adds ~0.05 µs, while a method of a C type that reads its own fields
// and makes its result with numpy's C API costs ~0.06–0.2 µs (docs/python.md has the numbers).
//
// Only the fast path lives here: one rotation, arguments as scipy users write them (a 1-D
// float64 array or a list/tuple of numbers; for matrices a (3, 3) array or nested lists). It
// calls the same batch function (rotkit/batch.hpp) as the general path, on one element, so
// the results are the same bits. Everything else (stacks, other argument types, shapes or
// keywords, and every refused element, so that errors and their messages come from one place)
// goes unchanged to the general path: the Python method of the same name with a leading
// underscore (rotkit/_rotation.py), which also holds the methods' documentation of behaviour.
//
// Conventions: docs/CONVENTIONS.md §5a (scipy's scalar-last quaternions in the Python layer).
//
// Why one file of ~600 lines: it is one C type — its slots, its method table and the fast path
// of each method, which share the type's private layout and argument readers; split, each part
// would need that layout exported. The math is the batch engine's, one call per method, degrees
// included (batch::deg_to_rad_by_double_factor, numpy's rule, as the general path scales them).

#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <structmember.h>
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>

#include <cstddef>
#include <cstring>
#include <exception>
#include <string>
#include <string_view>

#include "rotation_base.hpp"
#include "rotkit/batch.hpp"
#include "rotkit/euler.hpp"
#include "rotkit/rotation_matrix.hpp"
#include "rotkit/tolerances.hpp"

namespace {

using rotkit::batch::QuatOrder;
using rotkit::batch::Report;
constexpr QuatOrder xyzw = QuatOrder::xyzw;

struct RotationBase {
  PyObject_HEAD
  PyObject* quat;  // (N, 4) C-contiguous float64 numpy array of unit quaternions (x, y, z, w)
  char single;     // a single rotation (N == 1) rather than a stack
};

RotationBase* base(PyObject* self) { return reinterpret_cast<RotationBase*>(self); }

PyTypeObject* base_type = nullptr;

/// The general paths' names, interned once.
struct GeneralPaths {
  PyObject *from_quat, *as_quat, *from_matrix, *as_matrix, *from_rotvec, *as_rotvec, *from_euler, *as_euler, *apply,
      *mul, *inv, *magnitude, *from_mrp, *as_mrp;
} general_paths;

/// self.<name>(*args, **kwargs) with the arguments exactly as received (vectorcall layout).
PyObject* general(PyObject* name, PyObject* self, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  const Py_ssize_t nkw = kwnames ? PyTuple_GET_SIZE(kwnames) : 0;
  PyObject* stack[8];
  if (1 + nargs + nkw > 8) {  // more arguments than any method takes: let the general path say so
    PyObject* method = PyObject_GetAttr(self, name);
    if (!method) return nullptr;
    PyObject* result = PyObject_Vectorcall(method, args, static_cast<std::size_t>(nargs), kwnames);
    Py_DECREF(method);
    return result;
  }
  stack[0] = self;
  for (Py_ssize_t i = 0; i < nargs + nkw; ++i) stack[1 + i] = args[i];
  return PyObject_VectorcallMethod(name, stack, static_cast<std::size_t>(1 + nargs), kwnames);
}

PyObject* general0(PyObject* name, PyObject* self) { return general(name, self, nullptr, 0, nullptr); }
PyObject* general1(PyObject* name, PyObject* self, PyObject* arg) { return general(name, self, &arg, 1, nullptr); }

/// Binds vectorcall arguments to the parameters `names` (positional or by keyword); unbound
/// ones stay nullptr. false for anything else (too many, unknown or repeated keywords): the
/// general path then raises Python's TypeError for it.
template <std::size_t K>
bool bind(PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames, const char* const (&names)[K],
          PyObject* (&out)[K]) {
  for (auto& o : out) o = nullptr;
  if (nargs > static_cast<Py_ssize_t>(K)) return false;
  for (Py_ssize_t i = 0; i < nargs; ++i) out[i] = args[i];
  const Py_ssize_t nkw = kwnames ? PyTuple_GET_SIZE(kwnames) : 0;
  for (Py_ssize_t j = 0; j < nkw; ++j) {
    PyObject* key = PyTuple_GET_ITEM(kwnames, j);
    std::size_t k = 0;
    while (k < K && PyUnicode_CompareWithASCIIString(key, names[k]) != 0) ++k;
    if (k == K || out[k]) return false;
    out[k] = args[nargs + j];
  }
  return true;
}

/// The truth value of an optional flag (absent: false). false with `ok` cleared when it has
/// none (a numpy array, say): the general path raises numpy's error for it.
bool flag(PyObject* o, bool& ok) {
  if (!o) return false;
  const int t = PyObject_IsTrue(o);
  if (t < 0) {
    PyErr_Clear();
    ok = false;
  }
  return t > 0;
}

/// A Python float or int (bool included) as np.asarray(..., float64) converts it.
bool number(PyObject* o, double& x) {
  if (PyFloat_Check(o)) {
    x = PyFloat_AS_DOUBLE(o);
    return true;
  }
  if (PyLong_Check(o)) {
    x = PyLong_AsDouble(o);
    if (x == -1.0 && PyErr_Occurred()) {
      PyErr_Clear();
      return false;
    }
    return true;
  }
  return false;
}

/// `cols` numbers from a list or tuple of exactly that length.
bool read_sequence(PyObject* o, Py_ssize_t cols, double* out) {
  if (!PyList_Check(o) && !PyTuple_Check(o)) return false;
  PyObject** items = PySequence_Fast_ITEMS(o);
  if (PySequence_Fast_GET_SIZE(o) != cols) return false;
  for (Py_ssize_t c = 0; c < cols; ++c)
    if (!number(items[c], out[c])) return false;
  return true;
}

/// An input of exactly the fixed shape (cols,) (rows == 0) or (rows, cols), given as a float64
/// numpy array (any strides) or as (nested) lists/tuples of numbers, read into `out` row by
/// row. false, with no error set, for any other form: the general path then converts it.
bool read_fixed(PyObject* o, Py_ssize_t rows, Py_ssize_t cols, double* out) {
  if (PyArray_Check(o)) {
    auto* a = reinterpret_cast<PyArrayObject*>(o);
    const int ndim = rows == 0 ? 1 : 2;
    if (PyArray_TYPE(a) != NPY_DOUBLE || !PyArray_ISNOTSWAPPED(a) || !PyArray_ISALIGNED(a) ||
        PyArray_NDIM(a) != ndim || PyArray_DIM(a, ndim - 1) != cols || (rows != 0 && PyArray_DIM(a, 0) != rows))
      return false;
    const char* p = static_cast<const char*>(PyArray_DATA(a));
    const npy_intp sc = PyArray_STRIDE(a, ndim - 1), sr = rows == 0 ? 0 : PyArray_STRIDE(a, 0);
    for (Py_ssize_t r = 0; r < (rows == 0 ? 1 : rows); ++r)
      for (Py_ssize_t c = 0; c < cols; ++c) std::memcpy(out + r * cols + c, p + r * sr + c * sc, sizeof(double));
    return true;
  }
  if (rows == 0) return read_sequence(o, cols, out);
  if ((!PyList_Check(o) && !PyTuple_Check(o)) || PySequence_Fast_GET_SIZE(o) != rows) return false;
  PyObject** items = PySequence_Fast_ITEMS(o);
  for (Py_ssize_t r = 0; r < rows; ++r)
    if (!read_sequence(items[r], cols, out + r * cols)) return false;
  return true;
}

/// The stored quaternion of a single rotation, nullptr when the fast path does not apply.
const double* single_quat(PyObject* self) {
  const RotationBase* r = base(self);
  if (!r->single || !r->quat || !PyArray_Check(r->quat)) return nullptr;
  auto* a = reinterpret_cast<PyArrayObject*>(r->quat);
  if (PyArray_TYPE(a) != NPY_DOUBLE || PyArray_SIZE(a) != 4 || !PyArray_IS_C_CONTIGUOUS(a) ||
      !PyArray_ISALIGNED(a) || !PyArray_ISNOTSWAPPED(a))
    return nullptr;
  return static_cast<const double*>(PyArray_DATA(a));
}

/// A new float64 array of shape (d0,) (d1 == 0) or (d0, d1).
PyObject* new_array(npy_intp d0, npy_intp d1 = 0) {
  npy_intp dims[2] = {d0, d1};
  return PyArray_SimpleNew(d1 == 0 ? 1 : 2, dims, NPY_DOUBLE);
}

double* data(PyObject* array) { return static_cast<double*>(PyArray_DATA(reinterpret_cast<PyArrayObject*>(array))); }

/// A new single rotation of type `cls` owning `quat`, a (1, 4) array (stolen), or nullptr.
PyObject* wrap(PyTypeObject* cls, PyObject* quat) {
  if (!quat) return nullptr;
  PyObject* r = cls->tp_alloc(cls, 0);
  if (!r) {
    Py_DECREF(quat);
    return nullptr;
  }
  base(r)->quat = quat;
  base(r)->single = 1;
  return r;
}

/// An output array of shape (d0,) or (d0, d1) filled by f(out) -> Report, or nullptr with no
/// error set when the batch function refused the element (the general path then raises).
template <typename F>
PyObject* compute(npy_intp d0, npy_intp d1, F f, bool& refused) {
  PyObject* out = new_array(d0, d1);
  if (!out) return nullptr;
  if (f(data(out)).invalid != 0) {
    Py_DECREF(out);
    refused = true;
    return nullptr;
  }
  return out;
}

// ---- the methods --------------------------------------------------------------------------
// Each: the fast path when it applies, else (or when the element is refused) the general path.

/// cls.<name>(arg) for an argument of shape (cols,) or (rows, cols) turned into a quaternion by
/// f(values, out) -> Report.
template <typename F>
PyObject* construct(PyObject* cls, PyObject* arg, Py_ssize_t rows, Py_ssize_t cols, PyObject* name, F f) {
  double values[9];
  bool refused = false;
  if (read_fixed(arg, rows, cols, values)) {
    PyObject* out = compute(1, 4, [&](double* o) { return f(values, o); }, refused);
    if (out || !refused) return wrap(reinterpret_cast<PyTypeObject*>(cls), out);
  }
  return general1(name, cls, arg);
}

/// self.<name>() as an array of shape (d0,) or (d0, d1) computed by f(q, out) -> Report.
template <typename F>
PyObject* convert(PyObject* self, npy_intp d0, npy_intp d1, PyObject* name, F f) {
  bool refused = false;
  if (const double* q = single_quat(self)) {
    PyObject* out = compute(d0, d1, [&](double* o) { return f(q, o); }, refused);
    if (out || !refused) return out;
  }
  return general0(name, self);
}

// from_quat(quat) and as_quat() as scipy 1.10 has them; scipy >= 1.11's keywords (scalar_first,
// canonical) take the general path.
PyObject* from_quat(PyObject* cls, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  double q[4];
  bool refused = false;
  if (PyVectorcall_NARGS(nargs) == 1 && !kwnames && read_fixed(args[0], 0, 4, q)) {
    PyObject* out = compute(1, 4, [&](double* o) { return rotkit::batch::normalize_quat(q, xyzw, o, 1); }, refused);
    if (out || !refused) return wrap(reinterpret_cast<PyTypeObject*>(cls), out);
  }
  return general(general_paths.from_quat, cls, args, PyVectorcall_NARGS(nargs), kwnames);
}

PyObject* as_quat(PyObject* self, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  const double* q = single_quat(self);
  if (!q || PyVectorcall_NARGS(nargs) != 0 || kwnames)
    return general(general_paths.as_quat, self, args, PyVectorcall_NARGS(nargs), kwnames);
  PyObject* out = new_array(4);
  if (out) std::memcpy(data(out), q, 4 * sizeof(double));
  return out;
}

PyObject* from_matrix(PyObject* cls, PyObject* matrix) {
  return construct(cls, matrix, 3, 3, general_paths.from_matrix,
                   [](const double* m, double* o) { return rotkit::batch::matrix_to_quat(m, o, xyzw, 1); });
}

PyObject* as_matrix(PyObject* self, PyObject*) {
  return convert(self, 3, 3, general_paths.as_matrix,
                 [](const double* q, double* o) { return rotkit::batch::quat_to_matrix(q, xyzw, o, 1); });
}

constexpr const char* rotvec_params[] = {"rotvec", "degrees"};

PyObject* from_rotvec(PyObject* cls, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  PyObject* a[2];
  double v[3];
  bool ok = bind(args, PyVectorcall_NARGS(nargs), kwnames, rotvec_params, a) && a[0] && read_fixed(a[0], 0, 3, v);
  const bool degrees = ok && flag(a[1], ok);
  if (ok) {
    // Degrees by numpy's rule, as the general path scales them (batch.hpp: the double factor).
    if (degrees) rotkit::batch::deg_to_rad_by_double_factor(v, v, 3);
    bool refused = false;
    PyObject* out = compute(1, 4, [&](double* o) { return rotkit::batch::rotvec_to_quat(v, o, xyzw, 1); }, refused);
    if (out || !refused) return wrap(reinterpret_cast<PyTypeObject*>(cls), out);
  }
  return general(general_paths.from_rotvec, cls, args, PyVectorcall_NARGS(nargs), kwnames);
}

constexpr const char* degrees_params[] = {"degrees"};

PyObject* as_rotvec(PyObject* self, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  PyObject* a[1];
  const double* q = single_quat(self);
  bool ok = q && bind(args, PyVectorcall_NARGS(nargs), kwnames, degrees_params, a);
  const bool degrees = ok && flag(a[0], ok);
  if (ok) {
    bool refused = false;
    PyObject* out = compute(3, 0, [&](double* o) { return rotkit::batch::quat_to_rotvec(q, xyzw, o, 1); }, refused);
    if (out && degrees) rotkit::batch::rad_to_deg_by_double_factor(data(out), data(out), 3);
    if (out || !refused) return out;
  }
  return general(general_paths.as_rotvec, self, args, PyVectorcall_NARGS(nargs), kwnames);
}

constexpr const char* euler_params[] = {"seq", "angles", "degrees"};

/// The Euler sequence of a 3-letter str, or false (malformed ones go to the general path,
/// which raises the library's message for them).
bool euler_sequence(PyObject* seq, rotkit::EulerSequence& s) {
  if (!seq || !PyUnicode_Check(seq) || PyUnicode_GET_LENGTH(seq) != 3) return false;
  Py_ssize_t size = 0;
  const char* text = PyUnicode_AsUTF8AndSize(seq, &size);
  if (!text) {
    PyErr_Clear();
    return false;
  }
  try {
    s = rotkit::EulerSequence(std::string_view(text, static_cast<std::size_t>(size)));
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

PyObject* from_euler(PyObject* cls, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  PyObject* a[3];
  double angles[3];
  rotkit::EulerSequence s("ZYX");
  bool ok = bind(args, PyVectorcall_NARGS(nargs), kwnames, euler_params, a) && euler_sequence(a[0], s) && a[1] &&
            read_fixed(a[1], 0, 3, angles);
  const bool degrees = ok && flag(a[2], ok);
  if (ok) {
    if (degrees) rotkit::batch::deg_to_rad_by_double_factor(angles, angles, 3);
    bool refused = false;
    PyObject* out =
        compute(1, 4, [&](double* o) { return rotkit::batch::euler_to_quat(s, angles, o, xyzw, 1); }, refused);
    if (out || !refused) return wrap(reinterpret_cast<PyTypeObject*>(cls), out);
  }
  return general(general_paths.from_euler, cls, args, PyVectorcall_NARGS(nargs), kwnames);
}

constexpr const char* as_euler_params[] = {"seq", "degrees"};

PyObject* as_euler(PyObject* self, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  PyObject* a[2];
  rotkit::EulerSequence s("ZYX");
  const double* q = single_quat(self);
  bool ok = q && bind(args, PyVectorcall_NARGS(nargs), kwnames, as_euler_params, a) && euler_sequence(a[0], s);
  const bool degrees = ok && flag(a[1], ok);
  if (ok) {
    rotkit::batch::Options o;
    o.policy = rotkit::GimbalLockPolicy::zero_third;  // scipy's
    PyObject* out = new_array(3);
    if (!out) return nullptr;
    const Report r = rotkit::batch::quat_to_euler(q, xyzw, s, data(out), 1, o);
    if (r.invalid == 0 && r.gimbal_lock == 0) {  // at the lock the general path warns
      if (degrees) rotkit::batch::rad_to_deg_by_double_factor(data(out), data(out), 3);
      return out;
    }
    Py_DECREF(out);
  }
  return general(general_paths.as_euler, self, args, PyVectorcall_NARGS(nargs), kwnames);
}

constexpr const char* apply_params[] = {"vectors", "inverse"};

PyObject* apply(PyObject* self, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  PyObject* a[2];
  double v[3];
  const double* stored = single_quat(self);
  bool ok = stored && bind(args, PyVectorcall_NARGS(nargs), kwnames, apply_params, a) && a[0] &&
            read_fixed(a[0], 0, 3, v);
  const bool inverse = ok && flag(a[1], ok);
  if (ok) {
    // The inverse as the general path forms it: (x, y, z, w)·(1, 1, 1, −1).
    const double q[4] = {stored[0] * 1.0, stored[1] * 1.0, stored[2] * 1.0, inverse ? stored[3] * -1.0 : stored[3]};
    bool refused = false;
    PyObject* out = compute(3, 0, [&](double* o) { return rotkit::batch::rotate(q, xyzw, v, o, 1); }, refused);
    if (out || !refused) return out;
  }
  return general(general_paths.apply, self, args, PyVectorcall_NARGS(nargs), kwnames);
}

PyObject* multiply(PyObject* lhs, PyObject* rhs) {
  if (!PyObject_TypeCheck(lhs, base_type) || !PyObject_TypeCheck(rhs, base_type)) Py_RETURN_NOTIMPLEMENTED;
  const double* a = single_quat(lhs);
  const double* b = a ? single_quat(rhs) : nullptr;
  bool refused = false;
  if (b) {
    PyObject* out = compute(1, 4, [&](double* o) { return rotkit::batch::multiply(a, b, xyzw, o, 1); }, refused);
    if (out || !refused) return wrap(Py_TYPE(lhs), out);
  }
  return general1(general_paths.mul, lhs, rhs);
}

PyObject* inv(PyObject* self, PyObject*) {
  const double* q = single_quat(self);
  if (!q) return general0(general_paths.inv, self);
  PyObject* out = new_array(1, 4);
  if (out) {
    double* o = data(out);
    for (int k = 0; k < 3; ++k) o[k] = q[k] * 1.0;
    o[3] = q[3] * -1.0;  // (x, y, z, w)·(1, 1, 1, −1), as the general path forms the inverse
  }
  return wrap(Py_TYPE(self), out);
}

PyObject* magnitude(PyObject* self, PyObject*) {
  if (const double* q = single_quat(self)) {
    double angle = 0;
    if (rotkit::batch::quat_to_angle(q, xyzw, &angle, 1).invalid == 0) return PyFloat_FromDouble(angle);
  }
  return general0(general_paths.magnitude, self);
}

PyObject* from_mrp(PyObject* cls, PyObject* mrp) {
  return construct(cls, mrp, 0, 3, general_paths.from_mrp,
                   [](const double* p, double* o) { return rotkit::batch::mrp_to_quat(p, o, xyzw, 1); });
}

PyObject* as_mrp(PyObject* self, PyObject*) {
  return convert(self, 3, 0, general_paths.as_mrp,
                 [](const double* q, double* o) { return rotkit::batch::quat_to_mrp(q, xyzw, o, 1); });
}

/// _from_drifted(rows, tol) -> (matrices, first, message): RotationMatrix::from_drifted of each
/// row-major matrix of `rows` ((n, 9) C-contiguous float64), into a new (n, 9) array; `first`
/// is -1, or the index of the first matrix it refuses, with the library's message (without its
/// function name; the repair it names is rotkit.native.nearest_rotation). The scipy-compatible
/// from_matrix and rotkit.native.from_drifted call it for the matrices the strict path refused.
PyObject* from_drifted(PyObject*, PyObject* const* args, Py_ssize_t nargs) {
  if (nargs != 2 || !PyArray_Check(args[0])) {
    PyErr_SetString(PyExc_TypeError, "_from_drifted(rows, tol) takes an (n, 9) float64 array and a float");
    return nullptr;
  }
  auto* a = reinterpret_cast<PyArrayObject*>(args[0]);
  if (PyArray_TYPE(a) != NPY_DOUBLE || PyArray_NDIM(a) != 2 || PyArray_DIM(a, 1) != 9 ||
      !PyArray_IS_C_CONTIGUOUS(a) || !PyArray_ISALIGNED(a) || !PyArray_ISNOTSWAPPED(a)) {
    PyErr_SetString(PyExc_TypeError, "_from_drifted: rows must be an (n, 9) C-contiguous float64 array");
    return nullptr;
  }
  const double tol = PyFloat_AsDouble(args[1]);
  if (tol == -1.0 && PyErr_Occurred()) return nullptr;
  const npy_intp n = PyArray_DIM(a, 0);
  PyObject* out = new_array(n, 9);
  if (!out) return nullptr;
  const double* in = static_cast<const double*>(PyArray_DATA(a));
  double* o = data(out);
  Py_ssize_t first = -1;
  std::string message;
  // The projection (an SVD) costs ~5 µs a matrix: the GIL is released, as the batch calls do,
  // from 64 matrices on (batch::rotation_from_drifted touches only the two buffers).
  PyThreadState* released = n >= 64 ? PyEval_SaveThread() : nullptr;
  try {
    const rotkit::batch::Report r = rotkit::batch::rotation_from_drifted(in, tol, o, static_cast<std::size_t>(n));
    if (r.invalid) {
      // The library's message for the first refused matrix: from_drifted itself, for that one.
      first = static_cast<Py_ssize_t>(r.first_invalid);
      Eigen::Matrix3d M;
      for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) M(row, col) = in[9 * first + 3 * row + col];
      try {
        (void)rotkit::RotationMatrix<double>::from_drifted(M, tol, "rotkit.native.nearest_rotation");
      } catch (const rotkit::invalid_input& e) {
        message = e.message();
      }
    }
  } catch (const rotkit::invalid_input& e) {  // a bad tolerance, before any work
    if (released) PyEval_RestoreThread(released);
    Py_DECREF(out);
    PyErr_SetString(PyExc_ValueError, e.what());
    return nullptr;
  } catch (const std::exception&) {  // (std::bad_alloc building a message)
    if (released) PyEval_RestoreThread(released);
    Py_DECREF(out);
    return PyErr_NoMemory();
  }
  if (released) PyEval_RestoreThread(released);
  return Py_BuildValue("(Nns#)", out, first, message.data(), static_cast<Py_ssize_t>(message.size()));
}

void dealloc(PyObject* self) {
  PyTypeObject* type = Py_TYPE(self);
  Py_CLEAR(base(self)->quat);
  type->tp_free(self);
  Py_DECREF(type);  // instances of heap types own a reference to their type
}

template <typename F>
PyCFunction c_function(F f) {
  // PyMethodDef stores every calling convention as a PyCFunction; the flags say which it is.
  return reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(f));
}

constexpr int class_o = METH_O | METH_CLASS;
constexpr int class_fast = METH_FASTCALL | METH_KEYWORDS | METH_CLASS;
constexpr int fast = METH_FASTCALL | METH_KEYWORDS;

PyMethodDef methods[] = {
    {"from_quat", c_function(from_quat), class_fast,
     "from_quat($type, quat, *, scalar_first=False)\n--\n\nFrom quaternions (x, y, z, w), scalar last (w, x, y, z if "
     "`scalar_first`, as in scipy >= 1.14), each divided by its norm: (4,) or (N, 4).\nRaises InvalidQuaternion (a "
     "ValueError) for a zero quaternion and NonFiniteInput for NaN or Inf."},
    {"as_quat", c_function(as_quat), fast,
     "as_quat($self, canonical=False, *, scalar_first=False)\n--\n\nThe quaternions (x, y, z, w), scalar last ((w, x, "
     "y, z) if `scalar_first`), of unit norm: (4,) or (N, 4). The sign is the one stored (q and -q are the same "
     "rotation), or with `canonical` the library's canonical sign (batch::canonical_quat: w > 0, and where w = 0 the "
     "first non-zero of x, y, z positive; CONVENTIONS §4, scipy >= 1.11)."},
    {"from_matrix", c_function(from_matrix), class_o,
     "from_matrix($type, matrix)\n--\n\nFrom rotation matrices, (3, 3) or (N, 3, 3). A matrix drifted off "
     "orthonormality by rounding (step-by-step integration, long chains of products: max|M^T M - I| <= "
     "rotkit.native.DRIFT_TOLERANCE, det M > 0) is taken as its nearest rotation, as scipy orthonormalizes. Unlike "
     "scipy, anything else that is not a rotation within rotkit.native.ORTHONORMALITY_TOLERANCE (a larger defect, "
     "det M <= 0) is refused with "
     "NotARotation (a ValueError) instead of being silently replaced: repair it explicitly with "
     "rotkit.native.nearest_rotation if it is known to approximate a rotation."},
    {"as_matrix", c_function(as_matrix), METH_NOARGS, "as_matrix($self)\n--\n\nThe rotation matrices, (3, 3) or (N, 3, 3)."},
    {"from_rotvec", c_function(from_rotvec), class_fast,
     "from_rotvec($type, rotvec, degrees=False)\n--\n\nFrom rotation vectors (angle x unit axis; radians, or degrees if "
     "`degrees`): (3,) or (N, 3)."},
    {"as_rotvec", c_function(as_rotvec), fast,
     "as_rotvec($self, degrees=False)\n--\n\nThe rotation vectors, of length <= pi (or 180 if `degrees`): (3,) or (N, 3)."},
    {"from_euler", c_function(from_euler), class_fast,
     "from_euler($type, seq, angles, degrees=False)\n--\n\nFrom Euler angles: `seq` has 1 to 3 axis letters, upper case "
     "intrinsic, lower case extrinsic (CONVENTIONS §2); angles in radians (degrees if `degrees`), shaped as scipy "
     "takes them: a float or (N,) for one axis, (n_axes,) or (N, n_axes) otherwise. A malformed `seq` raises "
     "InvalidEulerSequence (a ValueError) with the library's message."},
    {"as_euler", c_function(as_euler), fast,
     "as_euler($self, seq, degrees=False)\n--\n\nEuler angles in sequence `seq` (three letters), radians (degrees if "
     "`degrees`): (3,) or (N, 3); first and third in (-pi, pi], middle in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] "
     "(proper Euler). At gimbal lock the third angle is set to 0 and a UserWarning is issued (scipy's policy; "
     "rotkit.native.quat_to_euler offers the others and the flags). Gimbal lock is where the sine of the middle "
     "angle's distance from its singular value is within rotkit.native.GIMBAL_LOCK_TOLERANCE (scipy 1.10: 1e-7 rad, "
     "which costs it up to ~1e-7 rad); closer to it than that the outer angles are not separable in double "
     "precision."},
    {"apply", c_function(apply), fast,
     "apply($self, vectors, inverse=False)\n--\n\nRotates vectors, (3,) or (P, 3): v' = R v (R^-1 v if `inverse`). A single "
     "rotation applies to every vector, a single vector is rotated by every rotation; else the numbers must be "
     "equal. Returns (3,) only for a single rotation and a single vector."},
    {"inv", c_function(inv), METH_NOARGS,
     "inv($self)\n--\n\nThe inverse rotations: (x, y, z, -w), the conjugate's negative, as scipy returns it."},
    {"magnitude", c_function(magnitude), METH_NOARGS,
     "magnitude($self)\n--\n\nThe rotation angles in [0, pi] (radians): a float for a single rotation, else (N,)."},
    {"from_mrp", c_function(from_mrp), class_o,
     "from_mrp($type, mrp)\n--\n\nFrom modified Rodrigues parameters p = n tan(theta/4), (3,) or (N, 3); any finite p "
     "(|p| > 1 is the shadow set of the same rotation). The quaternion is canonical (w >= 0)."},
    {"as_mrp", c_function(as_mrp), METH_NOARGS,
     "as_mrp($self)\n--\n\nThe modified Rodrigues parameters, |p| <= 1 (of the canonical quaternion): (3,) or (N, 3)."},
    {"_from_drifted", c_function(from_drifted), METH_FASTCALL | METH_STATIC,
     "_from_drifted(rows, tol)\n--\n\nRotationMatrix::from_drifted of each row-major matrix of `rows` ((n, 9) "
     "float64): (matrices (n, 9), index of the first refused or -1, its message)."},
    {nullptr, nullptr, 0, nullptr}};

PyMemberDef members[] = {
    {"_quat", T_OBJECT_EX, offsetof(RotationBase, quat), 0,
     "(N, 4) C-contiguous float64 array of unit quaternions (x, y, z, w)"},
    {"_single", T_BOOL, offsetof(RotationBase, single), 0, "whether this is a single rotation"},
    {nullptr, 0, 0, 0, nullptr}};

PyType_Slot slots[] = {{Py_tp_dealloc, reinterpret_cast<void*>(dealloc)},
                       {Py_tp_methods, methods},
                       {Py_tp_members, members},
                       {Py_nb_multiply, reinterpret_cast<void*>(multiply)},
                       {Py_tp_doc, const_cast<char*>("The C base of rotkit.Rotation: its storage and fast paths.")},
                       {0, nullptr}};

PyType_Spec spec = {"rotkit._rotkit.RotationBase", sizeof(RotationBase), 0, Py_TPFLAGS_DEFAULT | Py_TPFLAGS_BASETYPE,
                    slots};

int intern(PyObject*& name, const char* text) {
  name = PyUnicode_InternFromString(text);
  return name ? 0 : -1;
}

}  // namespace

int rotkit_python::add_rotation_base(PyObject* module) {
  import_array1(-1);
  GeneralPaths& g = general_paths;
  if (intern(g.from_quat, "_from_quat") || intern(g.as_quat, "_as_quat") || intern(g.from_matrix, "_from_matrix") ||
      intern(g.as_matrix, "_as_matrix") || intern(g.from_rotvec, "_from_rotvec") ||
      intern(g.as_rotvec, "_as_rotvec") || intern(g.from_euler, "_from_euler") || intern(g.as_euler, "_as_euler") ||
      intern(g.apply, "_apply") ||
      intern(g.mul, "_mul") || intern(g.inv, "_inv") || intern(g.magnitude, "_magnitude") ||
      intern(g.from_mrp, "_from_mrp") || intern(g.as_mrp, "_as_mrp"))
    return -1;
  PyObject* type = PyType_FromSpec(&spec);
  if (!type) return -1;
  base_type = reinterpret_cast<PyTypeObject*>(type);
  Py_INCREF(type);  // one reference for base_type, one given to the module
  return PyModule_AddObject(module, "RotationBase", type);
}
