// rotkit — identify: which convention produced a set of rotations (CONVENTIONS §5b).
//
// Given n >= 1 pairs of the same rotations, once in a representation whose convention is known
// (any format of the table, representation.hpp) and once as the numbers of an unknown program
// of a given family (3 Euler angles, 4 quaternion components, 9 matrix entries, a rotation
// vector, an axis and an angle), identify() tries every convention of the family (the
// hypotheses below), and returns those under which every pair agrees, ranked by residual,
// grouped into classes of hypotheses that read *every* possible data the same (so the user is
// not shown two names for one fact), the closest misses, and a rotation whose pair would
// separate the classes that remain.
//
// The hypothesis space (IdentifyHypothesis), per family:
//   euler       24 sequences × angle storage (written order; by axis x, y, z: Tait–Bryan only)
//               × unit (rad, deg) × direction (R_AB or its inverse): 144 hypotheses
//   quat        component order (wxyz, xyzw) × product (Hamilton, JPL) × direction: 8
//   matrix      layout (row-, column-major) × direction: 4
//   rotvec      unit × direction: 4
//   axis_angle  angle last / first × unit × direction: 8
//   frames      (IdentifyOptions::frames) each of the above × a constant change of frame on the
//               world side and on the body side, from the 24 proper signed permutations of the
//               axes (FramePermutation): × 576
// Residual of a hypothesis: the largest rotation angle (radians) between the known rotation
// and the unknown values read under it, over the pairs (CONVENTIONS §5b). Consistent:
// residual <= tolerance.
//
// Reading a hypothesis is the conversion engine's read of the values rewritten by
// apply_input_modifiers (input_modifiers.hpp): one source of the math for identify and for the
// front ends' `--inverse`, `--angles-by-axis` and JPL formats. The arrays go through the batch
// engine (batch::convert) in blocks; a hypothesis is rejected at the first block with a pair
// that breaks it, so most of the space costs one small block.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "batch.hpp"
#include "conversion.hpp"
#include "euler.hpp"
#include "input_modifiers.hpp"
#include "quaternion.hpp"
#include "representation.hpp"
#include "rotation_matrix.hpp"

namespace rotkit {

/// The family of the unknown values: how many numbers, and which conventions are tried.
enum class IdentifyFamily { euler, quat, matrix, rotvec, axis_angle };

/// The family's name as typed ("euler", "quat", "matrix", "rotvec", "axis-angle").
const char* to_string(IdentifyFamily f);
/// The family named `name` (as to_string writes it); std::nullopt for another name.
std::optional<IdentifyFamily> identify_family_from_name(std::string_view name);
/// The families' names for messages: "euler, quat, matrix, rotvec, axis-angle".
std::string identify_family_names();
/// Values per row of the unknown data: 3 (euler, rotvec), 4 (quat, axis_angle) or 9 (matrix).
int identify_value_count(IdentifyFamily f);

/// One of the 24 proper signed permutations of the axes (det +1): a constant change of frame.
/// index 0 is the identity. matrix() is row-major, entries 0 or ±1.
struct FramePermutation {
  int index = 0;  ///< 0..23
  /// The row-major matrix P (9 entries).
  std::array<int, 9> matrix() const;
  bool is_identity() const { return index == 0; }
  /// The new axes in terms of the old ones, as signed letters: "y x -z" means the unknown's
  /// x axis is the known y, its y the known x, its z the known −z (for the world side: NED where
  /// the known side is ENU).
  std::string axes_text() const;
  /// A well-known name for the pair of frames, or "" ("NED where the known side is ENU", "camera
  /// optical x-right y-down z-forward where the known side is x-forward y-left z-up", ...).
  std::string known_name(bool world) const;
  /// All 24, identity first.
  static const std::array<FramePermutation, 24>& all();
};

/// One convention of the family (the axes of the hypothesis space; fields not of the family
/// keep their defaults).
struct IdentifyHypothesis {
  IdentifyFamily family = IdentifyFamily::euler;
  EulerSequence sequence{"ZYX"};  ///< euler
  bool by_axis = false;           ///< euler (Tait–Bryan): angles stored as x, y, z
  bool degrees = false;           ///< euler, rotvec, axis_angle
  bool inverse = false;           ///< the data describe R_BA = R_ABᵀ (passive)
  batch::QuatOrder quat_order = batch::QuatOrder::wxyz;  ///< quat
  bool jpl = false;               ///< quat: JPL product convention
  bool column_major = false;      ///< matrix
  bool angle_first = false;       ///< axis_angle: (angle, x, y, z) instead of (x, y, z, angle)
  /// frames: R_known = P_world · R_read · P_bodyᵀ, with P_world = world.matrix() and
  /// P_body = body.matrix(), each with the unknown's axes (world, body) in the known's as columns
  /// (axes_text()).
  FramePermutation world, body;

