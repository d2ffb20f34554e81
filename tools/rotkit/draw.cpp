// rotkit draw: a picture of one rotation, as SVG (and PNG through rsvg-convert).
//
//   rotkit draw --from FORMAT [--deg] [--steps euler-SEQ] [-o OUT.svg|OUT.png] [--png] [--] VALUES...
//
// The values are read exactly as `rotkit convert` reads them (the library's table and
// conversion engine, rotkit/conversion.hpp: same checks, repairs and messages). The picture:
//  - the reference frame A (faded) and the rotated frame B (solid) as arrows, x red, y green,
//    z blue: B's axes are the columns of R_AB (CONVENTIONS §1);
//  - underneath, the rotation in the input representation and as the matrix R_AB;
//  - with --steps euler-SEQ, one panel per elementary rotation of the decomposition of R_AB
//    into SEQ (CONVENTIONS §2): the frame before (faded) and after (solid), the axis turned
//    about (dashed: the moving axis of the frame before for an intrinsic sequence, the fixed
//    axis of A for an extrinsic one) and the angle as an arc with an arrowhead over a light
//    wedge (intrinsic: on the path of a turning axis, from its old arrow to its new one;
//    extrinsic: in the plane perpendicular to the fixed axis). At gimbal lock the picture says
//    so and names the angle the lock policy set to 0.
//
// Projection (documented in --help, recomputed by tests/cli/test_draw_cli.py): orthographic,
// looking at the origin from azimuth 35° (from +x towards +y) and elevation 25° (above the
// xy-plane), z up. A point p of frame A lands at
//   X = X0 + s (p · e_right),  Y = Y0 − s (p · e_up)   (SVG pixels, y down)
// with e_right = (−sin az, cos az, 0), e_up = (−sin el cos az, −sin el sin az, cos el); the
// arrow of an axis of unit length ends at s = 150 px (single view) or 100 px (step panels).
#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <rotkit/conversion.hpp>
#include <rotkit/representation.hpp>
#include <rotkit/rotation_matrix.hpp>

#include "common.hpp"
#include "output_file.hpp"
#include "svg.hpp"

namespace rotkit::cli {
namespace {

constexpr double pi = 3.14159265358979323846;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

const std::array<const char*, 3> axis_color = {"#d62728", "#2ca02c", "#1f77b4"};  // x red, y green, z blue
const std::array<const char*, 3> axis_letter = {"x", "y", "z"};

struct DrawOptions {
  std::string from;
  bool deg = false;
  bool project = false;
  bool normalize = false;
  std::string gimbal_policy = "zero-first";
  std::string steps;
  bool steps_given = false;  // --steps on the command line, even as an empty string
  std::string out = "-";
  bool png = false;
  std::vector<std::string> values;
};

// ---- numbers for people -------------------------------------------------------------------

// Fixed with `decimals` decimals, trailing zeros removed unless `keep_zeros`, -0 as 0
// (picture text only; the exact values are what `rotkit convert` prints).
std::string fixed(double v, int decimals, bool keep_zeros = false) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find_first_not_of("-0.") == std::string::npos) s = s.substr(s[0] == '-' ? 1 : 0);  // -0.0000
  if (!keep_zeros && s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

// An angle (radians) in the user's unit: "30°" or "0.5236 rad".
std::string angle_text(double rad, bool deg) {
  return deg ? fixed(rad * 180 / pi, 4) + "°" : fixed(rad, 4) + " rad";
}

// ---- projection -------------------------------------------------------------------------------

struct Projection {
  double az = 35 * pi / 180, el = 25 * pi / 180;
  double scale = 150;
  svg::Point origin{0, 0};
  Vec3 right() const { return Vec3(-std::sin(az), std::cos(az), 0); }
  Vec3 up() const { return Vec3(-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el)); }
  /// Towards the viewer: larger = nearer.
  Vec3 toward() const { return Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)); }
  svg::Point operator()(const Vec3& p) const {
    return {origin.x + scale * p.dot(right()), origin.y - scale * p.dot(up())};
  }
  double depth(const Vec3& p) const { return p.dot(toward()); }
};

// ---- labels that do not overlap ---------------------------------------------------------------

struct Box {
  double x0, y0, x1, y1;
  double overlap(const Box& o) const {
    const double w = std::min(x1, o.x1) - std::max(x0, o.x0), h = std::min(y1, o.y1) - std::max(y0, o.y0);
    return w > 0 && h > 0 ? w * h : 0;
  }
};

