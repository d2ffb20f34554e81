// rotkit._rotkit: the SO(3) tools of so3.hpp on arrays (batch::so3_*), the rotation point
// groups and the reduction by them (groups.hpp, batch::reduce_by_groups).
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>

#include "marshal.hpp"
#include "rotkit/groups.hpp"

namespace rotkit_python {
namespace {

// One element per row; quaternions in the caller's order, tangent vectors τ (radians) in
// frame-explicit form as so3.hpp documents; Jacobians 3×3 row-major.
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

/// The batch function of `spec` on n_a (and n_b) rows into out, J1, J2 (null: not computed).
Report run_lie(const LieSpec& spec, const double* a, std::size_t n_a, const double* b, std::size_t n_b, QuatOrder ord,
               double* out, double* J1, double* J2, const Options& o) {
  namespace bt = rotkit::batch;
  switch (spec.op) {
    case LieOp::exp: return bt::so3_exp(a, out, ord, J1, n_a, o);
    case LieOp::log: return bt::so3_log(a, ord, out, J1, n_a, o);
    case LieOp::right_jacobian: return bt::so3_right_jacobian(a, out, n_a, o);
    case LieOp::left_jacobian: return bt::so3_left_jacobian(a, out, n_a, o);
    case LieOp::right_jacobian_inverse: return bt::so3_right_jacobian_inverse(a, out, n_a, o);
    case LieOp::left_jacobian_inverse: return bt::so3_left_jacobian_inverse(a, out, n_a, o);
    case LieOp::adjoint: return bt::so3_adjoint(a, ord, out, n_a, o);
    case LieOp::plus_right: return bt::so3_plus_right(a, n_a, b, n_b, ord, out, J1, J2, o);
    case LieOp::plus_left: return bt::so3_plus_left(a, n_a, b, n_b, ord, out, J1, J2, o);
    case LieOp::minus_right: return bt::so3_minus_right(a, n_a, b, n_b, ord, out, J1, J2, o);
    case LieOp::minus_left: return bt::so3_minus_left(a, n_a, b, n_b, ord, out, J1, J2, o);
  }
  return {};
}

/// Raises the scalar API's exception (type and message) for one element of `spec`: its
/// quaternion operands through the checked constructors (an operand the library refuses is
/// named in the message, the exception's type kept), then the so3.hpp function itself.
void raise_lie_element(const LieSpec& spec, const double* a, const double* b, QuatOrder ord, bool normalize,
                       bool jacobians, const std::string& a_name, const std::string& b_name) {
  namespace so3 = rotkit::so3;
  using U = rotkit::UnitQuaternion<double>;
  const auto quat = [&](const double* p, const std::string& operand) {
    const auto raw = ord == QuatOrder::wxyz ? rotkit::Quaterniond::from_wxyz(p[0], p[1], p[2], p[3])
                                            : rotkit::Quaterniond::from_xyzw(p[0], p[1], p[2], p[3]);
    try {
      return normalize ? U::normalized(raw) : U::from_quaternion(raw);
    } catch (const rotkit::non_finite_input& e) {
      throw rotkit::non_finite_input(operand + ": " + e.what());
    } catch (const rotkit::invalid_quaternion& e) {
      throw rotkit::invalid_quaternion(operand + ": " + e.what());
    }
  };
  const U qa = spec.width_a == 4 ? quat(a, a_name) : U();
  const U qb = spec.width_b == 4 ? quat(b, b_name) : U();
  const Eigen::Vector3d ta(a[0], a[1], a[2]);
  const Eigen::Vector3d tb = spec.width_b == 3 ? Eigen::Vector3d(b[0], b[1], b[2]) : Eigen::Vector3d::Zero();
  so3::Jacobian<double> j1, j2;
  so3::Jacobian<double>* p1 = jacobians && spec.jacobians >= 1 ? &j1 : nullptr;
  so3::Jacobian<double>* p2 = jacobians && spec.jacobians >= 2 ? &j2 : nullptr;
  switch (spec.op) {
    case LieOp::exp: (void)so3::exp_quaternion(ta, p1); break;
    case LieOp::log: (void)so3::log(qa, p1); break;
    case LieOp::right_jacobian: (void)so3::right_jacobian(ta); break;
    case LieOp::left_jacobian: (void)so3::left_jacobian(ta); break;
    case LieOp::right_jacobian_inverse: (void)so3::right_jacobian_inverse(ta); break;
    case LieOp::left_jacobian_inverse: (void)so3::left_jacobian_inverse(ta); break;
    case LieOp::adjoint: (void)so3::adjoint(qa); break;
    case LieOp::plus_right: (void)so3::plus_right(qa, tb, p1, p2); break;
    case LieOp::plus_left: (void)so3::plus_left(qa, tb, p1, p2); break;
    case LieOp::minus_right: (void)so3::minus_right(qa, qb, p1, p2); break;
    case LieOp::minus_left: (void)so3::minus_left(qa, qb, p1, p2); break;
  }
}

}  // namespace

void def_lie(py::module_& m) {
  m.def(
      "so3",
      [](const std::string& name, const Arr& a, const Arr& b, const std::string& order, bool normalize,
         bool want_jacobians, bool raise_errors, const std::string& a_name, const std::string& b_name) {
        const LieSpec& spec = lie_spec(name);
        const QuatOrder ord = parse_order(order);
        const std::size_t n = count(a, spec.width_a, a_name.c_str());
        const std::size_t nb = spec.width_b ? count(b, spec.width_b, b_name.c_str()) : n;
        if (raise_errors) {  // one element, for its message: the library's checks throw
          if (n && nb) raise_lie_element(spec, a.data(), spec.width_b ? b.data() : nullptr, ord, normalize,
                                         want_jacobians, a_name, b_name);
          return py::make_tuple(py::none(), py::none(), py::none(), py::none(), 0, -1);
        }
        // The output count of the broadcast element axis (batch.hpp checks the counts).
        const std::size_t mm = n == 1 ? nb : n;
        const std::size_t rows = nb == n || nb == 1 || n == 1 ? mm : 0;
        const bool jac = want_jacobians && spec.jacobians > 0;
        auto out = empty_out(rows, spec.width_out);
        py::array_t<double> J1 = empty_out(jac ? rows : 0, 9), J2 = empty_out(jac && spec.jacobians > 1 ? rows : 0, 9);
        py::array_t<std::uint8_t> status(static_cast<py::ssize_t>(rows));
        const double *pa = a.data(), *pb = spec.width_b ? b.data() : nullptr;
        double *po = out.mutable_data(), *p1 = jac ? J1.mutable_data() : nullptr;
        double* p2 = jac && spec.jacobians > 1 ? J2.mutable_data() : nullptr;
        Options o;
        o.normalize = normalize;
        o.status = status.mutable_data();
        Report r;
        {
          const ReleaseGil nogil(rows);
          r = run_lie(spec, pa, n, pb, nb, ord, po, p1, p2, o);
        }
        return py::make_tuple(out, jac ? py::object(J1) : py::none(),
                              jac && spec.jacobians > 1 ? py::object(J2) : py::none(), status, r.invalid,
                              first_index(r));
      },
      py::arg("name"), py::arg("a"), py::arg("b"), py::arg("order"), py::arg("normalize"), py::arg("want_jacobians"),
      py::arg("raise_errors"), py::arg("a_name") = "a", py::arg("b_name") = "b",
      "The SO(3) tools of so3.hpp per element (batch::so3_*): (out, J1 or None, J2 or None, status, invalid, "
      "first_invalid). The operands broadcast as numpy's element axis does (counts equal, or one of them 1). "
      "With raise_errors, raises the library's exception for the first element (a_name and b_name name the "
      "operands in its message).");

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
        // A refused row of any operand raises the conversion engine's message naming the operand
        // and its index; the group rows are read before the work.
        (void)quats_of(left, "left");
        (void)quats_of(right, "right");
        const std::size_t nl = count(left, 4, "left"), nr = count(right, 4, "right"), n = count(p, 4, "rotations");
        auto out = empty_out(n, 4);
        py::array_t<std::int64_t> il(static_cast<py::ssize_t>(n)), ir(static_cast<py::ssize_t>(n));
        Report r;
        {
          const ReleaseGil nogil(n * std::max<std::size_t>(1, nl) * std::max<std::size_t>(1, nr));
          r = rotkit::batch::reduce_by_groups(left.data(), nl, p.data(), right.data(), nr, QuatOrder::xyzw,
                                              out.mutable_data(), il.mutable_data(), ir.mutable_data(), n);
        }
        if (r.invalid) refuse_quaternion_row(p.data() + 4 * r.first_invalid, r.first_invalid, "rotations");
        return py::make_tuple(out, il, ir);
      },
      py::arg("left"), py::arg("p"), py::arg("right"),
      "batch::reduce_by_groups (groups.hpp) per row of p: (q (n, 4) xyzw, left indices (n,), right indices (n,)); "
      "an empty left or right stands for the identity.");
}

}  // namespace rotkit_python
