// rotkit command-line tool — a small SVG writer for `rotkit draw` and `rotkit plot`.
//
// It writes SVG 1.1 that needs nothing outside the file: no scripts, no external references
// (the only references are to the document's own <defs>: arrow markers and clip paths, by
// "#id"), no web fonts (a generic font-family list), text escaped. Coordinates are user units
// (= px at 100 %), y pointing down as in every SVG; numbers are written with at most 3
// decimals (1/1000 px: far below what a screen or a PNG can show).
//
// The writer knows shapes, not rotations: the pictures are composed in draw*.cpp (draw_scene.hpp)
// and plot_render.cpp.
#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rotkit::cli::svg {

/// A point in user units (px), y down.
struct Point {
  double x = 0;
  double y = 0;
};

/// `text` as XML 1.0 character data or attribute value, valid UTF-8 whatever the bytes given:
/// '&', '<', '>', '"' and '\'' become entities and carriage return a reference (parsers turn a
/// literal one into a line feed); bytes that are not well-formed UTF-8 (Latin-1 text, a cut or
/// overlong sequence, an encoded surrogate) become U+FFFD, the replacement character, one per
/// maximal subpart as Unicode recommends (and Python decodes); so does each character XML 1.0
/// forbids even as a reference (controls other than tab, line feed and carriage return;
/// U+FFFE, U+FFFF). Every string of a picture passes through here (Document escapes its text,
/// title, ids, classes and styles).
std::string escape(std::string_view text);

/// A number for an attribute: fixed_text(v, 3) (common.hpp: at most 3 decimals, trailing zeros
/// removed, -0 as 0). @throws std::logic_error for NaN/Inf (a defect of the picture).
std::string num(double v);

/// Stroke and fill of a shape. Empty strings leave the attribute out (SVG's default).
struct Style {
  std::string stroke;       ///< e.g. "#d62728"; "" = none given
  double stroke_width = 1;  ///< px
  std::string fill = "none";
  double opacity = 1;          ///< whole-shape opacity (1 = not written)
  std::string dash;            ///< stroke-dasharray, e.g. "6 4"
  std::string linecap;         ///< "round", "butt", ...
  std::string extra;           ///< further attributes, written as given (trusted, already valid)
};

/// Text properties.
struct TextStyle {
  double size = 14;            ///< font-size, px
  std::string fill = "#222";
  std::string anchor = "start";  ///< text-anchor: start, middle, end
  bool bold = false;
  bool italic = false;
  bool mono = false;           ///< monospace (matrices, numbers in columns)
  double opacity = 1;
};

/// A run of text inside one <text>: plain, or subscript/superscript (smaller, shifted).
struct TextRun {
  std::string text;
  enum class Kind { plain, sub, super } kind = Kind::plain;
};

/// An SVG document under construction. Elements are appended in painting order (later ones
/// on top); groups nest with begin_group / end_group.
class Document {
 public:
  /// A document of `width` × `height` px with a white background, and a <title> (shown by
  /// viewers, read by screen readers).
  Document(double width, double height, std::string_view title);

  /// The id of an arrowhead marker in `color` (defined once per color; the tip of the head
  /// is the end point of the line or path that uses it).
  std::string arrow_marker(const std::string& color);
  /// Defines a rectangular clip path and returns its id ("clip-N").
  std::string clip_rect(double x, double y, double w, double h);

  /// <g> with an optional id, class and further attributes (trusted text). Every
  /// begin_group needs its end_group.
  void begin_group(std::string_view id = {}, std::string_view cls = {}, std::string_view attrs = {});
  void end_group();

  void line(Point a, Point b, const Style& s, std::string_view cls = {}, std::string_view id = {});
  /// A line from a to b ending in an arrowhead of the stroke color (the tip at b).
  void arrow(Point a, Point b, const Style& s, std::string_view cls = {}, std::string_view id = {});
  void polyline(const std::vector<Point>& pts, const Style& s, std::string_view cls = {}, std::string_view id = {});
  /// A polyline ending in an arrowhead at its last point (arcs that show a direction).
  void polyline_arrow(const std::vector<Point>& pts, const Style& s, std::string_view cls = {},
                      std::string_view id = {});
  void polygon(const std::vector<Point>& pts, const Style& s, std::string_view cls = {}, std::string_view id = {});
  void rect(double x, double y, double w, double h, const Style& s, std::string_view cls = {},
            std::string_view id = {});
  void circle(Point c, double r, const Style& s, std::string_view cls = {});
  /// A circular arc in the drawing plane, centre c, radius r, from angle a0 to a1 (radians,
  /// measured from +x towards −y, i.e. counter-clockwise as seen on screen).
  void arc(Point c, double r, double a0, double a1, const Style& s, std::string_view cls = {});
  /// A path with the given "d" (built by the caller from num()).
  void path(const std::string& d, const Style& s, std::string_view cls = {}, std::string_view id = {});

  void text(Point p, std::string_view text, const TextStyle& t, std::string_view cls = {}, std::string_view id = {});
  /// One <text> of several runs (e.g. "x" with subscript "B").
  void text_runs(Point p, const std::vector<TextRun>& runs, const TextStyle& t, std::string_view cls = {},
                 std::string_view id = {});

  /// The finished document (XML declaration, <svg> root with its size and viewBox).
  std::string str() const;

 private:
  std::string style_attrs(const Style& s) const;
  static std::string id_class(std::string_view cls, std::string_view id);
  static std::string points(const std::vector<Point>& pts);

  double width_, height_;
  std::string title_;
  std::string defs_;
  std::string body_;
  std::vector<std::pair<std::string, std::string>> markers_;  // color -> id
  int clips_ = 0;
  int open_groups_ = 0;
};

/// An estimate of the width of `text` in px at font size `size` (sans-serif: ~0.56 em per
/// character, monospace 0.6 em), for layout: labels that must not overlap, boxes that must
/// hold their text. UTF-8 continuation bytes are not counted.
double text_width(std::string_view text, double size, bool mono = false);

}  // namespace rotkit::cli::svg

namespace rotkit::cli {

/// Where a picture goes: `out` = "" or "-" is standard output (SVG only); a name ending in
/// ".png" (any case) is a PNG only; any other name gets the SVG, and with `png` also a PNG
/// beside it (".svg" replaced by ".png", or ".png" appended). Files are written by OutputFile
/// (output_file.hpp: a regular file is replaced atomically, keeping its mode, so a failure
/// leaves no partial file; a link is followed; a device or FIFO is written through). PNGs are
/// made by `rsvg-convert` (Debian: librsvg2-bin), or by the program named in the environment
/// variable ROTKIT_SVG_TO_PNG (called as: PROGRAM -f png -o OUT IN), on scratch files in
/// $TMPDIR (or /tmp); the PNG's bytes are then written like any other file.
struct PictureOutput {
  std::string out;
  bool png = false;
  /// A usage error (exit 2) for --png without a file name. Call before any work.
  void check() const;
  /// Writes `svg_text`; `stdout_stream` is used for "-". Returns the names of the files
  /// written. @throws cli_error exit_io (4) if a file cannot be written, or if the PNG
  ///   converter is missing or fails (an SVG file asked for is kept).
  std::vector<std::string> write(const std::string& svg_text, std::ostream& stdout_stream) const;
};

}  // namespace rotkit::cli
