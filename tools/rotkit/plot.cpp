// rotkit plot: the converted values of a CSV/TSV file of rotations, plotted against the row
// number or a time column, as SVG (and PNG through rsvg-convert).
//
//   rotkit plot --from FORMAT --to euler-SEQ|rotvec|quat-wxyz|... [--columns ...] [--time COLUMN]
//               [--deg] [batch's input options] IN -o OUT.svg
//
// Reading and converting is the batch reader's (csv.hpp: LineBlockReader, Header,
// resolve_columns, RowExtractor; row_convert.hpp: RowConverter, the same conversion and
// checks as `rotkit convert` and `rotkit batch`); the picture is render_plot (plot.hpp,
// plot_render.cpp).

#include "plot.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <rotkit/angles.hpp>
#include <rotkit/conversion.hpp>
#include <rotkit/euler.hpp>
#include <rotkit/representation.hpp>

#include "common.hpp"
#include "csv.hpp"
#include "output_file.hpp"
#include "row_convert.hpp"
#include "svg.hpp"

namespace rotkit::cli {
namespace {

struct PlotOptions {
  std::string from, to;
  bool deg = false;
  std::string columns, time;
  std::string delimiter = ",";
  bool no_header = false;
  std::string on_error = "fail";
  std::string gimbal_policy = "zero-first";
  bool normalize = false, project = false;
  bool quiet = false, progress = false;
  double lock_band = 10;
  std::string title;
  std::string output;
  bool png = false;
  std::string input = "-";
};

enum class OnError { fail, nan, skip };

// "ZYX_1_deg (about Z)" for the legend: batch's column name, and what the value is.
std::string legend_name(const Representation& f, int n, bool deg) {
  std::string s = f.value_name(n) + (f.is_angle(n) ? (deg ? "_deg" : "_rad") : "");
  if (f.kind() == RepresentationKind::euler) s += std::string(" (about ") + "XYZ"[f.sequence().axis(n)] + ")";
  return s;
}

void run_plot(const PlotOptions& o, const Context& ctx) {
  // Everything the command line can get wrong is checked before anything is read or written.
  const PictureOutput output{o.output, o.png};
  output.check();
  if (o.from == "all") throw usage_error("--from: 'all' is an output format only; give one input format");
  const Representation in = parse_format(o.from, "--from");
  if (o.to.find(',') != std::string::npos || o.to == "all")
    throw usage_error("--to: plot draws one format (e.g. euler-ZYX, rotvec, quat-wxyz), not '" + o.to + "'");
  const Representation out = parse_format(o.to, "--to");
  const ConversionOptions options{o.deg, o.normalize, o.project, gimbal_policy(o.gimbal_policy)};
  const RowConverter converter(in, {out}, options);
  const char delimiter = csv::parse_delimiter(o.delimiter);
  const OnError mode = o.on_error == "nan" ? OnError::nan : o.on_error == "skip" ? OnError::skip : OnError::fail;
  if (!(o.lock_band >= 0 && o.lock_band < 90))
    throw usage_error("--lock-band must be in [0, 90) degrees, got " + shortest(o.lock_band));

  const csv::InputFile input(o.input);
  csv::LineBlockReader reader(input.get(), std::size_t(1) << 20);
  csv::Header header;
  std::string first_line;
  if (!o.no_header) {
    if (!reader.read_first_line(first_line))
      throw invalid_input_error("the input is empty: expected a header line with the column names (or pass --no-header)");
    header = csv::Header::parse(first_line, delimiter);
  }
  const std::size_t k = static_cast<std::size_t>(in.value_count());
  const std::vector<std::size_t> value_cols = value_columns(in, o.columns, header, delimiter);
  std::vector<std::size_t> time_col;
  if (!o.time.empty()) {
    time_col = csv::resolve_columns({o.time}, header, "--time");
    if (time_col.size() != 1) throw usage_error("--time takes one column (a header name or a 1-based number)");
  }
  const csv::RowExtractor extractor(csv::Dialect{delimiter, header.present}, value_cols, time_col);

  PlotData d;
  const int m = out.value_count();
  d.series.resize(static_cast<std::size_t>(m));
  for (int j = 0; j < m; ++j) d.series[static_cast<std::size_t>(j)].name = legend_name(out, j, o.deg);
  const bool euler = out.has_euler_solution();
  const EulerSequence seq = out.sequence();  // rpy: ZYX (its angles reversed)
  const double band = deg_to_rad(o.lock_band);

  std::uint64_t line_base = header.present ? 1 : 0, rows = 0, bad = 0;
  std::string block;
  csv::RowTable table;
  RowOutputs outputs;
  while (reader.next(block)) {
    extractor.extract(block, table);
    std::vector<std::uint8_t> status(table.status);
    converter.convert(table.values.data(), table.rows, status.data(), outputs);
    for (std::size_t i = 0; i < table.rows; ++i) {
      ++rows;
      const std::uint64_t line = line_base + table.line[i] + 1;
      double t = static_cast<double>(rows);
      std::string why;
      if (status[i] != 0) {
        const char* name = csv::row_status_name(status[i]);
        if (name) {
          const std::size_t col = extractor.column_of(table.bad_field[i]);
          why = csv::column_label(col, header) + ": " + name;
        } else {
          why = converter.message(&table.values[i * k]).text;
        }
      } else if (!time_col.empty()) {
        const csv::RowStatus ts = csv::read_number_field(table.kept[i], t);
        if (ts != csv::RowStatus::ok || !std::isfinite(t)) {
          // A row without a time has no place on the x axis: it is left out (or stops the run).
          ++bad;
          if (mode == OnError::fail)
            throw invalid_input_error("line " + std::to_string(line) + ", --time " +
                                      csv::column_label(time_col[0], header) + ": '" + csv::escaped(table.kept[i]) +
                                      "' is not a finite number");
          continue;
        }
      }
      if (!why.empty()) {
        ++bad;
        if (mode == OnError::fail) throw invalid_input_error("line " + std::to_string(line) + ", " + why);
        if (mode == OnError::skip) continue;
      }
      d.x.push_back(t);
      const double* v = &outputs.values[0][i * static_cast<std::size_t>(m)];
      for (int j = 0; j < m; ++j)
        d.series[static_cast<std::size_t>(j)].values.push_back(why.empty() ? v[j] : std::nan(""));
      if (euler) {
        d.locked.push_back(why.empty() && outputs.lock[0][i]);
        bool near = false;
        if (why.empty()) {
          Eigen::Vector3d a(v[0], v[1], v[2]);
          if (out.kind() == RepresentationKind::rpy) a = Eigen::Vector3d(v[2], v[1], v[0]);
          if (o.deg) a = Eigen::Vector3d(deg_to_rad(a[0]), deg_to_rad(a[1]), deg_to_rad(a[2]));
          near = euler_lock_distance(seq, a) <= band;
        }
        d.near_lock.push_back(near);
      }
    }
    line_base += table.lines;
  }
  if (rows == 0) throw invalid_input_error("the input has no rows to plot");
  if (bad > 0)
    ctx.err << "rotkit: note: " << bad << " of " << rows << " rows could not be converted"
            << (time_col.empty() ? "" : " or have no time") << "; they are "
            << (mode == OnError::skip ? "left out" : "gaps in the lines (rows without a time are left out)") << "\n";

  const std::string unit = o.deg ? "deg" : "rad";
  switch (out.kind()) {
    case RepresentationKind::euler:
    case RepresentationKind::rpy:
      d.kind = PlotKind::angles;
      d.y_label = "angle (" + unit + ")";
      break;
    case RepresentationKind::quat_wxyz:
    case RepresentationKind::quat_xyzw:
      d.kind = PlotKind::quaternion;
      d.y_label = "quaternion component (unitless)";
      break;
    case RepresentationKind::rotvec:
      d.kind = PlotKind::rotvec;
      d.y_label = "rotation vector component (" + unit + ")";
      break;
    default:
      d.kind = PlotKind::other;
      d.y_label = out.kind() == RepresentationKind::matrix ? "matrix entry (unitless)"
                                                           : "axis (unitless), angle (" + unit + ")";
  }
  d.degrees = o.deg;
  d.x_label = time_col.empty() ? "row" : "time: " + (header.present ? header.names[time_col[0]] : "column " + o.time);
  d.title = o.title.empty() ? out.heading(o.deg) + " of " + (o.input == "-" ? std::string("stdin") : o.input)
                            : o.title;
  if (euler) {
    const std::string mid = seq.is_tait_bryan() ? "±90°" : "0° or 180°";
    d.near_lock_label = "middle angle within " + shortest(o.lock_band) + "° of " + mid + " (--lock-band)";
    d.locked_label = "the lock flag; --gimbal-policy " + o.gimbal_policy + " set the " +
                     out.zeroed_at_lock(options.policy) + " to 0";
  }
  output.write(render_plot(d), ctx.out);
}

const char* const plot_footer = R"(
Input: exactly as 'rotkit batch' reads it (CSV, or TSV with --delimiter tab; a header line
  unless --no-header; --columns picks the input values by name or 1-based number; --from,
  --deg, --normalize, --project, --gimbal-policy and --on-error as there). --time COLUMN
  puts that column on the x axis (by name or number; it must be numeric), else the row
  number (1, 2, ...). --on-error nan leaves gaps for refused rows, skip leaves them out.

--to: one format. euler-SEQ and rpy: angles on a fixed axis of ±180° (±π); quat-wxyz and
  quat-xyzw: components in [-1, 1]; rotvec: components with their unit; matrix, axis-angle
  also work. One line per component, named as batch names its columns.

The picture: axes with ticks and units, a legend beside the plot; for Euler and rpy
  output the rows whose middle angle is within --lock-band degrees (default 10) of the lock
  (±90° Tait-Bryan, 0°/180° proper Euler) are shaded, and rows with the lock flag (the
  policy set an angle to 0) are marked red along the top edge. An angle that wraps at ±180°
  between two rows leaves at one edge and comes back at the other instead of crossing the
  plot; a quaternion that flips to -q (canonical w >= 0) and a rotation vector that flips
  at |r| = 180° break the lines. Very long inputs are drawn from the first, lowest, highest
  and last point of each pixel column (the same picture, a small file).

Output: -o NAME.svg (default: standard output), --png also writes NAME.png, -o NAME.png
  only the PNG (rsvg-convert, Debian librsvg2-bin, or $ROTKIT_SVG_TO_PNG). Self-contained
  SVG 1.1: no scripts, no external references; in text that is not UTF-8 (a Latin-1 title,
  header or file name) U+FFFD stands where the bytes are not.

%OUTPUT_FILES%

Exit codes: 0 ok, 2 usage error, 3 invalid input (a bad row with --on-error fail, an
  empty input), 4 writing failed (or the PNG converter is missing).

Examples:
  rotkit plot --from quat-xyzw --to euler-ZYX --deg --columns qx,qy,qz,qw --time t imu.csv -o angles.svg
  rotkit plot --from quat-wxyz --to rotvec --time 1 --columns 2,3,4,5 log.csv -o rotvec.png
  rotkit plot --from euler-ZYX --to quat-wxyz --deg --delimiter tab mocap.tsv -o q.svg --png
  rotkit plot --from matrix --to rpy --project --on-error nan poses.csv > rpy.svg)";

}  // namespace

