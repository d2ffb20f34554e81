// rotkit command-line tool — reading and writing CSV / TSV tables of numbers, for every
// subcommand that takes a file of rotations (`rotkit batch`, `rotkit plot`).
//
// The format read (and written):
//   - a record is a line; lines end in "\n" or "\r\n" (the output always uses "\n"); a last
//     line without a line end is a record too. Empty lines are not records: they are skipped
//     (and counted, so that line numbers are those of the file, starting at 1).
//   - fields are separated by one delimiter character (',' by default; tab for TSV). A field
//     that starts with '"' is quoted: it ends at the next '"' not doubled (RFC 4180), so it
//     may hold the delimiter and "" for a quote, but not a line end.
//   - an optional first line of column names (the header); a UTF-8 byte order mark at the
//     start of the input is dropped, with or without a header.
//   - a line is at most max_line_bytes (256 MiB) long, so it has at most max_fields fields;
//     a column number beyond that is refused when it is given (resolve_columns), and the
//     memory a row takes is bounded by its selected columns, whatever their numbers.
//   - a number field is a decimal as read_number (common.hpp) reads it, exactly rounded,
//     optionally quoted and with spaces or tabs around it; "nan" and "inf" read as NaN / Inf
//     (a rotation front end refuses them as such).
// Columns are picked by header name or by 1-based index (resolve_columns). Fields that are
// passed through are copied as raw bytes (quotes included), so they come out byte-identical.
// Numbers are written in shortest round-trip form (std::to_chars), so that reading them back
// gives the same doubles.
//
// Streaming: LineBlockReader hands out blocks of whole lines of about a fixed size, so that a
// file of any length is read in bounded memory, and blocks can be parsed on several threads
// (RowExtractor is const and holds no state of a block).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace rotkit::cli::csv {

/// How a file is laid out: the delimiter and whether the first line names the columns.
struct Dialect {
  char delimiter = ',';
  bool header = true;
};

/// The --delimiter value: "," (default), ";", "|", "tab" (or a tab character itself).
/// @throws cli_error exit_usage for anything else.
char parse_delimiter(const std::string& text);

/// What is wrong with a row as a CSV record (before any rotation is looked at). The values
/// follow ConversionStatus's (0 ok, 1..13), so that one byte per row holds either kind.
enum class RowStatus : std::uint8_t {
  ok = 0,
  missing_column = 100,  ///< the row has fewer fields than a selected column's index
  not_a_number = 101,    ///< a value field is empty or not a decimal number
  too_large = 102,       ///< a value field is a number beyond the largest double (e.g. 1e999)
};
/// The status identifier ("missing_column", "not_a_number", "too_large"), or nullptr for a
/// code that is not a RowStatus.
const char* row_status_name(std::uint8_t code);

/// The longest line read (without its line end): a longer one is refused as not CSV.
inline constexpr std::size_t max_line_bytes = std::size_t(256) << 20;
/// The most fields a line can have (every byte a delimiter): the largest column number accepted.
inline constexpr std::size_t max_fields = max_line_bytes + 1;

/// `text` (a field, a header name, a file name, an argument) as it is quoted in messages:
/// printable ASCII and well-formed UTF-8 as they are; control bytes, DEL and bytes that are not
/// UTF-8 as \xNN; invisible or direction-changing characters (C1 controls, zero-width
/// spaces and joiners, bidirectional marks and overrides, the byte order mark U+FEFF) as
/// \u{XXXX}; a backslash as \\. So a NUL or a line end cannot cut or garble a message, and
/// nothing in it is invisible. Text longer than `max_bytes` is shown by its first bytes (whole
/// characters) and "... (N bytes)".
std::string escaped(std::string_view text, std::size_t max_bytes = 80);

/// Splits `line` (no line end) into at most `capacity` raw fields (quote-aware, see the file
/// comment); the rest of the line is not looked at. @return the number of fields stored
/// (1 for an empty line: one empty field).
std::size_t split_fields(std::string_view line, char delimiter, std::string_view* fields, std::size_t capacity);
/// Every field of `line`.
std::vector<std::string_view> split_all(std::string_view line, char delimiter);
/// A raw field's text: quotes removed and "" read as " (header names).
std::string unquote(std::string_view raw);

/// Reads a number field (see the file comment). @return ok, not_a_number or too_large.
RowStatus read_number_field(std::string_view raw, double& value);

/// The first line of a file: the column names, raw (as in the file) and unquoted.
struct Header {
  bool present = false;
  std::vector<std::string> raw;    ///< the fields as written (quotes kept)
  std::vector<std::string> names;  ///< unquoted, spaces around them removed
  static Header parse(std::string_view line, char delimiter);
};

