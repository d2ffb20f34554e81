// rotkit batch: a CSV / TSV file of rotations converted row by row, streamed.
//
//   rotkit batch --from FORMAT --to FORMAT[,FORMAT...] [--deg] [--columns C,...] [--keep C,...]
//                [--delimiter ,|tab] [--no-header] [--on-error fail|nan|skip]
//                [--gimbal-policy zero-first|zero-third] [--normalize] [--project]
//                [--quiet|--progress] [-o OUT] [IN]
//
// The pieces: csv.hpp reads blocks of whole lines and parses their fields (exactly:
// read_number in common.hpp); row_convert.hpp converts a block's rows (the batch engine where
// it has the conversion, the conversion engine of `rotkit convert` otherwise: same checks, same
// messages); this file runs the pipeline and writes. Blocks of ~1 MiB are parsed, converted
// and formatted on worker threads (--threads, default every hardware thread) while the main
// thread reads the next blocks and writes the finished ones in order, so memory stays bounded
// by (threads + 2) blocks whatever the length of the input.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <deque>
#include <future>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <rotkit/conversion.hpp>
#include <rotkit/representation.hpp>

#include "common.hpp"
#include "csv.hpp"
#include "output_file.hpp"
#include "row_convert.hpp"

namespace rotkit::cli {
namespace {

enum class OnError { fail, nan, skip };

struct BatchOptions {
  std::string from, to;
  bool deg = false;
  std::string columns, keep;
  std::string delimiter = ",";
  bool no_header = false;
  std::string on_error = "fail";
  std::string gimbal_policy = "zero-first";
  bool normalize = false, project = false;
  bool inverse = false, angles_by_axis = false;
  bool quiet = false, progress = false;
  std::string output = "-";
  std::string input = "-";
  unsigned threads = 0;
  std::size_t block_bytes = std::size_t(1) << 20;
};

// ---- output column names -------------------------------------------------------------------

/// The output columns of each format: its value names (representation.hpp) with the unit of
/// angles appended, then "gimbal_lock" for Euler and rpy; a name that would appear twice (in
/// the outputs or among the kept columns) is prefixed by its format name and a dot.
std::vector<std::vector<std::string>> output_column_names(const std::vector<Representation>& outs, bool degrees,
                                                          const std::vector<std::string>& kept_names) {
  std::vector<std::vector<std::string>> names;
  for (const Representation& f : outs) {
    std::vector<std::string> v;
    for (int n = 0; n < f.value_count(); ++n)
      v.push_back(f.value_name(n) + (f.is_angle(n) ? (degrees ? "_deg" : "_rad") : ""));
    if (f.has_euler_solution()) v.push_back("gimbal_lock");
    names.push_back(std::move(v));
  }
  std::vector<std::string> all = kept_names;
  for (const auto& v : names) all.insert(all.end(), v.begin(), v.end());
  for (std::size_t j = 0; j < outs.size(); ++j)
    for (std::string& s : names[j])
      if (std::count(all.begin(), all.end(), s) > 1) s = outs[j].name() + "." + s;
  return names;
}

// ---- the progress bar ------------------------------------------------------------------------

/// One line on the error stream, redrawn at most 5 times a second: rows, rows/s and, when
/// the input's size is known, the percentage, a bar and the time left.
class Progress {
 public:
  Progress(bool enabled, std::ostream& err, std::uint64_t total_bytes)
      : on_(enabled), err_(err), total_(total_bytes), start_(clock::now()), last_(start_) {}
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress() { end(); }
  void update(std::uint64_t rows, std::uint64_t bytes) {
    rows_ = rows;
    bytes_ = bytes;
    if (!on_) return;
    const auto now = clock::now();
    if (now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    draw(now);
  }
  /// The final state and the line end (once; also on errors, before the message).
  void end() {
    if (!on_ || ended_) return;
    ended_ = true;
    draw(clock::now());
    err_ << "\n" << std::flush;
  }

 private:
  using clock = std::chrono::steady_clock;
  void draw(clock::time_point now) {
    const double s = std::chrono::duration<double>(now - start_).count();
    char buf[200];
    const double rate = s > 0 ? static_cast<double>(rows_) / s : 0;
    const char* unit = rate >= 1e6 ? "M" : rate >= 1e3 ? "k" : "";
    const double scaled = rate >= 1e6 ? rate / 1e6 : rate >= 1e3 ? rate / 1e3 : rate;
    int n = std::snprintf(buf, sizeof buf, "rotkit batch: %llu row%s, %.1f%s rows/s",
                          static_cast<unsigned long long>(rows_), rows_ == 1 ? "" : "s", scaled, unit);
    std::string line(buf, static_cast<std::size_t>(std::max(n, 0)));
    if (total_ > 0) {
      const double f = std::min(1.0, static_cast<double>(bytes_) / static_cast<double>(total_));
      const int width = 20, full = static_cast<int>(f * width);
      line += " [" + std::string(static_cast<std::size_t>(full), '#') +
              std::string(static_cast<std::size_t>(width - full), '.') + "]";
      n = std::snprintf(buf, sizeof buf, " %3.0f%%", 100 * f);
      line.append(buf, static_cast<std::size_t>(std::max(n, 0)));
      if (f > 0 && f < 1) {
        n = std::snprintf(buf, sizeof buf, ", %.0f s left", s * (1 - f) / f);
        line.append(buf, static_cast<std::size_t>(std::max(n, 0)));
      }
    }
    const std::size_t shown = line.size();
    if (line.size() < width_) line += std::string(width_ - line.size(), ' ');  // clears a longer previous line
    width_ = shown;
    err_ << "\r" << line << std::flush;
  }
  bool on_, ended_ = false;
  std::ostream& err_;
  std::uint64_t total_, rows_ = 0, bytes_ = 0;
  clock::time_point start_, last_;
  std::size_t width_ = 0;
};

/// Is the error stream a terminal? (Only when it is the process's stderr.)
bool stderr_is_terminal(const Context& ctx) { return &ctx.err == &std::cerr && ::isatty(STDERR_FILENO) == 1; }

// ---- one block -------------------------------------------------------------------------------

struct Block {
  std::string data;  // whole lines
  csv::RowTable table;
  RowOutputs outputs;
  std::string text;                   // the output rows
  std::size_t first_bad = SIZE_MAX;   // --on-error fail: the first refused row (text ends before it)
  std::vector<std::size_t> bad_rows;  // --on-error nan / skip: the refused rows
  std::string first_message;          // the first refused row's reason (without the line number)
  // Per output: the rows written without a value in it (an optional output, undefined at the
  // row's rotation), the first few of them and why the first has none.
  std::vector<std::uint64_t> undefined_count;
  std::vector<std::vector<std::size_t>> undefined_rows;
  std::vector<std::string> undefined_message;
};

/// How many line numbers a note lists.
constexpr std::size_t lines_listed = 10;

struct Job {
  const BatchOptions& options;
  OnError mode;
  char delimiter;
  const csv::Header& header;
  const csv::RowExtractor& extractor;
  const RowConverter& converter;

