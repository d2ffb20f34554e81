// Every throwing public function names itself: its exception is a rotkit exception
// whose function() is exactly the public function the caller called, spelled as the caller
// writes it ("RotationMatrix::Rx", "UnitQuaternion::from_axis_angle", "rpy",
// "FrameGraph::express"), never an internal helper, a sibling ("Rx/Ry/Rz") or a function the
// public one delegates to; message() is the text after the name; and what() is
// "rotkit::" + function() + ": " + message() (docs/api-rules.md, "Error messages").
//
// kRows is the table: one row per way of making a public function refuse its input, named
// <function>_<tag> so that a failure names the row. kThrowingFunctions is the hand-written
// list, header by header, of every public function whose doc comment says @throws (plus the
// casts, which refuse what make_unchecked let through); TableCoversEveryThrowingFunction checks
// that the table and the list agree, so adding a throwing function means adding a row.
#include <gtest/gtest.h>

#include <cfloat>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <rotkit/rotkit.hpp>

namespace {

using namespace rotkit;
using Eigen::Matrix3d;
using Eigen::Vector3d;

const double nan = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();
const Vector3d nan3(0, nan, 0);
const Vector3d zero3 = Vector3d::Zero();
const Vector3d ones = Vector3d::Ones();
const Vector3d at_lock(0.3, M_PI / 2, -0.2);  // ZYX: pitch at +90°
constexpr EulerSequence ZYX = sequences::ZYX;
struct World {};
struct Body {};

/// Which rotkit exception a row must throw (the most derived type).
template <typename E>
bool is(const std::exception& e) {
  return dynamic_cast<const E*>(&e) != nullptr;
}
using Kind = bool (*)(const std::exception&);

struct Row {
  const char* header;    // the header that declares the function
  const char* function;  // the expected e.function()
  const char* tag;       // what is wrong with the input (the row's name after the function)
  Kind kind;             // the expected exception type
  std::function<void()> call;
};

std::ostream& operator<<(std::ostream& os, const Row& r) { return os << r.function << " (" << r.tag << ")"; }

/// A rotation about an axis that is not a coordinate axis (whose rotation vectors have no exact
/// length, so that a long one is refused).
UnitQuaterniond oblique() { return UnitQuaterniond::from_rotation_vector(Vector3d(0.6, 0.8, 0)); }

FrameGraphd two_trees() {
  FrameGraphd g("world");
  g.add_fixed_frame("base", "world", RotationMatrixd::Rz(0.5));
  g.add_joint_frame("arm", "base", Vector3d::UnitX());
  g.add_root("moon");
  return g;
}

Matrix3d nan_matrix() {
  Matrix3d M = Matrix3d::Identity();
  M(1, 2) = nan;
  return M;
}

Vector3d nan_w(double) { return nan3; }
Vector3d unit_w(double) { return Vector3d::UnitZ(); }

// A vector whose components are finite but whose length overflows: AxisAngle keeps an angle of
// Inf, which to_quaternion / to_rotation_matrix refuse.
const Vector3d overflowing(DBL_MAX, DBL_MAX, 0);

const std::vector<Row> kRows = {
    // ---- alignment.hpp
    {"alignment.hpp", "align_vectors", "collinear", is<invalid_input>, [] {
       (void)align_vectors(std::vector<Vector3d>{Vector3d::UnitX(), -Vector3d::UnitX()},
                           std::vector<Vector3d>{Vector3d::UnitY(), -Vector3d::UnitY()});
     }},
    {"alignment.hpp", "triad", "zero", is<invalid_input>,
     [] { (void)triad<double>({Vector3d::UnitX(), zero3}, {Vector3d::UnitX(), Vector3d::UnitY()}); }},
    {"alignment.hpp", "shortest_rotation", "nan", is<non_finite_input>,
     [] { (void)shortest_rotation(nan3, Vector3d(1, 0, 0)); }},

    // ---- angles.hpp
    {"angles.hpp", "rotation_vector_deg_to_rad", "too_long", is<invalid_input>,
     [] { (void)rotation_vector_deg_to_rad(Vector3d(1e25, 1e25, 0)); }},
    {"angles.hpp", "wrap_to_pi", "nan", is<non_finite_input>, [] { (void)wrap_to_pi(nan); }},

    // ---- axis_angle.hpp
    {"axis_angle.hpp", "AxisAngle", "non_unit_axis", is<invalid_input>, [] { AxisAngled a(ones, 1.0); }},
    {"axis_angle.hpp", "AxisAngle", "nan_angle", is<non_finite_input>, [] { AxisAngled a(Vector3d::UnitX(), nan); }},
    {"axis_angle.hpp", "AxisAngle::normalized", "zero_axis", is<invalid_input>,
     [] { (void)AxisAngled::normalized(zero3, 1.0); }},
    {"axis_angle.hpp", "AxisAngle::from_rotation_vector", "nan", is<non_finite_input>,
     [] { (void)AxisAngled::from_rotation_vector(nan3); }},
    {"axis_angle.hpp", "AxisAngle::from_rotation_vector", "overflowing_length", is<non_finite_input>,
     [] { (void)AxisAngled::from_rotation_vector(overflowing); }},

    // ---- conversion.hpp
    {"conversion.hpp", "read_rotation", "not_unit", is<conversion_error>, [] {
       (void)read_rotation(Representation::from_name("quat-wxyz"), std::vector<double>{2, 0, 0, 0}, ConversionOptions{});
     }},
    {"conversion.hpp", "write_rotation", "unchecked_nan", is<conversion_error>, [] {
       ConvertedRotation<double> rot;
       rot.R_AB = RotationMatrixd::make_unchecked(nan_matrix());
       (void)write_rotation(Representation::from_name("matrix"), rot, ConversionOptions{});
     }},
    {"conversion.hpp", "convert", "reflection", is<conversion_error>, [] {
       (void)convert(Representation::from_name("matrix"), std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, -1},
                     Representation::from_name("rpy"));
     }},
    {"conversion.hpp", "convert", "nan_angle", is<conversion_error>, [] {
       (void)convert(Representation::from_name("euler-zxz"), std::vector<double>{0, nan, 0},
                     Representation::from_name("quat-xyzw"));
     }},

