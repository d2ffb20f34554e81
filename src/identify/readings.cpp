// identify's readings (rotkit/identify.hpp): the unknown values read under a base (storage
// rewrite, then the batch engine), the variants of a base as index maps (transposition,
// frames), the Frobenius distance as an angle, and one hypothesis read or written the way the
// front ends do it (apply_input_modifiers, batch::convert). CONVENTIONS §5b.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "internal.hpp"
#include "rotkit/angles.hpp"

namespace rotkit {

namespace identify_internal {

// ---- readings --------------------------------------------------------------------------------

Base base_of(const IdentifyHypothesis& h) {
  Base b;
  b.degrees = h.degrees;
  switch (h.family) {
    case IdentifyFamily::euler:
      b.rep = Representation::euler(h.sequence);
      b.by_axis = h.by_axis;
      break;
    case IdentifyFamily::quat:
      b.rep = Representation::of(h.quat_order == batch::QuatOrder::wxyz ? RepresentationKind::quat_wxyz
                                                                      : RepresentationKind::quat_xyzw);
      b.degrees = false;
      break;
    case IdentifyFamily::matrix:
      b.rep = Representation::of(RepresentationKind::matrix);
      b.degrees = false;
      break;
    case IdentifyFamily::rotvec: b.rep = Representation::of(RepresentationKind::rotvec); break;
    case IdentifyFamily::axis_angle:
      b.rep = Representation::of(RepresentationKind::axis_angle);
      b.angle_first = h.angle_first;
      break;
  }
  return b;
}

// R_hyp = R_readᵀ when the data are of the inverse: passive, JPL (≡ Hamilton of the inverse),
// column-major (≡ the transpose read row-major). CONVENTIONS §5b.
bool transposed(const IdentifyHypothesis& h) { return (h.inverse != h.jpl) != h.column_major; }

ConversionOptions unknown_conversion(const Base& b) {
  ConversionOptions o;
  o.degrees = b.degrees;
  o.normalize = b.rep.is_quaternion() || b.rep.kind() == RepresentationKind::axis_angle;
  o.project = b.rep.kind() == RepresentationKind::matrix;
  return o;
}

// Rewrites n rows of unknown values for the base reading (storage only, no direction).
void rewrite_rows(const Base& b, const double* in, double* out, std::size_t n) {
  const int k = b.rep.value_count();
  InputModifiers m;
  m.angles_by_axis = b.by_axis;
  for (std::size_t i = 0; i < n; ++i) {
    const double* v = in + i * static_cast<std::size_t>(k);
    double* o = out + i * static_cast<std::size_t>(k);
    if (b.angle_first) {
      o[0] = v[1];
      o[1] = v[2];
      o[2] = v[3];
      o[3] = v[0];
    } else if (b.by_axis) {
      apply_input_modifiers(b.rep, m, v, o);
    } else {
      std::memcpy(o, v, sizeof(double) * static_cast<std::size_t>(k));
    }
  }
}

VariantMap variant_map(bool t, int world, int body) {
  const SignedPermutation& w = signed_permutations()[static_cast<std::size_t>(world)];
  const SignedPermutation& b = signed_permutations()[static_cast<std::size_t>(body)];
  VariantMap v{};
  // (Pw X Pbᵀ)(w.axis[k], b.axis[l]) = w.sign[k] b.sign[l] X(k, l), X = R_read or its transpose.
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) {
      const int i = w.axis[static_cast<std::size_t>(k)], j = b.axis[static_cast<std::size_t>(l)];
      const std::size_t m = static_cast<std::size_t>(3 * i + j);
      v.src[m] = t ? 3 * l + k : 3 * k + l;
      v.sign[m] = w.sign[static_cast<std::size_t>(k)] * b.sign[static_cast<std::size_t>(l)];
    }
  return v;
}

// ‖ΔR‖_F = 2√2 sin(θ/2): the rotation angle from the Frobenius distance of two rotations.
// Not RotationMatrix::angle_to (atan2 of AᵀB): the rows are compared entrywise, whose
// differences are (nearly) exact, so the distance keeps its relative accuracy at the tiny
// angles where the tolerance sits (AᵀB's entries carry absolute errors of an eps), and the
// rejection compares squared distances without a square root or atan2 per row and reading.
double angle_of_distance2(double d2) {
  if (!(d2 == d2) || d2 == std::numeric_limits<double>::infinity()) return std::numeric_limits<double>::infinity();
  const double s = std::sqrt(d2) / (2 * std::sqrt(2.0));
  return 2 * std::asin(std::min(1.0, s));
}
double distance2_of_angle(double theta) {
  if (theta >= pi<double>()) return std::numeric_limits<double>::infinity();
  const double d = 2 * std::sqrt(2.0) * std::sin(theta / 2);
  return d * d;
}

// Reads n rows of `rep` into matrices. With `project` (matrices rounded in text) only the rows that
// need it are projected (the engine projects element by element; most rows are rotations to
// double precision already). Returns the Report of the rows as finally read.
batch::Report convert_to_matrices(const Representation& rep, const double* values, double* R, std::size_t n,
                                  const ConversionOptions& conv, unsigned threads, std::uint8_t* status_out) {
  batch::Options o;
  o.threads = threads;
  o.status = status_out;
  const Representation matrix = Representation::of(RepresentationKind::matrix);
  if (!conv.project) return batch::convert(rep, values, matrix, R, n, conv, o);
  std::vector<std::uint8_t> own;
  if (!status_out) {
    own.resize(n);
    o.status = own.data();
  }
  std::uint8_t* status = o.status;
  ConversionOptions plain = conv;
  plain.project = false;
  batch::Report r = batch::convert(rep, values, matrix, R, n, plain, o);
  if (r.invalid == 0) return r;
  batch::Report out;
  const std::size_t k = static_cast<std::size_t>(rep.value_count());
  for (std::size_t i = 0; i < n; ++i) {
    if (status[i] == static_cast<std::uint8_t>(ConversionStatus::ok)) continue;
    std::uint8_t st = 0;
    batch::Options one;
    one.status = &st;
    const batch::Report ri = batch::convert(rep, values + i * k, matrix, R + 9 * i, 1, conv, one);
    status[i] = st;
    if (ri.invalid) {
      ++out.invalid;
      out.first_invalid = std::min(out.first_invalid, i);
    }
  }
  return out;
}

// Reads rows [begin, end) of the unknown under a base into R (row-major, (end-begin) × 9); NaN rows where refused.
void read_base_block(const Base& b, const double* unknown, std::size_t begin, std::size_t end, std::vector<double>& tmp,
                     double* R, unsigned threads) {
  const std::size_t k = static_cast<std::size_t>(b.rep.value_count());
  const std::size_t m = end - begin;
  tmp.resize(m * k);
  rewrite_rows(b, unknown + begin * k, tmp.data(), m);
  convert_to_matrices(b.rep, tmp.data(), R, m, unknown_conversion(b), threads);
}

}  // namespace identify_internal

