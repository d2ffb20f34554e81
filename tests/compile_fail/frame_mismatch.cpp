// Negative compile test for include/rotkit/typed.hpp. Compiled once per case by
// check_compile.py (tests/compile_fail/CMakeLists.txt): every MISMATCH_* case must be
// rejected with rotkit's static_assert message, and the OK case (positive control) must
// compile, so the test cannot pass merely because of an unrelated error.
#include <rotkit/typed.hpp>

#include <type_traits>

struct World {};
struct Body {};
struct Camera {};

int main() {
  const rotkit::Rot<World, Body> R_WB(rotkit::RotationMatrixd::Rz(0.3));
  const rotkit::Rot<Body, Camera> R_BC(rotkit::RotationMatrixd::Rx(0.2));
  const rotkit::Vec<Camera> p_C(1.0, 2.0, 3.0);
  const rotkit::Vec<World> p_W(0.0, 0.0, 1.0);
#if defined(CASE_OK)
  const rotkit::Rot<World, Camera> R_WC = R_WB * R_BC;    // inner frames cancel
  const rotkit::Vec<World> q_W = R_WC * p_C + p_W;         // same-frame sum
  const rotkit::Rot<Camera, World> R_CW = R_WC.inverse();  // tags swap
  const rotkit::Vec<Camera> q_C = R_CW * q_W;
  // R_WC is the orientation of Camera expressed in World.
  static_assert(std::is_same_v<rotkit::Rot<World, Camera>::Of, Camera>);
  static_assert(std::is_same_v<rotkit::Rot<World, Camera>::Expressed_in, World>);
  static_assert(std::is_same_v<rotkit::Quat<World, Camera>::Of, Camera>);
  static_assert(std::is_same_v<rotkit::Quat<World, Camera>::Expressed_in, World>);
  static_assert(std::is_same_v<rotkit::Vec<World>::Frame, World>);
  return q_C.norm() > 0 ? 0 : 1;
#elif defined(CASE_MISMATCH_ROT_ROT)
  const auto bad = R_BC * R_WB;  // Rot<Body, Camera> * Rot<World, Body>: Camera ≠ World
  (void)bad;
#elif defined(CASE_MISMATCH_ROT_VEC)
  const auto bad = R_WB * p_C;  // Rot<World, Body> * Vec<Camera>: Body ≠ Camera
  (void)bad;
#elif defined(CASE_MISMATCH_VEC_ADD)
  const auto bad = p_C + p_W;  // Vec<Camera> + Vec<World>
  (void)bad;
#elif defined(CASE_MISMATCH_INVERSE)
  const rotkit::Rot<World, Body> bad = R_WB.inverse();  // inverse is Rot<Body, World>
  (void)bad;
#elif defined(CASE_MISMATCH_QUAT)
  const rotkit::Quat<World, Body> q_WB(R_WB);
  const rotkit::Quat<World, Body> q_WB2(R_WB);
  const auto bad = q_WB * q_WB2;  // Quat<World, Body> * Quat<World, Body>: Body ≠ World
  (void)bad;
#else
#error "define one CASE_* macro"
#endif
  return 0;
}
