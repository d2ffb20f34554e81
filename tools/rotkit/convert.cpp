// rotkit convert: one rotation, given in one representation, printed in others.
//
//   rotkit convert --from FORMAT --to FORMAT[,FORMAT...] [--deg] [--json] VALUES...
//
// Parse the arguments, call the conversion engine (rotkit/conversion.hpp: the table of
// representations, their validation, repairs, conversion paths and messages), print. The
// formats, their value counts, layouts, headings and help texts all come from the library's
// table (rotkit/representation.hpp).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <rotkit/conversion.hpp>
#include <rotkit/representation.hpp>

#include "common.hpp"

namespace rotkit::cli {

/// The one place where the --gimbal-policy text becomes the library's policy.
GimbalLockPolicy gimbal_policy(const std::string& text) {
  return text == "zero-third" ? GimbalLockPolicy::zero_third : GimbalLockPolicy::zero_first;
}

Representation parse_format(const std::string& name, const std::string& flag) {
  const Representation::LookupResult r = Representation::lookup(name);
  if (r.status == Representation::Lookup::found) return r.representation;
  if (r.status == Representation::Lookup::invalid_sequence)
    throw usage_error(flag + ": '" + name + "' is not a valid format: " + r.message);
  const bool to = flag == "--to";
  if (name.empty())
    throw usage_error(flag + ": empty format name; expected one of " + representation_names() + (to ? ", all" : ""));
  throw usage_error(flag + ": unknown format '" + name + "'; expected one of " + representation_names() +
                    (to ? ", or all" : ""));
}

std::vector<Representation> parse_outputs(const std::string& to) {
  std::vector<Representation> out;
  const auto add = [&out](const Representation& f) {
    if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);  // a repeated name is printed once
  };
  for (const std::string& item : split_commas(to)) {
    if (item.empty()) throw usage_error("--to: empty format name in '" + to + "' (formats are separated by single commas)");
    if (item == "all") {
      for (const Representation& f : Representation::all()) add(f);
    } else {
      add(parse_format(item, "--to"));
    }
  }
  return out;
}

bool named_explicitly(const std::string& to, const Representation& f) {
  for (const std::string& item : split_commas(to))
    if (item != "all" && Representation::lookup(item).status == Representation::Lookup::found &&
        Representation::lookup(item).representation == f)
      return true;
  return false;
}

