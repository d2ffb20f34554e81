// rotkit command-line tool — the SVG writer (svg.hpp).
#include "svg.hpp"

#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <rotkit/angles.hpp>

#include "common.hpp"
#include "output_file.hpp"

extern char** environ;

namespace rotkit::cli::svg {

namespace {
// The well-formed UTF-8 sequence at the start of `s` (1 to 4 bytes, Unicode's table 3-7: no
// overlong form, no surrogate, nothing above U+10FFFF): returns its length and sets `cp`. If
// `s` does not start with one, returns 0 and sets `bad` to the length of the maximal subpart
// (the longest start of a well-formed sequence; at least 1 byte), the unit Unicode replaces by
// one U+FFFD (chapter 3, "U+FFFD Substitution of Maximal Subparts", as Python's decoder does).
std::size_t utf8_sequence(std::string_view s, char32_t& cp, std::size_t& bad) {
  const unsigned char c = static_cast<unsigned char>(s[0]);
  bad = 1;
  if (c < 0x80) {
    cp = c;
    return 1;
  }
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
    cp = c & 0x1Fu;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    cp = c & 0x0Fu;
    if (c == 0xE0) lo = 0xA0;  // overlong
    if (c == 0xED) hi = 0x9F;  // surrogates
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    cp = c & 0x07u;
    if (c == 0xF0) lo = 0x90;  // overlong
    if (c == 0xF4) hi = 0x8F;  // above U+10FFFF
  } else {
    return 0;  // a continuation byte, C0/C1 (overlong), F5-FF
  }
  for (std::size_t i = 1; i < n; ++i) {
    if (i >= s.size()) return 0;  // cut short: the bytes so far are the maximal subpart
    const unsigned char t = static_cast<unsigned char>(s[i]);
    if (t < (i == 1 ? lo : 0x80) || t > (i == 1 ? hi : 0xBF)) return 0;
    cp = (cp << 6) | (t & 0x3Fu);
    bad = i + 1;
  }
  return n;
}
}  // namespace

std::string escape(std::string_view text) {
  static constexpr std::string_view replacement = "\xEF\xBF\xBD";  // U+FFFD
  std::string out;
  out.reserve(text.size());
  while (!text.empty()) {
    char32_t cp = 0;
    std::size_t bad = 1;
    const std::size_t n = utf8_sequence(text, cp, bad);
    if (n == 0) {  // bytes that are no UTF-8 (Latin-1 text, a cut or overlong sequence)
      out += replacement;
      text.remove_prefix(bad);
      continue;
    }
    switch (cp) {
      case U'&': out += "&amp;"; break;
      case U'<': out += "&lt;"; break;
      case U'>': out += "&gt;"; break;
      case U'"': out += "&quot;"; break;
      case U'\'': out += "&apos;"; break;
      case U'\r': out += "&#13;"; break;  // a literal CR would reach the reader as a line feed
      default:
        // XML 1.0's Char: tab, line feed, carriage return, U+0020-U+D7FF, U+E000-U+FFFD and
        // U+10000-U+10FFFF (surrogates never decode). Not even a reference may name the rest.
        if ((cp < 0x20 && cp != U'\t' && cp != U'\n') || cp == 0xFFFE || cp == 0xFFFF) {
          out += replacement;
        } else {
          out.append(text.data(), n);
        }
    }
    text.remove_prefix(n);
  }
  return out;
}

std::string num(double v) {
  if (!std::isfinite(v)) throw std::logic_error("svg::num: a non-finite coordinate reached the SVG writer");
  return fixed_text(v, 3);
}

double text_width(std::string_view text, double size, bool mono) {
  double n = 0;
  for (const char c : text)
    if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) n += 1;
  return n * size * (mono ? 0.6 : 0.56);
}

Document::Document(double width, double height, std::string_view title)
    : width_(width), height_(height), title_(title) {}

