// rotkit — uniformly distributed random rotations (Haar measure on SO(3)), reproducible from a seed.
//
// Conventions: docs/CONVENTIONS.md §4 (quaternions; results canonical, w >= 0).
//
// Method: Shoemake, "Uniform random rotations", Graphics Gems III (1992), pp. 124–132. From three
// independent uniform numbers u₁, u₂, u₃ in [0, 1):
//     q = (w, x, y, z) = (√(1−u₁) sin 2πu₂, √(1−u₁) cos 2πu₂, √u₁ sin 2πu₃, √u₁ cos 2πu₃)
// is uniform on the unit 3-sphere (the pairs (w, x) and (y, z) have squared radii 1−u₁ and u₁, and
// independent uniform phases), and the rotation of a uniform unit quaternion is Haar-distributed:
// its angle θ has the density (1 − cos θ)/π on [0, π] and its axis is uniform on the sphere,
// independent of θ. Exactly three uniforms per rotation, no rejection loop, so the n-th rotation
// of a seed does not depend on how the stream was split into calls.
//
// Reproducibility. The engine is std::mt19937_64 (64-bit Mersenne Twister, MT19937-64), whose
// output sequence the C++ standard fixes exactly (its 10000th output from the default seed is
// 9981545732273789042), seeded with std::mt19937_64(seed). The standard *distributions*
// (std::uniform_real_distribution, ...) are not portable — libstdc++, libc++ and MSVC return
// different numbers — so none is used: a uniform double is the top 53 bits of one 64-bit output
// times 2⁻⁵³ (exactly representable, in [0, 1 − 2⁻⁵³]). The uniform numbers are therefore
// bit-identical on every platform; the quaternion then depends on std::sin, std::cos and
// std::sqrt (sqrt is correctly rounded everywhere; sin and cos of glibc are correctly rounded in
// practice, other libms may differ by an ulp), so rotations agree across platforms to ~1 ulp.
// batch::random_quaternions (batch.hpp) continues a sampler's stream on SIMD lanes with the same
// uniforms and kernel (detail/kernels/random.hpp), SLEEF's sine and cosine there: within 3 ulp.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "quaternion.hpp"
#include "rotation_matrix.hpp"

namespace rotkit {

/// A reproducible stream of uniformly distributed rotations (Haar measure), by Shoemake's method
/// on a std::mt19937_64 seeded with `seed` (file comment). Not thread-safe: use one sampler per
/// thread (e.g. seeds seed + thread index).
class UniformRotationSampler {
 public:
  /// The stream of `seed` (the same rotations on every platform, to ~1 ulp of sin/cos).
  explicit UniformRotationSampler(std::uint64_t seed) : engine_(seed) {}

  /// The next uniform double in [0, 1): (engine output >> 11) · 2⁻⁵³, portable bit for bit.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  /// The next rotation as a canonical unit quaternion q_AB (w >= 0). Uses three uniforms.
  UnitQuaterniond quaternion() {
    const double u1 = uniform(), u2 = uniform(), u3 = uniform();
    // Unit and canonical by construction (the kernel normalizes), so no check is needed.
    const Eigen::Vector4d q = detail::shoemake_quat<double>(Eigen::Vector3d(u1, u2, u3));
    return UnitQuaterniond::make_unchecked(Quaterniond::from_wxyz(q[0], q[1], q[2], q[3]));
  }
  /// The next rotation as a matrix R_AB (the matrix of quaternion()).
  RotationMatrixd matrix() { return quaternion().to_rotation_matrix(); }
  /// The next n rotations (the same as n calls of quaternion()).
  std::vector<UnitQuaterniond> quaternions(std::size_t n) {
    std::vector<UnitQuaterniond> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) out.push_back(quaternion());
    return out;
  }
  /// The underlying engine (to share the stream with other draws).
  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
};

/// The first rotation of the stream of `seed` (UniformRotationSampler(seed).quaternion()).
inline UnitQuaterniond random_rotation(std::uint64_t seed) { return UniformRotationSampler(seed).quaternion(); }

/// The first n rotations of the stream of `seed`.
inline std::vector<UnitQuaterniond> random_rotations(std::size_t n, std::uint64_t seed) {
  return UniformRotationSampler(seed).quaternions(n);
}

}  // namespace rotkit
