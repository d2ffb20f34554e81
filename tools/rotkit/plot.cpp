// rotkit plot: the converted values of a CSV/TSV file of rotations, plotted against the row
// number or a time column, as SVG (and PNG through rsvg-convert).
//
//   rotkit plot --from FORMAT --to euler-SEQ|rotvec|quat-wxyz|... [--columns ...] [--time COLUMN]
//               [--deg] [batch's input options] IN -o OUT.svg
//
// Reading and converting is the batch reader's (csv.hpp: LineBlockReader, Header,
// resolve_columns, RowExtractor; row_convert.hpp: RowConverter, the same conversion and
// checks as `rotkit convert` and `rotkit batch`); the picture is render_plot (plot.hpp).
#include "plot.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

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

constexpr double pi = 3.14159265358979323846;
const std::array<const char*, 9> palette = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                            "#8c564b", "#e377c2", "#17becf", "#7f7f7f"};

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", std::max(0, decimals), v);
  std::string s = buf;
  if (s.find_first_not_of("-0.") == std::string::npos) s = "0";
  return s;
}

struct Tick {
  double value;
  std::string label;
};

// Ticks at 1, 2 or 5 × 10^k covering [lo, hi], about `target` of them.
std::vector<Tick> nice_ticks(double lo, double hi, int target) {
  std::vector<Tick> out;
  if (!(hi > lo)) return out;
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const double step = (norm < 1.5 ? 1 : norm < 3 ? 2 : norm < 7 ? 5 : 10) * mag;
  const int decimals = static_cast<int>(std::max(0.0, -std::floor(std::log10(step) + 1e-9)));
  // By index, not by repeated addition: near 1e17 a step of 2 would not move t at all.
  const double k0 = std::ceil(lo / step - 1e-9), k1 = std::floor(hi / step + 1e-9);
  if (!(k1 - k0 < 100)) return out;  // a range the step cannot resolve (x differences below an ulp)
  for (double k = k0; k <= k1; ++k) {
    const double t = k == 0 ? 0 : k * step;
    out.push_back({t, fixed(t, decimals)});
  }
  return out;
}

}  // namespace

std::vector<std::vector<std::uint8_t>> plot_breaks(const PlotData& d) {
  const std::size_t n = d.x.size(), m = d.series.size();
  std::vector<std::vector<std::uint8_t>> out(m, std::vector<std::uint8_t>(n, 0));
  const double half = d.degrees ? 180 : pi;
  const auto v = [&](std::size_t s, std::size_t i) { return d.series[s].values[i]; };
  for (std::size_t i = 1; i < n; ++i) {
    if (d.kind == PlotKind::angles) {
      for (std::size_t s = 0; s < m; ++s)
        if (std::isfinite(v(s, i)) && std::isfinite(v(s, i - 1)) && std::fabs(v(s, i) - v(s, i - 1)) > half)
          out[s][i] = 1;
    } else if (d.kind == PlotKind::quaternion || d.kind == PlotKind::rotvec) {
      double dot = 0, dist2 = 0;
      bool finite = true;
      for (std::size_t s = 0; s < m; ++s) {
        finite = finite && std::isfinite(v(s, i)) && std::isfinite(v(s, i - 1));
        dot += v(s, i) * v(s, i - 1);
        dist2 += (v(s, i) - v(s, i - 1)) * (v(s, i) - v(s, i - 1));
      }
      const bool flip = d.kind == PlotKind::quaternion ? dot < 0 : std::sqrt(dist2) > half;
      if (finite && flip)
        for (std::size_t s = 0; s < m; ++s) out[s][i] = 2;
    }
  }
  return out;
}