  /// The rotkit format the base reading uses ("euler-xyz", "quat-wxyz", "matrix", "rotvec",
  /// "axis-angle"); JPL quaternions are named "quat-wxyz" here with `jpl` set.
  std::string format() const;
  /// "rad", "deg", or "" for a family without angles (quat, matrix).
  std::string unit() const;
  /// "written" or "by_axis" (euler), else "".
  std::string angle_storage() const;
  /// "forward" (R_AB) or "inverse" (R_BA).
  std::string direction() const;
  /// "wxyz" / "xyzw" (quat), else "".
  std::string quat_order_name() const;
  /// "hamilton" / "jpl" (quat), else "".
  std::string product() const;
  /// "row_major" / "column_major" (matrix), "angle_last" / "angle_first" (axis_angle), else "".
  std::string layout() const;
  /// The frame change in words, "" without frames: "world axes y x -z (NED where the known side
  /// is ENU); body axes ...".
  std::string frames_text() const;
  /// One hypothesis in words: "extrinsic x-y-z in degrees, stored in the order written",
  /// "JPL quaternion, scalar last (x y z w)", "column-major matrix of R_AB", ..., with
  /// ", describing the inverse rotation (R_BA)" where it applies.
  std::string words() const;
  /// The exact `rotkit convert` / `rotkit batch` arguments that read the unknown values under
  /// this hypothesis: e.g. {"--from", "euler-xyz", "--deg", "--angles-by-axis", "--inverse"},
  /// {"--from", "quat-xyzw-jpl"}, {"--from", "matrix", "--inverse"} (column-major). An axis-angle
  /// with the angle first adds "--columns" with the reordered columns (batch only; `convert`
  /// takes the values in the table's order). A frame change has no flag: see convert_note().
  std::vector<std::string> convert_args() const;
  /// What convert_args() cannot say, or "": the frame change to compose after reading
  /// (R_known = P_world · R · P_body with the matrices written out), the column order of an
  /// axis-angle with the angle first.
  std::string convert_note() const;
  /// The modifiers of the base reading (input_modifiers.hpp).
  InputModifiers modifiers() const;