void register_plot(CLI::App& app, const Context& ctx) {
  auto opts = std::make_shared<PlotOptions>();
  CLI::App* sub = app.add_subcommand("plot", "Plot the converted values of a CSV/TSV file against row or time (SVG)");
  sub->add_option("--from", opts->from, "Input format (as in 'rotkit convert')")->required();
  sub->add_option("--to", opts->to, "The one format to plot: euler-SEQ, rpy, rotvec, quat-wxyz, ...")->required();
  sub->add_flag("--deg", opts->deg, "Angles in degrees, in and on the plot");
  sub->add_option("--columns", opts->columns,
                  "The input values: header names or 1-based numbers, comma-separated, in the format's value order")
      ->check(refuse_empty_value);
  sub->add_option("--time", opts->time, "The column for the x axis (name or 1-based number); default: row number")
      ->check(refuse_empty_value);
  sub->add_option("--delimiter", opts->delimiter, "Field delimiter: ',' (default), 'tab', ';' or '|'")
      ->capture_default_str();
  sub->add_flag("--no-header", opts->no_header, "The input has no header line");
  sub->add_option("--on-error", opts->on_error, "Bad rows: stop (fail), gaps (nan), or leave them out (skip)")
      ->check(CLI::IsMember({"fail", "nan", "skip"}))
      ->capture_default_str();
  sub->add_option("--gimbal-policy", opts->gimbal_policy, "At gimbal lock set the first (default) or the third angle to 0")
      ->check(CLI::IsMember({"zero-first", "zero-third"}))
      ->capture_default_str();
  sub->add_flag("--normalize", opts->normalize, "Quaternion or axis-angle input: divide by the norm");
  sub->add_flag("--project", opts->project, "Matrix input: use the nearest rotation");
  CLI::Option* quiet = sub->add_flag("--quiet", opts->quiet, "Accepted as in batch (plot shows no progress bar)");
  CLI::Option* progress = sub->add_flag("--progress", opts->progress, "Accepted as in batch (plot shows no progress bar)");
  quiet->excludes(progress);
  sub->add_option("--lock-band", opts->lock_band, "Shade rows whose middle angle is within this many degrees of the lock")
      ->capture_default_str();
  sub->add_option("--title", opts->title, "The title above the plot (default: the format and the file)");
  sub->add_option("-o,--output", opts->output, "Output file: NAME.svg, NAME.png, or - for stdout (default)");
  sub->add_flag("--png", opts->png, "Also write a PNG beside the SVG (needs rsvg-convert)");
  sub->add_option("input", opts->input, "Input CSV/TSV file (default: standard input, also '-')");
  std::string footer = plot_footer;
  const std::string files = "%OUTPUT_FILES%";
  footer.replace(footer.find(files), files.size(), output_file_help);
  sub->footer(footer);
  sub->callback([opts, ctx] { run_plot(*opts, ctx); });
}

}  // namespace rotkit::cli
