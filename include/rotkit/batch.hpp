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
#include "davenport.hpp"
#include "euler.hpp"
#include "quaternion.hpp"
#include "random.hpp"
#include "representation.hpp"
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

// ---- arrays of any representation (the conversion engine's table) ------------------------

/// Converts n rotations given as `in` to `out` (representation.hpp: any of the table's formats,
/// e.g. Representation::lookup("euler-ZYX")): `values` holds n × in.value_count() numbers, each
/// element's in the format's value order, and `out_values` receives n × out.value_count().
/// Each element is converted exactly as try_read_rotation and try_write_rotation
/// (conversion.hpp) convert it with `conversion` — its units (degrees in and out), repairs
/// (normalize, project) and lock policy: the same values, the same refusals with the same
/// ConversionStatus in Options::status (any reason conversion.hpp lists, e.g. norm_overflow or
/// singular for a Gibbs vector at 180°), NaN outputs for a refused element, and the gimbal-lock
/// flag of an Euler or rpy output in Options::gimbal_lock (0 for other outputs).
/// Pairs that the lane operations above compute the same way run there (quaternion → matrix,
/// rotvec, euler-SEQ; matrix → quaternion, rotvec, euler-SEQ; euler-SEQ and rotvec → matrix,
/// quaternion, rotvec, euler-SEQ; without `project`), degrees converted by the functions the
/// conversion engine uses (angles.hpp); their values are the per-element ones bit for bit on the
/// scalar tier and to the lane operations' last-bit agreement on the SIMD tiers, with the same
/// statuses on every tier (and the same lock flags, except where Euler angles or a rotation
/// vector reach an Euler output through a quaternion the lanes rounded: a rotation at the very
/// edge of the lock tolerance may be flagged on one tier only). Every other pair (rpy, axis-angle, mrp, gibbs in or
/// out, quaternion → quaternion, matrix → matrix, `project`) runs element by element through
/// the conversion engine itself. Options::threads, status and gimbal_lock are used;
/// Options::normalize and policy are not (`conversion` holds them). `out_values` must not
/// overlap `values`.
/// @throws conversion_error (its status() is_request_error) before any work when `conversion`
///   does not apply to `in` (project for a non-matrix input, normalize for an input other than
///   a quaternion or axis-angle), with conversion_message()'s text; invalid_input for a null
///   array when n > 0.
Report convert(const Representation& in, const double* values, const Representation& out, double* out_values,
               std::size_t n, const ConversionOptions& conversion, const Options& options = {});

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

// ---- element operations: the scalar API per element, on arrays ----------------------------
// These run the public scalar function named in each comment for every element (no lane
// kernel), so each output is that function's result bit for bit. The contract is the one of the
// conversions above: inputs are read as the conversions read them (quaternions checked, or
// normalized under Options::normalize; matrices: max|RᵀR − I| <= orthonormality_tolerance,
// det > 0), a refused element never throws and never stops the batch — its outputs (every output
// array given) are NaN, its status (Options::status) is its reason, and the Report counts it —
// and Options::threads splits the work (results do not depend on it). Argument errors (a null
// array with n > 0, a bad tolerance, counts that do not broadcast) throw invalid_input before
// any work. Beyond the codes listed at Status: 7 projection_failed (nearest_rotation), 10
// zero_axis (shortest_rotation: a zero vector), 14 singular (a Jacobian inverse at |τ| >= 2π,
// Euler rates at gimbal lock). Outputs must not overlap inputs unless a function says so.

/// Angular velocity from Euler angles Θ (radians, n × 3, `seq`'s written order, CONVENTIONS §2)
/// and their rates Θ̇ (rad/s, n × 3): w_B = E_B(Θ) Θ̇ in the moving frame B (what a body-mounted
/// gyro measures), as angular_velocity_from_euler_rates_body (euler_rates.hpp, CONVENTIONS §3);
/// w (rad/s, n × 3). Every sequence, defined everywhere. Statuses: 4 (NaN/Inf angle or rate),
/// 13 (the result overflows).
Report angular_velocity_from_euler_rates_body(const EulerSequence& seq, const double* angles, const double* rates,
                                              double* w, std::size_t n, const Options& = {});
/// As angular_velocity_from_euler_rates_body, in the fixed frame A: w_A = E_A(Θ) Θ̇ = R_AB w_B.
Report angular_velocity_from_euler_rates_fixed(const EulerSequence& seq, const double* angles, const double* rates,
                                               double* w, std::size_t n, const Options& = {});
