// rotkit._rotkit: angles and matrices per element on the batch engine — Euler angles with both
// solutions, Davenport angles, the nearest rotation, Euler rates <-> angular velocity, degrees by
// numpy's rule (the double factor).
#include <string>
#include <vector>

#include "marshal.hpp"

namespace rotkit_python {
namespace {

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

Eigen::Vector3d vector_of(const Arr& a) { return Eigen::Vector3d(a.data()[0], a.data()[1], a.data()[2]); }

}  // namespace

void def_angles(py::module_& m) {
  m.def(
      "davenport_to_quat",
      [](const Arr& axes, bool intrinsic, const Arr& angles, const std::string& order, bool want_status) {
        const rotkit::DavenportAxes<double> ax = davenport_axes(axes, intrinsic);
        const QuatOrder ord = parse_order(order);
        return unary(angles, 3, 4, "angles", 1, false, want_status, false,
                     [&](const double* a, double* b, std::size_t n, const Options& o) {
                       return rotkit::batch::davenport_to_quat(ax, a, b, ord, n, o);
                     });
      },
      py::arg("axes"), py::arg("intrinsic"), py::arg("angles"), py::arg("order"), py::arg("want_status"),
      "batch::davenport_to_quat (davenport.hpp): axes (3, 3), one per row; angles (n, 3) radians.");
  m.def(
      "davenport_message",
      [](const Arr& axes, bool intrinsic, const Arr& angles) {
        if (angles.size() != 3) throw rotkit::invalid_input("davenport_message takes one angle triple");
        // throws the library's exception (non_finite_input, ...) with its message
        (void)rotkit::davenport_to_quaternion(davenport_axes(axes, intrinsic), vector_of(angles));
        return std::string();
      },
      py::arg("axes"), py::arg("intrinsic"), py::arg("angles"),
      "Raises the scalar API's exception (davenport_to_quaternion) for one element of davenport_to_quat.");
  m.def(
      "quat_to_davenport",
      [](const Arr& q, const std::string& order, const Arr& axes, bool intrinsic, const std::string& policy,
         bool normalize, bool want_status, bool want_lock) {
        const rotkit::DavenportAxes<double> ax = davenport_axes(axes, intrinsic);
        const QuatOrder ord = parse_order(order);
        const auto pol = parse_policy(policy);
        return unary(q, 4, 3, "q", 1, normalize, want_status, want_lock,
                     [&](const double* a, double* b, std::size_t n, Options o) {
                       o.policy = pol;
                       return rotkit::batch::quat_to_davenport(a, ord, ax, b, n, o);
                     });
      },
      py::arg("q"), py::arg("order"), py::arg("axes"), py::arg("intrinsic"), py::arg("policy"), py::arg("normalize"),
      py::arg("want_status"), py::arg("want_lock"),
      "batch::quat_to_davenport (davenport.hpp): angles (n, 3) radians in its canonical ranges; at gimbal lock "
      "the policy's solution, flagged.");
  m.def(
      "nearest_rotation",
      [](const Arr& M, bool want_status) {
        return unary(M, 9, 9, "M", 1, false, want_status, false,
                     [](const double* a, double* b, std::size_t n, const Options& o) {
                       return rotkit::batch::nearest_rotation(a, b, n, o);
                     });
      },
      py::arg("M"), py::arg("want_status"),
      "batch::nearest_rotation: RotationMatrix::nearest (the orthogonal polar factor) of each row-major 3×3 "
      "matrix.");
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

  // Degrees by numpy's rule, the double factor (batch.hpp): for rotkit.Rotation's degrees=True.
  const auto def_scaling = [&m](const char* name, rotkit::batch::Report (*f)(const double*, double*, std::size_t,
                                                                            const Options&),
                                const char* doc) {
    m.def(
        name,
        [f](const Arr& x, Threads threads) {
          const auto n = static_cast<std::size_t>(x.size());
          py::array_t<double> out(std::vector<py::ssize_t>(x.shape(), x.shape() + x.ndim()));
          Options o;
          o.threads = threads;
          const double* px = x.data();
          double* po = out.mutable_data();
          {
            const ReleaseGil nogil(n);
            (void)f(px, po, n, o);  // refuses no element: NaN and Inf propagate
          }
          return out;
        },
        py::arg("x"), py::arg("threads"), doc);
  };
  def_scaling("deg_to_rad_by_double_factor", &rotkit::batch::deg_to_rad_by_double_factor,
              "batch::deg_to_rad_by_double_factor: x · (π/180 rounded to double), numpy's deg2rad bit for bit, "
              "elementwise; an array of x's shape.");
  def_scaling("rad_to_deg_by_double_factor", &rotkit::batch::rad_to_deg_by_double_factor,
              "batch::rad_to_deg_by_double_factor: x · (180/π rounded to double), numpy's rad2deg bit for bit, "
              "elementwise; an array of x's shape.");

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
        c.o.policy = pol;
        const double* px = x.data();
        double *pa = angles.mutable_data(), *pb = alternate.mutable_data();
        Report r;
        {
          const ReleaseGil nogil(n);
          r = matrix ? rotkit::batch::matrix_to_euler_solutions(px, s, pa, pb, n, c.o)
                     : rotkit::batch::quat_to_euler_solutions(px, ord, s, pa, pb, n, c.o);
        }
        return py::make_tuple(angles, alternate, c.status, c.lock, r.invalid);
      },
      py::arg("x"), py::arg("input"), py::arg("seq"), py::arg("policy"), py::arg("normalize"),
      "Euler angles (batch::quat_to_euler_solutions / matrix_to_euler_solutions) with the lock flag and the "
      "alternate solution; input is \"matrix\" or a quaternion order.");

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
        return binary(angles, 3, "angles", v, 3, "v", 3, "euler_rates", 1, false, want_status,
                      [&](const double* a, const double* x, double* out, std::size_t n, const Options& o) {
                        namespace b = rotkit::batch;
                        if (!inverse)
                          return body ? b::angular_velocity_from_euler_rates_body(s, a, x, out, n, o)
                                      : b::angular_velocity_from_euler_rates_fixed(s, a, x, out, n, o);
                        return body ? b::euler_rates_from_angular_velocity_body(s, a, x, tol, out, n, o)
                                    : b::euler_rates_from_angular_velocity_fixed(s, a, x, tol, out, n, o);
                      });
      },
      py::arg("seq"), py::arg("angles"), py::arg("v"), py::arg("frame"), py::arg("inverse"), py::arg("tol"),
      py::arg("want_status"));
  m.def(
      "euler_rates_message",
      [](const std::string& seq, const Arr& angles, const Arr& v, const std::string& frame, bool inverse, double tol) {
        const rotkit::EulerSequence s(seq);
        if (angles.size() != 3 || v.size() != 3)
          throw rotkit::invalid_input("euler_rates_message takes one angle triple and one vector");
        const Eigen::Vector3d a = vector_of(angles), x = vector_of(v);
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
}

}  // namespace rotkit_python