    // ---- davenport.hpp
    {"davenport.hpp", "DavenportAxes", "not_perpendicular", is<invalid_input>,
     [] { DavenportAxes<double> a(Vector3d::UnitX(), Vector3d::UnitX(), Vector3d::UnitZ()); }},
    {"davenport.hpp", "davenport_to_quaternion", "nan", is<non_finite_input>,
     [] { (void)davenport_to_quaternion(DavenportAxes<double>::from_euler(ZYX), nan3); }},
    {"davenport.hpp", "davenport_to_rotation_matrix", "nan", is<non_finite_input>,
     [] { (void)davenport_to_rotation_matrix(DavenportAxes<double>::from_euler(ZYX), nan3); }},

    // ---- euler.hpp
    {"euler.hpp", "EulerSequence", "repeated_axis", is<invalid_euler_sequence>, [] { EulerSequence s("ZZX"); }},
    {"euler.hpp", "EulerSequence", "length", is<invalid_euler_sequence>, [] { EulerSequence s("ZYXZ"); }},
    {"euler.hpp", "euler_to_rotation_matrix", "nan", is<non_finite_input>,
     [] { (void)euler_to_rotation_matrix(ZYX, nan3); }},
    {"euler.hpp", "euler_to_quaternion", "nan", is<non_finite_input>, [] { (void)euler_to_quaternion(ZYX, nan3); }},
    {"euler.hpp", "euler_lock_distance", "nan", is<non_finite_input>, [] { (void)euler_lock_distance(ZYX, nan3); }},
    {"euler.hpp", "rpy", "nan", is<non_finite_input>, [] { (void)rpy(0.1, nan, 0.3); }},
    {"euler.hpp", "rpy", "nan_named_angles", is<non_finite_input>, [] {
       RollPitchYawAngles<double> a;
       a.yaw = inf;
       (void)rpy(a);
     }},

