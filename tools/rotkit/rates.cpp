// rotkit rates: Euler rates ↔ angular velocity for any of the 24 sequences (euler_rates.hpp).
//
//   rotkit rates --seq SEQ --angles A B C (--omega-body X Y Z | --omega-fixed X Y Z | --rates A B C)
//                [--deg] [--json] [--tolerance T]
//
// Given an angular velocity (body or fixed frame) it prints the Euler rates Θ̇ = E(Θ)⁻¹ ω;
// given the rates it prints ω_B = E_B(Θ) Θ̇ and ω_A = E_A(Θ) Θ̇. The inverse map refuses
// configurations within the tolerance of gimbal lock (exit 3, with the distance to the lock);
// a result that overflows (in rad/s, or in deg/s after the conversion) is refused too (exit 3).
// Parse the arguments, call the library, check and print. Units: angles through deg_to_rad
// (reduced modulo 360°), rates and angular velocities through deg_to_rad_linear (deg/s are
// not reduced). Conventions: docs/CONVENTIONS.md §2–3; derivation: docs/kinematics.md.
#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include <rotkit/angles.hpp>
#include <rotkit/euler.hpp>
#include <rotkit/euler_rates.hpp>

#include "common.hpp"

namespace rotkit::cli {
namespace {

struct RatesOptions {
  std::string seq;
  std::vector<std::string> angles, omega_body, omega_fixed, rates;
  bool deg = false;
  bool json = false;
  std::string tolerance;
};

Eigen::Vector3d parse3(const std::vector<std::string>& v, const std::string& flag) {
  if (v.size() != 3) throw usage_error(flag + " needs 3 values, got " + std::to_string(v.size()));
  return Eigen::Vector3d(parse_number(v[0], flag + " value 1"), parse_number(v[1], flag + " value 2"),
                         parse_number(v[2], flag + " value 3"));
}

Eigen::Vector3d angles_to_rad(const Eigen::Vector3d& v, bool deg) {
  return deg ? Eigen::Vector3d(deg_to_rad(v[0]), deg_to_rad(v[1]), deg_to_rad(v[2])) : v;
}
Eigen::Vector3d rates_to_rad(const Eigen::Vector3d& v, bool deg) {
  return deg ? Eigen::Vector3d(deg_to_rad_linear(v[0]), deg_to_rad_linear(v[1]), deg_to_rad_linear(v[2])) : v;
}
/// A result in the output unit, checked: every number printed is finite.
std::vector<double> output(const Eigen::Vector3d& v, bool deg, const std::string& what) {
  const std::vector<double> out =
      deg ? std::vector<double>{rad_to_deg(v[0]), rad_to_deg(v[1]), rad_to_deg(v[2])} : std::vector<double>{v[0], v[1], v[2]};
  require_finite_output(out, what, deg ? "deg/s" : "rad/s");
  return out;
}

std::string text_vector(const std::vector<double>& v) {
  return shortest(v[0]) + " " + shortest(v[1]) + " " + shortest(v[2]);
}

void run_rates(const RatesOptions& o, const Context& ctx) {
  EulerSequence seq("ZYX");
  try {
    seq = EulerSequence(o.seq);
  } catch (const invalid_euler_sequence& e) {
    throw usage_error("--seq: " + library_message(e));
  }
  const int given = !o.omega_body.empty() + !o.omega_fixed.empty() + !o.rates.empty();
  if (given != 1)
    throw usage_error(std::string(given == 0 ? "nothing to convert" : "more than one input") +
                      ": give exactly one of --omega-body X Y Z, --omega-fixed X Y Z (angular velocity -> Euler "
                      "rates) or --rates A B C (Euler rates -> angular velocity)");
  const Eigen::Vector3d angles = angles_to_rad(parse3(o.angles, "--angles"), o.deg);
  double tol = euler_rate_lock_tolerance<double>();
  if (!o.tolerance.empty()) {
    tol = parse_number(o.tolerance, "--tolerance");
    if (tol < 0) throw invalid_input_error("--tolerance " + o.tolerance + " is negative; it is a distance in radians");
  }
  const std::string unit = o.deg ? "deg/s" : "rad/s";

  if (!o.rates.empty()) {
    const Eigen::Vector3d rates = rates_to_rad(parse3(o.rates, "--rates"), o.deg);
    const auto w_B = output(angular_velocity_from_euler_rates_body(seq, angles, rates), o.deg, "omega_body");
    const auto w_A =
        output(angular_velocity_from_euler_rates_fixed(seq, angles, rates), o.deg, "omega_fixed");
    if (o.json) {
      ctx.out << JsonObject().add("omega_body", json_array(w_B)).add("omega_fixed", json_array(w_A)).str() << "\n";
    } else {
      ctx.out << "omega_body  (" << unit << ", moving frame): " << text_vector(w_B) << "\n"
              << "omega_fixed (" << unit << ", fixed frame):  " << text_vector(w_A) << "\n";
    }
    return;
  }

  const bool body = !o.omega_body.empty();
  const Eigen::Vector3d w =
      rates_to_rad(parse3(body ? o.omega_body : o.omega_fixed, body ? "--omega-body" : "--omega-fixed"), o.deg);
  Eigen::Vector3d rates;
  try {
    rates = body ? euler_rates_from_angular_velocity_body(seq, angles, w, tol)
                 : euler_rates_from_angular_velocity_fixed(seq, angles, w, tol);
  } catch (const singular_configuration& e) {
    throw invalid_input_error("singular configuration: " + library_message(e));
  }
  const auto r = output(rates, o.deg, "rates");
  if (o.json) {
    ctx.out << JsonObject().add("rates", json_array(r)).str() << "\n";
  } else {
    ctx.out << "rates (" << seq.to_string() << ", " << unit << ", in the order of the angles): " << text_vector(r)
            << "\n";
  }
}

const char* const rates_footer = R"(Maps (CONVENTIONS §3; every sequence, intrinsic upper case, extrinsic lower case):
  --rates A B C        omega_body = E_B(angles) rates, omega_fixed = E_A(angles) rates = R omega_body
  --omega-body X Y Z   rates = E_B(angles)^-1 omega_body  (omega in the moving frame, as a gyro measures it)
  --omega-fixed X Y Z  rates = E_A(angles)^-1 omega_fixed (omega in the fixed frame)
Angles in the order the sequence is written, in radians (degrees with --deg); rates and angular
velocities in rad/s (deg/s with --deg). Numbers are printed in shortest round-trip form.
The inverse map is singular at gimbal lock (middle angle ±90° for Tait-Bryan, 0 or 180° for
proper Euler): within --tolerance radians of it (default 1.4901161193847656e-08 = sqrt(eps))
rotkit refuses with exit code 3 instead of printing huge or infinite rates.

Examples:
  rotkit rates --seq ZYX --angles 10 20 30 --deg --omega-body 1 2 3
  rotkit rates --seq zxz --angles 0.1 0.5 -0.3 --rates 1 0 0 --json
JSON: {"rates": [a, b, c]} or {"omega_body": [x, y, z], "omega_fixed": [x, y, z]}.
Exit codes: 0 ok, 2 usage error, 3 invalid input (including gimbal lock).)";

}  // namespace

