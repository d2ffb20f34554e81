// rotkit command-line tool — arrays of rows through the batch engine's batch::convert
// (row_convert.hpp).
#include "row_convert.hpp"

#include <algorithm>
#include <limits>
#include <utility>

#include <rotkit/batch.hpp>

#include "common.hpp"

namespace rotkit::cli {
namespace {
constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();
}  // namespace

RowConverter::RowConverter(const Representation& in, std::vector<Representation> outs,
                           const ConversionOptions& options, std::vector<bool> optional)
    : in_(in), outs_(std::move(outs)), options_(options), optional_(std::move(optional)) {
  optional_.resize(outs_.size(), false);
  ConversionDiagnostic<double> diag;
  diag.status = check_request(in_, static_cast<std::size_t>(in_.value_count()), options_);
  if (diag.status != ConversionStatus::ok) throw usage_error(conversion_message(in_, diag));
}

void RowConverter::convert(const double* in, std::size_t n, std::uint8_t* status, RowOutputs& out) const {
  constexpr auto singular = static_cast<std::uint8_t>(ConversionStatus::singular);
  out.values.resize(outs_.size());
  out.lock.resize(outs_.size());
  out.undefined.resize(outs_.size());
  std::vector<std::uint8_t> st(n);
  for (std::size_t j = 0; j < outs_.size(); ++j) {
    out.values[j].resize(n * static_cast<std::size_t>(outs_[j].value_count()));
    out.lock[j].assign(outs_[j].has_euler_solution() ? n : 0, 0);
    out.undefined[j].assign(optional_[j] ? n : 0, 0);
    batch::Options bo;
    bo.threads = 1;  // callers run blocks on threads
    bo.status = st.data();
    bo.gimbal_lock = out.lock[j].empty() ? nullptr : out.lock[j].data();
    // Rows the CSV reader refused hold NaN, which the engine refuses too; their status stays.
    batch::convert(in_, in, outs_[j], out.values[j].data(), n, options_, bo);
    for (std::size_t i = 0; i < n; ++i) {
      if (st[i] == singular && optional_[j]) {
        out.undefined[j][i] = 1;  // its values are NaN; the row and the other outputs go on
      } else if (status[i] == 0) {
        status[i] = st[i];
      }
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
  // Not reached: batch::convert refuses a row exactly when the conversion engine does.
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
