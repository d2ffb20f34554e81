// rotkit._rotkit — the compiled half of the Python module (python/rotkit/ is the other half).
//
// Conventions: docs/CONVENTIONS.md §5a (arrays) and §6 (bad input).
//
// Every array function takes its inputs as C-contiguous float64 numpy arrays of any shape
// whose size is a multiple of the element width (4 for quaternions, 9 for matrices, 3 for
// angles and vectors): such arrays are used in place, anything else (other dtypes, strides,
// lists) is converted once by pybind11's forcecast. The work runs with the GIL released, on
// the batch engine (rotkit/batch.hpp), the only place that loops over elements: the
// bindings only marshal arrays to it (marshal.hpp). Nothing here loops in Python.
//
// The bindings by area: bind_conversions.cpp (the conversions, normalization, slerp),
// bind_angles.cpp (Euler solutions, Davenport angles, nearest rotation, Euler rates),
// bind_lie.cpp (SO(3), point groups), bind_estimation.cpp (mean, alignment, spline); this file
// holds the exceptions, the module's constants and the checks the Python layer calls.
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

#include <string>
#include <vector>

#include "marshal.hpp"
#include "rotation_base.hpp"
#include "rules.hpp"

using rotkit_python::Arr;
using rotkit_python::Status;
using rotkit_python::Threads;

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

  rotkit_python::def_conversions(m);
  rotkit_python::def_angles(m);
  rotkit_python::def_lie(m);
  rotkit_python::def_estimation(m);
  rotkit_python::def_identify(m);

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
