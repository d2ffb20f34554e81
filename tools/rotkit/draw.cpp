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
//
// Files: draw.cpp (the command line, reading the rotation, the single picture), draw_steps.cpp
// (the --steps panels), draw_scene.hpp (projection, labels, frames, text blocks; the
// projection's formula is written there and in --help).
#include "draw.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <rotkit/axis_angle.hpp>
#include <rotkit/conversion.hpp>
#include <rotkit/representation.hpp>
#include <rotkit/rotation_matrix.hpp>

#include "common.hpp"
#include "draw_scene.hpp"
#include "output_file.hpp"
#include "svg.hpp"

namespace rotkit::cli {
namespace draw {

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

namespace {

// The rotation as angle about axis, for a caption line.
// The library's log (θ in [0, π], at π the axis of the canonical quaternion, CONVENTIONS §4).
std::string axis_angle_text(const RotationMatrix<double>& R_AB, bool deg) {
  const AxisAngle<double> aa = AxisAngle<double>::from_rotation_matrix(R_AB);
  if (std::fabs(aa.angle()) < 1e-12) return "no rotation (the identity)";
  const Vec3& n = aa.axis();
  return "a turn of " + angle_text(aa.angle(), deg) + " about the axis (" + fixed_text(n.x(), 3) + ", " +
         fixed_text(n.y(), 3) + ", " + fixed_text(n.z(), 3) + ") of A";
}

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

}  // namespace

// ---- the single picture -----------------------------------------------------------------------

std::string draw_single(const ReadRotation& r, const DrawOptions& o) {
  const RotationMatrix<double>& R = r.rot.R_AB;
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
  draw_frame(doc, P, RotationMatrix<double>(), {"frame-A", "A", true, true, 1}, placer, labels);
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
             r.report.projected ? "--project: the nearest rotation, " + fixed_text(r.report.frobenius_distance, 6) +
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

namespace {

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
}  // namespace draw

void register_draw(CLI::App& app, const Context& ctx) {
  using namespace draw;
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