std::string Document::arrow_marker(const std::string& color) {
  for (const auto& m : markers_)
    if (m.first == color) return m.second;
  const std::string id = "arrow-" + std::to_string(markers_.size());
  markers_.emplace_back(color, id);
  // A head 4 stroke widths long, its tip at the path's end point (refX = the tip).
  defs_ += "<marker id=\"" + id +
           "\" viewBox=\"0 0 10 10\" refX=\"10\" refY=\"5\" markerWidth=\"4.2\" markerHeight=\"4.2\" "
           "orient=\"auto\" markerUnits=\"strokeWidth\"><path d=\"M0,0.6 L10,5 L0,9.4 L2.2,5 z\" fill=\"" +
           escape(color) + "\"/></marker>\n";
  return id;
}

std::string Document::clip_rect(double x, double y, double w, double h) {
  const std::string id = "clip-" + std::to_string(++clips_);
  defs_ += "<clipPath id=\"" + id + "\"><rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) +
           "\" height=\"" + num(h) + "\"/></clipPath>\n";
  return id;
}

std::string Document::id_class(std::string_view cls, std::string_view id) {
  std::string out;
  if (!id.empty()) out += " id=\"" + escape(id) + "\"";
  if (!cls.empty()) out += " class=\"" + escape(cls) + "\"";
  return out;
}

std::string Document::style_attrs(const Style& s) const {
  std::string out;
  if (!s.stroke.empty()) out += " stroke=\"" + escape(s.stroke) + "\" stroke-width=\"" + num(s.stroke_width) + "\"";
  out += " fill=\"" + escape(s.fill.empty() ? "none" : s.fill) + "\"";
  if (s.opacity != 1) out += " opacity=\"" + num(s.opacity) + "\"";
  if (!s.dash.empty()) out += " stroke-dasharray=\"" + escape(s.dash) + "\"";
  if (!s.linecap.empty()) out += " stroke-linecap=\"" + escape(s.linecap) + "\"";
  if (!s.extra.empty()) out += " " + s.extra;
  return out;
}

std::string Document::points(const std::vector<Point>& pts) {
  std::string out;
  for (const Point& p : pts) out += (out.empty() ? "" : " ") + num(p.x) + "," + num(p.y);
  return out;
}

void Document::begin_group(std::string_view id, std::string_view cls, std::string_view attrs) {
  body_ += "<g" + id_class(cls, id) + (attrs.empty() ? "" : " " + std::string(attrs)) + ">\n";
  ++open_groups_;
}

void Document::end_group() {
  if (open_groups_ == 0) throw std::logic_error("svg::Document::end_group without begin_group");
  body_ += "</g>\n";
  --open_groups_;
}

void Document::line(Point a, Point b, const Style& s, std::string_view cls, std::string_view id) {
  body_ += "<line" + id_class(cls, id) + " x1=\"" + num(a.x) + "\" y1=\"" + num(a.y) + "\" x2=\"" + num(b.x) +
           "\" y2=\"" + num(b.y) + "\"" + style_attrs(s) + "/>\n";
}

void Document::arrow(Point a, Point b, const Style& s, std::string_view cls, std::string_view id) {
  Style t = s;
  t.extra += std::string(t.extra.empty() ? "" : " ") + "marker-end=\"url(#" + arrow_marker(s.stroke) + ")\"";
  line(a, b, t, cls, id);
}

void Document::polyline(const std::vector<Point>& pts, const Style& s, std::string_view cls, std::string_view id) {
  body_ += "<polyline" + id_class(cls, id) + " points=\"" + points(pts) + "\"" + style_attrs(s) + "/>\n";
}

void Document::polyline_arrow(const std::vector<Point>& pts, const Style& s, std::string_view cls,
                              std::string_view id) {
  Style t = s;
  t.extra += std::string(t.extra.empty() ? "" : " ") + "marker-end=\"url(#" + arrow_marker(s.stroke) + ")\"";
  polyline(pts, t, cls, id);
}

