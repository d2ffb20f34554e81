// Euler rates vs angular velocity (lecture §8, CONVENTIONS §3). For intrinsic ZYX (ψ, θ, φ)
// the body angular velocity is ω_B = E(Θ) Θ̇ with
//   ωx = φ̇ − ψ̇ sin θ,   ωy = ψ̇ cos θ sin φ + θ̇ cos φ,   ωz = ψ̇ cos θ cos φ − θ̇ sin φ,
// and the inverse ψ̇ = (ωy sin φ + ωz cos φ) / cos θ blows up at θ = ±90° (gimbal lock).
// Also shown: the costly mistake of integrating Euler angles with the body rates.
#include <cmath>
#include <rotkit/rotkit.hpp>

#include "check.hpp"

using example::check;
using rotkit::EulerSequence;
using rotkit::RotationMatrixd;
using Eigen::Vector3d;

int main() {
  const EulerSequence zyx("ZYX");
  example::section("E(Θ) for ZYX at ψ = 10°, θ = 20°, φ = 30°");
  const Vector3d a(rotkit::deg_to_rad(10.0), rotkit::deg_to_rad(20.0), rotkit::deg_to_rad(30.0));
  const Eigen::Matrix3d E = rotkit::euler_rate_matrix_body(zyx, a);
  example::print("E_B", E);
  const double th = a[1], ph = a[2];
  Eigen::Matrix3d lecture;
  lecture << -std::sin(th), 0, 1, std::cos(th) * std::sin(ph), std::cos(ph), 0, std::cos(th) * std::cos(ph), -std::sin(ph), 0;
  check((E - lecture).cwiseAbs().maxCoeff() < 1e-15, "E_B matches the lecture's formulas (columns ψ̇, θ̇, φ̇)");
  const Vector3d rates(0.1, -0.2, 0.3);
  const Vector3d w_B = E * rates, w_A = rotkit::angular_velocity_from_euler_rates_fixed(zyx, a, rates);
  check((w_A - rotkit::euler_to_rotation_matrix(zyx, a) * w_B).norm() < 1e-15, "fixed-frame ω_A = R ω_B");
  check((rotkit::euler_rates_from_angular_velocity_body(zyx, a, w_B) - rates).norm() < 1e-15,
        "Θ̇ = E⁻¹ ω_B recovers the rates");

  example::section("approaching θ = 90°: ω_B = (0, 0, 1) rad/s, ψ = φ = 0");
  std::printf("   θ (deg)        ψ̇ (rad/s)      φ̇ (rad/s)     distance to lock\n");
  double last = 0;
  for (double deg : {0.0, 45.0, 80.0, 89.0, 89.9, 89.99, 89.9999}) {
    const Vector3d t(0, rotkit::deg_to_rad(deg), 0);
    const Vector3d r = rotkit::euler_rates_from_angular_velocity_body(zyx, t, Vector3d(0, 0, 1));
    std::printf("  %9.4f  %14.6g %14.6g     %.3g rad\n", deg, r[0], r[2], rotkit::euler_rate_lock_distance(zyx, t));
    last = r[0];
  }
  check(std::fabs(last - 1 / std::cos(rotkit::deg_to_rad(89.9999))) < 1e-3, "ψ̇ = ωz cos φ / cos θ grows like 1/cos θ");
  bool refused = false;
  try {
    rotkit::euler_rates_from_angular_velocity_body(zyx, Vector3d(0, M_PI / 2, 0), Vector3d(0, 0, 1));
  } catch (const rotkit::singular_configuration& e) {
    refused = true;
    std::printf("at θ = 90°: %s\n", e.what());
  }
  check(refused, "at θ = 90° the inverse map refuses (singular_configuration), never inf/NaN");
  const auto st = rotkit::euler_rates_from_angular_velocity_body_status(zyx, Vector3d(0, -M_PI / 2, 0), Vector3d(0, 0, 1));
  check(!st.ok && st.value.allFinite(), "θ = −90° too, and the status variant reports it without throwing");
  check(!rotkit::is_euler_rate_singular(EulerSequence("ZYZ"), Vector3d(0, M_PI / 2, 0)),
        "ZYZ at θ = 90° is fine: each sequence has its lock elsewhere (ZYZ: θ = 0 or 180°)");

  example::section("the costly mistake: integrating Euler angles with body rates");
  // A body spins with constant ω_B for 5 s, starting from ψ = θ = φ = 0.
  const Vector3d w(0.4, 0.3, 0.6);
  const double T = 5.0;
  const int N = 5000;
  const double h = T / N;
  const RotationMatrixd truth = RotationMatrixd::from_rotation_vector(w * T);  // exact for constant ω_B
  // Wrong: treat (ωz, ωy, ωx) as (ψ̇, θ̇, φ̇).
  Vector3d wrong(0, 0, 0), right(0, 0, 0);
  for (int n = 0; n < N; ++n) {
    wrong += Vector3d(w[2], w[1], w[0]) * h;
    // Right: Θ̇ = E(Θ)⁻¹ ω_B (classical RK4 on the angles; fine while far from the lock).
    const auto f = [&](const Vector3d& th_) {
      return rotkit::euler_rates_from_angular_velocity_body(zyx, th_, w);
    };
    const Vector3d k1 = f(right), k2 = f(right + h / 2 * k1), k3 = f(right + h / 2 * k2), k4 = f(right + h * k3);
    right += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  const double err_wrong = rotkit::euler_to_rotation_matrix(zyx, wrong).angle_to(truth);
  const double err_right = rotkit::euler_to_rotation_matrix(zyx, right).angle_to(truth);
  std::printf("orientation error after %.0f s: body rates as Euler rates %.2f°,  Θ̇ = E⁻¹ω %.2g°\n", T,
              rotkit::rad_to_deg(err_wrong), rotkit::rad_to_deg(err_right));
  check(err_wrong > rotkit::deg_to_rad(10.0), "using body rates as Euler rates is wrong by more than 10°");
  check(err_right < 1e-9, "integrating Θ̇ = E⁻¹ ω_B is right (to the integrator's accuracy)");
  return example::report();
}