    // ---- euler_rates.hpp
    {"euler_rates.hpp", "euler_rate_matrix_body", "nan", is<non_finite_input>,
     [] { (void)euler_rate_matrix_body(ZYX, nan3); }},
    {"euler_rates.hpp", "euler_rate_matrix_fixed", "nan", is<non_finite_input>,
     [] { (void)euler_rate_matrix_fixed(ZYX, nan3); }},
    {"euler_rates.hpp", "euler_rate_matrix_derivative_body", "nan_rates", is<non_finite_input>,
     [] { (void)euler_rate_matrix_derivative_body(ZYX, zero3, nan3); }},
    {"euler_rates.hpp", "euler_rate_matrix_derivative_fixed", "nan_rates", is<non_finite_input>,
     [] { (void)euler_rate_matrix_derivative_fixed(ZYX, zero3, nan3); }},
    {"euler_rates.hpp", "angular_velocity_from_euler_rates_body", "nan_rates", is<non_finite_input>,
     [] { (void)angular_velocity_from_euler_rates_body(ZYX, zero3, nan3); }},
    {"euler_rates.hpp", "angular_velocity_from_euler_rates_body", "overflow", is<invalid_input>,
     [] { (void)angular_velocity_from_euler_rates_body(ZYX, Vector3d(0, -1.5, 0), Vector3d(1.7e308, 0, 1.7e308)); }},
    {"euler_rates.hpp", "angular_velocity_from_euler_rates_fixed", "nan_rates", is<non_finite_input>,
     [] { (void)angular_velocity_from_euler_rates_fixed(ZYX, zero3, nan3); }},
    {"euler_rates.hpp", "angular_acceleration_from_euler_body", "nan_rates", is<non_finite_input>,
     [] { (void)angular_acceleration_from_euler_body(ZYX, zero3, nan3, zero3); }},
    {"euler_rates.hpp", "angular_acceleration_from_euler_fixed", "nan_accelerations", is<non_finite_input>,
     [] { (void)angular_acceleration_from_euler_fixed(ZYX, zero3, zero3, nan3); }},
    {"euler_rates.hpp", "euler_rate_lock_distance", "nan", is<non_finite_input>,
     [] { (void)euler_rate_lock_distance(ZYX, nan3); }},
    {"euler_rates.hpp", "is_euler_rate_singular", "nan", is<non_finite_input>,
     [] { (void)is_euler_rate_singular(ZYX, nan3); }},
    {"euler_rates.hpp", "euler_rates_from_angular_velocity_body", "gimbal_lock", is<singular_configuration>,
     [] { (void)euler_rates_from_angular_velocity_body(ZYX, at_lock, ones); }},
    {"euler_rates.hpp", "euler_rates_from_angular_velocity_body", "nan", is<non_finite_input>,
     [] { (void)euler_rates_from_angular_velocity_body(ZYX, zero3, nan3); }},
    {"euler_rates.hpp", "euler_rates_from_angular_velocity_fixed", "gimbal_lock", is<singular_configuration>,
     [] { (void)euler_rates_from_angular_velocity_fixed(ZYX, at_lock, ones); }},
    {"euler_rates.hpp", "euler_rates_from_angular_velocity_body_status", "nan", is<non_finite_input>,
     [] { (void)euler_rates_from_angular_velocity_body_status(ZYX, nan3, ones); }},
    {"euler_rates.hpp", "euler_rates_from_angular_velocity_fixed_status", "nan", is<non_finite_input>,
     [] { (void)euler_rates_from_angular_velocity_fixed_status(ZYX, zero3, nan3); }},
    {"euler_rates.hpp", "euler_accelerations_from_angular_acceleration_body", "gimbal_lock",
     is<singular_configuration>,
     [] { (void)euler_accelerations_from_angular_acceleration_body(ZYX, at_lock, ones, ones); }},
    {"euler_rates.hpp", "euler_accelerations_from_angular_acceleration_fixed", "gimbal_lock",
     is<singular_configuration>,
     [] { (void)euler_accelerations_from_angular_acceleration_fixed(ZYX, at_lock, ones, ones); }},
    {"euler_rates.hpp", "euler_accelerations_from_angular_acceleration_fixed", "nan_rates", is<non_finite_input>,
     [] { (void)euler_accelerations_from_angular_acceleration_fixed(ZYX, zero3, nan3, ones); }},
    {"euler_rates.hpp", "euler_accelerations_from_angular_acceleration_body_status", "nan_alpha",
     is<non_finite_input>,
     [] { (void)euler_accelerations_from_angular_acceleration_body_status(ZYX, zero3, ones, nan3); }},
    {"euler_rates.hpp", "euler_accelerations_from_angular_acceleration_fixed_status", "nan_angles",
     is<non_finite_input>,
     [] { (void)euler_accelerations_from_angular_acceleration_fixed_status(ZYX, nan3, ones, ones); }},

    // ---- frames.hpp
    {"frames.hpp", "FrameGraph", "empty_root_name", is<invalid_input>, [] { FrameGraphd g(""); }},
    {"frames.hpp", "FrameGraph::add_root", "empty_name", is<invalid_input>, [] { two_trees().add_root(""); }},
    {"frames.hpp", "FrameGraph::add_root", "duplicate", is<duplicate_frame>, [] { two_trees().add_root("arm"); }},
    {"frames.hpp", "FrameGraph::add_fixed_frame", "unknown_parent", is<unknown_frame>,
     [] { two_trees().add_fixed_frame("x", "mars", RotationMatrixd()); }},
    {"frames.hpp", "FrameGraph::add_fixed_frame", "duplicate", is<duplicate_frame>,
     [] { two_trees().add_fixed_frame("base", "moon", RotationMatrixd()); }},
    {"frames.hpp", "FrameGraph::add_fixed_frame", "empty_name", is<invalid_input>,
     [] { two_trees().add_fixed_frame("", "moon", RotationMatrixd()); }},
    {"frames.hpp", "FrameGraph::add_joint_frame", "non_unit_axis", is<invalid_input>,
     [] { two_trees().add_joint_frame("j", "arm", ones); }},
    {"frames.hpp", "FrameGraph::add_joint_frame", "nan_q0", is<non_finite_input>,
     [] { two_trees().add_joint_frame("j", "arm", Vector3d::UnitY(), RotationMatrixd(), nan); }},
    {"frames.hpp", "FrameGraph::add_joint_frame", "duplicate", is<duplicate_frame>,
     [] { two_trees().add_joint_frame("moon", "arm", Vector3d::UnitY()); }},
    {"frames.hpp", "FrameGraph::add_joint_frame", "empty_function", is<invalid_input>,
     [] { two_trees().add_joint_frame("j", "arm", FrameGraphd::JointFunction()); }},
    {"frames.hpp", "FrameGraph::add_joint_frame", "function_unknown_parent", is<unknown_frame>,
     [] { two_trees().add_joint_frame("j", "mars", [](double q) { return RotationMatrixd::Rx(q); }); }},
    {"frames.hpp", "FrameGraph::set_joint", "not_a_joint", is<not_a_joint>, [] { two_trees().set_joint("base", 1.0); }},
    {"frames.hpp", "FrameGraph::set_joint", "unknown", is<unknown_frame>, [] { two_trees().set_joint("mars", 1.0); }},
    {"frames.hpp", "FrameGraph::set_joint", "nan", is<non_finite_input>, [] { two_trees().set_joint("arm", nan); }},
    {"frames.hpp", "FrameGraph::joint", "root", is<not_a_joint>, [] { (void)two_trees().joint("world"); }},
    {"frames.hpp", "FrameGraph::reparent", "cycle", is<frame_cycle>,
     [] { two_trees().reparent("base", "arm", RotationMatrixd()); }},
    {"frames.hpp", "FrameGraph::reparent", "unknown", is<unknown_frame>,
     [] { two_trees().reparent("base", "mars", RotationMatrixd()); }},
    {"frames.hpp", "FrameGraph::parent", "unknown", is<unknown_frame>, [] { (void)two_trees().parent("mars"); }},
    {"frames.hpp", "FrameGraph::rotation_to_parent", "root", is<invalid_input>,
     [] { (void)two_trees().rotation_to_parent("moon"); }},
    {"frames.hpp", "FrameGraph::rotation", "disconnected", is<disconnected_frames>,
     [] { (void)two_trees().rotation("arm", "moon"); }},
    {"frames.hpp", "FrameGraph::rotation", "unknown", is<unknown_frame>,
     [] { (void)two_trees().rotation("mars", "arm"); }},
    {"frames.hpp", "FrameGraph::express", "disconnected", is<disconnected_frames>,
     [] { (void)two_trees().express(ones, "moon", "arm"); }},
    {"frames.hpp", "FrameGraph::express", "unknown", is<unknown_frame>,
     [] { (void)two_trees().express(ones, "arm", "mars"); }},

