// rotkit batch engine: the SO(3) tools of so3.hpp per element (Exp, Log, the Jacobians, the
// adjoint, ⊕ and ⊖ with their optional Jacobians), with the element axis broadcast for the
// two-operand ones, on the element runner.
#include <cstddef>
#include <string>

#include "elements.hpp"
#include "rotkit/so3.hpp"
#include "threads.hpp"

namespace rotkit::batch {
namespace {

using engine::ElementOutput;
using Jac = so3::Jacobian<double>;

enum class Unary { right_jacobian, left_jacobian, right_jacobian_inverse, left_jacobian_inverse };

Report jacobian_of_tangent(const char* who, Unary op, const double* tau, double* J, std::size_t n, const Options& o) {
  engine::require_arrays(who, n, {tau, J});
  return engine::run_elements(n, o, {ElementOutput{J, 9}}, [&](std::size_t i, bool&) {
    if (!engine::finite_values(tau + 3 * i, 3)) return ConversionStatus::non_finite;
    return engine::guarded([&] {
      const Eigen::Vector3d t = engine::vector_at(tau + 3 * i);
      Jac M;
      switch (op) {
        case Unary::right_jacobian: M = so3::right_jacobian(t); break;
        case Unary::left_jacobian: M = so3::left_jacobian(t); break;
        case Unary::right_jacobian_inverse: M = so3::right_jacobian_inverse(t); break;
        case Unary::left_jacobian_inverse: M = so3::left_jacobian_inverse(t); break;
      }
      engine::write_matrix(J + 9 * i, M);
      return ConversionStatus::ok;
    });
  });
}

/// The output count of two operands of n_a and n_b elements (numpy's broadcasting of one axis).
/// @throws invalid_input when they do not broadcast.
std::size_t broadcast(const char* who, const char* a, std::size_t n_a, const char* b, std::size_t n_b) {
  if (n_a != n_b && n_a != 1 && n_b != 1)
    engine::refuse_arguments(who, std::string(a) + " has " + std::to_string(n_a) + " elements and " + b + " " +
                                      std::to_string(n_b) +
                                      "; they broadcast only when the counts are equal or one of them is 1");
  return n_a == 1 ? n_b : n_a;
}

enum class Binary { plus_right, plus_left, minus_right, minus_left };

/// One two-operand operation: a is a quaternion (n_a × 4); b a tangent (plus) or a quaternion
/// (minus), n_b rows; out a quaternion (plus) or a tangent (minus).
Report binary(const char* who, Binary op, const double* a, std::size_t n_a, const double* b, std::size_t n_b,
              QuatOrder order, double* out, double* J1, double* J2, const Options& o) {
  const bool plus = op == Binary::plus_right || op == Binary::plus_left;
  const std::size_t wb = plus ? 3 : 4, wo = plus ? 4 : 3;
  const std::size_t m = plus ? broadcast(who, "q", n_a, "tau", n_b) : broadcast(who, "Y", n_a, "X", n_b);
  engine::require_arrays(who, m, {a, b, out});
  return engine::run_elements(
      m, o, {ElementOutput{out, wo}, ElementOutput{J1, 9}, ElementOutput{J2, 9}}, [&](std::size_t i, bool&) {
        const double* ea = a + (n_a == 1 ? 0 : i) * 4;
        const double* eb = b + (n_b == 1 ? 0 : i) * wb;
        if (!engine::finite_values(ea, 4) || !engine::finite_values(eb, wb)) return ConversionStatus::non_finite;
        UnitQuaternion<double> qa, qb;
        ConversionStatus s = engine::read_quaternion(ea, order, o.normalize, qa);
        if (s == ConversionStatus::ok && !plus) s = engine::read_quaternion(eb, order, o.normalize, qb);
        if (s != ConversionStatus::ok) return s;
        return engine::guarded([&] {
          Jac j1, j2;
          Jac* p1 = J1 ? &j1 : nullptr;
          Jac* p2 = J2 ? &j2 : nullptr;
          double* eo = out + wo * i;
          switch (op) {
            case Binary::plus_right:
              engine::write_quaternion(eo, order, so3::plus_right(qa, engine::vector_at(eb), p1, p2));
              break;
            case Binary::plus_left:
              engine::write_quaternion(eo, order, so3::plus_left(qa, engine::vector_at(eb), p1, p2));
              break;
            case Binary::minus_right: engine::write_vector(eo, so3::minus_right(qa, qb, p1, p2)); break;
            case Binary::minus_left: engine::write_vector(eo, so3::minus_left(qa, qb, p1, p2)); break;
          }
          if (p1) engine::write_matrix(J1 + 9 * i, j1);
          if (p2) engine::write_matrix(J2 + 9 * i, j2);
          return ConversionStatus::ok;
        });
      });
}

}  // namespace

Report so3_exp(const double* tau, double* q, QuatOrder order, double* J, std::size_t n, const Options& o) {
  engine::require_arrays("so3_exp", n, {tau, q});
  return engine::run_elements(n, o, {ElementOutput{q, 4}, ElementOutput{J, 9}}, [&](std::size_t i, bool&) {
    if (!engine::finite_values(tau + 3 * i, 3)) return ConversionStatus::non_finite;
    return engine::guarded([&] {
      Jac j;
      engine::write_quaternion(q + 4 * i, order, so3::exp_quaternion(engine::vector_at(tau + 3 * i), J ? &j : nullptr));
      if (J) engine::write_matrix(J + 9 * i, j);
      return ConversionStatus::ok;
    });
  });
}

Report so3_log(const double* q, QuatOrder order, double* tau, double* J, std::size_t n, const Options& o) {
  engine::require_arrays("so3_log", n, {q, tau});
  return engine::run_elements(n, o, {ElementOutput{tau, 3}, ElementOutput{J, 9}}, [&](std::size_t i, bool&) {
    UnitQuaternion<double> u;
    const ConversionStatus s = engine::read_quaternion(q + 4 * i, order, o.normalize, u);
    if (s != ConversionStatus::ok) return s;
    return engine::guarded([&] {
      Jac j;
      engine::write_vector(tau + 3 * i, so3::log(u, J ? &j : nullptr));
      if (J) engine::write_matrix(J + 9 * i, j);
      return ConversionStatus::ok;
    });
  });
}

Report so3_right_jacobian(const double* tau, double* J, std::size_t n, const Options& o) {
  return jacobian_of_tangent("so3_right_jacobian", Unary::right_jacobian, tau, J, n, o);
}
Report so3_left_jacobian(const double* tau, double* J, std::size_t n, const Options& o) {
  return jacobian_of_tangent("so3_left_jacobian", Unary::left_jacobian, tau, J, n, o);
}
Report so3_right_jacobian_inverse(const double* tau, double* J, std::size_t n, const Options& o) {
  return jacobian_of_tangent("so3_right_jacobian_inverse", Unary::right_jacobian_inverse, tau, J, n, o);
}
Report so3_left_jacobian_inverse(const double* tau, double* J, std::size_t n, const Options& o) {
  return jacobian_of_tangent("so3_left_jacobian_inverse", Unary::left_jacobian_inverse, tau, J, n, o);
}

Report so3_adjoint(const double* q, QuatOrder order, double* Ad, std::size_t n, const Options& o) {
  engine::require_arrays("so3_adjoint", n, {q, Ad});
  return engine::run_elements(n, o, {ElementOutput{Ad, 9}}, [&](std::size_t i, bool&) {
    UnitQuaternion<double> u;
    const ConversionStatus s = engine::read_quaternion(q + 4 * i, order, o.normalize, u);
    if (s != ConversionStatus::ok) return s;
    return engine::guarded([&] {
      engine::write_matrix(Ad + 9 * i, so3::adjoint(u));
      return ConversionStatus::ok;
    });
  });
}

Report so3_plus_right(const double* q, std::size_t n_q, const double* tau, std::size_t n_tau, QuatOrder order,
                      double* out, double* J_out_q, double* J_out_tau, const Options& o) {
  return binary("so3_plus_right", Binary::plus_right, q, n_q, tau, n_tau, order, out, J_out_q, J_out_tau, o);
}
Report so3_plus_left(const double* q, std::size_t n_q, const double* tau, std::size_t n_tau, QuatOrder order,
                     double* out, double* J_out_q, double* J_out_tau, const Options& o) {
  return binary("so3_plus_left", Binary::plus_left, q, n_q, tau, n_tau, order, out, J_out_q, J_out_tau, o);
}
Report so3_minus_right(const double* Y, std::size_t n_y, const double* X, std::size_t n_x, QuatOrder order,
                       double* tau, double* J_tau_Y, double* J_tau_X, const Options& o) {
  return binary("so3_minus_right", Binary::minus_right, Y, n_y, X, n_x, order, tau, J_tau_Y, J_tau_X, o);
}
Report so3_minus_left(const double* Y, std::size_t n_y, const double* X, std::size_t n_x, QuatOrder order,
                      double* tau, double* J_tau_Y, double* J_tau_X, const Options& o) {
  return binary("so3_minus_left", Binary::minus_left, Y, n_y, X, n_x, order, tau, J_tau_Y, J_tau_X, o);
}

}  // namespace rotkit::batch
