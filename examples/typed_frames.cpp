// Compile-time frame checking (typed.hpp, CONVENTIONS §1): Rot<A, B> is R_AB and Vec<A> a vector
// expressed in A. Inner frames must cancel — Rot<A, B> * Rot<B, C> is a Rot<A, C> — and a
// mismatched product does not compile (tests/compile_fail/ proves it in CI). The tags cost
// nothing at run time (tests/compile_fail/zero_cost.cpp: identical -O2 code).
#include <rotkit/rotkit.hpp>

#include <type_traits>

#include "check.hpp"

using example::check;
using rotkit::Rot;
using rotkit::RotationMatrixd;
using rotkit::Vec;

struct World {};
struct Body {};
struct Camera {};

int main() {
  // The body in the world, and a camera on the body.
  const Rot<World, Body> R_WB{rotkit::rpy(0.0, 0.0, rotkit::deg_to_rad(90.0))};   // body yawed 90°
  const Rot<Body, Camera> R_BC{RotationMatrixd::Ry(rotkit::deg_to_rad(90.0))};    // camera looks down
  // A point 2 m along the camera's optical axis (z).
  const Vec<Camera> p_C(0.0, 0.0, 2.0);
  const Vec<World> p_W = R_WB * R_BC * p_C;  // Rot<World, Camera> * Vec<Camera> -> Vec<World>
  std::printf("p_C = (0, 0, 2) in the camera  ->  p_W = (%.6f, %.6f, %.6f) in the world\n", p_W[0], p_W[1], p_W[2]);
  // Camera z = body x (after Ry(90°)), body x = world y (after the 90° yaw).
  check((p_W.coords() - Eigen::Vector3d(0, 2, 0)).norm() < 1e-15, "the optical axis points along world y");
  const Vec<Camera> back = (R_WB * R_BC).inverse() * p_W;  // Rot<Camera, World>
  check((back - p_C).norm() < 1e-15, "inverse() swaps the tags and undoes the rotation");
  // Rot<World, Body> is the orientation *of* Body *expressed in* World: its member aliases say so.
  using R_WB_t = Rot<World, Body>;
  static_assert(std::is_same_v<R_WB_t::Of, Body> && std::is_same_v<R_WB_t::Expressed_in, World>);
  // These would not compile:
  //   R_BC * R_WB;   // static_assert: frame mismatch in Rot<A, B> * Rot<C, D> (Camera ≠ World)
  //   R_WB * p_C;    // static_assert: frame mismatch in Rot<A, B> * Vec<C> (Body ≠ Camera)
  //   p_W + p_C;     // static_assert: frame mismatch in Vec<A> + Vec<B>
  check(sizeof(R_WB) == sizeof(RotationMatrixd) && sizeof(p_C) == sizeof(Eigen::Vector3d),
        "the tags add no storage");
  return example::report();
}