    // ---- kinematics.hpp
    {"kinematics.hpp", "vee", "not_skew", is<invalid_input>, [] { (void)vee(Matrix3d::Identity()); }},
    {"kinematics.hpp", "vee", "nan", is<non_finite_input>, [] { (void)vee(nan_matrix()); }},
    {"kinematics.hpp", "angular_velocity_fixed", "matrix_not_tangent", is<invalid_input>,
     [] { (void)angular_velocity_fixed(RotationMatrixd(), Matrix3d::Identity()); }},
    {"kinematics.hpp", "angular_velocity_body", "matrix_nan", is<non_finite_input>,
     [] { (void)angular_velocity_body(RotationMatrixd(), nan_matrix()); }},
    {"kinematics.hpp", "angular_velocity_body", "quaternion_not_tangent", is<invalid_input>,
     [] { (void)angular_velocity_body(UnitQuaterniond(), Quaterniond::real(1)); }},
    {"kinematics.hpp", "angular_velocity_fixed", "quaternion_nan", is<non_finite_input>,
     [] { (void)angular_velocity_fixed(UnitQuaterniond(), Quaterniond::from_wxyz(0, nan, 0, 0)); }},
    {"kinematics.hpp", "exp_step_body", "nan_dt", is<non_finite_input>,
     [] { (void)exp_step_body(RotationMatrixd(), ones, nan); }},
    {"kinematics.hpp", "exp_step_body", "overflowing_product", is<non_finite_input>,
     [] { (void)exp_step_body(UnitQuaterniond(), Vector3d(1e300, 0, 0), 1e10); }},
    {"kinematics.hpp", "exp_step_fixed", "nan_w", is<non_finite_input>,
     [] { (void)exp_step_fixed(UnitQuaterniond(), nan3, 1.0); }},
    {"kinematics.hpp", "exp_step_fixed", "too_long_product", is<invalid_input>,
     [] { (void)exp_step_fixed(RotationMatrixd(), Vector3d(1e12, 1e12, 0), 1e12); }},
    {"kinematics.hpp", "rkmk4_step_body", "nan_w", is<non_finite_input>,
     [] { (void)rkmk4_step_body(RotationMatrixd(), nan_w, 0.0, 0.1); }},
    {"kinematics.hpp", "rkmk4_step_fixed", "nan_h", is<non_finite_input>,
     [] { (void)rkmk4_step_fixed(UnitQuaterniond(), unit_w, 0.0, nan); }},
    {"kinematics.hpp", "integrate_body", "no_steps", is<invalid_input>,
     [] { (void)integrate_body(RotationMatrixd(), unit_w, 0.0, 1.0, 0); }},
    {"kinematics.hpp", "integrate_body", "nan_w", is<non_finite_input>,
     [] { (void)integrate_body(UnitQuaterniond(), nan_w, 0.0, 1.0, 10); }},
    {"kinematics.hpp", "integrate_fixed", "nan_t1", is<non_finite_input>,
     [] { (void)integrate_fixed(RotationMatrixd(), unit_w, 0.0, nan, 10); }},
    {"kinematics.hpp", "integrate_fixed", "overflowing_step", is<non_finite_input>,
     [] { (void)integrate_fixed(RotationMatrixd(), unit_w, -1e308, 1e308, 1); }},

