// render_plot and plot_breaks (tools/rotkit/plot.hpp) on columns in memory: where lines break,
// what is shaded, and that long inputs give a bounded picture. The CLI around them (reading
// the CSV with the batch reader) is tested end to end by tests/cli/test_draw_cli.py.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "plot.hpp"

namespace rotkit::cli {
namespace {

constexpr double pi = 3.14159265358979323846;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

PlotData angles(std::vector<double> a, bool degrees) {
  PlotData d;
  d.kind = PlotKind::angles;
  d.degrees = degrees;
  for (std::size_t i = 0; i < a.size(); ++i) d.x.push_back(static_cast<double>(i + 1));
  d.series = {{"a", std::move(a)}};
  return d;
}

TEST(PlotBreaks, AnglesWrapWhereNeighboursAreCloserTheOtherWayRound) {
  // CONVENTIONS §2: outer angles in (−π, π]; 3.1 -> −3.1 is a step of 0.083 through π, not −6.2.
  const auto b = plot_breaks(angles({3.0, 3.1, -3.1, -3.0, 0.0, 3.0}, false));
  EXPECT_EQ(b[0], (std::vector<std::uint8_t>{0, 0, 1, 0, 0, 0}));  // 3.0 -> 0 -> 3.0: real motion (3 < π)
  const auto d = plot_breaks(angles({170, 179, -179, 0, 179.5}, true));
  EXPECT_EQ(d[0], (std::vector<std::uint8_t>{0, 0, 1, 0, 0}));  // 0 -> 179.5 < 180: not a wrap
}

TEST(PlotBreaks, MissingValuesAreGapsNotWraps) {
  const auto b = plot_breaks(angles({3.1, std::nan(""), -3.1}, false));
  EXPECT_EQ(b[0], (std::vector<std::uint8_t>{0, 0, 0}));
}

TEST(PlotBreaks, QuaternionSignFlipBreaksEveryComponent) {
  PlotData d;
  d.kind = PlotKind::quaternion;
  d.x = {1, 2, 3};
  // q about z by 178°, then by 182° written canonically (w >= 0, CONVENTIONS §4): −q.
  const double h1 = 178 * pi / 360, h2 = 182 * pi / 360;
  d.series = {{"qw", {std::cos(h1), -std::cos(h2), -std::cos(h2)}},
              {"qx", {0, 0, 0}},
              {"qy", {0, 0, 0}},
              {"qz", {std::sin(h1), -std::sin(h2), -std::sin(h2)}}};
  const auto b = plot_breaks(d);
  for (const auto& s : b) EXPECT_EQ(s, (std::vector<std::uint8_t>{0, 2, 0}));
}

TEST(PlotBreaks, RotationVectorFlipAtPi) {
  PlotData d;
  d.kind = PlotKind::rotvec;
  d.x = {1, 2, 3};
  d.series = {{"rx", {0, 0, 0}}, {"ry", {0, 0, 0}}, {"rz", {3.1, -3.1, -3.0}}};
  const auto b = plot_breaks(d);
  EXPECT_EQ(b[2], (std::vector<std::uint8_t>{0, 2, 0}));
  d.kind = PlotKind::other;  // a matrix entry jumping is drawn as it is
  EXPECT_EQ(plot_breaks(d)[2], (std::vector<std::uint8_t>{0, 0, 0}));
}

TEST(RenderPlot, WrapsLeaveAndReenterInsteadOfCrossing) {
  const std::string svg = render_plot(angles({170, 179, -171, -160}, true));
  EXPECT_EQ(count(svg, "class=\"segment\""), 2u);
  EXPECT_EQ(count(svg, "class=\"wrap\""), 1u);
  EXPECT_NE(svg.find("clip-path=\"url(#clip-1)\""), std::string::npos);
  EXPECT_NE(svg.find("<clipPath id=\"clip-1\">"), std::string::npos);
  EXPECT_EQ(svg.find("<script"), std::string::npos);
}

TEST(RenderPlot, LockNeighbourhoodsAreShadedPerRun) {
  PlotData d = angles({0, 0, 0, 0, 0, 0}, true);
  d.near_lock = {0, 1, 1, 0, 1, 0};
  d.locked = {0, 0, 1, 0, 0, 0};
  d.near_lock_label = "within 10°";
  const std::string svg = render_plot(d);
  EXPECT_EQ(count(svg, "class=\"lock-band\""), 2u);
  EXPECT_EQ(count(svg, "class=\"lock-mark\""), 1u);
  EXPECT_NE(svg.find(">near gimbal lock<"), std::string::npos);
  EXPECT_NE(svg.find(">at gimbal lock<"), std::string::npos);
}

TEST(RenderPlot, LegendTextIsEscaped) {
  PlotData d = angles({0, 1}, false);
  d.series[0].name = "a<b & \"c\"";
  const std::string svg = render_plot(d);
  EXPECT_NE(svg.find(">a&lt;b &amp; &quot;c&quot;<"), std::string::npos);
}

TEST(RenderPlot, LongInputsGiveABoundedPicture) {
  std::vector<double> a;
  for (int i = 0; i < 200000; ++i) a.push_back(std::sin(i * 1e-4) + 0.3 * std::sin(i * 0.37));
  PlotData d = angles(std::move(a), false);
  const std::string svg = render_plot(d);
  EXPECT_EQ(count(svg, "class=\"segment\""), 1u);
  EXPECT_LT(svg.size(), 200000u);  // at most 4 points per pixel column (~620 columns)
}

TEST(RenderPlot, RefusesColumnsOfDifferentLengths) {
  PlotData d = angles({0, 1, 2}, false);
  d.x.pop_back();
  EXPECT_THROW(render_plot(d), std::invalid_argument);
  PlotData e = angles({0, 1, 2}, false);
  e.near_lock = {0, 1};
  EXPECT_THROW(render_plot(e), std::invalid_argument);
}

}  // namespace
}  // namespace rotkit::cli