namespace {

struct ConvertOptions {
  std::string from;
  std::string to;
  bool deg = false;
  bool json = false;
  bool project = false;
  bool normalize = false;
  bool inverse = false;
  bool angles_by_axis = false;
  std::string gimbal_policy = "zero-first";
  std::vector<std::string> values;
};

// ---- human-readable table --------------------------------------------------------------

struct Row {
  std::string label;
  std::vector<double> numbers;
  std::string text;  // shown after the numbers (or alone)
};
struct Block {
  std::string title;
  std::vector<Row> rows;
};

// Numbers are aligned on their decimal point (or exponent) column by column.
std::string render(const Block& b) {
  size_t label_w = 0, ncols = 0;
  for (const Row& r : b.rows) {
    label_w = std::max(label_w, r.label.size());
    ncols = std::max(ncols, r.numbers.size());
  }
  std::vector<size_t> int_w(ncols, 0), frac_w(ncols, 0);
  const auto split = [](const std::string& s) {
    const auto p = s.find_first_of(".e");
    return p == std::string::npos ? std::make_pair(s, std::string()) : std::make_pair(s.substr(0, p), s.substr(p));
  };
  for (const Row& r : b.rows)
    for (size_t j = 0; j < r.numbers.size(); ++j) {
      const auto [ip, fp] = split(shortest(r.numbers[j]));
      int_w[j] = std::max(int_w[j], ip.size());
      frac_w[j] = std::max(frac_w[j], fp.size());
    }
  std::string out = b.title + "\n";
  for (const Row& r : b.rows) {
    std::string line = "  ";
    if (label_w) line += r.label + std::string(label_w - r.label.size(), ' ') + "  ";
    for (size_t j = 0; j < r.numbers.size(); ++j) {
      const auto [ip, fp] = split(shortest(r.numbers[j]));
      line += std::string(int_w[j] - ip.size(), ' ') + ip + fp + std::string(frac_w[j] - fp.size(), ' ');
      if (j + 1 < r.numbers.size()) line += "  ";
    }
    line += r.text;
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

struct Output {
  Representation format;
  RepresentationValues<double> result;
  std::string undefined;  ///< non-empty: no value at this rotation (why), shown as null / undefined
  std::vector<double> values() const { return {result.values.begin(), result.values.begin() + result.count}; }
  std::vector<double> alternate() const { return {result.alternate.begin(), result.alternate.end()}; }
};

Block block_of(const Output& o, const ConversionOptions& options) {
  const Representation& f = o.format;
  const std::vector<double> v = o.values();
  Block b{f.heading(options.degrees), {}};
  if (!o.undefined.empty()) {
    b.rows = {{"", {}, "undefined: " + o.undefined}};
  } else if (f.has_euler_solution()) {
    const std::string lock = o.result.gimbal_lock ? "yes (only the " + f.lock_pair() + " sum or difference is defined; " +
                                                        f.zeroed_at_lock(options.policy) + " set to 0)"
                                                  : "no";
    b.rows = {{"angles", v, ""}, {"alternate", o.alternate(), ""}, {"gimbal lock", {}, lock}};
  } else if (f.kind() == RepresentationKind::matrix) {
    b.rows = {{"", {v[0], v[1], v[2]}, ""}, {"", {v[3], v[4], v[5]}, ""}, {"", {v[6], v[7], v[8]}, ""}};
  } else if (f.kind() == RepresentationKind::axis_angle) {
    b.rows = {{"axis", {v[0], v[1], v[2]}, ""}, {std::string("angle (") + (options.degrees ? "deg" : "rad") + ")", {v[3]}, ""}};
  } else {
    b.rows = {{"", v, ""}};
  }
  return b;
}

// ---- the subcommand --------------------------------------------------------------------

void run_convert(const ConvertOptions& o, const Context& ctx) {
  if (o.from == "all") throw usage_error("--from: 'all' is an output format only; give one input format");
  const Representation in = parse_format(o.from, "--from");
  const std::vector<Representation> outs = parse_outputs(o.to);
  ConversionOptions options{o.deg, o.normalize, o.project, gimbal_policy(o.gimbal_policy)};
  options.inverse = o.inverse;
  options.angles_by_axis = o.angles_by_axis;

  ConversionDiagnostic<double> diag;
  diag.status = check_request(in, o.values.size(), options);
  diag.value_count = o.values.size();
  if (diag.status != ConversionStatus::ok) throw usage_error(conversion_message(in, diag));
  std::vector<double> v;
  for (size_t n = 0; n < o.values.size(); ++n) v.push_back(parse_number(o.values[n], "value " + std::to_string(n + 1)));

  ConvertedRotation<double> rot;
  ConversionReport<double> report;
  if (try_read_rotation(in, v.data(), v.size(), options, rot, report, &diag) != ConversionStatus::ok)
    throw invalid_input_error(conversion_message(in, diag));
  std::vector<Output> results;
  for (const Representation& f : outs) {
    Output r{f, {}, {}};
    const ConversionStatus s = try_write_rotation(f, rot, options, r.result, &diag);
    if (s == ConversionStatus::singular && !named_explicitly(o.to, f)) {
      r.undefined = conversion_message(f, diag);
    } else if (s != ConversionStatus::ok) {
      throw invalid_input_error(conversion_message(f, diag));
    }
    results.push_back(std::move(r));
  }
  const std::string normalized_what = in.is_quaternion() ? "quaternion" : "axis";

  if (o.json) {
    JsonObject doc(/*one_member_per_line=*/true);
    for (const Output& r : results) {
      if (!r.undefined.empty()) {
        doc.add(r.format.name(), "null");
      } else if (r.format.kind() == RepresentationKind::euler) {
        doc.add(r.format.name(), JsonObject()
                                     .add("angles", json_array(r.values()))
                                     .add("gimbal_lock", r.result.gimbal_lock ? "true" : "false")
                                     .add("alternate", json_array(r.alternate()))
                                     .str());
      } else {
        doc.add(r.format.name(), json_array(r.values()));
      }
    }
    if (report.projected)
      doc.add("projection", JsonObject()
                                .add("frobenius_distance", json_number(report.frobenius_distance))
                                .add("max_entry_change", json_number(report.max_entry_change))
                                .str());
    if (report.normalized)
      doc.add("normalization", JsonObject().add(normalized_what + "_norm", json_number(report.input_norm)).str());
    ctx.out << doc.str() << "\n";
  } else {
    if (report.projected)
      ctx.err << "rotkit: note: --project replaced the matrix by its nearest rotation R, moving it by "
              << "‖M − R‖_F = " << shortest(report.frobenius_distance) << " (largest entry change "
              << shortest(report.max_entry_change) << ")\n";
    if (report.normalized)
      ctx.err << "rotkit: note: --normalize divided the " << normalized_what << " by its norm "
              << shortest(report.input_norm) << "\n";
    std::string text;
    for (const Output& r : results) text += (text.empty() ? "" : "\n") + render(block_of(r, options));
    ctx.out << text;
  }
}

// The Formats section of the help, from the library's table.
std::string formats_help() {
  std::string out = "Formats (--from takes one; --to takes a comma-separated list):\n";
  const auto item = [&out](const std::string& name, std::string_view help) {
    out += "  " + name + std::string(name.size() < 12 ? 12 - name.size() : 1, ' ');
    for (const char c : help) out += c == '\n' ? std::string("\n") + std::string(14, ' ') : std::string(1, c);
    out += "\n";
  };
  for (const RepresentationFamily& f : representation_families()) {
    item(std::string(f.name), f.help);
    if (f.kind == RepresentationKind::quat_xyzw)
      for (const RepresentationFamily& j : jpl_representations()) item(std::string(j.name), j.help);
  }
  std::string all = "(--to only) ", seqs;
  int n_seq = 0;
  for (const Representation& r : Representation::all()) {
    if (r.kind() != RepresentationKind::euler) {
      all += r.name() + ", ";
    } else {
      seqs += (n_seq == 0 ? "" : n_seq == 8 ? "\n" : " ") + r.sequence().to_string();
      ++n_seq;
    }
  }
  all.erase(all.size() - 2);
  item("all", all + ", then\neuler-SEQ for all " + std::to_string(n_seq) + " sequences in the order " + seqs);
  return out;
}

const char* const convert_footer_rest = R"(
Units: radians, or degrees with --deg for every angle in and out: Euler and rpy angles, the
  axis-angle angle and the length of a rotation vector (as scipy's degrees=True).

Outputs:
  quaternions are canonical: w >= 0 (at w = 0 the first non-zero of x, y, z is > 0).
  rotvec has length (= angle) in [0, 180°]; axis-angle has angle in [0, 180°] and axis x
  for the identity.
  Euler angles: first and third in (-180°, 180°]; middle in [-90°, 90°] (Tait-Bryan) or
  [0, 180°] (proper Euler). 'alternate' is the other solution for the same rotation. At
  gimbal lock (middle angle ±90° Tait-Bryan, 0 or 180° proper) only the sum or difference
  of the outer angles is defined: by default the first angle is set to 0 (the lecture's
  and Craig's choice); --gimbal-policy zero-third sets the third to 0 (scipy's choice).
  Either way the angles reproduce the rotation exactly. rpy at pitch ±90° sets yaw to 0.
  Numbers are printed in shortest round-trip form: reading them back gives the same doubles.
  mrp has |p| <= 1 (angle <= 180°; the shadow -p/|p|² of a longer p is the same rotation).
  gibbs is infinite at 180°: --to gibbs refuses such a rotation (exit 3); within --to all it
  is printed as undefined (JSON null).
  --json prints one object: each requested format name (as typed) maps to an array of
  numbers (matrix: 9, row-major), except euler-SEQ, which maps to
  {"angles": [a, b, c], "gimbal_lock": true|false, "alternate": [a, b, c]}; with
  --project it adds "projection": {"frobenius_distance": d, "max_entry_change": e}, with
  --normalize "normalization": {"quaternion_norm"|"axis_norm": n}.

%READING%

Input checks (never repaired silently):
  matrix: max|MᵀM - I| <= 2.8e-14 and det > 0, else refused with the measured defect;
    --project uses the nearest rotation (orthogonal polar factor) and reports how far it
    moved (on stderr, or in the JSON). A reflection (det < 0) is refused even then.
  quaternion: | |q| - 1 | <= 2.8e-14, else refused; --normalize divides by |q|.
  axis-angle: the axis must have unit length (same tolerance), or pass --normalize.
  A zero quaternion or axis, NaN, Inf and non-numbers are always refused.
  Negative values work with or without '--' before them.

Exit codes: 0 ok, 2 usage error (unknown format or option, wrong number of values, not a
  number), 3 invalid input (not a rotation, non-unit quaternion or axis, NaN/Inf).

Examples:
  rotkit convert --from euler-ZYX --to matrix,quat-wxyz --deg 30 45 60
  rotkit convert --from euler-ZYX --to all --deg -- 30 45 60
  rotkit convert --from quat-wxyz --to rpy,rotvec --deg 0.9238795325112867 0 0 0.3826834323650898
  rotkit convert --from quat-xyzw --to euler-zyz --json -0.5 0.5 -0.5 0.5
  rotkit convert --from rotvec --to mrp,gibbs 0 0 1.5707963267948966
  rotkit convert --from matrix --to quat-xyzw 0 -1 0 1 0 0 0 0 1
  rotkit convert --from matrix --to euler-ZYX --deg --project 0.866 -0.5 0 0.5 0.866 0 0 0 1
  rotkit convert --from axis-angle --to matrix --deg --normalize 1 1 0 90
  rotkit convert --from rpy --to euler-ZYX --deg --gimbal-policy zero-third 10 90 20
  rotkit convert --from euler-XYZ --to quat-xyzw --deg --angles-by-axis 10 20 30   (three.js Euler(x, y, z, 'XYZ'))
  rotkit convert --from quat-xyzw-jpl --to quat-xyzw 0 0 0.3826834323650898 0.9238795325112867
  rotkit convert --from matrix --inverse --to rpy --deg 0 1 0 -1 0 0 0 0 1)";

}  // namespace

// Shared with `rotkit batch` (common.hpp).
const char* const reading_help = R"(Reading other programs' conventions (CONVENTIONS §5b; input only, the outputs are rotkit's):
  --inverse         the values describe R_BA = R_ABᵀ, the inverse rotation: a passive rotation,
                    a "world in body" or transposed matrix, a column-major matrix; R_AB is read.
  --angles-by-axis  Tait-Bryan euler-SEQ: the three angles are about x, y and z in that order,
                    whatever SEQ is (three.js Euler(x, y, z, order), Blender, Unity); rotkit's
                    own order is the order SEQ is written. Refused (exit 2) for proper Euler
                    sequences (they repeat an axis) and for every other format (rpy's roll,
                    pitch, yaw are about x, y, z already).
  quat-wxyz-jpl, quat-xyzw-jpl  JPL quaternions (i j k = +1): the same numbers are the Hamilton
                    quaternion of R_BA, so quat-xyzw-jpl = quat-xyzw --inverse. As --to formats
                    they write the JPL quaternion of the rotation; 'all' does not include them.
  'rotkit identify' finds which of these (and which sequence, unit, order) a data set uses.)";

void register_convert(CLI::App& app, const Context& ctx) {
  auto opts = std::make_shared<ConvertOptions>();
  CLI::App* sub = app.add_subcommand("convert", "Convert one rotation between representations");
  restores_values(sub->add_option("--from", opts->from, "Input format (see Formats below; not 'all')")->required());
  restores_values(
      sub->add_option("--to", opts->to, "Output formats, comma-separated (e.g. matrix,euler-ZYX), or 'all'")->required());
  sub->add_flag("--deg", opts->deg, "Angles in degrees, in and out (Euler, rpy, axis-angle angle, rotvec length)");
  sub->add_flag("--json", opts->json, "Print one JSON object instead of the table");
  sub->add_flag("--project", opts->project,
                "Matrix input: use the nearest rotation instead of refusing a non-orthonormal matrix, and report how far it moved");
  sub->add_flag("--normalize", opts->normalize,
                "Quaternion or axis-angle input: divide the quaternion or the axis by its norm instead of refusing it");
  sub->add_flag("--inverse", opts->inverse,
                "The input values describe the inverse rotation R_BA (passive, transposed, world-in-body); read R_AB");
  sub->add_flag("--angles-by-axis", opts->angles_by_axis,
                "Tait-Bryan euler-SEQ input: the angles are given about x, y, z (three.js, Blender, Unity), "
                "not in the order SEQ is written");
  CLI::Option* policy = sub->add_option("--gimbal-policy", opts->gimbal_policy,
                                        "At gimbal lock set the first (default) or the third Euler angle to 0");
  restores_values(policy);
  policy->check(CLI::IsMember({"zero-first", "zero-third"}))->capture_default_str();
  restores_values(sub->add_option("values", opts->values, "The input numbers (negative numbers work with or without '--')"));
  std::string rest = convert_footer_rest;
  const std::string marker = "%READING%";
  rest.replace(rest.find(marker), marker.size(), reading_help);
  sub->footer(formats_help() + rest);
  sub->callback([opts, ctx] { run_convert(*opts, ctx); });
}

}  // namespace rotkit::cli