void Document::polygon(const std::vector<Point>& pts, const Style& s, std::string_view cls, std::string_view id) {
  body_ += "<polygon" + id_class(cls, id) + " points=\"" + points(pts) + "\"" + style_attrs(s) + "/>\n";
}

void Document::rect(double x, double y, double w, double h, const Style& s, std::string_view cls,
                    std::string_view id) {
  body_ += "<rect" + id_class(cls, id) + " x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) +
           "\" height=\"" + num(h) + "\"" + style_attrs(s) + "/>\n";
}

void Document::circle(Point c, double r, const Style& s, std::string_view cls) {
  body_ += "<circle" + id_class(cls, {}) + " cx=\"" + num(c.x) + "\" cy=\"" + num(c.y) + "\" r=\"" + num(r) + "\"" +
           style_attrs(s) + "/>\n";
}

void Document::arc(Point c, double r, double a0, double a1, const Style& s, std::string_view cls) {
  const Point p0{c.x + r * std::cos(a0), c.y - r * std::sin(a0)};
  const Point p1{c.x + r * std::cos(a1), c.y - r * std::sin(a1)};
  const bool large = std::fabs(a1 - a0) > pi<double>();
  const bool sweep = a1 < a0;  // SVG's sweep flag 1 = clockwise on screen (y down)
  path("M" + num(p0.x) + "," + num(p0.y) + " A" + num(r) + "," + num(r) + " 0 " + (large ? "1" : "0") + " " +
           (sweep ? "1" : "0") + " " + num(p1.x) + "," + num(p1.y),
       s, cls);
}

void Document::path(const std::string& d, const Style& s, std::string_view cls, std::string_view id) {
  body_ += "<path" + id_class(cls, id) + " d=\"" + escape(d) + "\"" + style_attrs(s) + "/>\n";
}

namespace {
std::string text_attrs(const TextStyle& t) {
  // xml:space="preserve": the text is shown with its spaces as written (SVG collapses them).
  std::string out = " xml:space=\"preserve\" font-size=\"" + num(t.size) + "\" fill=\"" + escape(t.fill) + "\"";
  if (t.anchor != "start") out += " text-anchor=\"" + escape(t.anchor) + "\"";
  if (t.bold) out += " font-weight=\"bold\"";
  if (t.italic) out += " font-style=\"italic\"";
  if (t.mono) out += " font-family=\"DejaVu Sans Mono, Menlo, Consolas, monospace\"";
  if (t.opacity != 1) out += " opacity=\"" + num(t.opacity) + "\"";
  return out;
}
}  // namespace

void Document::text(Point p, std::string_view text, const TextStyle& t, std::string_view cls, std::string_view id) {
  body_ += "<text" + id_class(cls, id) + " x=\"" + num(p.x) + "\" y=\"" + num(p.y) + "\"" + text_attrs(t) + ">" +
           escape(text) + "</text>\n";
}

void Document::text_runs(Point p, const std::vector<TextRun>& runs, const TextStyle& t, std::string_view cls,
                         std::string_view id) {
  std::string inner;
  const double shift_sub = 0.3 * t.size, shift_sup = -0.4 * t.size;
  double at = 0;  // the current baseline offset, so that every run returns to the baseline
  for (const TextRun& r : runs) {
    const double want = r.kind == TextRun::Kind::sub ? shift_sub : r.kind == TextRun::Kind::super ? shift_sup : 0;
    std::string attrs;
    if (want != at) attrs += " dy=\"" + num(want - at) + "\"";
    if (r.kind != TextRun::Kind::plain) attrs += " font-size=\"" + num(0.72 * t.size) + "\"";
    at = want;
    inner += "<tspan" + attrs + ">" + escape(r.text) + "</tspan>";
  }
  body_ += "<text" + id_class(cls, id) + " x=\"" + num(p.x) + "\" y=\"" + num(p.y) + "\"" + text_attrs(t) + ">" +
           inner + "</text>\n";
}