  bool operator==(const IdentifyHypothesis& o) const;
  bool operator!=(const IdentifyHypothesis& o) const { return !(*this == o); }
};

/// Every hypothesis of a family, in a fixed order (without frames; with frames, each of them
/// with every (world, body) pair, the identity pair first).
std::vector<IdentifyHypothesis> identify_hypotheses(IdentifyFamily f, bool frames = false);

/// What the data say about their own precision, for default_identify_tolerance.
struct ToleranceEvidence {
  /// Half a unit in the last written digit of the largest value, or of the values' most
  /// decimals, whichever is larger (in the values' own unit); 0 = exact: full double precision,
  /// or only integers, zeros and values of at most two significant digits (taken as typed by
  /// hand: 0.5, 1.2, 30.5; data rounded that coarsely need a stated tolerance).
  double quantum = 0;
  int significant_digits = 17;  ///< the most significant digits seen in one value (17: full precision)
  bool float32 = false;         ///< every value is exactly a float32 and some need > 7 digits: float32 data
  double largest = 0;           ///< the largest |value| seen
  std::size_t values = 0;       ///< how many values were looked at
};

/// The evidence of number texts as typed (CSV fields, command-line values): significant digits
/// and decimals of each text (integers and zeros are exact and do not count), and whether the
/// parsed values are all float32. Texts that are not numbers are skipped.
ToleranceEvidence tolerance_evidence(const std::vector<std::string_view>& texts);
/// The same from doubles alone (a binding's arrays): the shortest round-trip text of each value
/// stands for the text it was typed as (shortest_text, text.hpp).
ToleranceEvidence tolerance_evidence(const double* values, std::size_t count);

/// How a tolerance was chosen.
struct IdentifyTolerance {
  /// Radians: the tolerance of the best candidate (identify), i.e. of its unit; what a front
  /// end prints as "the tolerance".
  double value = 0;
  double radians = 0;  ///< for hypotheses that read the unknown's angles as radians, and for quat and matrix
  double degrees = 0;  ///< for hypotheses that read them as degrees (the unknown's rounding step × π/180)
  std::string reason;  ///< in words: "stated: 0.01 rad", "from 6 significant digits in the unknown values and full precision in the known ones", ...
};

/// The default tolerances (radians) of a comparison: the largest rotation angle the rounding of
/// both sides can explain, 2 × (known error + unknown error), at least 1e-12 (double arithmetic)
/// and at most 0.1 (data coarser than that identify nothing by default: state a tolerance).
/// Each side's error is its ToleranceEvidence::quantum (float32: 8 × largest × 2⁻²⁴) times the
/// representation's sensitivity (matrix 3, quaternion 4, three angles 3, rotation vector 3.5,
/// axis-angle 6.5, MRP and Gibbs 8), angles in degrees scaled by π/180 (the known side when
/// `known_degrees`; the unknown side's for IdentifyTolerance::degrees). `value` is `radians`
/// here (identify sets it to the best candidate's). `stated` >= 0 is used as is for both.
/// @throws invalid_input for a stated tolerance that is negative (other than −1, "not stated") or not finite.
IdentifyTolerance default_identify_tolerance(const Representation& known, bool known_degrees,
                                             const ToleranceEvidence& known_evidence, IdentifyFamily unknown,
                                             const ToleranceEvidence& unknown_evidence, double stated = -1);

/// Options of identify().
struct IdentifyOptions {
  /// Radians; < 0: from the data (default_identify_tolerance on tolerance_evidence of the values,
  /// or of `known_evidence` / `unknown_evidence` when the front end saw the texts).
  double tolerance = -1;
  std::optional<ToleranceEvidence> known_evidence, unknown_evidence;  ///< from the texts (CLI)
  bool frames = false;              ///< also a constant change of frame on either side (× 576)
  bool known_degrees = false;       ///< the known values' angles are in degrees
  std::size_t near_misses = 5;      ///< inconsistent candidates listed after the consistent ones
  std::size_t max_candidates = 200; ///< at most this many consistent candidates listed (all are counted)
  unsigned threads = 1;             ///< batch::Options::threads
};

/// One hypothesis and how the data fit it.
struct IdentifyCandidate {
  IdentifyHypothesis hypothesis;
  double residual = 0;        ///< radians: the largest rotation angle over all pairs
  bool consistent = false;    ///< residual <= tolerance
  double tolerance = 0;       ///< radians: the one applied (IdentifyTolerance::degrees for degree hypotheses, else radians)
  int class_id = 0;           ///< index into IdentifyResult::classes
  std::size_t worst_pair = 0; ///< the pair with the largest residual (0-based)
  // The hypothesis' texts, filled by identify() so that every front end prints the same:
  std::string family, format, unit, angle_storage, direction, quat_order, product, layout, frames;
  std::vector<std::string> convert_args;
  std::string convert_note;
  std::string words;
};

/// Hypotheses that read every possible data the same (a JPL quaternion ≡ the Hamilton
/// quaternion of the inverse; a column-major matrix ≡ the inverse of a row-major one; euler-xyz
/// by axis ≡ euler-xyz in the written order ≡ euler-ZYX by axis; intrinsic ABC by axis ≡
/// extrinsic cba by axis; with frames, relabelled axes): one fact under several names.
struct IdentifyClass {
  int id = 0;
  bool consistent = false;
  double residual = 0;               ///< the best member's
  std::vector<std::size_t> members;  ///< indices into IdentifyResult::candidates (listed ones), best first
  /// The class in words, the same in every front end: "extrinsic x-y-z in degrees, stored in
  /// the order written; same as intrinsic Z-Y-X with the angles reversed (= intrinsic Z-Y-X
  /// stored by axis)".
  std::string words;
};

/// A rotation whose pair (its known values and the unknown program's output for it) would tell
/// the consistent classes apart.
struct IdentifySeparating {
  UnitQuaternion<double> rotation;   ///< R_AB
  std::vector<double> known_values;  ///< the rotation in the known format (the known unit)
  bool splits_all = false;           ///< every pair of consistent classes reads it differently
  std::size_t classes_split = 0;     ///< how many consistent classes it tells from every other
  std::string words;                 ///< "a pair with the known rotation 10 20 30 would separate the 2 classes"
};

/// The answer.
struct IdentifyResult {
  IdentifyFamily family = IdentifyFamily::euler;
  std::size_t pairs = 0;
  std::size_t hypotheses = 0;          ///< the size of the space tried
  std::size_t consistent_count = 0;    ///< consistent hypotheses (all counted, even beyond max_candidates)
  std::size_t consistent_classes = 0;
  IdentifyTolerance tolerance;
  /// The consistent candidates (at most max_candidates) and the near_misses closest inconsistent
  /// ones, grouped by class: classes in the order of their best residual (consistent ones first),
  /// within a class the simplest name (fewest modifiers) first. candidates.front() is the answer.
  std::vector<IdentifyCandidate> candidates;
  std::vector<IdentifyClass> classes;  ///< of the listed candidates; class 0 holds the best candidate
  bool ambiguous = false;              ///< more than one class is consistent
  bool all_consistent = false;         ///< every hypothesis fits (e.g. identity rotations): nothing is identifiable
  bool known_identity = false;         ///< every known rotation is the identity within the tolerance: nothing is identifiable
  bool truncated = false;              ///< more consistent candidates than max_candidates
  std::optional<IdentifySeparating> separating;  ///< when ambiguous and a rotation of the fixed set splits some classes
  /// The answer in words (one paragraph): "euler: extrinsic x-y-z in degrees, ... fits (residual
  /// 2.1e-16 rad, tolerance 1e-13)", "no convention of euler fits; the closest is ... with
  /// residual 0.31 rad (tolerance ...)", "every convention of euler fits: ...".
  std::string summary;

