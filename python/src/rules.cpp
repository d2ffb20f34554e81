// rotkit._rotkit: the library's rules for the pure-Python package (rotkit/*.py), so that it holds
// none of its own: which 3-axis sequence a short Euler or Davenport sequence stands for (and the
// library's message when it is malformed), the status codes by name, the exception class of each
// refusal status, and the tolerances docstrings refer to by name.
//
// Conventions: docs/CONVENTIONS.md §2 (Euler sequences), §5 (Davenport axes), §6 (bad input).

#include "rules.hpp"

#include <pybind11/numpy.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "rotkit/alignment.hpp"
#include "rotkit/batch.hpp"
#include "rotkit/conversion.hpp"
#include "rotkit/davenport.hpp"
#include "rotkit/euler.hpp"
#include "rotkit/mean.hpp"
#include "rotkit/tolerances.hpp"

namespace py = pybind11;

namespace {

using Status = rotkit::ConversionStatus;
using Arr = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// The Python exception (by its name in the module) for an element refused with status `s`: the
/// class of the exception the library's scalar API throws for that condition (non_finite_input,
/// not_a_rotation, invalid_quaternion), InvalidInput for the others; InvalidInput also for ok,
/// the status of an element whose own reading passes but whose operation refused it (its result
/// overflows, or another operand is bad).
const char* exception_name(Status s) {
  switch (s) {
    case Status::non_finite:
      return "NonFiniteInput";
    case Status::not_a_rotation:
    case Status::reflection:
    case Status::projection_failed:
      return "NotARotation";
    case Status::zero_quaternion:
    case Status::non_unit_quaternion:
      return "InvalidQuaternion";
    case Status::ok:
    case Status::wrong_value_count:
    case Status::project_not_applicable:
    case Status::normalize_not_applicable:
    case Status::zero_axis:
    case Status::non_unit_axis:
    case Status::norm_overflow:
    case Status::overflow:
    case Status::singular:
    case Status::angles_by_axis_not_applicable:
      return "InvalidInput";
  }
  return "InvalidInput";
}

/// "wxyz" (scalar first) or "xyzw" (scalar last). @throws invalid_input otherwise.
rotkit::batch::QuatOrder quat_order(const std::string& order) {
  if (order == "wxyz") return rotkit::batch::QuatOrder::wxyz;
  if (order == "xyzw") return rotkit::batch::QuatOrder::xyzw;
  throw rotkit::invalid_input("order must be \"wxyz\" or \"xyzw\", got \"" + order + "\"");
}

}  // namespace

void rotkit_python::def_rules(py::module_& m) {
  m.def(
      "canonical_quat",
      // threads checked by the module's check_threads (module.cpp's Threads argument: the same
      // range and messages as every other binding).
      [check_threads = py::object(m.attr("check_threads"))](const Arr& q, const std::string& order,
                                                            const py::object& threads) {
        const auto size = static_cast<std::size_t>(q.size());
        if (size % 4 != 0)
          throw rotkit::invalid_input("q: expected a multiple of 4 values (quaternions), got " + std::to_string(size));
        const std::size_t n = size / 4;
        const rotkit::batch::QuatOrder o = quat_order(order);
        Arr out(static_cast<py::ssize_t>(size));
        py::array_t<std::uint8_t> status(static_cast<py::ssize_t>(n));
        rotkit::batch::Options options;
        options.threads = check_threads(threads).cast<unsigned>();
        options.status = status.mutable_data();
        rotkit::batch::Report r;
        {
          // The GIL is released as every batch binding releases it: from 64 elements on.
          std::optional<py::gil_scoped_release> nogil;
          if (n >= 64) nogil.emplace();
          r = rotkit::batch::canonical_quat(q.data(), o, out.mutable_data(), n, options);
        }
        const auto first = r.first_invalid == SIZE_MAX ? py::ssize_t(-1) : static_cast<py::ssize_t>(r.first_invalid);
        return py::make_tuple(out, status, py::none(), r.invalid, r.gimbal_lock, first);
      },
      py::arg("q"), py::arg("order"), py::arg("threads"),
      "batch::canonical_quat: the canonical sign of each quaternion (CONVENTIONS §4: w > 0, or where w = 0 the "
      "first non-zero of x, y, z positive), flat; the usual (out, status, lock, invalid, locked, first_invalid), "
      "refused elements (NaN, zero or not unit) NaN.");

  m.def(
      "padded_euler_sequence", [](const std::string& seq) { return rotkit::EulerSequence::padded(seq).to_string(); },
      py::arg("seq"),
      "EulerSequence::padded (euler.hpp): the 3-letter sequence a sequence of 1 to 3 axis letters stands for (the "
      "added rotations have angle 0, after the given ones); raises InvalidEulerSequence with the library's message "
      "about `seq` as given.");

  m.def(
      "padded_davenport_axes",
      [](const Arr& axes) {
        if (axes.ndim() != 2 || axes.shape(1) != 3)
          throw rotkit::invalid_input("axes: expected shape (n, 3), 1 <= n <= 3, got " + std::to_string(axes.ndim()) +
                                      " dimension(s)");
        const auto n = static_cast<std::size_t>(axes.shape(0));
        std::array<Eigen::Vector3d, 3> given;
        for (std::size_t k = 0; k < n && k < 3; ++k)
          given[k] = Eigen::Vector3d(axes.data()[3 * k], axes.data()[3 * k + 1], axes.data()[3 * k + 2]);
        const auto padded = rotkit::davenport_padded_axes(given.data(), n);
        Arr out({3, 3});
        for (std::size_t k = 0; k < 3; ++k)
          for (std::size_t c = 0; c < 3; ++c) out.mutable_data()[3 * k + c] = padded[k][static_cast<Eigen::Index>(c)];
        return out;
      },
      py::arg("axes"),
      "davenport_padded_axes (davenport.hpp): the three axes (3, 3) that 1 to 3 Davenport axes (rows of `axes`) stand "
      "for, the added rotations having angle 0; the result is checked by the Davenport functions, not here.");

  {
    // The status codes by name (the inverse of status_names), and the exception class of each
    // refusal status, decided here once.
    py::dict codes, exceptions;
    for (int code = 0; code < 256; ++code) {
      const auto s = static_cast<Status>(code);
      const std::string name = rotkit::to_string(s);
      if (name == "unknown") break;
      codes[py::str(name)] = code;
      exceptions[py::int_(code)] = m.attr(exception_name(s));
    }
    m.attr("status_codes") = codes;
    m.attr("exception_of_status") = exceptions;
  }

  // Tolerances the Python docstrings refer to by name (the others are exported beside
  // status_names in module.cpp).
  m.attr("drift_tolerance") = rotkit::drift_tolerance<double>();
  m.attr("davenport_orthogonality_tolerance") = rotkit::davenport_orthogonality_tolerance<double>();
  m.attr("mean_uniqueness_tolerance") = rotkit::mean_uniqueness_tolerance<double>();
  m.attr("alignment_degeneracy_tolerance") = rotkit::alignment_degeneracy_tolerance<double>();
}
