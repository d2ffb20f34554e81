// rotkit command-line tool — `rotkit draw --steps euler-SEQ`: the decomposition of R_AB into
// SEQ (the library's extraction, CONVENTIONS §2), one panel per elementary rotation: the frame
// before (faded) and after (solid), the axis turned about (dashed) and the angle as an arc
// with an arrowhead over a light wedge. The frames are composed by RotationMatrix's product
// (intrinsic F_k = F_{k-1} R_a(θ_k), extrinsic F_k = R_a(θ_k) F_{k-1}).
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <rotkit/angles.hpp>
#include <rotkit/conversion.hpp>
#include <rotkit/rotation_matrix.hpp>

#include "common.hpp"
#include "draw.hpp"
#include "draw_scene.hpp"
#include "svg.hpp"

namespace rotkit::cli::draw {
namespace {

/// The library's rotation by `t` radians about coordinate axis `axis` (0 = x, 1 = y, 2 = z).
RotationMatrix<double> about_axis(int axis, double t) {
  return axis == 0 ? RotationMatrix<double>::Rx(t) : axis == 1 ? RotationMatrix<double>::Ry(t) : RotationMatrix<double>::Rz(t);
}

}  // namespace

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
  std::array<RotationMatrix<double>, 4> F;  // F[0]: the identity, frame A
  for (int k = 0; k < 3; ++k) {
    const RotationMatrix<double> Rk = about_axis(seq.axis(k), ang[static_cast<size_t>(k)]);
    F[static_cast<size_t>(k + 1)] = intrinsic ? F[static_cast<size_t>(k)] * Rk : Rk * F[static_cast<size_t>(k)];
  }

  // The view: the default (azimuth 35°, elevation 25°) unless an arc would be seen nearly
  // edge-on; then the candidate view that shows the flattest arc best.
  std::array<Vec3, 3> turn_axes;
  for (int k = 0; k < 3; ++k)
    turn_axes[static_cast<size_t>(k)] = intrinsic ? F[static_cast<size_t>(k)].col(seq.axis(k)) : Vec3::Unit(seq.axis(k));
  Projection view;
  double view_az = 35, view_el = 25;  // degrees, for the picture's text
  {
    double best = -1;
    for (const double el : {25.0, 35.0, 15.0})
      for (const double az : {35.0, 50.0, 20.0, 65.0, 5.0, 80.0}) {
        Projection c;
        c.az = deg_to_rad(az);
        c.el = deg_to_rad(el);
        double worst = 1;
        for (int k = 0; k < 3; ++k)
          if (std::fabs(ang[static_cast<size_t>(k)]) > 1e-9)
            worst = std::min(worst, std::fabs(turn_axes[static_cast<size_t>(k)].dot(c.toward())));
        const double score = std::min(worst, 0.4) - 0.0005 * (std::fabs(az - 35) + std::fabs(el - 25));
        if (score > best) {
          best = score;
          view = c;
          view_az = az;
          view_el = el;
        }
      }
  }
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
    const RotationMatrix<double>& before = F[ku];
    const RotationMatrix<double>& after = F[ku + 1];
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
    const Vec3 a = intrinsic ? before.col(ax) : Vec3::Unit(ax);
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
      const int n = std::max(8, static_cast<int>(std::fabs(theta) / pi<double>() * 64));
      for (int m = 0; m <= n; ++m) {
        const double t = theta * m / n;
        // Intrinsic: the turn about the moving axis, R_A(t) = F R_a(t) F⁻¹; extrinsic: R_a(t).
        const RotationMatrix<double> Rt = intrinsic ? before * about_axis(ax, t) * before.inverse() : about_axis(ax, t);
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
  draw_matrix(doc, {margin + 5, y}, r.rot.R_AB, text_size);
  svg::TextStyle small = grey;
  small.size = 11;
  small.fill = "#666";
  doc.text({margin + 5, H - 12},
           "Orthographic view from azimuth " + fixed_text(view_az, 0) + "°, elevation " + fixed_text(view_el, 0) +
               "° (z up); x red, y green, z blue; dashed: the axis turned about; arc: the angle, in its direction.",
           small, "projection");
  return doc.str();
}

// The sequence --steps names, written SEQ or euler-SEQ. Messages quote the argument as typed.

}  // namespace rotkit::cli::draw
