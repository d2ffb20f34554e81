// identify's internal header: what the files of src/identify share — the families' base
// formats and sequence words, the 24 signed permutations of the frames, the base readings of
// the unknown values (storage rewrite, transposition, frames as an index map) and their reading
// into matrices on the batch engine, the Frobenius-distance ↔ angle maps, and the text
// helpers. Files: hypotheses.cpp (the space, frames, texts, convert_args), tolerance.cpp
// (evidence and default tolerance), readings.cpp (this header's readings, reading and writing
// one hypothesis), identify.cpp (identify itself). CONVENTIONS §5b.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "rotkit/identify.hpp"

namespace rotkit::identify_internal {

// ---- families (hypotheses.cpp) -----------------------------------------------------------------

/// The format a family's values are read in before any modifier (euler: ZYX, quat: wxyz).
Representation base_format(IdentifyFamily f);
/// "intrinsic Z-Y-X" / "extrinsic x-y-z".
std::string seq_words(const EulerSequence& s);
/// The same axes about the other frame (xyz ↔ XYZ).
EulerSequence case_flipped(const EulerSequence& s);

// ---- frames (hypotheses.cpp) -------------------------------------------------------------------

struct SignedPermutation {
  std::array<int, 3> axis;  // column j of P is sign[j] · e_{axis[j]}
  std::array<int, 3> sign;
};

/// The 24 proper signed permutations (det P = +1), in a fixed order (FramePermutation::index).
const std::array<SignedPermutation, 24>& signed_permutations();
/// P as a row-major 3×3 of ints.
std::array<int, 9> perm_matrix(int index);

// ---- text helpers (hypotheses.cpp) -------------------------------------------------------------

std::string num(double x);        // shortest round-trip text
std::string short_num(double x);  // 3 significant digits, for people
std::string join(const std::vector<std::string>& v, const std::string& sep);

// ---- readings (readings.cpp) -------------------------------------------------------------------

/// The base reading of a hypothesis: the values (rewritten for storage) read as a format, to R_read.
struct Base {
  Representation rep = Representation::of(RepresentationKind::matrix);
  bool degrees = false;
  bool by_axis = false;
  bool angle_first = false;
  bool operator==(const Base& o) const {
    return rep == o.rep && degrees == o.degrees && by_axis == o.by_axis && angle_first == o.angle_first;
  }
};

Base base_of(const IdentifyHypothesis& h);
/// R_hyp = R_readᵀ for this hypothesis (passive, JPL, column-major; CONVENTIONS §5b).
bool transposed(const IdentifyHypothesis& h);
/// How the unknown values of a base are read (unit; quaternions and axes normalized, matrices projected).
ConversionOptions unknown_conversion(const Base& b);
/// Rewrites n rows of unknown values for the base reading (storage only, no direction).
void rewrite_rows(const Base& b, const double* in, double* out, std::size_t n);

/// Index map of a variant: entry m of R_known is compared with sign[m] · R_read[src[m]].
struct VariantMap {
  std::array<int, 9> src;
  std::array<double, 9> sign;
};
/// The map of R = P_world · X · P_bodyᵀ, X = R_read (t false) or R_readᵀ (t true).
VariantMap variant_map(bool t, int world, int body);

/// The rotation angle (radians) of two rotations at squared Frobenius distance d2; NaN and Inf give Inf.
double angle_of_distance2(double d2);
/// Its inverse: the squared Frobenius distance of two rotations `theta` radians apart (Inf from π on).
double distance2_of_angle(double theta);

/// Reads n rows of `rep` into row-major matrices, projecting only the rows that need it (`conv.project`).
/// Returns the Report of the rows as finally read; `status_out` (n entries) their statuses.
batch::Report convert_to_matrices(const Representation& rep, const double* values, double* R, std::size_t n,
                                  const ConversionOptions& conv, unsigned threads, std::uint8_t* status_out = nullptr);
/// Reads rows [begin, end) of the unknown under a base into R ((end − begin) × 9); NaN rows where refused.
void read_base_block(const Base& b, const double* unknown, std::size_t begin, std::size_t end, std::vector<double>& tmp,
                     double* R, unsigned threads);

}  // namespace rotkit::identify_internal