    // ---- quaternion.hpp
    {"quaternion.hpp", "Quaternion::inverse", "zero", is<invalid_quaternion>, [] { (void)Quaterniond().inverse(); }},
    {"quaternion.hpp", "Quaternion::exp", "nan", is<invalid_quaternion>,
     [] { (void)Quaterniond::from_wxyz(nan, 0, 0, 0).exp(); }},
    {"quaternion.hpp", "Quaternion::log", "zero", is<invalid_quaternion>, [] { (void)Quaterniond().log(); }},
    {"quaternion.hpp", "Quaternion::pow", "zero", is<invalid_quaternion>, [] { (void)Quaterniond().pow(0.5); }},
    {"quaternion.hpp", "Quaternion::pow", "nan_exponent", is<non_finite_input>,
     [] { (void)Quaterniond::real(1).pow(nan); }},
    {"quaternion.hpp", "Quaternion::pow", "overflowing_exponent", is<invalid_quaternion>,
     [] { (void)Quaterniond::from_wxyz(0, 1, 0, 0).pow(DBL_MAX); }},
    {"quaternion.hpp", "UnitQuaternion::from_wxyz", "not_unit", is<invalid_quaternion>,
     [] { (void)UnitQuaterniond::from_wxyz(2, 0, 0, 0); }},
    {"quaternion.hpp", "UnitQuaternion::from_xyzw", "zero", is<invalid_quaternion>,
     [] { (void)UnitQuaterniond::from_xyzw(0, 0, 0, 0); }},
    {"quaternion.hpp", "UnitQuaternion::from_quaternion", "nan", is<invalid_quaternion>,
     [] { (void)UnitQuaterniond::from_quaternion(Quaterniond::from_wxyz(1, nan, 0, 0)); }},
    {"quaternion.hpp", "UnitQuaternion::normalized", "zero", is<invalid_quaternion>,
     [] { (void)UnitQuaterniond::normalized(Quaterniond()); }},
    {"quaternion.hpp", "UnitQuaternion::from_wxyz_normalized", "zero", is<invalid_quaternion>,
     [] { (void)UnitQuaterniond::from_wxyz_normalized(0, 0, 0, 0); }},
    {"quaternion.hpp", "UnitQuaternion::from_xyzw_normalized", "inf", is<invalid_quaternion>,
     [] { (void)UnitQuaterniond::from_xyzw_normalized(0, inf, 0, 1); }},
    {"quaternion.hpp", "UnitQuaternion::from_axis_angle", "non_unit_axis", is<invalid_input>,
     [] { (void)UnitQuaterniond::from_axis_angle(ones, 1.0); }},
    {"quaternion.hpp", "UnitQuaternion::from_axis_angle", "nan_angle", is<non_finite_input>,
     [] { (void)UnitQuaterniond::from_axis_angle(Vector3d::UnitZ(), nan); }},
    {"quaternion.hpp", "UnitQuaternion::from_rotation_vector", "overflowing_length", is<non_finite_input>,
     [] { (void)UnitQuaterniond::from_rotation_vector(overflowing); }},
    {"quaternion.hpp", "UnitQuaternion::Rx", "nan", is<non_finite_input>, [] { (void)UnitQuaterniond::Rx(nan); }},
    {"quaternion.hpp", "UnitQuaternion::Ry", "inf", is<non_finite_input>, [] { (void)UnitQuaterniond::Ry(inf); }},
    {"quaternion.hpp", "UnitQuaternion::Rz", "nan", is<non_finite_input>, [] { (void)UnitQuaterniond::Rz(-nan); }},
    {"quaternion.hpp", "UnitQuaternion::pow", "nan", is<non_finite_input>, [] { (void)UnitQuaterniond::Rx(1).pow(nan); }},
    {"quaternion.hpp", "UnitQuaternion::pow", "overflowing_angle", is<non_finite_input>,
     [] { (void)UnitQuaterniond::Rx(2).pow(DBL_MAX); }},
    {"quaternion.hpp", "UnitQuaternion::slerp", "nan", is<non_finite_input>,
     [] { (void)UnitQuaterniond::slerp(UnitQuaterniond(), UnitQuaterniond::Rx(1), nan); }},
    {"quaternion.hpp", "UnitQuaternion::cast", "unchecked_zero", is<invalid_quaternion>,
     [] { (void)UnitQuaternionf::make_unchecked(Quaternionf()).cast<double>(); }},

    // ---- representation.hpp
    {"representation.hpp", "Representation::from_name", "unknown", is<invalid_input>,
     [] { (void)Representation::from_name("quaternion"); }},
    {"representation.hpp", "Representation::from_name", "bad_sequence", is<invalid_euler_sequence>,
     [] { (void)Representation::from_name("euler-ZZX"); }},

    // ---- rodrigues.hpp
    {"rodrigues.hpp", "mrp_shadow", "zero", is<invalid_input>, [] { (void)mrp_shadow(zero3); }},
    {"rodrigues.hpp", "mrp_to_quaternion", "nan", is<non_finite_input>, [] { (void)mrp_to_quaternion(nan3); }},
    {"rodrigues.hpp", "mrp_to_rotation_matrix", "nan", is<non_finite_input>,
     [] { (void)mrp_to_rotation_matrix(nan3); }},
    {"rodrigues.hpp", "gibbs_from_quaternion", "half_turn", is<singular_configuration>,
     [] { (void)gibbs_from_quaternion(UnitQuaterniond::from_wxyz(0, 1, 0, 0)); }},
    {"rodrigues.hpp", "gibbs_from_rotation_matrix", "half_turn", is<singular_configuration>,
     [] { (void)gibbs_from_rotation_matrix(RotationMatrixd(Vector3d(1, -1, -1).asDiagonal())); }},
    {"rodrigues.hpp", "gibbs_to_quaternion", "nan", is<non_finite_input>, [] { (void)gibbs_to_quaternion(nan3); }},
    {"rodrigues.hpp", "gibbs_to_rotation_matrix", "nan", is<non_finite_input>,
     [] { (void)gibbs_to_rotation_matrix(nan3); }},

