// rotkit command-line tool — the pieces of `rotkit draw`'s pictures (draw_scene.hpp).
#include "draw_scene.hpp"

#include <algorithm>
#include <cmath>

#include "common.hpp"

namespace rotkit::cli::draw {
namespace {

double segment_distance(svg::Point p, svg::Point a, svg::Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

}  // namespace

std::string angle_text(double rad, bool deg) {
  return deg ? fixed_text(rad_to_deg(rad), 4) + "°" : fixed_text(rad, 4) + " rad";
}

std::string primes(int n) {
  std::string s;
  for (int k = 0; k < n; ++k) s += "′";
  return s;
}

// ---- projection -------------------------------------------------------------------------------

Vec3 Projection::right() const { return Vec3(-std::sin(az), std::cos(az), 0); }
Vec3 Projection::up() const { return Vec3(-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el)); }
Vec3 Projection::toward() const {
  return Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
}
svg::Point Projection::operator()(const Vec3& p) const {
  return {origin.x + scale * p.dot(right()), origin.y - scale * p.dot(up())};
}

// ---- labels that do not overlap ---------------------------------------------------------------

double Box::overlap(const Box& o) const {
  const double w = std::min(x1, o.x1) - std::max(x0, o.x0), h = std::min(y1, o.y1) - std::max(y0, o.y0);
  return w > 0 && h > 0 ? w * h : 0;
}

svg::Point LabelPlacer::place(svg::Point anchor, svg::Point dir, double w, double h) {
  double best_cost = 1e300;
  svg::Point best = anchor;
  const double base = std::atan2(dir.y, dir.x);
  for (const double r : {0.0, 1.0, 2.0}) {
    for (const double turn : {0.0, 0.6, -0.6, 1.2, -1.2, 1.9, -1.9, 2.6, -2.6, pi<double>()}) {
      const double a = base + turn;
      // Distance from the anchor to the label centre so that the box clears the anchor.
      const double reach = 6 + r * 9 + 0.5 * std::fabs(std::cos(a)) * w + 0.5 * std::fabs(std::sin(a)) * h;
      const svg::Point c{anchor.x + reach * std::cos(a), anchor.y + reach * std::sin(a)};
      const Box b{c.x - w / 2, c.y - h / 2, c.x + w / 2, c.y + h / 2};
      double cost = 3 * r + 2 * std::fabs(turn);
      for (const Box& o : boxes_) cost += 50 * o.overlap(b) / (w * h) + (o.overlap(b) > 0 ? 40 : 0);
      for (const auto& s : segments_) {
        const double d = segment_distance(c, s.first, s.second);
        const double clear = 0.42 * std::hypot(w, h) + 3;
        if (d < clear) cost += 25 * (clear - d) / clear;
      }
      if (b.x0 < area_.x0 || b.y0 < area_.y0 || b.x1 > area_.x1 || b.y1 > area_.y1) cost += 200;
      if (cost < best_cost) {
        best_cost = cost;
        best = c;
      }
    }
  }
  boxes_.push_back({best.x - w / 2, best.y - h / 2, best.x + w / 2, best.y + h / 2});
  return best;
}

// ---- frames -------------------------------------------------------------------------------------

svg::Point unit_dir(svg::Point a, svg::Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y, n = std::hypot(dx, dy);
  return n > 1e-9 ? svg::Point{dx / n, dy / n} : svg::Point{0, -1};
}

void draw_frame(svg::Document& doc, const Projection& P, const RotationMatrix<double>& R_AF, const FrameStyle& f,
                LabelPlacer& placer, std::vector<PendingLabel>& labels) {
  doc.begin_group(f.id, f.faded ? "frame reference" : "frame");
  std::array<int, 3> order = {0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int a, int b) { return P.depth(R_AF.col(a)) < P.depth(R_AF.col(b)); });
  const svg::Point o = P(Vec3::Zero());
  for (const int j : order) {
    const svg::Point tip = P(f.length * R_AF.col(j));
    svg::Style s;
    s.stroke = axis_color[static_cast<size_t>(j)];
    s.stroke_width = f.faded ? 2 : 3.2;
    s.opacity = f.faded ? 0.38 : 1;
    s.linecap = "butt";
    doc.arrow(o, tip, s, std::string("axis axis-") + axis_letter[static_cast<size_t>(j)]);
    placer.add_segment(o, tip);
    labels.push_back({tip, unit_dir(o, tip), j, f});
  }
  doc.end_group();
}

