// rotkit speed benchmark (bench/README.md): every operation × variant on arrays of N elements, in
// ns per element. bench/README.md describes the variants and scripts/bench.sh runs it.
//
//   rotkit_speed [--n=N] [Google Benchmark flags]
//
// N defaults to 10⁶ (large enough that the arrays do not fit in any cache); --n=N, or else the
// environment variable ROTKIT_BENCH_N, sets it. Each benchmark fails (and the program exits 1)
// when its output is not the rotation rotkit's scalar API computes, element by element.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <rotkit/batch.hpp>
#include <string>

#include "speed.hpp"

namespace rotkit_speed {
namespace {

constexpr std::size_t default_n = 1000000;
bool any_failed = false;

/// A positive decimal integer, or 0 for anything else.
std::size_t parse_n(const char* s) {
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s, &end, 10);
  return (end != s && *end == '\0' && s[0] != '-') ? static_cast<std::size_t>(v) : 0;
}

/// N from --n=N (removed from argv: Google Benchmark refuses flags it does not know), else
/// from ROTKIT_BENCH_N, else 10⁶. 0 when the value given is not a positive integer.
std::size_t take_n(int& argc, char** argv) {
  const char* value = std::getenv("ROTKIT_BENCH_N");
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--n=", 4) == 0)
      value = argv[i] + 4;
    else
      argv[kept++] = argv[i];
  }
  argc = kept;
  return value == nullptr ? default_n : parse_n(value);
}

/// The columns of the table, in order; a variant's benchmarks of one operation run together.
int variant_rank(const std::string& v) {
  static const char* const order[] = {"copy", "rotkit_scalar", "rotkit_batch", "rotkit_batch_threads",
                                      "eigen", "glm", "kdl", "ceres"};
  for (int i = 0; i < 8; ++i)
    if (v == order[i]) return i;
  return 8;
}

void fail(benchmark::State& state, const std::string& why) {
  state.SkipWithError(why.c_str());
  any_failed = true;
}

/// One benchmark: the workload's arrays are built outside the timed loop (and shared by the
/// variants of one operation: inputs only, the output is reset to NaN for each), every
/// iteration recomputes all n elements, and the output is checked after the loop.
void run(benchmark::State& state, const Case& c, std::size_t n) {
  Workload& w = workload(c.op, n);
  const Arrays a = w.prepare(c.needs_scratch);
  for (auto _ : state) {
    try {
      c.kernel(a);
    } catch (const std::exception& e) {
      fail(state, e.what());
      break;
    }
    benchmark::DoNotOptimize(a.out);  // the output escapes ...
    benchmark::ClobberMemory();       // ... and is written before the next iteration starts
  }
  if (state.error_occurred()) return;
  if (const std::string err = w.check(c); !err.empty()) return fail(state, err);
  const auto elements = static_cast<std::int64_t>(n) * static_cast<std::int64_t>(state.iterations());
  state.SetItemsProcessed(elements);
  state.SetBytesProcessed(elements * static_cast<std::int64_t>(doubles_per_element(c.op) * sizeof(double)));
  state.counters["n"] = static_cast<double>(n);
  // Seconds per element (real time, as the benchmark's time): the console prints it with
  // an SI prefix ("12.3ns"); make_table.py recomputes ns/element from real_time and n.
  state.counters["time_per_elem"] = benchmark::Counter(
      static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

double minimum(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

void register_all(std::size_t n) {
  std::vector<Case> cases = rotkit_cases();
  const std::vector<Case> peers = peer_cases();
  cases.insert(cases.end(), peers.begin(), peers.end());
  std::stable_sort(cases.begin(), cases.end(), [](const Case& x, const Case& y) {
    return x.op != y.op ? x.op < y.op : variant_rank(x.variant) < variant_rank(y.variant);
  });
  for (const Case& c : cases) {
    const std::string name = std::string(op_info(c.op).name) + "/" + c.variant;
    benchmark::RegisterBenchmark(name.c_str(), [c, n](benchmark::State& state) { run(state, c, n); })
        ->UseRealTime()  // wall time: the threaded variant's work is not on the calling thread
        ->Unit(benchmark::kMillisecond)
        ->ComputeStatistics("min", &minimum);  // with repetitions: the least disturbed run
  }
}

void print_help() {
  std::cout << "rotkit_speed [--n=N] [Google Benchmark flags]\n"
               "  --n=N  elements per array (default 1000000, or the environment variable ROTKIT_BENCH_N)\n\n";
  benchmark::PrintDefaultHelp();
}

}  // namespace
}  // namespace rotkit_speed

int main(int argc, char** argv) {
  using namespace rotkit_speed;
  const std::size_t n = take_n(argc, argv);
  if (n == 0) {
    std::cerr << "rotkit_speed: --n / ROTKIT_BENCH_N must be a positive integer\n";
    return 2;
  }
  benchmark::Initialize(&argc, argv, &print_help);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  // Read by bench/speed/make_table.py for the table's header lines.
  benchmark::AddCustomContext("rotkit_n", std::to_string(n));
  benchmark::AddCustomContext("rotkit_simd_level", rotkit::batch::simd_level());
#if defined(__clang__)
  benchmark::AddCustomContext("rotkit_compiler", "clang++ " __clang_version__);
#elif defined(__GNUC__)
  benchmark::AddCustomContext("rotkit_compiler", "g++ " __VERSION__);
#endif
  benchmark::AddCustomContext("rotkit_cxx_flags", ROTKIT_SPEED_CXX_FLAGS);
  benchmark::AddCustomContext("rotkit_peers", peer_versions());
  register_all(n);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return any_failed ? 1 : 0;
}
