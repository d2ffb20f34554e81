// rotkit command-line tool — converting arrays of rows of one representation into several,
// for the subcommands that read tables (`rotkit batch`, `rotkit plot`).
//
// One row is what `rotkit convert` takes (the same formats, units, options, checks and
// messages), and its outputs are what `rotkit convert` prints for it: each output is one call
// of the batch engine's batch::convert (rotkit/batch.hpp), which converts every row as the
// conversion engine (rotkit/conversion.hpp: try_read_rotation / try_write_rotation) does —
// through its SIMD lane operations for the pairs they compute the same way, element by element
// otherwise — with the same statuses. A row that is refused gets a status (a ConversionStatus
// value) and NaN outputs; message() gives the conversion engine's message for it, the same text
// `rotkit convert` prints. Values computed on the lanes agree with `rotkit convert`'s to the
// last bit on the scalar tier and to a few ulp on the SIMD tiers (both meet the accuracy
// targets, docs/accuracy.md). What is left here is marshalling: one status per row (the CSV
// reader's, else the first output's refusal), and the optional outputs' undefined flags.
//
// A subcommand that reads a table of rotations (as `rotkit batch` does, batch.cpp):
//
//   csv::InputFile input(path);                          // "-" = standard input
//   csv::LineBlockReader reader(input.get(), 1 << 20);
//   std::string first;
//   csv::Header header;
//   if (has_header && reader.read_first_line(first)) header = csv::Header::parse(first, delimiter);
//   csv::RowExtractor rows({delimiter, header.present}, value_columns(in, columns_flag, header, delimiter),
//                          csv::resolve_columns(split_commas(time_flag), header, "--time"));
//   RowConverter conv(in, outs, options);
//   std::string block;  csv::RowTable t;  RowOutputs out;
//   while (reader.next(block)) {
//     rows.extract(block, t);                      // t.values, t.kept (raw fields), t.status, t.line
//     std::vector<std::uint8_t> status(t.status);
//     conv.convert(t.values.data(), t.rows, status.data(), out);  // out.values[j], out.lock[j]
//   }
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <rotkit/conversion.hpp>
#include <rotkit/representation.hpp>

#include "csv.hpp"

namespace rotkit::cli {

/// The outputs of a block of rows, one array per output format.
struct RowOutputs {
  std::vector<std::vector<double>> values;       ///< per output: n × value_count()
  std::vector<std::vector<std::uint8_t>> lock;   ///< per output: n gimbal-lock flags (Euler and rpy; else empty)
  /// per optional output: n flags, 1 where the row's rotation has no value in it (its values
  /// NaN, the row's status and other outputs unaffected); empty for the other outputs.
  std::vector<std::vector<std::uint8_t>> undefined;
};

/// Why a row was refused, in words (message()).
struct RowMessage {
  std::string text;     ///< the conversion engine's message (conversion_message)
  int value_index = -1; ///< the input value it is about (0-based), or -1 for the whole row
};

class RowConverter {
 public:
  /// `optional` (empty, or one flag per output): the outputs that are wanted where they exist
  /// (those that --to asks for only through 'all'): a rotation that has no value in one
  /// (ConversionStatus::singular: gibbs at 180°) leaves it undefined in that row instead of
  /// refusing the row. The others are required: such a rotation refuses the row (singular).
  /// @throws cli_error exit_usage if the options do not apply to `in` (check_request).
  RowConverter(const Representation& in, std::vector<Representation> outs, const ConversionOptions& options,
               std::vector<bool> optional = {});

  /// Converts n rows: `in` holds n × in.value_count() values, in the file's units. `status`
  /// (n entries) is read and written: a row with a non-zero status on entry is not converted
  /// (outputs NaN, status kept); every other row gets 0 or the ConversionStatus of its refusal
  /// (outputs NaN), and, where an optional output has no value, out.undefined set.
  /// Not thread-hostile: one converter may run on several blocks at once.
  void convert(const double* in, std::size_t n, std::uint8_t* status, RowOutputs& out) const;

  /// The message for a row that convert() refused (values as given to convert).
  RowMessage message(const double* values) const;
  /// Why output j has no value for a row that convert() left undefined there ("as gibbs: the
  /// rotation angle is π − 0 rad ...", the conversion engine's message).
  std::string undefined_message(const double* values, std::size_t j) const;
  /// Is output j optional (see the constructor)?
  bool optional(std::size_t j) const { return optional_[j]; }

  const Representation& input() const { return in_; }
  const std::vector<Representation>& outputs() const { return outs_; }
  const ConversionOptions& options() const { return options_; }

 private:
  Representation in_;
  std::vector<Representation> outs_;
  ConversionOptions options_;
  std::vector<bool> optional_;  // per output
};

/// The input value columns of `in` (0-based): `columns` as --columns gives them (names or
/// 1-based numbers, comma-separated, in the format's value order), or, when empty, the first
/// value_count() columns. @throws cli_error exit_usage for a wrong count, an unknown name, a
/// header with too few columns (with a hint for tab-separated text read as CSV).
std::vector<std::size_t> value_columns(const Representation& in, const std::string& columns, const csv::Header& header,
                                       char delimiter);

}  // namespace rotkit::cli
