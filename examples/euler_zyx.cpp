// Z-Y-X Euler angles (lecture §5, CONVENTIONS §2): R = Rz(ψ) Ry(θ) Rx(φ), extraction
//   θ = atan2(−r31, √(r11² + r21²)),  ψ = atan2(r21/cθ, r11/cθ),  φ = atan2(r32/cθ, r33/cθ)
// and both gimbal-lock cases: at θ = +90° only φ − ψ is defined (ψ = 0, φ = atan2(r12, r22));
// at θ = −90° only φ + ψ (ψ = 0, φ = −atan2(r12, r22)).
#include <cmath>
#include <rotkit/rotkit.hpp>

#include "check.hpp"

using example::check;
using rotkit::EulerSequence;
using rotkit::RotationMatrixd;
using Eigen::Vector3d;

int main() {
  const EulerSequence zyx("ZYX");
  example::section("regular case");
  const Vector3d a(rotkit::deg_to_rad(40.0), rotkit::deg_to_rad(-25.0), rotkit::deg_to_rad(110.0));
  const RotationMatrixd R = rotkit::euler_to_rotation_matrix(zyx, a);
  example::print("R = Rz(40°) Ry(−25°) Rx(110°)", R.matrix());
  const auto& r = R.matrix();
  const double th = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
  const double ps = std::atan2(r(1, 0) / std::cos(th), r(0, 0) / std::cos(th));
  const double ph = std::atan2(r(2, 1) / std::cos(th), r(2, 2) / std::cos(th));
  std::printf("lecture formula: ψ = %.6f°, θ = %.6f°, φ = %.6f°\n", rotkit::rad_to_deg(ps), rotkit::rad_to_deg(th),
              rotkit::rad_to_deg(ph));
  const auto sol = rotkit::euler_from_rotation_matrix(R, zyx);
  std::printf("rotkit:          ψ = %.6f°, θ = %.6f°, φ = %.6f°   (gimbal lock: %s)\n",
              rotkit::rad_to_deg(sol.angles[0]), rotkit::rad_to_deg(sol.angles[1]), rotkit::rad_to_deg(sol.angles[2]),
              sol.gimbal_lock ? "yes" : "no");
  check((sol.angles - Vector3d(ps, th, ph)).norm() < 1e-14, "rotkit's extraction matches the lecture's formulas");
  check((sol.angles - a).norm() < 1e-14, "and recovers (40°, −25°, 110°)");
  // The other solution (ψ + π, π − θ, φ + π) gives the same matrix.
  check(rotkit::euler_to_rotation_matrix(zyx, sol.alternate).angle_to(R) < 1e-15,
        "the alternate solution (ψ+π, π−θ, φ+π) is the same rotation");

  for (double sign : {+1.0, -1.0}) {
    example::section(sign > 0 ? "gimbal lock, θ = +90°" : "gimbal lock, θ = −90°");
    const double psi = 0.7, phi = -0.2;
    const RotationMatrixd L = rotkit::euler_to_rotation_matrix(zyx, Vector3d(psi, sign * M_PI / 2, phi));
    example::print("R", L.matrix());
    // Only φ − ψ (θ = +90°) or φ + ψ (θ = −90°) is defined: other angle pairs give the same R.
    const RotationMatrixd L2 = rotkit::euler_to_rotation_matrix(zyx, Vector3d(psi + 0.5, sign * M_PI / 2, phi + sign * 0.5));
    check(L.angle_to(L2) < 1e-15, sign > 0 ? "(ψ + 0.5, 90°, φ + 0.5) is the same rotation: only φ − ψ matters"
                                           : "(ψ + 0.5, −90°, φ − 0.5) is the same rotation: only φ + ψ matters");
    const auto s = rotkit::euler_from_rotation_matrix(L, zyx);
    const double expected_phi = sign > 0 ? std::atan2(L(0, 1), L(1, 1)) : -std::atan2(L(0, 1), L(1, 1));
    std::printf("extracted: ψ = %.6f, θ = %.6f°, φ = %.6f   gimbal lock reported: %s\n", s.angles[0],
                rotkit::rad_to_deg(s.angles[1]), s.angles[2], s.gimbal_lock ? "yes" : "no");
    check(s.gimbal_lock, "the lock is reported");
    check(s.angles[0] == 0.0, "policy (Craig's): ψ = 0");
    check(std::fabs(s.angles[2] - expected_phi) < 1e-15,
          sign > 0 ? "φ = atan2(r12, r22)" : "φ = −atan2(r12, r22)");
    check(std::fabs(s.angles[2] - (sign > 0 ? phi - psi : phi + psi)) < 1e-15,
          sign > 0 ? "φ = φ₀ − ψ₀ (the defined combination)" : "φ = φ₀ + ψ₀ (the defined combination)");
    check(rotkit::euler_to_rotation_matrix(zyx, s.angles).angle_to(L) < 1e-15, "the reconstructed rotation is exact");
  }
  return example::report();
}
