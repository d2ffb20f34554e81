// rotkit command-line tool — the pieces of `rotkit draw`'s pictures (draw.cpp, draw_steps.cpp):
// the projection of frame A onto the page, labels placed so that they do not overlap, the
// arrows of a frame, the floor ellipse, the matrix and note blocks under a picture.
//
// Projection (documented in `rotkit draw --help`, recomputed by tests/cli/test_draw_cli.py):
// orthographic, looking at the origin from azimuth `az` (from +x towards +y) and elevation
// `el` (above the xy-plane), z up. A point p of frame A lands at
//   X = X0 + s (p · e_right),  Y = Y0 − s (p · e_up)   (SVG pixels, y down)
// with e_right = (−sin az, cos az, 0), e_up = (−sin el cos az, −sin el sin az, cos el).
// The rotations drawn are the library's (RotationMatrix, CONVENTIONS §1): a frame's axes in
// A are the columns of its R_AB. Nothing here computes a rotation.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <rotkit/angles.hpp>
#include <rotkit/rotation_matrix.hpp>

#include "svg.hpp"

namespace rotkit::cli::draw {

using Vec3 = Eigen::Vector3d;

/// Axis colours and letters: x red, y green, z blue.
inline const std::array<const char*, 3> axis_color = {"#d62728", "#2ca02c", "#1f77b4"};
inline const std::array<const char*, 3> axis_letter = {"x", "y", "z"};
/// The names of the three Euler angles, in the order the sequence is written.
inline const std::array<const char*, 3> greek = {"α", "β", "γ"};

/// An angle (radians) in the user's unit for picture text: "30°" or "0.5236 rad" (4 decimals).
std::string angle_text(double rad, bool deg);
/// n primes: "", "′", "′′", ... (the frames after each step of a decomposition).
std::string primes(int n);

/// The orthographic view (see the file comment); angles in radians.
struct Projection {
  double az = deg_to_rad(35.0), el = deg_to_rad(25.0);
  double scale = 150;  ///< px per unit length
  svg::Point origin{0, 0};
  Vec3 right() const;
  Vec3 up() const;
  /// Towards the viewer: larger = nearer.
  Vec3 toward() const;
  svg::Point operator()(const Vec3& p) const;
  double depth(const Vec3& p) const { return p.dot(toward()); }
};

/// An axis-aligned box on the page (px).
struct Box {
  double x0, y0, x1, y1;
  double overlap(const Box& o) const;
};

/// Places labels near anchors, each at the candidate position that overlaps the labels
/// already placed and the drawn segments least (greedy, in the order of placement).
class LabelPlacer {
 public:
  explicit LabelPlacer(Box area) : area_(area) {}
  void add_segment(svg::Point a, svg::Point b) { segments_.push_back({a, b}); }
  void block(const Box& b) { boxes_.push_back(b); }
  /// The centre for a label of w × h px near `anchor`, preferably along `dir` (unit, screen).
  svg::Point place(svg::Point anchor, svg::Point dir, double w, double h);

 private:
  Box area_;
  std::vector<Box> boxes_;
  std::vector<std::pair<svg::Point, svg::Point>> segments_;
};

/// How a frame is drawn.
struct FrameStyle {
  std::string id;         ///< group id, e.g. "frame-B"
  std::string name;       ///< subscript or primes: "A", "B", "′", ...
  bool subscript = true;  ///< name as subscript (x_B), or appended (x′)
  bool faded = false;
  double length = 1;  ///< arrow length in units of the projection scale
};

/// The screen direction from a to b (up when they coincide).
svg::Point unit_dir(svg::Point a, svg::Point b);

/// An axis label waiting to be placed (after every arrow is drawn).
struct PendingLabel {
  svg::Point anchor, dir;
  int axis;
  FrameStyle style;
};

/// Draws the three axes of the frame whose axes in A are the columns of `R_AF` (far ones
/// first), and queues their labels.
void draw_frame(svg::Document& doc, const Projection& P, const RotationMatrix<double>& R_AF, const FrameStyle& f,
                LabelPlacer& placer, std::vector<PendingLabel>& labels);
/// Places and draws the queued labels, the solid frames' first.
void draw_labels(svg::Document& doc, LabelPlacer& placer, const std::vector<PendingLabel>& labels, double size);
/// The projected circle of A's xy-plane of `radius` (a faint ellipse: the eye reads it as the floor).
void draw_floor(svg::Document& doc, const Projection& P, double radius);
/// The matrix R_AB as three rows, each entry coloured by its column (= the axis of B it
/// belongs to), 4 decimals. Returns the height used.
double draw_matrix(svg::Document& doc, svg::Point at, const RotationMatrix<double>& R_AB, double size);
/// A framed note (the first line bold) of `lines` at (x, y), `w` wide.
void draw_note_box(svg::Document& doc, double x, double y, double w, const std::vector<std::string>& lines,
                   double size, const std::string& id);
/// The height draw_note_box uses for `lines` lines.
double note_box_height(std::size_t lines, double size);

}  // namespace rotkit::cli::draw