  /// "column 3 (qz): 'abc' is not a number ..." for row i of a block.
  std::string describe(const Block& b, std::size_t i) const {
    const csv::RowTable& t = b.table;
    const std::uint8_t code = t.status[i];
    if (csv::row_status_name(code)) {
      const std::size_t col = extractor.column_of(t.bad_field[i]);
      const std::string label = csv::column_label(col, header);
      const std::vector<std::string_view> f = csv::split_all(t.text[i], delimiter);
      if (code == static_cast<std::uint8_t>(csv::RowStatus::missing_column))
        return label + ": missing; the row has " + std::to_string(f.size()) + " column" +
               (f.size() == 1 ? "" : "s") + (delimiter == '\t' ? " (tab-separated)" : "") +
               (f.size() == 1 && delimiter != '\t' && t.text[i].find('\t') != std::string_view::npos
                    ? "; for tab-separated input pass --delimiter tab"
                    : "");
      const std::string field = csv::escaped(f[col]);
      if (code == static_cast<std::uint8_t>(csv::RowStatus::too_large))
        return label + ": '" + field + "' is too large: it exceeds the largest double (1.7976931348623157e308)";
      return label + ": '" + field + "' is not a number (expected a decimal such as 0.5, -2 or 1e-3)";
    }
    const std::size_t k = extractor.value_columns().size();
    const RowMessage m = converter.message(&t.values[i * k]);
    if (m.value_index >= 0)
      return csv::column_label(extractor.value_columns()[static_cast<std::size_t>(m.value_index)], header) + ": " +
             m.text;
    std::string cols = "columns ", names;
    for (std::size_t j = 0; j < k; ++j) {
      const std::size_t c = extractor.value_columns()[j];
      cols += (j ? ", " : "") + std::to_string(c + 1);
      if (header.present && c < header.names.size()) names += (j ? ", " : "") + csv::escaped(header.names[c]);
    }
    return cols + (names.empty() ? "" : " (" + names + ")") + ": " + m.text;
  }