/// Euler rates Θ̇ (rad/s, n × 3) from Euler angles Θ (radians) and the angular velocity w_B
/// (rad/s) in the moving frame: Θ̇ = E_B(Θ)⁻¹ w_B, as euler_rates_from_angular_velocity_body_status.
/// `tol` (radians) is the gimbal-lock tolerance: a finite angle >= 0 (else invalid_input before
/// any work, with euler_rates.hpp's message); euler_rate_lock_tolerance<double>() is the scalar
/// API's default. Statuses: 14 singular (the middle angle within tol of its lock), 13 (the
/// rates overflow), 4 (NaN/Inf input).
Report euler_rates_from_angular_velocity_body(const EulerSequence& seq, const double* angles, const double* w,
                                              double tol, double* rates, std::size_t n, const Options& = {});
/// As euler_rates_from_angular_velocity_body, for w_A in the fixed frame: Θ̇ = E_A(Θ)⁻¹ w_A.
Report euler_rates_from_angular_velocity_fixed(const EulerSequence& seq, const double* angles, const double* w,
                                               double tol, double* rates, std::size_t n, const Options& = {});

/// The nearest rotation (orthogonal polar factor, Frobenius norm) of each row-major 3×3 matrix
/// M_i (n × 9), as RotationMatrix::nearest; R (n × 9) may be M (in place). Statuses: 4 (NaN/Inf
/// entry), 7 projection_failed (rank-deficient or det M <= 0: nearest refuses it).
Report nearest_rotation(const double* M, double* R, std::size_t n, const Options& = {});
/// RotationMatrix::from_drifted(M_i, tol) of each row-major matrix (n × 9): a rotation as it
/// is, a matrix drifted by rounding (max|MᵀM − I| <= tol, det > 0) its nearest rotation; R
/// (n × 9) may be M. `tol` >= 0 (else invalid_input before any work, from_drifted's message).
/// Statuses: 4 (NaN/Inf entry), 6 reflection (det < 0), 5 not_a_rotation (anything else
/// from_drifted refuses). The message of a refused element is from_drifted's own (call it for
/// that element).
Report rotation_from_drifted(const double* M, double tol, double* R, std::size_t n, const Options& = {});

/// q of Davenport angles (radians, n × 3, one per axis) about `axes` (davenport.hpp), as
/// davenport_to_quaternion (not sign-normalized). Statuses: 4 (NaN/Inf angle).
Report davenport_to_quat(const DavenportAxes<double>& axes, const double* angles, double* q, QuatOrder order,
                         std::size_t n, const Options& = {});
/// Davenport angles (radians, n × 3, davenport_from_quaternion's canonical ranges) of q about
/// `axes`; at gimbal lock Options::policy's solution, flagged in Options::gimbal_lock and
/// counted in Report::gimbal_lock.
Report quat_to_davenport(const double* q, QuatOrder order, const DavenportAxes<double>& axes, double* angles,
                         std::size_t n, const Options& = {});

/// Both Euler solutions of q (EulerSolution, euler.hpp; CONVENTIONS §2): `angles` (n × 3,
/// canonical ranges, at gimbal lock Options::policy's) and `alternate` (n × 3, the other
/// solution of the same rotation; may be null), as euler_from_quaternion. Lock flags as quat_to_euler.
Report quat_to_euler_solutions(const double* q, QuatOrder order, const EulerSequence& seq, double* angles,
                               double* alternate, std::size_t n, const Options& = {});
/// As quat_to_euler_solutions, of row-major matrices (n × 9), as euler_from_rotation_matrix.
Report matrix_to_euler_solutions(const double* R, const EulerSequence& seq, double* angles, double* alternate,
                                 std::size_t n, const Options& = {});