/// Resolves column selections such as "qx,qy,qz,qw" or "2,3,4,5" (split at commas) to 0-based
/// column indices: a token is a header name (exact match) or else a 1-based index.
/// `flag` names the option in messages.
/// @throws cli_error exit_usage for an empty token, a name not in the header (or any name
///   without a header), a name that is in the header twice (give its index), index 0, an
///   index beyond the header's columns, or (without a header) beyond max_fields: no line can
///   have that column. A smaller index that a row lacks is that row's missing_column.
std::vector<std::size_t> resolve_columns(const std::vector<std::string>& tokens, const Header& header,
                                         const std::string& flag);
/// "column 3 (qy)" with a header, "column 3" without.
std::string column_label(std::size_t index, const Header& header);

/// An input file opened for reading: a path, or "-" for standard input.
class InputFile {
 public:
  /// @throws cli_error exit_usage if `path` is a directory or cannot be opened.
  explicit InputFile(const std::string& path);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  std::FILE* get() const { return file_; }
  /// The size in bytes when the input is a regular file (also as standard input), else 0.
  std::uint64_t size() const { return size_; }

 private:
  std::FILE* file_ = nullptr;
  bool owned_ = false;
  std::uint64_t size_ = 0;
};

/// Reads a stream as blocks of whole lines.
class LineBlockReader {
 public:
  /// `in` stays owned by the caller. `block_bytes`: the size a block grows to (it is longer
  /// by the rest of its last line).
  LineBlockReader(std::FILE* in, std::size_t block_bytes) : in_(in), block_bytes_(block_bytes) {}

  /// The first line, without its line end (for the header). @return false if the input is
  /// empty. Call before next().
  /// @throws cli_error exit_io for a read error, exit_invalid for a line longer than max_line_bytes.
  bool read_first_line(std::string& line);
  /// The next block of whole lines, each ending in '\n' (a last line without one is given
  /// one). @return false at the end of the input (block empty).
  /// @throws cli_error exit_io for a read error, exit_invalid for a line longer than max_line_bytes.
  /// Either call drops a UTF-8 byte order mark (EF BB BF) at the start of the input.
  /// Blocks are handed out as read; the caller counts their lines.
  bool next(std::string& block);
  /// Bytes consumed from the stream so far.
  std::uint64_t bytes_read() const { return bytes_; }

 private:
  std::size_t fill(std::string& buf, std::size_t want);
  void drop_bom(std::string& buf);
  std::FILE* in_;
  std::size_t block_bytes_;
  std::string carry_;  // bytes read after the last complete line
  bool eof_ = false;
  bool at_start_ = true;  // nothing handed out yet: a byte order mark may lead the input
  std::uint64_t bytes_ = 0;
};

/// The rows of one block, parsed: the selected values as doubles and the passed-through
/// fields as raw bytes (views into the block, which must outlive this).
struct RowTable {
  std::size_t rows = 0;
  std::size_t lines = 0;               ///< lines of the block, empty ones included
  std::vector<std::uint32_t> line;     ///< per row: its line within the block (0-based)
  std::vector<double> values;          ///< rows × value columns (NaN where unreadable)
  std::vector<std::uint8_t> status;    ///< per row: RowStatus (0 = ok)
  std::vector<std::int32_t> bad_field; ///< per row with status: which selected column (value j, or values + kept k)
  std::vector<std::string_view> kept;  ///< rows × kept columns (empty where missing)
  std::vector<std::string_view> text;  ///< per row: the line (without its line end)
};

/// Parses blocks into RowTables: the value columns as numbers, the kept columns as raw fields.
class RowExtractor {
 public:
  RowExtractor(const Dialect& d, std::vector<std::size_t> value_columns, std::vector<std::size_t> kept_columns);
  void extract(std::string_view block, RowTable& table) const;
  const std::vector<std::size_t>& value_columns() const { return values_; }
  const std::vector<std::size_t>& kept_columns() const { return kept_; }
  /// The file column of selected column j (values first, then kept), 0-based.
  std::size_t column_of(std::int32_t j) const {
    return static_cast<std::size_t>(j) < values_.size() ? values_[static_cast<std::size_t>(j)]
                                                        : kept_[static_cast<std::size_t>(j) - values_.size()];
  }

 private:
  Dialect dialect_;
  std::vector<std::size_t> values_, kept_;
  // The selected columns once each, ascending, and where each selection is among them: a line
  // is split up to its last selected column only and keeps those fields only, so a row costs
  // memory for its selections, not for the number of the largest one.
  std::vector<std::size_t> wanted_;
  std::vector<std::size_t> slot_;  // values, then kept: the index into wanted_
};

/// Appends `x` in shortest round-trip form (std::to_chars; -0 as 0, NaN as nan).
void append_number(std::string& out, double x);

}  // namespace rotkit::cli::csv