double segment_distance(svg::Point p, svg::Point a, svg::Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

/// Places labels near anchors, each at the candidate position that overlaps the labels
/// already placed and the drawn segments least (greedy, in the order of placement).
class LabelPlacer {
 public:
  explicit LabelPlacer(Box area) : area_(area) {}
  void add_segment(svg::Point a, svg::Point b) { segments_.push_back({a, b}); }
  void block(const Box& b) { boxes_.push_back(b); }
  /// The centre for a label of w × h px near `anchor`, preferably along `dir` (unit, screen).
  svg::Point place(svg::Point anchor, svg::Point dir, double w, double h) {
    double best_cost = 1e300;
    svg::Point best = anchor;
    const double base = std::atan2(dir.y, dir.x);
    for (const double r : {0.0, 1.0, 2.0}) {
      for (const double turn : {0.0, 0.6, -0.6, 1.2, -1.2, 1.9, -1.9, 2.6, -2.6, pi}) {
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

 private:
  Box area_;
  std::vector<Box> boxes_;
  std::vector<std::pair<svg::Point, svg::Point>> segments_;
};

// ---- frames -------------------------------------------------------------------------------------

struct FrameStyle {
  std::string id;        ///< group id, e.g. "frame-B"
  std::string name;      ///< subscript or primes: "A", "B", "′", ...
  bool subscript = true; ///< name as subscript (x_B), or appended (x′)
  bool faded = false;
  double length = 1;     ///< arrow length in units of the projection scale
};

svg::Point unit_dir(svg::Point a, svg::Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y, n = std::hypot(dx, dy);
  return n > 1e-9 ? svg::Point{dx / n, dy / n} : svg::Point{0, -1};
}

struct PendingLabel {
  svg::Point anchor, dir;
  int axis;
  FrameStyle style;
};

/// Draws the three axes of a frame whose axes in A are the columns of `R` (far ones first),
/// and queues their labels.
void draw_frame(svg::Document& doc, const Projection& P, const Mat3& R, const FrameStyle& f, LabelPlacer& placer,
                std::vector<PendingLabel>& labels) {
  doc.begin_group(f.id, f.faded ? "frame reference" : "frame");
  std::array<int, 3> order = {0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int a, int b) { return P.depth(R.col(a)) < P.depth(R.col(b)); });
  const svg::Point o = P(Vec3::Zero());
  for (const int j : order) {
    const svg::Point tip = P(f.length * Vec3(R.col(j)));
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

/// The projected unit circle of A's xy-plane (a faint ellipse: the eye reads it as the floor).
void draw_floor(svg::Document& doc, const Projection& P, double radius) {
  std::vector<svg::Point> pts;
  for (int n = 0; n <= 96; ++n) {
    const double t = 2 * pi * n / 96;
    pts.push_back(P(radius * Vec3(std::cos(t), std::sin(t), 0)));
  }
  svg::Style s;
  s.stroke = "#b0b0b0";
  s.stroke_width = 1;
  s.dash = "3 4";
  doc.polyline(pts, s, "floor");
}

// ---- text blocks under the picture ------------------------------------------------------------

/// The matrix R_AB as three rows, each entry coloured by its column (= the axis of B it
/// belongs to). Returns the height used.
double draw_matrix(svg::Document& doc, svg::Point at, const Mat3& R, double size) {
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
      doc.text({x0 + (j + 1) * cell - 4, at.y + (i + 1) * row_h}, fixed(R(i, j), 4, true), t, "matrix-entry",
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

// The input as typed, with its format heading: "euler-ZYX (intrinsic Z-Y-X, deg):  30  45  60".
std::string input_text(const Representation& in, const std::vector<double>& v, bool deg) {
  // The heading without what it promises of outputs (an input quaternion need not be canonical).
  std::string out = in.heading(deg);
  const std::string canonical = "; canonical, w >= 0";
  if (const auto p = out.find(canonical); p != std::string::npos) out.erase(p, canonical.size());
  out += " = (";
  for (size_t n = 0; n < v.size(); ++n) out += (n ? ", " : "") + shortest(v[n]);
  return out + ")";
}

// The rotation as angle about axis, for a caption line.
std::string axis_angle_text(const Mat3& R, bool deg) {
  const Eigen::AngleAxisd aa(R);
  if (std::fabs(aa.angle()) < 1e-12) return "no rotation (the identity)";
  const Vec3 n = aa.axis();
  return "a turn of " + angle_text(aa.angle(), deg) + " about the axis (" + fixed(n.x(), 3) + ", " + fixed(n.y(), 3) +
         ", " + fixed(n.z(), 3) + ") of A";
}

struct ReadRotation {
  Representation in = Representation::of(RepresentationKind::matrix);
  std::vector<double> values;
  ConversionOptions options;
  ConvertedRotation<double> rot;
  ConversionReport<double> report;
};

// Reads the values exactly as `rotkit convert` does (the same checks and messages).
ReadRotation read_input(const DrawOptions& o) {
  if (o.from == "all") throw usage_error("--from: 'all' is an output format only; give one input format");
  ReadRotation r;
  r.in = parse_format(o.from, "--from");
  r.options = ConversionOptions{o.deg, o.normalize, o.project, gimbal_policy(o.gimbal_policy)};
  ConversionDiagnostic<double> diag;
  diag.status = check_request(r.in, o.values.size(), r.options);
  diag.value_count = o.values.size();
  if (diag.status != ConversionStatus::ok) throw usage_error(conversion_message(r.in, diag));
  for (size_t n = 0; n < o.values.size(); ++n)
    r.values.push_back(parse_number(o.values[n], "value " + std::to_string(n + 1)));
  if (try_read_rotation(r.in, r.values.data(), r.values.size(), r.options, r.rot, r.report, &diag) !=
      ConversionStatus::ok)
    throw invalid_input_error(conversion_message(r.in, diag));
  return r;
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

// ---- the single picture -----------------------------------------------------------------------

std::string draw_single(const ReadRotation& r, const DrawOptions& o) {
  const Mat3 R = r.rot.R_AB.matrix();
  const double W = 640, view_h = 430, text_size = 14;
  const double H = view_h + 170 + (r.report.projected || r.report.normalized ? 22 : 0);
  svg::Document doc(W, H, "rotkit draw: frame B = R_AB applied to frame A");
  svg::TextStyle title;
  title.size = 17;
  title.bold = true;
  doc.text({20, 30}, "Frame B (solid) seen in frame A (faded)", title, "title");
  svg::TextStyle subtitle;
  subtitle.size = 13.5;
  subtitle.fill = "#444";
  doc.text_runs({20, 50},
                {{"The axes of B are the columns of R", svg::TextRun::Kind::plain},
                 {"AB", svg::TextRun::Kind::sub},
                 {" (CONVENTIONS §1).", svg::TextRun::Kind::plain}},
                subtitle, "subtitle");
  Projection P;
  P.origin = {W / 2, 250};
  P.scale = 150;
  LabelPlacer placer({8, 60, W - 8, view_h});
  std::vector<PendingLabel> labels;
  draw_floor(doc, P, 1);
  draw_frame(doc, P, Mat3::Identity(), {"frame-A", "A", true, true, 1}, placer, labels);
  draw_frame(doc, P, R, {"frame-B", "B", true, false, 1}, placer, labels);
  svg::Style dot;
  dot.fill = "#333";
  doc.circle(P(Vec3::Zero()), 3, dot, "origin");
  draw_labels(doc, placer, labels, 17);

  double y = view_h + 16;
  svg::TextStyle t;
  t.size = text_size;
  doc.text({20, y}, "Input  " + input_text(r.in, r.values, o.deg), t, "input", "input");
  y += 22;
  svg::TextStyle grey = t;
  grey.fill = "#555";
  doc.text({20, y}, "= " + axis_angle_text(R, o.deg), grey, "axis-angle");
  if (r.report.projected || r.report.normalized) {
    y += 22;
    doc.text({20, y},
             r.report.projected ? "--project: the nearest rotation, " + fixed(r.report.frobenius_distance, 6) +
                                      " away (Frobenius norm)"
                                : "--normalize: divided by the norm " + shortest(r.report.input_norm),
             grey, "repair");
  }
  y += 12;
  draw_matrix(doc, {20, y}, R, text_size);
  y += 3 * text_size * 1.35 + 30;
  svg::TextStyle small = grey;
  small.size = 11;
  doc.text({20, H - 12},
           "Orthographic view from azimuth 35°, elevation 25° (z up); x red, y green, z blue. rotkit draw", small,
           "projection");
  return doc.str();
}

// ---- the decomposition -------------------------------------------------------------------------

Mat3 axis_rotation(int axis, double t) {
  const double c = std::cos(t), s = std::sin(t);
  Mat3 M = Mat3::Identity();
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  M(a, a) = c;
  M(a, b) = -s;
  M(b, a) = s;
  M(b, b) = c;
  return M;
}

std::string primes(int n) {
  std::string s;
  for (int k = 0; k < n; ++k) s += "′";
  return s;
}

const std::array<const char*, 3> greek = {"α", "β", "γ"};

std::string draw_steps(const ReadRotation& r, const DrawOptions& o, const EulerSequence& seq) {
  // The decomposition in radians (the picture converts for its text): the library's
  // extraction, with its canonical ranges, lock flag and policy.
  ConversionOptions rad = r.options;
  rad.degrees = false;
  RepresentationValues<double> sol;
  ConversionDiagnostic<double> diag;
  const Representation out = Representation::euler(seq);
  if (try_write_rotation(out, r.rot, rad, sol, &diag) != ConversionStatus::ok)
    throw invalid_input_error(conversion_message(out, diag));
  const std::array<double, 3> ang = {sol.values[0], sol.values[1], sol.values[2]};
  const bool intrinsic = seq.is_intrinsic();
  const std::string s = seq.to_string();

  // Frames after each step: intrinsic F_k = F_{k-1} R_a(θ_k) (turn about the moving axis);
  // extrinsic F_k = R_a(θ_k) F_{k-1} (about the fixed axis), CONVENTIONS §2.
  std::array<Mat3, 4> F;
  F[0] = Mat3::Identity();
  for (int k = 0; k < 3; ++k) {
    const Mat3 Rk = axis_rotation(seq.axis(k), ang[static_cast<size_t>(k)]);
    F[static_cast<size_t>(k + 1)] = intrinsic ? Mat3(F[static_cast<size_t>(k)] * Rk) : Mat3(Rk * F[static_cast<size_t>(k)]);
  }

  // The view: the default (azimuth 35°, elevation 25°) unless an arc would be seen nearly
  // edge-on; then the candidate view that shows the flattest arc best.
  std::array<Vec3, 3> turn_axes;
  for (int k = 0; k < 3; ++k)
    turn_axes[static_cast<size_t>(k)] = intrinsic ? Vec3(F[static_cast<size_t>(k)].col(seq.axis(k))) : Vec3::Unit(seq.axis(k));
  Projection view;
  {
    double best = -1;
    for (const double el : {25.0, 35.0, 15.0})
      for (const double az : {35.0, 50.0, 20.0, 65.0, 5.0, 80.0}) {
        Projection c;
        c.az = az * pi / 180;
        c.el = el * pi / 180;
        double worst = 1;
        for (int k = 0; k < 3; ++k)
          if (std::fabs(ang[static_cast<size_t>(k)]) > 1e-9)
            worst = std::min(worst, std::fabs(turn_axes[static_cast<size_t>(k)].dot(c.toward())));
        const double score = std::min(worst, 0.4) - 0.0005 * (std::fabs(az - 35) + std::fabs(el - 25));
        if (score > best) {
          best = score;
          view = c;
        }
      }
  }
  const double view_az = std::round(view.az * 180 / pi), view_el = std::round(view.el * 180 / pi);
  const double panel_w = 330, panel_h = 340, margin = 15, text_size = 14;
  const double W = 3 * panel_w + 2 * margin;
  const std::string policy_first = r.options.policy == GimbalLockPolicy::zero_first ? "first" : "third";
  const int zeroed = r.options.policy == GimbalLockPolicy::zero_first ? 0 : 2;
  std::vector<std::string> lock_lines;
  if (sol.gimbal_lock) {
    const std::string mid = seq.is_tait_bryan() ? "±90°" : "0° or 180°";
    lock_lines = {
        "Gimbal lock: the middle angle " + std::string(greek[1]) + " = " + angle_text(ang[1], o.deg) + " (lock at " +
            mid + ")",
        "The first and third rotation axes line up, so only the combination " + std::string(greek[0]) + " ± " +
            greek[2] + " is determined.",
        "The lock policy " + o.gimbal_policy + " set the " + policy_first + " angle " +
            greek[static_cast<size_t>(zeroed)] + " = 0; the " + (zeroed == 0 ? "third" : "first") + " angle " +
            greek[static_cast<size_t>(2 - zeroed)] + " absorbs the whole turn (--gimbal-policy " +
            (zeroed == 0 ? "zero-third" : "zero-first") + " swaps them).",
    };
  }
  const double top = 70;
  const double text_top = top + panel_h + 20;
  const double lock_h = sol.gimbal_lock ? note_box_height(lock_lines.size(), 13) + 24 : 0;
  const double H = text_top + lock_h + 150;
  svg::Document doc(W, H, "rotkit draw --steps euler-" + s + ": the three elementary rotations");

  svg::TextStyle title;
  title.size = 18;
  title.bold = true;
  const std::string prod = intrinsic ? std::string("R = R") + char('x' + seq.axis(0)) + "(α) R" +
                                           char('x' + seq.axis(1)) + "(β) R" + char('x' + seq.axis(2)) + "(γ)"
                                     : std::string("R = R") + char('x' + seq.axis(2)) + "(γ) R" +
                                           char('x' + seq.axis(1)) + "(β) R" + char('x' + seq.axis(0)) + "(α)";
  doc.text({margin + 5, 30},
           "euler-" + s + ": " + (intrinsic ? "intrinsic " : "extrinsic ") + s.substr(0, 1) + "-" + s.substr(1, 1) +
               "-" + s.substr(2, 1) + ",  " + prod,
           title, "title");
  svg::TextStyle sub;
  sub.size = 13.5;
  sub.fill = "#444";
  doc.text({margin + 5, 52},
           intrinsic ? "Each turn is about an axis of the frame that the previous turns produced (the moving, new axis)."
                     : "Each turn is about an axis of the fixed frame A (the axes x, y, z stay where they are).",
           sub, "subtitle");

  for (int k = 0; k < 3; ++k) {
    const size_t ku = static_cast<size_t>(k);
    const double x0 = margin + k * panel_w;
    const int ax = seq.axis(k);
    const Mat3& before = F[ku];
    const Mat3& after = F[ku + 1];
    doc.begin_group("step-" + std::to_string(k + 1), "panel");
    svg::Style frame_box;
    frame_box.stroke = "#d0d0d0";
    frame_box.stroke_width = 1;
    frame_box.fill = "#fbfbfb";
    doc.rect(x0 + 4, top, panel_w - 8, panel_h, frame_box, "panel-box");

    Projection P = view;
    P.origin = {x0 + panel_w / 2, top + 195};
    P.scale = 100;
    LabelPlacer placer({x0 + 8, top + 44, x0 + panel_w - 8, top + panel_h - 4});
    std::vector<PendingLabel> labels;
    std::pair<svg::Point, svg::Point> pending_axis_label;

    svg::TextStyle head;
    head.size = 15;
    head.bold = true;
    const std::string letter = axis_letter[static_cast<size_t>(ax)];
    doc.text({x0 + 16, top + 22},
             std::to_string(k + 1) + ". R" + letter + "(" + greek[ku] + "),  " + greek[ku] + " = " +
                 angle_text(ang[ku], o.deg),
             head, "step-title");
    svg::TextStyle about;
    about.size = 12.5;
    about.fill = "#444";
    const std::string about_text =
        intrinsic ? "about " + letter + primes(k) + " (moving axis of frame " + std::to_string(k) + ")"
                  : "about " + letter + " (fixed axis of frame A)";
    doc.text({x0 + 16, top + 40}, about_text, about, "step-axis");
    placer.block({x0, top, x0 + panel_w, top + (sol.gimbal_lock && k == zeroed ? 64 : 46)});
    placer.block({x0, top + panel_h - 26, x0 + panel_w, top + panel_h});

    draw_floor(doc, P, 0.9);
    // The axis turned about, dashed, through the origin.
    const Vec3 a = intrinsic ? Vec3(before.col(ax)) : Vec3::Unit(ax);
    svg::Style axis_style;
    axis_style.stroke = "#555";
    axis_style.stroke_width = 1.6;
    axis_style.dash = "7 5";
    const svg::Point a0 = P(-1.3 * a), a1 = P(1.3 * a);
    doc.line(a0, a1, axis_style, "rotation-axis");
    placer.add_segment(a0, a1);
    // Its label at the upper end (the lower one is often crowded by the arrows below the floor).
    pending_axis_label = a1.y <= a0.y ? std::make_pair(a1, unit_dir(a0, a1)) : std::make_pair(a0, unit_dir(a1, a0));
    // The frames go over the angle's wedge and under its arc.
    bool frames_drawn = false;
    const auto draw_frames = [&] {
      draw_frame(doc, P, before, {"frame-" + std::to_string(k), primes(k), false, true, 1}, placer, labels);
      draw_frame(doc, P, after, {"frame-" + std::to_string(k + 1), primes(k + 1), false, false, 1}, placer, labels);
      frames_drawn = true;
    };

    // The angle as an arc on the path of a turning axis: the one of the frame before that is
    // farthest from the rotation axis (perpendicular to it for an intrinsic turn), at 0.7 of
    // its length, so that the arc runs from the old arrow to the new one.
    const double theta = ang[ku];
    int u = (ax + 1) % 3;
    double best = -1;
    for (int j = 0; j < 3; ++j) {
      const Vec3 v = before.col(j);
      const double perp = (v - v.dot(a) * a).norm();
      if (j != ax && perp > best + 1e-9) {
        best = perp;
        u = j;
      }
    }
    svg::TextStyle angle_label;
    angle_label.size = 15;
    angle_label.bold = true;
    angle_label.fill = "#111";
    if (std::fabs(theta) > 1e-9) {
      // Intrinsic: u is perpendicular to the axis, and the arc runs on the path of its arrow.
      // Extrinsic: u is not (after the first turn), so the arc is drawn in the plane through
      // the origin perpendicular to the fixed axis, from u's component in that plane.
      const Vec3 bu = before.col(u);
      const Vec3 v = 0.7 * (intrinsic ? bu : Vec3((bu - bu.dot(a) * a).normalized()));
      const Vec3 centre = Vec3::Zero();
      std::vector<svg::Point> pts;
      const int n = std::max(8, static_cast<int>(std::fabs(theta) / pi * 64));
      for (int m = 0; m <= n; ++m) {
        const double t = theta * m / n;
        const Mat3 Rt = intrinsic ? Mat3(before * axis_rotation(ax, t) * before.transpose()) : axis_rotation(ax, t);
        pts.push_back(P(Rt * v));
      }
      std::vector<svg::Point> wedge = pts;
      wedge.insert(wedge.begin(), P(centre));
      svg::Style fill;
      fill.fill = "#f2b705";
      fill.opacity = 0.28;
      doc.polygon(wedge, fill, "angle-wedge");
      draw_frames();
      svg::Style arc;
      arc.stroke = "#111";
      arc.stroke_width = 2;
      doc.polyline_arrow(pts, arc, "angle-arc");
      for (size_t m = 1; m < pts.size(); ++m) placer.add_segment(pts[m - 1], pts[m]);
      // Its label beside the middle of the arc, pushed away from the origin.
      const svg::Point mid = pts[pts.size() / 2];
      const svg::Point dir = unit_dir(P(Vec3::Zero()), mid);
      const std::string lab = greek[ku];
      const double w = svg::text_width(lab, 15);
      const svg::Point c = placer.place(mid, dir, w, 15);
      angle_label.anchor = "middle";
      doc.text({c.x, c.y + 5}, lab, angle_label, "angle-label");
    }
    if (!frames_drawn) draw_frames();
    draw_labels(doc, placer, labels, 15);
    {
      const std::string lab = intrinsic ? "moving " + letter + primes(k) : "fixed " + letter;
      svg::TextStyle al;
      al.size = 12;
      al.fill = "#555";
      al.italic = true;
      al.anchor = "middle";
      const svg::Point c = placer.place(pending_axis_label.first, pending_axis_label.second,
                                        svg::text_width(lab, 12), 12);
      doc.text({c.x, c.y + 4}, lab, al, "rotation-axis-label");
    }

    // Caption: what this step is, and the lock policy's choice.
    svg::TextStyle cap;
    cap.size = 12.5;
    cap.fill = "#333";
    std::string caption = "frame " + std::to_string(k) + " (faded) → frame " + std::to_string(k + 1) + " (solid)";
    doc.text({x0 + 16, top + panel_h - 12}, caption, cap, "step-caption");
    if (sol.gimbal_lock && k == zeroed) {
      svg::TextStyle warn;
      warn.size = 12.5;
      warn.bold = true;
      warn.fill = "#a05a00";
      doc.text({x0 + 16, top + 58}, greek[ku] + std::string(" = 0: set by the lock policy (") + o.gimbal_policy + ")",
               warn, "lock-policy-note");
    }
    doc.end_group();
  }

  double y = text_top;
  if (sol.gimbal_lock) {
    draw_note_box(doc, margin + 4, y, W - 2 * margin - 8, lock_lines, 13, "gimbal-lock");
    y += lock_h;
  }
  svg::TextStyle t;
  t.size = text_size;
  doc.text({margin + 5, y + 4}, "Input  " + input_text(r.in, r.values, o.deg), t, "input", "input");
  y += 26;
  svg::TextStyle grey = t;
  grey.fill = "#444";
  doc.text({margin + 5, y},
           "Decomposition  " + std::string(greek[0]) + " = " + angle_text(ang[0], o.deg) + ",  " + greek[1] + " = " +
               angle_text(ang[1], o.deg) + ",  " + greek[2] + " = " + angle_text(ang[2], o.deg) + "   (frame 3 = B)",
           grey, "decomposition");
  y += 14;
  draw_matrix(doc, {margin + 5, y}, r.rot.R_AB.matrix(), text_size);
  svg::TextStyle small = grey;
  small.size = 11;
  small.fill = "#666";
  doc.text({margin + 5, H - 12},
           "Orthographic view from azimuth " + fixed(view_az, 0) + "°, elevation " + fixed(view_el, 0) +
               "° (z up); x red, y green, z blue; dashed: the axis turned about; arc: the angle, in its direction.",
           small, "projection");
  return doc.str();
}

// The sequence --steps names, written SEQ or euler-SEQ. Messages quote the argument as typed.
EulerSequence steps_sequence(const std::string& typed) {
  const std::string advice = "--steps takes an Euler sequence, written SEQ or euler-SEQ (e.g. ZYX, zxz, XYZ)";
  constexpr std::string_view prefix = "euler-";
  const std::string seq = typed.compare(0, prefix.size(), prefix) == 0 ? typed.substr(prefix.size()) : typed;
  const Representation::LookupResult format = Representation::lookup(typed);
  if (format.status == Representation::Lookup::found && format.representation.kind() != RepresentationKind::euler)
    throw usage_error("--steps: '" + typed + "' is a format, not an Euler sequence; " + advice +
                      (format.representation.kind() == RepresentationKind::rpy
                           ? " (rpy's angles are those of ZYX, reversed: --steps ZYX)"
                           : ""));
  try {
    return EulerSequence(seq);
  } catch (const invalid_euler_sequence& e) {
    // The library's reason, without its lead (which quotes the sequence without "euler-").
    std::string reason = e.message();
    const std::string lead = "\"" + seq + "\" is not an Euler sequence: ";
    if (reason.compare(0, lead.size(), lead) == 0) reason.erase(0, lead.size());
    throw usage_error("--steps: '" + typed + "' is not an Euler sequence: " + reason + ". " + advice);
  }
}

void run_draw(const DrawOptions& o, const Context& ctx) {
  const PictureOutput output{o.out, o.png};
  output.check();
  const bool steps = o.steps_given;
  const EulerSequence seq = steps ? steps_sequence(o.steps) : EulerSequence("ZYX");
  const ReadRotation r = read_input(o);
  if (r.report.projected)
    ctx.err << "rotkit: note: --project replaced the matrix by its nearest rotation R, moving it by ‖M − R‖_F = "
            << shortest(r.report.frobenius_distance) << "\n";
  if (r.report.normalized) ctx.err << "rotkit: note: --normalize divided by the norm " << shortest(r.report.input_norm) << "\n";
  const std::string text = steps ? draw_steps(r, o, seq) : draw_single(r, o);
  output.write(text, ctx.out);
}

const char* const draw_footer = R"(
The picture (SVG 1.1, self-contained: no scripts, no external references, no fonts to load):
  frame A (faded) and frame B = the columns of R_AB (solid), x red, y green, z blue, under an
  orthographic view from azimuth 35° (measured from +x towards +y) and elevation 25°, z up:
  a point p of A is drawn at X = X0 + s (p · r), Y = Y0 − s (p · u) (SVG pixels, y down), with
  r = (−sin 35°, cos 35°, 0), u = (−sin 25° cos 35°, −sin 25° sin 35°, cos 25°), and s = 150 px
  for a unit axis (100 px in the --steps panels). Underneath: the input as given and R_AB.
  The --steps panels use the same view unless one of their arcs would be seen nearly edge-on;
  then the view from a short list (azimuth 5°-80°, elevation 15°-35°) that shows every arc
  best, and the picture states the view it used.
  Numbers in the picture are rounded to 4 decimals (`rotkit convert` prints them exactly).

--steps euler-SEQ (or just SEQ): the decomposition of R_AB into SEQ (canonical angles, as
  `rotkit convert --to euler-SEQ` gives them), one panel per elementary rotation: the frame
  before (faded) and after (solid), the axis turned about (dashed: for an intrinsic, upper-case
  sequence the moving axis of the frame before, x′ y′ z′ ...; for an extrinsic one the fixed axis
  of A) and the angle as an arc whose arrowhead shows the direction. The angles are called α, β,
  γ in the order SEQ is written. At gimbal lock the picture says so and names the angle that
  --gimbal-policy set to 0 (zero-first, the default, or zero-third).

Output: -o NAME.svg writes the SVG (default: standard output); --png also writes NAME.png;
  -o NAME.png writes only the PNG. PNGs are made by rsvg-convert (Debian/Ubuntu package
  librsvg2-bin) or the program in $ROTKIT_SVG_TO_PNG (called as PROGRAM -f png -o OUT IN),
  on scratch files in $TMPDIR (or /tmp).

%OUTPUT_FILES%

Formats, units, input checks: as `rotkit convert --help` (the same parser and messages).

Exit codes: 0 ok, 2 usage error, 3 invalid input, 4 writing failed: a file cannot be written,
  or PNG asked for and the converter is missing or failed (an SVG file asked for is kept).

Examples:
  rotkit draw --from euler-ZYX --deg -o frame.svg 30 45 60
  rotkit draw --from quat-wxyz -o frame.png 0.9238795325112867 0 0 0.3826834323650898
  rotkit draw --from euler-ZYX --deg --steps euler-ZYX -o steps.svg --png 30 45 60
  rotkit draw --from euler-ZYX --deg --steps euler-xyz -o extrinsic.svg 30 45 60
  rotkit draw --from rpy --deg --steps ZYX -o lock.svg 10 90 20
  rotkit draw --from matrix --project -- 0.866 -0.5 0 0.5 0.866 0 0 0 1 > frame.svg)";

}  // namespace

void register_draw(CLI::App& app, const Context& ctx) {
  auto opts = std::make_shared<DrawOptions>();
  CLI::App* sub = app.add_subcommand("draw", "Draw a rotation as an SVG picture (frames, Euler steps)");
  restores_values(sub->add_option("--from", opts->from, "Input format, as for convert (e.g. euler-ZYX, quat-wxyz)")->required());
  sub->add_flag("--deg", opts->deg, "Angles in degrees: the input values and the picture's text");
  CLI::Option* steps = sub->add_option("--steps", opts->steps,
                                       "Draw the decomposition into this Euler sequence, one panel per rotation "
                                       "(SEQ or euler-SEQ, e.g. ZYX, zxz)");
  restores_values(steps);
  restores_values(sub->add_option("-o,--output", opts->out, "Output file: NAME.svg, NAME.png, or - for stdout (default)"));
  sub->add_flag("--png", opts->png, "Also write a PNG beside the SVG (needs rsvg-convert)");
  sub->add_flag("--project", opts->project, "Matrix input: use the nearest rotation (as convert)");
  sub->add_flag("--normalize", opts->normalize, "Quaternion or axis-angle input: divide by the norm (as convert)");
  CLI::Option* policy = sub->add_option("--gimbal-policy", opts->gimbal_policy,
                                        "--steps at gimbal lock: set the first (default) or the third angle to 0");
  restores_values(policy);
  policy->check(CLI::IsMember({"zero-first", "zero-third"}))->capture_default_str();
  restores_values(sub->add_option("values", opts->values, "The input numbers (negative numbers work with or without '--')"));
  std::string footer = draw_footer;
  const std::string files = "%OUTPUT_FILES%";
  footer.replace(footer.find(files), files.size(), output_file_help);
  sub->footer(footer);
  sub->callback([opts, ctx, steps] {
    opts->steps_given = steps->count() > 0;
    run_draw(*opts, ctx);
  });
}

}  // namespace rotkit::cli