  void process(Block& b) const {
    extractor.extract(b.data, b.table);
    const csv::RowTable& t = b.table;
    const std::size_t n = t.rows;
    std::vector<std::uint8_t> status(t.status);
    converter.convert(t.values.data(), n, status.data(), b.outputs);
    b.text.clear();
    b.text.reserve(b.data.size() + b.data.size() / 2 + 64);
    b.first_bad = SIZE_MAX;
    b.bad_rows.clear();
    b.first_message.clear();
    const std::size_t nk = extractor.kept_columns().size();
    const auto& outs = converter.outputs();
    b.undefined_count.assign(outs.size(), 0);
    b.undefined_rows.resize(outs.size());
    b.undefined_message.resize(outs.size());
    for (std::size_t j = 0; j < outs.size(); ++j) b.undefined_rows[j].clear(), b.undefined_message[j].clear();
    const std::size_t k = extractor.value_columns().size();
    std::string& o = b.text;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint8_t s = status[i];
      if (s != 0) {
        if (b.first_message.empty()) {
          b.table.status[i] = s;  // describe() reads the final status
          b.first_message = describe(b, i);
        }
        if (mode == OnError::fail) {
          b.first_bad = i;
          break;
        }
        b.bad_rows.push_back(i);
        if (mode == OnError::skip) continue;
      }
      for (std::size_t j = 0; j < nk; ++j) {
        o += t.kept[i * nk + j];
        o += delimiter;
      }
      std::string undefined;  // "gibbs": the outputs without a value in this row, '+' between them
      for (std::size_t j = 0; j < outs.size(); ++j) {
        const std::size_t c = static_cast<std::size_t>(outs[j].value_count());
        const double* v = &b.outputs.values[j][i * c];
        const bool none = !b.outputs.undefined[j].empty() && b.outputs.undefined[j][i];
        for (std::size_t m = 0; m < c; ++m) {
          csv::append_number(o, v[m]);  // NaN where the row or the output has no value
          o += delimiter;
        }
        if (!b.outputs.lock[j].empty()) {
          o += s != 0 || none ? "nan" : b.outputs.lock[j][i] ? "1" : "0";
          o += delimiter;
        }
        if (none) {
          undefined += (undefined.empty() ? "" : "+") + outs[j].name();
          if (b.undefined_count[j]++ == 0) b.undefined_message[j] = converter.undefined_message(&t.values[i * k], j);
          if (b.undefined_rows[j].size() < lines_listed) b.undefined_rows[j].push_back(i);
        }
      }
      if (mode == OnError::nan) {
        const char* name = csv::row_status_name(s);
        if (s == 0 && !undefined.empty()) {
          o += std::string(to_string(ConversionStatus::singular)) + ":" + undefined;  // e.g. singular:gibbs
        } else {
          o += name ? name : to_string(static_cast<ConversionStatus>(s));
        }
        o += '\n';
      } else {
        o.back() = '\n';
      }
    }
  }
};

// ---- the subcommand --------------------------------------------------------------------------

void run_batch(const BatchOptions& o, const Context& ctx) {
  // Everything the command line can get wrong is checked before the output is created.
  if (o.from == "all") throw usage_error("--from: 'all' is an output format only; give one input format");
  const Representation in = parse_format(o.from, "--from");
  const std::vector<Representation> outs = parse_outputs(o.to);
  ConversionOptions options{o.deg, o.normalize, o.project, gimbal_policy(o.gimbal_policy)};
  options.inverse = o.inverse;
  options.angles_by_axis = o.angles_by_axis;
  // As in 'rotkit convert': a format that 'all' brings in is written where the rotation has a
  // value in it (gibbs: not at 180°); one named in --to is required of every row.
  std::vector<bool> optional;
  for (const Representation& f : outs) optional.push_back(!named_explicitly(o.to, f));
  const RowConverter converter(in, outs, options, optional);  // usage error if --normalize / --project do not apply
  const char delimiter = csv::parse_delimiter(o.delimiter);
  const OnError mode = o.on_error == "nan" ? OnError::nan : o.on_error == "skip" ? OnError::skip : OnError::fail;
  if (o.block_bytes < 1) throw usage_error("--block-bytes must be at least 1");

  const csv::InputFile input(o.input);
  csv::LineBlockReader reader(input.get(), o.block_bytes);
  csv::Header header;
  std::string first_line;
  if (!o.no_header) {
    if (!reader.read_first_line(first_line))
      throw invalid_input_error("the input is empty: expected a header line with the column names (or pass --no-header)");
    header = csv::Header::parse(first_line, delimiter);
  }
  const std::vector<std::size_t> value_cols = value_columns(in, o.columns, header, delimiter);
  std::vector<std::size_t> kept_cols;
  if (!o.keep.empty()) kept_cols = csv::resolve_columns(split_commas(o.keep), header, "--keep");

  std::vector<std::string> kept_names;
  for (const std::size_t c : kept_cols) kept_names.push_back(header.present ? header.names[c] : std::string());
  const auto out_names = output_column_names(outs, o.deg, kept_names);

  const csv::Dialect dialect{delimiter, header.present};
  const csv::RowExtractor extractor(dialect, value_cols, kept_cols);
  const Job job{o, mode, delimiter, header, extractor, converter};

  OutputFile sink(o.output, ctx.out);  // after every usage check: a usage error writes nothing
  if (header.present) {
    std::string h;
    for (const std::size_t c : kept_cols) h += header.raw[c] + delimiter;
    for (const auto& v : out_names)
      for (const std::string& s : v) h += s + delimiter;
    if (mode == OnError::nan) {
      h += "status\n";
    } else {
      h.back() = '\n';
    }
    sink.write(h);
  }

  const bool show = o.quiet ? false : o.progress ? true : stderr_is_terminal(ctx);
  Progress progress(show, ctx.err, input.size());

  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const unsigned threads = std::min(o.threads == 0 ? hw : o.threads, 64u);  // blocks in memory: threads + 2
  std::uint64_t line_base = header.present ? 1 : 0;  // lines before the current block
  std::uint64_t rows_in = 0, bad = 0, bytes_done = first_line.size() + (header.present ? 1 : 0);
  std::vector<std::uint64_t> bad_lines;  // the first few
  std::string first_bad_message;
  std::uint64_t first_bad_line = 0;
  std::vector<std::uint64_t> undefined_count(outs.size(), 0);  // per output: rows without its value
  std::vector<std::vector<std::uint64_t>> undefined_lines(outs.size());  // the first few
  std::vector<std::string> undefined_message(outs.size());

  std::vector<std::unique_ptr<Block>> free_blocks;
  // Declared after everything the tasks use: destroyed (each waiting for its task) first.
  std::deque<std::pair<std::unique_ptr<Block>, std::future<void>>> in_flight;

  const auto finish_front = [&] {
    std::unique_ptr<Block> b = std::move(in_flight.front().first);
    std::future<void> f = std::move(in_flight.front().second);
    in_flight.pop_front();
    if (f.valid()) f.get();  // rethrows a worker's exception
    const csv::RowTable& t = b->table;
    if (b->first_bad != SIZE_MAX) {
      sink.write(b->text);  // the rows before it (standard output; a file is removed)
      progress.end();
      throw invalid_input_error("line " + std::to_string(line_base + t.line[b->first_bad] + 1) + ", " +
                                b->first_message);
    }
    for (const std::size_t i : b->bad_rows) {
      if (bad == 0) {
        first_bad_message = b->first_message;
        first_bad_line = line_base + t.line[i] + 1;
      }
      if (bad_lines.size() < lines_listed) bad_lines.push_back(line_base + t.line[i] + 1);
      ++bad;
    }
    for (std::size_t j = 0; j < outs.size(); ++j) {
      if (b->undefined_count[j] == 0) continue;
      if (undefined_count[j] == 0) undefined_message[j] = b->undefined_message[j];
      undefined_count[j] += b->undefined_count[j];
      for (const std::size_t i : b->undefined_rows[j])
        if (undefined_lines[j].size() < lines_listed) undefined_lines[j].push_back(line_base + t.line[i] + 1);
    }
    sink.write(b->text);
    rows_in += t.rows;
    line_base += t.lines;
    bytes_done += b->data.size();
    progress.update(rows_in, bytes_done);
    free_blocks.push_back(std::move(b));
  };

  while (true) {
    std::unique_ptr<Block> b;
    if (free_blocks.empty()) {
      b = std::make_unique<Block>();
    } else {
      b = std::move(free_blocks.back());
      free_blocks.pop_back();
    }
    if (!reader.next(b->data)) break;
    if (threads <= 1) {
      job.process(*b);
      in_flight.emplace_back(std::move(b), std::future<void>());
    } else {
      Block* p = b.get();
      std::future<void> f = std::async(std::launch::async, [&job, p] { job.process(*p); });
      in_flight.emplace_back(std::move(b), std::move(f));
    }
    while (!in_flight.empty() && (threads <= 1 || in_flight.size() > threads)) finish_front();
  }
  while (!in_flight.empty()) finish_front();
  sink.commit();
  progress.end();

  const auto line_list = [](const std::vector<std::uint64_t>& shown, std::uint64_t count) {
    std::string s = count == 1 ? "line " : "lines ";
    for (std::size_t i = 0; i < shown.size(); ++i) s += (i ? ", " : "") + std::to_string(shown[i]);
    return s + (count > shown.size() ? ", ..." : "");
  };
  for (std::size_t j = 0; j < outs.size(); ++j) {
    if (undefined_count[j] == 0) continue;
    const std::string name = outs[j].name();
    ctx.err << "rotkit: note: " << name << " has no value for " << undefined_count[j] << " of " << rows_in
            << " rows (" << line_list(undefined_lines[j], undefined_count[j]) << "): its columns are nan there"
            << (mode == OnError::nan ? ", status " + std::string(to_string(ConversionStatus::singular)) + ":" + name : "")
            << "; the rest of each row is written (naming " << name << " in --to would refuse such rows); the first, line "
            << undefined_lines[j][0] << ", " << undefined_message[j] << "\n";
  }
  if (bad > 0) {
    std::string lines;
    for (std::size_t i = 0; i < bad_lines.size(); ++i) lines += (i ? ", " : "") + std::to_string(bad_lines[i]);
    if (bad > bad_lines.size()) lines += ", ...";
    const std::string what = std::to_string(bad) + " of " + std::to_string(rows_in) + " rows";
    if (mode == OnError::skip) {
      ctx.err << "rotkit: note: skipped " << what << " that could not be converted (line" << (bad == 1 ? " " : "s ")
              << lines << "); the first, line " << first_bad_line << ", " << first_bad_message << "\n";
    } else {
      ctx.err << "rotkit: note: " << what << " could not be converted: NaN values and their reason in the status "
              << "column (line" << (bad == 1 ? " " : "s ") << lines << "); the first, line " << first_bad_line << ", "
              << first_bad_message << "\n";
    }
  }
}

const char* const batch_footer = R"(Input: CSV (or TSV with --delimiter tab) from IN, or standard input for '-' or no IN. The first
  line names the columns unless --no-header. Empty lines are skipped; every other line is a row
  and gives exactly one output row, in order (--on-error skip drops refused ones). Fields may
  be quoted ("a,b"); numbers are read exactly (correctly rounded), with spaces around them allowed.
  --columns picks the input values by header name or 1-based number, in the format's value
  order (default: the first columns); --keep passes columns through byte for byte, before
  the outputs, in the order given. A row without a selected column is missing_column; a
  number no line can reach (lines are at most 256 MiB, so at most 268435457 fields) is a
  usage error. A UTF-8 byte order mark at the start of the input is skipped, with or
  without a header. Messages show a field's control bytes and bytes that are not UTF-8 as
  \xNN, and invisible characters (U+FEFF, zero-width, bidirectional) as \u{XXXX}.

Formats (--from takes one; --to a comma-separated list, or all) exactly as in 'rotkit convert'
  (its --help has the details):
%FORMATS%.
  Angles are radians, or degrees with --deg for every angle in and out.

%READING%

Output: the kept columns, then each --to format's columns, named by the format's value
  names with the unit of angles appended:
    matrix      r11 r12 r13 r21 r22 r23 r31 r32 r33
    quat-wxyz   qw qx qy qz          quat-xyzw  qx qy qz qw   (canonical: w >= 0)
    rotvec      rx_rad ry_rad rz_rad (rx_deg ... with --deg)
    axis-angle  ax ay az angle_rad
    euler-SEQ   SEQ_1_rad SEQ_2_rad SEQ_3_rad gimbal_lock   (e.g. ZYX_1_deg ZYX_2_deg ZYX_3_deg)
    rpy         roll_rad pitch_rad yaw_rad gimbal_lock
  gimbal_lock is 1 where the Euler angles are at gimbal lock (--gimbal-policy says which angle
  was set to 0), else 0. A name that would appear twice (e.g. gimbal_lock for two Euler
  formats) is prefixed by its format: euler-ZYX.gimbal_lock, rpy.gimbal_lock. With
  --on-error nan a last column 'status' says ok or why the row was refused (non_finite,
  not_a_rotation, reflection, zero_quaternion, non_unit_quaternion, missing_column,
  not_a_number, ...). Numbers are written in shortest round-trip form: read back, they give
  the same doubles. Without a header in (--no-header) there is none out either.
  --to all, as in 'rotkit convert': a format with no value at a row's rotation (gibbs at
  180°, where it is infinite) gets nan in its columns only; the row and every other format
  are written, in every --on-error mode, a note on stderr counts such rows, and with
  --on-error nan the status is singular:gibbs (the row is otherwise ok). A format named in
  --to, alone or in a list (--to gibbs, --to rotvec,gibbs, --to all,gibbs), is required:
  such a row is refused (status singular) as --on-error says.

Bad rows (too few columns, a field that is not a number, NaN or Inf, a zero or non-unit
  quaternion without --normalize, a matrix that is not a rotation without --project):
  --on-error fail  (default) stop with exit code 3 and a message with the line number, the
                   column and the reason; with -o a file OUT is left as it was, or not
                   created (see Output files below)
  --on-error nan   write the row with NaN values and its status; a note on stderr counts them
  --on-error skip  leave the row out; a note on stderr says how many and the first line numbers

%OUTPUT_FILES%

Progress: a progress bar on stderr (rows, rows/s; percent and time left when the input is a
  file) when stderr is a terminal; --quiet never shows it, --progress always does.

Exit codes: 0 ok, 2 usage error (nothing written), 3 invalid input (a bad row with
  --on-error fail, an empty input), 4 reading or writing failed.

Examples:
  rotkit batch --from quat-xyzw --to euler-ZYX --deg --columns qx,qy,qz,qw --keep t imu.csv -o angles.csv
  rotkit batch --from euler-ZYX --to quat-wxyz,matrix --deg --delimiter tab < mocap.tsv > q.tsv
  rotkit batch --from matrix --to rotvec --project --on-error nan --columns 2,3,4,5,6,7,8,9,10 --keep 1 poses.csv
  rotkit batch --from quat-wxyz --to rpy --normalize --on-error skip --no-header raw.csv
  rotkit batch --from quat-xyzw --to euler-zyx --gimbal-policy zero-third log.csv -o - | head
  rotkit batch --from euler-YXZ --deg --angles-by-axis --to quat-xyzw --columns rx,ry,rz --keep t game.csv)";

