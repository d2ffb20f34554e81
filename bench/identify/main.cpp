// rotkit identify speed benchmark (bench/README.md): rotkit::identify over N pairs (default 10⁵)
// on one thread, the Euler space without and with frames, and for scale one batch::convert
// euler → matrix of the same N rows. Target: N = 10⁵ × the Euler space without frames in ≤ 1 s.
//
//   rotkit_identify_speed [--n=N] [Google Benchmark flags]
//
// The known side is matrices, the unknown Euler angles written by a program whose convention is
// extrinsic z-y-x in degrees, stored by axis: a hypothesis in the middle of the space, not the
// first one tried. Each identify benchmark fails (exit 1) when that hypothesis is not in the
// winning class, and reports `per_convert`: its time over one batch::convert of the same rows.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <rotkit/batch.hpp>
#include <rotkit/identify.hpp>
#include <rotkit/random.hpp>
#include <string>
#include <vector>

namespace {

std::size_t n_pairs = 100000;
bool any_failed = false;

// The data of one run: N random rotations as matrices (known) and as the program's Euler angles.
struct Data {
  rotkit::IdentifyHypothesis truth;
  std::vector<double> known, unknown;
};

const Data& data() {
  static const Data d = [] {
    Data x;
    x.truth.family = rotkit::IdentifyFamily::euler;
    x.truth.sequence = rotkit::EulerSequence("zyx");
    x.truth.degrees = true;
    x.truth.by_axis = true;
    rotkit::UniformRotationSampler sampler(0x5eed1dU);
    std::vector<double> q(4 * n_pairs);
    for (std::size_t i = 0; i < n_pairs; ++i) {
      const rotkit::UnitQuaternion<double> r = sampler.quaternion();
      q[4 * i] = r.w();
      q[4 * i + 1] = r.x();
      q[4 * i + 2] = r.y();
      q[4 * i + 3] = r.z();
    }
    x.known.resize(9 * n_pairs);
    x.unknown.resize(3 * n_pairs);
    rotkit::batch::quat_to_matrix(q.data(), rotkit::batch::QuatOrder::wxyz, x.known.data(), n_pairs);
    rotkit::write_under_hypothesis(x.truth, x.known.data(), x.unknown.data(), n_pairs);
    return x;
  }();
  return d;
}

// One batch::convert euler-zyx (degrees) → matrix of the unknown rows on one thread: the cost of
// reading the data once, the unit identify's time is given in (`per_convert`).
void convert_once(const Data& d, std::vector<double>& out) {
  rotkit::ConversionOptions conv;
  conv.degrees = true;
  rotkit::batch::Options o;
  o.threads = 1;
  rotkit::batch::convert(rotkit::Representation::euler(rotkit::EulerSequence("zyx")), d.unknown.data(),
                         rotkit::Representation::of(rotkit::RepresentationKind::matrix), out.data(), n_pairs, conv, o);
}

double convert_seconds(const Data& d) {
  std::vector<double> out(9 * n_pairs);
  double best = 1e300;
  for (int r = 0; r < 3; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    convert_once(d, out);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

void identify_case(benchmark::State& state, bool frames) {
  const Data& d = data();
  rotkit::IdentifyOptions opt;
  opt.frames = frames;
  opt.threads = 1;
  const rotkit::Representation matrix = rotkit::Representation::of(rotkit::RepresentationKind::matrix);
  rotkit::IdentifyResult r;
  double fastest = 1e300;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    r = rotkit::identify(matrix, d.known.data(), d.unknown.data(), n_pairs, rotkit::IdentifyFamily::euler, opt);
    benchmark::DoNotOptimize(r.candidates.data());
    fastest = std::min(fastest, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  bool found = false;
  if (!r.candidates.empty())
    for (std::size_t m : r.classes.front().members) found = found || r.candidates[m].hypothesis == d.truth;
  if (!found || !r.fits()) {
    state.SkipWithError(("the true convention is not in the winning class: " + r.summary).c_str());
    any_failed = true;
    return;
  }
  state.counters["pairs"] = static_cast<double>(n_pairs);
  state.counters["hypotheses"] = static_cast<double>(r.hypotheses);
  state.counters["per_convert"] = fastest / convert_seconds(d);  // fastest identify / fastest convert
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n_pairs));
}

void BM_identify_euler(benchmark::State& state) { identify_case(state, false); }
void BM_identify_euler_frames(benchmark::State& state) { identify_case(state, true); }

void BM_convert_euler_to_matrix(benchmark::State& state) {
  const Data& d = data();
  std::vector<double> out(9 * n_pairs);
  for (auto _ : state) {
    convert_once(d, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["pairs"] = static_cast<double>(n_pairs);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n_pairs));
}

}  // namespace

BENCHMARK(BM_identify_euler)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_identify_euler_frames)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_convert_euler_to_matrix)->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv) {
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--n=", 4) == 0) {
      char* end = nullptr;
      const unsigned long long v = std::strtoull(argv[i] + 4, &end, 10);
      if (end == argv[i] + 4 || *end != '\0' || v == 0 || argv[i][4] == '-') {
        std::fprintf(stderr, "rotkit_identify_speed: --n needs a positive integer, got '%s'\n", argv[i] + 4);
        return 2;
      }
      n_pairs = static_cast<std::size_t>(v);
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return any_failed ? 1 : 0;
}
