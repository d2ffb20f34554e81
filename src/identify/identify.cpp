// identify (rotkit/identify.hpp): the hypothesis space read on the batch engine with early
// rejection, the closest misses, the classes of always-equivalent hypotheses, the separating
// rotation and the answer in words. CONVENTIONS §5b.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <tuple>

#include "internal.hpp"
#include "rotkit/angles.hpp"
#include "rotkit/random.hpp"

namespace rotkit {

using namespace identify_internal;

namespace {

struct Block {
  std::size_t begin, end;
};
std::vector<Block> blocks_of(std::size_t n) {
  std::vector<Block> out;
  std::size_t b = 0, size = 16;
  while (b < n) {
    const std::size_t e = std::min(n, b + size);
    out.push_back({b, e});
    b = e;
    size = std::min<std::size_t>(size * 16, 4096);
  }
  return out;
}

// max over rows of ‖K − variant(U)‖²_F and its row; NaN rows count as infinitely far.
void block_distance(const double* K, const double* U, std::size_t m, const VariantMap& v, double& max_d2,
                    std::size_t& worst, std::size_t offset) {
  for (std::size_t r = 0; r < m; ++r) {
    const double* k = K + 9 * r;
    const double* u = U + 9 * r;
    double d2 = 0;
    for (int e = 0; e < 9; ++e) {
      const double d = k[e] - v.sign[static_cast<std::size_t>(e)] * u[v.src[static_cast<std::size_t>(e)]];
      d2 += d * d;
    }
    if (!(d2 <= max_d2)) {
      max_d2 = d2 == d2 ? d2 : std::numeric_limits<double>::infinity();
      worst = offset + r;
      if (max_d2 == std::numeric_limits<double>::infinity()) return;
    }
  }
}

// ---- probes (classes) ------------------------------------------------------------------------

// Generic values of each family: two hypotheses that read all three the same read every data the
// same (their readings are analytic maps of the values; equality on generic points is identity).
std::vector<double> probe_values(IdentifyFamily f) {
  switch (f) {
    case IdentifyFamily::euler: return {0.7, -1.1, 0.4, 2.3, 0.3, -2.9, -0.9, 1.3, 1.9};
    case IdentifyFamily::rotvec: return {0.3, -0.8, 1.1, 1.7, 0.4, -0.6, -0.2, 0.9, 0.5};
    case IdentifyFamily::axis_angle: return {0.48, -0.6, 0.64, 1.1, 0, 0.6, 0.8, 2.0, -0.8, 0, 0.6, 0.7};
    case IdentifyFamily::quat: {
      std::vector<double> q = {0.5, 0.3, -0.7, 0.4, -0.2, 0.9, 0.1, 0.35, 0.6, -0.1, -0.45, 0.65};
      for (int i = 0; i < 3; ++i) {
        double s = 0;
        for (int j = 0; j < 4; ++j) s += q[static_cast<std::size_t>(4 * i + j)] * q[static_cast<std::size_t>(4 * i + j)];
        s = std::sqrt(s);
        for (int j = 0; j < 4; ++j) q[static_cast<std::size_t>(4 * i + j)] /= s;
      }
      return q;
    }
    case IdentifyFamily::matrix: {  // the quaternion probes' rotations
      const std::vector<double> wxyz = probe_values(IdentifyFamily::quat);
      std::vector<double> R(27);
      batch::quat_to_matrix(wxyz.data(), batch::QuatOrder::wxyz, R.data(), 3);
      return R;
    }
  }
  return {};
}


}  // namespace

// ---- identify --------------------------------------------------------------------------------

const IdentifyCandidate& IdentifyResult::best() const {
  if (candidates.empty()) throw invalid_input("IdentifyResult::best", "the result lists no candidate");
  return candidates.front();
}

namespace {

constexpr const char* kFn = "identify";

struct Reading {
  int base;
  bool t;
  int world, body;
  double d2 = 0;  // max ‖ΔR‖²_F so far (a lower bound once rejected)
  std::size_t worst = 0;
  bool alive = true;
  bool complete = false;  // d2 is over all pairs
};

// Simplicity of a hypothesis' convert arguments: fewer modifiers first (the class's name).
int complexity(const IdentifyHypothesis& h) {
  int c = 0;
  if (h.family == IdentifyFamily::euler && h.by_axis) c += 2;
  if (h.inverse) c += 2;
  if (h.jpl) c += 1;
  if (h.column_major) c += 1;
  if (h.angle_first) c += 1;
  if (!h.world.is_identity()) c += 4;
  if (!h.body.is_identity()) c += 4;
  return c;
}

std::string class_words(const std::vector<const IdentifyHypothesis*>& members) {
  const IdentifyHypothesis& p = *members.front();
  std::vector<std::string> parts{p.words()};
  if (p.family == IdentifyFamily::euler && p.world.is_identity() && p.body.is_identity()) {
    const EulerSequence rev = p.sequence.reversed();
    if (!p.by_axis) parts.push_back("same as " + seq_words(rev) + " with the angles reversed");
    if (p.inverse && !p.by_axis)
      parts.push_back("i.e. " + seq_words(case_flipped(p.sequence)) +
                      " with the angles negated (clockwise-positive angles, as a left-handed engine reports them)");
  }
  std::size_t listed = 0;
  for (std::size_t i = 1; i < members.size(); ++i) {
    if (listed == 3) {
      parts.push_back("and " + std::to_string(members.size() - 1 - listed) + " more names of the same convention");
      break;
    }
    parts.push_back("same as " + members[i]->words());
    ++listed;
  }
  return join(parts, "; ");
}

void fill_texts(IdentifyCandidate& c) {
  const IdentifyHypothesis& h = c.hypothesis;
  c.family = to_string(h.family);
  c.format = h.format();
  c.unit = h.unit();
  c.angle_storage = h.angle_storage();
  c.direction = h.direction();
  c.quat_order = h.quat_order_name();
  c.product = h.product();
  c.layout = h.layout();
  c.frames = h.frames_text();
  c.convert_args = h.convert_args();
  c.convert_note = h.convert_note();
  c.words = h.words();
}

std::string rad_text(double r) {
  if (r == std::numeric_limits<double>::infinity()) return "unreadable (the values are not a rotation under it)";
  return short_num(r) + " rad (" + short_num(rad_to_deg(r)) + "°)";
}

// ---- the steps of identify -------------------------------------------------------------------

// The space as it is read: hypotheses → readings (base, transposition, frames) → bases. The
// readings of a base differ only by an index map, so a base's values are read once per block.
struct Space {
  std::vector<IdentifyHypothesis> hyps;
  std::vector<Base> bases;
  std::vector<Reading> readings;
  std::vector<int> hyp_reading;                 // hypothesis → its reading
  std::vector<VariantMap> maps;                 // reading → its index map
  std::vector<std::vector<int>> base_readings;  // base → its readings
};

// The pairs: the known rotations as matrices, the unknown values as given, in blocks.
struct Pairs {
  std::vector<double> K;
  const double* unknown;
  std::size_t n;
  std::vector<Block> blocks;
  unsigned threads;
};

// The buffers one block is read into, reused from block to block.
struct Scratch {
  std::vector<double> U, tmp;
};

// A listed hypothesis (index into Space::hyps) and its residual (radians).
struct Entry {
  std::size_t hyp;
  double residual;
};

void check_arguments(const double* known_values, const double* unknown, std::size_t n, std::size_t uk) {
  if (n == 0) throw invalid_input(kFn, "no pairs: identify needs at least one pair of known and unknown values");
  if (known_values == nullptr || unknown == nullptr)
    throw invalid_input(kFn, "null array for n = " + std::to_string(n) + " pairs");
  for (std::size_t i = 0; i < n * uk; ++i)
    if (!std::isfinite(unknown[i]))
      throw invalid_input(kFn, "pair " + std::to_string(i / uk + 1) + ": unknown value " + std::to_string(i % uk + 1) +
                                   " is NaN or Inf; every value must be finite");
}

// The known rotations, as matrices (quaternions and axes normalized, matrices projected: the
// text's rounding is the tolerance's business). Throws at the first known row that is no rotation.
std::vector<double> known_matrices(const Representation& known, const double* known_values, std::size_t n,
                                   const IdentifyOptions& opt) {
  const std::size_t kk = static_cast<std::size_t>(known.value_count());
  std::vector<double> K(9 * n);
  ConversionOptions kc;
  kc.degrees = opt.known_degrees;
  kc.normalize = known.is_quaternion() || known.kind() == RepresentationKind::axis_angle;
  kc.project = known.kind() == RepresentationKind::matrix;
  const batch::Report r = convert_to_matrices(known, known_values, K.data(), n, kc, opt.threads);
  if (r.invalid > 0) {
    const std::size_t i = r.first_invalid;
    ConvertedRotation<double> rot;
    ConversionReport<double> rep;
    ConversionDiagnostic<double> diag;
    try_read_rotation(known, known_values + i * kk, kk, kc, rot, rep, &diag);
    throw invalid_input(kFn, "pair " + std::to_string(i + 1) + ": the known values (" + known.name() +
                                 ") are not a rotation: " + conversion_message(known, diag));
  }
  return K;
}

// The tolerance: stated, or from the evidence of both sides' values (given, or found in them).
IdentifyTolerance tolerance_of(const Representation& known, const double* known_values, const double* unknown,
                               std::size_t n, IdentifyFamily family, const IdentifyOptions& opt) {
  const std::size_t kk = static_cast<std::size_t>(known.value_count());
  const std::size_t uk = static_cast<std::size_t>(identify_value_count(family));
  const ToleranceEvidence ke = opt.known_evidence ? *opt.known_evidence : tolerance_evidence(known_values, n * kk);
  const ToleranceEvidence ue = opt.unknown_evidence ? *opt.unknown_evidence : tolerance_evidence(unknown, n * uk);
  if (opt.tolerance != -1 && (!std::isfinite(opt.tolerance) || opt.tolerance < 0))
    throw invalid_input(kFn, "the tolerance must be a finite angle >= 0 in radians, got " + num(opt.tolerance));
  return default_identify_tolerance(known, opt.known_degrees, ke, family, ue, opt.tolerance);
}

Space space_of(IdentifyFamily family, bool frames) {
  Space s;
  s.hyps = identify_hypotheses(family, frames);
  std::map<std::tuple<int, bool, int, int>, int> reading_index;
  s.hyp_reading.resize(s.hyps.size());
  for (std::size_t i = 0; i < s.hyps.size(); ++i) {
    const IdentifyHypothesis& h = s.hyps[i];
    const Base b = base_of(h);
    int bi = -1;
    for (std::size_t j = 0; j < s.bases.size(); ++j)
      if (s.bases[j] == b) bi = static_cast<int>(j);
    if (bi < 0) {
      s.bases.push_back(b);
      bi = static_cast<int>(s.bases.size() - 1);
    }
    const auto key = std::make_tuple(bi, transposed(h), h.world.index, h.body.index);
    auto it = reading_index.find(key);
    if (it == reading_index.end()) {
      s.readings.push_back(Reading{bi, transposed(h), h.world.index, h.body.index});
      it = reading_index.emplace(key, static_cast<int>(s.readings.size() - 1)).first;
    }
    s.hyp_reading[i] = it->second;
  }
  s.maps.resize(s.readings.size());
  s.base_readings.resize(s.bases.size());
  for (std::size_t r = 0; r < s.readings.size(); ++r) {
    s.maps[r] = variant_map(s.readings[r].t, s.readings[r].world, s.readings[r].body);
    s.base_readings[static_cast<std::size_t>(s.readings[r].base)].push_back(static_cast<int>(r));
  }
  return s;
}

// Early rejection: block by block, every reading of a base that still has one alive; a reading
// dies at the first block with a pair beyond the tolerance (its d2 is then a lower bound).
void reject(Space& s, const Pairs& p, double d2_tol_rad, double d2_tol_deg, Scratch& w) {
  for (std::size_t bi = 0; bi < s.bases.size(); ++bi) {
    const std::vector<int>& rs = s.base_readings[bi];
    const double d2_tol = s.bases[bi].degrees ? d2_tol_deg : d2_tol_rad;
    for (const Block& blk : p.blocks) {
      bool any = false;
      for (int r : rs) any = any || s.readings[static_cast<std::size_t>(r)].alive;
      if (!any) break;
      const std::size_t m = blk.end - blk.begin;
      w.U.resize(9 * m);
      read_base_block(s.bases[bi], p.unknown, blk.begin, blk.end, w.tmp, w.U.data(), p.threads);
      for (int ri : rs) {
        Reading& r = s.readings[static_cast<std::size_t>(ri)];
        if (!r.alive) continue;
        block_distance(p.K.data() + 9 * blk.begin, w.U.data(), m, s.maps[static_cast<std::size_t>(ri)], r.d2, r.worst,
                       blk.begin);
        if (!(r.d2 <= d2_tol)) r.alive = false;
      }
    }
    for (int ri : rs) {
      Reading& r = s.readings[static_cast<std::size_t>(ri)];
      if (r.alive) r.complete = true;
    }
  }
}

// The residual of a rejected reading over all pairs (or until a pair is unreadable).
void complete_reading(Space& s, const Pairs& p, int ri, Scratch& w) {
  Reading& r = s.readings[static_cast<std::size_t>(ri)];
  if (r.complete) return;
  r.d2 = 0;
  for (const Block& blk : p.blocks) {
    const std::size_t m = blk.end - blk.begin;
    w.U.resize(9 * m);
    read_base_block(s.bases[static_cast<std::size_t>(r.base)], p.unknown, blk.begin, blk.end, w.tmp, w.U.data(),
                    p.threads);
    block_distance(p.K.data() + 9 * blk.begin, w.U.data(), m, s.maps[static_cast<std::size_t>(ri)], r.d2, r.worst,
                   blk.begin);
    if (r.d2 == std::numeric_limits<double>::infinity()) break;
  }
  r.complete = true;
}

// The closest misses: complete the residuals of the rejected readings in the order of their
// lower bounds until the next bound exceeds the near_misses-th complete residual.
void complete_closest_misses(Space& s, const Pairs& p, std::size_t near_misses, Scratch& w) {
  std::vector<int> rejected;
  for (std::size_t r = 0; r < s.readings.size(); ++r)
    if (!s.readings[r].alive) rejected.push_back(static_cast<int>(r));
  std::sort(rejected.begin(), rejected.end(), [&](int a, int b) {
    return s.readings[static_cast<std::size_t>(a)].d2 < s.readings[static_cast<std::size_t>(b)].d2;
  });
  // The near misses are counted in hypotheses; readings shared by several hypotheses count as one here, which only
  // completes more than needed.
  const std::size_t want = std::max<std::size_t>(near_misses, 1);
  std::vector<double> done;
  for (int ri : rejected) {
    if (done.size() >= want) {
      std::nth_element(done.begin(), done.begin() + static_cast<long>(want - 1), done.end());
      if (s.readings[static_cast<std::size_t>(ri)].d2 >= done[want - 1]) break;  // a bound cannot beat it
    }
    complete_reading(s, p, ri, w);
    done.push_back(s.readings[static_cast<std::size_t>(ri)].d2);
  }
}

// The candidates: the consistent hypotheses (at most max_candidates), then the closest complete
// misses (at most near_misses), each by residual, then simplicity. Sets the counts in `res`.
void list_candidates(const Space& s, const IdentifyOptions& opt, IdentifyResult& res, std::vector<Entry>& consistent,
                     std::vector<Entry>& misses) {
  for (std::size_t i = 0; i < s.hyps.size(); ++i) {
    const Reading& r = s.readings[static_cast<std::size_t>(s.hyp_reading[i])];
    if (r.alive)
      consistent.push_back({i, angle_of_distance2(r.d2)});
    else if (r.complete)
      misses.push_back({i, angle_of_distance2(r.d2)});
  }
  res.consistent_count = consistent.size();
  res.all_consistent = consistent.size() == s.hyps.size();
  const auto by_residual = [&](const Entry& a, const Entry& b) {
    if (a.residual != b.residual) return a.residual < b.residual;
    const int ca = complexity(s.hyps[a.hyp]), cb = complexity(s.hyps[b.hyp]);
    if (ca != cb) return ca < cb;
    return a.hyp < b.hyp;
  };
  std::sort(consistent.begin(), consistent.end(), by_residual);
  std::sort(misses.begin(), misses.end(), by_residual);
  if (consistent.size() > opt.max_candidates) {
    consistent.resize(opt.max_candidates);
    res.truncated = true;
  }
  if (misses.size() > opt.near_misses) misses.resize(opt.near_misses);
}

// The classes: the probe readings of each listed hypothesis, compared exactly (to 1e-7).
// Fills res.candidates (class by class: classes by their best member, members by simplicity),
// res.classes, res.consistent_classes and res.ambiguous.
void group_into_classes(const Space& s, IdentifyFamily family, const std::vector<Entry>& consistent,
                        const std::vector<Entry>& misses, IdentifyResult& res) {
  std::vector<Entry> listed = consistent;
  listed.insert(listed.end(), misses.begin(), misses.end());
  const std::vector<double> probes = probe_values(family);
  const std::size_t np = probes.size() / static_cast<std::size_t>(identify_value_count(family));
  std::map<std::vector<long long>, int> class_of_key;
  std::vector<int> class_of(listed.size());
  int classes = 0;
  for (std::size_t i = 0; i < listed.size(); ++i) {
    std::vector<double> R(9 * np);
    read_under_hypothesis(s.hyps[listed[i].hyp], probes.data(), R.data(), np);
    std::vector<long long> key(R.size() + 1);
    key[0] = i < consistent.size() ? 1 : 0;  // a class is consistent or not as a whole; keep listed halves apart
    for (std::size_t e = 0; e < R.size(); ++e) key[e + 1] = std::llround(R[e] * 1e7);
    auto it = class_of_key.find(key);
    if (it == class_of_key.end()) it = class_of_key.emplace(key, classes++).first;
    class_of[i] = it->second;
  }
  // Order the classes by their best member (the listed order), members by simplicity.
  std::vector<int> first_of(static_cast<std::size_t>(classes), -1);
  for (std::size_t i = 0; i < listed.size(); ++i)
    if (first_of[static_cast<std::size_t>(class_of[i])] < 0) first_of[static_cast<std::size_t>(class_of[i])] = static_cast<int>(i);
  std::vector<int> order(static_cast<std::size_t>(classes));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return first_of[static_cast<std::size_t>(a)] < first_of[static_cast<std::size_t>(b)]; });
  std::vector<int> rank(static_cast<std::size_t>(classes));
  for (int i = 0; i < classes; ++i) rank[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])] = i;
  std::vector<std::size_t> pos(listed.size());
  std::iota(pos.begin(), pos.end(), 0);
  std::stable_sort(pos.begin(), pos.end(), [&](std::size_t a, std::size_t b) {
    const int ra = rank[static_cast<std::size_t>(class_of[a])], rb = rank[static_cast<std::size_t>(class_of[b])];
    if (ra != rb) return ra < rb;
    const int ca = complexity(s.hyps[listed[a].hyp]), cb = complexity(s.hyps[listed[b].hyp]);
    if (ca != cb) return ca < cb;
    return a < b;
  });
  res.classes.resize(static_cast<std::size_t>(classes));
  for (std::size_t j = 0; j < pos.size(); ++j) {
    const std::size_t i = pos[j];
    IdentifyCandidate c;
    c.hypothesis = s.hyps[listed[i].hyp];
    c.residual = listed[i].residual;
    c.consistent = i < consistent.size();
    c.tolerance = c.hypothesis.degrees ? res.tolerance.degrees : res.tolerance.radians;
    c.class_id = rank[static_cast<std::size_t>(class_of[i])];
    c.worst_pair = s.readings[static_cast<std::size_t>(s.hyp_reading[listed[i].hyp])].worst;
    fill_texts(c);
    IdentifyClass& cl = res.classes[static_cast<std::size_t>(c.class_id)];
    if (cl.members.empty()) {
      cl.id = c.class_id;
      cl.consistent = c.consistent;
      cl.residual = c.residual;
    }
    cl.residual = std::min(cl.residual, c.residual);
    cl.members.push_back(res.candidates.size());
    res.candidates.push_back(std::move(c));
  }
  for (IdentifyClass& cl : res.classes) {
    std::vector<const IdentifyHypothesis*> ms;
    for (std::size_t m : cl.members) ms.push_back(&res.candidates[m].hypothesis);
    cl.words = class_words(ms);
    if (cl.consistent) ++res.consistent_classes;
  }
  res.ambiguous = res.consistent_classes > 1;
}