std::string Document::str() const {
  if (open_groups_ != 0) throw std::logic_error("svg::Document::str with an open group");
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + num(width_) + "\" height=\"" +
         num(height_) + "\" viewBox=\"0 0 " + num(width_) + " " + num(height_) +
         "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
  out += "<title>" + escape(title_) + "</title>\n";
  if (!defs_.empty()) out += "<defs>\n" + defs_ + "</defs>\n";
  out += "<rect x=\"0\" y=\"0\" width=\"" + num(width_) + "\" height=\"" + num(height_) + "\" fill=\"#ffffff\"/>\n";
  out += body_;
  out += "</svg>\n";
  return out;
}

}  // namespace rotkit::cli::svg

namespace rotkit::cli {
namespace {

bool ends_with_png(const std::string& s) {
  if (s.size() < 4) return false;
  std::string tail = s.substr(s.size() - 4);
  for (char& c : tail) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return tail == ".png";
}

// The PNG of `svg_text`, made by the converter on scratch files; throws exit_io on failure.
std::string svg_to_png(const std::string& svg_text, const std::string& svg_note) {
  ScratchFile svg_file(".svg"), png_file(".png");
  svg_file.write(svg_text);
  const std::string& svg_path = svg_file.path();
  const std::string& png_path = png_file.path();
  const char* env = std::getenv("ROTKIT_SVG_TO_PNG");
  const std::string program = env && *env ? env : "rsvg-convert";
  std::vector<std::string> args = {program, "-f", "png", "-o", png_path, svg_path};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ);
  int status = 0;
  const bool spawned = rc == 0 && ::waitpid(pid, &status, 0) == pid;
  const bool missing = !spawned || (WIFEXITED(status) && WEXITSTATUS(status) == 127);
  if (missing)
    throw cli_error(exit_io, "PNG output needs the SVG converter '" + program +
                                           "', which was not found (Debian/Ubuntu: apt install librsvg2-bin, or "
                                           "set ROTKIT_SVG_TO_PNG to a compatible program)" + svg_note);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw cli_error(exit_io, "the SVG converter '" + program + "' failed (" +
                                           (WIFEXITED(status) ? "exit code " + std::to_string(WEXITSTATUS(status))
                                                              : std::string("killed by a signal")) +
                                           ") and no PNG was written" + svg_note);
  std::string png = png_file.read();
  if (png.empty())
    throw cli_error(exit_io, "the SVG converter '" + program + "' wrote no PNG (exit code 0, empty output)" + svg_note);
  return png;
}

// Writes `bytes` to `path` by the output-file rule; returns `path`.
std::string write_output(const std::string& path, const std::string& bytes, std::ostream& stdout_stream) {
  OutputFile f(path, stdout_stream);
  f.write(bytes);
  f.commit();
  return path;
}

}  // namespace

void PictureOutput::check() const {
  OutputFile::refuse_directory(out, "-o", "give a file name (NAME.svg or NAME.png)");
  if (png && (out.empty() || out == "-"))
    throw usage_error("--png needs an output file name (-o NAME.svg or -o NAME.png); a PNG is not written to stdout");
}

std::vector<std::string> PictureOutput::write(const std::string& svg_text, std::ostream& stdout_stream) const {
  check();
  if (out.empty() || out == "-") {
    stdout_stream << svg_text;
    return {"-"};
  }
  if (ends_with_png(out)) return {write_output(out, svg_to_png(svg_text, ""), stdout_stream)};
  write_output(out, svg_text, stdout_stream);
  if (!png) return {out};
  const bool has_svg_ext = out.size() >= 4 && (out.compare(out.size() - 4, 4, ".svg") == 0 ||
                                               out.compare(out.size() - 4, 4, ".SVG") == 0);
  const std::string png_path = (has_svg_ext ? out.substr(0, out.size() - 4) : out) + ".png";
  write_output(png_path, svg_to_png(svg_text, "; the SVG was written to '" + out + "'"), stdout_stream);
  return {out, png_path};
}

}  // namespace rotkit::cli
