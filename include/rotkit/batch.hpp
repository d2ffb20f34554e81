// rotkit batch engine: the conversions of the scalar API over arrays of n elements, with SIMD
// (chosen at run time: AVX-512, AVX2 + FMA, SSE2) and threads.
//
// Every function runs the same kernels as the scalar API (include/rotkit/detail/kernels/,
// written once on a lane type: `double` for the scalar API, a SIMD batch of doubles here), so
// the accuracy report's targets hold for both, element by element.
//
// Layouts (all row-major, elements contiguous, no padding):
//   quaternions  n × 4 in the named order (QuatOrder::wxyz: w x y z; QuatOrder::xyzw: x y z w)
//   matrices     n × 9, each R_AB row-major (R[9i + 3r + c] = R_i(r, c))
//   angles       n × 3 radians, in the sequence's written order (CONVENTIONS §2)
//   vectors      n × 3 (rotation vectors in radians and MRPs, CONVENTIONS §5; points for `rotate`)
//   rotation angles  n radians, one per element (quat_to_angle)
//
// Validation is the scalar API's: an element is refused when the scalar constructor would
// throw (a NaN or Inf value; a quaternion whose norm is off 1 by more than
// unit_norm_tolerance, unless Options::normalize; a zero quaternion; a matrix with
// max|RᵀR − I| > orthonormality_tolerance or det < 0; a rotation vector whose length overflows
// or is too long to reduce modulo 2π). A refused element never throws and never stops the
// batch: its outputs are NaN, its status (if asked for) is its reason, and the Report counts
// it. Every other element's outputs are what the scalar API returns for it (to within the
// last bit where SIMD sin/cos/atan2 round differently from the C library's): quaternions of
// matrices and of MRPs are canonical (w >= 0, CONVENTIONS §4), rotation vectors have length <= π and Euler
// angles are in the canonical ranges (CONVENTIONS §2); quaternions of Euler angles and rotation
// vectors, products and slerp are the scalar API's (euler_to_quaternion,
// UnitQuaternion::from_rotation_vector, operator*, slerp: not sign-normalized, w may be < 0).
//
// Aliasing: an output may be the same array as an input of the same layout — multiply's `out`
// may be `a` or `b`, rotate's `out` may be `v`, slerp's `out` may be `q0` or `q1`,
// normalize_quat's and canonical_quat's `out` may be `q` (in place).
// Any other overlap of an output with an input is undefined. Pointers must be non-null when
// n > 0 (else invalid_input is thrown before any work).
//
// Threads: Options::threads = 1 runs on the calling thread; 0 uses every hardware thread;
// batches too small to gain from threads (< 16384 elements per thread) use fewer. Results do
// not depend on the number of threads.
//
// The engine is compiled code (part of the rotkit::rotkit CMake target); the scalar core
// stays header-only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "conversion.hpp"
#include "euler.hpp"
#include "quaternion.hpp"
#include "random.hpp"
#include "rotation_matrix.hpp"

