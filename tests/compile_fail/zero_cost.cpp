// Zero-cost check for include/rotkit/typed.hpp: each computation written twice, with plain
// RotationMatrix / Eigen::Vector3d (plain_*) and with frame-tagged Rot / Vec (typed_*).
// check_zero_cost.py compiles this file with -O2 -S and compares each pair's instructions.
// extern "C" keeps the symbol names plain; the inputs come through pointers so that nothing
// is constant-folded away.
#include <rotkit/typed.hpp>

namespace {
struct World {};
struct Body {};
struct Arm {};
struct Tool {};
using rotkit::RotationMatrixd;
using rotkit::Rot;
using rotkit::Vec;
using Mat = Eigen::Map<const Eigen::Matrix3d>;
using In3 = Eigen::Map<const Eigen::Vector3d>;
using Out3 = Eigen::Map<Eigen::Vector3d>;
using Out33 = Eigen::Map<Eigen::Matrix3d>;
}  // namespace

// R_WA = R_WB R_BA
extern "C" void plain_compose(const double* a, const double* b, double* out) {
  const auto R_WB = RotationMatrixd::make_unchecked(Mat{a});
  const auto R_BA = RotationMatrixd::make_unchecked(Mat{b});
  Out33{out} = (R_WB * R_BA).matrix();
}
extern "C" void typed_compose(const double* a, const double* b, double* out) {
  const auto R_WB = Rot<World, Body>::make_unchecked(Mat{a});
  const auto R_BA = Rot<Body, Arm>::make_unchecked(Mat{b});
  Out33{out} = (R_WB * R_BA).matrix();
}

// p_W = R_WB p_B
extern "C" void plain_apply(const double* a, const double* p, double* out) {
  const auto R_WB = RotationMatrixd::make_unchecked(Mat{a});
  const Eigen::Vector3d p_B{In3{p}};
  Out3{out} = R_WB * p_B;
}
extern "C" void typed_apply(const double* a, const double* p, double* out) {
  const auto R_WB = Rot<World, Body>::make_unchecked(Mat{a});
  const Vec<Body> p_B{In3{p}};
  Out3{out} = (R_WB * p_B).coords();
}

// p_B = R_WBᵀ p_W
extern "C" void plain_inverse_apply(const double* a, const double* p, double* out) {
  const auto R_WB = RotationMatrixd::make_unchecked(Mat{a});
  const Eigen::Vector3d p_W{In3{p}};
  Out3{out} = R_WB.inverse() * p_W;
}
extern "C" void typed_inverse_apply(const double* a, const double* p, double* out) {
  const auto R_WB = Rot<World, Body>::make_unchecked(Mat{a});
  const Vec<World> p_W{In3{p}};
  Out3{out} = (R_WB.inverse() * p_W).coords();
}

// R_WT = R_WB R_BA R_TAᵀ
extern "C" void plain_chain3(const double* a, const double* b, const double* c, double* out) {
  const auto R_WB = RotationMatrixd::make_unchecked(Mat{a});
  const auto R_BA = RotationMatrixd::make_unchecked(Mat{b});
  const auto R_TA = RotationMatrixd::make_unchecked(Mat{c});
  Out33{out} = (R_WB * R_BA * R_TA.inverse()).matrix();
}
extern "C" void typed_chain3(const double* a, const double* b, const double* c, double* out) {
  const auto R_WB = Rot<World, Body>::make_unchecked(Mat{a});
  const auto R_BA = Rot<Body, Arm>::make_unchecked(Mat{b});
  const auto R_TA = Rot<Tool, Arm>::make_unchecked(Mat{c});
  Out33{out} = (R_WB * R_BA * R_TA.inverse()).matrix();
}

// p_W = R_WB R_BA p_A
extern "C" void plain_chain_apply(const double* a, const double* b, const double* p, double* out) {
  const auto R_WB = RotationMatrixd::make_unchecked(Mat{a});
  const auto R_BA = RotationMatrixd::make_unchecked(Mat{b});
  const Eigen::Vector3d p_A{In3{p}};
  Out3{out} = R_WB * R_BA * p_A;
}
extern "C" void typed_chain_apply(const double* a, const double* b, const double* p, double* out) {
  const auto R_WB = Rot<World, Body>::make_unchecked(Mat{a});
  const auto R_BA = Rot<Body, Arm>::make_unchecked(Mat{b});
  const Vec<Arm> p_A{In3{p}};
  Out3{out} = (R_WB * R_BA * p_A).coords();
}

// p_W = R_WB R_BA R_TAᵀ p_T
extern "C" void plain_chain_inverse_apply(const double* a, const double* b, const double* c, const double* p,
                                          double* out) {
  const auto R_WB = RotationMatrixd::make_unchecked(Mat{a});
  const auto R_BA = RotationMatrixd::make_unchecked(Mat{b});
  const auto R_TA = RotationMatrixd::make_unchecked(Mat{c});
  const Eigen::Vector3d p_T{In3{p}};
  Out3{out} = R_WB * R_BA * R_TA.inverse() * p_T;
}
extern "C" void typed_chain_inverse_apply(const double* a, const double* b, const double* c, const double* p,
                                          double* out) {
  const auto R_WB = Rot<World, Body>::make_unchecked(Mat{a});
  const auto R_BA = Rot<Body, Arm>::make_unchecked(Mat{b});
  const auto R_TA = Rot<Tool, Arm>::make_unchecked(Mat{c});
  const Vec<Tool> p_T{In3{p}};
  Out3{out} = (R_WB * R_BA * R_TA.inverse() * p_T).coords();
}