// A rotation that separates the consistent classes: for each of a fixed set of generic
// rotations, the values each class's program would write for it, read under every other class.
// The rotation that sets the most classes apart, or none when no rotation tried sets one apart.
std::optional<IdentifySeparating> separating_rotation(const IdentifyResult& res, const Representation& known,
                                                      const IdentifyOptions& opt) {
  const std::size_t kk = static_cast<std::size_t>(known.value_count());
  const std::size_t uk = static_cast<std::size_t>(identify_value_count(res.family));
  std::vector<const IdentifyHypothesis*> reps;
  for (const IdentifyClass& cl : res.classes)
    if (cl.consistent) reps.push_back(&res.candidates[cl.members.front()].hypothesis);
  const std::size_t C = reps.size();
  UniformRotationSampler sampler(0x1d3a7f00u);
  const double thr = std::max(10 * std::max(res.tolerance.radians, res.tolerance.degrees), 1e-6);
  std::optional<IdentifySeparating> best;
  for (int s = 0; s < 8; ++s) {
    const UnitQuaternion<double> q = sampler.quaternion();
    double qa[4] = {q.w(), q.x(), q.y(), q.z()}, S[9];
    batch::quat_to_matrix(qa, batch::QuatOrder::wxyz, S, 1);
    // written: row c holds class c's values for S; each class reads all rows in one call.
    std::vector<double> written(C * uk), R(C * 9);
    for (std::size_t c = 0; c < C; ++c) write_under_hypothesis(*reps[c], S, written.data() + c * uk, 1);
    std::vector<std::vector<bool>> split(C, std::vector<bool>(C, true));
    for (std::size_t d = 0; d < C; ++d) {
      read_under_hypothesis(*reps[d], written.data(), R.data(), C);
      for (std::size_t c = 0; c < C; ++c) {
        if (c == d) continue;
        double d2 = 0;
        for (int e = 0; e < 9; ++e) d2 += (R[9 * c + static_cast<std::size_t>(e)] - S[e]) * (R[9 * c + static_cast<std::size_t>(e)] - S[e]);
        if (!(angle_of_distance2(d2) > thr)) {
          split[c][d] = false;
          split[d][c] = false;
        }
      }
    }
    std::size_t alone = 0;
    for (std::size_t c = 0; c < C; ++c) {
      bool all = true;
      for (std::size_t d = 0; d < C; ++d) all = all && (c == d || split[c][d]);
      alone += all ? 1 : 0;
    }
    if (!best || alone > best->classes_split) {
      IdentifySeparating sep{q, std::vector<double>(kk), alone == C, alone, ""};
      ConversionOptions kc;
      kc.degrees = opt.known_degrees;
      batch::convert(Representation::of(RepresentationKind::matrix), S, known, sep.known_values.data(), 1, kc);
      best = sep;
      if (alone == C) break;
    }
  }
  if (!best || best->classes_split == 0) return std::nullopt;
  std::vector<std::string> vs;
  for (double v : best->known_values) vs.push_back(num(v));
  best->words = "a pair with the known rotation " + known.name() + " " + join(vs, " ") +
                (opt.known_degrees ? " (deg)" : "") +
                (best->splits_all ? " would separate the " + std::to_string(C) + " classes that fit"
                                  : " would set " + std::to_string(best->classes_split) + " of the " +
                                        std::to_string(C) + " classes that fit apart from the others");
  return best;
}