void register_rates(CLI::App& app, const Context& ctx) {
  auto opts = std::make_shared<RatesOptions>();
  CLI::App* sub = app.add_subcommand("rates", "Euler rates <-> angular velocity for any Euler sequence");
  restores_values(sub->add_option("--seq", opts->seq, "Euler sequence, e.g. ZYX (intrinsic) or zxz (extrinsic)")->required());
  restores_values(sub->add_option("--angles", opts->angles, "The three Euler angles")->required()->expected(3));
  restores_values(
      sub->add_option("--omega-body", opts->omega_body, "Angular velocity in the moving (body) frame -> Euler rates")
          ->expected(3));
  restores_values(
      sub->add_option("--omega-fixed", opts->omega_fixed, "Angular velocity in the fixed frame -> Euler rates")->expected(3));
  restores_values(sub->add_option("--rates", opts->rates, "Euler rates -> angular velocity in both frames")->expected(3));
  sub->add_flag("--deg", opts->deg, "Angles in degrees, rates and angular velocities in deg/s (in and out)");
  sub->add_flag("--json", opts->json, "Print one JSON object");
  restores_values(sub->add_option("--tolerance", opts->tolerance,
                                  "Refuse when the middle angle is within this many radians of gimbal lock (default sqrt(eps))"));
  sub->footer(rates_footer);
  sub->callback([opts, ctx] { run_rates(*opts, ctx); });
}

}  // namespace rotkit::cli