using namespace identify_internal;

// ---- reading and writing one hypothesis ------------------------------------------------------

batch::Report read_under_hypothesis(const IdentifyHypothesis& h, const double* unknown, double* R, std::size_t n,
                                    const batch::Options& options) {
  if (n > 0 && (unknown == nullptr || R == nullptr))
    throw invalid_input("read_under_hypothesis", "null array for n = " + std::to_string(n) + " rows");
  Base b = base_of(h);
  const std::size_t k = static_cast<std::size_t>(b.rep.value_count());
  // The front ends' path: the values rewritten by apply_input_modifiers (direction, storage, JPL)
  // and read by the conversion engine (batch::convert), then the frame change composed.
  std::vector<double> order(n * k), rewritten(n * k);
  Base storage = b;
  storage.by_axis = false;
  rewrite_rows(storage, unknown, order.data(), n);  // angle-first → angle-last only
  const InputModifiers m = h.modifiers();
  Representation rep = b.rep;
  for (std::size_t i = 0; i < n; ++i) rep = apply_input_modifiers(b.rep, m, order.data() + i * k, rewritten.data() + i * k).representation;
  Base read = b;
  read.rep = rep;
  const batch::Report report =
      convert_to_matrices(rep, rewritten.data(), R, n, unknown_conversion(read), options.threads, options.status);
  if (!h.world.is_identity() || !h.body.is_identity()) {
    const VariantMap v = variant_map(false, h.world.index, h.body.index);
    for (std::size_t i = 0; i < n; ++i) {
      double x[9];
      std::memcpy(x, R + 9 * i, sizeof x);
      for (int e = 0; e < 9; ++e) R[9 * i + static_cast<std::size_t>(e)] = v.sign[static_cast<std::size_t>(e)] * x[v.src[static_cast<std::size_t>(e)]];
    }
  }
  return report;
}

batch::Report write_under_hypothesis(const IdentifyHypothesis& h, const double* R, double* unknown, std::size_t n,
                                     const batch::Options& options) {
  if (n > 0 && (unknown == nullptr || R == nullptr))
    throw invalid_input("write_under_hypothesis", "null array for n = " + std::to_string(n) + " rows");
  const Base b = base_of(h);
  const std::size_t k = static_cast<std::size_t>(b.rep.value_count());
  // R_read from R: undo the frames (R_hyp = P_worldᵀ R P_body) and the direction.
  const VariantMap v = variant_map(false, h.world.index, h.body.index);
  const bool t = transposed(h);
  std::vector<double> Rread(9 * n), vals(k * n);
  for (std::size_t i = 0; i < n; ++i) {
    double hyp[9];
    for (int e = 0; e < 9; ++e) hyp[v.src[static_cast<std::size_t>(e)]] = v.sign[static_cast<std::size_t>(e)] * R[9 * i + static_cast<std::size_t>(e)];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) Rread[9 * i + static_cast<std::size_t>(3 * r + c)] = t ? hyp[3 * c + r] : hyp[3 * r + c];
  }
  ConversionOptions conv;
  conv.degrees = b.degrees;
  const batch::Report report =
      batch::convert(Representation::of(RepresentationKind::matrix), Rread.data(), b.rep, vals.data(), n, conv, options);
  for (std::size_t i = 0; i < n; ++i) {
    const double* s = vals.data() + i * k;
    double* o = unknown + i * k;
    if (b.angle_first) {
      o[0] = s[3];
      o[1] = s[0];
      o[2] = s[1];
      o[3] = s[2];
    } else if (b.by_axis) {
      for (int j = 0; j < 3; ++j) o[b.rep.sequence().axis(j)] = s[j];
    } else {
      std::memcpy(o, s, sizeof(double) * k);
    }
  }
  return report;
}

}  // namespace rotkit
