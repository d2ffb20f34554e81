// Tests for include/rotkit/frames.hpp (frame graph, kinematic chains) and
// include/rotkit/typed.hpp (compile-time frame-checked rotations). CONVENTIONS §1.
//
// References: products of the standard axis rotations written out in the test (the lecture's
// two-link planar chain ᴼ₂R = Rz(θ1 + θ2) and its four-frame constrained object), and the
// untyped RotationMatrix computation for the typed layer. The compile-time rejection of
// mismatched frames is tested in tests/compile_fail/.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <rotkit/frames.hpp>
#include <rotkit/rotkit.hpp>
#include <rotkit/typed.hpp>
#include <type_traits>

namespace {

using rotkit::FrameGraphd;
using rotkit::RotationMatrixd;
using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

// The lecture's constrained object: 0→1 Rz(θ1), 1→2 Rx(θ2), 2→3 Rz(45°), 3→4 Rx(θ3).
FrameGraphd lecture_object() {
  FrameGraphd g("0");
  g.add_joint_frame("1", "0", Vector3d::UnitZ());
  g.add_joint_frame("2", "1", Vector3d::UnitX());
  g.add_fixed_frame("3", "2", RotationMatrixd::Rz(rotkit::deg_to_rad(45.0)));
  g.add_joint_frame("4", "3", Vector3d::UnitX());
  return g;
}

TEST(FrameGraph, LectureFourFrameObject) {
  FrameGraphd g = lecture_object();
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  for (int n = 0; n < 50; ++n) {
    const double t1 = u(rng), t2 = u(rng), t3 = u(rng);
    g.set_joint("1", t1);
    g.set_joint("2", t2);
    g.set_joint("4", t3);
    const RotationMatrixd Rz45 = RotationMatrixd::Rz(kPi / 4);
    const RotationMatrixd R04 = RotationMatrixd::Rz(t1) * RotationMatrixd::Rx(t2) * Rz45 * RotationMatrixd::Rx(t3);
    EXPECT_LE(g.rotation("0", "4").angle_to(R04), 1e-15 * 8);
    EXPECT_LE(g.rotation("4", "0").angle_to(R04.inverse()), 1e-15 * 8);
    EXPECT_LE(g.rotation("2", "4").angle_to(Rz45 * RotationMatrixd::Rx(t3)), 1e-15 * 4);
    EXPECT_LE(g.rotation("1", "3").angle_to(RotationMatrixd::Rx(t2) * Rz45), 1e-15 * 4);
    EXPECT_LE(g.rotation("3", "1").angle_to((RotationMatrixd::Rx(t2) * Rz45).inverse()), 1e-15 * 4);
    EXPECT_EQ(g.rotation("2", "2").matrix(), Eigen::Matrix3d::Identity());
    EXPECT_EQ(g.joint("2"), t2);
    // p_0 = R_04 p_4.
    const Vector3d p4(0.3, -1.0, 2.0);
    EXPECT_LE((g.express(p4, "4", "0") - R04 * p4).norm(), 1e-14);
  }
}

TEST(FrameGraph, TwoLinkPlanarChainAddsTheAngles) {
  // ᴼ₂R = Rz(θ1) Rz(θ2) = Rz(θ1 + θ2) (lecture, the two-link planar arm).
  FrameGraphd g("0");
  g.add_joint_frame("1", "0", Vector3d::UnitZ(), RotationMatrixd(), 0.4);
  g.add_joint_frame("2", "1", Vector3d::UnitZ(), RotationMatrixd(), -1.1);
  EXPECT_LE(g.rotation("0", "2").angle_to(RotationMatrixd::Rz(0.4 - 1.1)), 1e-16 * 4);
  g.set_joint("2", 2.0);
  EXPECT_LE(g.rotation("0", "2").angle_to(RotationMatrixd::Rz(2.4)), 1e-15);
}

TEST(FrameGraph, BranchesMeetAtTheCommonAncestor) {
  FrameGraphd g("world");
  const RotationMatrixd R_wa = rotkit::rpy(0.1, 0.2, 0.3), R_ab = RotationMatrixd::Ry(0.7),
                        R_wc = rotkit::rpy(-0.4, 0.5, 1.0), R_cd = RotationMatrixd::Rx(-0.2);
  g.add_fixed_frame("a", "world", R_wa);
  g.add_fixed_frame("b", "a", R_ab);
  g.add_fixed_frame("c", "world", R_wc);
  g.add_fixed_frame("d", "c", R_cd);
  // R_bd = R_wbᵀ R_wd.
  const RotationMatrixd R_bd = (R_wa * R_ab).inverse() * (R_wc * R_cd);
  EXPECT_LE(g.rotation("b", "d").angle_to(R_bd), 1e-15 * 8);
  EXPECT_LE(g.rotation("d", "b").angle_to(R_bd.inverse()), 1e-15 * 8);
  EXPECT_LE(g.rotation("a", "b").angle_to(R_ab), 0.0);  // parent → child is the edge itself
  EXPECT_EQ(g.rotation_to_parent("d").matrix(), R_cd.matrix());
  EXPECT_EQ(g.parent("d"), "c");
  EXPECT_EQ(g.parent("world"), "");
  EXPECT_EQ(g.frames().size(), 5u);
}

TEST(FrameGraph, GeneralAxisOffsetAndFunctionJoints) {
  FrameGraphd g;
  const Vector3d n = Vector3d(1, 1, 0).normalized();
  const RotationMatrixd off = RotationMatrixd::Rx(0.5);
  g.add_joint_frame("j", "world", n, off, 0.8);
  EXPECT_LE(g.rotation("world", "j").angle_to(off * RotationMatrixd::from_axis_angle(n, 0.8)), 1e-15 * 4);
  // A coupled joint: rotation about z by 2q.
  g.add_joint_frame("k", "j", [](const double& q) { return RotationMatrixd::Rz(2 * q); }, 0.25);
  EXPECT_LE(g.rotation("j", "k").angle_to(RotationMatrixd::Rz(0.5)), 1e-16);
  g.set_joint("k", -1.0);
  EXPECT_LE(g.rotation("j", "k").angle_to(RotationMatrixd::Rz(-2.0)), 1e-16 * 4);
}

TEST(FrameGraph, ReparentMovesASubtree) {
  FrameGraphd g;
  g.add_fixed_frame("table", "world", RotationMatrixd::Rz(0.3));
  g.add_joint_frame("gripper", "world", Vector3d::UnitZ(), RotationMatrixd(), 1.0);
  g.add_fixed_frame("cup", "table", RotationMatrixd::Rx(0.2));
  g.add_fixed_frame("handle", "cup", RotationMatrixd::Ry(0.1));
  g.reparent("cup", "gripper", RotationMatrixd::Ry(-0.4));
  EXPECT_EQ(g.parent("cup"), "gripper");
  EXPECT_LE(g.rotation("world", "handle")
                .angle_to(RotationMatrixd::Rz(1.0) * RotationMatrixd::Ry(-0.4) * RotationMatrixd::Ry(0.1)),
            1e-15 * 4);
  EXPECT_THROW(g.set_joint("cup", 0.0), rotkit::not_a_joint);  // now fixed to the gripper
}

TEST(FrameGraph, ClearErrors) {
  FrameGraphd g = lecture_object();
  // Unknown frames, in every entry point, naming the frame and listing known ones.
  std::string m = message_of([&] { g.rotation("0", "5"); });
  EXPECT_NE(m.find("no frame named \"5\""), std::string::npos) << m;
  EXPECT_NE(m.find("\"4\""), std::string::npos) << m;
  EXPECT_THROW(g.rotation("x", "0"), rotkit::unknown_frame);
  EXPECT_THROW(g.set_joint("nope", 1.0), rotkit::unknown_frame);
  EXPECT_THROW(g.add_fixed_frame("5", "nope", RotationMatrixd()), rotkit::unknown_frame);
  EXPECT_THROW(g.parent("nope"), rotkit::unknown_frame);
  // Duplicate names.
  m = message_of([&] { g.add_fixed_frame("3", "1", RotationMatrixd()); });
  EXPECT_NE(m.find("\"3\" already exists (parent \"2\")"), std::string::npos) << m;
  EXPECT_THROW(g.add_root("0"), rotkit::duplicate_frame);
  // Cycles.
  m = message_of([&] { g.reparent("1", "4", RotationMatrixd()); });
  EXPECT_NE(m.find("cycle"), std::string::npos) << m;
  EXPECT_NE(m.find("\"4\" → \"3\" → \"2\" → \"1\""), std::string::npos) << m;
  EXPECT_THROW(g.reparent("2", "2", RotationMatrixd()), rotkit::frame_cycle);
  EXPECT_EQ(g.parent("1"), "0");  // a refused reparent changes nothing
  // Disconnected trees.
  g.add_root("moon");
  g.add_fixed_frame("lander", "moon", RotationMatrixd::Rx(1.0));
  m = message_of([&] { g.rotation("4", "lander"); });
  EXPECT_NE(m.find("no common ancestor"), std::string::npos) << m;
  EXPECT_NE(m.find("tree of \"moon\""), std::string::npos) << m;
  EXPECT_THROW(g.rotation("lander", "0"), rotkit::disconnected_frames);
  g.reparent("moon", "0", RotationMatrixd::Rz(0.5));  // now connected
  EXPECT_LE(g.rotation("0", "lander").angle_to(RotationMatrixd::Rz(0.5) * RotationMatrixd::Rx(1.0)), 1e-15);
  // Joints.
  EXPECT_THROW(g.set_joint("3", 1.0), rotkit::not_a_joint);
  EXPECT_THROW(g.joint("0"), rotkit::not_a_joint);
  EXPECT_THROW(g.set_joint("1", NAN), rotkit::non_finite_input);
  EXPECT_THROW(g.add_joint_frame("j", "0", Vector3d(1, 1, 0)), rotkit::invalid_input);  // not unit
  EXPECT_THROW(g.add_joint_frame("j", "0", rotkit::FrameGraphd::JointFunction()), rotkit::invalid_input);
  EXPECT_THROW(g.add_fixed_frame("", "0", RotationMatrixd()), rotkit::invalid_input);
  EXPECT_THROW(g.rotation_to_parent("0"), rotkit::invalid_input);
  // Every error type is an invalid_input.
  static_assert(std::is_base_of_v<rotkit::invalid_input, rotkit::unknown_frame>);
  static_assert(std::is_base_of_v<rotkit::invalid_input, rotkit::frame_cycle>);
  static_assert(std::is_base_of_v<rotkit::invalid_input, rotkit::disconnected_frames>);
}

// ----------------------------------------------------------------------------------------
// Typed frames

struct World {};
struct Body {};
struct Camera {};

TEST(TypedFrames, CompositionCancelsInnerFramesAndMatchesUntypedMath) {
  const RotationMatrixd R_wb = rotkit::rpy(0.1, -0.7, 2.0), R_bc = RotationMatrixd::Rz(0.5);
  const rotkit::Rot<World, Body> tR_wb(R_wb);
  const rotkit::Rot<Body, Camera> tR_bc(R_bc);
  const auto tR_wc = tR_wb * tR_bc;
  static_assert(std::is_same_v<std::decay_t<decltype(tR_wc)>, rotkit::Rot<World, Camera>>);
  static_assert(std::is_same_v<decltype(tR_wc.inverse()), rotkit::Rot<Camera, World>>);
  EXPECT_EQ(tR_wc.matrix(), (R_wb * R_bc).matrix());  // bit for bit: the same operations

  const rotkit::Vec<Camera> p_c(1.0, -2.0, 0.5);
  const auto p_w = tR_wb * tR_bc * p_c;
  static_assert(std::is_same_v<std::decay_t<decltype(p_w)>, rotkit::Vec<World>>);
  EXPECT_EQ(p_w.coords(), (R_wb * R_bc) * p_c.coords());
  // Back again: Rot<Camera, World> * Vec<World> is a Vec<Camera>.
  const rotkit::Vec<Camera> back = tR_wc.inverse() * p_w;
  EXPECT_LE((back - p_c).norm(), 1e-15 * 4);
  // Same-frame vector algebra.
  const rotkit::Vec<World> s = p_w + p_w * 2.0;
  EXPECT_LE((s.coords() - 3 * p_w.coords()).norm(), 1e-15);
  EXPECT_NEAR(p_w.dot(p_w), p_c.dot(p_c), 1e-14);  // rotations preserve the dot product
  EXPECT_NEAR(p_w.cross(s).norm(), 0.0, 1e-14);
}

TEST(TypedFrames, QuaternionLayerFollowsTheSameRules) {
  const rotkit::Rot<World, Body> R_wb(rotkit::rpy(0.3, 0.2, 0.1));
  const rotkit::Quat<World, Body> q_wb(R_wb);
  const rotkit::Quat<Body, Camera> q_bc(rotkit::UnitQuaterniond::Rx(0.9));
  const auto q_wc = q_wb * q_bc;
  static_assert(std::is_same_v<std::decay_t<decltype(q_wc)>, rotkit::Quat<World, Camera>>);
  const rotkit::Vec<Camera> p(0.0, 1.0, 0.0);
  EXPECT_LE(((q_wc * p) - (R_wb * rotkit::Rot<Body, Camera>(RotationMatrixd::Rx(0.9)) * p)).norm(), 1e-15 * 4);
  EXPECT_LE(q_wc.inverse().to_rot().angle_to((q_wc.to_rot()).inverse()), 1e-15);
}

TEST(TypedFrames, AddNoStorage) {
  static_assert(sizeof(rotkit::Rot<World, Body>) == sizeof(RotationMatrixd));
  static_assert(sizeof(rotkit::Vec<World>) == sizeof(Vector3d));
  static_assert(sizeof(rotkit::Quat<World, Body>) == sizeof(rotkit::UnitQuaterniond));
  static_assert(std::is_trivially_copyable_v<rotkit::Rot<World, Body>> ==
                std::is_trivially_copyable_v<RotationMatrixd>);
  SUCCEED();
}

TEST(FrameGraph, FloatGraphAndTypedFloat) {
  rotkit::FrameGraphf g("0");
  g.add_joint_frame("1", "0", Eigen::Vector3f::UnitZ());
  g.add_joint_frame("2", "1", Eigen::Vector3f(0.6f, 0.8f, 0.0f));
  g.set_joint("1", 0.5f);
  g.set_joint("2", -0.25f);
  const rotkit::RotationMatrixf expected =
      rotkit::RotationMatrixf::Rz(0.5f) * rotkit::RotationMatrixf::from_axis_angle(Eigen::Vector3f(0.6f, 0.8f, 0.0f), -0.25f);
  EXPECT_LE(g.rotation("0", "2").angle_to(expected), 4e-7f);
  const rotkit::Rot<World, Body, float> R_wb(rotkit::RotationMatrixf::Rx(0.3f));
  const rotkit::Vec<Body, float> p_b(1.0f, 2.0f, 3.0f);
  EXPECT_LE(((R_wb * p_b).coords() - rotkit::RotationMatrixf::Rx(0.3f) * p_b.coords()).norm(), 0.0f);
}

}  // namespace
