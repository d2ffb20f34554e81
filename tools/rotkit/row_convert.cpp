// rotkit command-line tool — arrays of rows through the batch engine or the conversion
// engine (row_convert.hpp).
#include "row_convert.hpp"

#include <cmath>
#include <limits>
#include <utility>

#include <rotkit/angles.hpp>
#include <rotkit/batch.hpp>

#include "common.hpp"

namespace rotkit::cli {
namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

bool is_batch_input(RepresentationKind k) {
  return k == RepresentationKind::quat_wxyz || k == RepresentationKind::quat_xyzw || k == RepresentationKind::matrix ||
         k == RepresentationKind::euler || k == RepresentationKind::rotvec;
}

bool is_quat(RepresentationKind k) { return k == RepresentationKind::quat_wxyz || k == RepresentationKind::quat_xyzw; }

batch::QuatOrder order_of(RepresentationKind k) {
  return k == RepresentationKind::quat_wxyz ? batch::QuatOrder::wxyz : batch::QuatOrder::xyzw;
}

// Does the batch engine compute `out` from `in` the way the conversion engine does? (The
// conversion engine writes the input matrix itself for matrix -> matrix and normalizes a
// given quaternion for quaternion -> quaternion: those stay element by element.)
bool batch_has(RepresentationKind in, RepresentationKind out) {
  switch (out) {
    case RepresentationKind::matrix: return in != RepresentationKind::matrix;
    case RepresentationKind::quat_wxyz:
    case RepresentationKind::quat_xyzw: return !is_quat(in);
    case RepresentationKind::rotvec:
    case RepresentationKind::euler: return true;
    default: return false;
  }
}

void merge(std::uint8_t* status, const std::vector<std::uint8_t>& s, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (status[i] == 0) status[i] = s[i];
}

}  // namespace

RowConverter::RowConverter(const Representation& in, std::vector<Representation> outs,
                           const ConversionOptions& options, std::vector<bool> optional)
    : in_(in), outs_(std::move(outs)), options_(options), optional_(std::move(optional)) {
  optional_.resize(outs_.size(), false);
  ConversionDiagnostic<double> diag;
  diag.status = check_request(in_, static_cast<std::size_t>(in_.value_count()), options_);
  if (diag.status != ConversionStatus::ok) throw usage_error(conversion_message(in_, diag));
  batch_input_ = !options_.project && is_batch_input(in_.kind());
  for (const Representation& r : outs_) {
    const bool b = batch_input_ && batch_has(in_.kind(), r.kind());
    routes_.push_back(b ? Route::batch : Route::element);
    any_element_ = any_element_ || !b;
  }
}

