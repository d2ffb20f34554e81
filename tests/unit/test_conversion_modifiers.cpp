// The conversion engine's readings of other programs' conventions (CONVENTIONS §5b):
// ConversionOptions::inverse, ConversionOptions::angles_by_axis and the JPL quaternion formats,
// against closed forms written out here (the JPL matrix C(q), the axis products of §1/§2), and
// that batch::convert reads them exactly as the per-element engine does (on every tier: the
// Batch* suite runs once per SIMD cap).
#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <rotkit/batch.hpp>
#include <rotkit/rotkit.hpp>
#include <string>
#include <vector>

#include "reference.hpp"

namespace {

using namespace rotkit;
using ref::contains;
using ref::eps;

Representation rep(const std::string& name) { return Representation::from_name(name); }

struct Read {
  ConversionStatus status;
  ConvertedRotation<double> rot;
  ConversionReport<double> report;
  ConversionDiagnostic<double> diag;
};
Read read(const std::string& name, const std::vector<double>& v, const ConversionOptions& o = {}) {
  Read r{};
  r.status = try_read_rotation(rep(name), v.data(), v.size(), o, r.rot, r.report, &r.diag);
  return r;
}
ConversionOptions inverse() {
  ConversionOptions o;
  o.inverse = true;
  return o;
}
ConversionOptions by_axis(bool degrees = false) {
  ConversionOptions o;
  o.angles_by_axis = true;
  o.degrees = degrees;
  return o;
}
std::vector<double> values(const RepresentationValues<double>& v) { return {v.values.begin(), v.values.begin() + v.count}; }

/// CONVENTIONS §5b, the JPL matrix of q = (q1, q2, q3, q4) (vector, scalar), written out:
/// C(q) = (2q4² − 1) I − 2 q4 [q×] + 2 q qᵀ.
ref::Mat3 jpl_matrix(const ref::Vec4& q_wxyz) {
  const ref::ld q4 = q_wxyz[0];
  const ref::Vec3 v(q_wxyz[1], q_wxyz[2], q_wxyz[3]);
  ref::Mat3 cross;
  cross << 0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0;
  return (2 * q4 * q4 - 1) * ref::Mat3::Identity() - 2 * q4 * cross + 2 * v * v.transpose();
}

// ---- JPL quaternions ---------------------------------------------------------------------

TEST(ConversionModifiers, JplMatrixIsTheTransposeOfTheHamiltonMatrix) {
  ref::Rng rng(11);
  for (int k = 0; k < 200; ++k) {
    const ref::Vec4 q = rng.quat();  // (w, x, y, z) as the reference's exact value
    const std::vector<double> wxyz = {double(q[0]), double(q[1]), double(q[2]), double(q[3])};
    const std::vector<double> xyzw = {wxyz[1], wxyz[2], wxyz[3], wxyz[0]};
    const ref::Vec4 qd(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
    for (const auto& [name, v] : {std::make_pair("quat-wxyz-jpl", wxyz), std::make_pair("quat-xyzw-jpl", xyzw)}) {
      const Read r = read(name, v);
      ASSERT_EQ(r.status, ConversionStatus::ok) << name;
      // C(q), and the transpose of the Hamilton matrix of the same numbers (CONVENTIONS §4).
      EXPECT_LE(ref::rotation_error(jpl_matrix(qd), r.rot.R_AB.matrix()), 8 * eps) << name;
      EXPECT_LE(ref::rotation_error(ref::quat_matrix(qd).transpose(), r.rot.R_AB.matrix()), 8 * eps) << name;
      // The quaternion the outputs come from is the same rotation.
      EXPECT_LE(ref::rotation_error(jpl_matrix(qd), r.rot.q_AB.to_rotation_matrix().matrix()), 8 * eps) << name;
      // quat-xyzw-jpl ≡ quat-xyzw --inverse, bit for bit; and JPL + inverse is Hamilton.
      const std::string hamilton = std::string(name).substr(0, 9);
      const Read h = read(hamilton, v, inverse());
      EXPECT_EQ(h.rot.R_AB.matrix(), r.rot.R_AB.matrix()) << name;
      const Read back = read(name, v, inverse());
      EXPECT_EQ(back.rot.R_AB.matrix(), read(hamilton, v).rot.R_AB.matrix()) << name;
    }
  }
}

TEST(ConversionModifiers, JplIsWrittenAsTheHamiltonQuaternionOfTheInverse) {
  ref::Rng rng(12);
  for (int k = 0; k < 100; ++k) {
    const ref::Vec4 q = rng.quat();
    const std::vector<double> wxyz = {double(q[0]), double(q[1]), double(q[2]), double(q[3])};
    const Read r = read("quat-wxyz", wxyz);
    const auto jw = values(write_rotation(rep("quat-wxyz-jpl"), r.rot, {}));
    const auto jx = values(write_rotation(rep("quat-xyzw-jpl"), r.rot, {}));
    // The JPL numbers of R_AB: C(numbers) = R_AB, and canonical (w >= 0).
    const ref::Vec4 j(jw[0], jw[1], jw[2], jw[3]);
    EXPECT_LE(ref::rotation_error(jpl_matrix(j), r.rot.R_AB.matrix()), 8 * eps);
    EXPECT_GE(jw[0], 0);
    EXPECT_EQ(jx, (std::vector<double>{jw[1], jw[2], jw[3], jw[0]}));
    // Read back as JPL: the same rotation, and the same numbers when written again.
    const Read back = read("quat-xyzw-jpl", jx);
    ASSERT_EQ(back.status, ConversionStatus::ok);
    EXPECT_LE(ref::rotation_error(ref::quat_matrix(ref::Vec4(wxyz[0], wxyz[1], wxyz[2], wxyz[3])),
                                  back.rot.R_AB.matrix()),
              8 * eps);
    EXPECT_EQ(values(write_rotation(rep("quat-xyzw-jpl"), back.rot, {})), jx);
  }
}

TEST(ConversionModifiers, JplFormatsInTheTable) {
  for (const char* name : {"quat-wxyz-jpl", "quat-xyzw-jpl"}) {
    const Representation r = rep(name);
    EXPECT_EQ(r.name(), name);
    EXPECT_TRUE(r.is_quaternion());
    EXPECT_TRUE(r.is_jpl());
    EXPECT_EQ(r.value_count(), 4);
    EXPECT_FALSE(r.has_euler_solution());
    EXPECT_TRUE(contains(r.heading(false), "JPL"));
    EXPECT_TRUE(contains(representation_names(), name));
    EXPECT_EQ(Representation::lookup(name).representation, r);
    EXPECT_EQ(r.hamilton().name(), std::string(name).substr(0, 9));
    EXPECT_FALSE(r.hamilton().is_jpl());
  }
  EXPECT_EQ(Representation::jpl(RepresentationKind::quat_xyzw), rep("quat-xyzw-jpl"));
  EXPECT_THROW(Representation::jpl(RepresentationKind::matrix), invalid_input);
  EXPECT_EQ(rep("matrix").hamilton(), rep("matrix"));
  EXPECT_EQ(rep("quat-wxyz-jpl").value_names(), rep("quat-wxyz").value_names());
  EXPECT_EQ(rep("quat-xyzw-jpl").value_names(), rep("quat-xyzw").value_names());
  EXPECT_TRUE(rep("quat-wxyz-jpl").is_scalar_first());
  EXPECT_FALSE(rep("quat-xyzw-jpl").is_scalar_first());
  EXPECT_FALSE(rep("quat-xyzw").is_jpl());
  EXPECT_NE(rep("quat-xyzw-jpl"), rep("quat-xyzw"));
  // `--to all` is unchanged: the JPL formats would only repeat the inverse's Hamilton quaternions.
  for (const Representation& r : Representation::all()) EXPECT_FALSE(r.is_jpl()) << r.name();
  // JPL input is checked and repaired as every quaternion: the same statuses and messages.
  EXPECT_EQ(read("quat-xyzw-jpl", {0, 0, 0, 2}).status, ConversionStatus::non_unit_quaternion);
  EXPECT_EQ(read("quat-xyzw-jpl", {0, 0, 0, 0}).status, ConversionStatus::zero_quaternion);
  ConversionOptions n;
  n.normalize = true;
  const Read r = read("quat-wxyz-jpl", {0, 0, 0, 2}, n);
  ASSERT_EQ(r.status, ConversionStatus::ok);
  EXPECT_TRUE(r.report.normalized);
  EXPECT_EQ(r.report.input_norm, 2);
  EXPECT_EQ(r.rot.R_AB.matrix(), read("quat-wxyz", {0, 0, 0, 1}).rot.R_AB.matrix().transpose());
}

// ---- angles by axis ----------------------------------------------------------------------

TEST(ConversionModifiers, AnglesByAxisForAllTwelveTaitBryanSequences) {
  ref::Rng rng(13);
  int sequences = 0;
  for (const std::string& s : ref::all_sequences()) {
    const ref::Seq q = ref::parse(s);
    if (q.proper()) continue;
    ++sequences;
    for (int k = 0; k < 50; ++k) {
      const std::array<double, 3> about = {rng.angle(), rng.angle(), rng.angle()};  // about x, y, z
      // The closed form (CONVENTIONS §1, §2): the sequence's n-th rotation is about axes[n], by
      // the angle given for that axis.
      ref::Mat3 R = ref::Mat3::Identity();
      for (int n = 0; n < 3; ++n) {
        const ref::Mat3 A = ref::axis_matrix(q.axes[n], about[static_cast<std::size_t>(q.axes[n])]);
        R = q.intrinsic ? ref::Mat3(R * A) : ref::Mat3(A * R);
      }
      const Read r = read("euler-" + s, {about[0], about[1], about[2]}, by_axis());
      ASSERT_EQ(r.status, ConversionStatus::ok) << s;
      EXPECT_LE(ref::rotation_error(R, r.rot.R_AB.matrix()), 8 * eps) << s;
      EXPECT_LE(ref::rotation_error(R, r.rot.q_AB.to_rotation_matrix().matrix()), 8 * eps) << s;
      // The same as the values permuted into the written order, bit for bit.
      const std::vector<double> written = {about[static_cast<std::size_t>(q.axes[0])],
                                           about[static_cast<std::size_t>(q.axes[1])],
                                           about[static_cast<std::size_t>(q.axes[2])]};
      const Read w = read("euler-" + s, written);
      EXPECT_EQ(w.rot.R_AB.matrix(), r.rot.R_AB.matrix()) << s;
      EXPECT_EQ(w.rot.q_AB.coeffs_wxyz(), r.rot.q_AB.coeffs_wxyz()) << s;
    }
    // Degrees are converted angle by angle, wherever the angle goes.
    const Read d = read("euler-" + s, {10, 20, 30}, by_axis(true));
    const ref::Mat3 Rd = [&] {
      ref::Mat3 M = ref::Mat3::Identity();
      for (int n = 0; n < 3; ++n) {
        const ref::Mat3 A = ref::axis_matrix(q.axes[n], (10.0L + 10.0L * q.axes[n]) * ref::pi / 180);
        M = q.intrinsic ? ref::Mat3(M * A) : ref::Mat3(A * M);
      }
      return M;
    }();
    EXPECT_LE(ref::rotation_error(Rd, d.rot.R_AB.matrix()), 8 * eps) << s;
  }
  EXPECT_EQ(sequences, 12);
}

TEST(ConversionModifiers, AnglesByAxisRefusedWhereThereIsNoAnglePerAxis) {
  for (const std::string& s : ref::all_sequences()) {
    if (!ref::parse(s).proper()) continue;
    const Read r = read("euler-" + s, {0.1, 0.2, 0.3}, by_axis());
    EXPECT_EQ(r.status, ConversionStatus::angles_by_axis_not_applicable) << s;
    EXPECT_TRUE(is_request_error(r.status));
    const std::string m = conversion_message(rep("euler-" + s), r.diag);
    EXPECT_TRUE(contains(m, "--angles-by-axis applies to Tait–Bryan sequences only")) << m;
    EXPECT_TRUE(contains(m, "euler-" + s + " is a proper-Euler sequence (it repeats an axis)")) << m;
  }
  std::vector<Representation> others = Representation::all();
  others.push_back(rep("quat-wxyz-jpl"));
  for (const Representation& f : others) {
    if (f.kind() == RepresentationKind::euler) continue;
    EXPECT_EQ(check_request(f, static_cast<std::size_t>(f.value_count()), by_axis()),
              ConversionStatus::angles_by_axis_not_applicable)
        << f.name();
    ConversionDiagnostic<double> d;
    d.status = ConversionStatus::angles_by_axis_not_applicable;
    EXPECT_TRUE(contains(conversion_message(f, d), "applies to euler-SEQ input only (Tait–Bryan sequences), not to " +
                                                       f.name()))
        << conversion_message(f, d);
  }
  EXPECT_EQ(std::string(to_string(ConversionStatus::angles_by_axis_not_applicable)), "angles_by_axis_not_applicable");
  // The option's spelling is the front end's.
  ConversionOptionNames names;
  names.angles_by_axis = "angles_by_axis=True";
  ConversionDiagnostic<double> d;
  d.status = ConversionStatus::angles_by_axis_not_applicable;
  EXPECT_TRUE(contains(conversion_message(rep("matrix"), d, names), "angles_by_axis=True applies"));
  // batch::convert refuses the request before any work, as for --normalize / --project.
  const double v[3] = {0, 0, 0};
  double out[9];
  EXPECT_THROW(batch::convert(rep("euler-zxz"), v, rep("matrix"), out, 1, by_axis()), conversion_error);
}

TEST(ConversionModifiers, AnglesByAxisForRpyIsRefusedAndSaysWhy) {
  const Read a = read("rpy", {0.1, 0.2, 0.3}, by_axis());
  EXPECT_EQ(a.status, ConversionStatus::angles_by_axis_not_applicable);
  EXPECT_TRUE(contains(conversion_message(rep("rpy"), a.diag), "rpy is stored by axis already"));
}

TEST(ConversionModifiers, AnglesByAxisNamesANonFiniteValueWhereItWasGiven) {
  for (int n = 0; n < 3; ++n) {
    std::vector<double> v = {0.1, 0.2, 0.3};
    v[static_cast<std::size_t>(n)] = std::numeric_limits<double>::quiet_NaN();
    const Read r = read("euler-ZXY", v, by_axis());  // ZXY moves every value
    EXPECT_EQ(r.status, ConversionStatus::non_finite);
    EXPECT_EQ(r.diag.value_index, n);
  }
  // ... and with --inverse, whose rewrite moves a matrix's values.
  std::vector<double> M = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  M[5] = std::numeric_limits<double>::infinity();
  const Read r = read("matrix", M, inverse());
  EXPECT_EQ(r.status, ConversionStatus::non_finite);
  EXPECT_EQ(r.diag.value_index, 5);
  EXPECT_TRUE(contains(conversion_message(rep("matrix"), r.diag), "value 6 (r23) is NaN or Inf"));
}

// ---- inverse -----------------------------------------------------------------------------

TEST(ConversionModifiers, InverseRoundTripsInEveryFormat) {
  ref::Rng rng(14);
  std::vector<Representation> formats = Representation::all();
  formats.push_back(rep("quat-wxyz-jpl"));
  formats.push_back(rep("quat-xyzw-jpl"));
  for (int k = 0; k < 20; ++k) {
    const ref::RandomRotation R = ref::random_rotation(rng);
    const ConvertedRotation<double> rot = read_rotation(rep("matrix"), std::vector<double>(
        {R.rounded(0, 0), R.rounded(0, 1), R.rounded(0, 2), R.rounded(1, 0), R.rounded(1, 1), R.rounded(1, 2),
         R.rounded(2, 0), R.rounded(2, 1), R.rounded(2, 2)}), {});
    for (const Representation& f : formats) {
      for (const bool degrees : {false, true}) {
        ConversionOptions o;
        o.degrees = degrees;
        RepresentationValues<double> v;
        if (try_write_rotation(f, rot, o, v) != ConversionStatus::ok) continue;  // gibbs near 180°
        const std::vector<double> vals = values(v);
        o.inverse = true;
        const Read r = read(f.name(), vals, o);
        ASSERT_EQ(r.status, ConversionStatus::ok) << f.name();
        // Values of R_AB read with --inverse are R_BA = R_ABᵀ.
        EXPECT_LE(ref::rotation_error(R.exact.transpose(), r.rot.R_AB.matrix()), 64 * eps) << f.name();
        EXPECT_LE(ref::rotation_error(R.exact.transpose(), r.rot.q_AB.to_rotation_matrix().matrix()), 64 * eps)
            << f.name();
        // ... the inverse of the plain reading: exactly (transpose, conjugate) for matrices and
        // quaternions, whose rewrite is the transpose or the conjugate; to rounding for the
        // others (the same rotation from negated values, CONVENTIONS §5b).
        o.inverse = false;
        const Read plain = read(f.name(), vals, o);
        if (f.kind() == RepresentationKind::matrix || f.is_quaternion()) {
          EXPECT_EQ(r.rot.R_AB.matrix(), plain.rot.R_AB.matrix().transpose()) << f.name();
          EXPECT_EQ(r.rot.q_AB.coeffs_wxyz(), plain.rot.q_AB.inverse().coeffs_wxyz()) << f.name();
        }
        EXPECT_LE(r.rot.R_AB.angle_to(plain.rot.R_AB.inverse()), 16 * eps) << f.name();
      }
    }
  }
}

TEST(ConversionModifiers, InverseOfAMatrixIsItsTranspose) {
  // A column-major matrix read row-major is R_BA: --inverse reads it right.
  const RotationMatrix<double> R = RotationMatrix<double>::Rz(0.3) * RotationMatrix<double>::Rx(0.2);
  const Eigen::Matrix3d M = R.matrix();
  std::vector<double> column_major;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) column_major.push_back(M(i, j));
  const Read r = read("matrix", column_major, inverse());
  ASSERT_EQ(r.status, ConversionStatus::ok);
  EXPECT_EQ(r.rot.R_AB.matrix(), M);
  // The checks and the repair report are those of the values as given.
  std::vector<double> off = column_major;
  off[0] += 1e-9;
  EXPECT_EQ(read("matrix", off, inverse()).status, ConversionStatus::not_a_rotation);
  ConversionOptions p = inverse();
  p.project = true;
  const Read pr = read("matrix", off, p);
  ASSERT_EQ(pr.status, ConversionStatus::ok);
  EXPECT_TRUE(pr.report.projected);
  EXPECT_LE(pr.rot.R_AB.angle_to(R), 1e-8);
}

TEST(ConversionModifiers, LeftHandedAnglesAreTheInverseOfTheFlippedCase) {
  // CONVENTIONS §5b: euler-ZYX(−a, −b, −c) = inverse of euler-zyx(a, b, c).
  const Read neg = read("euler-ZYX", {-0.3, -0.2, -0.1});
  const Read flipped = read("euler-zyx", {0.3, 0.2, 0.1}, inverse());
  EXPECT_LE(neg.rot.R_AB.angle_to(flipped.rot.R_AB), 4 * eps);
}

// ---- the batch engine reads them as the conversion engine does --------------------------

TEST(BatchConvertModifiers, EveryModifierOnEveryRouteMatchesTheElementEngine) {
  ref::Rng rng(15);
  constexpr std::size_t n = 300;  // more than one lane block
  std::vector<double> angles(3 * n), quats(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) angles[3 * i + static_cast<std::size_t>(c)] = rng.angle();
    const ref::Vec4 q = rng.quat();
    for (int c = 0; c < 4; ++c) quats[4 * i + static_cast<std::size_t>(c)] = double(q[c]);
  }
  struct Case {
    const char* in;
    const std::vector<double>* values;
    ConversionOptions o;
  };
  ConversionOptions both = by_axis();
  both.inverse = true;
  const std::vector<Case> cases = {
      {"euler-YXZ", &angles, by_axis()}, {"euler-zxy", &angles, inverse()}, {"euler-XZY", &angles, both},
      {"rotvec", &angles, inverse()},    {"quat-xyzw", &quats, inverse()},  {"quat-wxyz-jpl", &quats, {}},
      {"quat-xyzw-jpl", &quats, {}},     {"quat-xyzw-jpl", &quats, inverse()}};
  for (const Case& c : cases)
    for (const char* out : {"matrix", "quat-wxyz", "rotvec", "euler-ZYX", "quat-xyzw-jpl"}) {
      const Representation in = rep(c.in), to = rep(out);
      const std::size_t wi = static_cast<std::size_t>(in.value_count()), wo = static_cast<std::size_t>(to.value_count());
      std::vector<double> got(wo * n);
      const batch::Report r = batch::convert(in, c.values->data(), to, got.data(), n, c.o);
      EXPECT_EQ(r.invalid, 0u);
      for (std::size_t i = 0; i < n; ++i) {
        const std::vector<double> v(c.values->begin() + static_cast<std::ptrdiff_t>(i * wi),
                                    c.values->begin() + static_cast<std::ptrdiff_t>((i + 1) * wi));
        const std::vector<double> expected = values(convert(in, v, to, c.o));
        for (std::size_t k = 0; k < wo; ++k)
          ASSERT_EQ(got[i * wo + k], expected[k]) << c.in << " -> " << out << " element " << i;
      }
    }
}

}  // namespace