/// Slerp between m >= 2 keys at n times, as scipy's Slerp: for each t, the key k with
/// key_times[k] < t <= key_times[k+1] (k = 0 for t <= key_times[0], k = m − 2 beyond the last
/// key), α = (t − key_times[k]) / (key_times[k+1] − key_times[k]) and
/// out = q_k ⊗ Exp(α r_k) (UnitQuaternion::from_rotation_vector, then operator*), where
/// key_r (m − 1 rows of 3, radians) holds r_k = Log(q_k⁻¹ q_{k+1}) (so3::minus_right(q_{k+1},
/// q_k)), computed once per set of keys by the caller. key_times (m) strictly increasing and
/// finite, m >= 2 (else invalid_input before any work); key_q (m × 4) and out (n × 4) in `order`.
/// Outside the keys' span α leaves [0, 1] (extrapolation along the end segment). Runs on the
/// lane kernels (rotvec_to_quat, multiply) in cache-sized blocks. Statuses: 4 (NaN/Inf t),
/// 13 (α r_k overflows), 8/9 (a key quaternion refused; Options::normalize applies).
Report slerp_keys(const double* key_times, const double* key_q, const double* key_r, std::size_t m, QuatOrder order,
                  const double* t, double* out, std::size_t n, const Options& = {});

/// reduce_by_groups (groups.hpp) of each quaternion p_i (n × 4): q_i = l · p_i · r with the
/// l of `left` (n_left × 4) and r of `right` (n_right × 4) giving the largest |w| (the smallest
/// rotation angle; the first (l, r) on ties); out (n × 4), left_index and right_index (n each,
/// may be null; -1 for a refused p_i) the chosen rows.
/// n_left = 0 or n_right = 0 stands for the identity. Every row of `left` and `right` must be a
/// unit quaternion (read as the conversions read them, Options::normalize applies): else
/// invalid_input before any work, naming the row (read_quaternions gives the status and the
/// front end the conversion engine's message). Statuses of p_i as the conversions'.
Report reduce_by_groups(const double* left, std::size_t n_left, const double* p, const double* right,
                        std::size_t n_right, QuatOrder order, double* out, std::int64_t* left_index,
                        std::int64_t* right_index, std::size_t n, const Options& = {});

/// Reads n quaternions (n × 4 in `order`) into `out` (n UnitQuaternion<double>), each as the
/// conversions read it (checked; normalized under Options::normalize). A refused element's
/// out[i] is the identity (a UnitQuaternion cannot hold NaN).
Report read_quaternions(const double* q, QuatOrder order, UnitQuaternion<double>* out, std::size_t n,
                        const Options& = {});

/// The shortest rotation taking the direction of from_B_i onto that of to_A_i (n × 3 each, any
/// non-zero length): q_AB (n × 4, canonical), as shortest_rotation (alignment.hpp). Statuses: 4
/// (NaN/Inf), 10 zero_axis (a zero vector: it has no direction; shortest_rotation's message
/// says which).
Report shortest_rotation(const double* from_B, const double* to_A, double* q, QuatOrder order, std::size_t n,
                         const Options& = {});

// SO(3) (so3.hpp, CONVENTIONS §5) per element: tangent vectors τ (radians, n × 3) in the frames
// so3.hpp documents; quaternions (n × 4) in `order`; Jacobians and adjoints 3×3 row-major (n × 9).
// A Jacobian output given as null is not computed. Statuses: 4 (NaN/Inf component, checked for
// every operand before the quaternions are read), 8/9 (quaternion refused), 13 (a tangent whose
// length overflows or is beyond rotation_vector_length_limit), 14 (a Jacobian inverse at
// |τ| >= 2π). Two-operand functions broadcast the element axis as numpy does: counts n_a and n_b
// equal, or one of them 1 (that element is used for every output); the output has
// n_a == 1 ? n_b : n_a elements (one with none gives none); other counts throw invalid_input
// before any work.

/// Exp(τ) as q = (cos(θ/2), sin(θ/2) τ/θ), as so3::exp_quaternion; J (optional): J_r(τ).
Report so3_exp(const double* tau, double* q, QuatOrder order, double* J, std::size_t n, const Options& = {});
/// Log(q): τ with |τ| <= π, as so3::log; J (optional): J_r(τ)⁻¹.
Report so3_log(const double* q, QuatOrder order, double* tau, double* J, std::size_t n, const Options& = {});
/// J_r(τ) (so3::right_jacobian), J_l(τ) (so3::left_jacobian), J_r(τ)⁻¹ and J_l(τ)⁻¹
/// (so3::right_jacobian_inverse, so3::left_jacobian_inverse: status 14 for |τ| >= 2π).
Report so3_right_jacobian(const double* tau, double* J, std::size_t n, const Options& = {});
Report so3_left_jacobian(const double* tau, double* J, std::size_t n, const Options& = {});
Report so3_right_jacobian_inverse(const double* tau, double* J, std::size_t n, const Options& = {});
Report so3_left_jacobian_inverse(const double* tau, double* J, std::size_t n, const Options& = {});
/// Ad_q = R(q) (so3::adjoint).
Report so3_adjoint(const double* q, QuatOrder order, double* Ad, std::size_t n, const Options& = {});
/// q ⊕ τ = q Exp(τ) (τ in q's body frame), as so3::plus_right; J_out_q = Exp(τ)ᵀ and
/// J_out_tau = J_r(τ) optional. Operands q (n_q × 4) and τ (n_tau × 3) broadcast.
Report so3_plus_right(const double* q, std::size_t n_q, const double* tau, std::size_t n_tau, QuatOrder order,
                      double* out, double* J_out_q, double* J_out_tau, const Options& = {});
