// rotkit batch engine: batch::convert — arrays of any representation of the conversion
// engine's table (rotkit/batch.hpp), each element as try_read_rotation / try_write_rotation
// convert it.
//
// Two routes, chosen once per call from the pair of formats and the options:
// - lanes: the pairs the lane operations (batch.cpp) compute exactly as the conversion engine
//   does, run block by block (`block` elements, scratch on the stack): degrees to radians for
//   Euler and rotation vector inputs (angles.hpp, as try_read_rotation), the quaternion of
//   Euler angles or of a rotation vector where the output is computed from it (as
//   ConvertedRotation::q_AB), the output's lane operation, radians to degrees (as
//   try_write_rotation), and one pass of the element runner that gives each element the first
//   reason one of these steps refused it for;
// - elements: every other pair, element by element through try_read_rotation and
//   try_write_rotation themselves.
// Both run through engine::run_elements (statuses, NaN outputs of refused elements, counts) and
// engine::split_over_threads.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "engine.hpp"
#include "rotkit/angles.hpp"
#include "rotkit/batch.hpp"
#include "rotkit/conversion.hpp"
#include "elements.hpp"
#include "threads.hpp"

namespace rotkit::batch {
namespace {

using engine::Counts;
using engine::ElementOutput;

/// Elements per block of the lane route: its scratch (a quaternion and three angles per
/// element, three status arrays) stays on the stack and in the first-level cache.
constexpr std::size_t block = 256;

bool is_quat(RepresentationKind k) { return k == RepresentationKind::quat_wxyz || k == RepresentationKind::quat_xyzw; }

QuatOrder order_of(RepresentationKind k) {
  return k == RepresentationKind::quat_wxyz ? QuatOrder::wxyz : QuatOrder::xyzw;
}

/// Does a lane operation (or two: the quaternion of the input, then the output's) compute `out`
/// from `in` the way try_read_rotation / try_write_rotation do? Not for matrix -> matrix and
/// quaternion -> quaternion (the conversion engine writes the input itself, renormalized where
/// it is off by more than rounding) nor with `project` (RotationMatrix::nearest), nor with the
/// input modifiers `inverse` and `angles_by_axis` nor a JPL format in or out (CONVENTIONS §5b):
/// those are the conversion engine's own readings (a JPL format has a quaternion kind).
bool on_lanes(const Representation& in, const Representation& out, const ConversionOptions& c) {
  const RepresentationKind i = in.kind(), o = out.kind();
  const bool lane_input = is_quat(i) || i == RepresentationKind::matrix || i == RepresentationKind::euler ||
                          i == RepresentationKind::rotvec;
  if (!lane_input || c.project || c.inverse || c.angles_by_axis || in.is_jpl() || out.is_jpl()) return false;
  switch (o) {
    case RepresentationKind::matrix: return i != RepresentationKind::matrix;
    case RepresentationKind::quat_wxyz:
    case RepresentationKind::quat_xyzw: return !is_quat(i);
    case RepresentationKind::rotvec:
    case RepresentationKind::euler: return true;
    default: return false;
  }
}

/// The largest |component| below which the norm of a quaternion cannot overflow (‖q‖ <= 2 max|q_k|).
constexpr double norm_safe = 0x1p1022;

/// One call's formats, options and arrays.
struct Call {
  const Representation& in;
  const Representation& out;
  const ConversionOptions& c;
  const double* values;
  double* out_values;
  std::size_t wi, wo;  // values per element in and out
};

/// Elements [b, b + m) of the lane route (m <= block); `o` is the caller's Options.
Report lane_block(const Call& k, std::size_t b, std::size_t m, const Options& o) {
  const RepresentationKind ik = k.in.kind(), ok = k.out.kind();
  const double* in = k.values + b * k.wi;
  double* out = k.out_values + b * k.wo;
  // Status of each step (0 = ok): reading the degrees, the quaternion of the input, the output.
  std::array<std::uint8_t, block> s_deg{}, s_q{}, s_out{}, lock{};
  Options step;
  step.threads = 1;  // the call's threads run whole blocks
  step.normalize = k.c.normalize && is_quat(ik);
  step.policy = k.c.policy;

  // Radians, as try_read_rotation reads degrees: Euler angles one by one (deg_to_rad), a
  // rotation vector by its length (try_rotation_vector_deg_to_rad, false for one too long to
  // reduce: overflow). Non-finite values stay as they are: the next step refuses them.
  const double* src = in;
  std::array<double, 3 * block> rad;
  if (k.c.degrees && (ik == RepresentationKind::euler || ik == RepresentationKind::rotvec)) {
    for (std::size_t i = 0; i < m; ++i) {
      const Eigen::Vector3d v(in[3 * i], in[3 * i + 1], in[3 * i + 2]);
      Eigen::Vector3d r = v;
      if (ik == RepresentationKind::euler) {
        r = Eigen::Vector3d(deg_to_rad(v[0]), deg_to_rad(v[1]), deg_to_rad(v[2]));
      } else if (v.allFinite() && !try_rotation_vector_deg_to_rad(v, r)) {
        s_deg[i] = static_cast<std::uint8_t>(ConversionStatus::overflow);
      }
      for (int c = 0; c < 3; ++c) rad[3 * i + static_cast<std::size_t>(c)] = r[c];
    }
    src = rad.data();
  }

  // The quaternion the output comes from (ConvertedRotation::q_AB): the input itself, or that of
  // the Euler angles / rotation vector (in the output's order when it is the output).
  const double* q = in;
  QuatOrder qo = is_quat(ik) ? order_of(ik) : QuatOrder::wxyz;
  std::array<double, 4 * block> q_own;
  const bool own_q = (ik == RepresentationKind::euler || ik == RepresentationKind::rotvec) &&
                     ok != RepresentationKind::matrix;
  if (own_q) {
    // A quaternion output is the canonical sign of this one: written straight into place.
    qo = is_quat(ok) ? order_of(ok) : QuatOrder::wxyz;
    double* const dst = is_quat(ok) ? out : q_own.data();
    step.status = s_q.data();
    if (ik == RepresentationKind::euler) {
      euler_to_quat(k.in.sequence(), src, dst, qo, m, step);
    } else {
      rotvec_to_quat(src, dst, qo, m, step);
    }
    q = dst;
  }

  step.status = s_out.data();
  step.gimbal_lock = lock.data();
  switch (ok) {
    case RepresentationKind::matrix:
      if (is_quat(ik)) {
        quat_to_matrix(q, qo, out, m, step);
      } else if (ik == RepresentationKind::euler) {
        euler_to_matrix(k.in.sequence(), src, out, m, step);
      } else {
        rotvec_to_matrix(src, out, m, step);
      }
      break;
    case RepresentationKind::quat_wxyz:
    case RepresentationKind::quat_xyzw:
      if (ik == RepresentationKind::matrix) {
        matrix_to_quat(in, out, order_of(ok), m, step);
      } else {
        // try_write_rotation writes the quaternion of Euler angles or of a rotation vector
        // canonical (UnitQuaternion::canonical: w >= 0), in place.
        canonical_quat(q, qo, out, m, step);
      }
      break;
    case RepresentationKind::rotvec:
      if (ik == RepresentationKind::matrix) {
        matrix_to_rotvec(in, out, m, step);
      } else {
        quat_to_rotvec(q, qo, out, m, step);
      }
      break;
    case RepresentationKind::euler:
      if (ik == RepresentationKind::matrix) {
        matrix_to_euler(in, k.out.sequence(), out, m, step);
      } else {
        quat_to_euler(q, qo, k.out.sequence(), out, m, step);
      }
      break;
    default: break;  // not on the lanes (on_lanes)
  }

  // Each element's first refusal; degrees out as try_write_rotation writes them; the quaternion
  // inputs whose norm may overflow read by the conversion engine itself (with `normalize` it
  // refuses them as norm_overflow, where the lanes divide by the norm regardless).
  const bool deg_out = k.c.degrees && (ok == RepresentationKind::euler || ok == RepresentationKind::rotvec);
  const bool check_norm = k.c.normalize && is_quat(ik);
  Options last = o;
  last.threads = 1;
  last.status = o.status ? o.status + b : nullptr;
  last.gimbal_lock = o.gimbal_lock ? o.gimbal_lock + b : nullptr;
  const auto body = [&](std::size_t i, bool& locked) {
    const std::uint8_t first = s_deg[i] ? s_deg[i] : s_q[i] ? s_q[i] : s_out[i];
    if (first) return static_cast<ConversionStatus>(first);
    if (check_norm) {
      const double* p = in + 4 * i;
      if (std::max({std::fabs(p[0]), std::fabs(p[1]), std::fabs(p[2]), std::fabs(p[3])}) >= norm_safe) {
        ConvertedRotation<double> rot;
        ConversionReport<double> report;
        const ConversionStatus s = try_read_rotation(k.in, p, 4, k.c, rot, report);
        if (s != ConversionStatus::ok) return s;
      }
    }
    double* v = out + k.wo * i;
    if (deg_out && ok == RepresentationKind::euler) {
      for (int c = 0; c < 3; ++c) v[c] = rad_to_deg(v[c]);
    } else if (deg_out) {
      const Eigen::Vector3d d = rotation_vector_rad_to_deg(Eigen::Vector3d(v[0], v[1], v[2]));
      for (int c = 0; c < 3; ++c) v[c] = d[c];
    }
    locked = lock[i] != 0;
    return ConversionStatus::ok;
  };
  return engine::run_elements(m, last, {ElementOutput{out, k.wo}}, body);
}

}  // namespace

Report convert(const Representation& in, const double* values, const Representation& out, double* out_values,
               std::size_t n, const ConversionOptions& conversion, const Options& options) {
  ConversionDiagnostic<double> diag;
  diag.status = check_request(in, static_cast<std::size_t>(in.value_count()), conversion);
  if (diag.status != ConversionStatus::ok)
    throw conversion_error("batch::convert", conversion_message(in, diag), diag.status);
  engine::require_arrays("convert", n, {values, out_values});
  const Call k{in,         out,       conversion, values, out_values, static_cast<std::size_t>(in.value_count()),
               static_cast<std::size_t>(out.value_count())};

  if (!on_lanes(in, out, conversion)) {
    const auto body = [&k](std::size_t i, bool& lock) {
      ConvertedRotation<double> rot;
      ConversionReport<double> report;
      ConversionStatus s = try_read_rotation(k.in, k.values + i * k.wi, k.wi, k.c, rot, report);
      if (s != ConversionStatus::ok) return s;
      RepresentationValues<double> res;
      s = try_write_rotation(k.out, rot, k.c, res);
      if (s != ConversionStatus::ok) return s;
      std::copy(res.values.begin(), res.values.begin() + static_cast<std::ptrdiff_t>(k.wo), k.out_values + i * k.wo);
      lock = res.gimbal_lock;
      return ConversionStatus::ok;
    };
    return engine::run_elements(n, options, {ElementOutput{out_values, k.wo}}, body);
  }

  const auto range = [&](std::size_t begin, std::size_t end, Counts& counts) {
    for (std::size_t b = begin; b < end; b += block) {
      const Report r = lane_block(k, b, std::min(block, end - b), options);
      counts.add({r.invalid, r.gimbal_lock, r.first_invalid == SIZE_MAX ? SIZE_MAX : b + r.first_invalid});
    }
  };
  return engine::split_over_threads(n, options.threads, range);
}

}  // namespace rotkit::batch
