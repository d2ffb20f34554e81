// The conversion engine (representation.hpp, conversion.hpp): the table (every name round
// trips, value counts, value names, angle flags, layouts), the per-element statuses and their
// messages, the repairs, and that the engine's values are exactly those of the library
// functions it calls (no formula of its own), path by path.
#include <gtest/gtest.h>

#include <limits>
#include <rotkit/rotkit.hpp>
#include <set>
#include <string>
#include <vector>

#include "reference.hpp"

namespace {

using namespace rotkit;
using ref::contains;
using ref::eps;
using ref::shortest;

const double nan = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();

Representation rep(const char* name) { return Representation::from_name(name); }

struct Read {
  ConversionStatus status;
  ConvertedRotation<double> rot;
  ConversionReport<double> report;
  ConversionDiagnostic<double> diag;
};
Read read(const char* name, const std::vector<double>& v, ConversionOptions o = {}) {
  Read r{};
  r.status = try_read_rotation(rep(name), v.data(), v.size(), o, r.rot, r.report, &r.diag);
  return r;
}
std::string message(const char* name, const std::vector<double>& v, ConversionOptions o = {}) {
  const Read r = read(name, v, o);
  return conversion_message(rep(name), r.diag);
}
std::vector<double> values(const RepresentationValues<double>& v) { return {v.values.begin(), v.values.begin() + v.count}; }

// ---- the table --------------------------------------------------------------------------

TEST(Representation, EveryNameRoundTrips) {
  const std::vector<Representation> all = Representation::all();
  ASSERT_EQ(all.size(), 32u);
  std::set<std::string> names;
  for (const Representation& r : all) {
    EXPECT_TRUE(names.insert(r.name()).second) << r.name();
    const auto found = Representation::lookup(r.name());
    ASSERT_EQ(found.status, Representation::Lookup::found) << r.name();
    EXPECT_EQ(found.representation, r);
    EXPECT_EQ(found.representation.name(), r.name());
    EXPECT_EQ(Representation::from_name(r.name()), r);
  }
  // --to all order: the eight non-Euler ones, then the 24 sequences in EulerSequence::all() order.
  const std::vector<std::string> first = {"matrix", "quat-wxyz", "quat-xyzw", "rotvec", "axis-angle", "mrp", "gibbs", "rpy"};
  for (size_t n = 0; n < first.size(); ++n) EXPECT_EQ(all[n].name(), first[n]);
  const auto seqs = EulerSequence::all();
  for (size_t n = 0; n < 24; ++n) EXPECT_EQ(all[8 + n].name(), "euler-" + seqs[n].to_string());
}

TEST(Representation, CountsNamesAndAngles) {
  const auto names = [](const char* n) { return rep(n).value_names(); };
  EXPECT_EQ(names("matrix"), (std::vector<std::string>{"r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33"}));
  EXPECT_EQ(names("quat-wxyz"), (std::vector<std::string>{"qw", "qx", "qy", "qz"}));
  EXPECT_EQ(names("quat-xyzw"), (std::vector<std::string>{"qx", "qy", "qz", "qw"}));
  EXPECT_EQ(names("rotvec"), (std::vector<std::string>{"rx", "ry", "rz"}));
  EXPECT_EQ(names("axis-angle"), (std::vector<std::string>{"ax", "ay", "az", "angle"}));
  EXPECT_EQ(names("rpy"), (std::vector<std::string>{"roll", "pitch", "yaw"}));
  EXPECT_EQ(names("euler-ZYX"), (std::vector<std::string>{"ZYX_1", "ZYX_2", "ZYX_3"}));
  EXPECT_EQ(names("euler-zxz"), (std::vector<std::string>{"zxz_1", "zxz_2", "zxz_3"}));
  EXPECT_EQ(names("mrp"), (std::vector<std::string>{"px", "py", "pz"}));
  EXPECT_EQ(names("gibbs"), (std::vector<std::string>{"gx", "gy", "gz"}));
  for (const Representation& r : Representation::all()) {
    EXPECT_EQ(static_cast<int>(r.value_names().size()), r.value_count()) << r.name();
    EXPECT_EQ(r.value_name(-1), "");
    EXPECT_EQ(r.value_name(r.value_count()), "");
    EXPECT_EQ(r.family().value_count, r.value_count());
    int angles = 0;
    for (int n = 0; n < r.value_count(); ++n) angles += r.is_angle(n);
    const bool rodrigues = r.kind() == RepresentationKind::mrp || r.kind() == RepresentationKind::gibbs;
    const int expected = r.kind() == RepresentationKind::matrix || r.is_quaternion() || rodrigues ? 0
                         : r.kind() == RepresentationKind::axis_angle             ? 1
                                                                                  : 3;
    EXPECT_EQ(angles, expected) << r.name();
    EXPECT_EQ(r.has_euler_solution(), r.kind() == RepresentationKind::euler || r.kind() == RepresentationKind::rpy);
    EXPECT_FALSE(r.layout().empty());
    EXPECT_FALSE(r.heading(false).empty());
  }
  EXPECT_EQ(rep("matrix").value_count(), 9);
  EXPECT_EQ(rep("quat-xyzw").value_count(), 4);
  EXPECT_EQ(rep("axis-angle").value_count(), 4);
  EXPECT_TRUE(rep("axis-angle").is_angle(3));
  EXPECT_FALSE(rep("axis-angle").is_angle(0));
  EXPECT_EQ(rep("euler-ZYX").heading(true), "euler-ZYX (intrinsic Z-Y-X, deg)");
  EXPECT_EQ(rep("euler-zxz").heading(false), "euler-zxz (extrinsic z-x-z, rad)");
  EXPECT_EQ(rep("euler-ZYX").layout(), "three angles, in the order the sequence ZYX is written");
  EXPECT_EQ(rep("rpy").zeroed_at_lock(GimbalLockPolicy::zero_first), "yaw");
  EXPECT_EQ(rep("euler-XYZ").zeroed_at_lock(GimbalLockPolicy::zero_third), "third angle");
  EXPECT_EQ(representation_families().size(), 9u);
  EXPECT_TRUE(contains(representation_names(), "euler-SEQ (SEQ one of the 24 sequences"));
}

TEST(Representation, BadNames) {
  auto r = Representation::lookup("quaternion");
  EXPECT_EQ(r.status, Representation::Lookup::unknown_name);
  EXPECT_EQ(Representation::lookup("").status, Representation::Lookup::unknown_name);
  EXPECT_EQ(Representation::lookup("all").status, Representation::Lookup::unknown_name);
  EXPECT_EQ(Representation::lookup("euler-SEQ").status, Representation::Lookup::invalid_sequence);
  r = Representation::lookup("euler-ZYZX");
  EXPECT_EQ(r.status, Representation::Lookup::invalid_sequence);
  EXPECT_TRUE(contains(r.message, "4 characters instead of 3")) << r.message;
  EXPECT_EQ(r.message.rfind("rotkit::", 0), std::string::npos) << r.message;
  EXPECT_THROW(Representation::from_name("bogus"), invalid_input);
  EXPECT_THROW(Representation::from_name("euler-zzx"), invalid_euler_sequence);
  try {
    Representation::from_name("bogus");
  } catch (const invalid_input& e) {
    EXPECT_EQ(e.function(), "Representation::from_name");
    EXPECT_TRUE(contains(e.message(), "unknown representation 'bogus'"));
  }
}

// ---- statuses and messages --------------------------------------------------------------

TEST(Conversion, StatusNames) {
  for (ConversionStatus s :
       {ConversionStatus::ok, ConversionStatus::wrong_value_count, ConversionStatus::project_not_applicable,
        ConversionStatus::normalize_not_applicable, ConversionStatus::non_finite, ConversionStatus::not_a_rotation,
        ConversionStatus::reflection, ConversionStatus::projection_failed, ConversionStatus::zero_quaternion,
        ConversionStatus::non_unit_quaternion, ConversionStatus::zero_axis, ConversionStatus::non_unit_axis,
        ConversionStatus::norm_overflow, ConversionStatus::overflow, ConversionStatus::singular})
    EXPECT_STRNE(to_string(s), "unknown");
  EXPECT_TRUE(is_request_error(ConversionStatus::wrong_value_count));
  EXPECT_FALSE(is_request_error(ConversionStatus::not_a_rotation));
}

TEST(Conversion, RequestErrors) {
  const ConversionOptions project{false, false, true, GimbalLockPolicy::zero_first};
  const ConversionOptions normalize{false, true, false, GimbalLockPolicy::zero_first};
  EXPECT_EQ(check_request(rep("matrix"), 8, {}), ConversionStatus::wrong_value_count);
  EXPECT_EQ(check_request(rep("rpy"), 3, project), ConversionStatus::project_not_applicable);
  EXPECT_EQ(check_request(rep("matrix"), 9, normalize), ConversionStatus::normalize_not_applicable);
  EXPECT_EQ(check_request(rep("quat-xyzw"), 4, normalize), ConversionStatus::ok);
  EXPECT_EQ(check_request(rep("axis-angle"), 4, normalize), ConversionStatus::ok);
  EXPECT_EQ(message("matrix", std::vector<double>(8, 0.0)),
            "--from matrix needs 9 values, got 8 (expected r11 r12 r13 r21 r22 r23 r31 r32 r33, row-major)");
  EXPECT_EQ(message("rpy", {1, 2, 3}, project), "--project applies to matrix input only (--from matrix), not to --from rpy");
  EXPECT_EQ(message("matrix", std::vector<double>(9, 0.0), normalize),
            "--normalize applies to quaternion and axis-angle input only, not to --from matrix (for a matrix use --project)");
  // A binding spells the options its own way.
  Read r = read("rpy", {1, 2, 3}, project);
  EXPECT_EQ(conversion_message(rep("rpy"), r.diag, ConversionOptionNames{"project=True", "normalize=True", "from_"}),
            "project=True applies to matrix input only (from_ matrix), not to from_ rpy");
}

TEST(Conversion, ValueStatusesAndMessages) {
  const ConversionOptions normalize{false, true, false, GimbalLockPolicy::zero_first};
  const ConversionOptions project{false, false, true, GimbalLockPolicy::zero_first};
  const std::string tol = shortest(128 * eps);
  // non-finite values, named by the table
  Read r = read("euler-ZYX", {0, nan, 0});
  EXPECT_EQ(r.status, ConversionStatus::non_finite);
  EXPECT_EQ(conversion_message(rep("euler-ZYX"), r.diag), "value 2 (ZYX_2) is NaN or Inf; finite values are required");
  EXPECT_EQ(read("quat-wxyz", {1, 0, 0, -inf}).status, ConversionStatus::non_finite);
  // matrix: not orthonormal (repairable), reflection, singular
  EXPECT_EQ(read("matrix", {1, 0, 0, 0, 1, 0, 0, 0, 1.01}).status, ConversionStatus::not_a_rotation);
  EXPECT_EQ(message("matrix", {1, 0, 0, 0, 1, 0, 0, 0, 1.01}),
            "the matrix is not a rotation: it is not orthonormal, max|MᵀM − I| = 0.020100000000000007 (tolerance " + tol +
                "), det M = 1.01. Pass --project to use the nearest rotation (the distance moved is reported), or give "
                "the entries to full double precision");
  EXPECT_EQ(read("matrix", {1, 0, 0, 0, 1, 0, 0, 0, -1}).status, ConversionStatus::reflection);
  EXPECT_TRUE(contains(message("matrix", {1, 0, 0, 0, 1, 0, 0, 0, -1}), "det M = -1; det < 0 means it is (close to) a reflection"));
  // det = 0 (singular, or underflowed as for 1e-200·R): not called a reflection; nearest() decides
  EXPECT_EQ(read("matrix", {1, 0, 0, 0, 1, 0, 0, 0, 0}).status, ConversionStatus::not_a_rotation);
  EXPECT_EQ(read("matrix", {1e-200, 0, 0, 0, 1e-200, 0, 0, 0, 1e-200}).status, ConversionStatus::not_a_rotation);
  EXPECT_TRUE(contains(message("matrix", {1e-200, 0, 0, 0, 1e-200, 0, 0, 0, 1e-200}), "Pass --project"));
  // --project: the library's refusal, without prefix
  r = read("matrix", {1, 0, 0, 0, 1, 0, 0, 0, 0}, project);
  EXPECT_EQ(r.status, ConversionStatus::projection_failed);
  EXPECT_TRUE(contains(conversion_message(rep("matrix"), r.diag), "--project cannot repair this matrix: the matrix is rank-deficient"));
  EXPECT_FALSE(contains(conversion_message(rep("matrix"), r.diag), "rotkit::"));
  EXPECT_EQ(read("matrix", {1.7e308, 0, 0, 0, 1.7e308, 0, 0, 0, 1.7e308}, project).status, ConversionStatus::norm_overflow);
  // quaternions
  EXPECT_EQ(read("quat-wxyz", {0, 0, 0, 0}).status, ConversionStatus::zero_quaternion);
  EXPECT_EQ(read("quat-wxyz", {0, 0, 0, 0}, normalize).status, ConversionStatus::zero_quaternion);
  EXPECT_EQ(message("quat-wxyz", {1, 1, 0, 0}),
            "the quaternion is not of unit norm: ‖q‖ = 1.4142135623730951, |‖q‖ − 1| = 0.41421356237309515 exceeds the "
            "tolerance " + tol + ". Pass --normalize to divide it by its norm");
  EXPECT_EQ(read("quat-xyzw", {1e308, 1e308, 1e308, 1e308}, normalize).status, ConversionStatus::norm_overflow);
  EXPECT_TRUE(contains(message("quat-xyzw", {1e308, 1e308, 1e308, 1e308}, normalize),
                       "--normalize: the norm of the quaternion exceeds the largest double"));
  // axes
  EXPECT_EQ(read("axis-angle", {0, 0, 0, 1}).status, ConversionStatus::zero_axis);
  EXPECT_EQ(read("axis-angle", {0, 0, 0, 1}, normalize).status, ConversionStatus::zero_axis);
  EXPECT_EQ(read("axis-angle", {1, 1, 0, 0.5}).status, ConversionStatus::non_unit_axis);
  EXPECT_TRUE(contains(message("axis-angle", {1, 1, 0, 0.5}), "‖axis‖ = 1.4142135623730951"));
  EXPECT_EQ(read("axis-angle", {1.5e308, 1.5e308, 0, 1}, normalize).status, ConversionStatus::norm_overflow);
  // finite values whose conversion overflows: the library's message, no prefix
  r = read("rotvec", {1.7e308, 1.7e308, 0});
  EXPECT_EQ(r.status, ConversionStatus::overflow);
  EXPECT_FALSE(contains(conversion_message(rep("rotvec"), r.diag), "rotkit::"));
  EXPECT_TRUE(contains(conversion_message(rep("rotvec"), r.diag), "overflows"));
  // any finite axis-angle angle is reduced exactly (from_axis_angle): DBL_MAX about x is accepted
  EXPECT_EQ(read("axis-angle", {1.00000000000002, 0, 0, 1.7976931348623157e308}).status, ConversionStatus::ok);
  // a rotation vector in degrees too long for its length modulo 360° to be known
  const ConversionOptions deg{true, false, false, GimbalLockPolicy::zero_first};
  r = read("rotvec", {1e300, 1e300, 1e300}, deg);
  EXPECT_EQ(r.status, ConversionStatus::overflow);
  EXPECT_TRUE(contains(conversion_message(rep("rotvec"), r.diag), "axis-angle"));
  EXPECT_FALSE(contains(conversion_message(rep("rotvec"), r.diag), "rotkit::"));
  // --project's refusal names no function
  r = read("matrix", {1, 0, 0, 0, 1, 0, 0, 0, -1}, project);
  EXPECT_EQ(r.status, ConversionStatus::projection_failed);
  EXPECT_EQ(conversion_message(rep("matrix"), r.diag).rfind("--project cannot repair this matrix: det = -1 < 0", 0), 0u);
  // every message of a failure is prefix-free and not "ok"
  for (const char* n : {"matrix", "quat-wxyz", "axis-angle"}) {
    Read f = read(n, std::vector<double>(static_cast<size_t>(rep(n).value_count()), 0.0));
    EXPECT_NE(f.status, ConversionStatus::ok) << n;
    EXPECT_EQ(conversion_message(rep(n), f.diag).rfind("rotkit::", 0), std::string::npos);
  }
}

TEST(Conversion, ThrowingWrapper) {
  try {
    read_rotation(rep("quat-wxyz"), std::vector<double>{2, 0, 0, 0}, {});
    FAIL() << "no throw";
  } catch (const conversion_error& e) {
    EXPECT_EQ(e.status(), ConversionStatus::non_unit_quaternion);
    EXPECT_EQ(e.function(), "read_rotation");
    EXPECT_TRUE(contains(e.message(), "not of unit norm"));
    EXPECT_EQ(e.message().rfind("rotkit::", 0), std::string::npos);
    EXPECT_EQ(std::string(e.what()), "rotkit::read_rotation: " + e.message());
  }
  EXPECT_THROW(convert(rep("matrix"), std::vector<double>(9, 0.0), rep("rpy")), invalid_input);
  const auto q = convert(rep("rpy"), std::vector<double>{0, 0, 0}, rep("quat-wxyz"));
  EXPECT_EQ(values(q), (std::vector<double>{1, 0, 0, 0}));
}

// ---- the engine's values are the library's, path by path ----------------------------------

TEST(Conversion, PathsAreTheLibrarys) {
  const Eigen::Vector3d a(0.7, -0.4, 2.1);
  const EulerSequence zyx("ZYX"), zxz("zxz");
  const ConversionOptions o{};
  // Euler input: matrix from euler_to_rotation_matrix, the rest from euler_to_quaternion.
  Read r = read("euler-ZYX", {a[0], a[1], a[2]});
  ASSERT_EQ(r.status, ConversionStatus::ok);
  const RotationMatrixd R = euler_to_rotation_matrix(zyx, a);
  const UnitQuaterniond q = euler_to_quaternion(zyx, a);
  EXPECT_EQ(r.rot.R_AB.matrix(), R.matrix());
  EXPECT_EQ(r.rot.q_AB.coeffs_wxyz(), q.coeffs_wxyz());
  const auto e = write_rotation(rep("euler-zxz"), r.rot, o);
  const EulerSolution<double> s = euler_from_quaternion(q, zxz);
  EXPECT_EQ(values(e), (std::vector<double>{s.angles[0], s.angles[1], s.angles[2]}));
  EXPECT_EQ(e.alternate[1], s.alternate[1]);
  const auto rv = write_rotation(rep("rotvec"), r.rot, o);
  const Eigen::Vector3d r_q = q.to_rotation_vector();
  EXPECT_EQ(values(rv), (std::vector<double>{r_q[0], r_q[1], r_q[2]}));
  // rpy from a quaternion is ZYX reversed; from a matrix it is to_rpy.
  const auto p = write_rotation(rep("rpy"), r.rot, o);
  const EulerSolution<double> sz = euler_from_quaternion(q, zyx);
  EXPECT_EQ(values(p), (std::vector<double>{sz.angles[2], sz.angles[1], sz.angles[0]}));
  std::vector<double> m(9);
  for (int i = 0; i < 9; ++i) m[static_cast<size_t>(i)] = R(i / 3, i % 3);
  Read rm = read("matrix", m);
  ASSERT_EQ(rm.status, ConversionStatus::ok);
  EXPECT_TRUE(rm.rot.from_matrix());
  const RollPitchYaw<double> sr = to_rpy(R);
  EXPECT_EQ(values(write_rotation(rep("rpy"), rm.rot, o)), (std::vector<double>{sr.roll, sr.pitch, sr.yaw}));
  const RollPitchYaw<double> sq = to_rpy(q);
  EXPECT_EQ(values(p), (std::vector<double>{sq.roll, sq.pitch, sq.yaw}));
  const Eigen::Vector3d r_R = R.to_rotation_vector();
  EXPECT_EQ(values(write_rotation(rep("rotvec"), rm.rot, o)), (std::vector<double>{r_R[0], r_R[1], r_R[2]}));
  // degrees: Euler angles through deg_to_rad / rad_to_deg
  const ConversionOptions deg{true, false, false, GimbalLockPolicy::zero_first};
  Read rd = read("euler-ZYX", {30, 45, 60}, deg);
  EXPECT_EQ(rd.rot.R_AB.matrix(), euler_to_rotation_matrix(zyx, Eigen::Vector3d(deg_to_rad(30.0), deg_to_rad(45.0), deg_to_rad(60.0))).matrix());
  const auto back = write_rotation(rep("euler-ZYX"), rd.rot, deg);
  EXPECT_NEAR(back.values[0], 30, 1e-12);
  EXPECT_NEAR(back.values[2], 60, 1e-12);
}

TEST(Conversion, GimbalPolicyIsData) {
  const ConversionOptions first{true, false, false, GimbalLockPolicy::zero_first};
  const ConversionOptions third{true, false, false, GimbalLockPolicy::zero_third};
  Read r = read("euler-ZYX", {10, 90, 20}, first);
  ASSERT_EQ(r.status, ConversionStatus::ok);
  const auto a = write_rotation(rep("euler-ZYX"), r.rot, first);
  const auto b = write_rotation(rep("euler-ZYX"), r.rot, third);
  EXPECT_TRUE(a.gimbal_lock && b.gimbal_lock);
  EXPECT_EQ(a.values[0], 0);
  EXPECT_EQ(b.values[2], 0);
  const auto p = write_rotation(rep("rpy"), r.rot, first);
  EXPECT_TRUE(p.gimbal_lock);
  EXPECT_EQ(p.values[2], 0);  // yaw
}

TEST(Conversion, Repairs) {
  const ConversionOptions project{false, false, true, GimbalLockPolicy::zero_first};
  const ConversionOptions normalize{false, true, false, GimbalLockPolicy::zero_first};
  Read r = read("matrix", {0.866, -0.5, 0, 0.5, 0.866, 0, 0, 0, 1}, project);
  ASSERT_EQ(r.status, ConversionStatus::ok);
  EXPECT_TRUE(r.report.projected);
  EXPECT_NEAR(r.report.frobenius_distance, std::sqrt(2.0) * std::fabs(std::hypot(0.866, 0.5) - 1), 1e-15);
  r = read("quat-wxyz", {2, 0, 0, 2}, normalize);
  ASSERT_EQ(r.status, ConversionStatus::ok);
  EXPECT_TRUE(r.report.normalized);
  EXPECT_EQ(r.report.input_norm, 2 * std::sqrt(2.0));
  // a subnormal axis normalizes exactly
  r = read("axis-angle", {1e-312, 1e-312, 1e-312, 3}, normalize);
  ASSERT_EQ(r.status, ConversionStatus::ok);
  const auto m = write_rotation(rep("matrix"), r.rot, ConversionOptions{});
  const RotationMatrixd ref_R = RotationMatrixd::from_axis_angle(Eigen::Vector3d::Constant(1 / std::sqrt(3.0)), 3.0);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(m.values[static_cast<size_t>(i)], ref_R(i / 3, i % 3), 4e-16) << i;
}

TEST(Conversion, AcceptedQuaternionIsWrittenNormalized) {
  for (const std::vector<double>& v : {std::vector<double>{1.0000000000000284, 0, 0, 0},
                                       std::vector<double>{0, 0.9999999999999858, 0, 0},
                                       std::vector<double>{0.5 * (1 + 2e-14), 0.5, -0.5, 0.5}}) {
    Read r = read("quat-wxyz", v);
    ASSERT_EQ(r.status, ConversionStatus::ok);
    for (const char* out : {"quat-wxyz", "quat-xyzw"}) {
      const auto q = write_rotation(rep(out), r.rot, ConversionOptions{});
      const long double n = std::sqrt(static_cast<long double>(q.values[0]) * q.values[0] +
                                      static_cast<long double>(q.values[1]) * q.values[1] +
                                      static_cast<long double>(q.values[2]) * q.values[2] +
                                      static_cast<long double>(q.values[3]) * q.values[3]);
      EXPECT_LE(std::fabs(n - 1), 4 * eps) << out;
    }
  }
  // a quaternion unit to rounding is written as given
  Read r = read("quat-wxyz", {0.7071067811865476, 0, 0, 0.7071067811865476});
  EXPECT_EQ(values(write_rotation(rep("quat-wxyz"), r.rot, ConversionOptions{})),
            (std::vector<double>{0.7071067811865476, 0, 0, 0.7071067811865476}));
}

// ---- mrp and gibbs (rodrigues.hpp, CONVENTIONS §5) ---------------------------------------

// A quarter turn about z: p = tan(π/8) z, g = tan(π/4) z = z; read back, every path agrees.
TEST(Conversion, MrpAndGibbs) {
  const double qz = std::sqrt(0.5);
  const auto mrp = values(convert<double>(rep("quat-wxyz"), {qz, 0.0, 0.0, qz}, rep("mrp")));
  EXPECT_NEAR(mrp[0], 0, 0);
  EXPECT_NEAR(mrp[2], std::tan(ref::pi_d / 8), 2 * ref::eps);
  const auto g = values(convert<double>(rep("matrix"), {0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0}, rep("gibbs")));
  EXPECT_NEAR(g[2], 1.0, 2 * ref::eps);
  const auto q = values(convert<double>(rep("gibbs"), {0.0, 0.0, 1.0}, rep("quat-wxyz")));
  EXPECT_NEAR(q[0], qz, 2 * ref::eps);
  EXPECT_NEAR(q[3], qz, 2 * ref::eps);
  // mrp of any length is read (|p| = 3: the shadow, angle 4 atan 3 − 2π), written with |p| <= 1.
  const auto back = values(convert<double>(rep("mrp"), {0.0, 3.0, 0.0}, rep("mrp")));
  EXPECT_NEAR(back[1], -1.0 / 3, 2 * ref::eps);
  // --deg does not touch them (not angles).
  ConversionOptions deg;
  deg.degrees = true;
  EXPECT_EQ(values(convert<double>(rep("mrp"), {0.1, 0.2, 0.3}, rep("mrp"), deg)), values(convert<double>(rep("mrp"), {0.1, 0.2, 0.3}, rep("mrp"))));
}

TEST(Conversion, GibbsAt180IsSingular) {
  ConvertedRotation<double> rot;
  ConversionReport<double> report;
  ASSERT_EQ(try_read_rotation(rep("quat-wxyz"), std::vector<double>{0, 1, 0, 0}.data(), 4, ConversionOptions{}, rot, report),
            ConversionStatus::ok);
  RepresentationValues<double> v;
  ConversionDiagnostic<double> diag;
  EXPECT_EQ(try_write_rotation(rep("gibbs"), rot, ConversionOptions{}, v, &diag), ConversionStatus::singular);
  const std::string msg = conversion_message(rep("gibbs"), diag);
  EXPECT_TRUE(contains(msg, "the rotation angle is π − 0 rad")) << msg;
  EXPECT_EQ(msg.rfind("rotkit::", 0), std::string::npos) << msg;
  EXPECT_EQ(try_write_rotation(rep("mrp"), rot, ConversionOptions{}, v, &diag), ConversionStatus::ok);
  EXPECT_EQ(v.values[0], 1.0);
  try {
    convert<double>(rep("quat-wxyz"), {0.0, 1.0, 0.0, 0.0}, rep("gibbs"));
    ADD_FAILURE() << "no exception";
  } catch (const conversion_error& e) {
    EXPECT_EQ(e.status(), ConversionStatus::singular);
  }
}

}  // namespace