  /// At least one hypothesis is consistent (a front end exits 3 when not).
  bool fits() const { return consistent_count > 0; }
  /// The best candidate (candidates.front()); @throws invalid_input when there is none.
  const IdentifyCandidate& best() const;
};

/// Identifies the convention of the unknown values (file comment).
/// @param known        the known format and n × known.value_count() values (angles in degrees
///                     when options.known_degrees); read as the conversion engine reads them,
///                     quaternions and axes normalized and matrices projected (data rounded in
///                     text are not unit to double precision; the tolerance covers the rounding).
/// @param unknown      n × identify_value_count(family) values, row after row.
/// @throws invalid_input for n == 0, null arrays, a known value that is not a rotation (with
///   the pair's index and the conversion engine's message), a non-finite unknown value (its
///   pair and position), a bad tolerance; never for data that fit no hypothesis (that is an
///   answer: fits() false).
IdentifyResult identify(const Representation& known, const double* known_values, const double* unknown,
                        std::size_t n, IdentifyFamily family, const IdentifyOptions& options = {});
/// The same with the known rotations as the library's types.
IdentifyResult identify(const std::vector<UnitQuaternion<double>>& known, const double* unknown, std::size_t n,
                        IdentifyFamily family, const IdentifyOptions& options = {});
IdentifyResult identify(const std::vector<RotationMatrix<double>>& known, const double* unknown, std::size_t n,
                        IdentifyFamily family, const IdentifyOptions& options = {});

/// Reads n rows of unknown values under a hypothesis (the conversion the candidate's
/// convert_args performs, with the frame change composed): R_AB, row-major, n × 9 in `R`.
/// Rows that do not read (a zero quaternion, a reflection) are NaN with their status in
/// `options.status`. Quaternions and axes are normalized, matrices projected, as identify() reads them.
batch::Report read_under_hypothesis(const IdentifyHypothesis& h, const double* unknown, double* R, std::size_t n,
                                    const batch::Options& options = {});
/// The inverse: the values an unknown program following `h` writes for each R_AB (n × 9
/// row-major in, n × identify_value_count(h.family) out; Euler angles in the canonical ranges).
batch::Report write_under_hypothesis(const IdentifyHypothesis& h, const double* R, double* unknown, std::size_t n,
                                     const batch::Options& options = {});

}  // namespace rotkit