// Every known rotation within the tolerance of the identity (then named as the reason nothing fits apart).
bool all_identity(const std::vector<double>& K, std::size_t n, double tol_rad) {
  const double d2_id = distance2_of_angle(tol_rad);
  for (std::size_t i = 0; i < n; ++i) {
    double d2 = 0;
    for (int e = 0; e < 9; ++e) {
      const double d = K[9 * i + static_cast<std::size_t>(e)] - (e % 4 == 0 ? 1.0 : 0.0);
      d2 += d * d;
    }
    if (!(d2 <= d2_id)) return false;
  }
  return true;
}

// The answer in words, from the finished result.
std::string summary_of(const IdentifyResult& res, const IdentifyOptions& opt) {
  const std::size_t n = res.pairs;
  const std::string fam = to_string(res.family);
  const std::string tol_words = "tolerance " + short_num(res.tolerance.value) + " rad, " + res.tolerance.reason;
  if (!res.fits()) {
    if (res.candidates.empty()) return "no convention of " + fam + " fits (" + tol_words + ")";
    const IdentifyCandidate& c = res.candidates.front();
    return "no convention of " + fam + " fits; the closest is " + res.classes[0].words + " with residual " +
           rad_text(c.residual) + " at pair " + std::to_string(c.worst_pair + 1) + " (" + tol_words +
           "). Check that the two columns hold the same rotations, the family (" + identify_family_names() +
           "), and the known format";
  }
  if (res.all_consistent || res.known_identity)
    return (res.all_consistent ? "every convention of " + fam + " fits"
                               : std::to_string(res.consistent_count) + " conventions of " + fam + " fit") +
           (res.known_identity ? ": the known rotations are all (close to) the identity, which reads the same in "
                                 "every convention"
                               : ": these rotations read the same in every convention") +
           (opt.frames && !res.all_consistent ? " and under every frame change that maps the world frame like "
                                                "the body frame"
                                              : "") +
           ", so nothing can be identified from them (" + tol_words + ")" +
           (res.separating ? "; " + res.separating->words : "");
  if (res.ambiguous)
    return (res.truncated ? std::to_string(res.consistent_count) + " conventions of " + fam + " (at least " +
                                std::to_string(res.consistent_classes) + " classes; the first " +
                                std::to_string(opt.max_candidates) + " are listed)"
                          : std::to_string(res.consistent_classes) + " conventions of " + fam) +
           " fit these pairs and cannot be told apart by them; the best is " + res.classes[0].words + " (residual " +
           rad_text(res.candidates.front().residual) + "; " + tol_words + ")" +
           (res.separating ? "; " + res.separating->words : "");
  return fam + ": " + res.classes[0].words + " (residual " + rad_text(res.candidates.front().residual) + " over " +
         std::to_string(n) + (n == 1 ? " pair; " : " pairs; ") + tol_words + ")";
}

}  // namespace

