// rotkit command-line tool — `rotkit draw`'s parts, shared by its files: the command line and
// the rotation read from it (draw.cpp), the single picture (draw.cpp) and the decomposition
// into an Euler sequence (draw_steps.cpp), both built from draw_scene.hpp's pieces.
#pragma once

#include <string>
#include <vector>

#include <rotkit/conversion.hpp>
#include <rotkit/euler.hpp>
#include <rotkit/representation.hpp>

namespace rotkit::cli::draw {

/// The command line of `rotkit draw`.
struct DrawOptions {
  std::string from;
  bool deg = false;
  bool project = false;
  bool normalize = false;
  std::string gimbal_policy = "zero-first";
  std::string steps;
  bool steps_given = false;  ///< --steps on the command line, even as an empty string
  std::string out = "-";
  bool png = false;
  std::vector<std::string> values;
};

/// The rotation as `rotkit convert` reads it (the conversion engine: same checks and messages).
struct ReadRotation {
  Representation in = Representation::of(RepresentationKind::matrix);
  std::vector<double> values;
  ConversionOptions options;
  ConvertedRotation<double> rot;
  ConversionReport<double> report;
};

/// The input as typed, with its format heading: "euler-ZYX (intrinsic Z-Y-X, deg) = (30, 45, 60)".
std::string input_text(const Representation& in, const std::vector<double>& v, bool deg);

/// The picture of frames A and B (draw.cpp).
std::string draw_single(const ReadRotation& r, const DrawOptions& o);
/// The picture of the decomposition of R_AB into `seq`, one panel per elementary rotation
/// (draw_steps.cpp). @throws cli_error exit_invalid if the decomposition has no finite value.
std::string draw_steps(const ReadRotation& r, const DrawOptions& o, const EulerSequence& seq);

}  // namespace rotkit::cli::draw
