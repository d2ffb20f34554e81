// rotkit internals: the kernels — the one place where rotation math is computed (not part
// of the API). docs/architecture.md maps the layers and which formula lives in which file.
//
// Layering: public types (rotation_matrix.hpp, quaternion.hpp, euler.hpp, ...) validate their
// input (detail/checks.hpp), call a kernel, and turn the kernel's status into an exception
// with its message. Kernels are pure functions over plain scalars and fixed-size Eigen
// vectors and matrices (types.hpp), templated on the value type; they throw nothing, build no
// strings and allocate nothing. Where a kernel can fail it returns a status (PolarStatus,
// RateStatus) or a value the caller checks (SlerpResult::tangent).
//
//   types.hpp ........... Vec3, Vec4, Mat3
//   precision.hpp ....... compute<T> / compute_plain<T>: THE precision mechanism (below)
//   norm.hpp ............ overflow-safe norms and normalization (one scaling rule)
//   angle.hpp ........... reduction of an angle to (−π, π], quarter-turn complements, an
//                         atan2 to ~2^-60 rad (atan2_compensated, for the Euler extractions)
//   axis.hpp ............ rotation about a coordinate axis (matrix and quaternion)
//   quaternion.hpp ...... Hamilton product, canonical sign, rotate, angle, exp/log, q <-> R
//   random.hpp .......... Shoemake's uniform numbers -> uniform q
//   rodrigues.hpp ....... modified Rodrigues parameters <-> q
//   rotation_vector.hpp . exp/log of SO(3): rotation vector and axis-angle <-> q and R
//   euler.hpp ........... Euler angles: to R and q, extraction from R and q, lock ending
//   euler_rates.hpp ..... E(Θ), Ė, E⁻¹ with status
//   polar.hpp ........... nearest rotation (orthogonal polar factor) with status
//   slerp.hpp ........... spherical linear interpolation
//   so3.hpp ............. the Jacobians of SO(3): J_r, J_l and their inverses
//
// Precision mechanism (one, at the kernel boundary). A kernel is written once on its working
// scalar and does no widening or rounding itself. Public functions call it through
//
//   detail::compute<T>(kernel, args...)        widen args to work_t<T> (exact casts), run,
//                                              narrow the result to T by its kind;
//   detail::compute_plain<T>(kernel, args...)  run in T itself (no widening).
//
// The kind of result decides the narrowing (precision.hpp: narrow<T> overloads): a plain
// cast for scalars, vectors and matrices; CanonicalQuat rounds then fixes the sign in T;
// RotationVector goes through round_rotvec (length kept <= π); EulerResult keeps the outer
// angles in (−π, π] after rounding; PolarResult and SlerpResult round their members. Inputs
// that must be prepared for the working type say so by their kind too (UnitQuatIn: cast and
// renormalized in the wider type). work_t<T> is double for float and T itself otherwise
// (double, long double, jets): the double path uses no wider type, its accuracy comes from
// error-free transformations in the kernels (lane.hpp), and for double compute<T> is a plain
// call. The same kernels run on SIMD lanes in the batch engine (src/batch/).
#pragma once

#include "angle.hpp"
#include "axis.hpp"
#include "euler.hpp"
#include "euler_rates.hpp"
#include "kinematics.hpp"
#include "norm.hpp"
#include "polar.hpp"
#include "precision.hpp"
#include "quaternion.hpp"
#include "random.hpp"
#include "rodrigues.hpp"
#include "rotation_vector.hpp"
#include "slerp.hpp"
#include "so3.hpp"
#include "types.hpp"
