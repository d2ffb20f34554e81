// rotkit identify: which convention produced a set of rotations (rotkit/identify.hpp).
//
//   rotkit identify --known FORMAT --unknown FAMILY [--deg] [--tolerance T] [--frames] [--json]
//                   [-- KNOWN_VALUES... UNKNOWN_VALUES...]
//   rotkit identify --known FORMAT --unknown FAMILY [--known-columns C,...] [--unknown-columns C,...]
//                   [--delimiter ,|tab] [--no-header] [IN]
//
// One pair on the command line, or many as the rows of a CSV / TSV file (read as `rotkit batch`
// reads it: csv.hpp). This file parses, hands the numbers and the texts they were typed as (the
// tolerance comes from their digits) to the library's identify(), and prints its answer: the
// hypotheses, residuals, classes, words and convert arguments are all the library's.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <rotkit/identify.hpp>
#include <rotkit/representation.hpp>

#include "common.hpp"
#include "csv.hpp"
#include "row_convert.hpp"

namespace rotkit::cli {
namespace {

struct IdentifyOptionsCli {
  std::string known, unknown;
  bool deg = false;
  std::string tolerance;
  bool frames = false;
  bool json = false;
  std::string known_columns, unknown_columns;
  std::string delimiter = ",";
  bool no_header = false;
  std::vector<std::string> values;  // the values of one pair, or one input file
};

/// The pairs as identify() takes them, and the texts their numbers were read from.
struct Pairs {
  std::vector<double> known, unknown;
  std::vector<std::string> known_text, unknown_text;
  std::size_t n = 0;
};

/// A CSV field as the number text it holds: quotes and the spaces around it removed.
std::string number_text(std::string_view raw) {
  const auto blank = [](char c) { return c == ' ' || c == '\t'; };
  while (!raw.empty() && blank(raw.front())) raw.remove_prefix(1);
  while (!raw.empty() && blank(raw.back())) raw.remove_suffix(1);
  if (raw.size() >= 2 && raw.front() == '"' && raw.back() == '"') return csv::unquote(raw);
  return std::string(raw);
}

/// The unknown's value columns: --unknown-columns, or the `count` columns after the known ones.
std::vector<std::size_t> unknown_columns(const std::string& columns, std::size_t count, std::size_t after,
                                         const csv::Header& header, IdentifyFamily family) {
  if (columns.empty()) {
    std::vector<std::size_t> cols;
    for (std::size_t j = 0; j < count; ++j) cols.push_back(after + j);
    if (header.present && header.names.size() < after + count)
      throw usage_error("--unknown " + std::string(to_string(family)) + " needs " + std::to_string(count) +
                        " columns after the known ones, but the header has " + std::to_string(header.names.size()) +
                        "; pick them with --unknown-columns");
    return cols;
  }
  std::vector<std::size_t> cols = csv::resolve_columns(split_commas(columns), header, "--unknown-columns");
  if (cols.size() != count)
    throw usage_error("--unknown-columns names " + std::to_string(cols.size()) + " columns, but --unknown " +
                      to_string(family) + " needs " + std::to_string(count));
  return cols;
}

Pairs read_file(const IdentifyOptionsCli& o, const Representation& known, IdentifyFamily family,
                const std::string& path) {
  const std::size_t k = static_cast<std::size_t>(known.value_count());
  const std::size_t u = static_cast<std::size_t>(identify_value_count(family));
  const char delimiter = csv::parse_delimiter(o.delimiter);
  const csv::InputFile input(path);
  csv::LineBlockReader reader(input.get(), std::size_t(1) << 20);
  csv::Header header;
  std::string first_line;
  if (!o.no_header) {
    if (!reader.read_first_line(first_line))
      throw invalid_input_error("the input is empty: expected a header line with the column names (or pass --no-header)");
    header = csv::Header::parse(first_line, delimiter);
  }
  std::vector<std::size_t> cols = value_columns(known, o.known_columns, header, delimiter);
  for (const std::size_t c : unknown_columns(o.unknown_columns, u, k, header, family)) cols.push_back(c);
  // The value columns twice: as numbers (values) and as the texts they were typed as (kept).
  const csv::RowExtractor extractor({delimiter, header.present}, cols, cols);
  Pairs p;
  std::string block;
  csv::RowTable t;
  std::uint64_t line_base = header.present ? 1 : 0;
  while (reader.next(block)) {
    extractor.extract(block, t);
    for (std::size_t i = 0; i < t.rows; ++i) {
      if (t.status[i] != 0) {
        const std::size_t col = extractor.column_of(t.bad_field[i]);
        const char* why = t.status[i] == static_cast<std::uint8_t>(csv::RowStatus::missing_column)
                              ? "missing"
                              : t.status[i] == static_cast<std::uint8_t>(csv::RowStatus::too_large)
                                    ? "too large: it exceeds the largest double"
                                    : "not a number (expected a decimal such as 0.5, -2 or 1e-3)";
        const std::vector<std::string_view> f = csv::split_all(t.text[i], delimiter);
        throw invalid_input_error("line " + std::to_string(line_base + t.line[i] + 1) + ", " +
                                  csv::column_label(col, header) +
                                  (col < f.size() ? ": '" + csv::escaped(f[col]) + "' is " : ": ") + why);
      }
      for (std::size_t j = 0; j < k + u; ++j) {
        const double v = t.values[i * (k + u) + j];
        std::string text = number_text(t.kept[i * (k + u) + j]);
        if (j < k) {
          p.known.push_back(v);
          p.known_text.push_back(std::move(text));
        } else {
          p.unknown.push_back(v);
          p.unknown_text.push_back(std::move(text));
        }
      }
      ++p.n;
    }
    line_base += t.lines;
  }
  if (p.n == 0) throw invalid_input_error("the input has no rows: identify needs at least one pair");
  return p;
}

Pairs read_values(const IdentifyOptionsCli& o, const Representation& known, IdentifyFamily family) {
  const std::size_t k = static_cast<std::size_t>(known.value_count());
  const std::size_t u = static_cast<std::size_t>(identify_value_count(family));
  if (o.values.size() != k + u)
    throw usage_error("one pair needs " + std::to_string(k + u) + " values: " + std::to_string(k) + " of --known " +
                      known.name() + " (" + known.layout() + "), then " + std::to_string(u) + " of --unknown " +
                      to_string(family) + "; got " + std::to_string(o.values.size()) +
                      " (for many pairs give a CSV file)");
  Pairs p;
  p.n = 1;
  for (std::size_t j = 0; j < k + u; ++j) {
    const double v = parse_number(o.values[j], "value " + std::to_string(j + 1));
    (j < k ? p.known : p.unknown).push_back(v);
    (j < k ? p.known_text : p.unknown_text).push_back(o.values[j]);
  }
  return p;
}

std::vector<std::string_view> views(const std::vector<std::string>& texts) {
  return std::vector<std::string_view>(texts.begin(), texts.end());
}

/// A residual for people: three significant digits.
std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

std::string joined(const std::vector<std::string>& args) {
  std::string s;
  for (const std::string& a : args) s += (s.empty() ? "" : " ") + a;
  return s;
}

std::string json_strings(const std::vector<std::string>& xs) {
  std::string out = "[";
  for (std::size_t n = 0; n < xs.size(); ++n) out += (n ? ", " : "") + json_string(xs[n]);
  return out + "]";
}

/// A text field of a candidate: the string, or null where it does not apply ("").
std::string json_field(const std::string& s) { return s.empty() ? "null" : json_string(s); }

std::string json_of(const IdentifyResult& r, const Representation& known) {
  std::string candidates = "[";
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const IdentifyCandidate& c = r.candidates[i];
    candidates += std::string(i ? ",\n    " : "\n    ") +
                  JsonObject()
                      .add("family", json_string(c.family))
                      .add("format", json_string(c.format))
                      .add("unit", json_field(c.unit))
                      .add("angle_storage", json_field(c.angle_storage))
                      .add("direction", json_string(c.direction))
                      .add("quat_order", json_field(c.quat_order))
                      .add("product", json_field(c.product))
                      .add("layout", json_field(c.layout))
                      .add("frames", json_field(c.frames))
                      .add("residual", json_number(c.residual))
                      .add("tolerance", json_number(c.tolerance))
                      .add("consistent", c.consistent ? "true" : "false")
                      .add("class", std::to_string(c.class_id))
                      .add("worst_pair", std::to_string(c.worst_pair))
                      .add("convert_args", json_strings(c.convert_args))
                      .add("convert_note", json_field(c.convert_note))
                      .add("words", json_string(c.words))
                      .str();
  }
  candidates += r.candidates.empty() ? "]" : "\n  ]";
  std::string classes = "[";
  for (std::size_t i = 0; i < r.classes.size(); ++i) {
    const IdentifyClass& c = r.classes[i];
    std::string members = "[";
    for (std::size_t m = 0; m < c.members.size(); ++m) members += (m ? ", " : "") + std::to_string(c.members[m]);
    classes += std::string(i ? ", " : "") + JsonObject()
                                                .add("id", std::to_string(c.id))
                                                .add("consistent", c.consistent ? "true" : "false")
                                                .add("residual", json_number(c.residual))
                                                .add("members", members + "]")
                                                .add("words", json_string(c.words))
                                                .str();
  }
  classes += "]";
  std::string separating = "null";
  if (r.separating) {
    const UnitQuaternion<double> q = r.separating->rotation;
    separating = JsonObject()
                     .add("format", json_string(known.name()))
                     .add("known_values", json_array(r.separating->known_values))
                     .add("quat_wxyz", json_array({q.w(), q.x(), q.y(), q.z()}))
                     .add("splits_all", r.separating->splits_all ? "true" : "false")
                     .add("classes_split", std::to_string(r.separating->classes_split))
                     .add("words", json_string(r.separating->words))
                     .str();
  }
  JsonObject doc(/*one_member_per_line=*/true);
  doc.add("family", json_string(to_string(r.family)))
      .add("known", json_string(known.name()))
      .add("pairs", std::to_string(r.pairs))
      .add("hypotheses", std::to_string(r.hypotheses))
      .add("tolerance", json_number(r.tolerance.value))
      .add("tolerance_reason", json_string(r.tolerance.reason))
      .add("fits", r.fits() ? "true" : "false")
      .add("consistent_count", std::to_string(r.consistent_count))
      .add("consistent_classes", std::to_string(r.consistent_classes))
      .add("ambiguous", r.ambiguous ? "true" : "false")
      .add("all_consistent", r.all_consistent ? "true" : "false")
      .add("known_identity", r.known_identity ? "true" : "false")
      .add("truncated", r.truncated ? "true" : "false")
      .add("summary", json_string(r.summary))
      .add("candidates", candidates)
      .add("classes", classes)
      .add("separating", separating);
  return doc.str() + "\n";
}

std::string table_of(const IdentifyResult& r) {
  // The summary (the winning class in words, the residual, pairs and tolerance) comes first; the
  // blocks below add how to read the data and what else came close.
  std::string out = r.summary + "\n";
  const auto candidate_lines = [&](const IdentifyCandidate& c, const std::string& indent) {
    std::string s = indent + c.words + "\n" + indent + "  residual " + short_number(c.residual) + " rad";
    if (!c.convert_args.empty()) s += "; read it with: " + joined(c.convert_args);
    s += "\n";
    if (!c.convert_note.empty()) s += indent + "  note: " + c.convert_note + "\n";
    return s;
  };
  bool near_heading = false;
  for (const IdentifyClass& cls : r.classes) {
    if (cls.members.empty()) continue;
    const IdentifyCandidate& best = r.candidates[cls.members.front()];
    if (cls.consistent) {
      out += cls.id == r.classes.front().id
                 ? "\nFits (of " + std::to_string(r.hypotheses) + " hypotheses of " + to_string(r.family) + "):\n"
                 : "\nAlso fits (these pairs cannot tell it from the above):\n";
      out += candidate_lines(best, "  ");
      if (cls.members.size() > 1) {
        out += "  the same on any data (one fact, other names):\n";
        for (std::size_t m = 1; m < cls.members.size(); ++m) out += candidate_lines(r.candidates[cls.members[m]], "    ");
      }
    } else {
      if (!near_heading) out += "\nNear misses (residual above the tolerance):\n";
      near_heading = true;
      out += candidate_lines(best, "  ");
    }
  }
  if (r.separating) out += "\nTo tell the classes apart: " + r.separating->words + "\n";
  return out;
}

void run_identify(const IdentifyOptionsCli& o, const Context& ctx) {
  const Representation known = parse_format(o.known, "--known");
  const std::optional<IdentifyFamily> family = identify_family_from_name(o.unknown);
  if (!family)
    throw usage_error("--unknown: '" + o.unknown + "' is not a family; expected one of " + identify_family_names());
  const bool from_file = o.values.size() <= 1;  // a pair has at least 3 + 3 values
  if (!from_file && (!o.known_columns.empty() || !o.unknown_columns.empty() || o.no_header))
    throw usage_error("--known-columns, --unknown-columns and --no-header are for a CSV file, not for values on the "
                      "command line");
  IdentifyOptions options;
  options.frames = o.frames;
  options.known_degrees = o.deg;
  if (!o.tolerance.empty()) options.tolerance = parse_number(o.tolerance, "--tolerance");
  const Pairs p = from_file ? read_file(o, known, *family, o.values.empty() ? "-" : o.values[0])
                            : read_values(o, known, *family);
  options.known_evidence = tolerance_evidence(views(p.known_text));
  options.unknown_evidence = tolerance_evidence(views(p.unknown_text));
  const IdentifyResult r = identify(known, p.known.data(), p.unknown.data(), p.n, *family, options);
  ctx.out << (o.json ? json_of(r, known) : table_of(r));
  if (!r.fits()) throw invalid_input_error(r.summary);
}

const char* const identify_footer = R"(What it answers: given pairs of the same rotations, once in a format whose convention is known
  (--known, any format of 'rotkit convert') and once as the numbers of an unknown program
  (--unknown FAMILY), every convention of FAMILY under which all pairs agree, ranked by
  residual (the largest rotation angle between the known rotation and the unknown values read
  under the convention), grouped into classes that no data could tell apart, the closest
  misses, and a rotation whose pair would split the classes that remain.
  Families and their conventions (docs/identify.md has the full list and the equivalences):
    euler       3 angles: the 24 sequences × stored in the written order or by axis (x, y, z;
                Tait-Bryan) × rad or deg × R_AB or its inverse
    quat        4 numbers: w first or last × Hamilton or JPL × R_AB or its inverse
    matrix      9 numbers: row- or column-major × R_AB or its inverse
    rotvec      3 numbers: rad or deg × R_AB or its inverse
    axis-angle  4 numbers: angle last or first × rad or deg × R_AB or its inverse
  --frames also tries a constant change of axes on either side (the 24 proper signed
  permutations: NED/ENU, camera optical/body), named in words.

Input: one pair as values (the known format's values, then the unknown ones; negative numbers
  work with or without '--'), or a CSV/TSV file IN (standard input for '-' or no values), read
  as 'rotkit batch' reads it: --known-columns and --unknown-columns pick the columns by header
  name or 1-based number (default: the known format's first, then the next ones); --delimiter,
  --no-header as there. --deg: the known values' angles are in degrees (the unknown's unit is
  one of the conventions tried).

Tolerance: a convention fits when its residual <= the tolerance. By default it comes from the
  data: the digits of the numbers as written (on both sides), float32-looking data, the
  format's sensitivity; the value and the reason are printed. --tolerance T (radians) states it.

Output: the library's answer in words, the convention that fits first with the exact
  'rotkit convert' / 'rotkit batch' arguments that read the unknown data correctly, its other
  names, the other classes that fit (ambiguous data), the near misses with their residuals.
  --json prints one object: candidates (best first; each with family, format, unit,
  angle_storage, direction, quat_order, product, layout, frames (null where they do not
  apply), residual, tolerance, consistent, class, worst_pair, convert_args, convert_note,
  words), classes, tolerance (radians), tolerance_reason, pairs, hypotheses, fits,
  consistent_count, consistent_classes, ambiguous, all_consistent, known_identity, truncated,
  summary and separating (null, or the rotation in the known format: known_values, quat_wxyz,
  splits_all, classes_split, words).

Exit codes: 0 a convention fits, 2 usage error, 3 no convention of FAMILY fits (the answer, with
  the closest candidates, is printed; the reason is on stderr) or invalid input (a known value
  that is not a rotation, a field that is not a number), 4 reading the input failed.

Examples:
  rotkit identify --known quat-xyzw --unknown euler -- 0.1830127 0.5 0.1830127 0.8242639 30 45 60
  rotkit identify --known matrix --unknown quat --json -- 0 -1 0 1 0 0 0 0 1 0 0 -0.7071068 0.7071068
  rotkit identify --known quat-xyzw --unknown euler --known-columns qx,qy,qz,qw --unknown-columns ex,ey,ez log.csv
  rotkit identify --known euler-ZYX --deg --unknown matrix --frames --delimiter tab poses.tsv)";

}  // namespace

