// rotkit command-line tool — the picture of `rotkit plot`: converted values of a table of
// rotations against the row number or a time column, as SVG (svg.hpp).
//
// The rendering is a function of columns in memory (render_plot), so that it can be tested
// without a file; plot.cpp reads the CSV with the batch reader (csv.hpp, row_convert.hpp) and
// fills a PlotData.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace rotkit::cli {

/// What the plotted values are; it fixes the y range and where lines break.
enum class PlotKind {
  angles,      ///< Euler or rpy angles: y in [−π, π] (or ±180°); a jump of more than half a turn
               ///< between neighbours is a wrap at ±π, drawn leaving at one edge and coming
               ///< back at the other, never as a vertical line across the plot
  quaternion,  ///< components in [−1, 1]; a change of sign of q (q·q_prev < 0, the canonical
               ///< form's w >= 0 flipping) breaks the lines
  rotvec,      ///< rotation vector components (rad or deg); a jump of the vector longer than
               ///< half a turn (its flip at |r| = π) breaks the lines
  other,       ///< matrix, axis-angle: lines break only at missing values
};

/// One line of the plot.
struct PlotSeries {
  std::string name;            ///< legend text, e.g. "ZYX_1_deg (about Z)"
  std::vector<double> values;  ///< one per row; NaN = missing (a gap in the line)
};

/// Everything render_plot draws.
struct PlotData {
  std::string title;
  std::string x_label;                  ///< "row" or the time column's name
  std::string y_label;                  ///< with the unit, e.g. "angle (deg)"
  std::vector<double> x;                ///< one per row (row number or time)
  std::vector<PlotSeries> series;       ///< each with x.size() values
  PlotKind kind = PlotKind::other;
  bool degrees = false;                 ///< angles in degrees (y range ±180, else ±π)
  std::vector<std::uint8_t> near_lock;  ///< empty, or per row: within the gimbal-lock neighbourhood
  std::vector<std::uint8_t> locked;     ///< empty, or per row: at gimbal lock (the lock flag)
  std::string near_lock_label;          ///< legend text for the shading
  std::string locked_label;             ///< legend text for the lock marks
};

/// Where the lines of `d` break before row i (i >= 1), per series: 1 = a wrap at ±π (angles),
/// 2 = a flip (quaternion sign, rotation vector at |r| = π), 0 = none; missing values are not
/// counted here (they are gaps of their own). @return series × rows.
std::vector<std::vector<std::uint8_t>> plot_breaks(const PlotData& d);

/// The SVG document of the plot: axes with ticks and labels, one polyline per continuous
/// piece of each series (group id "series-N", class "series"; the pieces are class
/// "segment"), the wrap pieces (class "wrap") that leave and re-enter at ±π, the shaded
/// lock neighbourhoods (class "lock-band"), the lock marks (class "lock-mark"), a legend
/// (group "legend", entries class "legend-entry"). Long series are reduced to the first,
/// lowest, highest and last point per pixel column, which draws the same picture.
/// @throws std::invalid_argument if the columns have different lengths.
std::string render_plot(const PlotData& d);

}  // namespace rotkit::cli