namespace rotkit::batch {

/// Storage order of the four components of each quaternion.
enum class QuatOrder { wxyz, xyzw };

/// Per-element status codes: the values of rotkit::ConversionStatus (conversion.hpp), one
/// list of reasons for the scalar conversion engine, the batch engine and the CLI.
///   0  ok
///   4  non_finite            a value is NaN or Inf
///   5  not_a_rotation        matrix: max|RᵀR − I| > orthonormality_tolerance
///   6  reflection            matrix: det < 0
///   8  zero_quaternion       quaternion of norm 0 (or too small to divide by), even with normalize
///   9  non_unit_quaternion   |‖q‖ − 1| > unit_norm_tolerance and not Options::normalize
///   13 overflow              a rotation vector whose length overflows or exceeds
///                            rotation_vector_length_limit; slerp: t·angle overflows
///                            (slerp at per-element times: a NaN or Inf t_i is 4)
using Status = ConversionStatus;

/// Per-call options.
struct Options {
  unsigned threads = 1;                  ///< 0 = all hardware threads; small batches stay single-threaded
  bool normalize = false;                ///< quaternion inputs divided by their norm instead of refused
  GimbalLockPolicy policy = GimbalLockPolicy::zero_first;  ///< Euler outputs at gimbal lock
  std::uint8_t* status = nullptr;        ///< optional, n entries: 0 = ok, else a Status code (above)
  std::uint8_t* gimbal_lock = nullptr;   ///< optional, n entries: 1 where an Euler output is at gimbal lock
};

/// What happened in one call: how many elements were refused (outputs NaN), how many Euler
/// outputs are at gimbal lock, and the index of the first refused element (SIZE_MAX if none).
struct Report {
  std::size_t invalid = 0, gimbal_lock = 0, first_invalid = SIZE_MAX;
};

/// R = R(q) (CONVENTIONS §4).
Report quat_to_matrix(const double* q, QuatOrder order, double* R, std::size_t n, const Options& = {});
/// q of R (Shepperd's method), canonical sign.
Report matrix_to_quat(const double* R, double* q, QuatOrder order, std::size_t n, const Options& = {});
/// R of Euler angles (radians) in sequence `seq`.
Report euler_to_matrix(const EulerSequence& seq, const double* angles, double* R, std::size_t n,
                       const Options& = {});
/// q of Euler angles (radians) in sequence `seq`: the product of the three axis quaternions
/// (as euler_to_quaternion; not sign-normalized).
Report euler_to_quat(const EulerSequence& seq, const double* angles, double* q, QuatOrder order, std::size_t n,
                     const Options& = {});
/// Euler angles (radians, canonical ranges) of R; at gimbal lock the policy's solution.
Report matrix_to_euler(const double* R, const EulerSequence& seq, double* angles, std::size_t n,
                       const Options& = {});
/// Euler angles (radians, canonical ranges) of q; at gimbal lock the policy's solution.
Report quat_to_euler(const double* q, QuatOrder order, const EulerSequence& seq, double* angles, std::size_t n,
                     const Options& = {});
/// exp: rotation vector (radians) -> unit quaternion (cos(θ/2), sin(θ/2) n), as
/// UnitQuaternion::from_rotation_vector.
Report rotvec_to_quat(const double* r, double* q, QuatOrder order, std::size_t n, const Options& = {});
/// log: quaternion -> rotation vector of length <= π.
Report quat_to_rotvec(const double* q, QuatOrder order, double* r, std::size_t n, const Options& = {});
/// exp: rotation vector (radians) -> matrix.
Report rotvec_to_matrix(const double* r, double* R, std::size_t n, const Options& = {});
/// log: matrix -> rotation vector of length <= π.
Report matrix_to_rotvec(const double* R, double* r, std::size_t n, const Options& = {});
/// out_i = a_i ⊗ b_i (Hamilton product of unit quaternions, as UnitQuaternion::operator*).
Report multiply(const double* a, const double* b, QuatOrder order, double* out, std::size_t n,
                const Options& = {});
/// out_i = R(q_i) v_i.
Report rotate(const double* q, QuatOrder order, const double* v, double* out, std::size_t n,
              const Options& = {});
/// out_i = UnitQuaternion::slerp(q0_i, q1_i, t) (the shorter arc); t finite (else
/// invalid_input is thrown before any work).
Report slerp(const double* q0, const double* q1, QuatOrder order, double t, double* out, std::size_t n,
             const Options& = {});
/// out_i = UnitQuaternion::slerp(q0_i, q1_i, t_i) (the shorter arc), one time t_i per element
/// (n values). Never throws for any values: a NaN or Inf t_i refuses its element (status 4,
/// non_finite; the quaternions' own statuses first), as does a t_i whose product with the angle
/// overflows or is too long to reduce modulo 2π (13, overflow). `out` may be `q0` or `q1`.
Report slerp(const double* q0, const double* q1, QuatOrder order, const double* t, double* out, std::size_t n,
             const Options& = {});
/// Modified Rodrigues parameters p = v/(1 + w) of the canonical quaternion, ‖p‖ <= 1
/// (rodrigues.hpp: mrp_from_quaternion).
Report quat_to_mrp(const double* q, QuatOrder order, double* p, std::size_t n, const Options& = {});
/// The canonical unit quaternion of any finite MRP (‖p‖ > 1: through its shadow; rodrigues.hpp:
/// mrp_to_quaternion).
Report mrp_to_quat(const double* p, double* q, QuatOrder order, std::size_t n, const Options& = {});
/// The rotation angle θ ∈ [0, π] (radians, one per element) of q, as UnitQuaternion::angle():
/// the length of quat_to_rotvec's vector.
Report quat_to_angle(const double* q, QuatOrder order, double* angle, std::size_t n, const Options& = {});
/// q / ‖q‖, as UnitQuaternion::normalized (the same kernel), in the same order; Options::normalize
/// is implied. Zero quaternions (status 8) and NaN/Inf (4) are refused.
Report normalize_quat(const double* q, QuatOrder order, double* out, std::size_t n, const Options& = {});
/// The canonical sign of each quaternion (CONVENTIONS §4: w > 0, or where w = 0 the first
/// non-zero of x, y, z positive), in the same order, as UnitQuaternion::canonical (the same
/// kernel): the same rotation, the sign a front end compares or prints. Each input is checked
/// as every quaternion input is (refused: 4, 8, 9), or normalized with Options::normalize.
/// `out` may be `q` (in place).
Report canonical_quat(const double* q, QuatOrder order, double* out, std::size_t n, const Options& = {});
/// The next n rotations of `sampler`'s stream (random.hpp), canonical unit quaternions: the
/// same 3n uniform numbers and the same kernel as n calls of sampler.quaternion(), so the same
/// rotations up to the SIMD sine and cosine's rounding (bit for bit on the scalar tier). Only
/// Options::threads is used (the stream itself is drawn on the calling thread); nothing is
/// refused.
void random_quaternions(UniformRotationSampler& sampler, double* q, QuatOrder order, std::size_t n,
                        const Options& = {});

// ---- the same operations on containers of rotkit types -----------------------------------
// Outputs are resized to the input's size (binary operations: both inputs must have the same
// size, else invalid_input). Quaternion and matrix elements are valid by construction; a
// refused element (a non-finite angle, vector or point, a too long rotation vector) is
// reported in the Report / Options::status and its output is the identity rotation (a
// UnitQuaternion or RotationMatrix cannot hold NaN) or, for vectors, NaN.

Report quat_to_matrix(const std::vector<UnitQuaternion<double>>& q, std::vector<RotationMatrix<double>>& R,
                      const Options& = {});
Report matrix_to_quat(const std::vector<RotationMatrix<double>>& R, std::vector<UnitQuaternion<double>>& q,
                      const Options& = {});
Report euler_to_matrix(const EulerSequence& seq, const std::vector<Eigen::Vector3d>& angles,
                       std::vector<RotationMatrix<double>>& R, const Options& = {});
Report euler_to_quat(const EulerSequence& seq, const std::vector<Eigen::Vector3d>& angles,
                     std::vector<UnitQuaternion<double>>& q, const Options& = {});
Report matrix_to_euler(const std::vector<RotationMatrix<double>>& R, const EulerSequence& seq,
                       std::vector<Eigen::Vector3d>& angles, const Options& = {});
Report quat_to_euler(const std::vector<UnitQuaternion<double>>& q, const EulerSequence& seq,
                     std::vector<Eigen::Vector3d>& angles, const Options& = {});
Report rotvec_to_quat(const std::vector<Eigen::Vector3d>& r, std::vector<UnitQuaternion<double>>& q,
                      const Options& = {});
Report quat_to_rotvec(const std::vector<UnitQuaternion<double>>& q, std::vector<Eigen::Vector3d>& r,
                      const Options& = {});
Report rotvec_to_matrix(const std::vector<Eigen::Vector3d>& r, std::vector<RotationMatrix<double>>& R,
                        const Options& = {});
Report matrix_to_rotvec(const std::vector<RotationMatrix<double>>& R, std::vector<Eigen::Vector3d>& r,
                        const Options& = {});
Report multiply(const std::vector<UnitQuaternion<double>>& a, const std::vector<UnitQuaternion<double>>& b,
                std::vector<UnitQuaternion<double>>& out, const Options& = {});
Report quat_to_mrp(const std::vector<UnitQuaternion<double>>& q, std::vector<Eigen::Vector3d>& p, const Options& = {});
Report mrp_to_quat(const std::vector<Eigen::Vector3d>& p, std::vector<UnitQuaternion<double>>& q, const Options& = {});
Report rotate(const std::vector<UnitQuaternion<double>>& q, const std::vector<Eigen::Vector3d>& v,
              std::vector<Eigen::Vector3d>& out, const Options& = {});
Report slerp(const std::vector<UnitQuaternion<double>>& q0, const std::vector<UnitQuaternion<double>>& q1, double t,
             std::vector<UnitQuaternion<double>>& out, const Options& = {});

/// The instruction set the engine runs on in this process ("avx512", "avx2", "sse2", "neon"
/// or "scalar"); the environment variable ROTKIT_SIMD caps it (for tests and benchmarks):
/// avx512|avx2|sse2|scalar on x86-64, neon|scalar on aarch64. Another value is reported once on
/// stderr and ignored.
const char* simd_level();

}  // namespace rotkit::batch