IdentifyResult identify(const Representation& known, const double* known_values, const double* unknown,
                        std::size_t n, IdentifyFamily family, const IdentifyOptions& opt) {
  check_arguments(known_values, unknown, n, static_cast<std::size_t>(identify_value_count(family)));
  IdentifyResult res;
  res.family = family;
  res.pairs = n;
  const Pairs pairs{known_matrices(known, known_values, n, opt), unknown, n, blocks_of(n), opt.threads};
  res.tolerance = tolerance_of(known, known_values, unknown, n, family, opt);

  Space space = space_of(family, opt.frames);
  res.hypotheses = space.hyps.size();
  Scratch scratch;
  reject(space, pairs, distance2_of_angle(res.tolerance.radians), distance2_of_angle(res.tolerance.degrees), scratch);
  complete_closest_misses(space, pairs, opt.near_misses, scratch);

  std::vector<Entry> consistent, misses;
  list_candidates(space, opt, res, consistent, misses);
  group_into_classes(space, family, consistent, misses, res);
  if (!res.candidates.empty() && res.candidates.front().hypothesis.degrees) res.tolerance.value = res.tolerance.degrees;
  if (res.ambiguous && res.consistent_classes <= 200) res.separating = separating_rotation(res, known, opt);
  res.known_identity = all_identity(pairs.K, n, res.tolerance.radians);
  res.summary = summary_of(res, opt);
  return res;
}