namespace {

// Reduces a piece of line to at most 4 points per pixel column (first, lowest, highest, last),
// which renders the same picture as every point.
// Every piece is reduced, however short: a fast-spinning angle wraps often, and its many short
// pieces would otherwise keep every point.
std::vector<svg::Point> decimate(const std::vector<svg::Point>& pts) {
  if (pts.size() < 8) return pts;
  std::vector<svg::Point> out;
  std::size_t start = 0;
  while (start < pts.size()) {
    const double col = std::floor(pts[start].x);
    std::size_t end = start, lo = start, hi = start;
    while (end < pts.size() && std::floor(pts[end].x) == col) {
      if (pts[end].y < pts[lo].y) lo = end;
      if (pts[end].y > pts[hi].y) hi = end;
      ++end;
    }
    std::array<std::size_t, 4> keep = {start, lo, hi, end - 1};
    std::sort(keep.begin(), keep.end());
    for (std::size_t k = 0; k < 4; ++k)
      if (k == 0 || keep[k] != keep[k - 1]) out.push_back(pts[keep[k]]);
    start = end;
  }
  return out;
}

}  // namespace

std::string render_plot(const PlotData& d) {
  const std::size_t n = d.x.size();
  for (const PlotSeries& s : d.series)
    if (s.values.size() != n) throw std::invalid_argument("render_plot: a series has not one value per row");
  if ((!d.near_lock.empty() && d.near_lock.size() != n) || (!d.locked.empty() && d.locked.size() != n))
    throw std::invalid_argument("render_plot: the lock flags have not one value per row");

  const double W = 940, H = 480, L = 86, T = 58, R = W - 236, B = H - 72;
  svg::Document doc(W, H, d.title.empty() ? "rotkit plot" : d.title);

  // Ranges.
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0;
  for (const double x : d.x)
    if (std::isfinite(x)) {
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
    }
  if (!(x1 >= x0)) x0 = 0, x1 = 1;
  if (!(x1 - x0 > 1e-9 * std::max(1.0, std::fabs(x0)))) {  // one x value (or all within rounding)
    const double pad = std::max(0.5, 1e-6 * std::fabs(x0));
    x0 -= pad;
    x1 += pad;
  }
  const double half = d.degrees ? 180 : pi;
  double y0 = -1, y1 = 1;
  if (d.kind == PlotKind::angles) {
    y0 = -half;
    y1 = half;
  } else if (d.kind != PlotKind::quaternion) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const PlotSeries& s : d.series)
      for (const double v : s.values)
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    if (!(hi >= lo)) lo = -1, hi = 1;
    const double pad = std::max(1e-9, 0.06 * (hi - lo));
    y0 = lo - pad;
    y1 = hi + pad;
    if (hi == lo) y0 = lo - 1, y1 = hi + 1;
  } else {
    y0 = -1.08;
    y1 = 1.08;
  }
  // Halves, so that a range such as [-1e308, 1e308] does not overflow.
  const auto px = [&](double x) { return L + (0.5 * x - 0.5 * x0) / (0.5 * x1 - 0.5 * x0) * (R - L); };
  const auto py = [&](double y) { return B - (0.5 * y - 0.5 * y0) / (0.5 * y1 - 0.5 * y0) * (B - T); };

  svg::TextStyle title;
  title.size = 16;
  title.bold = true;
  doc.text({L, 30}, d.title, title, "title");

  // Shading first, under everything.
  const std::string clip = doc.clip_rect(L, T, R - L, B - T);
  doc.begin_group("lock-regions", "lock", "clip-path=\"url(#" + clip + ")\"");
  int bands = 0, marks = 0;
  const auto half_gap = [&](std::size_t i, bool before) {
    // Half the distance to the neighbour, so that a band covers its rows' share of the axis.
    const auto gap = [&](std::size_t a, std::size_t b) { return 0.5 * d.x[b] - 0.5 * d.x[a]; };
    if (before) return i > 0 ? gap(i - 1, i) : (n > 1 ? gap(0, 1) : 0.5);
    return i + 1 < n ? gap(i, i + 1) : (n > 1 ? gap(n - 2, n - 1) : 0.5);
  };
  const auto runs = [&](const std::vector<std::uint8_t>& flags, auto draw) {
    for (std::size_t i = 0; i < flags.size();) {
      if (!flags[i]) {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j + 1 < flags.size() && flags[j + 1]) ++j;
      draw(d.x[i] - half_gap(i, true), d.x[j] + half_gap(j, false));
      i = j + 1;
    }
  };
  svg::Style band;
  band.fill = "#f5b041";
  band.opacity = 0.28;
  runs(d.near_lock, [&](double a, double b) {
    if (!std::isfinite(px(a)) || !std::isfinite(px(b))) return;
    const double xa = px(std::min(a, b)), xb = px(std::max(a, b));
    doc.rect(xa, T, std::max(1.0, xb - xa), B - T, band, "lock-band");
    ++bands;
  });
  svg::Style mark;
  mark.fill = "#c0392b";
  mark.opacity = 0.85;
  std::vector<std::pair<double, double>> mark_rects;  // drawn over the lines, below
  runs(d.locked, [&](double a, double b) {
    if (!std::isfinite(px(a)) || !std::isfinite(px(b))) return;
    const double xa = px(std::min(a, b)), xb = px(std::max(a, b));
    const double w = std::max(4.0, xb - xa);
    mark_rects.emplace_back(0.5 * (xa + xb) - 0.5 * w, w);
    ++marks;
  });
  doc.end_group();

  // Grid, ticks and their labels.
  std::vector<Tick> yt;
  if (d.kind == PlotKind::angles) {
    if (d.degrees)
      yt = {{-180, "−180°"}, {-90, "−90°"}, {0, "0°"}, {90, "90°"}, {180, "180°"}};
    else
      yt = {{-pi, "−π"}, {-pi / 2, "−π/2"}, {0, "0"}, {pi / 2, "π/2"}, {pi, "π"}};
  } else {
    yt = nice_ticks(y0, y1, 6);
  }
  const std::vector<Tick> xt = nice_ticks(x0, x1, 8);
  svg::Style grid;
  grid.stroke = "#e3e3e3";
  grid.stroke_width = 1;
  svg::Style tick;
  tick.stroke = "#333";
  tick.stroke_width = 1;
  svg::TextStyle tl;
  tl.size = 12;
  tl.fill = "#333";
  doc.begin_group("axes", "axes");
  for (const Tick& t : yt) {
    const double y = py(t.value);
    doc.line({L, y}, {R, y}, grid, "grid");
    doc.line({L - 5, y}, {L, y}, tick, "tick y-tick");
    tl.anchor = "end";
    doc.text({L - 8, y + 4}, t.label, tl, "tick-label y-tick-label");
  }
  for (const Tick& t : xt) {
    const double x = px(t.value);
    doc.line({x, T}, {x, B}, grid, "grid");
    doc.line({x, B}, {x, B + 5}, tick, "tick x-tick");
    tl.anchor = "middle";
    doc.text({x, B + 19}, t.label, tl, "tick-label x-tick-label");
  }
  svg::Style frame;
  frame.stroke = "#333";
  frame.stroke_width = 1.2;
  doc.rect(L, T, R - L, B - T, frame, "plot-area");
  svg::TextStyle al;
  al.size = 13.5;
  al.anchor = "middle";
  doc.text({(L + R) / 2, B + 44}, d.x_label, al, "x-label");
  doc.begin_group({}, {}, "transform=\"translate(" + svg::num(L - 58) + "," + svg::num((T + B) / 2) + ") rotate(-90)\"");
  doc.text({0, 0}, d.y_label, al, "y-label");
  doc.end_group();
  doc.end_group();

  // The lines.
  const auto breaks = plot_breaks(d);
  doc.begin_group("lines", "lines", "clip-path=\"url(#" + clip + ")\"");
  for (std::size_t s = 0; s < d.series.size(); ++s) {
    const std::vector<double>& v = d.series[s].values;
    svg::Style line;
    line.stroke = palette[s % palette.size()];
    line.stroke_width = 1.8;
    line.extra = "stroke-linejoin=\"round\"";
    doc.begin_group("series-" + std::to_string(s + 1), "series");
    std::vector<svg::Point> piece;
    const auto flush = [&] {
      if (piece.size() == 1) {  // a lone point: a dot, so that it is not invisible
        svg::Style dot;
        dot.fill = line.stroke;
        doc.circle(piece[0], 2.5, dot, "point");
      } else if (piece.size() > 1) {
        doc.polyline(decimate(piece), line, "segment");
      }
      piece.clear();
    };
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(v[i]) || !std::isfinite(d.x[i])) {
        flush();
        continue;
      }
      if (i > 0 && breaks[s][i]) {
        if (breaks[s][i] == 1 && std::isfinite(v[i - 1])) {
          // Leave through one edge and come back through the other: the neighbours unwrapped
          // by a full turn, the lines cut by the clip path at ±π.
          const double turn = v[i] > v[i - 1] ? -2 * half : 2 * half;
          piece.push_back({px(d.x[i]), py(v[i] + turn)});
          flush();
          svg::Style wrap = line;
          doc.polyline({{px(d.x[i - 1]), py(v[i - 1] - turn)}, {px(d.x[i]), py(v[i])}}, wrap, "wrap");
          piece.push_back({px(d.x[i]), py(v[i])});
          continue;
        }
        flush();
      }
      piece.push_back({px(d.x[i]), py(v[i])});
    }
    flush();
    doc.end_group();
  }
  doc.end_group();
  if (!mark_rects.empty()) {
    doc.begin_group("lock-marks", "lock");
    for (const auto& r : mark_rects) doc.rect(r.first, T, r.second, 9, mark, "lock-mark");
    doc.end_group();
  }

  // The legend, beside the plot (it never covers a line).
  doc.begin_group("legend", "legend");
  double ly = T + 8;
  svg::TextStyle lt;
  lt.size = 13;
  for (std::size_t s = 0; s < d.series.size(); ++s) {
    svg::Style sw;
    sw.stroke = palette[s % palette.size()];
    sw.stroke_width = 3;
    doc.line({R + 18, ly}, {R + 44, ly}, sw, "legend-swatch");
    doc.text({R + 52, ly + 4.5}, d.series[s].name, lt, "legend-entry");
    ly += 22;
  }
  svg::TextStyle small = lt;
  small.size = 11.5;
  small.fill = "#444";
  const auto wrapped = [&](const std::string& text, double x, double& y) {
    // Greedy line breaking at spaces for the legend's column width.
    const double width = W - x - 10;
    std::string line, word;
    const auto put = [&] {
      doc.text({x, y}, line, small, "legend-note");
      y += 15;
      line.clear();
    };
    for (std::size_t k = 0; k <= text.size(); ++k) {
      if (k == text.size() || text[k] == ' ') {
        const std::string cand = line.empty() ? word : line + " " + word;
        if (!line.empty() && svg::text_width(cand, small.size) > width) {
          put();
          line = word;
        } else {
          line = cand;
        }
        word.clear();
      } else {
        word += text[k];
      }
    }
    if (!line.empty()) put();
  };
  if (bands > 0) {
    ly += 6;
    svg::Style sw = band;
    doc.rect(R + 18, ly - 8, 26, 16, sw, "legend-swatch");
    double y = ly + 4;
    doc.text({R + 52, y}, "near gimbal lock", lt, "legend-entry");
    y += 16;
    if (!d.near_lock_label.empty()) wrapped(d.near_lock_label, R + 52, y);
    ly = y + 6;
  }
  if (marks > 0) {
    doc.rect(R + 18, ly - 6, 26, 9, mark, "legend-swatch");
    double y = ly + 4;
    doc.text({R + 52, y}, "at gimbal lock", lt, "legend-entry");
    y += 16;
    if (!d.locked_label.empty()) wrapped(d.locked_label, R + 52, y);
    ly = y + 6;
  }
  bool any_wrap = false;
  for (const auto& b : breaks)
    any_wrap = any_wrap || std::find(b.begin(), b.end(), 1) != b.end() || std::find(b.begin(), b.end(), 2) != b.end();
  if (any_wrap) {
    double y = ly + 8;
    wrapped(d.kind == PlotKind::angles ? "Lines that leave at one edge and come back at the other wrap at ±" +
                                             std::string(d.degrees ? "180°" : "π") + "."
                                       : d.kind == PlotKind::quaternion ? "Breaks: q flips to −q (canonical w ≥ 0)."
                                                                        : "Breaks: the vector flips at |r| = π.",
            R + 18, y);
  }
  doc.end_group();
  return doc.str();
}

// ---- the subcommand ------------------------------------------------------------------------------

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
  const double band = o.lock_band * pi / 180;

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
          if (o.deg) a *= pi / 180;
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