void RowConverter::convert(const double* in, std::size_t n, std::uint8_t* status, RowOutputs& out) const {
  const std::size_t k = static_cast<std::size_t>(in_.value_count());
  out.values.resize(outs_.size());
  out.lock.resize(outs_.size());
  out.undefined.resize(outs_.size());
  for (std::size_t j = 0; j < outs_.size(); ++j) {
    out.values[j].assign(n * static_cast<std::size_t>(outs_[j].value_count()), nan_value);
    if (outs_[j].has_euler_solution()) {
      out.lock[j].assign(n, 0);
    } else {
      out.lock[j].clear();
    }
    if (optional_[j]) {
      out.undefined[j].assign(n, 0);
    } else {
      out.undefined[j].clear();
    }
  }
  const RepresentationKind ik = in_.kind();
  const bool deg = options_.degrees;

  bool any_batch = false;
  for (const Route r : routes_) any_batch = any_batch || r == Route::batch;
  if (any_batch) {
    std::vector<std::uint8_t> st(n, 0);
    batch::Options bo;
    bo.threads = 1;  // callers run blocks on threads
    bo.normalize = options_.normalize && is_quat(ik);
    bo.policy = options_.policy;
    bo.status = st.data();

    // Rows already refused (unreadable fields) hold NaN, which the engine refuses too.
    // Angles in radians for the engine, by the conversion engine's own functions.
    const double* src = in;
    std::vector<double> rad;
    if (deg && ik == RepresentationKind::euler) {
      rad.resize(n * k);
      for (std::size_t i = 0; i < n * k; ++i) rad[i] = deg_to_rad(in[i]);
      src = rad.data();
    } else if (deg && ik == RepresentationKind::rotvec) {
      rad.assign(n * k, nan_value);
      for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d v(in[3 * i], in[3 * i + 1], in[3 * i + 2]);
        if (!v.allFinite()) continue;  // refused as non_finite by the engine
        try {
          const Eigen::Vector3d r = rotation_vector_deg_to_rad(v);
          for (int c = 0; c < 3; ++c) rad[3 * i + static_cast<std::size_t>(c)] = r[c];
        } catch (const invalid_input&) {
          if (status[i] == 0) status[i] = static_cast<std::uint8_t>(ConversionStatus::overflow);
        }
      }
      src = rad.data();
    }

    // The quaternion the outputs come from (as the conversion engine's q_AB): the input
    // itself, or that of the Euler angles / rotation vector.
    const double* q = nullptr;
    batch::QuatOrder qo = batch::QuatOrder::wxyz;
    std::vector<double> q_own;
    bool need_q = false;
    for (std::size_t j = 0; j < outs_.size(); ++j)
      need_q = need_q || (routes_[j] == Route::batch && outs_[j].kind() != RepresentationKind::matrix);
    if (is_quat(ik)) {
      q = in;
      qo = order_of(ik);
    } else if (need_q && (ik == RepresentationKind::euler || ik == RepresentationKind::rotvec)) {
      q_own.resize(4 * n);
      if (ik == RepresentationKind::euler) {
        batch::euler_to_quat(in_.sequence(), src, q_own.data(), batch::QuatOrder::wxyz, n, bo);
      } else {
        batch::rotvec_to_quat(src, q_own.data(), batch::QuatOrder::wxyz, n, bo);
      }
      merge(status, st, n);
      q = q_own.data();
    }

    for (std::size_t j = 0; j < outs_.size(); ++j) {
      if (routes_[j] != Route::batch) continue;
      const Representation& f = outs_[j];
      double* v = out.values[j].data();
      bo.gimbal_lock = f.has_euler_solution() ? out.lock[j].data() : nullptr;
      std::fill(st.begin(), st.end(), std::uint8_t(0));
      switch (f.kind()) {
        case RepresentationKind::matrix:
          if (is_quat(ik)) {
            batch::quat_to_matrix(q, qo, v, n, bo);
          } else if (ik == RepresentationKind::euler) {
            batch::euler_to_matrix(in_.sequence(), src, v, n, bo);
          } else {
            batch::rotvec_to_matrix(src, v, n, bo);
          }
          break;
        case RepresentationKind::quat_wxyz:
        case RepresentationKind::quat_xyzw:
          if (ik == RepresentationKind::matrix) {
            batch::matrix_to_quat(in, v, order_of(f.kind()), n, bo);
          } else {
            // The quaternion of Euler angles or a rotation vector, written canonical as
            // UnitQuaternion::canonical() writes it (w >= 0).
            const bool wxyz = f.kind() == RepresentationKind::quat_wxyz;
            for (std::size_t i = 0; i < n; ++i) {
              if (status[i] != 0) continue;
              const Eigen::Vector4d c = detail::quat_canonical(
                  Eigen::Vector4d(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]));
              for (int m = 0; m < 4; ++m) v[4 * i + static_cast<std::size_t>(m)] = c[wxyz ? m : (m + 1) % 4];
            }
          }
          break;
        case RepresentationKind::rotvec:
          if (ik == RepresentationKind::matrix) {
            batch::matrix_to_rotvec(in, v, n, bo);
          } else {
            batch::quat_to_rotvec(q, qo, v, n, bo);
          }
          if (deg)
            for (std::size_t i = 0; i < n; ++i) {
              const Eigen::Vector3d r(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
              if (!r.allFinite()) continue;
              const Eigen::Vector3d d = rotation_vector_rad_to_deg(r);
              for (int c = 0; c < 3; ++c) v[3 * i + static_cast<std::size_t>(c)] = d[c];
            }
          break;
        case RepresentationKind::euler:
          if (ik == RepresentationKind::matrix) {
            batch::matrix_to_euler(in, f.sequence(), v, n, bo);
          } else {
            batch::quat_to_euler(q, qo, f.sequence(), v, n, bo);
          }
          if (deg)
            for (std::size_t i = 0; i < 3 * n; ++i) v[i] = rad_to_deg(v[i]);
          break;
        default: break;  // not routed to the engine
      }
      if (optional_[j])
        for (std::size_t i = 0; i < n; ++i)
          if (st[i] == static_cast<std::uint8_t>(ConversionStatus::singular)) out.undefined[j][i] = 1, st[i] = 0;
      merge(status, st, n);
    }
  }

  if (any_element_) {
    ConvertedRotation<double> rot;
    ConversionReport<double> report;
    RepresentationValues<double> res;
    for (std::size_t i = 0; i < n; ++i) {
      if (status[i] != 0) continue;
      ConversionStatus s = try_read_rotation(in_, in + i * k, k, options_, rot, report);
      for (std::size_t j = 0; s == ConversionStatus::ok && j < outs_.size(); ++j) {
        if (routes_[j] != Route::element) continue;
        s = try_write_rotation(outs_[j], rot, options_, res);
        if (s == ConversionStatus::singular && optional_[j]) {
          out.undefined[j][i] = 1;  // its values stay NaN; the row and the other outputs go on
          s = ConversionStatus::ok;
          continue;
        }
        if (s != ConversionStatus::ok) break;
        const std::size_t c = static_cast<std::size_t>(res.count);
        std::copy(res.values.begin(), res.values.begin() + static_cast<std::ptrdiff_t>(c), out.values[j].begin() + static_cast<std::ptrdiff_t>(i * c));
        if (!out.lock[j].empty()) out.lock[j][i] = res.gimbal_lock ? 1 : 0;
      }
      status[i] = static_cast<std::uint8_t>(s);
    }
  }

  // A refused row has NaN outputs everywhere (not only in the output that refused it).
  for (std::size_t i = 0; i < n; ++i) {
    if (status[i] == 0) continue;
    for (std::size_t j = 0; j < outs_.size(); ++j) {
      const std::size_t c = static_cast<std::size_t>(outs_[j].value_count());
      std::fill(out.values[j].begin() + static_cast<std::ptrdiff_t>(i * c),
                out.values[j].begin() + static_cast<std::ptrdiff_t>((i + 1) * c), nan_value);
      if (!out.lock[j].empty()) out.lock[j][i] = 0;
      if (!out.undefined[j].empty()) out.undefined[j][i] = 0;
    }
  }
}