    // ---- rotation2d.hpp
    {"rotation2d.hpp", "Rotation2", "nan", is<non_finite_input>, [] { Rotation2d r(nan); }},
    {"rotation2d.hpp", "Rotation2::from_matrix", "reflection", is<not_a_rotation>,
     [] { (void)Rotation2d::from_matrix((Eigen::Matrix2d() << 1, 0, 0, -1).finished()); }},

    // ---- rotation_matrix.hpp
    {"rotation_matrix.hpp", "RotationMatrix", "nan", is<not_a_rotation>, [] { RotationMatrixd R(nan_matrix()); }},
    {"rotation_matrix.hpp", "RotationMatrix", "not_orthonormal", is<not_a_rotation>,
     [] { RotationMatrixd R(2 * Matrix3d::Identity()); }},
    {"rotation_matrix.hpp", "RotationMatrix::from_columns", "left_handed", is<not_a_rotation>,
     [] { (void)RotationMatrixd::from_columns(Vector3d::UnitX(), Vector3d::UnitY(), -Vector3d::UnitZ()); }},
    {"rotation_matrix.hpp", "RotationMatrix::from_direction_cosines", "not_orthonormal", is<not_a_rotation>, [] {
       (void)RotationMatrixd::from_direction_cosines(Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitZ(), ones,
                                                     Vector3d::UnitY(), Vector3d::UnitZ());
     }},
    {"rotation_matrix.hpp", "RotationMatrix::nearest", "reflection", is<not_a_rotation>,
     [] { (void)RotationMatrixd::nearest(-Matrix3d::Identity()); }},
    {"rotation_matrix.hpp", "RotationMatrix::nearest", "zero", is<not_a_rotation>,
     [] { (void)RotationMatrixd::nearest(Matrix3d::Zero()); }},
    {"rotation_matrix.hpp", "RotationMatrix::from_drifted", "beyond_drift", is<not_a_rotation>,
     [] { (void)RotationMatrixd::from_drifted(1.01 * Matrix3d::Identity()); }},
    {"rotation_matrix.hpp", "RotationMatrix::from_drifted", "reflection", is<not_a_rotation>,
     [] { (void)RotationMatrixd::from_drifted(-Matrix3d::Identity()); }},
    {"rotation_matrix.hpp", "RotationMatrix::from_drifted", "nan_tolerance", is<invalid_input>,
     [] { (void)RotationMatrixd::from_drifted(Matrix3d::Identity(), nan); }},
    {"rotation_matrix.hpp", "RotationMatrix::Rx", "nan", is<non_finite_input>, [] { (void)RotationMatrixd::Rx(nan); }},
    {"rotation_matrix.hpp", "RotationMatrix::Ry", "inf", is<non_finite_input>, [] { (void)RotationMatrixd::Ry(inf); }},
    {"rotation_matrix.hpp", "RotationMatrix::Rz", "inf", is<non_finite_input>, [] { (void)RotationMatrixd::Rz(-inf); }},
    {"rotation_matrix.hpp", "RotationMatrix::from_axis_angle", "non_unit_axis", is<invalid_input>,
     [] { (void)RotationMatrixd::from_axis_angle(Vector3d(1 + 1e-6, 0, 0), DBL_MAX); }},
    {"rotation_matrix.hpp", "RotationMatrix::from_rotation_vector", "too_long", is<invalid_input>,
     [] { (void)RotationMatrixd::from_rotation_vector(Vector3d(1e22, 1e22, 0)); }},
    {"rotation_matrix.hpp", "RotationMatrix::cast", "unchecked_nan", is<not_a_rotation>,
     [] { (void)RotationMatrixf::make_unchecked(nan_matrix().cast<float>()).cast<double>(); }},