std::string footer() {
  // The format names from the library's table (a format added there is listed here too).
  std::string names = "   ";
  for (const RepresentationFamily& f : representation_families()) {
    names += std::string(f.name) + ", ";
    if (f.kind == RepresentationKind::quat_xyzw)
      for (const RepresentationFamily& j : jpl_representations()) names += std::string(j.name) + ", ";
  }
  names.erase(names.size() - 2);
  names += "\n    (euler-SEQ for each of the 24 sequences, e.g. euler-ZYX, euler-zxz)";
  std::string s = batch_footer;
  const std::string marker = "%FORMATS%";
  s.replace(s.find(marker), marker.size(), names);
  const std::string reading = "%READING%";
  s.replace(s.find(reading), reading.size(), reading_help);
  const std::string files = "%OUTPUT_FILES%";
  s.replace(s.find(files), files.size(), output_file_help);
  return s;
}

}  // namespace

void register_batch(CLI::App& app, const Context& ctx) {
  auto opts = std::make_shared<BatchOptions>();
  CLI::App* sub = app.add_subcommand("batch", "Convert a CSV/TSV file of rotations, row by row (streamed)");
  sub->add_option("--from", opts->from, "Input format (as in 'rotkit convert')")->required();
  sub->add_option("--to", opts->to, "Output formats, comma-separated (e.g. euler-ZYX,quat-wxyz), or 'all'")->required();
  sub->add_flag("--deg", opts->deg, "Angles in degrees, in and out (Euler, rpy, axis-angle angle, rotvec length)");
  sub->add_option("--columns", opts->columns,
                  "The input values: header names or 1-based numbers, comma-separated, in the format's value "
                  "order (default: the first columns)")
      ->check(refuse_empty_value);
  sub->add_option("--keep", opts->keep, "Columns passed through unchanged, before the outputs (names or numbers)")
      ->check(refuse_empty_value);
  sub->add_option("--delimiter", opts->delimiter, "Field delimiter: ',' (default), 'tab', ';' or '|'")
      ->capture_default_str();
  sub->add_flag("--no-header", opts->no_header, "The input has no header line (and the output gets none)");
  sub->add_option("--on-error", opts->on_error, "Bad rows: stop (fail), write NaN and a status (nan), or drop them (skip)")
      ->check(CLI::IsMember({"fail", "nan", "skip"}))
      ->capture_default_str();
  sub->add_option("--gimbal-policy", opts->gimbal_policy, "At gimbal lock set the first (default) or the third Euler angle to 0")
      ->check(CLI::IsMember({"zero-first", "zero-third"}))
      ->capture_default_str();
  sub->add_flag("--normalize", opts->normalize,
                "Quaternion or axis-angle input: divide by the norm instead of refusing a non-unit one");
  sub->add_flag("--project", opts->project, "Matrix input: use the nearest rotation instead of refusing a non-orthonormal matrix");
  sub->add_flag("--inverse", opts->inverse,
                "The input values describe the inverse rotation R_BA (passive, transposed, world-in-body); read R_AB");
  sub->add_flag("--angles-by-axis", opts->angles_by_axis,
                "Tait-Bryan euler-SEQ input: the angles are given about x, y, z (three.js, Blender, Unity), "
                "not in the order SEQ is written");
  CLI::Option* quiet = sub->add_flag("--quiet", opts->quiet, "Never show the progress bar");
  CLI::Option* progress = sub->add_flag("--progress", opts->progress, "Always show the progress bar (on stderr)");
  quiet->excludes(progress);
  sub->add_option("-o,--output", opts->output, "Output file (default: standard output, also '-')");
  sub->add_option("--threads", opts->threads, "Worker threads (0 = every hardware thread)")->capture_default_str();
  sub->add_option("--block-bytes", opts->block_bytes, "Bytes of input per block (tests)")->group("");
  sub->add_option("input", opts->input, "Input CSV/TSV file (default: standard input, also '-')");
  sub->footer(footer());
  sub->callback([opts, ctx] { run_batch(*opts, ctx); });
}

}  // namespace rotkit::cli
