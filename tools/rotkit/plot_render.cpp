// rotkit command-line tool — the picture of `rotkit plot` (plot.hpp): axes, ticks, the lines
// of each series with their wraps and breaks, the lock shading and the legend.
#include "plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <rotkit/angles.hpp>

#include "common.hpp"
#include "svg.hpp"

namespace rotkit::cli {
namespace {

const std::array<const char*, 9> palette = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                            "#8c564b", "#e377c2", "#17becf", "#7f7f7f"};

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
    out.push_back({t, t == 0 ? "0" : fixed_text(t, decimals, true)});  // a zero tick is "0"
  }
  return out;
}

}  // namespace

std::vector<std::vector<std::uint8_t>> plot_breaks(const PlotData& d) {
  const std::size_t n = d.x.size(), m = d.series.size();
  std::vector<std::vector<std::uint8_t>> out(m, std::vector<std::uint8_t>(n, 0));
  const double half = d.degrees ? 180 : pi<double>();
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
  const double half = d.degrees ? 180 : pi<double>();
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
      yt = {{-pi<double>(), "−π"}, {-pi<double>() / 2, "−π/2"}, {0, "0"}, {pi<double>() / 2, "π/2"}, {pi<double>(), "π"}};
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

}  // namespace rotkit::cli