void register_identify(CLI::App& app, const Context& ctx) {
  auto opts = std::make_shared<IdentifyOptionsCli>();
  CLI::App* sub = app.add_subcommand("identify", "Find which convention produced a set of rotations (and the flags that read it)");
  restores_values(sub->add_option("--known", opts->known, "The format of the known rotations (as in 'rotkit convert')")
                      ->required());
  restores_values(sub->add_option("--unknown", opts->unknown,
                                  "The family of the unknown values: euler, quat, matrix, rotvec or axis-angle")
                      ->required());
  sub->add_flag("--deg", opts->deg, "The known values' angles are in degrees");
  restores_values(sub->add_option("--tolerance", opts->tolerance,
                                  "Radians: a convention fits when its residual is at most this (default: from the data)"));
  sub->add_flag("--frames", opts->frames, "Also try a constant change of frame (axis permutation) on either side");
  sub->add_flag("--json", opts->json, "Print one JSON object instead of the text");
  sub->add_option("--known-columns", opts->known_columns,
                  "CSV: the known values' columns (names or 1-based numbers, in the format's value order)")
      ->check(refuse_empty_value);
  sub->add_option("--unknown-columns", opts->unknown_columns, "CSV: the unknown values' columns (names or numbers)")
      ->check(refuse_empty_value);
  sub->add_option("--delimiter", opts->delimiter, "CSV field delimiter: ',' (default), 'tab', ';' or '|'")
      ->capture_default_str();
  sub->add_flag("--no-header", opts->no_header, "CSV: the input has no header line");
  restores_values(sub->add_option("values", opts->values,
                                  "One pair's values (known, then unknown), or a CSV/TSV file ('-' = standard input)"));
  sub->footer(identify_footer);
  sub->callback([opts, ctx] { run_identify(*opts, ctx); });
}

}  // namespace rotkit::cli
