// Placeholder until the full suite lands: one real check of CONVENTIONS §2's key identity.
#include <gtest/gtest.h>

#include <rotkit/rotkit.hpp>

TEST(Smoke, IntrinsicZYXEqualsExtrinsicXYZReversed) {
  const Eigen::Vector3d a(0.3, -0.4, 1.1);
  const auto R1 = rotkit::euler_to_rotation_matrix(rotkit::EulerSequence("ZYX"), a);
  const auto R2 = rotkit::euler_to_rotation_matrix(rotkit::EulerSequence("xyz"), Eigen::Vector3d(a[2], a[1], a[0]));
  EXPECT_LE(R1.angle_to(R2), 1e-15);
}