std::vector<std::size_t> value_columns(const Representation& in, const std::string& columns, const csv::Header& header,
                                       char delimiter) {
  const std::size_t k = static_cast<std::size_t>(in.value_count());
  if (!columns.empty()) {
    std::vector<std::size_t> cols = csv::resolve_columns(split_commas(columns), header, "--columns");
    if (cols.size() != k)
      throw usage_error("--columns names " + std::to_string(cols.size()) + " columns, but --from " + in.name() +
                        " needs " + std::to_string(k) + " (" + in.layout() + ")");
    return cols;
  }
  if (header.present && header.names.size() < k) {
    const bool tabs = header.names.size() == 1 && delimiter != '\t' && header.raw[0].find('\t') != std::string::npos;
    throw usage_error("--from " + in.name() + " needs " + std::to_string(k) + " columns (" + in.layout() +
                      "), but the header has " + std::to_string(header.names.size()) +
                      (tabs ? "; for tab-separated input pass --delimiter tab" : "; pick them with --columns"));
  }
  std::vector<std::size_t> cols;
  for (std::size_t j = 0; j < k; ++j) cols.push_back(j);
  return cols;
}

RowMessage RowConverter::message(const double* values) const {
  const std::size_t k = static_cast<std::size_t>(in_.value_count());
  ConvertedRotation<double> rot;
  ConversionReport<double> report;
  ConversionDiagnostic<double> diag;
  if (try_read_rotation(in_, values, k, options_, rot, report, &diag) != ConversionStatus::ok)
    return {conversion_message(in_, diag), diag.status == ConversionStatus::non_finite ? diag.value_index : -1};
  RepresentationValues<double> res;
  for (std::size_t j = 0; j < outs_.size(); ++j) {
    const Representation& f = outs_[j];
    const ConversionStatus s = try_write_rotation(f, rot, options_, res, &diag);
    if (s != ConversionStatus::ok && !(s == ConversionStatus::singular && optional_[j]))
      return {"as " + f.name() + ": " + conversion_message(f, diag), -1};
  }
  // Only the batch engine refused the row: its rotation vector in degrees is too long to
  // reduce (as rotation_vector_deg_to_rad refuses it) or a result overflowed.
  return {"the values cannot be converted: the result overflows the largest double", -1};
}

std::string RowConverter::undefined_message(const double* values, std::size_t j) const {
  ConvertedRotation<double> rot;
  ConversionReport<double> report;
  ConversionDiagnostic<double> diag;
  RepresentationValues<double> res;
  const Representation& f = outs_[j];
  if (try_read_rotation(in_, values, static_cast<std::size_t>(in_.value_count()), options_, rot, report) !=
          ConversionStatus::ok ||
      try_write_rotation(f, rot, options_, res, &diag) == ConversionStatus::ok)
    return "as " + f.name() + ": the rotation has no value in it";  // not reached for a row convert() left undefined
  return "as " + f.name() + ": " + conversion_message(f, diag);
}

}  // namespace rotkit::cli