IdentifyResult identify(const std::vector<UnitQuaternion<double>>& known, const double* unknown, std::size_t n,
                        IdentifyFamily family, const IdentifyOptions& options) {
  if (known.size() != n)
    throw invalid_input("identify", std::to_string(known.size()) + " known rotations for " + std::to_string(n) +
                                        " rows of unknown values; the counts must be equal");
  std::vector<double> v(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    v[4 * i] = known[i].w();
    v[4 * i + 1] = known[i].x();
    v[4 * i + 2] = known[i].y();
    v[4 * i + 3] = known[i].z();
  }
  IdentifyOptions o = options;
  o.known_degrees = false;
  if (!o.known_evidence) o.known_evidence = ToleranceEvidence{};  // the library's own values: full precision
  return identify(Representation::of(RepresentationKind::quat_wxyz), v.data(), unknown, n, family, o);
}

IdentifyResult identify(const std::vector<RotationMatrix<double>>& known, const double* unknown, std::size_t n,
                        IdentifyFamily family, const IdentifyOptions& options) {
  if (known.size() != n)
    throw invalid_input("identify", std::to_string(known.size()) + " known rotations for " + std::to_string(n) +
                                        " rows of unknown values; the counts must be equal");
  std::vector<double> v(9 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) v[9 * i + static_cast<std::size_t>(3 * r + c)] = known[i](r, c);
  IdentifyOptions o = options;
  o.known_degrees = false;
  if (!o.known_evidence) o.known_evidence = ToleranceEvidence{};
  return identify(Representation::of(RepresentationKind::matrix), v.data(), unknown, n, family, o);
}

}  // namespace rotkit