    // ---- interpolation.hpp, mean.hpp, spline.hpp
    {"interpolation.hpp", "slerp", "nan", is<non_finite_input>,
     [] { (void)slerp(UnitQuaterniond(), UnitQuaterniond::Rx(1.0), nan); }},
    {"interpolation.hpp", "slerp", "too_long_many", is<invalid_input>,
     [] { (void)slerp(UnitQuaterniond(), oblique(), std::vector<double>{0.5, 1e23}); }},
    {"interpolation.hpp", "nlerp", "nan", is<non_finite_input>,
     [] { (void)nlerp(UnitQuaterniond(), UnitQuaterniond::Rx(1.0), nan); }},
    {"interpolation.hpp", "principal_power", "too_long", is<invalid_input>,
     [] { (void)principal_power(oblique(), 1e23); }},
    {"interpolation.hpp", "squad", "outside", is<invalid_input>,
     [] { (void)squad(UnitQuaterniond(), UnitQuaterniond::Rx(1.0), UnitQuaterniond(), UnitQuaterniond::Rx(1.0), 2.0); }},
    {"interpolation.hpp", "squad_path", "one_key", is<invalid_input>,
     [] { (void)squad_path(std::vector<UnitQuaterniond>{UnitQuaterniond()}, {0.0}); }},
    {"mean.hpp", "chordal_mean", "negative_weight", is<invalid_input>,
     [] { (void)chordal_mean(std::vector<UnitQuaterniond>{UnitQuaterniond()}, {-1.0}); }},
    {"mean.hpp", "karcher_mean", "nan_weight", is<non_finite_input>,
     [] { (void)karcher_mean(std::vector<UnitQuaterniond>{UnitQuaterniond()}, {nan}); }},
    {"spline.hpp", "RotationSpline", "unsorted", is<invalid_input>,
     [] { RotationSplined s({1.0, 0.0}, {UnitQuaterniond(), UnitQuaterniond::Rx(1.0)}); }},
    {"spline.hpp", "RotationSpline::rotation", "nan", is<non_finite_input>,
     [] { (void)RotationSplined({0.0, 1.0}, {UnitQuaterniond(), UnitQuaterniond::Rx(1.0)}).rotation(nan); }},
    {"spline.hpp", "RotationSpline::angular_velocity", "overflow", is<invalid_input>,
     [] { (void)RotationSplined({0.0, 1.0}, {UnitQuaterniond(), UnitQuaterniond::Rx(1.0)}).angular_velocity(1e300); }},
    {"spline.hpp", "RotationSpline::angular_acceleration", "nan", is<non_finite_input>,
     [] { (void)RotationSplined({0.0, 1.0}, {UnitQuaterniond(), UnitQuaterniond::Rx(1.0)}).angular_acceleration(nan); }},
    {"spline.hpp", "RotationSpline::evaluate", "nan", is<non_finite_input>,
     [] { (void)RotationSplined({0.0, 1.0}, {UnitQuaterniond(), UnitQuaterniond::Rx(1.0)}).evaluate({nan}); }},
    {"spline.hpp", "RotationSpline::rotations", "too_long", is<invalid_input>,
     [] { (void)RotationSplined({0.0, 1.0}, {UnitQuaterniond(), oblique()}).rotations({1e23}); }},
    {"spline.hpp", "RotationSpline::angular_velocities", "nan", is<non_finite_input>,
     [] { (void)RotationSplined({0.0, 1.0}, {UnitQuaterniond(), UnitQuaterniond::Rx(1.0)}).angular_velocities({nan}); }},
    {"spline.hpp", "RotationSpline::angular_accelerations", "overflow", is<invalid_input>,
     [] { (void)RotationSplined({0.0, 1.0}, {UnitQuaterniond(), UnitQuaterniond::Rx(1.0)}).angular_accelerations({1e300}); }},
    {"spline.hpp", "RotationSpline::segment_cubic", "out_of_range", is<invalid_input>,
     [] { (void)RotationSplined({0.0, 1.0}, {UnitQuaterniond(), UnitQuaterniond::Rx(1.0)}).segment_cubic(1); }},

    // ---- typed.hpp
    {"typed.hpp", "Rot::from_matrix", "reflection", is<not_a_rotation>,
     [] { (void)Rot<World, Body>::from_matrix(-Matrix3d::Identity()); }},
};