void draw_labels(svg::Document& doc, LabelPlacer& placer, const std::vector<PendingLabel>& labels, double size) {
  // Solid frames first: their labels get the best places.
  std::vector<const PendingLabel*> order;
  for (const PendingLabel& l : labels)
    if (!l.style.faded) order.push_back(&l);
  for (const PendingLabel& l : labels)
    if (l.style.faded) order.push_back(&l);
  doc.begin_group("axis-labels", "labels");
  for (const PendingLabel* l : order) {
    const std::string letter = axis_letter[static_cast<size_t>(l->axis)];
    const double fs = l->style.faded ? size * 0.86 : size;
    const std::string shown = letter + l->style.name;
    const double w = svg::text_width(shown, fs) + (l->style.subscript ? 0 : 2), h = fs;
    const svg::Point c = placer.place(l->anchor, l->dir, w, h);
    svg::TextStyle t;
    t.size = fs;
    t.fill = axis_color[static_cast<size_t>(l->axis)];
    t.anchor = "middle";
    t.bold = !l->style.faded;
    t.italic = true;
    t.opacity = l->style.faded ? 0.6 : 1;
    const std::string cls = std::string("axis-label label-") + l->style.id;
    const svg::Point base{c.x, c.y + 0.36 * fs};
    if (l->style.subscript)
      doc.text_runs(base, {{letter, svg::TextRun::Kind::plain}, {l->style.name, svg::TextRun::Kind::sub}}, t, cls);
    else
      doc.text(base, shown, t, cls);
  }
  doc.end_group();
}

void draw_floor(svg::Document& doc, const Projection& P, double radius) {
  std::vector<svg::Point> pts;
  for (int n = 0; n <= 96; ++n) {
    const double t = 2 * pi<double>() * n / 96;
    pts.push_back(P(radius * Vec3(std::cos(t), std::sin(t), 0)));
  }
  svg::Style s;
  s.stroke = "#b0b0b0";
  s.stroke_width = 1;
  s.dash = "3 4";
  doc.polyline(pts, s, "floor");
}

// ---- text blocks under the picture ------------------------------------------------------------

double draw_matrix(svg::Document& doc, svg::Point at, const RotationMatrix<double>& R_AB, double size) {
  doc.begin_group("matrix", "matrix");
  svg::TextStyle label;
  label.size = size;
  const double row_h = size * 1.35;
  doc.text_runs({at.x, at.y + 2 * row_h},
                {{"R", svg::TextRun::Kind::plain}, {"AB", svg::TextRun::Kind::sub}, {" =", svg::TextRun::Kind::plain}},
                label);
  const double x0 = at.x + 4.6 * size, cell = 7 * size * 0.6 + 14;
  svg::Style bracket;
  bracket.stroke = "#444";
  bracket.stroke_width = 1.3;
  const double top = at.y + 0.55 * size, bottom = at.y + 3 * row_h + 0.25 * size;
  const double xl = x0 - 2, xr = x0 + 3 * cell + 4;
  doc.polyline({{xl + 6, top}, {xl, top}, {xl, bottom}, {xl + 6, bottom}}, bracket);
  doc.polyline({{xr - 6, top}, {xr, top}, {xr, bottom}, {xr - 6, bottom}}, bracket);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      svg::TextStyle t;
      t.size = size;
      t.mono = true;
      t.anchor = "end";
      t.fill = axis_color[static_cast<size_t>(j)];
      doc.text({x0 + (j + 1) * cell - 4, at.y + (i + 1) * row_h}, fixed_text(R_AB(i, j), 4, true), t, "matrix-entry",
               "r" + std::to_string(i + 1) + std::to_string(j + 1));
    }
  svg::TextStyle note;
  note.size = size * 0.82;
  note.fill = "#555";
  doc.text({xr + 12, at.y + row_h * 1.0}, "columns: the axes", note);
  doc.text_runs({xr + 12, at.y + row_h * 2.0},
                {{"x", svg::TextRun::Kind::plain}, {"B", svg::TextRun::Kind::sub}, {", y", svg::TextRun::Kind::plain},
                 {"B", svg::TextRun::Kind::sub}, {", z", svg::TextRun::Kind::plain}, {"B", svg::TextRun::Kind::sub},
                 {" in frame A", svg::TextRun::Kind::plain}},
                note);
  doc.text({xr + 12, at.y + row_h * 3.0}, "(rounded to 4 decimals)", note);
  doc.end_group();
  return 3 * row_h + 0.6 * size;
}


void draw_note_box(svg::Document& doc, double x, double y, double w, const std::vector<std::string>& lines,
                   double size, const std::string& id) {
  const double h = lines.size() * size * 1.35 + 0.7 * size;
  svg::Style box;
  box.stroke = "#d08c00";
  box.stroke_width = 1.2;
  box.fill = "#fff4d6";
  doc.begin_group(id, "note");
  doc.rect(x, y, w, h, box);
  svg::TextStyle t;
  t.size = size;
  t.fill = "#5a3d00";
  for (size_t n = 0; n < lines.size(); ++n) {
    t.bold = n == 0;
    doc.text({x + 10, y + (n + 1) * size * 1.35}, lines[n], t);
  }
  doc.end_group();
}

double note_box_height(size_t lines, double size) { return lines * size * 1.35 + 0.7 * size; }

}  // namespace rotkit::cli::draw