/// τ ⊕ q = Exp(τ) q (τ in the fixed frame), as so3::plus_left; J_out_q = I and
/// J_out_tau = R(q)ᵀ J_r(τ) optional.
Report so3_plus_left(const double* q, std::size_t n_q, const double* tau, std::size_t n_tau, QuatOrder order,
                     double* out, double* J_out_q, double* J_out_tau, const Options& = {});
/// Y ⊖ X = Log(X⁻¹ Y) (body frame), as so3::minus_right(Y, X); J_tau_Y = J_r(τ)⁻¹ and
/// J_tau_X = −J_l(τ)⁻¹ optional. Operands Y (n_y × 4) and X (n_x × 4) broadcast.
Report so3_minus_right(const double* Y, std::size_t n_y, const double* X, std::size_t n_x, QuatOrder order,
                       double* tau, double* J_tau_Y, double* J_tau_X, const Options& = {});
/// Y ⊖ X = Log(Y X⁻¹) (fixed frame), as so3::minus_left(Y, X); Jacobians as so3::minus_left.
Report so3_minus_left(const double* Y, std::size_t n_y, const double* X, std::size_t n_x, QuatOrder order,
                      double* tau, double* J_tau_Y, double* J_tau_X, const Options& = {});

// ---- degrees scaled by the double factor (numpy's and scipy's rule) --------------------------
// numpy's deg2rad / rad2deg, and so scipy's degrees=True, multiply by a *double* factor: x · d,
// d = π/180 (or 180/π) rounded to the nearest double — fl(fl(π)/180) and fl(180/fl(π)) are those
// same doubles. One multiplication rounded once, so the result is within ½ ulp of x · d but up to
// ~1 ulp from x · π/180: e.g. 30° gives 0x1.0c152382d7365p-1, one ulp below the double nearest
// π/6. These functions give numpy's bits, for front ends that must match it (rotkit.Rotation,
// the scipy drop-in). rotkit's own conversions are deg_to_rad, deg_to_rad_linear and rad_to_deg
// (angles.hpp): a double-length π/180, so 30° gives the double nearest π/6, and deg_to_rad
// reduces rotation angles modulo 360° first. Elementwise on n values (any layout: angles,
// rotation vectors, tolerances); the output may be the input (in place). NaN and Inf propagate
// as in numpy: no element is refused (every status 0). A null array with n > 0 throws
// invalid_input before any work.

/// rad_i = deg_i · (π/180)_double (numpy's deg2rad, bit for bit).
Report deg_to_rad_by_double_factor(const double* deg, double* rad, std::size_t n, const Options& = {});
/// deg_i = rad_i · (180/π)_double (numpy's rad2deg, bit for bit).
Report rad_to_deg_by_double_factor(const double* rad, double* deg, std::size_t n, const Options& = {});

// ---- the messages of refused operands that are not rotations -----------------------------

/// The refusal of a 3-vector operand (rotate's v_i, a point, a direction): if one of v[0..2]
/// is NaN or Inf, throws non_finite_input "<what>[<index>]: vector (x, y, z) has a NaN or Inf
/// component; finite values are required", the components in shortest round-trip form; else
/// returns. For front ends that report a refused element (status 4) of such an operand; v must
/// point at 3 doubles.
void require_finite_vector(const double* v, std::size_t index, const char* what);

/// The instruction set the engine runs on in this process ("avx512", "avx2", "sse2", "neon"
/// or "scalar"); the environment variable ROTKIT_SIMD caps it (for tests and benchmarks):
/// avx512|avx2|sse2|scalar on x86-64, neon|scalar on aarch64. Another value is reported once on
/// stderr and ignored.
const char* simd_level();

}  // namespace rotkit::batch