/// The throwing public functions, header by header, written by hand from the @throws comments.
const std::map<std::string, std::set<std::string>> kThrowingFunctions = {
    {"alignment.hpp", {"align_vectors", "triad", "shortest_rotation"}},
    {"angles.hpp", {"rotation_vector_deg_to_rad", "wrap_to_pi"}},
    {"axis_angle.hpp",
     {"AxisAngle", "AxisAngle::normalized", "AxisAngle::from_rotation_vector"}},
    {"conversion.hpp", {"read_rotation", "write_rotation", "convert"}},
    {"davenport.hpp", {"DavenportAxes", "davenport_to_quaternion", "davenport_to_rotation_matrix"}},
    {"euler.hpp", {"EulerSequence", "euler_to_rotation_matrix", "euler_to_quaternion", "euler_lock_distance", "rpy"}},
    {"euler_rates.hpp",
     {"euler_rate_matrix_body", "euler_rate_matrix_fixed", "euler_rate_matrix_derivative_body",
      "euler_rate_matrix_derivative_fixed", "angular_velocity_from_euler_rates_body",
      "angular_velocity_from_euler_rates_fixed", "angular_acceleration_from_euler_body",
      "angular_acceleration_from_euler_fixed", "euler_rate_lock_distance", "is_euler_rate_singular",
      "euler_rates_from_angular_velocity_body", "euler_rates_from_angular_velocity_fixed",
      "euler_rates_from_angular_velocity_body_status", "euler_rates_from_angular_velocity_fixed_status",
      "euler_accelerations_from_angular_acceleration_body", "euler_accelerations_from_angular_acceleration_fixed",
      "euler_accelerations_from_angular_acceleration_body_status",
      "euler_accelerations_from_angular_acceleration_fixed_status"}},
    {"frames.hpp",
     {"FrameGraph", "FrameGraph::add_root", "FrameGraph::add_fixed_frame", "FrameGraph::add_joint_frame",
      "FrameGraph::set_joint", "FrameGraph::joint", "FrameGraph::reparent", "FrameGraph::parent",
      "FrameGraph::rotation_to_parent", "FrameGraph::rotation", "FrameGraph::express"}},
    {"kinematics.hpp",
     {"vee", "angular_velocity_fixed", "angular_velocity_body", "exp_step_body", "exp_step_fixed", "rkmk4_step_body",
      "rkmk4_step_fixed", "integrate_body", "integrate_fixed"}},
    {"quaternion.hpp",
     {"Quaternion::inverse", "Quaternion::exp", "Quaternion::log", "Quaternion::pow", "UnitQuaternion::from_wxyz",
      "UnitQuaternion::from_xyzw", "UnitQuaternion::from_quaternion", "UnitQuaternion::normalized",
      "UnitQuaternion::from_wxyz_normalized", "UnitQuaternion::from_xyzw_normalized",
      "UnitQuaternion::from_axis_angle", "UnitQuaternion::from_rotation_vector", "UnitQuaternion::Rx",
      "UnitQuaternion::Ry", "UnitQuaternion::Rz", "UnitQuaternion::pow", "UnitQuaternion::slerp",
      "UnitQuaternion::cast"}},
    {"representation.hpp", {"Representation::from_name"}},
    {"rodrigues.hpp",
     {"mrp_shadow", "mrp_to_quaternion", "mrp_to_rotation_matrix", "gibbs_from_quaternion", "gibbs_from_rotation_matrix",
      "gibbs_to_quaternion", "gibbs_to_rotation_matrix"}},
    {"rotation2d.hpp", {"Rotation2", "Rotation2::from_matrix"}},
    {"rotation_matrix.hpp",
     {"RotationMatrix", "RotationMatrix::from_columns", "RotationMatrix::from_direction_cosines",
      "RotationMatrix::nearest", "RotationMatrix::from_drifted", "RotationMatrix::Rx", "RotationMatrix::Ry", "RotationMatrix::Rz",
      "RotationMatrix::from_axis_angle", "RotationMatrix::from_rotation_vector", "RotationMatrix::cast"}},
    {"interpolation.hpp", {"slerp", "nlerp", "principal_power", "squad", "squad_path"}},
    {"mean.hpp", {"chordal_mean", "karcher_mean"}},
    {"spline.hpp",
     {"RotationSpline", "RotationSpline::rotation", "RotationSpline::angular_velocity",
      "RotationSpline::angular_acceleration", "RotationSpline::evaluate", "RotationSpline::rotations",
      "RotationSpline::angular_velocities", "RotationSpline::angular_accelerations",
      "RotationSpline::segment_cubic"}},
    {"typed.hpp", {"Rot::from_matrix"}},
};

template <typename E>
void expect_named(const E& e, const Row& row) {
  EXPECT_EQ(e.function(), row.function) << "what(): " << e.what();
  EXPECT_FALSE(e.message().empty()) << e.what();
  EXPECT_NE(e.message().rfind("rotkit::", 0), 0u) << "message() starts with a prefix: " << e.message();
  EXPECT_NE(e.message().rfind(e.function() + ":", 0), 0u) << "message() repeats the name: " << e.message();
  EXPECT_EQ(std::string(e.what()), "rotkit::" + e.function() + ": " + e.message());
  EXPECT_TRUE(row.kind(e)) << "unexpected exception type " << typeid(e).name() << ": " << e.what();
}

class ErrorNames : public ::testing::TestWithParam<Row> {};

TEST_P(ErrorNames, MessageNamesTheCalledFunction) {
  const Row& row = GetParam();
  try {
    row.call();
    ADD_FAILURE() << row << ": no exception";
  } catch (const invalid_input& e) {
    expect_named(e, row);
  } catch (const singular_configuration& e) {
    expect_named(e, row);
  } catch (const std::exception& e) {
    ADD_FAILURE() << row << ": not a rotkit exception (" << typeid(e).name() << "): " << e.what();
  }
}

std::string row_name(const ::testing::TestParamInfo<Row>& info) {
  std::string s = std::string(info.param.function) + "_" + info.param.tag;
  std::string out;
  for (const char c : s) {
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (alnum) {
      out += c;
    } else if (out.empty() || out.back() != '_') {
      out += '_';
    }
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(EveryThrowingFunction, ErrorNames, ::testing::ValuesIn(kRows), row_name);

TEST(ErrorNamesTable, TableCoversEveryThrowingFunction) {
  std::map<std::string, std::set<std::string>> in_table;
  for (const Row& r : kRows) in_table[r.header].insert(r.function);
  for (const auto& [header, functions] : kThrowingFunctions)
    for (const std::string& f : functions)
      EXPECT_TRUE(in_table[header].count(f)) << header << ": " << f << " has no row in kRows";
  for (const auto& [header, functions] : in_table)
    for (const std::string& f : functions)
      EXPECT_TRUE(kThrowingFunctions.count(header) && kThrowingFunctions.at(header).count(f))
          << header << ": " << f << " has a row but is not in kThrowingFunctions";
  size_t listed = 0;
  for (const auto& entry : kThrowingFunctions) listed += entry.second.size();
  EXPECT_EQ(listed, 113u);  // the number of throwing public functions (update with the list)
}

}  // namespace
